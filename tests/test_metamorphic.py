"""Metamorphic relations for design files: what must not change between two runs, and what must move which way.

Each test builds two (or more) variants of a bundled example and checks a relation physics or geometry
imposes between their answers, whatever the numbers themselves are; none is taken from our own output.
- Invariance: the same rocket written in other units, with a body tube split in two, with four fins given as
  two pairs at 90°, turned about its axis (any fin sets; OpenRocket's example rockets with pods and tube fins).
- Monotonic: bigger fins, nose weight, a heavier motor, wind, rail length, drag, launch angle, canopy size.
- Limits: fins shrinking to nothing (the body-alone CP, Barrowman 1967's nose term), CP(α → 0) = Barrowman's
  CP, the centre of lateral area inside the rocket.
Fast by default; ``pytest -m fuzz`` runs many more examples of the same relations.
"""
from __future__ import annotations

import copy
import dataclasses
import functools
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings, strategies as st

import relations
import windtunnel
from test_realmesh import REAL
from windtunnel.flight.drag import ConstantDrag
from windtunnel.flight.trajectory import Launch, rail_exit
from windtunnel.flight.wind import Wind
from windtunnel.inputs.design import from_dict

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
SINGLE = ["alpha", "big_vonkarman", "four_fin_cone", "freeform", "supersonic", "unstable"]
ALL = SINGLE + ["two_stage"]

# Written out here, not taken from units.py: metres per unit (1 in = 25.4 mm exactly, 1 ft = 12 in) and
# kilograms per unit (1 lb = 0.45359237 kg exactly, 1 oz = 1/16 lb).
METRES = {"mm": 1e-3, "cm": 1e-2, "m": 1.0, "in": 0.0254, "ft": 0.3048}
KILOGRAMS = {"g": 1e-3, "kg": 1.0, "oz": 0.45359237 / 16, "lb": 0.45359237}
# The fields whose bare numbers are lengths in the file's units (README "Design files"); "points" are
# (aft, outward) pairs of lengths. Angles, densities (always kg/m³), C_D and counts have no unit to change.
LENGTH_FIELDS = {"length", "diameter", "fore_diameter", "aft_diameter", "thickness", "cg", "root_chord",
                 "tip_chord", "span", "sweep", "position", "offset", "inner_diameter", "height", "width",
                 "mount_diameter", "deploy_altitude", "rail_length", "wind_height"}

# The point-mass flight's apogee is not determined below about 1e-6 of itself: between rtol 1e-9 and 1e-12 it
# scatters by 1.5e-6 (four_fin_cone: the RHS has kinks, the thrust curve's corners), at the default 1e-7 by up
# to 4.4e-6 from the rtol-1e-11 value. Two runs of the same rocket are held to 1e-5 of the apogee at 1e-9.
RTOL = 1e-9
REL_APOGEE = 1e-5
FAST = settings(max_examples=6, deadline=None)
FUZZ = settings(max_examples=80, deadline=None)


relation = functools.partial(relations.relation, FAST, FUZZ)   # the fast test and its fuzz twin


def data_of(name: str) -> dict:
    return tomllib.loads((EXAMPLES / f"{name}.toml").read_text(encoding="utf-8"))


def build(data: dict, name: str = "variant"):
    return from_dict(copy.deepcopy(data), f"<{name}>", base=EXAMPLES)


def answers(rocket, flight: bool = True) -> dict:
    """The numbers a user reads: CP, CG and mass at launch and burnout, both margins, the verdict, the apogee."""
    a = windtunnel.analyze(rocket)
    out = {"cp": a.aero.cp, "cg": a.launch.cg, "cg_burnout": a.burnout.cg, "mass": a.launch.mass,
           "margin": a.launch_margin.calibers, "margin_burnout": a.burnout_margin.calibers,
           "cla": a.lateral.centroid, "verdict": a.verdict}
    if flight:
        out["apogee"] = windtunnel.fly(rocket, method="point", eject="none", rtol=RTOL).apogee.altitude
    return out


def assert_same(got: dict, want: dict, rel: float, rel_apogee: float = REL_APOGEE) -> None:
    assert got["verdict"] == want["verdict"], (got, want)
    for key, value in want.items():
        if key != "verdict":
            tol = rel_apogee if key == "apogee" else rel
            assert got[key] == pytest.approx(value, rel=tol, abs=1e-12), (key, got[key], value)


def in_units(data: dict, length: str, mass: str) -> dict:
    """The same design with every bare length and mass number rewritten in ``length`` and ``mass`` units.
    Numbers written with their own unit ("24.8 mm") stay as they are."""
    old = data.get("units", {})
    k_len = METRES[old.get("length", "m")] / METRES[length]
    k_mass = KILOGRAMS[old.get("mass", "kg")] / KILOGRAMS[mass]

    def convert(node):
        if isinstance(node, list):
            return [convert(item) for item in node]
        if not isinstance(node, dict):
            return node
        out = {}
        for key, value in node.items():
            bare = isinstance(value, (int, float)) and not isinstance(value, bool)
            if key in LENGTH_FIELDS and bare:
                out[key] = value * k_len
            elif key == "mass" and bare:
                out[key] = value * k_mass
            elif key == "inertia" and bare:
                out[key] = value * k_mass * k_len ** 2
            elif key == "points":
                out[key] = [[p * k_len for p in point] for point in value]
            else:
                out[key] = convert(value)
        return out

    new = convert(data)
    new["units"] = {"length": length, "mass": mass}
    return new


# ---------------------------------------------------------------------------------------------- invariance

@relation(name=st.sampled_from(ALL), length=st.sampled_from(sorted(METRES)), mass=st.sampled_from(sorted(KILOGRAMS)))
def test_the_unit_system_changes_nothing(name, length, mass):
    """mm, cm, m, inches or feet; grams, kg, ounces or pounds: SI inside, so the answers agree to rounding
    (1e-9 relative: the conversion's float error is 1e-16; the apogee 1e-5, the integration's, see RTOL)."""
    data = data_of(name)
    flight = name in SINGLE
    assert_same(answers(build(in_units(data, length, mass)), flight), answers(build(data), flight), rel=1e-9)


def split_first_body(data: dict) -> dict:
    """The first body tube replaced by two of half its length, same diameter, wall and material, one after the other,
    each named as its own (two tubes alike under one name read as a table pasted twice)."""
    new = copy.deepcopy(data)
    comps = new["component"]
    i = next(k for k, c in enumerate(comps) if c["kind"] == "body")
    half = dict(comps[i], length=comps[i]["length"] / 2)
    name = half.get("name", "body")
    comps[i:i + 1] = [dict(half, name=f"{name} (fore)"), dict(half, name=f"{name} (aft)")]
    return new


@pytest.mark.parametrize("name", SINGLE)
def test_a_body_tube_split_in_two_is_the_same_rocket(name):
    """Two tubes of half the length butted together are the tube: the same mass and CG (the wall's volume is
    additive), the same CP (a cylinder has no normal force at small α, Barrowman 1967), the same drag (the
    wetted area and the rocket's length are unchanged), so the same margin and apogee."""
    data = data_of(name)
    assert_same(answers(build(split_first_body(data))), answers(build(data)), rel=1e-9)


def as_pairs(data: dict) -> dict:
    """Each four-fin set written as two sets of two, the second rolled 90° from the first."""
    new = copy.deepcopy(data)
    sets = []
    for f in new["fins"]:
        if f.get("count") == 4:
            roll = f.get("roll", 0.0)
            sets += [dict(f, count=2, roll=roll, name="pair A"), dict(f, count=2, roll=roll + 90.0, name="pair B")]
        else:
            sets.append(f)
    new["fins"] = sets
    return new


@pytest.mark.parametrize("name", ["four_fin_cone", "supersonic"])   # the bundled four-fin designs
def test_four_fins_as_two_pairs_at_90_degrees(name):
    """Two pairs crossed at 90° are the four fins: the same fins in the same places (mass, CG) and, since a pair's
    normal force goes as sin² of its roll to the flow and sin² + cos² = 1, the cross's normal force at any roll
    (Barrowman 1967: N/2 fins' worth for N = 4) and the same CP, drag and apogee."""
    data = data_of(name)
    assert any(f.get("count") == 4 for f in data["fins"])
    assert_same(answers(build(as_pairs(data))), answers(build(data)), rel=1e-9)


FIN_SETS = st.lists(st.tuples(st.integers(1, 6), st.floats(0.0, 360.0), st.floats(0.0, 0.06)), min_size=1, max_size=3)


def with_fin_sets(rocket, sets):
    """The rocket's first fin set as (count, roll in degrees, moved forward by m) sets, all of that planform."""
    f = rocket.fins[0]
    return dataclasses.replace(rocket, fins=tuple(
        dataclasses.replace(f, count=n, roll=math.radians(roll), x_root_le=f.x_root_le - ahead, name=f"set {i}")
        for i, (n, roll, ahead) in enumerate(sets)))


@relation(sets=FIN_SETS)
def test_the_conservative_roll_is_the_forward_most_one(sets):
    """The centre of lateral area is given at the roll that puts it furthest forward, or at a roll a person can set
    within SETTABLE_TOLERANCE (0.1 mm) of it: no roll of a brute-force sweep (2881 rolls over a whole turn) may find
    it further forward than that, whatever fin sets the rocket carries (three fins rolled 0.25° are given at 0°,
    0.08 mm behind the best)."""
    from windtunnel.aero.lateral import SETTABLE_TOLERANCE, shadow_centroids
    rocket = with_fin_sets(build(data_of("alpha")), sets)
    roll = windtunnel.analyze(rocket).lateral.roll_angle
    _, got = shadow_centroids(rocket, np.array([roll]))
    # In blocks of ~100 rolls: one call over all 2881 builds a (roll × strip × edge) array too large for the
    # cache, 5× slower than the same numbers in blocks.
    dense = min(shadow_centroids(rocket, block)[1].min()
                for block in np.array_split(np.linspace(0, 2 * math.pi, 2881), 29))
    assert got[0] <= dense + SETTABLE_TOLERANCE + 1e-12 * rocket.length


ORK = sorted((REAL.parent / "openrocket").glob("*.ork"))   # beside the real meshes (test_realmesh finds them)


def turned(rocket, degrees: float):
    """The whole rocket turned about its axis: every fin set, tube fin set and pod (its fins go round with it)."""
    d = math.radians(degrees)
    return dataclasses.replace(rocket, fins=tuple(dataclasses.replace(f, roll=f.roll + d) for f in rocket.fins),
                               tube_fins=tuple(dataclasses.replace(t, roll=t.roll + d) for t in rocket.tube_fins),
                               pods=tuple(dataclasses.replace(p, roll=p.roll + d) for p in rocket.pods))


@relation(sets=FIN_SETS, turn=st.floats(0.0, 360.0))
def test_rolling_the_whole_rocket_changes_nothing(sets, turn):
    """Every fin set turned by one angle is the same rocket seen from elsewhere: the same mass and CG, the same CP
    (at its worst roll for fewer than three fins) and conservative centre of lateral area. Both worst rolls are
    searched by sampling, to 2°/64 at the last (lateral.py; the CP's 1°/256): a minimum between samples
    moves by its slope times that, up to 1.2e-5 of the length over 80 fuzz examples, so 5e-5 of it here. The
    centre of lateral area may also be a roll a person can set (the first fin upright, or between two), taken
    within SETTABLE_TOLERANCE of the furthest forward: those rolls turn with the rocket, so the two may differ
    by that much (two fins at 60° and three at 0°, turned 1°: 0.06 mm)."""
    from windtunnel.aero.lateral import SETTABLE_TOLERANCE
    base = with_fin_sets(build(data_of("alpha")), sets)
    a, b = answers(base, flight=False), answers(turned(base, turn), flight=False)
    for key in ("cg", "mass"):
        assert b[key] == pytest.approx(a[key], rel=1e-9), key
    assert b["cp"] == pytest.approx(a["cp"], abs=5e-5 * base.length)
    assert b["cla"] == pytest.approx(a["cla"], abs=5e-5 * base.length + SETTABLE_TOLERANCE)


@pytest.mark.parametrize("path", ORK, ids=lambda p: p.stem)
@pytest.mark.parametrize("degrees", [7.0, 100.0])
def test_an_openrocket_design_turned_about_its_axis(path, degrees):
    """OpenRocket's example rockets (pods, tube fins, single fins, two stages) turned about their axis: the same
    CP, the same centre of lateral area and CP at 90° (5e-5 of the length, the roll searches' sampling; measured
    ≤ 2e-5). Found by it: a pod's edge-on fin was left out of the outline at exactly 0°, 0.38 mm of centroid."""
    rocket = windtunnel.load(path)
    a, b = windtunnel.analyze(rocket), windtunnel.analyze(turned(rocket, degrees))
    assert b.aero.cp == pytest.approx(a.aero.cp, rel=1e-9)
    assert b.lateral.centroid == pytest.approx(a.lateral.centroid, abs=5e-5 * rocket.length)
    assert b.extras["cp_high_alpha"] == pytest.approx(a.extras["cp_high_alpha"], abs=5e-5 * rocket.length)


# ---------------------------------------------------------------------------------------------- monotonic

def with_fins(data: dict, **scale) -> dict:
    """The first fin set with its span and/or root chord scaled, the root's leading edge kept where it was."""
    new = copy.deepcopy(data)
    rocket = build(data)
    f, fins = new["fins"][0], rocket.fins[0]
    unit = METRES[new.get("units", {}).get("length", "m")]
    f.setdefault("position", fins.x_root_le / unit)
    for key, k in scale.items():
        f[key] = f[key] * k
        if key == "root_chord" and "tip_chord" in f:
            f["tip_chord"] = min(f["tip_chord"], f[key])
    return new


@relation(name=st.sampled_from(["alpha", "four_fin_cone", "unstable"]), k=st.floats(1.05, 2.0))
def test_a_longer_span_moves_the_cp_aft_and_raises_the_margin(name, k):
    """More span, the fins' leading edge fixed: more fin lift behind the rest of the rocket's, so the CP moves aft
    (Barrowman 1967: the fin term's CNα grows as (s/d)², its CP moves aft with the mean chord's position)."""
    data = data_of(name)
    a, b = answers(build(data), flight=False), answers(build(with_fins(data, span=k)), flight=False)
    assert b["cp"] > a["cp"]
    assert b["margin"] > a["margin"]


@relation(name=st.sampled_from(["alpha", "four_fin_cone", "unstable"]), k=st.floats(0.5, 0.95))
def test_a_longer_root_chord_moves_the_cp_aft(name, k):
    """A longer root chord, its leading edge and tip fixed, adds fin area behind the shorter one's (the shorter
    fin is inside the longer): the CP moves aft and the margin grows. (The longer fin is the example's own:
    its trailing edge is at the aft end, where a longer one would overhang.)"""
    data = data_of(name)
    longer, shorter = answers(build(data), flight=False), answers(build(with_fins(data, root_chord=k)), flight=False)
    assert longer["cp"] > shorter["cp"]
    assert longer["margin"] > shorter["margin"]


def with_mass(data: dict, grams: float, at_fraction: float) -> dict:
    new = copy.deepcopy(data)
    length = build(data).length / METRES[new.get("units", {}).get("length", "m")]
    new.setdefault("mass", []).append({"name": "added", "mass": f"{grams} g", "position": at_fraction * length})
    return new


@relation(name=st.sampled_from(SINGLE), grams=st.floats(1.0, 200.0), where=st.floats(0.02, 0.12))
def test_nose_weight_moves_the_cg_forward_and_raises_the_margin(name, grams, where):
    """Weight in the nose (the first 2–12 % of the length, ahead of any CG) pulls the CG towards it; the CP is a
    property of the shape and does not move, so the margin grows, at launch and at burnout."""
    data = data_of(name)
    a, b = answers(build(data), flight=False), answers(build(with_mass(data, grams, where)), flight=False)
    assert b["cg"] < a["cg"] and b["cg_burnout"] < a["cg_burnout"]
    assert b["cp"] == pytest.approx(a["cp"], rel=1e-12)
    assert b["margin"] > a["margin"] and b["margin_burnout"] > a["margin_burnout"]


@relation(name=st.sampled_from(SINGLE), grams=st.floats(1.0, 100.0))
def test_a_heavier_motor_casing_moves_the_cg_aft(name, grams):
    """The motor sits at the aft end, behind the rocket's CG: more casing mass there moves the CG aft at launch and
    at burnout (the casing stays) and lowers both margins."""
    rocket = build(data_of(name))
    m, dm = rocket.motor, grams / 1000
    curve = None if m.motor.mass_curve is None else tuple(x + dm for x in m.motor.mass_curve)   # an .rse's masses
    heavier = dataclasses.replace(rocket, motor=dataclasses.replace(
        m, motor=dataclasses.replace(m.motor, total_mass=m.motor.total_mass + dm, mass_curve=curve)))
    a, b = answers(rocket, flight=False), answers(heavier, flight=False)
    assert b["cg"] > a["cg"] and b["cg_burnout"] > a["cg_burnout"]
    assert b["mass"] == pytest.approx(a["mass"] + dm, rel=1e-9)
    assert b["margin"] < a["margin"] and b["margin_burnout"] < a["margin_burnout"]


def rigid(rocket, wind: float, **launch):
    return windtunnel.fly(rocket, Launch(wind=Wind(speed=wind, from_bearing=270.0), **launch), method="rigid")


@relation(name=st.sampled_from(["alpha", "four_fin_cone"]), w1=st.floats(0.5, 8.0), extra=st.floats(0.5, 4.0))
def test_more_wind_more_angle_of_attack_at_rail_exit_and_more_drift(name, w1, extra):
    """The wind across the rail-exit velocity sets α there (tan α = w / V for a vertical rail): more wind, more α.
    Under the canopy the rocket drifts with the wind (memo: drift = wind × descent time): more wind, more
    drift, from the ejection to the landing, downwind (east, for a wind from the west)."""
    rocket = build(data_of(name))
    a, b = rigid(rocket, w1), rigid(rocket, w1 + extra)
    assert b.dynamics.alpha_rail_exit > a.dynamics.alpha_rail_exit > 0
    drift_a = a.landing.x - a.ejection.x
    drift_b = b.landing.x - b.ejection.x
    assert drift_b > drift_a > 0


@relation(name=st.sampled_from(SINGLE), l1=st.floats(0.3, 1.5), extra=st.floats(0.1, 1.5))
def test_a_longer_rail_gives_a_faster_rail_exit(name, l1, extra):
    """On the rail the thrust exceeds weight and drag while the motor burns: the rocket accelerates all the way,
    so a longer rail (within the burn) releases it faster."""
    rocket = build(data_of(name))
    a, b = rail_exit(rocket, Launch(rail_length=l1)), rail_exit(rocket, Launch(rail_length=l1 + extra))
    assert b.time <= rocket.motor.motor.burn_time
    assert b.speed > a.speed > 0


@relation(name=st.sampled_from(SINGLE), cd=st.floats(0.2, 1.0), extra=st.floats(0.02, 0.5))
def test_more_drag_a_lower_apogee(name, cd, extra):
    """More drag on the same flight takes energy at every instant of the climb: a lower apogee (memo eq. 28)."""
    rocket = build(data_of(name))

    def apogee(c):
        drag = ConstantDrag(c, rocket.reference_area)
        return windtunnel.fly(rocket, drag=drag, method="point", eject="none").apogee.altitude
    assert apogee(cd + extra) < apogee(cd)


@relation(name=st.sampled_from(SINGLE), deg=st.floats(0.0, 25.0), extra=st.floats(1.0, 10.0))
def test_a_steeper_lean_a_lower_apogee_and_a_longer_range(name, deg, extra):
    """Leaning the rail further from the vertical (up to 35°) spends more of the impulse horizontally: less apogee,
    more ground covered to the ballistic landing (memo eq. 34: the path bends over sooner)."""
    rocket = build(data_of(name))

    def flight(d):
        return windtunnel.fly(rocket, Launch(angle=math.radians(d)), method="point", eject="none")
    a, b = flight(deg), flight(deg + extra)
    assert b.apogee.altitude < a.apogee.altitude
    assert abs(b.landing.x) > abs(a.landing.x)


@relation(name=st.sampled_from(["alpha", "four_fin_cone", "big_vonkarman"]), k=st.floats(1.1, 2.5))
def test_a_bigger_parachute_a_slower_descent(name, k):
    """memo eq. 26: the terminal speed v = sqrt(2W / (ρ C_D S)), S = π D²/4, so v ∝ 1/D: the descent rate at
    landing scales as the inverse of the canopy's diameter (1 %: both have settled; the same air)."""
    rocket = build(data_of(name))
    bigger = dataclasses.replace(rocket, recovery=dataclasses.replace(rocket.recovery,
                                                                      diameter=k * rocket.recovery.diameter))

    def rate(r):
        return abs(windtunnel.fly(r, method="point", eject="apogee").descent_rate)
    a, b = rate(rocket), rate(bigger)
    assert b < a
    assert a / b == pytest.approx(k, rel=0.01)


# ---------------------------------------------------------------------------------------------- limits

def metres(value, unit: float) -> float:
    """A design file's length: a bare number in the file's unit, or "24.8 mm"."""
    if isinstance(value, str):
        number, name = value.split()
        return float(number) * METRES[name]
    return value * unit


def nose_cp(nose: dict, unit: float) -> float:
    """The nose's own CP, Barrowman 1967 eq. 3-67: X = (L·A(L) − V)/(A(L) − A(0)) = L − V/A(L) for a pointed
    nose, its volume integrated here by quadrature of the tangent ogive's or the cone's radius; with no fins and
    a plain tube behind it that is the whole rocket's CP at α → 0 (the tube adds no normal force)."""
    from scipy.integrate import quad
    length, radius = metres(nose["length"], unit), metres(nose["diameter"], unit) / 2
    if nose["shape"] == "conical":
        def r(x):
            return radius * x / length
    else:   # tangent ogive: the arc of radius ρ = (R² + L²)/2R tangent to the tube at x = L
        rho = (radius ** 2 + length ** 2) / (2 * radius)

        def r(x):
            return math.sqrt(rho ** 2 - (length - x) ** 2) + radius - rho
    volume = quad(lambda x: math.pi * r(x) ** 2, 0.0, length, epsabs=1e-15)[0]
    return length - volume / (math.pi * radius ** 2)


@pytest.mark.parametrize("name", ["alpha", "four_fin_cone"])
def test_fins_shrinking_to_nothing_leave_the_body_alone(name):
    """As the span goes to 0 the CP tends to the nose's (the body alone), monotonically, and the rocket goes
    unstable: its CG is behind the nose cone."""
    data = data_of(name)
    body_cp = nose_cp(data["component"][0], METRES[data["units"]["length"]])
    gaps = []
    for k in (0.5, 0.1, 0.02, 0.004):
        got = answers(build(with_fins(data, span=k)), flight=False)
        gaps.append(got["cp"] - body_cp)
    assert all(g > 0 for g in gaps) and gaps == sorted(gaps, reverse=True), gaps
    assert gaps[-1] < 0.01 * build(data).length, gaps   # within 1 % of the length at 0.4 % of the span
    assert got["margin"] < 0 and got["verdict"] == "unstable"


@relation(name=st.sampled_from(SINGLE), mach=st.floats(0.05, 0.6))
def test_cp_at_vanishing_alpha_is_barrowmans(name, mach):
    """The CP(α) curve starts at the Barrowman CP: the body-lift term is ∝ sin²α (OpenRocket tech. doc. §3.2.2),
    so it vanishes at α → 0 faster than the linear terms (0.05°: 1e-3 of the length)."""
    rocket = build(data_of(name))
    with pytest.warns(windtunnel.UnitWarning, match="reads as radians too"):   # (0.05°, as meant: said of the API)
        a = windtunnel.analyze(rocket, mach=mach, alpha=0.05)
    assert a.extras["cp_at_alpha"]["cp"] == pytest.approx(a.aero.cp, abs=1e-3 * rocket.length)


@pytest.mark.parametrize("name", ALL)
def test_the_centre_of_lateral_area_is_inside_the_rocket(name):
    """The centroid of the side outline is an average of stations of the rocket: between the nose tip and the tail,
    and (the fins adding area behind the nose) aft of the body-alone outline's."""
    rocket = build(data_of(name))
    got = windtunnel.analyze(rocket).lateral
    bare = windtunnel.analyze(dataclasses.replace(rocket, fins=())).lateral
    assert 0 < got.centroid < rocket.length
    assert got.centroid > bare.centroid and got.area > bare.area
