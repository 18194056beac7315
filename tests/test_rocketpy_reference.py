"""RocketPy's published CP reference for a Calisto-sized rocket, "reference values from OpenRocket".

RocketPy (RocketPy-Team/RocketPy, MIT) tests/unit/rocket/test_rocket.py, test_add_trapezoidal_fins_sweep_length:
the ``calisto`` fixture's body (radius 0.0635 m) with its von Kármán nose (0.55829 m long, tip at +1.160 in its
tail-to-nose frame) and three trapezoidal fins (span 0.090, root 0.100, tip 0.050 m) whose root leading edge is at
−1.064, i.e. 2.224 m aft of the tip, for three sweep lengths. Its expected numbers (two to three digits, checked
there to 1 %): the fin set's CNα and CP from the tip and the rocket's CP from the tip. Nothing here is from our code.
"""
from __future__ import annotations

import pytest

from windtunnel.aero.barrowman import barrowman
from windtunnel.inputs.design import from_dict

# sweep length (m): fin CP from the tip (m), fin CNα (/rad), rocket CP from the tip (m), as RocketPy lists them.
REFERENCE = {0.075: (2.28, 3.16, 1.502), -0.0159: (2.24, 3.21, 1.485), 0.05: (2.27, 3.28, 1.513)}


def _calisto(sweep: float):
    return from_dict({
        "units": {"length": "m", "mass": "kg"},
        "component": [
            {"kind": "nose", "shape": "vonkarman", "length": 0.55829, "diameter": 0.127, "thickness": 0.002,
             "material": "fiberglass"},
            {"kind": "body", "length": 2.324 - 0.55829, "diameter": 0.127, "thickness": 0.002,
             "material": "fiberglass"}],
        "fins": [{"kind": "trapezoidal", "count": 3, "root_chord": 0.100, "tip_chord": 0.050, "span": 0.090,
                  "sweep": sweep, "thickness": 0.003, "position": 1.160 + 1.064, "material": "fiberglass"}]})


@pytest.mark.parametrize("sweep", REFERENCE)
def test_calisto_fin_sweeps_against_rocketpys_openrocket_reference(sweep):
    """Measured (Mach 0, as RocketPy's clalpha(0)): the rocket's CP 1.5021, 1.4850, 1.5132 m; the fins' CNα 3.157,
    3.209, 3.280 — each to RocketPy's last digit (the sweep sets CNα through the mid-chord line's length, Barrowman
    1967, and the fins' CP through the leading edge's offset)."""
    fin_cp, fin_cn, cp = REFERENCE[sweep]
    aero = barrowman(_calisto(sweep), 0.0)
    (fins,) = [c for c in aero.components if c.kind == "fins"]
    assert fins.cp == pytest.approx(fin_cp, abs=0.005)
    assert fins.cn_alpha == pytest.approx(fin_cn, abs=0.005)
    assert aero.cp == pytest.approx(cp, abs=0.001)
