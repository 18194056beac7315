"""A spent stage with no corrective moment of its own, flown nose first: the highest it can climb.

Such a stage (its CP ahead of its CG at separation) pitches away from its airspeed as soon as anything disturbs it:
in the rigid flight any wind at all sets it off within a few tenths of a second (the two-stage example's booster to
some 20°, on more drag), while in still air off a vertical rail nothing disturbs it and it climbs nose first. Its
apogee would then jump by a quarter between no wind and 0.01 m/s. What is flown instead is the bound both lie under
(``spent.py``): the rigid body's own forces with its axis held along its airspeed at every instant (α = 0: axial
drag, no normal force, no moment, no rotation), a point mass on its nose-first drag drifting with the wind.
Tumbling, it has more drag and peaks lower, so this is the longest climb, and from there the longest drift in a
wind. In still air off a vertical rail it is the rigid flight itself: there the axis already lies along the
airspeed, and the forces are the same numbers.
"""
from __future__ import annotations

import math

from .body import RigidBody

_STILL = [0.0] * 6   # the axis and the angular velocity: held, so neither changes


class NoseFirstBody(RigidBody):
    """``RigidBody`` with its axis held along its airspeed (see the module). The state's axis and angular
    velocity are not flown: they stay as at the start."""

    nose_held = True

    @classmethod
    def holding(cls, body: RigidBody) -> NoseFirstBody:
        """``body`` with its axis held: its rocket, vehicle, wind and tables as they are, nothing built again (a
        spent stage's, whose stability at separation decides how it is flown: spent.py)."""
        held = object.__new__(cls)
        held.__dict__.update(body.__dict__)
        held.__dict__.pop("free", None)   # (its own ds/dt, made when first asked)
        held._seen = [body.last]          # (and its own latest call's figures)
        return held

    def _make_free(self):
        rigid = super()._make_free()
        calm, wind_at, sqrt = self.wind.speed == 0.0, self.wind_at, math.sqrt

        def free(t: float, s) -> list:
            x, y, z, vx, vy, vz, ux, uy, uz = s[:9]
            if calm:
                rx, ry, rz = vx, vy, vz
            else:
                gx, gy, gz = wind_at(z, t)   # (the rigid body's own wind, gusts and all)
                rx, ry, rz = vx - gx, vy - gy, vz - gz
            speed = sqrt(rx * rx + ry * ry + rz * rz)
            if speed > 1e-9:   # (still: the axis it has)
                ux, uy, uz = rx / speed, ry / speed, rz / speed
            k = rigid(t, [x, y, z, vx, vy, vz, ux, uy, uz, 0.0, 0.0, 0.0])
            return k[:6] + _STILL
        return free

    def alpha(self, t: float, s) -> float:
        """0: its axis is along its airspeed (not the state's, which is not flown)."""
        return 0.0
