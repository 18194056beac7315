"""A dispersion of a staged design: each sample's pieces drawn as a single-stage sample is drawn, flown staged in
its wind and assessed as ``windtunnel analyze --wind`` assesses a staged design.

The pieces are the staged flight's (``inputs.staged.stack``): each flying configuration (the stack, then the
upper stages alone) and each spent stage falling on its own. Every piece is drawn as ``lumped.Lumped`` draws
a rocket, with the sample's one draw of each: its structure's mass by the --mass factor, its launch CG moved by
the --cg shift (a flying configuration's: a spent stage falls with its CG as built), its motor's thrust curve
and propellant by its own motor's --impulse factor (each motor is drawn on its own: ``impulse_factor`` the
booster's, ``impulse_factor_stage_K`` each upper stage's; an upper motor the stack carries unlit keeps its
catalogue mass, as a burning one does), and its drag by the --cd factor. The row is
the last upper stage's flight (its apogee, speeds, landing and descent, as ``fly`` shows a staged flight), where
each spent stage lands, the margins of the stack and of each upper configuration, and the margin at the angles
of attack the boost and the upper stage reach in the sample's wind (checks.py's ``margin_in_wind``).
"""
from __future__ import annotations

from ..lumped import Lumped
from .dispersion import (DispersionOptions, ScaledDrag, Uncertainties, assessed_columns, draw, grounded, results,
                         too_fast_columns, wind_margin, sample_launch, upper_impulse_column)


def run_chunk(stack, launch, u: Uncertainties, items: list[int], options: DispersionOptions) -> list[dict]:
    """Rows ``{"sample": i, inputs…, results…}`` (or ``error``) for the sample numbers ``items`` of the staged
    flight's pieces ``stack`` (phases, dropped stages, events)."""
    from ..flight import drag as drag_mod
    phases, dropped, events = stack
    pieces = [*phases, *dropped]
    lumped = [Lumped(r) for r in pieces]
    drags = [drag_mod.build(r) for r in pieces]   # from the outlines alone: the same for every sample
    return [_sample_row(lumped, drags, len(phases), events, launch, u, i, options) for i in items]


def _sample_row(lumped, drags, n_phases: int, events, launch, u: Uncertainties, i: int,
                options: DispersionOptions) -> dict:
    from ..errors import NotCovered, TooFast
    from ..flight.staging import LateStaging, fly_staged
    from .rows import failure

    n = n_phases   # stages: phases[k] flies on stage n − k's motor, and dropped[k] is stage n − k alone
    given = draw(u, options.seed, i, n)
    row = {"sample": i, **given}
    impulse = {n: given["impulse_factor"], **{k: given[upper_impulse_column(k)] for k in range(1, n)}}
    try:
        mass = given["mass_factor"]
        phases = [piece.sample(mass, given["cg_shift"], impulse[n - k]) for k, piece in enumerate(lumped[:n])]
        # a spent stage falls as built (its mass by the factor): the --cg shift is the flying configurations'
        dropped = [piece.sample(mass, 0.0, impulse[n - k]) for k, piece in enumerate(lumped[n:])]
        drag_of = {id(r): ScaledDrag(d, given["cd_factor"]) for r, d in zip(phases + dropped, drags)}   # by identity
        try:
            day = sample_launch(launch, given)
            staged = fly_staged(phases, dropped, events, day, lambda r: drag_of[id(r)])
        except LateStaging as exc:   # no flight, but analyze's checks say it is no-go (staging_K)
            row.update(assessed_columns(_assess(phases, None, options, day, exc.facts)), error=str(exc))
            return row
        except TooFast as exc:   # past the methods' Mach range: incomplete, and counted so
            row.update(too_fast_columns(exc))
            return row
        except NotCovered as exc:   # a staging not flown (analyze refuses it): not judged, as the stack alone read go
            row["error"] = str(exc)
            return row
        except ValueError as exc:   # it never leaves the rail: no flight, but analyze's checks say it is no-go
            row.update(grounded(phases[0], options), error=str(exc))
            return row
        result = _assess(phases, staged, options, day)
    except Exception as exc:   # noqa: BLE001 — the dispersion goes on; rows.failure marks our own bugs as such
        row["error"] = failure(exc)
        return row
    alpha_max = max([staged.flight.dynamics.alpha_max, *(p.alpha_max for p in staged.phases)])
    row.update(results(result, staged.flight, wind_margin(result), alpha_max))
    # each spent stage by its number from the top, as its check (spent_stage_2, …)
    for k, (_, fall, _) in enumerate(staged.dropped):
        where = f"spent_stage_{n - k}_landing"
        row.update({f"{where}_east": fall.landing.x, f"{where}_north": fall.landing.y,
                    f"{where}_distance": fall.landing.distance})
    return row


def impulse_columns(n_stages: int) -> list[str]:
    """The row columns of the upper stages' own impulse factors, in firing order."""
    return [upper_impulse_column(k) for k in range(n_stages - 1, 0, -1)]


def spent_columns(n_stages: int) -> list[str]:
    """The row columns of where each spent stage of an ``n_stages``-stage design lands (east, north, distance)."""
    return [f"spent_stage_{k}_landing_{c}" for k in range(2, n_stages + 1) for c in ("east", "north", "distance")]


def _assess(phases, staged, c: DispersionOptions, day, late=None):
    """As ``analyze --wind`` of a staged design: the stack's analysis with its max-Mach flight on its booster (in
    the site's still air, as analyze's), the checks with the staged flight in the wind (its recovery, its spent
    stages, its margin in the wind, the sample's wind and rail tilt: ``day``), and each upper configuration's margin
    (``phases[n − k]``: stages 1…k). ``late``: ``LateStaging.facts`` of a sample that stages after its stack's apogee,
    its staged flight not flown (``staging.LateStaging``)."""
    from ..analysis import analyze
    from ..checks import assess
    from ..flight.max_mach import add_max_mach
    from ..flight.vehicle import vehicle_of
    from ..stability import Thresholds
    from .assess import with_upper_stages

    n = len(phases)
    result = analyze(phases[0], mach=c.mach, thresholds=Thresholds(0.0, c.min_margin, c.max_margin))
    vehicle = vehicle_of(phases[0], c.atmosphere)
    result = add_max_mach(result, c.rail_length, vehicle=vehicle)
    result = assess(result, rail_length=c.rail_length, wind_limit=c.wind_limit, staged=staged, vehicle=vehicle,
                    day=day, late_staging=late)
    return with_upper_stages(result, n, lambda k: phases[n - k], c)
