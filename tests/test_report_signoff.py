"""Every report an RSO may sign: the sign-off block is always there, and page 1 never contradicts itself."""
import json
from pathlib import Path

import pypdf
import pytest

from conftest import EXAMPLES
from windtunnel.cli import main

ORK = sorted((Path(__file__).parent / "data" / "ork").glob("*.ork"))
DESIGNS = sorted(EXAMPLES.glob("*.toml")) + ORK


def analyze_json(capsys, design) -> dict:
    capsys.readouterr()
    main(["analyze", str(design), "--json"])
    return json.loads(capsys.readouterr().out)


def summary_pdf(design: Path, paper: str, out: Path) -> list[str]:
    """Page 1 (and its continuation) exactly as ``windtunnel report`` lays it out, written as a PDF and read
    back as text; the other pages are left out to keep the test quick."""
    import matplotlib as mpl
    from matplotlib.backends.backend_pdf import PdfPages

    import windtunnel
    from windtunnel.judging.analysis import run
    from windtunnel.present import report
    from windtunnel.present.report_summary import summary_page

    # a mesh as one solid material (its build declared): the full page of a rocket with a verdict
    options = {"material": "PLA"} if design.suffix == ".stl" else {}
    a = run(windtunnel.load(design, **options), design=design)   # (an .ork's saved wind judged too, as report's)
    with mpl.rc_context(report.STYLE):
        pages = report.Pages(paper, a.rocket.name)
        summary_page(pages, a, report.Context(sources=(design,)), report.report_time())
        pages.finish("test")
        with PdfPages(out) as pdf:
            for fig in pages.figures:
                pdf.savefig(fig)
    return [p.extract_text() for p in pypdf.PdfReader(out).pages]


@pytest.mark.parametrize("paper", ["a4", "letter"])
@pytest.mark.parametrize("design", DESIGNS, ids=lambda p: p.stem)
def test_sign_off_block_and_no_contradictions(tmp_path, capsys, design, paper):
    data = analyze_json(capsys, design)
    texts = summary_pdf(design, paper, tmp_path / "r.pdf")
    summary = [t for t in texts if "Stability report · Summary" in t]     # page 1 and its continuation
    assert summary == texts
    joined = " ".join(" ".join(summary).split())
    # The sign-off block, whole, on page 1 or the page after it.
    for words in ("Range safety check (fill in by hand)", "Measured CG, ready to fly with motor",
                  "Swing test or other check", "Checked by", "date"):
        assert words in joined, (words, paper)
    page1 = " ".join(texts[0].split())
    verdict, ready = data["verdict"].upper(), data["ready"].upper()
    banner = verdict if ready == verdict else f"{verdict} · {ready}"
    assert banner in page1
    # No statement that disagrees with the banner.
    assert "FAILS" not in page1 and "(ok)" not in page1
    others = {"GO", "NO-GO", "INCOMPLETE"} - {ready}
    assert not any(f"· {o}" in page1 for o in others)
    statuses = {c["status"] for c in data["checks"]}
    assert (ready == "GO") == ("fail" not in statuses and not data["incomplete"] and data["motor"] is not None)
    if data["incomplete"]:   # no margin verdict, no margin in the states table
        assert "not assessed" in page1
        assert not any(w in page1.split() for w in ("STABLE", "UNSTABLE", "MARGINAL", "OVERSTABLE"))
    else:
        assert f"{data['launch']['margin_cal']:.2f} cal" in page1
    if data["envelope"] and data["envelope"]["max_crosswind"] is not None:
        assert f"max {data['envelope']['max_crosswind']:.1f}" in page1     # the envelope plot's scale


def test_unstable_example_report_is_no_go(tmp_path):
    out = tmp_path / "u.pdf"
    main(["report", str(EXAMPLES / "unstable.toml"), "-o", str(out), "--paper", "letter"])
    texts = [p.extract_text() for p in pypdf.PdfReader(out).pages]
    assert "UNSTABLE · NO-GO" in texts[0]
    assert "Range safety check (fill in by hand)" in " ".join(texts[:2])     # the whole report has it too


REALMESH = Path("/work/shared/reference/realmesh")
SIGN_OFF = "Range safety check (fill in by hand)"


def _without_motor(tmp_path) -> Path:
    """examples/alpha.toml with its [motor] table left out (the parts as built, before a motor is chosen)."""
    text = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")
    start, end = text.index("[motor]"), text.index("[recovery]")
    path = tmp_path / "alpha_no_motor.toml"
    path.write_text(text[:start] + text[end:], encoding="utf-8")
    return path


@pytest.mark.parametrize("paper", ["a4", "letter"])
@pytest.mark.parametrize("design", ["no-motor", "dom_rocket_seated.stl", "epr1_sestava.stl", "rt_demo.stl"])
def test_a_report_without_a_motor_has_its_sign_off_on_page_1(tmp_path, design, paper):
    """A design without a motor says less on page 1 (one state, fewer checks): the side view moves to the
    Components page rather than push the sign-off onto a page of its own (it did, on A4). rt_demo.stl's side
    view was sized without the sign-off's one line for remarks: 2 mm short, the block went alone to page 2."""
    if design == "no-motor":
        path = _without_motor(tmp_path)
    else:
        path = REALMESH / design
        if not path.is_file():
            pytest.skip(f"no {path}")
    texts = summary_pdf(path, paper, tmp_path / "r.pdf")
    assert len(texts) == 1 and SIGN_OFF in texts[0], texts[1:]
    assert "without a motor" in texts[0]


@pytest.mark.parametrize("design", ["dom_rocket_seated.stl", "epr1_sestava.stl"])
def test_a_sign_off_with_no_motor_in_the_design_claims_none(tmp_path, design):
    """A mesh with --cg "300 mm", --mass "143 g" and no motor: its sign-off row read "Measured CG, ready to fly with
    motor" beside "given 300.0 mm (--cg)" (the worksheet and analyze stopped saying so, 943ecb3d). It now reads
    "Measured CG (no motor in the design)"; with a motor, as before."""
    path = REALMESH / design
    if not path.is_file():
        pytest.skip(f"no {path}")
    out = tmp_path / "r.pdf"
    for motor, words in (((), "Measured CG (no motor in the design)"),
                         (("--motor", "C6-5"), "Measured CG, ready to fly with motor")):
        main(["report", str(path), "--cg", "300 mm", "--mass", "143 g", *motor, "-o", str(out)])
        signed = " ".join(pypdf.PdfReader(out).pages[int("sign-off) on page 2" in page1(out))].extract_text().split())
        assert words in signed and ("with motor" in signed) == bool(motor), signed


def page1(out) -> str:
    return " ".join(pypdf.PdfReader(out).pages[0].extract_text().split())


def test_a_sign_off_on_its_own_page_names_what_it_signs():
    """When page 1 is full: page 1 says where the sign-off went, and its page names the rocket, the report's
    time and the source (a loose page must not be signable for another rocket)."""
    import matplotlib as mpl

    import windtunnel
    from windtunnel.judging.analysis import run
    from windtunnel.present import report
    from windtunnel.present.report_summary import sign_off

    a = run(windtunnel.load(EXAMPLES / "alpha.toml"))
    with mpl.rc_context(report.STYLE):
        pages = report.Pages("a4", a.rocket.name)
        pages.new_page("Summary", heading=False)
        pages.y = pages.bottom - 12.0                 # a full page 1
        sign_off(pages, a, "Alpha-like, report of 2026-01-01 10:00 UTC, alpha.toml")
    page1, page2 = ([t.get_text() for t in fig.texts] for fig in pages.figures)
    assert "Range safety check (sign-off) on page 2." in page1 and SIGN_OFF not in page1
    assert "For Alpha-like, report of 2026-01-01 10:00 UTC, alpha.toml." in page2 and SIGN_OFF in page2
    # and what it signs: the verdict and go / no-go, with its reason, as page 1's banner (it had the hashes only)
    assert "STABLE · GO" in page2 and a.reason.split(",")[0] in " ".join(page2)


def test_the_sign_off_names_what_the_verdict_was_judged_by(tmp_path):
    """Two reports of one file, NO-GO and (with --min-margin 0 --wind-limit "2 m/s") GO, signed the same files, and
    a bundled --motor was named nowhere in the sign-off (the rso tester)."""
    design = tmp_path / "short_fins.toml"
    design.write_text((EXAMPLES / "alpha.toml").read_text("utf-8").replace("span = 50 ", "span = 21.5 "), "utf-8")

    def signed(*options: str) -> str:
        out = tmp_path / "r.pdf"
        main(["report", str(design), "-o", str(out), *options])
        text = " ".join(" ".join(p.extract_text() for p in pypdf.PdfReader(out).pages[:2]).split())
        start = text.index("For short fins" if "For short fins" in text else "For Alpha-like")
        return text[start:text.index("Measured CG, ready to fly", start)]
    strict, lenient = signed(), signed("--min-margin", "0", "--wind-limit", "2 m/s", "--motor", "B6-4")
    assert "(bundled)" not in strict and "required" not in strict   # (its motor file is named with its digest)
    assert "; Estes B6-4 (bundled), ≥ 0 cal required, 2 m/s wind limit" in lenient, lenient   # (SCR's B6 too)


def test_the_sign_off_names_every_setting_the_verdict_was_judged_by():
    """--max-margin (OVERSTABLE or STABLE), --mach, the site's air and the day's wind (its margin_in_wind and flight
    path checks) were named nowhere; a design's `rail_length = "8 ft"` in an inch file was signed as "2.44 m rail":
    the rail is in the file's unit."""
    import windtunnel
    from windtunnel.judging.analysis import run
    from windtunnel.present.report_summary import _judged_by

    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    assert _judged_by(run(rocket, design=EXAMPLES / "alpha.toml")) == ""   # analyze's defaults: nothing to say
    judged = _judged_by(run(rocket, design=EXAMPLES / "alpha.toml", max_margin=4.0, mach=0.5, flight_wind_text="4 m/s",
                            site_text="1190 m", temperature=30, rail_text="8 ft"))
    assert judged.endswith("overstable above 4 cal, CP at Mach 0.5, 8 ft = 2438.4 mm rail, site 1190 m, 30 °C, "
                           "flown in 4.0 m/s of wind"), judged


def test_the_sign_off_names_the_maker_of_a_motor_several_makers_sell(write_design):
    """The EP-R1 .ork flies a Klima C6-3 (9.99 N·s); its sign-off said "C6-3 (bundled)", and `--motor C6-3` is
    Estes' (8.82 N·s): the catalogue has six makers' C6s. A designation of one maker's stays as sold."""
    import windtunnel
    from windtunnel.inputs.motors import of_base
    from windtunnel.present.report_summary import _bundled_words
    alpha = (EXAMPLES / "alpha.toml").read_text("utf-8")

    def signed(motor: str) -> str:
        text = alpha.replace('file = "Estes_C6.eng"', f'designation = "{motor}"')
        return _bundled_words(windtunnel.load(write_design(text)).motor)
    assert len({m.manufacturer for m in of_base("C6")}) > 1 and len({m.manufacturer for m in of_base("D12")}) == 1
    assert signed("Klima C6-3") == "Klima C6-3 (bundled)"
    assert signed("C6-3") == "Estes C6-3 (bundled)"
    assert signed("D12-5") == "D12-5 (bundled)"
