"""What three users trying main on a fresh clone stumbled on (a hobbyist with a CAD mesh, a teacher, a range
safety officer reading the report): each test fails on the code they tried."""
from __future__ import annotations

import json

import pytest
from pypdf import PdfReader

import windtunnel
from conftest import ROOT

MESH = ROOT / "meshes" / "alpha.stl"          # a bare mesh: its build, so its CG, only assumed
CENTURI = ROOT / "tests" / "data" / "ork" / "third-party" / "centuri-arrow-300.ork"


def test_a_bare_mesh_shows_no_pitch_inertia_about_a_cg_it_does_not_know(run_cli):
    """The CG row said "not known", and the line under it gave the pitch inertia "about the CG" (the solid-PLA
    one) as a number; --json kept it too. Given how it is built, the line comes back."""
    code, out, err = run_cli("analyze", MESH)
    assert code == 0, err
    assert "not known" in out and "pitch inertia" not in out
    code, out, err = run_cli("analyze", MESH, "--json")
    doc = json.loads(out)
    assert doc["launch"]["inertia"] is None and "launch.inertia" in doc["not_assessed"]
    assert doc["burnout"]["inertia"] is None
    code, out, err = run_cli("analyze", MESH, "--material", "PLA")
    assert code == 0 and "pitch inertia about the CG" in out, err


def test_the_no_motor_warning_names_the_option_that_leads_to_a_verdict(run_cli):
    """A mesh without a motor was told only of "a [motor] table in --with extras.toml"; analyze takes --motor,
    and following the advice the warning gives reaches a verdict."""
    code, out, err = run_cli("analyze", MESH, "--material", "PLA", "--json")
    doc = json.loads(out)
    advice = [w for w in doc["warnings"] if w.startswith("no motor in the design")]
    assert advice and "--motor C6-5" in advice[0], doc["warnings"]
    motor_check = next(c for c in doc["checks"] if c["name"] == "motor")
    assert "--motor C6-5" in motor_check["message"]
    code, out, err = run_cli("analyze", MESH, "--material", "PLA", "--motor", "C6-5", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["verdict"] != "incomplete" and doc["launch"]["margin_cal"] is not None
    assert not any(w.startswith("no motor in the design") for w in doc["warnings"])


def test_the_report_groups_alike_fin_sets_on_its_first_page():
    """The Centuri Arrow 300 .ork holds eight sets of one fin each: page 1 read "1 fins (trapezoidal)" eight
    times over four lines; each set is in the model, and the line says how many."""
    from windtunnel.present.report_summary import _flight_facts

    a = windtunnel.analyze(windtunnel.load(CENTURI))
    line = _flight_facts(a)[0]
    kinds = [f.kind for f in a.rocket.fins]
    assert len(kinds) == 8 and set(kinds) == {"trapezoidal"} and {f.count for f in a.rocket.fins} == {1}
    assert "8 sets of 1 fin (trapezoidal)" in line and "1 fins" not in line, line


def test_the_report_warnings_section_does_not_contradict_page_one(run_cli, tmp_path):
    """supersonic.toml: page 1 says "3 warnings, the first: Overstable at max Mach …" (checks that warn: the margin
    at max Mach above 3 cal, the crosswind, and fin flutter past Mach 0.8); the method page's Warnings heading said
    a bare "None."; it now says where the warnings are."""
    out = tmp_path / "r.pdf"
    code, _, err = run_cli("report", ROOT / "examples" / "supersonic.toml", "-o", out)
    assert code == 0, err
    pages = [p.extract_text() for p in PdfReader(out).pages]
    assert "3 warnings, the first" in pages[0]
    text = " ".join(" ".join(pages).split())
    assert "Warnings None." not in text
    assert "None on the model and its inputs (3 checks warn: see Checks on page 1)." in text


def test_a_report_table_cell_of_capitals_and_digits_wraps_inside_its_column():
    """The component "Pod Set: 18mm MMT, ST-730" (centuri-arrow-300.ork) ran into the kind column: the wrap
    counted an average letter's width, and capitals and digits are wider. Each wrapped line, measured by
    matplotlib's Agg renderer as it would draw it, now fits the column (7.5 pt, 21 % of the A4 text width)."""
    from matplotlib.backends.backend_agg import RendererAgg
    from matplotlib.font_manager import FontProperties

    from windtunnel.present.report_layout import PT, Pages

    renderer = RendererAgg(100, 100, 720.0)       # 720 dpi (little hinting, as the PDF has none): 10 px a point
    prop = FontProperties(family="DejaVu Sans", size=7.5)
    width = 0.21 * (210.0 - 2 * 16.0) - 1.5          # the cell's width less its padding, mm
    for text in ("Pod Set: 18mm MMT, ST-730", "MMT BT-80 ST-20 HTC-7BP 38MM", "Nose Cone, PNC-89 shoulder"):
        lines = Pages.wrap(text, width, 7.5)
        assert " ".join(lines) == text
        for line in lines:
            drawn = renderer.get_text_width_height_descent(line, prop, ismath=False)[0] / 10.0 * PT
            assert drawn <= width, (text, line, drawn, width)


def test_a_spent_stage_named_for_another_number_is_called_by_its_own(run_cli):
    """centuri-arrow-300.ork names its booster "Stage 1"; numbered from the top it is stage 3, and the report's
    check "Stage 3 spent" said "The spent Stage 1 has no recovery device": two stages to the officer. The
    check names its number and the design's name; a name that is its number ("Stage 2") stays as it is."""
    code, out, err = run_cli("analyze", CENTURI, "--json")
    assert code == 0, err
    checks = {c["name"]: c["message"] for c in json.loads(out)["checks"]}
    assert checks["spent_stage_3"].startswith("The spent stage 3 (named 'Stage 1' in the design) "), checks
    assert checks["spent_stage_2"].startswith("The spent Stage 2 "), checks


def test_the_pivot_table_says_a_bare_mesh_s_cg_is_assumed_as_its_plot_does(run_cli):
    """pivot of a bare mesh: its plot's legend read "CG (assumed: as solid PLA)", its table gave the same
    CG plain ("CG (launch)", a length), as if measured. A design's CG stays plain."""
    code, out, err = run_cli("pivot", MESH)
    assert code == 0, err
    row = next(line for line in out.splitlines() if "CG without a motor" in line)   # (a mesh has no motor)
    assert row.endswith("(assumed: as solid PLA)"), row
    code, out, err = run_cli("pivot", ROOT / "examples" / "alpha.toml")
    row = next(line for line in out.splitlines() if "CG (launch)" in line)
    assert row.endswith(" mm"), row


def test_the_help_says_what_unit_a_bare_mass_or_wall_is_in(run_cli):
    """`--mass 12` was read as 12 g and `--wall 1.2` as 1.2 mm without a word in the help (whose examples all
    carry a unit); the help now says so, and the mesh load reads them so."""
    code, out, err = run_cli("analyze", "--help")
    text = " ".join(out.split())
    assert "(a bare number is in grams;" in text and '"1.2 mm" (a bare number is in mm)' in text
    code, out, err = run_cli("analyze", MESH, "--mass", "12", "--json")
    assert code == 0, err
    assert json.loads(out)["launch"]["mass"] == 0.012


def test_the_demo_legend_says_a_bare_mesh_s_cg_is_assumed(run_cli, tmp_path, monkeypatch):
    """demo of a bare mesh drew its solid-PLA CG as a plain "CG" (the pivot plot's legend says "assumed");
    the animation's legend now says it too, and a design's stays "CG"."""
    from matplotlib.figure import Figure

    labels: list[str] = []
    legend = Figure.legend

    def spy(self, *args, handles=None, **kwargs):
        labels.extend(h.get_label() for h in handles or ())
        return legend(self, *args, handles=handles, **kwargs)

    monkeypatch.setattr(Figure, "legend", spy)
    for design in (MESH, ROOT / "examples" / "alpha.toml"):
        code, _, err = run_cli("demo", design, "-o", tmp_path / "d.gif", "--duration", "0.2", "--fps", "5")
        assert code == 0, err
    assert "CG without a motor (assumed: as solid PLA)" in labels and "CG" in labels, labels


def test_a_bare_mesh_s_mass_is_not_assessed_unless_weighed(run_cli):
    """dom_rocket_seated.stl as solid PLA weighs 380.6 g (it flew at 143 g): the launch row showed that mass as
    the rocket's, and the safety code classed a bare jorvik mesh high power (NFPA 1127) by its 5.7 kg of solid
    PLA. Bare, solid PLA and a thin shell weigh apart, so the mass is not assessed; weighed (--mass), it is."""
    code, out, err = run_cli("analyze", MESH, "--json")
    doc = json.loads(out)
    assert doc["launch"]["mass"] is None and "launch.mass" in doc["not_assessed"]
    # (no motor: its one state is named so, not launch and burnout)
    launch = next(line for line in run_cli("analyze", MESH)[1].splitlines()
                  if line.strip().startswith("without a motor "))
    assert launch.split()[3:5] == ["not", "assessed"], launch
    code, out, err = run_cli("analyze", MESH, "--mass", "40 g", "--json")
    assert json.loads(out)["launch"]["mass"] == 0.04 and json.loads(out)["launch"]["cg"] is None
    code, out, err = run_cli("analyze", MESH, "--material", "PLA", "--json")
    assert json.loads(out)["launch"]["mass"] > 0 and json.loads(out)["launch"]["cg"] > 0


def test_a_mesh_whose_mass_is_only_assumed_is_not_flown(run_cli):
    """A bare mesh with a motor was flown at its solid-PLA weight (meshes/alpha.stl: several times a printed or
    cardboard Alpha's), its rail exit and thrust-to-weight shown as the rocket's while its mass read "not
    assessed". Now nothing is flown until the mass is given; weighed, it flies."""
    mesh = MESH
    code, out, err = run_cli("analyze", mesh, "--motor", "C6-5", "--json")
    assert code == 0, err
    doc = json.loads(out)
    motor = next(c for c in doc["checks"] if c["name"] == "motor")
    assert motor["value_text"] == "not flown" and "only assumed" in motor["message"]
    assert "rail_exit" not in doc and not any(c["name"] == "rail_exit_speed" for c in doc["checks"])
    code, _, err = run_cli("fly", mesh, "--motor", "C6-5")
    assert code == 2 and "only assumed" in err and "--mass" in err and len(err.strip().splitlines()) == 1
    with_mass = ("--motor", "C6-5", "--mass", "30 g")
    code, out, err = run_cli("analyze", mesh, *with_mass, "--json")
    assert code == 0 and json.loads(out)["rail_exit"]["speed"] > 0, err
    assert run_cli("fly", mesh, *with_mass)[0] == 0
    from dataclasses import replace
    from windtunnel.inputs.motors import find
    from windtunnel.model import MotorMount
    rocket = windtunnel.load(mesh)
    flown = replace(rocket, motor=MotorMount(find("C6-5", "Estes")[0], rocket.length, delay=5.0))
    with pytest.raises(ValueError, match="only assumed"):   # the API refuses it in the command's words
        windtunnel.fly(flown)
