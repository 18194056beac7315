"""One property, two tests: a few examples in the suite and many under ``pytest -m fuzz`` (the metamorphic tests)."""
from __future__ import annotations

import sys

import pytest
from hypothesis import given


def relation(fast, fuzz, **strategies):
    """The decorated check as a test with ``fast`` settings, and its twin ``…_fuzz`` (marked fuzz) with ``fuzz``
    settings in the same module, both drawing their arguments from ``strategies``."""
    def wrap(check):
        twin = pytest.mark.fuzz(fuzz(given(**strategies)(check)))
        setattr(sys.modules[check.__module__], check.__name__ + "_fuzz", twin)
        return fast(given(**strategies)(check))
    return wrap
