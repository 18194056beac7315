"""A Rocket handed to the Python API held to what ``windtunnel.load`` holds a file to. A Rocket built in code is
checked by nothing else: a NaN or negative mass was left out in silence (a 60 g tail camera of mass NaN read GO at
1.60 cal, 0.38 cal with it), a body with a gap read GO, and a list changed after an analysis was not seen. Each
refusal is one ``InputError`` naming the part and field; SI throughout, as the model is."""
from __future__ import annotations

import math
from dataclasses import fields
from numbers import Integral, Real

from .errors import InputError
from .shapes import SHAPES

KINDS = ("nose", "body", "transition")
PARTS = ("body", "fins", "masses", "lugs", "tube_fins", "pods")   # a Rocket's tuples of parts
PART_KINDS = {"body": "BodySegment", "fins": "FinSet", "masses": "MassItem", "lugs": "LaunchLug",
              "tube_fins": "TubeFinSet", "pods": "Pod"}   # the model's class of each (model.py)
# m: how far a body's segment may start from where the one ahead ends (every loaded input's meet exactly)
JOINT = 1e-6
# a fin set's body_radius against the body's radius at its mid-root, as the readers take it (the loaded inputs:
# 0.34 % at most, a mesh's fins measured apart from its profile); a diameter for the radius is 100 % off
FIN_RADIUS = 0.05


def checked(rocket):
    """``rocket`` if every part of it is one a file could give; else an ``InputError`` naming the part's field."""
    file = rocket.source or ""
    _frozen(rocket, file)
    if not rocket.body:
        raise InputError(file, "Rocket.body", "is empty: a rocket has a body (a nose, tubes, transitions)")
    _body(rocket.body, "Rocket.body", file)
    measured = rocket.mesh is not None   # a mesh's fins whose plates gave no thickness are read 0 (fins.py)
    for i, fins in enumerate(rocket.fins):
        _fins(fins, f"Rocket.fins[{i}]", file, rocket.body, measured)
    for i, item in enumerate(rocket.masses):
        where = f"Rocket.masses[{i}] ({item.name!r})"
        _number(item.mass, f"{where}.mass", file, "a mass in kg", low=0.0)
        _number(item.x, f"{where}.x", file, "a position in m from the nose tip")
        _number(item.inertia, f"{where}.inertia", file, "a moment of inertia in kg·m²", low=0.0)
    if rocket.motor is not None:
        _mount(rocket.motor, "Rocket.motor", file)
    for name in ("recovery", "drogue"):
        if getattr(rocket, name) is not None:
            _recovery(getattr(rocket, name), f"Rocket.{name}", file)
    for i, lug in enumerate(rocket.lugs):
        where = f"Rocket.lugs[{i}] ({lug.name!r})"
        _number(lug.x, f"{where}.x", file, "a position in m from the nose tip")
        for name in ("length", "outer_diameter", "inner_diameter", "frontal_area"):
            _number(getattr(lug, name), f"{where}.{name}", file, "a size in SI", low=0.0)
        _structure(lug.structure, where, file)
    for i, tubes in enumerate(rocket.tube_fins):
        where = f"Rocket.tube_fins[{i}] ({tubes.name!r})"
        _count(tubes.count, f"{where}.count", file)
        _number(tubes.x0, f"{where}.x0", file, "a position in m from the nose tip")
        for name, above in (("length", True), ("outer_radius", True), ("inner_radius", False), ("body_radius", False)):
            _number(getattr(tubes, name), f"{where}.{name}", file, "a length in m", low=0.0, above=above)
        _number(tubes.roll, f"{where}.roll", file, "an angle in radians")
        _radians(tubes.roll, "roll", f"{where}.roll", file)
        _structure(tubes.structure, where, file)
    for i, pod in enumerate(rocket.pods):
        where = f"Rocket.pods[{i}] ({pod.name!r})"
        _count(pod.count, f"{where}.count", file)
        _number(pod.radial_offset, f"{where}.radial_offset", file, "a distance in m from the axis", low=0.0)
        if pod.body:
            _body(pod.body, f"{where}.body", file)
        for k, fins in enumerate(pod.fins):
            _fins(fins, f"{where}.fins[{k}]", file, pod.body, measured)
    from .plausibility.size import refuse_implausible
    refuse_implausible(rocket, file)   # as load: a length no rocket has (one built in mm: 270 m long), or too heavy
    return rocket


def _frozen(rocket, file: str) -> None:
    """A Rocket is frozen, and what an analysis works out of it is kept with it: a list in it (``masses=[…]``)
    appended to after one analysis was not seen by the next. Its hash is what finds a list anywhere in it; a
    generator (``masses=(m for m in …)``) hashes, but is used up by the first pass over it."""
    from . import model
    for name in PARTS:
        value = getattr(rocket, name)
        if not isinstance(value, tuple):
            raise InputError(file, f"Rocket.{name}", f"is a {type(value).__name__}: a Rocket's parts are a tuple "
                                                     "(give tuple(…))")
        for i, part in enumerate(value):   # (a str or a MassItem among the body failed deep inside, naming no part)
            _kind(part, getattr(model, PART_KINDS[name]), f"Rocket.{name}[{i}]", file)
    for name, kind in (("motor", "MotorMount"), ("recovery", "Recovery"), ("drogue", "Recovery")):
        if getattr(rocket, name) is not None:
            _kind(getattr(rocket, name), getattr(model, kind), f"Rocket.{name}", file)
    if rocket.motor is not None:   # (MotorMount(None, x_aft): an AttributeError)
        _kind(rocket.motor.motor, model.Motor, "Rocket.motor.motor", file)
    try:
        hash(rocket)
    except TypeError:
        for f in fields(rocket):
            if f.compare:
                value = getattr(rocket, f.name)
                try:
                    hash(value)
                except TypeError:
                    raise InputError(file, f"Rocket.{f.name}", f"holds a {_mutable(value)}: a Rocket's parts and "
                                     "their points are tuples (what is worked out of a Rocket is kept with it, so a "
                                     "list changed after an analysis would not be seen): give tuple(…)") from None
        raise


def _kind(part, kind, at: str, file: str) -> None:
    """Refuse a ``part`` that is no ``kind`` (windtunnel's class of it), naming where it is."""
    if not isinstance(part, kind):
        from . import __all__ as api
        named = f"windtunnel.{kind.__name__}" if kind.__name__ in api else f"windtunnel.model.{kind.__name__}"
        raise InputError(file, at, f"expected a {named}, got {part!r}"[:200])


def _mutable(value) -> str:
    """The type of the first unhashable value in ``value`` (a list, an array), found by going down its items."""
    if isinstance(value, tuple):
        for item in value:
            try:
                hash(item)
            except TypeError:
                return _mutable(item)
    if hasattr(value, "__dataclass_fields__"):
        for f in fields(value):
            try:
                hash(getattr(value, f.name))
            except TypeError:
                return _mutable(getattr(value, f.name))
    return type(value).__name__


def _body(body, where: str, file: str) -> None:
    """Each segment's numbers, and the segments end to end from the nose tip aft (``dataclasses.replace`` of one
    leaves the next where it was: a 100 mm nose over the Alpha's tube at 70 mm read GO at 1.83 cal, its design file
    2.15)."""
    for i, seg in enumerate(body):
        at = f"{where}[{i}] ({seg.name!r})"
        if seg.kind not in KINDS:
            raise InputError(file, f"{at}.kind", f"{seg.kind!r} is none of {', '.join(KINDS)}")
        _number(seg.x0, f"{at}.x0", file, "a position in m from the nose tip")
        _number(seg.length, f"{at}.length", file, "a length in m", low=0.0, above=True)
        for name in ("r_fore", "r_aft"):
            _number(getattr(seg, name), f"{at}.{name}", file, "a radius in m", low=0.0)
        if seg.kind != "body" and seg.table is None and seg.r_fore != seg.r_aft and seg.shape not in SHAPES:
            raise InputError(file, f"{at}.shape", f"{seg.shape!r} is none of {', '.join(SHAPES)}")
        if seg.kind == "body" and seg.table is None and seg.r_fore != seg.r_aft:
            raise InputError(file, f"{at}.r_aft", f"{seg.r_aft:g} m, not the r_fore {seg.r_fore:g} m: a body tube has "
                                                  "one radius (a transition changes it)")
        _structure(seg.structure, at, file)
        if i:
            ahead = body[i - 1]
            step = seg.x0 - ahead.x1
            if abs(step) > JOINT:
                said = f"a {step * 1000:.4g} mm gap behind" if step > 0 else f"{-step * 1000:.4g} mm inside"
                raise InputError(file, f"{at}.x0", f"{seg.x0:g} m: {said} {ahead.name!r}, which ends at {ahead.x1:g} "
                                 "m: a body's segments stack end to end, each x0 the x0 + length of the one ahead "
                                 "(dataclasses.replace of one leaves the next where it was)")


def _fins(fins, where: str, file: str, body, measured: bool = False) -> None:
    at = f"{where} ({fins.name!r})"
    _count(fins.count, f"{at}.count", file)
    points = fins.planform
    if len(points) < 3 or any(len(p) != 2 for p in points):
        raise InputError(file, f"{at}.planform", "expected three or more (x, y) points, the root chord on y = 0")
    for k, (x, y) in enumerate(points):
        _number(x, f"{at}.planform[{k}]", file, "x in m aft of the root's leading edge")
        _number(y, f"{at}.planform[{k}]", file, "y in m outward from the body's surface")
    if not fins.span > 0:   # (a root chord of 0, as a mesh's fins may be read, is the fins check's to fail)
        raise InputError(file, f"{at}.planform", "expected a span outward from the root chord on y = 0 (y > 0)")
    _number(fins.x_root_le, f"{at}.x_root_le", file, "a position in m from the nose tip")
    _number(fins.thickness, f"{at}.thickness", file, "a thickness in m", low=0.0)
    # 0 only from a mesh, whose fin plates may give none (``measured``); built in code it read GO, warned "thinner
    # than paper"
    if fins.thickness == 0 and not measured:
        raise InputError(file, f"{at}.thickness", "0 m: a fin has a thickness, which sets its mass and "
                                                  "drag (a design file and an .ork refuse 0 too): give it in metres, "
                                                  "1/8 in = 0.003175")
    _number(fins.body_radius, f"{at}.body_radius", file, "a radius in m", low=0.0)
    for name in ("roll", "cant"):
        _number(getattr(fins, name), f"{at}.{name}", file, "an angle in radians")
    for name in ("roll", "cant"):
        _radians(getattr(fins, name), name, f"{at}.{name}", file)
    _structure(fins.structure, at, file)
    from .model import body_radius_at
    mid = fins.x_root_le + 0.5 * fins.root_chord
    radius = body_radius_at(body, mid) if body else 0.0
    if radius > 0 and abs(fins.body_radius - radius) > FIN_RADIUS * radius:
        raise InputError(file, f"{at}.body_radius", f"{fins.body_radius * 1000:.4g} mm, but the body's radius at the "
                         f"fins' mid-root ({mid * 1000:.4g} mm from the nose tip) is {radius * 1000:.4g} mm (a "
                         "diameter for the radius?): the fins' body interference is read from it")


def _radians(value: float, name: str, field: str, file: str) -> None:
    """An angle the model takes in radians held to the bound a design file holds its degrees to (limits.RANGES
    ``name``): FinSet(cant=5), 5° meant, was taken as 5 rad = 286° in silence."""
    from .limits import RANGES
    bound = RANGES[name]
    if not math.radians(bound.low) <= value <= math.radians(bound.high):
        raise InputError(file, field, f"{value:g} rad = {math.degrees(value):.4g}°, outside {bound.low:g}–"
                                      f"{bound.high:g}° ({bound.what}); the model takes radians: if {value:g}° is "
                                      f"meant, give math.radians({value:g}) = {math.radians(value):.4g} rad")


def _structure(st, at: str, file: str) -> None:
    _number(st.density, f"{at}.structure.density", file, "a density in kg/m³", low=0.0)
    if st.thickness is not None:
        _number(st.thickness, f"{at}.structure.thickness", file, "a wall in m (None: solid)", 0.0)
    if st.mass is not None:
        _number(st.mass, f"{at}.structure.mass", file, "a mass in kg (None: its material's)", low=0.0)
    if st.cg is not None:
        _number(st.cg, f"{at}.structure.cg", file, "a position in m from the nose tip (None: its shape's)")


def _mount(mount, at: str, file: str) -> None:
    _motor(mount.motor, f"{at}.motor", file)
    _number(mount.x_aft, f"{at}.x_aft", file, "the motor's aft end in m from the nose tip")
    if mount.delay is not None:
        _number(mount.delay, f"{at}.delay", file, "a delay in s", low=0.0)
    if mount.bore is not None:
        _number(mount.bore, f"{at}.bore", file, "a diameter in m", low=0.0, above=True)
    _count(mount.count, f"{at}.count", file)


def _motor(motor, at: str, file: str) -> None:
    """A Motor as the thrust-curve readers give one (inputs/motors.physical): a propellant heavier than its motor
    (a burnout mass below 0) hung assess for minutes; a NaN in the curve was said as "the drag is far larger than the
    rocket's weight"."""
    for name in ("diameter", "length", "total_mass"):
        _number(getattr(motor, name), f"{at}.{name}", file, "a size in SI (m, kg)", low=0.0, above=True)
    _number(motor.propellant_mass, f"{at}.propellant_mass", file, "a mass in kg", low=0.0)
    if motor.propellant_mass > motor.total_mass:
        raise InputError(file, f"{at}.propellant_mass", f"{motor.propellant_mass:g} kg, more than the motor's "
                                                        f"total_mass {motor.total_mass:g} kg")
    curves = {"time": motor.time, "thrust": motor.thrust, "mass_curve": motor.mass_curve, "cg_curve": motor.cg_curve}
    for name, curve in curves.items():
        if curve is None and name in ("mass_curve", "cg_curve"):
            continue
        if len(curve) < 2 or len(curve) != len(motor.time):
            raise InputError(file, f"{at}.{name}", f"expected a number at each of the {len(motor.time)} time points "
                                                   f"(two or more), got {len(curve)}")
        for k, value in enumerate(curve):
            _number(value, f"{at}.{name}[{k}]", file, "a number in SI (s, N, kg, m)", low=0.0)
    if any(b < a for a, b in zip(motor.time, motor.time[1:])):
        raise InputError(file, f"{at}.time", "must rise from the ignition (s from 0, in order)")
    from . import limits
    burn = motor.time[-1]
    try:   # as a thrust-curve file's reader (inputs/motors): times in ms flew as "the drag is far larger than …"
        limits.check("burn_time", burn, file, f"{at}.time")
    except InputError as exc:
        ms = limits.RANGES["burn_time"].low <= burn / 1000 <= limits.RANGES["burn_time"].high
        raise InputError(file, f"{at}.time", f"a burn of {exc.message}"
                         + (f"; times in ms? (a burn of {burn / 1000:g} s): the curve's times are in s" if ms
                            else "")) from None


def _recovery(device, at: str, file: str) -> None:
    for name in ("diameter", "cd", "length", "width", "deploy_delay"):
        _number(getattr(device, name), f"{at}.{name}", file, "a number in SI", low=0.0)
    if device.deploy_altitude is not None:
        _number(device.deploy_altitude, f"{at}.deploy_altitude", file, "a height in m above the pad", low=0.0)


def _count(value, field: str, file: str) -> None:
    if isinstance(value, bool) or not isinstance(value, Integral) or value < 1:
        raise InputError(file, field, f"expected a whole number from 1, got {value!r}"[:200])


def _number(value, field: str, file: str, what: str, low: float | None = None, above: bool = False) -> None:
    """``value`` a finite number (not a bool or a string), at least ``low`` (more than it where ``above``)."""
    if isinstance(value, bool) or not isinstance(value, Real):
        raise InputError(file, field, f"expected {what}, got {value!r}"[:200])
    if not math.isfinite(value):
        raise InputError(file, field, f"must be a finite number ({what}), got {value!r}")
    if low is not None and (value <= low if above else value < low):
        raise InputError(file, field, f"{value:g}: expected {what}, {'more than' if above else 'at least'} {low:g}")
