"""A triangle mesh written the way CAD tools, scanners and slicers write OBJ, PLY and 3MF (for the tests).

Each writer takes the (n, 3, 3) float32 triangles of an STL and writes the same surface: every coordinate
exactly representable (float32 values printed with 9 significant digits, transforms of 0/±1 entries and
whole-number offsets), so a reader that gets the format right reproduces the STL's triangles exactly.
What differs is only what the format and the tool put around them: shells as objects or groups, shared
vertices, normals, texture coordinates and colours, polygons, negative indices, units, transforms, zips.
"""
from __future__ import annotations

import io
import struct
import zipfile

import numpy as np

# Z-up (STL, slicers) → Y-up (Blender's and Fusion's OBJ default): x stays, z becomes y, y becomes −z.
Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def y_up(tris: np.ndarray) -> np.ndarray:
    """The triangles turned so the Z-up axis points along +y (exact: the matrix only swaps and negates)."""
    return (tris.astype(np.float64) @ Y_UP.T).astype(np.float32)


def indexed(tris: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(vertices, faces): the triangle corners merged where they are exactly equal."""
    vertices, inverse = np.unique(tris.reshape(-1, 3), axis=0, return_inverse=True)
    return vertices, inverse.reshape(-1, 3)


def shells(tris: np.ndarray) -> list[np.ndarray]:
    """The triangles of each connected shell (corners shared exactly), largest first."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    _, faces = indexed(tris)
    n = len(faces)
    rows = np.repeat(np.arange(n), 3)
    graph = coo_matrix((np.ones(3 * n), (rows, faces.ravel() + n)), shape=(n + faces.max() + 1,) * 2)
    _, label = connected_components(graph, directed=False)
    label = label[:n]
    order = np.argsort(-np.bincount(label))
    return [tris[label == k] for k in order if np.any(label == k)]


def _normals(tris: np.ndarray) -> np.ndarray:
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]).astype(np.float64)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.where(length > 0, length, 1.0)


def polygons(tris: np.ndarray, limit: int = 200, corners: int = 6) -> tuple[np.ndarray, list[list[int]]]:
    """(vertices, faces) with up to ``limit`` polygons of ≤ ``corners`` corners made of coplanar neighbouring
    triangles, as CAD tools write planar faces; the rest stay triangles. Each polygon is convex and starts
    at the corner its triangles share, so a fan from its first corner gives back exactly those triangles
    (winding kept): a reader that triangulates polygons right reproduces the STL's triangles."""
    vertices, faces = indexed(tris)
    normal = _normals(tris)
    owner = {(int(f[k]), int(f[(k + 1) % 3])): t for t, f in enumerate(faces) for k in range(3)}
    used = np.zeros(len(faces), bool)
    out: list[list[int]] = []

    def grow(poly: list[int], t: int) -> list[int]:
        """``poly`` with the triangle across its closing edge (last → first corner) added, while it fits."""
        while len(poly) < corners:
            u = owner.get((poly[0], poly[-1]))
            if u is None or used[u] or normal[t] @ normal[u] < 1 - 1e-12:
                return poly
            e = next(int(v) for v in faces[u] if v not in (poly[0], poly[-1]))
            if not _convex(vertices[poly + [e]].astype(np.float64), normal[t]):
                return poly
            used[u] = True
            poly = poly + [e]
        return poly

    for t, f in enumerate(faces):
        if used[t]:
            continue
        used[t] = True
        poly = [int(v) for v in f]
        if len(out) < limit:
            for k in range(3):          # each corner of the triangle in turn as the polygon's first
                rolled = poly[k:] + poly[:k]
                grown = grow(rolled, t)
                if len(grown) > 3:
                    poly = grown
                    break
        out.append(poly)
    return vertices, out


def _convex(points: np.ndarray, normal: np.ndarray) -> bool:
    edges = np.roll(points, -1, axis=0) - points
    turns = np.cross(edges, np.roll(edges, -1, axis=0)) @ normal
    return bool(np.all(turns > 0))


def _number(v: float) -> str:
    return f"{v:.9g}"          # 9 significant digits: a float32 reads back exactly


def obj(tris: np.ndarray) -> bytes:
    """OBJ as Blender or Fusion writes it: a comment header, a ``mtllib`` whose file is not there, one ``o`` and
    ``g`` per shell with its own ``v``/``vt``/``vn`` lines, ``f v/vt/vn`` faces (``v//vn`` in every other
    shell), polygons where coplanar triangles neighbour (``polygons``); every other shell (the first too) indexes its
    vertices relative to the end of the list so far (negative), as some exporters do."""
    lines = ["# Blender 4.1.1", "# www.blender.org", "mtllib rocket.mtl"]
    base = {"v": 0, "vt": 0, "vn": 0}
    for s, part in enumerate(shells(tris)):
        vertices, faces = polygons(part, limit=50)
        lines += [f"o Shell.{s:03d}", f"g Shell.{s:03d}_Body"]
        lines += [f"v {_number(x)} {_number(y)} {_number(z)}" for x, y, z in vertices]
        lines += ["vt 0.000000 0.000000", "vt 1.000000 0.000000", "vt 1.000000 1.000000"]
        normal = _normals(vertices[[f[:3] for f in faces]])
        lines += [f"vn {x:.4f} {y:.4f} {z:.4f}" for x, y, z in normal]
        lines += ["usemtl Material.001", "s 0"]
        negative = s % 2 == 0
        for i, f in enumerate(faces):
            corners = []
            for k, v in enumerate(f):
                vi = v - len(vertices) if negative else v + base["v"] + 1
                ni = i - len(normal) if negative else i + base["vn"] + 1
                ti = min(k, 2) - 3 if negative else min(k, 2) + base["vt"] + 1
                corners.append(f"{vi}//{ni}" if s % 2 else f"{vi}/{ti}/{ni}")
            lines.append("f " + " ".join(corners))
        base["v"] += len(vertices)
        base["vt"] += 3
        base["vn"] += len(normal)
    return ("\n".join(lines) + "\n").encode()


def ply(tris: np.ndarray, binary: bool) -> bytes:
    """PLY as MeshLab or a scanner's software writes it: shared vertices with normals and RGBA colours, a
    ``uchar`` count with ``int`` indices (``vertex_indices``), polygons where coplanar triangles neighbour;
    binary little-endian or ASCII."""
    vertices, faces = polygons(tris, limit=200)
    first = np.array([f[:3] for f in faces])
    normal = np.zeros_like(vertices, dtype=np.float64)
    np.add.at(normal, first.ravel(), np.repeat(_normals(vertices[first]), 3, axis=0))
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-30)
    header = ["ply", f"format {'binary_little_endian' if binary else 'ascii'} 1.0", "comment VCGLIB generated",
              f"element vertex {len(vertices)}", "property float x", "property float y", "property float z",
              "property float nx", "property float ny", "property float nz", "property uchar red",
              "property uchar green", "property uchar blue", "property uchar alpha",
              f"element face {len(faces)}", "property list uchar int vertex_indices", "end_header"]
    head = ("\n".join(header) + "\n").encode()
    colour = (200, 30, 30, 255)
    if not binary:
        body = [" ".join(map(_number, v)) + " " + " ".join(f"{c:.6f}" for c in n) + " " + " ".join(map(str, colour))
                for v, n in zip(vertices, normal)]
        body += [f"{len(f)} " + " ".join(map(str, f)) for f in faces]
        return head + ("\n".join(body) + "\n").encode()
    record = np.zeros(len(vertices), [("p", "<f4", 3), ("n", "<f4", 3), ("c", "u1", 4)])
    record["p"], record["n"], record["c"] = vertices, normal, colour
    out = [head, record.tobytes()]
    out += [struct.pack(f"<B{len(f)}i", len(f), *f) for f in faces]
    return b"".join(out)


# A 1×1 PNG: what the thumbnail of a slicer's 3MF is, in size 1.
PNG = bytes.fromhex("89504e470d0a1a0a0000000d4948445200000001000000010806000000"
                    "1f15c4890000000d49444154789c6360f8cfc0f01f0005000201e2d6a3"
                    "9e0000000049454e44ae426082")
CONTENT_TYPES = """<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
 <Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
 <Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>
 <Default Extension="png" ContentType="image/png"/>
</Types>"""
RELS = """<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
 <Relationship Target="/3D/3dmodel.model" Id="rel-1" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>
 <Relationship Target="/Metadata/thumbnail.png" Id="rel-2" Type="http://schemas.openxmlformats.org/package/2006/relationships/metadata/thumbnail"/>
</Relationships>"""
NAMESPACES = ('xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02" '
              'xmlns:slic3rpe="http://schemas.slic3r.org/3mf/2017/06" '
              'xmlns:p="http://schemas.microsoft.com/3dmanufacturing/production/2015/06"')
UNIT_SCALE = {"micron": 1e-3, "millimeter": 1.0, "centimeter": 10.0, "meter": 1000.0, "inch": 25.4, "foot": 304.8}


def _mesh_xml(vertices: np.ndarray, faces: np.ndarray) -> str:
    v = "".join(f'<vertex x="{x!r}" y="{y!r}" z="{z!r}"/>\n' for x, y, z in vertices.tolist())
    f = "".join(f'<triangle v1="{a}" v2="{b}" v3="{c}"/>\n' for a, b, c in faces)
    return f"<mesh><vertices>\n{v}</vertices><triangles>\n{f}</triangles></mesh>"


def _transform(turn: np.ndarray, shift: np.ndarray) -> str:
    """3MF's 3×4 matrix attribute for p' = p·M: the rotation's columns, row by row, then the offset."""
    m = np.vstack([turn.T, shift])
    return " ".join(f"{v:.9g}" for v in m.ravel())


def _offset(points: np.ndarray) -> np.ndarray:
    """A whole-number point near the middle of ``points`` (float64), 0 on any axis where moving the points
    by it and back would not be exact (coordinates like 1e-13 next to 100 in a mesh)."""
    offset = np.floor(0.5 * (points.min(axis=0) + points.max(axis=0)))
    exact = ((points - offset) + offset == points).all(axis=0)
    return np.where(exact, offset, 0.0)


def package(model: str, members: dict[str, str] | None = None) -> bytes:
    """A 3MF package of the root model part ``model`` and any other ``members`` (name: text)."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as z:
        z.writestr("[Content_Types].xml", CONTENT_TYPES)
        z.writestr("_rels/.rels", RELS)
        z.writestr("3D/3dmodel.model", model)
        for name, text in (members or {}).items():
            z.writestr(name, text)
    return buffer.getvalue()


QUARTER = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])   # a quarter turn about z


def threemf(tris: np.ndarray, unit: str = "millimeter", turn: np.ndarray | None = None, split: bool = False,
            drawn_in: str = "millimeter") -> bytes:
    """3MF as a slicer writes it: each shell a component of one object, stored about its own centre and
    turned (every other one a quarter turn) with the component's transform bringing it back; the object
    placed by the build item's transform (``turn``, then an offset); in ``unit``; with a
    thumbnail and slicer metadata. ``tris`` are in ``drawn_in``; the transforms bring the vertices back
    exactly to them (÷ the unit's size in ``drawn_in``: exact where the two are the same).
    ``split``: each shell in its own model part (``p:path``), as Bambu Studio and Orca write."""
    turn = np.eye(3) if turn is None else turn
    scale = UNIT_SCALE[unit] / UNIT_SCALE[drawn_in]
    corners = tris.reshape(-1, 3).astype(np.float64)
    place = _offset(corners)                                                  # the item's offset
    objects, components, parts = [], [], {}
    for k, part in enumerate(shells(tris)):
        vertices, faces = indexed(part)
        own = (vertices.astype(np.float64) - place) @ turn            # the object's frame (turn⁻¹ = turnᵀ)
        centre = _offset(own)
        spin = QUARTER if k % 2 else np.eye(3)
        local = ((own - centre) @ spin) / scale
        xml = f'<object id="{k + 1}" type="model">{_mesh_xml(local, faces)}</object>'
        component = f'objectid="{k + 1}" transform="{_transform(spin, centre / scale)}"'
        if split:
            parts[f"3D/Objects/object_{k + 1}.model"] = (
                f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="{unit}" {NAMESPACES}>'
                f"<resources>{xml}</resources><build/></model>")
            components.append(f'<component p:path="/3D/Objects/object_{k + 1}.model" {component}/>')
        else:
            objects.append(xml)
            components.append(f"<component {component}/>")
    whole = len(components) + 1
    model = (f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="{unit}" xml:lang="en-US" {NAMESPACES}>\n'
             '<metadata name="Application">PrusaSlicer-2.7.1</metadata>\n'
             '<metadata name="slic3rpe:Version3mf">1</metadata>\n<resources>\n' + "\n".join(objects) +
             f'<object id="{whole}" type="model"><components>{"".join(components)}</components></object>\n'
             f'</resources>\n<build><item objectid="{whole}" transform="{_transform(turn, place / scale)}" '
             'printable="1"/></build>\n</model>\n')
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("[Content_Types].xml", CONTENT_TYPES)
        z.writestr("_rels/.rels", RELS)
        z.writestr("3D/3dmodel.model", model)
        for name, text in parts.items():
            z.writestr(name, text)
        z.writestr("Metadata/thumbnail.png", PNG)
        z.writestr("Metadata/Slic3r_PE.config", "; generated by PrusaSlicer 2.7.1\n; layer_height = 0.2\n")
    return buffer.getvalue()
