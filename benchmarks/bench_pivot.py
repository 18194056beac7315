"""Speed of the pivot experiment and of the classroom animation.

Each time is printed with its target and a ratio against a baseline run in the same process:
- the sweep of 400 pivots × 91 angles (vectorised outer product) against the same moments computed
  pivot by pivot in a Python loop, and the whole experiment (``pivot.run``: lateral area, model, sweep,
  ranges, readings) beside it;
- a 10 s GIF at 20 frames per second, drawn by blitting, against the same frames redrawn in full
  (``blit=False``, what a plain matplotlib writer does), timed on the first 2 s and scaled per frame.
Run: ``python benchmarks/bench_pivot.py``.
"""
from __future__ import annotations

import math
import tempfile
import time
from pathlib import Path
from timing import ROOT, best_of  # noqa: E402  (benchmarks/timing.py: puts src/ on the path)

EXAMPLE = ROOT / "examples" / "alpha.toml"



def main() -> None:
    import matplotlib
    matplotlib.use("Agg")
    import numpy as np

    import windtunnel
    from windtunnel import pivot as pv
    from windtunnel.aero.alpha import alpha_model
    from windtunnel.present import animate

    rocket = windtunnel.load(EXAMPLE)
    model = alpha_model(rocket)
    pivots = pv.default_pivots(rocket.length, 400)
    alpha = pv.alpha_grid(0, 90, 1)
    assert len(alpha) == 91

    def loop():
        d = model.reference_diameter
        return [[float(model.cn(np.array([a]))[0] * (model.cp(np.array([a]))[0] - x) / d) for a in alpha[1:]]
                for x in pivots[:40]]

    baseline = best_of(loop, 3) * len(pivots) / 40          # scaled to 400 pivots
    vector = best_of(lambda: pv.sweep(model, pivots, alpha), 50)
    full = best_of(lambda: pv.run(rocket, alpha=alpha, pivots=400), 10)
    print(f"sweep 400 pivots × 91 angles:     {vector * 1e3:8.3f} ms   target < 50 ms   "
          f"{baseline / vector:7.0f}× faster than a per-pivot loop ({baseline * 1e3:.0f} ms)")
    print(f"whole experiment (pivot.run):     {full * 1e3:8.2f} ms   target < 50 ms   "
          f"{baseline / full:7.1f}× faster than the loop")

    exp = pv.run(rocket)
    tunnels = animate.memo_tunnels(exp, math.radians(15))
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        demo = animate.render(exp, tunnels, Path(tmp) / "bench.gif", duration=10.0, fps=20.0)
        blitted = time.perf_counter() - start
        start = time.perf_counter()
        animate.render(exp, tunnels, Path(tmp) / "full.gif", duration=2.0, fps=20.0, blit=False)
        redraw = (time.perf_counter() - start) / 40 * demo.frames
    print(f"10 s GIF at 20 fps ({demo.frames} frames, 3 tunnels): {blitted:6.2f} s   target < 20 s   "
          f"{redraw / blitted:5.1f}× faster than full redraws (≈{redraw:.1f} s)")


if __name__ == "__main__":
    main()
