"""Findings of a later studies tester: a range's count over the sweep's cap refused before its values are made,
the dispersion margin histogram's bins meeting at the required margin, a --cg read as a balance point, a staged
design's misspelt table."""
from __future__ import annotations

import time
import tomllib

import pytest

from windtunnel.errors import InputError
from windtunnel.studies import vary

from conftest import EXAMPLES


def test_a_range_count_over_the_cap_is_refused_before_its_values_are_made():
    """'fins[0].span=20:70:20000000' made and checked each of its 2·10⁷ values (77 s, GBs) before the grid's
    product was refused; an extra zero or two held the terminal for many minutes."""
    path = EXAMPLES / "alpha.toml"
    data = tomllib.loads(path.read_text())
    start = time.process_time()
    with pytest.raises(InputError) as caught:
        vary.parse("fins[0].span=20:70:1000001", data, str(path))
    assert "1,000,001 is outside 1–1,000,000 (variants in one sweep" in str(caught.value)
    assert time.process_time() - start < 0.5   # (the old code took seconds to make the million values)
    assert len(vary.parse("fins[0].span=20:70:1000", data, str(path)).values) == 1000


def test_the_margin_histograms_bars_meet_at_the_required_margin():
    """60 flights, 49 below 1 cal (its title: 81.7 %): the bars left of the red line added to 50, the bins laid by
    the data's range alone (0.802–1.008 cal held a 1.001 cal flight). Its bins now meet at the required margin."""
    import numpy as np
    from windtunnel.present.dispersion_plot import bins
    rng = np.random.default_rng(5)
    for required in (1.0, 1.5, 0.184):
        values = list(rng.uniform(0.184, 1.42, 60)) + [required, 1.001]
        edges = bins(values, required)
        counts, edges = np.histogram(values, edges)
        assert edges[0] <= min(values) and edges[-1] >= max(values) and len(counts) in range(5, 42)
        left = counts[edges[1:] <= required + 1e-12].sum()
        assert left == sum(v < required for v in values)
    assert bins([2.0] * 30, 1.0) == 5 and bins([0.5, 0.7] * 30, 1.0) == 6   # (the line outside the bars: as before)


def test_a_cg_read_as_analyzes_balance_point_is_refused_with_the_shift_it_means(run_cli):
    """analyze --cg 190 is a balance point 190 mm from the nose; dispersion's --cg 190 shifts the CG by 190 mm, and
    was refused as "the launch CG, 374.3 mm is outside this 270.0 mm rocket" with no word of which it reads."""
    code, out, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "2", "--workers", "1", "--cg", "190")
    assert code == 2 and out == ""
    assert ('--cg shifts the computed CG, 184.3 mm: a balance point measured at 190.0 mm is --cg "+5.692 mm"'
            in err), err
    code, _, err = run_cli("dispersion", EXAMPLES / "alpha.toml", "-n", "2", "--workers", "1", "--cg", "+190 mm")
    assert code == 2 and "a balance point" not in err   # (a signed one is a shift as typed)


def test_a_slip_of_a_table_name_in_a_staged_design_is_named_as_the_table_it_almost_is():
    """two_stage.toml, 'stages[0].fins[0].span' (or 'lauch.wind') was told to write 'stage[0].stages[0].fins[0].span',
    a path that is further off; a part's table outside the stages still points into the first stage."""
    path = EXAMPLES / "two_stage.toml"
    data = tomllib.loads(path.read_text())
    for typed, meant in (("stages[0].fins[0].span", "stage[0].fins[0].span"), ("lauch.wind", "launch.wind"),
                         ("fins[0].span", "stage[0].fins[0].span: the first [[stage]], the top")):
        with pytest.raises(InputError) as caught:
            vary.parse(f"{typed}=30,40", data, str(path))
        assert meant in str(caught.value) and "stage[0].stages" not in str(caught.value), str(caught.value)
