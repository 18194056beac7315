"""Numbers and facts as the report prints them, and the report's own provenance (version, time, digests)."""
from __future__ import annotations

import hashlib
import math
import os
from datetime import datetime, timezone
from pathlib import Path

from .. import units
from . import drawing


def length_text(value_si: float | None, unit: str) -> str:
    """A position or length in the design's unit with the terminal summary's digits ("184.3 mm")."""
    if value_si is None or not math.isfinite(value_si):
        return "—"
    return drawing.units_text(value_si, unit, si=True)


def mass_text(value_si: float | None, unit: str) -> str:
    if value_si is None or not math.isfinite(value_si):
        return "—"
    return f"{units.to(value_si, unit, 'mass'):.{1 if unit == 'g' else 3}f} {unit}"


def caliber_text(value: float | None) -> str:
    return f"{value:.2f} cal" if value is not None and math.isfinite(value) else "—"


def governing_margin(a) -> str | None:
    """"stage 1 after separation: -2.77 cal at ignition": the upper flight configuration whose margin the verdict
    is (checks.with_configurations' ``governing``), for a line that gives the stack's margins beside it (report
    --png's, report's terminal line); None where the verdict is of the rocket's own margins."""
    g = a.extras.get("governing")
    return f"{g['configuration']}: {caliber_text(g['margin_cal'])} {g['where']}" if g else None


def margin_text(rocket, cp: float, cg: float, state: str = "launch") -> str:
    """The margin (CP − CG) / d at ``state`` ("launch", "burnout") as the report prints it; "not assessed" where
    analyze has none there (``analysis.assessed``: a fin can alone has a CP and a CG, but no margin of a rocket; an
    assumed build measured with --cg has its launch margin, not its burnout one, which rests on the assumed mass)."""
    from ..analysis import NOT_ASSESSED, assessed
    if not assessed(rocket, f"{state}.margin_cal"):
        return NOT_ASSESSED
    return caliber_text((cp - cg) / rocket.reference_diameter)


def cg_drawn(rocket, state: str) -> bool:
    """Whether a plot draws the rocket's CG at ``state``: where analyze has one (``analysis.assessed``), or where
    only an assumed build gives it, then labelled so (``assumed_text``); never one that rests on an unknown mass
    (an assumed build's burnout CG beside a launch CG measured with --cg)."""
    from ..analysis import assessed
    return assessed(rocket, f"{state}.cg") or rocket.assumed_cg is not None


def assumed_text(rocket) -> str:
    """ " (assumed: as solid PLA)" after a CG that only a mesh's assumed build gives (Rocket.assumed_cg),
    else "": a page that plots or tabulates such a CG must not pass it off as known."""
    assumed = rocket.assumed_cg
    if assumed is not None and assumed.readings:
        return f" (assumed: {assumed.readings[0][0]})"
    # a part alone or a mesh with no --cg: its build assumed (Rocket.mass_assumed: neither weighed nor of a
    # material given), its CG that build's
    from ..inputs.mesh.mass_model import DEFAULT_MATERIAL
    return f" (assumed: as solid {DEFAULT_MATERIAL.upper()})" if rocket.mass_assumed else ""


def cg_assumed_text(rocket) -> str:
    """``assumed_text`` for a launch CG drawn or listed: "" where the CG was measured (--cg), as the states table's
    "given" says; the mass may still be assumed, not the point it balances at."""
    return "" if rocket.cg_measured else assumed_text(rocket)


def percent_text(value: float) -> str:
    return f"{value:.1f} %" if math.isfinite(value) else "—"


def sha256(path: str | Path) -> str | None:
    try:
        with open(path, "rb") as f:
            return hashlib.file_digest(f, "sha256").hexdigest()
    except OSError:
        return None


def report_time() -> datetime:
    """Now, or SOURCE_DATE_EPOCH when set (reproducible reports, the reproducible-builds convention)."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch and epoch.isdigit():
        return datetime.fromtimestamp(int(epoch), tz=timezone.utc)
    return datetime.now(timezone.utc).replace(microsecond=0)


def version() -> str:
    from .. import __version__
    return __version__



def area_text(area_si: float, unit: str) -> str:
    v = area_si / units.LENGTH[unit] ** 2
    return f"{v:,.0f} {unit}²" if v >= 1000 else f"{v:.4g} {unit}²"
