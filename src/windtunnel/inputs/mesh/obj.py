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

from ...errors import InputError
from . import polygons as mesh_polygons

IGNORED = {b"vn", b"vt", b"vp", b"o", b"g", b"s", b"mtllib", b"usemtl", b"l", b"p", b"cstype", b"deg", b"curv",
           b"surf", b"parm", b"end", b"mg", b"bevel", b"c_interp", b"d_interp", b"lod", b"shadow_obj",
           b"trace_obj", b"maplib", b"usemap"}
WORD = re.compile(rb"[a-z_]{1,16}")


def read(data: bytes, file: str, max_triangles: int) -> np.ndarray:
    """(n, 3, 3) float32 triangles of an OBJ file's ``data``; every malformed line an ``InputError``."""
    text = data.replace(b"\\\r\n", b" ").replace(b"\\\n", b" ")      # a trailing backslash continues a line
    coords: list[bytes] = []          # each vertex's "x y z", one object a vertex (memory)
    faces: list[list[int]] = []
    corners = 0
    for number, line in enumerate(text.splitlines(), 1):
        words = line.split(b"#", 1)[0].split()
        if not words:
            continue
        key = words[0]
        if key == b"v":
            if len(words) < 4:
                raise InputError(file, f"line {number}", f"a vertex needs x, y and z (got {_shown(line)})")
            if len(coords) >= 3 * max_triangles:     # more than a triangle soup of the most triangles has
                raise InputError(file, f"line {number}", f"more than {3 * max_triangles:,} vertices (memory); "
                                                         "decimate the mesh in the CAD tool")
            coords.append(b" ".join(words[1:4]))
        elif key == b"f":
            face = _face(words[1:], len(coords), number, line, file)
            corners += len(face) - 2
            if corners > max_triangles:
                raise InputError(file, "", f"more than the {max_triangles:,} triangles read (memory); "
                                           "decimate the mesh in the CAD tool")
            faces.append(face)
        elif key not in IGNORED and not WORD.fullmatch(key):        # another tool's own statement: skipped
            raise InputError(file, f"line {number}", f"not an OBJ line: {_shown(line)}")
    count = len(coords)
    if not faces:
        raise InputError(file, "", "the OBJ file has no faces ('f' lines): it holds no surface")
    vertices = _numbers(coords, file).reshape(-1, 3)
    highest = max(max(f) for f in faces)
    if highest >= count:                   # a positive index may name a vertex given further down; none beyond
        raise InputError(file, "f", f"a face refers to vertex {highest + 1}, but the file has only {count} vertices")
    return vertices[mesh_polygons.triangulate(vertices, faces)].astype(np.float32)


def _face(words: list[bytes], seen: int, number: int, line: bytes, file: str) -> list[int]:
    """A face's 0-based vertex indices; a negative index counts back from the last vertex read so far."""
    if len(words) < 3:
        raise InputError(file, f"line {number}", f"a face needs at least 3 corners (got {_shown(line)})")
    try:
        given = [int(word.split(b"/", 1)[0]) for word in words]
    except ValueError:
        raise InputError(file, f"line {number}", f"a face corner is not a vertex index: {_shown(line)}") from None
    if 0 in given or min(given) < -seen:
        bad = next(i for i in given if i == 0 or i < -seen)
        raise InputError(file, f"line {number}", f"face refers to vertex {bad}, which does not exist "
                                                 f"({seen} vertices read so far)")
    return [i - 1 if i > 0 else seen + i for i in given]


def _numbers(coords: list[bytes], file: str) -> np.ndarray:
    """Every vertex's x y z, flat, parsed in one pass; a word that is no number is named."""
    values = _floats(b" ".join(coords))
    if values is None:
        bad = next(w for c in coords for w in c.split() if _floats(w) is None)
        raise InputError(file, "v", f"a vertex coordinate is not a number: {_shown(bad)}")
    if not np.isfinite(values).all():
        k = int(np.flatnonzero(~np.isfinite(values))[0]) // 3
        raise InputError(file, "v", f"vertex {k + 1} has a NaN or infinite coordinate")
    return values


def _floats(text: bytes) -> np.ndarray | None:
    """The numbers of ``text`` (whitespace between them), None if it holds anything else, by numpy's rule
    throughout (a word Python's float reads and numpy does not, "1_0", is no number here either). An older
    numpy (1.26, which pyproject allows) only warns and stops short at such a word: the warning is the error."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        try:
            return np.fromstring(text, dtype=np.float64, sep=" ")
        except (ValueError, DeprecationWarning):
            return None


def _shown(text: bytes) -> str:
    shown = text.decode("utf-8", "replace").strip()
    return repr(shown if len(shown) <= 60 else shown[:57] + "...")
