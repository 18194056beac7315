"""The multi-page stability report PDF: summary, components, angle of attack, method and assumptions.

Pages are matplotlib figures of the paper's size laid out in millimetres by a small flow layout
(``Pages``): text stays text (TrueType fonts, so a safety officer can search and copy it), drawings stay
vectors. The report only consumes an ``Analysis`` (and so the ``Rocket`` in it): design files, meshes and
OpenRocket files give the same report.
"""
from __future__ import annotations

import hashlib
import math
import os
import textwrap
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from .. import units
from ..analysis import Analysis
from . import drawing

PAPERS = {"a4": (210.0, 297.0), "letter": (215.9, 279.4)}   # mm
PT = 25.4 / 72.0                                             # mm per point
VERDICT_COLORS = {"stable": "#2e7d32", "marginal": "#f9a825", "unstable": "#c62828", "overstable": "#1565c0"}
VERDICT_TEXT = {"stable": "white", "marginal": "#212121", "unstable": "white", "overstable": "white"}
INK, GREY, RULE, SHADE, WARN = "#212121", "#616161", "#b0bec5", "#f1f4f7", "#b71c1c"
MONO = "DejaVu Sans Mono"
MAX_BARS = 14       # the mass breakdown's bars; lighter parts are summed into one
RASTER_DPI = 200    # only the pivot map's colour field is an image (a grid of samples); all else is vector
CHAR_EM = 0.54      # DejaVu Sans: average advance of running text, in ems (for wrapping)


# ---------------------------------------------------------------- numbers as the report prints them

def length_text(value_si: float | None, unit: str) -> str:
    """A position or length in the design's unit with the terminal summary's digits ("184.3 mm")."""
    if value_si is None or not math.isfinite(value_si):
        return "—"
    return drawing.units_text(value_si, unit, si=True)


def mass_text(value_si: float | None, unit: str) -> str:
    if value_si is None or not math.isfinite(value_si):
        return "—"
    return f"{units.to(value_si, unit, 'mass'):.{1 if unit == 'g' else 3}f} {unit}"


def caliber_text(value: float) -> str:
    return f"{value:.2f} cal" if math.isfinite(value) else "—"


def percent_text(value: float) -> str:
    return f"{value:.1f} %" if math.isfinite(value) else "—"


def sha256(path: str | Path) -> str | None:
    try:
        with open(path, "rb") as f:
            return hashlib.file_digest(f, "sha256").hexdigest()
    except OSError:
        return None


def report_time() -> datetime:
    """Now, or SOURCE_DATE_EPOCH when set (reproducible reports, the reproducible-builds convention)."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch and epoch.isdigit():
        return datetime.fromtimestamp(int(epoch), tz=timezone.utc)
    return datetime.now(timezone.utc).replace(microsecond=0)


def version() -> str:
    from .. import __version__
    return __version__


# ---------------------------------------------------------------- a flow layout in millimetres

@dataclass
class Column:
    header: str
    width: float          # mm
    align: str = "left"   # left | right | center


class Pages:
    """Figures of one paper size with a cursor that flows down the page and onto new pages."""

    def __init__(self, paper: str, name: str, margin: float = 16.0):
        from matplotlib.figure import Figure
        self._figure = Figure
        self.width, self.height = PAPERS[paper]
        self.name, self.margin = name, margin
        self.left, self.right = margin, self.width - margin
        self.bottom = self.height - margin - 6.0          # room for the footer
        self.figures: list = []
        self.section = ""
        self.y = 0.0

    @property
    def short_name(self) -> str:
        """The name as the header and footer lines have room for it."""
        return self.name if len(self.name) <= 34 else self.name[:33] + "…"

    @property
    def fig(self):
        return self.figures[-1]

    @property
    def text_width(self) -> float:
        return self.right - self.left

    def fx(self, x: float) -> float:
        return x / self.width

    def fy(self, y: float) -> float:
        return 1.0 - y / self.height

    def new_page(self, section: str | None = None, heading: bool = True) -> None:
        """Start a page: the design's name and the section in a header line."""
        fig = self._figure(figsize=(self.width / 25.4, self.height / 25.4))
        self.figures.append(fig)
        continued = section is None
        self.section = self.section if continued else section
        top = self.margin - 4.0
        fig.text(self.fx(self.left), self.fy(top), self.short_name, fontsize=8, color=GREY, va="baseline")
        fig.text(self.fx(self.right), self.fy(top), "Stability report · " + self.section
                 + (" (continued)" if continued else ""), fontsize=8, color=GREY, ha="right", va="baseline")
        self.hline(top + 1.6, color=RULE, lw=0.6)
        self.y = top + 7.0
        if heading and not continued:
            self.text(self.section, size=13, weight="bold", after=2.0)

    def ensure(self, height: float) -> None:
        """Continue on a new page unless ``height`` mm still fit on this one."""
        if self.y + height > self.bottom:
            self.new_page(None)

    def hline(self, y: float, x0: float | None = None, x1: float | None = None, color=RULE, lw=0.5) -> None:
        from matplotlib.lines import Line2D
        x0 = self.left if x0 is None else x0
        x1 = self.right if x1 is None else x1
        self.fig.add_artist(Line2D([self.fx(x0), self.fx(x1)], [self.fy(y), self.fy(y)], color=color, lw=lw,
                                   transform=self.fig.transFigure))

    def rect(self, x: float, y: float, w: float, h: float, color, **kw) -> None:
        from matplotlib.patches import Rectangle
        self.fig.add_artist(Rectangle((self.fx(x), self.fy(y + h)), w / self.width, h / self.height,
                                      transform=self.fig.transFigure, fc=color, ec="none", **kw))

    @staticmethod
    def line_height(size: float) -> float:
        return size * PT * 1.32

    @staticmethod
    def wrap(text: str, width_mm: float, size: float, mono: bool = False) -> list[str]:
        chars = max(8, int(width_mm / (size * PT * (0.61 if mono else CHAR_EM))))
        lines: list[str] = []
        for paragraph in text.split("\n"):
            lines += textwrap.wrap(paragraph, chars, break_on_hyphens=False) or [""]
        return lines

    def text(self, text: str, size: float = 8.5, weight: str = "normal", color=INK, indent: float = 0.0,
             after: float = 1.0, family: str | None = None, width: float | None = None, x: float | None = None,
             hanging: str = "") -> None:
        """Wrapped running text at the cursor; ``hanging`` (a bullet) sits in the indent of the first line."""
        x0 = (self.left if x is None else x) + indent
        width = (self.right - x0) if width is None else width
        lines = self.wrap(text, width, size, mono=family == MONO)
        step = self.line_height(size)
        for i, line in enumerate(lines):
            self.ensure(step)
            self.y += step
            if i == 0 and hanging:
                self.fig.text(self.fx(x0 - 3.2), self.fy(self.y), hanging, fontsize=size, color=color,
                              va="baseline")
            self.fig.text(self.fx(x0), self.fy(self.y), line, fontsize=size, weight=weight, color=color,
                          va="baseline", family=family)
        self.y += after

    def bullets(self, items, size: float = 8.0) -> None:
        for item in items:
            self.text(item, size=size, indent=4.0, hanging="•", after=0.4)

    def heading(self, text: str, size: float = 10.0) -> None:
        self.ensure(self.line_height(size) + 12.0)   # never a heading alone at the foot of a page
        self.y += 1.6
        self.text(text, size=size, weight="bold", after=1.0)

    def table(self, columns: list[Column], rows: list[list[str]], size: float = 8.0,
              bold_rows: set[int] = frozenset(), x: float | None = None) -> None:
        """A ruled table; long cells wrap inside their column; the header repeats on a new page."""
        x0 = self.left if x is None else x
        step = self.line_height(size)
        pad = 1.2

        def header():
            self.ensure(step * 2 + pad * 2)
            self.y += step
            cx = x0
            for c in columns:
                self._cell(c, cx, c.header, size, "bold")
                cx += c.width
            self.y += pad
            self.hline(self.y, x0, x0 + sum(c.width for c in columns), color=GREY, lw=0.7)

        header()
        for index, row in enumerate(rows):
            cells = [self.wrap(str(v), c.width - 1.5, size) for c, v in zip(columns, row)]
            height = step * max(len(c) for c in cells) + pad
            if self.y + height > self.bottom:
                self.new_page(None)
                header()
            if index % 2 == 1:
                self.rect(x0, self.y, sum(c.width for c in columns), height, SHADE, zorder=-1)
            top = self.y
            cx = x0
            for c, lines in zip(columns, cells):
                self.y = top
                for line in lines:
                    self.y += step
                    self._cell(c, cx, line, size, "bold" if index in bold_rows else "normal")
                cx += c.width
            self.y = top + height
        self.hline(self.y, x0, x0 + sum(c.width for c in columns), color=GREY, lw=0.7)
        self.y += 2.5

    def _cell(self, column: Column, x: float, text: str, size: float, weight: str) -> None:
        if column.align == "right":
            x, ha = x + column.width - 1.5, "right"
        elif column.align == "center":
            x, ha = x + column.width / 2, "center"
        else:
            ha = "left"
        self.fig.text(self.fx(x), self.fy(self.y), text, fontsize=size, weight=weight, ha=ha, va="baseline",
                      color=INK)

    def axes(self, height: float, left: float | None = None, width: float | None = None, **kw):
        """An axes filling the box [left, left + width] × [y, y + height] (mm); the cursor moves below it."""
        self.ensure(height)
        left = self.left if left is None else left
        width = (self.right - left) if width is None else width
        ax = self.fig.add_axes([self.fx(left), self.fy(self.y + height), width / self.width,
                                height / self.height], **kw)
        self.y += height
        return ax

    def finish(self, footer: str) -> None:
        """Page numbers and the design's name on every page, once the page count is known."""
        n = len(self.figures)
        y = self.height - self.margin + 2.0
        for i, fig in enumerate(self.figures, 1):
            fig.text(self.fx(self.left), self.fy(y), self.short_name, fontsize=7.5, color=GREY, va="baseline")
            fig.text(self.fx(self.width / 2), self.fy(y), footer, fontsize=7.5, color=GREY, ha="center",
                     va="baseline")
            fig.text(self.fx(self.right), self.fy(y), f"page {i} of {n}", fontsize=7.5, color=GREY, ha="right",
                     va="baseline")


# ---------------------------------------------------------------- the report

# TrueType (42) fonts keep the text searchable and copyable; matplotlib reads these at save time too.
STYLE = {"pdf.fonttype": 42, "ps.fonttype": 42, "svg.fonttype": "none", "font.family": "DejaVu Sans",
         "axes.linewidth": 0.6, "axes.labelsize": 7.5, "xtick.labelsize": 7, "ytick.labelsize": 7,
         "legend.fontsize": 7, "axes.titlesize": 8.5, "lines.linewidth": 1.2}


@dataclass(frozen=True)
class Context:
    """What the report states about where its numbers came from."""
    sources: tuple[Path, ...] = ()     # input files (design or mesh first, then e.g. the --with file)
    when: datetime | None = None
    command: str = ""                  # the command line that made the report, for reproduction


def build(analysis: Analysis, paper: str = "a4", context: Context = Context()) -> list:
    """The report's pages as matplotlib figures (not yet written anywhere)."""
    import matplotlib as mpl

    if paper not in PAPERS:
        raise ValueError(f"unknown paper {paper!r} (known: {', '.join(PAPERS)})")
    with mpl.rc_context(STYLE):
        pages = Pages(paper, analysis.rocket.name or "unnamed design")
        when = context.when or report_time()
        summary_page(pages, analysis, context, when)
        components_page(pages, analysis)
        exp = alpha_page(pages, analysis)
        method_page(pages, analysis, context, exp)
        pages.finish(f"windtunnel {version()} · {when:%Y-%m-%d %H:%M} UTC")
    return pages.figures


def write(analysis: Analysis, target: str | Path, paper: str = "a4", png: str | Path | None = None,
          context: Context = Context(), png_dpi: int = 150) -> int:
    """Write the report PDF (and the summary page as PNG) atomically; returns the page count."""
    import matplotlib as mpl
    from matplotlib.backends.backend_pdf import PdfPages

    from ..outputs import atomic_path

    from dataclasses import replace

    when = context.when or report_time()
    figures = build(analysis, paper, replace(context, when=when))
    metadata = {"Title": f"{analysis.rocket.name}: stability report", "Author": "windtunnel",
                "Subject": f"verdict {analysis.verdict}: {analysis.reason}",
                "Keywords": "model rocket, stability, centre of pressure, static margin",
                "Creator": f"windtunnel {version()}", "CreationDate": when}
    # Both files are complete before either replaces an older one.
    with mpl.rc_context(STYLE), atomic_path(target) as tmp_pdf:
        with PdfPages(tmp_pdf, metadata=metadata) as pdf:
            for fig in figures:
                pdf.savefig(fig, dpi=RASTER_DPI)
        if png is not None:
            with atomic_path(png) as tmp_png:
                figures[0].savefig(tmp_png, format="png", dpi=png_dpi, facecolor="white")
    return len(figures)


# ---------------------------------------------------------------- page 1: summary

def stations(a: Analysis) -> list[drawing.Station]:
    """The points the side view marks: CG at launch and burnout, CP, centre of lateral area, high-α CP."""
    u = a.rocket.length_unit
    out = [drawing.Station("cg", a.launch.cg, f"CG {length_text(a.launch.cg, u)}")]
    if a.rocket.motor is not None and not math.isclose(a.burnout.cg, a.launch.cg):
        out.append(drawing.Station("cg", a.burnout.cg, f"burnout CG {length_text(a.burnout.cg, u)}", faded=True))
    if math.isfinite(a.aero.cp):
        out.append(drawing.Station("cp", a.aero.cp, f"CP {length_text(a.aero.cp, u)}"))
    out.append(drawing.Station("cla", a.lateral.centroid, f"CLA {length_text(a.lateral.centroid, u)}"))
    high = a.extras.get("cp_high_alpha")
    if isinstance(high, (int, float)) and math.isfinite(high):
        out.append(drawing.Station("cp_high", float(high), f"CP 90° {length_text(high, u)}"))
    return out


def summary_page(pages: Pages, a: Analysis, context: Context, when: datetime) -> None:
    r = a.rocket
    u = r.length_unit
    pages.new_page("Summary", heading=False)
    pages.text(r.name or "unnamed design", size=18, weight="bold", after=0.5)
    pages.text(f"Static stability report · {when:%Y-%m-%d %H:%M} UTC · windtunnel {version()}", size=8.5,
               color=GREY, after=1.5)
    sources = context.sources or ((Path(r.source),) if r.source else ())
    for path in sources:
        digest = sha256(path)
        pages.text(f"Source: {path}", size=8, after=0.2)
        pages.text(f"SHA-256 {digest}" if digest else "SHA-256: file not readable when the report was made",
                   size=7, family=MONO, color=GREY, after=0.8)
    if not sources:
        pages.text("Source: built in code (no input file)", size=8)

    # Verdict banner.
    pages.y += 1.5
    reason_lines = Pages.wrap(a.reason, pages.text_width - 52, 9)
    banner = max(15.0, 6.0 + len(reason_lines) * Pages.line_height(9))
    color, ink = VERDICT_COLORS.get(a.verdict, GREY), VERDICT_TEXT.get(a.verdict, "white")
    pages.rect(pages.left, pages.y, pages.text_width, banner, color)
    top = pages.y
    pages.fig.text(pages.fx(pages.left + 4), pages.fy(top + banner / 2), a.verdict.upper(), fontsize=19,
                   weight="bold", color=ink, va="center")
    ry = top + (banner - len(reason_lines) * Pages.line_height(9)) / 2 - 0.8
    for line in reason_lines:
        ry += Pages.line_height(9)
        pages.fig.text(pages.fx(pages.left + 48), pages.fy(ry), line, fontsize=9, color=ink, va="baseline")
    pages.y = top + banner + 2.0

    # The side view, to a true scale on paper.
    fixed_below = 8.0 + 8 * Pages.line_height(8.5) + 44.0      # caption, table, rule and facts
    height = float(np.clip(pages.bottom - pages.y - fixed_below, 60.0, 105.0))
    ax = pages.axes(height)
    shape = drawing.side_outline(r, 0.0, fallback=a.lateral.outline)
    scale = drawing.side_view(ax, r, stations(a), unit=u, outline=shape, ruler_from=a.launch.cg,
                              margin_calibers=a.launch_margin.calibers, shrink=True)
    pages.y += 6.0 - height + ax.get_position().height * pages.height   # the legend sits below the box
    _legend(ax, a)
    roll_note = ("the mesh's own outline" if r.mesh is not None else "side view with the first fin upright")
    pages.text(f"Drawn at 1:{scale:g} on {_paper_name(pages)} printed at 100 % ({roll_note}). "
               f"CLA: centre of lateral area (the memo's cardboard cutout), taken at the roll angle that puts it "
               f"furthest forward ({math.degrees(a.lateral.roll_angle):.0f}°).", size=7, color=GREY, after=2.0)

    # The table of the two flight states.
    d = r.reference_diameter
    memo = [(a.lateral.centroid - p.cg) / d for p in (a.launch, a.burnout)]
    rows = [["Mass", mass_text(a.launch.mass, r.mass_unit), mass_text(a.burnout.mass, r.mass_unit)],
            ["CG from the nose tip", length_text(a.launch.cg, u), length_text(a.burnout.cg, u)],
            [f"CP (Barrowman, Mach {a.mach:g})", length_text(a.aero.cp, u), length_text(a.aero.cp, u)],
            ["Static margin (CP − CG) / d", caliber_text(a.launch_margin.calibers),
             caliber_text(a.burnout_margin.calibers)],
            ["Static margin, % of length", percent_text(a.launch_margin.percent),
             percent_text(a.burnout_margin.percent)],
            ["CG ahead of the centre of lateral area (memo: ≥ 1 cal)", _rule_text(memo[0]), _rule_text(memo[1])]]
    high = a.extras.get("cp_high_alpha")
    if isinstance(high, (int, float)) and math.isfinite(high):
        rows.append(["CG ahead of the CP at 90° (memo: ≥ 1 cal)", _rule_text((high - a.launch.cg) / d),
                     _rule_text((high - a.burnout.cg) / d)])
    w = pages.text_width
    pages.table([Column("", w * 0.56), Column("at launch", w * 0.22, "right"),
                 Column("at burnout", w * 0.22, "right")], rows, size=8.5, bold_rows={3})
    t = a.thresholds
    pages.text(f"Memo's one-caliber rule: {'PASSES' if a.memo_rule_ok else 'FAILS'}", size=9, weight="bold",
               color=VERDICT_COLORS["stable"] if a.memo_rule_ok else WARN, after=0.3)
    pages.text("NASA TM X-52396, fig. 9-17: the CG at least 1 caliber ahead of the centre of lateral area (close to "
               "the high-angle-of-attack CP) at launch and at burnout, a conservative rule for all angles of attack. "
               f"The verdict uses the Barrowman margin: unstable below {t.unstable:g} cal, marginal below "
               f"{t.stable:g}, overstable above {t.overstable:g}, at the smaller of the two margins.",
               size=8, after=1.5)
    facts = [f"length {length_text(r.length, u)}", f"reference diameter {length_text(d, u)}",
             f"CNα {a.aero.cn_alpha:.2f} /rad", f"lateral area {_area_text(a.lateral.area, u)}"]
    if r.fins:
        facts.append(", ".join(f"{f.count} fins" + (f" ({f.kind})" if f.kind else "") for f in r.fins))
    pages.text("Rocket: " + " · ".join(facts), size=8, after=0.5)
    if r.motor is not None:
        m = r.motor.motor
        delay = f", delay {r.motor.delay:g} s" if r.motor.delay is not None else ""
        pages.text(f"Motor: {m.manufacturer} {m.designation} ({m.impulse_class}, {m.total_impulse:.2f} N·s, burn "
                   f"{m.burn_time:.2f} s{delay}), aft end at {length_text(r.motor.x_aft, u)}", size=8, after=0.5)
    else:
        pages.text("Motor: none in the design (launch and burnout are the same state)", size=8, after=0.5)
    for line in a.extras.get("summary_lines", []):      # results later analyses attach (rail exit, …)
        text = str(line)
        pages.text(text[0].upper() + text[1:], size=8, after=0.5)
    if a.warnings:
        pages.text(f"{len(a.warnings)} warning(s): see Method and assumptions.", size=8, color=WARN)
    sign_off(pages, a)


def sign_off(pages: Pages, a: Analysis) -> None:
    """Blanks for the range safety officer: the measured balance point next to the predicted one."""
    predicted = f"predicted {length_text(a.launch.cg, a.rocket.length_unit)}"
    rows = [("Measured CG, ready to fly with motor", predicted, False), ("Swing test or other check", "", False),
            ("Checked by", "", True)]                   # the last row also has a date field
    height = 8.0 + 7.0 * len(rows)
    if pages.y + height + 4.0 > pages.bottom:
        return
    pages.y = pages.bottom - height
    pages.text("Range safety check (fill in by hand)", size=8.5, weight="bold", after=0.0)
    for label, hint, dated in rows:
        pages.y += 6.0
        pages.fig.text(pages.fx(pages.left), pages.fy(pages.y), label, fontsize=8, color=INK, va="baseline")
        end = pages.right - (40 if hint else 48 if dated else 0)
        pages.hline(pages.y + 0.8, pages.left + 62, end, color=GREY, lw=0.5)
        if hint:
            pages.fig.text(pages.fx(pages.right), pages.fy(pages.y), hint, fontsize=7, color=GREY, ha="right",
                           va="baseline")
        if dated:
            pages.fig.text(pages.fx(pages.right - 44), pages.fy(pages.y), "date", fontsize=8, color=INK,
                           va="baseline")
            pages.hline(pages.y + 0.8, pages.right - 34, pages.right, color=GREY, lw=0.5)
        pages.y += 1.0



def _rule_text(calibers: float) -> str:
    return f"{caliber_text(calibers)}, {'passes' if calibers >= 1.0 else 'fails'}"


def _paper_name(pages: Pages) -> str:
    return "A4" if math.isclose(pages.width, PAPERS["a4"][0]) else "US Letter"


def _area_text(area_si: float, unit: str) -> str:
    v = area_si / units.LENGTH[unit] ** 2
    return f"{v:,.0f} {unit}²" if v >= 1000 else f"{v:.4g} {unit}²"


def _legend(ax, a: Analysis) -> None:
    kinds = {"cg": "CG at launch"}
    if a.rocket.motor is not None:
        kinds["cg:faded"] = "CG at burnout"
    kinds["cp"] = "CP (Barrowman)"
    kinds["cla"] = "centre of lateral area"
    if "cp_high_alpha" in a.extras:
        kinds["cp_high"] = "CP at 90°"
    handles, labels, handler = drawing.legend_handles(ax, kinds, size=8)
    ax.legend(handles, labels, handler_map=handler, loc="upper center", ncol=len(kinds), frameon=False,
              fontsize=7, bbox_to_anchor=(0.5, 0.0), handletextpad=0.3, columnspacing=1.4, borderaxespad=0.2)


# ---------------------------------------------------------------- page 2: components

def _structures(rocket) -> dict[str, str]:
    """Part name → how its mass was found (material and wall, or measured)."""
    out = {}
    items = [(s.name, s.structure) for s in rocket.body] + [(f.name, f.structure) for f in rocket.fins]
    items += [(g.name, g.structure) for g in rocket.lugs]
    plates = {f.name: f.thickness for f in rocket.fins}
    for name, st in items:
        if st.mass is not None:
            out[name] = "measured mass" + (" and CG" if st.cg is not None else "")
            continue
        what = st.material or (f"{st.density:g} kg/m³" if st.density else "no mass")
        if name in plates:
            what += f", plates {drawing.units_text(plates[name], rocket.length_unit, si=True)} thick"
        elif st.thickness is not None:
            what += f", wall {drawing.units_text(st.thickness, rocket.length_unit, si=True)}"
        elif st.density:
            what += ", solid"
        out[name] = what
    for m in rocket.masses:
        out.setdefault(m.name, "given mass")
    if rocket.motor is not None:
        out[f"motor {rocket.motor.motor.designation}"] = "RASP file masses"
    return out


def mesh_text(info: dict, unit: str) -> str:
    """The mesh facts a reader of the report needs, in words (units and axis say whether they were inferred)."""
    parts = []
    if "format" in info or "triangles" in info:
        parts.append(" ".join(str(x) for x in (info.get("format", ""), f"{info['triangles']:,} triangles"
                                               if "triangles" in info else "") if x))
    if "watertight" in info:
        parts.append(("watertight" if info["watertight"] else "not watertight")
                     + (", repaired" if info.get("repaired") else ""))
    if "units_assumed" in info:
        parts.append(f"units {info['units_assumed']}"
                     + (" (inferred from its size)" if info.get("units_inferred") else " (given)"))
    if "axis" in info:
        parts.append(f"long axis {info['axis']}" + (f", nose at the {info['nose']} end" if "nose" in info else ""))
    if isinstance(info.get("volume"), (int, float)):
        parts.append(f"solid volume {info['volume'] / units.LENGTH[unit] ** 3:,.0f} {unit}³")
    known = {"format", "triangles", "watertight", "repaired", "units_assumed", "units_inferred", "axis", "nose",
             "volume", "axis_vector"}
    parts += [f"{k} {v}" for k, v in info.items() if k not in known and isinstance(v, (str, int, float, bool))]
    return ", ".join(parts)


def _densities(rocket) -> dict[str, float]:
    """Material (or "unnamed") → density, for the parts whose mass is computed from their volume."""
    out: dict[str, float] = {}
    structures = [s.structure for s in rocket.body] + [f.structure for f in rocket.fins]
    structures += [g.structure for g in rocket.lugs]
    for st in structures:
        if st.mass is None and st.density:
            out.setdefault(st.material or "unnamed material", st.density)
    return out


def components_page(pages: Pages, a: Analysis) -> None:
    r = a.rocket
    u, mu = r.length_unit, r.mass_unit
    pages.new_page("Components")
    how = _structures(r)
    total = a.launch.mass
    rows = []
    for c in a.to_dict()["components"]:
        share = f"{100 * c['mass'] / total:.1f} %" if total > 0 and c["mass"] > 0 else ""
        rows.append([c["name"], c["kind"], how.get(c["name"], ""), mass_text(c["mass"], mu) if c["mass"] else "—",
                     share, length_text(c["cg"], u), f"{c['cn_alpha']:.2f}" if c["cn_alpha"] else "—",
                     length_text(c["cp"], u) if c["cn_alpha"] else "—"])
    rows.append(["whole rocket at launch", "", "", mass_text(total, mu), "100 %" if total > 0 else "",
                 length_text(a.launch.cg, u), f"{a.aero.cn_alpha:.2f}", length_text(a.aero.cp, u)])
    w = pages.text_width
    cols = [Column("component", w * 0.21), Column("kind", w * 0.10), Column("mass from", w * 0.23),
            Column("mass", w * 0.09, "right"), Column("share", w * 0.07, "right"), Column("CG", w * 0.11, "right"),
            Column("CNα /rad", w * 0.08, "right"), Column("CP", w * 0.11, "right")]
    pages.table(cols, rows, size=7.5, bold_rows={len(rows) - 1})
    pages.text("Positions from the nose tip. CNα per radian on the reference area π d²/4; parts with no CNα "
               "(masses, lugs, cylinders at small α) carry no normal force in Barrowman's method.", size=7,
               color=GREY, after=2.0)

    parts = breakdown(a.parts)
    if parts:
        pages.heading("Mass breakdown at launch")
        _mass_bars(pages.axes(8.0 + 4.6 * len(parts), left=pages.left + 48, width=pages.text_width - 68), parts,
                   total, mu)
        pages.y += 4.0
    if r.motor is None:
        pages.heading("Through the burn")
        pages.text("No motor in the design: the mass and the CG do not change in flight.", size=8.5)
        return
    # The heading, three panels (27 mm each, down to 20 mm to stay on this page) and their note together.
    fixed = 3 * 5.5 + 30.0
    panel = float(np.clip((pages.bottom - pages.y - fixed) / 3.0, 20.0, 27.0))
    pages.ensure(3 * panel + fixed)
    if pages.y + 3 * 27.0 + fixed <= pages.bottom:
        panel = 27.0
    pages.heading("Through the burn")
    axes = []
    for _ in range(3):
        pages.y += 5.5                                  # room for each panel's title
        axes.append(pages.axes(panel, left=pages.left + 14, width=pages.text_width - 28,
                               **({"sharex": axes[0]} if axes else {})))
    burn_plot(axes, a)
    pages.y += 9.0
    pages.text("The CP is held at its Barrowman value through the burn (it changes little with Mach below 0.8); "
               "the propellant burns in proportion to the impulse delivered, the motor's CG fixed at its mid-length.",
               size=7, color=GREY)


def burn_history(a: Analysis, samples: int = 121):
    """(t, thrust, mass, CG, margin) through the burn; with a measured --cg the curve is shifted to it."""
    from .. import mass as mass_mod
    r = a.rocket
    motor = r.motor.motor
    t = np.linspace(0.0, motor.burn_time, samples)
    parts = mass_mod.structure_parts(r)
    props = [mass_mod.at_time(r, float(ti), parts) for ti in t]
    launch = mass_mod.at_time(r, None, parts)
    shift = a.launch.cg - launch.cg                 # zero unless --cg replaced the computed CG
    cg = np.array([p.cg for p in props]) + shift
    margin = (a.aero.cp - cg) / r.reference_diameter
    return t, motor.thrust_at(t), np.array([p.mass for p in props]), cg, margin


def burn_plot(axes, a: Analysis) -> None:
    r = a.rocket
    u, mu = r.length_unit, r.mass_unit
    t, thrust, mass, cg, margin = burn_history(a)
    thrust_ax, cg_ax, margin_ax = axes
    thrust_ax.fill_between(t, thrust, color="#cfd8dc", lw=0)
    thrust_ax.plot(t, thrust, color="#455a64", lw=1.0)
    thrust_ax.set_ylabel("thrust, N")
    mass_ax = thrust_ax.twinx()
    mass_ax.plot(t, units.to(mass, mu, "mass"), color="#6a1b9a", lw=1.0)
    mass_ax.set_ylabel(f"mass, {mu}", color="#6a1b9a")
    mass_ax.tick_params(axis="y", labelsize=7, colors="#6a1b9a")
    thrust_ax.set_title(f"{r.motor.motor.manufacturer} {r.motor.motor.designation}: thrust (grey) and "
                        f"rocket mass (purple)", loc="left")

    cg_ax.plot(t, units.to(cg, u), color="black")
    cg_ax.axhline(units.to(a.aero.cp, u), color=drawing.CP_COLOR, lw=0.8, ls="--")
    cg_ax.set_ylabel(f"CG, {u}")
    cg_ax.set_title(f"CG from the nose tip (CP at {length_text(a.aero.cp, u)}, dashed)", loc="left")
    lo, hi = min(cg.min(), a.aero.cp), max(cg.max(), a.aero.cp)
    pad = 0.12 * (hi - lo) if hi > lo else 0.01
    cg_ax.set_ylim(units.to(lo - pad, u), units.to(hi + pad, u))

    th = a.thresholds
    margin_ax.plot(t, margin, color=drawing.CP_COLOR)
    margin_ax.axhspan(min(margin.min(), th.unstable) - 1, th.unstable, color="#ffcdd2", lw=0)
    margin_ax.axhspan(th.unstable, th.stable, color="#fff3c4", lw=0)
    margin_ax.axhspan(th.overstable, max(margin.max(), th.overstable) + 1, color="#d6e4f5", lw=0)
    lo, hi = min(margin.min(), th.stable), max(margin.max(), th.stable)
    margin_ax.set_ylim(lo - 0.25 * max(hi - lo, 0.5), hi + 0.25 * max(hi - lo, 0.5))
    margin_ax.set_ylabel("margin, cal")
    margin_ax.set_xlabel("time after ignition, s")
    margin_ax.set_title(f"Static margin: {margin[0]:.2f} cal at launch, {margin[-1]:.2f} cal at burnout "
                        f"(bands: unstable, marginal, overstable)", loc="left")
    for ax in axes:
        ax.grid(True, lw=0.3, color="#cfd8dc")
        ax.set_xlim(t[0], t[-1])
        ax.tick_params(labelsize=7)
    for ax in axes[:-1]:
        ax.tick_params(labelbottom=False)


def breakdown(parts, largest: int = MAX_BARS):
    """The heaviest parts, heaviest first; beyond ``largest`` the rest summed into one "other parts" bar."""
    from ..mass import Part
    parts = sorted((p for p in parts if p.mass > 0), key=lambda p: p.mass, reverse=True)
    if len(parts) <= largest:
        return parts
    rest = parts[largest - 1:]
    other = Part(f"{len(rest)} other parts", "other", sum(p.mass for p in rest), 0.0, 0.0)
    return parts[:largest - 1] + [other]



def _mass_bars(ax, parts, total: float, mu: str) -> None:
    colors = {"nose": "#90a4ae", "body": "#b0bec5", "transition": "#90a4ae", "fins": "#81c784",
              "mass": "#ffb74d", "motor": "#e57373", "lug": "#ce93d8", "other": "#e0e0e0"}
    y = np.arange(len(parts))
    values = [units.to(p.mass, mu, "mass") for p in parts]
    ax.barh(y, values, color=[colors.get(p.kind, "#b0bec5") for p in parts], height=0.7)
    # Tick labels shortened to fit the margin; the table above gives every name in full.
    ax.set_yticks(y, [p.name if len(p.name) <= 30 else p.name[:29] + "…" for p in parts], fontsize=7)
    ax.invert_yaxis()
    top = max(values)
    for yi, v, p in zip(y, values, parts):
        ax.text(v + 0.01 * top, yi, f"{mass_text(p.mass, mu)} ({100 * p.mass / total:.1f} %)", va="center",
                fontsize=7)
    ax.set_xlim(0, top * 1.32)
    ax.set_xlabel(f"mass, {mu}")
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)
    ax.tick_params(labelsize=7)


# ---------------------------------------------------------------- page 3: angle of attack

PIVOTS = 200                          # pivot stations from the nose tip to the tail
DISPLACEMENTS = (15.0, 90.0)          # deg: the memo's readings, "about 15°" (low-α CP) and "almost 90°" (high-α)
EXTRA_READING = 5.0                   # deg: one more reading for the table, close to Barrowman's limit


def experiment(a: Analysis):
    """The emulated pivot experiment (pivot.run) on the analysed rocket, marked with the analysis's own CG
    (which may be a measured --cg) and at its Mach number."""
    from dataclasses import replace

    from .. import pivot
    exp = pivot.run(a.rocket, pivots=PIVOTS, displacements=DISPLACEMENTS, mach=a.mach)
    return replace(exp, cg=a.launch.cg)


def alpha_page(pages: Pages, a: Analysis):
    """The page of CP against α and the pivot experiment; returns the experiment (None when unavailable)."""
    r = a.rocket
    u = r.length_unit
    d = r.reference_diameter
    pages.new_page("Angle of attack")
    try:
        from .. import pivot
        from . import pivot_plots
        exp = experiment(a)
    except (ImportError, AttributeError) as exc:   # a version without the angle-of-attack modules
        pages.text(f"The angle-of-attack analysis and the pivot experiment are not available in this version "
                   f"of windtunnel ({exc}), so this page is left without them rather than estimated.", size=8.5)
        return None
    pages.text("CP against angle of attack α from 0° to 90° (body: Jorgensen's potential and crossflow terms; fins: "
               "Barrowman's slope saturating to a flat plate's normal force), and the memo's wind-tunnel pivot "
               "experiment (fig. 9-16) emulated on that model.", size=8, after=2.0)
    left, width = pages.left + 14, pages.text_width - 16
    # The plots take what the tables below leave of the page (A4 and Letter alike), within limits.
    row = Pages.line_height(8) + 1.2
    tables = 2 * 11.0 + (len(exp.readings) + 4) * row + sum(2 if len(g.behaviour) > 80 else 1
                                                            for g in exp.ranges) * row + row + 22.0
    budget = float(np.clip(pages.bottom - pages.y - tables - 30.0, 75.0, 120.0))
    pages.y += 4.0                                       # the plot's title
    pivot_plots.draw_cp_vs_alpha(pages.axes(0.55 * budget, left=left, width=width), exp)
    pages.y += 16.0                                      # its x label, then the map's title
    pages.ensure(0.45 * budget + 10.0)
    ax_map = pages.axes(0.45 * budget - 14.0, left=left, width=width)
    pages.y += 1.0
    ax_outline = pages.axes(13.0, left=left, width=width, sharex=ax_map)
    pivot_plots.draw_pivot_map(ax_map, ax_outline, exp)
    pages.y += 9.0

    pages.heading("The memo's pivot readings, emulated")
    readings = [pivot.emulate(exp.sweep, math.radians(EXTRA_READING))] + list(exp.readings)
    rows = [["Barrowman CP (α → 0)", length_text(a.aero.cp, u), caliber_text((a.aero.cp - a.launch.cg) / d),
             caliber_text((a.aero.cp - a.burnout.cg) / d)]]
    for reading in readings:
        deg = round(math.degrees(reading.displacement), 6)
        label = f"pivot reading at {deg:g}°" + (" (memo: low-α CP)" if deg == DISPLACEMENTS[0] else
                                                 " (memo: high-α CP)" if deg == DISPLACEMENTS[-1] else "")
        rows.append([label, length_text(reading.cp, u), caliber_text((reading.cp - a.launch.cg) / d),
                     caliber_text((reading.cp - a.burnout.cg) / d)])
    rows.append(["centre of lateral area", length_text(a.lateral.centroid, u),
                 caliber_text((a.lateral.centroid - a.launch.cg) / d),
                 caliber_text((a.lateral.centroid - a.burnout.cg) / d)])
    w = pages.text_width
    pages.table([Column("", w * 0.46), Column("from the nose tip", w * 0.18, "right"),
                 Column("margin at launch", w * 0.18, "right"), Column("at burnout", w * 0.18, "right")],
                rows, size=8)
    pages.text("A reading is the pivot at which the model displaced by that angle no longer returns: the CP at that "
               "angle. Margins are (CP − CG) / d: negative puts the CP ahead of the CG at that angle.", size=7,
               color=GREY, after=1.5)

    pages.heading("Pivot positions and what the model does")
    rows = [[f"{length_text(g.start, u)} – {length_text(g.stop, u)}", g.behaviour] for g in exp.ranges]
    pages.table([Column("pivot from the nose tip", w * 0.30), Column("released from a displacement", w * 0.70)],
                rows, size=8)
    m = exp.model
    c = m.coefficients
    grid = np.degrees(exp.sweep.alpha)
    pages.text(f"Model coefficients: body crossflow C_dc = {c.cdc:g} with η = {m.eta:.2f}; fin C_N90 = "
               f"{c.fin_cn90:g} on the fins' side shadow at a roll of {math.degrees(m.roll):.0f}°. α grid "
               f"{grid[0]:g}°–{grid[-1]:g}° in {grid[1] - grid[0]:g}° steps; {len(exp.sweep.pivots)} pivots.",
               size=7, color=GREY)
    return exp


# ---------------------------------------------------------------- page 4: method and assumptions

FORMULAS = [
    ("Mass and CG",
     "Each part's mass is its density times its exact volume (shells: outer minus inner solid of revolution; "
     "fins: flat plates); measured masses and CGs replace computed ones. CG = Σ mᵢxᵢ / Σ mᵢ. The propellant "
     "burns in proportion to the impulse delivered (RASP .eng convention), the motor's CG at its mid-length."),
    ("Body lift at small α",
     "Any body of revolution: CNα = 2 (A₁ − A₀) / A_ref, acting at X = (l·A₁ − V) / (A₁ − A₀) from its fore end "
     "(Barrowman 1967, eqs. 3-64 and 3-67); a cylinder adds nothing, a boattail has negative CNα."),
    ("Fin lift and the whole rocket's CP",
     "One fin: CNα₁ = 2π s²/A_ref / (1 + √(1 + (β s² / (A cos Γc))²)), β = √(1 − M²) (Diederich's form as in "
     "Barrowman 1967 eq. 3-5 and the OpenRocket technical documentation eq. 3.47). N ≥ 3 evenly spaced fins: "
     "N/2 single fins; 1 or 2 fins: the worst roll angle. Fin–body interference K = 1 + r/(s + r) "
     "(Barrowman 1967 eq. 3-101); fin–fin factors for 5–8 fins (MIL-HDBK-762, via OpenRocket). "
     "Fin CP at the quarter chord of the mean aerodynamic chord (Barrowman 1967 eq. 3-33). Whole rocket: "
     "CNα = Σ CNαᵢ and X_cp = Σ CNαᵢ Xᵢ / Σ CNαᵢ (Barrowman 1967 eqs. 3-106, 3-107)."),
    ("Centre of lateral area",
     "The centroid of the side outline (the memo's cardboard cutout, NASA TM X-52396), the body and the "
     "projected fins united; with fins in roll the roll angle giving the furthest-forward centroid is used."),
    ("Static margin and verdict",
     "Margin = (X_cp − X_cg) / d in calibers and (X_cp − X_cg) / L in % of length (Barrowman; the memo: the "
     "CP must lie behind the CG). The smaller of the launch and burnout margins governs the verdict. "
     "Memo rule (fig. 9-17): CG at least one caliber ahead of the centre of lateral area."),
]

NOT_COVERED = [
    "Transonic and supersonic flight: Barrowman's method is subsonic; above Mach 0.8 the fin CP moves.",
    "Dynamic stability: pitch damping, oscillation frequency, roll coupling and roll resonance.",
    "Canted fins, spin, asymmetric parts and pods; launch lugs and rail buttons add mass and drag, no lift.",
    "Structural strength, fin flutter and the motor's retention; multi-stage and clustered motors.",
    "Build tolerances: balance the finished rocket with its motor (memo fig. 9-15) and give the measured "
    "balance point with --cg.",
]


def method_page(pages: Pages, a: Analysis, context: Context, exp=None) -> None:
    r = a.rocket
    u = r.length_unit
    pages.new_page("Method and assumptions")
    pages.heading("Formulas and their sources")
    for title, body in FORMULAS:
        pages.text(title, size=8.5, weight="bold", after=0.2)
        pages.text(body, size=8, indent=4.0, after=0.8)
    if exp is not None:
        pages.text("Angle of attack to 90° and the pivot experiment", size=8.5, weight="bold", after=0.2)
        sources = {}
        for term in exp.model.terms:
            sources.setdefault(term.term, term.source)
        labels = {"potential": "body, potential term", "crossflow": "body, crossflow term", "fin": "fins"}
        for key, source in sources.items():
            pages.text(f"{labels.get(key, key)}: {source}.", size=8, indent=4.0, after=0.4)
        pages.text("Moment about a pivot at x_p: M = q·A_ref·CN(α)·(X_cp(α) − x_p), restoring when positive (the "
                   "memo's fig. 9-16 experiment); a reading is the pivot where the moment at the displacement "
                   "changes sign.", size=8, indent=4.0, after=1.2)
    for line in a.extras.get("method_lines", []):
        pages.text(str(line), size=8, indent=4.0, after=1.2)

    pages.heading("Conditions")
    beta = math.sqrt(max(1 - a.mach**2, 0.0))
    t = a.thresholds
    conditions = [f"Mach {a.mach:g} (β = {beta:.3f}); the CP is the low-angle-of-attack (α → 0) Barrowman CP.",
                  f"Reference diameter d = {length_text(r.reference_diameter, u)} (the largest body diameter), "
                  f"reference area {_area_text(r.reference_area, u)}; length L = {length_text(r.length, u)}.",
                  f"Centre of lateral area at a roll of {math.degrees(a.lateral.roll_angle):.1f}° (of the first fin "
                  f"from the view's vertical), area {_area_text(a.lateral.area, u)}.",
                  f"Verdict bands: unstable below {t.unstable:g} cal, marginal below {t.stable:g} cal, overstable "
                  f"above {t.overstable:g} cal."]
    if exp is not None:
        grid = np.degrees(exp.sweep.alpha)
        c = exp.model.coefficients
        conditions.append(f"Angle of attack: α grid {grid[0]:g}°–{grid[-1]:g}° in {grid[1] - grid[0]:g}° steps, "
                          f"{len(exp.sweep.pivots)} pivots from nose to tail, readings at "
                          + ", ".join(f"{math.degrees(x.displacement):g}°" for x in exp.readings)
                          + f"; C_dc = {c.cdc:g}, η = {exp.model.eta:.2f}, fin C_N90 = {c.fin_cn90:g}.")
    else:
        conditions.append("Angle of attack: not analysed in this version (the CP is the small-α value only).")
    conditions += [str(x) for x in a.extras.get("conditions", [])]
    pages.bullets(conditions)

    pages.heading("Inputs and what was inferred")
    inputs = [f"Units as written in the input: lengths in {r.length_unit}, masses in {r.mass_unit} "
              "(everything is computed in SI and shown in these units)."]
    if len(context.sources) > 1:
        inputs.append("Input files: " + ", ".join(str(p) for p in context.sources) + ".")
    densities = _densities(r)
    if densities:
        inputs.append("Densities used (each part's material is on the Components page): "
                      + ", ".join(f"{name} {rho:g} kg/m³" for name, rho in densities.items()) + ".")
    measured = [n for n, how in _structures(r).items() if how.startswith(("measured", "given"))]
    if measured:
        inputs.append("Masses given rather than computed: " + ", ".join(measured) + ".")
    if r.motor is not None:
        m = r.motor.motor
        src = f" from {Path(m.source).name}" if m.source else ""
        inputs.append(f"Motor {m.designation}{src}: total {mass_text(m.total_mass, r.mass_unit)}, propellant "
                      f"{mass_text(m.propellant_mass, r.mass_unit)}, Ø{length_text(m.diameter, u)} × "
                      f"{length_text(m.length, u)}.")
    if r.mesh is not None:
        info = getattr(r.mesh, "info", None)
        if isinstance(info, dict) and info:
            inputs.append("Mesh: " + mesh_text(info, u) + ".")
        inputs.append("Geometry recognised from the mesh: body profile from cross-sections, fins from "
                      "protrusions; the side view is the mesh's own outline.")
    if context.command:
        inputs.append(f"Made with: {context.command}")
    pages.bullets(inputs)

    pages.heading("Warnings")
    if a.warnings:
        pages.bullets(a.warnings)
    else:
        pages.text("None.", size=8)
    pages.heading("What this analysis does not cover")
    flight = ("Wind, weathercocking and the flight beyond the launch rail (see windtunnel fly)."
              if a.extras.get("rail_exit") else
              "Wind, weathercocking and the speed at the end of the launch rail (see windtunnel fly).")
    pages.bullets(NOT_COVERED[:3] + [flight] + NOT_COVERED[3:])
