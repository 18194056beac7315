"""Wavefront OBJ → a triangle soup, as CAD tools write it (the OBJ specification, Wavefront 1992, Appendix B).

Read: ``v x y z`` (a fourth weight or vertex colours after it ignored) and ``f`` faces of three or more
corners ``v``, ``v/vt``, ``v//vn`` or ``v/vt/vn``, positive (1-based) or negative (relative to the vertices
read so far) indices, polygons triangulated (``polygons``). Every object and group (``o``, ``g``) is part
of the one body. Ignored: normals and texture coordinates (the geometry is the vertices), materials
(``mtllib``, ``usemtl``: the file they name is never opened), smoothing groups, lines and points,
and any other statement a tool adds (a lower-case keyword).
"""
from __future__ import annotations

import re
import warnings

import numpy as np

from ... import units
from ...errors import InputError
from . import polygons as mesh_polygons

IGNORED = {b"vn", b"vt", b"vp", b"o", b"g", b"s", b"mtllib", b"usemtl", b"l", b"p", b"cstype", b"deg", b"curv",
           b"surf", b"parm", b"end", b"mg", b"bevel", b"c_interp", b"d_interp", b"lod", b"shadow_obj",
           b"trace_obj", b"maplib", b"usemap"}
WORD = re.compile(rb"[a-z_]{1,16}")


def read(data: bytes, file: str, max_triangles: int) -> np.ndarray:
    """(n, 3, 3) float32 triangles of an OBJ file's ``data``; every malformed line an ``InputError``."""
    text = data.replace(b"\\\r\n", b" ").replace(b"\\\n", b" ")    # a trailing backslash continues a line
    text = text.replace(b"\r\n", b"\n").replace(b"\r", b"\n")      # one line ending, as splitlines reads them
    coords, flat, sizes = _bulk(text, max_triangles) or _line_by_line(text, file, max_triangles)
    count = len(coords)
    vertices = _numbers(coords, text, file).reshape(-1, 3)
    if int(flat.max()) >= count:           # a positive index may name a vertex given further down; none beyond
        number, bad = next((n, i) for n, words in _statements(text, b"f")
                           for i in (int(w.split(b"/", 1)[0]) for w in words[1:]) if i > count)
        raise InputError(file, f"line {number}", f"a face refers to vertex {bad}, but the file has only {count} "
                                                 "vertices")
    return vertices[mesh_polygons.triangulate(vertices, flat, sizes)].astype(np.float32)


_KEY = re.compile(rb"^[ \t]*([^\s#]+)", re.M)
_VERTEX = re.compile(rb"^[ \t]*v[ \t]+([^\s#]+[ \t]+[^\s#]+[ \t]+[^\s#]+)", re.M)
_FACE = re.compile(rb"^[ \t]*f[ \t]+([^\n#]*)", re.M)


def _bulk(text: bytes, max_triangles: int) -> tuple[list[bytes], np.ndarray, np.ndarray] | None:
    """(each vertex's "x y z", the faces' 0-based corners, their corner counts) of a plain file, read by
    whole-file patterns rather than line by line (a CAD export holds 10⁵–10⁶ faces); None for anything the
    line-by-line reading must see to say what is wrong or to count back: a statement not known, a vertex
    or face too short, a negative or zero index, more than the most triangles."""
    keys = _KEY.findall(text)
    if any(k not in IGNORED and k not in (b"v", b"f") and not WORD.fullmatch(k) for k in set(keys)):
        return None
    coords, faces = _VERTEX.findall(text), _FACE.findall(text)
    if not faces or len(coords) != keys.count(b"v") or len(faces) != keys.count(b"f"):
        return None
    sizes = np.fromiter(map(len, map(bytes.split, faces)), np.int64, len(faces))
    if sizes.min() < 3 or (sizes - 2).sum() > max_triangles or len(coords) > 3 * max_triangles:
        return None
    given = _vertex_numbers(b" ".join(faces))
    if given is None or len(given) != sizes.sum() or given.min() < 1:
        return None
    return coords, given - 1, sizes


def _line_by_line(text: bytes, file: str, max_triangles: int) -> tuple[list[bytes], np.ndarray, np.ndarray]:
    """As ``_bulk``, line by line: every malformed line an ``InputError`` naming it."""
    coords: list[bytes] = []          # each vertex's "x y z", one object a vertex (memory)
    faces: list[tuple[int, int, list[bytes]]] = []   # each face's (line, vertices read before it, corners)
    corners = 0
    for number, line in enumerate(text.splitlines(), 1):
        words = line.split(b"#", 1)[0].split()
        if not words:
            continue
        key = words[0]
        if key == b"v":
            if len(words) < 4:
                raise InputError(file, f"line {number}", f"a vertex needs x, y and z (got {shown_line(line)})")
            if len(coords) >= 3 * max_triangles:     # more than a triangle soup of the most triangles has
                raise InputError(file, f"line {number}", f"more than {3 * max_triangles:,} vertices (memory); "
                                                         "decimate the mesh in the CAD tool")
            coords.append(b" ".join(words[1:4]))
        elif key == b"f":
            if len(words) < 4:
                raise InputError(file, f"line {number}", f"a face needs at least 3 corners (got {shown_line(line)})")
            corners += len(words) - 3
            if corners > max_triangles:
                raise InputError(file, "", f"more than the {max_triangles:,} triangles read (memory); "
                                           "decimate the mesh in the CAD tool")
            faces.append((number, len(coords), words[1:]))
        elif key not in IGNORED and not WORD.fullmatch(key):        # another tool's own statement: skipped
            raise InputError(file, f"line {number}", f"not an OBJ line: {shown_line(line)}")
    if not faces:
        raise InputError(file, "", "the OBJ file has no faces ('f' lines): it holds no surface")
    return (coords, *_corners(faces, file))


def _corners(faces: list[tuple[int, int, list[bytes]]], file: str) -> tuple[np.ndarray, np.ndarray]:
    """(0-based vertex index of every face corner, face after face; each face's corner count): the vertex
    numbers of all faces parsed in one pass, a negative one counted back from the vertices read before its
    face. A face that is wrong is found again line by line (``_face``), to name its line."""
    sizes = np.fromiter((len(w) for _, _, w in faces), np.int64, len(faces))
    words = b" ".join(b" ".join(w) for _, _, w in faces)
    given = _vertex_numbers(words)
    if given is not None and len(given) == sizes.sum():
        seen = np.repeat(np.fromiter((n for _, n, _ in faces), np.int64, len(faces)), sizes)
        if not ((given == 0) | (given < -seen)).any():
            return np.where(given > 0, given - 1, seen + given), sizes
    for number, seen, corners in faces:
        _face(corners, seen, number, file)
    raise AssertionError("a face the bulk reading refused was read line by line")   # _face raised first


def _face(words: list[bytes], seen: int, number: int, file: str) -> None:
    """Raise the ``InputError`` naming line ``number`` if its face's corners are no vertex indices, or name a
    vertex that does not exist among the ``seen`` read so far."""
    line = b"f " + b" ".join(words)
    try:
        given = [int(word.split(b"/", 1)[0]) for word in words]
    except ValueError:
        raise InputError(file, f"line {number}", f"a face corner is not a vertex index: {shown_line(line)}") from None
    if 0 in given or min(given) < -seen:
        bad = next(i for i in given if i == 0 or i < -seen)
        raise InputError(file, f"line {number}", f"face refers to vertex {bad}, which does not exist "
                                                 f"({seen} vertices read so far)")


def _vertex_numbers(corners: bytes) -> np.ndarray | None:
    """The vertex numbers of face corners ("v", "v/vt", "v//vn", "v/vt/vn", whitespace between them), None
    if one is no whole number."""
    text = re.sub(rb"/\S*", b"", corners)
    return None if re.search(rb"[^\s0-9+-]", text) else _floats(text, np.int64)


def _numbers(coords: list[bytes], text: bytes, file: str) -> np.ndarray:
    """Every vertex's x y z, flat, parsed in one pass; a word that is no number is named, with its line in
    ``text`` (the file's), as every other malformed line is."""
    values = _floats(b" ".join(coords))
    if values is None:
        number, bad = next((n, w) for n, words in _statements(text, b"v") for w in words[1:4] if _floats(w) is None)
        comma = units.with_decimal_point(bad.decode("latin-1"))
        raise InputError(file, f"line {number}", f"a vertex coordinate is not a number: {shown_line(bad)}"
                                                 + (f" (a decimal comma: OBJ takes {comma}; export with '.' as the "
                                                    "decimal separator)" if comma else ""))
    if not np.isfinite(values).all():
        k = int(np.flatnonzero(~np.isfinite(values))[0]) // 3
        number = next(n for i, (n, _) in enumerate(_statements(text, b"v")) if i == k)
        raise InputError(file, f"line {number}", f"vertex {k + 1} has a NaN or infinite coordinate")
    return values


def _statements(text: bytes, key: bytes):
    """(line number, words) of each ``key`` statement of ``text``, in order, its lines counted as
    ``_line_by_line`` counts them: for the errors that name a line the bulk reading did not keep."""
    for number, line in enumerate(text.splitlines(), 1):
        words = line.split(b"#", 1)[0].split()
        if words and words[0] == key:
            yield number, words


def _floats(text: bytes, dtype=np.float64) -> np.ndarray | None:
    """The numbers of ``text`` (whitespace between them), None if it holds anything else, by numpy's rule
    throughout (a word Python's float reads and numpy does not, "1_0", is no number here either). An older
    numpy (1.26, which pyproject allows) only warns and stops short at such a word: the warning is the error."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        try:
            return np.fromstring(text, dtype=dtype, sep=" ")
        except (ValueError, DeprecationWarning):
            return None


def shown_line(text: bytes) -> str:
    shown = text.decode("utf-8", "replace").strip()
    return repr(shown if len(shown) <= 60 else shown[:57] + "...")
