"""The Python API's arguments held to what their commands' options take, by the rules both read: a CG by ``--cg``'s
(``typed_lengths.balance_point``), a number or a choice by its option's rule (``option_rules``: ``demo --fps``'s
range is ``windtunnel.demo(fps=…)``'s), a physical quantity by its range (``limits.RANGES``). None of it is the
command line's (click's): the API's checks and the commands' stand on the same data. A string for a number is
refused, not read (the API is in SI; "5" is no delay), as a bool is; each refusal is one ``InputError`` naming the
argument."""
from __future__ import annotations

import math
from numbers import Integral, Real

from .errors import InputError


def balance(value, rocket, field: str = "cg", fore: float = 0.1) -> float:
    """A measured balance point (m from the nose tip) as ``--cg`` takes one of ``rocket``: a point inside it, aft of
    ``fore`` of its length (0.5 m on a 0.27 m rocket was judged unstable at −11.5 cal), in --cg's words."""
    from .typed_lengths import balance_point
    value = real(value, field, "a length in metres from the nose tip")
    if not math.isfinite(value):
        raise InputError("", field, f"must be a finite number (got {value!r})")
    try:
        return balance_point(f"{float(value)!r} m", field, rocket, fore)
    except InputError as exc:   # (its hint names a unit: the API's lengths are metres)
        said = exc.message + (" (the API takes metres)" if "did you mean" in exc.message else "")
        raise InputError("", field, said) from None


def unit_warning(message: str) -> None:
    """``message`` as a ``UnitWarning`` at the caller's own line, the first outside windtunnel (Python's default filter
    then shows it once there, not once a loop)."""
    import os
    import sys
    import warnings
    from .errors import UnitWarning
    here, frame, level = os.path.dirname(os.path.abspath(__file__)), sys._getframe(1), 2
    while frame is not None and os.path.abspath(frame.f_code.co_filename).startswith(here + os.sep):
        frame, level = frame.f_back, level + 1
    warnings.warn(message, UnitWarning, stacklevel=level)


def site_kelvin(value, field: str) -> float:
    """``Atmosphere.at_site``'s ground temperature in K: a number in kelvin, as it takes one, if it is a launch day's
    (a bare 30 was flown as 30 K, air 10 times as dense); one that is not refused naming the readings that are (30 is
    30 °C or 30 °F), as ``Atmosphere(temperature=…)`` refuses a bare number; a string with its unit read as there."""
    from . import limits
    if isinstance(value, str):
        return ground_temperature(value, field)
    value = real(value, field, 'a temperature in kelvin, or one with its unit ("30 C")')
    site = limits.RANGES["site_temperature"]
    if not math.isfinite(value):
        raise InputError("", field, f"must be a finite number of kelvin (got {value!r})")
    if site.low <= value - 273.15 <= site.high:
        return float(value)
    readings = [f'"{value:g} {u}" ({c:.0f} °C)' for u in ("C", "F")
                if site.low <= (c := limits.TEMPERATURE_UNITS[u.lower()](value)) <= site.high]
    said = f"; give {' or '.join(readings)}" if readings else ""
    raise InputError("", field, f"{value:g} K is {value - 273.15:.0f} °C, no launch day's ({site.low:g} to "
                                f"{site.high:g} °C){said}")


def real(value, field: str, what: str = "a number in SI units"):
    """``value`` if it is a number; a string is refused, not read (a bare number on the command line is in the
    design's unit, here it is SI: "2" is no rail length), as a bool is."""
    if isinstance(value, bool) or not isinstance(value, Real):
        raise InputError("", field, f"expected {what}, got {value!r}"[:200])
    return value


def option(name: str, value, field: str):
    """``value`` as the option ``name`` takes it, by its rule: one of its choices (``option_rules.CHOICES``), a number
    in its span (``option_rules.SPANS``: the range, whole numbers for a count), else a quantity in ``limits.RANGES``
    (``mach``, as --mach holds it); else an ``InputError`` naming ``field``. One rule for a command and its
    function."""
    from .option_rules import CHOICES, SPANS, choice
    if name in CHOICES:
        return choice(name, value, field)
    if name in SPANS:
        return SPANS[name].check(value, field)
    from . import limits
    return limits.check(name, real(value, field, f"a number ({limits.RANGES[name].what})"), "", field)


def ground_temperature(value, field: str, offset: float = 0.0) -> float:
    """A launch site's ground temperature in K from ``value`` written with its unit ("30 C", "86 F", "303 K"), as
    --temperature reads it (``limits.temperature_c``); a bare number is refused naming the readings that are a
    launch day's (30 is 30 °C or 30 °F, never the 30 K SI would read), as is one beside a ``temperature_offset``."""
    from . import limits
    if offset != 0.0:
        raise InputError("", field, "give the temperature or the temperature_offset, not both")
    if isinstance(value, bool) or not isinstance(value, (str, Real)):
        raise InputError("", field, f"expected a temperature with its unit, such as \"30 C\", got {value!r}"[:200])
    from .units import UnitError, split
    try:
        number, unit = (value, "") if isinstance(value, Real) else split(value, "")
    except UnitError:
        number, unit = None, "?"   # (temperature_c says what it is not)
    if not unit:
        site = limits.RANGES["site_temperature"]
        readings = [f'"{number:g} {u}" ({c:.0f} °C)' for u in ("C", "F", "K")
                    if site.low <= (c := limits.TEMPERATURE_UNITS[u.lower()](number)) <= site.high]
        said = f"give {' or '.join(readings)}" if readings else "no reading of it (°C, °F or K) is a launch day's"
        raise InputError("", field, f"a bare {number:g} has no unit: {said}")
    return limits.temperature_c(value, "", field) + 273.15


def flag(value, field: str) -> bool:
    """A yes / no argument (an option's flag): a bool, not a string ("no" is true)."""
    if not isinstance(value, bool):
        raise InputError("", field, f"expected True or False, got {value!r}"[:200])
    return value


def instance(value, kind, field: str, name: str):
    """``value`` if it is a ``kind`` (``name``: the class as the API names it)."""
    if not isinstance(value, kind):
        raise InputError("", field, f"expected a {name}, got {value!r}"[:200])
    return value


def unknown(options: dict, known, function: str) -> None:
    """Refuse an option ``function`` does not take (a misspelt one was dropped, or failed with a TypeError)."""
    extra = sorted(set(options) - set(known))
    if extra:
        raise InputError("", extra[0], f"is not an option of windtunnel.{function} (it takes {', '.join(known)})")


FLY_OPTIONS = ("drag", "eject", "delay", "dt", "rtol", "launch_cg")   # windtunnel.fly's (flight.trajectory.fly's)
OPTION_RULES = {"dt": "flight_dt"}   # an argument's rule where it is named otherwise (option_rules, limits)


def fly_options(rocket, method, options: dict) -> tuple[str, dict]:
    """(``method``, ``options``) of ``windtunnel.fly`` as ``windtunnel fly`` takes them: --method's and --eject's
    choices, --delay's 0–60 s (a delay of −1 s was flown, ejecting during the burn), --dt's range and only with
    the memo's method, the drag a drag model, ``launch_cg`` as --cg's point inside the rocket."""
    from .flight.drag import ConstantDrag, DragModel
    unknown(options, FLY_OPTIONS, "fly")
    method = option("method", method, "method")
    checked = dict(options)
    for name in ("eject", "delay", "dt"):
        if options.get(name) is not None:
            checked[name] = option(OPTION_RULES.get(name, name), _delay_not_ms(options[name]) if name == "delay"
                                   else options[name], name)
    if "dt" in options and method != "memo":   # as --dt without --method memo: a step no flight takes
        raise InputError("", "dt", f"is the time step of method='memo's fixed-step recipe; the {method} method "
                                   "chooses its own steps: give method='memo', or leave dt out")
    if options.get("rtol") is not None:
        from . import limits
        checked["rtol"] = limits.check("flight_rtol", real(options["rtol"], "rtol"), "", "rtol")
    if options.get("drag") is not None:
        drag = instance(options["drag"], (DragModel, ConstantDrag), "drag", "flight.drag.DragModel or ConstantDrag")
        if isinstance(drag, ConstantDrag):   # as --cd's C_D (NaN was a raw ValueError, an area of 0 flew drag-free)
            from . import limits
            limits.check("drag_coefficient", real(drag.value, "drag.value"), "", "drag.value")
            area = real(drag.reference_area, "drag.reference_area", "an area in m²")
            if not (math.isfinite(area) and area > 0):
                raise InputError("", "drag.reference_area", f"expected an area in m² more than 0 (the rocket's is "
                                                            f"{rocket.reference_area:.4g} m²), got {area!r}")
    if options.get("launch_cg") is not None:   # as analyze's cg
        checked["launch_cg"] = balance(options["launch_cg"], rocket, "launch_cg")
    return method, checked


def _delay_not_ms(value):
    """``value``, unless it is a delay written in milliseconds (5000 for 5 s): refused as ``fly --delay 5000`` is
    (limits.bare_ms_meant), with the seconds to give, where the range alone ("not in the range 0.0<=x<=60.0") hid
    the slip."""
    from . import limits
    if isinstance(value, Real) and not isinstance(value, bool) and math.isfinite(value):
        low, high = limits.RANGES["delay"].bounds
        if limits.bare_ms_meant(float(value), low, high):
            raise InputError("", "delay", f"{value:g} s is outside {low:g}–{high:g} s; did you mean milliseconds? "
                                          f"delay={value / 1000:g} is {value:g} ms (the API's times are seconds)")
    return value


def motor_specs(motors) -> tuple[str, ...]:
    """``windtunnel.load``'s ``motors`` as --motor's values: a designation ("C6-5", "2=C6-0") or a thrust-curve file
    (a str or a Path), or several of them; else an ``InputError`` naming it (a Path was a TypeError deep inside)."""
    import os
    given = (motors,) if isinstance(motors, (str, os.PathLike)) else motors
    try:
        specs = tuple(given)
    except TypeError:
        specs = None
    if specs is None or any(not isinstance(m, (str, os.PathLike)) for m in specs):
        raise InputError("", "motors", f"expected a motor as --motor takes one (\"C6-5\", \"2=C6-0\", a .eng or .rse "
                                       f"file) or a list of them, got {motors!r}"[:200])
    return tuple(os.fspath(m) for m in specs)


def values_said(values) -> str:
    """Numbers as a list of plain floats ("[0.2, 0.15]"), not numpy's repr."""
    return "[" + ", ".join(f"{float(v):g}" for v in values) + "]"


def thresholds(value):
    """A ``stability.Thresholds`` as --min-margin and --max-margin hold its bands (0–10 and 0–20 cal, the one under
    the other), its ``unstable`` band a number at most its ``stable``."""
    from .stability import Thresholds
    instance(value, Thresholds, "thresholds", "windtunnel.stability.Thresholds")
    stable = option("min_margin", value.stable, "thresholds.stable")
    over = option("max_margin", value.overstable, "thresholds.overstable")
    low = real(value.unstable, "thresholds.unstable")
    if not math.isfinite(low) or low > stable:
        raise InputError("", "thresholds.unstable", f"must be a finite number of calibers at most "
                                                    f"thresholds.stable ({low:g} > {stable:g})")
    if over <= stable:
        raise InputError("", "thresholds.overstable", f"must be larger than thresholds.stable ({over:g} ≤ "
                                                      f"{stable:g})")
    return value


def coefficients(value):
    """A pivot's ``aero.alpha.Coefficients`` as --cdc, --eta, --fin-cn90 and --roll hold them (roll in radians)."""
    from .aero.alpha import Coefficients
    if value is None:
        return None
    instance(value, Coefficients, "coefficients", "windtunnel.aero.alpha.Coefficients")
    for name, rule in (("cdc", "crossflow_cd"), ("eta", "crossflow_eta"), ("fin_cn90", "fin_cn90")):
        if getattr(value, name) is not None:
            option(rule, getattr(value, name), f"coefficients.{name}")
    if value.roll is not None and not math.isfinite(real(value.roll, "coefficients.roll", "radians")):
        raise InputError("", "coefficients.roll", f"must be a finite number of radians (got {value.roll!r})")
    return value


def pivot_grid(rocket, alpha, pivots, displacements, default_angles: int, alpha_deg=None):
    """(``alpha``, ``pivots``, ``displacements``) of ``windtunnel.pivot`` as the pivot command holds --alpha (from 0
    to at most 90°, rising; ``alpha`` in radians, or ``alpha_deg`` in degrees, as a Launch's angle and angle_deg),
    --pivots (2–100,000, or positions inside the rocket, as demo's --pivot), --low and --high (over 0 to 90°:
    degrees, or an angle with its unit, "0.5 deg"), and the map's cells (pivots × angles, ``default_angles`` with no
    grid) to its memory limit."""
    import numpy as np

    from . import limits
    for field, value in (("alpha", alpha), ("alpha_deg", alpha_deg)):
        if isinstance(value, (Real, str)) and not isinstance(value, bool):   # one angle, as analyze takes
            unit = "radians" if field == "alpha" else "degrees"
            raise InputError("", field, f"is pivot's α grid in {unit}, a list rising from 0, not one angle (got "
                                        f"{value!r}): alpha=numpy.radians(range(0, 91, 5)) or alpha_deg=range(0, 91, "
                                        f"5); analyze(alpha=15) takes one angle, in degrees"[:300])
    if alpha_deg is not None:
        if alpha is not None:
            raise InputError("", "alpha_deg", "give the α grid once: alpha in radians or alpha_deg in degrees")
        degrees = _numbers(alpha_deg, "alpha_deg", "angles of attack in degrees")
        alpha = np.radians(degrees)
        from .units import radian_end
        if radian_end(degrees[-1]):   # (its name says degrees: only a grid ending at π/2, π or 2π is asked)
            unit_warning(f"alpha_deg ends at {degrees[-1]:g}°, which reads as radians ({math.degrees(degrees[-1]):.4g}"
                         f"°): for a grid in radians give it as alpha")
        if alpha.size < 2 or alpha[0] != 0 or np.any(np.diff(alpha) <= 0) or alpha[-1] > math.pi / 2 + 1e-12:
            raise InputError("", "alpha_deg", "the α grid rises from 0 (the released state each pivot starts from) "
                                              "to at most 90°, as --alpha 0:STOP:STEP")
    elif alpha is not None:
        alpha = _numbers(alpha, "alpha", "angles of attack in radians")
        limits.check_count("alpha_angles", alpha.size, "", "alpha")
        degrees = np.degrees(alpha)
        # a grid of whole numbers (steps of 57°) or past π/2 is one in degrees: [0, 1, 2, 3] ran silently as 0–172°
        whole = alpha[-1] >= 1 and np.all(alpha == np.round(alpha))
        if alpha.size < 2 or degrees[0] != 0 or np.any(np.diff(degrees) <= 0) or whole or \
                degrees[-1] > limits.RANGES["alpha"].high:   # (one angle was pivot.sweep's raw ValueError)
            said = values_said(alpha[:6]).rstrip("]") + (", …]" if alpha.size > 6 else "]")
            reads = (f"; {said} reads as degrees ({alpha[0]:g}–{alpha[-1]:g}°, as radians {degrees[0]:.4g}–"
                     f"{degrees[-1]:.4g}°): give alpha_deg={said}" if whole or alpha[-1] > math.pi / 2 else "")
            raise InputError("", "alpha", "the α grid rises from 0 (the released state each pivot starts from) to "
                                          f"at most π/2 rad (90°), as --alpha 0:STOP:STEP; alpha is in radians (in "
                                          f"degrees: alpha_deg){reads}")
        _grid_reads_as_degrees(alpha)
    if alpha is not None:
        limits.check_count("alpha_angles", alpha.size, "", "alpha_deg" if alpha_deg is not None else "alpha")
    if isinstance(pivots, Integral) and not isinstance(pivots, bool):
        pivots = option("pivots", pivots, "pivots")
        count = pivots
    else:
        positions = _numbers(pivots, "pivots", "a count or positions in metres from the nose tip")
        limits.check_count("pivot_cells", positions.size, "", "pivots")
        pivots = np.array([balance(x, rocket, f"pivots[{i}]", fore=0.0) for i, x in enumerate(positions)])
        if pivots.size < 2 or np.any(np.diff(pivots) <= 0):   # (pivot.sweep's raw "the pivots must ascend" before)
            raise InputError("", "pivots", f"expected two or more positions rising from the nose tip aft, got "
                                           f"{values_said(positions)}"[:200])
        count = pivots.size
    angles = default_angles if alpha is None else alpha.size
    limits.check_count("pivot_cells", count * angles, "", "pivots × alpha angles")
    if isinstance(displacements, (str, bytes)) or not hasattr(displacements, "__iter__"):
        raise InputError("", "displacements", f"expected angles in degrees, such as (15, 90), got "
                                              f"{displacements!r}"[:200])
    displacements = tuple(release(d, f"displacements[{i}]") for i, d in enumerate(displacements))
    if not displacements:
        raise InputError("", "displacements", "expected at least one angle in degrees, such as (15, 90)")
    return alpha, pivots, displacements


def _grid_reads_as_degrees(alpha) -> None:
    """A ``UnitWarning`` where an α grid in radians (``alpha``, below π/2: one past it is refused) is likelier one in
    degrees: every angle a whole or half degree read so ([0, 0.5, 1, 1.5]: 0–86° in steps of 29°, or 0–1.5° in
    half-degree steps, as a grid in degrees is typed). Grids in radians' own steps (numpy.linspace(0, 1.2, 13), a
    tenth of a radian; numpy.radians(range(0, 91, 5)); numpy.linspace(0, numpy.pi / 2, 16)) are not asked: a pivot
    map over 0–1.2° is rarer than one over 0–69°."""
    import numpy as np
    half_degrees = np.allclose(alpha * 2, np.round(alpha * 2), rtol=0, atol=1e-9)
    if alpha.size < 2 or not half_degrees or not 0 < alpha[-1] <= math.pi / 2:
        return
    said = values_said(alpha[:6]).rstrip("]") + (", …]" if alpha.size > 6 else "]")
    unit_warning(f"alpha {said} is read in radians (0–{math.degrees(alpha[-1]):.4g}°), but reads as degrees too "
                 f"(0–{alpha[-1]:g}° in whole and half degrees): for degrees give alpha_deg={said} (radians meant: "
                 f"filter windtunnel.UnitWarning)")


def attack_angle(value, field: str = "alpha") -> float:
    """``analyze``'s one angle of attack in degrees, as analyze --alpha takes it (0–90°): a bare number of degrees
    (its documented meaning), or a string with its unit ("15 deg", "0.26 rad"). A bare fraction that reads as
    radians (0.26: 14.9°) is read in degrees and said in a ``UnitWarning``, as --alpha 0.26 warns; a grid is pivot's
    (radians), refused naming it."""
    from . import limits
    from .units import UnitError, bare_radians, parse, split
    if isinstance(value, str):
        try:
            degrees = parse(value, "angle", "deg")
            number, unit = split(value, "")
        except UnitError as exc:
            raise InputError("", field, str(exc)) from None
        if not unit:
            raise InputError("", field, f"{value!r} has no unit: give a number of degrees, or its unit "
                                        f"(\"{number:g} deg\" or \"{number:g} rad\")")
        return limits.check("alpha", degrees, "", field)
    if not isinstance(value, (Real, bool)) and hasattr(value, "__len__"):
        raise InputError("", field, f"is one angle of attack, in degrees (or \"0.26 rad\"), got {value!r}"[:160]
                         + ": a grid of them is windtunnel.pivot's alpha (radians) or alpha_deg (degrees)")
    value = limits.check("alpha", real(value, field, 'an angle of attack in degrees, or one with its unit '
                                                      '("0.26 rad")'), "", field)
    if bare_radians(value, math.pi / 2):   # as analyze --alpha 0.26 says it
        unit_warning(f"alpha={value:g} is read in degrees, as analyze --alpha reads it, but reads as radians too "
                     f"({value:g} rad = {math.degrees(value):.4g}°): for that give alpha=\"{value:g} rad\" (or "
                     f"{math.degrees(value):.3g}), or alpha=\"{value:g} deg\" to keep it")
    return value


def release(value, field: str) -> float:
    """A release angle in degrees as pivot's --low and --high and demo's --from take one (over 0 to 90°): a number of
    degrees, or a string with its unit ("0.5 deg", "0.26 rad"). A bare fraction up to π/2 reads as radians
    (``units.bare_radians``), where --low only warns: refused naming both readings (the API has no stderr)."""
    from .units import bare_radians
    if isinstance(value, str):
        from .units import UnitError, parse, split
        try:
            number, unit = split(value, "")
            degrees = parse(value, "angle", "deg")
        except UnitError as exc:
            raise InputError("", field, str(exc)) from None
        if not unit:
            raise InputError("", field, f"{value!r} has no unit: give a number of degrees, or its unit "
                                        f"(\"{number:g} deg\")")
        value = degrees
    else:
        value = real(value, field, "an angle in degrees, or one with its unit (\"0.5 deg\")")
        if bare_radians(value, math.pi / 2):
            raise InputError("", field, f"{value:g} reads as radians ({value:g} rad = {math.degrees(value):.4g}°; "
                                        f"a release by a fraction of a degree or two is rare), but a release angle "
                                        f"is in degrees: give {math.degrees(value):.3g} for {value:g} rad, or "
                                        f"\"{value:g} deg\" for {value:g}°")
    return option("release", value, field)


def pivot_readings(exp, pivots):
    """``exp`` if each of its readings is found on the ``pivots`` given (positions; a count spans the rocket), else an
    InputError naming them: a reading is where the moment at its displacement changes sign between two pivots, and
    pivots=[0.15, 0.2], both ahead of the Alpha's 215 mm CP, gave low_alpha.cp NaN with no word."""
    import numpy as np
    if isinstance(pivots, Integral):
        return exp
    for i, r in enumerate(exp.readings):
        if math.isnan(r.cp):
            where = "ahead of" if r.model_cp > pivots[-1] else "behind" if r.model_cp < pivots[0] else "around"
            raise InputError("", "pivots", f"{values_said(pivots)} m are all {where} the model's CP at the "
                             f"displacements[{i}] {np.degrees(r.displacement):g}° ({r.model_cp:.4g} m from the nose "
                             "tip): its reading is where the moment changes sign between two pivots, and none "
                             "does; give positions on both sides of it (or a count, spread nose to tail)")
    return exp


def _numbers(values, field: str, what: str):
    """``values`` as a non-empty 1-D array of finite numbers (no strings), else an InputError naming ``field``."""
    import numpy as np
    if isinstance(values, (str, bytes)):
        raise InputError("", field, f"expected {what}, got {values!r}"[:200])
    try:
        given = np.asarray(values, dtype=object).ravel()
    except (TypeError, ValueError):
        given = None
    if given is None or any(isinstance(v, bool) or not isinstance(v, Real) for v in given):   # ("15" read as 15)
        raise InputError("", field, f"expected {what}, got {values!r}"[:200])
    array = np.asarray(values, dtype=float)
    if array.ndim != 1 or array.size == 0 or not np.all(np.isfinite(array)):
        raise InputError("", field, f"expected {what}: a list of finite numbers, got {values!r}"[:200])
    return array


def analyze_options(mach, min_margin, max_margin, wind_limit) -> dict:
    """``studies.assess.Conditions``' fields of ``assess``'s options, each as analyze's --mach, --min-margin,
    --max-margin and --wind-limit (m/s) hold it (its range, the required margin under the overstable one)."""
    from .api_launch import number
    out = {"mach": option("mach", mach, "mach"),
           "min_margin": option("min_margin", min_margin, "min_margin"),
           "max_margin": option("max_margin", max_margin, "max_margin")}
    if out["max_margin"] <= out["min_margin"]:
        raise InputError("", "max_margin", f"must be larger than min_margin ({out['max_margin']:g} ≤ "
                                           f"{out['min_margin']:g})")
    if wind_limit is not None:
        out["wind_limit"] = number(wind_limit, "wind_limit", "wind_limit", "a speed in m/s")
    return out
