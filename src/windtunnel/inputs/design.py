"""The TOML design file → ``Rocket``.

Components stack from the nose tip aft in the order listed; positions are distances from the nose tip.
Lengths are in ``units.length`` and masses in ``units.mass`` unless a value carries its own unit.
"""
from __future__ import annotations

import difflib
import math
import shlex
import re
import tomllib
from dataclasses import replace
from pathlib import Path

import numpy as np

from .. import fin_overlap, geometry, limits, materials, pod_place, shapes, tube_pod_overlap, units
from ..errors import InputError, printable
from ..flight.recovery import RIPSTOP, streamer_cd
from ..model import (PARACHUTE_CD, BodySegment, FinSet, LaunchLug, MassItem, MotorMount, Pod, Recovery,
                     Rocket, Structure, TubeFinSet, body_radius_at, touching_radius)
from . import files, kept_parts, motors
from .delay_beside import DESIGN, plugged_beside, plugged_word

TOP_KEYS = {"name", "units", "component", "fins", "mass", "motor", "recovery", "lug", "finish", "fin_section",
            "tube_fins", "pod", "incomplete", "launch", "stage"}
FINISHES = ["rough", "unfinished", "regular", "smooth", "polished"]   # flight/drag.py roughness heights
FIN_SECTIONS = ["square", "rounded", "airfoil", "wedge"]   # drag.FIN_SECTIONS (imported lazily there)
# other names a flyer gives a sharp section: answered with "did you mean 'wedge'?"
SECTION_SPELLINGS = {name: "wedge" for name in ("diamond", "double wedge", "double-wedge", "sharp", "sharpened",
                                                 "bevelled", "beveled", "bevel", "chamfered", "hexagonal")}
WIND_PROFILES = ["power", "log", "uniform"]                          # flight/wind.py PROFILES
SWEEP_ANGLE = 80.0   # degrees: a trapezoidal fin's sweep angle below it (tan 80° puts the tip 5.7 spans aft)
COMPONENT_KEYS = {"kind", "name", "shape", "length", "diameter", "fore_diameter", "aft_diameter", "parameter",
                  "thickness", "solid", "material", "density", "mass", "cg", "finish"}
FIN_KEYS = {"kind", "name", "count", "root_chord", "tip_chord", "span", "sweep", "thickness", "material",
            "density", "position", "points", "mass", "cg", "roll", "cant", "finish", "fin_section", "bevel"}
MASS_KEYS = {"name", "mass", "position", "inertia"}
ARRAY_TABLES = {"component", "fins", "mass", "lug", "tube_fins", "pod", "stage"}   # the [[name]] tables
MOTOR_KEYS = {"file", "designation", "manufacturer", "position", "delay", "digest", "mount_diameter", "mount_length"}
RECOVERY_KEYS = {"kind", "diameter", "cd", "length", "width", "deploy", "deploy_altitude", "deploy_delay"}
LAUNCH_KEYS = {"rail_length", "rail_angle", "rail_bearing", "wind", "wind_from", "wind_profile", "wind_height",
               "turbulence", "seed", "site_altitude", "temperature"}
TUBE_FIN_KEYS = {"name", "count", "length", "diameter", "thickness", "position", "roll", "material", "density",
                 "mass", "cg", "finish"}
POD_KEYS = {"name", "count", "offset", "roll", "position", "component", "fins"}
LUG_KEYS = {"name", "length", "diameter", "inner_diameter", "position", "material", "density", "mass", "cg",
            "finish", "kind", "height", "side_area"}
# Keys that belong to some kinds of a table only. Written for another kind they would be ignored silently (a
# freeform fin's span, a body tube's shape: a sweep over one gave the same row many times), so they are
# refused. A kind left out is the reader's default (DEFAULT_KIND).
KIND_KEYS = {
    "component": {"diameter": {"nose", "body"}, "fore_diameter": {"transition"}, "aft_diameter": {"transition"},
                  "shape": {"nose", "transition"}, "parameter": {"nose", "transition"}},
    "fins": {"root_chord": {"trapezoidal", "elliptical"}, "span": {"trapezoidal", "elliptical"},
             "tip_chord": {"trapezoidal"}, "sweep": {"trapezoidal"}, "points": {"freeform"}},
    "recovery": {"diameter": {"parachute"}, "length": {"streamer"}, "width": {"streamer"}},
    "lug": {"length": {"lug"}, "inner_diameter": {"lug"}, "height": {"button"}, "side_area": {"button"}},
}
DEFAULT_KIND = {"fins": "trapezoidal", "recovery": "parachute", "lug": "lug"}
# Other names of a component's kind (OpenRocket's part names among them), answered with the kind meant: "tube" was
# answered with no suggestion, "body tube" with 'body'
KIND_SPELLINGS = {"component": {"tube": "body", "body tube": "body", "nose cone": "nose", "tail cone": "transition",
                                "boat tail": "transition", "boattail": "transition", "reducer": "transition"}}
# The quantity a bare number of each field is read as (the _Table reader it goes through): a length or a mass
# in the file's [units], an angle in degrees, the [launch] wind in m/s. Whoever writes or varies a field
# (sweep --vary) says the unit its bare numbers are in by this.
BARE_KIND = {**dict.fromkeys(("length", "diameter", "fore_diameter", "aft_diameter", "thickness", "cg", "root_chord",
                              "tip_chord", "span", "sweep", "position", "offset", "inner_diameter", "height", "width",
                              "mount_diameter", "mount_length", "deploy_altitude", "rail_length", "wind_height",
                              "site_altitude", "bevel"),
                             "length"),
             "mass": "mass", **dict.fromkeys(("roll", "cant", "rail_angle", "rail_bearing", "wind_from"), "angle"),
             "wind": "speed"}
# Fields a quantity of a second kind sets too (``_sweep``: a trapezoidal fin's sweep as a length or its angle)
ALSO_KIND = {"sweep": "angle", "site_altitude": "height", "deploy_altitude": "height"}   # (heights: "1.5 km" too)
_NOUNS = {"component": "component", "fins": "fin set", "recovery": "recovery device", "lug": "launch guide"}


def _article(word: str) -> str:
    return "an" if word[:1].lower() in "aeiou" else "a"


def kind_keys(section: str, allowed: set[str], kind: str | None) -> set[str]:
    """The keys of ``allowed`` (a ``section``'s) that a table of ``kind`` uses."""
    only = KIND_KEYS.get(section, {})
    return {k for k in allowed if k not in only or kind in only[k]}


# The tables whose keys depend on their kind (KIND_KEYS), by the keys they allow
KIND_TABLES = {"component": COMPONENT_KEYS, "fins": FIN_KEYS, "recovery": RECOVERY_KEYS, "lug": LUG_KEYS}


def _keys_of_its_kind(data: dict, allowed: set[str]) -> set[str]:
    """The keys of ``allowed`` that the table ``data``'s kind takes, where its kind is one (a misspelt kind is
    refused when it is read); else all of ``allowed``."""
    for section, keys in KIND_TABLES.items():
        kind = data.get("kind", DEFAULT_KIND.get(section))
        if keys == allowed and isinstance(kind, str):
            kind = kind.strip().casefold()   # as _Table.text reads it: "Transition"
            if kind in set().union(*KIND_KEYS[section].values()):
                return kind_keys(section, allowed, kind)
    return allowed


# The tables a design's keys belong in, by their keys: an unknown key that is another table's is said to be its
# (`delay` in [recovery] was "did you mean 'deploy'?", where it is the motor's)
SECTION_KEYS = {"[motor]": MOTOR_KEYS, "[recovery]": RECOVERY_KEYS, "[launch]": LAUNCH_KEYS, "[[fins]]": FIN_KEYS,
                "[[component]]": COMPONENT_KEYS, "[[mass]]": MASS_KEYS, "[[lug]]": LUG_KEYS,
                "[[tube_fins]]": TUBE_FIN_KEYS, "[[pod]]": POD_KEYS, "the top level": TOP_KEYS}
# A tube's inside given as a diameter: its wall is what a design takes (the keys of a lug's, a motor mount's)
INSIDE_KEYS = {"inner_diameter", "inside_diameter", "id", "bore"}


# Other words for a table's own key, by the table: a [[mass]] item's CG is its position (its `cg` is a part's, where
# the part's position is its fore end); the recovery table by what it holds
MEANT = {"[[mass]]": {"cg": "position"},
         # (`fins = 4` in a fin set: its count, not the [[pod]]'s or the top level's fins table)
         "[[fins]]": {"fins": "count"}, "[[tube_fins]]": {"tubes": "count", "tube_fins": "count"},
         "the top level": {"parachute": "recovery", "chute": "recovery", "streamer": "recovery", "engine": "motor",
                           "engines": "motor", "rocket_motor": "motor"}}
# Other words for a key of any table that has it: a fin set's number of fins ("number" was "did you mean 'name'?")
ANY_MEANT = dict.fromkeys(("number", "n", "num", "num_fins", "fin_count", "number_of_fins", "nfins", "n_fins",
                           "fins_count", "quantity", "qty", "how_many"), "count")
# A [motor]'s key for a cluster's size, which a design does not hold ("count" was sent to [[fins]])
CLUSTER_WORDS = {"count", "cluster", "clustered", "cluster_count", "motors", "motor_count", "number_of_motors"}
# Keys a [[component]] is placed by, which it has none of: the stack's order places it
PLACE_WORDS = {"position", "pos", "location", "station", "x", "start", "front"}


def unknown_key_hint(key: str, data: dict, own: set[str], allowed: set[str], where: str) -> str:
    """The words after "unknown key" for ``key`` in the table ``data`` (at ``where``) whose keys are ``allowed``
    (``own``: its kind's): a tube's inside diameter as its wall thickness, (OD − ID)/2; an angle for a key that
    is a length unless written with its unit (sweep_angle = 40: sweep = "40 deg"); the table a key of another
    belongs in; else the nearest key, or the known ones."""
    if key.casefold() in INSIDE_KEYS and "thickness" in own and "diameter" in own:
        od, inner = data.get("diameter"), data[key]
        numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (od, inner))
        said = f": thickness = {(od - inner) / 2:g}" if numbers and od > inner else ""
        return f"a tube's wall is given as its thickness, (OD − ID)/2 with OD its diameter{said}"
    mine = next((name for name, keys in SECTION_KEYS.items() if keys is allowed), "this table")
    meant = MEANT.get(mine, {}).get(key.casefold()) or ANY_MEANT.get(key.casefold())
    if mine == "[[component]]" and key.casefold() in PLACE_WORDS:
        stack = "the [[pod]]'s position places its stack" if where.startswith("pod[") else "from the nose tip"
        return (f"components have no '{key}': they stack aft in the order listed, {stack}; move this "
                "[[component]] table to where the part sits in that order; a part inside or on the body takes a "
                "position: a [[mass]], [[fins]], [[lug]] or the [motor]")
    if meant in own:
        return f"did you mean '{meant}'?"
    if mine == "[motor]" and (meant == "count" or key.casefold() in CLUSTER_WORDS):   # not a fin set's count
        return ("a design holds one motor, its [motor] one motor's: a cluster comes from an .ork (an inner tube's "
                "cluster configuration in OpenRocket); the motor fit, thrust and mass here are of one motor")
    near = nearest_key(key, own)
    if near is not None and ALSO_KIND.get(near) == "angle" and "angle" in key.casefold().split("_"):
        value = data[key]
        typed = f"{value:g}" if isinstance(value, (int, float)) and not isinstance(value, bool) else "40"
        return (f"did you mean '{near}'? An angle needs its unit, {near} = \"{typed} deg\": a bare {near} is a "
                "length in the file's unit")
    others = [name for name, keys in SECTION_KEYS.items() if key in keys and keys is not allowed]
    if others:
        part = [k for k in sorted(own) if key.casefold() in k.split("_")]   # delay: deploy_delay, its own
        also = f"; or did you mean '{part[0]}'?" if len(part) == 1 else ""
        return f"'{key}' is a key of {' and '.join(others[:3])}, not of {mine}: write it there{also}"
    return f"did you mean '{near}'?" if near else f"known: {', '.join(sorted(own))}"


def nearest_key(key: str, keys: set[str]) -> str | None:
    """The key of ``keys`` meant by an unknown ``key``: the same words in another order (``diameter_fore``,
    which difflib reads nearer ``aft_diameter``), else difflib's nearest."""
    words = sorted(key.casefold().split("_"))
    same = [k for k in sorted(keys) if sorted(k.split("_")) == words]
    # of keys that are each a word of it, the last, its head noun: [[launch_lug]] is a lug, not the [launch] table
    named = [w for w in key.casefold().split("_") if w in keys][-1:] if len(set(words) & keys) > 1 else []
    near = same or named or difflib.get_close_matches(key, sorted(keys), n=1)
    return near[0] if near else None


ELLIPSE_POINTS = 181  # planform vertices for an elliptical fin (area error < 0.01 %)
# (1 − cos φ, sin φ) of the ellipse's vertices between its root's ends, worked out once (by math's cos and sin)
_ELLIPSE = np.array([(1.0 - math.cos(p), math.sin(p)) for p in np.linspace(0.0, math.pi, ELLIPSE_POINTS)[1:-1]]).T


def _within(magnitude: float, bounds) -> bool:
    """Whether ``magnitude`` is inside ``bounds`` (a ``limits.Range``), or zero (allowed where the caller allows it)."""
    return magnitude == 0 or bounds.low <= magnitude <= bounds.high


class _Table:
    """One TOML table being read: converts fields to SI and reports errors with the field's full name."""

    def __init__(self, data: dict, where: str, file: str, allowed: set[str], length_unit: str, mass_unit: str,
                 mass_said: bool = True):
        if isinstance(data, list) and data and all(isinstance(d, dict) for d in data):   # [[motor]], twice
            leaf = where.rsplit(".", 1)[-1]
            one = " a design holds one motor (a cluster comes from an .ork);" if leaf == "motor" else ""
            given = f"given {len(data)} times" if len(data) > 1 else "written as an array of tables"
            raise InputError(file, where, f"{given} ([[{leaf}]]) where one table is read:{one} "
                                          f"write one [{leaf}] table")
        if not isinstance(data, dict):
            raise InputError(file, where, f"expected a table, got {data!r}"[:200])
        self.data, self.where, self.file = data, where, file
        self.length_unit, self.mass_unit, self.mass_said = length_unit, mass_unit, mass_said
        if data.keys() <= allowed:   # (the usual case, checked at once; else the first unknown key is named)
            return
        for key in data:
            if key not in allowed:
                own = _keys_of_its_kind(data, allowed)   # a transition's diameter_fore: fore_diameter, not diameter
                hint = unknown_key_hint(key, data, own, allowed, where)
                raise InputError(file, self.name(key), f"unknown key ({hint})")

    def name(self, key: str) -> str:
        return f"{self.where}.{key}" if self.where else key

    def error(self, key: str, message: str) -> InputError:
        return InputError(self.file, self.name(key), message)

    def has(self, key: str) -> bool:
        return key in self.data

    def kind(self, section: str, choices: list[str]) -> str | None:
        """The table's ``kind`` (else the section's default); a key that belongs to other kinds only is refused."""
        kind = self.text("kind", DEFAULT_KIND.get(section), choices=choices, spellings=KIND_SPELLINGS.get(section))
        for key, kinds in KIND_KEYS.get(section, {}).items():
            if key in self.data and kind is not None and kind not in kinds:
                raise self.error(key, f"does not apply to {_article(kind)} {kind} {_NOUNS[section]} (only to "
                                      f"{' and '.join(sorted(kinds))}): remove it, or change its kind")
        return kind

    def _quantity(self, key: str, kind: str, unit: str, required: bool, default, positive: bool,
                  nonnegative: bool, limit: str | None = None):
        if key not in self.data:
            if required:
                raise self.error(key, "missing (required)")
            return default
        raw = self.data[key]
        try:
            value = units.parse(raw, kind, unit)
        except units.UnitError as exc:
            raise self.error(key, str(exc)) from None
        if not math.isfinite(value):
            raise self.error(key, f"must be a finite number (got {raw!r})")
        if positive and value <= 0:
            raise self.error(key, f"must be > 0 (got {raw!r}{'' if isinstance(raw, str) else ' ' + unit})")
        if nonnegative and value < 0:
            raise self.error(key, f"must be ≥ 0 (got {raw!r}{'' if isinstance(raw, str) else ' ' + unit})")
        if kind == "length" and limit is not None and not _within(abs(value), limits.RANGES[limit]):
            number, written = units.split(raw, unit)   # said as written, with the unit that fits ("did you mean")
            raise self.error(key, limits.implausible_length(abs(number), written, limits.RANGES[limit],
                                                            limits.READINGS_OF.get(limit, limits.READINGS)))
        bare, span = _bare(raw), limits.RANGES.get(limit)
        # milliseconds written bare ("delay = 5000"), as --delay 5000 is asked (common.Seconds)
        if kind == "time" and span and bare is not None and (meant := limits.bare_ms_meant(bare, *span.bounds)):
            raise self.error(key, f"{bare:g} s is outside {span.low:g}–{span.high:g} s ({span.what}); {meant}")
        self._limit(key, value, limit, (kind, units.split(raw, unit)[1]) if kind == "mass" else None)
        return value

    def _limit(self, key: str, value: float, limit: str | None, said: tuple[str, str] | None = None) -> None:
        """The magnitude of ``value`` within ``limits.RANGES[limit]`` (zero allowed where the caller allows it);
        ``said``: (its kind, the unit it was written in), to say it in."""
        if limit is not None and not _within(abs(value), limits.RANGES[limit]):
            if said is not None:
                limits.RANGES[limit].check_in(abs(value), said[1], said[0], self.file, self.name(key))
            limits.RANGES[limit].check(abs(value), self.file, self.name(key))

    def seconds(self, key, default=None, limit: str | None = None) -> float | None:
        """A time ≥ 0: a number of seconds, or "5 s"."""
        return self._quantity(key, "time", "s", False, default, False, True, limit)

    def length(self, key, required=False, default=None, positive=False, nonnegative=False, limit="length"):
        return self._quantity(key, "length", self.length_unit, required, default, positive, nonnegative, limit)

    def height(self, key, positive=False):
        """A height above sea level or the ground: a length, or in km or miles (``units.HEIGHT``); the caller
        checks its range."""
        return self._quantity(key, "height", self.length_unit, False, None, positive, False)

    def mass(self, key, required=False, default=None, zero_ok=False):
        return self._quantity(key, "mass", self.mass_unit, required, default, not zero_ok, zero_ok, "mass")

    def bare_kg(self, key: str) -> bool:
        """Whether ``key`` is a bare number read in kg for want of a mass in the file's units: where the rocket
        it makes is implausible, that unit is the slip to name (``plausibility.mass_unit_slip``)."""
        raw = self.data.get(key)
        return not self.mass_said and isinstance(raw, (int, float)) and not isinstance(raw, bool) and raw != 0

    def bare_in(self, key: str) -> str:
        """The file's declared mass unit where ``key`` is a bare number read in it ("" otherwise): a declared "oz"
        over the Alpha's grams reads an 8 oz parachute, which the same slip's hint still asks about."""
        raw = self.data.get(key)
        bare = isinstance(raw, (int, float)) and not isinstance(raw, bool) and raw != 0
        return self.mass_unit if self.mass_said and bare else ""

    def written(self, key: str) -> str:
        """``key`` as written where it carries its own unit ("20 kg"), else "": a slip of that unit is the value's,
        not the units table's (``plausibility.density_problem``)."""
        raw = self.data.get(key)
        return raw.strip() if isinstance(raw, str) else ""

    def bare_length(self, key: str) -> bool:
        """Whether ``key`` is a length written without its unit (0.125, "1/8"): read in the file's, maybe a slip."""
        return key in self.data and units.split(self.data[key], "")[1] == ""

    def number(self, key, default=None, positive=False, nonnegative=False, limit: str | None = None):
        if key not in self.data:
            return default
        raw = self.data[key]
        if isinstance(raw, bool) or not isinstance(raw, (int, float)):
            raise self.error(key, f"must be a number (got {raw!r})")
        if not math.isfinite(raw):
            raise self.error(key, f"must be a finite number (got {raw!r})")
        if positive and raw <= 0:
            raise self.error(key, f"must be > 0 (got {raw!r})")
        if nonnegative and raw < 0:
            raise self.error(key, f"must be ≥ 0 (got {raw!r})")
        self._limit(key, float(raw), limit)
        return float(raw)

    def angle(self, key, limit: str = "roll", default=0.0, compass: bool = False):
        """Degrees in the file (within ``limits.RANGES[limit]``), radians inside; ``compass``: a direction, which
        may be a compass point ("W"), a bearing as ``limits.check_bearing`` takes one."""
        if key not in self.data:
            return default
        try:
            degrees = units.bearing(self.data[key]) if compass else units.parse(self.data[key], "angle", "deg")
        except units.UnitError as exc:
            raise self.error(key, str(exc)) from None
        check = limits.check_bearing if compass else limits.check
        return math.radians(check(limit, degrees, self.file, self.name(key)))

    def text(self, key, default=None, choices=None, spellings: dict | None = None):
        """A string field; with ``choices``, one of them (in any case), an unknown one answered with the nearest
        choice, or the choice of the nearest of ``spellings`` (other names of the choices: "tangent ogiv")."""
        if key not in self.data:
            return default
        raw = self.data[key]
        if not isinstance(raw, str):
            raise self.error(key, f"must be a string (got {raw!r})")
        limits.check_text(raw, self.file, self.name(key))
        if key == "name" and not raw.strip():   # name = "": no name (the report's header was the file alone)
            return default
        if choices is not None and raw not in choices:
            # "Ogive", " vonkarman": what is meant is plain (materials are read so too)
            same = next((c for c in choices if c.casefold() == raw.strip().casefold()), None)
            if same is not None:
                return same
            near = nearest_choice(raw, [*choices, *(spellings or ())])
            hint = f"did you mean '{(spellings or {}).get(near, near)}'? " if near else ""
            raise self.error(key, f"unknown value {raw!r} ({hint}choose from {', '.join(choices)})")
        return raw

    def structure(self, solid_default: bool, extent: tuple[float, float] | None = None) -> Structure:
        """Material or density, wall thickness, and measured mass/CG overrides; a CG override must lie within the
        part's ``extent`` (its fore and aft ends from the nose tip)."""
        material = self.text("material")
        # kg/m³, or with its unit ("0.17 g/cm3"), as a length or a mass may be written
        density = self._quantity("density", "density", "kg/m3", False, None, True, False)
        if density is not None:
            limits.check_density(density, self.file, self.name("density"))
        if material is not None and density is not None:
            raise self.error("density", "give either material or density, not both")
        if material is not None:
            try:
                density = materials.density(material)
            except KeyError:
                raise self.error("material", f"unknown material {material!r}{materials.unknown_hint(material)}; "
                                             "or give density = … kg/m³") from None
        thickness = self.length("thickness", positive=True)
        mass = self.mass("mass")
        if density is None and mass is None:
            raise self.error("material", "missing: give material, density or a measured mass")
        cg = self.length("cg", nonnegative=True)
        if cg is not None and extent is not None:
            self._cg_within(cg, *extent)
        return Structure(density=density or 0.0, thickness=None if solid_default and thickness is None else thickness,
                         material=material or ("" if density is None else f"{density:g} kg/m³"), mass=mass, cg=cg,
                         bare_kg=self.bare_kg("mass"), bare_in=self.bare_in("mass"), written=self.written("mass"),
                         cg_written=self.written("cg"), thickness_bare=self.bare_length("thickness"))

    def _cg_within(self, cg: float, fore: float, aft: float) -> None:
        """Refuse a CG override outside the part (as a [[mass]] behind the tail is): a CG measured from the part's
        own front, or in another unit, would move the rocket's CG to where nothing of it is."""
        if fore - 1e-9 <= cg <= aft + 1e-9:
            return
        u = self.length_unit
        hint = (f"; cg is measured from the nose tip: did you mean {units.to(fore + cg, u):.4g} {u}?"
                if fore + cg <= aft + 1e-9 else "")
        raise self.error("cg", f"{units.to(cg, u):.4g} {u} is outside the part ({units.to(fore, u):.4g}–"
                               f"{units.to(aft, u):.4g} {u} from the nose tip){hint}")


def nearest_choice(raw: str, choices) -> str | None:
    """The choice nearest ``raw`` in any case (difflib's), else the one choice of its stem (its first three
    letters: "cone" for conical, which difflib's ratio, 0.55, does not name); None if none is."""
    near = difflib.get_close_matches(raw.lower(), list(choices), n=1)
    stem = [c for c in choices if len(raw) >= 3 and c[:3] == raw[:3].lower()]
    return near[0] if near else stem[0] if len(stem) == 1 else None


def _array(data: dict, key: str, file: str, where: str | None = None) -> list:
    """The array of tables ``[[key]]`` (empty if absent), at most ``limits.COUNTS["components"]`` long;
    ``where`` is its full name in messages (``pod[0].fins``)."""
    raw, where = data.get(key, []), where or key
    header = re.sub(r"\[\d+\]|(?<=stage) \d+", "", where)   # as written in TOML: pod[0].fins is [[pod.fins]]
    if isinstance(raw, dict):   # [fins] for [[fins]]: its keys were printed back as a dict
        raise InputError(file, where, f"written as one table ([{header}]) where an array of tables is read: write "
                                      f"[[{header}]] (double brackets), one section per part")
    if not isinstance(raw, list) or not all(isinstance(item, dict) for item in raw):
        raise InputError(file, where, f"must be an array of tables ([[{header}]] sections), got {raw!r}"[:200])
    limits.check_count("components", len(raw), file, where)
    return raw


def _read_toml(path: Path, what: str) -> dict:
    return read_toml_text(path, what)[1]


def read_toml_text(path: Path, what: str) -> tuple[str, dict]:
    """(the file's text as decoded, its TOML data), read through ``files`` as every input file is."""
    text = files.read_text(path, what)
    try:
        return text, tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        # (an ASCII STL given to --with is a mesh, not a TOML file with a slip at its line 1)
        raise files.another_input(text[:4096].encode(), str(path), what) or \
            InputError(str(path), "", f"TOML syntax error: {exc}"
                                      f"{_unquoted_hint(text, str(exc)) or _other_format(text)}") from None
    except RecursionError:   # tomllib parses nested arrays and inline tables recursively
        raise InputError(str(path), "", "arrays or tables nested too deeply (hundreds of levels): "
                                        "not a design file") from None


def _other_format(text: str) -> str:
    """For a file TOML refuses that is another text format saved as .toml (JSON, YAML, CSV, XML), which it looks
    like: a design file is TOML, whose every line is a `key = value` or a [table] header."""
    lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        return ""
    first = lines[0]
    if first.startswith("{") or (first.startswith("[") and _json(text)):
        kind = "JSON"
    elif first.startswith("<"):
        kind = "XML"
    elif first == "---" or re.match(r"[\w\s\"'-]+:(\s|$)", first) and "=" not in first:
        kind = "YAML"
    elif "," in first and "=" not in first and all(ln.count(",") == first.count(",") for ln in lines[1:4]):
        kind = "CSV"
    else:
        return ""
    return (f"; it looks like {kind}, not TOML: a design file is TOML (key = value lines and [table] headers, as "
            f"examples/alpha.toml)")


def _json(text: str) -> bool:
    import json
    try:
        json.loads(text)
    except ValueError:
        return False
    return True


def _unquoted_hint(text: str, error: str) -> str:
    """For ``name = Alpha`` or ``length = 70 mm`` (TOML refuses both at that line): the value needs quotes."""
    at = re.search(r"\(at line (\d+)", error)
    lines = text.splitlines()
    if not at or not 0 < int(at.group(1)) <= len(lines):
        return ""
    here = lines[int(at.group(1)) - 1]
    curly = next((q for q in "“”‘’„″" if q in here), None)
    if curly is not None:   # a word processor's quotes: TOML reads only straight ones
        return f"; {curly} is a curly quote (a word processor's): use straight quotes, \" or '"
    header = re.match(r"\s*(\[\[?)\s*([\w.\"-]+)\s*\]", here)
    if header and error.startswith("Cannot declare"):   # tomllib's words for a [table] given twice
        name = header.group(2)
        if header.group(1) == "[" and name in ARRAY_TABLES:
            return f"; [{name}] is a single table: for several, write each as [[{name}]] (double brackets)"
        return f"; [{name}] is given twice: keep one" + (" (a design holds one motor)" if name == "motor" else "")
    if header and error.startswith("Cannot overwrite a value"):   # a key above of the table's name
        name = header.group(2)
        return f"; {name} is both a key above ({name} = …) and this table's name: keep the [{header.group(1)[1:]}" \
               f"{name}]{']' if header.group(1) == '[[' else ''} table" + (
                   " (each mass item is a [[mass]] table with its own name, mass and position)" if name == "mass"
                   else "")
    keyed = re.match(r"\s*([\w.\[\]\"-]+)\s*=", here)
    if keyed and error.startswith("Cannot overwrite a value"):   # tomllib's words for a key given twice in one table
        return f"; {keyed.group(1)[:40]} is given twice in its table: keep one"
    backslashed = re.match(r"\s*([\w.\[\]\"-]+)\s*=\s*\"([^\"]*\\[^\"]*)\"", here)
    if backslashed and error.startswith(("Unescaped", "Invalid hex value")):   # tomllib's words for a bad escape
        return _backslash_hint(*backslashed.groups())
    line = re.match(r"\s*([\w.\[\]\"-]+)\s*=\s*([^\s#\"'\[{][^#]*?)\s*(#.*)?$", here)
    if not line:
        return ""
    key, value = line.groups()[:2]
    # "length = 200," as in a list or a JSON file: the comma is the slip (a unit or a quote aside)
    if value.endswith(",") and value[:-1].strip() and "," not in value[:-1]:
        bare = value[:-1].rstrip()
        fixed = bare if re.fullmatch(r"[-+]?[\d.]+(e[-+]?\d+)?", bare, re.I) else f'"{bare[:60]}"'
        return (f"; the comma after the value is the slip: each line holds one key = value, with no comma at its "
                f"end ({key[:40]} = {fixed})")
    shown = value if len(value) <= 60 else value[:57] + "…"   # shortened inside its quotes, which stay
    comma = units.comma_number(shown)   # the whole number: "1,000.5", not its "1,000"
    if comma and units.typed_decimal(comma) is None:   # "1,000": a thousand, or one? asked; "12,345,678" named
        return f"; {key[:40]} = {shown}: {units.comma_advice(comma)}"
    if comma:       # 70,5 or 2,5 cm: a decimal comma, which TOML reads as the end of the value
        number = units.with_decimal_point(comma)
        fixed = shown.replace(comma, number, 1)
        written = fixed if fixed == number else f'"{fixed}"'
        return f"; a number is written with a decimal point, not a comma: {key[:40]} = {written}"
    if re.fullmatch(r"[-+]?[\d.]+(e[-+]?\d+)?\s*[^\d\s.].*", value, re.I):   # (0.9 is no number with a unit)
        return f"; a number with its unit goes in quotes: {key[:40]} = \"{shown}\""
    if re.fullmatch(r"[A-Za-z].*", value) and value.split()[0] not in ("true", "false", "inf", "nan"):
        return f"; text goes in quotes: {key[:40]} = \"{shown}\""
    return ""


def _backslash_hint(key: str, path: str) -> str:
    """For a Windows path in a "…" string (``file = "motors\\C6.eng"``): TOML reads a backslash there as
    the start of an escape (TOML 1.0 §String)."""
    return (f"; in a \"…\" string a backslash starts an escape: write the path with / ({key[:40]} = "
            f"\"{path[:60].replace(chr(92), '/')}\") or in single quotes ({key[:40]} = '{path[:60]}')")


def load(path: str | Path, stage: int | None = None, motors: dict | None = None) -> Rocket:
    """Read a design file into a ``Rocket`` (``from_dict``), carrying its own ``[launch]`` table in SI (its
    ``launch_table``; a direction or gusts of no wind are kept for a wind given elsewhere, as fly's --wind); every
    problem is an ``InputError``."""
    path = Path(path)
    data = _read_toml(path, "design file")
    rocket = from_dict(data, str(path), base=path.parent, stage=stage, motors=motors)
    launch = launch_table(data, str(path), wind_elsewhere=True)
    return replace(rocket, launch_table=tuple(sorted(launch.items()))) if launch else rocket


def _tables(data: dict, file: str):
    """A factory of ``_Table`` readers in the file's ``units`` (validated here)."""
    written = data.get("units", {})
    if not isinstance(written, dict):
        raise InputError(file, "units", _units_form(written))
    unit_table = _Table(written, "units", file, {"length", "mass"}, "m", "kg")
    length_unit, mass_unit = (_unit(unit_table, kind, default) for kind, default in (("length", "m"), ("mass", "kg")))
    said = unit_table.has("mass")   # else a bare mass is read in kg: kept, to name that unit where it is the slip

    def table(raw, where, allowed):
        return _Table(raw, where, file, allowed, length_unit, mass_unit, said)
    return table, length_unit, mass_unit


def _units_form(written) -> str:
    """What to write for a ``units`` that is no table (``units = "mm"``): the table, with the unit given in it and
    the other kind's (a table without ``mass`` reads bare masses in kg, ``plausibility.mass_unit_slip``)."""
    said = f"expected a table, got {written!r}"[:120]
    text = written.strip() if isinstance(written, str) else ""
    if _named(text, "length"):
        weight = "oz" if units.unit_name(text, "length") in ("in", "ft") else "g"
        return (f'{said}: write units = {{ length = "{text}", mass = "{weight}" }} (mass: the unit its masses are '
                "in; left out, they are kg)")
    if _named(text, "mass"):
        return (f'{said}: write units = {{ length = "mm", mass = "{text}" }} (length: the unit its sizes are in; '
                "left out, they are metres)")
    return f'{said}: write units = {{ length = "mm", mass = "g" }} (the units its numbers are written in)'


def _named(text: str, kind: str) -> bool:
    try:
        units.unit_name(text, kind)
    except units.UnitError:
        return False
    return True


def _unit(unit_table: _Table, kind: str, default: str) -> str:
    """``units.length`` / ``units.mass`` as written ("in", "inches", "grams") → the unit's name in units.py."""
    written = unit_table.text(kind, default)
    try:
        return units.unit_name(written, kind)
    except units.UnitError as exc:
        raise unit_table.error(kind, str(exc)) from None


def _loose_parts(data: dict, table, base: Path, rocket_length: float, file: str, where: str = "", alone=False,
                 seat: float | None = None):
    """The ``[[mass]]``, ``[motor]`` and ``[recovery]`` tables: (masses, motor mount or None, recovery or None,
    drogue or None); ``where`` prefixes their names in messages ("stage 2."); ``alone``: of a mesh of a part alone
    (``_read_motor``)."""
    masses = tuple(kept_parts.part(_mass_item, table(m, f"{where}mass[{i}]", MASS_KEYS), rocket_length)
                   for i, m in enumerate(_array(data, "mass", file, where + "mass")))
    motor = _motor(table(data["motor"], where + "motor", MOTOR_KEYS), base, rocket_length, alone, seat) \
        if "motor" in data else None
    return (masses, motor) + _recoveries(data, table, file, where + "recovery")


def _recoveries(data: dict, table, file: str, where: str) -> tuple:
    """(what it lands under, the drogue before it): ``[recovery]``, or a dual deploy as ``[[recovery]]``, a
    drogue opening at the first event and a main with ``deploy = "altitude"`` (or a main alone, falling free
    to its altitude)."""
    raw = data.get("recovery")
    if raw is None:
        return None, None
    if isinstance(raw, dict):
        return kept_parts.part(_recovery, table(raw, where, RECOVERY_KEYS)), None
    devices = [kept_parts.part(_recovery, table(r, f"{where}[{i}]", RECOVERY_KEYS))
               for i, r in enumerate(_array(data, "recovery", file, where))]
    mains = [i for i, d in enumerate(devices) if d.deploy == "altitude"]
    if len(devices) > 2 or len(devices) == 2 and len(mains) != 1:
        raise InputError(file, where, "give one device, or two for a dual deploy: a drogue and a main with "
                                      "deploy = \"altitude\" and its deploy_altitude")
    if not devices:
        return None, None
    if len(devices) == 1:
        return devices[0], None
    return devices[mains[0]], devices[1 - mains[0]]


def parts(data: dict, table, base: Path, partial: Rocket, file: str, where: str = "") -> dict:
    """Everything on a body (``partial``, whose aft end is where fins and motor sit by default): the fin sets,
    masses, motor, recovery, lugs, tube fins and pods, as ``Rocket`` fields; ``where`` as for ``_loose_parts``."""
    raw_fins = _array(data, "fins", file, where + "fins")
    limits.check_count("fin_sets", len(raw_fins), file, where + "fins")
    fins = tuple(kept_parts.part(_fins, table(f, f"{where}fins[{i}]", FIN_KEYS), partial)
                 for i, f in enumerate(raw_fins))
    masses, motor, recovery, drogue = _loose_parts(data, table, base, partial.length, file, where)
    lugs = tuple(kept_parts.part(_lug, table(g, f"{where}lug[{i}]", LUG_KEYS), partial.length)
                 for i, g in enumerate(_array(data, "lug", file, where + "lug")))
    _lugs_apart(lugs, file, f"{where}lug")
    tube_fins = tuple(kept_parts.part(_tube_fins, table(g, f"{where}tube_fins[{i}]", TUBE_FIN_KEYS), partial)
                      for i, g in enumerate(_array(data, "tube_fins", file, where + "tube_fins")))
    pods = tuple(_pod(table(g, f"{where}pod[{i}]", POD_KEYS), table, partial)
                 for i, g in enumerate(_array(data, "pod", file, where + "pod")))
    return dict(fins=fins, masses=masses, motor=motor, recovery=recovery, drogue=drogue, lugs=lugs,
                tube_fins=tube_fins, pods=pods, incomplete=overlaps(fins, tube_fins, pods, file, where, partial.body,
                                                                    table({}, "units", set()).length_unit))


def overlaps(fins: tuple, tube_fins: tuple, pods: tuple, file: str, where: str, body: tuple,
             unit: str) -> tuple[str, ...]:
    """``parts``' refusal of sets in one another's very place, and its reasons for ``Rocket.incomplete`` of those
    standing partly in one another's place (fin sets, a pod's, tube fins and pods) and of pods off or in the
    ``body`` (pod_place.py; ``unit``: the file's length unit, its words')."""
    return _fins_apart(fins, file, f"{where}fins") + \
        sum((_fins_apart(pod.fins, file, f"{where}pod[{k}].fins") for k, pod in enumerate(pods)), ()) + \
        _tubes_pods_apart(tube_fins, pods, file, where) + \
        pod_place.reasons(body, pods, unit)   # pods off or in the body


# How a design file's sets standing in one another's place are named (``_apart``): what is in the same place, the
# words for the set and for how they cross, and how to part them
_APART_WORDS = {
    "fins": ("position, count and roll", "fin set", "their roots overlap along the body, at the same count and roll",
             "roll one set apart"),
    "tubes": (tube_pod_overlap.PLACE["tubes"], "set", "each crosses one of them where they overlap along the body",
              "move or roll one set apart"),
    "pods": (tube_pod_overlap.PLACE["pods"], "set", "each crosses one of them where they overlap along the body",
             "move or roll one set apart"),
}


def _lugs_apart(lugs: tuple, file: str, where: str) -> None:
    """Refuse a ``[[lug]]`` in the very place of another of its kind and size (whatever its name): a table pasted
    twice, whose mass and drag would be counted twice. Two guides cannot stand there: the model has every guide on
    the one line the rail runs along."""
    seen: dict = {}
    for j, lug in enumerate(lugs):
        i = seen.setdefault(replace(lug, name=""), j)
        if i != j:
            word = "rail button" if lug.kind == "button" else "lug"
            raise InputError(file, f"{where}[{j}]", f"the same {word} as {where}[{i}] (same position, size and "
                                                    f"material): a table pasted twice? Give each {word} once")


def _fins_apart(fins, file: str, where: str) -> tuple[str, ...]:
    """Refuse a fin set in the very place of another (the same count and roll, the roots overlapping along the
    body: a table pasted twice, whose fins Barrowman's sum would count twice); for ``Rocket.incomplete``, why fin
    sets of which only some fins stand in one another's place cannot be summed (fin_overlap.py)."""
    return _apart(fins, fin_overlap.overlaps(fins), "fins", file, where, fin_overlap.sentence)


def _tubes_pods_apart(tube_fins, pods, file: str, where: str) -> tuple[str, ...]:
    """As ``_fins_apart`` for tube fin sets and pod sets (tube_pod_overlap.py: a tube crossing another's, a pod's
    body another's)."""
    def sentence(part):
        return lambda sets, o, label: tube_pod_overlap.sentence(sets, o, label, part)
    return _apart(tube_fins, tube_pod_overlap.tube_overlaps(tube_fins), "tubes", file, f"{where}tube_fins",
                  sentence("tubes")) + \
        _apart(pods, tube_pod_overlap.pod_overlaps(pods), "pods", file, f"{where}pod", sentence("pods"))


def _apart(sets, found, part: str, file: str, where: str, sentence) -> tuple[str, ...]:
    """Refuse the first of ``found`` (the ``sets``' overlaps) that is a set in the very place of another; the
    others' reasons (``sentence``) for ``Rocket.incomplete``. ``part`` names the members in ``_APART_WORDS``."""
    place, unit, crossing, parting = _APART_WORDS[part]
    for o in found:
        if o.whole:
            first = f"{where}[{o.first}]"
            raise InputError(file, f"{where}[{o.second}]", (
                f"the same {part} as {first} (same {place}): a table pasted twice? Give each {unit} once" if o.same
                else f"in the place of {first}'s {part} ({crossing}): a table pasted twice, then edited? Give each "
                     f"{unit} once, or {parting}"))
    return tuple(sentence(sets, o, lambda k: f"{where}[{k}]") for o in found)


def from_dict(data: dict, file: str = "<design>", base: Path = Path("."), stage: int | None = None,
              motors: dict | None = None) -> Rocket:
    """The rocket of a design file; a multi-stage one (``[[stage]]``) as its stages 1…``stage`` from the top
    (None: the whole stack) with ``motors`` {stage number: (Motor, delay)} replacing theirs."""
    top = _Table(data, "", file, TOP_KEYS, "m", "kg")
    if "stage" in data:
        from . import design_stages
        return design_stages.build(data, file, base, stage, motors)
    if stage not in (None, 1):
        raise InputError(file, "--stage", "the design has one stage (no [[stage]] groups): give 1 or leave it out")
    table, length_unit, mass_unit = _tables(data, file)
    body = body_of(data, table, file)
    partial = Rocket(name="", body=tuple(body))
    name = top.text("name", Path(file).stem)
    try:
        placed = parts_sized(data, table, base, partial, file)
        overlapping = placed.pop("incomplete")
    except InputError:   # a part refused in a rocket of no model's size (an inch file declared mm: "the motor
        from ..plausibility.size import size_error   # reaches ahead of the nose tip"): the units are what is off
        error = size_error(replace(partial, length_unit=length_unit), "units", file) if "units" in data else None
        if error is not None:
            raise error from None
        raise
    return Rocket(name=name, body=tuple(body), **placed,
                  finish=top.text("finish", choices=FINISHES),
                  fin_section=top.text("fin_section", choices=FIN_SECTIONS, spellings=SECTION_SPELLINGS),
                  source=file, length_unit=length_unit, mass_unit=mass_unit,
                  # (once each: an exported design lists the reasons its own parts give again, a pod's place)
                  incomplete=tuple(dict.fromkeys(_incomplete(data, file) + overlapping + _nose_alone(body, placed))))


def _nose_alone(body, placed: dict) -> tuple[str, ...]:
    """A nose cone with no body tube and no fins is a part, not a rocket: no margin verdict (as for a mesh of one,
    inputs/mesh/classify.py), where it got one, UNSTABLE, and a batch row of numbers."""
    if all(seg.kind in ("nose", "transition") for seg in body) and not placed["fins"] and not placed["tube_fins"] \
            and not placed["pods"]:   # (a nose on a transition alone too)
        what = "a nose cone alone" if len(body) == 1 else "a nose cone and transitions alone"
        if any(seg.kind == "transition" and seg.r_aft > seg.r_fore for seg in body):
            # a flare is a real stabiliser (Barrowman's transition term gives its lift): not presumed unfinished
            return (f"{what}, one a flare, no body tube and no fins: a flare-stabilised rocket, or the front of one "
                    "whose tube and fins are not yet in the file; the file cannot tell which, so it is not assessed "
                    "(a flare-stabilised rocket's body tube goes between nose and flare as a [[component]] kind = "
                    "\"body\"; a finned one's with its [[fins]])",)
        return (f"{what}: no body tube and no fins (add the body tube's [[component]] and the [[fins]])",)
    return ()


def body_of(data: dict, table, file: str, where: str = "", x: float = 0.0, lower: bool = False,
            metres: bool | None = None) -> list[BodySegment]:
    """The ``[[component]]`` stack from ``x`` (``lower``: a lower stage's, without a nose); in a file read in
    ``metres`` for want of ``units`` (default: ``data`` has no ``units``) a component refused is first checked for a
    missed unit (``parts_sized`` checks the whole body, with its motor)."""
    metres = in_metres_unsaid(data) if metres is None else metres
    raw_components = _array(data, "component", file, where + "component")
    if not raw_components and not where and _extras_alone(data):
        raise InputError(file, "component", "missing: this reads as a mesh's --with file (only [[mass]], [motor] "
                                            "and [recovery] tables), not a design: give it with its mesh, "
                                            f"windtunnel analyze ROCKET.stl --with {shlex.quote(file)}")
    if not raw_components:
        raise InputError(file, where + "component", "missing: each stage needs its own body ([[stage.component]] "
                                                    "tables)" if where else "missing: a design needs at least a "
                                                    "nose cone ([[component]] kind = \"nose\")")
    try:
        tables = tuple(table(c, f"{where}component[{i}]", COMPONENT_KEYS) for i, c in enumerate(raw_components))
        body = list(kept_parts.part(_body, tables, x, False, lower))
    except InputError:
        lengths = [c["length"] for c in raw_components if isinstance(c.get("length"), (int, float))
                   and not isinstance(c["length"], bool) and math.isfinite(c["length"])]
        if metres and lengths and min(lengths) > 0:   # a size out of range in a file read in
            from ..plausibility.size import units_missing   # metres: the missing unit is the slip
            _units_misplaced(data, file)
            units_missing(sum(lengths), file, "units" in data)
        raise
    _tubes_apart(raw_components, body, tables, file, where)
    return body


def _extras_alone(data: dict) -> bool:
    """A file of a mesh's --with tables alone (load_extras' keys, some part among them): no design to analyse."""
    return bool(data) and set(data) <= EXTRAS_KEYS and bool(set(data) & {"mass", "motor", "recovery"})


def _tubes_apart(raw: list, body: list, tables, file: str, where: str) -> None:
    """Refuse a body tube written just as the one before it, name and all: a ``[[component]]`` pasted twice (the
    Big Bertha's 522 mm tube twice read a 1144 mm rocket, GO at 8.27 cal), as a pasted fin set or lug is. Two tubes
    of one size joined are built: named apart, they are read as written."""
    for j in range(1, len(raw)):
        if raw[j] == raw[j - 1] and body[j].kind == "body":
            u = tables[j].length_unit
            def said(m: float) -> str:
                return f"{units.to(m, u):.4g} {u}"
            raise InputError(file, f"{where}component[{j}]", (
                f"the same body tube as {where}component[{j - 1}] before it (same length, diameter, wall and "
                f"material): a table pasted twice? With both the rocket is {said(body[-1].x1 - body[0].x0)} long, "
                f"{said(body[j].length)} longer than with one. Give it once; two tubes of one size joined: give "
                "each its own name"))


def parts_sized(data: dict, table, base: Path, partial: Rocket, file: str, where: str = "",
                top: dict | None = None) -> dict:
    """``parts`` on ``partial``'s body; a file read in metres for want of a length unit (``top``: the file's top
    level, where ``data`` is a stage's table) is checked first against the body's length and its motor's bore
    (``plausibility.units_missing``): a size no rocket has, or a motor far from its bore where another unit fits
    both, means every number was written in another unit."""
    top = data if top is None else top
    metres = in_metres_unsaid(top)
    bevelled = _bevelled(data, where)
    if bevelled:   # (the file's own section read first: a misspelt one is answered as such)
        section = _Table(top, "", file, TOP_KEYS, "m", "kg").text("fin_section", choices=FIN_SECTIONS,
                                                                   spellings=SECTION_SPELLINGS)
        _bevels_on_wedges(bevelled, section, file)
    try:
        placed = parts(data, table, base, partial, file, where)
    except InputError:   # a part refused in a rocket read in the wrong unit: the unit is the slip
        if metres:
            _units_unsaid(top, file, partial.body)
        raise
    if metres:
        _units_unsaid(top, file, partial.body, placed["motor"])
    return placed


def _bevelled(data: dict, where: str) -> list[tuple[str, dict]]:
    """(its name, its table) of each ``[[fins]]`` table on the body or a pod of ``data`` that gives a ``bevel``."""
    def arrays(table, name):
        raw = table.get(name) if isinstance(table, dict) else None
        return list(enumerate(raw)) if isinstance(raw, list) else []
    found = [(f"{where}fins[{i}]", f) for i, f in arrays(data, "fins")]
    found += [(f"{where}pod[{k}].fins[{i}]", f) for k, pod in arrays(data, "pod") for i, f in arrays(pod, "fins")]
    return [(name, f) for name, f in found if isinstance(f, dict) and "bevel" in f]


def _bevels_on_wedges(bevelled: list, section: str | None, file: str) -> None:
    """A fin set's ``bevel`` (the chordwise length of a sharpened edge) where its section, the file's ``section``
    (its own is answered by ``_fins``), is not a wedge: the drag would leave the bevel out unsaid."""
    for name, fins in bevelled:
        if "fin_section" not in fins and section != "wedge":
            raise InputError(file, f"{name}.bevel", f"a bevel is a wedge section's, and these fins' section is the "
                             f"design's {section or 'rounded (the default)'}: give fin_section = \"wedge\" (or "
                             "leave the bevel out)")


def _units_unsaid(data: dict, file: str, body, motor=None) -> None:
    """``units_missing`` of a file read in metres (``data``: its top level), with its ``motor`` as a ruler."""
    from ..plausibility.size import motor_ruler, units_missing
    _units_misplaced(data, file)
    units_missing(body[-1].x1, file, "units" in data, motor_ruler(tuple(body), motor))


def _units_misplaced(data: dict, file: str) -> None:
    """``units = …`` written at the end of the file, under a table's header: TOML puts it in that table (the
    last ``[[lug]]``), and the file has none of its own."""
    if "units" in data:
        return
    for key, value in data.items():
        for i, table in enumerate(value if isinstance(value, list) else [value]):
            if isinstance(table, dict) and "units" in table:
                where, header = (f"{key}[{i}]", f"[[{key}]]") if isinstance(value, list) else (key, f"[{key}]")
                raise InputError(file, f"{where}.units", f"is inside a {header} table (TOML puts a "
                                                         "key after a table's header in that table): move the units "
                                                         "line to the top of the file, before the first table")


def in_metres_unsaid(data: dict) -> bool:
    """Whether a design file's lengths are read in metres for want of a length unit: no ``units`` table, or one
    naming only the mass (`units = { mass = "g" }` read an inch file's Alpha as 10.6 m long, in silence)."""
    written = data.get("units")
    return written is None or (isinstance(written, dict) and "length" not in written)


def _incomplete(data: dict, file: str) -> tuple[str, ...]:
    """``incomplete = ["…"]``: parts of the real rocket this file does not describe (an export of tube fins,
    pods): each a sentence, and no margin verdict is given."""
    raw = data.get("incomplete", [])
    if not isinstance(raw, list) or not all(isinstance(r, str) for r in raw):
        raise InputError(file, "incomplete", f"expected a list of sentences, got {raw!r}")
    return tuple(raw)


EXTRAS_KEYS = {"units", "mass", "motor", "recovery"}


def load_extras(path: str | Path, rocket_length: float, alone: bool = False, seat: float | None = None):
    """The ``[[mass]]``, ``[motor]`` and ``[recovery]`` tables of a design-format file, for the parts a mesh
    lacks (``analyze rocket.stl --with extras.toml``): (masses, motor mount or None, recovery or None, drogue
    or None, the file's length unit: the one its advice is given in). ``alone``: the mesh is of a part alone;
    ``seat``: where its motor mount, recessed into the tail, ends (a [motor] with no position sits there)."""
    path = Path(path)
    from .motor_file import SUFFIXES
    if path.suffix.lower() in SUFFIXES:   # a thrust curve, not a file of parts: TOML's "Invalid statement" named none
        # (its path as typed, from where the user is: --motor reads it from there, not from the bundled motors)
        raise InputError(str(path), "--with", f"is a motor file, not a file of parts: give it with --motor "
                                              f"{shlex.quote(str(path))}, or name it in a --with file beside it "
                                              f"([motor] file = \"{path.name}\")")
    data = _read_toml(path, "extras file")
    if "component" in data:
        raise InputError(str(path), "--with", "is a whole design file; --with takes a file of [[mass]], [motor] "
                                              "and [recovery] tables only")
    _Table(data, "", str(path), EXTRAS_KEYS, "m", "kg")
    table, unit, _ = _tables(data, str(path))
    return _loose_parts(data, table, path.parent, rocket_length, str(path), alone=alone, seat=seat) + (unit,)


def _body(tables, x: float = 0.0, pod: bool = False, lower: bool = False) -> tuple[BodySegment, ...]:
    """The components stacked aft from ``x``; a pod's may start without a nose cone (an open or tailed pod),
    and a ``lower`` stage's has none (the nose is stage 1's, the top)."""
    segments: list[BodySegment] = []
    counts: dict[str, int] = {}
    too_thick = None   # (table, index, wall, diameter) of the first part whose wall is wider than its radius
    for i, t in enumerate(tables):
        kind = t.kind("component", ["nose", "body", "transition"])
        if kind is None:
            raise t.error("kind", "missing (nose, body or transition)")
        if kind == "nose" and lower:
            raise t.error("kind", "a nose cone below stage 1: stages are numbered from the top, and only stage 1 "
                                  "(the sustainer) has the nose")
        if kind == "nose" and i != 0:
            raise t.error("kind", "a nose cone must be the first component")
        if i == 0 and kind != "nose" and not (pod or lower):
            raise t.error("kind", "the first component must be the nose cone")
        counts[kind] = counts.get(kind, 0) + 1
        name = t.text("name", kind if counts[kind] == 1 else f"{kind} {counts[kind]}")
        length = t.length("length", required=True, positive=True)
        if kind == "transition":
            r_fore = t.length("fore_diameter", required=True, nonnegative=True, limit="diameter") / 2.0
            r_aft = t.length("aft_diameter", required=True, nonnegative=True, limit="diameter") / 2.0
            if r_fore == r_aft == 0:
                raise t.error("aft_diameter", "a transition needs a non-zero diameter")
            default_shape = "conical"
        else:
            r_aft = t.length("diameter", required=True, positive=True, limit="diameter") / 2.0
            r_fore = 0.0 if kind == "nose" else r_aft
            default_shape = "ogive" if kind == "nose" else "conical"
        shape, parameter = _shape(t, default_shape) if kind != "body" else ("conical", None)
        why = shapes.impossible(shape, length, r_fore, r_aft, parameter)
        if why:
            raise t.error("shape", why)
        structure = _said_solid(t, kind, t.structure(solid_default=kind != "body", extent=(x, x + length)))
        if kind == "body" and structure.thickness is None and structure.mass is None:
            raise t.error("thickness", "missing: a body tube needs its wall thickness")
        # a wall as thick as its radius is a solid part (OpenRocket's "filled", a body tube's too); past it, a slip
        if structure.thickness is not None and structure.thickness > max(r_fore, r_aft) and too_thick is None:
            too_thick = (t, len(segments), structure.thickness, max(r_fore, r_aft) * 2.0)   # said once all are read
        segments.append(BodySegment(kind=kind, name=name, x0=x, length=length, r_fore=r_fore, r_aft=r_aft,
                                    shape=shape, parameter=parameter, structure=structure,
                                    finish=t.text("finish", choices=FINISHES)))
        x += length
    if too_thick is not None:
        raise _wall_past_axis(segments, *too_thick)
    return tuple(segments)


def _said_solid(t: _Table, kind: str, structure: Structure) -> Structure:
    """``structure`` with a nose's or transition's ``solid = true``: solid and meant so (as an .ork's filled part,
    whose export writes it), so no shell check asks for its wall; ``solid = false`` only with its wall."""
    said = t.data.get("solid")
    if said is None:
        return structure
    if not isinstance(said, bool):
        raise t.error("solid", f"expected true or false, got {said!r}")
    if said and kind == "body":
        raise t.error("solid", "a body tube is a tube: give its wall thickness")
    if said and structure.thickness is not None:
        raise t.error("solid", "give either thickness (a hollow part's wall) or solid = true, not both")
    if not said and structure.thickness is None:
        raise t.error("thickness", "missing: solid = false says the part is hollow; give its wall thickness")
    return replace(structure, solid=said)


def _wall_past_axis(segments: list[BodySegment], t: "_Table", i: int, wall: float, wide: float) -> InputError:
    """A wall wider than its part's radius, and where the diameter is the slip (0.945, inches, beside 24 mm
    parts), the reading that gives its neighbour's size: the part before it, else the one after (a nose's)."""
    u = t.length_unit
    said = f"{units.to(wall, u):g} {u} is larger than the radius of its {units.to(wide, u):.4g} {u} diameter"
    near = [(s, "before") for s in reversed(segments[:i])] + [(s, "after") for s in segments[i + 1:]]
    near = [(2.0 * max(s.r_fore, s.r_aft), where) for s, where in near if max(s.r_fore, s.r_aft) > 0]
    if near and wide < 0.5 * min(d for d, _ in near):
        d, where = near[0]
        across = f"{units.to(d, u):.4g} {u}"
        fits = limits.reading_near(units.to(wide, u), d, u)
        said += (f"; did you mean {units.to(wide, u):.4g} {fits} (the part {where} it is {across} across)?" if fits
                 else f"; is the diameter in another unit (the part {where} it is {across} across)?")
    return t.error("thickness", said)


def _shape(t: _Table, default: str) -> tuple[str, float | None]:
    """A nose's or transition's shape and its parameter; a shape's other name ("tangent ogive", "von karman") is
    read as the shape (``shapes.SPELLINGS``), a tangent or secant ogive held to its parameter."""
    raw = t.data.get("shape")
    name = shapes.spelled(raw) if isinstance(raw, str) else None
    shape = shapes.SPELLINGS[name] if name else t.text("shape", default, list(shapes.SHAPES),
                                                       {**shapes.SPELLINGS, **shapes.LOOKALIKES})
    parameter = _shape_parameter(t, shape)
    why = shapes.ogive_named(name, parameter, t.has("parameter")) if name else None
    if why:
        raise t.error("shape", why)
    return shape, parameter


def _shape_parameter(t: _Table, shape: str) -> float | None:
    if shape not in shapes.PARAMETERS:
        if t.has("parameter"):
            raise t.error("parameter", f"the {shape} shape takes no parameter")
        return None
    default, low, high = shapes.PARAMETERS[shape]
    value = t.number("parameter", default)
    if not low <= value <= high and not (shape == "power" and value > 0):
        raise t.error("parameter", f"must be between {low:g} and {high:g} for the {shape} shape (got {value:g})")
    if shape == "power" and value <= 0:
        raise t.error("parameter", f"must be > 0 for the power shape (got {value:g})")
    return value


def _fins(t: _Table, rocket: Rocket, pod_aft: float | None = None, rocket_length: float | None = None,
          phantom_ok: bool = False) -> FinSet:
    """A fin set on ``rocket``'s body; for a pod, ``rocket`` is the pod's body (whose aft end ``pod_aft`` is the
    default position's reference) inside a rocket of ``rocket_length``; a pod with no body of its own
    (``phantom_ok``) carries fins with no body around their root."""
    kind = t.kind("fins", ["trapezoidal", "elliptical", "freeform"])
    raw_count, fin_count = t.data.get("count"), limits.RANGES["fin_count"]
    count = _whole(raw_count)
    if count is None or not fin_count.low <= count <= fin_count.high:
        raise t.error("count", f"must be a whole number of fins from {fin_count.low:g} to {fin_count.high:g} "
                               f"(got {raw_count!r})")
    if kind == "freeform":   # the points kept by their value: a sweep of another field reads the same ones
        planform = kept_parts.part(_freeform_points, _Table({"points": t.data["points"]} if "points" in t.data
                                                            else {}, t.where, t.file, {"points"}, t.length_unit,
                                                            t.mass_unit))
    else:
        root = t.length("root_chord", required=True, positive=True)
        span = t.length("span", required=True, positive=True)
        if kind == "trapezoidal":
            tip = t.length("tip_chord", required=True, nonnegative=True)
            sweep = _sweep(t, span)
            planform = ((0.0, 0.0), (sweep, span), (sweep + tip, span), (root, 0.0))
            if tip == 0:
                planform = ((0.0, 0.0), (sweep, span), (root, 0.0))
        else:
            # Ellipse with the root chord as major axis: x_le(y) = c_r/2 (1 − sqrt(1 − (y/s)²)).
            # (each product an IEEE one, numpy's as Python's; an outline of many points: its hash and array kept)
            points = np.zeros((ELLIPSE_POINTS, 2))   # the root chord exactly on y = 0
            points[1:-1, 0], points[1:-1, 1], points[-1, 0] = root / 2.0 * _ELLIPSE[0], span * _ELLIPSE[1], root
            planform = geometry.Outline.of_points(points)
    thickness = t.length("thickness", required=True, positive=True)
    # The root's trailing edge: the aftmost point on y = 0 (np.isclose(y, 0) written out), as numpy's max gave it;
    # an ellipse's is its root chord (every point's x, c_r/2 (1 − cos φ), is no more)
    root_te = np.float64(root if kind == "elliptical" else max(x for x, y in planform if abs(y) <= 1e-8))
    if thickness > root_te:     # a plate thicker than its own chord is not a fin (a slip of unit or digit)
        raise t.error("thickness", f"is thicker than the fin's root chord ({units.to(root_te, t.length_unit):.4g} "
                                   f"{t.length_unit})")
    if t.bare_length("thickness"):   # a number without its unit (0.125, "1/8"): it may be the slip
        from ..plausibility.thickness import fin_thickness_slip
        slip = fin_thickness_slip(units.to(thickness, t.length_unit), t.length_unit, float(root_te))
        if slip is not None:
            raise t.error("thickness", slip)
    length = rocket.length if rocket_length is None else rocket_length
    x_le = t.length("position", default=(length if pod_aft is None else pod_aft) - root_te, nonnegative=True)
    # The root must lie on the body; a swept tip may reach behind the tail (the Aerobee 350, many sport
    # rockets): plausibility.review notes it.
    overhang = x_le + root_te - length
    if overhang > 1e-9:
        raise t.error("position", f"the fin root reaches {units.to(overhang, t.length_unit):.4g} "
                                  f"{t.length_unit} behind the rocket's aft end")
    if x_le < -1e-9:   # flush with the aft end by default: a root longer than the rocket starts ahead of the tip
        u, where = t.length_unit, "rocket" if pod_aft is None else "length to its pod's aft end"
        # (a root in a smaller ruler unit than the file's, mm in an inch file, that fits the rocket: that slip named)
        fits = [v for v in ("mm", "cm", "in") if units.LENGTH[v] < units.LENGTH[u] and t.bare_length("root_chord")
                and units.to(root_te, u) * units.LENGTH[v] < x_le + root_te]
        meant = f"; did you mean {units.plain(units.to(root_te, u), 4)} {fits[0]}?" if fits else ""
        raise t.error("root_chord" if t.has("root_chord") else "points",
                      f"the {units.to(root_te, u):.4g} {u} root is longer than the {units.to(x_le + root_te, u):.4g} "
                      f"{u} {where} (a fin sits flush with the aft end unless its position says): it reaches ahead "
                      f"of the nose tip{meant}")
    fore = 0.0 if kind == "elliptical" else min(x for x, _ in planform)   # (an ellipse's x are ≥ 0)
    if x_le + fore < -1e-9:   # a forward sweep past the nose tip: the CP would lie ahead of it
        raise t.error("sweep", "the fin reaches ahead of the nose tip")
    root_mid = x_le + 0.5 * root_te
    body_radius = body_radius_at(rocket.body, root_mid)
    if body_radius <= 0 and not phantom_ok:
        raise t.error("position", _off_body(t, rocket.body, x_le, root_te, "the fin root"))
    aft = root_te if kind == "elliptical" else max(x for x, _ in planform)   # (a swept tip may pass the root's end)
    structure = t.structure(solid_default=True, extent=(x_le + fore, x_le + aft))
    section = t.text("fin_section", choices=FIN_SECTIONS, spellings=SECTION_SPELLINGS)
    return FinSet(name=t.text("name", f"{count} {kind} fin{'s' if count != 1 else ''}"), count=count, planform=planform,
                  x_root_le=x_le, thickness=thickness, body_radius=body_radius, kind=kind,
                  roll=t.angle("roll"), cant=t.angle("cant", "cant"), structure=structure,
                  finish=t.text("finish", choices=FINISHES), section=section,
                  bevel=_bevel(t, section, root_te), placed=t.has("position"))


def _off_body(t: _Table, body, x0: float, length: float, what: str) -> str:
    """Why a part from ``x0`` (``length`` long) is not on ``body`` (a pod's own; the rocket's starts at 0), with
    where the body is and, where the position read from the pod's front end puts it there (a pod's fins measured
    from the pod's nose tip), that position."""
    u, fore, aft = t.length_unit, body[0].x0, body[-1].x1
    said = (f"{what} ({units.to(x0, u):.4g}–{units.to(x0 + length, u):.4g} {u}) is not on the body "
            f"({units.to(fore, u):.4g}–{units.to(aft, u):.4g} {u}): positions are from the rocket's nose tip")
    meant = x0 + fore
    if fore > 0 and meant + length <= aft + 1e-9 and body_radius_at(body, meant + 0.5 * length) > 0:
        said += f"; did you mean position = {round(units.to(meant, u), 4):g} (read from the pod's front end)?"
    return said


def _bevel(t: _Table, section: str | None, root: float) -> float | None:
    """A wedge section's ``bevel``: the chordwise length of each sharpened edge, a flat between them; none, a
    double wedge (diamond) thickest at mid-chord. Two bevels longer together than the root chord cannot be cut."""
    bevel = t.length("bevel", positive=True)
    if bevel is None:
        return None
    if section not in (None, "wedge"):
        raise t.error("bevel", f"a bevel is a wedge section's, and these fins' fin_section is {section}: give "
                               'fin_section = "wedge" (or leave the bevel out)')
    if bevel > root / 2 + 1e-12:
        u = t.length_unit
        raise t.error("bevel", f"the two {units.to(bevel, u):.4g} {u} bevels are longer than the "
                               f"{units.to(root, u):.4g} {u} root chord: leave the bevel out for a double wedge "
                               "(diamond), thickest at mid-chord")
    return bevel


def _whole(raw) -> int | None:
    """A count as written: 3, or 3.0 (a whole number however typed; a spreadsheet's export writes it so); None
    for anything else (3.5, "3", true)."""
    if isinstance(raw, bool) or not isinstance(raw, (int, float)):
        return None
    return int(raw) if isinstance(raw, int) or raw.is_integer() else None


def _count(t: _Table, limit: str, raw) -> int:
    count = _whole(raw)
    if count is None:
        raise t.error("count", f"must be a whole number (got {raw!r})")
    return int(limits.check(limit, count, t.file, t.name("count")))


def _tube_fins(t: _Table, rocket: Rocket) -> TubeFinSet:
    """Tube fins: ``count`` tubes of ``length`` around the body, touching it; ``diameter`` defaults to the one
    that makes neighbours touch too, D = 2R sin(π/N)/(1 − sin(π/N)) for N > 2 (OpenRocket TubeFinSet, auto)."""
    count = _count(t, "tube_fin_count", t.data.get("count"))
    length = t.length("length", required=True, positive=True)
    x0 = t.length("position", default=rocket.length - length, nonnegative=True)
    if x0 + length > rocket.length + 1e-9:
        raise t.error("position", "puts the tubes behind the rocket's aft end")
    body_radius = body_radius_at(rocket.body, x0 + length / 2)
    if body_radius <= 0:
        raise t.error("position", "the tubes are not on the body")
    outer = t.length("diameter", default=2 * touching_radius(body_radius, count), positive=True) / 2
    structure = t.structure(solid_default=False, extent=(x0, x0 + length))
    wall = structure.thickness
    if wall is None:
        raise t.error("thickness", "missing: tube fins need their wall thickness")
    if wall >= outer:   # (as thick as its radius: a rod, with no bore for the air a tube fin passes)
        raise t.error("thickness", f"is {'larger than' if wall > outer else 'the whole of'} the tube's radius: a "
                                   "tube fin needs its bore")
    return TubeFinSet(name=t.text("name", f"{count} tube fins"), count=count, x0=x0, length=length,
                      outer_radius=outer, inner_radius=outer - wall, body_radius=body_radius,
                      roll=t.angle("roll"), structure=structure, finish=t.text("finish", choices=FINISHES),
                      placed=t.has("position"))


def _pod(t: _Table, table, rocket: Rocket) -> Pod:
    """A pod set: ``count`` pods ``offset`` from the axis, each its own [[pod.component]] stack from
    ``position`` (nose tip first, or none) and its [[pod.fins]]."""
    count = _count(t, "pod_count", t.data.get("count", 1))
    offset = t.length("offset", required=True, nonnegative=True)
    x0 = t.length("position", required=True, nonnegative=True)
    comps = _array(t.data, "component", t.file, t.name("component"))
    fins_raw = _array(t.data, "fins", t.file, t.name("fins"))
    limits.check_count("fin_sets", len(fins_raw), t.file, t.name("fins"))
    if not comps and not fins_raw:
        raise t.error("component", "missing: a pod needs components or fins")
    body = _body([table(c, t.name(f"component[{i}]"), COMPONENT_KEYS) for i, c in enumerate(comps)], x0, pod=True)
    own = Rocket(name="", body=tuple(body))
    aft = body[-1].x1 if body else x0
    if aft > rocket.length + 1e-9:
        raise t.error("position", "puts the pod behind the rocket's aft end")
    fins = tuple(_fins(table(f, t.name(f"fins[{i}]"), FIN_KEYS), own, aft, rocket.length, phantom_ok=not body)
                 for i, f in enumerate(fins_raw))
    return Pod(name=t.text("name", "pod"), count=count, radial_offset=offset, roll=t.angle("roll"),
               body=tuple(body), fins=fins)


def _freeform_points(t: _Table) -> tuple[tuple[float, float], ...]:
    raw = t.data.get("points")
    if not isinstance(raw, list) or len(raw) < 3:
        raise t.error("points", "a freeform fin needs at least 3 points [[x, y], …]")
    limits.check_count("components", len(raw), t.file, t.name("points"))
    points = []
    for j, p in enumerate(raw):
        if not isinstance(p, list) or len(p) != 2:
            raise t.error(f"points[{j}]", f"expected [x, y], got {p!r}")
        try:
            point = tuple(units.parse(v, "length", t.length_unit) for v in p)
        except units.UnitError as exc:
            raise t.error(f"points[{j}]", str(exc)) from None
        for v in point:
            if not math.isfinite(v):
                raise t.error(f"points[{j}]", f"must be finite numbers (got {p!r})")
            t._limit(f"points[{j}]", v, "length")
        points.append(point)
    arr = np.asarray(points)
    if not np.isclose(arr[0, 1], 0) or not np.isclose(arr[-1, 1], 0):
        raise t.error("points", "the first and last points must lie on the body (y = 0): they are the root chord")
    if arr[:, 1].min() < 0:
        raise t.error("points", "a point lies inside the body (y < 0)")
    if arr[:, 1].max() <= 0:
        raise t.error("points", "the fin has no span (all points at y = 0)")
    if not np.isclose(arr[0, 0], 0):
        backwards = np.isclose(arr[-1, 0], 0) and np.isclose(arr[-1, 1], 0)
        raise t.error("points", "run backwards (the last point is at x = 0): list them from the root leading edge "
                                "(x = 0) out to the tip and back to the root's trailing edge" if backwards else
                                "the first point is the root leading edge and must be at x = 0")
    if arr[-1, 0] <= 0:   # x is aft from the root LE: an outline drawn forward (its thickness was blamed)
        end = f"{units.to(arr[-1, 0], t.length_unit):g} {t.length_unit}"
        raise t.error("points", f"the root's trailing edge (the last point, x = {end}) lies ahead of its leading "
                                "edge: x is measured aft from the root leading edge (x = 0), so the root ends at a "
                                "positive x")
    from shapely.geometry import Polygon  # only freeform fins need the validity check
    if not Polygon(points).is_valid:
        raise t.error("points", "the outline crosses itself")
    return tuple(points)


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


def _motor(t: _Table, base: Path, rocket_length: float, alone: bool = False, seat: float | None = None
           ) -> MotorMount:
    """The ``[motor]`` table's mount, kept by the table's value and the state of the file it names (a file
    changed since is read again)."""
    name = t.data.get("file")
    try:
        state = files.state(files.named_in(base, name)) if isinstance(name, str) else ("designation",)
    except (OSError, ValueError, RuntimeError):   # no state to keep it by: read, and its own error said in its place
        state = None
    if state is None:   # (or a file that changed a moment ago)
        return _read_motor(t, base, rocket_length, None, alone, seat)
    # the folder by its name: a sweep's variant brings a new Path of it, slower to hash and compare than a string
    return kept_parts.part(_read_motor, t, str(base), rocket_length, state, alone, seat)


def _file_digest(t: _Table, motor, name: str) -> None:
    """Refuse a ``digest`` that is not OpenRocket's of the file's curve (motor_digest.py: either of its two forms):
    the design meant another curve than the one the file would fly."""
    from .motor_digest import digests
    given, own = t.text("digest").strip().lower(), digests(motor)
    if given not in own:
        raise t.error("digest", f"{printable(given)!r} is not the OpenRocket digest of the {motor.designation} "
                                f"curve in {name} (its: {own[0]}): give the file of that curve, or leave digest "
                                "out to fly this file's")


def _read_motor(t: _Table, base: Path | str, rocket_length: float, _file_state=None, alone: bool = False,
                seat: float | None = None) -> MotorMount:
    """The ``[motor]`` table read in the folder ``base`` (``_file_state``: what ``_motor`` keeps it by, unread
    here)."""
    base = Path(base)
    file_name, designation = t.text("file"), t.text("designation")
    if designation is not None and not designation.strip():
        raise t.error("designation", "is empty (give a motor such as \"C6-5\")")
    if file_name is None and designation is None:
        raise t.error("file", "give file = \"….eng\" or designation = \"C6-5\" (or both: that motor of the file)")
    delay = None
    if file_name is not None:
        from .motor_file import SUFFIXES, choose, load as load_motor_file, own_delay
        if Path(file_name).suffix.lower() not in SUFFIXES:   # never read (nor echo) a file that is not a motor's
            raise t.error("file", "a motor file is a RASP .eng or a RockSim .rse file")
        if re.search(r"[\b\t\n\f\r]", file_name):    # "motors\new.eng": TOML read \n as a newline
            raise t.error("file", f"'{printable(file_name)}' holds a control character: in a \"…\" string a "
                                  "backslash starts an escape; write the path with / or in single quotes ('…')")
        path = files.named_in(base, file_name)
        if not path.is_file():
            from .motor_catalogue import member
            # a bare name may be a bundled file, or the catalogue's by the name it shows (read by name), as
            # motor_file._read finds one; a name with a folder is that folder's file ("mymotor/…" for mymotors/)
            name = Path(file_name).name if Path(file_name).name == str(Path(file_name)) else None
            bundled = name and (motors.bundled_file(name) or (Path(name) if member(name) is not None else None))
            if bundled is None:
                reason = files.missing(path).removeprefix("no such file").removeprefix("; ")
                if not reason and name:   # "C6.eng": the bundled Estes_C6.eng, or the designation C6
                    from .motor_file import bundled_like
                    named, meant = bundled_like(name)
                    options = [f'file = "{n}" (bundled)' for n in named] + \
                        ([f'designation = "{meant}" (the bundled library\'s)'] if meant else [])
                    reason = f"did you mean {' or '.join(options)}?" if options else ""
                raise t.error("file", f"motor file not found: {path}" + (f"; {reason}" if reason else ""))
            path = bundled
        if designation is None:
            motor = load_motor_file(path)
            delay = own_delay(motor)   # (its own name's: "B6-4"; a delay given below is flown over it)
            maker = t.text("manufacturer") if t.has("manufacturer") else None
            from .motor_makers import made_by
            if maker and not made_by(motor, maker):   # the file's Estes C6 flew for a Quest C6 named, unsaid
                raise t.error("manufacturer", f"{maker}, but the motor of {Path(str(path)).name} is the "
                                              f"{motor.manufacturer} {motor.designation}: give the {maker} motor's file, "
                                              "or leave manufacturer out to fly the file's")
        else:   # one motor of a file of several (a database), as --motor FILE:DESIGNATION chooses it
            maker = t.text("manufacturer")
            try:
                motor, delay = choose(path, f"{maker} {designation}" if maker else designation,
                                      maker_as=lambda maker, _: f'manufacturer = "{maker}"')
            except InputError as exc:
                raise t.error("designation", exc.line()) from None
        if t.has("digest"):   # it names one exact curve (an .ork's): beside a file, never left unread
            _file_digest(t, motor, Path(str(path)).name)
    else:
        maker = t.text("manufacturer")
        try:
            motor, delay = motors.find(designation, maker)
        except KeyError as exc:
            raise t.error("designation", _of_another_maker(designation, maker)
                          or motors.not_found(exc, designation, manufacturer=maker)) from None
        if t.has("digest"):   # one bundled curve among several of this designation (as an .ork names it)
            from .motor_catalogue import by_digest
            exact = by_digest().get(t.text("digest").strip().lower())
            if exact is None or motors.split_designation(exact.designation)[0] != \
                    motors.split_designation(motor.designation)[0]:
                raise t.error("digest", f"no bundled {designation} curve has this OpenRocket digest")
            motor = exact
    drilled_from = None
    if t.has("delay") and plugged_word(t.data["delay"]):   # delay = "P": flown with no charge (a plugged reload)
        try:
            motor, delay = plugged_beside(designation, delay, motor, DESIGN), None
        except ValueError as exc:
            raise t.error("delay", str(exc)) from None
    elif t.has("delay"):
        if isinstance(t.data["delay"], str):   # neither "P" nor a time: P said to be taken too, as fly's --delay
            if re.fullmatch(r"\s*\d+(\.\d+)?\s*([-,]\s*\d+(\.\d+)?\s*)+", t.data["delay"]):   # "6-10", "4,7,10"
                first = re.split(r"\s*[-,]\s*", t.data["delay"].strip())[0]
                raise t.error("delay", f"{t.data['delay']!r} lists several delays (as a motor file writes those "
                                       f"offered): give the one flown, delay = {first} (seconds), or \"P\" for "
                                       "a plugged motor")
            try:
                units.parse(t.data["delay"], "time", "s")
            except units.UnitError as exc:
                raise t.error("delay", f'{exc}, or "P" for a plugged motor (no ejection charge)') from None
        delay, drilled_from = _one_delay(t, designation, delay, t.seconds("delay", limit="delay"), motor,
                                         None if file_name is not None else
                                         lambda name: motors.find(name, t.text("manufacturer")))
        if (own := motors.made_with(motor, delay)) is not None:   # "B6" with delay = 0 is the booster "B6-0"
            motor = replace(own, chosen=motors.made_with_said(motor, own, delay, "the design's"))
    if t.has("position") and t.length("position") == 0:   # "0 from the tail": flush is the default, no position
        raise t.error("position", "is the motor's aft end from the nose tip, so 0 puts it at the tip: leave position "
                                  "out for the motor flush with the aft end")
    x_aft = t.length("position", default=seat or rocket_length, positive=True)   # (seat: a mesh's recessed mount)
    if alone and not t.has("position"):   # a mesh of a part alone (a nose cone) shorter than its motor: not refused,
        x_aft = max(x_aft, motor.length)  # its verdict says what it is (commands.common.with_motor likewise)
    if x_aft > rocket_length + motor.length:
        raise t.error("position", "puts the motor entirely behind the rocket")
    if x_aft - motor.length < 0:
        said = f"the {motor.length * 1000:g} mm motor reaches ahead of the nose tip"
        if rocket_length < 2.0 * motor.length and t.length_unit in ("mm", "cm"):   # a rocket hardly longer than
            # its motor: a cm file declared mm (1.05 m read 105 mm) is likelier than a motor in the nose
            shown = f"{units.to(rocket_length, t.length_unit):.4g} {t.length_unit}"
            said += f" of a rocket {shown} long: are its lengths in a larger unit than the file's {t.length_unit}?"
        raise t.error("position" if t.has("position") else "file" if file_name else "designation", said)
    # The inner diameter of a motor mount tube, when the motor does not sit in the body tube itself; its length,
    # its aft end at the motor's aft end (the thrust ring's seat), or at the tail where the motor stands out of it
    mount_length = t.length("mount_length", positive=True)
    room = min(x_aft, rocket_length)
    if mount_length is not None and mount_length > room + 1e-9:   # ahead of the nose tip: "190" meant mm, in inches
        u = t.length_unit   # (its fore end past the nose, the motor's reach past it was checked against nothing)
        fits = limits.fitting_unit(units.to(mount_length, u), 0.0, room, exclude=u, readings=("mm", "cm", "in"),
                                   prefer=motor.length)
        hint = f"; did you mean {units.to(mount_length, u):.4g} {fits}?" if fits and not t.written("mount_length") \
            else ""
        raise t.error("mount_length", f"{units.to(mount_length, u):.4g} {u} is longer than the rocket ahead of the "
                                      f"mount's aft end ({units.to(room, u):.4g} {u} from the nose tip){hint}")
    fore = None if mount_length is None else room - mount_length
    return MotorMount(motor=motor, x_aft=x_aft, delay=delay, bore=t.length("mount_diameter", positive=True),
                      drilled_from=drilled_from, mount_fore=fore)


def _one_delay(t: _Table, designation: str | None, named: float | None, given: float, motor, find) \
        -> tuple[float, float | None]:
    """(the delay, the adjustable one it is drilled down from or None) of the [motor] ``delay`` given beside a
    ``designation``: one naming another delay ("C6-5" with delay = 7) or a plugged motor ("C6-P") is two values
    for one thing, refused naming both (it flew 7 s without a word), as fly refuses --delay beside --motor
    (inputs/delay_beside.py); the same delay twice is that delay. (An .ork gives its delay apart from a designation
    that names none; --delay on the command line is another source, over the file's, as other options are.)"""
    if designation is None:
        return given, None
    from .delay_beside import DESIGN, beside
    try:
        return beside(designation, named, given, motor, DESIGN, find)
    except ValueError as exc:
        raise t.error("delay", str(exc)) from None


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


def _bare(raw):
    """A number as the file wrote it, quoted or not ("1200" is as bare as 1200: no unit said); None if it has one."""
    if isinstance(raw, bool):
        return None
    if isinstance(raw, (int, float)):
        return raw
    try:
        return float(raw.strip())
    except (AttributeError, ValueError):
        return None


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
    return Recovery(kind=kind, length=length, width=width, **when, cd=estimate if cd is None else cd, cd_said=said)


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


def launch_conditions(path: str | Path, wind_elsewhere: bool = False) -> dict:
    """The design file's ``[launch]`` table in SI (only the fields it gives; {} without one).

    rail_length (a length), rail_angle from the vertical and rail_bearing (degrees), wind (a speed: "5 m/s",
    a bare number in m/s), wind_from (degrees clockwise from north), wind_profile (power | log | uniform),
    wind_height (the reference height of the wind speed), turbulence (intensity: 0.1 or "10%"), seed,
    site_altitude (a length above sea level) and temperature (°C at the ground; absent: the standard day).
    """
    path = Path(path)
    return launch_table(_read_toml(path, "design file"), str(path), wind_elsewhere)


def wind_dropped(conditions: dict) -> str | None:
    """The key of launch ``conditions`` (SI) that needs a wind, a direction or gusts (``wind_from``, ``turbulence``
    above 0), when they give none: None if they give a wind (0 too: a calm day said so) or need none."""
    if "wind" in conditions:
        return None
    return next((k for k in ("wind_from", "turbulence") if k in conditions and (k == "wind_from" or conditions[k] > 0)),
                None)


NO_WIND = "of no wind: give its speed too (wind = \"5 m/s\"), or leave it out"   # a [launch] direction or gusts alone


def refuse_wind_dropped(conditions: dict, file: str) -> None:
    """Launch ``conditions`` (SI) of a design file whose direction or gusts no wind completes (``wind_dropped``):
    refused naming that [launch] key, as ``launch_table`` refuses them (a Rocket's own, flown with no wind given)."""
    dropped = wind_dropped(conditions)
    if dropped:
        raise InputError(file, f"launch.{dropped}", NO_WIND)


def launch_table(data: dict, file: str, wind_elsewhere: bool = False) -> dict:
    """``launch_conditions`` of a design file's parsed ``data`` (a sweep's variant). A ``wind_from`` or
    ``turbulence`` of no wind is refused unless ``wind_elsewhere``: the caller completes it (fly's --wind)."""
    if "launch" not in data:
        return {}
    table, _, _ = _tables(data, file)
    t = table(data["launch"], "launch", LAUNCH_KEYS)
    out: dict = {}
    if t.has("rail_length"):
        rail, plausible = t.length("rail_length"), limits.RANGES["rail_length"]
        if not plausible.low <= rail <= plausible.high:   # a bare 36 in a mm file: "did you mean "36 in"?"
            raise t.error("rail_length", limits.rail_refused(*units.split(t.data["rail_length"], t.length_unit),
                                                             t.length_unit))
        out["rail_length"] = rail
    for key in ("rail_angle", "rail_bearing", "wind_from"):   # each in its own range (a bearing 0–360°, as --wind-from)
        if t.has(key):
            out[key] = math.degrees(t.angle(key, limit=key, compass=key != "rail_angle"))
    if t.has("wind"):
        try:
            speed = units.parse(t.data["wind"], "speed", "m/s")
        except units.UnitError as exc:
            raise t.error("wind", str(exc)) from None
        limits.check_bare_wind(t.data["wind"], speed, file, t.name("wind"), t.length_unit)
        out["wind"] = limits.check("wind_speed", speed, file, t.name("wind"))
    if t.has("wind_profile"):
        out["wind_profile"] = t.text("wind_profile", choices=WIND_PROFILES)
    if t.has("wind_height"):
        out["wind_height"] = t.length("wind_height", positive=True, limit="wind_height")   # (its own range named)
        raw = _bare(t.data["wind_height"])
        asked = None if raw is None else limits.bare_height_asked(raw, t.length_unit, limits.RANGES["wind_height"])
        if asked:
            raise t.error("wind_height", asked)
    if t.has("turbulence"):
        out["turbulence"] = turbulence_fraction(t.data["turbulence"], file, t.name("turbulence"), out.get("wind"))
    dropped = None if wind_elsewhere or "wind" in out else wind_dropped(out)
    if dropped:   # a direction or gusts of no wind were dropped in silence: the flight was in still air
        raise t.error(dropped, NO_WIND)
    if t.has("seed"):
        seed = t.data["seed"]
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise t.error("seed", f"must be a whole number ≥ 0 (got {seed!r})")
        out["seed"] = seed
    if t.has("site_altitude"):
        raw = _bare(t.data["site_altitude"])
        refused = None if raw is None else limits.bare_site_refused(raw, t.length_unit)
        if refused:
            raise t.error("site_altitude", refused)
        out["site_altitude"] = limits.check("site_altitude", t.height("site_altitude"), file,
                                            t.name("site_altitude"))
    if t.has("temperature"):
        out["temperature"] = limits.temperature_c(t.data["temperature"], file, t.name("temperature"),
                                                  t.length_unit)   # (a bare one in an inch design: asked its unit)
    return out


def turbulence_note(raw, value: float | None, where: str) -> str | None:
    """The warning on a bare turbulence below 1 (``raw`` as typed, ``value`` as read) at ``where`` (the option, or
    the file and field): read as a fraction, where 0.3 meant as 0.3 % flies gusts 100× too strong; said alike for
    --turbulence and [launch] turbulence, as dispersion says a bare spread it reads so. None: not a bare fraction."""
    bare = _bare(raw)
    if bare is None or not value or not 0 < value < 1 or bare != value:
        return None
    shown, percent = (raw.strip() if isinstance(raw, str) else f"{raw:g}"), f"{100 * value:g}"
    return f"{where} {shown} is read as the fraction {percent} %; write {percent}% or {shown}% to say which"


def _own_launch(path, key: str) -> tuple[Path, object] | None:
    """(the file's path, its ``[launch]`` ``key`` as written) of a design file that has one, else None."""
    path = Path(path) if path is not None else None
    if path is None or path.suffix.lower() != ".toml" or not path.is_file():
        return None
    launch = _read_toml(path, "design file").get("launch")
    return (path, launch[key]) if isinstance(launch, dict) and key in launch else None


def launch_turbulence_note(path) -> str | None:
    """``turbulence_note`` of a design file's own ``[launch] turbulence`` (None: none, or not a design file)."""
    if (own := _own_launch(path, "turbulence")) is None:
        return None
    path, raw = own
    return turbulence_note(raw, turbulence_fraction(raw, str(path), "launch.turbulence"),
                           f"{path}: launch.turbulence =")


def launch_tilt_note(path) -> str | None:
    """``limits.radian_tilt_note`` of a design file's own bare ``[launch] rail_angle`` (None: none, not a bare
    fraction, or not a design file)."""
    if (own := _own_launch(path, "rail_angle")) is None:
        return None
    path, raw = own
    return limits.radian_tilt_note(_bare(raw), f"{path}: launch.rail_angle =")


def _of_another_maker(designation: str, maker: str | None) -> str:
    """A [motor] ``manufacturer`` none of whose motors has the name: the library's of another maker, said ("" if
    none has it either, or none was given)."""
    try:
        other = motors.find(designation)[0].manufacturer if maker else None
    except KeyError:
        other = None
    designation = motors.without_maker(designation)   # "Estes C6-5": the maker said once, not "the Estes Estes C6-5"
    return (f"no {maker} {designation} in the bundled library; the {other} {designation} is: give manufacturer = "
            f"\"{other}\", or leave it out") if other else ""


def _sweep(t: _Table, span: float) -> float:
    """A trapezoidal fin's sweep: the length its tip's leading edge lies aft of the root's (the file's unit), or the
    leading edge's angle from the span ("35 deg", OpenRocket's sweep angle): span · tan θ."""
    raw = t.data.get("sweep")
    try:
        angle, unit = units.split(raw, "") if isinstance(raw, str) else (0.0, "")
    except units.UnitError:
        unit = ""   # (the length's own error says what is wrong with it)
    if unit and unit not in units.ANGLE and unit not in units.LENGTH:   # neither: say it may be either
        raise t.error("sweep", f"unknown unit {unit!r} in {raw!r}: a sweep is a length ({', '.join(units.LENGTH)}) "
                               f"or an angle ({', '.join(units.ANGLE)}), as \"20 mm\" or \"35 deg\"")
    if unit not in units.ANGLE:
        return t.length("sweep", default=0.0)
    angle *= units.ANGLE[unit]   # degrees ("0.6 rad": 34.4°)
    if not abs(angle) < SWEEP_ANGLE:
        raise t.error("sweep", f"{angle:g}° is not a fin's sweep angle (between −{SWEEP_ANGLE:g}° and "
                               f"{SWEEP_ANGLE:g}°, not either)")
    return span * math.tan(math.radians(angle))


def _gust_reading(raw, wind: float | None) -> str:
    """The words after a turbulence refused that is a speed (``raw``, "5 m/s": the gusts' σ, not the intensity
    σ/U), the intensity it reads as over ``wind`` (m/s; None or 0: not known), as the Dryden model takes it
    (flight/wind: σ_u = I · U_ref, IEC 61400-1); "" if it is no speed."""
    try:
        gust = units.parse(raw, "speed", "m/s") if isinstance(raw, str) and _bare(raw) is None else None
    except units.UnitError:
        gust = None
    if gust is None or not math.isfinite(gust) or gust <= 0:
        return ""
    if not wind:
        return (f", a speed: the intensity is the gusts' σ over the wind's speed ({gust:g} m/s over a 10 m/s wind is "
                f"{gust / 10:.3g}, \"{10 * gust:.3g}%\"); give the wind and the intensity")
    fraction, r = gust / wind, limits.RANGES["turbulence"]
    give = f"\"{100 * fraction:.3g}%\"" if fraction <= r.high else f"above the {100 * r.high:g} % taken"
    return (f", a speed: over the {wind:.3g} m/s wind it reads as {fraction:.3g} ({100 * fraction:.3g} %), {give} "
            "(the intensity is the gusts' σ over the wind's speed)")


def turbulence_fraction(raw, file: str, field: str, wind: float | None = None) -> float:
    """A turbulence intensity, --turbulence's and [launch] turbulence's alike: "10%", or a bare number, a
    percentage from 1 up (10: 10 %; 1: 1 %, its fraction 100 % no turbulence) and a fraction below 1 (0.1: 10 %,
    said by ``turbulence_note``); a bare fraction past the range (0.9: 90 %, or 0.9 %?) is refused. A speed ("5 m/s",
    the gusts' own) is refused with the intensity it reads as over ``wind`` (m/s, the day's; None: not known)."""
    try:
        value, percent = units.percent(raw)   # (true, [10], {…}: no number)
        percent = percent or value >= 1   # a bare number from 1 up is a percentage, below 1 a fraction
        value = value / 100.0 if percent else value
    except ValueError:
        raise InputError(file, field, f"expected a turbulence intensity such as \"10%\" or 0.1, got {raw!r}"
                                      + _gust_reading(raw, wind)) from None
    r = limits.RANGES["turbulence"]
    if not percent and r.high < value < 1:   # a bare 0.9: a fraction past the range, or 0.9 percent meant?
        raise InputError(file, field, f"a bare {value:g} reads as a fraction, {100 * value:g} %, outside "
                                      f"{100 * r.low:g}–{100 * r.high:g} % ({r.what}): write \"{value:g}%\" for "
                                      f"{value:g} percent")
    if percent and math.isfinite(value) and not r.low <= value <= r.high:   # in the percent it was written in
        raise InputError(file, field, f"{100 * value:g} % is outside {100 * r.low:g}–{100 * r.high:g} % ({r.what})"
                         + (_gust_past(value, wind) if value > r.high else ""))
    return r.check(value, file, field)


def _gust_past(fraction: float, wind: float | None) -> str:
    """The words after a turbulence refused past the range: a forecast's "10 gusting 25 mph" is 75 %, whose gust
    (the mean plus GUST_SIGMAS σ, launch_rules) nothing at the highest taken reaches; it is judged as a wind itself."""
    from ..launch_rules import GUST_SIGMAS
    high = limits.RANGES["turbulence"].high
    here = f" ({wind * (1 + GUST_SIGMAS * fraction):.3g} m/s here)" if wind else ""
    return (f"; a gust over {1 + GUST_SIGMAS * high:g} times the mean wind (the mean plus {GUST_SIGMAS:g} σ at "
            f"{100 * high:g} %) is judged as a wind: give the gust itself as the wind{here}")
