"""Inputs: every file format becomes the same ``Rocket``."""
from __future__ import annotations

import shlex
from pathlib import Path

from ..errors import InputError
from ..model import Rocket

MESH_SUFFIXES = {".stl", ".obj", ".ply", ".3mf", ".off", ".glb", ".gltf"}
MOTOR_SUFFIXES = {".eng": "a RASP thrust curve", ".rse": "a RockSim thrust curve"}
OPTION = {"extras": "--with"}     # a loader option by the command-line option that gives it, where they differ


def load(path: str | Path, **options) -> Rocket:
    """Read a design file (.toml), a mesh (.stl, …) or an OpenRocket file (.ork) into a ``Rocket``.

    ``options`` go to the mesh reader (units, axis, nose, material, density, …).

        >>> import windtunnel
        >>> rocket = windtunnel.load("examples/alpha.toml")
        >>> round(windtunnel.load("meshes/alpha.stl", material="PLA").length, 3)   # m
        0.27
    """
    path = Path(path)
    suffix = path.suffix.lower()
    _held(options, str(path))
    if not path.exists():
        from .files import missing
        raise InputError(str(path), "", missing(path))
    ork_only, staged = {"stage", "config", "motors"}, {"stage", "motors"}   # a design file has stages too
    mesh_only = set(options) - ork_only
    for key in sorted(ork_only & set(options)):
        if suffix != ".ork" and not (suffix == ".toml" and key in staged):
            raise InputError(str(path), f"--{key.rstrip('s')}", "applies to OpenRocket (.ork) files only"
                             if key == "config" else "applies to OpenRocket (.ork) and design (.toml) files only")
    if "config" in options and suffix == ".ork":
        from .ork.motor import config_text
        options = {**options, "config": config_text(options["config"], str(path))}
    if suffix not in MESH_SUFFIXES and mesh_only:
        key = sorted(mesh_only)[0]
        raise InputError(str(path), OPTION.get(key, f"--{key}"), "applies to mesh input only (.stl, .3mf, .obj, .ply)")
    if suffix in MESH_SUFFIXES | {".toml", ".ork"}:
        try:
            return _read(path, suffix, options)
        except InputError as exc:   # refused: a file of another kind under this name is said to be one
            raise _with_kind_named(exc, path) from None
    from .files import added_txt
    if not path.is_file():   # /dev/null, a folder, a FIFO: no file type to name
        import stat
        mode = path.stat().st_mode
        kind = "a folder" if stat.S_ISDIR(mode) else "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) \
            else "not a regular file"
        raise InputError(str(path), "", f"is {kind}: give a design .toml, a mesh or an OpenRocket .ork file")
    if suffix in MOTOR_SUFFIXES:   # a motor's thrust curve given where the rocket goes
        raise motor_file_refused(path)
    if suffix == ".rkt":   # RockSim's design: OpenRocket imports it, as one renamed .ork (ork/container)
        raise InputError(str(path), "", "is a RockSim design (.rkt), which windtunnel does not read: open it in "
                                        "OpenRocket and save it as .ork")
    if suffix == ".zip" and (inside := _zipped_inputs(path)):   # Windows' "Send to > Compressed folder" of one
        raise InputError(str(path), "", f"is a zip archive holding {inside}: unzip it and give that file")
    raise InputError(str(path), "", f"unknown file type {suffix!r} (expected a design .toml, a mesh "
                                    f"{', '.join(sorted(MESH_SUFFIXES))} or an OpenRocket .ork)"
                                    + added_txt(path, MESH_SUFFIXES | {".toml", ".ork"}))


LOAD_OPTIONS = ("units", "axis", "nose", "material", "density", "wall", "infill", "mass", "extras", "stage", "config",
                "motors")   # the readers' (mesh, design, .ork): the input options, and the motors replacing a stage's


def _held(options: dict, file: str) -> None:
    """``load``'s options held as the commands' input options hold them (by their rules, option_rules: --units'
    lengths, --axis' and --nose's choices, --infill's 0–100, --stage from 1), in the options' names: a
    ``units="furlong"`` failed with a KeyError, a misspelt option with a TypeError."""
    given = {k: v for k, v in options.items() if v is not None}
    if not given:
        return
    from ..api_args import option, unknown
    try:
        unknown(given, LOAD_OPTIONS, "load")
        for name, rule in (("units", "length_unit"), ("axis", "axis"), ("nose", "nose"), ("infill", "infill"),
                           ("stage", "stage")):
            if name in given:
                options[name] = option(rule, given[name], f"--{name}")
    except InputError as exc:   # (the file named, as the readers' own refusals name it)
        raise InputError(file, exc.field, exc.message) from None


def motor_file_refused(path: Path) -> InputError:
    """The refusal of a motor file (.eng, .rse) given where a rocket goes, saying where it goes instead."""
    typed = shlex.quote(str(path))   # (as typed, from where the user is: the name alone reads a bundled motor)
    return InputError(str(path), "", f"is a motor file ({MOTOR_SUFFIXES[path.suffix.lower()]}), not a rocket: give it "
                                     f"to a design with --motor (windtunnel analyze DESIGN --motor {typed}), or list "
                                     f"its motors (windtunnel motors {typed})")


def _read(path: Path, suffix: str, options: dict) -> Rocket:
    if suffix == ".toml":
        from . import design
        return design.load(path, **options)
    if suffix in MESH_SUFFIXES:
        from .mesh import load as mesh_load
        return mesh_load(path, **options)
    from .ork import load as ork_load
    return ork_load(path, **options)


def _with_kind_named(exc: InputError, path: Path) -> InputError:
    """``exc`` of reading ``path``, with what the file looks like where that is another input than its name says
    (an OBJ named .stl: "…; it looks like an OBJ mesh: name it .obj", file_kind.misnamed); else ``exc`` itself."""
    if type(exc) is not InputError or exc.file != str(path) or "name it ." in exc.message:
        return exc
    import stat

    from .file_kind import misnamed
    from .files import MAX_BYTES
    what = "design file" if path.suffix.lower() == ".toml" else "OpenRocket file" if path.suffix.lower() == ".ork" \
        else "mesh file"
    try:
        info = path.stat()
        # a FIFO or a device is never opened for a hint (it would block), nor a file over its reader's limit
        if not stat.S_ISREG(info.st_mode) or info.st_size > MAX_BYTES[what]:
            return exc
        size = info.st_size
        with path.open("rb") as fh:
            head = fh.read(4096)
            if head.startswith(b"PK") and size <= 64 * 2**20:   # a zip lists what it holds at its end
                head += fh.read()
        hint = misnamed(head, str(path), size)
    except OSError:
        return exc
    return InputError(exc.file, exc.field, exc.message + hint) if hint else exc


def stage_count(path: str | Path, config: str | None = None) -> int:
    """How many stages a design file ([[stage]] groups) or an .ork has (those its motor configuration ``config``
    flies, None: the default's); 1 for a mesh or a single stage."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".toml" and path.is_file():
        from .design_stages import count
        return max(count(path), 1)
    if suffix != ".ork":
        return 1
    from .ork import container
    from .ork.load import flown_stages
    return max(flown_stages(container.parse(path), config), 1)


def _zipped_inputs(path: Path) -> str:
    """The names of the inputs windtunnel reads (.ork, .toml, meshes) in the zip archive ``path``, else ""."""
    import zipfile
    try:
        with zipfile.ZipFile(path) as archive:
            names = [n for n in archive.namelist() if Path(n).suffix.lower() in MESH_SUFFIXES | {".toml", ".ork"}]
    except (zipfile.BadZipFile, OSError, ValueError):
        return ""
    return ", ".join(names[:3]) + (" …" if len(names) > 3 else "")
