"""A sweep chunk's stability envelopes: the CP against α of every variant's α model on the envelope's grids,
worked out together (``aero.alpha.cp_rows``) and kept on each model where ``envelope._cp_on`` finds it.

Each variant's envelope (analyze's, at launch and burnout, and ``checks.assess``'s rail-exit state) then looks
only at what is kept: the coarse grid, and the fine grids where its states' margins cross the required margin
and 0, found here as ``envelope._states`` finds them. The α model, the launch and burnout mass properties and the
rail exit are made here as the assessment makes them, kept with the rocket (``alpha.kept_model``,
``mass.launch_and_burnout``) and its vehicle (``rail.rail_exit``), so it finds those too. What is not kept here
(a variant that fails, another CG) the per-variant code works out as ever.
"""
from __future__ import annotations

from . import envelope as env_mod
from .stability import Thresholds


def fill(variants) -> None:
    """Keep the envelope CP grids of ``variants`` [(rocket, vehicle or None, studies.assess.Conditions)]."""
    from . import mass
    from .aero.alpha import cp_rows, kept_model
    from .aero.barrowman import barrowman
    from .aero.lateral import lateral_area
    from .flight.rail import launch_in, rail_exit

    models, cgs = [], []
    for rocket, vehicle, c in variants:
        if rocket.incomplete:   # no envelope (analyze's rule)
            continue
        try:
            model = kept_model(rocket, c.mach, barrowman(rocket, c.mach), lateral_area(rocket))
            launch, burnout, _ = mass.launch_and_burnout(rocket)
            states = [launch.cg] if rocket.motor is None else [launch.cg, burnout.cg]
            if vehicle is not None and rocket.flies_whole:   # checks.assess's rail exit (its CG: another state)
                rail = rail_exit(rocket, launch_in(c.rail_length, vehicle), vehicle=vehicle)
                states += [rail.cg] if rail is not None else []
        except Exception:   # noqa: BLE001 — the assessment meets it again in its own place
            continue
        models.append(model)
        cgs.append((states, Thresholds(0.0, c.min_margin, c.max_margin).stable))
    todo = [m for m in models if ("envelope", 0) not in m.kept]
    _keep(todo, 0, cp_rows(todo, env_mod._angles((0,))))
    fine: dict[int, dict] = {}   # COARSE index → the models whose states cross there (by identity)
    for model, (states, required) in zip(models, cgs):
        coarse, d = model.kept[("envelope", 0)], model.reference_diameter
        for cg in states:
            margin = (coarse - cg) / d
            for level in (required, 0.0):
                i = env_mod._bracket(margin, level)
                if i and ("envelope", i) not in model.kept:
                    fine.setdefault(i, {})[id(model)] = model
    for i, group in fine.items():
        group = list(group.values())
        _keep(group, i, cp_rows(group, env_mod._angles((i,))))


def _keep(models, i: int, rows) -> None:
    """Each model's CP on grid ``i`` kept as ``envelope._cp_on`` keeps it (read-only)."""
    for model, cp in zip(models, rows):
        cp.setflags(write=False)
        model.kept[("envelope", i)] = cp
