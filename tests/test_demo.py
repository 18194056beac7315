"""The classroom animation (present/animate.py, ``windtunnel demo``): a valid GIF showing what the physics predicts."""
import math
import shutil

import numpy as np
import pytest
from PIL import Image

import windtunnel
from windtunnel import pivot as pv
from windtunnel.present import animate

from conftest import EXAMPLES, ROOT, cli_output


@pytest.fixture(scope="module")
def exp():
    return pv.run(windtunnel.load(EXAMPLES / "alpha.toml"))


def predicted(exp, pivot: float, displacement: float) -> str:
    """The outcome from the static moment alone, over 0–180° (tabulated model, no integration)."""
    a = np.linspace(0, math.pi, 1801)[1:]
    cn, cp = exp.model.cn_and_cp(a)
    restoring = cn * (cp - pivot) > 0
    if np.all(restoring[a <= math.pi / 2]):
        return "returns"
    if abs(float(exp.model.cp(np.array([displacement]))[0]) - pivot) < 1e-9:
        return "holds"
    if not np.any(restoring):
        return "points downstream"
    return "other"


def test_memo_gif_has_the_frames_and_the_outcomes_the_physics_predicts(exp, tmp_path):
    path = tmp_path / "pivot.gif"
    start = math.radians(15)
    tunnels = animate.memo_tunnels(exp, start)
    demo = animate.render(exp, tunnels, path, displacement=start, duration=0.6, fps=10, dpi=30)
    with Image.open(path) as im:
        assert im.format == "GIF" and im.n_frames == 6 == demo.frames
        assert im.info["duration"] == 100
        first = np.asarray(im.convert("RGB"))
        im.seek(5)
        last = np.asarray(im.convert("RGB"))
    assert not np.array_equal(first, last)                     # it moves
    assert demo.outcomes == tuple(predicted(exp, t.pivot, start) for t in tunnels)
    assert demo.outcomes == ("returns", "holds", "points downstream")
    assert demo.final_angles_deg[0] < 3 and demo.final_angles_deg[1] == pytest.approx(15, abs=0.5)
    assert demo.final_angles_deg[2] > 177
    assert [p.name for p in tmp_path.iterdir()] == ["pivot.gif"]     # no temporary files left


def test_the_drawn_rocket_turns_with_the_motion(exp, tmp_path):
    """The frame-by-frame angle is the integrated one: the ahead-pivot model swings back toward 0."""
    demo = animate.render(exp, [animate.Tunnel(exp.cg - 0.02, "ahead")], tmp_path / "one.gif",
                          displacement=math.radians(30), duration=1.0, fps=10, dpi=30)
    theta = np.degrees(np.abs(demo.motion.theta[:, 0]))
    assert theta[0] == pytest.approx(30) and theta.min() < 5 and demo.outcomes == ("returns",)


def test_demo_command_one_line(run_cli, tmp_path):
    out_file = tmp_path / "pivot.gif"
    code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", out_file, "--duration", "0.3", "--fps", "10",
                             "--dpi", "30")
    assert code == 0, err
    # 0.3 s shows the swings begin, not end: the captions say what the frames show
    assert "swinging back to 0°" in out and "holds at 15°" in out and "turning to point downstream" in out
    assert "still turning at the end of the 0.3 s shown: (a), (c)" in out
    with Image.open(out_file) as im:
        assert im.n_frames == 3


def test_a_bare_pivot_on_the_nose_tip_is_asked_for_its_unit(run_cli, tmp_path):
    """--pivot 0.18 (metres meant) was 0.18 mm, drawn on the nose tip ("pivot at 0.2 mm: returns to 0°"), where
    --cg 0.19 is asked "did you mean 0.19 m"; "0 mm", with its unit, is a pivot at the tip as asked."""
    out_file = tmp_path / "tip.gif"
    code, _, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", out_file, "--pivot", "0.18")
    assert code == 2 and err.strip().endswith(
        '--pivot: a bare 0.18 is 0.18 mm, on the nose tip (within 1% of the length): did you mean "0.18 m"? Or give '
        'its unit to pivot there ("0.18 mm")'), err
    assert not out_file.exists()
    code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", out_file, "--pivot", "0 mm", "--duration", "0.2",
                             "--fps", "10", "--dpi", "30")
    assert code == 0 and "pivot at 0.0 mm" in out, err


def test_a_pivot_outside_the_rocket_and_one_on_its_tip_are_said_with_one_range(run_cli, tmp_path):
    """--pivot 300 was refused as outside (0–270 mm), then --pivot 0 as outside (2.7–270 mm): two ranges for one
    option. The rocket's range is said alone, and a bare 0 is asked for its unit, as "0 mm" pivots there."""
    out_file = tmp_path / "tip.gif"
    code, _, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", out_file, "--pivot", "300")
    assert code == 2 and err.strip().endswith("--pivot: 300 mm is not a point inside this 270 mm rocket (0–270 mm)")
    code, _, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", out_file, "--pivot", "0")
    assert code == 2 and "2.7" not in err and "is not a point inside" not in err, err
    assert err.strip().endswith('a bare 0 is 0 mm, on the nose tip (within 1% of the length): give its unit to pivot '
                                'there ("0 mm")'), err


def test_demo_command_given_pivots(run_cli, tmp_path):
    out_file = tmp_path / "two.gif"
    code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", out_file, "--pivot", "100 mm",
                             "--pivot", "265", "--duration", "0.2", "--fps", "10", "--dpi", "30", "--from", "20")
    assert code == 0, err
    # each pivot as a length in the design's unit, a bare "265" too (it read "pivot at 265" beside "265 mm")
    assert "pivot at 100.0 mm: swinging back to 0°" in out and "pivot at 265.0 mm: turning to point downstream" in out


@pytest.mark.parametrize("args,field", [(["-o", "x.avi"], "-o"), (["--pivot", "2 m"], "--pivot"),
                                        (["--pivot", "abc"], "--pivot")])
def test_demo_bad_input(run_cli, tmp_path, args, field):
    code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "--duration", "0.1", "--dpi", "30", *args)
    assert code == 2 and field in err and "Traceback" not in err


@pytest.mark.skipif(shutil.which("ffmpeg") is not None, reason="ffmpeg is installed")
def test_mp4_without_ffmpeg_says_so(run_cli, tmp_path):
    code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", tmp_path / "x.mp4", "--duration", "0.1")
    assert code == 2 and "ffmpeg" in err
    assert not list(tmp_path.iterdir())


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg is not installed")
def test_mp4_with_ffmpeg(exp, tmp_path):
    path = tmp_path / "pivot.mp4"
    animate.render(exp, animate.memo_tunnels(exp, math.radians(15)), path, duration=0.3, fps=10, dpi=30)
    assert path.stat().st_size > 0 and path.read_bytes()[4:8] == b"ftyp"


def _amber(rgb: np.ndarray) -> np.ndarray:
    """Pixels of the pivot ring's amber (#ffb000), allowing for the GIF palette and anti-aliasing."""
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    return (r > 225) & (g > 150) & (g < 200) & (b < 60)


@pytest.fixture(scope="module")
def default_gif(tmp_path_factory):
    """The demo exactly as ``windtunnel demo`` writes it with no options (the classroom default)."""
    return cli_output(tmp_path_factory, "demo", "pivot.gif")


def test_default_gif_is_projector_sized_and_small(default_gif):
    with Image.open(default_gif) as im:
        width, height = im.size
    assert width >= 1280 and default_gif.stat().st_size < 3e6


def test_default_gif_shows_the_pivot_in_every_frame(exp, default_gif):
    """The pivot ring is found at its place (each tunnel's centre) in every frame, over the CP dot in (b)."""
    demo = animate.render(exp, animate.memo_tunnels(exp, math.radians(15)), default_gif.with_name("again.gif"),
                          duration=0.2)
    with Image.open(default_gif) as im:
        assert im.size == demo.size
        for index in range(im.n_frames):
            im.seek(index)
            rgb = np.asarray(im.convert("RGB"))
            for col, row in demo.pivot_pixels:
                c, r = int(round(col)), int(round(row))
                patch = _amber(rgb[r - 12:r + 13, c - 12:c + 13])
                # a ring: amber around the centre, not at it (the CP or the body shows through)
                assert patch.sum() > 60, (index, col, row)
                assert not _amber(rgb[r - 1:r + 2, c - 1:c + 2]).any()
        assert _amber(rgb).sum() < 4 * 400       # amber marks the pivots (and the legend) only


def test_angles_are_signed_continuous_and_name_the_side(exp, tmp_path):
    """θ > 0 swings the tail up (nose down); the shown angle follows the integrated one past ±180°."""
    start = math.radians(15)
    demo = animate.render(exp, animate.memo_tunnels(exp, start), tmp_path / "a.gif", displacement=start,
                          duration=3.0, fps=15, dpi=30)
    shown = np.array([[float(t.split("°")[0].split("=")[1].replace("−", "-")) for t in row]
                      for row in demo.angle_texts])
    assert shown[0] == pytest.approx([15, 15, 15])
    np.testing.assert_allclose(shown, np.round(np.degrees(np.unwrap(demo.motion.theta, axis=0)), 1), atol=0.051)
    assert np.abs(np.diff(shown, axis=0)).max() < 180          # never folded or wrapped
    assert shown[:, 2].max() > 180                             # the tail pivot swings past pointing downstream
    for row, angles in zip(demo.angle_texts, shown):
        for text, deg in zip(row, angles):
            side, ahead = math.sin(math.radians(deg)), math.cos(math.radians(deg))
            nose = "nose down" if side > 0 else "nose up"
            if ahead < -0.51:   # turned well past square to the wind ("+177°, nose down" was read literally)
                assert text.endswith("tail into the wind")
            elif abs(ahead) < 0.49 and abs(side) > 0.01:   # near square ("+263.8°, tail into the wind" was drawn
                assert text.endswith(f"side-on, {nose}")     # side-on, nose up)
            elif ahead > 0.51 and abs(side) > 0.01:
                assert text.endswith(nose) and "side-on" not in text
    assert animate.angle_text(math.radians(263.8)) == "θ = +263.8°, side-on, nose up"
    assert animate.angle_text(math.radians(277.6)) == "θ = +277.6°, side-on, nose up"
    assert animate.angle_text(math.radians(177)) == "θ = +177.0°, tail into the wind"


def test_labels_follow_the_release_angle_and_free_flight(exp):
    low = animate.memo_tunnels(exp, math.radians(15))
    high = animate.memo_tunnels(exp, math.radians(90), free_flight=True)
    assert "low-α CP (15°, Mach 0.3)" in low[1].label and len(low) == 3
    assert "high-α CP (90°, Mach " in high[1].label
    assert high[3].pivot == exp.cg and "free flight" in high[3].label
    assert high[1].pivot == pytest.approx(exp.high_alpha.model_cp, abs=1e-9)


def test_the_captions_say_what_the_frames_show(tmp_path):
    """The unstable rocket released at 60° in free flight: its caption said "trims at 150°" where the last of
    6 s of frames showed +215° (the trim at ±150° reached through +180°, still swinging): now it is heading to
    +210°, and a model that comes to rest within the frames is said to, at the angle its last frames show."""
    exp = pv.run(windtunnel.load(EXAMPLES / "unstable.toml"), displacements=(60.0, 90.0), mach=0.03)
    start = math.radians(60)
    demo = animate.render(exp, animate.memo_tunnels(exp, start, free_flight=True), tmp_path / "u.gif",
                          displacement=start, duration=6, dpi=30)
    assert demo.captions[3] == "heading to trim at +210°" and not demo.settled[3]
    assert demo.captions[:3] == ("swinging back to 0°", "holds at 60°", "turning to point downstream")
    last = np.degrees(np.unwrap(demo.motion.theta, axis=0)[-1])
    assert abs(last[3] - 210) < 10 and math.degrees(demo.motion.final_theta[3]) == pytest.approx(210, abs=0.5)
    longer = animate.render(exp, [animate.Tunnel(exp.cg, "free flight")], tmp_path / "v.gif", displacement=start,
                            duration=30, fps=5, dpi=30)
    assert longer.captions == ("trims at +210°",) and longer.settled == (True,)
    assert float(longer.angle_texts[-1][0].split("°")[0].split("+")[1]) == pytest.approx(210, abs=3)


RT_DEMO = ROOT.parent / "shared" / "reference" / "realmesh" / "rt_demo.stl"   # a third party's (../shared)
needs_rt_demo = pytest.mark.skipif(not RT_DEMO.is_file(), reason="the real meshes are not here")


@needs_rt_demo
def test_a_four_tunnel_gif_keeps_within_the_readmes_3_mb(tmp_path):
    """rt_demo.stl with --free-flight was 3.05 MB for the default 8 s: each frame now keeps only the pixels that
    changed (transparent elsewhere), and decodes to the same pictures."""
    exp = pv.run(windtunnel.load(RT_DEMO), mach=0.03)
    path = tmp_path / "rt.gif"
    frames = []
    real = animate._write_gif

    def kept(p, pictures, fps):
        pictures = [np.array(rgb) for rgb in pictures]      # each a copy: render draws them in one buffer
        frames.extend(pictures)
        real(p, pictures, fps)

    animate._write_gif = kept
    try:
        demo = animate.render(exp, animate.memo_tunnels(exp, math.radians(15), free_flight=True), path,
                              duration=2.0)
    finally:
        animate._write_gif = real
    assert len(demo.tunnels) == 4 and demo.frames == 30
    assert path.stat().st_size / demo.frames * 8 * 15 < 3e6      # the default 8 s at 15 fps
    with Image.open(path) as im:
        im.seek(0)
        first = np.asarray(im.convert("RGB")).astype(int)
        im.seek(29)
        last = np.asarray(im.convert("RGB")).astype(int)
    for shown, drawn in ((first, frames[0]), (last, frames[29])):
        assert np.abs(shown - drawn).max(axis=2).mean() < 3       # the palette's shades, not another picture
    assert not np.array_equal(first, last)


@needs_rt_demo
def test_demo_takes_a_measured_cg_as_analyze_does(run_cli, tmp_path, monkeypatch):
    """rt_demo.stl tumbled about its CG assumed as solid PLA, and demo took no --cg: now a measured one places the
    mesh's own mass so the rocket balances there (its swing with it, as analyze --cg's), and a design's is the CG
    drawn and the free-flight pivot; a point outside the rocket is refused as analyze refuses it."""
    import json

    seen = {}
    real = animate.render

    def spy(exp, tunnels, *args, **kwargs):
        seen.update(exp=exp, tunnels=tunnels)
        return real(exp, tunnels, *args, **kwargs)

    monkeypatch.setattr(animate, "render", spy)
    mesh = RT_DEMO
    short = ("--duration", "0.2", "--fps", "5", "--dpi", "30", "-o", tmp_path / "m.gif")
    code, out, err = run_cli("demo", mesh, "--free-flight", "--cg", "80 mm", *short)
    assert code == 0, err
    assert "incomplete" not in out and "assumed" not in out
    assert seen["exp"].cg == pytest.approx(0.080) and seen["tunnels"][-1].pivot == pytest.approx(0.080)
    code, analysed, err = run_cli("analyze", mesh, "--cg", "80 mm", "--json")
    launch = json.loads(analysed)["launch"]
    # the swing's inertia is analyze's about the measured CG (not shown there: it rests on the assumed mass)
    from windtunnel.analysis import analyze
    inertia = analyze(windtunnel.load(mesh), cg=0.08).launch.inertia
    assert seen["exp"].inertia == pytest.approx(inertia, rel=1e-9) and launch["cg"] == pytest.approx(0.08)
    assert launch["inertia"] is None
    code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "--free-flight", "--cg", "190 mm", *short)
    assert code == 0, err
    assert seen["exp"].cg == pytest.approx(0.190) and seen["tunnels"][-1].pivot == pytest.approx(0.190)
    code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "--cg", "2 m", *short)
    assert code == 2 and "--cg" in err and "Traceback" not in err


@pytest.mark.skipif(not (RT_DEMO.parent / "c18_mala_raketka1.stl").is_file(), reason="the real meshes are not here")
def test_a_part_alone_is_named_so_and_its_assumed_cg_said(monkeypatch, tmp_path):
    """A fin can's mesh alone (c18_mala_raketka1.stl) was animated under its name alone, its CG labelled
    "CG without a motor" where it is the solid-PLA guess (a whole mesh's said "(assumed: as solid PLA)")."""
    from matplotlib.figure import Figure
    said = []
    real_title, real_legend = Figure.suptitle, Figure.legend

    def title(self, text, **kw):
        said.append(text)
        return real_title(self, text, **kw)

    def legend(self, *args, handles=(), **kw):
        said.extend(h.get_label() for h in handles)
        return real_legend(self, *args, handles=handles, **kw)
    monkeypatch.setattr(Figure, "suptitle", title)
    monkeypatch.setattr(Figure, "legend", legend)
    monkeypatch.setattr(animate, "_write_gif", lambda path, frames, fps: None)
    windtunnel.demo(RT_DEMO.parent / "c18_mala_raketka1.stl", tmp_path / "d.gif", duration=0.2)
    assert said[0].startswith("c18_mala_raketka1 (a fin can alone: not a whole rocket) on a pivot"), said[0]
    assert "CG without a motor (assumed: as solid PLA)" in said, said


def test_every_piece_of_the_outline_is_drawn(exp, monkeypatch, tmp_path):
    """A mesh's fin may be a piece of the side outline apart from the body: the demo drew the largest piece alone,
    so EP-R1's 30 mm fin below it was missing (pivot's plot drew it). A detached fin now shows in the frame."""
    import dataclasses

    from shapely.geometry import MultiPolygon, Polygon, box
    body = np.asarray(exp.outline.exterior.coords)                      # the Alpha's: one piece
    top, bottom = float(body[:, 1].max()), float(body[:, 1].min())
    fin = box(0.05, -0.95 * top, 0.25, bottom - 0.002)     # apart from the body, within its reach (same scale)
    frames = []
    monkeypatch.setattr(animate, "_write_gif", lambda path, got, fps: frames.append(next(iter(got))))

    def grey(e) -> int:
        animate.render(e, [animate.Tunnel(exp.cg, "at the CG")], tmp_path / "d.gif", displacement=math.radians(1),
                       duration=0.1, fps=10, dpi=30)
        return int(np.all(frames.pop() == 0xD9, axis=2).sum())     # the rocket's fill
    alone = grey(dataclasses.replace(exp, outline=Polygon(body)))
    with_fin = grey(dataclasses.replace(exp, outline=MultiPolygon([Polygon(body), fin])))
    assert with_fin > 1.3 * alone, (alone, with_fin)


def test_a_long_name_is_cut_short_not_the_title_off_the_frame(exp, monkeypatch, tmp_path):
    """A 110-character design name ran the demo's title off both edges of the 1280 px frame (its start and
    "released at 15°" cut off): the name is now cut with "…" and the rest of the title kept whole."""
    import dataclasses

    from matplotlib.figure import Figure

    from windtunnel.present.report_layout import measured_width
    said = []
    real_title = Figure.suptitle

    def title(self, text, **kw):
        said.append((text, kw["fontsize"], self.get_figwidth() * 25.4))
        return real_title(self, text, **kw)
    monkeypatch.setattr(Figure, "suptitle", title)
    monkeypatch.setattr(animate, "_write_gif", lambda path, frames, fps: None)
    name = "The Saint Aloysius Secondary School Year 9 Physics Club Rocket Number Seventeen (Revised After The Launch)"
    long = dataclasses.replace(exp, rocket=dataclasses.replace(exp.rocket, name=name))
    animate.render(long, animate.memo_tunnels(long, math.radians(15)), tmp_path / "d.gif", duration=0.1, fps=10)
    text, size, room = said[0]
    assert text.startswith("The Saint Aloysius") and "…" in text, text
    assert text.endswith("on a pivot in a 10 m/s airstream, released at 15°"), text
    assert measured_width(text, size) < room, (measured_width(text, size), room)


def test_the_demo_speed_takes_a_unit_as_flys_wind_does(run_cli, tmp_path, monkeypatch):
    """demo --speed was a bare float ("Airspeed, m/s"): "20 mph" was refused, unlike fly's --wind. It takes a unit
    now ("20 mph", "36 km/h", bare m/s) and the airstream flown and titled is its m/s."""
    flown = []
    render = animate.render
    monkeypatch.setattr(animate, "render", lambda *a, **kw: flown.append((kw["speed"], kw["speed_said"]))
                        or render(*a, **kw))
    for given in ("200 mph", "89.408", "36 km/h", "10 m/s"):
        code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", tmp_path / "d.gif", "--duration", "0.1",
                                 "--fps", "10", "--dpi", "30", "--speed", given)
        assert code == 0, err
        assert ("Mach 0.26" in out) == (given in ("200 mph", "89.408"))   # the airstream's Mach, 89.4 m/s
    assert [s for s, _ in flown] == pytest.approx([89.408, 89.408, 10.0, 10.0])
    assert [said for _, said in flown] == ["200 mph", "", "36 km/h", ""]   # titled "200 mph (89.4 m/s)"
    code, _, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", tmp_path / "e.gif", "--speed", "250 mph")
    assert code == 2 and "--speed: " in err and "outside 0.1–100 m/s (a demo wind tunnel's airspeed)" in err


def test_every_panels_pivot_is_said_with_the_summarys_digits(exp, monkeypatch, tmp_path):
    """The Alpha's panel (c) read "pivot 270 mm" beside (a)'s "pivot 162.4 mm" (a :.4g that drops a trailing .0
    and, past 1000 mm, the decimal too): each pivot is now said to 0.1 mm, as analyze and the report say lengths."""
    from matplotlib.axes import Axes
    said = []
    real_title = Axes.set_title

    def title(self, text, *a, **kw):
        said.append(text)
        return real_title(self, text, *a, **kw)
    monkeypatch.setattr(Axes, "set_title", title)
    monkeypatch.setattr(animate, "_write_gif", lambda path, frames, fps: None)
    tunnels = animate.memo_tunnels(exp, math.radians(15))
    animate.render(exp, tunnels, tmp_path / "d.gif", duration=0.1, fps=10)
    wheres = [line for text in said for line in text.split("\n") if line.startswith("pivot ")]
    assert len(wheres) == len(tunnels), said
    for where, tunnel in zip(wheres, tunnels):
        assert where.startswith(f"pivot {tunnel.pivot * 1000:.1f} mm"), (where, tunnel.pivot)
