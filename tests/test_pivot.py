"""The emulated pivot experiment (pivot.py): sweep, classification, readings and dynamics."""
import json
import math

import numpy as np
import pytest
from scipy.integrate import trapezoid   # numpy's own is numpy 2's; the floor is numpy 1.26

import windtunnel
from windtunnel import pivot as pv
from windtunnel.aero.alpha import Coefficients, alpha_model
from windtunnel.aero.lateral import lateral_area

from conftest import EXAMPLES
from test_alpha import EXAMPLE_FILES, FINNED_STABLE, LB, LN, R, body_alone, finned


def experiment(rocket, **kw):
    return pv.run(rocket, **kw)


# --- the sweep ------------------------------------------------------------------------------------------

def test_sweep_is_the_moment_written_out():
    """cm[i, j] = CN(α_j)·(X_cp(α_j) − x_i)/d, checked pivot by pivot against the model."""
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    model = alpha_model(rocket)
    alpha = pv.alpha_grid(0, 90, 5)
    pivots = np.linspace(0, rocket.length, 7)
    s = pv.sweep(model, pivots, alpha)
    cn, cp = model.cn_and_cp(alpha)
    for i, x in enumerate(pivots):
        np.testing.assert_allclose(s.cm[i, 1:], cn[1:] * (cp[1:] - x) / rocket.reference_diameter,
                                   rtol=1e-10, atol=1e-12)
    assert np.all(s.cm[:, 0] == 0)


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.stem)
def test_moving_the_pivot_aft_never_makes_the_model_more_stable(path):
    s = experiment(windtunnel.load(path), pivots=150).sweep
    assert np.all(np.diff(s.cm, axis=0) <= 1e-12)              # every α: the moment only falls aft
    for deg in (1, 5, 15, 45, 90):
        sign = pv.moment_sign(s, math.radians(deg))
        assert np.all(np.diff(sign) <= 0)                      # restoring → neutral → diverging, never back
    # The largest displacement from which a model returns to zero only shrinks as the pivot moves aft.
    restoring = s.cm[:, 1:] > 0
    reach = np.where(restoring.all(axis=1), len(s.alpha) - 1, np.argmin(restoring, axis=1))
    assert np.all(np.diff(reach) <= 0)


def test_body_alone_classification_by_hand():
    """No fins: the CP starts at the cone's Barrowman CP 2L_n/3 and moves aft toward the planform centroid
    as the crossflow grows (Jorgensen). So, by hand: a pivot ahead of 2L_n/3 returns from any angle; one
    behind the planform centroid turns away at any angle; one between leaves 0° and trims where
    X_cp(α*) = x_p, a stable balance (α = 0 is then unstable)."""
    rocket = body_alone()
    x_cone = 2 * LN / 3
    a_tri, a_rect = R * LN, 2 * R * LB
    x_plan = (a_tri * 2 * LN / 3 + a_rect * (LN + LB / 2)) / (a_tri + a_rect)
    pivots = np.array([0.5 * x_cone, 0.5 * (x_cone + x_plan), x_plan + 0.05])
    s = pv.sweep(alpha_model(rocket), pivots, pv.alpha_grid(0, 90, 0.5))
    assert list(pv.pattern(s)) == ["+", "-+", "-"]
    eq = pv.equilibria(s, 1)
    assert [e.stable for e in eq] == [False, True]
    trim = eq[1].alpha
    assert float(s.model.cp(np.array([trim]))[0]) == pytest.approx(pivots[1], abs=1e-4 * rocket.length)
    assert pv.equilibria(s, 0) == [pv.Equilibrium(0.0, True)]
    assert pv.equilibria(s, 2) == [pv.Equilibrium(0.0, False)]


def test_heavily_finned_rocket_classification():
    """Big fins (span 3 calibers, chord 80 mm at the tail): their lift slope (~80/rad) swamps the nose's 2,
    so the low-α CP sits just ahead of the fins' quarter chord (LN + LB − 0.08 + 0.02); at 90° the long body's
    crossflow pulls the CP well forward. By hand: the nose tip and mid-body return from every angle; a pivot
    at the tail diverges at every angle; between the two CPs the model returns from small displacements and
    turns away from large ones."""
    rocket = finned(4, chord=0.08, span=0.12)
    exp = experiment(rocket, pivots=400)
    s = exp.sweep
    cp0, cp90 = exp.model.cp0, float(exp.model.cp(np.array([math.pi / 2]))[0])
    quarter = LN + LB - 0.08 + 0.25 * 0.08
    assert quarter - 0.01 < cp0 < quarter
    assert cp90 < cp0 - R                                        # high-α CP over half a caliber ahead
    pats = pv.pattern(s)
    assert pats[0] == "+" and pats[np.searchsorted(s.pivots, 0.5 * rocket.length)] == "+"
    assert pats[-1] == "-"
    between = np.searchsorted(s.pivots, 0.5 * (cp0 + cp90))
    assert pats[between].startswith("+-")
    kinds = [g.pattern for g in exp.ranges]
    assert kinds[0] == "+" and kinds[-1] == "-"


# --- the memo's readings --------------------------------------------------------------------------------

@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.stem)
@pytest.mark.parametrize("count", [37, 200])
def test_emulated_cp_is_the_model_cp_at_the_displacement(path, count):
    rocket = windtunnel.load(path)
    exp = experiment(rocket, pivots=count, displacements=(1, 5, 15, 45, 90))
    for reading in exp.readings:
        assert reading.cp == pytest.approx(float(exp.model.cp(np.array([reading.displacement]))[0]),
                                           abs=1e-9 * rocket.length)
        # The grid pivots ahead of the reading return (tend to), those behind do not.
        sign = pv.moment_sign(exp.sweep, reading.displacement)
        ahead = exp.sweep.pivots < reading.cp - 0.5 * exp.sweep.spacing
        assert np.all(sign[ahead] == 1) and np.all(sign[exp.sweep.pivots > reading.cp + 0.5 * exp.sweep.spacing] == -1)


@pytest.mark.parametrize("path", FINNED_STABLE, ids=lambda p: p.stem)
def test_one_degree_reading_is_barrowman_within_half_a_percent_of_length(path):
    rocket = windtunnel.load(path)
    exp = experiment(rocket, displacements=(1,))
    assert abs(exp.low_alpha.cp - exp.barrowman_cp) < 0.005 * rocket.length


def test_one_degree_reading_of_a_body_dominated_rocket_moves_by_the_crossflow():
    """Tiny fins (examples/unstable.toml): body lift η C_dc (A_p/A_ref) α² is comparable with the small
    CNα·α already at 1°, so the 1° reading moves aft of Barrowman by about
    (CN_cross/CN)(x_cross − X_cp0); the model's own terms are checked against that estimate."""
    rocket = windtunnel.load(EXAMPLES / "unstable.toml")
    exp = experiment(rocket, displacements=(1,))
    model = exp.model
    a = math.radians(1)
    cross = [t for t in model.terms if t.term == "crossflow"]
    cn_x = sum(t.cn90 for t in cross) * math.sin(a) ** 2
    x_x = sum(t.cn90 * t.x90 for t in cross) / sum(t.cn90 for t in cross)
    estimate = cn_x / (model.cn_alpha * a + cn_x) * (x_x - model.cp0)
    assert exp.low_alpha.cp - exp.barrowman_cp == pytest.approx(estimate, rel=0.05)


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.stem)
def test_fifteen_degree_reading_lies_between_barrowman_and_lateral_area(path):
    rocket = windtunnel.load(path)
    exp = experiment(rocket)
    lo, hi = sorted((exp.barrowman_cp, exp.lateral_centroid))
    assert lo < exp.low_alpha.cp < hi


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.stem)
def test_high_alpha_reading_against_the_lateral_area(path):
    """Equal weights: the 90° reading is the centre of lateral area; default weights: it moves by
    (x_f − x_b)(w_f A_f/(w_b A_b + w_f A_f) − A_f/(A_b + A_f)) (closed form, as in test_alpha)."""
    rocket = windtunnel.load(path)
    lat = lateral_area(rocket)
    equal = experiment(rocket, coefficients=Coefficients(cdc=1.2, eta=1.0, fin_cn90=1.2))
    assert equal.high_alpha.cp == pytest.approx(lat.centroid, abs=1e-6 * rocket.length)
    exp = experiment(rocket)
    x, r = rocket.profile()
    a_b = float(trapezoid(2 * r, x))
    x_b = float(trapezoid(2 * r * x, x)) / a_b
    a_f = lat.area - a_b
    x_f = (lat.area * lat.centroid - a_b * x_b) / a_f
    w_b, w_f = exp.model.eta * 1.2, 1.2
    implied = (x_f - x_b) * (w_f * a_f / (w_b * a_b + w_f * a_f) - a_f / (a_b + a_f))
    assert exp.high_alpha.cp - lat.centroid == pytest.approx(implied, abs=2e-4 * rocket.length)


def test_returns_limit_differs_when_the_cp_moves_aft():
    """Body-dominated rocket: the CP moves aft with α, so a pivot between X_cp(0) and X_cp(15°) tends to
    return from 15° but trims short of zero: returning all the way needs a pivot ahead of Barrowman's CP."""
    exp = experiment(windtunnel.load(EXAMPLES / "unstable.toml"))
    assert exp.low_alpha.returns_limit == pytest.approx(exp.barrowman_cp, rel=1e-12)
    assert exp.low_alpha.cp > exp.low_alpha.returns_limit + 0.01


# --- dynamics -----------------------------------------------------------------------------------------

def test_inertia_about_the_pivot_is_parallel_axis():
    assert pv.pivot_inertia(2e-4, 0.05, 0.18, np.array([0.18, 0.08]))[1] == pytest.approx(2e-4 + 0.05 * 0.01)


def test_small_swings_have_the_linear_period():
    """At 0.5° the model is linear: I_p θ'' = −k θ − c θ', k = q A_ref CNα (X_cp0 − x_p), so the
    damped period is 2π/sqrt(k/I_p − (c/2I_p)²), c the damping written out from the component slopes."""
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    exp = experiment(rocket)
    x_p, speed = exp.cg - 0.03, 8.0
    motion = pv.simulate(exp.model, [x_p], math.radians(0.5), speed, exp.inertia, exp.mass, exp.cg,
                         duration=4.0, fps=200, step=1 / 2000, friction=0.0, settle=0.0)
    q = 0.5 * 1.225 * speed**2
    k = q * exp.model.reference_area * exp.model.cn_alpha * (exp.model.cp0 - x_p)
    i_p = exp.inertia + exp.mass * (exp.cg - x_p) ** 2
    c = 0.5 * 1.225 * speed * exp.model.reference_area * sum(t.cn_alpha * (t.x0 - x_p) ** 2
                                                             for t in exp.model.terms)
    period = 2 * math.pi / math.sqrt(k / i_p - (c / (2 * i_p)) ** 2)
    th = motion.theta[:, 0]
    up = np.nonzero((th[:-1] < 0) & (th[1:] >= 0))[0]
    t_up = motion.t[up] + (0 - th[up]) / (th[up + 1] - th[up]) * (motion.t[1] - motion.t[0])
    assert np.mean(np.diff(t_up)) == pytest.approx(period, rel=0.01)
    # and it decays at the rate the damping gives
    peaks = [th[i] for i in range(1, len(th) - 1) if th[i] > th[i - 1] and th[i] >= th[i + 1]]
    assert peaks[-1] / peaks[0] == pytest.approx(math.exp(-c / (2 * i_p) * period * (len(peaks) - 1)), rel=0.05)


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.stem)
def test_released_models_do_what_the_sweep_predicts(path):
    """Ahead of every CP → returns; at the 15° CP → holds; behind every CP (0–180°) → points downstream."""
    rocket = windtunnel.load(path)
    exp = experiment(rocket)
    pivots = pv.demo_pivots(exp, math.radians(15))
    s = pv.sweep(exp.model, np.array(pivots), pv.alpha_grid(0, 90, 1))
    assert list(pv.pattern(s))[0] == "+" and list(pv.pattern(s))[2] == "-"
    assert pv.moment_sign(s, math.radians(15))[1] == 0
    motion = pv.simulate(exp.model, pivots, math.radians(15), 10.0, exp.inertia, exp.mass, exp.cg, 2.0)
    assert motion.outcome == ("returns", "holds", "points downstream")


def test_a_swing_that_has_not_died_away_is_judged_by_its_moment_curve(write_design):
    """A finless four-fin cone on a pin ahead of every CP swings through 0° for minutes (its nose alone damps it):
    the outcome was read wherever the swing happened to be after the 120 s settling time, so the demo's panel (a)
    said "holds at 15°" or "heading to trim at −10°" beside a model swinging back through 0° (memo fig. 9-16 a).
    Judged by its moment curve (the one stable trim its energy reaches: 0°) it returns, with a swing still going."""
    text = (EXAMPLES / "four_fin_cone.toml").read_text()
    fins = text.index("[[fins]]")
    finless = write_design(text[:fins] + text[text.index("\n[", fins + 5) + 1:])
    exp = experiment(windtunnel.load(finless))
    ahead = pv.demo_pivots(exp, math.radians(15))[0]
    for seconds in (3.0, 8.0):
        motion = pv.simulate(exp.model, [ahead], math.radians(15), 10.0, exp.inertia, exp.mass, exp.cg, seconds)
        assert motion.outcome == ("returns",) and abs(motion.final_theta[0]) < math.radians(3)
        assert motion.judged[0] and not motion.either_side[0]
        assert np.ptp(motion.theta[:, 0]) > math.radians(5)   # and it is a swing, not a model at rest


# --- the command -----------------------------------------------------------------------------------------

def test_pivot_command_table_json_and_plot(run_cli, tmp_path):
    from PIL import Image

    design = EXAMPLES / "alpha.toml"
    code, out, _ = run_cli("pivot", design, "--pivots", "120")
    assert code == 0
    assert "low-α CP  (displaced 15°)" in out and "high-α CP (displaced 90°)" in out
    assert "restoring: returns to 0°" in out and "diverging" in out
    code, out, _ = run_cli("pivot", design, "--json", "--alpha", "0:60:2", "--low", "5", "--high", "60")
    assert code == 0
    data = json.loads(out)
    assert data["cp_vs_alpha"]["alpha_deg"][-1] == 60 and len(data["cp_vs_alpha"]["alpha_deg"]) == 31
    assert [r["displacement_deg"] for r in data["readings"]] == [5, 60]
    rocket = windtunnel.load(design)
    model = alpha_model(rocket)
    assert data["readings"][0]["cp"] == pytest.approx(float(model.cp(np.radians([5.0]))[0]))
    assert data["cp"] == pytest.approx(windtunnel.analyze(rocket).aero.cp)
    assert data["ranges"][0]["first_pivot"] == 0 and data["ranges"][-1]["last_pivot"] == pytest.approx(rocket.length)
    plot = tmp_path / "pivot.png"
    code, out, _ = run_cli("pivot", design, "--plot", plot)
    assert code == 0 and Image.open(plot).format == "PNG"


def test_pivot_command_options_change_the_model(run_cli):
    code, out, _ = run_cli("pivot", EXAMPLES / "alpha.toml", "--json", "--cdc", "1.2", "--eta", "1",
                           "--fin-cn90", "1.2")
    assert code == 0
    data = json.loads(out)
    lat = lateral_area(windtunnel.load(EXAMPLES / "alpha.toml"))
    assert data["readings"][-1]["cp"] == pytest.approx(lat.centroid, abs=1e-6)
    assert data["model"]["eta"] == 1.0


@pytest.mark.parametrize("args,field", [(["--alpha", "5:90"], "--alpha"), (["--alpha", "0:x"], "--alpha"),
                                        (["--plot", "out.jpg"], "--plot")])
def test_pivot_command_bad_input_is_one_line_and_exit_2(run_cli, tmp_path, args, field):
    code, out, err = run_cli("pivot", EXAMPLES / "alpha.toml", *args)
    assert code == 2 and field in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("name", ["alpha", "four_fin_cone"])
def test_design_and_its_exported_mesh_give_the_same_readings(run_cli, tmp_path, name):
    """Two inputs, one model: the design file and the STL the tool exports from it must agree."""
    mesh = tmp_path / f"{name}.stl"
    code, _, err = run_cli("export", EXAMPLES / f"{name}.toml", "-o", mesh)
    assert code == 0, err
    design, stl = (experiment(windtunnel.load(p)) for p in (EXAMPLES / f"{name}.toml", mesh))
    length = design.rocket.length
    for a, b in zip(design.readings, stl.readings):
        assert b.cp == pytest.approx(a.cp, abs=0.01 * length)
    assert stl.barrowman_cp == pytest.approx(design.barrowman_cp, abs=0.005 * length)
    # From the mesh too, equal crossflow weights put the 90° CP on the (mesh's own) centre of lateral area.
    equal = experiment(windtunnel.load(mesh), coefficients=Coefficients(cdc=1.2, eta=1.0, fin_cn90=1.2))
    assert equal.high_alpha.cp == pytest.approx(equal.lateral_centroid, abs=1e-5 * length)


def test_pivot_command_reads_a_mesh_with_the_analyze_options(run_cli, tmp_path):
    mesh = tmp_path / "alpha.stl"
    assert run_cli("export", EXAMPLES / "alpha.toml", "-o", mesh)[0] == 0
    code, out, err = run_cli("pivot", mesh, "--units", "mm", "--material", "PLA", "--json")
    assert code == 0, err
    design = experiment(windtunnel.load(EXAMPLES / "alpha.toml"))
    assert json.loads(out)["readings"][0]["cp"] == pytest.approx(design.low_alpha.cp, abs=0.01 * design.rocket.length)
    code, out, err = run_cli("pivot", EXAMPLES / "alpha.toml", "--units", "mm")
    assert code == 2 and "--units" in err


def test_pivot_command_takes_a_measured_cg(run_cli):
    import json
    code, out, err = run_cli("pivot", "--json", "--cg", "190 mm", "--pivots", "50")
    assert code == 0, err
    data = json.loads(out)
    assert data["launch"]["cg"] == pytest.approx(0.190)


@pytest.mark.parametrize("name", ["alpha.toml", "four_fin_cone.toml"])
def test_range_text_says_what_the_dynamics_do_past_90_degrees(name):
    """A model released at 89° on a pivot of a range that turns away there comes to rest where the range's
    text says: at its trim past 90°, or pointing downstream. Checked by integrating the motion (pivot.simulate)."""
    rocket = windtunnel.load(EXAMPLES / name)
    exp = pv.run(rocket, pivots=120)
    away = [g for g in exp.ranges if g.pattern.endswith("-")]
    assert away
    for g in away:
        picks = np.linspace(g.start, g.stop, 4)
        motion = pv.simulate(exp.model, picks, math.radians(89), 10.0, exp.inertia, exp.mass, exp.cg, 0.1)
        if g.trims_past is None:
            assert "point downstream" in g.behaviour
            assert set(motion.outcome) == {"points downstream"}, (g, motion.outcome)
        else:
            lo, hi = np.degrees(g.trims_past)
            assert f"trims at {lo:.0f}°" in g.behaviour
            assert np.all((np.degrees(motion.final_angle) > lo - 1) & (np.degrees(motion.final_angle) < hi + 1))


def test_pivot_plot_draws_the_rocket_true_to_shape_and_names_the_regions():
    """The outline's axes have equal scales in x and z and line up with the map; every text is on the figure."""
    from windtunnel.present import pivot_plots

    exp = pv.run(windtunnel.load(EXAMPLES / "alpha.toml"))
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = pivot_plots.pivot_figure(exp)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    ax_map, ax_out = [ax for ax in fig.axes if ax.get_title().startswith("moment")][0], fig.axes[-1]
    box = ax_out.get_window_extent()
    (x0, x1), (z0, z1) = ax_out.get_xlim(), ax_out.get_ylim()
    assert (box.width / (x1 - x0)) == pytest.approx(box.height / (z1 - z0), rel=0.01)     # 1 mm = 1 mm
    assert box.x0 == pytest.approx(ax_map.get_window_extent().x0, abs=1.0)
    assert box.width == pytest.approx(ax_map.get_window_extent().width, abs=1.0)
    bounds = exp.outline.bounds
    assert z0 <= bounds[1] * 1000 and z1 >= bounds[3] * 1000                              # the whole outline
    # the side view it is (not a mirrored planform): the Alpha's three fins at a roll of 0°, one straight up (12 +
    # 50 mm from the axis), two at ±120° foreshortened to half that below it (and their thickness)
    drawn = np.concatenate([patch.get_xy() for patch in ax_out.patches])
    assert drawn[:, 1].max() == pytest.approx(62.0, abs=0.5) and drawn[:, 1].min() == pytest.approx(-31.0, abs=1.0)
    names = [t.get_text() for t in ax_map.texts]
    assert "returns" in names and "turns\naway" in names
    legend = [t.get_text() for t in ax_map.get_legend().get_texts()]
    assert any(t.startswith("holds") for t in legend) and "centre of lateral area" in legend
    page = fig.bbox
    for ax in fig.axes:
        for text in [*ax.texts, ax.title, ax.xaxis.label, ax.yaxis.label]:
            if text.get_text():
                e = text.get_window_extent(renderer)
                assert page.x0 - 1 <= e.x0 and e.x1 <= page.x1 + 1 and page.y0 - 1 <= e.y0 and e.y1 <= page.y1 + 1


def test_pivot_plot_shows_fins_swept_past_the_aft_end_whole(tmp_path):
    """A fin swept 45 mm (tip trailing edge 25 mm past the body's end) was cut at the last pivot, the aft end."""
    from windtunnel.present import pivot_plots
    text = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")
    assert text.count("sweep = 20 ") == 1
    path = tmp_path / "swept.toml"
    path.write_text(text.replace("sweep = 20 ", "sweep = 45 ").replace('file = "Estes_C6.eng"', 'designation = "C6"'),
                    encoding="utf-8")
    exp = pv.run(windtunnel.load(path))
    fig = pivot_plots.pivot_map_figure(exp)
    ax_map, ax_out = fig.axes[:2]
    assert exp.outline.bounds[2] == pytest.approx(0.295, abs=1e-6)   # 220 + 45 + 30 mm
    assert ax_out.get_xlim()[1] >= 295.0 and ax_map.get_xlim() == ax_out.get_xlim()
    assert exp.sweep.pivots[-1] == pytest.approx(0.295)              # pivots to the fin tips (the overall length)


def test_a_reading_past_the_alpha_grid_is_drawn_not_cut_off():
    """``pivot --alpha 0:45:1`` named "pivot reading at 90°: 187.7 mm" in the legend while the axis ended at 45°,
    so its square was off the plot: the axis now reaches every reading (the curve still ends at the grid's)."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from windtunnel.present import pivot_plots
    exp = pv.run(windtunnel.load(EXAMPLES / "alpha.toml"), alpha=np.radians(np.arange(0, 46)), pivots=20)
    ax = Figure().subplots()
    pivot_plots.draw_cp_vs_alpha(ax, exp, legend_at=(0.5, 0.1))
    assert exp.readings[-1].displacement == pytest.approx(math.pi / 2) and math.isfinite(exp.readings[-1].cp)
    assert ax.get_xlim() == pytest.approx((0.0, 90.0))
    assert ax.lines[0].get_xdata()[-1] == pytest.approx(45.0)


def test_pivot_json_says_when_the_model_is_incomplete(run_cli):
    """A script reading ``pivot --json`` of a nose cone alone had no way to tell it from a whole rocket's."""
    import json
    from pathlib import Path
    path = Path("/work/shared/reference/realmesh/olx_nose.stl")
    if not path.is_file():
        pytest.skip("the real meshes are not here")
    nose = json.loads(run_cli("pivot", path, "--json")[1])
    assert nose["incomplete"] and "nose cone alone" in nose["incomplete"][0]
    from conftest import EXAMPLES
    assert json.loads(run_cli("pivot", EXAMPLES / "alpha.toml", "--json")[1])["incomplete"] == []


@pytest.mark.parametrize("option, slip", [("--cdc", "12"), ("--eta", "7"), ("--fin-cn90", "12")])
def test_a_coefficient_out_of_its_physical_range_is_refused(run_cli, option, slip):
    """--cdc 12 (for 1.2) drew an envelope that failed at 3°: the high-α model's coefficients are bounded by what
    bodies and plates give (Jorgensen 1977, Hoerner 1965); 0 leaves the term out."""
    code, out, err = run_cli("pivot", option, slip)
    assert code == 2 and out == "" and option in err and "is not in the range 0.0<=x<=" in err
    assert run_cli("pivot", option, "0")[0] == 0


def test_a_design_without_a_motor_names_its_cg_so(run_cli, tmp_path):
    """No motor: the CG is the rocket's without one, and the table, the envelope line, the JSON and the plot's
    legend say so as analyze does (the table read "CG (launch)" and "the margin stays ≥ 1 cal to 90°")."""
    from test_report import _without_motor
    from windtunnel.present import pivot_plots
    path = _without_motor(tmp_path)
    code, out, err = run_cli("pivot", path, "--pivots", "40")
    assert code == 0, err
    assert "CG without a motor" in out and "CG (launch)" not in out
    assert "to 90° without a motor" in next(line for line in out.splitlines() if "envelope:" in line)
    code, out, err = run_cli("pivot", path, "--pivots", "40", "--json")
    assert json.loads(out)["launch"]["state"] == "without a motor"
    code, out, err = run_cli("pivot", EXAMPLES / "alpha.toml", "--pivots", "40")
    assert "CG (launch)" in out and "without a motor" not in out
    fig = pivot_plots.pivot_figure(experiment(windtunnel.load(path), pivots=40))
    labels = [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().get_texts()]
    assert any(t.startswith("CG without a motor") for t in labels)
