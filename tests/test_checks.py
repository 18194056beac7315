"""One go / no-go: each check with a design that passes it and one that does not (issue 11)."""
import json
import math
import re

import numpy as np
import pytest

import windtunnel

from conftest import EXAMPLES, ROOT
from test_design_errors import GOOD

# The error tests' good design (Alpha-like) with a hollow nose, a motor in its mount, a parachute and its
# mass: each test changes one thing.
BASE = GOOD.replace('material = "balsa"\n[[component]]',
                    'thickness = 1.5\nmaterial = "polystyrene"\n[[component]]') + """
[[mass]]
name = "parachute"
mass = 8
position = 120
[motor]
designation = "C6-5"
mount_diameter = 18
[recovery]
kind = "parachute"
diameter = 300
"""


def variant(old: str, new: str) -> str:
    assert old in BASE
    return BASE.replace(old, new, 1)


def run(run_cli, write_design, text, *args):
    code, out, err = run_cli("analyze", write_design(text), "--json", *args)
    assert code == 0, err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


def test_the_base_design_is_go(run_cli, write_design):
    data, checks = run(run_cli, write_design, BASE)
    assert data["ready"] == "go", [c for c in data["checks"] if c["status"] in ("warn", "fail")]
    for c in data["checks"]:
        # docs/json.md: the numbers with their unit; the shown words only where no number says it
        assert {"name", "status", "value", "limit", "unit", "comparison", "message"} <= set(c)
        assert set(c) <= {"name", "status", "value", "limit", "unit", "comparison", "message", "value_text",
                          "limit_text", "fail_limit"}
        assert c["value"] is None or isinstance(c["value"], (int, float))
        assert c["status"] in ("pass", "warn", "fail", "info") and c["message"]
    for name in ("margin_launch", "margin_rail_exit", "margin_burnout", "envelope", "rail_exit_speed",
                 "thrust_to_weight", "motor_fit", "descent_rate", "deployment_speed", "ejection_delay"):
        assert checks[name]["status"] == "pass", checks[name]
    assert checks["memo_rule"]["status"] == "info"      # the conservative rule informs, never fails


def test_unstable_example_is_no_go_and_check_exits_1(run_cli):
    code, out, _ = run_cli("analyze", EXAMPLES / "unstable.toml", "--json")
    data = json.loads(out)
    assert data["ready"] == "no-go"
    checks = {c["name"]: c for c in data["checks"]}
    assert checks["margin_launch"]["status"] == "fail" and checks["envelope"]["status"] == "fail"
    assert run_cli("analyze", EXAMPLES / "unstable.toml", "--check")[0] == 1
    assert run_cli("analyze", EXAMPLES / "alpha.toml", "--check")[0] == 0


def test_no_rail_exit_ok_beside_a_negative_margin(run_cli):
    code, out, _ = run_cli("analyze", EXAMPLES / "unstable.toml")
    assert "(ok)" not in out and "ready: NO-GO" in out


def test_margin_below_the_required_one_fails(run_cli, write_design):
    data, checks = run(run_cli, write_design, BASE, "--min-margin", "2")
    assert data["launch"]["margin_cal"] < 2
    assert checks["margin_launch"]["status"] == "fail" and data["ready"] == "no-go"
    assert data["verdict"] == "marginal"


def test_margin_where_the_flight_is_fastest_is_checked(run_cli):
    """The margin at max Mach / max q (CP at that Mach, CG at that instant) is a check of its own."""
    def at(min_margin):   # (the max-Mach margin is above the default --max-margin of 3: the range widened)
        code, out, err = run_cli("analyze", EXAMPLES / "supersonic.toml", "--json", "--min-margin", str(min_margin),
                                 "--max-margin", "10")
        assert code == 0, err
        data = json.loads(out)
        return data, {c["name"]: c for c in data["checks"]}
    data, checks = at(1)
    point = data["at_max_mach"]
    assert point["mach"] > 1.2      # the CP there is the supersonic one, not the launch CP
    assert checks["margin_max_mach"]["status"] == "pass"
    assert checks["margin_max_mach"]["value"] == pytest.approx(point["margin_cal"], rel=1e-12)
    assert checks["margin_max_mach"]["unit"] == "cal" and checks["margin_max_mach"]["comparison"] == "at_least"
    assert checks["margin_max_mach"]["limit"] == 1.0
    # Between the launch margin and the max-Mach one: only the check at max Mach fails.
    between = (data["launch"]["margin_cal"] + point["margin_cal"]) / 2
    assert data["launch"]["margin_cal"] < point["margin_cal"]
    data, checks = at(point["margin_cal"] + 0.01)
    assert checks["margin_max_mach"]["status"] == "fail" and data["ready"] == "no-go"
    data, checks = at(between)
    assert checks["margin_max_mach"]["status"] == "pass" and checks["margin_launch"]["status"] == "fail"


def test_overstable_warns(run_cli, write_design):
    data, checks = run(run_cli, write_design, BASE, "--max-margin", "1.5")
    assert "overstable" not in run(run_cli, write_design, BASE)[1]
    assert data["burnout"]["margin_cal"] > 1.5 and checks["overstable"]["status"] == "warn"


def test_overstable_says_what_its_own_flights_show(run_cli, tmp_path):
    """It read "the rocket will weathercock strongly into any wind": the turn is the flight's (fin area and the
    speed off the rail set it; flight_path judges it), and a 4.7 cal and a 1.3 cal rocket turned alike in 3 m/s.
    It now says what the margin does, and where the turn is found."""
    from conftest import overstable_alpha
    over = tmp_path / "over.toml"
    over.write_text(overstable_alpha())
    data = json.loads(run_cli("analyze", over, "--json")[1])
    warned = next(c for c in data["checks"] if c["name"] == "overstable")
    assert data["verdict"] == "overstable" and "more than it needs" in data["reason"], data["reason"]
    assert "weathercock" not in data["reason"] + warned["message"] and "fly --wind" in warned["message"]


def test_the_headline_names_the_wind_it_may_fly_in_first(run_cli):
    """The pods .ork reads GO with two warnings; the headline named a note on how its cockpit fin is modelled,
    not the 1.1 m/s crosswind it may fly in, the one an RSO signs for. Its saved simulation's 2.24 m/s wind, in
    which it is no-go, is judged too (no --wind given: saved_wind.py), so it is no-go."""
    pods = ROOT / "tests" / "data" / "ork" / "pods-airframes-and-winglets.ork"   # (a copy of ../shared's)
    data = json.loads(run_cli("analyze", pods, "--json")[1])
    warned = [c["name"] for c in data["checks"] if c["status"] == "warn"]
    assert data["ready"] == "no-go" and data["ready_reason"].startswith("Judged in the wind of OpenRocket's saved")
    calm = json.loads(run_cli("analyze", pods, "--json", "--wind", "0.5 m/s")[1])   # a wind stated: none saved
    assert "saved_wind" not in [c["name"] for c in calm["checks"]]
    warned = [c["name"] for c in calm["checks"] if c["status"] == "warn"]
    assert calm["ready"] == "go" and warned.index("fins") < warned.index("envelope"), warned
    out = run_cli("analyze", pods, "--wind", "0.5 m/s")[1]
    assert f"GO — {len(warned)} warnings, the first: Fly only in winds below" in out, out


def test_crosswind_against_the_wind_limit(run_cli, write_design):
    freeform = EXAMPLES / "freeform.toml"
    code, out, _ = run_cli("analyze", freeform, "--json", "--wind-limit", "10 m/s")
    data = json.loads(out)
    env = data["envelope"]
    checks = {c["name"]: c for c in data["checks"]}
    # The crosswinds are at the rail's top, the limit a wind at 10 m: compared there, on the 1/7 power profile
    ratio = env["wind_limit_at_rail_top"] / env["wind_limit"]
    unstable, most = env["unstable_crosswind"] / ratio, env["max_crosswind"] / ratio
    # 9.0 m/s of crosswind at the rail's top is 12.7 m/s at 10 m: within a 10 m/s limit only at the rail's top
    assert env["unstable_crosswind"] < 10 < unstable and checks["envelope"]["status"] == "warn"
    assert checks["envelope"]["value"] == pytest.approx(most) and env["wind_height"] == 10
    # within a 30 mph limit at 10 m it puts the CP ahead of the CG: no-go
    code, out, _ = run_cli("analyze", freeform, "--json", "--wind-limit", "30 mph")
    c = {c["name"]: c for c in json.loads(out)["checks"]}["envelope"]
    assert unstable < 13.4 and c["status"] == "fail" and f"A crosswind of {unstable:.1f} m/s at 10 m (" in c["message"]
    # Under a stricter limit for the day it passes.
    code, out, _ = run_cli("analyze", freeform, "--json", "--wind-limit", f"{most - 0.1:.2f} m/s")
    assert {c["name"]: c for c in json.loads(out)["checks"]}["envelope"]["status"] == "pass"
    # Between the two crosswinds: a warning naming the largest one, at both heights.
    code, out, _ = run_cli("analyze", freeform, "--json", "--wind-limit", "5 m/s")
    c = {c["name"]: c for c in json.loads(out)["checks"]}["envelope"]
    assert c["status"] == "warn" and f"below {most:.1f} m/s at 10 m ({env['max_crosswind']:.1f} m/s at the rail's " \
        "top)" in c["message"], c
    code, out, _ = run_cli("analyze", freeform, "--json", "--wind-limit", "20 mph")
    assert json.loads(out)["envelope"]["wind_limit"] == pytest.approx(8.9408)
    assert run_cli("analyze", freeform, "--wind-limit", "fast")[0] == 2
    # bare past the safety code's 20 mph, as --wind: 20 m/s (45 mph), or 20 mph meant? Asked, not taken
    code, _, err = run_cli("analyze", freeform, "--wind-limit", "20")
    assert code == 2 and '--wind-limit: 20 has no unit' in err and '"20 mph"' in err
    assert run_cli("analyze", freeform, "--wind-limit", "8")[0] == 0   # within it, a bare number is m/s


def test_rail_exit_speed_below_the_guideline_warns(run_cli, write_design):
    data, checks = run(run_cli, write_design, BASE, "--rail", "0.3 m")
    assert data["rail_exit"]["speed"] < 15 and checks["rail_exit_speed"]["status"] == "warn"


def average_thrust_until(eng_time, eng_thrust, t_end):
    """Trapezoids through the curve's points up to t_end (written out independently of checks.py)."""
    t = np.array([x for x in eng_time if x < t_end] + [t_end])
    f = np.interp(t, eng_time, eng_thrust)
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(t)) / t_end)


def test_the_mean_thrust_to_any_instant_is_every_trapezoid_to_it_summed_in_order():
    """``_average_thrust`` sums the trapezoids before the curve's last point before t_end once a motor (a sweep's
    variants each ask it to their own rail exit): to the bit the sum of all of them to t_end, in order."""
    from windtunnel.checks.climb import _average_thrust
    from windtunnel.inputs import motors
    for name in ("C6-5", "G80-7T", "1/2A3-2T"):
        motor, _ = motors.find(name)
        ends = [*motor.time, *np.linspace(1e-9, 1.2 * motor.time[-1], 997).tolist()]
        for t_end in (t for t in ends if t > 0):
            t = sorted({0.0, t_end, *(k for k in motor.time if k < t_end)})
            f = motor.thrust_at(t).tolist()
            whole = sum(0.5 * (f[i + 1] + f[i]) * (t[i + 1] - t[i]) for i in range(len(t) - 1)) / t_end
            assert _average_thrust(motor, t_end) == whole, (name, t_end)
        assert _average_thrust(motor, 0.0) == float(motor.thrust_at(0.0))


@pytest.mark.parametrize("extra, status", [(0, "pass"), (180, "warn")])
def test_thrust_to_weight(run_cli, write_design, extra, status):
    from windtunnel.inputs import motors
    text = BASE + f"[[mass]]\nname = \"ballast\"\nmass = {extra}\nposition = 100\n" if extra else BASE
    data, checks = run(run_cli, write_design, text)
    motor, _ = motors.find("C6-5")
    ratio = (average_thrust_until(motor.time, motor.thrust, data["rail_exit"]["time"])
             / (data["launch"]["mass"] * 9.80665))
    assert checks["thrust_to_weight"]["value"] == pytest.approx(ratio, rel=1e-9)
    assert checks["thrust_to_weight"]["status"] == status and (ratio >= 5) == (status == "pass")


def test_a_motor_too_weak_to_leave_the_rail_fails(run_cli, write_design):
    # a 1/2A3T's 7.6 N peak under 800 g of lead (2000 g, as it was, is denser than steel: refused as a unit slip)
    weak = variant('designation = "C6-5"\nmount_diameter = 18', 'designation = "1/2A3-2T"\nmount_diameter = 13')
    data, checks = run(run_cli, write_design, weak + "[[mass]]\nname = \"lead\"\nmass = 800\nposition = 100\n")
    assert data["rail_exit"] is None and data["ready"] == "no-go"
    assert checks["rail_exit_speed"]["status"] == "fail" and checks["thrust_to_weight"]["status"] == "fail"


def test_descent_rate_names_the_parachute_for_4_5_m_s(run_cli, write_design):
    data, checks = run(run_cli, write_design, variant("diameter = 300", "diameter = 45"))
    c = checks["descent_rate"]
    # 20 m/s: more than twice the 6 m/s warning, a recovery that hardly slows it is a no-go
    assert c["status"] == "fail" and c["value"] > 12 and c["unit"] == "m/s" and c["limit"] == 6
    # Memo eq. 26 solved for D at sea level: D = sqrt(8 m g / (π ρ C_D v²)), with the landing mass and the
    # design's parachute C_D (on the nominal diameter).
    import windtunnel
    cd = windtunnel.load(write_design(variant("diameter = 300", "diameter = 45"))).recovery.cd
    m = data["burnout"]["mass"]
    d = math.sqrt(8 * m * 9.80665 / (math.pi * 1.225 * cd * 4.5**2))
    named = float(c["message"].split("a ")[-1].split(" mm")[0])
    assert named == pytest.approx(d * 1000, rel=0.01)


def test_a_parachute_cd_above_any_canopys_on_its_nominal_diameter_warns(run_cli, write_design):
    """supersonic.toml had cd = 1.3 (the memo's, on the inflated plan area) on a nominal 900 mm canopy: 5.1 m/s,
    a pass that at OpenRocket's 0.8 is 6.5 m/s. A cd above any canopy's on its nominal area warns, with the rate at
    0.8 (v ∝ 1/√cd); 0.95 (an annular canopy's) does not."""
    _, plain = run(run_cli, write_design, BASE)
    _, high = run(run_cli, write_design, variant("diameter = 300", "diameter = 300\ncd = 1.3"))
    c = high["descent_rate"]
    assert plain["descent_rate"]["status"] == "pass" and c["status"] == "warn", c
    assert c["value"] < plain["descent_rate"]["value"]
    said = float(c["message"].split("lands at about ")[1].split(" m/s")[0])
    assert said == pytest.approx(c["value"] * math.sqrt(1.3 / 0.8), abs=0.06)
    assert said == pytest.approx(plain["descent_rate"]["value"], rel=0.03)   # the design at 0.8, flown
    assert "cd of 1.3 on its nominal diameter" in c["message"]
    _, annular = run(run_cli, write_design, variant("diameter = 300", "diameter = 300\ncd = 0.95"))
    assert annular["descent_rate"]["status"] == "pass"
    _, above = run(run_cli, write_design, variant("diameter = 300", "diameter = 300\ncd = 0.98"))
    assert above["descent_rate"]["status"] == "warn"   # (the sentence's own 0.95: cd 0.96–1.0 passed)


def test_a_streamer_cd_above_any_streamers_warns(run_cli, write_design):
    """A parachute's cd = 0.8 kept on a 900 x 75 mm streamer landed the Alpha at 3.1 m/s, a pass and a drift a
    quarter of the real one; at OpenRocket's estimate for the strip (0.0629; it computes none above 0.4) it lands at
    11.1 m/s. Above 0.4 it warns, with the rate at that estimate (v ∝ 1/√cd); 0.3 does not."""
    strip = variant('kind = "parachute"\ndiameter = 300', 'kind = "streamer"\nlength = 900\nwidth = 75')
    _, estimated = run(run_cli, write_design, strip)
    _, typed = run(run_cli, write_design, strip + "cd = 0.8\n")
    c = typed["descent_rate"]
    assert c["status"] == "warn" and "streamer cd of 0.8" in c["message"], c
    said = float(c["message"].split("lands at about ")[1].split(" m/s")[0])
    assert said == pytest.approx(estimated["descent_rate"]["value"], rel=0.02)   # the strip at the estimate, flown
    assert said == pytest.approx(c["value"] * math.sqrt(0.8 / 0.0629), rel=0.02)
    _, plausible = run(run_cli, write_design, strip + "cd = 0.3\n")
    assert plausible["descent_rate"]["status"] == "pass"


def test_a_spent_boosters_streamer_cd_above_any_streamers_is_judged_as_the_rockets(run_cli, tmp_path):
    """The cd ceiling skipped a spent stage's recovery: the two-stage example's booster on a 600 x 50 mm streamer at
    a canopy's cd 0.8 landed at 3.4 m/s "under its own recovery" with no word (at OpenRocket's estimate for the
    strip, 0.0794, about 10.7 m/s). Its landing is now judged as the rocket's is, in analyze and fly alike; a strip
    so small that even at 0.4 it lands above 12 m/s is a no-go."""
    def booster(length: int, width: int, cd: str):
        path = tmp_path / f"booster_{length}_{cd}.toml"
        path.write_text((EXAMPLES / "two_stage.toml").read_text() +
                        f'\n[stage.recovery]\nkind = "streamer"\nlength = {length}\nwidth = {width}\ncd = {cd}\n')
        code, out, err = run_cli("analyze", path, "--json")
        assert code in (0, 1), err
        return path, {c["name"]: c for c in json.loads(out)["checks"]}["spent_stage_2"]
    _, plain = booster(600, 50, "0.2")
    path, high = booster(600, 50, "0.8")
    assert "above any" not in plain["message"]
    assert "lands under its own recovery at 3.4 m/s on a streamer cd of 0.8" in high["message"], high
    said = float(high["message"].split("lands at about ")[1].split(" m/s")[0])
    assert said == pytest.approx(3.4 * math.sqrt(0.8 / 0.0794), abs=0.2)
    code, out, err = run_cli("fly", path)
    assert "the spent booster: it lands at 3.4 m/s on a streamer cd of 0.8" in out + err
    _, tiny = booster(150, 15, "1.3")
    assert tiny["status"] == "fail" and "Even at 0.4, the highest any streamer has" in tiny["message"], tiny


def test_no_recovery_device_fails(run_cli, write_design):
    text = BASE.split("[recovery]")[0]
    data, checks = run(run_cli, write_design, text)
    assert checks["descent_rate"]["status"] == "fail" and data["ready"] == "no-go"
    # its charge opens nothing: no canopy to tear, no delay to tune (it said "the recovery deploys at 25 m/s:
    # risk of a torn canopy" beside "No recovery device")
    assert not {"deployment_speed", "ejection_delay"} & set(checks)
    assert data["flight_facts"]["deployment_speed"] is not None   # the charge still fires, in the flight's facts
    from windtunnel.present.report_summary import _flight_facts
    from windtunnel.studies.assess import assess
    (said,) = [line for line in _flight_facts(assess(windtunnel.load(write_design(text)))) if line.startswith("Flight")]
    assert "deploys" not in said and "no recovery device: it lands at" in said   # the report's summary alike


def test_a_parachute_ten_times_its_size_warns_of_the_drift(run_cli, write_design):
    """3000 for 300 mm: it landed at 0.3 m/s, "pass", a drift of kilometres in a breeze. The descent goes as
    1/D (memo eq. 26): ten times the canopy, a tenth of the 3.0 m/s; the drift is the fall's time in the safety
    code's 20 mph (at 10 m, on the flights' wind profile)."""
    _, checks = run(run_cli, write_design, variant("diameter = 300", "diameter = 3000"))
    slow = checks["descent_rate"]
    assert slow["status"] == "warn" and slow["limit"] == 1.5 and slow["comparison"] == "at_least"
    _, normal = run(run_cli, write_design, BASE)
    assert slow["value"] == pytest.approx(normal["descent_rate"]["value"] / 10, rel=0.02)
    apogee = float(slow["message"].split("from its ")[1].split(" m apogee")[0])
    drift = float(slow["message"].split("drifts about ")[1].split(" km")[0])
    u10, p = 20 * 0.44704, 1 / 7   # on the flights' power-law profile (flight/wind.py), held above 274 m

    def u(z):
        return u10 * (min(max(z, 0.5), 274.0) / 10.0) ** p
    top = min(apogee, 274.0)
    lifted = 0.5 * u(0.5) + u10 * 10 / (1 + p) * ((top / 10) ** (1 + p) - 0.05 ** (1 + p)) \
        + max(apogee - 274, 0) * u(274)
    assert drift == pytest.approx(lifted / slow["value"] / 1000, abs=0.06)
    assert f"a {3000 * slow['value'] / 4.5:.4g} mm parachute would give 4.5 m/s" in slow["message"]   # D ∝ 1/V


def test_late_ejection_warns_on_delay_and_deployment_speed(run_cli, write_design):
    # (a designation naming another delay beside it is refused since: test_motor_slips)
    data, checks = run(run_cli, write_design, variant('designation = "C6-5"', 'designation = "C6"\ndelay = 12'))
    # (a 12 s delay no C6 is made with: a fail of its own since, test_a_delay_the_motor_is_not_made_with_is_said)
    assert checks["ejection_delay"]["status"] == "fail" and "so long a delay" in checks["ejection_delay"]["message"]
    assert checks["ejection_delay"]["value"] > 1 and checks["ejection_delay"]["unit"] == "s"   # after apogee
    assert checks["deployment_speed"]["status"] == "warn"
    assert checks["deployment_speed"]["value"] > 25


def test_incomplete_model_is_incomplete_never_a_margin_verdict(run_cli, write_design):
    """A design that says parts of it are not described (as an export of what the model lacks does)."""
    path = write_design('incomplete = ["the nose weight is not described"]\n' + BASE)
    code, out, _ = run_cli("analyze", path, "--json")
    data = json.loads(out)
    assert data["verdict"] == "incomplete" and data["ready"] == "incomplete" and data["envelope"] is None
    assert data["incomplete"] == ["the nose weight is not described"]
    names = {c["name"] for c in data["checks"]}
    assert "coverage" in names and not names & {"margin_launch", "margin_burnout", "envelope", "overstable"}
    assert run_cli("analyze", path, "--check")[0] == 1
    assert data["launch"]["margin_cal"] is None   # no margin for a program reading the JSON either
    margin = windtunnel.analyze(windtunnel.load(path)).launch_margin.calibers   # what the model computed
    code, out, _ = run_cli("analyze", path)
    assert "not assessed" in out and f"{margin:.2f} cal" not in out
    assert "ready: INCOMPLETE" in out



def test_no_motor_is_never_go(run_cli, write_design):
    data, checks = run(run_cli, write_design, BASE.split("[motor]")[0] + BASE.split("mount_diameter = 18\n")[1])
    assert data["motor"] is None and data["verdict"] in ("stable", "overstable")
    assert checks["motor"]["status"] == "warn" and data["ready"] == "incomplete"
    assert "rail_exit_speed" not in checks and data["envelope"]["max_crosswind"] is None


def test_margin_at_the_angle_of_attack_a_flight_in_wind_reaches(run_cli):
    """analyze --wind: the margin at the largest α the rigid flight in that wind reaches after rail exit,
    against the same flight from `fly` and the CP from `analyze --alpha` at that angle and at the flight's Mach
    there (not the analysis's --mach: the CP at Mach 0.9 read 1.53 cal of a flight at Mach 0.06 that keeps 1.30)."""
    from windtunnel.flight.trajectory import Launch
    from windtunnel.flight.wind import Wind
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--wind", "5 m/s", "--json")
    assert code == 0, err
    flight = json.loads(out)
    flight = flight.get("flight", flight)
    alpha_max = flight["alpha_max_deg"]
    assert 5 < alpha_max < 30
    dyn = windtunnel.fly(EXAMPLES / "alpha.toml", Launch(wind=Wind(speed=5.0))).dynamics
    assert math.degrees(dyn.alpha_max) == pytest.approx(alpha_max, abs=1e-9)   # the flight fly showed
    assert 0.03 < dyn.alpha_max_mach < 0.1   # just off the rail, far from the analysis's Mach 0.3
    for mach in ("0.3", "0.9"):   # whatever the analysis's Mach, the check is at the flight's
        code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--wind", "5 m/s", "--json", "--mach", mach)
        assert code == 0, err
        shown = {c["name"]: c for c in json.loads(out)["checks"]}["margin_in_wind"]
        assert f"(Mach {dyn.alpha_max_mach:.2f})" in shown["message"]
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--wind", "5 m/s", "--json",
                             "--alpha", f"{alpha_max!r}", "--mach", f"{dyn.alpha_max_mach!r}")
    assert code == 0, err
    data = json.loads(out)
    check = {c["name"]: c for c in data["checks"]}["margin_in_wind"]
    rail_cg = data["envelope"]["states"]["rail_exit"]["cg"]
    expected = (data["cp_at_alpha"]["cp"] - rail_cg) / data["reference_diameter"]
    assert check["value"] == pytest.approx(expected, abs=1e-9)
    assert check["status"] == ("pass" if expected >= 1 else "warn")
    assert f"{alpha_max:.1f}°" in check["message"] and check["value"] == shown["value"]
    # No wind given: no such check; an unstable rocket tumbles in wind and fails it.
    code, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml", "--json")
    assert "margin_in_wind" not in {c["name"] for c in json.loads(out)["checks"]}
    code, out, _ = run_cli("analyze", EXAMPLES / "unstable.toml", "--wind", "3 m/s", "--json")
    check = {c["name"]: c for c in json.loads(out)["checks"]}["margin_in_wind"]
    assert check["status"] == "fail" and check["value"] is None and check["value_text"] == "tumbles"


def test_the_envelope_fails_in_a_stated_wind_above_its_own_and_says_what_the_flight_keeps(run_cli, tmp_path):
    """The pods .ork: the envelope says "fly only in winds below 1.5 m/s at 10 m", and the flight in 2 m/s keeps
    1.06 cal. It read GO with the envelope warning: a page that says not to fly in the day's stated wind now says
    NO-GO (the old behaviour, pinned here, was the wrong one), the envelope naming the day's wind and what the
    flight keeps (a static estimate, the whole wind across the rocket at rail exit). Both at 10 m: alpha.toml on a
    0.4 m rail was said so of a 6 m/s flight against "below 4.6 m/s" at the rail's top (7.0 m/s at 10 m). In a
    wind below its limit it warns as before, against the code's 20 mph."""
    def run(*args, design=ROOT / "tests" / "data" / "ork" / "pods-airframes-and-winglets.ork"):
        code, out, err = run_cli("analyze", design, "--json", *args)
        assert code == 0, err
        return json.loads(out)

    def checks(*args):
        return {c["name"]: c for c in run(*args)["checks"]}
    doc = run("--wind", "2 m/s")
    c = {c["name"]: c for c in doc["checks"]}
    envelope, flown = c["envelope"], c["margin_in_wind"]
    assert envelope["status"] == "fail" and flown["status"] == "pass" and doc["ready"] == "no-go"
    assert 2 > envelope["value"] and envelope["fail_limit"] == 2.0 and envelope["limit"] > 8.9, envelope
    assert "The day's 2 m/s wind at 10 m is above it: no-go in this wind" in envelope["message"]
    assert "static estimate" in envelope["message"] and "turns into it" in envelope["message"]
    assert f"keeps {flown['value']:.2f} cal, but" in envelope["message"]
    assert checks("--wind", "1 m/s")["envelope"]["status"] == "warn"   # below its own limit: the code's warns
    assert "static estimate" not in checks("--wind", "1 m/s")["envelope"]["message"]
    assert "static estimate" not in checks("--wind", "4 m/s")["envelope"]["message"]   # (its flight fails too)
    assert "static estimate" not in checks()["envelope"]["message"]
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--rail", "0.4 m", "--wind", "6 m/s", "--json")
    short = {c["name"]: c for c in json.loads(out)["checks"]}["envelope"]
    assert short["value"] > 6 and "static estimate" not in short["message"], short


def test_at_a_measured_cg_the_flight_in_wind_pitches_about_it(run_cli):
    """analyze --cg --wind judged the margin at the measured CG but flew the rocket balanced where its parts put
    it: a CG measured 1 mm behind the CP (unstable) flew nose first, and a mesh balanced at --cg flew its uniform
    solid's CG (a tumble that fly, placing the mesh's mass, did not fly). The flight now pitches about it."""
    from windtunnel.lumped import balanced
    from windtunnel.mass import at_time
    alpha = windtunnel.load(EXAMPLES / "alpha.toml")
    moved = balanced(alpha, 0.2)
    assert at_time(moved).cg == pytest.approx(0.2, abs=1e-12)
    assert at_time(moved).mass == pytest.approx(at_time(alpha).mass, rel=1e-12)
    cp = windtunnel.analyze(alpha).aero.cp
    code, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml", "--cg", f"{1000 * cp + 1:.3f} mm", "--wind", "4 m/s",
                           "--json")
    check = {c["name"]: c for c in json.loads(out)["checks"]}["margin_in_wind"]
    assert check["value_text"] == "tumbles", check
    mesh = (ROOT / "meshes" / "alpha.stl", "--mass", "30 g", "--cg", "200 mm", "--with",
            ROOT / "meshes" / "extras" / "alpha.toml", "--wind", "5 m/s", "--json")
    code, out, err = run_cli("fly", *mesh)
    assert code == 0, err
    alpha_max = json.loads(out)["flight"]["alpha_max_deg"]
    code, out, err = run_cli("analyze", *mesh)
    check = {c["name"]: c for c in json.loads(out)["checks"]}["margin_in_wind"]
    assert f"α {alpha_max:.1f}°" in check["message"], (alpha_max, check)


def test_in_wind_the_recovery_checks_are_that_flights(run_cli):
    """analyze --wind: the recovery facts (and so their checks) are the rigid flight's in that wind, the one
    `fly --wind` gives, not a second flight in still air."""
    _, out, _ = run_cli("fly", EXAMPLES / "alpha.toml", "--wind", "5 m/s", "--json")
    flight = json.loads(out)["flight"]
    _, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml", "--wind", "5 m/s", "--json")
    facts = json.loads(out)["flight_facts"]
    for key in ("deployment_speed", "descent_rate", "ideal_delay", "max_speed"):
        assert facts[key] == pytest.approx(flight[key], rel=1e-9), key
    _, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml", "--json")
    assert json.loads(out)["flight_facts"]["deployment_speed"] != pytest.approx(facts["deployment_speed"], rel=1e-3)


@pytest.mark.parametrize("diameter, status, words", [
    (30, "fail", 'is its diameter in cm, not the file\'s mm? As "30 cm" it would land at 3.0 m/s'),
    (150, "warn", "would give 4.5 m/s"),       # too small, but no unit reads it right: the warning as before
    (300, "pass", "under the parachute"),
    # 0.3 (meant 0.3 m): it sinks past Mach 3, so its flight to landing cannot be flown; the recovery checks were
    # left out and it read GO, "every check passes"
    (0.3, "fail", 'It would sink at 3043.3 m/s under a 0.3 mm parachute: is its diameter in m, not the file\'s mm?'),
])
def test_a_parachute_written_in_another_unit_is_no_go(run_cli, tmp_path, diameter, status, words):
    """The Alpha's 300 mm canopy written "30" (meant 30 cm) lands it at 30 m/s (memo eq. 26): that was GO
    with a warning. The descent goes as 1/D, so 30 cm would give 3.0 m/s: the slip is named."""
    text = (EXAMPLES / "alpha.toml").read_text()
    assert "diameter = 300 " in text
    path = tmp_path / "chute.toml"
    path.write_text(text.replace("diameter = 300 ", f"diameter = {diameter} ", 1))
    code, out, _ = run_cli("analyze", path, "--json")
    data = json.loads(out)
    check = next(c for c in data["checks"] if c["name"] == "descent_rate")
    assert check["status"] == status and words in check["message"]
    assert (data["ready"] == "no-go") == (status == "fail")


def test_a_canopy_slip_in_a_wind_flight_names_the_unit_that_fits(run_cli, tmp_path):
    """0.3 (meant 0.3 m) flown in a 5 m/s wind lands at 85 m/s, the body's drag beside so small a canopy setting it:
    "As "0.3 in" it would land at 3.3 m/s" scaled that by 25.4, though 0.3 in (7.6 mm) lands at 75 m/s."""
    text = (EXAMPLES / "alpha.toml").read_text()
    path = tmp_path / "chute.toml"
    path.write_text(text.replace("diameter = 300 ", "diameter = 0.3 ", 1))
    code, out, _ = run_cli("analyze", path, "--wind", "5 m/s", "--json")
    check = next(c for c in json.loads(out)["checks"] if c["name"] == "descent_rate")
    assert check["status"] == "fail" and check["value"] < 200, check
    assert 'is its diameter in m, not the file\'s mm? As "0.3 m" it would land at 3.0 m/s' in check["message"]


# The Alpha's lengths (mm) as a design file of another unit writes them; its parachute's diameter left to each test
ALPHA_LENGTHS = ("length", "diameter", "thickness", "root_chord", "tip_chord", "span", "sweep", "position",
                 "mount_diameter", "inner_diameter")


def alpha_in(unit: str, chute: str, recovery: str | None = None) -> str:
    """alpha.toml written in ``unit`` with its canopy's diameter ``chute`` (as typed, in that unit), or its whole
    [recovery] table replaced by ``recovery``."""
    from windtunnel.units import LENGTH
    text = (EXAMPLES / "alpha.toml").read_text()
    assert 'length = "mm"' in text and "\ndiameter = 300 " in text
    text = text.replace("\ndiameter = 300 ", "\ndiameter = CHUTE ", 1).replace('length = "mm"', f'length = "{unit}"')
    keys = "|".join(ALPHA_LENGTHS)
    text = re.sub(rf"^({keys}) = ([0-9.]+)", lambda m: f"{m[1]} = {float(m[2]) * 0.001 / LENGTH[unit]:.6g}", text,
                  flags=re.M).replace("CHUTE", chute)
    if recovery is not None:
        head = text.index("[recovery]")
        text = text[:head] + recovery + text[text.index("[[lug]]"):]
    return text


def descent_of(run_cli, tmp_path, text: str, *args) -> tuple[dict, dict]:
    """(analyze's JSON, its checks by name) for the design ``text``."""
    path = tmp_path / "chute.toml"
    path.write_text(text)
    code, out, err = run_cli("analyze", path, "--json", *args)
    assert code in (0, 1), err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


def dual(drogue: str, main: str) -> str:
    """A dual deploy's two [[recovery]] tables: ``drogue`` at apogee, ``main`` at 100 m (diameters as typed)."""
    return (f'[[recovery]]\nkind = "parachute"\ndiameter = {drogue}\ncd = 0.8\n\n[[recovery]]\nkind = "parachute"\n'
            f'diameter = {main}\ncd = 0.8\ndeploy = "altitude"\ndeploy_altitude = "100 m"\n\n')


def test_a_drogue_cd_above_any_canopys_is_judged_at_the_highest_real_one(run_cli, tmp_path):
    """A drogue's cd speeds or slows the fall to the main. The supersonic example with a 160 mm drogue at the memo's
    1.3 (on its nominal diameter, where no canopy passes 0.95) opened its 1.2 m main at 28.8 m/s, a warning (GO); at
    0.95 it opens at 33.7 m/s, over a high-power rocket's 30: a no-go. The Alpha's 34 mm drogue at 1.3 passed its
    main at 21 m/s, which at 0.8 is 27: a warning now. v ∝ 1/√cd (memo eq. 26), the drogue taken as all the drag."""
    text = (EXAMPLES / "supersonic.toml").read_text()
    head = text.rindex("[recovery]")
    hp = text[:head] + dual("160", "1200").replace('"parachute"\ndiameter = 160\ncd = 0.8',
                                                    '"parachute"\ndeploy = "apogee"\ndiameter = 160\ncd = CD', 1)
    _, plain = descent_of(run_cli, tmp_path, hp.replace("cd = CD", "cd = 0.95"))
    data, high = descent_of(run_cli, tmp_path, hp.replace("cd = CD", "cd = 1.3"))
    c = high["main_opening"]
    assert c["status"] == "fail" and data["ready"] == "no-go", c
    at_most = float(c["message"].split("at 0.95 at ")[1].split(" m/s")[0])
    assert at_most == pytest.approx(c["value"] * math.sqrt(1.3 / 0.95), rel=0.01)
    assert at_most == pytest.approx(plain["main_opening"]["value"], rel=0.03)   # flown at 0.95: the scaling's side
    assert "drogue's measured cd" not in plain["main_opening"]["message"]
    drogue_at_memo_cd = dual("34", "450").replace("cd = 0.8", "cd = 1.3", 1)
    _, model = descent_of(run_cli, tmp_path, alpha_in("mm", "300", drogue_at_memo_cd))
    assert model["main_opening"]["status"] == "warn" and "at 0.8 the main opens at about" in \
        model["main_opening"]["message"], model["main_opening"]


@pytest.mark.parametrize("drogue, main, name, status, words", [
    # a 0.45 mm main (meant 0.45 m) beside a 100 mm drogue: it lands on the drogue, at 9.1 m/s; it read GO with
    # "a 0.913 mm parachute gives 4.5 m/s"
    ("100", "0.45", "descent_rate", "fail",
     'under a 100 mm drogue and a 0.45 mm main: is the main\'s diameter in m, not the file\'s mm? As "0.45 m" it '
     'would land at 2.0 m/s'),
    ("100", "45", "descent_rate", "fail", 'is the main\'s diameter in cm, not the file\'s mm? As "45 cm"'),
    ("100", "450", "descent_rate", "pass", "It lands at 2.0 m/s"),
    # a 10 mm drogue (meant 10 cm): the main opens at 92 m/s
    ("10", "450", "main_opening", "fail", 'is its diameter in cm, not the file\'s mm? As "10 cm" it would sink at '
                                          '9.1 m/s to the main'),
    # a 0.1 mm drogue (meant 0.1 m): past Mach 3 under it, the flight cannot be flown
    ("0.1", "450", "main_opening", "fail", 'is its diameter in m, not the file\'s mm? As "0.1 m"'),
])
def test_a_dual_deploys_main_or_drogue_in_another_unit_is_named(run_cli, tmp_path, drogue, main, name, status,
                                                               words):
    data, checks = descent_of(run_cli, tmp_path, alpha_in("mm", "300", dual(drogue, main)))
    assert checks[name]["status"] == status and words in checks[name]["message"], checks[name]
    assert (data["ready"] == "no-go") == (status == "fail")


def test_a_dual_deploys_main_for_the_goal_is_sized_beside_its_drogue(run_cli, tmp_path):
    """A 120 mm main beside a 100 mm drogue was told "a 138 mm parachute gives 4.5 m/s", scaled as if it landed
    alone: the drogue stays open beside it (C_D·S ∝ 1/V², memo eq. 26), so the main named is the one that does."""
    _, checks = descent_of(run_cli, tmp_path, alpha_in("mm", "300", dual("100", "110")))
    said = checks["descent_rate"]
    assert said["status"] == "warn" and said["value"] > 6, said
    goal = re.search(r"an? ([0-9.]+) mm parachute would give 4.5 m/s", said["message"])[1]
    _, checks = descent_of(run_cli, tmp_path, alpha_in("mm", "300", dual("100", goal)))
    assert checks["descent_rate"]["value"] == pytest.approx(4.5, abs=0.1)


@pytest.mark.parametrize("unit, chute, status, words", [
    # 300 typed in an inch file (meant mm): a 7.6 m canopy on a 44 g rocket, 0.1 m/s and 28 km of drift; it warned
    ("in", "300", "fail", 'is its diameter in mm, not the file\'s in? As "300 mm" it would land at 3.0 m/s'),
    ("cm", "300", "fail", 'is its diameter in mm, not the file\'s cm? As "300 mm" it would land at 3.0 m/s'),
    ("mm", "3000", "warn", "(check its size)"),   # merely big: no smaller unit reads it right
    # an inch file's canopy far too small asks as a mm or cm file's does
    ("in", "0.3", "fail", 'is its diameter in m, not the file\'s in? As "0.3 m" it would land at 3.0 m/s'),
    ("in", "1", "fail", 'is its diameter in ft, not the file\'s in? As "1 ft" it would land at 3.0 m/s'),
    ("in", "3", "warn", "parachute would give 4.5 m/s"),   # 12 m/s: small, and no unit reads it right
    # 0.3 ft (meant 0.3 m) lands at 10 m/s: feet and metres are near (3.3×), a canopy merely small reads so too
    ("ft", "0.3", "warn", 'is its diameter in m, not the file\'s ft? As "0.3 m" it would land at 3.0 m/s'),
])
def test_a_parachute_in_another_unit_either_way_and_any_file_is_named(run_cli, tmp_path, unit, chute, status, words):
    data, checks = descent_of(run_cli, tmp_path, alpha_in(unit, chute))
    check = checks["descent_rate"]
    assert check["status"] == status and words in check["message"], check
    assert (data["ready"] == "no-go") == (status == "fail")


def test_a_tiny_canopys_sinking_speed_is_not_said_as_its_landing(run_cli, tmp_path):
    """A 0.3 cm canopy: analyze said "It lands at 304.3 m/s", the memo's eq. 26 under the canopy alone, and fly "it
    lands at 3043.3 m/s" for 0.3 mm beside its own flown 86 m/s. The canopy's sinking speed is said as that, the
    landing as the flight has it (fly: beside analyze's question of the unit, which it says too)."""
    _, checks = descent_of(run_cli, tmp_path, alpha_in("cm", "0.3"))
    said = checks["descent_rate"]["message"]
    assert said.startswith("It would sink at 304.3 m/s under a 0.3 cm parachute") and "lands at 304" not in said
    path = tmp_path / "chute.toml"
    path.write_text(alpha_in("mm", "0.3"))
    code, out, _ = run_cli("fly", path)
    landing = float(re.search(r"descent rate +([0-9.]+) m/s", out)[1])
    assert landing < 200 and f"It lands at {landing:.1f} m/s under a 0.3 mm parachute, which alone would sink it " \
        "at 3043.3 m/s (memo eq. 26): is its diameter in m, not the file's mm?" in out
    assert "lands at 3043" not in out


def test_a_flight_to_landing_that_cannot_be_flown_is_a_no_go_said():
    """Whatever stops the recovery flight (here a motor curve too strong for the Mach range) is a failed check
    naming it, not recovery checks left out of a GO."""
    from windtunnel.checks.recovery import _unflown_recovery
    alpha = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml"))
    check = _unflown_recovery(alpha, "the flight reaches Mach 4")
    assert (check.name, check.status) == ("recovery", "fail") and "the flight reaches Mach 4" in check.message


@pytest.mark.parametrize("diameter, status, words", [
    # 6.6 m/s: small; as 60 in, 2.6 m/s would be further off. The canopy fitted is named as the one it lands
    # under, the size for 4.5 m/s as one that would give it (an RSO read "a 280 mm parachute gives" as the fitted one)
    (60, "warn", "m/s under the parachute: a"),
    (30, "fail", 'is its diameter in in, not the file\'s cm? As "30 in"'),   # 13 m/s, as inches 5.2 m/s
    # 9.7 m/s: in inches 3.8 m/s, nearer the goal, but a canopy a little small reads so too (2.54×): a warning
    (40, "warn", 'is its diameter in in, not the file\'s cm? As "40 in"'),
])
def test_a_canopy_a_little_small_is_not_called_a_unit_slip(run_cli, tmp_path, diameter, status, words):
    """The bundled big_vonkarman.toml (a cm file) lands at 6.6 m/s under its 60 cm canopy: a warning naming
    the canopy for 4.5 m/s, not a no-go asking whether it meant 60 in (2.6 m/s, further from the goal; V ∝ 1/D,
    memo eq. 26). Half that canopy, 13 m/s, reads better as inches and is named so."""
    text = (EXAMPLES / "big_vonkarman.toml").read_text()
    assert "diameter = 60\n" in text
    path = tmp_path / "big.toml"
    path.write_text(text.replace("diameter = 60\n", f"diameter = {diameter}\n", 1))
    code, out, _ = run_cli("analyze", path, "--json")
    check = next(c for c in json.loads(out)["checks"] if c["name"] == "descent_rate")
    assert check["status"] == status and words in check["message"], check["message"]
    if "under the parachute" in words:   # and the size that would give 4.5 m/s: V ∝ 1/D (memo eq. 26)
        goal = re.search(r"an? ([0-9.]+) cm parachute would give 4.5 m/s", check["message"])[1]
        assert float(goal) == pytest.approx(diameter * check["value"] / 4.5, rel=0.005)



def test_a_rail_no_longer_than_the_aft_guide_stands_above_the_tail_is_named():
    # Alpha's lug ends 200 mm from the nose tip: on a rail no longer than the body behind it, it is never guided.
    from windtunnel.checks import assess
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    reach = rocket.length - (0.150 + 0.050)
    short = assess(windtunnel.analyze(rocket), rail_length=0.9 * reach)
    speed = next(c for c in short.checks if c.name == "rail_exit_speed")
    assert speed.status == "fail" and short.ready == "no-go"   # no rigid guidance at all (NAR safety code 6)
    assert f"{reach:.3g} m above the tail" in speed.message and f"{0.9 * reach:.3g} m rail" in speed.message
    assert any("never guides it" in line for line in short.extras["summary_lines"])   # where rail exit is shown
    longer = assess(windtunnel.analyze(rocket), rail_length=1.1 * reach)
    assert not any("never guides it" in c.message for c in longer.checks)
    assert not any("never guides it" in line for line in longer.extras["summary_lines"])


def test_an_analysis_changed_is_the_one_replace_makes():
    """``analysis.changed``, the assessment's cheap copy, gives the Analysis ``dataclasses.replace`` gives, leaves the
    one it is given as it was, and refuses a field an Analysis does not have."""
    import dataclasses

    from windtunnel.analysis import changed
    a = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml"))
    new = changed(a, verdict="marginal", ready="go")
    assert type(new) is type(a) and new == dataclasses.replace(a, verdict="marginal", ready="go")
    assert all(getattr(new, f.name) is getattr(a, f.name) for f in dataclasses.fields(a)
               if f.name not in ("verdict", "ready"))
    assert (a.verdict, a.ready) != ("marginal", "go")
    with pytest.raises(TypeError):
        changed(a, no_such_field=1)


def test_a_check_that_starts_with_a_file_path_keeps_the_path_as_written(run_cli, tmp_path, monkeypatch):
    """A motor file whose times go back: analyze's motor_curve row said "M/nonincr.eng: the thrust curve's times
    go back…", a path that does not exist on Linux. A first word that is a path or file name is left as it is."""
    from windtunnel.sentences import capitalised
    folder = tmp_path / "m"
    folder.mkdir()
    (folder / "nonincr.eng").write_text("C6 18 70 0-3-5-7 0.0108 0.0231 ES\n0.5 10.0\n0.4 10.0\n1.5 0.0\n")
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", "m/nonincr.eng", "--json")
    assert code == 0, err
    check = next(c for c in json.loads(out)["checks"] if c["name"] == "motor_curve")
    assert check["message"].startswith("m/nonincr.eng: the thrust curve's times go back at line 3")
    assert [capitalised(t) for t in ("alpha.toml: x", r"C:\r\x.ork y", "the rocket")] == \
        ["alpha.toml: x", r"C:\r\x.ork y", "The rocket"]


def test_a_delay_the_motor_is_not_made_with_is_said(run_cli, tmp_path):
    """`[motor] delay = 5.4` on a C6 (made with 0, 3, 5 and 7 s) was flown and passed, and supersonic.toml's
    `delay = 18` on a J540R (0, 6, 10, 14 s or plugged) passed beside "best offered 14 s". A delay between the
    offered ones warns (only a reload's can be drilled shorter: the single-use C6's cannot); one longer than any
    fails; an offered one is silent of it."""
    text = (EXAMPLES / "alpha.toml").read_text()
    assert 'file = "Estes_C6.eng"' in text

    def check(delay):
        path = tmp_path / f"d{delay}.toml"
        path.write_text(text.replace('file = "Estes_C6.eng"', f'designation = "C6"\ndelay = {delay}'))
        code, out, err = run_cli("analyze", path, "--json")
        assert code == 0, err
        return {c["name"]: c for c in json.loads(out)["checks"]}["ejection_delay"]
    between, longer, offered = check(5.4), check(8), check(5)
    said = "made with 0, 3, 5, 7 s delays, not 5.4 s: a single-use motor's delay cannot"
    assert between["status"] == "warn" and said in between["message"]
    assert longer["status"] == "fail" and "no motor of it has so long a delay" in longer["message"]
    assert offered["status"] == "pass" and "made with" not in offered["message"]


def test_a_flight_weathercocked_far_over_by_burnout_is_warned_or_no_go(run_cli, tmp_path):
    """An overstable Alpha (big fins, a nose weight) in 8 m/s turned 36° into the wind by burnout (61° from the
    vertical off a 25° rail: apogee 71 m, ejecting 43 m up at 31 m/s), and analyze said GO. flight_path reads the
    turn from the rail in the flight in the wind: past 30° it warns, past 45° it fails. The rail's own lean adds to
    the path's tilt from the vertical, judged against the same 45°: the 36° turn off the 25° rail (61° from the
    vertical) fails on it, as the plain Alpha at 20 mph off a legal 30° rail (47°: apogee 219 m, 379 m in still air)
    did, GO; at 10 mph off that rail (42°) it passes."""
    from conftest import overstable_alpha
    text, big = (EXAMPLES / "alpha.toml").read_text(), overstable_alpha()

    def path_check(design, *args):
        code, out, err = run_cli("analyze", design, "--json", *args)
        assert code == 0, err
        return {c["name"]: c for c in json.loads(out)["checks"]}.get("flight_path")
    path = tmp_path / "over.toml"
    path.write_text(big)
    upright = path_check(path, "--wind", "8 m/s")
    assert upright["status"] == "warn" and 30 < upright["value"] < 45, upright
    tilted = tmp_path / "tilted.toml"
    tilted.write_text(big + '\n[launch]\nrail_angle = 25\nwind = "8 m/s"\n')
    leaning = path_check(tilted)
    assert leaning["status"] == "fail" and leaning["limit"] == 45 and 50 < leaning["value"] < 70
    turned = re.search(r"turned (\d+)° into the wind from its rail \((\d+)° from the vertical\)", leaning["message"])
    assert abs(int(turned[1]) - upright["value"]) < 3 and int(turned[2]) == round(leaning["value"]), leaning
    assert "past 45° from the vertical it climbs more sideways than up" in leaning["message"]
    heavier = tmp_path / "heavier.toml"
    heavier.write_text(big.replace("mass = 30\n", "mass = 60\n"))
    over = path_check(heavier, "--wind", "8.9 m/s")
    assert over["status"] == "fail" and over["value"] > 45 and "more sideways than up" in over["message"], over
    legal = tmp_path / "legal.toml"
    legal.write_text(text + '\n[launch]\nrail_angle = 30\nwind = "10 mph"\n')
    assert path_check(legal)["status"] == "pass"
    limit = path_check(legal, "--wind", "20 mph")
    assert limit["status"] == "fail" and limit["value"] > 45 and "(47° from the vertical)" in limit["message"], limit
    assert path_check(EXAMPLES / "alpha.toml") is None   # still air: no flight in the wind to read


def test_words_that_misled(run_cli, tmp_path):
    """The envelope of a rocket stable to 90° read "α up to none up to 90°"; supersonic.toml deploying at apogee
    on a 20° rail was told to deploy "nearer apogee"; a high ζ from a weak corrective moment read "sluggish,
    weathercocks"."""
    from windtunnel.flight.body import Stability
    from conftest import overstable_alpha
    over = tmp_path / "over.toml"
    over.write_text(overstable_alpha())
    code, out, _ = run_cli("analyze", over, "--json")
    envelope = next(c for c in json.loads(out)["checks"] if c["name"] == "envelope")
    assert envelope["message"].endswith("in any crosswind at rail exit (at every α to 90°)."), envelope
    tilted = tmp_path / "ss20.toml"
    tilted.write_text((EXAMPLES / "supersonic.toml").read_text() + '\n[launch]\nrail_angle = 20\nwind = "0.5 m/s"\n')
    code, out, err = run_cli("analyze", tilted, "--json")
    opening = next(c for c in json.loads(out)["checks"] if c["name"] == "deployment_speed")
    assert opening["status"] == "fail" and "nearer apogee" not in opening["message"] and "a drogue" in \
        opening["message"], opening
    weak = Stability("rail_exit", 0.1, 15.0, 1e-4, 0.01, 0.01, 0.0, 1e-3, 0.1, 0.11)
    assert weak.regime == "overdamped" and "weathercocks" not in weak.guidance


def test_a_flight_past_mach_0_8_says_its_fins_flutter_is_not_assessed(run_cli):
    """A balsa fin at Mach 2 got GO with no word of flutter: past FLUTTER_MACH it is said, with the max Mach."""
    from windtunnel.checks.margins import FLUTTER_MACH
    fast = json.loads(run_cli("analyze", EXAMPLES / "supersonic.toml", "--json")[1])
    check = next(c for c in fast["checks"] if c["name"] == "fin_flutter")
    mach = next(c for c in fast["checks"] if c["name"] == "margin_max_mach")["message"]
    assert check["status"] == "warn" and check["value"] > FLUTTER_MACH
    assert f"Mach {check['value']:.2f}" in mach and "NACA TN 4197" in check["message"]
    slow = json.loads(run_cli("analyze", EXAMPLES / "alpha.toml", "--json")[1])
    assert not any(c["name"] == "fin_flutter" for c in slow["checks"])
    code, out, err = run_cli("fly", EXAMPLES / "supersonic.toml")   # fly says it in the same words
    assert code == 0 and f"warning: {check['message']}" in out, err
    assert "fin flutter" not in run_cli("fly", EXAMPLES / "alpha.toml")[1]


def test_tube_fins_past_mach_0_8_are_said_not_assessed_too(run_cli, write_design):
    text = (EXAMPLES / "supersonic.toml").read_text()
    start, end = text.index("[[fins]]"), text.index('material = "fibreglass"   # G10')
    tubes = text[:start] + '[[tube_fins]]\ncount = 6\nlength = 160\nthickness = 1.0\n' + text[end:]
    data = json.loads(run_cli("analyze", write_design(tubes), "--json")[1])
    check = next(c for c in data["checks"] if c["name"] == "fin_flutter")
    assert check["value"] > 1 and "its 1 mm tube fins' walls '6 tube fins'" in check["message"]


def test_the_delay_flown_when_none_is_given_is_said_so(run_cli, write_design):
    """analyze flies the offered delay closest to apogee when none is given, as fly does, and says so."""

    def delay_check(path):
        data = json.loads(run_cli("analyze", path, "--json")[1])
        return next(c for c in data["checks"] if c["name"] == "ejection_delay")["message"]
    assert "(none given: the C6's closest to apogee, flown)" in delay_check(EXAMPLES / "alpha.toml")
    given = write_design((EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"',
                                                                       'designation = "C6-5"'))
    assert "none given" not in delay_check(given)


@pytest.mark.parametrize("cg, status, words", [
    ("205 mm", "warn", "from a crosswind of 16.3 m/s at 10 m (11.6 m/s at the rail's top, at rail exit), above the "
                       "wind limit 8.9 m/s at 10 m, 6.4 m/s at the rail's top, the CP passes ahead"),
    ("215 mm", "fail", "from a crosswind of 7.2 m/s at 10 m (5.1 m/s at the rail's top, at rail exit) the CP passes "
                       "ahead of the CG"),
])
def test_a_margin_short_at_zero_alpha_fails_the_envelope_only_where_a_crosswind_within_the_limit_turns_it(
        run_cli, cg, status, words):
    """As every envelope: a fail where a crosswind within the wind limit makes it unstable, else a warning (it
    failed whatever the crosswind, and said "from a inf m/s crosswind" of one stable to 90°)."""
    data = json.loads(run_cli("analyze", EXAMPLES / "alpha.toml", "--cg", cg, "--json")[1])
    check = next(c for c in data["checks"] if c["name"] == "envelope")
    assert check["status"] == status and "already at α = 0" in check["message"] and words in check["message"]


def test_the_envelope_line_of_a_margin_short_at_zero_alpha_says_so(run_cli):
    """It said "the margin stays ≥ 2 cal up to α = 0.0°" of a rocket at 1.63 cal."""
    code, out, _ = run_cli("analyze", EXAMPLES / "alpha.toml", "--min-margin", "2")
    assert code == 0 and "envelope: the margin is below 2 cal already at α = 0 (at launch)" in out
    assert "up to α = 0.0°" not in out


@pytest.mark.parametrize("number, article", [("87.14", "an"), ("800", "an"), ("11", "an"), ("18.5", "an"),
                                             ("11000", "an"), ("110", "a"), ("1232", "a"), ("300", "a"), ("1.8", "a")])
def test_a_size_gets_the_article_it_is_read_aloud_with(number, article):
    """The goal parachute was "a 87.14 cm parachute"."""
    from windtunnel.sentences import article as _article
    assert _article(number) == article


def test_mach_shows_the_cp_there_but_does_not_move_the_go_no_go(run_cli, write_design):
    """The Alpha with 30 mm fins is no-go at 0.99 cal; `--mach 0.9` moved its fins' lift aft and read 1.20 cal, GO,
    for a rocket flying at Mach 0.4 (and --mach 2.5 failed a two-stage flying at Mach 0.46). The verdict shows the
    margin at --mach; the go / no-go takes the launch and burnout states at Mach 0.3."""
    path = write_design(BASE.replace("span = 50", "span = 30"))
    base = json.loads(run_cli("analyze", path, "--json")[1])
    base_checks = {c["name"]: c for c in base["checks"]}
    assert base["ready"] == "no-go" and base_checks["margin_launch"]["status"] == "fail", base_checks
    for mach in ("0.9", "1.5"):
        data = json.loads(run_cli("analyze", path, "--json", "--mach", mach)[1])
        checks = {c["name"]: c for c in data["checks"]}
        assert data["launch"]["margin_cal"] > 1.0 and data["ready"] == "no-go", (mach, data["launch"])
        assert checks["margin_launch"]["value"] == base_checks["margin_launch"]["value"], mach
        assert "CP at Mach 0.3" in checks["margin_launch"]["message"]
        assert checks["margin_burnout"]["value"] == base_checks["margin_burnout"]["value"], mach


def test_a_small_parachute_on_a_cd_no_canopy_has_is_judged_at_the_highest_real_one(run_cli, write_design):
    """A 65 mm canopy at the memo's cd 1.3 landed at 11.0 m/s, a warning (GO), where at 0.95, the most any canopy
    has on its nominal diameter, it lands at 12.9 m/s: more than twice the 6 m/s, a no-go."""
    data, high = run(run_cli, write_design, variant("diameter = 300", "diameter = 65\ncd = 1.3"))
    c = high["descent_rate"]
    assert c["status"] == "fail" and data["ready"] == "no-go" and c["value"] < 12.0
    at_most = float(c["message"].split("Even at 0.95, the highest any canopy has, it lands at ")[1].split(" m/s")[0])
    _, real = run(run_cli, write_design, variant("diameter = 300", "diameter = 65\ncd = 0.95"))
    assert at_most == pytest.approx(real["descent_rate"]["value"], rel=0.02)
    assert real["descent_rate"]["status"] == "fail"


def test_a_measured_cg_far_from_the_designs_parts_warns(run_cli):
    """--cg 100 for the unstable example, whose parts balance at 240 mm (-1.98 cal), read STABLE 1.39 cal, GO with
    every check passing (the rso tester): a measurement that far off is a slip in it or in the design's masses."""
    from conftest import EXAMPLES
    code, out, err = run_cli("analyze", EXAMPLES / "unstable.toml", "--cg", "100", "--json")
    assert code == 0, err
    data = json.loads(out)
    found = {c["name"]: c for c in data["checks"]}["measured_cg"]
    assert found["status"] == "warn" and found["value"] == pytest.approx(140.2 / 41.6, abs=0.01)
    assert "is 140.2 mm (3.4 cal) ahead of the 240.2 mm the design's parts put it at" in found["message"]
    near = run_cli("analyze", EXAMPLES / "alpha.toml", "--cg", "180", "--json")[1]   # 0.3 cal from its 184.3 mm
    assert "measured_cg" not in {c["name"] for c in json.loads(near)["checks"]}


def test_a_margin_just_under_the_rule_is_not_shown_as_meeting_it():
    """0.9996 cal read "FAIL 1.00 cal ≥ 1 cal" and "only 1.00 calibers, below the 1-caliber rule" (the rso tester)."""
    from windtunnel.stability import margin_text, verdict
    assert margin_text(0.9996) == "0.9996" and margin_text(0.98) == "0.98" and margin_text(0.9949) == "0.99"
    assert "only 0.9996 calibers" in verdict(0.9996)[1]


def test_words_made_when_read_are_the_checks_own():
    """A check made by ``Check.said`` works out its value, limit and message only when one is read, once; it is
    then the check made with those words (equal, pickled and copied with them)."""
    import copy
    import pickle
    from dataclasses import replace
    from windtunnel.checks.check import Check

    made = []

    def texts():
        made.append(1)
        return "1.63 cal", "≥ 1 cal", "The margin at launch is 1.63 cal."
    eager = Check("margin_launch", "pass", "1.63 cal", "≥ 1 cal", 1.634, 1.0, "cal",
                  "The margin at launch is 1.63 cal.")
    lazy = Check.said("margin_launch", "pass", 1.634, 1.0, "cal", texts)
    assert (lazy.name, lazy.status, lazy.number) == ("margin_launch", "pass", 1.634) and not made
    assert lazy.message == eager.message and lazy.value == eager.value and lazy.limit == eager.limit
    assert made == [1] and lazy == eager
    again = Check.said("margin_launch", "pass", 1.634, 1.0, "cal", texts)
    assert pickle.loads(pickle.dumps(again)) == eager and copy.copy(Check.said(
        "margin_launch", "pass", 1.634, 1.0, "cal", texts)) == eager
    assert replace(Check.said("margin_launch", "pass", 1.634, 1.0, "cal", texts), status="fail") == \
        replace(eager, status="fail")
    with pytest.raises(AttributeError):
        lazy.not_a_field


def test_a_sweeps_row_makes_no_checks_words():
    """A study's row reads its checks' names, statuses and numbers: the margins', the envelope's, the motor's and the
    recovery's words (their digits beside each limit) are never made for it, and are what analyze shows when read."""
    from windtunnel.studies.assess import assess
    from windtunnel.studies.rows import analysis_row

    result = assess(windtunnel.load(EXAMPLES / "alpha.toml"))
    row = analysis_row(result)
    pending = {c.name for c in result.checks if "_texts" in vars(c)}
    assert {"margin_launch", "margin_rail_exit", "envelope", "rail_exit_speed", "thrust_to_weight", "descent_rate",
            "deployment_speed", "ejection_delay"} <= pending, pending
    assert row["failed_checks"] == "" and row["ready"] == "go"
    shown = {c.name: c.message for c in result.checks}
    assert shown["margin_launch"] == f"The margin at launch is {result.launch_margin.calibers:.2f} cal."
    assert shown["rail_exit_speed"].startswith("It leaves the 1 m rail at ")


def test_a_staged_sweeps_row_makes_no_checks_words():
    """A staged design's row: its upper configurations, judged beside the stack's row of a shell read solid where it
    has one (here none: its nose's wall is given), look for that row without making the other checks' words."""
    from windtunnel.studies.assess import Conditions, assess_file

    path = EXAMPLES / "two_stage.toml"
    result = assess_file(path, windtunnel.load(path), Conditions())
    pending = {c.name for c in result.checks if "_texts" in vars(c)}
    assert {"margin_launch", "rail_exit_speed", "thrust_to_weight", "descent_rate"} <= pending, pending
    assert any(c.name == "margin_stage_1" for c in result.checks)


def test_a_damping_ratio_between_0_3_and_1_is_not_said_to_return_without_oscillating():
    """ζ 0.5 (past Mandell's 0.3) read "overdamped: returns slowly, without oscillating"; a second-order system
    overshoots for every ζ below 1 (critical damping), so only ζ ≥ 1 is said to return without oscillating."""
    from windtunnel.flight.body import Stability
    heavy = Stability("rail_exit", 0.1, 15.0, 0.1, 0.01, 0.01, 0.0, 1e-3, 0.1, 0.11)   # ζ = 0.01/(2√1e-4) = 0.5
    assert 0.3 < heavy.damping_ratio < 1 and heavy.regime == "overdamped"
    assert "without oscillating" not in heavy.guidance and "oscillates" in heavy.guidance, heavy.guidance
    critical = Stability("rail_exit", 0.1, 15.0, 1e-4, 0.01, 0.01, 0.0, 1e-3, 0.1, 0.11)   # ζ = 15.8
    assert critical.damping_ratio >= 1 and "without oscillating" in critical.guidance
