"""Stanford PLY → a triangle soup (the PLY format, Turk 1994): ASCII, binary little- and big-endian.

Read: the ``vertex`` element's ``x``, ``y``, ``z`` (of any numeric type) and the ``face`` element's
``vertex_indices`` (or ``vertex_index``) list, whatever its count and index types and however many corners
each face has (polygons triangulated by ``polygons``). Every other property (normals, colours, texture
coordinates, quality) and element (edges, materials) is read past and ignored.
"""
from __future__ import annotations

import itertools
import struct

import numpy as np

from ...errors import InputError
from ..files import is_number
from . import polygons as mesh_polygons

TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
         "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
         "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}
STRUCT = {"i1": "b", "u1": "B", "i2": "h", "u2": "H", "i4": "i", "u4": "I", "f4": "f", "f8": "d"}
FORMATS = {"ascii": None, "binary_little_endian": "<", "binary_big_endian": ">"}
INDEX_NAMES = ("vertex_indices", "vertex_index")
MAX_HEADER = 64 * 1024


class _Element:
    def __init__(self, name: str, count: int):
        self.name, self.count = name, count
        self.properties: list[tuple[str, str, str | None]] = []   # (name, value type, list count type or None)

    def fixed(self) -> bool:
        return all(count is None for _, _, count in self.properties)


def read(data: bytes, file: str, max_triangles: int) -> np.ndarray:
    """(n, 3, 3) float32 triangles of a PLY file's ``data``; every malformed file an ``InputError``."""
    order, elements, body = _header(data, file)
    if "vertex" not in elements or "face" not in elements:
        raise InputError(file, "header", "a PLY mesh needs a 'vertex' and a 'face' element")
    vertex, face = elements["vertex"], elements["face"]
    if not {"x", "y", "z"} <= {n for n, _, count in vertex.properties if count is None}:
        raise InputError(file, "header", "the 'vertex' element has no x, y and z numbers")
    index_name = next((n for n, kind, count in face.properties
                       if count is not None and n in INDEX_NAMES and kind[0] in "iu"), None)
    if index_name is None:
        raise InputError(file, "header", "the 'face' element has no 'vertex_indices' list of whole numbers")
    if face.count > max_triangles:
        raise InputError(file, "", f"{face.count:,} faces is more than the {max_triangles:,} triangles read "
                                   "(memory); decimate the mesh in the CAD tool")
    if order is None:
        columns, lines = _ascii(data, body, [elements[n] for n in elements], file)
    else:
        columns, lines = _binary(data, body, [elements[n] for n in elements], order, file), {}

    def row(name: str, k: int) -> tuple[str, str]:   # (the field, the words before the message) of a row
        return (f"line {lines[name][k]}", f"{name} {k} ") if name in lines else (f"{name} {k}", "")
    points = np.stack([np.asarray(columns["vertex"][a], dtype=np.float64) for a in "xyz"], axis=1)
    if not np.isfinite(points).all():
        field, which = row("vertex", int(np.flatnonzero(~np.isfinite(points).all(axis=1))[0]))
        raise InputError(file, field, f"{which}has a NaN or infinite coordinate")
    faces = columns["face"][index_name]
    sizes = np.fromiter(map(len, faces), np.int64, len(faces))
    if len(faces) == 0:
        raise InputError(file, "face", "the file has no faces: it holds no surface")
    if sizes.min() < 3:
        k = int(np.argmin(sizes))
        field, which = row("face", k)
        raise InputError(file, field, f"{which}has {sizes[k]} corners; a face needs at least 3")
    flat = np.fromiter(itertools.chain.from_iterable(faces), np.int64, int(sizes.sum()))
    bad = (flat < 0) | (flat >= len(points))
    if bad.any():
        first = int(np.flatnonzero(bad)[0])
        field, which = row("face", int(np.searchsorted(np.cumsum(sizes), first, side="right")))
        raise InputError(file, field, f"{which}refers to vertex {flat[first]}, which does not exist "
                                      f"(the file has {len(points)} vertices)")
    return points[mesh_polygons.triangulate(points, flat, sizes)].astype(np.float32)


def _header(data: bytes, file: str) -> tuple[str | None, dict[str, _Element], int]:
    """(byte order or None for ASCII, the elements in file order, where the body starts)."""
    end = data.find(b"end_header", 0, MAX_HEADER)
    if not data.startswith(b"ply") or end < 0:
        raise InputError(file, "header", "not a PLY file (it must start with 'ply' and have an 'end_header' line "
                                         "in its first 64 kB)")
    body = data.find(b"\n", end) + 1
    if body == 0:
        raise InputError(file, "header", "the file ends at its header: it holds no vertices or faces")
    lines = data[:end].decode("ascii", "replace").splitlines()
    order, elements, fmt = None, {}, None
    current: _Element | None = None
    for number, line in enumerate(lines[1:], 2):
        words = line.split()
        field = f"header line {number}"
        if not words or words[0] in ("comment", "obj_info"):
            continue
        try:
            if words[0] == "format" and words[1] in FORMATS:
                fmt, order = words[1], FORMATS[words[1]]
            elif words[0] == "element" and len(words) == 3 and words[1] not in elements:
                current = elements[words[1]] = _Element(words[1], int(words[2]))
                if current.count < 0:
                    raise InputError(file, field, f"element {words[1]!r} has a negative count")
            elif words[0] == "property" and current is not None and words[1] == "list" and len(words) == 5:
                current.properties.append((words[4], TYPES[words[3]], TYPES[words[2]]))
            elif words[0] == "property" and current is not None and len(words) == 3:
                current.properties.append((words[2], TYPES[words[1]], None))
            else:
                raise KeyError(line)
        except (IndexError, KeyError, ValueError):
            raise InputError(file, field, f"not a PLY header line (format, element, property, comment): "
                                          f"{line.strip()[:60]!r}") from None
    if fmt is None:
        raise InputError(file, "header", "no 'format' line")
    return order, elements, body


def _binary(data: bytes, at: int, elements: list[_Element], order: str, file: str) -> dict[str, dict]:
    out: dict[str, dict] = {}
    for element in elements:
        if not element.properties:
            out[element.name] = {}
        elif element.fixed():
            dtype = np.dtype([(n, order + t) for n, t, _ in element.properties])
            size = dtype.itemsize * element.count
            if at + size > len(data):
                _truncated(file, element)
            rows = np.frombuffer(data, dtype, element.count, at)
            out[element.name] = {n: rows[n] for n, _, _ in element.properties}
            at += size
        else:
            out[element.name], at = _binary_rows(data, at, element, order, file)
    return out


def _binary_rows(data: bytes, at: int, element: _Element, order: str, file: str) -> tuple[dict[str, list], int]:
    """An element with lists, row by row (a face's corner count can change from one to the next):
    (its values, where the next element starts)."""
    values: dict[str, list] = {n: [] for n, _, _ in element.properties}
    layout = [(values[name], struct.Struct(order + STRUCT[kind]), count and struct.Struct(order + STRUCT[count]))
              for name, kind, count in element.properties]
    try:
        for _ in range(element.count):
            for found, item, count in layout:
                if count is None:
                    found.append(item.unpack_from(data, at)[0])
                    at += item.size
                    continue
                n = count.unpack_from(data, at)[0]
                found.append(struct.unpack_from(f"{order}{n}{item.format[1:]}", data, at + count.size))
                at += count.size + n * item.size
    except struct.error:
        _truncated(file, element)
    return values, at


def _ascii(data: bytes, at: int, elements: list[_Element], file: str) -> tuple[dict[str, dict], dict]:
    """(the elements' values, the file line of each row of its vertex and face elements) of an ASCII body from
    byte ``at``. Read word by word (as trimesh and rply read it), so two vertices on one line are two; but each line
    must hold whole rows: a short vertex line ("0 1") would lend the next line's first word to its z, and the faces
    after it read one word off."""
    words, line = data[at:].split(), _word_lines(data, at)
    out: dict[str, dict] = {}
    lines: dict[str, np.ndarray] = {}
    k, what = 0, "a number"   # the word read, and what the header says it is (named with its line if it is not)
    try:
        for element in elements:
            if not element.properties:
                out[element.name] = {}
                continue
            if element.fixed():
                width = len(element.properties)
                block = words[k:k + width * element.count]
                if len(block) < width * element.count:
                    _truncated(file, element)
                _whole_rows(line, k, width, element, file)
                try:
                    rows = np.array(block, dtype=np.float64).reshape(element.count, width)
                except ValueError:
                    k += next(j for j, w in enumerate(block) if not is_number(w))
                    raise
                out[element.name] = {n: rows[:, j] for j, (n, _, _) in enumerate(element.properties)}
                lines[element.name] = line[k:k + width * element.count:width] if width else line[:0]
                k += width * element.count
                continue
            values: dict[str, list] = {n: [] for n, _, _ in element.properties}
            starts = []
            for _ in range(element.count):
                starts.append(k)
                for name, kind, count in element.properties:
                    if k >= len(words):
                        _truncated(file, element)
                    if count is None:
                        what = "a number"
                        values[name].append(float(words[k]))
                        k += 1
                        continue
                    what = "a whole number (the count of a list)"
                    n = int(words[k])
                    if n < 0 or k + 1 + n > len(words):
                        _truncated(file, element)
                    k, what = k + 1, f"a whole number (in its {name} list)"
                    try:
                        values[name].append([int(w) for w in words[k:k + n]])
                    except ValueError:
                        k += next(j for j, w in enumerate(words[k:k + n]) if not _whole(w))
                        raise
                    k += n
            out[element.name] = values
            lines[element.name] = _rows_on_their_lines(line, np.array(starts, np.int64), k, element, file)
    except ValueError:
        raise InputError(file, f"line {line[k]}", f"malformed ASCII PLY {element.name}: "
                                                 f"{words[k].decode('utf-8', 'replace')[:40]!r} is not "
                                                 f"{what}, where the header says one is") from None
    return out, lines


def _whole(word: bytes) -> bool:
    try:
        int(word)
    except ValueError:
        return False
    return True


_SPACE = np.zeros(256, bool)
_SPACE[list(b" \t\n\r\x0b\x0c")] = True   # the bytes bytes.split() splits at


def _word_lines(data: bytes, at: int) -> np.ndarray:
    """The file line (from 1) of each word of the body from byte ``at`` (a line's start), in the words of
    ``bytes.split()``: a word starts where a byte that is no ASCII whitespace follows one that is (or the start)."""
    body = np.frombuffer(data, np.uint8, offset=at)
    space = _SPACE[body]
    starts = np.flatnonzero(~space & np.concatenate(([True], space[:-1])))
    newlines = np.flatnonzero(body == 10)
    return np.searchsorted(newlines, starts) + data.count(b"\n", 0, at) + 1


def _whole_rows(line: np.ndarray, k: int, width: int, element: _Element, file: str) -> None:
    """Refuse a line of a fixed element's rows (words ``k`` on, ``width`` a row) that holds no whole number of them:
    "0 1" for a vertex of x, y, z is short, and word by word its z would be the next line's first number."""
    if not width or not element.count:
        return
    first, last = line[k], line[k + width * element.count - 1]   # (the words' lines ascend)
    words = np.bincount(line[np.searchsorted(line, first):np.searchsorted(line, last, "right")] - first)
    bad = np.flatnonzero(words % width)   # (a blank line holds none)
    if bad.size:
        n, names = int(words[bad[0]]), [name for name, _, _ in element.properties]
        shown = ", ".join(names[:6]) + (", …" if len(names) > 6 else "")
        said = f"the line is short: {n} numbers" if n < width else f"the line has {n} numbers"
        raise InputError(file, f"line {first + bad[0]}", f"malformed ASCII PLY {element.name}: {said}, where each "
                                                      f"{element.name} has {width} ({shown})")


def _rows_on_their_lines(line: np.ndarray, starts: np.ndarray, end: int, element: _Element, file: str) -> np.ndarray:
    """The line of each row of a list element (its words from ``starts`` to the next's, the last's to ``end``);
    a row running onto the next line is refused there ("3 0 1" with a corner missing takes the next face's count)."""
    if not starts.size:
        return starts
    last = np.append(starts[1:], end) - 1
    spill = np.flatnonzero(line[last] != line[starts])
    if spill.size:
        i = int(spill[0])
        raise InputError(file, f"line {line[starts[i]]}", f"malformed ASCII PLY {element.name}: {element.name} {i} "
                                                          "runs onto the next line (a number missing, or one too many)")
    return line[starts]


def _truncated(file: str, element: _Element):
    raise InputError(file, element.name, f"the file ends before its {element.count:,} {element.name} elements "
                                         "do (truncated?)")
