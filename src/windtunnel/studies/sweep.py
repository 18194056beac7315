"""A chunk of sweep variants → table rows: a pure, top-level function the Dask workers import by name.

The design file's text travels with the chunk and is parsed once per chunk; each variant is that data with
its fields replaced, built by the design reader (``inputs.design.from_dict``) as the user's own file would be.
"""
from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

from .assess import Conditions


@dataclass(frozen=True)
class SweepOptions(Conditions):
    fly: bool = False   # also fly each variant, as `windtunnel fly` flies it (the rigid body)


def run_chunk(text: str, file: str, paths: tuple[str, ...], variants: list[tuple[int, tuple]],
              options: SweepOptions) -> list[dict]:
    """Rows ``{"variant": i, **results}`` (or ``error``) for ``variants`` [(i, values in ``paths`` order)]."""
    from . import vary

    data = tomllib.loads(text)
    steps = [vary.parse_path(p) for p in paths]
    return [{"variant": i, **variant_row(vary.apply(data, steps, values), file, options)} for i, values in variants]


def variant_row(data: dict, file: str, options: SweepOptions) -> dict:
    """The analysis (and with ``options.fly`` the flight) of one variant's design data; a failure is its row's
    ``error`` (the flight's own failure, or fly's refusal of the variant, leaves the analysis columns in place)."""
    from ..inputs import design
    from .assess import assess, with_own_launch, with_upper_stages
    from .rows import analysis_row, failure, flight_row

    base = Path(file).parent
    stages = data.get("stage")
    try:
        launch = design.launch_table(data, file)
        options = with_own_launch(options, launch)   # the variant's own [launch] rail and site
        rocket = design.from_dict(data, file, base=base)
        result = with_upper_stages(assess(rocket, options), len(stages) if isinstance(stages, list) else 1,
                                   lambda k: design.from_dict(data, file, base=base, stage=k), options)
    except Exception as exc:   # noqa: BLE001 — the sweep goes on; rows.failure marks our own bugs as such
        return {"error": failure(exc)}
    row = analysis_row(result)
    if options.fly:
        from ..errors import InputError
        from ..flight.trajectory import Launch, fly
        from ..refusals import no_flight
        refused = no_flight(rocket)   # what `windtunnel fly` refuses (a mass or a part missing) is not flown
        if refused:
            return {**row, "error": InputError(file, *refused).line()}
        try:   # as `fly` flies the variant's file: in its [launch] conditions (wind, rail), --rail over them
            conditions = {**launch, "rail_length": options.rail_length}
            row.update(flight_row(fly(rocket, Launch.from_conditions(conditions), method="rigid")))
        except Exception as exc:   # noqa: BLE001
            row["error"] = failure(exc)
    return row
