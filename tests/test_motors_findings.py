"""Tester motors' findings: a sustainer to be lit by its booster's ejection charge read GO though the booster had
separated at its burnout, 3 s before that charge fired in it (the sustainer could never light)."""
import json
from pathlib import Path

import pytest

from conftest import EXAMPLES

TWO_STAGE = (EXAMPLES / "two_stage.toml").read_text()
ARROW = Path(__file__).parent / "data" / "ork" / "third-party" / "centuri-arrow-300.ork"
SEPARATION = '# separation = "upper_ignition"'


def _checks(run_cli, path) -> tuple[dict, dict]:
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    data = json.loads(out)
    return data, {c["name"]: c for c in data["checks"]}


def _booster(designation: str, separation: str | None) -> str:
    text = TWO_STAGE.replace('designation = "C6-0"', f'designation = "{designation}"')
    return text if separation is None else text.replace(SEPARATION, f"separation = {separation!r}\n" + SEPARATION)


@pytest.mark.parametrize("separation", ["burnout", "ejection"])
def test_a_booster_dropped_before_its_charge_fires_cannot_light_the_sustainer(run_cli, write_design, separation):
    # a C6-3 booster separating at burnout: staging_2 warned of the delay and analyze said GO, fly lit the sustainer
    # 3 s after the booster had dropped away; at its ejection charge (or a -0 at burnout) it lights it
    import windtunnel
    path = write_design(_booster("C6-3", "burnout"))
    data, checks = _checks(run_cli, path)
    staging = checks["staging_2"]
    assert data["ready"] == "no-go" and staging["status"] == "fail", staging
    assert staging["value_text"] == "separated" and "3.00 s before its C6-3's ejection charge fires" in \
        staging["message"] and "the sustainer never lights" in staging["message"]
    assert "its sustainer never lights" in checks["recovery"]["message"]
    assert windtunnel.assess(path).ready == "no-go"
    code, _, err = run_cli("fly", path)
    assert code == 2 and "never lights" in err, err
    joined = write_design(_booster("C6-3" if separation == "ejection" else "C6-0", separation), name="joined.toml")
    data, checks = _checks(run_cli, joined)
    assert checks["staging_2"]["status"] != "fail" and data["ready"] == "go", checks["staging_2"]


def test_the_default_separation_at_the_upper_ignition_still_only_warns_of_a_booster_delay(run_cli, write_design):
    data, checks = _checks(run_cli, write_design(_booster("C6-3", None)))
    assert checks["staging_2"]["status"] == "warn" and data["ready"] == "go"


def test_an_ork_stage_dropped_before_the_charge_that_lights_the_one_above_is_no_go(run_cli, tmp_path):
    # OpenRocket's events go through the same rule: Stage 1 (a C6-3 here) separates at burnout, Stage 2 lit on its
    # ejection charge
    text = ARROW.read_text()
    text = text.replace("<designation>C6</designation><diameter>0.018</diameter><length>0.07</length>"
                        "<delay>0.0</delay>", "<designation>C6</designation><diameter>0.018</diameter>"
                        "<length>0.07</length><delay>3.0</delay>")
    lines = text.split("\n")
    stage2 = next(i for i, line in enumerate(lines) if "<stage><name>Stage 2" in line)
    mine = next(i for i in range(stage2, len(lines)) if 'ignitionconfiguration configid="f669d7bd' in lines[i])
    lines[mine] = lines[mine].replace("<ignitionevent>burnout<", "<ignitionevent>ejection<")
    path = tmp_path / "arrow.ork"
    path.write_text("\n".join(lines))
    _, checks = _checks(run_cli, path)
    staging = checks["staging_3"]
    assert staging["status"] == "fail" and "the Stage 2 never lights" in staging["message"], staging
