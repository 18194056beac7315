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
    bits = (np.asarray(tris32, dtype=np.float32) + np.float32(0)).view(np.uint32).astype(np.uint64)
    bits[..., 0] *= _M1
    bits[..., 1] *= _M2
    bits[..., 2] *= _M3
    h = bits[..., 0] ^ (bits[..., 1] >> np.uint64(7)) ^ bits[..., 1] ^ (bits[..., 2] << np.uint64(3)) ^ bits[..., 2]
    return h ^ (h >> np.uint64(29))


@dataclass(frozen=True)
class Closure:
    closed: bool          # every directed edge is matched by its reverse: a closed, consistently wound surface
    unmatched: int        # directed edges without a reverse partner
    paired: bool          # every undirected edge occurs an even number of times (closed, maybe mis-wound)


def closure(tris32: np.ndarray) -> Closure:
    """Edge matching: a closed oriented 2-manifold (or several) has each edge once in each direction."""
    h = _vertex_hash(tris32)
    p = h.ravel()
    q = np.roll(h, -1, axis=1).ravel()
    with np.errstate(over="ignore"):
        forward = np.sort(p * _M3 + q)
        reverse = np.sort(q * _M3 + p)
    if np.array_equal(forward, reverse):
        return Closure(True, 0, True)
    pos = np.searchsorted(reverse, forward)
    pos[pos == len(reverse)] = 0
    unmatched = int(np.count_nonzero(reverse[pos] != forward))
    with np.errstate(over="ignore"):
        undirected = np.sort((p + q) ^ (p * q))
    boundary = np.r_[True, undirected[1:] != undirected[:-1]]
    runs = np.diff(np.r_[np.flatnonzero(boundary), len(undirected)])
    return Closure(False, unmatched, bool(np.all(runs % 2 == 0)))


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


def _corners(tris: np.ndarray, origin: np.ndarray):
    t = np.asarray(tris, dtype=np.float64) - origin
    return t[:, 0], t[:, 1], t[:, 2]


def _cross(b: np.ndarray, c: np.ndarray) -> np.ndarray:
    return np.stack([b[:, 1] * c[:, 2] - b[:, 2] * c[:, 1], b[:, 2] * c[:, 0] - b[:, 0] * c[:, 2],
                     b[:, 0] * c[:, 1] - b[:, 1] * c[:, 0]], axis=1)


def _moments(weight: np.ndarray, a, b, c, denominator_first: float, denominator_second: float,
             size: float, origin) -> Integrals:
    """Shared form of the tetrahedron and triangle moment formulas with vertex sum s = a + b + c."""
    s = a + b + c
    first = (weight[:, None] * s).sum(axis=0) / denominator_first
    second = np.empty((3, 3))
    for i in range(3):
        for j in range(i, 3):
            term = a[:, i] * a[:, j] + b[:, i] * b[:, j] + c[:, i] * c[:, j] + s[:, i] * s[:, j]
            second[i, j] = second[j, i] = float(weight @ term) / denominator_second
    return Integrals(size, first, second, origin)


def volume_integrals(tris: np.ndarray, origin: np.ndarray) -> Integrals:
    """Signed tetrahedra (origin, a, b, c), V_t = a·(b×c)/6 (divergence theorem):
    ∫r dV = Σ V_t (a+b+c)/4, ∫r_i r_j dV = Σ V_t/20 (Σ_k a_i a_j + s_i s_j) (Tonon 2004, J. Math. Stat. 1)."""
    a, b, c = _corners(tris, origin)
    six_v = np.einsum("ij,ij->i", a, _cross(b, c))
    volume = float(six_v.sum()) / 6.0
    return _moments(six_v, a, b, c, 24.0, 120.0, volume, origin)


def surface_integrals(tris: np.ndarray, origin: np.ndarray) -> Integrals:
    """Over the surface: ∫dA, ∫r dA = Σ A_t (a+b+c)/3, ∫r_i r_j dA = Σ A_t/12 (Σ_k a_i a_j + s_i s_j)."""
    a, b, c = _corners(tris, origin)
    two_a = np.linalg.norm(_cross(b - a, c - a), axis=1)
    return _moments(two_a, a, b, c, 6.0, 24.0, float(two_a.sum()) / 2.0, origin)


def repair(tris32: np.ndarray) -> tuple[np.ndarray, bool, list[str]]:
    """Merge vertices, fix the winding and fill small holes (trimesh); (triangles, closed now, notes)."""
    import trimesh

    vertices = np.asarray(tris32, dtype=np.float64).reshape(-1, 3)
    mesh = trimesh.Trimesh(vertices=vertices, faces=np.arange(len(vertices)).reshape(-1, 3), process=True,
                           validate=True)
    notes = []
    before = len(mesh.faces)
    trimesh.repair.fix_winding(mesh)
    if not mesh.is_watertight:
        mesh.fill_holes()
        if len(mesh.faces) > before:
            notes.append(f"filled holes with {len(mesh.faces) - before} triangles")
    return np.asarray(mesh.triangles, dtype=np.float32), bool(mesh.is_watertight), notes
