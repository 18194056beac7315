"""The classroom worksheet (``windtunnel worksheet``): the cutout at exactly 1:1, answers that agree with ``fly``."""
import dataclasses
import json
import re

import pytest
from pypdf import PdfReader
from pypdf.generic import ContentStream

import windtunnel
from windtunnel.present import worksheet
from windtunnel.present.worksheet_outline import CHECK_FILL, OUTLINE_FILL, OVERLAP

from conftest import EXAMPLES, cli_output

PT = 25.4 / 72       # mm per PDF point
ALPHA_LENGTH = 70 + 200    # mm: examples/alpha.toml's nose and body tube, read off the design file


def filled_paths(page, reader, colour: str) -> list[list[tuple[float, float]]]:
    """The vertices (mm) of every path filled with ``colour`` (#rrggbb) on a PDF page."""
    want = [int(colour[i:i + 2], 16) / 255 for i in (1, 3, 5)]
    fill, current, out = None, [], []
    for operands, op in ContentStream(page.get_contents(), reader).operations:
        op = op.decode() if isinstance(op, bytes) else op
        if op == "rg":
            fill = [float(v) for v in operands]
        elif op == "g":                                   # a grey fill
            fill = [float(operands[0])] * 3
        elif op in ("m", "l"):
            current.append((float(operands[0]) * PT, float(operands[1]) * PT))
        elif op == "c":
            current.append((float(operands[4]) * PT, float(operands[5]) * PT))
        elif op in ("f", "f*", "B", "B*", "b", "b*", "S", "s", "n"):
            if op != "S" and op != "s" and op != "n" and fill and all(abs(a - b) < 2e-3 for a, b in zip(fill, want)):
                out.append(current)
            current = []
    return out


def extent(paths) -> tuple[float, float, float, float]:
    xs = [x for p in paths for x, _ in p]
    ys = [y for p in paths for _, y in p]
    return min(xs), max(xs), min(ys), max(ys)


@pytest.fixture(scope="module")
def alpha_pdf(tmp_path_factory):
    return cli_output(tmp_path_factory, "worksheet", "sheet.pdf")


def test_the_cutout_is_printed_at_exactly_one_to_one(alpha_pdf):
    reader = PdfReader(alpha_pdf)
    sheets = [p for p in reader.pages if filled_paths(p, reader, OUTLINE_FILL)]
    assert len(sheets) == 1                                   # 270 mm fits an A4 landscape sheet
    x0, x1, y0, y1 = extent(filled_paths(sheets[0], reader, OUTLINE_FILL))
    assert x1 - x0 == pytest.approx(ALPHA_LENGTH, abs=0.5)
    # its height at fin roll 0: the first fin straight up reaches 12 + 50 mm above the axis; the other two, at
    # ±120°, reach (12 + 50)·cos 60° below it, plus half their 2 mm thickness seen at sin 60°
    assert y1 - y0 == pytest.approx(62 + 62 * 0.5 + 1.0 * 3 ** 0.5 / 2, abs=0.5)
    bx0, bx1, _, _ = extent(filled_paths(sheets[0], reader, CHECK_FILL))
    assert bx1 - bx0 == pytest.approx(100.0, abs=0.05)
    text = sheets[0].extract_text()
    assert "10 cm check bar" in text and "Scale 1:1" in text


def test_letter_paper_tiles_the_cutout_with_a_shared_strip(tmp_path):
    """On US Letter the 270 mm rocket needs two sheets; their pieces add up to the rocket's length."""
    sheet = worksheet.write(windtunnel.load(EXAMPLES / "alpha.toml"), tmp_path / "letter.pdf", "letter")
    reader = PdfReader(tmp_path / "letter.pdf")
    pieces = [extent(filled_paths(p, reader, OUTLINE_FILL)) for p in reader.pages
              if filled_paths(p, reader, OUTLINE_FILL)]
    assert sheet.sheets == len(pieces) == 2
    assert all(x1 - x0 < 279.4 - 2 * 12 + 1e-6 for x0, x1, _, _ in pieces)      # each fits its sheet
    widths = [x1 - x0 for x0, x1, _, _ in pieces]
    assert sum(widths) - OVERLAP == pytest.approx(ALPHA_LENGTH, abs=0.5)
    assert "⊕" in reader.pages[1].extract_text() or "marks" in reader.pages[1].extract_text()


def test_hand_method_answers_equal_fly(alpha_pdf, run_cli):
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--json")
    assert code == 0, err
    steps = json.loads(out)["hand_method"]["steps"]
    reader = PdfReader(alpha_pdf)
    answers = reader.pages[-1].extract_text()
    assert "Answers" in answers
    for s in steps:
        printed = worksheet.number(s["value"])
        label = re.escape(s["label"])
        match = re.search(label + r"\s+(\S+)\s+" + re.escape(s["unit"]), answers)
        assert match, s["label"]
        assert match.group(1) == printed
        shown = float(printed.replace("−", "-"))
        assert shown == pytest.approx(s["value"], rel=5e-4, abs=1e-9)
    blanks = reader.pages[3].extract_text()              # the exercise page shows the steps without answers
    assert "________" in blanks and worksheet.number(steps[4]["value"]) not in blanks


def test_the_answers_are_the_analysis_numbers(alpha_pdf):
    a = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml"))
    text = PdfReader(alpha_pdf).pages[-1].extract_text()
    assert f"balances {a.lateral.centroid * 1000:.0f} mm" in text
    assert f"ready to fly is {a.launch.cg * 1000:.0f} mm" in text


def test_worksheet_to_dict_has_plain_floats(tmp_path):
    sheet = worksheet.build(windtunnel.load(EXAMPLES / "alpha.toml"))
    data = sheet.to_dict()
    json.dumps(data)
    assert type(data["launch"]["cg"]) is float and all(type(h["value"]) is float for h in data["hand_method"]["steps"])


def test_without_a_motor_the_sheet_says_so(tmp_path):
    rocket = dataclasses.replace(windtunnel.load(EXAMPLES / "alpha.toml"), motor=None)
    sheet = worksheet.write(rocket, tmp_path / "nomotor.pdf")
    assert sheet.hand_method == () and "no motor" in sheet.hand_method_missing
    assert "no motor" in PdfReader(tmp_path / "nomotor.pdf").pages[3].extract_text()
    answers = " ".join(p.extract_text() for p in PdfReader(tmp_path / "nomotor.pdf").pages).replace("\n", " ")
    assert "burnt out" not in answers    # no motor burns in a model without one


def test_a_motor_the_model_cannot_fly_is_named_as_a_sentence(tmp_path):
    """A motor named but not found, a motor naming no designation: the sheet says which, as a sentence (it read
    "The a motor in 'MMT' that names no designation, …")."""
    base = dataclasses.replace(windtunnel.load(EXAMPLES / "alpha.toml"), motor=None)
    for missing in ("a motor in 'MMT' that names no designation",
                    "motor Estes Z9-3 in 'MMT' named but not found in the bundled library"):
        sheet = worksheet.write(dataclasses.replace(base, motors_missing=(missing,)), tmp_path / "m.pdf")
        assert sheet.hand_method_missing.startswith(missing[0].upper() + missing[1:] + ", so there is no hand")


def test_a_staged_rocket_has_no_one_motor_hand_trajectory(tmp_path):
    """The two-stage design's answer key worked the booster's C6-0 alone with the whole stack's mass and its
    parachute opening at burnout (ejection at 103 m, climbing at 111 m/s): the memo's method is for one motor."""
    sheet = worksheet.write(windtunnel.load(EXAMPLES / "two_stage.toml"), tmp_path / "staged.pdf")
    assert sheet.hand_method == () and sheet.hand_method_missing.startswith("The rocket flies staged")
    text = " ".join(p.extract_text() for p in PdfReader(tmp_path / "staged.pdf").pages).replace("\n", " ")
    assert "flies staged" in text and "windtunnel fly flies it staged" in text


@pytest.mark.parametrize("args,field", [(["-o", "x.png"], "-o"), (["--paper", "a3"], "--paper")])
def test_worksheet_bad_input(run_cli, tmp_path, args, field):
    code, out, err = run_cli("worksheet", EXAMPLES / "alpha.toml", *args)
    assert code == 2 and field in err and "Traceback" not in err


CONE_CYLINDER = """name = "Cone cylinder"
units = { length = "mm", mass = "g" }

[[component]]
kind = "nose"
shape = "conical"
length = 80
diameter = 24.8
thickness = 1.2
material = "cardboard"

[[component]]
kind = "body"
length = 300
diameter = 24.8
thickness = 0.6
material = "cardboard"
"""


def page_words(page) -> str:
    return " ".join(page.extract_text().split())


def test_the_answer_key_follows_the_swing_from_the_release_to_the_trim(tmp_path):
    """A cone and tube with no fins trims at 34° on a pin at 185 mm: released at 90° it swings back towards
    0° (the key said "turns away, stops at 34°"), released at 15° it turns away from 0° to get there."""
    design = tmp_path / "cc.toml"
    design.write_text(CONE_CYLINDER)
    sheet = worksheet.write(windtunnel.load(design), tmp_path / "cc.pdf")
    at = {(p["pivot"], p["release_deg"]): p for p in sheet.pivot_predictions}
    # a pin it trims on between the two releases (185 mm when the pins started two calibers ahead of the CG; they
    # start further forward now, ahead of its CPs, and the 5 mm grid moved)
    pin = next(x for x, release in at if release == 15.0 and 15 < at[(x, 15.0)]["final_angle_deg"] < 90
               and 15 < at[(x, 90.0)]["final_angle_deg"] < 90)
    answers = page_words(PdfReader(tmp_path / "cc.pdf").pages[-1])
    end = round(at[(pin, 90.0)]["final_angle_deg"])
    assert (f"{round(pin * 1000)} turns away from 0° and trims at {end}° turns back towards 0° and trims at "
            f"{end}°") in answers
    assert "stops at" not in answers


def test_the_drag_flight_is_printed_beside_the_hand_answer(alpha_pdf, run_cli):
    """The hand method's 2622 m apogee (no drag, the exercise) has fly's own flight with drag beside it."""
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--json")
    assert code == 0, err
    flown, hand = json.loads(out)["flight"]["apogee"]["altitude"], json.loads(out)["hand_method"]["apogee_altitude"]
    answers = page_words(PdfReader(alpha_pdf).pages[-1])
    assert f"With drag, windtunnel fly gives an apogee of {flown:.0f} m, not {hand:.0f} m (eq. 18)" in answers
    assert "leaves out drag" in answers
    data = worksheet.build(windtunnel.load(EXAMPLES / "alpha.toml")).to_dict()["flight"]
    assert data["apogee"]["altitude"] == pytest.approx(flown, rel=1e-9) and data["method"] == "rigid"


def test_the_cutout_sheet_says_the_fin_roll_it_is_drawn_at(tmp_path):
    """The 4-fin rocket's outline is drawn at a 45° roll (its 52.4 mm fin tips seen at 38 mm): each cutout
    sheet says so, not only the answer page."""
    worksheet.write(windtunnel.load(EXAMPLES / "four_fin_cone.toml"), tmp_path / "four.pdf")
    reader = PdfReader(tmp_path / "four.pdf")
    sheets = [page_words(p) for p in reader.pages if filled_paths(p, reader, OUTLINE_FILL)]
    assert len(sheets) == 2
    for text in sheets:
        assert "Fins drawn at a 45° roll (tips 38 mm from the centre line, 52.4 mm on the rocket)" in text
        assert "centre of lateral area furthest forward" in text


@pytest.mark.parametrize("design,last", [("alpha.toml", 270 - 12), ("four_fin_cone.toml", 380 - 12.4)])
def test_no_pin_goes_through_the_tail_and_the_motor_is_out(tmp_path, design, last):
    """The pins stopped at the tail's very end (270 mm on the 270 mm Alpha), through the motor that (b) had put
    in: now half a body diameter of wall ahead of the tail's end, with the motor out, as the sheet says, so the
    pins still reach behind both CPs (memo fig. 9-16(c): it points downstream)."""
    sheet = worksheet.write(windtunnel.load(EXAMPLES / design), tmp_path / "w.pdf")
    pins = {p["pivot"] * 1000 for p in sheet.pivot_predictions}
    assert len(pins) >= 5 and max(pins) <= last
    text = " ".join(page_words(p) for p in PdfReader(tmp_path / "w.pdf").pages)
    assert "Take the motor out for this test (it is in for (b))" in text and "empty motor tube" in text
    # behind both CPs it turns tail first (fig. 9-16(c)), ahead of them it returns: the pins span the test
    assert {p["final_angle_deg"] > 90 for p in sheet.pivot_predictions} == {True, False}


def test_without_a_motor_the_last_pin_is_ahead_of_the_tail(tmp_path):
    design = tmp_path / "cc.toml"
    design.write_text(CONE_CYLINDER)
    sheet = worksheet.build(windtunnel.load(design))
    assert max(p["pivot"] for p in sheet.pivot_predictions) == pytest.approx(0.365)   # 380 − 12.4, to 5 mm


def test_an_unstable_rocket_s_hand_trajectory_says_it_is_no_flight_to_expect(tmp_path, run_cli):
    """A finless four-fin cone (fly: UNSTABLE at rail exit, "not one it would fly") had its hand trajectory and
    fly's apogee set out as a real flight; a nose alone printed no "incomplete" line, where pivot and demo do."""
    text = (EXAMPLES / "four_fin_cone.toml").read_text()
    fins = text.index("[[fins]]")
    finless = tmp_path / "finless.toml"
    finless.write_text(text[:fins] + text[text.index("\n[", fins + 5) + 1:])
    sheet = worksheet.write(windtunnel.load(finless), tmp_path / "finless.pdf")
    assert sheet.flight.tumbled.startswith("UNSTABLE")
    pages = [p.extract_text().replace("\n", " ") for p in PdfReader(tmp_path / "finless.pdf").pages]
    assert sum("would not fly this path nose first" in p for p in pages) == 2   # the exercise and its answer
    assert any("on a path this unstable rocket would not fly" in p for p in pages)
    stable = worksheet.write(windtunnel.load(EXAMPLES / "four_fin_cone.toml"), tmp_path / "stable.pdf")
    assert stable.flight.tumbled is None
    nose = tmp_path / "nose.toml"
    nose.write_text(text[:text.index("[[component]]", text.index("[[component]]") + 5)])
    code, out, _ = run_cli("worksheet", nose, "-o", tmp_path / "nose.pdf")
    assert code == 0 and out.startswith("incomplete — the worksheet of this model")
    # a part alone is balanced as the model it is: no "real rocket's balance point", no "as it will fly"
    said = " ".join(p.extract_text() for p in PdfReader(tmp_path / "nose.pdf").pages[:3]).replace("\n", " ")
    assert "find the balance point of the model you hold" in said and "Balance the model as it is" in said
    assert "real rocket" not in said and "as it will fly" not in said


def test_the_pins_of_an_unstable_rocket_bracket_its_cps(tmp_path, write_design):
    """A student's rocket with tiny fins has its CPs ahead of its CG (163 and 172 mm, CG 244 mm); its pins ran from
    two calibers ahead of the CG, 195 to 295 mm, every one 'turns away', so no pin found the CP the answers gave."""
    text = (EXAMPLES / "alpha.toml").read_text()
    tiny = text.replace("span = 50", "span = 6").replace("root_chord = 50", "root_chord = 15") \
        .replace("tip_chord = 30", "tip_chord = 8")
    assert tiny != text
    path = write_design(tiny)
    a = windtunnel.analyze(windtunnel.load(path))
    assert a.verdict == "unstable"
    w = windtunnel.worksheet(path, tmp_path / "w.pdf").to_dict()
    low, high = (r["cp"] for r in windtunnel.pivot(windtunnel.load(path)).to_dict()["readings"][:2])
    pins = sorted({p["pivot"] for p in w["pivot_predictions"]})
    assert pins[0] < min(low, high) < pins[-1], (pins, low, high)
    at_15 = {p["pivot"]: p["outcome"] for p in w["pivot_predictions"] if p["release_deg"] == 15.0}
    assert at_15[pins[0]] == "returns" and at_15[pins[-1]] != "returns"   # the pins bracket its low-α CP


def test_a_meshs_worksheet_takes_the_balance_point_its_message_asks_for(run_cli, tmp_path):
    """A mesh's worksheet said "give --cg (measured)", and `worksheet --cg` was no option: a class that weighed and
    balanced its printed rocket could not put its CG on the sheet. It is placed as fly places it; a design's is
    its parts', refused as fly refuses it."""
    from conftest import ROOT
    mesh = ROOT.parent / "shared" / "reference" / "realmesh" / "epr1_sestava.stl"
    if not mesh.exists():
        pytest.skip("the third-party mesh is not here")
    out_pdf = tmp_path / "w.pdf"
    code, out, err = run_cli("worksheet", mesh, "-o", out_pdf)
    assert code == 0 and "give --cg (measured)" in out, (out, err)
    code, out, err = run_cli("worksheet", mesh, "-o", out_pdf, "--cg", "255 mm", "--mass", "120 g")
    assert code == 0, err
    answers = page_words(PdfReader(out_pdf).pages[-1])
    assert "The CG measured is 255 mm from the nose tip" in answers
    code, out, err = run_cli("worksheet", EXAMPLES / "alpha.toml", "-o", out_pdf, "--cg", "200 mm")
    assert code == 2 and "--cg" in err and "Traceback" not in err


def test_a_designs_worksheet_cg_is_refused_in_the_worksheets_own_words(run_cli, tmp_path):
    """`worksheet alpha.toml --cg 0.18` was refused saying what "fly flies": the worksheet's own option is refused
    in its words; fly's refusal stays fly's."""
    code, _, err = run_cli("worksheet", EXAMPLES / "alpha.toml", "-o", tmp_path / "w.pdf", "--cg", "0.18")
    assert code == 2 and "the worksheet draws a design's CG where its parts put it" in err, err
    assert "fly flies" not in err
    code, _, err = run_cli("fly", EXAMPLES / "alpha.toml", "--cg", "0.18")
    assert code == 2 and "fly flies a design's CG" in err, err


def test_an_inch_designs_worksheet_is_in_inches(tmp_path):
    """An inch design's worksheet was all in mm where analyze shows inches; a given read "launch mass m1 (W1 = m1 g)
    = 0.04351 kg", as if the weight W1 were in kg."""
    rocket = dataclasses.replace(windtunnel.load(EXAMPLES / "alpha.toml"), length_unit="in")
    sheet = worksheet.write(rocket, tmp_path / "in.pdf")
    pages = [page_words(p) for p in PdfReader(tmp_path / "in.pdf").pages]
    text = " ".join(pages)
    assert f"The CG ready to fly is {sheet.cg / 0.0254:.2f} in from the nose tip" in pages[-1]
    assert "pin (in from nose)" in text and "CG from the nose tip: __________ in." in text
    assert "in from the nose tip" in " ".join(pages[1:1 + sheet.sheets])          # the cutout's scale
    assert " mm" not in text.replace("10 cm check bar", "")                        # no millimetre left
    pins = {p["pivot"] for p in sheet.pivot_predictions}
    assert all(abs(x / 0.00635 - round(x / 0.00635)) < 1e-6 for x in pins), pins   # on quarter inches
    assert "launch mass m1 = " in text and "kg (W1 = m1 g)" in text and "m1 (W1 = m1 g) =" not in text


def test_without_a_motor_the_class_balances_it_without_one(tmp_path):
    """A design with no motor: its CG is the rocket's without one, so the sheet asks for it so and the answer key
    names it so, as analyze does (the sheet said "Put the motor in … That point is the CG" and answered "The CG
    ready to fly is …" with the CG of no motor: every student's measurement ~2.7 in off a Big Bertha's key)."""
    rocket = dataclasses.replace(windtunnel.load(EXAMPLES / "alpha.toml"), motor=None)
    worksheet.write(rocket, tmp_path / "nomotor.pdf")
    pages = [p.extract_text().replace("\n", " ") for p in PdfReader(tmp_path / "nomotor.pdf").pages]
    text = " ".join(pages)
    assert "Put the motor in" not in text and "no motor (leave the motor tube empty)" in text
    assert "CG of the real rocket without a motor" in pages[0]
    a = windtunnel.analyze(rocket)
    assert f"The CG without a motor is {a.launch.cg * 1000:.0f} mm" in pages[-1]
    assert f"a margin of {a.launch_margin.calibers:.2f} calibers without a motor" in pages[-1]
    assert "ready to fly is" not in pages[-1]
    worksheet.write(windtunnel.load(EXAMPLES / "alpha.toml"), tmp_path / "motor.pdf")   # with its motor: as before
    motor = " ".join(p.extract_text().replace("\n", " ") for p in PdfReader(tmp_path / "motor.pdf").pages)
    assert "Put the motor in" in motor and "without a motor" not in motor


def _scaled_stl(source, target, factor: float):
    """A binary STL's vertices × ``factor`` (the mesh exported in another unit)."""
    import numpy as np
    data = bytearray(source.read_bytes())
    count = int.from_bytes(data[80:84], "little")
    records = np.frombuffer(bytes(data[84:84 + 50 * count]), dtype=np.dtype(
        [("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")]))
    records = records.copy()
    records["v"] *= factor
    target.write_bytes(b"scaled".ljust(80) + bytes(data[80:84]) + records.tobytes())
    return target


def test_a_cutout_of_a_guessed_size_says_so_on_every_sheet_and_page_one(tmp_path, run_cli):
    """The Alpha exported in cm is read in inches, a guess: its cutout printed "Scale 1:1" at 2.54 times the true
    size, page 1 asking "Is your rocket stable?" with no word of it (only the terminal and the answers said)."""
    from conftest import ROOT
    mesh = _scaled_stl(ROOT / "meshes" / "alpha.stl", tmp_path / "a_cm.stl", 0.1)
    code, out, err = run_cli("worksheet", mesh, "--material", "PLA", "-o", tmp_path / "w.pdf")
    assert code == 0, err
    assert "at 1:1 of its 27.00 in as guessed" in out, out
    pages = [" ".join(p.extract_text().split()) for p in PdfReader(tmp_path / "w.pdf").pages]
    assert "Not known from the file: the units are a guess" in pages[0]
    cutouts = [p for p in pages if "The cutout at 1:1, sheet" in p]
    assert cutouts and all("Not the true size unless the file's numbers are inches: the units are a guess" in p
                           for p in cutouts)


def test_a_cg_measured_with_no_motor_in_the_design_is_not_called_the_cg_ready_to_fly(run_cli, tmp_path):
    """A mesh with --cg "300 mm" and no motor answered "The CG ready to fly is 300 mm", and analyze warned "the burnout
    CG follows from it, the motor burning where its mount holds it": no motor is in it, and none is known to have
    been in when it was balanced. Both say the CG as measured, ready to fly only if balanced with its motor in."""
    from conftest import ROOT
    mesh = ROOT.parent / "shared" / "reference" / "realmesh" / "epr1_sestava.stl"
    if not mesh.exists():
        pytest.skip("the third-party mesh is not here")
    out_pdf = tmp_path / "w.pdf"
    code, out, err = run_cli("worksheet", mesh, "-o", out_pdf, "--cg", "255 mm", "--mass", "120 g")
    assert code == 0, err
    answers = page_words(PdfReader(out_pdf).pages[-1])
    assert "ready to fly only if the rocket was balanced with its motor in" in answers, answers
    assert "The CG ready to fly is" not in answers and "calibers as measured" in answers, answers
    code, out, err = run_cli("analyze", mesh, "--cg", "255 mm", "--mass", "120 g")
    assert "no motor in the design, so it is the CG ready to fly only if the rocket was balanced with its motor in" \
        in out and "the motor burning where its mount holds it" not in out, out
    code, out, err = run_cli("analyze", mesh, "--cg", "255 mm", "--mass", "120 g", "--motor", "C6-5")
    assert "the motor burning where its mount holds it" in out, out   # with a motor: as before


@pytest.mark.parametrize("design", ["alpha.toml", "four_fin_cone.toml", "supersonic.toml"])
def test_the_nose_tip_label_stands_clear_of_the_outline(design):
    """The cutout's "nose tip" stood 3 mm above the centre line, 1 mm aft of the tip: the Alpha's ogive outline
    ran through the word. It now stands above the outline over the word's length: no line of the cutout to cut
    along crosses it."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.patches import PathPatch
    from shapely.geometry import Polygon, box

    sheet = worksheet.build(windtunnel.load(EXAMPLES / design))
    fig = next(f for f in sheet.figures if any(t.get_text() == "nose tip" for t in f.texts))
    renderer = FigureCanvasAgg(fig).get_renderer()
    label = next(t for t in fig.texts if t.get_text() == "nose tip").get_window_extent(renderer)
    word = box(label.x0, label.y0, label.x1, label.y1)
    outlines = [p for p in fig.patches + fig.artists if isinstance(p, PathPatch)]
    assert outlines
    for patch in outlines:
        for ring in patch.get_path().transformed(patch.get_transform()).to_polygons():
            assert not Polygon(ring).exterior.intersects(word), (design, label)
