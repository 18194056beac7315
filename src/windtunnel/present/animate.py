"""The classroom animation of the pivot test (memo fig. 9-16): models on pivots in an airstream.

Each tunnel shows the airflow, the rocket's side outline turning about its pivot, the pivot (▲), the CG
(blue) and the moving CP (red, at X_cp(θ) of the model), with the angle and the outcome in its title.
The motion is integrated by ``windtunnel.pivot.simulate``. Frames are drawn by blitting: the static
tunnel is rendered once and only the moving artists are redrawn, then written as a GIF (Pillow) or an
MP4 (ffmpeg, when it is on the PATH), atomically.
"""
from __future__ import annotations

import math
import shutil
import subprocess
from dataclasses import dataclass

import numpy as np

from .. import units
from ..errors import InputError
from ..outputs import atomic_path

FLOW_ROWS = 9
FLOW_PARTICLES = 14
FLOW_CROSSING = 2.0     # seconds for the drawn airflow to cross a tunnel (display speed, not the real one)

OUTCOME_TEXT = {"returns": "returns to 0°", "holds": "holds at {start:.0f}°",
                "points downstream": "turns to point downstream", "trims": "trims at {end:.0f}°"}


@dataclass(frozen=True)
class Tunnel:
    pivot: float      # m from the nose tip
    label: str        # e.g. "(a) pivot ahead of both CPs"


@dataclass(frozen=True)
class Demo:
    path: str
    frames: int
    fps: float
    tunnels: tuple[Tunnel, ...]
    outcomes: tuple[str, ...]
    final_angles_deg: tuple[float, ...]
    motion: object


def memo_tunnels(exp, displacement: float) -> tuple[Tunnel, ...]:
    """The three tunnels of fig. 9-16: ahead of both CPs, at the low-α CP, behind both."""
    from ..pivot import demo_pivots

    ahead, at, behind = demo_pivots(exp, displacement)
    return (Tunnel(ahead, "(a) pivot ahead of both CPs"),
            Tunnel(at, f"(b) pivot at the low-α CP ({math.degrees(displacement):g}°)"),
            Tunnel(behind, "(c) pivot behind both CPs"))


def _outline_xy(exp) -> np.ndarray:
    """The side outline's exterior (largest piece) as (x from the nose tip, z), m."""
    shape = exp.outline
    if shape is None:
        from ..aero.lateral import outline
        shape = outline(exp.rocket, exp.model.roll)
    geoms = list(getattr(shape, "geoms", [shape]))
    biggest = max(geoms, key=lambda g: g.area)
    return np.asarray(biggest.exterior.coords)


def _rotate(u: np.ndarray, v: np.ndarray, theta: float) -> tuple[np.ndarray, np.ndarray]:
    """Body (u aft of the pivot, v) → tunnel (X downstream, Y); θ > 0 swings the tail to +Y."""
    c, s = math.cos(theta), math.sin(theta)
    return u * c - v * s, u * s + v * c


def outcome_text(outcome: str, start_deg: float, end_deg: float) -> str:
    return OUTCOME_TEXT[outcome].format(start=start_deg, end=end_deg)


def render(exp, tunnels, path, displacement: float = math.radians(15), speed: float = 10.0,
           duration: float = 8.0, fps: float = 20.0, dpi: int = 80, panel_size: float = 3.3,
           blit: bool = True) -> Demo:
    """Simulate and draw the tunnels, and write ``path`` (.gif, or .mp4 with ffmpeg).

    ``blit=False`` redraws the whole figure every frame (the benchmark's baseline; same pictures).
    """
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Polygon as Patch

    from ..pivot import simulate

    suffix = str(path).rsplit(".", 1)[-1].lower() if "." in str(path) else ""
    if suffix not in ("gif", "mp4"):
        raise InputError(str(path), "-o", "the animation is written as .gif or .mp4")
    ffmpeg = shutil.which("ffmpeg")
    if suffix == "mp4" and ffmpeg is None:
        raise InputError(str(path), "-o", "writing MP4 needs ffmpeg on the PATH, and it was not found "
                                          "(write a .gif instead)")
    if not tunnels:
        raise ValueError("no tunnels to draw")
    matplotlib.use("Agg", force=False)
    tunnels = tuple(tunnels)
    pivots = np.array([t.pivot for t in tunnels])
    motion = simulate(exp.model, pivots, displacement, speed, exp.inertia, exp.mass, exp.cg, duration, fps)
    outcomes = tuple(outcome_text(o, math.degrees(displacement), math.degrees(a))
                     for o, a in zip(motion.outcome, motion.final_angle))

    k, unit = units.to(1.0, exp.rocket.length_unit), exp.rocket.length_unit
    xy = _outline_xy(exp)
    length = exp.rocket.length
    reach = max(max(p, length - p) for p in pivots) + float(np.abs(xy[:, 1]).max())
    half = 1.04 * reach * k

    n = len(tunnels)
    fig = Figure(figsize=(panel_size * n, panel_size * 1.08), dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.07, top=0.80, wspace=0.04)
    fig.suptitle(f"{exp.rocket.name} on a pivot in a {speed:g} m/s airstream, released at "
                 f"{math.degrees(displacement):g}°", fontsize=9)
    from matplotlib.lines import Line2D
    keys = [Line2D([], [], ls="none", marker=">", color="#7fa7cf", label="airflow"),
            Line2D([], [], ls="none", marker="^", color="black", label="pivot"),
            Line2D([], [], ls="none", marker="o", mfc="tab:blue", mec="white", label="CG"),
            Line2D([], [], ls="none", marker="o", mfc="tab:red", mec="white", label="CP at the current angle")]
    fig.legend(handles=keys, loc="lower center", ncol=4, fontsize=7, frameon=False, borderaxespad=0.1)
    moving, state = [], []
    rng = np.random.default_rng(0)
    for i, tunnel in enumerate(tunnels):
        ax = fig.add_subplot(1, n, i + 1)
        ax.set_xlim(-half, half)
        ax.set_ylim(-half, half)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_facecolor("#f4f8fc")
        rows = np.linspace(-0.92 * half, 0.92 * half, FLOW_ROWS)
        for y in rows:
            ax.axhline(y, color="#c6d9ec", lw=0.6, zorder=0)
        px = rng.uniform(-half, half, (FLOW_ROWS, FLOW_PARTICLES))
        py = np.repeat(rows[:, None], FLOW_PARTICLES, axis=1)
        (flow,) = ax.plot(px.ravel(), py.ravel(), ls="none", marker=">", ms=3, color="#7fa7cf", zorder=1)
        body = Patch(xy * k, closed=True, fc="#d9d9d9", ec="#333333", lw=0.9, zorder=3)
        ax.add_patch(body)
        (pin,) = ax.plot([0], [0], marker="^", ms=8, color="black", zorder=6)
        (cg,) = ax.plot([0], [0], "o", ms=6, mfc="tab:blue", mec="white", zorder=5)
        (cp,) = ax.plot([0], [0], "o", ms=5, mfc="tab:red", mec="white", zorder=7)
        # The title's fixed lines are drawn once; only the angle line (just beneath them) is redrawn.
        ax.set_title(f"{tunnel.label}\npivot {tunnel.pivot * k:.4g} {unit} → {outcomes[i]}\n", fontsize=7.5)
        title = ax.text(0.5, 1.012, "", transform=ax.transAxes, ha="center", va="bottom", fontsize=7.5)
        for artist in (flow, body, cg, cp, pin, title):
            artist.set_animated(True)
            moving.append(artist)
        state.append((ax, tunnel, flow, px, py, body, cg, cp, pin, title, outcomes[i]))

    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    width, height = canvas.get_width_height()
    drift = 2 * half / FLOW_CROSSING / fps
    frames = len(motion.t)

    def draw(frame: int) -> np.ndarray:
        if blit:
            canvas.restore_region(background)
        else:
            for artist in moving:
                artist.set_animated(False)
        for i, (ax, tunnel, flow, px, py, body, cg, cp, pin, title, outcome) in enumerate(state):
            theta = float(motion.theta[frame, i])
            x_p = tunnel.pivot
            bx, by = _rotate(xy[:, 0] - x_p, xy[:, 1], theta)
            body.set_xy(np.column_stack([bx, by]) * k)
            gx, gy = _rotate(np.array([exp.cg - x_p]), np.zeros(1), theta)
            cg.set_data(gx * k, gy * k)
            x_cp = float(exp.model.cp(np.array([abs(theta)]))[0]) if abs(theta) > 1e-6 else exp.model.cp0
            cx, cy = _rotate(np.array([x_cp - x_p]), np.zeros(1), theta)
            cp.set_data(cx * k, cy * k)
            fx = (px + drift * frame + half) % (2 * half) - half
            flow.set_data(fx.ravel(), py.ravel())
            title.set_text(f"θ = {math.degrees(abs(theta)):5.1f}°")
            if blit:
                for artist in (flow, body, pin, cg, cp):    # the CP dot over the pivot when they meet
                    ax.draw_artist(artist)
                fig.draw_artist(title)
        if not blit:
            canvas.draw()
        return np.asarray(canvas.buffer_rgba())[:, :, :3]

    if suffix == "gif":
        _write_gif(path, (draw(f) for f in range(frames)), fps)
    else:
        _write_mp4(path, (draw(f) for f in range(frames)), fps, width, height, ffmpeg)
    return Demo(str(path), frames, fps, tunnels, tuple(motion.outcome),
                tuple(float(math.degrees(a)) for a in motion.final_angle), motion)


def _write_gif(path, frames, fps: float) -> None:
    """Pillow GIF: one palette from the first frame, applied to all (fast and flicker-free)."""
    from PIL import Image

    images, palette = [], None
    for rgb in frames:
        im = Image.fromarray(np.ascontiguousarray(rgb))
        if palette is None:
            palette = im.quantize(colors=96, method=Image.Quantize.MEDIANCUT)
        images.append(im.quantize(palette=palette, dither=Image.Dither.NONE))
    with atomic_path(path) as tmp:
        images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:],
                       duration=max(int(round(1000 / fps / 10)) * 10, 20), loop=0, optimize=False)


def _write_mp4(path, frames, fps: float, width: int, height: int, ffmpeg: str) -> None:
    with atomic_path(path) as tmp:
        cmd = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
               "-s", f"{width}x{height}", "-r", f"{fps:g}", "-i", "-",
               "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", "-c:v", "libx264", "-f", "mp4",
               str(tmp)]
        proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=subprocess.PIPE)
        try:
            for rgb in frames:
                proc.stdin.write(np.ascontiguousarray(rgb).tobytes())
        finally:
            proc.stdin.close()
            err = proc.stderr.read().decode(errors="replace")
            code = proc.wait()
        if code != 0:
            raise RuntimeError(f"ffmpeg failed: {err.strip()}")
