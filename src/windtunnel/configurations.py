"""The flight configurations of a multi-stage rocket: the full stack, then each upper stage after separation
(stages 1…k from the nose, as ``load(..., stage=k)`` reads them), each assessed for its own stability.

Used by ``analyze``, ``report`` and ``batch`` alike; ``checks.with_configurations`` then lets the worst of
them govern the verdict and the go / no-go, since a stack that is stable on the pad says nothing about the
sustainer that flies on alone.
"""
from __future__ import annotations


def label(k: int, n: int) -> str:
    """The name of the configuration of stages 1…k of an n-stage rocket."""
    return "full stack" if k == n else f"stages 1–{k} after separation" if k > 1 else "stage 1 after separation"


def each(n: int, load_stage, analyse, full=None) -> list:
    """[(label, Analysis)] from the full stack to stage 1 alone (empty for one stage); ``load_stage(k)``: the
    Rocket of stages 1…k (k = n: the whole stack); ``full``: the full stack's Analysis when already made."""
    if n < 2:
        return []
    top = full if full is not None else analyse(load_stage(n))
    if top.rocket.unlit:   # no motor lights on the pad (Rocket.unlit): nothing separates, no upper stage flies
        return []
    return [(label(n, n), top)] + [(label(k, n), analyse(load_stage(k))) for k in range(n - 1, 0, -1)]


def static(mach: float, min_margin: float, max_margin: float, margins_only: bool = False):
    """The analysis of an upper-stage configuration: static (launch = its ignition), no flight from a rail;
    ``margins_only``: ``analyze``'s (what ``checks.with_configurations`` reads of it: a study's row)."""
    def analyse(rocket):
        from .analysis import analyze
        from .stability import Thresholds
        return analyze(rocket, mach=mach, thresholds=Thresholds(0.0, min_margin, max_margin),
                       margins_only=margins_only)
    return analyse
