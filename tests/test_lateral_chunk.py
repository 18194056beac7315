"""A sweep chunk's lateral areas worked out together (aero/lateral_chunk.py) against each rocket's own.

The independent number is the per-rocket code's: the same variant built afresh, its ``lateral_area`` worked out
alone. The chunk's centroid, area and roll must be it to 1e-12 relative (here, to the last bit; another CPU's
vector code may round a row's sums apart), and what the chunk does not cover (tube fins or pods, a failed
variant, a group too small) must be left to it. Fin slices off the root (a tip past the root's trailing edge) and
fins on a body narrower than their root, whose intervals may start off the body, the chunk covers too.
"""
from __future__ import annotations

import dataclasses
import tomllib

import numpy as np
import pytest

from windtunnel import geometry
from windtunnel.aero import lateral, lateral_chunk, roll_search
from windtunnel.inputs import design
from windtunnel.studies import vary

from conftest import EXAMPLES

N = lateral_chunk.SMALLEST_GROUP + 1   # a group large enough to be worked out together


def variants(name: str, *fields) -> list:
    """The rockets of example ``name`` with (field, values) pairs varied together, value by value."""
    path = EXAMPLES / f"{name}.toml"
    data = tomllib.loads(path.read_text())
    steps = [vary.parse_path(f) for f, _ in fields]
    return [design.from_dict(vary.apply(data, steps, list(row)), str(path), path.parent)
            for row in zip(*(values for _, values in fields))]


def assert_as_alone(chunk: list, alone: list) -> list[bool]:
    """Each rocket of ``chunk`` (None: a failed variant) after ``fill`` has the lateral area its fresh twin in
    ``alone`` has worked out alone; returns which the chunk worked out."""
    lateral_chunk.fill(chunk)
    filled = [a is not None and lateral.KEPT in a.kept for a in chunk]
    for a, b in zip(chunk, alone):
        if a is not None:
            x, y = lateral.lateral_area(a), lateral.lateral_area(b)
            assert (x.centroid, x.area) == pytest.approx((y.centroid, y.area), rel=1e-12, abs=0)
            assert x.roll_angle == pytest.approx(y.roll_angle, rel=0, abs=1e-12)
    return filled


SPANS = [("alpha", "fins[0].span", 10, 70), ("four_fin_cone", "fins[0].span", 20, 50),
         ("big_vonkarman", "fins[0].span", 60, 140), ("supersonic", "fins[0].span", 40, 80),
         ("alpha", "fins[0].thickness", 0.5, 8)]
TIPS_PAST_THE_ROOT = [("alpha", "fins[0].root_chord", 30, 80, 4), ("four_fin_cone", "fins[0].sweep", 0, 50, 3)]


@pytest.mark.parametrize("name, field, low, high", SPANS)
def test_sweeps_of_the_bundled_examples_as_each_alone(name, field, low, high):
    values = [f"{v} mm" for v in np.linspace(low, high, N)]
    assert all(assert_as_alone(variants(name, (field, values)), variants(name, (field, values))))


@pytest.mark.parametrize("name, field, low, high, past", TIPS_PAST_THE_ROOT)
def test_the_variants_whose_tips_pass_the_root_as_each_alone(name, field, low, high, past):
    """A tip past the root's trailing edge (a short root, a long sweep): slices there start off the root, and
    their intervals off the body, whose union the chunk works out."""
    values = [f"{v} mm" for v in np.linspace(low, high, N)]
    chunk = variants(name, (field, values))
    assert sum(r.fins[0].points[:, 0].max() > r.fins[0].root_chord + 1e-12 for r in chunk) == past
    assert all(assert_as_alone(chunk, variants(name, (field, values))))


def test_a_chunk_of_mixed_structures():
    """Fin counts 3 to 6 (groups of their own), one variant with pods, one that failed, a group too small."""
    counts = [3, 4, 5, 6] * N + [2] * (N - 3)
    fields = (("fins[0].count", counts), ("fins[0].span", [f"{v} mm" for v in np.linspace(20, 60, len(counts))]))
    chunk, alone = variants("four_fin_cone", *fields), variants("four_fin_cone", *fields)
    chunk[1], alone[1] = dataclasses.replace(chunk[1], pods=_pods()), dataclasses.replace(alone[1], pods=_pods())
    chunk[2] = alone[2] = None
    filled = assert_as_alone(chunk, alone)
    assert filled == [c is not None and c.pods == () and c.fins[0].count != 2 for c in chunk]


def _pods():
    return design.from_dict({"component": [{"kind": "nose", "length": 0.05, "diameter": 0.025, "density": 1000},
                                           {"kind": "body", "length": 0.2, "diameter": 0.025, "thickness": 0.001,
                                            "density": 1000}],
                             "pod": [{"name": "side", "count": 2, "offset": 0.035, "position": 0.1,
                                      "component": [{"kind": "body", "length": 0.1, "diameter": 0.02,
                                                     "thickness": 0.001, "density": 700}]}]}).pods


def test_a_freeform_fin_whose_trailing_edge_comes_forward_below_the_tip():
    """The freeform example's tip reaches past its root's trailing edge: its slices there start off the root."""
    values = [f"{v} mm" for v in np.linspace(2, 4, N)]
    chunk = variants("freeform", ("fins[0].thickness", values))
    assert all(assert_as_alone(chunk, variants("freeform", ("fins[0].thickness", values))))


def test_freeform_fins_sliced_into_one_interval_in_some_variants_two_in_others():
    """The freeform fin's trailing-edge vertex moved forward past the root's end: a notch, whose slices have two
    intervals in some variants, one in the others, a group of both (each rocket's union over its own slots)."""
    path = EXAMPLES / "freeform.toml"
    data = tomllib.loads(path.read_text())

    def rocket(x):
        fin = {**data["fins"][0], "points": [[0, 0], [45, 40], [70, 55], [85, 55], [x, 20], [75, 0]]}
        return design.from_dict({**data, "fins": [fin]}, str(path), path.parent)
    xs = np.linspace(55, 82, N + 3)
    chunk = [rocket(x) for x in xs]
    slots = {geometry.slice_intervals(r.fins[0].points, r.fins[0].points[:, 0].min() + np.linspace(1e-3, 0.084, 200),
                                      axis=0)[0].shape[1] for r in chunk}
    assert slots == {1, 2}
    assert all(assert_as_alone(chunk, [rocket(x) for x in xs]))


def test_fins_on_a_boattail_narrower_than_their_root():
    """Elliptical fins moved onto the boattail: the body there is narrower than their root, so an interval may
    start off the body."""
    fields = (("fins[0].position", ["88 cm"] * N), ("fins[0].root_chord", ["10 cm"] * N),
              ("fins[0].span", [f"{v} mm" for v in np.linspace(40, 120, N)]))
    chunk = variants("big_vonkarman", *fields)
    assert all(r.fins[0].body_radius > r.body[-1].r_aft for r in chunk)
    assert all(assert_as_alone(chunk, variants("big_vonkarman", *fields)))


def test_a_chunk_of_mixed_structures_and_slices_off_the_root():
    """Fin counts 3 and 4 (groups of their own), tips past the root in some variants of each, one variant with
    pods, one that failed."""
    counts = [3, 4] * N
    fields = (("fins[0].count", counts), ("fins[0].sweep", [f"{v} mm" for v in np.linspace(0, 50, len(counts))]))
    chunk, alone = variants("four_fin_cone", *fields), variants("four_fin_cone", *fields)
    chunk[1], alone[1] = dataclasses.replace(chunk[1], pods=_pods()), dataclasses.replace(alone[1], pods=_pods())
    chunk[2] = alone[2] = None
    assert any(r.fins[0].points[:, 0].max() > r.fins[0].root_chord for r in chunk if r is not None)
    filled = assert_as_alone(chunk, alone)
    assert filled == [c is not None and c.pods == () for c in chunk]


def test_rockets_alike_in_value_worked_out_once():
    """Rockets the same in value (a staged sweep's spent booster, which a sustainer's field leaves alone): the first
    worked out alone, the others given its numbers with their own rocket; beside them a group of distinct spans, a
    variant with pods and one that failed."""
    spans = [f"{v} mm" for v in [40.0] * 3 + list(np.linspace(20, 60, N + 2)) + [30.0, 30.0]]
    fields = (("fins[0].span", spans),)
    chunk, alone = variants("four_fin_cone", *fields), variants("four_fin_cone", *fields)
    chunk[4], alone[4] = dataclasses.replace(chunk[4], pods=_pods()), dataclasses.replace(alone[4], pods=_pods())
    chunk[5] = alone[5] = None
    worked, own = [], lateral._lateral_area

    def counted(rocket):
        worked.append(rocket)
        return own(rocket)
    lateral._lateral_area = counted
    try:
        filled = assert_as_alone(chunk, alone)
    finally:
        lateral._lateral_area = own
    assert filled == [c is not None and c.pods == () for c in chunk]
    assert chunk[1].kept[lateral.KEPT].rocket is chunk[1]
    # the 40 mm ones and the 30 mm ones each once in the fill, the pods' one in the checks (and the fresh twins)
    assert sum(any(w is c for w in worked) for c in chunk) == 3


def test_a_search_that_refines_between_grid_rolls():
    """A single fin and a pair turned 30° from it: the shadow's least centroid lies between the grid's rolls and
    is found by the refinement rounds, the group's searches side by side."""
    path = EXAMPLES / "alpha.toml"
    data = tomllib.loads(path.read_text())
    fin = data["fins"][0]

    def rocket(span):
        return design.from_dict({**data, "fins": [{**fin, "count": 1, "span": span},
                                                  {**fin, "count": 2, "roll": 30, "span": 30}]}, str(path), path.parent)
    spans = np.linspace(35, 60, N)
    rounds, alone = [], roll_search.searching

    def searching(*args):   # roll_search.searching, counting the rolls it asks for
        search = alone(*args)
        asked = next(search)
        try:
            while True:
                rounds.append(asked)
                asked = search.send((yield asked))
        except StopIteration as found:
            return found.value
    chunk = [rocket(s) for s in spans]
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(roll_search, "searching", searching)
        lateral_chunk.fill(chunk)
    assert len(rounds) > 2 * N   # the first rolls, then a round or two of each search
    assert all(assert_as_alone(chunk, [rocket(s) for s in spans]))
