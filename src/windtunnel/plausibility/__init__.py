"""Is this a rocket that could be built? Checks of a ``Rocket`` against itself, for every input format.

Each input checks its own numbers' ranges (``limits.py``); what only makes sense for the whole rocket is
here: its size, whether the motor fits the tube it goes into, whether the fins stand on the body, and
whether neighbouring body parts meet. Each finding is a ``Finding`` that ``checks.assess`` shows as a check
(``fail`` makes the analysis no-go); the units slip of a design file is an ``InputError`` at load time
(``size.units_missing``), since every number of such a file is read in the wrong unit. ``review`` (here) gives
every finding about the rocket as a whole.

    finding.py      ``Finding``; a length in the rocket's unit, the unit of the user's file; the rocket read anew
    size.py         the rocket's length and density (refused on loading: ``refuse_implausible``), ``units_missing``
    mass_units.py   bare masses read in another unit than meant (``mass_unit_slip``, ``heavy_part``)
    masses.py       weighed masses and mass items against their parts; an item with no room there (``_crammed``)
    motor_mount.py  every motor against its bore, its mount, the motors beside it and the aft end (``motor_fit``)
    motor_file.py   the motor file's curve and masses against its name and the catalogue's files of it
    fins.py         fin sets and tube fins on the body
    thickness.py    fins and walls thinner or thicker than built; shells read solid (``solid_shells``)
    body.py         nose cones, steps between parts, a transition's ends swapped, guides, pods
"""
from __future__ import annotations

from typing import NamedTuple

from .. import kept
from ..model import Rocket
from .body import _body, _guides, _lug_sizes, _pods, _steps, _swapped_ends
from .finding import Finding, units_table_of, written_unit
from .fins import _canards, _close_fins, _fins, _long_tube_fins, _tube_fins
from .mass_units import heavy_part
from .masses import (_crammed, _featherweights, _heavy_bare_masses, _light_densities, _part_cg_origins, _twin_masses,
                     _weighed_masses, _whole_rocket_masses)
from .motor_file import motor_curve, motor_mass
from .motor_mount import motor_fit
from .size import _density, _radius_for_diameter, _size
from .thickness import _walls, solid_shells


def review(rocket: Rocket) -> tuple[Finding, ...]:
    """Every finding about the rocket as a whole (empty for a clean design)."""
    if rocket.mesh is not None:   # (its findings read the mesh's own description)
        return (*_size(rocket), *motor_fit(rocket), *motor_curve(rocket), *motor_mass(rocket), *_fins(rocket),
                *_close_fins(rocket), *_canards(rocket), *_body(rocket), *_steps(rocket),
                *_crammed(rocket.body, rocket.masses, written_unit(rocket), rocket.length_unit, rocket.pods,
                          units_table_of(rocket)),   # (--with's)
                *_twin_masses(rocket), *heavy_part(rocket))
    ahead, after = _unfinned(_Unfinned(rocket.body, rocket.length, rocket.motor, rocket.length_unit, rocket.source,
                                       rocket.unlit_motors, rocket.pod_motors, masses=rocket.masses))
    # (a radius typed as the diameter before the fins' span, which it makes look long)
    return (*ahead, *motor_mass(rocket), *_density(rocket), *_radius_for_diameter(rocket), *_fins(rocket),
            *_close_fins(rocket), *_canards(rocket), *_tube_fins(rocket), *_long_tube_fins(rocket), *after,
            *_swapped_ends(rocket),
            *_steps(rocket), *_walls(rocket),
            *solid_shells(rocket),
            *_guided(_Guided(rocket.body, rocket.length, rocket.length_unit, rocket.source, rocket.lugs, rocket.pods)),
            *_featherweights(rocket), *_light_densities(rocket), *_weighed_masses(rocket),
            *_part_cg_origins(rocket), *_whole_rocket_masses(rocket),   # (before the sharper findings of an item)
            *_heavy_bare_masses(rocket),
            *_crammed(rocket.body, rocket.masses, written_unit(rocket), rocket.length_unit, rocket.pods),
            *_twin_masses(rocket), *heavy_part(rocket))


class _Unfinned(NamedTuple):
    """What of a rocket (not a mesh's) the findings other than its fins' read, as the rocket's fields: its body
    and length, motors, unit, source and masses (what a motor past its mount runs into)."""
    body: tuple
    length: float
    motor: object
    length_unit: str
    source: str
    unlit_motors: tuple = ()
    pod_motors: tuple = ()
    mesh: None = None
    masses: tuple = ()


@kept.by_value(64)   # a sweep of the fins has the same body and motor in every variant
def _unfinned(rocket: _Unfinned) -> tuple[tuple[Finding, ...], tuple[Finding, ...]]:
    """``review``'s findings before the fins' (size, motor fit, motor curve) and after them (body)."""
    return (*_size(rocket), *motor_fit(rocket), *motor_curve(rocket)), tuple(_body(rocket))


class _Guided(NamedTuple):
    """What of a rocket (not a mesh's) its launch guides' and pods' findings read, as the rocket's fields: its body,
    length, unit and source (whose file wrote it), its guides and pods."""
    body: tuple
    length: float
    length_unit: str
    source: str
    lugs: tuple
    pods: tuple
    mesh: None = None


@kept.by_value(64)   # a sweep of the fins or the masses has the same body, guides and pods in every variant
def _guided(rocket: _Guided) -> tuple[Finding, ...]:
    """``review``'s findings of the launch guides (reaching off the body, their sizes) and of the pods' places."""
    return (*_guides(rocket), *_lug_sizes(rocket), *_pods(rocket))
