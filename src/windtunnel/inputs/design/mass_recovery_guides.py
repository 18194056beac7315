"""The ``[[mass]]`` items, the ``[recovery]`` devices and the ``[[lug]]`` launch guides (lugs and rail buttons).
"""
from __future__ import annotations

import re

from ... import limits, units
from ...flight.recovery import RIPSTOP, streamer_cd
from ...model import LaunchLug, MassItem, PARACHUTE_CD, Recovery
from .keys import FINISHES
from .table import _Table, _bare


# A [[mass]] item's inertia with its unit: a mass unit times a length unit squared ("8e-5 kg m2", "80 g·cm²")
INERTIA = re.compile(r"^\s*(?P<n>[0-9.]+(?:e[+-]?[0-9]+)?)\s*(?P<mass>[a-z]+)\s*[·*. ]?\s*(?P<length>[a-z]+)"
                     r"\s*(?:\^?2|²)\s*$", re.IGNORECASE)


def _inertia(t: _Table) -> float:
    """A [[mass]] item's pitch moment of inertia about its own CG, kg·m²: bare in the file's (mass unit)·(length
    unit)², g·mm² in a g/mm file (a bare 8e-5 meant in kg·m² is 1e9 times too small: nothing says so), or with
    its unit, as every output prints it ("8e-5 kg m2")."""
    raw = t.data.get("inertia")
    if not isinstance(raw, str):
        return t.number("inertia", 0.0, nonnegative=True) * units.MASS[t.mass_unit] * units.LENGTH[t.length_unit] ** 2
    found = INERTIA.match(raw)
    mass, length = (found["mass"].lower(), found["length"].lower()) if found else ("", "")
    if mass not in units.MASS or length not in units.LENGTH:
        raise t.error("inertia", f"{raw!r} is not an inertia: a number, bare in the file's {t.mass_unit}·"
                                 f"{t.length_unit}², or with its unit, a mass unit times a length unit squared "
                                 "(\"8e-5 kg m2\", \"80 g cm2\")")
    return float(found["n"]) * units.MASS[mass] * units.LENGTH[length] ** 2


def _mass_item(t: _Table, rocket_length: float) -> MassItem:
    position = t.length("position", required=True, nonnegative=True)
    if position > rocket_length:
        u = t.length_unit
        # the unit it lies inside the rocket in (a --with file's bare 300, read in metres, meant mm)
        fits = limits.fitting_unit(units.to(position, u), 0.0, rocket_length, exclude=u, readings=("mm", "cm", "in"))
        hint = f"; did you mean {units.to(position, u):.4g} {fits}?" if fits and not t.written("position") else ""
        raise t.error("position", f"{units.to(position, u):.4g} {u} is behind the rocket's aft end (at "
                                  f"{units.to(rocket_length, u):.4g} {u}; positions are from the nose tip){hint}")
    inertia = _inertia(t)
    t._limit("inertia", inertia, "inertia")
    # zero allowed: "no nose weight" is where a sweep of it starts
    return MassItem(name=t.text("name", "mass"), mass=t.mass("mass", required=True, zero_ok=True), x=position,
                    inertia=inertia, bare_kg=t.bare_kg("mass"), bare_in=t.bare_in("mass"), written=t.written("mass"),
                    position_written=t.written("position"))


def _rail_button(t: _Table, rocket_length: float) -> LaunchLug:
    """A rail button: ``diameter`` (its flange) along the body, ``height`` above it, and the ``side_area`` its
    drag acts on (in the file's length unit squared; default height × diameter, OpenRocket RailButtonCalc
    takes off the notch beside the post). Its mass: ``mass``, else a solid cylinder of the material (mass.lug_part:
    computed, not said measured)."""
    diameter = t.length("diameter", required=True, positive=True)
    height = t.length("height", required=True, positive=True)
    x = t.length("position", required=True)
    _guide_on_body(t, "button", x, diameter, rocket_length)
    scale = units.parse(1.0, "length", t.length_unit)
    side = t.number("side_area", positive=True)
    side = height * diameter if side is None else side * scale * scale
    if side > height * diameter * (1 + 1e-9):
        raise t.error("side_area", "is larger than the button's height × diameter")
    st = t.structure(solid_default=True, extent=(x, x + diameter))
    return LaunchLug(name=t.text("name", "rail button"), x=x, length=diameter, outer_diameter=height,
                     structure=st, finish=t.text("finish", choices=FINISHES), kind="button", frontal_area=side)


MAIN_ALTITUDE_TYPICAL = 150.0   # m: the usual main setting (500 ft); a bare 500 reads as feet, a bare 150 as metres


def _deploy_altitude_plausible(t: _Table, altitude: float) -> None:
    """A main's altitude within its range; a bare number outside it (read in the file's length unit, often
    mm or inches) is answered with the unit it fits nearest a usual main altitude: 150 in a millimetre file is
    0.15 m, "did you mean 150 m?"; 500 in an inch file is 12.7 m, "did you mean 500 ft?"."""
    bounds, raw = limits.RANGES["deploy_altitude"], _bare(t.data["deploy_altitude"])
    if bounds.low <= altitude <= bounds.high or raw is None:
        limits.check("deploy_altitude", altitude, t.file, t.name("deploy_altitude"))
        return
    alt = limits.fitting_unit(float(raw), bounds.low, bounds.high, t.length_unit, limits.HEIGHTS,
                              prefer=MAIN_ALTITUDE_TYPICAL)
    hint = f'; did you mean "{raw:g} {alt}"?' if alt else ""
    raise t.error("deploy_altitude", f"{raw:g} {t.length_unit} is outside {bounds.low:g}–{bounds.high:g} m "
                                     f"({bounds.what}){hint}")


# A design file's streamer with no cd: OpenRocket's estimate for its strip (flight/recovery.streamer_cd) in ripstop
# nylon, OpenRocket's default streamer material, kg/m² (the file gives the streamer none). 0.3, the value it had,
# is five times the 0.06 of a 1 m strip: its descent read slower than OpenRocket's for the same streamer.
STREAMER_MATERIAL = RIPSTOP


def _recovery(t: _Table) -> Recovery:
    kind = t.kind("recovery", ["parachute", "streamer"])
    deploy = t.text("deploy", "ejection", choices=["ejection", "apogee", "altitude"])
    altitude = t.height("deploy_altitude", positive=True)   # above the launch site
    if (deploy == "altitude") != (altitude is not None):
        raise t.error("deploy_altitude" if altitude is not None else "deploy",
                      "goes with deploy = \"altitude\"" if altitude is not None else
                      "\"altitude\" needs deploy_altitude, e.g. \"150 m\" (above the launch site)")
    if altitude is not None:
        _deploy_altitude_plausible(t, altitude)
    # seconds from its event (the charge, apogee, the altitude) to its opening: an .ork's deploydelay
    when = dict(deploy=deploy, deploy_altitude=altitude,
                deploy_delay=t.seconds("deploy_delay", 0.0, limit="deploy_delay"))
    if kind == "parachute":
        return Recovery(kind=kind, diameter=t.length("diameter", required=True, positive=True), **when,
                        # on the nominal diameter
                        cd=t.number("cd", PARACHUTE_CD, positive=True, limit="drag_coefficient"))
    length = t.length("length", required=True, positive=True)
    width = t.length("width", required=True, positive=True)
    cd = t.number("cd", None, positive=True, limit="drag_coefficient")
    # none given: OpenRocket's estimate, said where the descent is
    estimate = streamer_cd(length, STREAMER_MATERIAL)
    said = "" if cd is not None else (f"assumed (none given): OpenRocket's estimate for a {length:g} m strip of "
                                      "ripstop nylon (its default material); give its cd")
    return Recovery(kind=kind, length=length, width=width, **when, cd=estimate if cd is None else cd, cd_said=said,
                    material=STREAMER_MATERIAL if cd is None else 0.0)


def _guide_on_body(t: _Table, what: str, x: float, length: float, rocket_length: float) -> None:
    """Refuse a lug or button whose middle is off the body, ahead of the nose tip or behind the aft end: it guides
    nothing. One overhanging either end a little guides (its position below 0: ahead of the tip), read as it is and
    its overhang said (plausibility._guides), as an .ork's (inputs/ork/map._within_rocket) and as export writes it."""
    if x + length / 2 > rocket_length:
        raise t.error("position", f"puts the {what}'s middle behind the rocket's aft end: it guides nothing")
    if x + length / 2 < 0:
        raise t.error("position", f"puts the {what}'s middle ahead of the nose tip: it guides nothing")


def _lug(t: _Table, rocket_length: float) -> LaunchLug:
    if t.kind("lug", ["lug", "button"]) == "button":
        return _rail_button(t, rocket_length)
    length = t.length("length", required=True, positive=True)
    outer = t.length("diameter", required=True, positive=True)
    inner = t.length("inner_diameter", default=0.0, nonnegative=True)
    if inner >= outer:
        raise t.error("inner_diameter", "must be smaller than the diameter")
    x = t.length("position", required=True)
    _guide_on_body(t, "lug", x, length, rocket_length)
    return LaunchLug(name=t.text("name", "launch lug"), x=x, length=length, outer_diameter=outer,
                     inner_diameter=inner, structure=t.structure(solid_default=True, extent=(x, x + length)),
                     finish=t.text("finish", choices=FINISHES))
