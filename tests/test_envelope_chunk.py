"""A sweep chunk's envelope CP grids worked out together (envelope_chunk.py, aero.alpha.cp_rows) against each
rocket's own.

The independent numbers are the per-variant code's: the same variant built afresh and assessed alone. Every CP
grid the chunk keeps must be that rocket's α model's own on the grid (to 1e-12 relative; here to the last bit,
the rows being the same elementwise operations), and the assessment that finds them (its envelope, every check)
the fresh twin's. What the chunk does not cover (a variant that fails, an incomplete one) is left to it.
"""
from __future__ import annotations

import dataclasses
import tomllib

import numpy as np
import pytest

from windtunnel import envelope, envelope_chunk
from windtunnel.aero.alpha import alpha_model, cp_rows
from windtunnel.inputs import design
from windtunnel.studies import assess, sweep, vary

from conftest import EXAMPLES
from test_lateral_chunk import _pods as side_pods   # two side pods of one body tube each

OPTIONS = sweep.SweepOptions()


def datas(name: str, *fields) -> list[dict]:
    """The design data of example ``name`` with (field, values) pairs varied together, value by value."""
    data = tomllib.loads((EXAMPLES / f"{name}.toml").read_text())
    steps = [vary.parse_path(f) for f, _ in fields]
    return [vary.apply(data, steps, list(row)) for row in zip(*(values for _, values in fields))]


def built(name: str, variants: list[dict]) -> list:
    path = EXAMPLES / f"{name}.toml"
    return [design.from_dict(d, str(path), path.parent) for d in variants]


def assert_as_alone(rockets: list, twins: list, options=OPTIONS) -> list[int]:
    """``fill`` over ``rockets``, each then assessed as a sweep assesses it (its envelope's states, each check),
    against its fresh twin assessed alone; returns how many CP grids the chunk kept on each
    rocket's α models (at the analysis's Mach, and at the rail exit's) that it had not before."""
    vehicles = [assess.vehicle_for(r, options) for r in rockets]
    before = [grids(r) for r in rockets]
    envelope_chunk.fill([(r, v, options) for r, v in zip(rockets, vehicles)])
    kept = [len(grids(r) - b) for r, b in zip(rockets, before)]
    for rocket, vehicle, twin in zip(rockets, vehicles, twins):
        machs = [key[1] for key in rocket.kept if type(key) is tuple and key[0] == "alpha model"]
        for mach in machs:
            model = rocket.kept[("alpha model", mach)]
            own = alpha_model(twin, mach)
            for i in [key[1] for key in model.kept if key[0] == "envelope"]:
                np.testing.assert_allclose(model.kept[("envelope", i)], own.cp(envelope._angles((i,))),
                                           rtol=1e-12, atol=0)
        try:
            x = assess.assess(rocket, options, vehicle)
        except ValueError as exc:
            with pytest.raises(ValueError, match=str(exc)[:40]):
                assess.assess(twin, options)
            continue
        y = assess.assess(twin, options)
        a, b = x.to_dict(), y.to_dict()
        assert a["envelope"] == b["envelope"]
        assert a["checks"] == b["checks"] and a["ready"] == b["ready"]
        for s, t in zip(*(z.envelope.states if z.envelope else () for z in (x, y))):
            np.testing.assert_allclose(s.margin, t.margin, rtol=1e-12, atol=0)
    return kept


def grids(rocket) -> set:
    """(Mach, grid) of each CP grid kept on ``rocket``'s α models."""
    return {(key[1], grid[1]) for key, model in rocket.kept.items() if type(key) is tuple and key[0] == "alpha model"
            for grid in model.kept if grid[0] == "envelope"}


def test_a_sweep_of_fin_spans_as_each_alone():
    spans = datas("alpha", ("fins[0].span", [f"{v} mm" for v in np.linspace(10, 70, 12)]))
    rockets = built("alpha", spans)
    kept = assert_as_alone(rockets, built("alpha", spans))
    # at the analysis's Mach no state: the launch state there is replaced by the assessment's at the rail exit's Mach
    # (a crosswind meets it there), and no row weighs the burnout state's (nor reads analyze's CP at 90°)
    fine = []
    for rocket in rockets:   # the assessment's envelope worked out ahead: its model's states kept, those at rail exit
        rail = rocket.kept[("alpha model", rocket_rail_mach(rocket))]
        assert sorted(key[1] for key in rail.kept if key[0] == "state") == ["launch", "rail exit"]
        analysis = rocket.kept[("alpha model", OPTIONS.mach)]
        assert [key for key in analysis.kept if key[0] == "state"] == []
        assert ("barrowman fins", OPTIONS.mach) in rocket.kept   # analyze's Barrowman, its fins worked out together
        fine.append(len([key for key in rail.kept if key[0] == "envelope"]))
    assert all(kept) and any(k >= 3 for k in fine)   # the coarse grid, and the fine grids of the crossings


def rocket_rail_mach(rocket) -> float:
    """The rail exit's Mach of a variant the chunk assessed (OPTIONS' rail, in its air)."""
    from windtunnel.flight.rail import launch_in, rail_exit
    vehicle = assess.vehicle_for(rocket, OPTIONS)
    mach = rail_exit(rocket, launch_in(OPTIONS.rail_length, vehicle), vehicle=vehicle).mach
    assert mach != OPTIONS.mach
    return mach


def test_a_chunk_of_mixed_structures():
    """Fin counts 3 to 6 (rows of one kind of terms each), a variant with tube fins and one with pods (terms of
    other kinds), one past the Mach range covered (it fails) and one the model cannot assess (no envelope)."""
    counts = [3, 4, 5, 6, 2, 3]
    fields = (("fins[0].count", counts), ("fins[0].span", [f"{v} mm" for v in np.linspace(20, 60, len(counts))]))
    tube = {"count": 6, "length": 40, "diameter": 12, "thickness": 0.5, "position": 230, "material": "cardboard"}
    variants = datas("four_fin_cone", *fields) + [{**datas("four_fin_cone", *fields)[0], "tube_fins": [tube]}]
    rockets, twins = built("four_fin_cone", variants), built("four_fin_cone", variants)
    pods = side_pods()
    rockets[1], twins[1] = dataclasses.replace(rockets[1], pods=pods), dataclasses.replace(twins[1], pods=pods)
    unassessed = ("a part the model cannot assess (a test's)",)
    rockets[2] = dataclasses.replace(rockets[2], incomplete=unassessed)
    twins[2] = dataclasses.replace(twins[2], incomplete=unassessed)
    kept = assert_as_alone(rockets, twins)
    assert kept[2] == 0 and all(k for i, k in enumerate(kept) if i != 2)
    fast = dataclasses.replace(OPTIONS, mach=9.0)   # past the Mach range: barrowman refuses, in the chunk too
    assert assert_as_alone(rockets[:1], twins[:1], fast) == [0]


def test_variants_sharing_a_motor_mount_keep_their_own_mass_properties():
    """The chunk makes the motor's part at burnout once for the variants that share a motor mount (as a sweep's
    do): each rocket's launch and burnout mass properties are its fresh twin's, alone; a variant with a mount of
    its own (the motor further forward) gets its own."""
    from windtunnel import mass
    variants = datas("four_fin_cone", ("fins[0].count", [3, 4, 5, 4]),
                     ("fins[0].span", ["20 mm", "30 mm", "40 mm", "50 mm"]))
    rockets, twins = built("four_fin_cone", variants), built("four_fin_cone", variants)
    shared = rockets[0].motor
    moved = dataclasses.replace(shared, x_aft=shared.x_aft - 0.02)
    rockets = [dataclasses.replace(r, motor=shared if i < 3 else moved) for i, r in enumerate(rockets)]
    twins = [dataclasses.replace(t, motor=dataclasses.replace(t.motor, x_aft=moved.x_aft)) if i == 3 else t
             for i, t in enumerate(twins)]
    assert all(assert_as_alone(rockets, twins))
    for rocket, twin in zip(rockets, twins):
        assert rocket.kept["launch and burnout"] == mass.launch_and_burnout(twin)[:2]
    assert rockets[3].kept["launch and burnout"][1].cg != rockets[2].kept["launch and burnout"][1].cg


def test_rows_of_models_of_different_kinds_are_each_model_s_own():
    """cp_rows over models of several kinds of terms, on a grid with α = 0 (the CP there its limit) and on one of
    reversed flow beyond 90° (the terms mirrored), each row as the model's own cn_and_cp."""
    spans = datas("four_fin_cone", ("fins[0].count", [3, 4, 2, 4]), ("fins[0].span", ["20 mm", "30 mm", "40 mm",
                                                                                      "50 mm"]))
    models = [alpha_model(r) for r in built("four_fin_cone", spans)]
    for alpha in (np.radians(np.arange(0.0, 91.0, 5.0)), np.radians(np.linspace(80.0, 170.0, 7))):
        for row, model in zip(cp_rows(models, alpha_angles(alpha)), models):
            np.testing.assert_array_equal(row, model.cp(alpha))


def alpha_angles(alpha):
    from windtunnel.aero.alpha import Angles
    return Angles(alpha)


def test_a_rows_assessment_makes_no_cp_at_90_and_is_the_full_one_otherwise():
    """A sweep's row (assess's summary=False) makes no CP at 90° (analyze's cp_high_alpha, which no row reads): its
    checks, go / no-go and envelope are those of the assessment analyze makes, which has it (its coarse CP's last
    point)."""
    rocket, twin = built("alpha", datas("alpha", ("fins[0].span", ["41 mm"])) * 2)
    row, full = assess.assess(rocket, OPTIONS, summary=False), assess.assess(twin, OPTIONS)
    assert "cp_high_alpha" not in row.extras
    assert full.extras["cp_high_alpha"] == float(alpha_model(twin, OPTIONS.mach).cp(envelope.COARSE)[-1])
    assert [c.to_dict() for c in row.checks] == [c.to_dict() for c in full.checks] and row.ready == full.ready
    assert row.envelope.to_dict() == full.envelope.to_dict()
