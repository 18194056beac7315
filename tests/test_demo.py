"""The classroom animation (present/animate.py, ``windtunnel demo``): a valid GIF showing what the physics predicts."""
import math
import shutil

import numpy as np
import pytest
from PIL import Image

import windtunnel
from windtunnel import pivot as pv
from windtunnel.present import animate

from conftest import EXAMPLES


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
    assert "returns to 0°" in out and "holds at 15°" in out and "turns to point downstream" in out
    with Image.open(out_file) as im:
        assert im.n_frames == 3


def test_demo_command_given_pivots(run_cli, tmp_path):
    out_file = tmp_path / "two.gif"
    code, out, err = run_cli("demo", EXAMPLES / "alpha.toml", "-o", out_file, "--pivot", "100 mm",
                             "--pivot", "265", "--duration", "0.2", "--fps", "10", "--dpi", "30", "--from", "20")
    assert code == 0, err
    assert "pivot at 100 mm: returns to 0°" in out and "pivot at 265: turns to point downstream" in out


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
