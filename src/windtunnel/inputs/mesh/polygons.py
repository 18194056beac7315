"""Polygon faces (OBJ's and PLY's quads and n-gons) → triangles.

CAD tools write a planar face as one polygon; a convex one is split as a fan from its first corner (what
every reader does), a concave one by ear clipping in its own plane, so no triangle falls outside it (a fan
from a reflex corner would add area that is not there and take area that is). Ear clipping costs the cube
of the corners in Python: a concave polygon of more than ``EAR_CLIP_MAX`` corners (not written by CAD tools,
and a file could hold many) is fanned too (its signed area, so the volume, mass and CG, stay right).
"""
from __future__ import annotations

import numpy as np

EAR_CLIP_MAX = 32


def triangulate(vertices: np.ndarray, flat: np.ndarray, sizes: np.ndarray) -> np.ndarray:
    """(m, 3) vertex indices of the triangles of the polygons whose corners are ``flat`` (valid indices into
    ``vertices``, polygon after polygon) with ``sizes`` corners each (≥ 3), in the polygons' winding; the
    triangles of all triangles first, then those of each polygon size, each in file order."""
    starts = np.cumsum(sizes) - sizes
    pieces = []
    for size in np.unique(sizes).tolist():
        faces = flat[starts[sizes == size, None] + np.arange(size)]
        if size == 3:
            pieces.append(faces)
            continue
        convex = _convex(vertices[faces]) | (size > EAR_CLIP_MAX)
        fan = np.stack([faces[:, [0, k, k + 1]] for k in range(1, size - 1)], axis=1)
        pieces.append(fan[convex].reshape(-1, 3))
        pieces += [_ear_clip(vertices, f) for f in faces[~convex]]
    return np.concatenate(pieces) if pieces else np.empty((0, 3), np.int64)


def _normal(corners: np.ndarray) -> np.ndarray:
    """Newell's normal of each polygon (k, size, 3): the area-weighted normal, right for concave ones too."""
    nxt = np.roll(corners, -1, axis=1)
    return np.cross(corners, nxt).sum(axis=1)


def _turns(corners: np.ndarray) -> np.ndarray:
    """(k, size): each corner's turn (edge in × edge out) along the polygon's normal; > 0 where it is convex."""
    edges = np.roll(corners, -1, axis=1) - corners
    return np.einsum("kij,kj->ki", np.cross(np.roll(edges, 1, axis=1), edges), _normal(corners))


def _convex(corners: np.ndarray) -> np.ndarray:
    corners = corners.astype(np.float64)
    return (_turns(corners) >= 0).all(axis=1)


def _ear_clip(vertices: np.ndarray, face: np.ndarray) -> np.ndarray:
    """A simple (possibly concave) polygon's triangles by ear clipping (Meisters 1975), in its own plane."""
    corners = vertices[face].astype(np.float64)
    normal = _normal(corners[None])[0]
    normal /= max(np.linalg.norm(normal), 1e-300)
    u = np.cross(normal, np.eye(3)[int(np.argmin(np.abs(normal)))])
    u /= np.linalg.norm(u)
    p = np.stack([corners @ u, corners @ np.cross(normal, u)], axis=1)   # counter-clockwise in (u, v)
    left = list(range(len(face)))
    out = []

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    while len(left) > 3:
        n = len(left)
        for j in range(n):
            a, b, c = left[j - 1], left[j], left[(j + 1) % n]
            if cross(p[a], p[b], p[c]) <= 0:
                continue                                    # a reflex (or straight) corner is not an ear
            if any(cross(p[a], p[b], p[q]) >= 0 and cross(p[b], p[c], p[q]) >= 0 and cross(p[c], p[a], p[q]) >= 0
                   for q in left if q not in (a, b, c)):
                continue                                    # another corner inside: not an ear
            out.append((a, b, c))
            del left[j]
            break
        else:                                               # no ear (self-intersecting): fan the rest
            out += [(left[0], left[k], left[k + 1]) for k in range(1, len(left) - 1)]
            left = left[:3]
            break
    out.append(tuple(left))
    return face[np.array(out)]
