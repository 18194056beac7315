"""The report's pages for a multi-stage design: the stability of each flight configuration (the full stack,
then each upper stage after separation), one page per upper stage with its verdict, side view and states."""
from __future__ import annotations

from ..analysis import without_unassessed
from .report_layout import Column, Pages
from .report_summary import SIDE_VIEW_MAX, _banner, _states, side_view_block
from .report_text import caliber_text, length_text, mass_text


def configuration_pages(pages: Pages, configs) -> None:
    """``configs``: [(label, Analysis)], the full stack first (its own pages come before these)."""
    if len(configs) < 2:
        return
    for i, (label, a) in enumerate(configs[1:], start=2):
        pages.new_page(f"Flight configuration {i}: {label}")
        if i == 2:
            _table(pages, configs)
        pages.text(a.rocket.name, size=10, weight="bold", after=1.0)
        pages.text("Its \"launch\" is the ignition of its own motor after separation; the states below are "
                   "static (no flight of this configuration from a rail).", size=8, after=1.5)
        _banner(pages, a)
        side_view_block(pages, a, SIDE_VIEW_MAX)
        _states(pages, a)


def _table(pages: Pages, configs) -> None:
    pages.heading("Every flight configuration")
    # (within the margins of A4 and Letter: 176 mm)
    cols = [Column("configuration", 46), Column("motor", 15), Column("mass", 19, "right"), Column("CG", 20, "right"),
            Column("CP", 20, "right"), Column("launch", 17, "right"), Column("burnout", 19, "right"),
            Column("verdict", 20, "right")]
    rows = []
    for n, (label, a) in enumerate(configs, start=1):
        r = a.rocket
        # an incomplete configuration's numbers as analyze --json's: "—" where it has null
        v = without_unassessed({"launch_mass": a.launch.mass, "launch_cg": a.launch.cg, "cp": a.aero.cp,
                                "launch_margin_cal": a.launch_margin.calibers,
                                "burnout_margin_cal": a.burnout_margin.calibers}, r)
        rows.append([f"{n}. {label}", r.motor.motor.designation if r.motor else "—",
                     mass_text(v["launch_mass"], r.mass_unit),
                     length_text(v["launch_cg"], r.length_unit), length_text(v["cp"], r.length_unit),
                     caliber_text(v["launch_margin_cal"]), caliber_text(v["burnout_margin_cal"]), a.verdict])
    pages.table(cols, rows)
