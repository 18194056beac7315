"""A sweep chunk's stability envelopes worked out together: the CP against α of every variant's α model on the
envelope's grids (``aero.alpha.cp_rows``), then each state's margin and critical angles as rows of arrays, kept
on each model where ``envelope._states`` finds them (``envelope.state_key``, ``_cp_on``).

Each variant's envelope (``checks.assess``'s: at launch and rail exit on the α model at the rail exit's Mach, at
burnout on analyze's at its Mach; without a rail exit analyze's, at launch and burnout at its Mach) is then the
states kept (of analyze's that checks.assess replaces only the burnout state stands, which no row weighs: it is
left to be worked out if asked; nor does a row read that model's CP at 90°, which analyze shows). They are
worked out here by ``envelope._states``'s operations, elementwise on rows (so to the last bit): the margin on the
coarse grid, the coarse index where it first falls below the required margin and 0, the fine grid there, and the
crossing interpolated between its two fine points. The α models, the launch and burnout mass properties and the
rail exit are made here as the assessment makes them (Barrowman at the analysis's Mach: ``barrowman.keep_cps``
for them all), kept with the rocket (``alpha.kept_model``, ``alpha.at_mach``, ``mass.launch_and_burnout``) and its
vehicle (``rail.rail_exit``), so it finds those too. What is not kept here (a variant that fails, another CG) the
per-variant code works out as ever.
"""
from __future__ import annotations

import numpy as np

from . import envelope as env_mod
from . import mass
from .aero.alpha import at_mach, cp_rows, keep_shadows_ahead, kept_model
from .aero.barrowman import barrowman, keep_cps
from .aero.lateral import lateral_area
from .flight.rail import launch_in, rail_exit
from .stability import Thresholds


def fill(variants) -> None:
    """Keep the envelope states of ``variants`` [(rocket, vehicle or None, studies.assess.Conditions)]."""
    keep_shadows_ahead([rocket for rocket, _, _ in variants])   # the α models' fin shadows (several sets)
    keep_cps([(rocket, c.mach) for rocket, _, c in variants])   # Barrowman at the analysis's Mach, together
    models, states = [], []   # states: (model's index, state, CG, the required margin)
    motors: dict = {}   # id(motor mount) → (the mount, its part at burnout), shared by the variants that share it
    for rocket, vehicle, c in variants:
        required = Thresholds(0.0, c.min_margin, c.max_margin).stable
        for model, cgs in _states_of(rocket, vehicle, c, motors):
            states += [(len(models), name, cg, required) for name, cg in cgs]
            models.append(model)
    if not states:
        return
    stated = {id(models[k]) for k, _, _, _ in states}
    todo = [m for m in models if ("envelope", 0) not in m.kept and id(m) in stated]
    _keep(todo, 0, cp_rows(todo, env_mod._angles((0,))))
    which = np.array([k for k, _, _, _ in states])
    cg, required = np.array([s[2] for s in states]), np.array([s[3] for s in states])
    d = np.array([m.reference_diameter for m in models])[which]
    margin = (np.stack([models[k].kept[("envelope", 0)] for k in which.tolist()]) - cg[:, None]) / d[:, None]
    margin.setflags(write=False)   # each state's row, shared as kept
    brackets = [_bracket(margin, level) for level in (required, np.zeros(len(states)))]
    fine: dict[int, dict] = {}   # COARSE index → the models whose states cross there (by identity)
    for i, k in zip(np.concatenate(brackets).tolist(), which.tolist() * 2):
        if i > 0 and ("envelope", i) not in models[k].kept:
            fine.setdefault(i, {})[id(models[k])] = models[k]
    for i, group in fine.items():
        group = list(group.values())
        _keep(group, i, cp_rows(group, env_mod._angles((i,))))
    limit, unstable = (_crossings([models[k] for k in which.tolist()], i, cg, d, level)
                       for i, level in zip(brackets, (required, np.zeros(len(states)))))
    for n, (k, name, x, need) in enumerate(states):
        models[k].kept[env_mod.state_key(name, x, need)] = env_mod.StateEnvelope(name, float(x), margin[n],
                                                                                 limit[n], unstable[n])


def _states_of(rocket, vehicle, c, motors: dict) -> list:
    """[(an α model, [(state, CG)])] of a variant's envelopes as its assessment makes them: analyze's at its Mach,
    and with a rail exit checks.assess's at the rail exit's Mach, the rail exit's state added, which replaces it
    (analyze's then has no states asked) (none: it has no envelope, or fails on the way: it meets that again in
    its own place). ``motors``: the burnout motor parts of
    the chunk so far (``_burnout_motor``)."""
    if rocket.incomplete:   # no envelope (analyze's rule)
        return []
    try:
        model = kept_model(rocket, c.mach, barrowman(rocket, c.mach), lateral_area(rocket))
        launch, burnout, _ = mass.launch_and_burnout(rocket, _burnout_motor(rocket, motors))
        cgs = [("launch", launch.cg)] if rocket.motor is None else [("launch", launch.cg), ("burnout", burnout.cg)]
        if vehicle is not None and rocket.flies_whole:   # checks.assess's rail exit, after the launch
            rail = rail_exit(rocket, launch_in(c.rail_length, vehicle), vehicle=vehicle)
            if rail is not None:   # analyze's envelope replaced: none of its states is asked (a crosswind meets
                # the launch and the rail exit at rail exit, on the model at its Mach; a row weighs no other)
                met = [(name, cg) for name, cg in cgs if name in env_mod.AT_RAIL_EXIT]
                return [(model, []), (at_mach(model, rocket, rail.mach), [*met, ("rail exit", rail.cg)])]
    except Exception:   # noqa: BLE001
        return []
    return [(model, cgs)]


def _burnout_motor(rocket, motors: dict):
    """``mass.motor_part`` of ``rocket`` at burnout, made once for the variants that share its motor mount (it is
    a function of the mount alone; held with the mount, so its id is not reused); None without a motor."""
    mount = rocket.motor
    if mount is None:
        return None
    found = motors.get(id(mount))
    if found is None:
        found = motors[id(mount)] = (mount, mass.motor_part(rocket, mount.motor.burn_time))
    return found[1]


def _keep(models, i: int, rows) -> None:
    """Each model's CP on grid ``i`` kept as ``envelope._cp_on`` keeps it (read-only)."""
    for model, cp in zip(models, rows):
        cp.setflags(write=False)
        model.kept[("envelope", i)] = cp


def _bracket(margin: np.ndarray, level: np.ndarray) -> np.ndarray:
    """``envelope._bracket`` of each row against its ``level``: the first index below it, -1 where none is."""
    held = margin >= level[:, None]
    first = held.argmin(axis=1)
    return np.where(held[np.arange(len(held)), first], -1, first)


def _crossings(models, brackets: np.ndarray, cg: np.ndarray, d: np.ndarray, level: np.ndarray) -> list:
    """``envelope._crossing`` of each row (its model, COARSE bracket, CG, diameter and level): None where it has
    no bracket, 0 at the first coarse point, else refined on the fine grid kept there, interpolated."""
    out: list = [None if i < 0 else 0.0 for i in brackets.tolist()]
    rows = np.flatnonzero(brackets > 0)
    if not len(rows):
        return out
    at = brackets[rows].tolist()
    fine = np.stack([env_mod._grid(i) for i in at])
    m = (np.stack([models[r].kept[("envelope", i)] for r, i in zip(rows.tolist(), at)]) - cg[rows, None]) \
        / d[rows, None]
    j = _bracket(m, level[rows])
    j = np.where(j < 0, env_mod.FINE - 1, np.maximum(j, 1))
    n = np.arange(len(rows))
    a0, a1, m0, m1 = fine[n, j - 1], fine[n, j], m[n, j - 1], m[n, j]
    with np.errstate(divide="ignore", invalid="ignore"):
        between = a0 + (m0 - level[rows]) * (a1 - a0) / (m0 - m1)   # linear between the two fine points
    ends = ~(np.isfinite(m0) & np.isfinite(m1)) | (m0 == m1)
    for r, x in zip(rows.tolist(), np.where(ends, a1, between).tolist()):
        out[r] = x
    return out
