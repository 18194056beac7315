"""A batch: many design, mesh and OpenRocket files, one table row each; a chunk of them is one worker task.

Each file is read and assessed as ``windtunnel analyze`` does (``assess``), and with a report folder its
report PDF is written as ``windtunnel report`` writes it.
"""
from __future__ import annotations

import glob
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import InputError
from .assess import Conditions


@dataclass(frozen=True)
class BatchOptions(Conditions):
    paper: str = "a4"
    mesh: dict = field(default_factory=dict)   # the mesh options given (--units, --axis, …), for meshes only
    typed: dict = field(default_factory=dict)  # --rail and --wind-limit as typed ("3 ft"), for the reports
    motors: tuple = ()   # --motor as typed ("C6-5", "2=C6-0"): every file flown on it, as analyze FILE --motor
    report_lines: dict = field(default_factory=dict)   # each report's record of how it is made: its report command


def suffixes() -> set[str]:
    from ..inputs import MESH_SUFFIXES
    return {".toml", ".ork", *MESH_SUFFIXES}


def expand(arguments: list[str]) -> tuple[list[Path], list[str], list[str]]:
    """The files named; what a folder held that is left out (its other files, its folders: not searched); and
    the notes for the terminal: each folder or glob with nothing to analyse (which does not stop the others;
    InputError when nothing is left at all, or none of the files named is there), and each file named more than
    once.

    A folder gives its design, mesh and .ork files, a quoted glob its matches; a plain name is kept as given
    (a missing one becomes its row's error), but a motor file (.eng, .rse: the shell's ``dir/*`` names the one
    beside the designs) is left out with a note, as a folder leaves it. Each file once, in the order named: one
    row, however often named."""
    from ..inputs import MOTOR_SUFFIXES, motor_file_refused
    known = suffixes()
    out: list[Path] = []
    left: list[str] = []
    empty: list[InputError] = []
    motors: list[Path] = []   # motor files named (a design names its own)
    for arg in arguments:
        path = Path(arg)
        if path.is_dir():
            # a link to a missing file is a design named, not a folder's other file: its row says so (files.missing)
            found = sorted(p for p in path.iterdir() if (p.is_file() or p.is_symlink() and not p.exists())
                           and p.suffix.lower() in known)
            if not found:
                empty.append(InputError(arg, "", "the folder holds no design, mesh or .ork file "
                                                 f"({', '.join(sorted(known))})"))
            out += found
            left += [_left_name(p) for p in sorted(path.iterdir()) if p not in found and not p.name.startswith(".")
                     and not _named_inside(p, arguments)]
        elif glob.has_magic(arg) and not path.exists():
            found = _matching(arg, known)
            if not found:
                from ..inputs.files import backslashes
                windows = backslashes(arg)
                folders = [p for p in map(Path, glob.glob(arg)) if p.is_dir()]
                inner = (f" (only folders, not searched: {', '.join(f'{p}/' for p in sorted(folders))}; name them, "
                         "or a glob such as 'dir/**/*')") if folders else ""
                empty.append(InputError(arg, "", "matches no design, mesh or .ork file" + (
                    f"; {windows}" if windows else inner or _other_case(arg, known))))
            out += found
            left += _glob_left_out(arg, found)
        elif path.suffix.lower() in MOTOR_SUFFIXES and path.is_file():
            motors.append(path)
        else:
            out.append(path)
    if not out and empty:
        raise empty[0]
    if not out and motors:   # motor files alone: nothing to analyse, said as analyze says it
        raise motor_file_refused(motors[0])
    if out and not any(p.exists() for p in out):   # a mistyped folder or file: nothing at all to analyse
        from ..inputs.files import missing
        others = len(out) - 1
        tail = "" if not others else " (nor the other one named)" if others == 1 else \
            f" (nor any of the {others} others named)"
        said = missing(out[0])
        if said == "no such file":   # a folder mistyped ("clubb" for club/) is the likelier slip in a batch
            said += _near_folder(out[0])
        raise InputError(str(out[0]), "", said.replace("no such file", "no such file or folder", 1) + tail)
    files, times, names = [], {}, {}
    for p in out:
        key = p.resolve()
        times[key] = times.get(key, 0) + 1
        names.setdefault(key, []).append(p)
        if times[key] == 1:
            files.append(p)
    notes = [f"nothing to analyse in {e.line()}" for e in empty]
    motors = list(dict.fromkeys(motors))   # one line for them all, as for a folder's other files left out
    if len(motors) == 1:
        notes.append(f"left out {motors[0]} (a motor file: a design's [motor] file names it)")
    elif motors:
        notes.append(f"left out {len(motors)} motor files (a design's [motor] file names its own): "
                     + ", ".join(map(str, motors)))
    for p in files:
        others = [str(q) for q in dict.fromkeys(names[p.resolve()]) if q != p]
        if others:   # another name of the same file (a link, ../): the row is named by the first, so say the rest
            notes.append(f"{p} is also named {', '.join(others)} (one file, by a link or another path): one row")
        elif times[p.resolve()] > 1:
            notes.append(f"{p} is named {times[p.resolve()]} times (by its name, a folder or a glob): one row")
    return files, left, notes


def _left_name(path: Path) -> str:
    """A folder's entry left out, as said: a folder with "/"; a link to a folder (``loop -> .``) said to be one, not
    followed (where it leads may be the folder itself, or anywhere)."""
    if path.is_symlink() and path.is_dir():
        return f"{path}/ (a link to a folder, not followed)"
    return str(path) + ("/" if path.is_dir() else "")


def _glob_left_out(pattern: str, found: list[Path]) -> list[str]:
    """What a glob matched that is no row: its other files ('class/**/*' and ``rocket.toml.txt``, saved with a
    hidden .txt) and the folders it matched with none of its matches inside ('class/*' and ``7A/``), said as a
    folder's are: a submission of another type was dropped from the table with no word."""
    import os
    matched, links = _globbed(pattern)
    inside = {parent for p in found for parent in p.parents}
    searched = "**" in pattern   # ('class/**/*' went into every folder: an empty one is no file missed)
    return [_left_name(p) for p in sorted(set(matched) | set(links)) if p not in found and (
        p in links or p.is_dir() and not searched and p not in inside or not p.is_dir() and os.path.lexists(p))]


def _globbed(pattern: str) -> tuple[list[Path], list[Path]]:
    """(what a glob matches, the links to folders its ``**`` did not go into). ``**`` goes into each folder once: a
    link to one already searched (``loop -> .``, or a second link to one) is not followed. glob's own went round a
    club's ``loop -> .`` forty times, each file named forty times and a row named ``club/loop/loop/…/two_stage.toml``,
    and with two such links it ran on past a minute."""
    if "**" not in pattern:
        return [Path(p) for p in glob.glob(pattern)], []
    import os
    parts = Path(pattern).parts
    fixed = next(i for i, part in enumerate(parts) if glob.has_magic(part))
    root = Path(*parts[:fixed]) if fixed else Path()
    matched, links, searched = [], [], {os.path.realpath(root)}
    for folder, folders, files in os.walk(root, followlinks=True):
        here = Path(folder)
        for name in sorted(folders):
            if (real := os.path.realpath(here / name)) in searched:   # (sorted: the first path to it is the one kept)
                folders.remove(name)
                if _matches(parts[fixed:], (here / name).relative_to(root).parts, below=True):
                    links.append(here / name)
            searched.add(real)
        folders.sort()
        matched += [here / name for name in folders + files
                    if _matches(parts[fixed:], (here / name).relative_to(root).parts)]
    return matched, links


def _matches(pattern: tuple[str, ...], names: tuple[str, ...], below: bool = False) -> bool:
    """Whether the path ``names`` matches the glob ``pattern``, one name a part, as glob matches it: ``**`` any
    number of folders, neither it nor ``*`` a hidden name (``.git``) unless written with its dot; ``below``: a
    folder the pattern would go into (something inside it could match)."""
    import fnmatch
    if not names:
        return not pattern or below or pattern == ("**",)
    if not pattern:
        return False
    if pattern[0] == "**":
        return _matches(pattern[1:], names, below) or (not names[0].startswith(".") and _matches(pattern, names[1:],
                                                                                                  below))
    return ((not names[0].startswith(".") or pattern[0].startswith(".")) and fnmatch.fnmatchcase(names[0], pattern[0])
            and _matches(pattern[1:], names[1:], below))


def _named_inside(path: Path, arguments: list[str]) -> bool:
    """A folder inside one named, named itself ("club/ club/juniors/"), is searched: not "left out", as it was said.
    A link to a folder is itself only when named by its own name, not by where it leads (``loop -> .``)."""
    import os
    if not path.is_dir():
        return False
    if path.is_symlink():
        return any(os.path.abspath(a) == os.path.abspath(path) for a in arguments)
    return any(Path(a).is_dir() and Path(a).resolve() == path.resolve() for a in arguments)


def _near_folder(path: Path) -> str:
    """"; did you mean club/?" for a path a letter or two from a folder beside it, else ""."""
    import difflib
    try:
        folders = [p.name for p in path.parent.iterdir() if p.is_dir() and not p.name.startswith(".")]
    except OSError:
        return ""
    near = difflib.get_close_matches(path.name, folders, n=1, cutoff=0.8)
    return f"; did you mean {path.parent / near[0]}/?" if near else ""


def _matching(pattern: str, known: set[str]) -> list[Path]:
    """The design, mesh and .ork files (``known`` suffixes) a glob matches, in order."""
    return sorted(p for p in _globbed(pattern)[0] if p.is_file() and p.suffix.lower() in known)


def _other_case(pattern: str, known: set[str]) -> str:
    """For a glob that matches nothing as typed but would ignoring case ('class/*.stl' and ROCKET.STL: a
    Windows or macOS habit), how many it would match; else ""."""
    if "[" in pattern:
        return ""
    anycase = "".join(f"[{c.lower()}{c.upper()}]" if c.isalpha() else c for c in pattern)
    found = _matching(anycase, known)
    return (f" (names are case-sensitive here: {len(found)} file{'s' if len(found) > 1 else ''} would match "
            f"ignoring case, such as {found[0]})") if found else ""


def report_names(files: list[Path], folder: Path, keep=()) -> list[Path]:
    """One report path per file in ``folder``: ``<stem>.pdf``; where stems repeat, so no report replaces another,
    the folder's name before it for a file of the same name in another folder (``b-alpha.pdf``), else the suffix
    after it (``alpha-stl.pdf``), and then a number; stems that differ only in case repeat (``ROCKET.STL`` and
    ``rocket.stl`` would be one report on Windows' and macOS' file systems). ``keep``: the names of files in
    ``folder`` no report may replace (a student's own ``Ivy.pdf``, not a windtunnel report), taken likewise."""
    from ..outputs import NAME_MAX, fitted

    most = NAME_MAX - len(".pdf") - 4    # a long stem cut to fit with ".pdf" and a "-N" (it was "File name too long")
    names, seen = [], set()
    taken = {name[:-len(".pdf")].casefold() for name in keep if name.lower().endswith(".pdf")}
    for f in files:
        same_name = f.name.casefold() in seen
        seen.add(f.name.casefold())
        other = f"{f.parent.name}-{f.stem}" if same_name and f.parent.name else f"{f.stem}-{f.suffix.lstrip('.')}"
        for candidate in (fitted(f.stem, most), fitted(other, most)):
            if candidate.casefold() not in taken:
                break
        else:
            n = 2
            while f"{candidate}-{n}".casefold() in taken:
                n += 1
            candidate = f"{candidate}-{n}"
        taken.add(candidate.casefold())
        names.append(folder / f"{candidate}.pdf")
    return names


def run_chunk(items: list[tuple[int, str, str | None]], options: BatchOptions) -> list[dict]:
    """Rows for ``items`` [(index, file, report path or None)]; a failing file's row holds its error."""
    return [{"index": i, **file_row(Path(f), Path(r) if r else None, options)} for i, f, r in items]


def file_row(path: Path, report: Path | None, options: BatchOptions) -> dict:
    from ..inputs import load
    from ..inputs import MESH_SUFFIXES
    from ..plausibility.size import refuse_implausible
    from .assess import assess_file, with_own_launch, with_saved_rod, with_saved_wind
    from .rows import analysis_row, failure

    cell, others = "", None   # (others: None for a report that is no .ork's)
    try:
        given = options.mesh if path.suffix.lower() in MESH_SUFFIXES else {}
        if options.motors:   # analyze's own judgement of FILE --motor M (its other .ork configurations not flown on M)
            rocket, result, motor = on_motor(path, given, options)
            return _with_report({"name": rocket.name, **analysis_row(result), "motor": motor,
                                 "warning_text": warning_text(result)}, path, report, given, options, "")
        rocket = load(path, **given)
        refuse_implausible(rocket, str(path), "units" in given)   # what analyze refuses is this row's error
        if path.suffix.lower() == ".toml":   # a design's own [launch] rail and site, as analyze
            from ..inputs.design.launch import launch_conditions
            options = with_own_launch(options, launch_conditions(path))
        result = assess_file(path, rocket, options)   # a staged design's staged, as analyze's
        if path.suffix.lower() == ".ork":   # and, as analyze, in its saved simulation's wind too
            result = with_saved_wind(path, rocket, result, options)
            result = with_saved_rod(path, rocket, result, options)   # and from its saved rod, where shorter
            # its other motor configurations of another go / no-go, judged as analyze --all-configs judges them
            from ..judging.configs import differing
            from ..judging.load import INPUT_OPTIONS
            cell, others = differing(path, result, dict.fromkeys(INPUT_OPTIONS), mach=options.mach,
                                     min_margin=options.min_margin, max_margin=options.max_margin, **options.typed)
    except Exception as exc:   # noqa: BLE001 — one bad file never stops the batch; rows.failure marks our bugs
        return {"name": "", "error": failure(exc)}
    row = {"name": rocket.name, **analysis_row(result), "warning_text": warning_text(result)}
    if cell:   # a warning of its row, counted with the others
        row["other_configurations"] = cell
        row["warning_count"] += 1
    return _with_report(row, path, report, given, options, others)


def warning_text(result) -> str:
    """A row's warnings in words, so a teacher sees why without rerunning the file: the reader's and analyze's own
    (``result.warnings``, the ``warning_count``), then each check that warns, by name (``warned_checks``), as
    analyze prints them, joined by " | " ("" for none)."""
    checks = [f"{c.name}: {c.message}" for c in result.checks if c.status == "warn"]
    return " | ".join([*result.warnings, *checks])


def _with_report(row: dict, path: Path, report: Path | None, given: dict, options: BatchOptions, others) -> dict:
    """``row`` with its report written (its path in ``report``), or the report's failure as its error."""
    from .rows import failure
    if report is not None:
        try:   # as report -o refuses a read-only report, a folder of that name, …: this row's error
            write_report(path, report, given, options, others)
            row["report"] = str(report)
        except Exception as exc:   # noqa: BLE001
            row["error"] = f"report: {failure(exc)}"
    return row


def on_motor(path: Path, given: dict, options: BatchOptions):
    """(the Rocket of ``path`` on the batch's --motor, its Analysis, the row's ``motor`` cell) as ``analyze FILE
    --motor M`` loads (motor_choice.motored: the one resolver and placing) and judges it (analyze.judged: its
    design's [launch], an .ork's saved wind, a staged file's stages); the cell names the motor flown and the file's
    own one it replaces."""
    from ..judging.analysis import judged
    from ..judging.load import INPUT_OPTIONS
    from ..motor_choice import motored
    from ..inputs import MESH_SUFFIXES, load, staged
    from ..plausibility.size import refuse_implausible
    rocket = motored(path, given, options.motors)
    refuse_implausible(rocket, str(path), "units" in given)
    inputs = {name: given.get(name) for name in INPUT_OPTIONS}
    result, _ = judged(path, rocket, inputs, options.motors, mach=options.mach,
                       min_margin=options.min_margin, max_margin=options.max_margin, **options.typed)
    cell = " ".join(options.motors)
    if path.suffix.lower() in MESH_SUFFIXES:   # (a bare mesh carries none: batch pairs it with no --with file)
        return rocket, result, cell
    if staged.flies_staged(path):
        return rocket, result, f"{cell}, in place of the file's own motors"
    own = load(path).motor
    if own is not None and _named(own) != _named(rocket.motor):
        cell += f", in place of the file's {_named(own)}"
    return rocket, result, cell


def _named(mount) -> str:
    """A motor mount's motor as a row names it: "C6-5" (its designation alone where it has no delay)."""
    return mount.motor.designation + ("" if mount.delay is None else f"-{mount.delay:g}")


def write_report(path: Path, report: Path, mesh: dict, options: BatchOptions, others: str | None = None) -> None:
    """The report of ``path`` that ``windtunnel report`` writes with the batch's options (``mesh``: the mesh
    options given, for a mesh), into ``report``: the same judgement and context (each flight configuration's
    page, an .ork's stored simulation beside ours and its notes), its record of how it was made that command;
    ``others``: its row's sentence of the .ork's other configurations (report.judged's), not judged twice."""
    from ..judging.load import INPUT_OPTIONS, load_input
    from ..outputs import check_target
    from ..present import report as report_mod
    from ..present.report_file import judged
    check_target(report, "--report-dir", (path,))
    inputs = {name: mesh.get(name) for name in INPUT_OPTIONS}
    path, rocket = load_input(str(path), **inputs, motor_specs=options.motors)
    given = {"mach": options.mach, "min_margin": options.min_margin, "max_margin": options.max_margin,
             **options.typed}
    result, context = judged(path, rocket, inputs, options.motors, given, options.report_lines.get(str(report), ""),
                             others)
    report_mod.write(result, report, paper=options.paper, context=context)

