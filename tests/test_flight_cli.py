"""``windtunnel fly`` and the rail-exit line of ``windtunnel analyze``."""
import json
import re

import pytest

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def test_fly_prints_the_flight_beside_the_hand_method(run_cli):
    code, out, err = run_cli("fly", ALPHA)
    assert code == 0, err
    for text in ("rail exit", "margin there", "apogee", "memo hand method", "best delay", "descent rate",
                 "landing", "eq. 26", "drag coefficient against Mach"):
        assert text in out


def test_the_rail_exit_cg_keeps_its_tenth_of_a_mm(run_cli):
    """Off a 36 in rail at 5° in 12 mph the Alpha's rail exit read "CG 183 mm, CP 223.3 mm" (:.4g drops 183.0's
    .0): every CG and CP of fly's margin rows now has analyze's digits, the JSON's rail-exit CG to 0.1 mm."""
    args = ("fly", ALPHA, "--motor", "C6-7", "--rail", "36 in", "--angle", "5", "--wind", "12 mph")
    code, out, err = run_cli(*args)
    assert code == 0, err
    rail_cg = json.loads(run_cli(*args, "--json")[1])["flight"]["rail_exit"]["cg"] * 1000
    assert f"(CG {rail_cg:.1f} mm, CP " in out, out
    margins = [line for line in out.splitlines() if "cal (CG " in line]
    assert len(margins) == 3 and all(re.search(r"\(CG \d+\.\d mm, CP \d+\.\d mm\)", m) for m in margins), margins


def test_fly_json_has_the_numbers(run_cli):
    code, out, _ = run_cli("fly", ALPHA, "--json", "--delay", "3")
    assert code == 0
    data = json.loads(out)
    f = data["flight"]
    assert f["delay"] == 3.0 and f["ejection_minus_apogee"] < 0        # 3 s is early for this C6 flight
    assert f["rail_exit"]["speed"] > 15 and f["rail_exit"]["guideline_ok"]
    assert f["apogee"]["altitude"] < data["hand_method"]["apogee_altitude"]
    assert f["descent_rate"] == f["terminal_speed_eq26"] or abs(f["descent_rate"] / f["terminal_speed_eq26"] - 1) < 1e-3
    assert data["motor"]["class"] == "C"


def test_fly_options(run_cli, tmp_path):
    plot = tmp_path / "flight.png"
    code, out, err = run_cli("fly", ALPHA, "--motor", "B4-4", "--rail", "36 in", "--angle", "10",
                             "--site-altitude", "1400 m", "--temperature", "30", "--cd", "0.5",
                             "--method", "memo", "--plot", plot)
    assert code == 0, err
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "B4" in out and "measured C_D 0.5" in out and "0.91 m" in out and "1400 m" in out
    assert not list(tmp_path.glob(".flight*"))     # no temporary file left behind


def test_fly_eject_apogee_and_none(run_cli):
    code, out, _ = run_cli("fly", ALPHA, "--eject", "apogee", "--json")
    f = json.loads(out)["flight"]
    assert code == 0 and abs(f["ejection_minus_apogee"]) < 1e-6
    code, out, _ = run_cli("fly", ALPHA, "--eject", "none", "--json")
    f = json.loads(out)["flight"]
    assert f["ejection"] is None and any("no ejection" in w for w in f["warnings"])
    # the memo's column has no parachute descent beside a fall with nothing open (it showed 3.04 m/s, eq. 26)
    code, out, _ = run_cli("fly", ALPHA, "--eject", "none")
    impact = next(line for line in out.splitlines() if "impact speed" in line)
    assert "nothing deployed" in impact and "eq. 26" not in impact


def test_fly_bad_input_is_one_line_and_exit_2(run_cli, write_design, tmp_path):
    for args, words in ((("--motor", "Q999"), "--motor"), (("--plot", tmp_path / "x.bmpx"), "--plot"),
                        (("--rail", "2 parsecs"), "--rail")):
        code, out, err = run_cli("fly", ALPHA, *args)
        assert code == 2 and words in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    motorless = write_design("""
        [[component]]
        kind = "nose"
        length = 0.1
        diameter = 0.03
        material = "PLA"
        """)
    code, _, err = run_cli("fly", motorless)
    assert code == 2 and "motor" in err


def test_analyze_gains_the_rail_exit(run_cli):
    code, out, _ = run_cli("analyze", ALPHA)
    assert code == 0 and "rail exit (1 m rail)" in out
    code, out, _ = run_cli("analyze", ALPHA, "--json", "--rail", "2 m")
    rail = json.loads(out)["rail_exit"]
    assert rail["rail_length"] == 2.0 and rail["speed"] > 20
    assert 0.5 < rail["margin_cal"] < 3


def test_fly_in_wind_reports_weathercocking_alpha_dynamics_and_drift(run_cli, tmp_path):
    plot = tmp_path / "wind.png"
    code, out, err = run_cli("fly", ALPHA, "--wind", "5 m/s", "--plot", plot)
    assert code == 0, err
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"        # with the α and ground-track panels
    for text in ("wind 5 m/s from 270°", "weathercocking", "into the wind", "angle of attack", "dynamic stability",
                 "well behaved", "ζ about 0.05–0.3", "towards 90°", "method rigid"):
        assert text in out, text
    code, out, _ = run_cli("fly", ALPHA, "--wind", "10 kn", "--wind-from", "180", "--json")
    data = json.loads(out)
    f = data["flight"]
    assert data["conditions"]["wind"]["speed"] == 10 * 1852 / 3600 and data["conditions"]["rail_bearing_deg"] == 180
    assert 300 < f["landing_distance"] < 5000                       # drifted north with a wind from the south
    assert min(f["landing_bearing_deg"], 360 - f["landing_bearing_deg"]) < 1
    assert f["alpha_rail_exit_deg"] > 5 and f["alpha_max_deg"] >= f["alpha_rail_exit_deg"]
    assert f["weathercock_deg"] > 0 and f["tumbled"] is None
    rail = f["dynamic_stability"]["rail_exit"]
    assert 0.05 < rail["damping_ratio"] < 0.3 and rail["natural_frequency"] > 1
    assert set(f["dynamic_stability"]) == {"rail_exit", "at_max_speed", "burnout"}


def test_fly_point_and_memo_keep_still_air_and_say_so(run_cli):
    for method in ("point", "memo"):
        code, out, _ = run_cli("fly", ALPHA, "--wind", "5 m/s", "--method", method, "--json")
        f = json.loads(out)["flight"]
        assert code == 0 and f["method"] == method and f["landing_distance"] < 1e-6
        assert any("still air" in w for w in f["warnings"]) and "alpha_rail_exit_deg" not in f


def test_fly_launch_table_and_options_over_it(run_cli, tmp_path):
    design = tmp_path / "alpha_launch.toml"
    design.write_text(ALPHA.read_text().replace("[motor]", '[launch]\nrail_length = "1.5 m"\nrail_angle = 5\n'
                                                'wind = "4 m/s"\nwind_from = 0\nwind_profile = "uniform"\n'
                                                'turbulence = "10%"\nseed = 3\n\n[motor]')
                      .replace('file = "Estes_C6.eng"', 'designation = "C6-5"'))
    code, out, err = run_cli("fly", design, "--json")
    assert code == 0, err
    c = json.loads(out)["conditions"]
    assert c["rail_length"] == 1.5 and c["rail_angle_deg"] == pytest.approx(5) and c["rail_bearing_deg"] == 0
    assert c["wind"] == {"speed": 4.0, "from_deg": 0.0, "profile": "uniform", "reference_height": 10.0,
                         "turbulence": 0.1, "seed": 3}
    code, out, _ = run_cli("fly", design, "--json", "--wind", "2", "--seed", "9", "--rail", "1 m")
    c = json.loads(out)["conditions"]
    assert c["wind"]["speed"] == 2.0 and c["wind"]["seed"] == 9 and c["rail_length"] == 1.0
    assert c["wind"]["from_deg"] == 0.0                   # the file's, not overridden


@pytest.mark.parametrize("point, degrees", [("W", 270.0), ("nne", 22.5), ("South-West", 225.0), ("135", 135.0)])
def test_a_wind_direction_may_be_a_compass_point(run_cli, tmp_path, point, degrees):
    """--wind-from W (and wind_from = "W" in [launch]) was "not a valid number"."""
    code, out, err = run_cli("fly", ALPHA, "--wind", "4 m/s", "--wind-from", point, "--json")
    assert code == 0, err
    assert json.loads(out)["conditions"]["wind"]["from_deg"] == degrees
    design = tmp_path / "compass.toml"
    design.write_text(ALPHA.read_text().replace("[motor]", f'[launch]\nwind = "4 m/s"\nwind_from = "{point}"\n\n'
                                                "[motor]").replace('file = "Estes_C6.eng"', 'designation = "C6-5"'))
    assert json.loads(run_cli("fly", design, "--json")[1])["conditions"]["wind"]["from_deg"] == degrees


def test_fly_wind_mistakes_are_one_line(run_cli, tmp_path):
    for args, words in ((("--wind", "5 parsecs"), "--wind"), (("--wind", "45 m/s"), "outside"),
                        (("--turbulence", "300%"), "--turbulence"), (("--turbulence", "gusty"), "turbulence"),
                        (("--wind-from", "WEST-ISH"), "is not a direction"), (("--wind-from", "400"), "outside"),
                        # a bare 0.9 said "0.9 is outside 0–0.5" where a bare 1.5 reads as 1.5 %: both readings said
                        (("--wind", "5", "--turbulence", "0.9"), 'a bare 0.9 reads as a fraction, 90 %, outside 0–50 % '
                                                                 '(a turbulence intensity σ/U): write "0.9%"')):
        code, _, err = run_cli("fly", ALPHA, *args)
        assert code == 2 and words in err and "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    for option, value in (("--wind-from", "E"), ("--turbulence", "20%")):   # of no wind: was flown in still air
        code, _, err = run_cli("fly", ALPHA, option, value)
        assert code == 2 and f"{option}: of no wind: give its speed too" in err, err
    design = tmp_path / "bad.toml"
    design.write_text(ALPHA.read_text().replace("[motor]", "[launch]\nwnd = 3\n\n[motor]")
                      .replace('file = "Estes_C6.eng"', 'designation = "C6-5"'))
    code, _, err = run_cli("fly", design)
    assert code == 2 and "launch.wnd" in err and "did you mean 'wind'" in err
    code, _, err = run_cli("analyze", design)   # analyze checks the rail of the [launch] table too: the same line
    assert code == 2 and "launch.wnd" in err and "did you mean 'wind'" in err


def test_recovery_deploy_at_apogee_from_the_design(run_cli, write_design):
    """[recovery] deploy = "apogee" (electronics) ejects at apogee without --eject; the default is the charge."""
    text = (EXAMPLES / "alpha.toml").read_text()
    assert "[recovery]" in text
    at_apogee = write_design(text.replace("[recovery]", '[recovery]\ndeploy = "apogee"', 1))
    flights = []
    for path in (EXAMPLES / "alpha.toml", at_apogee):
        code, out, err = run_cli("fly", path, "--json")
        assert code == 0, err
        data = json.loads(out)
        flights.append(data.get("flight", data))
    by_charge, by_apogee = flights
    assert by_apogee["ejection"]["time"] == pytest.approx(by_apogee["apogee"]["time"], abs=0.05)
    assert abs(by_charge["ejection"]["time"] - by_charge["apogee"]["time"]) > 0.1   # the 5 s charge is early
    code, out, err = run_cli("fly", write_design(text.replace("[recovery]", '[recovery]\ndeploy = "soon"', 1)))
    assert code == 2 and "recovery.deploy" in err


def test_fly_says_the_models_own_warnings(run_cli):
    """What the model took as it stands (a fin root on a tapering body at one radius) is what flew: fly says it, as
    analyze does, not only the flight's own warnings."""
    from pathlib import Path
    from windtunnel import load
    path = Path(__file__).parent / "data" / "ork" / "pods-airframes-and-winglets.ork"
    said = load(path).warnings
    code, out, err = run_cli("fly", path)
    assert code == 0 and said, err
    assert all(f"warning: {w}" in out for w in said)


def test_fly_takes_its_delay_in_seconds_with_or_without_the_unit(run_cli):
    """`--delay "5 s"` was click's "'5 s' is not a valid number" where every other option takes its unit: a delay
    in seconds is taken either way, in milliseconds converted (`--delay 5000ms` was told to give "5000 s"), and an
    unknown unit refused in one line rather than read as seconds."""
    bare = run_cli("fly", ALPHA, "--delay", "5", "--json")
    assert bare[0] == 0 and all(run_cli("fly", ALPHA, "--delay", d, "--json")[1] == bare[1]
                                for d in ("5 s", "5sec", "5000ms", "5000 MS"))
    code, out, err = run_cli("fly", ALPHA, "--delay", "5 h")
    assert code == 2 and "unknown time unit 'h' in '5 h' (known: s, ms, min)" in err and err.count("\n") == 1
    code, out, err = run_cli("fly", ALPHA, "--delay", "5 min")   # 300 s: converted, then out of range
    assert code == 2 and "300.0 is not in the range" in err and err.count("\n") == 1


def test_fly_warns_of_a_delay_not_made_and_a_strong_weathercock_as_analyze_judges_them(run_cli, tmp_path):
    """`fly --delay 9` flew a 9 s charge no C6 has, and a rocket turned 36° into the wind by burnout, with no word,
    where analyze fails the one and warns of the other (ejection_delay, flight_path). fly now says both, in
    analyze's words; the plain Alpha in a light wind says neither."""
    code, out, err = run_cli("fly", ALPHA, "--delay", "9")
    assert code == 0 and "is made with 0, 3, 5, 7 s delays, not 9 s" in out and "(analyze: no-go)" in out, out
    from conftest import overstable_alpha
    over = tmp_path / "over.toml"
    over.write_text(overstable_alpha())
    code, out, err = run_cli("fly", over, "--wind", "8 m/s")
    assert code == 0 and "into the wind from its rail" in out and "it weathercocks strongly" in out, out
    code, out, err = run_cli("fly", ALPHA, "--wind", "3 m/s")
    assert "weathercocks strongly" not in out and "made with" not in out


def test_a_tumbled_flights_dynamic_stability_rows_are_said_to_describe_no_flight(run_cli):
    """A flight that TUMBLED listed its rows at max speed and burnout as "well behaved"; they are the linear figures
    of a nose-first flight it did not keep, and now said so under them."""
    from conftest import EXAMPLES
    code, out, err = run_cli("fly", EXAMPLES / "unstable.toml")
    assert code == 0 and "these linear figures describe the nose-first flight it did not keep" in out, out
    assert "did not keep" not in run_cli("fly", ALPHA)[1]


def test_a_design_s_direction_or_gusts_need_a_wind_from_it_or_the_command_line(write_design, run_cli):
    """[launch] wind_from or turbulence with no wind is refused where nothing completes it; a calm day said so
    (wind = 0) and a --wind (fly's, analyze's, dispersion's) complete it, as the file completes --wind-from."""
    alpha = (EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"', 'designation = "C6-5"')
    direction = write_design(alpha + '\n[launch]\nwind_from = 300\nturbulence = "10%"\n', "direction.toml")
    for args in (("fly", direction), ("analyze", direction), ("dispersion", direction, "-n", "2", "--workers", "1")):
        code, _, err = run_cli(*args)
        assert code == 2 and "launch.wind_from: of no wind: give its speed too" in err, (args, err)
    code, out, err = run_cli("fly", direction, "--wind", "5 m/s", "--json")
    assert code == 0, err
    wind = json.loads(out)["conditions"]["wind"]
    assert (wind["speed"], wind["from_deg"], wind["turbulence"]) == (5.0, 300.0, 0.1)
    calm = write_design(alpha + '\n[launch]\nwind = 0\nwind_from = 300\nturbulence = "10%"\n', "calm.toml")
    code, out, err = run_cli("fly", calm, "--json")
    assert code == 0, err
    assert json.loads(out)["conditions"]["wind"]["speed"] == 0


def test_fly_in_wind_shows_the_margin_at_the_angle_of_attack_as_analyze_checks_it(run_cli):
    """`fly --wind 7` of the 3D-printable .ork showed "margin there 1.07 cal" (at α 0) beside "angle of attack
    17.8°" with no warning, where analyze's margin_in_wind finds 0.30 cal there. fly now shows and warns of it,
    the same number as analyze's check; in still air there is none."""
    from conftest import ROOT
    ork = ROOT / "tests" / "data" / "ork" / "3d-printable-nose-cone-and-fins.ork"
    code, out, err = run_cli("fly", ork, "--wind", "7 m/s", "--json")
    assert code == 0, err
    shown = json.loads(out)["margin_in_wind"]
    code, out, err = run_cli("analyze", ork, "--wind", "7 m/s", "--json")
    checked = next(c for c in json.loads(out)["checks"] if c["name"] == "margin_in_wind")
    # (to 0.001 cal: fly's CG at its own rail exit, analyze's at its still-air rail phase's, 1e-5 cal apart)
    assert shown["status"] == checked["status"] == "fail"   # (below the margin in a stated wind: it warned)
    assert shown["value"] == pytest.approx(checked["value"], abs=1e-3)
    assert shown["value"] < 1.0 < json.loads(run_cli("fly", ork, "--wind", "7 m/s", "--json")[1])[
        "flight"]["rail_exit"]["margin_cal"]   # the static margin passes: only the one at α says it
    code, out, err = run_cli("fly", ork, "--wind", "7 m/s")
    assert f"margin at that α  {shown['value']:.2f} cal (FAIL: ≥ 1 cal required)" in out
    assert f"warning: {shown['message']}" in out
    code, out, err = run_cli("fly", ALPHA, "--json")
    assert json.loads(out)["margin_in_wind"] is None


def test_a_bearing_just_west_of_north_reads_0_degrees_not_360(run_cli):
    """A wind from the south carried the Alpha to 359.6°, shown "towards 360°"."""
    from windtunnel.units import compass_text
    assert (compass_text(359.6), compass_text(0.4), compass_text(179.6, 180.0), compass_text(90.4)) == \
        ("0°", "0°", "0°", "90°")
    code, out, err = run_cli("fly", ALPHA, "--wind", "3 m/s", "--wind-from", "180")
    assert code == 0 and "towards 0°" in out and "360°" not in out, out


def test_staged_fly_says_an_upper_stage_lit_too_slow_as_analyze_fails_it(run_cli, tmp_path):
    """The two-stage example's sustainer lit 5 s after the booster's burnout lights at 2.6 m/s near its apogee:
    analyze fails staging_2, where fly printed its odd flight (an apogee 0.2 s after lighting, no burnout) with no
    word of it."""
    text = (EXAMPLES / "two_stage.toml").read_text()
    assert "[[stage]]" in text and 'name = "sustainer"' in text
    late = text.replace('name = "sustainer"', 'name = "sustainer"\nignition = "burnout"\nignition_delay = 5', 1)
    path = tmp_path / "late.toml"
    path.write_text(late)
    code, out, err = run_cli("analyze", path, "--json")
    staging = next(c for c in json.loads(out)["checks"] if c["name"] == "staging_2")
    assert staging["status"] == "fail", staging
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    assert f"warning: {staging['message']} (analyze: no-go)" in out
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml")   # lit at 86 m/s: staging_2 passes, unsaid
    assert code == 0 and "lights at" not in "".join(line for line in out.splitlines() if "note:" in line)


def test_staged_fly_gives_the_last_stages_landing_bearing_and_says_its_speed_is_the_descent_rate(run_cli):
    """The sustainer's landing line gave a distance with no bearing (the booster's had one), and a speed, its
    descent rate, that differed from the JSON's landing.speed (which adds the drift) with no word which."""
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--wind", "4 m/s")
    assert code == 0, err
    doc = json.loads(run_cli("fly", EXAMPLES / "two_stage.toml", "--wind", "4 m/s", "--json")[1])
    doc = doc["flight"]["upper_stage"]
    line = next(x for x in out.splitlines() if x.strip().startswith("landing ") and "descending at" in x)
    assert f"descending at {doc['descent_rate']:.1f} m/s" in line and line.endswith("from the pad towards 90°")


def test_staged_fly_in_wind_shows_analyzes_margin_in_wind(run_cli):
    """A staged flight in a wind showed no angle of attack or margin for any stage; analyze checks the stack's boost
    and the last stage after it (margin_in_wind). fly now gives that check: 0.78 cal, low, for the OpenRocket
    two-stage file in 6 m/s, which its static margins (above 1 cal) do not show."""
    from conftest import ROOT
    ork = ROOT / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork"
    code, out, err = run_cli("analyze", ork, "--wind", "6 m/s", "--json")
    checked = next(c for c in json.loads(out)["checks"] if c["name"] == "margin_in_wind")
    code, out, err = run_cli("fly", ork, "--wind", "6 m/s", "--json")
    assert code == 0, err
    shown = json.loads(out)["margin_in_wind"]
    assert shown["status"] == checked["status"] == "fail" and shown["value"] < 1.0   # (it warned)
    assert shown["value"] == pytest.approx(checked["value"], abs=1e-3)
    code, out, err = run_cli("fly", ork, "--wind", "6 m/s")
    assert f"margin in the wind: {shown['value']:.2f} cal (FAIL: ≥ 1 cal required)" in out
    assert json.loads(run_cli("fly", ork, "--json")[1])["margin_in_wind"] is None   # still air: none


def test_staged_fly_says_what_analyze_finds_of_the_stacks_own_flight(run_cli, tmp_path):
    """Staged fly of a stack unstable at rail exit gave a clean flight with no word of it (analyze: UNSTABLE,
    no-go); one turned 55° into a 4 m/s wind by its sustainer's late burnout had no word of the turn (analyze:
    flight_path fails); a spent booster tumbling down at 6.8 m/s, above the landing check's 6, none either."""
    text = (EXAMPLES / "two_stage.toml").read_text()
    booster = text.index('name = "booster"')
    unstable = tmp_path / "unstable.toml"
    unstable.write_text(text[:booster] + text[booster:].replace("span = 50", "span = 8", 1))
    doc = json.loads(run_cli("analyze", unstable, "--json")[1])
    assert doc["verdict"] == "unstable", doc["verdict"]
    code, out, err = run_cli("fly", unstable)
    assert code == 0, err
    assert "warning: UNSTABLE: the CP is" in out and "at rail exit" in out
    late = tmp_path / "late.toml"
    late.write_text(text.replace('name = "sustainer"', 'name = "sustainer"\nignition = "burnout"\nignition_delay = 4',
                                 1))
    turned = next(c for c in json.loads(run_cli("analyze", late, "--wind", "4 m/s", "--json")[1])["checks"]
                  if c["name"] == "flight_path")
    assert turned["status"] == "fail"
    code, out, err = run_cli("fly", late, "--wind", "4 m/s")
    assert f"warning: {turned['message']} (analyze: no-go)" in out
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml")
    assert "the spent booster: it tumbles down at 6.8 m/s, above the 6 m/s of the landing check" in out
