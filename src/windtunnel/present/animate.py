"""The classroom animation of the pivot test (memo fig. 9-16): models on pivots in an airstream.

Each tunnel shows the airflow, the rocket's side outline turning about its pivot, the pivot (an amber
ring, drawn on top), the CG (blue) and the moving CP (red, at X_cp(θ) of the model), with the signed
angle and the outcome in its title.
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
from .literal import literal_text

FLOW_ROWS = 7
FLOW_PARTICLES = 8
FLOW_CROSSING = 2.0     # seconds for the drawn airflow to cross a tunnel (display speed, not the real one)
FLOW_COLOUR = "#8fb3d6"
PANEL_WIDTH = 12.8 / 3  # inches: three tunnels at 100 dpi are 1280 px wide, for a projector
TEXT_PT = 14            # 19.4 px at 100 dpi: readable from the back of a classroom
PIVOT_COLOUR = "#ffb000"   # amber: no other drawn element has it, so the pivot can be found in a frame
GIF_COLOURS = 64
UNCHANGED = GIF_COLOURS - 1   # the palette index of a pixel a GIF frame leaves as the frame before drew it
CG_COLOUR, CP_COLOUR = "#1f77b4", "#d62728"
MARK_COLOURS = (PIVOT_COLOUR, CG_COLOUR, CP_COLOUR, FLOW_COLOUR, "#000000", "#ffffff")
PIVOT_MS, PIVOT_MEW = 13, 3.2

# What each model does, as its caption says it: settled within the frames shown, or still on its way at the last
# (the end angle signed and unwrapped as the frames draw θ: a trim at 150° reached through +180° is "+210°").
OUTCOME_TEXT = {"returns": "returns to 0°", "holds": "holds at {start:.0f}°",
                "points downstream": "turns to point downstream", "trims": "trims at {end}"}
HEADING_TEXT = {**OUTCOME_TEXT, "returns": "swinging back to 0°", "points downstream": "turning to point downstream",
                "trims": "heading to trim at {end}"}
SIDE_ON = 0.5   # cos θ within ±this (θ within 30° of square to the wind): the caption says the rocket is side-on
SETTLED = math.radians(3)   # within this of where it comes to rest over the last second shown (as pivot.outcome_of)


@dataclass(frozen=True)
class Tunnel:
    pivot: float      # m from the nose tip
    label: str        # e.g. "(a) pivot ahead of both CPs"
    note: str = ""    # a line under its title and after its caption: what the tunnel holds only if (free_flight)


@dataclass(frozen=True)
class Demo:
    path: str
    frames: int
    fps: float
    tunnels: tuple[Tunnel, ...]
    outcomes: tuple[str, ...]
    final_angles_deg: tuple[float, ...]
    settled: tuple[bool, ...]                      # per tunnel: at rest where it ends within the frames shown
    captions: tuple[str, ...]                      # per tunnel: what it does, as its title says it
    motion: object
    size: tuple[int, int]                          # pixels, width × height
    pivot_pixels: tuple[tuple[float, float], ...]  # per tunnel, the pivot's (column, row) in every frame
    angle_texts: tuple[tuple[str, ...], ...]       # per frame, per tunnel, the angle as drawn

    def __repr__(self) -> str:   # one line in a notebook, not every array (summaries.py)
        from ..summaries import demo
        return demo(self)

    def to_dict(self) -> dict:
        from ..plain import plain

        return plain({"path": self.path, "frames": self.frames, "fps": self.fps, "width": self.size[0],
                      "height": self.size[1],
                      "tunnels": [{"pivot": t.pivot, "label": t.label, "outcome": o, "final_angle_deg": a}
                                  for t, o, a in zip(self.tunnels, self.outcomes, self.final_angles_deg)]})


def memo_tunnels(exp, displacement: float, free_flight: bool = False) -> tuple[Tunnel, ...]:
    """The three tunnels of fig. 9-16: ahead of both CPs, at the CP for the release angle, behind both;
    with ``free_flight`` a fourth with the pivot at the CG, which is how the rocket turns in flight (none when
    its mass is missing, ``Rocket.mass_only``: the CG is not known)."""
    from ..pivot import demo_pivots

    ahead, at, behind = demo_pivots(exp, displacement)
    deg = math.degrees(displacement)
    which = "low-α CP" if deg < 45 else "high-α CP"     # the memo's readings: about 15° and about 90°
    tunnels = (Tunnel(ahead, "(a) pivot ahead of both CPs"),
               # its Mach said: the tunnel's (demo --mach, 0.03 by default) moves the CP from pivot's and the
               # report's, at the flight's Mach 0.3 (the Alpha's 214.7 mm against 215.0 mm)
               Tunnel(at, f"(b) pivot at the {which} ({deg:g}°, Mach {exp.model.mach:g})"),
               Tunnel(behind, "(c) pivot behind both CPs"))
    if free_flight and not exp.rocket.mass_only:
        tunnels += (free_flight_tunnel(exp, "(d) "),)
    return tunnels


def free_flight_tunnel(exp, letter: str = "") -> Tunnel:
    """The tunnel pivoting at the CG, how the rocket turns in free flight; a CG only a build assumed (a bare mesh as
    solid PLA: report_text.assumed_text, which the legend names) is called so in its title, which says the flight
    holds only if the real CG is there (the command's first line calls that CG not known)."""
    if not _cg_assumed(exp.rocket):
        return Tunnel(exp.cg, f"{letter}pivot at the CG: free flight")
    return Tunnel(exp.cg, f"{letter}pivot at the assumed CG: free flight", "only if the real CG is there")


def _cg_assumed(rocket) -> str:
    """" (assumed: as solid PLA)" where the CG drawn is only a build's assumption (report_text.assumed_text), ""
    where it is the parts' or measured (--cg: the mass may still be assumed, not the point it balances at)."""
    from .report_text import cg_assumed_text
    return cg_assumed_text(rocket)


def _outline_pieces(exp) -> list[np.ndarray]:
    """Every piece of the side outline, each exterior as (x from the nose tip, z), m: a mesh's fin may be a piece
    of its own beside the body (the largest alone drew EP-R1 with no fin below it), as pivot's plot draws them."""
    shape = exp.outline
    if shape is None:
        from ..aero.lateral import outline
        shape = outline(exp.rocket, exp.model.roll)
    geoms = sorted(getattr(shape, "geoms", [shape]), key=lambda g: -g.area)
    return [np.asarray(g.exterior.coords) for g in geoms if not g.is_empty]


def fitted_title(name: str, rest: str, room_mm: float, size: float) -> str:
    """``name + rest`` on one line of ``room_mm``: the name cut short with "…" where a long one ran off both edges
    of the frame (a 110-character school rocket's lost its start and "released at 15°"), as the report's picture."""
    from .report_layout import measured_width
    cut = name
    while len(cut) > 1 and measured_width(cut + ("…" if cut != name else "") + rest, size) > room_mm:
        cut = cut[:-1].rstrip()
    return cut + ("…" if cut != name else "") + rest


def _rotate(u: np.ndarray, v: np.ndarray, theta: float) -> tuple[np.ndarray, np.ndarray]:
    """Body (u aft of the pivot, v) → tunnel (X downstream, Y); θ > 0 swings the tail to +Y."""
    c, s = math.cos(theta), math.sin(theta)
    return u * c - v * s, u * s + v * c


def outcome_text(outcome: str, start_deg: float, end_theta: float, settled: bool = True,
                 either: bool = False) -> str:
    """The caption: ``end_theta`` (rad) where the model comes to rest, signed as the frames draw θ (``either``: at
    ±|end_theta|, the side not yet decided by a swing still crossing 0° or 180°)."""
    deg = math.degrees(end_theta)
    end = f"±{abs(deg):.0f}°" if either else f"{deg:+.0f}°".replace("-", "−")
    return (OUTCOME_TEXT if settled else HEADING_TEXT)[outcome].format(start=start_deg, end=end)


def settled_in(theta: np.ndarray, final_theta: np.ndarray, fps: float) -> np.ndarray:
    """Per model, whether the frames' last second (``theta`` unwrapped, frames × models) is already at rest
    where it ends."""
    tail = theta[-max(int(round(fps)), 2):]
    return np.all(np.abs(tail - final_theta[None, :]) < SETTLED, axis=0)


def angle_text(theta: float) -> str:
    """The signed angle as drawn: θ > 0 swings the tail up, so the nose points below the wind."""
    deg = math.degrees(theta)   # (as integrated: a rocket that swung round past 180° shows it)
    if abs(deg) < 0.05:
        return "θ = 0.0°, nose into the wind"
    # In the words of the rocket as drawn: turned well past square to the wind, "nose down" would be read literally of
    # a reversed rocket; near square (+263.8° drawn side-on, nose up) "tail into the wind" was read of the side view
    ahead = math.cos(theta)
    nose = "nose down" if math.sin(theta) > 0 else "nose up"
    side = ("tail into the wind" if ahead < -SIDE_ON else f"side-on, {nose}" if ahead <= SIDE_ON else nose)
    return f"θ = {deg:+.1f}°".replace("-", "−") + f", {side}"   # (a minus sign, not "side−on")


def _balance_note(exp, tunnel: Tunnel, displacement: float, outcome: str) -> str:
    """Panel (b)'s honest caption: a model that holds at the CP for its angle balances only at that pivot."""
    if outcome != "holds":
        return ""
    slope = float(np.diff(exp.model.cp(np.array([displacement - 0.01, displacement + 0.01])))[0])
    # CP moving forward with α: a nudge up puts the CP ahead of the pivot (turns away), down behind it (returns);
    # moving aft, either nudge is pushed back: a stable trim (as pivot's "trims at 88°"), at other pivots too
    return "unstable balance: only at exactly this pivot" if slope < 0 else "stable trim: nudged, it swings back"


@literal_text
def render(exp, tunnels, path, displacement: float = math.radians(15), speed: float = 10.0,
           duration: float = 8.0, fps: float = 15.0, dpi: int = 100, blit: bool = True, speed_said: str = "") -> Demo:
    """Simulate and draw the tunnels, and write ``path`` (.gif, or .mp4 with ffmpeg); ``speed_said``: the airspeed
    as given in another unit ("20 mph"), titled with its m/s.

    At the default 100 dpi three tunnels make a 1280-pixel-wide picture whose smallest text is 19 px (to
    be projected). The angle is the integrated one, unwrapped (it is never folded into 0–180°).
    ``blit=False`` redraws the whole figure every frame (the benchmark's baseline; same pictures).
    """
    import matplotlib
    from matplotlib import patheffects
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Polygon as Patch

    from ..pivot import simulate
    from .report_text import length_text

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
    theta = motion.theta      # the turning angle, unwrapped on the solver's steps (continuous through ±180°)
    start_deg = math.degrees(displacement)
    settled = tuple(bool(v) for v in settled_in(theta, motion.final_theta, fps) & ~motion.either_side)
    outcomes = tuple(outcome_text(o, start_deg, float(a), done, bool(e))
                     for o, a, done, e in zip(motion.outcome, motion.final_theta, settled, motion.either_side))

    k, unit = units.to(1.0, exp.rocket.length_unit), exp.rocket.length_unit
    pieces = _outline_pieces(exp)
    xy = np.vstack(pieces)
    fore, aft = float(xy[:, 0].min()), float(xy[:, 0].max())   # (fins may reach past the aft end)
    reach = max(max(p - fore, aft - p) for p in pivots) + float(np.abs(xy[:, 1]).max())
    half = 1.04 * reach * k

    from .report_layout import measured_width

    # A model whose mass is missing (Rocket.mass_only) has no CG to draw (the pivot command says "not known")
    known_cg = None if exp.rocket.mass_only else exp.cg
    from ..stability import cg_name, launch_state   # "CG without a motor", as pivot says it; else just "CG"
    cg_word = "CG" if launch_state(exp.rocket) == "at launch" else cg_name(exp.rocket)
    n = len(tunnels)
    width = PANEL_WIDTH * max(n, 3)
    fig = Figure(figsize=(width, PANEL_WIDTH * 1.36), dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    fig.subplots_adjust(left=0.012, right=0.988, bottom=0.085, top=0.745, wspace=0.05)
    part = "" if exp.rocket.cp_assessed else \
        f" ({exp.rocket.incomplete[0].split(':')[0]}: not a whole rocket)"   # as the terminal says it
    airstream = f"{speed_said} ({speed:.3g} m/s)" if speed_said else f"{speed:g} m/s"
    fig.suptitle(fitted_title(exp.rocket.name, f"{part} on a pivot in a {airstream} airstream, released at "
                              f"{start_deg:g}°", 0.97 * width * 25.4, TEXT_PT + 2), fontsize=TEXT_PT + 2)
    keys = [Line2D([], [], ls="none", marker=">", color=FLOW_COLOUR, ms=10, label="airflow"),
            Line2D([], [], ls="none", marker="o", ms=PIVOT_MS, mfc="none", mec=PIVOT_COLOUR, mew=PIVOT_MEW,
                   label="pivot"),
            Line2D([], [], ls="none", marker="o", ms=10,   # an assumed build's CG says so, as pivot's plot does
                   label=cg_word + _cg_assumed(exp.rocket) if known_cg is not None else "CG: not known",
                   **(dict(mfc=CG_COLOUR, mec="white") if known_cg is not None else dict(mfc="none", mec="0.6"))),
            Line2D([], [], ls="none", marker="o", ms=9, mfc=CP_COLOUR, mec="white", label="CP at this angle")]
    fig.legend(handles=keys, loc="lower center", ncol=4, fontsize=TEXT_PT, frameon=False, borderaxespad=0.2)
    outlined = [patheffects.withStroke(linewidth=PIVOT_MEW + 2.5, foreground="black")]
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
        rows = np.linspace(-0.9 * half, 0.9 * half, FLOW_ROWS)
        for y in rows:
            ax.axhline(y, color="#d3e2f0", lw=0.8, zorder=0)
        ax.axhline(0.0, color="0.55", lw=1.0, ls=(0, (6, 4)), zorder=0.5)   # θ = 0: the wind's direction
        px = rng.uniform(-half, half, (FLOW_ROWS, FLOW_PARTICLES))
        py = np.repeat(rows[:, None], FLOW_PARTICLES, axis=1)
        (flow,) = ax.plot(px.ravel(), py.ravel(), ls="none", marker=">", ms=7, color=FLOW_COLOUR, zorder=1)
        body = [ax.add_patch(Patch(piece * k, closed=True, fc="#d9d9d9", ec="#333333", lw=1.2, zorder=3))
                for piece in pieces]
        (cg,) = ax.plot([0], [0], "o", ms=10, mfc=CG_COLOUR, mec="white", zorder=5, visible=known_cg is not None)
        (cp,) = ax.plot([0], [0], "o", ms=9, mfc=CP_COLOUR, mec="white", zorder=6)
        # The pivot is a ring drawn last, so the CP dot shows inside it when the two meet (panel b).
        (pin,) = ax.plot([0], [0], marker="o", ms=PIVOT_MS, mfc="none", mec=PIVOT_COLOUR, mew=PIVOT_MEW,
                         zorder=8, path_effects=outlined)
        note = "; ".join(n for n in (_balance_note(exp, tunnel, displacement, motion.outcome[i]), tunnel.note) if n)
        where = f"pivot {length_text(tunnel.pivot, unit)}"   # the summary's digits: 270.0 mm beside 162.4 mm
        lines = [f"{where} → {outcomes[i]}", note]
        room = ax.get_position().width * fig.get_figwidth() * 25.4        # mm, the panel's width
        if not note and measured_width(lines[0], TEXT_PT) > room:    # too wide for its panel: the outcome below
            lines = [where, f"→ {outcomes[i]}"]
        ax.set_title("\n".join([tunnel.label, *lines, ""]), fontsize=TEXT_PT, linespacing=1.25)
        title = ax.text(0.5, 1.012, "", transform=ax.transAxes, ha="center", va="bottom", fontsize=TEXT_PT,
                        fontweight="bold")
        for artist in (flow, *body, cg, cp, pin, title):
            artist.set_animated(True)
            moving.append(artist)
        state.append((ax, tunnel, flow, px, py, body, cg, cp, pin, title))

    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    width_px, height_px = canvas.get_width_height()
    centres = tuple(tuple(float(v) for v in ax.transData.transform((0.0, 0.0))) for ax, *_ in state)
    pivot_pixels = tuple((x, height_px - y) for x, y in centres)       # image rows count from the top
    drift = 2 * half / FLOW_CROSSING / fps
    frames = len(motion.t)
    texts = [[angle_text(float(theta[f, i])) for i in range(n)] for f in range(frames)]

    def draw(frame: int) -> np.ndarray:
        if blit:
            canvas.restore_region(background)
        else:
            for artist in moving:
                artist.set_animated(False)
        for i, (ax, tunnel, flow, px, py, body, cg, cp, pin, title) in enumerate(state):
            th = float(theta[frame, i])
            x_p = tunnel.pivot
            for patch, piece in zip(body, pieces):
                bx, by = _rotate(piece[:, 0] - x_p, piece[:, 1], th)
                patch.set_xy(np.column_stack([bx, by]) * k)
            if known_cg is not None:
                gx, gy = _rotate(np.array([known_cg - x_p]), np.zeros(1), th)
                cg.set_data(gx * k, gy * k)
            folded = abs((th + math.pi) % (2 * math.pi) - math.pi)     # the model's angle of attack, 0–180°
            x_cp = float(exp.model.cp(np.array([folded]))[0]) if folded > 1e-6 else exp.model.cp0
            cx, cy = _rotate(np.array([x_cp - x_p]), np.zeros(1), th)
            cp.set_data(cx * k, cy * k)
            fx = (px + drift * frame + half) % (2 * half) - half
            flow.set_data(fx.ravel(), py.ravel())
            title.set_text(texts[frame][i])
            if blit:
                for artist in (flow, *body, cg, cp, pin):      # the pivot last: always on top
                    ax.draw_artist(artist)
                fig.draw_artist(title)
        if not blit:
            canvas.draw()
        return np.asarray(canvas.buffer_rgba())[:, :, :3]

    if suffix == "gif":
        _write_gif(path, (draw(f) for f in range(frames)), fps)
    else:
        _write_mp4(path, (draw(f) for f in range(frames)), fps, width_px, height_px, ffmpeg)
    return Demo(str(path), frames, fps, tunnels, tuple(motion.outcome),
                tuple(float(math.degrees(a)) for a in motion.final_angle), settled, outcomes, motion,
                (width_px, height_px), pivot_pixels, tuple(tuple(t) for t in texts))


def _write_gif(path, frames, fps: float) -> None:
    """Pillow GIF: one palette for all frames (fast and flicker-free): the first frame's shades plus the
    exact colours of the marks, so small dots keep their colour and the pivot its amber. After the first,
    a frame keeps only the pixels that changed, the rest the transparent ``UNCHANGED`` index over the frame
    before (disposal 1, "do not dispose"): the same pictures, packed tighter (the four tunnels of a mesh's
    --free-flight demo: 3.07 MB → 2.25 MB, within the README's 3 MB)."""
    from PIL import Image

    shades_count = GIF_COLOURS - len(MARK_COLOURS) - 1
    images, palette, previous = [], None, None
    for rgb in frames:
        im = Image.fromarray(np.ascontiguousarray(rgb))
        if palette is None:
            shades = im.quantize(colors=shades_count, method=Image.Quantize.MEDIANCUT)
            exact = [int(h[i:i + 2], 16) for h in MARK_COLOURS for i in (1, 3, 5)]
            palette = Image.new("P", (1, 1))
            palette.putpalette(shades.getpalette()[:3 * shades_count] + exact + exact[-3:])   # UNCHANGED: white
        index = np.asarray(im.quantize(palette=palette, dither=Image.Dither.NONE)).copy()
        index[index == UNCHANGED] = UNCHANGED - 1        # white is drawn with the marks' white, never see-through
        shown = index.copy()
        if previous is not None:
            shown[index == previous] = UNCHANGED
        previous = index
        frame = Image.fromarray(shown, mode="P")
        frame.putpalette(palette.getpalette())
        images.append(frame)
    with atomic_path(path) as tmp:
        images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:],
                       duration=max(int(round(1000 / fps / 10)) * 10, 20), loop=0, optimize=False,
                       transparency=UNCHANGED, disposal=1)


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
