"""Mesh files → a triangle soup: an (n, 3, 3) float32 array in the file's own units.

Binary STL is read straight into numpy (no vertex merging); ASCII STL is parsed token by token with
numpy, and so is a plain 3MF (one mesh object, no transforms); OBJ and PLY by their own readers (``obj``,
``ply``: polygons, negative indices, binary PLY with mixed face sizes); a 3MF with components, transforms
or several model parts, and the other formats (OFF, glTF), through trimesh. Every 3MF is checked first
(``threemf``: its model part, build and transforms; print supports left out). ``declared_unit`` gives the
unit a file declares (3MF's ``unit``). Every malformed file is an ``InputError``.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ...errors import InputError
from .. import files
from ..file_kind import without_bom
from . import obj as mesh_obj, ply as mesh_ply, threemf
from .obj import shown_line

STL_RECORD = np.dtype([("normal", "<f4", (3,)), ("vertices", "<f4", (3, 3)), ("attribute", "<u2")])
HEADER = 84  # 80-byte header + uint32 triangle count
# The most triangles read: a fine CAD export of a model rocket is ~10⁵; 2·10⁶ keeps the reader's and the
# recognition's working arrays well below 1 GB (a float32 triangle is 36 bytes, its working copies ~10×).
MAX_TRIANGLES = 2_000_000
MAX_UNZIPPED = 128 * 1024 * 1024    # a zipped mesh (3MF) inflates to at most this, the cap of an .ork


OWN_READERS = {".obj": ("OBJ", mesh_obj.read), ".ply": ("PLY", mesh_ply.read)}


def read(path: Path) -> tuple[np.ndarray, str, list[str]]:
    """(triangles, format name, warnings)."""
    file = str(path)
    _text_over_the_cap(path, file)
    data = files.read_bytes(path, "mesh file")
    if path.suffix.lower() == ".stl":
        triangles, fmt, warnings = _stl(data, file)
    elif path.suffix.lower() in OWN_READERS:
        name, reader = OWN_READERS[path.suffix.lower()]
        files.refuse_disguised(data, file, "mesh file")
        triangles, fmt, warnings = reader(without_bom(data), file, MAX_TRIANGLES), name, []
    else:
        suffix = path.suffix.lower()
        if data.startswith(b"PK"):       # 3MF is a zip: inflate it under the cap before anyone else does
            data = _unzipped_checked(data, file)
        elif suffix == ".3mf":           # (3MF core specification §2: an OPC package, a zip archive)
            raise InputError(file, "", "is not a 3MF package (a 3MF file is a zip archive, and this one is not): "
                             "export it again as 3MF")
        notes: list[str] = []
        simple = None
        if suffix == ".3mf":
            data, notes, text, parts = threemf.checked(data, file, MAX_UNZIPPED)
            simple = threemf.simple(text, parts)
        triangles, fmt, warnings = (simple, "3MF", []) if simple is not None else _other(data, suffix, file)
        warnings[:0] = notes
    _check_count(len(triangles), file)
    if len(triangles) == 0:     # each reader refuses its own empty file; this is the last guard
        raise InputError(file, "", "the file holds no triangles")
    return _without_needles(_without_duplicates(triangles, warnings), warnings), fmt, warnings


TEXT_START = 256   # bytes read first of a mesh over the cap: a text one starts "solid" or "ply" within them


def _text_over_the_cap(path: Path, file: str) -> None:
    """Refuse a text mesh (ASCII STL, ASCII PLY) past the mesh file's byte cap saying what a binary STL of it, 50
    bytes a triangle, would weigh, and so whether it would be read: the cap's refusal alone (a 1.37 M-triangle
    ASCII STL, 308 MB) did not say that the same mesh as binary STL (68 MB) is. Its triangles are counted from the
    first MB (ASCII STL: its facets) or the header (PLY: its faces, triangles at the least); else the cap says."""
    limit = files.MAX_BYTES["mesh file"]
    try:
        size = path.stat().st_size
        if size <= limit or path.suffix.lower() not in (".stl", ".ply"):
            return
        with path.open("rb") as fh:
            start = fh.read(TEXT_START)   # (a binary file's first bytes settle it: no MB of it read to refuse it)
            if not without_bom(start).lstrip().lower().startswith((b"solid", b"ply")):
                return
            head = without_bom(start + fh.read(files.CHUNK - TEXT_START))
    except OSError:
        return   # (read_bytes says why)
    if path.suffix.lower() == ".stl":
        if not head.lstrip()[:5].lower() == b"solid" or not (facets := head.lower().count(b"endfacet")):
            return
        kind, triangles = "ASCII STL", round(facets * size / len(head))
    else:
        header = head.split(b"end_header", 1)[0]
        faces = re.search(rb"^element\s+face\s+(\d+)", header, re.M)
        if not re.search(rb"^format\s+ascii", header, re.M) or faces is None:
            return
        kind, triangles = "ASCII PLY", int(faces.group(1))
    binary = HEADER + STL_RECORD.itemsize * triangles
    said = f"is larger than {limit // files.MB} MB, the limit for a mesh file; refused: as {kind} of about " \
           f"{triangles:,} triangles, the same mesh as binary STL is about {binary / files.MB:.2g} MB"
    if binary > limit or triangles > MAX_TRIANGLES:
        raise InputError(file, "", f"{said}, past the limit too (or more than the {MAX_TRIANGLES:,} triangles "
                                   "read): decimate the mesh in the CAD tool")
    raise InputError(file, "", f"{said}, which would be read: export it as binary STL")


def _without_needles(triangles: np.ndarray, warnings: list[str]) -> np.ndarray:
    """The triangles with those two of whose corners are the same point dropped, and a warning. Such a needle
    (a, b, b) has no area and no volume, and its own edges a-b and b-a pair with each other, so it closes nothing and
    opens nothing; but it shared no edge with the rest, so each was a shell of its own: 2,006 of them written into
    dom_rocket_seated (an exporter's poles and seams) refused it as "1,926 separate shells"."""
    t = triangles
    needle = (t[:, 0] == t[:, 1]).all(axis=1) | (t[:, 1] == t[:, 2]).all(axis=1) | (t[:, 2] == t[:, 0]).all(axis=1)
    if not needle.any() or needle.all():
        return triangles
    warnings.append(f"{int(np.count_nonzero(needle)):,} triangles with two corners at the same point (no area) "
                    "were dropped")
    return triangles[~needle]


def _without_duplicates(triangles: np.ndarray, warnings: list[str]) -> np.ndarray:
    """The triangles with exact copies (the same three corners in the same order) dropped, and a warning.

    A copied body doubles its volume integral and, with every copy spanning the same stations, multiplies
    the recognition's work (2M copies of a cylinder's 96 triangles took 15 GB). Distinct hashes prove
    distinct triangles, so the exact comparison runs only for a mesh that has a collision. Copies whose dropping
    would open a closed mesh stay: the faces where two shells meet, one of them wound inside out."""
    rows = np.ascontiguousarray(triangles).reshape(len(triangles), -1)
    words = rows.view(np.uint32)
    keys = np.zeros(len(rows), np.uint64)
    for j in range(9):      # column by column: one n-long temporary, not an (n, 9) one
        keys += words[:, j].astype(np.uint64) * np.uint64((j + 1) * 0x9E3779B97F4A7C15 % 2**64)
    if len(np.unique(keys)) == len(keys):
        return triangles
    _, first = np.unique(rows.view(np.dtype((np.void, rows.itemsize * 9))).ravel(), return_index=True)
    if len(first) == len(triangles):
        return triangles
    kept = triangles[np.sort(first)]
    from .solid import closure
    if closure(triangles).closed and not closure(kept).closed:
        return triangles    # one shell's face written over another's (a nose inside out on the tube): both stay
    warnings.append(f"{len(triangles) - len(first):,} duplicate triangles (exact copies) were dropped")
    return kept


def _check_count(count: int, file: str) -> None:
    if count > MAX_TRIANGLES:
        raise InputError(file, "", f"{count:,} triangles is more than the {MAX_TRIANGLES:,} read (memory); "
                                   "decimate the mesh in the CAD tool")


def unit_declared(unit: str) -> str:
    """How the file wrote the unit it declares (``declared_unit``'s answer): 3MF's ``unit="micron"``."""
    return f'unit="{next(k for k, v in threemf.UNITS.items() if v == unit)}"'


def declared_unit(path: Path) -> str | None:
    """The length unit the file itself declares (3MF), as our unit name; None when it declares none."""
    if path.suffix.lower() != ".3mf":
        return None
    return threemf.unit(files.read_bytes(path, "mesh file"), str(path), MAX_UNZIPPED)


def _stl(data: bytes, file: str) -> tuple[np.ndarray, str, list[str]]:
    warnings: list[str] = []
    if len(data) >= HEADER:
        count = int(np.frombuffer(data, "<u4", 1, 80)[0])
        expected = HEADER + STL_RECORD.itemsize * count
        if len(data) == expected:
            _check_count(count, file)
            if count == 0:      # 84 bytes: a header and nothing after it (whatever its first word says)
                raise InputError(file, "header", "binary STL without any facets (its triangle count is 0: "
                                                 "no triangles)")
            return _binary(data, count), "binary STL", warnings
    text = without_bom(data)    # an ASCII STL saved by a Windows editor
    head = text[:512].lstrip().lower()
    if head.startswith(b"solid") and (b"facet" in text[:4096].lower() or len(text) < 4096):
        return _ascii(text, file), "ASCII STL", warnings
    if len(data) < HEADER or len(data) < expected:   # no binary STL either (a padded one is read below)
        files.refuse_disguised(data, file, "mesh file")
    if len(data) < HEADER:
        raise InputError(file, "", f"not an STL file: {len(data)} bytes is shorter than a binary STL header "
                                   "and it is not ASCII STL")
    if _looks_like_text(data):
        raise InputError(file, "", "not an STL file: it is text but does not start with 'solid' "
                                   "followed by 'facet' records")
    held = (len(data) - HEADER) // STL_RECORD.itemsize
    if len(data) < expected:
        if expected > 2 * len(data) + 1000:
            raise InputError(file, "", f"not an STL file: as binary STL its header would claim {count} triangles, "
                                       f"far more than its {len(data)} bytes hold, and it is not ASCII STL")
        raise InputError(file, "header", f"claims {count} triangles but the file holds only {held} "
                                         f"({len(data)} bytes; truncated?)")
    # Trailing bytes after the declared triangles: some exporters pad (zeros, or less than a triangle); use
    # what the header declares. Whole triangles of data after them are a count the exporter did not update.
    tail = data[expected:HEADER + STL_RECORD.itemsize * held]
    if tail.strip(b"\0"):
        raise InputError(file, "header", f"claims {count} triangles but the file holds {held} "
                                         f"({len(data)} bytes; a broken export: its triangle count was not updated)")
    warnings.append(f"{len(data) - expected} bytes after the {count} triangles the header declares were ignored")
    return _binary(data[:expected], count), "binary STL", warnings


def _looks_like_text(data: bytes) -> bool:
    sample = data[:1024]
    return all(32 <= b < 127 or b in (9, 10, 13) for b in sample)


def _binary(data: bytes, count: int) -> np.ndarray:
    records = np.frombuffer(data, STL_RECORD, count, HEADER)
    return np.ascontiguousarray(records["vertices"])   # one copy out of the 50-byte records: fast access after


_NUMBER = rb"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:nan|inf(?:inity)?)"
_VERTEX = re.compile(rb"vertex\s+(" + _NUMBER + rb")\s+(" + _NUMBER + rb")\s+(" + _NUMBER + rb")", re.I)
# STL's words are separated by any whitespace (a tab, two spaces, a line end), as exporters write them
_FACET = re.compile(rb"facet\s+normal")


_LINE_END = re.compile(rb"\r\n|\r|\n")
_LAST_LINE = 4096   # bytes: the closing line of an ASCII STL, its solid's name included, is shorter


def _ascii(data: bytes, file: str) -> np.ndarray:
    """ASCII STL: every ``vertex x y z`` line, three to a facet."""
    lower = data.lower()
    facets = len(_FACET.findall(lower))
    _check_count(facets, file)
    found = _VERTEX.findall(data)
    if not found and facets == 0:
        raise InputError(file, "", "ASCII STL without any facets (no triangles)")
    if len(found) != 3 * facets or lower.count(b"vertex") != len(found):
        raise _malformed_line(data, file) or InputError(
            file, "", f"malformed ASCII STL: {facets} facets but {len(found)} readable vertex lines (each facet needs "
                      "3 'vertex x y z' lines)")
    # (\n, \r\n or a classic Mac's lone \r: a line end each, as _malformed_line and OBJ's reader read them)
    last = _LINE_END.split(lower.rstrip()[-_LAST_LINE:])[-1].strip()
    if not last.startswith(b"endsolid"):   # cut short between whole facets: it read as an open or partial rocket
        raise InputError(file, f"line {len(data.rstrip().splitlines())}",
                         f"truncated ASCII STL: the file ends after {facets} whole facets with no closing 'endsolid' "
                         "line (cut short in the export or the copy?); export it again")
    try:
        values = np.array(found, dtype=np.float64)
    except ValueError:
        raise InputError(file, "", "malformed ASCII STL: a vertex coordinate is not a number") from None
    return values.reshape(-1, 3, 3).astype(np.float32)


_VERTEX_LINE = re.compile(rb"\s*vertex\s+(?:" + _NUMBER + rb")\s+(?:" + _NUMBER + rb")\s+(?:" + _NUMBER + rb")\s*",
                          re.I)


def _malformed_line(data: bytes, file: str) -> InputError | None:
    """The error naming the first line of an ASCII STL that the whole-file reading could not count: a vertex line
    with no x, y and z numbers, a facet without 3 vertex lines (as OBJ's errors name theirs), or the facet the file
    ends inside (truncated); None if none is."""
    facet, corners, whole = None, 0, 0   # (the line the open facet starts at, its vertex lines so far; facets ended)
    for number, line in enumerate(data.splitlines(), 1):   # (\n, \r\n or \r: one line end each, as OBJ's)
        word = line.split()[0].lower() if line.split() else b""
        if word == b"vertex":
            if re.match(rb"\s*vertex\s+[-+]?\d*,\d", line, re.I):
                return InputError(file, f"line {number}", "malformed ASCII STL: its coordinates are written with "
                                                          "decimal commas: STL takes decimal points; export with '.' "
                                                          "as the decimal separator")
            if not _VERTEX_LINE.fullmatch(line):
                return InputError(file, f"line {number}", f"malformed ASCII STL: a vertex needs x, y and z as "
                                                          f"numbers (got {shown_line(line)})")
            corners += 1
        elif word in (b"facet", b"endfacet", b"endsolid") and facet is not None and corners != 3:
            return InputError(file, f"line {facet}", f"malformed ASCII STL: this facet has {corners} 'vertex x y z' "
                                                     "lines; a facet needs 3")
        if word in (b"facet", b"endfacet", b"endsolid"):
            facet, corners = (number, 0) if word == b"facet" else (None, 0)
            whole += word == b"endfacet"
    if facet is not None:   # the file ends inside a facet: cut short, as a binary one whose header claims more
        return InputError(file, f"line {facet}", f"truncated ASCII STL: the file ends inside this facet, after "
                                                 f"{whole} whole ones, with no 'endfacet' or 'endsolid' (cut short in "
                                                 "the export or the copy?); export it again")
    return None


def _other(data: bytes, suffix: str, file: str) -> tuple[np.ndarray, str, list[str]]:
    """Through trimesh (a 3MF already inflated under the cap by ``read``). What trimesh logs as a warning
    is ours to say, not its logger's (which would print it on stderr): an object the build names but the
    file does not hold is an error (a part of the rocket missing), anything else a warning."""
    import io
    import logging

    import trimesh

    said: list[str] = []
    handler = logging.Handler(logging.WARNING)
    handler.emit = lambda record: said.append(record.getMessage())
    logger = logging.getLogger("trimesh")
    logger.addHandler(handler)
    propagate, logger.propagate = logger.propagate, False
    # a .gltf keeps its data in the .bin files its buffers name, beside it (Blender's "glTF Separate"): read from
    # bytes, trimesh found none ("TypeError: 'NoneType' object is not subscriptable")
    beside = {"resolver": trimesh.resolvers.FilePathResolver(Path(file).parent)} if suffix == ".gltf" else {}
    try:
        mesh = trimesh.load(io.BytesIO(data), file_type=suffix[1:], force="mesh", process=False, **beside)
        faces = np.asarray(getattr(mesh, "faces", np.empty((0, 3))))
        vertices = np.asarray(getattr(mesh, "vertices", np.empty((0, 3))))
    except FileNotFoundError as exc:   # (only a resolver opens files: a .gltf's buffer)
        raise InputError(file, "", f"its buffer file '{exc}' is not beside it: a .gltf keeps its data in the .bin "
                                   "files it names; copy them with it, or export one .glb") from None
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise InputError(file, "", f"cannot read {suffix} mesh ({type(exc).__name__}: {exc})") from None
    finally:
        logger.removeHandler(handler)
        logger.propagate = propagate
    missing = [m for m in said if "included but not defined" in m]
    if missing:
        raise InputError(file, "", f"names an object it does not hold ({missing[0]}): a part of the model is "
                                   "missing from the file")
    if faces.size == 0:
        raise InputError(file, "", "the file holds no triangles")
    _check_count(len(faces), file)
    if faces.min() < 0 or faces.max() >= len(vertices):
        bad = int(np.flatnonzero((faces < 0).any(axis=1) | (faces >= len(vertices)).any(axis=1))[0])
        raise InputError(file, f"face {bad}", f"refers to a vertex that does not exist (the file has "
                                              f"{len(vertices)} vertices)")
    notes = [f"reading the {suffix[1:].upper()} file: {m}" for m in said]
    return vertices[faces].astype(np.float32), f"{suffix[1:].upper()} (via trimesh)", notes


def _unzipped_checked(data: bytes, file: str) -> bytes:
    """``data`` once every member of the zip has inflated within ``MAX_UNZIPPED`` in total (counted while
    inflating, not trusted from the zip's header); a damaged or encrypted archive is an ``InputError``."""
    import io
    import zipfile
    import zlib

    try:
        with zipfile.ZipFile(io.BytesIO(data)) as archive:
            left = MAX_UNZIPPED
            for info in archive.infolist():
                if info.flag_bits & 0x1:
                    raise InputError(file, info.filename, "is encrypted (password-protected zip); refused")
                with archive.open(info) as member:
                    left -= len(files.read_capped(member, left, file, info.filename, MAX_UNZIPPED))
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError, NotImplementedError) as exc:
        raise InputError(file, "zip", f"corrupt or truncated zip archive ({exc})") from None
    return data
