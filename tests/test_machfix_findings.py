"""Findings of the tester "mach16": a stubby fin's supersonic lift, a motor too big for the mount blamed on Mach 3,
the --mach verdict's number."""
from __future__ import annotations

import json

from conftest import EXAMPLES


def _stubby(tmp_path, chord=100, span=30):
    """examples/supersonic.toml with rectangular fins of ``chord`` × ``span`` mm."""
    text = (EXAMPLES / "supersonic.toml").read_text(encoding="utf-8")
    start = text.index("[[fins]]")
    end = text.index("[[mass]]")
    fins = (f'[[fins]]\nkind = "trapezoidal"\ncount = 4\nroot_chord = {chord}\ntip_chord = {chord}\nspan = {span}\n'
            'sweep = 0\nthickness = 3\nmaterial = "fibreglass"\n\n')
    path = tmp_path / "stubby.toml"
    path.write_text(text[:start] + fins + text[end:], encoding="utf-8")
    return path


def test_a_stubby_fin_s_margin_past_mach_1_is_not_covered_and_its_lift_is_linear_theory_s(tmp_path, run_cli):
    """100 × 30 mm rectangular fins (AR 0.6) flying to Mach 1.63: the tip cone's part past the root was dropped, the
    fins lifted 7.19 at Mach 1.5 and 5.01 at Mach 2 (linear theory with the body a reflection plane: 4.1), and the
    max-Mach margin passed at 1.61 cal. Now 4.12 at Mach 2, and at Mach 1.63 (β AR 0.77 < 1, where linear theory's
    lift is less than the tip cones' losses give) no margin is taken: not covered."""
    design = _stubby(tmp_path)
    code, out, err = run_cli("analyze", design, "--mach", "2")
    fins = next(line for line in out.splitlines() if "4 trapezoidal fins" in line and "mm" in line)
    assert code == 0 and fins.split()[7] == "4.12", out
    code, out, err = run_cli("analyze", design, "--json")
    data = json.loads(out)
    checks = {c["name"]: c for c in data["checks"]}
    assert "margin_max_mach" not in checks
    assert checks["coverage"]["status"] == "fail"
    assert "β·AR = 0.77, below the 1 the supersonic fin lift covers" in checks["coverage"]["message"]
    # (−1.31 cal at launch: unstable whatever its margin in flight, test_stage_mach_findings.py)
    assert data["verdict"] == "unstable" and data["launch"]["margin_cal"] < 0 and data["ready"] == "no-go"


def test_fins_whose_image_tip_cone_stays_off_their_tip_keep_their_margin(tmp_path, run_cli):
    """100 × 60 mm rectangular fins (β AR ≥ 1 from Mach 1.5): the margin at max Mach is given (10.73 at Mach 2,
    the tester's, unchanged: the tip cone stays off the root there)."""
    design = _stubby(tmp_path, span=60)
    code, out, err = run_cli("analyze", design, "--mach", "2")
    fins = next(line for line in out.splitlines() if "4 trapezoidal fins" in line and "mm" in line)
    assert code == 0 and fins.split()[7] == "10.73", out
    data = json.loads(run_cli("analyze", design, "--json")[1])
    assert "margin_max_mach" in {c["name"] for c in data["checks"]}


def test_a_motor_too_big_for_the_mount_is_said_before_the_mach_it_flies_to(run_cli):
    """The 75 mm M1297W in supersonic.toml's 54.1 mm bore: analyze and fly said only that the flight reaches Mach
    3.05 ("fly a smaller motor"); the motor not fitting comes first now, exit 2 still."""
    for command in ("analyze", "fly"):
        code, out, err = run_cli(command, EXAMPLES / "supersonic.toml", "--motor", "M1297W")
        assert code == 2, (command, err)
        said = err.split(": ", 4)[-1]
        assert said.startswith("the M1297W is 75 mm wide, the bore of 'body' only 54.1 mm: it does not fit; flown "
                               "anyway, the flight reaches Mach 3.05"), (command, err)


def test_the_verdict_at_another_mach_says_its_mach_beside_the_checks_at_mach_0_3(run_cli):
    """--mach 1.0: the verdict said "1.93 calibers behind the CG at launch" beside margin_launch's 1.57 cal (taken at
    Mach 0.3), with nothing to tell the two apart; the verdict now says its CP's Mach (the default says none)."""
    code, out, err = run_cli("analyze", EXAMPLES / "supersonic.toml", "--mach", "1.0")
    assert code == 0, err
    assert "verdict: STABLE — The CP is 1.93 calibers behind the CG at launch (CP at Mach 1), within 1–3" in out
    assert "The margin at launch (CP at Mach 0.3, as the go / no-go takes it whatever --mach) is 1.57 cal." in out
    code, out, err = run_cli("analyze", EXAMPLES / "supersonic.toml")
    assert "verdict: STABLE — The CP is 1.57 calibers behind the CG at launch, within 1–3 calibers." in out


def test_analyze_at_a_mach_where_the_stubby_fin_s_lift_is_not_covered_says_so(tmp_path, run_cli):
    """--mach 1.5 on 100 × 30 mm fins (β AR 0.67): the fins' CNα (7.19 before, 4.13 now: 2 AR per planform, the tip
    cones' losses added) came with no word; now a warning says it is an upper bound. At Mach 2 (β AR 1.04) none."""
    design = _stubby(tmp_path)
    out = run_cli("analyze", design, "--mach", "1.5")[1]
    assert ("warning: '4 trapezoidal fins': at Mach 1.50 fins of aspect ratio 2s²/A = 0.600 have β·AR = 0.67, below "
            "the 1 the supersonic fin lift covers") in out
    assert "the CNα shown is an upper bound" in out
    assert "upper bound" not in run_cli("analyze", design, "--mach", "2")[1]
