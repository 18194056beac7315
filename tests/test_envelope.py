"""The stability envelope against what analyze --alpha gives at the same angles (issue 11)."""
import json
import math

import numpy as np
import pytest

from conftest import EXAMPLES


def analyze_json(run_cli, *args):
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    return json.loads(out)


def margin_at(run_cli, design, alpha_deg, cg, *extra):
    """The margin at α from analyze --alpha (its CP there), for the CG of one state."""
    data = analyze_json(run_cli, design, "--alpha", f"{alpha_deg:.6f}", *extra)
    assert data["cp_at_alpha"]["alpha_deg"] == pytest.approx(alpha_deg)
    return (data["cp_at_alpha"]["cp"] - cg) / data["reference_diameter"]


def test_freeform_envelope_agrees_with_alpha_at_the_limit_angles(run_cli):
    design = EXAMPLES / "freeform.toml"
    data = analyze_json(run_cli, design)
    env = data["envelope"]
    state = env["states"][env["governing"]]
    assert state["alpha_limit_deg"] == pytest.approx(env["alpha_limit_deg"])
    # The crosswind is met at rail exit: the CP against α there is at the rail exit's Mach, not the analysis's.
    assert env["mach"] == data["rail_exit"]["mach"] != data["mach"]
    at_rail = ("--mach", repr(env["mach"]))
    # The CP passes ahead of the CG from about 30° (the tool's own CP(α) since issue 13: Jorgensen's η, fins
    # lifting on their own planform, their CP at the quarter chord until Joessel's law passes it).
    assert 28 < env["alpha_unstable_deg"] < 32
    assert margin_at(run_cli, design, env["alpha_limit_deg"], state["cg"], *at_rail) == pytest.approx(1.0, abs=0.02)
    assert margin_at(run_cli, design, env["alpha_unstable_deg"], state["cg"], *at_rail) == \
        pytest.approx(0.0, abs=0.02)
    # Below the limit angle the margin holds, at any angle analyze --alpha is asked about.
    for a in np.linspace(0, env["alpha_limit_deg"] - 0.5, 4):
        assert margin_at(run_cli, design, a, state["cg"], *at_rail) >= 1.0 - 1e-9
    # Every state's limit is where its own margin meets the required one (burnout's at the analysis's Mach).
    for name, s in env["states"].items():
        at = () if name == "burnout" else at_rail
        assert margin_at(run_cli, design, s["alpha_limit_deg"], s["cg"], *at) == pytest.approx(1.0, abs=0.02), name
    assert env["states"]["launch"]["cg"] == pytest.approx(data["launch"]["cg"])
    assert env["states"]["burnout"]["cg"] == pytest.approx(data["burnout"]["cg"])
    assert env["states"]["rail_exit"]["cg"] == pytest.approx(data["rail_exit"]["cg"])


def test_max_crosswind_is_the_rail_exit_speed_times_tan_alpha_limit(run_cli):
    data = analyze_json(run_cli, EXAMPLES / "freeform.toml")
    env, rail = data["envelope"], data["rail_exit"]
    assert env["rail_speed"] == pytest.approx(rail["speed"])
    # W = V tan α: the wind across a rocket leaving the rail at V turns it to α = atan(W/V).
    assert env["max_crosswind"] == pytest.approx(rail["speed"] * math.tan(math.radians(env["alpha_limit_deg"])))
    assert env["unstable_crosswind"] == pytest.approx(rail["speed"] * math.tan(math.radians(env["alpha_unstable_deg"])))
    assert env["wind_limit"] == pytest.approx(20 * 0.44704)      # 20 mph, NFPA 1122 / NAR
    code, out, _ = run_cli("analyze", EXAMPLES / "freeform.toml")
    assert f"max crosswind at rail exit {env['max_crosswind']:.1f} m/s" in out


def test_a_margin_that_holds_to_90_degrees_is_said_as_no_crosswind_limit(run_cli):
    """The Alpha on a 1/2A3-4T keeps 1 cal to 90° (JSON: no alpha_limit, no max_crosswind), and its envelope line
    read "max crosswind at rail exit any (leaving the rail …": it now says "no crosswind limit at rail exit"."""
    args = (EXAMPLES / "alpha.toml", "--motor", "Estes 1/2A3-4T")
    env = analyze_json(run_cli, *args)["envelope"]
    assert env["alpha_limit_deg"] is None and env["max_crosswind"] is None
    code, out, err = run_cli("analyze", *args)
    assert code == 0, err
    assert "; no crosswind limit at rail exit (leaving the rail at " in out and "rail exit any" not in out, out


def test_required_margin_moves_the_limit_angle(run_cli):
    design = EXAMPLES / "alpha.toml"
    one = analyze_json(run_cli, design)["envelope"]
    two = analyze_json(run_cli, design, "--min-margin", "1.5")["envelope"]
    assert two["required_margin_cal"] == 1.5 and two["alpha_limit_deg"] < one["alpha_limit_deg"]
    state = two["states"][two["governing"]]
    assert margin_at(run_cli, design, two["alpha_limit_deg"], state["cg"], "--min-margin", "1.5", "--mach",
                     repr(two["mach"])) == pytest.approx(1.5, abs=0.02)


def test_unstable_rocket_has_no_angle_of_safety(run_cli):
    env = analyze_json(run_cli, EXAMPLES / "unstable.toml")["envelope"]
    assert env["alpha_limit_deg"] == 0 and env["alpha_unstable_deg"] == 0 and env["max_crosswind"] == 0


def test_no_motor_gives_angles_but_no_crosswind():
    import windtunnel
    from dataclasses import replace
    rocket = replace(windtunnel.load(EXAMPLES / "freeform.toml"), motor=None)
    env = windtunnel.analyze(rocket).envelope
    assert [s.state for s in env.states] == ["launch"]
    assert env.alpha_limit is not None and env.max_crosswind is None
    assert env.to_dict()["max_crosswind"] is None


def test_envelope_crossing_is_refined_between_grid_points():
    """Against a CP(α) known in closed form: x_cp(α) = 0.40 m − 0.20 m · sin α, CG 0.30 m, d 0.03 m."""
    from windtunnel.envelope import envelope

    class Model:
        reference_diameter = 0.03

        def cp(self, alpha):
            return 0.40 - 0.20 * np.sin(np.asarray(alpha))

    env = envelope(Model(), {"launch": 0.30}, required=1.0, rail_speed=15.0)
    # m(α) = (0.10 − 0.20 sin α)/0.03: m = 1 at sin α = 0.35, m = 0 at sin α = 0.5 (α = 30°)
    assert env.alpha_limit == pytest.approx(math.asin(0.35), abs=1e-6)
    assert env.alpha_unstable == pytest.approx(math.radians(30.0), abs=1e-6)
    assert env.max_crosswind == pytest.approx(15.0 * math.tan(math.asin(0.35)), rel=1e-5)


def test_rail_exit_state_added_is_the_envelope_of_all_three():
    """Adding the rail exit to an analysis's envelope keeps its launch and burnout states as they are: the
    result is the envelope worked out afresh for all three CGs (the CP against α does not depend on the CG)."""
    import windtunnel
    from windtunnel.envelope import envelope, with_rail_exit
    env = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml")).envelope
    cgs = {s.state: s.cg for s in env.states}
    added = with_rail_exit(env, cgs["launch"] + 0.004, 14.0)
    fresh = envelope(env.model, {"launch": cgs["launch"], "rail exit": cgs["launch"] + 0.004,
                                 "burnout": cgs["burnout"]}, env.required, 14.0, env.wind_limit)
    assert [s.state for s in added.states] == ["launch", "rail exit", "burnout"]
    assert added.to_dict() == fresh.to_dict()
    for a, b in zip(added.states, fresh.states):
        assert np.array_equal(a.margin, b.margin)
    assert with_rail_exit(added, cgs["launch"], 15.0).to_dict() == with_rail_exit(env, cgs["launch"], 15.0).to_dict()


def test_fine_grids_evaluated_together_give_each_grid_alone():
    """The envelope evaluates the CP on all its crossings' fine grids at once, kept on the model: the same
    envelope as a model keeping nothing, whose every grid is evaluated alone; and the analysis's CP at 90°, taken
    from the envelope's grid, is the model's own there."""
    import windtunnel
    from windtunnel.envelope import COARSE, envelope

    result = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml"))
    model = result.envelope.model

    class Alone:   # the same CP(α), no ``kept``: each grid worked out on its own
        reference_diameter, mach = model.reference_diameter, model.mach

        def cp(self, alpha):
            return model.cp(alpha)

    cgs = {"launch": result.launch.cg, "rail exit": result.launch.cg + 0.002, "burnout": result.burnout.cg}
    for required in (0.5, 1.0, 2.0):
        together, alone = envelope(model, cgs, required, 15.0), envelope(Alone(), cgs, required, 15.0)
        assert together.to_dict() == alone.to_dict()
    assert COARSE[-1] == math.pi / 2
    assert result.extras["cp_high_alpha"] == float(model.cp(np.array([math.pi / 2]))[0])


def test_rail_exit_added_with_a_wind_limit_is_the_envelope_of_that_limit():
    """``with_rail_exit`` given a wind limit is the envelope with the rail exit added and that limit set (checks.assess
    makes the one copy), the smallest angles worked out once as they are asked again."""
    import dataclasses

    import windtunnel
    from windtunnel.envelope import with_rail_exit
    env = windtunnel.analyze(windtunnel.load(EXAMPLES / "alpha.toml")).envelope
    cg = env.states[0].cg + 0.004
    added = with_rail_exit(env, cg, 14.0, 5.0)
    assert added.to_dict() == with_rail_exit(dataclasses.replace(env, wind_limit=5.0), cg, 14.0).to_dict()
    assert added.wind_limit == 5.0 and with_rail_exit(env, cg, 14.0).wind_limit == env.wind_limit
    assert (added.alpha_limit, added.governing, added.alpha_unstable) == \
        (added._smallest("alpha_limit")[0], added._smallest("alpha_limit")[1], added._smallest("alpha_unstable")[0])


def _met_at_rail_exit(envelope: dict) -> dict:
    """An envelope's JSON without its burnout state (at the analysis's Mach: not one the crosswind meets)."""
    return {**envelope, "states": {k: v for k, v in envelope["states"].items() if k != "burnout"}}


@pytest.mark.parametrize("mach", ["0.05", "0.9"])
def test_the_crosswind_envelope_is_at_the_rail_exits_mach_whatever_the_analysis_mach(run_cli, mach):
    """freeform leaves the rail at Mach 0.046. With --mach 0.9 its envelope was taken at Mach 0.9: GO, "fly only in
    winds below 4.7 m/s", unstable only from 10.5 m/s, against NO-GO at the default 0.3 (9.1 m/s) with a 10 m/s wind
    limit. The crosswind meets it at rail exit, at that Mach: the same envelope and go / no-go at any --mach. (The
    limit a wind at 10 m: its 9.0 m/s at the rail's top is 12.5 m/s there, within a 30 mph limit.)"""
    args = (EXAMPLES / "freeform.toml", "--wind-limit", "30 mph")
    base, other = analyze_json(run_cli, *args), analyze_json(run_cli, *args, "--mach", mach)
    assert base["ready"] == other["ready"] == "no-go"
    assert _met_at_rail_exit(other["envelope"]) == _met_at_rail_exit(base["envelope"]) and other["mach"] == float(mach)
    assert base["envelope"]["mach"] == base["rail_exit"]["mach"] < 0.05
    check = next(c for c in other["checks"] if c["name"] == "envelope")
    env = base["envelope"]
    ratio = env["wind_limit_at_rail_top"] / env["wind_limit"]
    assert check["status"] == "fail" and check["value"] == pytest.approx(env["max_crosswind"] / ratio)
    # (above the safety code's 8.94 m/s limit at 10 m: GO with a warning there, as the README says)
    assert 8.94 < 12.0 < env["unstable_crosswind"] / ratio < 13.4 and 8.9 < env["unstable_crosswind"] < 9.1


def test_the_rail_exit_crossing_is_the_one_worked_out_by_hand_at_the_rail_exits_mach():
    """The envelope's rail-exit state against a root of its margin found by bisection on the α model made afresh at
    the rail exit's Mach (its CG at rail exit), and the crosswind against V·tan of the smallest such angle; at α = 0
    that margin is margin_rail_exit's (Barrowman at the same Mach)."""
    import windtunnel
    from windtunnel.aero.alpha import alpha_model
    from windtunnel.studies.assess import Conditions, assess
    rocket = windtunnel.load(EXAMPLES / "freeform.toml")
    result = assess(rocket, Conditions(mach=0.9))
    env, rail = result.envelope, result.extras["rail_exit"]
    model, d = alpha_model(rocket, rail["mach"]), rocket.reference_diameter

    def root(cg, level):
        lo, hi = 0.0, math.radians(89.0)   # margin above the level at lo, below at hi
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if (model.cp(np.array([mid]))[0] - cg) / d >= level else (lo, mid)
        return lo

    state = next(s for s in env.states if s.state == "rail exit")
    assert state.cg == rail["cg"]
    assert state.alpha_limit == pytest.approx(root(rail["cg"], 1.0), abs=1e-5)
    assert state.alpha_unstable == pytest.approx(root(rail["cg"], 0.0), abs=1e-5)
    assert state.margin[0] == pytest.approx(rail["margin_cal"], abs=1e-12)
    smallest = min(root(s.cg, 1.0) for s in env.states)
    assert env.max_crosswind == pytest.approx(rail["speed"] * math.tan(smallest), rel=1e-5)
    # the analysis's own Mach gives another CP there, further aft (what was taken before)
    at_analysis = alpha_model(rocket, 0.9)
    assert at_analysis.cp(np.array([state.alpha_unstable]))[0] > model.cp(np.array([state.alpha_unstable]))[0] + 1e-4


def test_the_burnout_state_stands_at_the_analysis_mach_and_takes_no_part_in_the_crosswind():
    """At burnout the rocket flies at its fastest: a crosswind at the rail exit's speed and Mach never meets it there.
    A burnout CG 20 mm aft of the launch's (a motor ahead of the CG) fell below the required margin first, and its
    angle was turned into a crosswind at the rail exit's 15 m/s: it governed the envelope. Now its state is the
    analysis's, at its Mach (as the burnout margin), and the crosswind is that of the launch and rail exit."""
    import windtunnel
    from windtunnel.aero.alpha import at_mach
    from windtunnel.envelope import envelope, with_rail_exit
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    result = windtunnel.analyze(rocket)
    launch = result.launch.cg
    env = envelope(result.envelope.model, {"launch": launch, "burnout": launch + 0.02}, 1.0)
    assert env.governing == "burnout"   # no rail exit: every state's angles
    added = with_rail_exit(env, launch - 0.001, 15.0, model=at_mach(env.model, rocket, 0.05))
    assert [s.state for s in added.states] == ["launch", "rail exit", "burnout"]
    burnout = added.states[2]   # at the analysis's Mach, as it was (worked out again, on the same model)
    assert burnout.to_dict() == env.states[1].to_dict() and np.array_equal(burnout.margin, env.states[1].margin)
    launch_state, rail_state = added.states[:2]
    assert added.governing == "launch" and added.alpha_limit == launch_state.alpha_limit
    assert env.states[1].alpha_limit < added.alpha_limit <= rail_state.alpha_limit
    assert added.max_crosswind == pytest.approx(15.0 * math.tan(launch_state.alpha_limit))
    assert added.alpha_unstable == min((s.alpha_unstable for s in (launch_state, rail_state)
                                        if s.alpha_unstable is not None), default=None)
    assert added.to_dict()["states"]["burnout"] == env.states[1].to_dict()


def test_the_crosswind_s_angles_work_out_only_the_states_it_meets():
    """With a rail exit the crosswind weighs the launch and rail-exit states alone: asked first, its angles work out
    those alone (a sweep's row asks nothing else: the burnout state's CP against α at the analysis's Mach is never
    worked out), and they are the angles of the envelope whose every state was worked out first."""
    import windtunnel
    from windtunnel.aero.alpha import at_mach
    from windtunnel.envelope import with_rail_exit
    for name in ("alpha", "freeform", "supersonic"):
        rocket = windtunnel.load(EXAMPLES / f"{name}.toml")
        result = windtunnel.analyze(rocket)
        static = result.envelope.model
        rail = at_mach(static, rocket, 0.05)
        met, whole = (with_rail_exit(result.envelope, result.launch.cg - 0.001, 15.0, model=rail) for _ in range(2))
        before = set(static.kept)
        angles = (met.alpha_limit, met.alpha_unstable, met.governing, met.max_crosswind)
        assert "states" not in vars(met) and set(static.kept) == before   # nothing of the burnout state worked out
        whole.states   # every state first
        assert set(static.kept) > before
        assert angles == (whole.alpha_limit, whole.alpha_unstable, whole.governing, whole.max_crosswind)
        assert met.to_dict() == whole.to_dict()


def _tilted(tmp_path, launch: str):
    """examples/alpha.toml launched from ``launch``'s [launch] table."""
    path = tmp_path / "tilted.toml"
    path.write_text((EXAMPLES / "alpha.toml").read_text() + f"\n[launch]\n{launch}\n")
    return path


def test_the_max_crosswind_off_a_tilted_rail_is_the_wind_that_meets_its_alpha_limit_there(run_cli, tmp_path):
    """Off a 20° rail leaning downwind the α limit is met at W = V sin α / cos(α − 20°) (the air met V r − W e,
    gust.gust_at), not V tan α across a plumb rail: 8.6 m/s at the rail's top, 12.1 at 10 m, read 9.4 and 13.3."""
    plumb = analyze_json(run_cli, EXAMPLES / "alpha.toml")["envelope"]
    tilt = math.radians(20)
    for launch, beta in (("rail_angle = 20\nrail_bearing = 90", tilt),   # still air: the worst, downwind (α > 20°)
                         ('rail_angle = 20\nrail_bearing = 90\nwind = "5 m/s"\nwind_from = 270', tilt),   # downwind
                         ('rail_angle = 20\nrail_bearing = 90\nwind = "5 m/s"\nwind_from = 90', -tilt)):  # into it
        env = analyze_json(run_cli, _tilted(tmp_path, launch))["envelope"]
        v, a = env["rail_speed"], math.radians(env["alpha_limit_deg"])
        assert a > tilt and env["alpha_limit_deg"] == pytest.approx(plumb["alpha_limit_deg"], abs=0.5)
        assert env["max_crosswind"] == pytest.approx(v * math.sin(a) / math.cos(a - beta), rel=1e-9)
        # the crosswind found, fed back through the gust's geometry, gives the α limit again
        w, lean = env["max_crosswind"], math.sin(beta)
        assert math.atan2(w * math.sqrt(1 - lean * lean), v - w * lean) == pytest.approx(a, rel=1e-9)
        assert (env["max_crosswind"] < v * math.tan(a)) == (beta > 0)
    code, out, _ = run_cli("analyze", _tilted(tmp_path, "rail_angle = 20\nrail_bearing = 90"))
    assert "off the 20° rail, the wind from behind its lean (no wind direction given: the worst)" in out
    code, out, _ = run_cli("pivot", _tilted(tmp_path, "rail_angle = 20\nrail_bearing = 90"))
    v, a = plumb["rail_speed"], math.radians(plumb["alpha_limit_deg"])
    assert "off the 20° rail" in out and f"max crosswind at rail exit {v * math.tan(a):.1f} m/s" not in out


def test_no_wind_direction_takes_the_bearing_whose_air_meets_the_alpha_limit_at_the_least_wind():
    """Below the tilt the worst lean along the wind is α itself (W = V sin α, the wind square to the air met); no
    bearing of the wind reaches α with less, by the gust's geometry (gust.gust_at)."""
    from windtunnel.envelope import Envelope
    tilt, v = math.radians(20), 15.0
    env = Envelope(np.zeros(1), 1.0, (), rail_speed=v, rail_tilt=tilt)
    for alpha in np.radians([5.0, 12.0, 20.0, 30.0, 60.0]):
        w = env.crosswind(alpha)
        assert w == pytest.approx(v * math.sin(alpha) / math.cos(alpha - min(alpha, tilt)), rel=1e-12)
        reached = [math.atan2(w * math.cos(b), v - w * math.sin(b))
                   for b in np.arcsin(np.sin(tilt) * np.cos(np.radians(np.arange(0, 360, 0.25))))]
        assert max(reached) == pytest.approx(alpha, abs=1e-6) and max(reached) <= alpha + 1e-9
    plumb = Envelope(np.zeros(1), 1.0, (), rail_speed=v)
    assert plumb.crosswind(0.3) == v * math.tan(0.3) and plumb.crosswind(math.pi / 2) == math.inf
