"""Findings of the .ork tester (fixer "ork"): fly's 'ejection at apogee' of a main alone at its altitude, which
nothing in the file performs (its JSON's deployment_speed 4e-11); motor_charge measured against apogee, not against
the opening the file sets, where a deployment delay follows apogee."""
import json

import pytest
from test_ork_findings import _main_at_100_m, _ork


def test_fly_claims_no_ejection_where_nothing_opens_at_apogee(tmp_path, run_cli):
    """The parachute alone at 100 m (no drogue) on the C6-5: fly said 'ejection 7.83 s … at apogee' and
    deployment_speed 4e-11; analyze's ejection_delay says nothing deploys at apogee."""
    path = _ork(tmp_path, "alt100.ork", _main_at_100_m)
    text = run_cli("fly", path)[1]
    assert "\n  ejection " not in text
    rows = [line.strip() for line in text.splitlines()]
    assert any(r.startswith("nothing deploys") and ", at apogee" in r for r in rows)
    assert "no drogue: the main waits for its 100 m" in rows
    charge = next(r for r in rows if r.startswith("motor's charge"))
    flight = json.loads(run_cli("fly", path, "--json")[1])["flight"]
    assert flight["ejection"] is None and flight["deployment_speed"] is None
    assert flight["ejection_minus_apogee"] is None
    fires = flight["burnout"]["time"] + 5.0
    assert abs(flight["charge"]["time"] - fires) < 0.01 and flight["charge"]["time"] < flight["apogee"]["time"]
    assert f"{flight['charge']['time']:.2f} s, {flight['charge']['altitude']:.0f} m" in charge
    assert flight["main_deployment"]["altitude"] == pytest.approx(100.0, abs=0.5)
    facts = json.loads(run_cli("analyze", path, "--json")[1])["flight_facts"]   # the report's page 1 states these
    assert facts["opens_nothing"] is True and facts["deployment_speed"] is None


def _apogee_plus(delay: str):
    return lambda text: text.replace("<deployevent>ejection</deployevent>", "<deployevent>apogee</deployevent>") \
        .replace("<deploydelay>0.0</deploydelay>", f"<deploydelay>{delay}</deploydelay>")


def test_motor_charge_is_measured_against_the_opening_the_file_sets(tmp_path, run_cli):
    """At apogee + 2 s on the C6-5: its charge fires 0.96 s before apogee, 2.96 s before that opening, and frees the
    chute there; motor_charge was silent (measured against apogee, within its 1 s). At apogee + 0 s it still is."""
    checks = {c["name"]: c for c in json.loads(run_cli("analyze", _ork(tmp_path, "a2.ork", _apogee_plus("2.0")),
                                                       "--json")[1])["checks"]}
    charge = checks["motor_charge"]
    assert charge["status"] == "warn" and charge["value"] == pytest.approx(-2.96, abs=0.02)
    assert "where the recovery is to deploy 2 s after apogee (electronics and the device's deployment delay), " \
           "2.96 s after the charge" in charge["message"]
    assert "deploys it there, 316 m up" in charge["message"]
    checks = {c["name"]: c for c in json.loads(run_cli("analyze", _ork(tmp_path, "a0.ork", _apogee_plus("0.0")),
                                                       "--json")[1])["checks"]}
    assert "motor_charge" not in checks   # 0.96 s before apogee: within the 1 s
