"""Page 1 of the report, what a range safety officer signs: the banner (the verdict and go / no-go), the
states and the envelope, the flight facts, the checks, the sign-off; the side view to scale when it fits."""
from __future__ import annotations

import math
from collections import Counter
from datetime import datetime
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .. import stability
from ..aero.lateral import turns_with_roll
from ..flight.ejection import ideal_said
from ..analysis import NOT_ASSESSED, Analysis, assessed
from ..errors import printable
from ..sentences import capitalised
from . import drawing, spent_stage
from .envelope_plot import envelope_plot
from .recovery_text import recovery_line
from .report_layout import (GREY, INK, MONO, PT, READY_COLORS, STATUS_COLORS, VERDICT_COLORS, VERDICT_TEXT, WARN,
                            Column, Pages, paper_name)
from .report_text import caliber_text, length_text, mass_text, percent_text, sha256, version

if TYPE_CHECKING:
    from .report import Context


def stations(a: Analysis) -> list[drawing.Station]:
    """The points the side view marks: CG at launch and burnout, CP, centre of lateral area, high-α CP."""
    u = a.rocket.length_unit
    given = " (given)" if a.cg_given else ""   # --cg: the balance point measured, not the one predicted
    out = [drawing.Station("cg", a.launch.cg, f"CG {length_text(a.launch.cg, u)}{given}")]
    if not assessed(a.rocket, "launch.cg"):   # an assumed build, a mass missing (and no --cg): no CG to draw
        out = []
    elif (a.rocket.motor is not None and assessed(a.rocket, "burnout.cg")   # (not one resting on an assumed mass)
          and not math.isclose(a.burnout.cg, a.launch.cg)):
        out.append(drawing.Station("cg", a.burnout.cg, f"burnout CG {length_text(a.burnout.cg, u)}", faded=True))
    if not a.rocket.cp_assessed:   # of no whole rocket: neither its CP nor its centre of lateral area is drawn
        return out
    if math.isfinite(a.aero.cp):
        out.append(drawing.Station("cp", a.aero.cp, f"CP {length_text(a.aero.cp, u)}"))
    out.append(drawing.Station("cla", a.lateral.centroid, f"CLA {length_text(a.lateral.centroid, u)}"))
    high = _high_alpha_cp(a)
    if high is not None:
        out.append(drawing.Station("cp_high", high, f"CP 90° {length_text(high, u)}"))
    return out


def summary_page(pages: Pages, a: Analysis, context: Context, when: datetime) -> bool:
    """Page 1: the banner (verdict and go / no-go), the side view, the states and the envelope, the flight
    facts, the checks, and the sign-off block (here, or on a page of its own when page 1 is full).

    Returns whether the side view found room here (else the Components page opens with it)."""
    r = a.rocket
    pages.new_page("Summary", heading=False)
    pages.text(r.name or "unnamed design", size=18, weight="bold", after=0.5)
    pages.text(f"Static stability report · {when:%Y-%m-%d %H:%M} UTC · windtunnel {version()}", size=8.5,
               color=GREY, after=1.5)
    sources = signed_files(context.sources or ((Path(r.source),) if r.source else ()), r)
    for path in sources:
        digest = sha256(path)
        pages.text(f"Source: {shown_path(path)}", size=8, after=0.2)
        pages.text(f"SHA-256 {digest}" if digest else "SHA-256: file not readable when the report was made",
                   size=7, family=MONO, color=GREY, after=0.8)
    if not sources:
        pages.text("Source: built in code (no input file)", size=8)
    if r.configuration_words:   # which of the .ork's motor configurations the report covers, above all it says
        pages.text(f"Motor {printable(r.configuration_words, 400)}", size=8, after=0.8)
    if context.other_configurations:   # a go page must not read as go for every motor the file names
        pages.text(printable(context.other_configurations, 400), size=8, weight="bold", after=0.8)
    _banner(pages, a)
    flown = f", {r.motor_configuration.short()}" if r.configuration_words else ""
    which = (f"{r.name or 'unnamed design'}{printable(flown, 200)}, report of {when:%Y-%m-%d %H:%M} UTC"
             + "".join(f", {_file_text(path)}" for path in sources) + _judged_by(a))
    # The side view to scale when the page has room for it beside the rest, the sign-off included with the one
    # line for remarks it keeps (uncounted, rt_demo.stl's side view pushed it alone onto page 2), its legend and
    # caption counted, else it opens the Components page.
    rest = (_states_height(pages, a) + _checks_height(pages, a) + _warnings_height(a) + sign_off_height(pages, which)
            + SIGN_OFF_ROW + SIGN_OFF_GAP)
    room = pages.bottom - pages.y - rest - _side_view_extra(pages, a)
    drawn = room >= SIDE_VIEW_MIN
    if drawn:
        side_view_block(pages, a, min(room, SIDE_VIEW_MAX))
    # The line saying where the sign-off went, kept free at page 1's foot whatever fills it (a checks table that
    # filled page 1 to its last 8 pt line left no room to say so); sign_off gives it back.
    first, pages.bottom = len(pages.figures), pages.bottom - MOVED_NOTE

    pages.ensure(STATES_HEIGHT)
    top = pages.y
    _states(pages, a)
    left_end = pages.y
    if a.envelope is not None:
        pages.y = top + 6.0            # room for the crosswind scale along the top
        x = pages.left + pages.text_width * STATES_WIDTH + 4.0
        ax = pages.axes(STATES_HEIGHT - 14.0, left=x + 9.0, width=pages.right - x - 9.0)
        envelope_plot(ax, a.envelope, {"launch": stability.launch_state(r).removeprefix("at ")})
        pages.y = max(left_end, top + STATES_HEIGHT)
    if a.checks:
        _checks(pages, a)
    if a.warnings:
        n = len(a.warnings)
        pages.text(f"{n} warning{'s' if n > 1 else ''} on the model and its inputs: see Method and assumptions.",
                   size=7.5, color=WARN)
    pages.bottom += MOVED_NOTE
    sign_off(pages, a, which, first)
    return drawn


def signed_files(sources, rocket) -> tuple[Path, ...]:
    """The input files the sign-off names: ``sources`` (the design or mesh, a --with file), then the file of every
    motor the rocket flies or carries (a --motor or a [motor] ``file``; the burning one, a stage's, a pod's), as it
    was read. A motor of the bundled catalogue read from its archive is no file of the user's: its name shows it."""
    mounts = (*((rocket.motor,) if rocket.motor is not None else ()), *rocket.unlit_motors, *rocket.pod_motors)
    motors = [Path(m.motor.source) for m in mounts if m.motor.source and not m.motor.source.startswith("bundled:")]
    return tuple(dict.fromkeys((*map(Path, sources), *motors)))


def _judged_by(a: Analysis) -> str:
    """What the verdict signed was judged by, beside the files: the bundled motors flown (a --motor designation is
    no file), and each of analyze's settings where it is not the default: the required margin, the overstable
    margin (OVERSTABLE or STABLE), the Mach of the CP, the wind limit, the rail (in the file's unit), the site's air
    and the day's wind and launcher tilt (which add their checks). Two reports of one file with --min-margin 0
    --wind-limit "2 m/s" and without (GO and NO-GO) named the same files only."""
    r = a.rocket
    mounts = (*((r.motor,) if r.motor is not None else ()), *r.unlit_motors, *r.pod_motors)
    said = ([_bundled_words(m) for m in mounts if m.motor.source.startswith("bundled:")]
            + ([f"mesh build: {build_line(a)}"] if build_line(a) else []) + _settings_words(a))
    return "; " + ", ".join(said) if said else ""


def build_line(a: Analysis) -> str:
    """How a mesh's mass was had, as given (its material, walls and infill, or --mass): "" for a design, whose parts
    say their own, or a mesh whose build is only assumed (the report says so wherever its mass is used, "(assumed:
    as solid PLA)"). Page 1 and the sign-off name it: the build alone flips a verdict (a mesh solid PLA overstable,
    printed with 5 % infill stable). A --cg given is in the sign-off's CG row."""
    r = a.rocket
    return r.mesh.build if r.mesh is not None and r.mesh.build and not r.mass_assumed else ""


def _bundled_words(mount) -> str:
    """A motor of the bundled catalogue as the sign-off names it, as sold and as flown: "K550W-P (bundled)",
    "H128W-14A drilled to 8 s (bundled)" (``MotorMount.sold_name``); with its maker where the catalogue has another
    maker's of that name: "Klima C6-3 (bundled)" (six makers' C6s, 7.5 to 10 N·s: "C6-3" named no one curve)."""
    from ..inputs.delays import PLUGGED, PLUGGED_SECONDS
    from ..inputs.motors import of_base, split_designation
    m = mount.motor
    try:
        makers = {other.manufacturer for other in of_base(split_designation(m.designation)[0])}
    except KeyError:   # a designation the catalogue's reading does not split: as it is
        makers = set()
    maker = f"{m.manufacturer} " if len(makers | {m.manufacturer}) > 1 and m.manufacturer else ""
    if mount.delay is not None and mount.delay >= PLUGGED_SECONDS:   # RockSim's "100": no charge at all
        return f"{maker}{m.designation}-{PLUGGED} (bundled)"
    return f"{maker}{mount.sold_name} (bundled)"


def _settings_words(a: Analysis) -> list[str]:
    """analyze's settings the verdict was judged by, each where it is not analyze's default (Thresholds,
    analysis.analyze's Mach, envelope.WIND_LIMIT, flight.rail.Launch: no wind, no tilt, sea level)."""
    import inspect

    from ..analysis import analyze
    from ..envelope import WIND_LIMIT
    from ..flight.rail import Launch
    from .summary import standard_day, site_words
    th, default, u = a.thresholds, stability.Thresholds(), a.rocket.length_unit
    said = []
    if th.stable != default.stable:
        said.append(f"≥ {th.stable:g} cal required")
    if th.overstable != default.overstable:
        said.append(f"overstable above {th.overstable:g} cal")
    if a.mach != inspect.signature(analyze).parameters["mach"].default:
        said.append(f"CP at Mach {a.mach:g}")
    if a.envelope is not None and a.envelope.wind_limit != WIND_LIMIT:
        said.append(f"{a.envelope.wind_limit:.2g} m/s wind limit")
    rail = a.extras.get("rail_exit")
    if isinstance(rail, dict) and rail.get("rail_length") not in (None, Launch().rail_length):
        typed = rail.get("rail_text")   # as typed, with its value in the file's unit: "3 ft = 914.4 mm rail"
        shown = length_text(rail["rail_length"], u)   # (a bare --rail 36 in an inch file: "36 in rail", once)
        said.append(f"{typed} = {shown} rail" if typed and _unit_of(typed) != u else f"{shown} rail")
    site = a.extras.get("site")
    if not standard_day(site):
        said.append(site_words(site))
    day = {c.name: c.number for c in a.checks if c.name in ("launch_wind", "rail_angle") and c.number is not None}
    if day.get("launch_wind"):
        said.append(f"flown in {day['launch_wind']:.1f} m/s of wind")
    if day.get("rail_angle"):
        said.append(f"launcher at {day['rail_angle']:.0f}°")
    return said


def _file_text(path) -> str:
    """An input file as the sign-off names it: its name and the start of its SHA-256 (page 1 has it whole)."""
    digest = sha256(path)
    bundled = "bundled, " if _bundled(path) else ""
    return f"{Path(path).name} ({bundled}SHA-256 {digest[:12]}…)" if digest else Path(path).name


def shown_path(path) -> str:
    """An input file as page 1 names it: its path, but a motor file of the bundled library by its name, "(bundled)":
    its install path (…/site-packages/windtunnel/data/motors/Estes_C6.eng) is no file of the user's."""
    return f"{Path(path).name} (bundled with windtunnel {version()})" if _bundled(path) else str(path)


def _bundled(path) -> bool:
    """Whether ``path`` is one of the bundled motor files (a design's [motor] file = "Estes_C6.eng" is read there)."""
    from ..inputs.motors import bundled_folder
    try:
        return Path(path).resolve().parent == bundled_folder().resolve()
    except OSError:
        return False


def stack_whose(a: Analysis) -> str:
    """ "full stack's " where the verdict is an upper stage's (checks.with_configurations' ``governing``) and the
    rocket's own CG, CP and margins drawn and tabulated are the stack's, not the verdict's; else ""."""
    return "full stack's " if a.extras.get("governing") else ""


def side_view_block(pages: Pages, a: Analysis, height: float = 80.0) -> None:
    """The side view to a true scale on paper, its legend and its caption, ``height`` mm at most."""
    r = a.rocket
    ax = pages.axes(height)
    shape = drawing.lateral_outline(r, a.lateral)
    scale = drawing.side_view(ax, r, stations(a), unit=r.length_unit, outline=shape,
                              ruler_from=None if r.incomplete else a.launch.cg,
                              margin_calibers=a.launch_margin.calibers, shrink=True, whose=stack_whose(a))
    pages.y += LEGEND_HEIGHT - height + ax.get_position().height * pages.height   # the legend sits below the box
    _legend(ax, a)
    pages.text(_caption(pages, a, scale), size=CAPTION_SIZE, color=GREY, after=1.5)


def _caption(pages: Pages, a: Analysis, scale: float) -> str:
    r = a.rocket
    finned = r.fins or r.tube_fins or any(p.fins for p in r.pods)
    deg = math.degrees(a.lateral.roll_angle) if turns_with_roll(r) else 0.0
    roll_note = ("the mesh's own outline" if r.mesh is not None else
                 "side view, the first fin upright" if finned and round(deg) == 0 else
                 f"side view at a fin roll of {deg:.0f}° from the first fin upright" if finned else "side view")
    drawn = f"Drawn at 1:{scale:g} on {paper_name(pages)} printed at 100 % ({roll_note})."
    if not any(s.kind == "cla" for s in stations(a)):   # none marked (a part alone): no CLA to explain
        return drawn
    roll = (f", of this outline: the roll angle that puts it furthest forward ({deg:.0f}°)"
            if turns_with_roll(r) else "")
    return f"{drawn} CLA: centre of lateral area (the memo's cardboard cutout){roll}."


def _side_view_extra(pages: Pages, a: Analysis) -> float:
    """The side view's legend and caption below its drawing, mm (a three-digit scale in the caption)."""
    lines = Pages.wrap(_caption(pages, a, 100), pages.text_width, CAPTION_SIZE)
    return LEGEND_HEIGHT + len(lines) * Pages.line_height(CAPTION_SIZE) + 1.5


def _states_height(pages: Pages, a: Analysis) -> float:
    """The states table with the flight facts below it, mm, as ``_states`` draws them; beside the envelope
    plot at least the plot's height (an incomplete model has none: its page keeps the room for the side view)."""
    step, pad = Pages.line_height(7.5), 1.2
    rows = 4 if a.rocket.incomplete else 5
    y = step + pad + rows * (step + pad) + 2.5 - 1.5
    for line in _flight_facts(a):
        y += len(Pages.wrap(line, _facts_width(pages, a, y), 7)) * Pages.line_height(7) + 0.3
    return max(y, STATES_HEIGHT) if a.envelope is not None else y


def _facts_width(pages: Pages, a: Analysis, below: float) -> float:
    """The width of a flight fact starting ``below`` mm under the states table's top: the left column beside the
    envelope plot, the page's width below it (a line a fact takes is one the sign-off lacks on page 1)."""
    beside = a.envelope is not None and below < STATES_HEIGHT
    return pages.text_width * STATES_WIDTH if beside else pages.text_width


def _warnings_height(a: Analysis) -> float:
    return Pages.line_height(7.5) + 1.0 if a.warnings else 0.0


SIDE_VIEW_MIN, SIDE_VIEW_MAX = 66.0, 85.0   # mm: below ~65 mm the stacked labels shrink the rocket to a sliver
LEGEND_HEIGHT, CAPTION_SIZE = 6.0, 7.0       # mm below the side view's box for its legend; the caption's points
STATES_HEIGHT = 46.0     # mm: the states table with the flight facts, beside the envelope plot
STATES_WIDTH = 0.56      # of the text width
SIGN_OFF_ROW = 7.0       # mm from one row of the sign-off to the next
SIGN_OFF_HEIGHT = 8.0 + SIGN_OFF_ROW * 3   # mm: its title and three rows (and the lines naming what it signs)
MAX_REMARKS = 4          # rows for remarks, as many as page 1 has room for
SIGN_OFF_GAP = 3.0       # mm kept above it on page 1
# mm kept at page 1's foot for "Range safety check (sign-off) on page N.": an 8 pt line below the 3 mm that a
# checks table's "continued on the next page" takes under its last row (report_layout.Pages.table)
MOVED_NOTE = 3.0 + Pages.line_height(8) + 0.5


def banner_words(a: Analysis) -> tuple[str, str]:
    """The banner's bold word (the verdict, and go / no-go where it is another word) and its reason, as the report's
    page 1 and the forum picture show them: no-go or incomplete, why not (the first failure, or what is missing; an
    incomplete no-go, the failure and then why it is incomplete);
    go, the verdict's own reason and, as analyze's "ready" line gives them, how many checks warn and the first."""
    from ..ready_line import headline

    word = a.verdict.upper() if a.ready in ("", a.verdict) else f"{a.verdict.upper()} · {a.ready.upper()}"
    reason = headline(a) if a.ready in ("no-go", "incomplete") else a.reason
    if a.verdict == "incomplete" and a.ready == "no-go" and a.reason not in reason:   # both words, both reasons
        # (analyze gives them on two lines, its verdict's and its ready's; the banner is one)
        reason += " " + a.reason
    if a.ready == "go" and any(c.status == "warn" for c in a.checks):
        reason += " " + headline(a, beside_verdict=True)
    return word, reason


def _banner(pages: Pages, a: Analysis) -> None:
    """One banner: the stability verdict and go / no-go together, with the reason for each."""
    word, reason = banner_words(a)
    size = 16 if len(word) > 12 else 19
    indent = 10.0 + len(word) * size * PT * 0.66     # the bold word's width (DejaVu Sans Bold capitals)
    lines = Pages.wrap(reason, pages.text_width - indent - 4, 9)
    pages.y += 1.5
    height = max(15.0, 6.0 + len(lines) * Pages.line_height(9))
    color = READY_COLORS.get(a.ready) or VERDICT_COLORS.get(a.verdict, GREY)
    ink = VERDICT_TEXT.get(a.verdict, "white") if not a.ready else "white"
    pages.rect(pages.left, pages.y, pages.text_width, height, color)
    top = pages.y
    pages.fig.text(pages.fx(pages.left + 4), pages.fy(top + height / 2), word, fontsize=size,
                   weight="bold", color=ink, va="center")
    ry = top + (height - len(lines) * Pages.line_height(9)) / 2 - 0.8
    for line in lines:
        ry += Pages.line_height(9)
        pages.fig.text(pages.fx(pages.left + indent), pages.fy(ry), line, fontsize=9, color=ink, va="baseline")
    pages.y = top + height + 2.0


def _states(pages: Pages, a: Analysis) -> None:
    """Mass, CG, CP and margin at launch, rail exit and burnout (without a motor: the one state there is);
    the flight and recovery facts below."""
    r, u = a.rocket, a.rocket.length_unit
    rail = a.extras.get("rail_exit") or None
    cols = [(stability.launch_state(r), a.launch.mass, a.launch.cg, a.aero.cp, a.launch_margin, "launch")]
    if rail:
        cols.append(("at rail exit", rail["mass"], rail["cg"], rail["cp"],
                     stability.margin(rail["cp"], rail["cg"], r.reference_diameter, r.overall_length), "rail_exit"))
    if r.motor is not None:
        cols.append(("at burnout", a.burnout.mass, a.burnout.cg, a.aero.cp, a.burnout_margin, "burnout"))
    # An incomplete model: no margin; a mass and CG of what it holds (not known: missing or assumed; a CG measured
    # with --cg is known), as analyze --json (analysis.assessed); a CP of a whole
    rows = [["Mass"] + [mass_text(c[1], r.mass_unit) if assessed(r, f"{c[5]}.mass") else NOT_ASSESSED for c in cols],
            # a CG given (--cg) is no prediction: said where it is shown (rail exit and burnout follow from it)
            ["CG (launch: given, --cg)" if a.cg_given else "CG from the nose tip"]
            + [length_text(c[2], u) if assessed(r, f"{c[5]}.cg") else "not known" for c in cols],
            ["CP (Barrowman)"] + [length_text(c[3], u) if r.cp_assessed else NOT_ASSESSED for c in cols]]
    if r.incomplete:
        rows.append(["Static margin"] + [NOT_ASSESSED] * len(cols))
    else:   # (an assumed build measured at launch, --cg: no burnout margin, its CG resting on the unknown mass)
        known = [assessed(r, f"{c[5]}.margin_cal") for c in cols]
        rows += [["Static margin"] + [caliber_text(c[4].calibers) if k else NOT_ASSESSED for c, k in zip(cols, known)],
                 ["  % of length"] + [percent_text(c[4].percent) if k else "" for c, k in zip(cols, known)]]
    w = pages.text_width * STATES_WIDTH
    each = 21.0 if r.motor is not None else 26.0      # mm: "without a motor" is the longer heading
    top = pages.y
    # the verdict an upper stage's (the banner: "Stage 1 after separation: … -2.05 cal"): these are the stack's
    # margins (2.51 cal under it read as the verdict's), named as report --png's line names them
    whose = "the full stack" if stack_whose(a) else ""
    pages.table([Column(whose, w - each * len(cols))] + [Column(c[0], each, "right") for c in cols], rows, size=7.5,
                bold_rows={3})
    pages.y -= 1.5
    for line in _flight_facts(a):
        _left_text(pages, line, _facts_width(pages, a, pages.y - top))


def _left_text(pages: Pages, text: str, width: float) -> None:
    """Running text ``width`` mm wide from the left margin (the left column beside the envelope plot)."""
    right = pages.right
    pages.right = pages.left + width
    try:
        pages.text(text, size=7, after=0.3)
    finally:
        pages.right = right


def _fin_kind(r, f) -> str:
    """How a fin set's outline is described: a design's or an .ork's kind as written; a mesh's (every one measured
    as a polygon) by its measured shape: a trapezoid where it has four corners, the root's two on the body and the
    tip's two at the span (within 0.5 % of it, as analysis._fin_geometry reads a tip), else only that it was
    measured."""
    if r.mesh is None:
        return f.kind
    p = f.points
    at_span = p[:, 1] >= 0.995 * f.span
    on_root = np.abs(p[:, 1]) <= 1e-12
    if len(p) == 4 and np.count_nonzero(at_span) == 2 and np.count_nonzero(on_root) == 2:
        return "trapezoidal"
    return "outline measured from the mesh"


def _flight_facts(a: Analysis) -> list[str]:
    """The rocket, the motor and the flight to landing in a few lines (SI and the design's units)."""
    r, u = a.rocket, a.rocket.length_unit
    # Sets alike once, counted (an .ork of eight one-fin sets filled four lines with "1 fins (trapezoidal)")
    sets = Counter(f"{f.count} fin{'s' if f.count != 1 else ''}" + (f" ({kind})" if (kind := _fin_kind(r, f)) else "")
                   for f in r.fins)
    parts = [words if n == 1 else f"{n} sets of {words}" for words, n in sets.items()]
    parts += [f"{t.count} tube fins" for t in r.tube_fins]
    parts += [f"{p.count} pod{'s' if p.count > 1 else ''} '{p.name}'" for p in r.pods]
    overall = ", ".join(([f"{length_text(r.overall_length, u)} overall"] if r.overall_length > r.length + 1e-6
                         else []) + ([f"{length_text(r.drawn_length, u)} with the motor out of the tail"]
                                     if r.drawn_length > r.overall_length + 1e-6 else []))
    overall = f" ({overall})" if overall else ""
    out = [f"Rocket: {length_text(r.length, u)} long{overall}, Ø {length_text(r.reference_diameter, u)}"
           + "".join(f", {p}" for p in parts) + f"; CP at Mach {a.mach:g}; CLA (centre of lateral area) "
           f"{length_text(a.lateral.centroid, u) if r.cp_assessed else NOT_ASSESSED}."]
    if build_line(a):   # (the sign-off names it too)
        out.append(f"Mesh build: {build_line(a)}.")
    if r.motor is None:
        if r.motors_missing:
            return out + [f"Motor: {r.no_motor_words}.", recovery_line(a)]
        return out + ["Motor: none in the design (one state: without a motor).", recovery_line(a)]
    m = r.motor.motor
    staged = a.extras.get("staged_flight")
    out.append(f"Motor: {m.manufacturer} {m.designation} ({m.certified_class}, {m.total_impulse:.2f} N·s, burn "
               f"{m.burn_time:.2f} s{spent_stage.motor_delay(r, staged)})" + r.beside_words
               + (f"; staged {staged.motors_fired}." if staged is not None else "."))
    out.append(recovery_line(a))   # what the officer compares with the chute packed in the airframe
    # rail exit, OpenRocket comparison, …; an .ork's saved simulation flown from another rail or site (the verdict
    # may hang on it: a crosswind's margin at rail exit)
    for line in (*a.extras.get("summary_lines", []), *a.extras.get("launch_notes", [])):
        if str(line).strip():
            out.append(capitalised(str(line)) + ".")
    f = a.extras.get("flight_facts")
    if f:
        top = f["apogee_altitude"]
        from .summary import site_words
        wind = f"in {f['wind_speed']:.3g} m/s of wind" if f.get("wind_speed") else "no wind"
        if f.get("turbulence") and f.get("gust_seed") is not None:   # (one draw of the gusts, as fly says it)
            wind += f" with {100 * f['turbulence']:.3g} % turbulence, one possible flight (gust seed {f['gust_seed']})"
        if f.get("rail_angle_deg"):   # the launcher's tilt it was flown off (a plumb one is analyze's default)
            wind += f", launcher at {f['rail_angle_deg']:.0f}°"
        # its method as fly's column names it, "with drag (memo)": never to be read as its "memo hand method, no
        # drag" (the report's "memo method", 377 m, beside fly's hand method's 2622 m)
        text = (f"Flight with drag ({f['method']}; {wind}, {site_words(a.extras.get('site'))}): "
                f"apogee {top:.0f} m ({top / 0.3048:.0f} ft) "
                f"at {f['apogee_time']:.1f} s, max {f['max_speed']:.0f} m/s (Mach {f['max_mach']:.2f})")
        if r.recovery is None and r.drogue is None:   # its charge opens nothing
            text += f"; no recovery device: it lands at {f['descent_rate']:.1f} m/s"
        elif f.get("opens_nothing") and f.get("main_deployment_altitude") is not None:
            text += (f"; nothing deploys at apogee (no drogue): the main opens at "
                     f"{f['main_deployment_altitude']:.0f} m after {f['drogue_descent_rate']:.1f} m/s falling free; "
                     f"descent {f['descent_rate']:.1f} m/s")
        elif f["deployment_speed"] is not None:
            err = f["ejection_minus_apogee"]
            # (early, it cuts the climb: the apogee above is the one it rises to under its device, the one it is
            # timed to is the coast's)
            when = "before the apogee it would coast to" if err < 0 else "after apogee"
            text += (f"; ejection {abs(err):.1f} s {when} ({ideal_said(f['ideal_delay'])}), deploys at "
                     f"{f['deployment_speed']:.1f} m/s"
                     f"{' through the air' if f.get('wind_speed') else ''}; descent "
                     f"{f['descent_rate']:.1f} m/s")
            if f.get("main_deployment_altitude") is not None:   # dual deploy
                text += (f" under the main from {f['main_deployment_altitude']:.0f} m, "
                         f"{f['drogue_descent_rate']:.1f} m/s above it")
        out.append(text + ".")
    return out


def _checks_height(pages: Pages, a: Analysis) -> float:
    """The checks table's height in mm, as ``_checks`` will draw it (for sizing the side view)."""
    if not a.checks:
        return 0.0
    w = _check_columns(pages)[-1].width - 1.5
    lines = sum(max(1, len(Pages.wrap(c.message, w, CHECK_SIZE))) for c in a.checks)
    return Pages.line_height(CHECK_SIZE) * (lines + 2) + CHECK_PAD * (len(a.checks) + 1) + 8.0


# The checks table's points and mm below each row: at 7 pt and 1.2 mm, 16 checks whose findings wrap left the
# sign-off 5–13 mm short of page 1 (freeform, four_fin_cone), page 2 then the banner and the block alone
CHECK_SIZE, CHECK_PAD = 6.5, 0.8
CHECK_LABELS = {"margin_launch": "Margin at launch", "margin_rail_exit": "Margin at rail exit",
                "margin_burnout": "Margin at burnout", "margin_max_mach": "Margin at max Mach",
                "margin_max_q": "Margin at max q", "margin_in_wind": "Margin in wind", "saved_wind": "In saved wind",
                "saved_rod": "From saved rod",
                "overstable": "Overstability", "fin_flutter": "Fin flutter", "envelope": "Crosswind",
                "memo_rule": "Memo's design rule", "rail_exit_speed": "Rail-exit speed",
                "thrust_to_weight": "Thrust-to-weight", "motor_fit": "Motor fit", "motor_curve": "Motor curve",
                "safety_code": "Safety code", "launch_site": "Launch site", "liftoff_weight": "Lift-off weight",
                "measured_cg": "Measured CG",
                "descent_rate": "Descent rate",
                "deployment_speed": "Deployment speed", "main_opening": "Main opening",
                "opening_height": "Opening height",
                "ejection_delay": "Ejection delay", "motor_charge": "Motor's charge",
                "launch_wind": "Wind at launch", "rail_angle": "Launcher tilt",
                "flight_path": "Flight path", "departure": "Departure in wind", "burnout": "Burnout aloft",
                "deployment": "Deployment", "recovery": "Recovery",
                "coverage": "Model coverage", "fins": "Fins", "body": "Body", "size": "Size", "motor": "Motor"}


def _label(name: str, rocket) -> str:
    """A check's name as the table shows it; an upper stage's ``margin_stage_1`` / ``margin_stages_1_2`` as
    "Stage 1 alone" / "Stages 1–2 alone", a spent one's ``spent_stage_2`` as "Stage 2 spent", ``staging_2`` as
    "Staging 2"."""
    if name.startswith("margin_stage"):
        stages = name.split("_", 2)[2].replace("_", "–")
        return f"{'Stages' if '–' in stages else 'Stage'} {stages} alone"
    if name.startswith("spent_stage_"):   # how a spent booster comes down
        return f"Stage {name.rsplit('_', 1)[1]} spent"
    if name.startswith("staging_"):   # the lighting of the stage above the one it leaves
        return f"Staging {name.rsplit('_', 1)[1]}"
    if name == "margin_launch" and rocket.motor is None:   # the one state there is (the column's width)
        return "Margin, no motor"
    return CHECK_LABELS.get(name, name)


def _check_columns(pages: Pages) -> list[Column]:
    w = pages.text_width
    return [Column("check", 26.0), Column("status", 11.0), Column("value", 19.0, "right"),
            Column("limit", 22.0), Column("finding", w - 78.0)]


def _checks(pages: Pages, a: Analysis) -> None:
    pages.heading("Checks", size=9.0)
    rows, colors = [], {}
    for i, c in enumerate(a.checks):
        rows.append([_label(c.name, a.rocket), c.status.upper() if c.status == "fail" else c.status,
                     c.value, c.limit, c.message])
        colors[(i, 1)] = STATUS_COLORS.get(c.status, INK)
    pages.table(_check_columns(pages), rows, size=CHECK_SIZE, colors=colors, pad=CHECK_PAD)


def sign_off(pages: Pages, a: Analysis, which: str, first: int | None = None) -> None:
    """Blanks for the range safety officer: the measured balance point next to the predicted (or given)
    one. It names ``which`` report it signs (the rocket, the time, the source files), on page 1 as on a page
    of its own; never dropped: when it is not on page 1 (``first``: its number, whose foot ``MOVED_NOTE`` was kept
    free), page 1 says where it went. The room left above it on page 1 (up to ``MAX_REMARKS`` rows) is lines for
    the officer's remarks, not an empty gap."""
    cg = length_text(a.launch.cg, a.rocket.length_unit)
    # A mesh's assumed build predicts no CG worth checking against (inputs/mesh/construction.py); a CG the
    # user gave (--cg) is no prediction: the balance point measured now is checked against it
    # (without a motor, the one predicted is of the rocket without it: said, beside a blank for it ready to fly)
    state = stability.launch_state(a.rocket)
    parts = f"; its parts: {length_text(a.predicted_cg, a.rocket.length_unit)}" if a.predicted_cg is not None else ""
    predicted = (f"given {cg} (--cg{parts})" if a.cg_given else "not predicted" if a.rocket.incomplete
                 else f"predicted {cg}" + ("" if state == "at launch" else f" {state}"))
    height = sign_off_height(pages, which)
    first = len(pages.figures) if first is None else first
    # (a line for remarks at least: the wind limit the officer sets is written there)
    moved = pages.y + height + SIGN_OFF_ROW + SIGN_OFF_GAP > pages.bottom
    here = len(pages.figures) + moved   # the page it is on
    if here != first:   # page 1 says where it went, on the line kept for it (below a table gone on overleaf)
        note = f"Range safety check (sign-off) on page {here}."
        if len(pages.figures) == first:
            if pages.y + Pages.line_height(8) <= pages.bottom:   # (always, below summary_page's layout)
                pages.text(note, size=8, weight="bold", after=0.0)
        else:
            pages.figures[first - 1].text(pages.fx(pages.left), pages.fy(pages.bottom - 0.5), note, fontsize=8,
                                          weight="bold", color=INK, va="baseline")
    if moved:
        pages.new_page(None)
        _banner(pages, a)   # the page signed says what is signed: the verdict and go / no-go, as page 1
        remarks = MAX_REMARKS
    else:
        remarks = min(MAX_REMARKS, int((pages.bottom - height - SIGN_OFF_GAP - pages.y) // SIGN_OFF_ROW))
        pages.y = pages.bottom - height - remarks * SIGN_OFF_ROW
    # no motor in the design: no claim of one (a mesh with --cg and no motor read "ready to fly with motor"); the
    # blank is for the CG its hint names: without a motor, or as measured for --cg (the worksheet's words)
    none = a.rocket.motor is None and not a.rocket.motors_missing and not a.rocket.unlit
    measured = ("Measured CG (no motor in the design)" if none and a.rocket.cg_measured
                else f"Measured CG, {state}" if none else "Measured CG, ready to fly with motor")
    rows = ([(measured, predicted, False), ("Swing test or other check", "", False)]
            + [("Remarks" if i == 0 else "", "", False) for i in range(remarks)]
            + [("Checked by", "", True)])                 # the last row also has a date field
    pages.text("Range safety check (fill in by hand)", size=8.5, weight="bold", after=0.3)
    pages.text(f"For {which}.", size=7, color=GREY, after=0.0)
    for label, hint, dated in rows:
        pages.y += SIGN_OFF_ROW - 1.0
        pages.fig.text(pages.fx(pages.left), pages.fy(pages.y), label, fontsize=8, color=INK, va="baseline")
        end = pages.right - (max(40.0, HINT_WIDTH * len(hint) + 3.0) if hint else 48 if dated else 0)
        pages.hline(pages.y + 0.8, pages.left + (62 if label else 0), end, color=GREY, lw=0.5)
        if hint:
            pages.fig.text(pages.fx(pages.right), pages.fy(pages.y), hint, fontsize=7, color=GREY, ha="right",
                           va="baseline")
        if dated:
            pages.fig.text(pages.fx(pages.right - 44), pages.fy(pages.y), "date", fontsize=8, color=INK,
                           va="baseline")
            pages.hline(pages.y + 0.8, pages.right - 34, pages.right, color=GREY, lw=0.5)
        pages.y += 1.0


HINT_WIDTH = 1.35   # mm a character of the sign-off's 7 pt hint takes, about: its line stops short of it


def sign_off_height(pages: Pages, which: str) -> float:
    """The sign-off block's height in mm, with the lines that name what it signs."""
    return SIGN_OFF_HEIGHT + len(Pages.wrap(f"For {which}.", pages.text_width, 7)) * Pages.line_height(7) + 0.3


def _high_alpha_cp(a: Analysis) -> float | None:
    """The CP at 90° when a later analysis attached one (the memo's high-α CP), else None."""
    high = a.extras.get("cp_high_alpha")
    return float(high) if isinstance(high, (int, float)) and math.isfinite(high) else None


def _legend(ax, a: Analysis) -> None:
    drawn = {(s.kind + ":faded" if s.faded else s.kind) for s in stations(a)}
    kinds = {k: v for k, v in (("cg", "CG " + stability.launch_state(a.rocket)), ("cg:faded", "CG at burnout"))
             if k in drawn}
    kinds.update({k: v for k, v in (("cp", "CP (Barrowman)"), ("cla", "centre of lateral area"),
                                    ("cp_high", "CP at 90°")) if k in drawn})
    if not kinds:   # an incomplete model's side view: the outline alone, and why
        ax.text(0.5, -0.02, "No CG, CP or centre of lateral area marked: the model is not of a whole rocket (see the "
                "verdict).", transform=ax.transAxes, ha="center", va="top", fontsize=7, color=GREY)
        return
    handles, labels, handler = drawing.legend_handles(ax, kinds, size=8)
    ax.legend(handles, labels, handler_map=handler, loc="upper center", ncol=len(kinds), frameon=False,
              fontsize=7, bbox_to_anchor=(0.5, 0.0), handletextpad=0.3, columnspacing=1.4, borderaxespad=0.2)


def _unit_of(typed: str) -> str:
    """The length unit a typed --rail gives ("" for none, or one not read)."""
    from .. import units
    try:
        return units.split(typed, "")[1]
    except units.UnitError:
        return ""
