"""Which unit a mesh is drawn in: as the file declares it, as ``--units`` gives it (questioned when the mesh's
size reads otherwise), or from the body's length and the fins' thickness (said, and called a guess where
inches and centimetres both fit)."""
from __future__ import annotations

import math

from ... import limits, units

# A model rocket is about 0.05–3 m long: the length in the file's units says which unit it was drawn in.
# 50–120 could be a mini rocket in mm or a big one in inches: mm, the CAD default, wins (and it is said).
# Centimetres are taken only where a length reads as both and the fins are implausibly thin in mm.
UNIT_BANDS = (("mm", 50.0, 3000.0), ("in", 4.0, 50.0), ("cm", 5.0, 300.0), ("m", 0.05, 3.0))


def infer_units(extent: float, fin_thickness: float | None = None) -> tuple[str, str]:
    """(unit, how it was decided) from the body's length (and, where lengths allow two readings, the fins'
    thickness) in file units."""
    fitting = [unit for unit, lo, hi in UNIT_BANDS if lo <= extent <= hi]
    if fitting:
        candidates = fitting
        if fin_thickness is not None and fin_thickness > 0:
            plausible = limits.RANGES["fin_thickness"]
            buildable = [u for u in fitting if plausible.low <= fin_thickness * units.LENGTH[u] <= plausible.high]
            if buildable and buildable[0] != fitting[0]:
                return buildable[0], "fin thickness"
            candidates = buildable or fitting
        if len(candidates) > 1 and "mm" not in candidates:
            return fitting[0], "ambiguous"    # inches or centimetres (2.54×): the mesh does not say which
        return fitting[0], "in range"
    # Outside every band: the unit that makes it closest to a 0.1–3 m rocket (in log length).
    def distance(band):
        unit, lo, hi = band
        return min(abs(math.log(extent / lo)), abs(math.log(extent / hi)))
    return min(UNIT_BANDS, key=distance)[0], "out of range"


def choose_unit(extent: float, thick: float | None, given: str | None, declared: str | None,
                warnings: list[str]) -> tuple[str, tuple[str, ...]]:
    """(the unit, the reason it is a guess that matters or ()) for a body ``extent`` long with fins ``thick``
    (file units), ``given`` by --units or ``declared`` by the file; what was decided is said in ``warnings``."""
    guessed = ()
    if given is not None:
        unit = given
        implied = extent * units.LENGTH[unit]
        sized, how = infer_units(extent, thick)
        if not 0.05 <= implied <= 5.0:
            warnings.append(f"with --units {unit} the rocket is {implied:.3g} m long: check the units")
        elif sized != unit and how in ("in range", "fin thickness"):   # its size says another unit clearly
            warnings.append(f"with --units {unit} the rocket is {implied:.3g} m long, but its size reads as "
                            f"{sized} ({extent * units.LENGTH[sized]:.3g} m): check the units")
    elif declared is not None:
        unit = declared
        warnings.append(f"units: {unit}, as the file declares")
    else:
        unit, how = infer_units(extent, thick)
        note = (f"units: assumed {unit} (the body is {extent:.4g} units long, {extent * units.LENGTH[unit]:.3g} m "
                f"in {unit}); give --units if that is wrong")
        if how == "out of range":
            note += " — no unit gives a model rocket's usual 0.05–3 m length"
        elif how == "fin thickness":
            note += (f"; {unit}, not the usual mm, because the fins would be {thick * 1000 * units.LENGTH['mm']:.2g}"
                     f" mm thick in mm but are {thick * units.LENGTH[unit] * 1000:.2g} mm in {unit}")
        others = [f"{u}: {extent * units.LENGTH[u]:.3g} m" for u in ("mm", "cm", "m", "in")
                  if u != unit and 0.05 <= extent * units.LENGTH[u] <= 3.0]
        if others:
            note += f" (other readings: {', '.join(others)})"
        if how == "ambiguous":
            note += "; a guess: neither the length nor the fins tell these readings apart"
            guessed = (f"the units are a guess (the mesh is {extent:.4g} units long, read as {unit}; "
                       f"{', '.join(others)} fit as well), and what is given in real units (--with, --wall) "
                       "weighs against it differently in each: give --units",)
        warnings.append(note)
    return unit, guessed
