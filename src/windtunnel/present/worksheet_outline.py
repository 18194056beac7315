"""The worksheet's cutout: the rocket's side outline at exactly 1:1, tiled over pages when it is too big.

Drawn in millimetres on the page through one fixed transform (mm → inches → points; no axes, no
autoscaling, no snapping or path simplification), so the PDF's vector coordinates are the print's:
1 mm of the rocket is 72/25.4 pt on the page. Printed at 100 % ("actual size"), the 10 cm check bar
measures 10 cm. Neighbouring sheets share an ``OVERLAP`` strip with alignment marks in it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .report_layout import GREY, INK, Pages

OUTLINE_FILL = "#fff3c4"    # a colour nothing else on the page has: a test finds the outline's path by it
CHECK_FILL = "#202020"
OVERLAP = 20.0              # mm that neighbouring sheets share
CHECK_BAR = 100.0           # mm
TIP_LABEL_WIDTH = 14.0      # mm: "nose tip" or "fore end" at 7 pt, with room
TIP_LABEL_GAP = 1.0         # mm between the outline and the label above it
RULER = 14.0                # mm below the drawing for the scale from the nose tip
FOOT = 22.0                 # mm at the foot of a sheet for the check bar and its words
ROLL_SIZE = 9.0             # pt: the line saying the fin roll the outline is drawn at
CHECK_WORDS = ('Scale 1:1. 10 cm check bar: measure it. Not exactly 10 cm? Print again at 100 % ("actual size", '
               'not "fit to page").')
HEADER_WORDS = 20.5         # mm from the top margin to the end of the sheet's title and two lines of words


@dataclass(frozen=True)
class Tile:
    """One sheet's window onto the outline, in mm of the rocket (x aft of the nose tip, z up)."""
    x0: float
    x1: float
    z0: float
    z1: float
    column: int
    row: int


def _spans(lo: float, hi: float, room: float) -> list[tuple[float, float]]:
    """Windows of at most ``room`` covering [lo, hi], neighbours overlapping by ``OVERLAP``."""
    if hi - lo <= room:
        return [(lo, hi)]
    step = room - OVERLAP
    n = math.ceil((hi - lo - OVERLAP) / step)
    return [(lo + i * step, min(lo + i * step + room, hi)) for i in range(n)]


def tiles(bounds: tuple[float, float, float, float], width: float, height: float) -> list[Tile]:
    """Sheets for an outline with ``bounds`` (x0, z0, x1, z1 in mm) on a drawing area width × height mm."""
    x0, z0, x1, z1 = bounds
    columns = _spans(x0, x1, width)
    rows = _spans(z0, z1, height)[::-1]          # the top of the rocket on the first row
    return [Tile(a, b, c, d, i, j) for j, (c, d) in enumerate(rows) for i, (a, b) in enumerate(columns)]


def _mm(fig):
    """The transform from mm on the page (from its lower-left corner) to display coordinates."""
    from matplotlib.transforms import Affine2D
    return Affine2D().scale(1 / 25.4) + fig.dpi_scale_trans


def _path(polygon):
    from matplotlib.path import Path
    rings = [np.asarray(polygon.exterior.coords)] + [np.asarray(r.coords) for r in polygon.interiors]
    vertices = np.concatenate(rings)
    codes = np.concatenate([[Path.MOVETO] + [Path.LINETO] * (len(r) - 2) + [Path.CLOSEPOLY] for r in rings])
    return Path(vertices, codes)


def _top_near_tip(shape, width: float = TIP_LABEL_WIDTH) -> float:
    """The outline's height (mm above the centre line) over the first ``width`` mm aft of the nose tip, where the
    tip's label stands."""
    from shapely.geometry import box
    near = shape.intersection(box(0.0, 0.0, width, max(shape.bounds[3], 0.0) + 1.0))
    return 0.0 if near.is_empty else max(near.bounds[3], 0.0)


def outline_pages(pages: Pages, outline_m, length_m: float, unit_note: str, roll_words: str = "",
                  unit: str = "mm", tip: str = "nose tip") -> int:
    """Add the cutout sheets to ``pages`` (landscape); ``outline_m`` is the shapely side outline in metres,
    ``roll_words`` the fin roll it is drawn at, said on every sheet before the tracing, and its scale from the nose
    tip in ``unit`` (the worksheet's: mm, cm, in or ft); ``tip`` labels x = 0 (a part alone's "fore end"). Returns
    the number of sheets."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import PathPatch, Rectangle
    from shapely import affinity
    from shapely.geometry import box

    shape = affinity.scale(outline_m, 1000.0, 1000.0, origin=(0, 0))     # mm
    x0, z0, x1, z1 = shape.bounds
    x1 = max(x1, length_m * 1000.0)
    header = 27.0                                                     # header line and the sheet's words
    if roll_words:   # below the sheet's words: more room only if the three lines do not fit in the usual
        lines = len(pages.wrap(roll_words, pages.right - pages.left, ROLL_SIZE))
        header = max(header, HEADER_WORDS + lines * pages.line_height(ROLL_SIZE) + 0.5)
    area_w = pages.right - pages.left
    area_h = pages.bottom - FOOT - RULER - (pages.margin + header)
    sheets = [t for t in tiles((min(x0, 0.0), z0, x1, z1), area_w, area_h)     # none with nothing to cut
              if shape.intersection(box(t.x0, t.z0, t.x1, t.z1)).area > 1.0]
    nrow = max(t.row for t in sheets) + 1
    for n, t in enumerate(sheets, 1):
        where = f"sheet {n} of {len(sheets)}" + (f" (row {t.row + 1}, column {t.column + 1})" if nrow > 1 else "")
        pages.new_page(f"(a) The cutout at 1:1, {where}")
        fig = pages.fig
        mm = _mm(fig)
        if len(sheets) == 1:
            words = ("Print at 100 % (\"actual size\"). Glue on thin cardboard, cut along the outline, and keep "
                     "the dashed centre line: the pivot test and the balance exercise measure along it.")
        else:
            words = (f"The outline is larger than a page: {len(sheets)} sheets. Trim each sheet along its dashed "
                     "edge line, lay it over its neighbour so the ⊕ marks sit on each other, glue, then glue "
                     "the whole on thin cardboard and cut along the outline.")
        pages.text(words, size=9, after=0.5)
        if roll_words:
            pages.text(roll_words, size=ROLL_SIZE, weight="bold", after=0.5)
        # Page coordinates (mm from the lower-left corner) of the rocket's (x, z) on this sheet.
        top = pages.height - (pages.margin + header)
        ox = pages.left - t.x0
        oz = top - t.z1

        def at(x, z):
            return x + ox, z + oz

        window = box(t.x0, t.z0, t.x1, t.z1)
        piece = shape.intersection(window)
        for poly in getattr(piece, "geoms", [piece]):
            if poly.is_empty or poly.geom_type != "Polygon":
                continue
            moved = affinity.translate(poly, ox, oz)
            fig.add_artist(PathPatch(_path(moved), transform=mm, fc=OUTLINE_FILL, ec=INK, lw=0.8, snap=False))
        # the centre line, the nose tip and the axial scale
        cx0, cx1 = max(t.x0, 0.0), min(t.x1, x1)
        if t.z0 <= 0.0 <= t.z1:
            fig.add_artist(Line2D([cx0 + ox, cx1 + ox], [oz, oz], transform=mm, color=GREY, lw=0.5,
                                  ls=(0, (4, 3)), snap=False))
        if t.x0 <= 0.0 < t.x1 and t.z0 <= 0.0 <= t.z1:   # above the outline: at 3 mm up a pointed nose crossed it
            fig.text(*at(1.0, TIP_LABEL_GAP + _top_near_tip(shape)), tip, transform=mm, fontsize=7, color=GREY)
        # trim lines on the edges this sheet is glued under its neighbours with, and the alignment marks
        for edge in ([t.x0] if t.column > 0 else []):
            fig.add_artist(Line2D([edge + ox] * 2, [t.z0 + oz, t.z1 + oz], transform=mm, color=INK, lw=0.6,
                                  ls=(0, (2, 2)), snap=False))
        for edge in ([t.z1] if t.row > 0 else []):
            fig.add_artist(Line2D([t.x0 + ox, t.x1 + ox], [edge + oz] * 2, transform=mm, color=INK, lw=0.6,
                                  ls=(0, (2, 2)), snap=False))
        for mx, mz in _marks(t, sheets):
            px, pz = at(mx, mz)
            fig.add_artist(Line2D([px - 4, px + 4], [pz, pz], transform=mm, color=INK, lw=0.5, snap=False))
            fig.add_artist(Line2D([px, px], [pz - 4, pz + 4], transform=mm, color=INK, lw=0.5, snap=False))
            theta = np.linspace(0, 2 * math.pi, 41)
            fig.add_artist(Line2D(px + 2.5 * np.cos(theta), pz + 2.5 * np.sin(theta), transform=mm, color=INK,
                                  lw=0.5, snap=False))
        if t.row == nrow - 1:
            _ruler(fig, mm, t, ox, oz + t.z0 - 4.0, unit_note, unit)
        # the check bar
        bx, by = pages.left, pages.margin + 12.0
        fig.add_artist(Rectangle((bx, by), CHECK_BAR, 3.0, transform=mm, fc=CHECK_FILL, ec="none", snap=False))
        for cm in range(11):
            fig.add_artist(Line2D([bx + 10 * cm] * 2, [by + 3.0, by + 5.0], transform=mm, color=INK, lw=0.5,
                                  snap=False))
        # wrapped inside the margin: on one line it ran to 3.5 mm of a Letter sheet's edge, past what printers print
        words = Pages.wrap(CHECK_WORDS, pages.right - (bx + CHECK_BAR + 4), 8)
        for i, line in enumerate(words):
            fig.text(bx + CHECK_BAR + 4, by + 0.4 + (len(words) - 1 - i) * Pages.line_height(8), line, transform=mm,
                     fontsize=8, color=INK)
    return len(sheets)


def _marks(t: Tile, sheets: list[Tile]) -> list[tuple[float, float]]:
    """Alignment marks in the strips this sheet shares with its neighbours (the same rocket point on both)."""
    out = []
    for other in sheets:
        if other is t:
            continue
        if other.row == t.row and abs(other.column - t.column) == 1:
            x = max(t.x0, other.x0) + OVERLAP / 2
            out += [(x, t.z0 + 0.25 * (t.z1 - t.z0)), (x, t.z0 + 0.75 * (t.z1 - t.z0))]
        if other.column == t.column and abs(other.row - t.row) == 1:
            z = min(t.z1, other.z1) - OVERLAP / 2
            out += [(t.x0 + 0.25 * (t.x1 - t.x0), z), (t.x0 + 0.75 * (t.x1 - t.x0), z)]
    return out


# The scale under the cutout, by its unit: (mm between ticks, ticks to a numbered one, mm in one unit).
RULERS = {"mm": (10.0, 5, 1.0), "cm": (10.0, 5, 10.0), "in": (2.54, 10, 25.4), "ft": (25.4, 6, 304.8)}


def _ruler(fig, mm, t: Tile, ox: float, y: float, unit_note: str, unit: str = "mm") -> None:
    """A scale from the nose tip under the drawing in ``unit``: ticks every 10 mm, numbers every 50 (an inch
    scale: ticks every 0.1 in, numbers every inch; a foot scale: every inch, numbers every half foot)."""
    from matplotlib.lines import Line2D

    tick, every, per_unit = RULERS.get(unit, RULERS["mm"])
    start, stop = max(t.x0, 0.0), t.x1
    fig.add_artist(Line2D([start + ox, stop + ox], [y, y], transform=mm, color=INK, lw=0.5, snap=False))
    for n in range(math.ceil(start / tick - 1e-9), math.floor(stop / tick + 1e-9) + 1):
        x, long = n * tick, n % every == 0
        fig.add_artist(Line2D([x + ox] * 2, [y, y - (3.0 if long else 1.5)], transform=mm, color=INK, lw=0.5,
                              snap=False))
        if long:
            fig.text(x + ox, y - 6.5, f"{x / per_unit:g}", transform=mm, fontsize=6.5, ha="center", color=INK)
    fig.text(start + ox, y - 10.5, f"{unit} from the nose tip{unit_note}", transform=mm, fontsize=7, color=GREY)
