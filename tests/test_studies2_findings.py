"""Findings of the second studies tester: a range's count over the sweep's cap refused before its values are made,
and the dispersion margin histogram's bins meeting at the required margin."""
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
