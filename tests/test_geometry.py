"""Shared geometry against plain, independent computations."""
import numpy as np
import pytest

from windtunnel.geometry import union_length


def merged_length(intervals) -> float:
    """The length a set of (lo, hi) intervals covers, by the textbook merge: sort by start, join overlaps."""
    total, start, end = 0.0, None, None
    for lo, hi in sorted((lo, hi) for lo, hi in intervals if hi > lo):
        if end is None or lo > end:
            total += 0.0 if end is None else end - start
            start, end = lo, hi
        else:
            end = max(end, hi)
    return total + (0.0 if end is None else end - start)


@pytest.mark.parametrize("count", [0, 1, 3, 9, 17])
def test_union_length_is_the_merged_length(count):
    """Rows of overlapping, nested, repeated, empty and NaN (absent) intervals, as the roll search and the
    mesh outline pass them, against a merge written out in Python."""
    rng = np.random.default_rng(count)
    lo = rng.normal(size=(6, 50, count))
    hi = lo + rng.exponential(size=lo.shape) * rng.choice([1.0, -0.1], size=lo.shape)   # some empty
    if count > 1:
        lo[:, :10, 1], hi[:, :10, 1] = lo[:, :10, 0], hi[:, :10, 0]     # a repeated interval (mirrored fins)
    absent = rng.random(lo.shape) < 0.2
    lo[absent], hi[absent] = np.nan, np.nan
    got = union_length(lo, hi)
    assert got.shape == lo.shape[:-1]
    for i, j in np.ndindex(*got.shape):
        row = [(a, b) for a, b in zip(lo[i, j], hi[i, j]) if not np.isnan(a)]
        assert got[i, j] == pytest.approx(merged_length(row), rel=1e-12, abs=1e-15)


def test_slice_intervals_are_the_crossings_level_by_level():
    """geometry.slice_intervals (each edge's crossing levels found as a run of the sorted levels) against the
    crossings worked out level by level in Python: star-shaped, non-convex polygons, levels unsorted, repeated
    and outside, along either axis; each row's crossings sorted and paired, unused slots NaN."""
    from windtunnel.geometry import slice_intervals

    rng = np.random.default_rng(7)
    for _ in range(60):
        n = int(rng.integers(3, 40))
        angle = np.sort(rng.uniform(0.0, 2 * np.pi, n))
        radius = rng.uniform(0.2, 1.0, n)
        points = np.column_stack([radius * np.cos(angle), radius * np.sin(angle)])
        levels = rng.uniform(-1.2, 1.2, int(rng.integers(1, 30)))
        levels = np.concatenate([levels, levels[:2]])
        for axis in (0, 1):
            starts, ends = slice_intervals(points, levels, axis=axis)
            for row, level in enumerate(levels):
                found = []
                for i in range(n):
                    a, b = points[i], points[(i + 1) % n]
                    if min(a[axis], b[axis]) < level < max(a[axis], b[axis]):
                        t = (level - a[axis]) / (b[axis] - a[axis])
                        found.append(a[1 - axis] + t * (b[1 - axis] - a[1 - axis]))
                found = sorted(found)[: 2 * starts.shape[1]]
                pairs = len(found) // 2
                assert np.allclose(starts[row, :pairs], found[0:2 * pairs:2], rtol=0, atol=1e-12)
                assert np.allclose(ends[row, :pairs], found[1:2 * pairs:2], rtol=0, atol=1e-12)
                assert np.isnan(starts[row, pairs:]).all() and np.isnan(ends[row, pairs:]).all()


def sorted_sum(lo: list, hi: list) -> float:
    """A row's union length as the sort's path works it, written out in Python: in order of start (ties in their
    order), each interval's reach past the ones before it, added left to right (NaN: an absent interval)."""
    a = [np.inf if np.isnan(v) else v for v in lo]
    b = [-np.inf if np.isnan(v) else v for v in hi]
    total, reach = 0.0, -np.inf
    for j in sorted(range(len(a)), key=lambda j: a[j]):
        covered = max(b[j] - max(a[j], reach), 0.0)
        total += covered if np.isfinite(covered) else 0.0
        reach = max(reach, b[j])
    return total


@pytest.mark.parametrize("count", [2, 4, 7])
def test_union_length_of_few_intervals_is_the_sorted_sum_to_the_bit(count):
    """Rows of fewer intervals than geometry.FEW, worked out column by column, against the sum written out in
    Python as the sort's path works it: in order of start (ties in their order), each interval's reach past the
    ones before it, added left to right; ties and repeats among them."""
    rng = np.random.default_rng(count)
    lo = np.round(rng.normal(size=(400, count)), 1)
    hi = lo + np.round(rng.exponential(size=lo.shape), 1) * rng.choice([1.0, -0.1], size=lo.shape)
    absent = rng.random(lo.shape) < 0.2
    lo[absent], hi[absent] = np.nan, np.nan
    got = union_length(lo, hi)
    for row, (a, b) in enumerate(zip(lo.tolist(), hi.tolist())):
        assert got[row] == sorted_sum(a, b)


def test_the_sorting_networks_sort_every_column_of_zeros_and_ones():
    """geometry._NETWORKS: by the 0–1 principle (Knuth, TAOCP vol. 3, 5.3.4) a comparator network that sorts
    every sequence of 0s and 1s sorts every sequence."""
    from itertools import product

    from windtunnel.geometry import FEW, _NETWORKS

    assert sorted(_NETWORKS) == list(range(2, FEW))
    for n, network in _NETWORKS.items():
        for bits in product((0, 1), repeat=n):
            v = list(bits)
            for i, j in network:
                if v[j] < v[i]:
                    v[i], v[j] = v[j], v[i]
            assert v == sorted(v), (n, bits)


@pytest.mark.parametrize("count", [2, 3, 5, 6])
def test_union_of_columns_is_the_sorted_sum_to_the_bit_with_ties_zeros_and_infinities(count):
    """geometry.union_of_columns (columns put in order by a sorting network, rows with equal starts by the stable
    order) against the sum written out in Python in order of start, ties in their order: starts equal, repeated
    intervals, +0 and −0, infinite ends and absent (NaN) intervals among them."""
    from windtunnel.geometry import union_of_columns

    rng = np.random.default_rng(10 + count)
    lo = np.round(rng.normal(size=(3000, count)), 1)
    hi = lo + np.round(rng.exponential(size=lo.shape), 1) * rng.choice([1.0, -0.1], size=lo.shape)
    lo[rng.random(lo.shape) < 0.05] = -0.0
    lo[rng.random(lo.shape) < 0.02] = -np.inf
    hi[rng.random(lo.shape) < 0.02] = np.inf
    lo[:50, 1], hi[:50, 1] = lo[:50, 0], hi[:50, 0]   # repeated intervals
    absent = rng.random(lo.shape) < 0.15
    lo[absent], hi[absent] = np.nan, np.nan
    exact = np.abs(lo) > 0.6   # most rows' starts apart (the network's order), the others tied somewhere
    lo[exact] += rng.random(exact.sum()) * 1e-3
    with np.errstate(invalid="ignore"):   # (inf − inf: an infinite interval's reach past an infinite one)
        got = union_of_columns(list(lo.T), list(hi.T))
    for row, (a, b) in enumerate(zip(lo.tolist(), hi.tolist())):
        assert got[row] == sorted_sum(a, b), row


def test_same_crossings_counts_the_levels_under_each_vertex():
    """geometry.same_crossings (levels in order: the first row's counts tested row by row) against its definition:
    rows all alike, or in every row the same number of levels under each vertex and none on one."""
    from windtunnel.geometry import same_crossings

    rng = np.random.default_rng(5)
    for _ in range(3000):
        n, p, levels = int(rng.integers(1, 5)), int(rng.integers(1, 7)), int(rng.integers(0, 8))
        heights = np.round(rng.normal(size=(1, p)) * 2) / 2 + np.round(rng.normal(size=(n, p)) * rng.random()) / 4
        at = np.sort(np.round(rng.normal(size=(1, levels)) * 4) / 4, axis=1) + (rng.random((n, 1)) < 0.3) / 4
        under = (at[:, None, :] < heights[:, :, None]).sum(axis=-1)
        on = (at[:, None, :] == heights[:, :, None]).any()
        alike = (heights == heights[0]).all() and (at == at[0]).all()
        assert same_crossings(heights, at) == (alike or (not on and bool((under == under[0]).all())))


def test_an_outline_is_its_tuple_of_points():
    """geometry.Outline (an elliptical fin's: its hash and array kept) against the plain tuple of its points:
    equal, of one hash, the same array (a copy where asked for, the kept one read-only), pickled as its points."""
    import pickle

    from windtunnel.geometry import Outline

    points = np.array([[0.0, 0.0], [0.01, 0.02], [0.03, 0.025], [0.05, 0.0]])
    plain = tuple(map(tuple, points.tolist()))
    for outline in (Outline.of_points(points.copy()), Outline(plain)):
        assert outline == plain and hash(outline) == hash(plain) and hash(outline) == hash(outline)
        kept = np.asarray(outline, dtype=float)
        assert np.array_equal(kept, np.array(plain)) and not kept.flags.writeable
        copied = np.array(outline)
        copied[0, 0] = 1.0
        assert outline[0] == (0.0, 0.0) and np.asarray(outline)[0, 0] == 0.0
        assert np.array_equal(np.array([outline, outline]), np.array([plain, plain]))
        again = pickle.loads(pickle.dumps(outline))
        assert type(again) is Outline and again == plain and np.array_equal(np.asarray(again), kept)
