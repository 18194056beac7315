"""A staged stack's motor line (report page 1, its PNG, fly's plot title) names each motor as sold, with its delay.

The two-stage .ork's page 1 read "staged H148R-0 → H148R" where its configuration line and sign-off read
"[H148R-0; H148R-0]": its sustainer deploys at apogee by electronics, so no delay is flown, yet the motor it flies
is an H148R-0 (model.MotorMount.sold_name), whose charge the Motor's-charge check warns about.
"""
from __future__ import annotations

import windtunnel

from conftest import ROOT

TWO_STAGE = ROOT / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork"


def test_each_motor_of_a_staged_ork_is_named_with_its_delay_as_sold():
    a = windtunnel.assess(TWO_STAGE)
    staged = a.extras["staged_flight"]
    assert staged.flight.delay is None   # (the sustainer's recovery opens at apogee: no delay flown)
    names = [part.motor.sold_name for part in (*staged.spent_parts, staged.last)]
    assert names == ["H148R-0", "H148R-0"]
    assert staged.motors_fired == " → ".join(names)
