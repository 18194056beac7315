"""A triangle soup as a solid: is it closed, and its exact volume integrals (divergence theorem).

Vectorised over triangles; vertices are never merged on the fast path: whether the surface is closed is
decided by matching every directed edge with its reverse through a hash of the exact float32 coordinates.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_M1, _M2, _M3 = np.uint64(0x9E3779B97F4A7C15), np.uint64(0xC2B2AE3D27D4EB4F), np.uint64(0x165667B19E3779F9)


def _vertex_hash(tris32: np.ndarray) -> np.ndarray:
    """(n, 3) uint64: one hash per triangle corner from its exact float32 bit pattern."""
    # + 0 turns −0.0 into +0.0: the same point must hash the same whatever its sign bit.
    # 32 bits per vertex are enough: an edge key holds both ends' hashes, so a false partner edge needs
    # two coincidences at once (probability ~ edges / 2⁶⁴).
    bits = (np.asarray(tris32, dtype=np.float32) + np.float32(0)).view(np.uint32)
    h = bits[..., 0] * np.uint32(0x9E3779B1)
    h ^= (bits[..., 1] * np.uint32(0x85EBCA77)) ^ (h >> np.uint32(15))
    h ^= (bits[..., 2] * np.uint32(0xC2B2AE3D)) ^ (h >> np.uint32(13))
    h *= np.uint32(0x27D4EB2F)
    return h ^ (h >> np.uint32(16))


@dataclass(frozen=True)
class Closure:
    closed: bool          # every directed edge is matched by its reverse: a closed, consistently wound surface
    unmatched: int        # directed edges without a reverse partner
    paired: bool          # every undirected edge occurs an even number of times (closed, maybe mis-wound)
    odd: int = 0          # undirected edges met by an odd number of triangles (three or more: non-manifold)

    @property
    def open_words(self) -> str:
        """What keeps it from being closed, in words: each directed edge may have a partner and the surface
        still be open where three triangles meet on an edge (a cone with no base set on a tube's end face)."""
        if self.paired:
            return "its triangles were not consistently wound"
        if self.unmatched:
            return f"{self.unmatched} edges had no partner"
        return (f"{self.odd} edges are each met by three triangles or more, an odd number (a face missing or "
                "doubled where parts meet)")


def closure(tris32: np.ndarray) -> Closure:
    """Edge matching: a closed oriented 2-manifold (or several) has each edge once in each direction."""
    h = _vertex_hash(tris32)
    p32, q32 = h.ravel(), h[:, [1, 2, 0]].ravel()
    forward, reverse = _edge_keys(p32, q32, sort=True), _edge_keys(q32, p32, sort=True)
    if np.array_equal(forward, reverse):
        return Closure(True, 0, True)
    p, q = p32.astype(np.uint64), q32.astype(np.uint64)
    unmatched = int(np.count_nonzero(~_reversed_in(forward, reverse)))
    with np.errstate(over="ignore"):
        undirected = np.sort((p + q) ^ (p * q))
    boundary = np.r_[True, undirected[1:] != undirected[:-1]]
    runs = np.diff(np.r_[np.flatnonzero(boundary), len(undirected)])
    return Closure(False, unmatched, bool(np.all(runs % 2 == 0)), int(np.count_nonzero(runs % 2)))


def _edge_keys(first: np.ndarray, second: np.ndarray, sort: bool = False) -> np.ndarray:
    """A 64-bit key per directed edge, (first << 32) | second (built in place), sorted with ``sort``."""
    k = first.astype(np.uint64)
    k <<= np.uint64(32)
    k |= second
    if sort:
        k.sort()
    return k


def _reversed_in(forward: np.ndarray, reverse: np.ndarray) -> np.ndarray:
    """Per key of ``forward``: whether the sorted ``reverse`` keys hold it (its edge has a reverse partner)."""
    pos = np.searchsorted(reverse, forward)
    pos[pos == len(reverse)] = 0
    return reverse[pos] == forward


@dataclass(frozen=True)
class Integrals:
    """∫dV, ∫r dV and ∫r rᵀ dV (or the same over the surface area), about ``origin``."""
    size: float               # volume (m³) or area (m²)
    first: np.ndarray         # (3,)
    second: np.ndarray        # (3, 3)
    origin: np.ndarray        # (3,) the point the moments are taken about

    @property
    def centroid(self) -> np.ndarray:
        return self.origin + self.first / self.size

    def central_second(self) -> np.ndarray:
        """∫(r − c)(r − c)ᵀ about the centroid c."""
        d = self.first / self.size
        return self.second - self.size * np.outer(d, d)

    def scaled(self, factor: float) -> "Integrals":
        return Integrals(self.size * factor, self.first * factor, self.second * factor, self.origin)


CHUNK = 1 << 17   # triangles per pass: keeps the float64 temporaries small (memory, cache)


def _cross(b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """b × c for coordinate-major (3, n) arrays."""
    return np.stack([b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0]])


def _integrate(tris: np.ndarray, origin: np.ndarray, weight_of, d_first: float, d_second: float,
               factor: np.ndarray | None = None) -> Integrals:
    """Σ over triangles of w·(1, s, Σ_k p_k p_kᵀ + s sᵀ) with s = a + b + c, corners taken about ``origin``; w
    times each triangle's ``factor`` where given."""
    size, first, second = 0.0, np.zeros(3), np.zeros((3, 3))
    for start in range(0, len(tris), CHUNK):
        # Coordinate-major rows (9, n): contiguous products; einsum's own loops, not threaded BLAS, which
        # stalls on thin arrays when the cores are busy.
        rows = (np.asarray(tris[start:start + CHUNK], dtype=np.float64) - origin).reshape(-1, 9).T.copy()
        a, b, c = rows[0:3], rows[3:6], rows[6:9]
        w = weight_of(a, b, c)
        if factor is not None:
            w = w * factor[start:start + CHUNK]
        s = a + b + c
        size += float(w.sum())
        first += np.einsum("in,n->i", s, w)
        for v in (a, b, c, s):
            second += np.einsum("in,jn->ij", v * w, v)
    return size, first / d_first, second / d_second


def volume_integrals(tris: np.ndarray, origin: np.ndarray) -> Integrals:
    """Signed tetrahedra (origin, a, b, c), V_t = a·(b×c)/6 (divergence theorem):
    ∫r dV = Σ V_t (a+b+c)/4, ∫r_i r_j dV = Σ V_t/20 (Σ_k a_i a_j + s_i s_j) (Tonon 2004, J. Math. Stat. 1)."""
    six_v, first, second = _integrate(tris, origin, lambda a, b, c: (a * _cross(b, c)).sum(axis=0),
                                      24.0, 120.0)
    return Integrals(six_v / 6.0, first, second, np.asarray(origin, float))


def surface_integrals(tris: np.ndarray, origin: np.ndarray, weights: np.ndarray | None = None) -> Integrals:
    """Over the surface: ∫dA, ∫r dA = Σ A_t (a+b+c)/3, ∫r_i r_j dA = Σ A_t/12 (Σ_k a_i a_j + s_i s_j); each
    triangle's share times its ``weights`` where given (∫h dA, … for h constant over each triangle)."""
    two_a, first, second = _integrate(tris, origin, lambda a, b, c: np.sqrt((_cross(b - a, c - a) ** 2).sum(axis=0)),
                                      6.0, 24.0, weights)
    return Integrals(two_a / 2.0, first, second, np.asarray(origin, float))


def _weld(vertices: np.ndarray, faces: np.ndarray, tolerance: float):
    """Vertices within ``tolerance`` of each other merged into one; None if there are none to merge."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    if tolerance <= 0:
        return None
    pairs = cKDTree(vertices).query_pairs(tolerance, output_type="ndarray")
    if len(pairs) == 0:
        return None
    n = len(vertices)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    merged = np.zeros((labels.max() + 1, 3))
    np.add.at(merged, labels, vertices)
    merged /= np.bincount(labels)[:, None]
    return merged, labels[faces]


def without_slivers(tris32: np.ndarray) -> tuple[np.ndarray, int]:
    """(the triangles without the zero-area ones that have an edge no other triangle matches, how many those
    were). Zero area: the corners lie in one line within a few float32 steps of the mesh's largest
    coordinate (a midpoint written in float32 is off the line by one); such a triangle adds nothing to a
    volume integral. A zero-area one whose edges are all matched closes a T-junction and stays."""
    t = np.asarray(tris32, dtype=np.float64)
    edges = t[:, [1, 2, 0]] - t
    twice_area = np.linalg.norm(np.cross(edges[:, 0], edges[:, 1]), axis=1)
    longest = np.sqrt((edges ** 2).sum(axis=2).max(axis=1))
    step = 8 * float(np.finfo(np.float32).eps) * float(np.abs(t).max(initial=0.0))
    drop = (twice_area <= step * longest) & unmatched_triangles(tris32)
    return (tris32[~drop], int(drop.sum())) if drop.any() else (tris32, 0)


def unmatched_triangles(tris32: np.ndarray) -> np.ndarray:
    """Per triangle: one of its directed edges has no reverse partner (as ``closure`` matches them)."""
    h = _vertex_hash(tris32)
    p, q = h.ravel(), h[:, [1, 2, 0]].ravel()
    unmatched = ~_reversed_in(_edge_keys(p, q), _edge_keys(q, p, sort=True))
    return unmatched.reshape(-1, 3).any(axis=1)


def repair(tris32: np.ndarray) -> tuple[np.ndarray, bool, list[str], str]:
    """Merge vertices, fix the winding and fill small holes (trimesh); (triangles, closed now, notes, what is
    still open: "" when closed).

    Closed as ``closure`` decides it, as for a file read closed, filled or not: trimesh's ``is_watertight`` also
    wants no edge shared by four faces (two shells meeting along it, as rt_demo.stl's fins and body do), which
    refused rt_demo with one hole filled though the file itself is read closed. A filled mesh must also enclose
    volume in every shell a fill closed (``_filled_flat``). A zero-area triangle is dropped only where one of its
    edges has no partner, a duplicate (wound the same way) only where the mesh is not closed with it: a zero-area one
    whose edges all match closes a T-junction (EP-R1's), and dropping it opened the mesh again."""
    import trimesh

    vertices = np.asarray(tris32, dtype=np.float64).reshape(-1, 3)
    mesh = trimesh.Trimesh(vertices=vertices, faces=np.arange(len(vertices)).reshape(-1, 3), process=True,
                           validate=False)
    notes = []
    if not mesh.is_watertight:
        # Corners that should coincide but differ in the last digits (a careless exporter): weld those
        # within a millionth of the mesh's size (a k-d tree, then connected groups).
        welded = _weld(np.asarray(mesh.vertices), np.asarray(mesh.faces), 1e-6 * float(np.ptp(vertices, axis=0).max()))
        if welded is not None:
            candidate = trimesh.Trimesh(vertices=welded[0], faces=welded[1], process=True, validate=True)
            if candidate.is_watertight or _open_edges(candidate) < _open_edges(mesh):
                mesh = candidate
                notes.append("welded corners closer than a millionth of the mesh's size")
    drawn = np.array(mesh.faces)         # the file's own winding of each face
    trimesh.repair.fix_winding(mesh)
    if not _closed(mesh):
        kept = _first_copies(np.asarray(mesh.faces)) & (
            mesh.nondegenerate_faces() | ~unmatched_triangles(np.asarray(mesh.triangles, dtype=np.float32)))
        if not kept.all():
            mesh.update_faces(kept)
            drawn = drawn[kept]
            notes.append(f"dropped {int(np.count_nonzero(~kept))} zero-area or duplicate triangles")
            trimesh.repair.fix_winding(mesh)
    _wound_as_drawn(mesh, drawn)
    if _closed(mesh):
        return np.asarray(mesh.triangles, dtype=np.float32), True, notes, ""
    before = len(mesh.faces)
    fill = _hole_fill(np.asarray(mesh.faces), np.asarray(mesh.vertices))
    if len(fill):
        mesh.faces = np.vstack([mesh.faces, fill])
        notes.append(f"filled holes with {len(fill)} triangles")
    out = np.asarray(mesh.triangles, dtype=np.float32)
    left = closure(out)
    if not left.closed:
        return out, False, notes, ("its triangles were still not consistently wound" if left.paired else
                                   left.open_words)
    flat = _filled_flat(out, before)
    if flat:
        return out, False, notes, (f"filling its holes closed {flat} surface(s) enclosing no volume (drawn "
                                   "as a single surface, with no thickness?)")
    return out, True, notes, ""


def _first_copies(faces: np.ndarray) -> np.ndarray:
    """Per face, whether it is the first of the faces on its corners wound its way (a duplicate: a later one).
    trimesh's ``unique_faces`` takes either winding as a copy, and so dropped one of each pair of coincident faces
    two shells meeting face to face hold (a nose's base on a tube's front cap), opening both."""
    turn = np.argmin(faces, axis=1)[:, None]
    cyclic = np.take_along_axis(faces, (turn + np.arange(3)) % 3, axis=1)   # the least corner first, order kept
    first = np.zeros(len(faces), bool)
    first[np.unique(cyclic, axis=0, return_index=True)[1]] = True
    return first


def _hole_fill(faces: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    """(k, 3) faces closing each hole of 3 or 4 edges (the small holes trimesh's ``fill_holes`` fills), wound to
    match their neighbours. The boundary is found as ``closure`` matches edges: a directed edge used more often
    than its reverse. trimesh's takes an edge used once, and missed a hole one of whose edges two shells share
    (a tube's end meeting a nose shoulder in a CAD assembly; rt_demo's fin roots); a hole whose corners lie in
    one line (a T-junction's crack) is closed by the zero-area triangle it lost."""
    n = len(vertices)
    directed = np.stack([faces, np.roll(faces, -1, axis=1)], axis=2).reshape(-1, 2).astype(np.int64)
    key, count = np.unique(directed[:, 0] * n + directed[:, 1], return_counts=True)
    back = key % n * n + key // n
    at = np.searchsorted(key, back).clip(max=len(key) - 1)
    spare = count - np.where(key[at] == back, count[at], 0)        # uses without a reverse to pair with
    ends = np.repeat(key[spare > 0], spare[spare > 0])
    left: dict[tuple[int, int], int] = {}           # boundary edges not yet closed, with their multiplicity
    out: dict[int, set[int]] = {}
    for u, v in zip((ends // n).tolist(), (ends % n).tolist()):
        left[u, v] = left.get((u, v), 0) + 1
        out.setdefault(u, set()).add(v)

    def runs(loop):                                 # the loop's edges all still open
        return all(left.get(e, 0) > 0 for e in zip(loop, loop[1:] + loop[:1]))
    fill = []
    for size in (3, 4):           # triangles first: two holes meeting at a corner are two loops, not one of six
        for u, v in list(left):
            for loop in ([u, v, w] if size == 3 else [u, v, w, x] for w in out[v]
                         for x in (out.get(w, ()) if size == 4 else (None,))):
                if len(set(loop)) < size or loop[-1] not in out or u not in out[loop[-1]] or not runs(loop):
                    continue
                for e in zip(loop, loop[1:] + loop[:1]):
                    left[e] -= 1
                ring = loop[::-1]          # the boundary run backwards: the fill's edges reverse its neighbours'
                if size == 3:
                    fill.append(ring)
                else:                      # a quad across its shorter diagonal
                    p = vertices[ring]
                    a = 0 if np.linalg.norm(p[2] - p[0]) <= np.linalg.norm(p[3] - p[1]) else 1
                    fill += [[ring[a], ring[a + 1], ring[a + 2]], [ring[a + 2], ring[(a + 3) % 4], ring[a]]]
                break
    return np.asarray(fill, dtype=np.int64).reshape(-1, 3)


def _filled_flat(tris32: np.ndarray, before: int) -> int:
    """How many shells holding a triangle the fill added (those from ``before`` on) enclose no volume: a fin drawn
    as a single surface, its outline filled, is a flat pancake whose edges all match. No volume: the shell's
    volume over its area, its mean thickness, within a few float32 steps of the largest coordinate (the
    corners' rounding, as ``without_slivers`` judges a zero-area triangle)."""
    from . import shells

    label = shells.labels(tris32)
    t = np.asarray(tris32, dtype=np.float64)
    corners = t - t[0, 0]
    six_v = np.einsum("ij,ij->i", corners[:, 0], np.cross(corners[:, 1], corners[:, 2]))
    twice_a = np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1)
    volume, area = np.abs(np.bincount(label, weights=six_v)) / 6.0, np.bincount(label, weights=twice_a) / 2.0
    step = 8 * float(np.finfo(np.float32).eps) * float(np.abs(t).max())
    filled = np.unique(label[before:])
    return int(np.count_nonzero(volume[filled] <= step * area[filled]))


def _wound_as_drawn(mesh, drawn: np.ndarray) -> None:
    """Each shell turned the way most of its area was wound in the file (``drawn``: the faces before
    ``fix_winding``, which makes a shell's faces agree with any one of them): a shell drawn outward stays so,
    and one drawn inside out (a hollow print's inner wall, a cavity) stays inward, with a third of its
    triangles wound the other way."""
    from . import shells

    faces = np.asarray(mesh.faces)
    kept = np.zeros(len(faces), bool)
    for turn in range(3):
        kept |= (np.roll(drawn, turn, axis=1) == faces).all(axis=1)
    label = shells.labels(np.asarray(mesh.triangles, dtype=np.float32))
    area = np.asarray(mesh.area_faces)
    turned = np.bincount(label, weights=np.where(kept, area, -area)) < 0
    if turned.any():
        flip = turned[label]
        faces = faces.copy()
        faces[flip] = faces[flip][:, ::-1]
        mesh.faces = faces


def _open_edges(mesh) -> int:
    """How many edges one face alone uses: the weld's measure of progress (trimesh's ``outline`` counted the
    holes by building each as a path, >100 s for a soup of 21,416 triangles sharing no corner)."""
    from trimesh.grouping import group_rows

    return len(group_rows(mesh.edges_sorted, require_count=1))


def _closed(mesh) -> bool:
    """A trimesh mesh's triangles closed and consistently wound, as ``closure`` decides for a file's."""
    return closure(np.asarray(mesh.triangles, dtype=np.float32)).closed


CAVITY = 0.5    # of an inward shell's region inside the others' solid: a cavity (a hollow print's inner wall)


def turn_shells_outward(tris32: np.ndarray, label: np.ndarray, in_frame, warnings: list[str],
                        flipped: bool = False) -> np.ndarray | None:
    """Shells whose normals point inwards (a separately exported nose written inside out, say) are turned
    outward, unless they lie inside another shell's solid: a cavity, kept. None: all fine. ``label``: the shells
    (``shells.labels``); ``in_frame`` gives all the triangles in a frame with x along the rocket's axis (the rays
    run along it); ``flipped``: the whole mesh was turned first (its volume negative), so the shells now right were
    inside out in the file.

    Only when a shell's volume is negative are the rays cast. That was asked only of the envelope's triangles (a
    few facing the axis): a part inside the body written inside out, a motor tube standing in its bore, was kept
    as a cavity in the air, its mass taken off (dom_rocket_seated with a 6.6 g tube inside: 374.0 g for 387.1 g
    as PLA, 3.545 cal for 3.454, nothing said).
    """
    from . import shells

    count = int(label.max()) + 1
    corners = np.asarray(tris32, dtype=np.float64) - tris32[0, 0]
    six_v = np.einsum("ij,ij->i", corners[:, 0], np.cross(corners[:, 1], corners[:, 2]))
    volume = np.bincount(label, weights=six_v, minlength=count)
    noise = 1e-9 * float(np.abs(volume).sum())     # coincident faces paired up: a shell of no volume
    inverted = np.flatnonzero(volume < -noise)
    if len(inverted) == 0:
        return None
    rays = shells.rays(in_frame(), label)
    outward = volume > noise
    cavity = np.array([shells.inside_solid(rays, s, outward) >= CAVITY for s in inverted])
    turn = inverted[~cavity]
    if len(turn) == 0:
        return None
    real = int(np.count_nonzero(np.abs(volume) > noise))
    wrong = real - len(turn) - int(cavity.sum()) if flipped else len(turn)
    warnings.append(f"{wrong} of {real} shells were inside out (their normals pointing inwards), not inside "
                    "another's solid: turned outward" + (f"; {int(cavity.sum())} inward shell(s) inside others' "
                                                        "solid kept as cavities" if cavity.any() else ""))
    out = tris32.copy()
    flip = np.isin(label, turn)
    out[flip] = out[flip][:, ::-1]
    return out
