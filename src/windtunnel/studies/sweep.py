"""A chunk of sweep variants → table rows: a pure, top-level function the Dask workers import by name.

The design file's text travels with the chunk and is parsed once per chunk; each variant is that data with
its fields replaced, built by the design reader (``inputs.design.from_dict``) as the user's own file would be
(one after another: the tables it shares with the variant read before taken as read, inputs/variant_reader.py).
"""
from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

from ..inputs import design, design_stages
from ..inputs.design.launch import launch_table
from ..plausibility.size import refuse_implausible
from .assess import Conditions, assess, staged_steps, vehicle_for, with_own_launch, with_upper_stages
from .rows import analysis_row, failure, flight_row
from .collector import paused

# Variants per task: a chunk's variants are worked together (their flights in lock-step, each step one numpy
# operation over all of them), cheaper per variant the more there are; at about 1 ms each, a second per task.
# Flown (--fly) each variant takes tens of ms: a chunk as small as the progress bar asks.
CHUNK, FLOWN_CHUNK = 1000, 250
# A staged design's flights stepped together at most (each holds its samples as it flies, ~160 kB: a chunk of 1,000
# together peaks 160 MB higher than 250 at a time, and takes 15 % less time)
STAGED_TOGETHER = 1000


@dataclass(frozen=True)
class SweepOptions(Conditions):
    fly: bool = False   # also fly each variant, as `windtunnel fly` flies it (the rigid body)


@paused
def run_chunk(text: str, file: str, paths: tuple[str, ...], variants: list[tuple[int, tuple]],
              options: SweepOptions) -> list[dict]:
    """Rows ``{"variant": i, **results}`` (or ``error``) for ``variants`` [(i, values in ``paths`` order)]."""
    from . import vary

    data = tomllib.loads(text)
    steps = [vary.parse_path(p) for p in paths]
    rows = chunk_rows([vary.apply(data, steps, values) for _, values in variants], file, options)
    return [{"variant": i, **row} for (i, _), row in zip(variants, rows)]


def chunk_rows(datas: list[dict], file: str, options: SweepOptions) -> list[dict]:
    """``variant_row`` of each design data in ``datas``: every variant's rocket built first (one after another:
    a variant that differs from the last read whole only in some fin, mass or lug tables has those read alone,
    inputs/variant_reader.py); what the chunk's variants can work out together as arrays (their fins' planform
    numbers and planforms, lateral areas, and the flights the checks need: model.keep_planform_numbers,
    flight/drag_chunk.py, aero/lateral_chunk.py, flight/lockstep.py; Barrowman's CP at rail exit, max Mach and
    max q, the CG at the last two, their envelopes: flight/max_mach.keep_ahead, envelope_chunk.py; a staged
    design's upper configurations and spent stages too, and its staged flights stepped together:
    flight/rigid_lockstep.py) kept where the per-variant code finds it; then each assessed as ``variant_row``
    assesses it alone."""
    from .. import envelope_chunk
    from ..aero import lateral_chunk
    from ..checks import FLIGHT_STEP
    from ..checks.wind import flies_the_day
    from ..flight import drag_chunk
    from ..flight.lockstep import fly_ahead
    from ..flight.max_mach import keep_ahead
    from ..flight.rail import launch_in
    from ..flight.rigid_lockstep import fly_together
    from ..model import keep_planform_numbers
    from ..plausibility.fins import tip_to_tip_readings

    read = _ChunkReader(file, options)
    built = [_build(data, file, options, with_vehicle=False, read=read, refuse=False) for data in datas]
    # the rockets, and a staged design's upper configurations and spent stages, which its assessment asks too
    rockets = [b.rocket for b in built] + [r for b in built if isinstance(b.stack, tuple) for r in _others(b.stack)]
    keep_planform_numbers([f for r in rockets if r is not None for f in r.fins])   # their extents
    # the fins' planforms and LE sweeps the drag build-up asks, and those of the readings of wide fins as spanned
    # tip to tip that the plausibility review asks
    readings = [r for rocket in rockets for r in tip_to_tip_readings(rocket)]
    keep_planform_numbers([f for r in readings for f in r.fins])
    drag_chunk.fill(rockets + readings)
    for b in built:   # (what refuse_implausible asks of the fins, their extents and planforms, worked out above)
        _add_vehicle(_refused(b, file))
    lateral_chunk.fill(rockets)   # every variant's lateral area, worked out together
    # a staged design's recovery flight is its staged flight (flown below), a windy or tilted day's the rigid
    # flight of that day (flown in its row, as analyze flies it): their memo climbs are not asked
    for rigid in (False, True):
        fly_ahead([(b.rocket, b.vehicle, launch_in(b.options.rail_length, b.vehicle)) for b in built
                   if b.vehicle is not None and (_stages(b.data) > 1 or flies_the_day(b.options.day)) == rigid],
                  FLIGHT_STEP, recovery=not rigid)
    keep_ahead([(b.rocket, b.options.rail_length, b.vehicle) for b in built if b.vehicle is not None])
    envelope_chunk.fill([(b.rocket, b.vehicle, b.options) for b in built if b.error is None])
    staged = [b for b in built if isinstance(b.stack, tuple) and b.vehicle is not None]   # as _row flies them
    for k in range(0, len(staged), STAGED_TOGETHER):
        group = staged[k:k + STAGED_TOGETHER]
        # (what only the rows' checks read: no report is written of them)
        for b, flown in zip(group, fly_together([staged_steps(b.stack, b.options, True) for b in group])):
            b.flown = flown
    rows = [_row(b, file) for b in built]
    # (a staged design's other configurations too, and the wide fins' readings)
    _let_go([owner for b in built for owner in (b.rocket, b.vehicle)] + rockets + readings)
    drag_chunk.let_go()
    return rows


def _let_go(owners) -> None:
    """Empty the ``kept`` results of a chunk's variants' rockets and vehicles (made for the chunk alone) once its
    rows are made. Many point back at their owner (a rocket's lateral area at the rocket, a vehicle's climb at
    the vehicle): cycles, which only Python's cyclic collector frees, after tracing every object the chunk left
    (measured: 60 ms a chunk of 1,000, once the collector runs again); emptied, each goes as its last reference
    does."""
    for owner in owners:
        store = getattr(owner, "kept", None)
        if type(store) is dict:
            store.clear()


def variant_row(data: dict, file: str, options: SweepOptions) -> dict:
    """The analysis (and with ``options.fly`` the flight) of one variant's design data; a failure is its row's
    ``error`` (the flight's own failure, or fly's refusal of the variant, leaves the analysis columns in place)."""
    return _row(_build(data, file, options), file)


@dataclass
class _Variant:
    data: dict
    options: SweepOptions | None = None   # with the variant's own [launch] rail and site
    launch: dict | None = None            # its [launch] table, SI
    rocket: object = None
    vehicle: object = None                # its assessment's flights' (studies.assess.vehicle_for)
    error: Exception | None = None
    # a staged design's flight pieces (design_stages.stack_of: phases[0] is ``rocket``), or what stopped them
    stack: tuple | Exception | None = None
    flown: object = None                  # its staged flight flown with the chunk's (or what stopped it)


def _build(data: dict, file: str, options: SweepOptions, with_vehicle: bool = True,
           read: "_ChunkReader | None" = None, refuse: bool = True) -> _Variant:
    """A variant's rocket and (``with_vehicle``) its flights' vehicle, or the error that stops it; ``read``: the
    chunk's reader of ``file``'s variants in ``options``, which reads them one after another. ``refuse``: what
    analyze refuses is refused here (else by ``_refused``, after)."""
    out = _Variant(data)
    try:
        if read is None:
            out.launch = launch_table(data, file)
            out.options = with_own_launch(options, out.launch)   # the variant's own [launch] rail and site
            out.rocket, out.stack = _rocket_of(data, file)
        else:
            out.launch, out.options, (out.rocket, out.stack) = read(data)
    except Exception as exc:   # noqa: BLE001 — the sweep goes on; rows.failure marks our own bugs as such
        out.error = exc
        return out
    if refuse:
        _refused(out, file)
    return _add_vehicle(out) if with_vehicle else out


def _refused(variant: _Variant, file: str) -> _Variant:
    """The variant built, with the error of what analyze refuses (no plausible size, heavier than steel)."""
    if variant.error is None:
        try:
            refuse_implausible(variant.rocket, file)
        except Exception as exc:   # noqa: BLE001 — as _build's
            variant.error = exc
    return variant


class _ChunkReader:
    """``_build``'s reading of a chunk's variants of ``file``: their rockets by ``inputs.variant_reader``, and the
    conditions on each one's own ``[launch]`` (``with_own_launch``, a pure function of the table) kept by the
    table's value."""

    def __init__(self, file: str, options: SweepOptions):
        from ..inputs.variant_reader import Reader

        self.file, self.conditions = file, options
        self.reader = Reader(file, Path(file).parent)
        self.stages = design_stages.Known()   # a staged design's stages and spent stages read so far
        self._options: dict[str, SweepOptions] = {}

    def __call__(self, data: dict) -> tuple[dict, SweepOptions, tuple]:
        """(the variant's [launch] table in SI, its conditions, (its rocket, its stack)), as ``_build`` reads one
        alone."""
        launch = launch_table(data, self.file)
        key = repr(launch)   # the table in SI, by its literal (1 and 1.0 apart)
        if key not in self._options:
            self._options[key] = with_own_launch(self.conditions, launch)
        staged = _stages(data) > 1
        return launch, self._options[key], (_rocket_of(data, self.file, self.stages, self.reader.base) if staged
                                            else (self.reader.rocket(data), None))


def _stages(data: dict) -> int:
    """How many stages a design's data has (1: a single-stage design)."""
    stages = data.get("stage")
    return len(stages) if isinstance(stages, list) else 1


def _rocket_of(data: dict, file: str, known: "design_stages.Known | None" = None, base: Path | None = None) -> tuple:
    """(the variant's rocket as ``design.from_dict`` reads it, its staged flight's pieces or what stops them; None
    for a single-stage design); ``known``: a staged design's chunk's readings so far; ``base``: ``file``'s folder."""
    base = Path(file).parent if base is None else base
    if _stages(data) > 1:
        return design_stages.rocket_and_stack(data, file, base, known)
    return design.from_dict(data, file, base=base), None


def _others(stack: tuple) -> list:
    """A staged design's upper configurations and spent stages (its stack, ``phases[0]``, is the variant's)."""
    phases, parts, _ = stack
    return [*phases[1:], *parts]


def _add_vehicle(variant: _Variant) -> _Variant:
    """The built variant with its flights' vehicle (none for one that failed)."""
    if variant.error is None:
        try:
            variant.vehicle = vehicle_for(variant.rocket, variant.options)
        except Exception:   # noqa: BLE001 — the assessment meets it again in its own place (after the analysis)
            pass
    return variant


def _row(variant: _Variant, file: str) -> dict:
    """A built variant's row: its assessment (with its vehicle's flights as they are kept), or its error."""
    if variant.error is not None:
        return {"error": failure(variant.error)}
    data, options, rocket = variant.data, variant.options, variant.rocket
    n = _stages(data)
    base = Path(file).parent if n > 1 else None   # (only a staged design's reading asks it)
    try:
        # a staged design's recovery checks are its staged flight's, as analyze's
        stack = _stack(variant, file, base) if n > 1 and variant.vehicle is not None else None
        # (no summary lines: a row reads none)
        result = with_upper_stages(assess(rocket, options, variant.vehicle, stack, variant.flown, summary=False), n,
                                   _stage_loader(variant, file, base), options)
    except Exception as exc:   # noqa: BLE001 — the sweep goes on; rows.failure marks our own bugs as such
        return {"error": failure(exc)}
    row = analysis_row(result)
    if options.fly:
        try:
            row.update(flight_row(_flown(variant, file, base if n > 1 else None)))
        except Exception as exc:   # noqa: BLE001 — fly's refusal, or the flight's own failure, is the row's error
            row["error"] = failure(exc)
    return row


def _flown(variant: _Variant, file: str, staged_from: Path | None):
    """The variant flown as `windtunnel fly` flies its file: in its [launch] conditions (wind, rail), --rail over
    them; a staged design (``staged_from``: its folder) staged, its row the last upper stage's flight."""
    from ..errors import InputError
    from ..flight.trajectory import Launch, fly
    from ..refusals import no_flight
    launch = Launch.from_conditions({**variant.launch, "rail_length": variant.options.rail_length})
    if staged_from is not None:
        from ..flight import drag, staging
        try:
            return staging.fly_staged(*_stack(variant, file, staged_from), launch, drag.build).flight
        except staging.NotWhole as exc:   # as fly refuses it
            raise InputError(file, "flight", str(exc)) from None
    refused = no_flight(variant.rocket)   # what `windtunnel fly` refuses (a mass or a part missing) is not flown
    if refused:
        raise InputError(file, *refused)
    return fly(variant.rocket, launch, method="rigid")


def _stack(variant: _Variant, file: str, base: Path) -> tuple:
    """The staged flight's pieces of a staged variant (``design_stages.stack_of``): those read with its rocket,
    else (what stopped them) read again, to stop as they stop there."""
    if isinstance(variant.stack, tuple):
        return variant.stack
    return design_stages.stack_of(variant.data, file, base)


def _stage_loader(variant: _Variant, file: str, base: Path | None):
    """``with_upper_stages``' Rocket of stages 1…k: the stack's configuration read with the variant's rocket (the
    value ``design.from_dict(..., stage=k)`` reads), else read so."""
    if isinstance(variant.stack, tuple):
        phases = variant.stack[0]
        return lambda k: phases[len(phases) - k]
    return lambda k: design.from_dict(variant.data, file, base=base, stage=k)
