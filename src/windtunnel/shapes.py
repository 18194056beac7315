"""Nose-cone and transition profiles r(x).

Shape definitions follow the OpenRocket technical documentation (Niskanen 2013, §3.1) and
Crowell, "The descriptive geometry of nose cones" (1996). Every shape is written as a normalised
profile f(ξ) with ξ = x/L from the narrow end, f(0) = 0 and f(1) = 1, so one formula serves a nose
(r = R·f) and a transition (r = r_fore + (r_aft − r_fore)·f, the narrow end forward or aft).
"""
from __future__ import annotations

import numpy as np

SHAPES = ("conical", "ogive", "ellipsoid", "parabolic", "power", "haack", "vonkarman", "lvhaack")
# The parameter each shape takes, and its default and allowed range.
PARAMETERS = {
    "ogive": (1.0, 0.0, 1.0),       # 1 tangent ogive, below 1 a secant ogive, 0 a cone (OpenRocket's parameter)
    "power": (0.5, 0.0, 1.0),       # n in (x/L)^n
    "parabolic": (1.0, 0.0, 1.0),   # K: 0 cone, 0.5 1/2-power, 0.75, 1 full parabola
    "haack": (0.0, 0.0, 1.0 / 3.0),  # C: 0 von Kármán (LD-Haack), 1/3 LV-Haack
}


# The full names a shape is written by (catalogues, OpenRocket's menu), in any case, spacing or hyphens: read as the
# shape. A tangent ogive is the ogive at its parameter 1, a secant ogive one below 1 (``ogive_named`` holds them to it);
# "elliptical" is the ellipsoid's profile (an ellipse's half, as fins' "elliptical" is its planform), "parabola" the
# parabolic series at its K = 1 (its default), a "von Kármán ogive" (as kits sell it) the Haack series at C = 0.
# "cone" is asked about instead, with the nearest choice: every nose is a "nose cone", so the word names no shape
# (a conical nose's CP is at 2/3 of its length, an ogive's near 0.47: read as conical, an ogive would be misplaced).
SPELLINGS = {"tangent ogive": "ogive", "secant ogive": "ogive", "von karman": "vonkarman", "karman": "vonkarman",
             "von karman ogive": "vonkarman", "karman ogive": "vonkarman", "ld haack": "vonkarman",
             "lv haack": "lvhaack", "power series": "power", "haack series": "haack", "elliptical": "ellipsoid",
             "elliptic": "ellipsoid", "ellipse": "ellipsoid", "parabola": "parabolic", "parabolic series": "parabolic"}

# Words for a shape that name no one shape exactly, answered with the nearest ("did you mean 'ellipsoid'?") but
# never read as it: a hemisphere is the ellipsoid only as long as its radius, and "round" says less
LOOKALIKES = dict.fromkeys(("hemisphere", "hemispherical", "half sphere", "sphere", "spherical", "round", "rounded",
                            "round nose", "blunt", "elliptic nose"), "ellipsoid")


def spelled(raw: str) -> str | None:
    """The shape a name of ``SPELLINGS`` is written for ("Tangent-Ogive" → "tangent ogive"), else None."""
    words = " ".join(raw.lower().replace("-", " ").replace("_", " ").replace("á", "a").split())
    return next((name for name in SPELLINGS if words in (name, name.replace(" ", ""))), None)


def ogive_named(name: str, parameter: float | None, given: bool) -> str | None:
    """Why a "tangent ogive" or "secant ogive" (``name``, a ``SPELLINGS`` name) is not one with its ``parameter``
    (``given``: written in the file), else None: the tangent's is 1, a secant's below 1 (which, its builder knows)."""
    if name == "tangent ogive" and given and parameter != 1.0:
        return (f"a tangent ogive's parameter is 1 (below 1 is a secant ogive): write shape = \"ogive\" with "
                f"parameter = {parameter:g}, or leave the parameter out")
    if name == "secant ogive" and not (given and parameter < 1.0):
        return ("a secant ogive is shape = \"ogive\" with its parameter below 1 (1 is the tangent ogive, 0 a cone, "
                "OpenRocket's shape parameter): give its parameter")
    return None


def default_parameter(shape: str) -> float | None:
    return PARAMETERS[shape][0] if shape in PARAMETERS else None


def normalised(shape: str, xi: np.ndarray, fineness: float, parameter: float | None = None) -> np.ndarray:
    """f(ξ) for ``shape``; ``fineness`` = L / ΔR matters only for the tangent ogive."""
    xi = np.clip(np.asarray(xi, dtype=float), 0.0, 1.0)
    if shape == "conical":
        return xi
    if shape == "ogive":
        # Ogive of parameter p (OpenRocket tech. doc. §3.1.1, with R = 1): the arc of radius
        # ρ = sqrt((L² + 1)((2 − p)²L² + p²)/(4p²)) through the tip whose centre line meets x = L/p;
        # p = 1 is the tangent ogive ρ = (1 + L²)/2 (Crowell 1996), p → 0 the cone.
        p = PARAMETERS["ogive"][0] if parameter is None else parameter
        if p < 1e-3:
            return xi
        length = fineness
        rho = np.sqrt((length**2 + 1.0) * ((2.0 - p) ** 2 * length**2 + p**2) / (4.0 * p**2))
        reach = length / p
        y0 = np.sqrt(rho**2 - reach**2)
        f = np.sqrt(np.maximum(rho**2 - (reach - xi * length) ** 2, 0.0)) - y0
        # Too short for its radius change (a tangent ogive of L < ΔR) the arc through the tip bulges ahead of it
        # and its upper half misses the base: no such ogive (NaN), never a profile with a step at its base.
        end = np.sqrt(np.maximum(rho**2 - (reach - length) ** 2, 0.0)) - y0
        return np.where(np.abs(end - 1.0) < 1e-6, f, np.nan)
    if shape == "ellipsoid":
        return np.sqrt(np.maximum(1.0 - (1.0 - xi) ** 2, 0.0))
    if shape == "power":
        n = PARAMETERS["power"][0] if parameter is None else parameter
        return xi**n
    if shape == "parabolic":
        k = PARAMETERS["parabolic"][0] if parameter is None else parameter
        return (2.0 * xi - k * xi**2) / (2.0 - k)
    if shape in ("haack", "vonkarman", "lvhaack"):
        # Haack series (Crowell 1996): θ = arccos(1 − 2ξ); y = sqrt(θ − sin2θ/2 + C sin³θ)/sqrt(π).
        c = {"vonkarman": 0.0, "lvhaack": 1.0 / 3.0}.get(shape)
        if c is None:
            c = PARAMETERS["haack"][0] if parameter is None else parameter
        theta = np.arccos(1.0 - 2.0 * xi)
        return np.sqrt(np.maximum(theta - np.sin(2.0 * theta) / 2.0 + c * np.sin(theta) ** 3, 0.0) / np.pi)
    raise ValueError(f"unknown shape {shape!r}")


def impossible(shape: str, length: float, r_fore: float, r_aft: float, parameter: float | None = None) -> str | None:
    """Why no ``shape`` of this length joins these radii (an ogive shorter than its radius change), else None."""
    if not np.isnan(radius(shape, np.array([length]), length, r_fore, r_aft, parameter)).any():
        return None
    return (f"an ogive {1000 * length:g} mm long cannot change the radius by {1000 * abs(r_aft - r_fore):g} mm (its "
            "arc would bulge ahead of its tip): make it longer (a tangent ogive at least as long as its radius "
            "change), or a blunter shape (ellipsoid)")


def radius(shape: str, x: np.ndarray, length: float, r_fore: float, r_aft: float,
           parameter: float | None = None) -> np.ndarray:
    """Radius at distance ``x`` aft of a segment's fore end."""
    xi = np.asarray(x, dtype=float) / length
    delta = abs(r_aft - r_fore)
    if delta == 0.0:
        return np.full_like(xi, r_fore)
    fineness = length / delta
    if r_aft >= r_fore:  # widening: the narrow end is forward
        return r_fore + delta * normalised(shape, xi, fineness, parameter)
    return r_aft + delta * normalised(shape, 1.0 - xi, fineness, parameter)
