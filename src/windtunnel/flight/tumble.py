"""The drag of a tumbling body: a spent stage with no recovery device and no corrective moment of its own.

OpenRocket technical documentation §3.5 (Niskanen 2013, "Tumbling bodies"): the average drag of a body
tumbling at random angles is taken on its profile (side) areas, in two independent parts fitted to drop
tests of five lower-stage models (Table 3.3):

    C_D·A = C_D,f A_f + C_D,bt A_bt                                          (eq. 3.98, 3.99)

A_bt the body's profile area ∫2r dx (C_D,bt 0.56, half a cylinder's in cross-flow), A_f one fin's planform
area times the efficiency factor of Table 3.4 for the fin count (C_D,f 1.42). The techdoc gives its
predicted terminal speeds as 3–14 % from the measured ones (tests/test_tumble.py reads Table 3.3 back).

Table 3.4 is read as printed (3 fins 1.50, 4 fins 1.41). OpenRocket's own code (``BasicTumbleStepper``)
leaves out the 1.50 entry, so its 3-fin set takes 1.41 and its 4-fin set 1.81: one entry off from the
table it cites. Tube fins and launch lugs are left out, as OpenRocket leaves them (no measurement covers
them): less drag, so a faster fall, the side to err on.
"""
from __future__ import annotations

from .. import geometry
from ..model import Rocket

BODY_CD = 0.56                  # §3.5: C_D,bt on the body's profile area
FIN_CD = 1.42                   # §3.5: C_D,f on the effective fin area
# Table 3.4: the efficiency factor by fin count (index), times one fin's area; more than 8 fins keep 8's
FIN_EFFICIENCY = (0.0, 0.50, 1.00, 1.50, 1.41, 1.81, 1.73, 1.90, 1.85)


def fin_efficiency(count: int) -> float:
    """Table 3.4's factor for ``count`` fins in one set."""
    return FIN_EFFICIENCY[min(count, len(FIN_EFFICIENCY) - 1)]


def tumble_cds(rocket: Rocket) -> float:
    """C_D·A of ``rocket`` tumbling, m² (eq. 3.99 times the reference area): its body, its fin sets and its
    pods (each pod's own body and fins, for every pod)."""
    def parts(body, fins) -> float:
        side = sum(geometry.side_area(seg)[0] for seg in body)
        fin = sum(geometry.fin_planform(f).area * fin_efficiency(f.count) for f in fins)   # (kept by value)
        return BODY_CD * side + FIN_CD * fin
    return parts(rocket.body, rocket.fins) + sum(p.count * parts(p.body, p.fins) for p in rocket.pods)
