"""Tube fins: the normal force of open tubes set around the body, and their drag areas.

Each tube is a ring airfoil of chord c (its length) and radius r_i (its bore): Ribner's ring-wing lift
slope, as OpenRocket's TubeFinSetCalc uses it (Ribner, "The ring airfoil in nonaxial flow", J. Aero. Sci.
14(9), 1947, eq. 5):

    CNα (one tube) = 2 · A'/(1 + A') · π² r_i c / A_ref,   A = 2 r_i / c,   A' = 2A/π,

acting at the quarter chord (subsonic). Every tube lifts at any roll angle, so N tubes give N times that;
OpenRocket applies no fin–body interference factor to tube fins (the tubes touch the body and each other,
and their interstices carry drag instead), and neither does this model.

That slope is lifting-line theory's ring: 2π sections at α cos θ round it, with the closed ring's induced angle
C_L/(2π A) (span efficiency 2), give C_L = π² A/(A + π/2) on the projected area 2 r_i c, Ribner's form exactly.
Lifting-line theory holds for short rings (A ≫ 1, where it tends to the 2-D π²); tube fins are long ones (A ≈ 0.3),
where it overstates, as it does a flat wing's (π A where slender-body theory gives π A/2). Slender-body theory
(Munk 1924; R. T. Jones 1946: lift = ρ V w m′/ρ, m′ the trailing cross-section's apparent mass) gives a thin ring
m′ = 2ρπ r_i²: the air outside it, and the air through it, turned with it. That is CNα = 4π r_i²/A_ref a tube
(``slender_cn_alpha``), half lifting line's limit there; it is the lower of the two below A = π/2 (a tube more than
0.64 bores long). The analysis reads the margin both ways (plausibility/fins.py ``_long_tube_fins``).
"""
from __future__ import annotations

import math

from ..model import TubeFinSet


def cn_alpha(tubes: TubeFinSet, reference_area: float) -> float:
    """All the set's tubes together, per radian (Ribner 1947 eq. 5 via OpenRocket TubeFinSetCalc)."""
    ri, c = tubes.inner_radius, tubes.length
    if ri <= 0 or c <= 0:
        return 0.0
    ar_prime = 2.0 * (2.0 * ri / c) / math.pi
    return tubes.count * 2.0 * ar_prime / (1.0 + ar_prime) * math.pi**2 * ri * c / reference_area


def slender_cn_alpha(tubes: TubeFinSet, reference_area: float) -> float:
    """All the set's tubes together as slender rings, per radian: 4π r_i²/A_ref a tube (slender-body theory, the
    long-tube limit of the ring-wing slope; see the module note)."""
    ri = tubes.inner_radius
    return tubes.count * 4.0 * math.pi * ri * ri / reference_area if ri > 0 and tubes.length > 0 else 0.0


def cp(tubes: TubeFinSet) -> float:
    """Quarter chord of the tubes (subsonic ring wing; OpenRocket TubeFinSetCalc below Mach 0.5)."""
    return tubes.x0 + 0.25 * tubes.length


def interstice_area(tubes: TubeFinSet) -> float:
    """Frontal area of the gap between two touching neighbours and the body, per tube (OpenRocket
    TubeFinSetCalc): the kite of the tangent triangle d·r_o minus the tube's and the body's arcs in it."""
    r, R = tubes.outer_radius, tubes.body_radius
    if r <= 0:
        return 0.0
    d = math.sqrt((R + r) ** 2 - r * r)
    theta1 = math.acos(r / (r + R))
    return max(d * r - r * r * theta1 - R * R * (math.pi / 2 - theta1), 0.0)


def wetted_area(tubes: TubeFinSet) -> float:
    """Outer surface of the tubes not hidden in the interstices, less the body surface the tubes mask
    (OpenRocket TubeFinSetCalc; the bore's friction is in the tube's internal pressure drop)."""
    r, R, c = tubes.outer_radius, tubes.body_radius, tubes.length
    if r <= 0:
        return 0.0
    theta1 = math.acos(r / (r + R))
    outer = c * 2.0 * (math.pi - theta1) * r
    masked = c * 2.0 * (math.pi / 2 - theta1) * R
    return tubes.count * (outer - masked)


def separation(tubes: TubeFinSet) -> float:
    """Gap between neighbouring tubes' surfaces, 2(R + r)·sin(π/N) − 2r (negative: they overlap); OpenRocket
    warns either way, as the ring-wing sum then misses their interference."""
    if tubes.count < 2:
        return math.inf
    return 2.0 * tubes.axis_distance * math.sin(math.pi / tubes.count) - 2.0 * tubes.outer_radius
