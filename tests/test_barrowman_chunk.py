"""Barrowman's CP at a sweep chunk's max-Mach and max-q Machs worked out together (aero/barrowman.keep_cps) against
each rocket's own ``barrowman``.

The independent number is the per-rocket build-up: the same variant built afresh, ``barrowman(rocket, mach).cp``
worked out alone. The chunk's must be it to 1e-12 relative (here to the last bit: the rows are the same
elementwise operations), and what the chunk does not cover (a roll searched for 1 or 2 fins, pods, a Mach past
0.5 where the fins' CP moves, a Mach that is not a plain float) must be left to ``barrowman``.
"""
from __future__ import annotations

import dataclasses
import tomllib

import numpy as np
import pytest

from windtunnel.aero.barrowman import barrowman, barrowman_cp, keep_cps
from windtunnel.inputs import design
from windtunnel.studies import sweep, vary

from conftest import EXAMPLES
from test_lateral_chunk import _pods as side_pods   # two side pods of one body tube each


def rockets(name: str, *fields, extra: list[dict] = ()) -> list:
    path = EXAMPLES / f"{name}.toml"
    data = tomllib.loads(path.read_text())
    steps = [vary.parse_path(f) for f, _ in fields]
    datas = [vary.apply(data, steps, list(row)) for row in zip(*(values for _, values in fields))]
    return [design.from_dict(d, str(path), path.parent) for d in datas + [{**data, **e} for e in extra]]


def test_a_mixed_chunk_as_each_alone():
    """Fin counts 3 to 6 (and 2: its roll searched), tube fins, pods, Machs in and past the range covered."""
    counts = [3, 4, 5, 6, 2, 4]
    fields = (("fins[0].count", counts), ("fins[0].span", [f"{v} mm" for v in np.linspace(20, 60, len(counts))]))
    tube = {"count": 6, "length": 40, "diameter": 12, "thickness": 0.5, "position": 230, "material": "cardboard"}
    chunk = rockets("four_fin_cone", *fields, extra=[{"tube_fins": [tube]}])
    alone = rockets("four_fin_cone", *fields, extra=[{"tube_fins": [tube]}])
    pods = side_pods()
    chunk[5], alone[5] = dataclasses.replace(chunk[5], pods=pods), dataclasses.replace(alone[5], pods=pods)
    machs = [0.0, 0.12, 0.3, 0.5, 0.61, np.float64(0.2)]
    keep_cps([(r, m) for r in chunk for m in machs])
    for r, twin in zip(chunk, alone):
        for m in machs:
            covered = ("barrowman cp", m) in r.kept
            assert covered == (r.fins[0].count >= 3 and not r.pods and type(m) is float and m <= 0.5)
            cp, own = barrowman_cp(r, m), barrowman(twin, m).cp
            assert cp == pytest.approx(own, rel=1e-12, abs=0) and type(cp) is type(own)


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
