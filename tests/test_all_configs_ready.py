"""analyze --all-configs gives each configuration's go / no-go and failed checks as analyze --config N judges it.

A tester's table read `stable` for two configurations of the 3D-printable rocket that --config N calls NO-GO (its
crosswind envelope fails): a safety officer scanning the table never saw the NO-GO.
"""
from __future__ import annotations

import json

import pytest

from conftest import ROOT

ORK = ROOT / "tests" / "data" / "ork"
PRINTABLE = ORK / "3d-printable-nose-cone-and-fins.ork"
TWO_STAGE = ORK / "two-stage-high-power-rocket.ork"


def _judged_alone(run_cli, path, number) -> tuple[str, str, str]:
    """(verdict, ready, failed checks) of analyze --config N --json, as a batch row names them."""
    code, out, err = run_cli("analyze", path, "--config", str(number), "--json")
    assert code == 0, err
    doc = json.loads(out)
    return doc["verdict"], doc["ready"], " ".join(c["name"] for c in doc["checks"] if c["status"] == "fail")


@pytest.mark.parametrize("path", [PRINTABLE, TWO_STAGE], ids=["five configurations", "staged"])
def test_each_json_row_is_judged_as_config_n_judges_it(run_cli, path):
    code, out, err = run_cli("analyze", path, "--all-configs", "--json")
    assert code == 0, err
    rows = json.loads(out)["motor_configurations"]
    assert [(r["verdict"], r["ready"], r["failed_checks"]) for r in rows] == [
        _judged_alone(run_cli, path, r["config"]) for r in rows]


def test_the_table_shows_the_no_go_of_a_stable_configuration(run_cli):
    code, out, err = run_cli("analyze", PRINTABLE, "--all-configs")
    assert code == 0, err
    rows = {line.split()[0].rstrip("*"): line.split() for line in out.splitlines()[3:8]}
    # configurations 1 and 2 (the default) are stable on the pad, and go: their CP passes the CG only in a crosswind
    # of 7.3 m/s at the rail's top, 10 m/s at 10 m, above the 20 mph limit (no-go while the rail-top crosswind was
    # weighed against the 10 m limit); the envelope warns of them
    # (each no-go in its saved simulation's 2 m/s wind, judged as no --wind is given: saved_wind.py)
    saved = ["stable", "NO-GO", "saved_wind"]
    assert rows["1"][-3:] == saved and rows["2"][-3:] == saved
    assert rows["3"][-5:] == ["marginal", "NO-GO", "margin_launch", "margin_rail_exit", "envelope"]
    assert "failed checks" in out.splitlines()[1]
    assert out.splitlines()[-1].endswith("with --config N (it says why a check fails)")


def test_a_staged_configuration_that_passes_reads_go(run_cli):
    """The two-stage file: its default (H148R×2) was no-go in the crosswind, its CP ahead of the CG from 7.0 m/s at
    the rail's top (against the 8.9 m/s limit at 10 m, where that crosswind is 9.9 m/s); both configurations go."""
    code, out, err = run_cli("analyze", TWO_STAGE, "--all-configs")
    assert code == 0, err
    first, second = out.splitlines()[3:5]
    assert first.split()[-3:] == ["stable", "GO", "—"] and second.split()[-3:] == ["stable", "GO", "—"]


def test_fly_all_configs_gives_each_configurations_warnings_as_fly_config_n(run_cli):
    """fly --all-configs listed apogees and delays only: the C6-3's ejection 2.6 s before apogee at 27 m/s and the
    A8-3's 13.8 m/s rail exit, which fly --config N warns of, were in no row."""
    code, out, err = run_cli("fly", PRINTABLE, "--all-configs", "--json")
    assert code == 0, err
    rows = json.loads(out)["motor_configurations"]
    for row in rows:
        one = json.loads(run_cli("fly", PRINTABLE, "--config", str(row["config"]), "--json")[1])
        assert row["warnings"] == one["flight"]["warnings"], row["config"]
    assert any("recovery deploys at 27 m/s" in w for w in rows[2]["warnings"])
    code, out, err = run_cli("fly", PRINTABLE, "--all-configs")
    assert "warnings" in out.splitlines()[1] and "(it gives its warnings)" in out


def test_fly_all_configs_names_the_rail_and_openrockets_rod(run_cli):
    """fly --all-configs gave configuration 1's rail exit (10.7 m/s) with no word of the 1 m rail it is on, where
    OpenRocket's run used a 3.048 m rod (fly --config 1 notes it): the header names the rail, each rod note is said
    of its configurations, and --rail gives OpenRocket's."""
    code, out, err = run_cli("fly", TWO_STAGE, "--all-configs")
    assert code == 0, err
    assert out.splitlines()[0].endswith(": 2 motor configurations, from a 1 m rail")
    one = run_cli("fly", TWO_STAGE, "--config", "1")[1]
    rod = next(line for line in one.splitlines() if "3.05 m rod" in line)
    assert rod.replace("this configuration", "configuration 1") in out.splitlines()
    assert json.loads(run_cli("fly", TWO_STAGE, "--all-configs", "--json")[1])["rail_length"] == 1.0
    code, out, err = run_cli("fly", TWO_STAGE, "--all-configs", "--rail", "3.048 m")
    # (OpenRocket's rod for configuration 1; configuration 2's saved run used a shorter 1.016 m rod, still said)
    rods = [line for line in out.splitlines() if "rod" in line]
    assert "from a 3.05 m rail" in out.splitlines()[0] and len(rods) == 1 and "configuration 1" not in rods[0]
    assert "configuration 2 launched from a 1.02 m rod, shorter than the 3.05 m --rail gives" in rods[0]


@pytest.mark.parametrize("command", ["analyze", "fly"])
def test_a_configuration_refused_is_its_rows_error_and_the_table_goes_on(run_cli, monkeypatch, command):
    """One configuration whose input is refused (a motor that cannot be flown, say) stopped the whole table at its
    error: the configurations after it, fine, were never shown."""
    from windtunnel.commands import configs
    from windtunnel.errors import InputError
    from windtunnel.judging import configs as judged   # (analyze's rows are judged there, fly's flown here)
    real = configs.load_input

    def refusing(path, **inputs):
        if inputs.get("config") == "2":
            raise InputError(path, "stage 1.motor", "refused for the test")
        return real(path, **inputs)
    monkeypatch.setattr(configs, "load_input", refusing)
    monkeypatch.setattr(judged, "load_input", refusing)
    code, out, err = run_cli(command, PRINTABLE, "--all-configs", "--json")
    assert code == 0, err
    rows = json.loads(out)["motor_configurations"]
    assert len(rows) == 5 and "refused for the test" in rows[1]["error"]
    assert all("error" not in r for i, r in enumerate(rows) if i != 1)
    code, out, err = run_cli(command, PRINTABLE, "--all-configs")
    line = next(x for x in out.splitlines() if x.startswith("   2"))
    assert ("not analysed: " if command == "analyze" else "not flown: ") in line and "refused for the test" in line
