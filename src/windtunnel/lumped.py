"""The rocket with its structure lumped into one mass item, then drawn as a build may differ (its mass scaled, its CG
moved, its motors' impulse scaled: a dispersion's sample) or placed where a measured balance point puts it (analyze
--cg's flight in the wind)."""
from __future__ import annotations

import dataclasses

from .model import MassItem


class Lumped:
    """The rocket with its structure as one mass item (built once per chunk); ``sample`` perturbs it. The motors it
    carries unlit (an upper stage's: catalogue masses, ``MassItem.origin`` "motor") are no build tolerance's: they
    stay as they are, as the burning motor does."""

    def __init__(self, rocket):
        from . import mass
        parts = mass.structure_parts(rocket)
        carried = [p for p in parts if isinstance(p.source, MassItem) and p.source.origin == "motor"]
        self.structure = mass.combine([p for p in parts if all(p is not c for c in carried)])
        motor = mass.motor_part(rocket, None)
        self.carried = tuple(p.source for p in carried)
        self.motor_mass = (motor.mass if motor else 0.0) + sum(p.mass for p in carried)   # what --mass leaves
        self.bare = _massless(rocket)
        self.design = rocket

    def sample(self, mass_factor: float, cg_shift: float, impulse_factor: float):
        s = self.structure
        m = s.mass * mass_factor
        # the launch CG moves by cg_shift when the structure's CG moves by cg_shift × (m + motors) / m
        x = s.cg + (cg_shift * (m + self.motor_mass) / m if m > 0 else 0.0)
        rocket = dataclasses.replace(self.bare, masses=(MassItem("structure", m, x, s.inertia * mass_factor),
                                                        *self.carried))
        if rocket.motor is not None and impulse_factor != 1.0:
            rocket = dataclasses.replace(rocket, motor=dataclasses.replace(
                rocket.motor, motor=scaled_motor(rocket.motor.motor, impulse_factor)))
        rocket.kept[DRAWN_FROM] = self.design
        return rocket


DRAWN_FROM = "drawn from"   # the key, in a sample's ``kept``, of the design it was drawn from


def design_of(rocket):
    """The design a sample (``Lumped.sample``'s) was drawn from, else ``rocket`` itself: the checks of its build
    (plausibility.review: a nose read solid, a mass given twice) read its parts' own masses, which a sample has
    lumped into one (a dispersion of a solid-read nose gave P(no-go) 0 % where analyze fails it), and its motor
    file as written, not as a sample's --impulse scaled it."""
    store = getattr(rocket, "kept", None)
    return store.get(DRAWN_FROM, rocket) if isinstance(store, dict) else rocket


def _massless(rocket):
    """``rocket`` with every part's own mass zeroed (the structure is then given as one mass item)."""
    def zero(part):
        return dataclasses.replace(part, structure=dataclasses.replace(part.structure, mass=0.0, cg=None))
    pods = tuple(dataclasses.replace(p, body=tuple(map(zero, p.body)), fins=tuple(map(zero, p.fins)))
                 for p in rocket.pods)
    return dataclasses.replace(rocket, body=tuple(map(zero, rocket.body)), fins=tuple(map(zero, rocket.fins)),
                               tube_fins=tuple(map(zero, rocket.tube_fins)), lugs=tuple(map(zero, rocket.lugs)),
                               pods=pods, masses=())


def scaled_motor(motor, factor: float):
    """The thrust curve and the propellant mass × ``factor``, the burn time and the empty casing kept."""
    propellant = motor.propellant_mass * factor
    total = motor.burnout_mass + propellant
    curve = None
    if motor.mass_curve is not None:   # the propellant left at each point, scaled
        curve = tuple(motor.burnout_mass + (m - motor.burnout_mass) * factor for m in motor.mass_curve)
    return dataclasses.replace(motor, thrust=tuple(f * factor for f in motor.thrust), propellant_mass=propellant,
                               total_mass=total, mass_curve=curve)


def balanced(rocket, x: float):
    """``rocket`` balancing at ``x`` at launch (a measured --cg): its structure moved along the axis as one, its mass
    and its inertia about its own CG kept, its motors where they are."""
    from .mass import at_time
    return Lumped(rocket).sample(1.0, x - at_time(rocket).cg, 1.0)
