"""Speed of a flight: one ``fly()`` in-process, rigid in wind beside the point mass, against the bare integrator.

Baseline (same process, same machine): ``solve_ivp`` on a vertical point mass with constant thrust and a
constant drag coefficient, from ignition to apogee with an event: the least any trajectory costs. The
ratios say how much the real motor curve, drag build-up, atmosphere, rail, ejection and descent add, and
what the rigid body in a 5 m/s wind with 10 % gusts (to landing) costs beside the point mass in still air.

RocketPy (6-DOF) on the same rocket and motor, in still air and a steady 5 m/s wind: not a dependency of windtunnel.
Give a Python that has it installed (``python -m venv /tmp/rp && /tmp/rp/bin/pip install rocketpy``) as
ROCKETPY_PYTHON and this script times it there (benchmarks/rocketpy_flight.py); without it, that comparison is
skipped and says so.
Times are this process's CPU time (best of several runs): steady on a shared machine; RocketPy's likewise,
the best of three in its own process. Run: ``python benchmarks/bench_fly.py``.
"""
from __future__ import annotations

import functools
import json
import math
import os
import subprocess
import time
from pathlib import Path

from timing import ROOT  # noqa: E402  (benchmarks/timing.py: puts src/ on the path)
from timing import best_of as wall_best_of

# CPU time of this process: the machine is shared, and wall time there measures the neighbours too.
best_of = functools.partial(wall_best_of, clock=time.process_time)

EXAMPLES = ROOT / "examples"
TARGET_POINT = 0.020   # s, one point-mass flight in-process
TARGET_RIGID = 0.050   # s, one rigid flight with wind and gusts to landing
# windtunnel's nose shapes RocketPy draws alike (its lvhaack and parabolic take a CP of another shape: left out)
ROCKETPY_NOSES = {"ogive": "ogive", "conical": "conical", "vonkarman": "vonkarman", "ellipsoid": "elliptical"}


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


def rocketpy_comparison(rocket, launch, ours: float) -> None:
    """Time RocketPy on the same rocket, motor, drag curve and wind in ROCKETPY_PYTHON, if given."""
    python = os.environ.get("ROCKETPY_PYTHON")
    if not python:
        print("RocketPy: skipped (not installed here; set ROCKETPY_PYTHON to a Python that has it)")
        return
    from windtunnel import mass
    from windtunnel.aero.barrowman import barrowman
    from windtunnel.flight import drag as drag_mod
    from windtunnel.flight.atmosphere import G0
    from windtunnel.flight.recovery import recovery_cds
    from windtunnel.flight.trajectory import fly
    from windtunnel.flight.vehicle import guide_reach
    nose, fins = rocket.body[0], rocket.fins[0]
    odd = [b.shape for b in rocket.body if b.kind == "transition" and b.shape != "conical"]   # RocketPy: cones
    if nose.shape not in ROCKETPY_NOSES or fins.kind not in ("trapezoidal", "elliptical") or odd:
        print(f"RocketPy: skipped (it draws a {nose.shape} nose, {fins.kind} fins or {' and '.join(odd) or 'conical'}"
              " transitions otherwise or not at all)")
        return
    motor = rocket.motor.motor
    structure = mass.combine(mass.structure_parts(rocket))
    drag = drag_mod.build(rocket)
    _, a0, nu0 = launch.atmosphere.fast(0.0)
    aero = barrowman(rocket)
    spec = {
        "radius": rocket.reference_diameter / 2, "length": rocket.length,
        "mass": structure.mass, "inertia": structure.inertia, "cg": structure.cg,
        "drag": drag.table([m / 20 for m in range(1, 61)], nu0, a0),   # to Mach 3: RocketPy holds the last row
        "thrust": list(zip(motor.time, motor.thrust)), "burn_time": motor.burn_time,
        "motor_dry_mass": motor.burnout_mass, "propellant": motor.propellant_mass, "motor_length": motor.length,
        "motor_radius": motor.diameter / 2, "motor_aft": rocket.motor.x_aft,
        "nose_length": nose.length, "nose_kind": ROCKETPY_NOSES[nose.shape],
        "transitions": [(b.r_fore, b.r_aft, b.length, b.x0) for b in rocket.body if b.kind == "transition"],
        "fin_kind": fins.kind, "fin_count": fins.count, "root": fins.root_chord, "span": fins.span,
        "fin_le": fins.x_root_le, "cds": recovery_cds(rocket), "rail": launch.rail_length,
        "tip": float(fins.points[2, 0] - fins.points[1, 0]) if fins.kind == "trapezoidal" else None,
        "sweep": float(fins.points[1, 0]) if fins.kind == "trapezoidal" else None,
        "wind": launch.wind.speed, "gravity": G0, "cp_mach": 0.3,
        "guide_height": None if guide_reach(rocket) is None else guide_reach(rocket)[1],
    }
    script = Path(__file__).with_name("rocketpy_flight.py")
    done = subprocess.run([python, str(script)], input=json.dumps(spec), capture_output=True, text=True,
                          timeout=600)
    if done.returncode != 0:
        print("RocketPy: failed —", done.stderr.strip().splitlines()[-1] if done.stderr.strip() else "no output")
        return
    result = json.loads(done.stdout.strip().splitlines()[-1])
    ours_flight = fly(rocket, launch, method="rigid", eject="apogee")
    air = f"{launch.wind.speed:g} m/s wind" if launch.wind.speed else "still air"
    print(f"RocketPy 6-DOF, same rocket/motor/drag, {air}, apogee deployment, to landing: "
          f"{result['time'] * 1e3:7.1f} ms"
          f"  → windtunnel rigid is {result['time'] / ours:5.1f}× faster"
          f"   (apogee RocketPy {result['apogee']:.1f} m, ours {ours_flight.apogee.altitude:.1f} m; rail exit "
          f"{result['rail_exit_speed']:.2f} and {ours_flight.rail_exit.speed:.2f} m/s; CP at Mach 0.3 "
          f"{result['cp'] * 1e3:.1f} and {aero.cp * 1e3:.1f} mm)")


def main() -> None:
    import windtunnel
    from windtunnel.flight import body, trajectory
    from windtunnel.flight.wind import Wind

    baseline_flight()
    baseline = best_of(baseline_flight, 30)
    print(f"baseline: solve_ivp, constant thrust and C_D, to apogee: {baseline * 1e3:6.2f} ms")
    windy = trajectory.Launch(wind=Wind(5.0, 270.0, turbulence=0.1, seed=1))
    for name in ("alpha", "four_fin_cone", "freeform", "big_vonkarman", "supersonic", "unstable"):
        rocket = windtunnel.load(EXAMPLES / f"{name}.toml")
        trajectory.fly(rocket)   # warm imports and caches
        trajectory.fly(rocket, windy, method="rigid")
        full = best_of(lambda: trajectory.fly(rocket), 15)
        rigid = best_of(lambda: trajectory.fly(rocket, windy, method="rigid"), 15)
        memo = best_of(lambda: trajectory.fly(rocket, method="memo"), 3)
        print(f"fly {name:<14} point {full * 1e3:6.2f} ms ({'ok' if full < TARGET_POINT else 'SLOW'}, "
              f"{full / baseline:4.1f}× baseline)   rigid, 5 m/s + 10 % gusts {rigid * 1e3:6.2f} ms "
              f"(target < {TARGET_RIGID * 1e3:.0f} ms {'ok' if rigid < TARGET_RIGID else 'SLOW'}, "
              f"{rigid / full:4.2f}× point)   memo {memo * 1e3:5.1f} ms")
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")

    def cold():   # a rocket flown for the first time: its CN(α) tables are built (later flights reuse them)
        body._normal_force_tables.cache_clear()
        trajectory.fly(rocket, windy, method="rigid")
    print(f"fly alpha rigid, first flight of the rocket (CN(α) tables built): {best_of(cold, 7) * 1e3:6.2f} ms")
    exit_only = best_of(lambda: trajectory.rail_exit(rocket), 30)
    print(f"rail_exit alpha (what analyze adds): {exit_only * 1e3:6.2f} ms   {exit_only / baseline:5.1f}× baseline")
    days = (trajectory.Launch(), trajectory.Launch(wind=Wind(5.0, 270.0, profile="uniform")))
    for launch in days if os.environ.get("ROCKETPY_PYTHON") else days[:1]:   # skipped: said once
        ours = best_of(lambda: trajectory.fly(rocket, launch, method="rigid", eject="apogee"), 15)
        rocketpy_comparison(rocket, launch, ours)


if __name__ == "__main__":
    main()
