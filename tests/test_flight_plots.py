"""``fly --plot``: signed acceleration along the axis, the whole flight to landing, smooth curves, events marked."""
import numpy as np
import pytest

from windtunnel import load
from windtunnel.flight.atmosphere import G0
from windtunnel.flight.trajectory import Launch, fly
from windtunnel.flight.wind import Wind
from windtunnel.present.flight_plots import DENSE_STEP, MAX_POINTS, dense_phases, flight_figure, plot_flight

from conftest import EXAMPLES
from test_flight import BURN, THRUST, make_rocket, no_drag


@pytest.mark.parametrize("method", ["point", "memo"])
def test_axial_acceleration_is_the_closed_form_without_drag(method):
    # No drag, vertical: (T − m g)/m while burning, exactly −g after burnout (memo eq. 28 with D = 0).
    rocket = make_rocket()
    f = fly(rocket, Launch(rail_length=0.0), drag=no_drag(rocket), eject="none", method=method)
    coast = (f.t > BURN + 0.01) & (f.t < f.apogee.time - 0.01)
    assert np.allclose(f.axial_acceleration[coast], -G0, atol=1e-6)
    from windtunnel.flight.vehicle import Vehicle, structure_mass
    v = Vehicle(rocket, no_drag(rocket), Launch().atmosphere, structure_mass(rocket))
    burn = (f.t > 0.05) & (f.t < BURN - 0.05)
    expected = THRUST / v.mass_array(f.t[burn]) - G0
    assert np.allclose(f.axial_acceleration[burn], expected, rtol=1e-6)


def test_rigid_axial_acceleration_is_negative_after_burnout():
    rocket = load(EXAMPLES / "alpha.toml")
    f = fly(rocket, Launch(wind=Wind(speed=5.0)), method="rigid")
    coast = (f.t > f.burnout.time + 1e-6) & (f.t < f.ejection.time)
    assert f.axial_acceleration[coast].max() < 0.0
    # just after burnout drag and gravity together slow it: more than g along the (near-vertical) axis
    assert f.axial_acceleration[coast][0] < -G0
    assert np.all(np.abs(f.axial_acceleration) <= f.acceleration + 1e-9)   # a component, never above the whole


@pytest.fixture(scope="module")
def alpha_flight():
    return fly(load(EXAMPLES / "alpha.toml"), Launch(wind=Wind(speed=5.0)), method="rigid")


def _figure_axes(fig, ylabel_start):
    axes = [ax for ax in fig.axes if ax.get_ylabel().startswith(ylabel_start)]
    assert len(axes) == 1
    left = axes[0]
    return [left] + [ax for ax in fig.axes if ax is not left and ax.get_shared_y_axes().joined(ax, left)]


def test_the_plot_shows_the_whole_flight_with_the_events(alpha_flight):
    f = alpha_flight
    fig = flight_figure(f)
    fig.canvas.draw()
    altitude = _figure_axes(fig, "altitude above")
    assert len(altitude) == 2            # a long descent: the time axis is broken in two
    assert max(ax.get_xlim()[1] for ax in altitude) >= f.landing.time
    assert altitude[0].get_xlim()[1] < 0.2 * f.landing.time     # the ascent keeps its own wide axis
    texts = " ".join(t.get_text() for ax in altitude for t in ax.texts)
    for name, when in (("rail exit", f.rail_exit.time), ("burnout", f.burnout.time), ("apogee", f.apogee.time),
                       ("ejection", f.ejection.time), ("landing", f.landing.time)):
        assert f"{name} {when:.1f} s" in texts
    # the plotted acceleration is negative from burnout to ejection
    accel = _figure_axes(fig, "acceleration along")
    x, y = np.concatenate([np.asarray(line.get_xdata()) for line in accel[0].lines if line.get_label() == "coast"]), \
        np.concatenate([np.asarray(line.get_ydata()) for line in accel[0].lines if line.get_label() == "coast"])
    assert x.min() == pytest.approx(f.burnout.time) and y.max() < 0


def test_curves_are_dense_and_follow_the_velocity(alpha_flight):
    for p in dense_phases(alpha_flight):
        if p.t[-1] - p.t[0] < 0.05:
            continue
        assert np.diff(p.t).max() <= max(DENSE_STEP, (p.t[-1] - p.t[0]) / (MAX_POINTS - 1)) * 1.0001
        sel = np.isin(alpha_flight.t, p.t)
        assert np.allclose(np.interp(alpha_flight.t[sel], p.t, p.z), alpha_flight.z[sel])   # through every sample
        # the altitude's slope is the sampled vertical speed (Hermite), not chords between samples
        mid = 0.5 * (p.t[1:] + p.t[:-1])
        slope = np.diff(p.z) / np.diff(p.t)
        vz = np.interp(mid, alpha_flight.t, alpha_flight.vz)
        assert np.abs(slope - vz).max() < 0.02 * np.abs(alpha_flight.vz).max()


def test_plot_file_is_written(alpha_flight, tmp_path):
    out = plot_flight(alpha_flight, tmp_path / "f.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("wind_from", [270.0, 90.0])
def test_the_ground_tracks_landing_label_stays_inside_its_axes(wind_from):
    """A landing at the east end of the track had "75 m towards 90°" run past the plot's frame."""
    f = fly(load(EXAMPLES / "alpha.toml"), Launch(wind=Wind(speed=5.0, from_bearing=wind_from)), method="rigid")
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    fig = flight_figure(f)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    [ax] = [ax for ax in fig.axes if ax.get_ylabel().startswith("north of")]
    [label] = [t for t in ax.texts if " m towards " in t.get_text()]
    box, frame = label.get_window_extent(canvas.get_renderer()), ax.get_window_extent()
    assert frame.x0 <= box.x0 and box.x1 <= frame.x1, (box, frame)


def test_a_device_opening_after_the_charge_is_plotted_as_two_events(run_cli, write_design, tmp_path, monkeypatch):
    """With a device's deploy_delay fly's plot named the opening "ejection", where fly's rows call it "deployment"
    after the motor's "ejection (charge)": both are marked now, each at its own time."""
    import windtunnel.present.flight_plots as plots
    drawn = {}

    def figure_of(flight, title="", opening="ejection", charge=None):
        drawn["fig"], drawn["flight"] = flight_figure(flight, title, opening, charge), flight
        return drawn["fig"]
    monkeypatch.setattr(plots, "flight_figure", figure_of)
    text = (EXAMPLES / "alpha.toml").read_text().replace("cd = 0.8 ", "deploy_delay = 1\ncd = 0.8 ", 1)
    code, out, err = run_cli("fly", write_design(text), "--plot", str(tmp_path / "f.png"))
    assert code == 0, err
    f = drawn["flight"]
    texts = " ".join(t.get_text() for ax in drawn["fig"].axes for t in ax.texts)
    assert f"ejection charge {f.ejection.time - 1:.1f} s" in texts and f"deployment {f.ejection.time:.1f} s" in texts
    assert "ejection " + f"{f.ejection.time:.1f}" not in texts
