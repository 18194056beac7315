"""The Python API as a notebook user meets it (api2): a fin of no thickness built in code, a ground temperature with
its unit, sub-degree pivot releases and a degree α grid, load's gram and millimetre arguments, the results' reprs."""
from __future__ import annotations

from dataclasses import replace

import pytest

import windtunnel
from windtunnel import InputError

from conftest import EXAMPLES, ROOT
from test_api_rocket import hand_rocket


def test_a_fin_of_no_thickness_built_in_code_is_refused_a_meshs_is_read():
    """FinSet(thickness=0) built in code read GO with a "thinner than paper" warning; a design file and an .ork
    refuse a fin of no thickness, and so does the API now. A mesh's fins may be read 0 thick (their plates gave no
    thickness): a Rocket that load read from a mesh keeps working."""
    rocket = hand_rocket()
    flat = replace(rocket, fins=(replace(rocket.fins[0], thickness=0.0),))
    for call in (windtunnel.analyze, windtunnel.assess, windtunnel.pivot, windtunnel.fly):
        with pytest.raises(InputError, match=r"Rocket.fins\[0\] \('fins'\).thickness: 0 m: a fin has a thickness"):
            call(flat)
    mesh = windtunnel.load(ROOT / "meshes" / "alpha.stl", material="PLA")
    assert mesh.mesh is not None and mesh.fins[0].thickness > 0
    unmeasured = replace(mesh, fins=tuple(replace(f, thickness=0.0) for f in mesh.fins))
    assert windtunnel.analyze(unmeasured).verdict == windtunnel.analyze(mesh).verdict


def test_atmosphere_takes_a_ground_temperature_with_its_unit():
    """Atmosphere(temperature=30) was a TypeError. With its unit it is the ground's temperature, as --temperature
    reads it; a bare number is refused naming the readings that are a launch day's (in SI it would be 30 K)."""
    from windtunnel.flight.atmosphere import standard
    for text, celsius in (("30 C", 30.0), ("86 F", 30.0), ("303.15 K", 30.0), ("-5 C", -5.0)):
        air = windtunnel.Atmosphere(1000.0, temperature=text)
        assert air.state(0.0).temperature == pytest.approx(celsius + 273.15)
        assert air.temperature_offset == pytest.approx(celsius + 273.15 - standard(1000.0)[0])
    assert windtunnel.Atmosphere(temperature="15 C") == windtunnel.Atmosphere()   # the standard day at sea level
    for bare, said in ((30, r'"30 C" \(30 °C\) or "30 F" \(-1 °C\)'), ("30", '"30 C"'), (300, r'"300 K" \(27 °C\)'),
                       (1000, "no reading of it")):
        with pytest.raises(InputError, match=f"Atmosphere.temperature: a bare .* has no unit: .*{said}"):
            windtunnel.Atmosphere(temperature=bare)
    with pytest.raises(InputError, match="not both"):
        windtunnel.Atmosphere(temperature="30 C", temperature_offset=5.0)
    with pytest.raises(InputError, match="site_temperature|launch site's ground temperature"):
        windtunnel.Atmosphere(temperature="90 C")
    hot = windtunnel.Launch(atmosphere=windtunnel.Atmosphere(temperature="40 C"))
    cool = windtunnel.Launch(atmosphere=windtunnel.Atmosphere(temperature="0 C"))
    alpha = EXAMPLES / "alpha.toml"
    assert windtunnel.fly(alpha, launch=hot).apogee.altitude > windtunnel.fly(alpha, launch=cool).apogee.altitude
