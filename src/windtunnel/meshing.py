"""A design ``Rocket`` → a watertight triangle mesh, and a binary STL writer.

The body's profile is revolved, each fin is a closed plate of its thickness standing on the body surface
and each launch lug a tube touching it: every part is its own closed, outward-oriented shell (as CAD tools
export separate bodies). Triangles are returned as an (n, 3, 3) array in metres: x along the axis from the
nose tip aft, y and z transverse, fin 0 of each set pointing along +y rotated by its roll angle about +x.
"""
from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from .model import FinSet, LaunchLug, Rocket

AROUND = 96            # facets around the body
PROFILE_STATIONS = 49  # stations along each curved (nose, transition) segment
LUG_AROUND = 24


def _ring_radius(r: np.ndarray, n: int) -> np.ndarray:
    """Vertex radius of an n-gon with the circle's area π r² (so volume and CG match the smooth body)."""
    return r * math.sqrt(2.0 * math.pi / (n * math.sin(2.0 * math.pi / n)))


def revolve(x: np.ndarray, r: np.ndarray, n: int, closed: bool = False, phase: float = 0.0) -> np.ndarray:
    """Triangles of the surface swept by the profile polyline (x, r) about the x axis.

    An open profile must start and end on the axis (r = 0: a single apex vertex, no sliver triangles);
    a closed one (a tube's cross-section) is joined last point to first. Orientation is fixed afterwards.
    """
    x, r = np.asarray(x, float), np.asarray(r, float)
    if closed:
        x, r = np.append(x, x[0]), np.append(r, r[0])
    theta = phase + 2.0 * math.pi * np.arange(n) / n
    c, s = np.cos(theta), np.sin(theta)
    rv = _ring_radius(r, n)
    rings = np.stack([np.broadcast_to(x[:, None], (len(x), n)), rv[:, None] * c, rv[:, None] * s], axis=-1)
    tris = []
    j, k = np.arange(n), (np.arange(n) + 1) % n
    for i in range(len(x) - 1):
        a0, a1, b0, b1 = rings[i, j], rings[i, k], rings[i + 1, j], rings[i + 1, k]
        tris += [np.stack([a0, b0, a1], axis=1), np.stack([a1, b0, b1], axis=1)]
    out = np.concatenate(tris)
    # An apex ring collapses to one point: drop the triangles that became degenerate there.
    area2 = np.linalg.norm(np.cross(out[:, 1] - out[:, 0], out[:, 2] - out[:, 0]), axis=1)
    return _outward(out[area2 > 0])


def signed_volume(tris: np.ndarray) -> float:
    """Divergence theorem: V = Σ a·(b×c)/6 over the triangles of a closed surface."""
    o = tris.reshape(-1, 3).mean(axis=0)
    a, b, c = tris[:, 0] - o, tris[:, 1] - o, tris[:, 2] - o
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def _outward(tris: np.ndarray) -> np.ndarray:
    """One closed shell with its normals outward (positive enclosed volume)."""
    return tris if signed_volume(tris) > 0 else tris[:, ::-1].copy()


def body_profile(rocket: Rocket, stations: int = PROFILE_STATIONS,
                 ring_spacing: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The outer profile from the nose tip to the aft end, closed onto the axis at both ends.

    Tubes get rings only at their ends unless ``ring_spacing`` asks for more (finer, CAD-like meshes).
    """
    xs, rs = [], []
    for seg in rocket.body:
        if seg.table is None and (seg.kind == "body" or seg.r_fore == seg.r_aft):
            rings = 2 if ring_spacing is None else max(2, int(math.ceil(seg.length / ring_spacing)) + 1)
            x = np.linspace(seg.x0, seg.x1, rings)
        else:
            x = seg.stations(stations)
        xs.append(x)
        rs.append(seg.radius(x))
    x, r = np.concatenate(xs), np.concatenate(rs)
    if r[0] > 0:
        x, r = np.insert(x, 0, x[0]), np.insert(r, 0, 0.0)
    if r[-1] > 0:
        x, r = np.append(x, x[-1]), np.append(r, 0.0)
    keep = np.ones(len(x), bool)
    keep[1:] = (np.diff(x) != 0) | (np.diff(r) != 0)
    x, r = x[keep], r[keep]
    # Interior points on the axis would pinch the surface; a body of revolution has none.
    inner = np.ones(len(x), bool)
    inner[1:-1] = r[1:-1] > 0
    return x[inner], r[inner]


def _triangulate(points: np.ndarray) -> np.ndarray:
    """Constrained Delaunay triangles of a simple polygon, as (m, 3) indices into ``points``."""
    import shapely
    from shapely.geometry import Polygon

    index = {tuple(p): i for i, p in enumerate(points)}
    tris = shapely.constrained_delaunay_triangles(Polygon(points))
    out = []
    for t in tris.geoms:
        ring = np.asarray(t.exterior.coords)[:3]
        out.append([index[tuple(p)] for p in ring])
    out = np.asarray(out, dtype=int)
    a, b, c = points[out[:, 0]], points[out[:, 1]], points[out[:, 2]]
    cw = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]) < 0
    out[cw] = out[cw][:, ::-1]   # every triangle counter-clockwise, like the outline
    return out


def _root_on_surface(p: np.ndarray, fins: FinSet, radius, around: int) -> np.ndarray:
    """The planform with its root edge (y = 0) carried down into a surface that falls below the root's one radius.

    A fin on a transition is modelled with its root at the body radius at mid-root (inputs/design/fins.py), so over a
    tapering stretch the plate's root would stand off the surface. There the root follows the surface instead, sunk
    below it by the plate's corner clearance on the facets plus t/4, so the shells overlap (a watertight union) and
    the fin above the modelled root is unchanged. Where the surface is at or above that radius, nothing changes.
    """
    root = np.flatnonzero(np.abs(p[:, 1]) <= 1e-12)
    nxt = (root + 1) % len(p)
    edges = [i for i, j in zip(root, nxt) if abs(p[j, 1]) <= 1e-12 and p[j, 0] != p[i, 0]]
    if len(edges) != 1:
        return p
    i = edges[0]
    a, b = p[i, 0], p[(i + 1) % len(p), 0]
    if a > b:   # a counter-clockwise outline standing on y = 0 runs its root fore to aft
        return p
    u = np.union1d(np.linspace(a, b, PROFILE_STATIONS), [a, b])
    r = np.asarray(radius(fins.x_root_le + u), float)
    # Faceted surface: an n-gon's flats lie at cos(π/n) of the circle; the plate's corners stand t/2 to each side.
    t = fins.thickness
    inner = np.sqrt(np.maximum((r * math.cos(math.pi / around)) ** 2 - (t / 2) ** 2, 0.0)) - t / 4
    y = np.where((r > 0) & (r < fins.body_radius), np.minimum(inner - fins.body_radius, 0.0), 0.0)
    if not np.any(y < 0):
        return p
    curve = [(a, 0.0)] + list(zip(u, y)) + [(b, 0.0)]
    curve = [q for k, q in enumerate(curve) if k == 0 or q != curve[k - 1]]
    return np.concatenate([p[:i + 1], np.asarray(curve[1:-1]), p[i + 1:]])


def fin_plate(fins: FinSet, angle: float, radius=None, around: int = AROUND) -> np.ndarray:
    """One fin: its planform extruded ±t/2 normal to its plane, root on the body radius, spanning at ``angle``.

    ``radius`` (the body's radius at absolute x, with ``around`` facets) carries the root down to a surface that
    tapers below the body radius under it (``_root_on_surface``)."""
    p = fins.points
    if np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]) < 0:
        p = p[::-1]
    if radius is not None:
        p = _root_on_surface(p, fins, radius, around)
    span_dir = np.array([0.0, math.cos(angle), math.sin(angle)])
    normal = np.array([0.0, -math.sin(angle), math.cos(angle)])
    base = (np.array([1.0, 0.0, 0.0])[None, :] * (fins.x_root_le + p[:, 0:1])
            + span_dir[None, :] * (fins.body_radius + p[:, 1:2]))
    top, bottom = base + normal * fins.thickness / 2, base - normal * fins.thickness / 2
    faces = _triangulate(p)
    tris = [top[faces], bottom[faces][:, ::-1]]
    nxt = np.roll(np.arange(len(p)), -1)
    i = np.arange(len(p))
    tris.append(np.stack([bottom[i], bottom[nxt], top[nxt]], axis=1))
    tris.append(np.stack([bottom[i], top[nxt], top[i]], axis=1))
    return _outward(np.concatenate(tris))


def lug_tube(lug: LaunchLug, body_radius: float, angle: float) -> np.ndarray:
    """A launch lug: a tube (or rod) lying on the body surface, its axis parallel to the rocket's."""
    ro, ri = lug.outer_diameter / 2, lug.inner_diameter / 2
    x0, x1 = lug.x, lug.x + lug.length
    if ri > 0:
        tris = revolve(np.array([x0, x0, x1, x1]), np.array([ri, ro, ro, ri]), LUG_AROUND, closed=True)
    else:
        tris = revolve(np.array([x0, x0, x1, x1]), np.array([0.0, ro, ro, 0.0]), LUG_AROUND)
    centre = (body_radius + _ring_radius(np.array(ro), LUG_AROUND)) * np.array([0.0, math.cos(angle),
                                                                                 math.sin(angle)])
    return tris + centre


def rocket_mesh(rocket: Rocket, around: int = AROUND, lugs: bool = True, stations: int = PROFILE_STATIONS,
                ring_spacing: float | None = None) -> np.ndarray:
    """All shells of the rocket: revolved body, fin plates, tube fins, pods, launch lugs (overlapping shells)."""
    x, r = body_profile(rocket, stations, ring_spacing)
    parts = [revolve(x, r, around)]
    for fins in rocket.fins:
        parts += [fin_plate(fins, a, rocket.radius, around) for a in fins.fin_angles()]
    for tubes in rocket.tube_fins:
        x0, x1 = tubes.x0, tubes.x1
        ring = np.array([tubes.inner_radius, tubes.outer_radius, tubes.outer_radius, tubes.inner_radius])
        tube = revolve(np.array([x0, x0, x1, x1]), ring, around, closed=True) if tubes.inner_radius > 0 else \
            revolve(np.array([x0, x0, x1, x1]), np.array([0.0, tubes.outer_radius, tubes.outer_radius, 0.0]), around)
        parts += [tube + tubes.axis_distance * np.array([0.0, math.cos(a), math.sin(a)]) for a in tubes.tube_angles()]
    for pod in rocket.pods:
        on = replace(rocket, body=pod.body).radius if pod.body else None
        shells = [fin_plate(fins, a, on, around) for fins in pod.fins for a in fins.fin_angles()]
        if pod.body:
            px, pr = body_profile(replace(rocket, body=pod.body), stations, ring_spacing)
            shells.append(revolve(px, pr, around))
        for a in pod.pod_angles():
            # The pod's own shells turned with it about the rocket's axis, then moved out to its axis.
            c, s = math.cos(a), math.sin(a)
            turn = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
            parts += [tris @ turn.T + pod.radial_offset * np.array([0.0, c, s]) for tris in shells]
    if lugs:
        first = rocket.fins[0] if rocket.fins else None
        # Between the first two fins, where a real lug sits clear of them.
        angle = first.roll + math.pi / first.count if first else 0.0
        for lug in rocket.lugs:
            mid = np.array([lug.x + lug.length / 2])
            parts.append(lug_tube(lug, float(rocket.radius(mid)[0]), angle))
    return np.concatenate(parts)


STL_RECORD = np.dtype([("normal", "<f4", (3,)), ("vertices", "<f4", (3, 3)), ("attribute", "<u2")])


def stl_bytes(triangles: np.ndarray, header: str = "") -> bytes:
    """Binary STL: an 80-byte header, a uint32 count, then 50 bytes per triangle (normal, 3 vertices)."""
    tris = np.asarray(triangles, dtype=np.float64)
    normal = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    length = np.linalg.norm(normal, axis=1, keepdims=True)
    records = np.zeros(len(tris), dtype=STL_RECORD)
    with np.errstate(invalid="ignore"):
        records["normal"] = np.divide(normal, length, out=np.zeros_like(normal), where=length > 0)
    records["vertices"] = tris + 0.0   # no −0.0: some readers compare vertices bit for bit
    head = header.encode("ascii", "replace")[:80].ljust(80, b" ")
    if head.lower().startswith(b"solid"):
        head = b"x" + head[1:]  # a binary header starting with "solid" confuses readers into ASCII mode
    return head + np.uint32(len(tris)).tobytes() + records.tobytes()


def stl_ascii(triangles: np.ndarray, name: str = "windtunnel") -> str:
    """ASCII STL text of the triangles (for tools that want it; binary is smaller and faster)."""
    tris = np.asarray(triangles, dtype=np.float64)
    normal = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    length = np.linalg.norm(normal, axis=1, keepdims=True)
    normal = np.divide(normal, length, out=np.zeros_like(normal), where=length > 0)
    lines = [f"solid {name}"]
    for n, t in zip(normal, tris):
        lines += [f"  facet normal {n[0]:.7e} {n[1]:.7e} {n[2]:.7e}", "    outer loop"]
        lines += [f"      vertex {v[0]:.9e} {v[1]:.9e} {v[2]:.9e}" for v in t]
        lines += ["    endloop", "  endfacet"]
    lines.append(f"endsolid {name}")
    return "\n".join(lines) + "\n"


def subdivide(triangles: np.ndarray, levels: int = 1) -> np.ndarray:
    """Split every triangle into four at its edge midpoints (a closed mesh stays closed), ``levels`` times."""
    t = np.asarray(triangles)
    for _ in range(levels):
        a, b, c = t[:, 0], t[:, 1], t[:, 2]
        ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
        t = np.concatenate([np.stack(q, axis=1) for q in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])
    return t


def write_mesh(rocket, out: Path, unit: str) -> int:
    """Write the rocket's mesh in ``unit``; returns the triangle count. Never leaves a half-written file."""
    from . import units
    from .outputs import atomic_path

    triangles = rocket_mesh(rocket) / units.LENGTH[unit]
    suffix = out.suffix.lower()
    with atomic_path(out) as tmp:
        if suffix == ".stl":
            tmp.write_bytes(stl_bytes(triangles, f"windtunnel export of {rocket.name}, units {unit}"))
        else:
            import trimesh  # OBJ/PLY writing only; STL is written directly

            mesh = trimesh.Trimesh(vertices=triangles.reshape(-1, 3),
                                   faces=np.arange(3 * len(triangles)).reshape(-1, 3), process=True)
            tmp.write_bytes(mesh.export(file_type=suffix[1:]).encode()
                            if suffix == ".obj" else mesh.export(file_type=suffix[1:]))
    return len(triangles)
