"""Tester "edge"'s findings: hostile and careless inputs answered wrongly or with a traceback."""
from __future__ import annotations

import pytest

from conftest import EXAMPLES, ROOT

from windtunnel import load

ORK = ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"


def _finless(tmp_path):
    text = (EXAMPLES / "alpha.toml").read_text()
    design = tmp_path / "finless.toml"
    design.write_text(text[:text.index("[[fins]]")] + text[text.index("[[mass]]"):])
    return design


def test_a_rocket_with_no_fins_is_unstable_not_a_crash(run_cli, tmp_path):
    """A nose and body alone (a teacher's "what happens without fins") exited 3 with a traceback in every command:
    Rocket.lowest_point gave max() one number. It stands on its body's aft end, and reads UNSTABLE, NO-GO."""
    design = _finless(tmp_path)
    rocket = load(design)
    assert not rocket.fins and rocket.lowest_point == rocket.length
    code, out, err = run_cli("analyze", design)
    assert code == 0 and "UNSTABLE" in out and "ready: NO-GO" in out, err
    code, out, err = run_cli("fly", design)
    assert code == 0 and "UNSTABLE at rail exit" in out, err


def test_a_rocket_with_no_fins_names_no_fin_roll(run_cli, tmp_path):
    """The finless rocket's centre of lateral area was "at roll 0°", its report's "taken at the roll angle that puts
    it furthest forward (0°)" and "fin C_N90 … at a roll of 0°": a body of revolution has no roll to name."""
    from pypdf import PdfReader
    design = _finless(tmp_path)
    code, out, err = run_cli("analyze", design)
    assert code == 0 and "centre of lateral area" in out and "roll" not in out, out
    code, _, err = run_cli("report", design, "-o", tmp_path / "r.pdf")
    assert code == 0, err
    text = " ".join(p.extract_text() for p in PdfReader(tmp_path / "r.pdf").pages).replace("\n", " ")
    for said in ("at a roll of", "roll angle that puts it furthest forward", "fin C_N90"):
        assert said not in text, said
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml")   # with fins, the roll it is taken at
    assert "at roll 0°" in out


@pytest.mark.parametrize("command", ["sweep", "dispersion"])
def test_a_study_of_a_rocket_with_no_fins_gives_its_rows(run_cli, tmp_path, command):
    design = _finless(tmp_path)
    args = ("--vary", "mass[0].mass=5 g:10 g:2") if command == "sweep" else ("-n", "3")
    code, out, err = run_cli(command, design, *args, "-o", tmp_path / "out.csv")
    assert code == 0, err
    assert "internal error" not in out + err


# --- a design's pods: where they stand against the body (pod_place.py, the rule of every input's pods) ---------

POD = """
[[pod]]
count = 2
offset = {offset}
position = 200
[[pod.component]]
kind = "body"
length = 70
diameter = 10
thickness = 0.5
material = "cardboard"
[[pod.fins]]
count = 3
root_chord = 30
tip_chord = 15
span = 15
thickness = 1.5
material = "balsa"
"""


def _alpha(tmp_path, extra: str = "", replace: tuple[str, str] | None = None, name: str = "design.toml"):
    text = (EXAMPLES / "alpha.toml").read_text()
    if replace is not None:
        assert replace[0] in text
        text = text.replace(*replace, 1)
    design = tmp_path / name
    design.write_text(text.replace('file = "Estes_C6.eng"', 'designation = "C6-5"') + extra)
    return design


@pytest.mark.parametrize("offset", [0, 3])
def test_pods_with_their_fins_inside_the_body_are_incomplete(tmp_path, offset):
    """Two 10 mm pods with 15 mm fins at offset 0 or 3 mm, inside the 24 mm tube: "STABLE 1.69 cal, GO", the buried
    fins counted as lifting. Their fins' roots lie inside the body: no margin is judged, the offset that stands them
    beside it (17 mm) said."""
    from windtunnel import analyze
    rocket = load(_alpha(tmp_path, POD.format(offset=offset)))
    assert any("fins '" in r and "roots inside the body" in r and "17 mm off its axis" in r for r in rocket.incomplete)
    assert len(rocket.incomplete) == 1   # (their tube inside the body lifts nothing, there or beside it)
    assert analyze(rocket).verdict == "incomplete"


def test_pods_beside_the_body_are_read_as_they_are(tmp_path):
    """Offset 17 mm: the pods touch the body, their fins in the air: a rocket, and a margin (not refused)."""
    from windtunnel import analyze
    rocket = load(_alpha(tmp_path, POD.format(offset=17)))
    assert not rocket.incomplete
    assert analyze(rocket).verdict == "stable"


def test_a_pod_3_metres_out_in_a_design_file_is_incomplete(tmp_path):
    """offset = 3000 in a millimetre file read the same GO as 17: more than 5 body diameters out, as an .ork's pod
    there, no verdict is given."""
    rocket = load(_alpha(tmp_path, POD.format(offset=3000)))
    assert rocket.incomplete == ("pod: its pods' axes stand 3000 mm from the rocket's axis, 125 body diameters out "
                                 "(24 mm), so far from the body that the rocket is no longer one airframe (is the "
                                 "offset in another unit?)",)


def test_a_pod_just_past_5_body_diameters_is_not_said_at_5(tmp_path):
    """recheck13: "5 body diameters out" was said of 5.04 and 5.15 diameters, the limit it is past (sided.py)."""
    assert "5.04 body diameters out (24 mm)" in load(_alpha(tmp_path, POD.format(offset=121))).incomplete[0]
    assert "5.2 body diameters out" in load(_alpha(tmp_path, POD.format(offset=123.6))).incomplete[0]


def test_a_pod_with_a_nose_inside_the_body_is_incomplete(tmp_path):
    """v_pod_offset0: a pod of a nose and a tube at offset 0 inside the body still got its nose's lift."""
    pod = POD.format(offset=0).replace('kind = "body"\nlength = 70', 'kind = "nose"\nlength = 20\ndiameter = 10\n'
                                       'material = "polystyrene"\n[[pod.component]]\nkind = "body"\nlength = 50')
    pod = pod[:pod.index("[[pod.fins]]")]
    rocket = load(_alpha(tmp_path, pod))
    assert any("its pod's 'nose' stands inside the body" in r for r in rocket.incomplete), rocket.incomplete


def _pods_rolled(tmp_path, offset=25.0, roll=180, count=2, span=15, pod_roll=90):
    """recheck13's podr.toml: two 10 mm pods 25 mm off the Alpha's axis, their 3 fins of 15 mm rolled 180°, one
    fin of each pointing at the rocket's axis (its root 20 mm from it, its tip 5 mm: 7 mm inside the 12 mm tube)."""
    pod = POD.format(offset=offset).replace("count = 2", f"count = {count}\nroll = {pod_roll}", 1).replace(
        "span = 15", f"span = {span}\nroll = {roll}")
    return load(_alpha(tmp_path, pod))


def test_pod_fins_running_into_the_body_are_incomplete(tmp_path):
    """recheck13: roll = 180 read "STABLE 1.65 cal, GO", as roll 0 did: the rule caught fins whose roots lie in the
    body, not fins whose span runs into it. Now any part of the span inside, past 5% of it, leaves no margin."""
    from windtunnel import analyze
    rocket = _pods_rolled(tmp_path)
    assert rocket.incomplete == (
        "pod: the fins '3 trapezoidal fins' of its pods run into the body (2 of their 6, up to 7 mm of their 15 mm "
        "span inside its 12 mm radius, deeper than a tip glued into it, 2 mm), where no air meets them, yet their "
        "lift would be counted whole (shorten their span, or turn the fins or the pods clear of it)",)
    assert analyze(rocket).verdict == "incomplete"
    assert not _pods_rolled(tmp_path, roll=0).incomplete   # the fins rolled clear of the body: a margin


def test_a_pod_fin_tip_touching_the_body_is_a_warning(tmp_path):
    """A tip 0.5 mm into the body (a pylon fin joining the pod to the body is built so), under 5% of the span: the
    margin is judged, and a body warning says the fin's lift is counted whole."""
    from windtunnel.plausibility import review
    rocket = _pods_rolled(tmp_path, offset=31.5)
    assert not rocket.incomplete
    said = [f for f in review(rocket) if f.name == "body" and "touch the body" in f.message]
    assert said and said[0].status == "warn" and "up to 0.53 mm of their 15 mm span" in said[0].message
    assert not [f for f in review(_pods_rolled(tmp_path, offset=32.5)) if "touch the body" in f.message]


def test_a_pylon_fin_glued_into_the_body_is_a_warning(tmp_path):
    """recheck15's pod.toml: a 9 mm pylon fin across the 8 mm gap from each pod to the body, 1 mm (11 % of its span)
    into the body, was INCOMPLETE by the 5 % rule meant for fins passing through it. Within the body's 0.5 mm wall
    and a glue joint of the fin's 1.5 mm thickness it is a pylon glued in: a warning, the margin judged; 2.5 mm in,
    past that, it runs into the body."""
    from windtunnel import analyze
    from windtunnel.plausibility import review
    rocket = _pods_rolled(tmp_path, span=9)
    assert not rocket.incomplete and analyze(rocket).verdict == "stable"
    said = [f for f in review(rocket) if f.name == "body" and "touch the body" in f.message]
    assert said and said[0].status == "warn" and "up to 0.99 mm of their 9 mm span into it, within its wall and a " \
        "glue joint, 2 mm: a pylon set into it" in said[0].message, said
    deeper = _pods_rolled(tmp_path, span=10.5)
    assert len(deeper.incomplete) == 1 and "up to 2.5 mm of their 10.5 mm span inside" in deeper.incomplete[0]


def test_pod_fins_running_into_a_neighbouring_pod_are_incomplete(tmp_path):
    """Four pods touching the body, one fin of each rolled (135°) at its neighbour, 24 mm away: a 20 mm span runs
    6 mm into it; a 14.5 mm one touches it (a warning); a 14 mm one stands clear."""
    from windtunnel.plausibility import review
    rocket = _pods_rolled(tmp_path, offset=17, roll=135, count=4, span=20, pod_roll=0)
    assert len(rocket.incomplete) == 1 and "run into another of its pods (4 of their 12, up to 6 mm of their 20 mm " \
        "span inside its 5 mm radius, deeper than a tip glued into it" in rocket.incomplete[0]
    touching = _pods_rolled(tmp_path, offset=17, roll=135, count=4, span=14.5, pod_roll=0)
    assert not touching.incomplete and any("touch another of its pods" in f.message for f in review(touching))
    clear = _pods_rolled(tmp_path, offset=17, roll=135, count=4, span=14, pod_roll=0)
    assert not clear.incomplete and not any("touch" in f.message for f in review(clear))


def test_a_design_pod_around_the_body_is_said_to_lift_nothing(tmp_path):
    """A ring around the body (a pod tube wider than the body, on its axis): its lift is no CP's here or in
    OpenRocket's; an .ork's was said, a design file's was not. Now every input's is, as a body check."""
    from windtunnel.plausibility import review
    ring = ('\n[[pod]]\nname = "ring"\ncount = 1\noffset = 0\nposition = 150\n[[pod.component]]\nkind = "body"\n'
            'length = 30\ndiameter = 40\nthickness = 0.5\nmaterial = "cardboard"\n')
    rocket = load(_alpha(tmp_path, ring))
    said = [f for f in review(rocket) if "around the rocket's axis" in f.message]
    assert said and said[0].status == "warn" and said[0].name == "body" and not rocket.incomplete


# --- a motor file's masses against the catalogue's files of that motor ----------------------------------------

def _c6(tmp_path, header: str | None = None, name: str = "my_C6.eng"):
    from windtunnel.inputs.motors import bundled_file
    text = bundled_file("Estes_C6.eng").read_text()
    real = "C6 18 70 0-3-5-7 0.0108 0.0231 ES"
    assert real in text
    path = tmp_path / name
    path.write_text(text if header is None else text.replace(real, header))
    return _alpha(tmp_path, replace=('file = "Estes_C6.eng"', f'file = "{name}"'))


def _mass_check(run_cli, design):
    import json
    code, out, err = run_cli("analyze", design, "--json")
    data = json.loads(out)
    return data["ready"], [c for c in data["checks"] if c["name"] == "motor_curve"]


def test_a_motor_file_with_its_case_mass_as_the_total_is_no_go(run_cli, tmp_path):
    """case_mass.eng: the C6's header with 0.0123 (its empty case) for 0.0231 flew the Alpha GO at 1.72 cal, where
    the real file gives MARGINAL 0.99, NO-GO. 12.3 g is no file of the Estes C6's (22.7–23.1 g), and reading theirs
    moves the CG 0.7 cal: the verdict rests on it."""
    ready, found = _mass_check(run_cli, _c6(tmp_path, "C6 18 70 0-3-5-7 0.0108 0.0123 ES"))
    assert ready == "no-go"
    assert found and found[0]["status"] == "fail" and "12.3 g" in found[0]["message"] and \
        "22.7–23.1 g" in found[0]["message"], found


def test_fly_warns_of_the_motor_files_masses_it_flies(run_cli, tmp_path):
    """fly flew the case-mass file's 12.3 g C6 with no word of it, where analyze says no-go: it warns as analyze
    finds it, in analyze's words."""
    code, out, err = run_cli("fly", _c6(tmp_path, "C6 18 70 0-3-5-7 0.0108 0.0123 ES"))
    assert code == 0, err
    said = [line for line in out.splitlines() if "the bundled files of the Estes C6 give 22.7–23.1 g" in line]
    assert len(said) == 1 and said[0].strip().startswith("warning:") and said[0].endswith("(analyze: no-go)"), out
    code, out, err = run_cli("fly", _c6(tmp_path))   # the real file's masses: nothing said
    assert code == 0 and "the bundled files of" not in out, out


def test_a_motor_file_of_99_percent_propellant_is_no_go(run_cli, tmp_path):
    ready, found = _mass_check(run_cli, _c6(tmp_path, "C6 18 70 0-3-5-7 0.0108 0.0109 ES"))
    assert ready == "no-go" and found[0]["status"] == "fail"
    assert "99% of its mass as propellant" in found[0]["message"], found


def test_a_users_copy_of_the_real_file_passes(run_cli, tmp_path):
    """The same file as the catalogue's, in the user's folder: its masses are the motor's, no finding."""
    ready, found = _mass_check(run_cli, _c6(tmp_path))
    assert not [f for f in found if "mass" in f["message"]], found


@pytest.mark.parametrize("header,status", [("C6 18 70 0-3-5-7 0.0140 0.0231 ES", "warn"),
                                           ("C6 18 70 0-3-5-7 0.0108 0.0260 ES", "fail")])
def test_a_motor_mass_off_warns_or_fails_by_what_it_does_to_the_margin(run_cli, tmp_path, header, status):
    """14 g of propellant for the C6 files' 10.8–12.5 (past their span by more than 10 %): the burnout CG moves about
    0.1 cal with the catalogue's, a warning. A total of 26 g for their 22.7–23.1 moves it 0.23 cal (burnout's 15 g
    case for 12 g, at the tail of a 34 g rocket): more than the method's own uncertainty, no-go."""
    _, found = _mass_check(run_cli, _c6(tmp_path, header))
    assert found and found[0]["status"] == status and "the bundled files of the Estes C6" in found[0]["message"], found


# --- an .ork element given twice: read as OpenRocket reads it, the last, and said -----------------------------

def test_an_ork_element_given_twice_is_read_as_the_last_and_said(tmp_path):
    """dupB.ork: <height>0.06</height><height>0.03</height> in a fin set was read as the first, 60 mm, in silence.
    OpenRocket's loader calls each element's setter at its close (ComponentParameterHandler.closeElement), so the
    fin keeps the later: 30 mm."""
    import xml.etree.ElementTree as ET

    from windtunnel.inputs.ork import container
    root = container.parse(ORK)
    fins = next(root.iter("trapezoidfinset"))
    height = fins.find("height")
    index = list(fins).index(height)
    first, later = ET.Element("height"), ET.Element("height")
    first.text, later.text = "0.06", "0.03"
    fins.remove(height)
    fins.insert(index, later)
    fins.insert(index, first)
    path = tmp_path / "dup.ork"
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    rocket = load(path)
    assert rocket.fins[0].span == pytest.approx(0.03)
    assert any("<height> given 2 times ('0.06', then '0.03'); the last is read" in w for w in rocket.warnings)


# --- a step in the body's diameter: what it does to the margin ------------------------------------------------

@pytest.mark.parametrize("nose,body,words", [(24, 30, "overstated by about 0.21 cal"),
                                             (30, 24, "understated by about")])
def test_a_step_in_the_body_says_what_it_does_to_the_margin(tmp_path, nose, body, words):
    """v_bdiam: a 30 mm body behind the Alpha's 24 mm nose. The step's face lifts (a Barrowman transition of no
    length: CNα = 2·(d2² − d1²)/d_ref²), which neither this CP nor OpenRocket's counts: the tester's hand value 1.13
    cal against the 1.34 shown. Said, with the direction and about how much; the physics left as OpenRocket's."""
    from windtunnel.plausibility import review
    text = (EXAMPLES / "alpha.toml").read_text()
    head, rest = text.split("diameter = 24", 1)
    rest = rest.replace("diameter = 24", f"diameter = {body}", 1)
    design = tmp_path / "step.toml"
    design.write_text(head + f"diameter = {nose}" + rest)
    said = [f for f in review(load(design)) if "with no transition between them" in f.message]
    assert said and words in said[0].message and "model the step as a transition" in said[0].message, said


# --- the pages of a nose cone alone, and a name with control characters ---------------------------------------

def _nose(tmp_path):
    design = tmp_path / "nose.toml"
    design.write_text('name = "nose"\nunits = { length = "mm", mass = "g" }\n[[component]]\nkind = "nose"\n'
                      'shape = "ogive"\nlength = 70\ndiameter = 24\nthickness = 1.5\nmaterial = "polystyrene"\n')
    return design


def _page_text(path, page: int = 0) -> str:
    from pypdf import PdfReader
    return " ".join(PdfReader(path).pages[page].extract_text().split())


def test_a_nose_cone_alone_is_no_rocket_on_page_one(run_cli, tmp_path):
    """The report's page 1 said "side view with the first fin upright" of a rocket with no fins; the worksheet's
    asked "Is your rocket, nose, stable?" with no note that it is a part (only the answers page said so)."""
    report, sheet = tmp_path / "r.pdf", tmp_path / "w.pdf"
    assert run_cli("report", _nose(tmp_path), "-o", report)[0] == 0
    assert run_cli("worksheet", _nose(tmp_path), "-o", sheet)[0] == 0
    text = _page_text(report)
    assert "(side view)" in text and "first fin upright" not in text
    first = _page_text(sheet)
    assert "Is your rocket" not in first and "is not a whole rocket: a nose cone alone" in first


def test_a_control_character_in_the_name_is_escaped_in_the_pdf(run_cli, tmp_path):
    """A name with ESC and BEL was escaped on the terminal but raw in the PDF (matplotlib: "Glyph 27 missing")."""
    import warnings
    design = _alpha(tmp_path, replace=('name = "Alpha-like"', 'name = "Alpha\\u001b[31mRED\\u0007"'))
    for command in ("report", "worksheet"):
        out = tmp_path / f"{command}.pdf"
        with warnings.catch_warnings():
            warnings.simplefilter("error")   # a glyph missing is a UserWarning from matplotlib
            code, _, err = run_cli(command, design, "-o", out)
        assert code == 0, err
        text = _page_text(out)
        assert "Alpha\\x1b[31mRED\\x07" in text and "\x1b" not in text, text[:200]


@pytest.mark.parametrize("point, said", [
    ("-0.1 2", "line 4: motor C6: the time -0.1 s is before ignition: a curve's times start at 0"),
    ("inf 2", "line 4: motor C6: inf s, 2 N is not a finite number (nan or inf)"),
    ("hello world", "line 4: expected a RASP header 'name diameter_mm length_mm delays propellant_kg total_kg maker' "
                    "or a curve point 'time thrust', got 'hello world'")])
def test_a_bad_curve_line_is_named_with_what_is_wrong(run_cli, tmp_path, point, said):
    """A negative first time was "thrust-curve times must increase" (they did), an inf time's error named no line,
    and a line of words inside a curve was "expected a RASP header" alone (tester edge)."""
    eng = tmp_path / "C6.eng"
    eng.write_text(f"C6 18 70 0-3-5-7 0.0108 0.0231 ES\n0.05 3\n0.1 10\n{point}\n1.0 5\n1.8 0\n", "utf-8")
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", eng)
    assert code == 2 and said in err and err.count("\n") == 1, err


@pytest.mark.parametrize("curve, said", [
    ("0.05 3\nten 10\n0.5 4\n1.8 0", "line 3: expected a RASP header"),   # was "(line 1): … at least two points"
    ("ten 10\n0.5 4\n1.8 0", "line 2: expected a RASP header"),           # was "line 1: … has no thrust points"
    ("0.05 3\n0.1 -10\n0.5 4\n1.8 0", "line 3: motor C6 thrust: -10 N is outside")])   # was "(line 1)"
def test_a_bad_early_curve_line_is_named_at_its_own_line(run_cli, tmp_path, curve, said):
    """Words as the curve's first or second point, and a negative thrust, were blamed on the header's line 1
    (tester recheck13)."""
    eng = tmp_path / "C6.eng"
    eng.write_text(f"C6 18 70 0-3-5-7 0.0108 0.0231 ES\n{curve}\n", "utf-8")
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", eng)
    assert code == 2 and said in err and err.count("\n") == 1, err


@pytest.mark.parametrize("typed, meant", [("C6 - 5", "C6-5"), ("D12- 5", "D12-5"), ("c6p", "c6-p")])
def test_a_near_spelling_of_a_designation_is_answered_with_the_motor_meant(run_cli, typed, meant):
    """"C6 - 5" and "c6p" got no "did you mean", though "D12 5" did (tester edge)."""
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", typed)
    assert code == 2 and f"did you mean {meant}?" in err, err


def test_a_design_s_delay_that_is_no_time_says_p_is_taken_too(run_cli, tmp_path):
    """fly's --delay x says "or P for a plugged motor"; a design's delay = "x" said only "not a number with a unit"."""
    design = tmp_path / "d.toml"
    design.write_text((EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"',
                                                                   'file = "Estes_C6.eng"\ndelay = "x"'))
    code, out, err = run_cli("analyze", design)
    assert code == 2 and err.count("\n") == 1 and 'motor.delay' in err and 'or "P" for a plugged motor' in err, err
