"""Findings of the second studies tester: a --vary that an option overrides, dispersion's probabilities with their
sample counts, the dispersion plot's titles, batch's dangling links."""
from __future__ import annotations

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def test_a_varied_rail_length_with_rail_given_is_refused(run_cli):
    """--rail "1 m" flew every row on 1 m: the 0.3 m and 2 m rows both read rail exit 19.8 m/s, no warning, where
    each alone gives 11.6 m/s (warned) and 31.3 m/s."""
    code, out, err = run_cli("sweep", ALPHA, "--vary", "launch.rail_length=0.3 m,2 m", "--rail", "1 m",
                             "--workers", "1")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "--vary launch.rail_length" in err and "--rail 1 m sets every variant's rail" in err
