"""Every published motor file through the whole pipeline (slow: ``pytest -m fuzz``, about a minute).

Each of the bundled archive's 1,721 files (thrustcurve.org's 1,707 as OpenRocket shipped them, and its 14
hand-added ones) is read strictly and flown in a rocket sized for it: body 4 mm wider than the motor, 15
calibers long, three fins of 1.5 calibers' span, launch mass three times the motor's, a parachute for 5 m/s
(deployed at apogee when the motor has no delay to deploy it). Each must either be refused with one line
naming the file, or be assessed as ``analyze`` assesses it with finite, plausible flight numbers.
"""
import dataclasses
import math
import zipfile

import pytest

from windtunnel.errors import InputError
from windtunnel.inputs import motors
from windtunnel.inputs.design import from_dict
from windtunnel.inputs.rse import parse_rse
from windtunnel.mass import at_time
from windtunnel.model import MotorMount
from windtunnel.studies.assess import assess

# The files no sorting or reading mends, each for a reason checked by hand against the file and its twin.
REFUSED = {"Cesaroni_O5100.rse": "the zero thrust at 5.86 s (data point 40) would move",   # its .eng ends at 5.9 s
           "Quest_D8.eng": "454 g in a 24 × 70 mm motor is 14.3 g/cm³",                     # the D8 weighs ~45 g
           "Quest_Micro_Maxx.eng": "total mass: 0 kg",                 # a header of zeros: no size, no mass
           "Quest_Micro_Maxx_1.eng": "total mass: 0 kg"}


def rocket_for(m):
    """A plausible single-stage rocket for the motor ``m`` (mm and g, as a design file writes them)."""
    d = m.diameter * 1000 + 4.0
    wall = max(d / 50, 0.5)
    chute = math.sqrt(8 * 3 * m.total_mass * 9.81 / (math.pi * 1.225 * 0.8 * 5.0 ** 2)) * 1000
    data = {"units": {"length": "mm", "mass": "g"},
            "component": [{"kind": "nose", "shape": "ogive", "length": 3 * d, "diameter": d, "thickness": wall,
                           "material": "polystyrene"},
                          {"kind": "body", "length": max(12 * d, m.length * 1000 + 10), "diameter": d,
                           "thickness": wall, "material": "cardboard"}],
            "fins": [{"kind": "trapezoidal", "count": 3, "root_chord": 2 * d, "tip_chord": d, "span": 1.5 * d,
                      "sweep": d, "thickness": max(d / 12, 2), "material": "plywood"}],
            "recovery": {"kind": "parachute", "diameter": chute}}
    from windtunnel.flight.ejection import numeric_delays
    if not [s for s in numeric_delays(m) if s > 0]:
        data["recovery"]["deploy"] = "apogee"      # plugged or a booster: electronics deploy it
    dry = at_time(from_dict(data, "<survey>")).mass
    data["mass"] = [{"name": "payload", "mass": max(2 * m.total_mass - dry, 0.0) * 1000, "position": 4 * d}]
    rocket = from_dict(data, "<survey>")
    return dataclasses.replace(rocket, motor=MotorMount(motor=m, x_aft=rocket.length, bore=m.diameter))


@pytest.mark.fuzz
def test_every_published_motor_file_loads_or_is_refused_and_flies_plausibly():
    with zipfile.ZipFile(motors.bundled_file("thrustcurve-org-2015.zip")) as z:
        names = sorted(n for n in z.namelist() if n.endswith((".eng", ".rse")))
        texts = {n: z.read(n) for n in names}
    assert len(names) >= 1700
    refused, flown = {}, 0
    for name in names:
        try:
            found = parse_rse(texts[name], name) if name.endswith(".rse") else \
                motors.parse_eng(texts[name].decode("utf-8", errors="replace"), name)
            m = motors.only_motor(found, name)
        except InputError as exc:
            refused[name] = exc.line()
            continue
        a = assess(rocket_for(m))
        facts = a.extras["flight_facts"]
        assert a.ready in ("go", "no-go"), name
        assert all(math.isfinite(facts[k]) for k in ("apogee_altitude", "max_speed", "landing_time")), name
        # Three times its own mass: from a 1/4A to an O, it climbs tens of metres to a few kilometres.
        assert 10 < facts["apogee_altitude"] < 20_000 and 0 < facts["max_mach"] < 3, (name, facts)
        assert a.burnout.mass > 0 and a.burnout.mass < a.launch.mass, name
        flown += 1
    assert set(refused) == set(REFUSED), refused
    for name, fragment in REFUSED.items():
        assert refused[name].startswith(name) and fragment in refused[name] and "\n" not in refused[name]
    assert flown == len(names) - len(REFUSED)
