"""Speed of a flight: one ``fly()`` in-process, against the bare integrator on the simplest flight.

Baseline (same process, same machine): ``solve_ivp`` on a vertical point mass with constant thrust and a
constant drag coefficient, from ignition to apogee with an event: the least any trajectory costs. The
ratio says how much the real motor curve, drag build-up, atmosphere, rail, ejection and descent add.
Run: ``python benchmarks/bench_fly.py``.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path
from timing import ROOT, best_of  # noqa: E402  (benchmarks/timing.py: puts src/ on the path)

EXAMPLES = ROOT / "examples"
TARGET = 0.020   # s, one flight in-process



def baseline_flight():
    from scipy.integrate import solve_ivp
    m, thrust, burn, k = 0.05, 10.0, 1.0, 0.5 * 1.225 * 0.6 * 4.5e-4

    def rhs(t, y):
        f = thrust if t < burn else 0.0
        return [y[1], (f - math.copysign(k * y[1] ** 2, y[1])) / m - 9.80665]

    def apogee(t, y):
        return y[1]
    apogee.terminal, apogee.direction = True, -1
    return solve_ivp(rhs, (0.0, 60.0), [0.0, 0.0], rtol=1e-7, events=[apogee])


def main() -> None:
    import windtunnel
    from windtunnel.flight import trajectory

    baseline_flight()
    baseline = best_of(baseline_flight, 30)
    print(f"baseline: solve_ivp, constant thrust and C_D, to apogee: {baseline * 1e3:6.2f} ms")
    for name in ("alpha", "four_fin_cone", "freeform", "big_vonkarman", "unstable"):
        rocket = windtunnel.load(EXAMPLES / f"{name}.toml")
        trajectory.fly(rocket)   # warm imports and caches
        full = best_of(lambda: trajectory.fly(rocket), 15)
        memo = best_of(lambda: trajectory.fly(rocket, method="memo"), 3)
        status = "ok" if full < TARGET else "SLOW"
        print(f"fly {name:<14} {full * 1e3:6.2f} ms  target < {TARGET * 1e3:.0f} ms {status:<4} "
              f"{full / baseline:5.1f}× baseline   --method memo (Δt 5 ms): {memo * 1e3:6.1f} ms")
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    exit_only = best_of(lambda: trajectory.rail_exit(rocket), 30)
    print(f"rail_exit alpha (what analyze adds): {exit_only * 1e3:6.2f} ms   {exit_only / baseline:5.1f}× baseline")


if __name__ == "__main__":
    main()
