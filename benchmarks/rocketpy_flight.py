"""Run by bench_fly.py in a Python that has RocketPy: one RocketPy 6-DOF flight of the rocket described on stdin.

The rocket (mass, CG, pitch inertia, nose, fins, motor curve and masses, parachute C_D·S) and windtunnel's own
drag curve come from bench_fly.py as JSON; RocketPy computes its own Barrowman lift. Prints one JSON line:
the best of three CPU times of ``Flight(...)`` to landing, and the apogee above the pad.
"""
import json
import sys
import time


def main() -> None:
    spec = json.loads(sys.stdin.read())
    from rocketpy import Environment, Flight, GenericMotor, Rocket

    env = Environment(latitude=0.0, longitude=0.0, elevation=0.0)
    # standard atmosphere, a uniform wind blowing towards the east (from 270°) as in bench_fly.py
    env.set_atmospheric_model(type="custom_atmosphere", wind_u=spec["wind"], wind_v=0.0)
    aft = spec["motor_aft"]
    motor = GenericMotor(
        thrust_source=[tuple(p) for p in spec["thrust"]], burn_time=spec["burn_time"],
        chamber_radius=spec["motor_radius"], chamber_height=spec["motor_length"],
        chamber_position=spec["motor_length"] / 2, propellant_initial_mass=spec["propellant"],
        nozzle_radius=spec["motor_radius"] * 0.5, dry_mass=spec["motor_dry_mass"],
        center_of_dry_mass_position=spec["motor_length"] / 2, nozzle_position=0.0)
    drag = [tuple(p) for p in spec["drag"]]
    rocket = Rocket(radius=spec["radius"], mass=spec["mass"],
                    inertia=(spec["inertia"], spec["inertia"], spec["mass"] * spec["radius"] ** 2 / 2),
                    power_off_drag=drag, power_on_drag=drag, center_of_mass_without_motor=spec["cg"],
                    coordinate_system_orientation="nose_to_tail")
    rocket.add_motor(motor, position=aft)
    rocket.add_nose(length=spec["nose_length"], kind=spec["nose_kind"], position=0.0)
    rocket.add_trapezoidal_fins(n=spec["fin_count"], root_chord=spec["root"], tip_chord=spec["tip"],
                                span=spec["span"], position=spec["fin_le"], sweep_length=spec["sweep"])
    if spec["cds"] > 0:
        rocket.add_parachute("main", cd_s=spec["cds"], trigger="apogee", sampling_rate=100, lag=0)

    def flight():
        return Flight(rocket=rocket, environment=env, rail_length=spec["rail"], inclination=90.0, heading=0.0,
                      terminate_on_apogee=False, max_time=1200)
    result = flight()
    times = []
    for _ in range(3):
        start = time.process_time()      # CPU time, as bench_fly.py measures windtunnel's
        flight()
        times.append(time.process_time() - start)
    print(json.dumps({"time": min(times), "apogee": float(result.apogee - env.elevation)}))


if __name__ == "__main__":
    main()
