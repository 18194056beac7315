"""The rocket as the integrators see it: thrust, mass and drag as plain-float functions, and the equations of motion.

Along the path dV/dt = (T − D)/m − g sin θ (memo eq. 28, with m = W/g); across it dθ/dt = −g cos θ / V
(memo eq. 34), written here in their Cartesian form for the velocity vector, which stays regular where
V → 0 at the top of a vertical flight. The mass follows the motor curve, propellant burned in proportion
to impulse (memo eqs. 32–33).
"""
from __future__ import annotations

import math
from bisect import bisect_right
from functools import partial

import numpy as np

from .. import kept, mass
from ..model import Rocket
from . import drag as drag_build
from .atmosphere import G0, Atmosphere


DIVERGED = ("the flight diverges with a fixed time step: the drag is far larger than the rocket's weight "
            "(is a part's size wrong?)")


def diverged(y) -> bool:
    """Whether a fixed-step state [x, z, vx, vz] has left anything a rocket can do (1,000 km up, 100 km/s)."""
    return not all(map(math.isfinite, y)) or abs(y[1]) > 1e6 or abs(y[2]) + abs(y[3]) > 1e5


class Vehicle:
    """Thrust, mass and drag as plain-float functions of time and state: the integrator's inner loop."""

    def __init__(self, rocket: Rocket, drag, atmosphere: Atmosphere, structure_mass: float):
        motor = rocket.motor.motor if rocket.motor else None
        self.times = list(motor.time) if motor else [0.0, 1e-9]
        self.thrusts = list(motor.thrust) if motor else [0.0, 0.0]
        cumulative = motor._cumulative_impulse() if motor else np.zeros(2)
        self.cumulative = cumulative.tolist()   # plain floats, each the array's to the bit
        self.impulse = self.cumulative[-1]
        self.burn_time = self.times[-1] if motor else 0.0
        self.propellant = motor.propellant_mass if motor else 0.0
        self.launch_mass = structure_mass + (motor.total_mass if motor else 0.0)
        self.drag = drag
        self.cd = drag.cd
        self.area = drag.reference_area
        # the Reynolds number's length: the drag model's own (fins reaching past the tail count), as it expects
        self.length = getattr(drag, "length", None) or rocket.length
        self.air = atmosphere.fast
        self.atmosphere = atmosphere
        self.recovery_cds = 0.0          # C_D·S of the deployed recovery device, m²
        self.rail_travel = partial(rail_travel, rocket)   # rail length → how far the rocket moves on it
        # A motor file that tabulates its mass through the burn (RockSim .rse) is used as it stands.
        self.mass_table = [structure_mass + m for m in motor.mass_curve] if motor and motor.mass_curve else None
        # What one flight of this vehicle works out that another needs too (the rail phase, the memo's climb),
        # by what it depends on: a vehicle lives for one assessment, so this is no global cache.
        self.kept: dict = {}
        self.parts = None                # the structure's mass.Part list when known (vehicle_of), else None
        self._instant = (math.nan, 0.0, 0.0)   # (t, thrust, mass) last asked of thrust_and_mass

    def thrust(self, t: float) -> float:
        i = bisect_right(self.times, t) - 1
        if i < 0 or i >= len(self.times) - 1:
            return 0.0
        t0, t1 = self.times[i], self.times[i + 1]
        return self.thrusts[i] + (self.thrusts[i + 1] - self.thrusts[i]) * (t - t0) / (t1 - t0)

    def can_lift(self, uz: float) -> bool:
        """Whether the peak thrust exceeds even the burnt-out weight along the rail (``uz`` its vertical
        component): if not, the rocket never leaves the pad, known at once without integrating the burn."""
        return max(self.thrusts, default=0.0) > self.mass(self.burn_time) * G0 * uz

    def thrust_and_mass(self, t: float) -> tuple[float, float]:
        """(``thrust(t)``, ``mass(t)``), the integrators' inner loop: the last instant's are kept, as RK4 asks
        for the same half step twice."""
        if t != self._instant[0]:
            f = self.thrust(t)
            self._instant = (t, f, self.mass(t, f))
        return self._instant[1], self._instant[2]

    def mass(self, t: float, thrust: float | None = None) -> float:
        """Propellant consumed in proportion to impulse delivered, or the file's table (as Motor.mass_at);
        ``thrust``: ``thrust(t)`` when known."""
        if self.mass_table is not None:
            return float(np.interp(t, self.times, self.mass_table))
        if t >= self.burn_time:
            return self.launch_mass - self.propellant
        i = bisect_right(self.times, t) - 1
        if i < 0 or self.impulse <= 0:
            return self.launch_mass
        t0 = self.times[i]
        f0 = self.thrusts[i]
        f_t = self.thrust(t) if thrust is None else thrust
        burned = self.cumulative[i] + 0.5 * (f0 + f_t) * (t - t0)
        return self.launch_mass - self.propellant * burned / self.impulse

    def thrust_array(self, t) -> np.ndarray:
        return np.interp(t, self.times, self.thrusts, left=0.0, right=0.0)

    def mass_array(self, t) -> np.ndarray:
        """``mass`` for an array of times: the impulse integral is exact for the piecewise-linear curve."""
        t = np.asarray(t, dtype=float)
        if self.mass_table is not None:
            return np.interp(t, self.times, self.mass_table)
        if self.impulse <= 0:
            return np.full_like(t, self.launch_mass)
        times, thrusts = np.asarray(self.times), np.asarray(self.thrusts)
        i = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
        burned = np.asarray(self.cumulative)[i] + 0.5 * (thrusts[i] + self.thrust_array(t)) * (t - times[i])
        burned = np.clip(np.where(t >= self.burn_time, self.impulse, np.where(t <= 0, 0.0, burned)), 0.0,
                         self.impulse)
        return self.launch_mass - self.propellant * burned / self.impulse

    def drag_force(self, speed: float, z: float, descending: bool) -> tuple[float, float]:
        """(drag N, Mach) at ``speed`` and height ``z`` above the site."""
        rho, a, nu = self.air(-500.0 if -500.0 > z else z)             # max(z, -500 m)
        q = 0.5 * rho * speed * speed
        mach = speed / a
        if descending and self.recovery_cds > 0:
            return q * self.recovery_cds, mach
        reynolds = speed * self.length / nu
        return q * self.area * self.cd(mach, 1.0 if 1.0 > reynolds else reynolds), mach   # Re at least 1


def vehicle_of(rocket: Rocket, atmosphere: Atmosphere = Atmosphere(), drag=None) -> Vehicle:
    """The rocket as the integrators see it, with its drag build-up unless ``drag`` is given: one for every
    flight of an assessment (rail exit, max Mach, the memo's flight), which then share what they have in
    common (``Vehicle.kept``)."""
    if drag is None:
        drag = drag_build.build(rocket)
    parts = mass.structure_parts(rocket)
    v = Vehicle(rocket, drag, atmosphere, float(_structure_sum(rocket, parts).mass))
    v.parts = parts   # for the CG along the flight (max_mach.cg_at, rail.rail_exit_state)
    return v


MIN_TRAVEL = 0.01   # m, the least rail travel (a rail no longer than the aft guide's height above the rocket's foot)


def rail_travel(rocket: Rocket, rail_length: float) -> float:
    """How far the rocket moves along a rail of ``rail_length`` before it leaves it, in every integrator: the rail
    less the aft launch lug's or rail button's height above where the rocket stands (``Rocket.lowest_point``: the
    "effective launch-rod length" OpenRocket's SimulationStatus computes; its engine, though, ends the guidance at
    the full rod length, so its stored rod-exit speeds are higher); no guide: the whole rail; at least the first
    centimetre; 0: no rail."""
    if rail_length <= 0:
        return rail_length
    found = guide_reach(rocket)
    if found is None:
        return rail_length
    return max(rail_length - found[1], MIN_TRAVEL)


def guide_reach(rocket: Rocket):
    """(the aft guide, its height above the rocket's lowest point): the launch lug or rail button nearest the tail,
    and how far above where the rocket stands on the pad (``Rocket.lowest_point``) its aft end is (0 for one there);
    None: no guide."""
    if not rocket.lugs:
        return None
    aft = max(rocket.lugs, key=lambda lug: lug.x + lug.length)
    return aft, max(0.0, rocket.lowest_point - (aft.x + aft.length))


def rail_unguided(rocket: Rocket, rail_length: float) -> str | None:
    """What ``rail_travel`` assumes of a rocket with no launch lug or rail button (a tower launcher's, or one left
    out of the design): that the rail guides it its full length; None where it has one, or there is no rail.
    Nothing in the design can ride a rail, so the rail-exit speed stands on that assumption, said wherever it is."""
    if rail_length <= 0 or guide_reach(rocket) is not None:
        return None
    return f"no launch lug or rail button in the design: taken as guided the rail's full {rail_length:.3g} m"


def rail_short(rocket: Rocket, rail_length: float) -> str | None:
    """Why the rail guides the rocket over no length, when its aft guide stands as high above the tail as the
    rail is long or higher (the travel is then the least, ``MIN_TRAVEL``), else None."""
    found = guide_reach(rocket)
    if found is None or rail_length <= 0 or found[1] < rail_length:
        return None
    guide, reach = found
    what = "rail button" if guide.kind == "button" else "launch lug"
    foot = "the tail" if rocket.lowest_point == rocket.length else "the tips of the parts behind the tail"
    return (f"its aft {what} ('{guide.name}') is {reach:.3g} m above {foot}, higher than the {rail_length:.3g} m "
            f"rail is long, so the rail never guides it (rail exit taken after {100 * MIN_TRAVEL:g} cm): use a "
            f"rail longer than {reach:.3g} m or a guide nearer the tail")


def structure_mass(rocket: Rocket) -> float:
    return float(structure_sum(rocket).mass)


def structure_sum(rocket: Rocket):
    """``mass.combine`` of the rocket's structure (every part but the motor), kept with it: its vehicle's mass and
    the CG at each point of its flights (max_mach.cg_at) ask it."""
    return _structure_sum(rocket, mass.structure_parts(rocket))


def _structure_sum(rocket: Rocket, parts: list) -> "mass.MassProperties":
    """``structure_sum`` of the rocket whose ``mass.structure_parts`` are ``parts``."""
    return kept.on(rocket, "structure_sum", lambda: mass.combine(parts))


def direction(angle: float) -> tuple[float, float]:
    """The unit vector (x, z) of a launch ``angle`` from the vertical."""
    return math.sin(angle), math.cos(angle)


def rk4_step(rhs, t: float, y: list, h: float) -> list:
    """One classical Runge–Kutta step of ``y' = rhs(t, y)`` for a 4-state ``y`` (the scipy-free integrators'
    inner loop, written out)."""
    y0, y1, y2, y3 = y
    half = h / 2
    k1 = rhs(t, y)
    k2 = rhs(t + half, [y0 + half * k1[0], y1 + half * k1[1], y2 + half * k1[2], y3 + half * k1[3]])
    k3 = rhs(t + half, [y0 + half * k2[0], y1 + half * k2[1], y2 + half * k2[2], y3 + half * k2[3]])
    k4 = rhs(t + h, [y0 + h * k3[0], y1 + h * k3[1], y2 + h * k3[2], y3 + h * k3[3]])
    sixth = h / 6
    return [y0 + sixth * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]), y1 + sixth * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]),
            y2 + sixth * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]), y3 + sixth * (k1[3] + 2 * k2[3] + 2 * k3[3] + k4[3])]


def rail_rhs(v: Vehicle, ux: float, uz: float):
    """Guided by the rail along (ux, uz): only the along-rail component of the forces acts (memo eq. 28)."""
    def rhs(t, y):
        vel = y[2] * ux + y[3] * uz
        f, m = v.thrust_and_mass(t)
        d, _ = v.drag_force(abs(vel), y[1], False)
        a = (f - math.copysign(d, vel)) / m - G0 * uz
        if vel <= 0.0 and a < 0.0 and y[0] * ux + y[1] * uz <= 1e-9:
            a = 0.0          # resting on the pad / the rail's stop
        return [vel * ux, vel * uz, a * ux, a * uz]
    return rhs


def free_rhs(v: Vehicle, ux0: float, uz0: float, descending: bool):
    """Free flight, nose on the velocity; (ux0, uz0) is the heading while the rocket is at rest."""
    def rhs(t, y):
        vx, vz = y[2], y[3]
        speed = math.hypot(vx, vz)
        f, m = v.thrust_and_mass(t)
        d, _ = v.drag_force(speed, y[1], descending)
        if speed > 1e-9:
            ux, uz = vx / speed, vz / speed
        else:
            ux, uz = ux0, uz0
        # Thrust along the path (nose on the velocity), drag against it, weight down (memo eq. 28, 34).
        k = (f - d) / m if speed > 1e-9 or f > 0 else 0.0
        return [vx, vz, k * ux, k * uz - G0]
    return rhs
