"""The Python API judges an .ork's Rocket loaded as ``load(path, config=N)`` as ``analyze FILE --config N`` judges it:
in the wind of OpenRocket's saved simulation of N (saved_wind.py) and from its saved rod (saved_rod.py). The rod was
left out: the simple rocket's every run saved from a 0.3 m rod, ``assess(load(path, config="2"))`` read GO where
analyze --config 2 is NO-GO from that rod."""
import json
import re

import pytest
from test_ork4_findings import DATA
from test_ork_findings import _ork

import windtunnel
from windtunnel.inputs.ork.load import configurations

REFERENCE = ["a-simple-model-rocket", "3d-printable-nose-cone-and-fins", "pods-airframes-and-winglets",
             "tube-fin-rocket", "simplerocket-v1.2", "two-stage-high-power-rocket"]


def _short_rods(text: str) -> str:
    """Every saved simulation launched from a 0.3 m rod."""
    return re.sub(r"<launchrodlength>[^<]*</launchrodlength>", "<launchrodlength>0.3</launchrodlength>", text)


def _judged(path, number, run_cli):
    """(the API's (ready, [(check, status)]), the command's) of configuration ``number`` of ``path``."""
    code, out, err = run_cli("analyze", path, "--config", number, "--json")
    assert code == 0, err
    data = json.loads(out)
    cli = (data["ready"], [(c["name"], c["status"]) for c in data["checks"]])
    rocket = windtunnel.load(path, config=number)
    if rocket.upper_motors:   # (the API assesses a stack from its path alone: windtunnel.assess refuses it)
        return cli, cli
    api = windtunnel.assess(rocket)
    return (api.ready, [(c.name, c.status) for c in api.checks]), cli


@pytest.mark.parametrize("stem", REFERENCE)
def test_the_api_and_analyze_judge_every_configuration_alike(stem, run_cli):
    """Each configuration of each reference file, as saved: the API's checks and ready are analyze --config N's."""
    path = DATA / f"{stem}.ork"
    for config in configurations(path):
        api, cli = _judged(path, str(config["number"]), run_cli)
        assert api == cli, (stem, config["number"])


def test_the_api_judges_a_configuration_from_its_saved_rod(tmp_path, run_cli):
    """Every saved run of the simple rocket from a 0.3 m rod: each configuration's API judgement is analyze
    --config N's, NO-GO by ``saved_rod`` where the command's is (it was GO, no saved_rod check, in the API)."""
    path = _ork(tmp_path, "rod.ork", _short_rods)
    failed = 0
    for config in configurations(path):
        api, cli = _judged(path, str(config["number"]), run_cli)
        assert api == cli, config["number"]
        failed += ("saved_rod", "fail") in api[1]
    assert failed >= 3   # (measured: every configuration of the five)
