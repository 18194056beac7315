"""A range safety officer's and a teacher's findings (round f): what the worksheet hands a class where the model
cannot know the rocket."""
from __future__ import annotations

import dataclasses

import windtunnel
from windtunnel.present import worksheet

from conftest import EXAMPLES


def test_a_mass_only_assumed_is_worked_into_no_hand_trajectory():
    """meshes/alpha.stl with its C6 (--with), not weighed: the sheet gave the class "launch mass m1 = 0.1797 kg" (the
    mesh as solid PLA) and an answer key to an 84 m apogee, where fly refuses the flight ("mass: only assumed") and
    analyze is INCOMPLETE. (The Alpha design marked so, to keep the test fast; weighed, --mass, a mesh has its
    steps, as a design file has: test_worksheet.)"""
    alpha = windtunnel.load(EXAMPLES / "alpha.toml")
    givens, steps, missing, flown, _ = worksheet._hand_method(dataclasses.replace(alpha, mass_assumed=True))
    assert (givens, steps, flown) == ([], [], None)
    assert missing.startswith("There is no hand trajectory to work out, as windtunnel fly flies none: the mass is "
                              "only assumed")
    givens, steps, missing, flown, _ = worksheet._hand_method(alpha)
    assert missing == "" and steps and flown is not None


def test_the_answers_say_analyze_finds_it_no_go_beside_the_margins_stable(tmp_path):
    """tube-fin-rocket.ork's answers read "a margin of 1.77 calibers (verdict: stable)", where analyze is NO-GO (a
    6.9 m/s crosswind puts the CP ahead of the CG): nothing on the sheet said the tool would not clear it. The Alpha
    on a booster's C6-0 (1.63 cal, stable; NO-GO: its charge fires at burnout) stands for it here."""
    from pypdf import PdfReader

    from windtunnel.commands.worksheet import _ready
    design = tmp_path / "booster.toml"
    text = (EXAMPLES / "alpha.toml").read_text()
    design.write_text(text.replace('file = "Estes_C6.eng"', 'designation = "C6-0"'))
    rocket = windtunnel.load(design)
    reason = _ready(design, rocket, {}, None)
    assert reason.startswith("The C6-0 is a booster motor")
    sheet = worksheet.write(rocket, tmp_path / "w.pdf", no_go=reason)
    answers = " ".join(" ".join(p.extract_text() for p in PdfReader(tmp_path / "w.pdf").pages[-2:]).split())
    assert f"Not to be flown as it is — analyze finds it no-go: {reason}" in answers
    assert "(verdict: stable)" in answers and sheet.no_go == reason


def test_the_answers_of_a_design_with_no_motor_say_analyze_finds_it_incomplete(tmp_path, capsys):
    """The Alpha without its [motor]: the answers read "a margin of 4.02 calibers without a motor (verdict:
    overstable)" and "the memo's rule of thumb ... says stable", where analyze is INCOMPLETE (no motor: the rail
    exit, thrust-to-weight and recovery not checked); nothing on the sheet or the terminal said so."""
    import contextlib

    from pypdf import PdfReader

    from windtunnel.cli import main
    design = tmp_path / "no_motor.toml"
    text = (EXAMPLES / "alpha.toml").read_text()
    design.write_text(text[:text.index("[motor]")] + text[text.index("[recovery]"):])
    with contextlib.suppress(SystemExit):
        main(["worksheet", str(design), "-o", str(tmp_path / "w.pdf")])
    said = capsys.readouterr().out
    assert "incomplete — No motor in the design" in said, said
    answers = " ".join(" ".join(p.extract_text() for p in PdfReader(tmp_path / "w.pdf").pages[-2:]).split())
    assert "Not cleared to fly — analyze finds it incomplete: No motor in the design" in answers
    assert "(verdict: overstable)" in answers and "no-go" not in answers
