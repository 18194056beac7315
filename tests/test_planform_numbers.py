"""``model.keep_planform_numbers``: what a sweep chunk's fin sets keep of their planforms, worked out together,
against each set's own (a fresh twin's), to the bit and of the same type."""
from __future__ import annotations

import dataclasses

import numpy as np

from windtunnel.model import FinSet, keep_planform_numbers

NUMBERS = ("span", "root_chord", "x_aft", "x_fore")


def fin_sets() -> list[FinSet]:
    """Trapezoids, a triangle, an ellipse's outline, a forward-swept tip, a planform touching the root once only,
    an np.float64 root position (as the reader's default is), and one set twice."""
    phi = np.linspace(0.0, np.pi, 41)
    ellipse = tuple((0.03 * (1 - np.cos(p)), 0.04 * np.sin(p)) for p in phi)
    planforms = [((0.0, 0.0), (0.02, s), (0.05, s), (0.05, 0.0)) for s in np.linspace(0.03, 0.06, 5)]
    forward = ((0.0, 0.0), (-0.01, 0.03), (0.0, 0.03), (0.04, 0.0))
    planforms += [((0.0, 0.0), (0.03, 0.04), (0.05, 0.0)), ellipse, forward, ((0.0, 0.0), (0.02, 0.02), (0.04, 1e-3))]
    sets = [FinSet(name="f", count=3, planform=tuple(map(tuple, p)), x_root_le=0.25 + 0.001 * i, thickness=0.002,
                   body_radius=0.012) for i, p in enumerate(planforms)]
    sets.append(dataclasses.replace(sets[0], x_root_le=np.float64(0.27) - np.float64(0.05)))
    return sets + [sets[1]]


def test_the_numbers_kept_together_are_each_sets_own():
    together = fin_sets()
    keep_planform_numbers(together)
    for fins in together:
        alone = dataclasses.replace(fins)   # a fresh twin: nothing kept
        assert "points" in fins.__dict__
        assert np.array_equal(fins.points, alone.points) and not fins.points.flags.writeable
        for name in NUMBERS:
            got, own = getattr(fins, name), getattr(alone, name)
            assert got == own and type(got) is type(own), (name, got, own)


def test_a_set_with_its_numbers_already_is_left_as_it_is():
    fins = fin_sets()[0]
    points = fins.points
    keep_planform_numbers([fins])
    assert fins.points is points


def test_a_sweep_chunks_fin_sets_have_their_numbers_worked_out_together_first(monkeypatch):
    """Nothing asks a chunk's fin sets their extents one by one before the chunk works them out together (the
    refusal of what analyze refuses, which asks them, comes after), and a refused variant is still refused."""
    import tomllib

    from windtunnel import model
    from windtunnel.studies import sweep, vary

    from conftest import EXAMPLES

    asked = []
    kept = model.keep_planform_numbers

    def together(fin_sets):
        asked.extend("points" in f.__dict__ for f in fin_sets)
        kept(fin_sets)
    monkeypatch.setattr(model, "keep_planform_numbers", together)
    path = EXAMPLES / "alpha.toml"
    data = tomllib.loads(path.read_text())
    step = vary.parse_path("fins[0].span")
    spans = [f"{30 + i} mm" for i in range(10)] + ["50 m"]   # the last: fins the size of a house, refused
    rows = sweep.chunk_rows([vary.apply(data, [step], [s]) for s in spans], str(path), sweep.SweepOptions())
    assert len(asked) == 11 and not any(asked)
    assert all("error" not in row for row in rows[:-1]) and "error" in rows[-1]
