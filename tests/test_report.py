"""The stability report PDF: opened, read back as text, rendered to images, and checked against analyze --json."""
from __future__ import annotations

import hashlib
import json
import math
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pypdf
import pypdfium2 as pdfium
import pytest

import windtunnel
from windtunnel.cli import main
from windtunnel.present import drawing, report

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SECTIONS = ["Summary", "Components", "Angle of attack", "Mach number", "Method and assumptions"]


def run_json(capsys, *args) -> dict:
    capsys.readouterr()
    main(["analyze", *map(str, args), "--json"])
    return json.loads(capsys.readouterr().out)


def page_texts(path: Path) -> list[str]:
    return [p.extract_text() for p in pypdf.PdfReader(path).pages]


def rendered(path: Path, scale: float = 0.5) -> list[np.ndarray]:
    pdf = pdfium.PdfDocument(str(path))
    try:
        return [np.asarray(page.render(scale=scale).to_pil().convert("RGB")) for page in pdf]
    finally:
        pdf.close()


@pytest.fixture(scope="module")
def alpha(tmp_path_factory):
    """The bundled example on A4 with the PNG summary, and analyze --json of the same file."""
    out = tmp_path_factory.mktemp("alpha")
    design = EXAMPLES / "alpha.toml"
    main(["report", str(design), "-o", str(out / "alpha.pdf"), "--png", str(out / "alpha.png")])
    return {"pdf": out / "alpha.pdf", "png": out / "alpha.png", "design": design,
            "texts": page_texts(out / "alpha.pdf")}


@pytest.fixture(scope="module")
def unstable(tmp_path_factory):
    """The unstable example on US Letter, with a measured CG given on the command line."""
    out = tmp_path_factory.mktemp("unstable")
    design = EXAMPLES / "unstable.toml"
    main(["report", str(design), "-o", str(out / "u.pdf"), "--paper", "letter", "--cg", "230 mm", "--mach", "0.5"])
    return {"pdf": out / "u.pdf", "design": design, "texts": page_texts(out / "u.pdf")}


def sections(texts: list[str]) -> list[str]:
    """The section each page starts or continues, from its header line."""
    out = []
    for text in texts:
        found = [s for s in SECTIONS if f"Stability report · {s}" in text]
        assert len(found) == 1, text[:200]
        out.append(found[0])
    return out


def section_text(texts: list[str], section: str) -> str:
    """The text of a section's pages (its first page and its continuations), joined."""
    return "\n".join(t for t, s in zip(texts, sections(texts)) if s == section)


def test_pages_sections_names_and_numbers(alpha, unstable):
    for report_, name in ((alpha, "Alpha-like"), (unstable, "Tiny fins (unstable)")):
        texts = report_["texts"]
        pages = sections(texts)
        assert list(dict.fromkeys(pages)) == SECTIONS      # every section, in order (some may continue)
        for i, text in enumerate(texts, 1):
            assert name in text                            # the design's name on every page
            assert f"page {i} of {len(texts)}" in text     # and its number


def test_summary_numbers_are_those_of_analyze_json(alpha, capsys):
    data = run_json(capsys, alpha["design"])
    text = alpha["texts"][0]
    assert data["name"] in text
    assert data["verdict"].upper() in text and data["reason"] in " ".join(text.split())   # wrapped in the banner
    # Independent formatting of the JSON's SI numbers in the design's units (mm, g).
    for state in ("launch", "burnout"):
        s = data[state]
        assert f"{s['cg'] * 1000:.1f} mm" in text
        assert f"{s['mass'] * 1000:.1f} g" in text
        assert f"{s['margin_cal']:.2f} cal" in text
        assert f"{s['margin_percent']:.1f} %" in text
    assert f"{data['cp'] * 1000:.1f} mm" in text
    assert f"{data['lateral_area']['centroid'] * 1000:.1f} mm" in text
    # The memo's rule is information, worded as the conservative design rule it is, never a red FAILS
    # beside a go (issue 11); its distance, CG ahead of the centre of lateral area, from the JSON.
    assert "FAILS" not in text
    assert ("Conservative design rule met" if data["memo_rule_ok"] else "Conservative design rule not met") in text
    d = data["reference_diameter"]
    ahead = min((data["lateral_area"]["centroid"] - data[s]["cg"]) / d for s in ("launch", "burnout"))
    assert f"{ahead:.2f} cal" in text


def test_rail_exit_as_analyze_gives_it(alpha, capsys):
    rail = run_json(capsys, alpha["design"]).get("rail_exit")
    assert rail is not None, "the Alpha-like design names a motor, so analyze gives its rail exit"
    text = alpha["texts"][0]
    assert f"{rail['speed']:.1f} m/s" in text and f"margin {rail['margin_cal']:.2f} cal" in text


def test_source_checksum_and_version(alpha):
    text = alpha["texts"][0]
    assert hashlib.sha256(alpha["design"].read_bytes()).hexdigest() in text
    assert f"windtunnel {windtunnel.__version__}" in text


def test_components_page_matches_json(alpha, capsys):
    data = run_json(capsys, alpha["design"])
    text = section_text(alpha["texts"], "Components")
    for c in data["components"]:
        assert c["name"] in text
        if c["cn_alpha"]:
            assert f"{c['cn_alpha']:.2f}" in text and f"{c['cp'] * 1000:.1f} mm" in text
        if c["mass"]:
            assert f"{c['mass'] * 1000:.1f} g" in text
    assert f"{data['cn_alpha']:.2f}" in text
    assert "time after ignition" in text                 # the burn plot is there (a motor is fitted)


def test_method_page_lists_sources_and_warnings(unstable, capsys):
    data = run_json(capsys, unstable["design"], "--cg", "230 mm", "--mach", "0.5")
    method = [t for t, s in zip(unstable["texts"], sections(unstable["texts"])) if s == "Method and assumptions"]
    text = " ".join(" ".join(method).split())              # wrapped lines joined back
    for source in ("Barrowman 1967", "NASA TM X-52396", "eq. 3-101", "MIL-HDBK-762"):
        assert source in text
    assert "Mach 0.5" in text
    assert data["warnings"], "the --cg run must carry its warning"
    for w in data["warnings"]:
        assert " ".join(w.split()) in text


def test_every_page_renders_to_a_nonblank_image(alpha):
    images = rendered(alpha["pdf"])
    assert len(images) == len(alpha["texts"])
    for img in images:
        ink = (img.min(axis=2) < 200).mean()
        assert ink > 0.003, f"page looks blank ({ink:.4f} of pixels inked)"
    # The banner is drawn in the go colour on page 1 (the Alpha-like design is stable and go).
    green = np.array([0x2E, 0x7D, 0x32])
    assert (np.abs(images[0].astype(int) - green).sum(axis=2) < 30).mean() > 0.01


def test_text_is_text_and_drawings_are_vectors(alpha):
    import re
    reader = pypdf.PdfReader(alpha["pdf"])
    for text, page in zip(alpha["texts"], reader.pages):
        images = re.findall(rb"/I\d+ Do", page.get_contents().get_data())
        # The one raster allowed: the pivot map's colour field (and its colour bar), a grid of samples.
        assert len(images) <= (2 if "Stability report · Angle of attack" in text else 0)
    for page in reader.pages:
        fonts = [f.get_object() for f in page["/Resources"]["/Font"].values()]
        assert fonts and all(f["/Subtype"] == "/Type0" or f["/Subtype"] == "/TrueType" for f in fonts), \
            [str(f["/Subtype"]) for f in fonts]             # TrueType (pdf.fonttype 42), not Type 3 glyph drawings


def test_png_is_the_forum_picture_not_a_page(alpha, capsys):
    from PIL import Image

    from windtunnel.present.report_layout import READY_COLORS
    with Image.open(alpha["png"]) as img:
        assert img.format == "PNG"
        assert img.size == (1200, 600)                       # a forum post's picture, not the A4 page
        pixels = np.asarray(img.convert("RGB")).astype(int)
    ink = (np.abs(pixels - 255).sum(axis=2) > 60).mean()
    assert 0.1 < ink < 0.6                                   # drawn on, not blank, not a solid block
    go = tuple(int(READY_COLORS["go"][i:i + 2], 16) for i in (1, 3, 5))
    assert tuple(pixels[10, 600]) == go                      # the banner is go's colour
    # the side view's outline occupies the middle band: dark edge pixels in it
    assert (np.abs(pixels[200:420] - 255).sum(axis=2) > 300).sum() > 1000


def test_angle_of_attack_page(alpha, unstable):
    pivot = pytest.importorskip("windtunnel.pivot")
    pytest.importorskip("windtunnel.present.pivot_plots")
    text = section_text(alpha["texts"], "Angle of attack")
    assert "pivot reading at 15° (memo: low-α CP)" in text and "moment about the pivot" in text
    exp = pivot.run(windtunnel.load(alpha["design"]), pivots=report.PIVOTS, displacements=report.DISPLACEMENTS)
    for reading in exp.readings:                         # the table holds the experiment's own readings
        assert f"{reading.cp * 1000:.1f} mm" in text
    for g in exp.ranges:
        assert (f"{g.start * 1000:.1f} mm – {g.stop * 1000:.1f} mm" if g.stop != g.start   # (one pivot: "… only")
                else f"{g.start * 1000:.1f} mm only") in text
    # With a measured --cg the plots mark that CG, not the computed one.
    alpha_pages = [t for t, s in zip(unstable["texts"], sections(unstable["texts"])) if s == "Angle of attack"]
    assert "CG (launch) 230.0 mm" in alpha_pages[0]   # (the tables' digits, as the legend gives it)


def test_angle_of_attack_page_says_why_when_missing(monkeypatch):
    import sys
    import windtunnel.present
    monkeypatch.setitem(sys.modules, "windtunnel.present.pivot_plots", None)   # import fails
    monkeypatch.delattr(windtunnel.present, "pivot_plots", raising=False)
    a = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml"))
    pages = report.Pages("a4", a.rocket.name)
    report.alpha_page(pages, a)
    text = " ".join(t.get_text() for t in pages.figures[0].texts)
    assert "not available in this version" in text
    assert not pages.figures[0].axes                       # nothing drawn in its place


def test_letter_paper_and_measured_cg(unstable, capsys):
    data = run_json(capsys, unstable["design"], "--cg", "230 mm", "--mach", "0.5")
    reader = pypdf.PdfReader(unstable["pdf"])
    box = reader.pages[0].mediabox
    assert (round(float(box.width)), round(float(box.height))) == (612, 792)   # 8.5 × 11 in
    text = unstable["texts"][0]
    assert "UNSTABLE" in text
    assert "230.0 mm" in text                                   # the measured CG
    assert f"{data['launch']['margin_cal']:.2f} cal" in text
    assert f"{data['burnout']['cg'] * 1000:.1f} mm" in text
    assert f"{data['cp'] * 1000:.1f} mm" in text                # CP at Mach 0.5


def test_report_of_an_stl_mesh(tmp_path, capsys):
    """The same report from a mesh: the bundled example exported to STL, read back, reported."""
    stl, pdf = tmp_path / "alpha.stl", tmp_path / "alpha.pdf"
    main(["export", str(EXAMPLES / "alpha.toml"), "-o", str(stl), "--units", "mm"])
    data = run_json(capsys, stl, "--material", "PLA")      # the design's solid parts, read back as one solid
    main(["report", str(stl), "--material", "PLA", "-o", str(pdf)])
    texts = page_texts(pdf)
    summary = texts[0]
    assert data["verdict"].upper() in summary and "the mesh's own outline" in " ".join(texts)
    for key in ("cg", "margin_cal"):
        value = data["launch"][key]
        assert (f"{value * 1000:.1f} mm" if key == "cg" else f"{value:.2f} cal") in summary
    assert f"{data['cp'] * 1000:.1f} mm" in summary
    method = " ".join(" ".join(t for t, s in zip(texts, sections(texts)) if s == "Method and assumptions").split())
    assert f"{data['mesh']['triangles']:,} triangles" in method and "units mm" in method
    for w in data["warnings"]:
        assert " ".join(w.split()) in method


def test_burn_history_ends_at_the_launch_and_burnout_states():
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    for cg in (None, 0.2):
        a = windtunnel.analyze(rocket, cg=cg)
        t, thrust, mass, cgs, margin = report.burn_history(a)
        assert t[-1] == pytest.approx(rocket.motor.motor.burn_time)
        assert mass[0] == pytest.approx(a.launch.mass) and mass[-1] == pytest.approx(a.burnout.mass)
        assert cgs[0] == pytest.approx(a.launch.cg) and cgs[-1] == pytest.approx(a.burnout.cg)
        # The CP at each instant's Mach: at ignition Mach 0, at burnout the powered flight's burnout Mach.
        from windtunnel.aero.barrowman import barrowman
        from windtunnel.flight.trajectory import Launch, fly
        burnout_mach = fly(rocket, Launch(rail_length=1.0)).burnout.speed / 340.29   # sea level, standard day
        d = rocket.reference_diameter
        assert margin[0] == pytest.approx((barrowman(rocket, 0.0).cp - a.launch.cg) / d, rel=1e-3)
        assert margin[-1] == pytest.approx((barrowman(rocket, burnout_mach).cp - a.burnout.cg) / d, rel=2e-3)
        assert np.all(np.diff(mass) <= 1e-12)               # propellant only burns away


def test_report_for_every_bundled_example(tmp_path, capsys):
    for design in sorted(EXAMPLES.glob("*.toml")):
        data = run_json(capsys, design)
        out = tmp_path / f"{design.stem}.pdf"
        a = windtunnel.analyze(windtunnel.load(design))
        count = report.write(a, out)
        texts = page_texts(out)
        assert count == len(texts) and list(dict.fromkeys(sections(texts))) == SECTIONS
        text = texts[0]
        assert data["name"] in text and data["verdict"].upper() in text
        assert f"{data['launch']['margin_cal']:.2f} cal" in text


def test_side_view_is_at_its_stated_scale():
    from matplotlib.figure import Figure
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    fig = Figure(figsize=(210 / 25.4, 297 / 25.4))
    ax = fig.add_axes([0.1, 0.4, 0.8, 0.3])                 # 168 mm × 89.1 mm of paper
    scale = drawing.side_view(ax, rocket, [], unit="mm", labels=False)
    width_mm = 0.8 * 210
    assert (ax.get_xlim()[1] - ax.get_xlim()[0]) / width_mm == pytest.approx(scale)
    assert (ax.get_ylim()[1] - ax.get_ylim()[0]) / (0.3 * 297) == pytest.approx(scale)
    # 270 mm long: 1:1.5 would need 180 mm > 168 × 0.94, so 1:2 is the smallest standard scale that fits.
    assert scale == 2


def test_nice_scale_and_label_levels():
    assert drawing.nice_scale(100, 10, 100, 50) == 1
    assert drawing.nice_scale(101, 10, 100, 50) == 1.5
    assert drawing.nice_scale(5000, 10, 10, 10) == 500
    xs, widths = [0, 10, 20, 200], [30, 30, 30, 30]
    levels = drawing.label_levels(xs, widths)
    assert levels[3] == 0 and len(set(levels[:3])) == 3      # three close labels stacked, the far one low
    for i in range(4):
        for j in range(i):
            if levels[i] == levels[j]:
                assert abs(xs[i] - xs[j]) >= (widths[i] + widths[j]) / 2


def test_label_layout_moves_a_symbol_out_from_under_a_leader():
    """Two stations 1.5 pt apart (Jorvik's CLA and CP 90° at 1:20): the fore one's label stands higher, so its
    leader rises past the aft one's level; that label moves aft until its symbol's left edge clears the
    leader, and a far station is left where it is."""
    anchors, widths = [100.0, 101.5, 300.0], [60.0, 60.0, 60.0]
    levels, shifts = drawing.label_layout(anchors, widths)
    assert levels[0] > levels[1] and shifts[0] == 0 and shifts[2] == 0
    left_edge = anchors[1] + shifts[1] - drawing.LABEL_SYMBOL / 2
    assert left_edge > anchors[0]                              # the fore leader passes left of the symbol
    assert shifts[1] < drawing.LABEL_SYMBOL                    # by no more than it takes


def test_mesh_rocket_is_drawn_from_the_analysis_outline():
    rocket = windtunnel.load(EXAMPLES / "four_fin_cone.toml")
    a = windtunnel.analyze(rocket)
    mesh_rocket = replace(rocket, mesh=SimpleNamespace(build=""))   # (a mesh's: no build given)
    assert drawing.side_outline(mesh_rocket, 0.0, fallback=a.lateral.outline) is a.lateral.outline
    assert drawing.side_outline(rocket, 0.0, fallback=a.lateral.outline) is not a.lateral.outline
    figures = report.build(replace(a, rocket=mesh_rocket))
    assert len(figures) >= len(SECTIONS)


def test_reports_are_reproducible(tmp_path):
    """Same analysis, same stated time: byte-identical PDFs (a club can archive one and check its checksum)."""
    from datetime import datetime, timezone
    a = windtunnel.analyze(windtunnel.load(EXAMPLES / "unstable.toml"))
    context = report.Context(sources=(EXAMPLES / "unstable.toml",),
                             when=datetime(2026, 5, 1, 12, 0, tzinfo=timezone.utc))
    report.write(a, tmp_path / "one.pdf", context=context)
    report.write(a, tmp_path / "two.pdf", context=context)
    assert (tmp_path / "one.pdf").read_bytes() == (tmp_path / "two.pdf").read_bytes()
    meta = pypdf.PdfReader(tmp_path / "one.pdf").metadata
    assert meta.title == "Tiny fins (unstable): stability report" and "unstable" in meta.subject
    assert "2026-05-01 12:00 UTC" in page_texts(tmp_path / "one.pdf")[0]


def test_a_failed_run_leaves_the_old_pdf_in_place(tmp_path, monkeypatch):
    from matplotlib.backends import backend_pdf
    target = tmp_path / "report.pdf"
    target.write_bytes(b"%PDF- the good old report")
    a = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml"))
    calls = []
    real = backend_pdf.PdfPages.savefig

    def fail_on_second_page(self, *args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise OSError("disk full")
        return real(self, *args, **kwargs)

    monkeypatch.setattr(backend_pdf.PdfPages, "savefig", fail_on_second_page)
    from windtunnel.errors import InputError
    with pytest.raises(InputError, match="disk full"):     # a write failure is the user's one-line error
        report.write(a, target, png=tmp_path / "s.png")
    assert target.read_bytes() == b"%PDF- the good old report"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.pdf"]     # no temporary files left


def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys):
    out = tmp_path / "r.pdf"
    with pytest.raises(SystemExit) as exc:
        main(["report", str(tmp_path / "missing.toml"), "-o", str(out)])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "missing.toml" in err and "Traceback" not in err
    assert not out.exists()
    design = tmp_path / "mine.toml"
    design.write_bytes((EXAMPLES / "alpha.toml").read_bytes())
    for args, words in ((["-o", str(tmp_path / "no" / "r.pdf")], "does not exist"),
                        (["-o", str(design)], "is an input file"),
                        (["-o", str(out), "--png", str(tmp_path / "no" / "s.png")], "does not exist")):
        with pytest.raises(SystemExit) as exc:
            main(["report", str(design), *args])
        err = capsys.readouterr().err.strip()
        assert exc.value.code == 2 and words in err and err.count("\n") == 0
    assert design.read_bytes() == (EXAMPLES / "alpha.toml").read_bytes()     # the input was not replaced
    assert not out.exists()


def test_a_cp_far_off_the_rocket_is_named_not_drawn(tmp_path):
    """A tiny CNα (nose lift almost cancelled by a boattail to 1 % of the radius) puts the CP kilometres
    away: the drawing stays the rocket's size and names the CP at its edge (this once looped for minutes)."""
    from windtunnel.model import BodySegment
    rocket = windtunnel.load(EXAMPLES / "unstable.toml")
    nose, body = rocket.body[:2]
    tail = BodySegment("transition", "boattail", body.x1, 0.06, body.r_fore, 0.01 * body.r_fore,
                       structure=body.structure)
    a = windtunnel.analyze(replace(rocket, body=(nose, body, tail), fins=(), motor=None))
    assert abs(a.aero.cp) > 100 * rocket.length
    figures = report.build(a)
    text = " ".join(t.get_text() for ax in figures[0].axes for t in ax.texts)
    assert "off the drawing" in text
    x0, x1 = figures[0].axes[0].get_xlim()
    assert x1 - x0 < 3 * rocket.length * 1000               # mm: the drawing kept the rocket's scale


def test_a_rocket_without_restoring_force_still_gets_its_report(tmp_path):
    """Nose lift exactly cancelled by a boattail to a point: no CP at all, verdict unstable, report written."""
    from windtunnel.model import BodySegment
    rocket = windtunnel.load(EXAMPLES / "unstable.toml")
    nose, body = rocket.body[:2]
    tail = BodySegment("transition", "boattail", body.x1, 0.06, body.r_fore, 0.0, structure=body.structure)
    a = windtunnel.analyze(replace(rocket, body=(nose, body, tail), fins=(), motor=None))
    assert math.isnan(a.aero.cp) and a.verdict == "unstable"
    figures = report.build(a)
    assert len(figures) >= 3


def test_numbers_handle_no_restoring_force():
    assert report.caliber_text(math.nan) == "—"
    assert report.length_text(None, "mm") == "—"
    assert report.length_text(0.1843, "mm") == "184.3 mm"
    assert report.length_text(0.6161, "cm") == "61.61 cm"


def _without_motor(tmp_path) -> Path:
    """alpha.toml with its [motor] table removed."""
    import re
    text = (EXAMPLES / "alpha.toml").read_text()
    out = re.sub(r"\n\[motor\]\n(?:[^\[\n][^\n]*\n|\n)*", "\n", text)
    assert "[motor]" not in out and out != text
    path = tmp_path / "no_motor.toml"
    path.write_text(out)
    return path


REALMESH = Path("/work/shared/reference/realmesh")
NO_MOTOR = [pytest.param("design", {}, id="alpha without its motor"),
            pytest.param(REALMESH / "dom_rocket_seated.stl", {"material": "PLA"}, id="dom_rocket_seated.stl",
                         marks=pytest.mark.skipif(not REALMESH.is_dir(), reason="no real meshes here"))]


@pytest.mark.parametrize("design, options", NO_MOTOR)
def test_a_design_without_a_motor_has_one_state_named_so(tmp_path, capsys, design, options):
    """With no motor there is one state, and it is not the rocket as it flies: every page and the forum
    picture name it "without a motor" as analyze does, never "at launch" / "at burnout" columns."""
    from windtunnel.present.report_png import forum_figure
    path = _without_motor(tmp_path) if design == "design" else design
    given = [arg for key, value in options.items() for arg in (f"--{key}", value)]
    main(["report", str(path), *given, "-o", str(tmp_path / "r.pdf"), "--png", str(tmp_path / "r.png")])
    assert "without a motor" in capsys.readouterr().err
    texts = page_texts(tmp_path / "r.pdf")
    lines = [line for t in texts for line in t.splitlines()]
    assert any(line.strip() == "without a motor" for line in texts[0].splitlines())   # the states' one column
    for word in ("at launch", "at burnout", "at rail exit", "launch CG", "burnout CG", "CG (launch)"):
        assert not [line for line in lines if word in line], word
    a = windtunnel.analyze(windtunnel.load(path, **options))
    picture = " ".join(t.get_text() for t in forum_figure(a).texts)
    assert "without a motor" in picture and "at launch" not in picture


def _side_view_labels(fig):
    """Each station label of the figure's side view as (text, [its text box, its symbol's box]) and each leader
    line as (its label's text, its points), in display units as the Agg renderer lays them out (after a draw,
    so the white boxes are in place)."""
    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.text import Annotation
    FigureCanvasAgg(fig).draw()
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        labels = [t for t in ax.texts if isinstance(t, Annotation) and t.get_text()]
        if not labels:
            continue
        symbols = [line for line in ax.lines if len(line.get_xdata()) == 1 and line.get_ydata()[0] > 0]
        leaders = [line for line in ax.lines if len(line.get_xdata()) >= 2 and line.get_ydata()[0] == 0
                   and line.get_xdata()[0] == line.get_xdata()[1] and line.get_ydata()[1] > 0]
        boxes, paths = [], []
        for t in labels:   # the symbol sits at the label's anchor, the leader ends there
            at = np.asarray(t.xy, dtype=float)
            own = [m.get_window_extent(renderer) for m in symbols
                   if np.allclose([m.get_xdata()[0], m.get_ydata()[0]], at)]
            assert own, t.get_text()
            boxes.append((t.get_text(), [t.get_bbox_patch().get_window_extent(renderer), *own]))
            line = next(line for line in leaders if np.allclose(line.get_xydata()[-1], at))
            paths.append((t.get_text(), ax.transData.transform(line.get_xydata())))
        return boxes, paths
    raise AssertionError("no side view with station labels")


SIDE_VIEWS = [pytest.param(EXAMPLES / "alpha.toml", {}, id="alpha.toml"),
              pytest.param(REALMESH / "jorvik_rocket_assembled.stl", {"units": "cm", "material": "PLA"},
                           id="jorvik_rocket_assembled.stl",
                           marks=pytest.mark.skipif(not REALMESH.is_dir(), reason="no real meshes here"))]


@pytest.mark.parametrize("design, options", SIDE_VIEWS)
@pytest.mark.parametrize("paper", ["a4", "letter"])
def test_side_view_labels_never_overlap(design, options, paper):
    """Jorvik's "CP 90°" sat over "CLA" with the CG's and the CP's leader lines rising through both labels,
    and then (its CLA 0.5 mm ahead of its CP 90° at 1:20) the CLA's leader through the CP 90° symbol. No two
    labels (text or symbol) intersect, and no leader line passes through another station's label or symbol
    (page 1 or 2, and the forum picture)."""
    from matplotlib.path import Path as Polyline

    from windtunnel.present.report_png import forum_figure
    a = windtunnel.analyze(windtunnel.load(design, **options))
    figures = report.build(a, paper)
    view = next(f for f in figures[:3] if any("CLA " in t.get_text() for ax in f.axes for t in ax.texts))
    for fig in (view, forum_figure(a)):
        boxes, leaders = _side_view_labels(fig)
        assert len(boxes) >= 2 and len(leaders) == len(boxes)
        for i, (name, parts) in enumerate(boxes):
            for other, parts2 in boxes[:i]:
                assert not any(b.overlaps(b2) for b in parts for b2 in parts2), (name, other)
            for owner, points in leaders:
                if owner == name:
                    continue
                for b in parts:   # shrunk by half a pixel each side: a leader may graze an edge, not cross
                    inside = b.padded(-0.5)
                    assert not Polyline(points).intersects_bbox(inside, filled=False), (name, "crossed by", owner)


@pytest.mark.parametrize("options, label", [
    ({}, "assumed: not weighed, no material given"),
    ({"material": "PETG"}, "computed from the mesh's volume and density"),
    ({"wall": "1.2 mm", "infill": 15}, "computed from the mesh's volume and density"),
    ({"mass": "40 g"}, "given with --mass (weighed)")])
def test_a_meshs_mass_is_labelled_by_where_it_came_from(options, label):
    """The report's components table called a mesh's mass "given mass" however it was found: computed from its
    volume and --material, or only assumed as solid PLA. Each is now said as it came, as Rocket.mass_assumed
    decides it; "given" only when --mass gave it."""
    rocket = windtunnel.load(EXAMPLES.parent / "meshes" / "alpha.stl", **options)
    assert rocket.mass_assumed is label.startswith("assumed")
    figures = report.build(windtunnel.analyze(rocket))
    words = " ".join(" ".join(t.get_text() for f in figures for t in f.texts).split())
    assert f"{rocket.masses[0].name} mass {label}" in words
    assert ("given mass" in words) is False
    assert ("Masses given rather than computed: mesh" in words) is ("mass" in options)


def test_an_ork_parts_computed_mass_is_not_called_given():
    """An OpenRocket file's centering ring, inner tube, shoulder, shock cord and parachute have masses computed
    from their materials (OpenRocket's component formulas); only its mass component (the wadding) is given."""
    from windtunnel.present.report_components import mass_sources
    said = mass_sources(windtunnel.load(Path(__file__).parent / "data" / "ork" / "a-simple-model-rocket.ork"))
    given = sorted(name for name, how in said.items() if how == "given mass")
    assert given == ["Wadding"], said
    for name in ("Centering ring", "Inner Tube", "Nose cone shoulder", "Shock cord", "Parachute"):
        assert said[name] == "computed from its material and size", (name, said)


def test_a_staged_report_says_whose_burn_it_follows_and_what_of_the_wind_it_covers(run_cli, tmp_path):
    """A tester read the two-stage report's "Through the burn" (the stack's first motor's alone) as the whole
    flight's, and its "does not cover … the flight beyond the launch rail" beside page 1's apogee and recovery."""
    pdf = tmp_path / "ts.pdf"
    code, out, err = run_cli("report", EXAMPLES / "two_stage.toml", "-o", pdf)
    assert code == 0, err
    text = " ".join(" ".join(page_texts(pdf)).split())
    assert "Through the first burn (the whole stack)" in text
    assert "the flight beyond the launch rail" not in text
    assert "Wind and weathercocking: the flights here are in still air; report --wind" in text
    code, out, err = run_cli("report", EXAMPLES / "alpha.toml", "--wind", "4 m/s", "-o", pdf)
    assert code == 0, err
    text = " ".join(" ".join(page_texts(pdf)).split())
    assert "Through the burn " in text and "first burn" not in text
    assert "Gusts and winds other than the one flown here" in text


def test_a_stacks_parts_are_named_with_their_stage(run_cli):
    """The two-stage example's components read "body", "body", "3 trapezoidal fins" twice: which stage's was not said
    (in analyze's table, its JSON and the report's)."""
    code, out, err = run_cli("analyze", EXAMPLES / "two_stage.toml", "--json")
    assert code == 0, err
    names = [c["name"] for c in json.loads(out)["components"]]
    assert {"body (sustainer)", "body (booster)", "3 trapezoidal fins (sustainer)",
            "3 trapezoidal fins (booster)", "motor C6 (sustainer)", "motor C6 (booster)"} <= set(names), names
    code, out, err = run_cli("analyze", EXAMPLES / "two_stage.toml")
    assert "  3 trapezoidal fins (sustainer) " in out   # whole, not cut to the column
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--json")
    assert "body" in [c["name"] for c in json.loads(out)["components"]]   # one stage: as its file names it


def test_an_ork_stacks_parts_are_named_with_their_stage(run_cli):
    """OpenRocket's two-stage file listed "Trapezoidal Fin Set" twice, "Bulkhead" ten times, no stage said; a part
    whose name says its stage ("Booster airframe") is left as it is, and a stage flown alone names none."""
    ork = Path(__file__).resolve().parent / "data" / "ork" / "two-stage-high-power-rocket.ork"
    code, out, err = run_cli("analyze", ork, "--json")
    assert code == 0, err
    names = [c["name"] for c in json.loads(out)["components"]]
    assert names.count("Trapezoidal Fin Set (Sustainer)") == 1 and names.count("Trapezoidal Fin Set (Booster)") == 1
    assert "Booster airframe" in names and "Nose Cone (Sustainer)" in names and "Trapezoidal Fin Set" not in names
    code, out, err = run_cli("analyze", ork, "--stage", "1", "--json")
    assert code == 0, err
    assert "Trapezoidal Fin Set" in [c["name"] for c in json.loads(out)["components"]]


def test_a_stacks_max_mach_margin_says_it_is_the_first_burns(run_cli):
    """The OpenRocket two-stage file's page 1: "Margin at max Mach and max q (Mach 0.20, 1.43 s) … 67 m/s" beside
    "max 158 m/s (Mach 0.46)": the first is the stack's, on its booster, and did not say so."""
    code, out, err = run_cli("analyze", EXAMPLES / "two_stage.toml", "--json")
    assert code == 0, err
    doc = json.loads(out)
    check = next(c for c in doc["checks"] if c["name"] == "margin_max_mach")
    assert "max Mach and max q of the first burn, the whole stack (Mach" in check["message"]
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--json")
    assert "whole stack" not in next(c for c in json.loads(out)["checks"] if c["name"] == "margin_max_mach")["message"]


@pytest.mark.parametrize("name", ["Team Falcon Alpha III (final build v2), Mrs Smith 7B", "Supercalifragilistic " * 8])
def test_the_forum_pictures_name_stays_on_its_line(tmp_path, name):
    """A 52-character name ran over the CG's label, a longer one past the motor's and off the picture (rso)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from windtunnel.present.report_png import forum_figure
    path = tmp_path / "named.toml"
    path.write_text((EXAMPLES / "alpha.toml").read_text("utf-8").replace('name = "Alpha-like"', f'name = "{name}"'),
                    "utf-8")
    fig = forum_figure(windtunnel.analyze(windtunnel.load(path)))
    FigureCanvasAgg(fig).draw()
    renderer = fig.canvas.get_renderer()
    shown = next(t for t in fig.texts if t.get_text().startswith(name[:12]))
    motor = next(t for t in fig.texts if t.get_text() == "Estes C6")
    box, side = shown.get_window_extent(renderer), fig.axes[0].get_window_extent(renderer)
    assert box.x1 < motor.get_window_extent(renderer).x0 and box.y0 > side.y1
    assert shown.get_text() == name or (len(name) > 60 and shown.get_text().endswith("…"))
