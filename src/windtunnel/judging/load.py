"""A design, mesh or OpenRocket file read with the input options as typed (analyze's, report's, fly's and
batch's): the Rocket every command and study judges."""
from __future__ import annotations

import dataclasses
from pathlib import Path

import click

from .. import units
from ..errors import InputError
from ..motor_choice import motored


def default_design() -> Path:
    from ..inputs.files import bundled_examples
    return bundled_examples() / "alpha.toml"


def resolve_design(design: str | None) -> Path:
    """The design path, or the bundled Alpha-like example (announced on stderr)."""
    if design:
        return Path(design)
    path = default_design()
    click.echo(f"windtunnel: no design given; analysing the bundled example {path.name}", err=True)
    return path


def parse_speed(text: str, option: str, range_name: str, length_unit: str | None = None) -> float:
    """A CLI speed such as "5 m/s" or "20 mph" in m/s (a bare number is in m/s), inside its limits range; a
    wind to launch in (``wind_speed``) or the day's wind limit given bare above the safety code's limit is asked for
    its unit (``--wind-limit 20``: 20 mph, or 20 m/s?), as one is in a design of inches or feet (``length_unit``,
    the design's: limits.check_bare_wind)."""
    from .. import limits
    try:
        speed = units.parse(text, "speed", "m/s")
    except units.UnitError as exc:
        raise InputError("", option, str(exc)) from None
    if range_name in ("wind_speed", "wind_limit"):
        limits.check_bare_wind(text, speed, "", option, length_unit)
    return limits.check(range_name, speed, "", option)


def load_input(design, units, axis, nose, material, density, wall, infill, mass_text, extras, stage, config,
               motor_specs=()):
    """The Rocket from DESIGN (or the bundled example), with only the input options actually given;
    ``motor_specs`` ("C6-5", "2=C6-0", a .eng file) replace the design's motors, per stage for an .ork."""
    from ..plausibility.size import refuse_implausible

    path = resolve_design(design)
    given = dict(units=units, axis=axis, nose=nose, material=material, density=density, wall=wall,
                 infill=infill, mass=mass_text, extras=extras, stage=stage, config=config)
    rocket = motored(path, {k: v for k, v in given.items() if v is not None}, motor_specs)
    refuse_implausible(rocket, str(path), units is not None)
    return path, said_weighed(rocket, mass_text)


def said_weighed(rocket, mass_text: str | None, before=None):
    """``rocket`` with the warning that --mass (``mass_text``) is the mesh's own, the parts it lacks added
    (``weighed_with_parts``), said of its motor as it is now; ``before``: the rocket loaded, whose warning this one
    replaces (fly's --motor, put in after loading: its warning named the --with file's D12 and a launch mass 0.7 g
    off while the E30 flew)."""
    from ..inputs.mesh.construction import weighed_with_parts
    if mass_text is None:
        return rocket
    stale = weighed_with_parts(before, mass_text) if before is not None else None
    said = weighed_with_parts(rocket, mass_text)
    kept = tuple(w for w in rocket.warnings if stale is None or w != stale)
    return dataclasses.replace(rocket, warnings=kept + ((said,) if said is not None else ()))


def refused(path, refusal: tuple[str, str] | None) -> None:
    """A rule of ``refusals`` (which the Python API keeps too) as the command's one line about ``path``."""
    if refusal is not None:
        raise InputError(str(path), *refusal)


INPUT_OPTIONS = ("units", "axis", "nose", "material", "density", "wall", "infill", "mass_text", "extras", "stage",
                 "config")   # load_input's, as analyze reads its input

