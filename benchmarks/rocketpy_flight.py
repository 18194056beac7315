"""Run by bench_fly.py in a Python that has RocketPy: one RocketPy 6-DOF flight of the rocket described on stdin.

The rocket (mass, CG, pitch inertia, nose, transitions, fins, motor curve and masses, parachute C_D·S) and
windtunnel's own drag curve come from bench_fly.py as JSON; RocketPy computes its own Barrowman lift. Like for
like: windtunnel's gravity (RocketPy's default is its latitude's, 9.780 m/s² at 0°) and its rail travel (RocketPy
leaves the rail when its upper button passes the top, measured from the nozzle; windtunnel when the aft guide
does, measured from the lowest point: the upper button is put that guide's height ahead of the nozzle). Prints
one JSON line: the best of three CPU times of ``Flight(...)`` to landing, the apogee above the pad, the rail-exit
speed and RocketPy's CP at the Mach windtunnel's CP was taken at.
"""
import json
import sys
import time


def main() -> None:
    spec = json.loads(sys.stdin.read())
    from rocketpy import Environment, Flight, GenericMotor, Rocket

    env = Environment(latitude=0.0, longitude=0.0, elevation=0.0, gravity=spec["gravity"])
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
    for top, bottom, length, x0 in spec["transitions"]:
        rocket.add_tail(top_radius=top, bottom_radius=bottom, length=length, position=x0)
    if spec["fin_kind"] == "elliptical":
        rocket.add_elliptical_fins(n=spec["fin_count"], root_chord=spec["root"], span=spec["span"],
                                   position=spec["fin_le"])
    else:
        rocket.add_trapezoidal_fins(n=spec["fin_count"], root_chord=spec["root"], tip_chord=spec["tip"],
                                    span=spec["span"], position=spec["fin_le"], sweep_length=spec["sweep"])
    if spec["guide_height"]:   # none, or one at the tail: the whole rail, as without buttons
        rocket.set_rail_buttons(upper_button_position=aft - spec["guide_height"], lower_button_position=aft)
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
    print(json.dumps({"time": min(times), "apogee": float(result.apogee - env.elevation),
                      "rail_exit_speed": float(result.out_of_rail_velocity),
                      "cp": float(rocket.cp_position(spec["cp_mach"]))}))


if __name__ == "__main__":
    main()
