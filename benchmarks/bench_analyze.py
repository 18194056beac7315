"""Speed of the foundation: one full analysis in-process, and the cold start of the CLI.

Prints each time with its target, and a ratio against a baseline measured in the same run on the same
machine, so the numbers compare across machines:
- in-process: ``analyze()`` against parsing the same TOML file with ``tomllib`` (the least any analysis does);
- cold start: ``windtunnel analyze --json`` (a motor file, and a motor from the bundled catalogue) and
  ``windtunnel --help`` against ``python -c "import numpy"``;
- a Mach sweep of 300 points (aero/mach_sweep.py) and the max-Mach powered flight ``analyze`` adds for a
  design with a motor (flight/max_mach.py), on the supersonic example, against the same tomllib baseline.
Run: ``python benchmarks/bench_analyze.py``.
"""
from __future__ import annotations

import statistics
import subprocess
import sys
import tomllib
from timing import ROOT, best_of  # noqa: E402  (benchmarks/timing.py: puts src/ on the path)

EXAMPLE = ROOT / "examples" / "alpha.toml"
CATALOGUE_EXAMPLE = ROOT / "examples" / "four_fin_cone.toml"   # designation = "A8-3"
SUPERSONIC = ROOT / "examples" / "supersonic.toml"



def cold(args: list[str], repeat: int = 5) -> float:
    return statistics.median(
        best_of(lambda: subprocess.run(args, check=True, capture_output=True), 1) for _ in range(repeat))


def main() -> None:
    import windtunnel

    rocket = windtunnel.load(EXAMPLE)
    windtunnel.analyze(rocket)  # warm caches and imports
    text = EXAMPLE.read_text()
    baseline = best_of(lambda: tomllib.loads(text), 200)
    full = best_of(lambda: windtunnel.analyze(windtunnel.load(EXAMPLE)), 50)
    only = best_of(lambda: windtunnel.analyze(rocket), 50)
    print(f"analyze (load + analyse) in-process: {full * 1e3:7.2f} ms   target < 5 ms   "
          f"{full / baseline:6.0f}× tomllib.loads ({baseline * 1e6:.0f} µs)")
    print(f"analyze (analyse only)   in-process: {only * 1e3:7.2f} ms")

    import numpy as np

    from windtunnel.aero.mach_sweep import mach_sweep
    from windtunnel.flight.max_mach import add_max_mach
    fast = windtunnel.load(SUPERSONIC)
    machs = np.linspace(0.0, 3.0, 300)
    mach_sweep(fast, machs)
    sweep = best_of(lambda: mach_sweep(fast, machs), 50)
    print(f"Mach sweep, 300 points   in-process: {sweep * 1e3:7.2f} ms   target < 20 ms  "
          f"{sweep / baseline:6.0f}× tomllib.loads")
    supersonic = windtunnel.analyze(fast)
    at_max = best_of(lambda: add_max_mach(supersonic, 1.0), 10)
    print(f"max-Mach powered flight  in-process: {at_max * 1e3:7.2f} ms   (analyze adds it for a motor, "
          f"with the rail exit)  {at_max / baseline:6.0f}× tomllib.loads")

    py = sys.executable
    numpy_start = cold([py, "-c", "import numpy"])
    for label, args, target in (
            ("windtunnel analyze --json", [py, str(ROOT / "cli.py"), "analyze", str(EXAMPLE), "--json"], 0.5),
            # a motor by designation: the bundled catalogue's index, read from its cache (inputs/motor_catalogue)
            ("analyze, catalogue motor ", [py, str(ROOT / "cli.py"), "analyze", str(CATALOGUE_EXAMPLE), "--json"], 0.5),
            ("windtunnel --help        ", [py, str(ROOT / "cli.py"), "--help"], 0.3)):
        t = cold(args)
        goal = f"target < {target} s" if target else "                "
        print(f"{label} cold start:   {t:7.3f} s    {goal}   {t / numpy_start:5.2f}× python -c 'import numpy' "
              f"({numpy_start:.3f} s)")


if __name__ == "__main__":
    main()
