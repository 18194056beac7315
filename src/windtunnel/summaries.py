"""The short reprs of the Python API's results (a notebook prints a result's repr: a Flight's was 35 KB of arrays):
the verdict, the margins, the apogee, … in one line, and where the rest is (its fields, ``to_dict()``)."""
from __future__ import annotations

import functools
import math

MORE = "(.to_dict() for all)"


def _n(count: int, thing: str) -> str:
    return f"{count} {thing}{'' if count == 1 else 's'}"


def _m(value) -> str:
    """A length or a position, m, to the millimetre ("—" where not known)."""
    return "—" if value is None or not math.isfinite(value) else f"{value:.3f} m"


def _safe(summary):
    """``summary`` that never raises (a repr that fails hides the result in a notebook): the class name instead."""
    @functools.wraps(summary)
    def said(result) -> str:
        try:
            return summary(result)
        except Exception as exc:   # (a result with a field unset: its type and the fault, not a traceback)
            return f"<{type(result).__name__} ({type(exc).__name__} in its summary) {MORE}>"
    return said


def _cal(value: float) -> str:
    return f"{value:.2f} cal" if math.isfinite(value) else "— cal"


@_safe
def analysis(a) -> str:
    """An ``Analysis``: its go / no-go (``assess``'s) or the margins' verdict, the margins, the CG and CP."""
    head = f"{a.ready}, {a.verdict}" if a.ready else a.verdict
    if a.verdict == "incomplete":   # no margin judged (the README's rule): the first reason, not a number
        reason = "; ".join(a.rocket.incomplete) or a.reason
        return f"<Analysis {a.rocket.name!r}: {head}: {reason[:160]}{'…' if len(reason) > 160 else ''} {MORE}>"
    failed = [c.name for c in a.checks if c.status == "fail"]
    checks = (f"; {len(a.checks)} checks, failing: {', '.join(failed)}" if failed else
              f"; {len(a.checks)} checks, none failing") if a.checks else ""
    return (f"<Analysis {a.rocket.name!r}: {head}; margin {_cal(a.launch_margin.calibers)} at launch, "
            f"{_cal(a.burnout_margin.calibers)} at burnout; CG {_m(a.launch.cg)}, CP {_m(a.aero.cp)} at Mach "
            f"{a.mach:g}{checks}; {_n(len(a.warnings), 'warning')} {MORE}>")


@_safe
def flight(f) -> str:
    """A ``Flight``: its apogee, fastest point, landing and warnings (its time series in its arrays)."""
    return (f"<Flight {f.method}: apogee {f.apogee.altitude:.1f} m at {f.apogee.time:.2f} s; max {f.max_speed:.1f} m/s "
            f"(Mach {f.max_mach:.2f}); lands {f.landing.distance:.1f} m from the pad at {f.descent_rate:.2f} m/s, "
            f"{f.landing.time:.1f} s; {len(f.t)} samples (.t, .x, .z, …), {_n(len(f.warnings), 'warning')} {MORE}>")


@_safe
def experiment(e) -> str:
    """A pivot ``Experiment``: its readings and its grid."""
    s = e.sweep
    readings = ", ".join(f"{_m(r.cp)} at {math.degrees(r.displacement):g}°" for r in e.readings)
    return (f"<Experiment {e.rocket.name!r}: CP reading {readings}; Barrowman CP {_m(e.barrowman_cp)}, CG "
            f"{_m(e.cg)}; {len(s.pivots)} pivots × α {math.degrees(s.alpha[0]):g}–"
            f"{math.degrees(s.alpha[-1]):.4g}° ({len(s.alpha)} angles), {_n(len(e.ranges), 'range')} of pivots {MORE}>")


@_safe
def demo(d) -> str:
    """A ``Demo``: the file, its frames and each tunnel's outcome."""
    return (f"<Demo {d.path!r}: {d.frames} frames at {d.fps:g} fps, {d.size[0]}×{d.size[1]} px; "
            f"{', '.join(d.outcomes)} {MORE}>")


@_safe
def worksheet(w) -> str:
    """A ``Worksheet``: its pages and the answers it prints."""
    return (f"<Worksheet {w.name!r}: {_n(w.pages, 'page')} ({w.paper}), {_n(w.sheets, 'cutout sheet')}; "
            f"centre of lateral area "
            f"{_m(w.lateral_centroid)}, CG {_m(w.cg)}, CP {_m(w.barrowman_cp)} {MORE}>")


@_safe
def hand_method(h) -> str:
    """The memo's ``HandMethod``: its apogee and landing."""
    return (f"<HandMethod: burnout {h.burnout_altitude:.1f} m at {h.burnout_time:.2f} s, apogee {h.apogee:.1f} m at "
            f"{h.apogee_time:.2f} s, lands {h.landing_distance:.1f} m off at {h.landing_time:.1f} s; "
            f"{_n(len(h.steps), 'step')} {MORE}>")
