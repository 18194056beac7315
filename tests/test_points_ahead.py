"""Barrowman's CP at a sweep chunk's rail-exit, max-Mach and max-q Machs and the CG at the last two's instants,
worked out together (aero/barrowman.keep_cps, flight/max_mach.keep_cgs and keep_ahead) against each rocket's own.

The independent numbers are the per-rocket ones: the same variant built afresh, ``barrowman(rocket, mach).cp``
and ``max_mach.cg_at(rocket, t)`` worked out alone. The chunk's must be them to 1e-12 relative (here to the last
bit: the rows are the same elementwise operations), and what the chunk does not cover (a roll searched for 1 or 2
fins, pods, a Mach past the range covered, fins too stubby for the supersonic CP past Mach 0.5, a Mach that is not
a plain float, no motor) must be left to the per-rocket code.
"""
from __future__ import annotations

import dataclasses
import tomllib

import numpy as np
import pytest

from windtunnel.aero.barrowman import barrowman, barrowman_cp, keep_cps
from windtunnel.flight import max_mach
from windtunnel.flight.rail import exit_mach, launch_in, rail_exit
from windtunnel.inputs import design
from windtunnel.studies import assess, sweep, vary

from conftest import EXAMPLES
from test_lateral_chunk import _pods as side_pods   # two side pods of one body tube each


def rockets(name: str, *fields, extra: list[dict] = ()) -> list:
    path = EXAMPLES / f"{name}.toml"
    data = tomllib.loads(path.read_text())
    steps = [vary.parse_path(f) for f, _ in fields]
    datas = [vary.apply(data, steps, list(row)) for row in zip(*(values for _, values in fields))]
    extra = [{k: v for k, v in {**data, **e}.items() if v is not None} for e in extra]   # None: left out
    return [design.from_dict(d, str(path), path.parent) for d in datas + extra]


def test_a_mixed_chunk_as_each_alone():
    """Fin counts 3 to 6 (and 2: its roll searched), tube fins, pods, fins too stubby for the supersonic CP, Machs
    subsonic, transonic and supersonic for the fins' CNα and CP, and past the range covered."""
    counts = [3, 4, 5, 6, 2, 4, 3, 4]
    spans = [f"{v} mm" for v in np.linspace(20, 60, len(counts) - 1)] + ["4 mm"]
    fields = (("fins[0].count", counts), ("fins[0].span", spans))
    tube = {"count": 6, "length": 40, "diameter": 12, "thickness": 0.5, "position": 230, "material": "cardboard"}
    chunk = rockets("four_fin_cone", *fields, extra=[{"tube_fins": [tube]}])
    alone = rockets("four_fin_cone", *fields, extra=[{"tube_fins": [tube]}])
    pods = side_pods()
    chunk[5], alone[5] = dataclasses.replace(chunk[5], pods=pods), dataclasses.replace(alone[5], pods=pods)
    machs = [0.0, 0.12, 0.3, 0.5, 0.61, np.float64(0.2), 0.9, 0.95, 1.2, 1.5, 1.56, 1.99, 2.0, 2.7, 3.0, 3.2]
    keep_cps([(r, m) for r in chunk for m in machs])
    for r, twin in zip(chunk, alone):
        for m in machs:
            covered = ("barrowman cp", m) in r.kept
            stubby = r.fins[0].span < 0.005
            assert covered == (r.fins[0].count >= 3 and not r.pods and type(m) is float and m <= 3.0
                               and not (stubby and m > 0.5))
            if m > 3.0 or (stubby and m > 0.9):   # (stubby fins keep the quarter chord to Mach 0.9)
                with pytest.raises(ValueError):
                    barrowman(twin, m)
                continue
            if stubby and m > 0.5:   # not kept ahead (the chunk's rows take the supersonic CP), worked out alone
                assert barrowman(twin, m).cp == barrowman(r, m).cp
                continue
            cp, own = barrowman_cp(r, m), barrowman(twin, m).cp
            assert cp == pytest.approx(own, rel=1e-12, abs=0) and type(cp) is type(own)
            assert cp == own   # (the same operations: to the last bit)



def test_barrowman_at_a_mach_kept_ahead_is_each_alone():
    """Where keep_cps kept a rocket's fin sets at a Mach, ``barrowman`` there is summed of them: every component,
    the total slope and the CP are the rocket's own worked out alone, to the last bit."""
    counts = [3, 4, 5, 6, 4]
    fields = (("fins[0].count", counts), ("fins[0].span", [f"{v} mm" for v in np.linspace(20, 60, len(counts))]))
    chunk, alone = rockets("four_fin_cone", *fields), rockets("four_fin_cone", *fields)
    machs = [0.0, 0.12, 0.3, 0.5, 0.61, 0.9, 0.95, 1.2, 1.5, 1.56, 1.99, 2.0, 2.7, 3.0]
    keep_cps([(r, m) for r in chunk for m in machs])
    for r, twin in zip(chunk, alone):
        for m in machs:
            assert ("barrowman fins", m) in r.kept
            got, own = barrowman(r, m), barrowman(twin, m)
            assert got == own and (got.cn_alpha, got.cp, got.roll) == (own.cn_alpha, own.cp, own.roll)
            assert [(c.name, c.kind, c.cn_alpha, c.cp, type(c.cn_alpha)) for c in got.components] == \
                [(c.name, c.kind, c.cn_alpha, c.cp, type(c.cn_alpha)) for c in own.components]
            assert [c.part for c in got.components] == [c.part for c in barrowman(r, m, 0.0).components]

def test_a_sweep_chunk_s_rows_with_the_cps_kept_ahead():
    """A chunk of the sweep, its variants' CPs at rail exit, max Mach and max q kept ahead (sweep.chunk_rows): each
    row is the row of the variant assessed alone."""
    path = EXAMPLES / "alpha.toml"
    data = tomllib.loads(path.read_text())
    datas = [vary.apply(data, [vary.parse_path("fins[0].span")], [f"{span} mm"]) for span in range(30, 36)]
    options = sweep.SweepOptions()
    together, alone = sweep.chunk_rows(datas, str(path), options), [sweep.variant_row(d, str(path), options)
                                                                    for d in datas]
    assert together == alone


def test_the_chunk_s_points_as_each_alone():
    """keep_ahead over a chunk of fin counts and spans, one variant with no motor and one its motor cannot lift:
    the CP at each rail exit, max Mach and max q and the CG at the last two as the fresh twin's, and each max-Mach
    point and rail exit the assessment makes from them as the twin's."""
    counts = [3, 4, 5, 6, 2, 4]
    fields = (("fins[0].count", counts), ("fins[0].span", [f"{v} mm" for v in np.linspace(20, 60, len(counts))]))
    data = tomllib.loads((EXAMPLES / "four_fin_cone.toml").read_text())
    extra = [{"motor": None}, {"mass": [{**data["mass"][0], "mass": 30000}]}]
    chunk, alone = (rockets("four_fin_cone", *fields, extra=extra) for _ in range(2))
    options = sweep.SweepOptions()
    vehicles = [assess.vehicle_for(r, options) for r in chunk]
    max_mach.keep_ahead([(r, options.rail_length, v) for r, v in zip(chunk, vehicles) if v is not None])
    for r, v, twin in zip(chunk, vehicles, alone):
        for key, value in r.kept.items():
            if isinstance(key, tuple) and key[0] == "barrowman cp":
                assert value == pytest.approx(barrowman(twin, key[1]).cp, rel=1e-12, abs=0)
            if isinstance(key, tuple) and key[0] == "cg at":
                assert value == pytest.approx(float(max_mach.cg_at(twin, key[1])), rel=1e-12, abs=0)
        if v is None:
            continue
        launch = launch_in(options.rail_length, v)
        assert (("barrowman cp", exit_mach(r, launch, v)) in r.kept) == (r.fins[0].count >= 3
                                                                         and exit_mach(r, launch, v) is not None)
        w = assess.vehicle_for(twin, options)
        assert rail_exit(r, launch, vehicle=v) == rail_exit(twin, launch_in(options.rail_length, w), vehicle=w)
        x = max_mach.add_max_mach(assess.analyze(r), options.rail_length, vehicle=v).extras
        y = max_mach.add_max_mach(assess.analyze(twin), options.rail_length, vehicle=w).extras
        assert (x.get("max_mach"), x.get("max_q")) == (y.get("max_mach"), y.get("max_q"))
