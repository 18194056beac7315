"""``--vary FIELD=VALUES``: a field of a design file by its TOML path, the values it takes, and the full grid.

``fins[0].span="30 mm:60 mm:16"`` is a range (16 values from 30 to 60 mm, ends included);
``motor.designation=C6-5,D12-5`` a list. A variant is the parsed design file with these fields replaced,
read by the design file's own reader (``inputs.design.from_dict``), so it takes the user's code path.
"""
from __future__ import annotations

import itertools
import math
import re
from dataclasses import dataclass

from .. import limits, units
from ..errors import InputError
from ..inputs import design_stages
from ..inputs.design.keys import (ALSO_KIND, BARE_KIND, COMPONENT_KEYS, DEFAULT_KIND, FIN_KEYS, KIND_KEYS, LAUNCH_KEYS,
                                  LUG_KEYS, MASS_KEYS, MOTOR_KEYS, POD_KEYS, RECOVERY_KEYS, TOP_KEYS, TUBE_FIN_KEYS,
                                  kind_keys, nearest_key)

# The keys each kind of table accepts (the design reader's own sets), for fields a file leaves at their default.
TABLE_KEYS = {"": TOP_KEYS, "component": COMPONENT_KEYS, "fins": FIN_KEYS,
              "mass": MASS_KEYS, "motor": MOTOR_KEYS, "recovery": RECOVERY_KEYS,
              "lug": LUG_KEYS, "tube_fins": TUBE_FIN_KEYS, "pod": POD_KEYS,
              "launch": LAUNCH_KEYS, "stage": design_stages.STAGE_KEYS}
# Tables whose every key is optional: a --vary into one the file leaves out writes it, as adding it by hand would.
OPTIONAL_TABLES = {"launch"}
# [launch] fields only a flight in a wind reads (a sweep's checks check the wind and the launcher's tilt, and fly in
# the wind, as analyze): varied without --fly and without a wind, every row would be the same.
WIND_ONLY = {("launch", key) for key in ("wind_from", "wind_profile", "wind_height", "turbulence", "seed",
                                         "rail_bearing")}
# A motor is named by either a file or a designation: varying one replaces the other.
EXCLUSIVE = {("motor", "designation"): "file", ("motor", "file"): "designation"}

_STEP = re.compile(r"^([A-Za-z_]\w*)(?:\[(\d+)\])?$")
_RANGE_FORM = re.compile(r"^[^:,]+:[^:,]+:\s*\d+\s*$")   # START:STOP:COUNT, whatever START and STOP are
_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*([^\s\d].*?)?\s*$")


@dataclass(frozen=True)
class Vary:
    """One ``--vary`` option: the field's path, the values written into the design (numbers or strings such
    as ``"32.0 mm"``), and their numbers in ``unit`` where all are numeric (for tables and plots)."""
    path: str
    steps: tuple[tuple[str, int | None], ...]
    values: tuple
    numbers: tuple[float, ...] | None
    unit: str

    @property
    def column(self) -> str:
        """The table's column: the path, with the unit as a suffix when the values carry one, as every non-SI
        number's key does (docs/json.md): ``fins[0].span_mm``, ``motor.delay_s``."""
        if not self.unit:
            return self.path
        suffix = re.sub(r"[^0-9A-Za-z]+", "_", {"%": "percent", "°": "deg"}.get(self.unit, self.unit)).strip("_")
        return f"{self.path}_{suffix}"

    def cell(self, i: int):
        """The i-th value as a table shows it: its number (in ``unit``) or its text."""
        return self.numbers[i] if self.numbers is not None else self.values[i]


def _error(spec: str, message: str) -> InputError:
    return InputError("", f"--vary {spec}", message)


# The fields the design reader reads as text (``design._Table.text``): their values are words, never numbers.
TEXT_KEYS = frozenset({"name", "finish", "fin_section", "wind_profile", "shape", "separation", "ignition", "material",
                       "manufacturer", "kind", "file", "digest", "designation", "deploy"})

# The fields the design reader takes a percentage of ("10%": design.turbulence_fraction), in a range as in a list
PERCENT_KEYS = frozenset({"turbulence"})
WHOLE_KEYS = frozenset({"count", "seed"})   # the design reader takes whole numbers only (fins, pods, lugs; gusts)


def parse(spec: str, data: dict, file: str) -> Vary:
    """``FIELD=START:STOP:COUNT`` or ``FIELD=A,B,…`` against the parsed design ``data`` (from ``file``)."""
    path, sep, text = spec.partition("=")
    path, text = path.strip(), _unquoted(text)
    if not sep or not path or not text:
        raise _error(spec, "expected FIELD=START:STOP:COUNT or FIELD=A,B,… (e.g. fins[0].span=\"30 mm:60 mm:16\")")
    steps = parse_path(path, spec)
    check_path(data, steps, path, file)
    bare = bare_unit(data, steps[-1][0])
    if steps[-1][0] in TEXT_KEYS:   # words, even those that start as a number would ("1/2A6", a motor)
        if _RANGE_FORM.match(text):   # "balsa:pla:2" read as one literal value, "1:3:3" as one name
            raise _error(spec, f"{steps[-1][0]} is a text field: a range START:STOP:COUNT takes numbers; list its "
                               f"values with commas ({','.join(p.strip() for p in text.split(':')[:2])})")
        values, numbers, unit = _words(text, spec), None, ""
    elif ":" in text:
        values, numbers, unit = _range(text, spec, bare, steps[-1][0])
    else:
        values, numbers, unit = _list(text, spec, bare)
    if numbers is not None and steps[-1][0] in WHOLE_KEYS:
        values = _whole(spec, text, values, numbers, unit)
    kind = BARE_KIND.get(steps[-1][0])
    also = ALSO_KIND.get(steps[-1][0])   # a sweep's angle: "0 deg:40 deg:3", as the file takes it
    if numbers is not None and unit and kind and _kind(unit) not in (kind, also):   # "20 kg:70 kg" for a span
        other = f", or as {'an' if also == 'angle' else 'a'} {also} in {', '.join(units.KINDS[also])}" if also else ""
        raise _error(spec, f"{steps[-1][0]} is {'an' if kind == 'angle' else 'a'} {kind}, and {unit} is not a unit "
                           f"of one (give it in {', '.join(units.KINDS[kind])}{other})")
    all_bare = numbers is not None and not any(_NUMBER.match(str(v)).group(2) or "" for v in values)
    if all_bare and kind in ("length", "mass"):   # (all bare: a mix is refused)
        _refuse_a_bare_slip(spec, numbers, bare, kind, _value_at(data, steps))
    if all_bare and kind == "angle" and ":" in text:
        _refuse_radians(spec, steps[-1][0], numbers)
    if all_bare and steps[0][0] == "launch" and steps[-1][0] in BARE_ASKED:   # asked once, before any row is swept
        _refuse_a_bare_launch(spec, steps[-1][0], numbers, bare_unit(data, "rail_length"), ":" in text)
    return Vary(path=path, steps=steps, values=values, numbers=numbers, unit=unit)


def _whole(spec: str, text: str, values, numbers, unit: str) -> tuple:
    """A count's values as whole numbers: 4.0 is 4 (the reader refused "4.0 fins"); 3.5 is refused here, once,
    before any variant (a range whose step is not whole gives it)."""
    broken = [n for n in numbers if not float(n).is_integer()]
    if unit or broken:
        said = f"{unit!r} is a unit" if unit else f"{text!r} gives {broken[0]:g}"
        raise _error(spec, f"takes whole numbers: {said} (a range's count sets its step: \"3:6:4\" is 3, 4, 5, 6; or "
                           "list them: 3,4)")
    return tuple(int(n) for n in numbers)


# The [launch] fields whose bare numbers the design reader asks the unit of (limits' rules, by the file's length
# unit), and the unit a range is shown with: the reading most likely meant where a bare one is asked.
BARE_ASKED = {"wind": limits.bare_wind_refused, "site_altitude": limits.bare_site_refused,
              "temperature": limits.bare_temperature_refused}
_ASKED_UNIT = {"wind": "mph", "site_altitude": "m", "temperature": "F"}


def _refuse_a_bare_launch(spec: str, field: str, numbers, length_unit: str, ranged: bool) -> None:
    """Bare [launch] numbers the design reader would ask the unit of (``BARE_ASKED``) refused for the whole --vary:
    "launch.wind=0:10:6" was noted "bare, read in m/s", then its 10 row refused "10 has no unit" in its error
    column, exit 0; "launch.temperature=30:90:3" flew its 30 row at 30 °C, a range of °F (−1 °C there), and
    refused the others. ``ranged``: START:STOP:COUNT, else a list."""
    unit = "ft" if field == "site_altitude" and length_unit in limits.IMPERIAL else _ASKED_UNIT[field]
    for n in numbers:
        refused = BARE_ASKED[field](n, length_unit)
        if refused:
            written = (f'in a range, on both ends: "{numbers[0]:g} {unit}:{numbers[-1]:g} {unit}:{len(numbers)}"'
                       if ranged else "in a list, on each: \"" + ",".join(f"{x:g} {unit}" for x in numbers) + "\"")
            raise _error(spec, f"{refused}; {written}")


def _refuse_radians(spec: str, field: str, numbers) -> None:
    """A bare angle range whose end reads as radians (``units.radian_end``: "0:1.5708:5" for a 0–90° roll, read as
    0–1.6°), refused with both readings, as pivot's --alpha warns; a typed unit on both ends is taken as given. Only
    the end: a fine degree range (a 0–0.5° cant study) is a real one, and a refusal has no "maybe"."""
    a, b, n = numbers[0], numbers[-1], len(numbers)
    if n < 2 or not units.radian_end(b):
        return
    raise _error(spec, f"{a:g}:{b:g}:{n} reads as radians ({a:g}–{b:g} rad is {math.degrees(a):.4g}–"
                       f"{math.degrees(b):.4g}°), and a bare {field} is in degrees: give "
                       f"\"{math.degrees(a):.4g} deg:{math.degrees(b):.4g} deg:{n}\" for those, or "
                       f"\"{a:g} deg:{b:g} deg:{n}\" if degrees are meant")


SLIP_FACTOR = 20.0   # bare numbers all this far from the design's own value, where another unit fits: a slip
                     # (inches for mm is 25.4×; cm and inches, 2.54×, cannot be told from a design change)


def _refuse_a_bare_slip(spec: str, numbers, bare: str, kind: str, current) -> None:
    """Bare numbers are in the file's unit, as the design reader reads them; every one but 0 more than SLIP_FACTOR
    from the field's value in the design where another unit puts them beside it ("0.02:0.07:5" for a 40 mm span in
    a mm file: 0.02 mm fins, every variant unstable) is refused with that reading, as analyze's --rail 36 is."""
    try:
        now = units.parse(current, kind, bare) if current is not None else None
    except (units.UnitError, ValueError, TypeError):
        return
    if not now or now <= 0:
        return
    nonzero = [n for n in numbers if n != 0]   # 0 is 0 in any unit ("0:0.02:3" for 0–20 g)
    si = [n * units.KINDS[kind][bare] for n in nonzero]
    if not si or not (max(si) < now / SLIP_FACTOR or min(si) > now * SLIP_FACTOR):
        return
    fits = [u for u, f in units.KINDS[kind].items()
            if u != bare and all(now / 3 <= n * f <= now * 3 for n in nonzero)]
    if not fits:
        return
    def shown(n, u):
        return f"{units.to(n * units.KINDS[kind][u], bare, kind):.4g}"
    def span(text_of):   # "0.02–0.07", or one number alone
        ends = dict.fromkeys((numbers[0], numbers[-1]))
        return "–".join(text_of(n) for n in ends)
    raise _error(spec, f"bare numbers are in the file's {bare}: {span(lambda n: f'{n:g}')} {bare}, over "
                       f"{SLIP_FACTOR:g}× from the design's {shown(now / units.KINDS[kind][bare], bare)} {bare}; give "
                       f"the unit ({span(lambda n: f'{n:g}')} {fits[0]} is {span(lambda n: shown(n, fits[0]))} "
                       f"{bare})")


def _value_at(data: dict, steps):
    """The design's own value of the field the steps lead to (None where a table or the field is not written)."""
    table = data
    for key, index in steps[:-1]:
        table = table.get(key, {}) if index is None else table[key][index]
    value = table.get(steps[-1][0])
    return value if isinstance(value, (int, float, str)) and not isinstance(value, bool) else None


def bare_unit(data: dict, key: str) -> str:
    """The unit the design reader reads a bare number of field ``key`` in (``design.BARE_KIND``): the file's
    own ``[units]`` for a length or a mass (metres and kilograms without a valid table, as the reader takes
    it), degrees, m/s; "" for a plain number (a count, a C_D)."""
    kind = BARE_KIND.get(key)
    fixed = {"length": "m", "mass": "kg", "angle": "deg", "speed": "m/s"}
    if kind in ("length", "mass"):
        table = data.get("units")
        written = table.get(kind) if isinstance(table, dict) else None
        try:
            return units.unit_name(written, kind) if isinstance(written, str) else fixed[kind]
        except units.UnitError:
            return fixed[kind]
    return fixed.get(kind, "")


def bare_note(v: Vary, data: dict) -> str | None:
    """The line that says in what unit a --vary's bare numbers were read ("fins[0].span 30–60: bare, read in the
    file's in"), once before the sweep: a span meant in cm typed bare in a mm file is a sweep of other fins, and
    the table's column suffix alone is easily missed; None where a number carries its unit or has none."""
    if v.numbers is None or not v.unit or any(isinstance(x, str) for x in v.values):
        return None
    kind, table = BARE_KIND.get(v.steps[-1][0]), data.get("units")
    whose = "the file's " if kind in ("length", "mass") and isinstance(table, dict) and \
        isinstance(table.get(kind), str) else ""   # (no [units]: metres and kilograms, not the file's own)
    shown = [f"{n:g}" for n in v.numbers]
    steady = len(shown) > 2 and (list(v.numbers) in (sorted(v.numbers), sorted(v.numbers, reverse=True)))
    read = f"{shown[0]}–{shown[-1]}" if steady else ", ".join(shown)
    return f"--vary {v.path} {read}: bare, read in {whose}{v.unit}"


def _unquoted(text: str) -> str:
    """A value as TOML would quote it (``span="30 mm:60 mm:16"`` inside the shell's own quotes), unquoted."""
    text = text.strip()
    quoted = len(text) >= 2 and text[0] == text[-1] and text[0] in "\"'" and text[0] not in text[1:-1]
    return text[1:-1].strip() if quoted else text


def parse_path(path: str, spec: str | None = None) -> tuple[tuple[str, int | None], ...]:
    """``pod[0].fins[1].span`` → (("pod", 0), ("fins", 1), ("span", None))."""
    if re.search(r"\s", path.strip()):   # "fins[0] .span" was taken, its column "fins[0] .span_mm"; no key has one
        meant = re.sub(r"\s+", "", path)
        raise _error(spec or path, f"{path.strip()!r} has a space inside it, and no field's path does: did you mean "
                                   f"{meant}?")
    steps = []
    for part in path.split("."):
        match = _STEP.match(part.strip())
        if not match:
            raise _error(spec or path, f"{part!r} is not a TOML key such as fins[0] or span")
        steps.append((match.group(1), None if match.group(2) is None else int(match.group(2))))
    if steps[-1][1] is not None:
        raise _error(spec or path, f"{path} names a table, not a field (e.g. {path}.span)")
    return tuple(steps)


def _near_table(table: dict, data: dict, steps, depth: int) -> str:
    """"; did you mean fins[0].span?" for a table name a slip from one the design has (``fin[0]``, ``lanch``);
    else ""."""
    import difflib
    names = {k: isinstance(v, list) for k, v in table.items() if isinstance(v, (dict, list))}
    if table is data:   # [launch] and such, where the design leaves them out
        names = {**dict.fromkeys(OPTIONAL_TABLES, False), **names}
    near = difflib.get_close_matches(steps[depth][0], list(names), n=1, cutoff=0.6)
    if not near:
        return ""
    fixed = []
    for at, (k, index) in enumerate(steps):
        if at == depth:   # a list of tables takes an index, a table none
            k, index = near[0], (index or 0) if names[near[0]] else None
        fixed.append(k if index is None else f"{k}[{index}]")
    return f"; did you mean {'.'.join(fixed)}?"


def check_path(data: dict, steps, path: str, file: str) -> None:
    """The path's tables must exist in the design, and its last key be one that table accepts."""
    table, kind, where = data, "", ""
    for depth, (key, index) in enumerate(steps[:-1]):
        here = f"{where}.{key}" if where else key
        if key not in table and table is data and key in OPTIONAL_TABLES and index is None:
            table, kind, where = {}, key, here
            continue
        if key not in table:
            stages = data.get("stage") if table is data else None
            # a slip of a table's name first ("stages[0].fins[0].span" read "stage[0].stages[0]…" before)
            hint = _near_table(table, data, steps, depth) or (
                f": a staged design's parts are in its stages (stage[0].{path}: the first [[stage]], the top)"
                if isinstance(stages, list) and stages else "")
            raise InputError(file, f"--vary {path}", f"the design has no {here} table{hint}")
        value = table[key]
        if index is None:
            if isinstance(value, list):
                raise InputError(file, f"--vary {path}", f"{here} is a list of tables: give an index, {here}[0]")
            if not isinstance(value, dict):
                raise InputError(file, f"--vary {path}", f"{here} is a field, not a table")
        else:
            if not isinstance(value, list):
                raise InputError(file, f"--vary {path}", f"{here} is not a list of tables ([[{key}]])")
            if index >= len(value):
                raise InputError(file, f"--vary {path}", f"the design has {len(value)} [[{key}]] table(s), "
                                 f"so no {here}[{index}]")
            value = value[index]
            here = f"{here}[{index}]"
        table, kind, where = value, key, here
    key = steps[-1][0]
    allowed = TABLE_KEYS.get(kind, set(table))
    if kind in KIND_KEYS:   # a key of another kind of fin, component, … would be ignored by the reader
        allowed = kind_keys(kind, allowed, table.get("kind", DEFAULT_KIND.get(kind)))
    if key not in table and key not in allowed:
        other = KIND_KEYS.get(kind, {}).get(key)
        if other:   # a field of other kinds: the reader would refuse it in every variant
            raise InputError(file, f"--vary {path}", f"{where} is {table.get('kind', DEFAULT_KIND.get(kind))}"
                             f": {key!r} applies only to {' and '.join(sorted(other))} (known: "
                             f"{', '.join(sorted(allowed))})")
        near = nearest_key(key, allowed)   # a slip of a letter or of the words' order, as the reader says it
        hint = f"did you mean {near!r}? " if near else ""
        raise InputError(file, f"--vary {path}", f"{where or 'the design'} has no field {key!r} "
                         f"({hint}known: {', '.join(sorted(allowed))})")
    value = table.get(key)
    if isinstance(value, list) and not any(isinstance(item, dict) for item in value):   # a freeform fin's points
        raise InputError(file, f"--vary {path}", "is a list of numbers, which --vary cannot set: vary a numeric "
                                                 "field, or write each variant as its own design file and `batch` them")
    if isinstance(value, (dict, list)):
        raise InputError(file, f"--vary {path}", "is a table, not a field")


def _quantity(text: str, spec: str, what: str) -> tuple[float, str]:
    match = _NUMBER.match(text)
    if not match:
        raise _error(spec, f"the {what} {text.strip()!r} is not a number (with an optional unit, e.g. \"30 mm\")")
    return float(match.group(1)), units.canonical(match.group(2) or "")   # ("35 degree": deg, as the reader takes it)


def _kind(unit: str) -> str | None:
    if unit.lower() in limits.TEMPERATURE_UNITS:   # a launch day's: C, °C, F, K (limits.temperature_c reads it)
        return "temperature"
    return next((kind for kind, table in units.KINDS.items() if unit in table), None)


def _range(text: str, spec: str, bare: str, field: str = ""):
    """``START:STOP:COUNT``; an end without a unit is in ``bare`` (the file's unit for the field); "10%:45%:8" for
    a field in PERCENT_KEYS, each value written "15.0%" as the file takes it."""
    parts = [_unquoted(part) for part in text.split(":")]
    for part in parts[:2]:
        try:
            units.refuse_decimal_comma(part)
        except units.UnitError as exc:
            raise _error(spec, str(exc)) from None
    if len(parts) != 3:
        raise _error(spec, f"{text!r} is not a range START:STOP:COUNT (e.g. \"30 mm:60 mm:16\")")
    (start, typed0), (stop, typed1) = _quantity(parts[0], spec, "start"), _quantity(parts[1], spec, "stop")
    # both bare, they are in the file's unit, written as typed (the reader reads them so); one typed, the other is
    # no more surely the file's than the typed one's ("4 cm:6:3"): refused
    if bool(typed0) != bool(typed1):
        raise _error(spec, f"{text!r} gives a unit on one end only: give it on both (\"30 mm:60 mm:16\")")
    u0, u1 = typed0, typed1
    count_text = parts[2].strip()
    if not re.fullmatch(r"[-+]?\d+", count_text) or int(count_text) < 1:
        raise _error(spec, f"the count {count_text!r} must be a whole number ≥ 1")
    count = int(count_text)
    # the sweep's cap on its grid, before the values are made: a slip of zeros (":100000000") built and checked
    # each of them, minutes and GBs, before the grid's product was refused (commands/sweep.py checks it too)
    limits.check("study_variants", count, "", f"--vary {spec}")
    if count == 1 and start != stop:
        raise _error(spec, "a count of 1 takes one value: give START:START:1, or a count ≥ 2")
    unit = u0 or u1
    if unit == "%" and u0 == u1 and field in PERCENT_KEYS:   # ("10%:45%:8": refused as an unknown unit)
        numbers = tuple(start + (stop - start) * i / (count - 1) for i in range(count - 1)) + (stop,)
        return tuple(f"{n!r}%" for n in numbers), numbers, unit
    for u in (u0, u1):
        if u == "%" and field not in PERCENT_KEYS:
            raise _error(spec, f"{field} is not a percentage (% is taken by {', '.join(sorted(PERCENT_KEYS))})")
        if u and _kind(u) is None:
            known = dict.fromkeys(k for t in units.KINDS.values() for k in t)   # (a height's are a length's, and more)
            raise _error(spec, f"unknown unit {u!r} (known: {', '.join(known)})")
    if u0 and u1 and u0 != u1:
        if _kind(u0) != _kind(u1):
            raise _error(spec, f"the start is in {u0} and the stop in {u1}: not the same kind of quantity")
        if _kind(u0) == "temperature":   # scales with offsets: an even grid in one is none in the other
            raise _error(spec, f"the start is in {u0} and the stop in {u1}: give both in one unit")
        stop = units.to(units.parse(stop, _kind(u1), u1), u0, _kind(u0))   # the stop in the start's unit
    # Evenly spaced with both ends exact, as numpy.linspace.
    numbers = tuple(start + (stop - start) * i / (count - 1) for i in range(count - 1)) + (stop,)
    whole = not unit and all(re.fullmatch(r"\s*[-+]?\d+\s*", p) for p in parts[:2]) \
        and all(float(n).is_integer() for n in numbers)
    values = tuple(int(n) if whole else (f"{n!r} {unit}" if unit else n) for n in numbers)
    return values, numbers, unit or bare


# A list's item: quoted (a comma inside it its own, as in the motor "O25,000-VM-P"), or up to the next comma
_ITEM = re.compile(r"""\s*("[^"]*"|'[^']*'|(?!["'])[^,]*)\s*(,|$)""")


def _words(text: str, spec: str) -> tuple[str, ...]:
    """``A,B,…`` as they are written (an item in quotes may hold a comma)."""
    items, at = [], 0
    while at < len(text) or not items:
        m = _ITEM.match(text, at)
        if m is None:
            raise _error(spec, f"{text!r}: a quote in its list is not closed, or text follows one (quote a whole "
                               "item: \"O25,000-VM-P\",C6-5)")
        items.append(_unquoted(m.group(1)))
        at = m.end()
        if not m.group(2):
            break
        if at == len(text):   # a comma last: an empty item after it
            items.append("")
    items = tuple(items)
    if any(not item for item in items):
        raise _error(spec, f"{text!r} has an empty value in its list")
    return items


def _decimal_comma(items, typed) -> str | None:
    """The list read with its first decimal comma as a point ("1,5 cm" → "1.5 cm": a bare whole number before a
    number with a unit, the comma between them), or None; a lone group of three ("1,500 cm") may group thousands."""
    for i in range(len(items) - 1):
        after = re.match(r"(\d+)(\D.*)", items[i + 1])
        if not typed[i] and typed[i + 1] and after and re.fullmatch(r"[-+]?\d+", items[i]):
            dotted = units.typed_decimal(f"{items[i]},{after.group(1)}")
            if dotted is not None:
                return ",".join([*items[:i], dotted + after.group(2), *items[i + 2:]])
    return None


def _list(text: str, spec: str, bare: str):
    """``A,B,…``: numbers (each with its own unit, or none: then in ``bare``, the file's unit for the field,
    whose numbers are all given in the first one's unit) or words such as motor designations."""
    items = _words(text, spec)
    parsed = [_NUMBER.match(item) for item in items]
    percent = [bool(m) and (m.group(2) or "").strip() == "%" for m in parsed]   # "10%": as the field reads it
    for item, m, p in zip(items, parsed, percent):
        if m and m.group(2) and not p and _kind(units.canonical(m.group(2))) is None:
            raise _error(spec, f"{item!r} has an unknown unit {m.group(2).strip()!r} (a range is START:STOP:COUNT, "
                         "a list A,B,…)")
    for item in items:   # nan, inf: Python's float reads them, no field takes them (the row only failed)
        if re.fullmatch(r"\s*[-+]?(nan|inf|infinity)\s*", item, re.IGNORECASE):
            raise _error(spec, f"{item!r} is not a finite number: give each value as a number (e.g. \"30 mm\")")
    if not all(parsed) or any(percent):   # words (a turbulence's "10%" among them), each read as its field reads it
        return items, None, ""
    typed = [units.canonical(m.group(2) or "") for m in parsed]
    if any(typed) and not all(typed):   # "4 cm,6": 6 cm or the file's 6 mm? Only the user knows
        comma = _decimal_comma(items, typed)
        said = f"{text!r}: did you mean \"{comma}\" (a decimal comma: write a decimal point)? As a list it" \
            if comma else f"{text!r}"
        raise _error(spec, f"{said} mixes numbers with and without a unit: give each its unit"
                     + (f" (a bare one is read in the file's {bare}, not the others')" if bare else ""))
    written = [u or bare for u in typed]
    unit = written[0]
    if unit and len({_kind(u) for u in written}) > 1:
        raise _error(spec, f"{text!r} mixes units of different quantities ({', '.join(dict.fromkeys(written))})")
    if unit and _kind(unit) == "temperature" and len(set(written)) > 1:   # scales with offsets: one unit
        raise _error(spec, f"{text!r} mixes temperature units ({', '.join(dict.fromkeys(written))}): give one")
    if unit and _kind(unit) == "temperature":
        return items, tuple(float(m.group(1)) for m in parsed), unit
    numbers = tuple(units.to(units.parse(float(m.group(1)), _kind(u), u), unit, _kind(u)) if unit
                    else float(m.group(1)) for m, u in zip(parsed, written))
    values = tuple(item if u else (int(item) if re.fullmatch(r"[-+]?\d+", item) else float(item))
                   for item, u in zip(items, typed))
    return values, numbers, unit


def grid(varies: list[Vary]) -> list[tuple[int, ...]]:
    """Every combination of the values, as index tuples (the last option varies fastest)."""
    return list(itertools.product(*(range(len(v.values)) for v in varies)))


def apply(data: dict, steps_list, values) -> dict:
    """A copy of the parsed design with each path set to its value (only the tables on the paths are copied)."""
    out = dict(data)
    for steps, value in zip(steps_list, values):
        table, kind = out, ""
        for key, index in steps[:-1]:
            if index is None:
                table[key] = dict(table.get(key, {}))   # an optional table the file leaves out: written
                table, kind = table[key], key
            else:
                table[key] = list(table[key])
                table[key][index] = dict(table[key][index])
                table, kind = table[key][index], key
        key = steps[-1][0]
        table[key] = value
        other = EXCLUSIVE.get((kind, key))
        if other:
            table.pop(other, None)
    return out
