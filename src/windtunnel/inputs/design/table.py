"""``_Table``: one TOML table being read, each field converted to SI and checked, its errors named with the
field's full name; and the ``[[name]]`` arrays of tables.
"""
from __future__ import annotations

import difflib
import math
import re

from ... import limits, materials, units
from ...errors import InputError
from ...model import Structure
from .keys import DEFAULT_KIND, KIND_KEYS, KIND_SPELLINGS, _keys_of_its_kind, unknown_key_hint


_NOUNS = {"component": "component", "fins": "fin set", "recovery": "recovery device", "lug": "launch guide"}


def _article(word: str) -> str:
    return "an" if word[:1].lower() in "aeiou" else "a"


def _within(magnitude: float, bounds) -> bool:
    """Whether ``magnitude`` is inside ``bounds`` (a ``limits.Range``), or zero (allowed where the caller allows it)."""
    return magnitude == 0 or bounds.low <= magnitude <= bounds.high


# The quantities ``_Table._quantity`` read and passed, by (the raw value's type, the value, its repr: -0.0 apart
# from 0.0, the kind, the default unit, the checks): a pure function of these, so read again from here. At most
# _READ_MOST held (then emptied: a sweep's chunk reads a few new ones a variant).
_READ: dict = {}
_READ_MOST = 4096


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
        # a value read before as the same kind in the same unit under the same checks reads the same (a sweep's
        # variants read their tables' unvaried fields again: a length typed "50 mm" costs 13 µs to parse)
        memo = (type(raw), raw, repr(raw), kind, unit, positive, nonnegative, limit)
        try:
            return _READ[memo]
        except KeyError:
            pass
        except TypeError:   # (an array or a table where a quantity goes: refused below)
            memo = None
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
        if memo is not None:
            if len(_READ) >= _READ_MOST:
                _READ.clear()
            _READ[memo] = value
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
