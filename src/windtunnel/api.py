"""The Python API's functions for the experiments and the files (``windtunnel.report`` and friends).

Each takes a design (a ``Rocket``, or a path that ``windtunnel.load`` reads) and does what its command
does, without the command line, and refuses what its command refuses, in its words: bad input (a file, an argument
outside the command's limits, an output path) with an ``InputError``, a rocket it will not fly or test with a
ValueError (the one rule of ``refusals``: a flight with no motor, of a mass or a part missing).
``windtunnel.pivot`` is the ``windtunnel.pivot`` module itself, callable: ``windtunnel.pivot(design)`` is ``windtunnel.pivot.run`` of its Rocket.
"""
from __future__ import annotations

import math
import re
from numbers import Real
from pathlib import Path


def _named_options(function):
    """``function`` refusing a keyword it does not take as ``load`` and ``fly`` refuse theirs, an ``InputError``
    naming it, not Python's TypeError (``analyze(rocket, bogus=1)``)."""
    import functools
    import inspect
    taken = list(inspect.signature(function).parameters)

    @functools.wraps(function)
    def checked(*args, **options):
        from .api_args import unknown
        unknown(options, taken, function.__name__)
        return function(*args, **options)
    return checked


def load(path, **options):
    """``windtunnel.load``: a design file (.toml), a mesh (.stl, …) or an OpenRocket file (.ork) read into a
    ``Rocket`` (``inputs.load``; ``options`` the mesh reader's: units, axis, nose, material, density, …), refused
    as every command refuses it: a length no rocket has (a mesh read in the wrong unit) or heavier than its outline
    full of steel (``plausibility.refuse_implausible``). A mesh's ``mass`` and ``wall`` take their unit, ``"45 g"``,
    ``"0.8 mm"``; a bare number is read as --mass and --wall read it, in g and mm, not SI (kept for the calls
    written so; write the unit), and one no rocket or print has is refused naming both readings.

        >>> import windtunnel
        >>> round(windtunnel.load("meshes/alpha.stl", material="PLA").length, 3)   # m
        0.27
    """
    from .inputs import load as read
    from .plausibility.size import refuse_implausible
    from .errors import InputError
    _path(path, "path", "a file path (.toml, .stl, .obj, .ply, .3mf or .ork)")
    _infill_percent(options)
    try:
        motors = options.pop("motors", None)
        if motors is None or isinstance(motors, dict):   # (a dict: the readers' own, of Motors by stage)
            rocket = read(path, **options, **({} if motors is None else {"motors": motors}))
        else:   # as --motor: "C6-5", "2=C6-0", a .eng file, for a mesh, a design or an .ork
            from .motor_choice import motored
            from .api_args import motor_specs
            rocket = motored(Path(path), options, motor_specs(motors))
    except InputError as exc:   # named as the argument, not the command's option ("--with": extras)
        missing = exc.field == "" and options.get("extras") is not None and exc.file == str(options["extras"])
        field = "extras" if missing else _ARGUMENTS.get(exc.field, exc.field)
        raise InputError(exc.file, field, _as_arguments(exc.message) + _bare_reading(field, options)) from None
    try:
        refuse_implausible(rocket, str(path), "units" in options)
    except InputError as exc:
        raise InputError(exc.file, _ARGUMENTS.get(exc.field, exc.field), _as_arguments(exc.message)) from None
    for field, unit, si in (("mass", "g", "kg"), ("wall", "mm", "m")):   # read as before, but said (the rest is SI)
        value = options.get(field)
        if isinstance(value, Real) and not isinstance(value, bool):
            from .api_args import unit_warning
            unit_warning(f'load: a bare {field}={value:g} is read in {unit} ({value:g} {unit}), as --{field} reads it, '
                         f'where the rest of the API is SI ({si}): write {field}="{value:g} {unit}" to keep it, or '
                         f'{field}="{value:g} {si}" if that was meant')
    return rocket


def _infill_percent(options: dict) -> None:
    """``load``'s ``infill`` as --infill reads it: a percentage, "20%" or a bare 20; a bare number below 1 a
    fraction (0.2: 20 %, a slicer's), read so and said in a ``UnitWarning``, as every percentage's is."""
    from .units import fraction_said, percent
    infill = options.get("infill")
    if isinstance(infill, str):
        try:
            number, signed = percent(infill)
        except ValueError:
            return   # (the reader refuses it, naming the argument)
        if signed:
            options["infill"] = number
    elif isinstance(infill, Real) and not isinstance(infill, bool) and 0 < infill < 1:
        from .api_args import unit_warning
        options["infill"], note = fraction_said("infill", f"{infill:g}", infill)
        unit_warning(f"load: {note}")


_ARGUMENTS = {"--with": "extras", "--motor": "motors", **{f"--{name}": name for name in (
    "units", "axis", "nose", "material", "density", "wall", "infill", "mass", "stage", "config")}}
# a refusal's hint as the command's option ('--mass "45 g"', "--units cm"), said as load's argument ('mass="45 g"')
_HINT = re.compile(r'(--with|--motor|--[a-z]+)(?: ("[^"]*")| (mm|cm|in|ft|m)\b)')


def _as_arguments(message: str) -> str:
    def said(hint) -> str:
        name = _ARGUMENTS.get(hint.group(1))
        if name is None:
            return hint.group(0)
        return f'{name}={hint.group(2) or chr(34) + hint.group(3) + chr(34)}'
    return _HINT.sub(said, message)


def _bare_reading(field: str, options: dict) -> str:
    """Where a bare ``mass`` or ``wall`` is refused, both its readings: load takes them as --mass and --wall do, in g
    and mm (so a call written so keeps its meaning), where the rest of the API is SI (kg, m)."""
    value = options.get(field)
    if field not in ("mass", "wall") or isinstance(value, bool) or not isinstance(value, Real):
        return ""
    unit, si, said = ("g", "kg", "grams") if field == "mass" else ("mm", "m", "mm")
    return (f" (a bare {field} is read in {said}, as --{field} reads it, where the rest of the API is SI: write its "
            f'unit, {field}="{value:g} {si}" or {field}="{value:g} {unit}")')


def _path(value, field: str, what: str) -> None:
    """Refuse a ``value`` that is no path (None, a number) in one InputError naming ``field``, not pathlib's
    TypeError."""
    import os
    if not isinstance(value, (str, os.PathLike)):
        from .errors import InputError
        raise InputError("", field, f"expected {what}, got {value!r}"[:200])


def _rocket(design):
    from .model import Rocket

    if isinstance(design, Rocket):   # built in code, or changed so: held to what a file is held to
        from .api_rocket import checked
        return checked(design)
    _path(design, "design", "a windtunnel Rocket or a file path windtunnel.load reads")
    return load(design)


def _writable(path, design, rocket=None, field: str = "path") -> None:
    """Refuse ``path`` as the command refuses its ``-o`` (``outputs.check_target``, an ``InputError`` naming
    ``field``): a Windows path's backslashes ("scratch\\r.pdf" beside scratch/, a file of that name here), a
    missing or read-only folder, a folder or a device, a read-only file, the design's own file."""
    from .outputs import check_target
    inputs = [rocket.source if rocket is not None else "", design if isinstance(design, (str, Path)) else ""]
    check_target(path, field, [p for p in inputs if p])


@_named_options
def analyze(design, mach: float = 0.3, cg: float | None = None, thresholds=None, alpha: float | None = None):
    """The static analysis (``analysis.analyze``): CG, Barrowman CP, margins at launch and burnout and the margins'
    verdict, at ``mach``; ``cg`` a measured balance point (m from the nose tip), ``alpha`` (degrees) one angle
    of attack whose CP it adds: a bare number is degrees, as analyze --alpha reads it, where pivot's ``alpha`` grid
    is radians (write the unit, "15 deg" or "0.26 rad", to say which), ``thresholds`` a ``stability.Thresholds``
    (the verdict's margin band). Not whether it may fly: ``assess`` gives analyze's checks and go / no-go.

        >>> import windtunnel
        >>> windtunnel.analyze("examples/alpha.toml").verdict
        'stable'
    """
    from .analysis import analyze as analyze_rocket
    from .api_args import balance, thresholds as held
    from .api_launch import number
    from .stability import Thresholds
    mach = number(mach, "mach", "mach")   # as --mach: the range the aerodynamics covers
    rocket = _rocket(design)
    cg = None if cg is None else balance(cg, rocket, "cg")   # as --cg: a point inside the rocket
    if cg is not None:   # (a mesh's own mass placed to balance there, as analyze --cg places it)
        from .inputs.mesh.construction import measured
        rocket = measured(rocket, cg, str(rocket.source or ""), "cg")
    if alpha is not None:
        from .api_args import attack_angle
        alpha = attack_angle(alpha)   # degrees, or with its unit ("0.26 rad"), as analyze --alpha
    return analyze_rocket(rocket, mach=mach, cg=cg, alpha=alpha,
                          thresholds=Thresholds() if thresholds is None else held(thresholds))


@_named_options
def pivot(design, alpha=None, pivots=200, displacements=(15.0, 90.0), mach: float = 0.3, coefficients=None,
          alpha_deg=None):
    """``windtunnel.pivot(design, …)``: ``pivot.run`` of a ``Rocket`` or a path ``load`` reads (the ``windtunnel.pivot``
    module's call): ``alpha`` in radians (the α grid, as every angle the model holds) or ``alpha_deg`` in degrees
    (``analyze``'s one ``alpha`` is degrees, as --alpha), ``displacements`` in degrees or each with its unit
    ("0.5 deg"); ``run`` holds each argument."""
    from .model import Rocket
    from .pivot import run
    return run(design if isinstance(design, Rocket) else _rocket(design), alpha, pivots, displacements, mach,
               coefficients, alpha_deg)


def fly(design, launch=None, method: str = "rigid", **options):
    """The flight from the launch rail to landing, flown as ``windtunnel fly`` flies it: by default the rigid
    body, pitching and yawing in ``launch.wind`` (``method="point"``: a point mass in still air; "memo": the
    memo's fixed steps). ``launch``: a ``flight.trajectory.Launch``, the whole launch (rail, tilt, wind, air) in
    place of the design's own (default: its file's ``[launch]``, which a Rocket ``load`` read carries, as the
    command flies it; else a 1 m rail, vertical, calm, sea level); ``options`` as ``flight.trajectory.fly`` (drag,
    eject, delay, dt, rtol), each held as fly's option is (api_args.fly_options), any other refused; ``launch_cg``
    as fly's --cg: a mesh's measured balance point (m from the nose tip), its own mass placed to balance there
    and flown so; refused for a design, whose CG is its parts'.

        >>> import windtunnel
        >>> round(windtunnel.fly("examples/alpha.toml").apogee.altitude)   # m above the pad
        379
    """
    from .api_launch import flight_launch, tilt_note
    from .flight.trajectory import fly as fly_trajectory
    from .refusals import no_flight, refuse
    rocket = _rocket(design)
    refuse(no_flight(rocket), rocket.source)   # as windtunnel fly: no motor, its mass or a part missing: no flight
    if rocket.upper_motors:   # a stack flown as one rocket on its booster alone (101 m, where staged it is 568 m)
        refuse(("stages", "a staged design flies in stages: `windtunnel fly PATH` flies it so; windtunnel.fly flies "
                          "one rocket: windtunnel.load(path, stage=N) is stages 1…N (from the nose) alone, flown "
                          "from the pad, N below the stage count"), rocket.source)
    given, launch = launch is not None, flight_launch(rocket, launch)
    from .api_args import fly_options
    method, options = fly_options(rocket, method, options)   # as fly's --delay, --eject, --dt, --cg
    cg = options.pop("launch_cg", None)
    if cg is not None:   # as fly --cg: a mesh's own mass placed to balance there (its flight flies so, not only its
        # rail exit's margin); a design's CG is where its parts put it, refused in fly's words
        from .inputs.mesh.construction import measured
        from .refusals import no_design_cg
        if rocket.mesh is None:
            no_design_cg(rocket.source, field="launch_cg")
        rocket = measured(rocket, cg, str(rocket.source or ""), "launch_cg")

    def fly_at(roll=None):
        return fly_trajectory(rocket, launch, method=method, **({"roll": roll} if roll is not None else {}), **options)
    flight = fly_at()
    # with the warnings the command gives of it (analyze's words: the day's rules, the motor's fit and curve, its
    # own checks, its turn into the wind judged at its most turning roll), from the command's own functions
    from .fly_findings import turning_most_flown, with_findings
    turned = turning_most_flown(rocket, launch, flight, fly_at) if "roll" not in options else None
    flight = with_findings(rocket, launch, flight, options.get("eject"), turned)[0]
    return _noted(flight, tilt_note(launch) if given else ())   # the caller's tilt, in degrees too


def _noted(result, notes: tuple[str, ...]):
    """``result`` (a Flight or an Analysis) with ``notes`` first among its warnings."""
    from dataclasses import replace
    return replace(result, warnings=notes + tuple(result.warnings)) if notes else result


@_named_options
def report(design, path, paper: str = "a4", png=None, launch=None) -> int:
    """Write the stability report PDF (and with ``png`` the 1200×600 forum picture); returns the page count.

    ``design`` may also be an ``Analysis``, to report its conditions (Mach, thresholds, measured CG): one of
    ``windtunnel.analyze``, which has no checks, is assessed in them as ``assess`` assesses (as ``windtunnel report``
    checks what it signs: a report with no go / no-go was signable); one of ``assess`` is reported as it is.
    ``launch``: a ``flight.trajectory.Launch`` whose rail, air (site, temperature), wind and tilt the checks fly
    from, as ``assess`` takes it (default: the design's own ``[launch]``, else a 1 m rail at sea level).

        >>> import windtunnel
        >>> windtunnel.report("examples/alpha.toml", "alpha-report.pdf")
        7
    """
    from .analysis import Analysis
    from .present import report as report_mod

    from .api_args import option
    paper = option("paper", paper, "paper")
    report_mod.check_names(path, png, fields=("path", "png"))
    rocket = design.rocket if isinstance(design, Analysis) else None
    for target, field in ((path, "path"), (png, "png")):
        if target is not None:
            _writable(target, design, rocket, field)
    if isinstance(design, Analysis) and design.ready and launch is not None:
        raise ValueError("an assessed Analysis is reported in its own conditions: give the design to report with "
                         "a launch")
    if not isinstance(design, Analysis):
        analysis = assess(design, launch)
    elif design.ready:
        analysis = design
    else:
        analysis = _assessed(design, launch)
    return report_mod.write(analysis, path, paper, png=png)


def _in_saved_launch(rocket, assessed, conditions, launch):
    """``assessed`` (of a Rocket) with analyze's ``saved_wind`` and ``saved_rod`` checks where the Rocket is an .ork's
    that ``load`` read, its file still there, and no launch is given, as its path's: the README's
    ``assess(load(path))`` of the 3D-printable example read a bare GO where the path and analyze lead with "NO-GO in
    the wind of OpenRocket's saved simulation" (0.64 cal there), and so did its report; ``load(path, config=N)`` of a
    file whose saved runs of N launched from a shorter rod read GO where ``analyze --config N`` is NO-GO from it."""
    source = Path(rocket.source) if rocket.source else None
    if launch is not None or source is None or source.suffix.lower() != ".ork" or not source.is_file():
        return assessed
    from .studies.assess import with_saved_rod, with_saved_wind
    c = rocket.motor_configuration   # (the saved runs of the configuration it was loaded as: load(path, config=N))
    config = None if c is None else str(c.number)
    assessed = with_saved_wind(source, rocket, assessed, conditions, config)
    return with_saved_rod(source, rocket, assessed, conditions, config)


def _assessed(analysis, launch=None):
    """An ``Analysis`` of ``windtunnel.analyze`` (no checks) with the checks and go / no-go ``assess`` gives at its
    Mach, thresholds and measured CG, flown from ``launch`` (else the rocket's own [launch])."""
    from dataclasses import replace

    from .api_launch import assessed_conditions
    from .studies.assess import checked
    rocket = analysis.rocket
    if rocket.upper_motors:   # its stack as one rocket, on its booster alone (as assess refuses it)
        raise ValueError("stages: a staged design is assessed flying in stages, from its file: "
                         "windtunnel.report(path, …), as `windtunnel report` reports it")
    t = analysis.thresholds
    conditions = replace(assessed_conditions(rocket, launch), mach=analysis.mach, min_margin=t.stable,
                         max_margin=t.overstable, cg=analysis.launch.cg if analysis.cg_given else None)
    return _in_saved_launch(rocket, checked(analysis, conditions), conditions, launch)


@_named_options
def assess(design, launch=None, cg: float | None = None, mach: float = 0.3, min_margin: float = 1.0,
           max_margin: float = 3.0, wind_limit: float | None = None):
    """The design assessed as ``windtunnel analyze`` assesses it: the ``Analysis`` with its checks and go / no-go
    (``ready``; ``windtunnel.analyze`` alone gives the margins' verdict, not whether it may fly), flown from the
    design's own ``[launch]`` (rail, site, wind, tilt: a path's, or the one a Rocket ``load`` read carries), else a
    1 m rail at sea level in still air. ``launch``: a ``flight.trajectory.Launch``, the whole launch in its place,
    as --rail, --site-altitude, --temperature and --wind give analyze theirs; ``cg``: a measured balance point (m
    from the nose tip), held as --cg holds it, the margins, flights and go / no-go taken at it as analyze --cg;
    ``mach``, ``min_margin``, ``max_margin`` (calibers) and ``wind_limit`` (m/s; default the safety code's 20 mph)
    as analyze's --mach, --min-margin, --max-margin and --wind-limit.

        >>> import windtunnel
        >>> windtunnel.assess("examples/alpha.toml").ready
        'go'
    """
    from .api_launch import assessed_conditions, tilt_note
    from .model import Rocket
    from .studies.assess import assess
    if isinstance(design, Rocket) and design.upper_motors:   # its stack as one rocket, on its booster alone
        raise ValueError("stages: a staged design is assessed flying in stages, from its file: "
                         "windtunnel.assess(path), as `windtunnel analyze` assesses it")
    from dataclasses import replace

    from .api_args import analyze_options
    options = analyze_options(mach, min_margin, max_margin, wind_limit)   # (refused before the design is read)
    rocket = _rocket(design)
    conditions = replace(assessed_conditions(rocket, launch), **options)
    if cg is not None:
        from .api_args import balance
        conditions = replace(conditions, cg=balance(cg, rocket, "cg"))   # as --cg: a point inside the rocket
    if isinstance(design, Rocket):
        assessed = _in_saved_launch(rocket, assess(rocket, conditions), conditions, launch)
    else:
        from .studies.assess import assess_file, with_saved_rod, with_saved_wind
        assessed = assess_file(Path(design), rocket, conditions)   # staged where it flies staged, as analyze
        if launch is None and Path(design).suffix.lower() == ".ork":   # no wind stated: its saved run's too
            assessed = with_saved_wind(Path(design), rocket, assessed, conditions)
            assessed = with_saved_rod(Path(design), rocket, assessed, conditions)   # and its saved rod
    return _noted(assessed, tilt_note(launch))   # the caller's tilt, in degrees too


@_named_options
def demo(design, path="pivot.gif", start_deg: float = 15.0, free_flight: bool = False, speed: float = 10.0,
         duration: float = 8.0, fps: float = 15.0, dpi: int = 100, mach: float = 0.03):
    """Animate the memo's three pivot tunnels (fig. 9-16) into a GIF or MP4; returns the ``Demo``
    (frames, outcomes, final angles; ``to_dict()``). ``start_deg``: the release angle in degrees, or with its unit
    ("0.5 deg"; as --from, a bare fraction up to π/2, read as radians, refused), ``speed`` m/s.

        >>> import windtunnel
        >>> windtunnel.demo("examples/alpha.toml", "pivot.gif").outcomes
        ('returns', 'holds', 'points downstream')
    """
    from .pivot import experiment as run
    from .present import animate
    from .refusals import no_body, no_swing, refuse

    from . import limits
    from .api_args import flag, option, real, release
    from .api_launch import number
    start_deg = release(start_deg, "start_deg")   # as demo's --from: degrees, or with its unit ("0.5 deg")
    duration, fps, dpi = (option(name, value, field) for name, value, field in (
        ("demo_duration", duration, "duration"), ("demo_fps", fps, "fps"),
        ("demo_dpi", dpi, "dpi")))   # as demo's --duration, --fps, --dpi
    speed = limits.check("tunnel_speed", real(speed, "speed", "a number in m/s"), "", "speed")   # as --speed's m/s
    free_flight, mach = flag(free_flight, "free_flight"), number(mach, "mach", "mach")
    rocket = _rocket(design)
    refuse(no_body(rocket, "demo"), rocket.source)
    if not str(path).lower().endswith((".gif", ".mp4")):   # (as demo's -o, before the tunnels are run)
        from .errors import InputError
        raise InputError(str(path), "path", "the animation is written as .gif or .mp4")
    _writable(path, design, rocket)
    exp = run(rocket, displacements=(start_deg, 90.0), mach=mach)
    refuse(no_swing(exp.mass), rocket.source)
    start = math.radians(start_deg)
    return animate.render(exp, animate.memo_tunnels(exp, start, free_flight), path, displacement=start,
                          speed=speed, duration=duration, fps=fps, dpi=dpi)


@_named_options
def worksheet(design, path="worksheet.pdf", paper: str = "a4"):
    """Write the classroom worksheet PDF (cutout at 1:1, exercises, answers); returns the ``Worksheet``
    with the printed answers (``to_dict()``).

        >>> import windtunnel
        >>> windtunnel.worksheet("examples/alpha.toml", "sheet.pdf").sheets
        1
    """
    from .present import worksheet as worksheet_mod
    from .refusals import no_body, refuse

    from .api_args import option
    paper = option("paper", paper, "paper")
    if not str(path).lower().endswith(".pdf"):   # as worksheet's -o: a PDF named "sheet.png" opens as nothing
        from .errors import InputError
        raise InputError(str(path), "path", "the worksheet is written as .pdf")
    rocket = _rocket(design)
    refuse(no_body(rocket, "worksheet"), rocket.source)
    _writable(path, design, rocket)
    return worksheet_mod.write(rocket, path, paper)


@_named_options
def export(design, path, unit: str = "mm") -> Path:
    """Write the design as a watertight mesh (.stl, .obj, .ply, coordinates in ``unit``) or as a design
    file (.toml); returns the path written.

        >>> import windtunnel
        >>> windtunnel.export("examples/alpha.toml", "alpha.stl").name   # a Path
        'alpha.stl'
    """
    from .api_args import option
    from .model import Rocket
    unit = option("length_unit", unit, "unit")   # as export's --units
    rocket = _rocket(design)
    out = Path(path)
    if out.suffix.lower() in (".toml", ".stl", ".obj", ".ply"):
        _writable(out, design, rocket)
    if out.suffix.lower() == ".toml":
        from .design_writer import file_stages, write
        from .refusals import no_design_file, refuse
        refuse(no_design_file(rocket), rocket.source)
        write(rocket, out, None if isinstance(design, Rocket) else file_stages(design))   # a file's stages, as export
    elif out.suffix.lower() in (".stl", ".obj", ".ply"):
        from .meshing import write_mesh
        write_mesh(rocket, out, unit)
    else:
        raise ValueError(f"unknown output type {out.suffix!r} (expected .stl, .obj, .ply or .toml)")
    return out


@_named_options
def to_json(result) -> str:
    """A result's ``to_dict()`` written as the commands' ``--json`` writes it: led by ``"schema_version"``, inf and
    nan as null (``json.dumps(result.to_dict())`` writes ``Infinity``, which is no JSON), numpy scalars as numbers.

        >>> import windtunnel, json
        >>> json.loads(windtunnel.to_json(windtunnel.analyze("examples/alpha.toml")))["verdict"]
        'stable'
    """
    from .plain import to_json as document
    if not callable(getattr(result, "to_dict", None)):   # (a Rocket is a design, not a result)
        from .errors import InputError
        raise InputError("", "result", f"expected a windtunnel result (what analyze, assess, fly, pivot, demo or "
                         f"worksheet returns), got an object of type {type(result).__name__}")
    return document(result.to_dict())
