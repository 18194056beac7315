"""The plausible range of every number that comes from outside, stated once.

Inputs (design files, meshes, .ork, motor files, command-line options) check each value against its
``Range`` here before any analysis sees it, so the analyses may assume finite, physical SI numbers.
Add a range here rather than a literal bound in a parser.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from . import units
from .errors import InputError


@dataclass(frozen=True)
class Range:
    """A closed interval in SI units, with the quantity's name for messages."""
    low: float
    high: float
    unit: str = ""        # SI unit of low/high, for the message
    what: str = ""        # what the value is, in words ("a launch rail length")

    @property
    def bounds(self) -> tuple[float, float]:
        """(low, high), for a command-line option's range."""
        return self.low, self.high

    def check(self, value: float, file: str = "", field: str = "") -> float:
        """``value`` as a float if finite and inside the range; otherwise an ``InputError``."""
        try:
            v = float(value)
        except (TypeError, ValueError, OverflowError):
            if isinstance(value, str):
                try:
                    units.refuse_decimal_comma(value)
                except units.UnitError as exc:
                    raise InputError(file, field, str(exc)) from None
            raise InputError(file, field, f"expected a number, got {value!r}") from None
        if not math.isfinite(v):
            raise InputError(file, field, f"must be a finite number (got {value!r})")
        if not self.low <= v <= self.high:
            unit = f" {self.unit}" if self.unit else ""
            # a value just outside said as typed where :g would round it onto the bound ("3 is outside 0–3")
            said = _bound(v) if _bound(v) not in (_bound(self.low), _bound(self.high)) else repr(v)
            raise InputError(file, field, f"{said}{unit} is outside {_bound(self.low)}–{_bound(self.high)}{unit}"
                             + (f" ({self.what})" if self.what else ""))
        return v + 0.0   # (a typed -0 as 0: "Mach -0" was printed)

    def check_in(self, value: float, unit: str, kind: str, file: str = "", field: str = "") -> float:
        """``check`` of ``value`` (SI), said in ``unit`` (of ``kind``) where it is outside: a grams file's mass as
        "1e+30 g", not "1e+27 kg", a unit it never wrote."""
        if unit == self.unit or not math.isfinite(value) or self.low <= value <= self.high:
            return self.check(value, file, field)
        # (a bound converted to another unit to 6 digits: 1000 kg is 1e6 g to the last digit)
        low, high = (_bound(float(f"{units.to(b, unit, kind):.6g}")) for b in (self.low, self.high))
        raise InputError(file, field, f"{units.to(value, unit, kind):g} {unit} is outside {low}–{high} {unit}"
                         + (f" ({self.what})" if self.what else ""))


def _bound(x: float) -> str:
    """A range's bound, or a value outside it, as a message says it: 1,000,000, not :g's 1e+06 (a whole number :g
    writes as a power); one past 15 digits (a slip of an exponent) as :g writes it."""
    said = f"{x:g}"
    return f"{int(x):,}" if "e+" in said and x == int(x) and abs(x) < 1e15 else said


# name → range. Keep the table sorted by name. The bounds are generous (a model rocket to a large amateur
# rocket; the largest rocket ever flown is 120 m long and 5,000 t): outside them a value is a slip (a unit,
# a sign, an exponent), never a design.
RANGES: dict[str, Range] = {
    "alpha": Range(0.0, 90.0, "°", "an angle of attack"),
    "burn_time": Range(1e-3, 100.0, "s", "a motor's thrust curve; the longest model motors burn ~20 s"),
    "cant": Range(-30.0, 30.0, "°", "a fin cant angle"),
    # The high-α model's coefficients (aero/alpha.py): 0 leaves a term out; 12 for 1.2 is a slip. A cylinder's
    # crossflow C_D is 1.2 subcritical, up to ~2 in transonic crossflow (Jorgensen 1977 fig. 4); η, a finite
    # cylinder's share of the infinite one's, is below 1 (fig. 3); a flat plate's C_N at 90° is 1.17 square to 2.0
    # infinitely long (Hoerner 1965).
    "crossflow_cd": Range(0.0, 2.5, "", "a body's crossflow drag coefficient (1.2 for a cylinder)"),
    "crossflow_eta": Range(0.0, 1.0, "", "the crossflow factor η (a finite cylinder's share of the infinite one's)"),
    "delay": Range(0.0, 60.0, "s", "an ejection delay"),
    "deploy_delay": Range(0.0, 60.0, "s", "a recovery device's delay from its deployment event to its opening"),
    "density": Range(0.1, 25_000.0, "kg/m³", "a material; osmium is 22,590 kg/m³"),
    # An .ork's bulk material (a surface's kg/m², a line's kg/m are other units); g/cm³ written as kg/m³ is under 25.
    "bulk_density": Range(5.0, 25_000.0, "kg/m³", "a bulk material; the lightest foams are 15–40 kg/m³"),
    # From 30 m (100 ft): lower, a main has not the height to open and slow the rocket (Knacke, Parachute
    # Recovery Systems Design Manual, 1992: a flat canopy fills in t ≈ 8 D0/V, 0.7 s and 15 m for a 1.8 m main
    # falling at 20 m/s, before it slows to its sink rate); "500" in an inch file (12.7 m) was meant in feet.
    "deploy_altitude": Range(30.0, 20_000.0, "m", "a main parachute's deployment altitude above the site"),
    # What a model rocket measures, each unit's reading of a mesh drawn in no declared unit tested on it
    # (inputs/mesh/scale.py): its airframe from a 6 mm MicroMaxx motor's tube to a 12 in (305 mm) one, ...
    "airframe_diameter": Range(0.006, 0.31, "m", "a model rocket's body diameter"),
    # ... its mass over the volume its mesh encloses, from a foam-light airframe drawn solid to steel (7,900);
    # 800× apart, so a mm and a cm reading (1000× in volume) never both fit a given mass ...
    "mesh_density": Range(10.0, 8000.0, "kg/m³", "a rocket's mass over the volume its mesh encloses"),
    "diameter": Range(1e-4, 20.0, "m", "a rocket part's diameter"),
    # what an .ork's airframe may be read as at all: the widest built (a 1:10 Saturn V) are about 1 m across
    "airframe_width": Range(0.006, 2.0, "m", "a rocket's airframe, the widest built about 1 m"),
    "dispersion_angle_sigma": Range(0.0, 15.0, "°", "a dispersion's 1σ of the rail angle"),
    "dispersion_bearing_sigma": Range(0.0, 180.0, "°", "a dispersion's 1σ of the wind direction"),
    "dispersion_cg_shift": Range(-0.5, 0.5, "m", "a shift of the CG"),
    "dispersion_cg_sigma": Range(0.0, 0.1, "m", "a dispersion's 1σ of the CG"),
    "dispersion_fraction": Range(0.0, 30.0, "%", "a dispersion's relative 1σ"),   # checked in percent, as typed
    "dispersion_samples": Range(1, 1_000_000, "", "flights in one dispersion (-n)"),
    "dispersion_wind_sigma": Range(0.0, 15.0, "m/s", "a dispersion's 1σ of the wind speed"),
    "drag_coefficient": Range(0.01, 5.0, "", "a drag coefficient"),
    # An .ork's <overridecd>: 0 is a real instruction (OpenRocket's "base drag hack" makes a part dragless).
    "drag_override": Range(0.0, 5.0, "", "a drag coefficient typed in for a component"),
    "fin_cn90": Range(0.0, 2.5, "", "a flat plate's normal-force coefficient at 90° (1.2 to 2)"),
    "fin_count": Range(1, 24, "", "the fins of one set"),
    # From the thinnest fin stock sold (1/50 in G10, a single 0.4–0.5 mm printed wall) to a big rocket's 1 in.
    "fin_thickness": Range(0.0005, 0.025, "m", "a model rocket fin's thickness"),
    # The flight integrator's relative tolerance (windtunnel.fly's rtol; the commands fly 1e-7): from scipy's own
    # default 1e-3 to 1e-10, beyond which the steps cost time, not accuracy (a curve's thrust has 3-4 digits)
    "flight_rtol": Range(1e-10, 1e-3, "", "a flight's relative tolerance"),
    "inertia": Range(0.0, 1e5, "kg·m²", "a part's pitch moment of inertia"),
    "length": Range(1e-5, 150.0, "m", "a rocket part's length or position"),
    "mach": Range(0.0, 3.0, "", "the range the aerodynamics and drag methods cover"),
    "mass": Range(1e-7, 1000.0, "kg", "a rocket part's mass"),
    "motor_diameter": Range(1e-3, 1.0, "m", "a motor's diameter"),
    "motor_density": Range(100.0, 8000.0, "kg/m³", "a motor's mass over the cylinder it fills (steel: 7,900)"),
    "motor_length": Range(1e-3, 10.0, "m", "a motor's length"),
    "motor_mass": Range(1e-5, 5000.0, "kg", "a motor's mass"),
    # A whole motor's total impulse per weight; the best amateur propellants give 250–265 s alone. The bundled 2,662
    # published curves give 8.3–160 s (Estes 1/2A6 the least): a quarter of the least, as for the density's.
    "motor_specific_impulse": Range(2.0, 300.0, "s", "a motor's total impulse over its weight"),
    "pod_count": Range(1, 16, "", "pods in one pod set"),
    "rail_angle": Range(0.0, 60.0, "°", "a launch rail's tilt from the vertical"),
    "rail_bearing": Range(0.0, 360.0, "°", "a bearing, the way a launch rail leans, clockwise from north"),
    "rail_length": Range(0.3, 10.0, "m", "a launch rail or rod"),
    "roll": Range(-360.0, 360.0, "°", "a fin roll angle"),
    "rocket_length": Range(0.05, 20.0, "m", "a model rocket's length"),
    # A design file without a units table is read in metres; a rocket outside this is read in the wrong unit.
    "rocket_length_in_metres": Range(0.05, 10.0, "m", "a model rocket's length"),
    "site_altitude": Range(-500.0, 6000.0, "m", "a launch site's altitude"),
    # OpenRocket's extended ISA gives the pressure at the launch site: a 6000 m site's standard day is 472 hPa
    "site_pressure": Range(40000.0, 150000.0, "Pa", "the air's pressure at a launch site"),
    "site_temperature": Range(-60.0, 60.0, "°C", "a launch site's ground temperature"),
    "stage_delay": Range(0.0, 60.0, "s", "a staging delay (separation or ignition after its event)"),
    "study_timeout": Range(0.1, 3600.0, "s", "a wait for a Dask scheduler"),
    "study_variants": Range(1, 1_000_000, "", "variants in one sweep: the product of the --vary counts"),
    "study_workers": Range(1, 4096, "", "worker processes"),
    "thrust": Range(0.0, 1e7, "N", "a motor's thrust"),
    "tube_fin_count": Range(1, 32, "", "tubes in one tube-fin set"),
    "turbulence": Range(0.0, 0.5, "", "a turbulence intensity σ/U"),
    # ... the sheet its fins are cut from: one printed wall to 1/2 in plywood (the thickest stock sold for fins;
    # fin_thickness above allows a rare 1 in). One wall line from a 0.4 mm nozzle (a fin drawn one perimeter
    # thick, or vase mode's, the commonest thin printed fin) is 0.35 mm wide as Cura prints it (Ultimaker's
    # "Wall settings" page: "three walls of 0,35mm"), 0.42-0.48 mm as most slicers do (M. Harrison, "Demystifying
    # thin walls", 2018): the floor is 0.35 mm. At 0.5 mm (1/50 in G10) a 0.4 mm fin ruled millimetres out and
    # a 270 mm rocket was read as 2.7 m in cm; a 3 mm fin read as 0.3 mm stays ruled out ...
    # demo's airstream (--speed): a fan's breeze to a fast wind tunnel's; slower the pivot's swing outlasts any
    # animation (the lower bound keeps it from hanging: tests/test_hostile_input.py)
    "tunnel_speed": Range(0.1, 100.0, "m/s", "a demo wind tunnel's airspeed"),
    "usual_fin_thickness": Range(0.00035, 0.0127, "m", "a model rocket fin's usual thickness"),
    # A printed wall (--wall): from one line of the finest nozzle sold (0.15 mm, E3D's V6 range 0.15-0.80 mm; the
    # finest Prusa sells is 0.25 mm), under half of it allowed, to 20 mm (25 lines of a 0.8 mm nozzle: a part that
    # thick is solid, --infill 100). 0.0008 read as mm (0.8 µm, metres meant) weighed the print 0.0 g.
    "print_wall": Range(0.0001, 0.02, "m", "a 3D print's wall"),
    # ... and its length: a 5 cm micro rocket to a 3 m high-power one.
    "usual_rocket_length": Range(0.05, 3.0, "m", "a model rocket's usual length"),
    "wind_from": Range(0.0, 360.0, "°", "a wind's bearing, where it blows from, clockwise from north"),
    "wind_height": Range(1.0, 100.0, "m", "the height a wind speed is measured at"),
    # A limit is a wind some day is within: below 0.5 m/s, Beaufort force 0 ("calm"), none is (0 allowed no wind at
    # all and read "envelope pass 9.4 m/s ≥ 0.0 m/s wind")
    "wind_limit": Range(0.5, 30.0, "m/s", "a launch wind limit: a calm day's wind is up to 0.5 m/s"),
    "wind_speed": Range(0.0, 30.0, "m/s", "a wind to launch in (model rockets fly below about 9 m/s)"),
}

# The most of each countable thing an input may ask for: each keeps the memory the analysis needs well
# below 1 GB (the pivot map is pivots × angles doubles, times a few working copies).
COUNTS: dict[str, tuple[int, str]] = {
    "alpha_angles": (20_000, "angles of attack"),                   # in a pivot sweep
    "components": (1_000, "items"),                                 # components, mass items, lugs, points
    "fin_sets": (20, "fin sets"),                                   # real rockets: 1–4; each ~1.4 MB, 35 ms
    "instances": (1_000, "copies"),                                 # of one .ork part (rings, lugs, buttons)
    "nesting": (100, "levels"),                                     # .ork components in components (real: < 10)
    "pivot_cells": (2_000_000, "pivots × angles"),                  # the pivot map (2·10⁶: about 3 s)
    "thrust_points": (100_000, "thrust points"),                    # of one thrust curve
}
MAX_TEXT = 200     # characters of a name or material (a 2 MB name would make a 70-page report)


HOTTEST_AIR = 50.0   # °C: a bare number above it is no launch day's (the hottest air recorded: 56.7 °C, Death Valley)
# °C: a bare number above it and up to HOTTEST_AIR is a launch day in either scale (33–50 °C a hot day, 33–50 °F one
# above freezing, 1–10 °C): its unit is asked for, as a bare --wind above the safety code's limit is. Below it the
# °F reading is a freezing day, the °C one an everyday launch's: read as °C.
AMBIGUOUS_AIR = 32.0
TEMPERATURE_UNITS = {"c": lambda t: t, "°c": lambda t: t, "f": lambda t: (t - 32.0) * 5.0 / 9.0,
                      "°f": lambda t: (t - 32.0) * 5.0 / 9.0, "k": lambda t: t - 273.15}
# The same scales as people also write them ("30 degC", "86 fahrenheit"; º, U+00BA, for ° on Spanish keyboards)
TEMPERATURE_UNITS.update({f"{pre}{scale}": TEMPERATURE_UNITS[scale[-1]] for scale in ("c", "f") for pre in
                          ("º", "deg", "deg ", "° ", "º ")})
TEMPERATURE_UNITS.update({"celsius": TEMPERATURE_UNITS["c"], "fahrenheit": TEMPERATURE_UNITS["f"],
                          "kelvin": TEMPERATURE_UNITS["k"]})


def temperature_c(raw, file: str = "", field: str = "", length_unit: str | None = None) -> float:
    """A site temperature as typed ("30", "30 C", "86 F", "303 K"; bare: °C) in °C, within ``site_temperature``. A
    bare number hotter than any launch day is a °F or a K without its unit ("--temperature 59", a standard US day;
    300, a warm one in K): refused, naming the readings, rather than flown in air 44 °C hotter; one a launch day in
    both °C and °F (AMBIGUOUS_AIR: 45 is 45 °C or 7 °C) is refused asking for its unit. In a design measured in
    inches or feet (``length_unit``) any bare number is asked for its unit, as a bare wind is there
    (``bare_wind_refused``): its flyer most likely means °F (25 flew 25 °C where 25 °F is −4 °C)."""
    try:
        value, unit = units.split(raw, "")
    except units.UnitError:
        raise InputError(file, field, f"{raw!r} is not a temperature (such as \"30 C\" or \"86 F\")") from None
    if unit and unit.lower() not in TEMPERATURE_UNITS:
        raise InputError(file, field, f"unknown temperature unit {unit!r} in {str(raw)!r} (C, F or K)")
    refused = None if unit else bare_temperature_refused(value, length_unit)
    if refused:
        raise InputError(file, field, refused)
    return RANGES["site_temperature"].check(TEMPERATURE_UNITS[unit.lower() or "c"](value), file, field)


def bare_temperature_refused(value: float, length_unit: str | None = None) -> str | None:
    """Why a bare temperature ``value`` is asked for its unit (``temperature_c``'s rules), else None: any in an
    inch or foot design; one hotter than any launch day in °C; one a launch day in both °C and °F."""
    f_as_c, k_as_c = TEMPERATURE_UNITS["f"](value), TEMPERATURE_UNITS["k"](value)
    if length_unit in IMPERIAL and math.isfinite(value):
        measured = "inches" if length_unit == "in" else "feet"
        return (f"a bare {value:g} reads as {value:g} °C, but the design measures in {measured}, where a temperature "
                f"is most likely in °F ({value:g} °F is {f_as_c:.0f} °C): give its unit (\"{value:g} F\" or "
                f"\"{value:g} C\")")
    if value > HOTTEST_AIR:   # the readings that are a launch day's first: 300 is 300 K, 27 °C
        site = RANGES["site_temperature"]
        said = sorted([(f_as_c, "F")] + [(k_as_c, "K")] * (site.low <= k_as_c <= site.high),
                      key=lambda r: not site.low <= r[0] <= site.high)
        readings = ", ".join(f'"{value:g} {u}" is {c:.0f} °C' for c, u in said)
        return (f"{value:g} has no unit: {value:g} °C is hotter than any launch day; give its unit ({readings}, "
                f"\"{value:g} C\")")
    if value > AMBIGUOUS_AIR:   # 45: a desert's hottest day in °C, a cool one in °F (7 °C)
        return (f"{value:g} has no unit: {value:g} °C is a very hot day, and {value:g} °F a cool one "
                f"({f_as_c:.0f} °C); give its unit (\"{value:g} C\" or \"{value:g} F\")")
    return None


def check_density(value: float, file: str = "", field: str = "", written: str = "density = {}") -> float:
    """A material's density in kg/m³ within ``bulk_density``; one under any solid's is a g/cm³ written bare (0.68 for
    cardboard, 1.24 for PLA: a part lighter than air), said so with ``written`` (its field, the number in kg/m³)."""
    if 0 < value < RANGES["bulk_density"].low:
        raise InputError(file, field, f"{value:g} kg/m³ is lighter than any solid (foams are 15–40 kg/m³): "
                                      f"densities are in kg/m³, and {value:g} g/cm³ is "
                                      f"{written.format(f'{value * 1000:g}')}")
    return RANGES["bulk_density"].check(value, file, field)


FOAM_LIGHTEST = 15.0   # kg/m³: the lightest foam a rocket part is cut from (expanded polystyrene: 15–40 kg/m³)
LB_FT3 = units.DENSITY["lb/ft3"]   # kg/m³ in 1 lb/ft³, 16.018


def light_density(value: float, written: str = "density = {}") -> str | None:
    """The words of a density (kg/m³) within ``bulk_density`` but lighter than any foam (``check_density`` lets it
    through: a foam's 15 is near): most likely lb/ft³ written bare (10 for 160 kg/m³, a balsa's), said so with
    ``written`` (its field, the number in kg/m³). None: as light as a foam or heavier."""
    if not 0 < value < FOAM_LIGHTEST:
        return None
    return (f"{value:g} kg/m³ is lighter than any foam (the lightest are {FOAM_LIGHTEST:g}–40 kg/m³): densities are "
            f"in kg/m³, and {value:g} lb/ft³ is {written.format(f'{value * LB_FT3:.4g}')}")


MPH = 0.44704                       # m/s: 1 mph, exactly (1609.344 m / 3600 s)
SAFETY_CODE_WIND = 20 * MPH         # m/s: 20 mph, 8.94 m/s, the launch limit of NFPA 1122 and the NAR safety code


def radian_tilt_note(bare, where: str) -> str | None:
    """The warning on a launcher's tilt typed as a bare number (``bare``; None: it had a unit) between 0 and 1, read
    in degrees: no launcher is set to a fraction of a degree (less than a rail's own plumb error), while such a
    number is a tilt of up to 57° in radians (0.17 rad = 9.7°; Launch.angle is in radians). 1, 2.5 and up are said
    nothing. None: no such number."""
    if bare is None or not 0 < bare < 1:
        return None
    deg = math.degrees(bare)
    return (f"{where} {bare:g} is flown as {bare:g}° from the vertical, though a bare tilt between 0 and 1 reads "
            f"as radians (no launcher is set to a fraction of a degree): {bare:g} rad = {deg:.1f}°; write "
            f"\"{deg:.3g} deg\" if that is meant, or \"{bare:g} deg\" to keep it")


def check_bare_wind(raw, speed: float, file: str = "", field: str = "", length_unit: str | None = None) -> float:
    """A wind ``speed`` (m/s) read from ``raw`` as typed: refused where a number without its unit is
    ``bare_wind_refused``, rather than flown in m/s."""
    from . import units
    bare = not isinstance(raw, str) or not units.split(raw, "")[1]
    refused = bare_wind_refused(speed, length_unit) if bare else None
    if refused:
        raise InputError(file, field, refused)
    return speed


def bare_wind_refused(speed: float, length_unit: str | None = None) -> str | None:
    """Why a bare wind ``speed`` (read in m/s) is asked for its unit, else None. Above the safety code's 20 mph it
    is more likely mph or km/h whose unit was left out (``--wind 20``), rather than 20 m/s. In a design measured in
    inches or feet (``length_unit``) a bare wind other than 0 is asked whatever its size, as a bare site altitude is
    there: its flyer most likely means mph (``wind = 8`` flew 8 m/s, 18 mph, without a word)."""
    n = f"{speed:g}"
    if speed != 0 and length_unit in IMPERIAL:
        measured = "inches" if length_unit == "in" else "feet"
        return (f"a bare {n} reads as {n} m/s ({speed / MPH:.3g} mph), but the design measures in {measured}, "
                f"where a wind is most likely in mph: give its unit (\"{n} mph\" or \"{n} m/s\")")
    if speed > SAFETY_CODE_WIND:
        return (f"{n} has no unit: {n} m/s would be above the safety code's 20 mph (8.9 m/s) launch limit; give "
                f"its unit (\"{n} mph\", \"{n} km/h\", \"{n} m/s\")")
    return None


def bare_ms_meant(bare: float, low: float, high: float) -> str | None:
    """'did you mean "5000 ms" (5 s)?' for a time written bare (in seconds) outside ``low``–``high`` s whose reading
    in milliseconds is a whole second or more inside it, else None (a bare 70 is no 0.07 s delay): one rule for a
    design's ``delay = 5000`` and ``--delay 5000``."""
    ms = abs(bare) * units.TIME["ms"]
    if abs(bare) == 0 or low <= abs(bare) <= high or ms < 1 or not low <= ms <= high:
        return None
    return f'did you mean "{bare:g} ms" ({bare * units.TIME["ms"]:g} s)?'


# The readings a bare or mistyped length could have been meant in, for "did you mean" hints; a height above the
# ground is measured in metres or feet (200 in a mm file is no "200 in" wind height: it is 200 ft, if anything)
READINGS = ("mm", "cm", "m", "in", "ft")
HEIGHTS = ("m", "ft")
IMPERIAL = ("in", "ft")   # a design's family of units: a height in one of inches is in feet first
READINGS_OF = {"wind_height": HEIGHTS}


def bare_site_refused(number: float, length_unit: str, whose: str = "the design's length unit") -> str | None:
    """Why a bare site altitude (``--site-altitude`` or ``[launch] site_altitude``) is refused in a design of
    ``length_unit``, else None: it is read only in a file of metres or feet (1190 in a mm file would be 1.19 m, a
    plausible site; in a metre default 5280 meant in feet is a 5 km site), and a bare 0 is sea level in any unit.
    ``whose``: what that unit is (an .ork's is the mm its bare lengths are read in here, not its file's)."""
    if length_unit in HEIGHTS or number == 0 or not math.isfinite(number):   # (nan: refused as no length)
        return None
    return f'a bare {number:g} reads as {number:g} {length_unit}, {whose}: give the unit, ' \
           f'"{number:g} m" or "{number:g} ft"'


def bare_height_asked(number: float, length_unit: str, plausible: Range) -> str | None:
    """Why a bare height above the ground (``--wind-height``, ``[launch] wind_height``) that is ``plausible`` as
    ``number`` ``length_unit`` is still asked about, else None: a height is given in metres or feet (the rule a bare
    300 in a mm file met out of range, 300 mm, holds in it too: a bare 1000 there flew 1 m), so in a file of mm, cm
    or inches its unit is asked for, the metre and foot readings that fit named first, the design's own last. One
    outside ``plausible`` is left to ``implausible_length``."""
    from . import units

    metres = number * units.LENGTH[length_unit]
    if length_unit in HEIGHTS or not plausible.low <= metres <= plausible.high:
        return None
    fits = sorted((u for u in HEIGHTS if plausible.low <= number * units.LENGTH[u] <= plausible.high),
                  key=lambda u: (u == "ft") != (length_unit in IMPERIAL))
    # none fits in metres or feet (a bare 1000 in a mm file): the design's own reading said in metres too
    said = " or ".join(([f'"{number:g} {u}"' for u in fits] or [f'"{metres:.3g} m"']) + [f'"{number:g} {length_unit}"'])
    return (f"a bare {number:g} reads as {number:g} {length_unit} ({metres:.3g} m), the design's length unit, but "
            f"{plausible.what} is given in metres or feet: give its unit, {said}")


def fitting_unit(number: float, low: float, high: float, exclude: str = "", readings=READINGS,
                 prefer: float | None = None) -> str | None:
    """The length unit among ``readings`` in which ``number`` falls inside [low, high] m, nearest ``prefer``
    (default: the geometric middle of the range, the arithmetic one when ``low`` ≤ 0); None if none fits."""
    from . import units

    fits = [u for u in readings if u != exclude and low <= number * units.LENGTH[u] <= high]
    if not fits:
        return None
    if prefer is None:
        prefer = math.sqrt(low * high) if low > 0 else 0.5 * (low + high)
    if prefer > 0 and number > 0:
        return min(fits, key=lambda u: abs(math.log(number * units.LENGTH[u] / prefer)))
    return min(fits, key=lambda u: abs(number * units.LENGTH[u] - prefer))


def reading_near(number: float, target: float, exclude: str) -> str | None:
    """The length unit (mm, cm, m or in) other than ``exclude`` in which ``number`` is within 20–25 % of
    ``target`` m (a part's size typed in another unit than its neighbour's: 0.945 beside 24 mm reads 0.945 in);
    None if none is."""
    return fitting_unit(number, 0.8 * target, 1.25 * target, exclude=exclude, readings=("mm", "cm", "m", "in"))


def implausible_length(number: float, unit: str, plausible: Range, readings=READINGS,
                       prefer: float | None = None, first: str | None = None) -> str:
    """What is wrong with ``number`` ``unit`` outside ``plausible`` (a length range, m), naming the reading among
    ``readings`` that fits (\"36 mm is not a launch rail or rod (300–10000 mm); did you mean "36 in"?\").
    ``first``: name every reading that fits, that unit first, the others nearest ``prefer`` first (a rail's)."""
    alt = fitting_unit(number, plausible.low, plausible.high, unit, readings, prefer)
    # a height's range in the unit heights are measured in (1–100 m, not "1000–1e+05 mm"), a length's in its own
    shown = "m" if readings == HEIGHTS and unit not in HEIGHTS else unit
    span = f"{_plain(units.to(plausible.low, shown), up=True)}–{_plain(units.to(plausible.high, shown))} {shown}"
    said = [alt] if alt else []
    if readings == HEIGHTS:   # a height is measured in metres or feet alike: each that fits, the design's own first
        said = sorted((u for u in HEIGHTS if u != unit and plausible.low <= number * units.LENGTH[u] <= plausible.high),
                      key=lambda u: (u == "ft") != (unit in IMPERIAL))
    elif first is not None:
        said = []
        while (alt := fitting_unit(number, plausible.low, plausible.high, unit,
                                   [u for u in readings if u not in said], prefer)) is not None:
            said.append(alt)
        said.sort(key=lambda u: u != first)   # (a stable sort: the rest stay nearest first)
    hint = "; did you mean " + " or ".join(f'"{number:g} {u}"' for u in said) + "?" if said else ""
    # a zero is zero in any unit: said in the range's (a bare 0 in a mm design was "0 mm is not the height …")
    written = f"0 {shown}" if number == 0 else f"{number:g} {unit}"
    return f"{written} is not {plausible.what} ({span}){hint}"


IMPERIAL = ("in", "ft")


def _plain(x: float, up: bool = False) -> str:
    """A range's bound ``x`` to 3 significant digits, rounded inward (a low bound ``up``, a high one down), never in
    exponent form (100000, not 1e+05): 1–100 m in ft is "3.29–328 ft", not "3.2808–328.08 ft", and no value said
    inside it is refused."""
    from decimal import ROUND_CEILING, ROUND_FLOOR, Decimal
    d = Decimal(f"{x:.6g}")   # (a conversion's float noise off first: 0.3 m is 300 mm, not 301)
    if d == 0:
        return "0"
    d = d.quantize(Decimal(1).scaleb(d.adjusted() - 2), rounding=ROUND_CEILING if up else ROUND_FLOOR)
    return format(d.normalize(), "f")


def rail_refused(number: float, unit: str, design_unit: str) -> str:
    """``implausible_length`` of a rail length ``number`` ``unit`` outside RANGES["rail_length"], naming every
    reading that is a rail or rod, the one a rail is measured in where the design's ``design_unit`` is first: feet
    in a design of inches or feet, metres in a metric one (a bare 3 in an inch design offered only "3 m", though
    3 ft, 914 mm, is the usual rod; a bare 10 in a mm one only "10 ft", though 10 m is a rail too)."""
    return implausible_length(number, unit, RANGES["rail_length"], first="ft" if design_unit in IMPERIAL else "m")


def rail_readings(number: float) -> str:
    """The readings of a bare rail length that are a launch rail or rod (RANGES["rail_length"]), nearest the
    range's middle first ('"36 in", "36 cm"'); a number no unit makes one gets an example ('"1 m"')."""
    plausible = RANGES["rail_length"]
    fits = [u for u in READINGS if plausible.low <= number * units.LENGTH[u] <= plausible.high]
    middle = math.sqrt(plausible.low * plausible.high)
    fits.sort(key=lambda u: abs(math.log(number * units.LENGTH[u] / middle)))
    return ", ".join(f'"{number:g} {u}"' for u in fits[:2]) or '"1 m", "36 in"'


def rail_under_rocket(number: float, unit: str, rocket_length: float) -> str | None:
    """What is wrong with a bare rail length, ``number`` in the design's ``unit``, under half the rocket's length
    (``rocket_length``, m) where the other measuring system reads it as a longer launch rail or rod (None: no such
    slip). A bare 36 in a cm design is a 0.36 m rail under a 1 m rocket, and 36 in a rod (0.91 m): asked, as a bare
    36 in a mm design is (36 mm is no rail at all), rather than flown from a rail a third the rocket's length. The
    slip is a rod's inches (or a rail's metres) typed bare: a 900 in a mm file is 900 mm, never 900 cm. A rail a
    little shorter than the rocket is usual (a 3 ft rod under a 1 m rocket: a bare 90 in a cm file was asked); one
    under half its length, hardly any guide, is asked."""
    rail, plausible = number * units.LENGTH[unit], RANGES["rail_length"]
    if rail >= 0.5 * rocket_length:
        return None
    other = ("mm", "cm", "m") if unit in IMPERIAL else IMPERIAL
    longer = fitting_unit(number, max(rail, plausible.low), plausible.high, unit, other,
                          prefer=math.sqrt(plausible.low * plausible.high))
    if longer is None:
        return None
    return (f"{number:g} {unit} is shorter than this {units.to(rocket_length, unit):.4g} {unit} rocket; did you mean "
            f"\"{number:g} {longer}\"? (a bare number is in the design's {unit}: \"{number:g} {unit}\" for a rail that "
            "short)")


def check(name: str, value: float, file: str = "", field: str = "") -> float:
    """Check ``value`` against ``RANGES[name]``; see ``Range.check``."""
    return RANGES[name].check(value, file, field)


def check_bearing(name: str, degrees: float, file: str = "", field: str = "") -> float:
    """A bearing within ``RANGES[name]`` (0–360° clockwise from north), as ``check``; a negative one, counted
    anticlockwise, is refused naming the bearing it would be (-45: 315), wherever it is typed: turned round in
    silence in a design file and refused on the command line, one slip read two ways."""
    try:
        return check(name, degrees, file, field) + 0.0   # -0 is 0 (a -0.0 in --json)
    except InputError as exc:
        if -360.0 < degrees < 0.0:
            raise InputError(file, field, f"{exc.message}: for {-degrees:g}° anticlockwise from north give "
                                          f"{degrees % 360.0:g}") from None
        raise


def check_count(name: str, count: int, file: str = "", field: str = "") -> int:
    """``count`` if it is at most ``COUNTS[name]``; otherwise an ``InputError`` saying it is a memory limit."""
    limit, noun = COUNTS[name]
    if count > limit:
        raise InputError(file, field, f"{count:,} {noun} is more than the {limit:,} allowed (a limit that keeps "
                                      "memory and time bounded)")
    return count


def check_text(text: str, file: str = "", field: str = "") -> str:
    """``text`` if it is at most ``MAX_TEXT`` characters long (names, materials)."""
    if len(text) > MAX_TEXT:
        raise InputError(file, field, f"{len(text):,} characters is longer than the {MAX_TEXT} allowed for a name")
    return text
