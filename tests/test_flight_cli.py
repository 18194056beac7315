"""``windtunnel fly`` and the rail-exit line of ``windtunnel analyze``."""
import json

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def test_fly_prints_the_flight_beside_the_hand_method(run_cli):
    code, out, err = run_cli("fly", ALPHA)
    assert code == 0, err
    for text in ("rail exit", "margin there", "apogee", "memo hand method", "best delay", "descent rate",
                 "landing", "eq. 26", "drag coefficient against Mach"):
        assert text in out


def test_fly_json_has_the_numbers(run_cli):
    code, out, _ = run_cli("fly", ALPHA, "--json", "--delay", "3")
    assert code == 0
    data = json.loads(out)
    f = data["flight"]
    assert f["delay"] == 3.0 and f["ejection_minus_apogee"] < 0        # 3 s is early for this C6 flight
    assert f["rail_exit"]["speed"] > 15 and f["rail_exit"]["guideline_ok"]
    assert f["apogee"]["altitude"] < data["hand_method"]["apogee"]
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
    assert 0.5 < rail["margin_calibers"] < 3
