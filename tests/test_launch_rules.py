"""The day's wind and the launcher's tilt against the safety code (launch_rules.py): analyze, fly, batch, sweep and
dispersion said GO in a 30 mph wind from a rail leaning 45°, which the NAR codes and NFPA 1122 forbid."""
import csv
import io
import json

import pytest

from windtunnel.launch_rules import day_rules

from conftest import EXAMPLES, ROOT

ALPHA = EXAMPLES / "alpha.toml"
WINDY = ALPHA.read_text() + '\n[launch]\nrail_angle = 45\nwind = "30 mph"\n'


def checks_of(run_cli, *args) -> tuple[dict, dict]:
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


def test_a_wind_above_20_mph_is_no_go_and_one_within_it_passes(run_cli):
    data, checks = checks_of(run_cli, ALPHA, "--wind", "30 mph")
    c = checks["launch_wind"]
    assert c["status"] == "fail" and data["ready"] == "no-go"
    assert c["value"] == pytest.approx(30 * 0.44704) and c["limit"] == pytest.approx(20 * 0.44704)
    assert "(30 mph) wind at 10 m (" in c["message"]   # the height it is given at, its mean at the rail's top
    assert "m/s at the rail's top) is above the 20 mph (8.9 m/s) the safety code allows" in c["message"]
    assert "in 13.4 m/s of wind" in checks["margin_in_wind"]["message"]   # it read 13.4112 m/s
    data, checks = checks_of(run_cli, ALPHA, "--wind", "4 m/s")
    assert checks["launch_wind"]["status"] == "pass" and data["ready"] == "go"
    assert "in 4 m/s of wind" in checks["margin_in_wind"]["message"]
    _, checks = checks_of(run_cli, ALPHA)   # still air: no wind to judge
    assert "launch_wind" not in checks and "rail_angle" not in checks


def test_the_days_own_limit_tightens_the_code_but_never_loosens_it(run_cli):
    _, checks = checks_of(run_cli, ALPHA, "--wind", "6 m/s", "--wind-limit", "5 m/s")
    assert checks["launch_wind"]["status"] == "fail" and "the day's wind limit of 5.0 m/s" in \
        checks["launch_wind"]["message"]
    _, checks = checks_of(run_cli, ALPHA, "--wind", "10 m/s", "--wind-limit", "12 m/s")
    assert checks["launch_wind"]["status"] == "fail" and checks["launch_wind"]["limit"] == pytest.approx(8.9408)


def test_a_designs_own_launch_wind_and_tilt_are_judged_and_flown(run_cli, write_design):
    path = write_design(WINDY)
    data, checks = checks_of(run_cli, path)
    assert checks["launch_wind"]["status"] == "fail" and checks["rail_angle"]["status"] == "fail"
    assert "leans 45° from the vertical, beyond the 30° the safety code allows a model rocket's launcher" in \
        checks["rail_angle"]["message"]
    assert "margin_in_wind" in checks and data["ready"] == "no-go"   # flown in its wind, as fly flies it
    code, out, err = run_cli("fly", path)
    assert code == 0, err
    warnings = [line for line in out.splitlines() if line.startswith("  warning:")]
    assert "above the 20 mph" in warnings[0] and "leans 45°" in warnings[1] and "(analyze: no-go)" in warnings[1]
    out_csv = path.parent / "b.csv"
    code, _, err = run_cli("batch", path, "--workers", "1", "-o", out_csv)
    row = next(csv.DictReader(io.StringIO(out_csv.read_text())))
    assert code == 0 and row["ready"] == "no-go", err
    assert {"launch_wind", "rail_angle"} <= set(row["failed_checks"].split())


def test_fly_at_an_angle_past_the_code_warns(run_cli):
    code, out, err = run_cli("fly", ALPHA, "--angle", "35")
    assert code == 0, err
    assert "warning: The launcher leans 35° from the vertical, beyond the 30°" in out
    code, out, _ = run_cli("fly", ALPHA, "--angle", "25")
    assert "leans" not in out


def test_a_high_power_launcher_is_held_to_20_degrees():
    (rule,) = day_rules(0.0, 25.0, high_power=True)
    assert not rule.ok and rule.bound == 20 and "a high-power rocket's launcher" in rule.sentence
    (rule,) = day_rules(0.0, 25.0)
    assert rule.ok and rule.bound == 30
    assert day_rules(0.0, 0.0) == []


def test_a_dispersion_sample_in_a_wind_past_the_code_is_no_go():
    from windtunnel import load
    from windtunnel.flight.trajectory import Launch
    from windtunnel.studies.dispersion import DispersionOptions, Uncertainties, run_chunk
    from windtunnel.studies.uncertain import Normal
    rows = run_chunk(load(ALPHA), Launch(), Uncertainties(wind=Normal(9.5, 0.0)), [0], DispersionOptions())
    assert "launch_wind" in rows[0]["failed_checks"].split() and rows[0]["ready"] == "no-go"
    rows = run_chunk(load(ALPHA), Launch(), Uncertainties(wind=Normal(4.0, 0.0)), [0], DispersionOptions())
    assert "launch_wind" not in rows[0]["failed_checks"].split()


def test_the_reports_flight_line_says_the_wind_it_flew_in():
    """The report's page 1 read "Flight (no wind, …, rigid method)" of the flight in the --wind it was given."""
    from windtunnel import load
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present.report_summary import _flight_facts
    windy = analyze_command.run(load(ALPHA), design=ALPHA, flight_wind_text="5 m/s")
    assert windy.extras["flight_facts"]["wind_speed"] == 5.0
    assert any(line.startswith("Flight with drag (rigid; in 5 m/s of wind, sea level") for line in _flight_facts(windy))
    still = analyze_command.run(load(ALPHA), design=ALPHA)
    assert any(line.startswith("Flight with drag (memo; no wind, sea level") for line in _flight_facts(still))


def test_every_configuration_flown_at_once_is_warned_of_the_tilt(run_cli):
    """fly --all-configs at 40° listed its flights with no word of the tilt."""
    ork = ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"
    code, out, err = run_cli("fly", ork, "--all-configs", "--angle", "40")
    assert code == 0, err
    assert out.rstrip().splitlines()[-1].startswith("  warning: The launcher leans 40° from the vertical")


def test_the_report_takes_the_wind_analyze_takes(run_cli, tmp_path):
    """`report --wind` was "no such option": the margin in wind never reached the report an RSO signs."""
    from pypdf import PdfReader
    out = tmp_path / "r.pdf"
    code, _, err = run_cli("report", ALPHA, "--wind", "30 mph", "-o", out)
    assert code == 0 and "no-go" in err, err
    text = " ".join(PdfReader(out).pages[0].extract_text().split())
    assert "Wind at launch FAIL 13.4 m/s" in text and "Margin in wind" in text


def test_gusts_over_the_limit_beside_a_mean_within_it_warn():
    """`wind = "18 mph"`, `turbulence = "40%"` passed launch_wind with no word of its gusts (2 σ: 32 mph). The code's
    20 mph is the wind at launch: gusts over it beside a mean under it warn (launch in a lull); a mean over it
    fails as before; light turbulence leaves a pass."""
    from windtunnel.launch_rules import MPH, day_rules
    gusty, = day_rules(18 * MPH, 0.0, turbulence=0.4)
    assert gusty.ok and gusty.warn and "gusts reach 14.5 m/s (32.4 mph" in gusty.sentence
    calm, = day_rules(10 * MPH, 0.0, turbulence=0.2)
    assert calm.ok and not calm.warn and "gust" not in calm.sentence
    over, = day_rules(22 * MPH, 0.0, turbulence=0.4)
    assert not over.ok and not over.warn


def test_a_wind_or_tilt_just_past_the_code_never_reads_as_the_limit():
    """A launcher at 30.4° read "leans 30° from the vertical, beyond the 30°", and 20.01 mph "The 8.9 m/s (20 mph)
    wind … is above the 20 mph (8.9 m/s)": now with the digits that keep each on its side (sided.py), as the
    table's cells (analyze: "30.4°", "8.95 m/s"); a value within it reads as before."""
    wind, tilt = day_rules(20.01 * 0.44704, 30.4)
    assert not wind.ok and wind.sentence.startswith("The 8.95 m/s (20.01 mph) wind is above the 20 mph")
    assert not tilt.ok and tilt.sentence.startswith("The launcher leans 30.4° from the vertical, beyond the 30°")
    wind, tilt = day_rules(5.0, 29.6)
    assert wind.sentence.startswith("The 5.0 m/s (11 mph) wind is within")
    assert tilt.sentence.startswith("The launcher leans 30° from the vertical, within the 30°")   # (≤ 30 passes)
    assert day_rules(0.0, 20.3, high_power=True)[0].sentence.startswith("The launcher leans 20.3° from the vertical")


def test_the_day_checks_cells_keep_the_digits_of_their_side(run_cli):
    """The table read "FAIL 30° ≤ 30°" and "FAIL 8.9 m/s ≤ 8.9 m/s"."""
    code, out, err = run_cli("analyze", ALPHA, "--angle", "30.4", "--wind", "20.01 mph")
    rows = {line.split()[0]: line.split()[1:5] for line in out.splitlines() if line.startswith("  ") and line.split()}
    assert rows["rail_angle"] == ["FAIL", "30.4°", "≤", "30°"], rows["rail_angle"]
    assert rows["launch_wind"] == ["FAIL", "8.95", "m/s", "≤"], rows["launch_wind"]
