"""RockSim .rse motor files (XML ``<engine-database>``): every delay the maker offers, and the mass and CG
through the burn.

``<engine code= mfg= dia= len= initWt= propWt= delays=…>`` with ``<data><eng-data t= f= m= cg=/>…</data>``:
lengths in millimetres, masses in grams; ``m`` is the propellant left at time t and ``cg`` the motor's CG
from its fore end (RockSim's format, as thrustcurve.org publishes it). A file may hold several engines.
"""
from __future__ import annotations

import math

from ..errors import InputError
from ..model import Motor
from .delays import normalise_delays
from .curve import in_time_order, later_of_repeated_times
from .motors import maker_name, physical


def parse_rse(data: bytes | str, source: str = "", strict: bool = True, refused: list | None = None) -> list[Motor]:
    """All engines in a RockSim file; with ``strict=False`` (the bundled catalogue) a bad one is skipped, and
    (its code, InputError) added to ``refused`` when given."""
    import defusedxml
    import defusedxml.ElementTree as SafeET
    from xml.etree.ElementTree import ParseError

    try:
        root = SafeET.fromstring(data, forbid_dtd=True, forbid_entities=True, forbid_external=True)
    except (defusedxml.DefusedXmlException, ParseError) as exc:
        raise InputError(source, "XML", f"not a RockSim engine file ({exc})") from None
    motors = []
    for index, el in enumerate(root.iter("engine")):
        try:
            motors.append(_engine(el, source, index))
        except InputError as exc:
            if strict:
                raise
            if refused is not None:
                refused.append(((el.get("code") or "").strip(), exc))
    if not motors:
        raise InputError(source, "", "no <engine> found (not a RockSim .rse file?)")
    return motors


def _number(el, attr: str, source: str, where: str, default: float | None = None) -> float:
    text = el.get(attr)
    if text is None:
        if default is None:
            raise InputError(source, f"{where}.{attr}", "missing")
        return default
    try:
        value = float(text)
    except ValueError:
        raise InputError(source, f"{where}.{attr}", f"not a number ({text[:30]!r})") from None
    if not math.isfinite(value):
        raise InputError(source, f"{where}.{attr}", f"not a finite number ({text[:30]!r})")
    return value


def _engine(el, source: str, index: int) -> Motor:
    code = (el.get("code") or "").strip()
    where = f"engine {code or index + 1}"
    dia, length = _number(el, "dia", source, where) / 1000, _number(el, "len", source, where) / 1000
    total, prop = _number(el, "initWt", source, where) / 1000, _number(el, "propWt", source, where) / 1000
    if not code or dia <= 0 or length <= 0 or not 0 <= prop <= total or total <= 0:
        raise InputError(source, where, "needs a code, a positive diameter and length, and 0 ≤ propWt ≤ initWt")
    points = [(_number(d, "t", source, where), _number(d, "f", source, where),
               _number(d, "m", source, where, -1.0), _number(d, "cg", source, where, -1.0))
              for d in el.iter("eng-data")]
    points, reordered = in_time_order(points, [f"data point {i + 1}" for i in range(len(points))], source, where)
    points = later_of_repeated_times(points)
    if len(points) < 2:
        raise InputError(source, where, "has fewer than two thrust points")
    if points[0][0] > 0:
        points.insert(0, (0.0, 0.0, points[0][2], points[0][3]))
    times = [p[0] for p in points]
    if any(b <= a for a, b in zip(times, times[1:])):
        raise InputError(source, where, "thrust-curve times must increase")
    if any(p[1] < 0 for p in points):
        raise InputError(source, where, "negative thrust in the curve")
    if points[-1][1] != 0.0:
        points.append((times[-1] + 1e-3, 0.0, points[-1][2], points[-1][3]))
    tabulated = all(p[2] >= 0 for p in points)
    cg_given = all(p[3] >= 0 for p in points)
    # ``m`` is the propellant left; a file whose first ``m`` is the loaded motor's mass tabulates the whole motor
    empty = 0.0 if tabulated and abs(points[0][2] / 1000 - total) < abs(points[0][2] / 1000 - prop) else total - prop
    return physical(Motor(designation=code, manufacturer=maker_name(el.get("mfg", "")), diameter=dia,
                          length=length, delays=normalise_delays((el.get("delays") or "").split(",")),
                          propellant_mass=prop, total_mass=total, time=tuple(p[0] for p in points),
                          thrust=tuple(p[1] for p in points), source=source,
                          mass_curve=tuple(min(empty + p[2] / 1000, total) for p in points) if tabulated else None,
                          cg_curve=tuple(min(p[3] / 1000, length) for p in points) if cg_given else None,
                          notes=(reordered,) if reordered else ()), source, where)
