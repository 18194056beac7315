"""Mass, CG and pitch moment of inertia of a rocket, per component and in total."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import geometry, kept
from .model import (AIRFRAME_CG_MISSING, BodySegment, FinSet, LaunchLug, MotorMount, Pod, Rocket, TubeFinSet,
                    span_angles)


@dataclass(frozen=True)
class Part:
    """One mass-carrying part: its mass, CG (from the nose tip) and pitch inertia about its own CG."""
    name: str
    kind: str
    mass: float
    cg: float
    inertia: float
    source: object = field(default=None, compare=False, repr=False)  # the model part it is (identity)


@dataclass(frozen=True)
class MassProperties:
    mass: float
    cg: float            # from the nose tip; NaN for a group of no mass (``combine``)
    inertia: float       # pitch (transverse) moment of inertia about the CG, kg·m²

    @property
    def moment(self) -> float:
        """The first moment about the nose tip, mass × CG (kg·m): 0 for no mass, whose CG is NaN."""
        return self.mass * self.cg if self.mass > 0 else 0.0


def combine(parts) -> MassProperties:
    """Parallel-axis sum of parts. A group with no mass has no CG: NaN, never a position (a 0 would read as the
    nose tip); a caller that can meet one asks ``mass > 0`` first."""
    parts = [p for p in parts if p.mass > 0]
    return _combined(parts, *_first_moments(parts))


def _first_moments(parts: list, mass=0, moment=0) -> tuple[float, float]:
    """The mass and first moment of ``parts`` summed in their order onto ``mass`` and ``moment``: as sum() sums
    them, from the int 0."""
    for p in parts:
        mass += p.mass
        moment += p.mass * p.cg
    return mass, moment


def _combined(parts: list, mass: float, moment: float) -> MassProperties:
    """``combine`` of ``parts`` (each of mass), whose mass and first moment summed are these."""
    if mass <= 0:
        return MassProperties(0.0, math.nan, 0.0)
    cg = moment / mass
    inertia = sum([p.inertia + p.mass * (p.cg - cg) ** 2 for p in parts])   # a list: quicker than a generator
    return MassProperties(mass, cg, inertia)


def _override(part: Part, mass: float | None, cg: float | None) -> Part:
    """Measured mass and CG replace computed ones; the inertia scales with the mass."""
    if mass is None and cg is None:
        return part
    new_mass = part.mass if mass is None else mass
    scale = new_mass / part.mass if part.mass > 0 else 0.0
    return Part(part.name, part.kind, new_mass, part.cg if cg is None else cg, part.inertia * scale, part.source)


def _spread(st) -> float:
    """The density a part's mass is spread by: its material's; for one weighed with no material or density (0), a
    unit one, so its shape still gives the CG and own pitch inertia that ``_override`` scales to the weighed mass
    (at 0 the scale was 0: a weighed 200 mm tube lost its m·L²/12, the Alpha so weighed read 11 % light in pitch)."""
    return st.density if st.density > 0 or st.mass is None else 1.0


def body_part(seg: BodySegment) -> Part:
    """Solid or shell of revolution: density × exact volume; I = ρ∫πr²(r²/4 + (x − x̄)²)dx."""
    return _body_part(seg, id(seg))


# Parts kept by their component's value and identity (a sweep chunk's variants share their segments and masses):
# each part's source is the component itself, which the part keeps alive, so its id is no other's while kept.
@kept.by_value(256)
def _body_part(seg: BodySegment, _identity: int) -> Part:
    st = seg.structure
    mass, cg, inertia = _body_numbers(seg)
    return _override(Part(seg.name, seg.kind, mass, cg, inertia, seg), st.mass, st.cg)


@kept.by_value(256)   # a sweep of other fields than the body's has equal segments in every variant
def _body_numbers(seg: BodySegment) -> tuple[float, float, float]:
    """``body_part``'s mass, CG and inertia before a measured override."""
    st = seg.structure
    integrals = geometry.revolution(seg)
    if st.thickness is not None:
        integrals = integrals - geometry.revolution(seg, inner=True)
    if integrals.volume <= 0:
        return 0.0, seg.x0 + seg.length / 2, 0.0
    density = _spread(st)
    mass = density * integrals.volume
    cg = integrals.first / integrals.volume
    inertia = density * (integrals.quartic + integrals.second - 2 * cg * integrals.first
                            + cg * cg * integrals.volume)
    return mass, cg, inertia


def fin_part(fins: FinSet) -> Part:
    """Fins as flat plates: m = ρ·t·A per fin; pitch inertia counts each fin's roll angle."""
    area, cx, cy, ixx, iyy = geometry.fin_moments(fins)
    density = _spread(fins.structure)
    per_fin = density * fins.thickness * area
    mass = per_fin * fins.count
    cg = fins.x_root_le + cx
    # ∫(x − cx)² dm and ∫(r_b + y)² dm per fin; only the pitch-plane component of the radial arm counts.
    axial = density * fins.thickness * (ixx - area * cx * cx)
    radial = density * fins.thickness * (iyy + 2 * fins.body_radius * cy * area
                                                        + fins.body_radius**2 * area)
    inertia = fins.count * axial + radial * _cos_squared_sum(fins.count, fins.roll, fins.offsets)
    return _override(Part(fins.name, "fins", mass, cg, inertia, fins), fins.structure.mass, fins.structure.cg)


@kept.by_value(1024)
def _cos_squared_sum(count: int, roll: float, offsets: tuple[float, ...] | None = None) -> float:
    """Σ cos² of the span angles of ``count`` fins, the first at ``roll`` (``FinSet.fin_angles``'s): kept by the
    numbers they depend on, the same in every variant of a sweep of the fins' outline."""
    return float(np.sum(np.cos(span_angles(count, roll, 0.0, offsets)) ** 2))


@kept.by_value(256)   # as ``_body_part``: the same masses in every variant of a sweep of other fields
def _mass_part(item, _identity: int) -> Part:
    return Part(item.name, "mass", item.mass, item.x, item.inertia, item)


def lug_part(lug: LaunchLug) -> Part:
    """A tube of the lug's diameters (a rail button: its ``volume``, else a solid cylinder of its diameter and
    height); its small pitch inertia about its own CG as a thin rod."""
    if lug.kind == "button":
        volume = lug.volume if lug.volume is not None else np.pi / 4 * lug.length**2 * lug.outer_diameter
    else:
        volume = np.pi / 4 * (lug.outer_diameter**2 - lug.inner_diameter**2) * lug.length
    mass = _spread(lug.structure) * volume
    part = Part(lug.name, "lug", mass, lug.x + lug.length / 2, mass * lug.length**2 / 12, lug)
    return _override(part, lug.structure.mass, lug.structure.cg)


def tube_fin_part(tubes: TubeFinSet) -> Part:
    """N tubes m = ρπ(ro² − ri²)L each (OpenRocket TubeFinSet); pitch inertia m[(ro² + ri²)/4 + L²/12] about
    each tube's CG, plus its arm to the rocket's axis in the pitch plane."""
    ro, ri, length = tubes.outer_radius, tubes.inner_radius, tubes.length
    each = _spread(tubes.structure) * np.pi * (ro * ro - ri * ri) * length
    own = each * ((ro * ro + ri * ri) / 4 + length * length / 12)
    arm = each * tubes.axis_distance**2 * float(np.sum(np.cos(tubes.tube_angles()) ** 2))
    part = Part(tubes.name, "tube fins", each * tubes.count, tubes.x0 + length / 2, own * tubes.count + arm, tubes)
    return _override(part, tubes.structure.mass, tubes.structure.cg)


def pod_parts(pod: Pod) -> list[Part]:
    """Each pod's body segments and fins × the pod count, with the pods' arms to the axis in the pitch plane."""
    arm2 = pod.radial_offset**2 * float(np.sum(np.cos(pod.pod_angles()) ** 2))
    out = []
    for p in [body_part(s) for s in pod.body] + [fin_part(f) for f in pod.fins]:
        out.append(Part(f"{pod.name}: {p.name}", p.kind, p.mass * pod.count, p.cg,
                        p.inertia * pod.count + p.mass * arm2, p.source))
    return out


def structure_parts(rocket: Rocket) -> list[Part]:
    """Every part except the motor (kept with the rocket: analyze and its flights ask them alike)."""
    return list(kept.on(rocket, "structure_parts", lambda: tuple(_structure_parts(rocket))))


def _structure_parts(rocket: Rocket) -> list[Part]:
    parts = [body_part(s) for s in rocket.body]
    parts += [fin_part(f) for f in rocket.fins]
    parts += [tube_fin_part(t) for t in rocket.tube_fins]
    parts += [p for pod in rocket.pods for p in pod_parts(pod)]
    parts += [_mass_part(m, id(m)) for m in rocket.masses]
    parts += [lug_part(g) for g in rocket.lugs]
    return parts


def motor_part(rocket: Rocket, t: float | None) -> Part | None:
    """The motor at time t (None: at ignition, kept with the rocket: analyze asks it for the launch state and for
    the parts), a uniform cylinder whose mass falls with impulse delivered."""
    if rocket.motor is None:
        return None
    if t is None:
        return kept.on(rocket, "motor at ignition", lambda: _ignition_motor(rocket.motor))
    return _motor_part(rocket.motor, t)


@kept.by_value(64)   # a sweep's variants share their motor mount
def _ignition_motor(mount: MotorMount) -> Part:
    return _motor_part(mount, None)


def _motor_part(mount: MotorMount, t: float | None) -> Part:
    m = mount.motor
    mass = m.total_mass if t is None else float(m.mass_at(t))
    radius, length = m.diameter / 2, m.length
    return Part(mount.part_name, "motor", mass, mount.cg_at(0.0 if t is None else t),
                mass * (radius**2 / 4 + length**2 / 12))


def at_time(rocket: Rocket, t: float | None = None, parts: list[Part] | None = None,
            motor: Part | None = None) -> MassProperties:
    """Whole-rocket mass properties t seconds after ignition (None: at launch); ``parts`` its structure's and
    ``motor`` its ``motor_part`` at t, when at hand."""
    parts = structure_parts(rocket) if parts is None else parts
    motor = motor_part(rocket, t) if motor is None else motor
    return combine(parts + ([motor] if motor else []))


def mass_and_cg(rocket: Rocket, t: float | None = None, parts: list[Part] | None = None) -> tuple[float, float]:
    """(mass, CG) of ``at_time(rocket, t, parts)``, the same numbers by its first moments summed in its order, without
    the pitch inertia it sums besides (a rail exit asks the CG alone, for a sweep's every variant)."""
    parts = structure_parts(rocket) if parts is None else parts
    motor = motor_part(rocket, t)
    mass, moment = _first_moments([p for p in parts if p.mass > 0] + ([motor] if motor and motor.mass > 0 else []))
    return (mass, moment / mass) if mass > 0 else (0.0, math.nan)


def measured_cg(launch_cg: float, launch: MassProperties, mass_now, cg_now):
    """The CG some time into the burn (``mass_now``, ``cg_now``: the parts' computed figures then; arrays alike) of a
    rocket balanced at ``launch_cg`` at launch against the ``launch`` the parts give: the motor sits where its mount
    puts it and burns there, so what the balance point corrects is the structure's moment, M Δ, carried by the mass
    left: x(t) = x_parts(t) + M Δ / m(t) (a C6's 10.8 g burnt off a 43.5 g Alpha balanced 20.7 mm aft of its parts'
    CG moves its burnout CG 6.8 mm further aft than Δ alone)."""
    return cg_now + (launch_cg - launch.cg) * launch.mass / mass_now


def unweighed(rocket: Rocket, parts: list[Part] | None = None) -> str | None:
    """Why a Rocket built with an airframe of no mass has no CG (its motor's alone is none), when its input did not
    say so itself (``mass_only``, as inputs/ork does); None when it has mass or its input says why not. ``parts``:
    its ``structure_parts`` when already at hand."""
    if rocket.mass_only or any(p.mass > 0 for p in (structure_parts(rocket) if parts is None else parts)):
        return None
    return f"no part of the rocket has mass{' but its motor' if rocket.motor else ''}, {AIRFRAME_CG_MISSING}"


def launch_and_burnout(rocket: Rocket, burnout_motor: Part | None = None) -> tuple[MassProperties, MassProperties,
                                                                                    list[Part]]:
    """The mass properties at launch and at burnout (kept with the rocket: a sweep chunk's envelopes ask their CGs
    before the analysis does, envelope_chunk.py), and the structure's parts. ``burnout_motor``: ``motor_part`` at
    burnout when at hand (it is a function of the motor mount alone: a sweep chunk's variants share theirs)."""
    parts = structure_parts(rocket)

    def make():
        if rocket.motor is None:
            launch = at_time(rocket, None, parts)
            return launch, launch
        # ``at_time`` at launch and at burnout: the structure's sums once, then each motor added to them
        structure = [p for p in parts if p.mass > 0]
        sums = _first_moments(structure)
        out = []
        for motor in (motor_part(rocket, None), burnout_motor or motor_part(rocket, rocket.motor.motor.burn_time)):
            added = [motor] if motor.mass > 0 else []
            out.append(_combined(structure + added, *_first_moments(added, *sums)))
        return tuple(out)
    launch, burnout = kept.on(rocket, "launch and burnout", make)
    return launch, burnout, parts
