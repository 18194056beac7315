"""Findings of a teacher's worksheet run: the pivot answers, the pin's roll, the hand trajectory's ejection, wording."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import pivot as pv
from windtunnel.present import animate
from windtunnel.present import worksheet as ws

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def fins_forward(write_design) -> Path:
    """The Alpha with its fins' root from 60 to 110 mm (a class's "fins forward" design): on a 90 mm pin it leaves
    0° and trims at ±23°, swinging slowly between the two over the unstable balance at 0°."""
    text = (EXAMPLES / "alpha.toml").read_text()
    text = text.replace("# position = 220 ", "position = 60 ")
    assert "\nposition = 60 " in text
    return write_design(text, "fwdfins.toml")


def test_a_slow_swing_between_two_trims_is_not_judged_returning(write_design):
    """The answer key said the 90 mm pin released at 90° "returns to 0°" (where it released at 15° turned away: 0° is
    an unstable balance there, Barrowman's CP 75.8 mm ahead of the pin): the 120 s settling cut short a slow swing
    between the trims at ±23° and took its middle, 0°. Now where it rests comes from its moment curve."""
    rows, _ = ws._pivot_predictions(windtunnel.load(fins_forward(write_design)), None)
    pin = {r["release_deg"]: r for r in rows if abs(r["pivot"] - 0.090) < 1e-9}
    assert pin[90.0]["outcome"] == "trims" and pin[90.0]["final_angle_deg"] == pytest.approx(23, abs=2)
    assert pin[15.0]["outcome"] == "trims" and pin[15.0]["final_angle_deg"] == pytest.approx(23, abs=2)


def nose_heavy(write_design) -> Path:
    """The Alpha with 200 g of clay at 40 mm: behind the CG its pins swing for minutes."""
    text = (EXAMPLES / "alpha.toml").read_text() + '\n[[mass]]\nname = "clay"\nmass = 200\nposition = 40\n'
    return write_design(text, "clay.toml")


@pytest.mark.parametrize("name", ["fwdfins", "clay", "big_vonkarman.toml"])
def test_the_answer_key_is_what_a_long_settling_gives(name, write_design):
    """The worksheet's predictions (120 s settling) against 1500 s of integration for every pin whose rest was
    judged from its moment curve (the others came to rest within the 120 s, as in the longer run)."""
    made = {"fwdfins": fins_forward, "clay": nose_heavy}
    rocket = windtunnel.load(made[name](write_design) if name in made else EXAMPLES / name)
    rows, _ = ws._pivot_predictions(rocket, None)
    exp = pv.run(rocket, mach=0.03, displacements=ws.RELEASES)
    picks = np.array(sorted({r["pivot"] for r in rows}))
    for release in ws.RELEASES:
        args = (exp.model, picks, math.radians(release), ws.FAN_SPEED, exp.inertia, exp.mass, exp.cg)
        short = pv.simulate(*args, duration=0.05, fps=20)
        assert short.judged.any()      # (each design has pins still swinging after 120 s)
        judged = picks[short.judged]
        long = pv.simulate(exp.model, judged, *args[2:], duration=0.05, fps=20, settle=1500)
        for x, outcome, end, still in zip(judged, long.outcome, long.final_angle, long.judged):
            said = next(r for r in rows if r["pivot"] == x and r["release_deg"] == release)
            assert not still     # the reference came to rest in the integration
            assert said["outcome"] == outcome and said["final_angle_deg"] == pytest.approx(math.degrees(end), abs=3)


def test_the_demo_caption_of_a_slow_swing_heads_to_its_trim(write_design, tmp_path):
    """The demo said "swinging back to 0°" for 20 s shown of the 90 mm pin released at 90°, "heading to trim at
    +23°" for 120 s: the same model, judged by the middle of a swing cut short."""
    exp = pv.run(windtunnel.load(fins_forward(write_design)), displacements=(90.0,), mach=0.03)
    demo = animate.render(exp, [animate.Tunnel(0.090, "pin")], tmp_path / "d.gif", displacement=math.radians(90),
                          speed=5.0, duration=20, fps=4, dpi=20)
    assert demo.outcomes == ("trims",) and demo.captions[0].startswith("heading to trim at ")
    assert abs(float(demo.captions[0].split("at ")[1].strip("°+−±"))) == pytest.approx(23, abs=2)


# --- how to turn the fins on the pin ---------------------------------------------------------------------------

def test_the_worksheet_says_how_to_turn_the_fins_on_the_pin(tmp_path):
    """Page 3 said nothing of the fins' roll while the answers took the cutout's (45° for 4 fins): its high-α CP
    186 mm, 197 mm at a 0° roll. Now the instructions name it, and the answers say they are for it."""
    from pypdf import PdfReader

    windtunnel.worksheet(windtunnel.load(EXAMPLES / "four_fin_cone.toml"), tmp_path / "w.pdf")
    pages = [p.extract_text().replace("\n", " ") for p in PdfReader(tmp_path / "w.pdf").pages]
    test = next(p for p in pages if "Push a pin" in p)
    assert ("Turn it about its length so that, seen from the side with the pin upright, its fins look as on the "
            "cutout (a 45° roll: "
            "every fin at 45° to the pin): the answers are for that roll." in test)
    assert "wind with the fins at a 45° roll, as (c) says to turn them" in pages[-1]


def test_two_fin_sets_at_one_station_are_one_ring_on_the_pin(run_cli, write_design):
    """A mesh's fins of two sizes are split into a set per size at one station (3 big + 3 small interleaved): the pin
    said "one fin at 10° to the pin, one at 50° to it, one at 70° to it", three of the six fins, the two sets' words
    being alike. Here the Alpha with 3 smaller fins between its own at one station, at a 0° roll: its fins at 0°,
    120°, 240° and 60°, 180°, 300° lie two along the pin (0°, 180°) and four at 60° to it."""
    text = (EXAMPLES / "alpha.toml").read_text()
    start = text.index("[[fins]]")
    block = text[start:text.index("\n[", start + 5) + 1]
    small = block.replace("span = 50 ", "span = 25 ").replace("count = 3", "count = 3\nroll = 60")
    assert "roll = 60" in small and "span = 25" in small
    code, out, err = run_cli("pivot", write_design(text.replace(block, block + small), "two_sets.toml"), "--roll", "0")
    assert code == 0 and "its fins are at a 0° roll: two fins along the pin, four at 60° to it" in out, out + err


def test_a_roll_typed_to_a_tenth_is_said_so_and_its_fins_alike(run_cli):
    """``pivot four_fin_cone.toml --roll 45.5`` said "fins at roll 46°" and "one fin at 44° to the pin, two at 45° to
    it, one at 46° to it": the four fins lie two at 44.5° and two at 45.5°, rounded three ways."""
    code, out, err = run_cli("pivot", EXAMPLES / "four_fin_cone.toml", "--roll", "45.5")
    assert code == 0 and "fins at roll 45.5°" in out, out + err
    assert "its fins are at a 45.5° roll: two fins at 44.5° to the pin, two at 45.5° to it" in out, out


def test_pivot_says_how_a_real_model_is_turned_for_its_roll(run_cli, write_design):
    code, out, _ = run_cli("pivot", EXAMPLES / "four_fin_cone.toml", "--roll", "0")
    assert code == 0 and "on a real pin: turn it about its length so that, seen from the side with the pin upright, " \
                         "its fins are at a 0° roll: two fins along the pin, two square to it" in out
    code, out, _ = run_cli("pivot", EXAMPLES / "alpha.toml")      # three fins, the first drawn straight up: along
    assert "its fins are at a 0° roll: one fin along the pin, two at 60° to it" in out   # the upright pin
    text = (EXAMPLES / "alpha.toml").read_text()
    fins = text.index("[[fins]]")
    code, out, _ = run_cli("pivot", write_design(text[:fins] + text[text.index("\n[", fins + 5) + 1:]))
    assert code == 0 and "on a real pin" not in out     # a body of revolution: no roll to turn it to


# --- the hand trajectory's ejection ----------------------------------------------------------------------------

def test_the_hand_method_says_its_drag_free_path_still_climbs_at_ejection(run_cli, tmp_path):
    """The Alpha's hand trajectory opened the parachute at 6.86 s, 1169 m, its drag-free peak at 24.07 s, with no
    word: the memo's method times the charge from burnout. fly's hand column and the worksheet's answers now say
    so, with the climb speed then (V_v2 − g t_c)."""
    from pypdf import PdfReader

    from windtunnel.flight.memo import hand_method, still_climbing

    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    hand = hand_method(rocket, delay=5.0)
    v = hand.ejection_vertical_speed
    assert v == pytest.approx(hand.burnout_speed - 9.80665 * 5.0) and v > 100
    assert still_climbing(hand).startswith(f"the drag-free path is still climbing at ejection (at {v:.0f} m/s")
    assert still_climbing(hand_method(rocket)) == ""          # at the peak (--eject apogee): nothing to say
    code, out, _ = run_cli("fly", EXAMPLES / "alpha.toml")
    assert code == 0 and f"still climbing at {v:.0f} m/s (see the note)" in out
    assert f"  note: the drag-free path is still climbing at ejection (at {v:.0f} m/s" in out
    code, out, _ = run_cli("fly", EXAMPLES / "alpha.toml", "--eject", "apogee")
    assert "still climbing" not in out
    sheet = windtunnel.worksheet(rocket, tmp_path / "w.pdf")
    answers = PdfReader(tmp_path / "w.pdf").pages[-1].extract_text().replace("\n", " ")
    assert f"The drag-free path is still climbing at ejection (at {v:.0f} m/s" in answers
    assert sheet.to_dict()["hand_method"]["note"].startswith("the drag-free path is still climbing")


# --- wording ---------------------------------------------------------------------------------------------------

def streamer(write_design) -> Path:
    text = (EXAMPLES / "alpha.toml").read_text()
    start = text.index("[recovery]")
    end = text.index("\n[", start + 5)
    return write_design(text[:start] + '[recovery]\nkind = "streamer"\nlength = 600\nwidth = 50\n' + text[end:],
                        "streamer.toml")


def test_a_streamer_rocket_is_not_told_of_a_parachute(write_design):
    """The worksheet said "then the parachute" and "parachute S_p·C_Dp" of a rocket with a streamer."""
    from windtunnel.flight.memo import hand_method

    rocket = windtunnel.load(streamer(write_design))
    assert [g.label for g in hand_method(rocket, delay=5.0).givens if "S_p" in g.label] == ["streamer S_p·C_Dp"]
    assert ws.device_word(rocket) == "the streamer"
    assert ws.device_word(windtunnel.load(EXAMPLES / "alpha.toml")) == "the parachute"


def test_a_trailing_comma_is_named_the_slip(write_design, run_cli):
    """`length = 200,` was told `a number with its unit goes in quotes: length = "200,"`."""
    text = (EXAMPLES / "alpha.toml").read_text().replace("length = 200\n", "length = 200,\n", 1)
    code, _, err = run_cli("analyze", write_design(text))
    assert code == 2 and "the comma after the value is the slip" in err and "(length = 200)" in err
    assert 'goes in quotes: length = "200,"' not in err


def test_a_unit_one_letter_off_suggests_the_common_one(write_design, run_cli):
    """`units.length = "mn"` suggested 'm' (difflib's ratio), not the 'mm' one letter off as well."""
    from windtunnel import units

    assert units.nearest_unit("mn", "length") == "mm" and units.nearest_unit("cn", "length") == "cm"
    assert units.nearest_unit("kgg", "mass") == "kg" and units.nearest_unit("xyz", "length") is None
    text = (EXAMPLES / "alpha.toml").read_text().replace('length = "mm"', 'length = "mn"', 1)
    code, _, err = run_cli("analyze", write_design(text))
    assert code == 2 and "did you mean 'mm'?" in err


def test_a_stable_trim_in_panel_b_is_not_called_a_balance_at_one_pivot(tmp_path):
    """Panel (b) at the Alpha's high-α CP (pivot: "trims at 88°", stable) said "balance: only at exactly this pivot"."""
    exp = pv.run(windtunnel.load(EXAMPLES / "alpha.toml"), displacements=(15.0, 90.0), mach=0.03)
    tunnel = animate.memo_tunnels(exp, math.radians(90))[1]
    assert animate._balance_note(exp, tunnel, math.radians(90), "holds") == "stable trim: nudged, it swings back"
    low = animate.memo_tunnels(exp, math.radians(15))[1]
    assert animate._balance_note(exp, low, math.radians(15), "holds") == "unstable balance: only at exactly this pivot"


# --- fins on the nose ------------------------------------------------------------------------------------------

def test_fins_running_onto_the_nose_are_said(write_design, run_cli):
    """The fins' root from 60 to 110 mm on a 70 mm nose got no word (the ogive's 0.24 mm taper there is under the
    tapering check's 2 % of the radius): Barrowman's fin term takes the root on a cylinder."""
    code, out, _ = run_cli("analyze", fins_forward(write_design))
    assert ("'3 trapezoidal fins' run 10 mm onto the nose cone (from 60 mm to 70 mm of their root, 60 mm to 110 mm)"
            in out)
    code, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml")
    assert "onto the nose cone" not in out


def test_the_exception_note_gives_a_reason_true_of_the_rocket(run_cli, write_design):
    """The note on a high-α CP behind the low-α one said "its fins are small beside its body ... the nose's lift" for
    the Alpha without fins (low-α CP 100.1 mm, high-α 146.0 mm) and for a fin can alone with no nose cone. It now
    names what the rocket lacks; the model line says "no fins" where it said "fin C_N90 = 1.2, fins at roll 0°"."""
    import dataclasses
    text = (EXAMPLES / "alpha.toml").read_text()
    fins = text.index("[[fins]]")
    code, out, _ = run_cli("pivot", write_design(text[:fins] + text[text.index("\n[", fins + 5) + 1:]))
    note = out[out.index("note:"):]
    assert code == 0 and "it has no fins" in note and "fins are small" not in note, note
    assert "η·C_dc = 0.694·1.2, no fins\n" in out and "fin C_N90" not in out
    alpha = windtunnel.load(EXAMPLES / "alpha.toml")
    assert pv.high_behind_low_note(alpha) == pv.HIGH_BEHIND_LOW       # the memo's usual case keeps its words
    can = dataclasses.replace(alpha, body=alpha.body[1:])             # a fin can: the tube and fins, no nose
    assert "no nose cone" in pv.high_behind_low_note(can) and "nose's lift" not in pv.high_behind_low_note(can)


def test_no_suggested_pin_sits_on_a_reading():
    """The Alpha's sheet put a pin at 215 mm on its 214.98 mm low-α CP: the key said "turns away and trims at 139°"
    where a class sees it hold. A pin within 0.1 caliber of a reading moves to the nearer step beyond that (ahead
    where behind would pass the last pin); one clear of both stays."""
    readings = (pv.Reading(math.radians(15), 0.21498, 0.2, 0.215), pv.Reading(math.radians(90), 0.18766, 0.186, 0.188))
    moved = [ws._off_the_readings(x, readings, 0.024, 0.005, 0.255) for x in (0.140, 0.215, 0.190, 0.185)]
    assert moved == pytest.approx([0.140, 0.220, 0.195, 0.185])
    assert ws._off_the_readings(0.255, (pv.Reading(1.0, 0.2545, 0.25, 0.25),), 0.024, 0.005, 0.255) == \
        pytest.approx(0.250)
