"""Speed of studies: a 1,000-variant sweep's time per variant against in-process ``analyze`` in the same run.

Targets (issue 15): the sweep's overhead per variant under 20 % of one analyze, and under 1 ms per variant for
the bundled examples. The baseline is the same 1,000 variants assessed as ``windtunnel analyze`` assesses a
design (``studies.assess``: ``analyze`` plus, with a motor, the rail exit and the max-Mach and max-q margins
its verdict weighs), their rockets built beforehand: what the sweep adds is reading each variant with the
design reader and making its row. ``analyze()`` alone is printed for reference.
- in this process: the sweep's chunk function against the baseline, both in CPU time (robust on a shared
  machine) and in wall time, interleaved, best of 3, each on variants not seen before; and the checks' three
  flights of one chunk's variants, flown in lock-step as the sweep flies them (flight/lockstep.py) against one
  by one;
- on a local cluster of 1 and 2 worker processes, counting their start-up, and on an already running
  2-process cluster (as with ``--scheduler``), in wall time against the baseline's wall time per worker;
- the whole ``windtunnel sweep --workers 1`` command, cold.
Dispersion (issue 15): 2,000 flights with wind and every build tolerance on local clusters of 1 and 2 worker
processes (target: at least 1.7× faster with 2), their CPU time per flight in this process, and the whole
``windtunnel dispersion -n 1000`` command with wind (target: under 60 s on 2 cores).
The machine's load average is printed first: on a busy machine the cluster times mean little.
Every bundled example's sweep per variant against its variants assessed one by one (``--examples`` alone).
Run: ``python benchmarks/bench_studies.py`` (about six minutes on 2 cores; ``--dispersion`` for its part alone).
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
import tomllib
from pathlib import Path
from timing import EXAMPLES, ROOT  # noqa: E402  (benchmarks/timing.py: puts src/ on the path)

N = 1000
DESIGN = EXAMPLES / "alpha.toml"
SPEC = f"fins[0].span=30 mm:60 mm:{N}"


def clocks(fn) -> tuple[float, float]:
    """(CPU s of this process, wall s) of one run of ``fn()``."""
    cpu, wall = time.process_time(), time.perf_counter()
    fn()
    return time.process_time() - cpu, time.perf_counter() - wall


DISPERSION_SPREADS = ("--wind", "4 m/s±2", "--wind-from", "270±30", "--mass", "±2%", "--cg", "±3 mm", "--cd",
                      "±5%", "--angle", "±1", "--impulse", "±3%")


def dispersion() -> None:
    """2,000 flights on 1 and 2 local worker processes (each timed without and with the cluster's start-up),
    CPU per flight here, and the 1,000-flight command cold."""
    from windtunnel import load
    from windtunnel.flight.trajectory import Launch
    from windtunnel.studies import engine
    from windtunnel.studies.dispersion import DispersionOptions, Uncertainties, run_chunk
    from windtunnel.studies.uncertain import Normal

    n = 2000
    rocket = load(DESIGN)
    u = Uncertainties(wind=Normal(4.0, 2.0), wind_from=Normal(270.0, 30.0), mass=Normal(1.0, 0.02),
                      cg=Normal(0.0, 0.003), cd=Normal(1.0, 0.05), angle=Normal(0.0, 1.0), impulse=Normal(1.0, 0.03))
    launch, options = Launch(), DispersionOptions()

    def args(chunk):
        return rocket, launch, u, chunk, options

    cpu, wall = clocks(lambda: run_chunk(*args(list(range(100)))))
    print(f"dispersion in this process: {cpu / 100 * 1e3:6.1f} ms CPU, {wall / 100 * 1e3:6.1f} ms wall per flight "
          f"(100 flights, rigid body in wind to landing, and analyze's checks)")
    items = list(range(n))
    runs = {}
    for w in (1, 2):
        start = time.perf_counter()
        with engine._local(w) as client:
            client.run(lambda: __import__("windtunnel.studies.dispersion"))   # the import, once per worker
            cpu0 = sum(client.run(time.process_time).values())
            ready = time.perf_counter()
            engine._on_cluster(client, run_chunk, args, engine.chunked(items, w), lambda k: None)
            end = time.perf_counter()
            worker_cpu = sum(client.run(time.process_time).values()) - cpu0
        runs[w] = (end - ready, end - start)
        print(f"{n} flights on a local cluster of {w}: {runs[w][0]:6.1f} s ({runs[w][0] / n * 1e3:5.1f} ms/flight "
              f"wall, {worker_cpu / n * 1e3:5.1f} ms CPU in the workers), {runs[w][1]:6.1f} s with its start-up")
    print(f"2 workers against 1: {runs[1][0] / runs[2][0]:4.2f}× faster ({runs[1][1] / runs[2][1]:4.2f}× with the "
          "start-ups; target ≥ 1.7×)")
    with tempfile.TemporaryDirectory() as folder:
        cli = [sys.executable, str(ROOT / "cli.py"), "dispersion", str(DESIGN), "-n", "1000", *DISPERSION_SPREADS,
               "-o", str(Path(folder) / "d.csv")]
        seconds = clocks(lambda: subprocess.run(cli, check=True, capture_output=True))[1]
    print(f"windtunnel dispersion -n 1000 with wind, cold, default workers: {seconds:6.1f} s (target < 60 s)")


def flights(rockets, chunk) -> None:
    """The checks' three flights (rail phase, powered flight, memo climb) of one sweep chunk's variants: in
    lock-step (flight/lockstep.py, as the sweep flies them) against one by one (as analyze flies them)."""
    import math

    from windtunnel.checks import FLIGHT_STEP
    from windtunnel.flight.lockstep import climb_stop, fly_ahead
    from windtunnel.flight.max_mach import powered_flight
    from windtunnel.flight.memo_steps import climb
    from windtunnel.flight.rail import launch_in
    from windtunnel.flight.vehicle import vehicle_of

    chosen = [rockets[i] for i, _ in chunk]
    vehicles = [[vehicle_of(r) for r in chosen] for _ in range(6)]

    def ahead(v):
        fly_ahead([(r, x, launch_in(1.0, x)) for r, x in zip(chosen, v)], FLIGHT_STEP)

    def alone(v):   # the climb as far as the recovery flight asks for it (lockstep.climb_stop)
        for r, x in zip(chosen, v):
            powered_flight(r, launch_in(1.0, x), vehicle=x)
            c = climb(x, launch_in(1.0, x), FLIGHT_STEP)
            c.until(climb_stop(r, x)[1](c.event("apogee")[0]) if not c.until(-math.inf)[1] else math.inf)

    lock = min(clocks(lambda: ahead(vehicles.pop()))[0] for _ in range(3))
    one = min(clocks(lambda: alone(vehicles.pop()))[0] for _ in range(3))
    print(f"the checks' flights of a {len(chosen)}-variant chunk, per variant: {lock / len(chosen) * 1e3:6.3f} ms CPU "
          f"in lock-step, {one / len(chosen) * 1e3:6.3f} ms one by one ({one / lock:4.1f}× faster)")


# Every bundled example, a 1,000-variant sweep of one of its fins' fields
EXAMPLE_SWEEPS = [("alpha", "fins[0].span=30 mm:60 mm:1000"), ("big_vonkarman", "fins[0].span=60 mm:140 mm:1000"),
                  ("four_fin_cone", "fins[0].span=20 mm:50 mm:1000"), ("freeform", "fins[0].thickness=1 mm:5 mm:1000"),
                  ("supersonic", "fins[0].span=40 mm:80 mm:1000"), ("unstable", "fins[0].span=10 mm:70 mm:1000"),
                  ("two_stage", "stage[0].fins[0].span=20 mm:60 mm:1000")]
ALONE = {"two_stage": 40}   # one by one, every 25th variant only: each is flown staged, as analyze does (~40 ms)


def bundled() -> None:
    """Each bundled example's sweep per variant, CPU in this process, best of 3 runs, against its variants assessed
    one by one as analyze assesses them (a warm-up chunk of other variants first; every variant timed is one not
    seen before)."""
    from windtunnel.inputs import design, design_stages
    from windtunnel.studies import engine, vary
    from windtunnel.studies.assess import assess, with_upper_stages
    from windtunnel.studies.sweep import CHUNK, SweepOptions, run_chunk

    for name, spec in EXAMPLE_SWEEPS:
        path = EXAMPLES / f"{name}.toml"
        text = path.read_text()
        data = tomllib.loads(text)
        v = vary.parse(spec, data, str(path))
        n = len(v.values)

        def args(chunk, field=v.path, text=text, path=path):
            return text, str(path), (field,), chunk, SweepOptions()

        def run(items):
            return engine.run(run_chunk, args, items, workers=1, least=CHUNK, most=CHUNK)

        def moved(factor):   # the grid's values × factor: variants not seen before
            return [(i, (f"{float(x.split()[0]) * factor!r} mm",)) for i, x in enumerate(v.values)]
        run(moved(1.3))   # warm: a chunk of other variants (every import, table and first page of memory made once)
        cpu = min(clocks(lambda: run(moved(1 + 1e-5 * (k + 1))))[0] for k in range(3))
        stages = len(data.get("stage", [])) or 1

        def alone(value, data=data, path=path, stages=stages, steps=v.steps):   # analyze's assessment of it
            varied = vary.apply(data, [steps], [value])
            rocket = design.from_dict(varied, str(path), path.parent)
            stack = design_stages.stack_of(varied, str(path), path.parent) if stages > 1 else None   # flown staged
            return with_upper_stages(assess(rocket, stack=stack), stages,
                                     lambda k: design.from_dict(varied, str(path), path.parent, stage=k))
        values = [f"{float(x.split()[0]) * (1 + 1e-6)} mm" for x in v.values]   # others, not seen
        values = values[::n // ALONE.get(name, n)]
        base = clocks(lambda: [alone(x) for x in values])[0]
        print(f"{name:<14} sweep {cpu / n * 1e3:6.3f} ms CPU/variant, one by one {base / len(values) * 1e3:6.3f} ms "
              f"(building included)   {n} variants of {spec.split('=')[0]}")


def main() -> None:
    import windtunnel
    from windtunnel.inputs import design
    from windtunnel.studies import engine, vary
    from windtunnel.studies.assess import assess
    from windtunnel.studies.sweep import CHUNK, SweepOptions, run_chunk

    print(f"load average {os.getloadavg()[0]:.1f} on {engine.cores()} cores; {N} variants of {SPEC}")
    text = DESIGN.read_text()
    data = tomllib.loads(text)
    options = SweepOptions()

    def study(shift: float):
        """The sweep's variants with every span ``shift`` mm longer, and their rockets, built: each run works
        variants it has not seen (the by-value caches and each rocket's ``kept`` would flatter a repeat)."""
        v = vary.parse(SPEC.replace("30 mm", f"{30 + shift} mm").replace("60 mm", f"{60 + shift} mm"), data,
                       str(DESIGN))
        items = [(i, (value,)) for i, value in enumerate(v.values)]
        rockets = [design.from_dict(vary.apply(data, [v.steps], [value]), str(DESIGN), DESIGN.parent)
                   for value in v.values]
        return v.path, items, rockets

    def args_of(path):
        return lambda chunk: (text, str(DESIGN), (path,), chunk, options)

    def baseline(rockets):
        for r in rockets:
            assess(r)

    def here(path, items):   # as the sweep command runs it with --workers 1
        engine.run(run_chunk, args_of(path), items, workers=1, least=CHUNK, most=CHUNK)

    path, items, rockets = study(0.0)
    static = clocks(lambda: [windtunnel.analyze(r) for r in rockets])
    baseline(study(0.5)[2])   # warm: every import and table made once
    runs = []
    for k in range(3):
        _, fresh, fresh_rockets = study(0.001 * (k + 1))
        runs.append((clocks(lambda: baseline(fresh_rockets)), clocks(lambda: here(path, fresh))))
    a_cpu, a_wall = (min(base[k] for base, _ in runs) for k in (0, 1))
    s_cpu, s_wall = (min(sweep[k] for _, sweep in runs) for k in (0, 1))
    print(f"analyze() alone, per variant:           {static[0] / N * 1e3:6.3f} ms CPU   "
          f"{static[1] / N * 1e3:6.3f} ms wall")
    print(f"baseline (as analyze), per variant:     {a_cpu / N * 1e3:6.3f} ms CPU   {a_wall / N * 1e3:6.3f} ms wall")
    print(f"sweep in this process, per variant:     {s_cpu / N * 1e3:6.3f} ms CPU   {s_wall / N * 1e3:6.3f} ms wall"
          f"   overhead {(s_cpu / a_cpu - 1) * 100:+.1f} % CPU, {(s_wall / a_wall - 1) * 100:+.1f} % wall"
          f"   (targets: < 20 %, < 1 ms/variant)")
    args = args_of(path)
    flights(rockets, engine.chunked(items, 1, CHUNK, CHUNK)[0])

    def cluster(label, seconds):
        per = seconds / N
        print(f"{label:<40} {seconds:6.2f} s  {per * 1e3:6.3f} ms/variant wall  "
              f"{a_wall / seconds:4.2f}× the speed of one baseline after another")

    from distributed import Client, LocalCluster
    for w in (1, 2):
        start = time.perf_counter()
        with engine._local(w) as client:
            engine._on_cluster(client, run_chunk, args, engine.chunked(items, w, CHUNK, CHUNK), lambda n: None)
        cluster(f"local cluster of {w}, with its start-up", time.perf_counter() - start)
    import dask
    with dask.config.set(engine.QUIET_WORKERS), LocalCluster(   # a cluster's workers started as the README says
            n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None,
            silence_logs=40) as running, Client(running):
        address = running.scheduler_address
        engine.run(run_chunk, args, items[:20], scheduler=address)   # the workers import windtunnel once
        unseen = [study(0.01 * (k + 1))[1] for k in range(2)]
        cluster("running cluster of 2 (--scheduler)", min(clocks(lambda: engine.run(
            run_chunk, args, fresh, scheduler=address, least=CHUNK, most=CHUNK))[1] for fresh in unseen))
    with tempfile.TemporaryDirectory() as folder:
        cli = [sys.executable, str(ROOT / "cli.py"), "sweep", str(DESIGN), "--vary", SPEC, "--workers", "1", "-o",
               str(Path(folder) / "sweep.csv")]
        cluster("windtunnel sweep --workers 1, cold", clocks(lambda: subprocess.run(cli, check=True,
                                                                                    capture_output=True))[1])


if __name__ == "__main__":
    if "--examples" in sys.argv:
        bundled()
    else:
        if "--dispersion" not in sys.argv:
            main()
            bundled()
        dispersion()
