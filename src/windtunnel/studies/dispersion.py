"""A Monte Carlo dispersion: each sample a rocket and a launch drawn from the uncertainties, flown as a rigid
body in its wind to landing and assessed as ``windtunnel analyze --wind`` assesses it.

Reproducible: sample i draws from its own generator, ``SeedSequence(seed, spawn_key=(i,))`` (numpy's
independent child streams), always the same draws in the same order whatever is uncertain, so a sample's
flight depends on the seed and i alone, not on the chunking, the workers or their order.

The rocket of a sample: the structure (everything but the motor) lumped into one ``MassItem`` with the
same mass, CG and pitch inertia (so mass and CG can be moved exactly), its mass scaled by the --mass
factor (inertia with it), its CG moved so the launch CG moves by the --cg shift; the motor's thrust curve
and propellant mass scaled by the --impulse factor (the burn time kept); the drag build's C_D scaled by
the --cd factor in the rigid flight.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ..errors import TooFast
from ..lumped import Lumped
from .assess import Conditions
from .uncertain import Normal

DRAWS = ("wind", "wind_from", "mass", "cg", "cd", "angle", "impulse")   # the order of a sample's draws
INPUT_COLUMNS = ("wind_speed", "wind_from_deg", "mass_factor", "cg_shift", "cd_factor", "rail_angle_deg",
                 "impulse_factor", "gust_seed")
RESULT_COLUMNS = ("ready", "verdict", "failed_checks", "warned_checks", "min_margin_cal", "wind_margin_cal",
                  "launch_margin_cal", "rail_exit_margin_cal", "burnout_margin_cal", "at_max_mach_margin_cal",
                  "alpha_max_deg",
                  "apogee_altitude", "max_speed", "max_mach", "landing_east", "landing_north",
                  "landing_distance", "landing_bearing_deg", "descent_rate", "launch_mass", "launch_cg")
COLUMNS = ("sample", *INPUT_COLUMNS, *RESULT_COLUMNS, "error")


@dataclass(frozen=True)
class Uncertainties:
    """Each a ``Normal`` (the ± as 1σ); the factors' nominal is 1, the shifts' 0, angles in degrees."""
    wind: Normal = Normal(0.0)           # m/s at the reference height, truncated at 0
    wind_from: Normal = Normal(270.0)    # deg clockwise from north
    mass: Normal = Normal(1.0)           # factor on the structure's mass
    cg: Normal = Normal(0.0)             # m, shift of the launch CG (aft positive)
    cd: Normal = Normal(1.0)             # factor on the drag coefficient
    angle: Normal = Normal(0.0)          # deg from the vertical; a negative draw leans the rail the other way
    impulse: Normal = Normal(1.0)        # factor on the thrust curve and the propellant mass

    def to_dict(self) -> dict:
        """Each draw under the name of the row column it sets (``wind_speed``, ``wind_from_deg``, …)."""
        return {column: getattr(self, k).to_dict() for k, column in zip(DRAWS, INPUT_COLUMNS)}


@dataclass(frozen=True)
class DispersionOptions(Conditions):
    seed: int = 1


def draw(u: Uncertainties, seed: int, i: int, stages: int = 1) -> dict:
    """Sample i's inputs: seven standard normals and a gust seed, from its own stream; a staged design's
    (``stages`` > 1) motors are made one by one, so each upper stage K's draws its own impulse factor after
    them (``impulse_factor_stage_K``, K from the top; ``impulse_factor`` is the motor lit at launch's)."""
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(i,)))
    z = dict(zip(DRAWS, rng.standard_normal(len(DRAWS))))
    gust_seed = int(rng.integers(2**31))

    def positive(n: Normal, key: str) -> float:   # a normal truncated at 0: draw again (from the same stream)
        value = n.nominal + n.sigma * z[key]
        while value < 0:
            value = n.nominal + n.sigma * rng.standard_normal()
        return float(value)
    given = {"wind_speed": positive(u.wind, "wind"),
             "wind_from_deg": float((u.wind_from.nominal + u.wind_from.sigma * z["wind_from"]) % 360.0),
             "mass_factor": positive(u.mass, "mass"), "cg_shift": float(u.cg.nominal + u.cg.sigma * z["cg"]),
             "cd_factor": positive(u.cd, "cd"), "rail_angle_deg": float(u.angle.nominal + u.angle.sigma * z["angle"]),
             "impulse_factor": positive(u.impulse, "impulse"), "gust_seed": gust_seed}
    for k in range(stages - 1, 0, -1):   # in firing order, after every draw a single stage makes (its rows kept)
        z["impulse"] = rng.standard_normal()
        given[upper_impulse_column(k)] = positive(u.impulse, "impulse")
    return given


def upper_impulse_column(stage: int) -> str:
    """The row column of upper stage ``stage``'s (from the top) impulse factor."""
    return f"impulse_factor_stage_{stage}"


@dataclass(frozen=True)
class ScaledDrag:
    """A drag model with its C_D multiplied by ``factor`` (the --cd uncertainty); the rest as the model's."""
    model: object
    factor: float

    def __getattr__(self, name):
        return getattr(self.model, name)

    def cd(self, mach, reynolds):
        return self.factor * self.model.cd(mach, reynolds)

    def cd_array(self, mach, reynolds):
        return self.factor * np.asarray(self.model.cd_array(mach, reynolds))

    def table(self, machs, kinematic_viscosity, speed_of_sound):
        return [(m, self.factor * cd) for m, cd in self.model.table(machs, kinematic_viscosity, speed_of_sound)]


def run_chunk(rocket, launch, u: Uncertainties, items: list[int], options: DispersionOptions) -> list[dict]:
    """Rows ``{"sample": i, inputs…, results…}`` (or ``error``) for the sample numbers ``items``."""
    from ..flight import drag as drag_mod
    lumped = Lumped(rocket)
    drag = drag_mod.build(rocket)   # from the outline alone: the same for every sample
    return [sample_row(lumped, drag, launch, u, i, options) for i in items]


def sample_row(lumped: Lumped, drag, launch, u: Uncertainties, i: int, options: DispersionOptions) -> dict:
    from ..flight.trajectory import fly
    from .rows import failure

    given = draw(u, options.seed, i)
    row = {"sample": i, **given}
    try:
        rocket = lumped.sample(given["mass_factor"], given["cg_shift"], given["impulse_factor"])
        day = sample_launch(launch, given)
        try:
            flight = fly(rocket, day, drag=ScaledDrag(drag, given["cd_factor"]), method="rigid")
        except TooFast:
            raise
        except ValueError as exc:   # it never leaves the rail: no flight, but analyze's checks say it is no-go
            row.update(grounded(rocket, options), error=str(exc))
            return row
        result = _assess(rocket, flight, options, day)
    except TooFast as exc:
        row.update(too_fast_columns(exc))
        return row
    except Exception as exc:   # noqa: BLE001 — the dispersion goes on; rows.failure marks our own bugs as such
        row["error"] = failure(exc)
        return row
    row.update(results(result, flight, wind_margin(result), flight.dynamics.alpha_max))
    return row


def sample_launch(launch, given: dict):
    """``launch`` in sample ``given``'s wind (its speed, bearing and gusts) and rail angle."""
    from ..flight.wind import Wind
    w = launch.wind
    wind = Wind(speed=given["wind_speed"], from_bearing=given["wind_from_deg"], profile=w.profile,
                reference_height=w.reference_height, turbulence=w.turbulence, seed=given["gust_seed"])
    angle = given["rail_angle_deg"]
    out = dataclasses.replace(launch, wind=wind, angle=math.radians(abs(angle)))
    if angle < 0:   # a tilt the other way: the rail leans away from where it would
        out = dataclasses.replace(out, bearing=(out.rail_bearing + 180.0) % 360.0)
    return out


def too_fast_columns(exc: TooFast) -> dict:
    """The row of a sample flown past the Mach range the methods cover: neither go nor no-go but incomplete, and
    counted so (left out, its share went unsaid: "P(no-go) 0.0 %" of the 34 of 40 samples that stayed below)."""
    from .rows import failure
    return {"ready": "incomplete", "failed_checks": "", "warned_checks": "", "error": failure(exc)}


def grounded(rocket, options: DispersionOptions) -> dict:
    """A sample that cannot be flown (too heavy for its motor's draw to leave the rail) assessed as analyze
    assesses it, so it counts as the no-go it is (thrust-to-weight, rail exit) in the probabilities."""
    from .assess import assess
    return assessed_columns(assess(rocket, options))


def assessed_columns(result) -> dict:
    """The row's columns of a sample assessed without a flight (``result``: its ``Analysis`` with its checks)."""
    from .rows import analysis_row
    a = analysis_row(result)
    return {k: a.get(k) for k in ("ready", "verdict", "failed_checks", "warned_checks", "min_margin_cal",
                                  "launch_margin_cal", "burnout_margin_cal", "launch_mass", "launch_cg")}


def _assess(rocket, flight, c: DispersionOptions, day):
    """As ``studies.assess`` (analyze's checks) with the margin at the angle of attack the flight reaches, and the
    sample's wind and rail tilt against the safety code (``day``: its launch)."""
    from ..analysis import analyze
    from ..checks import assess
    from ..flight.max_mach import add_max_mach
    from ..flight.vehicle import vehicle_of
    from ..stability import Thresholds

    result = analyze(rocket, mach=c.mach, thresholds=Thresholds(0.0, c.min_margin, c.max_margin))
    result = add_max_mach(result, c.rail_length, flight=flight)   # its max Mach and max q, in its wind
    # the rail exit in the site's air, as the flight flew (its drag the build-up's, as analyze's)
    return assess(result, rail_length=c.rail_length, wind_limit=c.wind_limit, wind_flight=flight,
                  vehicle=vehicle_of(rocket, c.atmosphere), day=day)


def results(result, flight, wind_margin: float, alpha_max: float) -> dict:
    """A flown sample's result columns: its assessment's, and its flight's (``alpha_max``: rad, the largest angle
    of attack it reached; ``wind_margin``: the margin there)."""
    from .rows import _plain, analysis_row
    a = analysis_row(result)   # (its min_margin_cal counts the rail exit's and the one in its wind too)
    land = flight.landing
    return _plain({
        **{k: a[k] for k in ("ready", "verdict", "failed_checks", "warned_checks")},
        "min_margin_cal": a["min_margin_cal"], "wind_margin_cal": wind_margin,
        **{k: a.get(k) for k in ("launch_margin_cal", "rail_exit_margin_cal", "burnout_margin_cal",
                                 "at_max_mach_margin_cal", "launch_mass", "launch_cg")},
        "alpha_max_deg": math.degrees(alpha_max), "apogee_altitude": flight.apogee.altitude,
        "max_speed": flight.max_speed, "max_mach": flight.max_mach, "landing_east": land.x,
        "landing_north": land.y, "landing_distance": land.distance, "landing_bearing_deg": land.bearing,
        "descent_rate": flight.descent_rate})


def wind_margin(result) -> float:
    """The margin at the largest angle of attack the sample's flight reaches, as its ``margin_in_wind`` check
    weighs it (checks.py: the CP at that α and the flight's Mach there, the CG at rail exit); -inf for a tumble,
    NaN with no such check (a model not assessed)."""
    found = next((c for c in result.checks if c.name == "margin_in_wind"), None)
    return math.nan if found is None else -math.inf if found.number is None else found.number