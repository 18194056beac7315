"""The rocket frame of a mesh: the affine map from the file's coordinates (x from the nose tip aft, the axis
along x), its long axis or the one it is a body of revolution about, the body's centre line, the nose end."""
from __future__ import annotations

import math

import numpy as np

from . import sections as mesh_sections
from .recognise import pointed_end, station_grid

SYMMETRY_CHECK = 4.0    # principal moments closer than this: check which axis the mesh is round about
CIRCLE_REFITS = 3       # fits of each section's circle to the rays within 3 % of the one before
CENTRE_TOLERANCE = 1e-3  # of the body radius: section centres this close to the centre line are on it


def axis_name(v: np.ndarray) -> str:
    i = int(np.argmax(np.abs(v)))
    return ("+" if v[i] > 0 else "-") + "xyz"[i]


def basis(e1: np.ndarray) -> np.ndarray:
    """Rows e1, e2, e3 of a right-handed orthonormal frame with e1 given."""
    e1 = e1 / np.linalg.norm(e1)
    helper = np.eye(3)[int(np.argmin(np.abs(e1)))]
    e2 = helper - (helper @ e1) * e1
    e2 /= np.linalg.norm(e2)
    return np.stack([e1, e2, np.cross(e1, e2)])


def circle_centres(x: np.ndarray, envelope: np.ndarray,
                   radius: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The circle (Kåsa 1976) of the body's outer surface at each station: (x, cy, cz) where good.

    Its points are the outer envelope along each ray (``radial_envelope``: one point per ray, so a finely
    faceted strip or lug weighs no more than its width, and a tube's inner wall is not among them). First
    the rays within 20 % of the body radius, then again and again those within 3 % of the circle fitted:
    a band about the provisional axis instead keeps only the arcs that lie at that distance from it, on both
    sides of it alike, and the fit comes back to the axis it started from. A strip glued along one side
    (an Estes scale model's conduits) tilts the principal axis by 0.15°; the centre line must correct it."""
    bins = envelope.shape[1]
    theta = (np.arange(bins) + 0.5) * 2 * np.pi / bins       # the rays of radial_envelope
    y, z = envelope * np.cos(theta), envelope * np.sin(theta)
    use = np.abs(envelope - radius[:, None]) < 0.2 * radius[:, None]
    for _ in range(CIRCLE_REFITS):
        cy, cz, r = _kasa(y, z, use)
        use = np.abs(np.hypot(y - cy[:, None], z - cz[:, None]) - r[:, None]) < 0.03 * r[:, None]
    cy, cz, r = _kasa(y, z, use)
    good = (use.sum(axis=1) >= bins // 4) & (radius > 0.3 * radius.max()) & np.isfinite(cy) & np.isfinite(cz)
    return x[good], cy[good], cz[good]


def _kasa(y: np.ndarray, z: np.ndarray, use: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per row (station), the least-squares circle y² + z² = 2·cy·y + 2·cz·z + c through the points ``use``
    marks (Kåsa 1976): (cy, cz, r), NaN where the points do not fix a circle."""
    w = np.where(use, 1.0, 0.0)
    q = y * y + z * z

    def s(v):
        return (w * v).sum(axis=1)
    m = np.stack([np.stack([4 * s(y * y), 4 * s(y * z), 2 * s(y)], -1),
                  np.stack([4 * s(y * z), 4 * s(z * z), 2 * s(z)], -1),
                  np.stack([2 * s(y), 2 * s(z), s(np.ones_like(y))], -1)], -2)
    rhs = np.stack([2 * s(y * q), 2 * s(z * q), s(q)], -1)
    ok = (use.sum(axis=1) >= 8) & (np.abs(np.linalg.det(m)) > 0)
    sol = np.full((len(y), 3), np.nan)
    sol[ok] = np.linalg.solve(m[ok], rhs[ok][..., None])[..., 0]
    r = np.sqrt(np.maximum(sol[:, 2] + sol[:, 0] ** 2 + sol[:, 1] ** 2, 0.0))
    return sol[:, 0], sol[:, 1], r


class Frame:
    """The affine map from the file's (centred) coordinates to the rocket frame: X = P Aᵀ + b."""

    def __init__(self, a: np.ndarray, b: np.ndarray):
        self.a, self.b = a, b

    def then(self, a: np.ndarray, b: np.ndarray) -> "Frame":
        return Frame(a @ self.a, self.b @ a.T + b)

    def apply(self, tris32: np.ndarray, centre: np.ndarray) -> np.ndarray:
        """The file's float32 triangles (uncentred) in the rocket frame, float32 (one matrix product)."""
        a = self.a.astype(np.float32)
        b = (self.b - centre @ self.a.T).astype(np.float32)
        v = tris32.reshape(-1, 3)
        out = np.empty_like(v)
        # Column by column, not a BLAS product: with busy cores threaded BLAS on (N, 3) stalls badly.
        for i in range(3):
            col = out[:, i]
            np.multiply(v[:, 0], a[i, 0], out=col)
            col += v[:, 1] * a[i, 1]
            col += v[:, 2] * a[i, 2]
            col += b[i]
        return out.reshape(tris32.shape)

    def axial(self, tris32: np.ndarray, centre: np.ndarray) -> np.ndarray:
        """Only the rocket-frame x of every corner, (n, 3) float32."""
        a = self.a[0].astype(np.float32)
        b = np.float32(self.b[0] - centre @ self.a[0])
        out = tris32[:, :, 0] * a[0]
        out += tris32[:, :, 1] * a[1]
        out += tris32[:, :, 2] * a[2]
        out += b
        return out

    def point(self, p: np.ndarray) -> np.ndarray:
        """A point given in the centred file coordinates, in the rocket frame (float64)."""
        return p @ self.a.T + self.b


def nose_at_plus(st, radius, plates, nose: str | None, warnings: list[str]) -> bool:
    """True if the nose is at the + end of the provisional x axis (then the frame is turned round)."""
    if nose is not None:
        return nose == "+"
    if plates:
        return _fin_reading(st, radius, plates)[0]
    k = max(2, len(radius) // 8)
    fore, aft = float(np.mean(radius[:k])), float(np.mean(radius[-k:]))
    warnings.append("no fins found: the nose is taken to be the narrower end (give --nose if it is not)")
    return aft < fore


FULL = 0.9      # of the body's widest radius: where an end's taper (a nose, a tail cone, a plume) ends
BESIDE = 1.0    # body radii: fins whose nearer edge is at most this far from an end's taper stand at it (a plume or
                # tail cone behind the fins' trailing edge, a boat tail under them)
CLEAR_CUE = 1 / 6   # of the length off its middle: fins this far toward one end say which it is on their own


def _fin_reading(st, radius, plates) -> tuple[bool, str | None]:
    """(whether the nose is at the + end, why that is in doubt or None) from the fins and the ends' shapes. The end
    away from the fins, whatever the ends' shapes, was taken before: a plume longer than the fins' distance from
    the nose turned the test rocket round (STABLE and GO, read from the plume's tip), and so did fins just behind the
    nose (a flat tail taken as its nose: "a fin can alone"). Both ends pointed (a nose, and a plume or tail cone),
    the fins standing at one end's taper and not at the other's, that end is the tail; at neither, fins clearly
    toward one end (CLEAR_CUE) say it; else it is in doubt, and so is the one pointed end being the fins' (fins just
    behind a nose, or a fin can with a plume)."""
    x = st.x
    half = 0.5 * float(x[1] - x[0]) if len(x) > 1 else 0.0
    lo, length = float(x[0]) - half, float(x[-1] - x[0]) + 2 * half     # the grid's strips: the mesh's own ends
    mid = lo + 0.5 * length
    weight = np.array([q.height * (q.x1 - q.x0) for q in plates])
    centre = float(np.average([0.5 * (q.x0 + q.x1) for q in plates], weights=weight))
    fins_at_plus = centre >= mid
    taken = not fins_at_plus
    pointed = {end: bool((radius > 0).any()) and pointed_end(radius, at_plus=end) for end in (False, True)}
    if not pointed[fins_at_plus]:
        return taken, None      # no pointed end (a fin can, a tube), or the one pointed end away from the fins
    fore, aft = min(q.x0 for q in plates) - lo, max(q.x1 for q in plates) - lo
    if not pointed[taken]:
        return taken, ("the fins stand nearer its one pointed end, the other flat (fins just behind the nose, or a "
                       "fin can with a plume or nozzle modelled at its tail)")
    r_max = float(radius.max())
    full = np.flatnonzero(radius >= FULL * r_max)
    taper = {False: float(x[full[0]]) - lo, True: float(x[full[-1]]) - lo}   # where each end's taper meets the body
    at = {False: fore - taper[False] <= BESIDE * r_max, True: taper[True] - aft <= BESIDE * r_max}
    if at[False] != at[True]:
        return not at[True], None     # fins at one end's taper (a plume behind them): the nose is the other's
    if not at[False] and abs(centre - mid) >= CLEAR_CUE * length:
        return taken, None            # fins clearly toward one end, at neither taper: a rocket with a pointed tail
    return taken, (f"both ends are pointed (a nose, and a plume, nozzle or tail cone) and the fins, at {fore:.4g}–"
                   f"{aft:.4g} of its {length:.4g} units from the − end, do not tell them apart")


def nose_doubt(st, radius, plates, plus_end: str) -> str | None:
    """For ``Rocket.incomplete``, when no --nose is given: why the mesh's ends do not say which is the nose
    (``_fin_reading``), naming both readings; None when they do. ``plus_end``: the file axis's + end ("+z")."""
    if not plates:
        return None
    taken, why = _fin_reading(st, radius, plates)
    if why is None:
        return None
    ends = {True: plus_end, False: ("-" if plus_end[0] == "+" else "+") + plus_end[1]}
    why = why.replace("the − end", f"the {ends[False]} end")
    return (f"which end is the nose is not clear: {why}; read with the nose at the {ends[taken]} end (away from the "
            f"fins) or at the {ends[not taken]} end, the stations, the CP and the margin come out the other way round: "
            f"give --nose {ends[taken][0]} or --nose {ends[not taken][0]} (the nose at the {ends[taken]} or the "
            f"{ends[not taken]} end)")


OUTLINE_SECTORS = 64    # a section's outline for the circle fit: its farthest point in each of these sectors


def _outline(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A section's outer outline: in each sector round the axis through the centroid, its farthest point. The
    bore of a hollow part (a printed tube, transition or nose shell) is a second circle inside the first; a
    circle fitted through both fits neither, so a short hollow part was found round about no axis, or a
    wrong one."""
    if len(pts) == 0:
        return pts[:, 0], pts[:, 1]
    rho = np.hypot(pts[:, 0], pts[:, 1])
    sector = np.floor((np.arctan2(pts[:, 1], pts[:, 0]) + math.pi) / (2 * math.pi) * OUTLINE_SECTORS)
    order = np.lexsort((-rho, sector))
    first = order[np.r_[True, np.diff(sector[order]) != 0]]       # the farthest point of each sector
    return pts[first, 0], pts[first, 1]


def symmetry_axis(tris32: np.ndarray, centre: np.ndarray, vectors: np.ndarray, centroid: np.ndarray) -> np.ndarray:
    """Of the principal axes, the one the mesh is most nearly a body of revolution about: its cross-sections
    across that axis, a least-squares circle (Kåsa 1976) through each, and the median relative misfit of the
    section points. A section whose points do not go round their circle (a flat side) counts as a misfit."""
    sub = tris32[:: max(1, len(tris32) // 100_000)]
    best, best_score = vectors[:, -1], math.inf
    for i in range(3):
        b = basis(vectors[:, i])
        t = Frame(b, -centroid @ b.T).apply(sub, centre)
        x_lo, x_hi = float(t[:, :, 0].min()), float(t[:, :, 0].max())
        st = mesh_sections.stations(t, station_grid(x_lo, x_hi, 24))
        pts = np.concatenate([st.a, st.b]).astype(np.float64)
        k = np.concatenate([st.station, st.station])
        misfit = []
        for kk in range(24):
            yy, zz = _outline(pts[k == kk])
            if len(yy) < 8:
                continue
            a = np.column_stack([yy, zz, np.ones_like(yy)])
            sol, *_ = np.linalg.lstsq(a, yy * yy + zz * zz, rcond=None)
            cy, cz = sol[0] / 2, sol[1] / 2
            rr = math.sqrt(max(sol[2] + cy * cy + cz * cz, 0.0))
            sectors = np.unique(np.floor((np.arctan2(zz - cz, yy - cy) + math.pi) / (math.pi / 4)))
            if rr <= 0 or len(sectors) < 7:
                misfit.append(1.0)
                continue
            misfit.append(float(np.median(np.abs(np.hypot(yy - cy, zz - cz) - rr))) / rr)
        score = float(np.median(misfit)) if misfit else math.inf
        if score < best_score:
            best, best_score = vectors[:, i], score
    return best


def principal_frame(moments, tris32: np.ndarray, centre: np.ndarray, axis: str | None,
                    warnings: list[str]) -> tuple[Frame, float]:
    """(the provisional frame (file units, centred on the centroid), the degrees ``--axis`` lies off the long
    principal axis, 0 without it): x along the long principal axis of the volume (or surface) ``moments``, or
    ``--axis``; where the principal moments are close, the axis the mesh is most nearly a body of revolution
    about."""
    values, vectors = np.linalg.eigh(moments.central_second())
    principal = vectors[:, -1]
    principal = principal * np.sign(principal[np.argmax(np.abs(principal))])
    centroid = moments.first / moments.size
    tilt = 0.0
    if axis is not None:
        e1 = np.eye(3)["xyz".index(axis)]
        tilt = math.degrees(math.acos(min(1.0, abs(float(principal @ e1)))))
        if tilt > 1.0:
            warnings.append(f"--axis {axis}: the mesh's principal axis is {tilt:.1f}° away from it; using {axis}")
    else:
        e1 = principal
        if values[-2] > 0 and values[-1] / values[-2] < SYMMETRY_CHECK:
            e1 = symmetry_axis(tris32, centre, vectors, centroid)
            e1 = e1 * np.sign(e1[np.argmax(np.abs(e1))])
            if abs(float(e1 @ principal)) < 0.9:
                warnings.append("the mesh is not clearly longer than it is wide: its axis is taken as the one "
                                "it is most nearly a body of revolution about, not its longest (give --axis)")
            elif values[-1] / values[-2] < 1.5:
                warnings.append("the mesh is not clearly longer than it is wide: its long axis is uncertain "
                                "(give --axis)")
    return Frame(basis(e1), -centroid @ basis(e1).T), tilt


def centre_line(cx: np.ndarray, cy: np.ndarray, cz: np.ndarray, r_max: float) -> tuple[float, float, float, float]:
    """(by, ay, bz, az): the line cy = ay + by·x, cz = az + bz·x through the section circles' centres, fitted
    again without the centres off it by more than 3 median deviations (and 0.1 % of the radius): a few bad
    circles (a nose tip's coarse facets, the step onto a lug) must not tilt it, by an amount that changes
    with the mesh's roll against the rays."""
    keep = np.ones(len(cx), bool)
    for _ in range(3):
        (by, ay), (bz, az) = np.polyfit(cx[keep], cy[keep], 1), np.polyfit(cx[keep], cz[keep], 1)
        off = np.hypot(cy - (ay + by * cx), cz - (az + bz * cx))
        now = off <= max(3.0 * float(np.median(off[keep])), CENTRE_TOLERANCE * r_max)
        if now.sum() < 3 or np.array_equal(now, keep):
            break
        keep = now
    return float(by), float(ay), float(bz), float(az)


def on_centre_line(frame: Frame, st: mesh_sections.Stations, envelope: np.ndarray, radius: np.ndarray,
                   axis: str | None, warnings: list[str]) -> Frame:
    """``frame`` moved onto the body's own centre line: a line through the circles fitted to its sections
    (with ``--axis`` only shifted onto it, not tilted)."""
    cx, cy, cz = circle_centres(st.x, envelope, radius)
    if len(cx) < 3:
        return frame
    if axis is None:
        by, ay, bz, az = centre_line(cx, cy, cz, float(radius.max()))
    else:
        by = bz = 0.0
        ay, az = float(np.median(cy)), float(np.median(cz))
    d = np.array([1.0, by, bz])
    r1 = basis(d / np.linalg.norm(d))
    tilt = math.degrees(math.atan(math.hypot(by, bz)))
    if tilt > 0.5:
        warnings.append(f"the body's centre line is {tilt:.1f}° off the principal axis (asymmetric parts?): "
                        "the centre line is used")
    return frame.then(r1, -np.array([0.0, ay, az]) @ r1.T)


def in_rocket_frame(frame: Frame, scale: float, flip: bool, tris32: np.ndarray, centre: np.ndarray,
                    warnings: list[str]) -> tuple[Frame, np.ndarray, np.ndarray]:
    """(the final frame, the triangles in it, the unit vector of its x axis in file coordinates): scaled to
    metres, the nose to −x, the nose tip at x = 0."""
    frame = Frame(frame.a * scale, frame.b * scale)
    if flip:
        frame = frame.then(np.diag([-1.0, 1.0, -1.0]), np.zeros(3))
    t = frame.apply(tris32, centre)
    x_tip = float(t[:, :, 0].min())
    t[:, :, 0] -= np.float32(x_tip)
    frame = frame.then(np.eye(3), np.array([-x_tip, 0.0, 0.0]))
    axis_vector = frame.a[0] / np.linalg.norm(frame.a[0])
    if off_axis(axis_vector) > 0.5:
        warnings.append(f"the rocket's axis is not along a coordinate axis ({off_axis(axis_vector):.1f}° from "
                        f"{axis_name(axis_vector)[1]}): measured along its own axis")
    return frame, t, axis_vector


def off_axis(v: np.ndarray) -> float:
    """Degrees between the unit vector ``v`` and the nearest coordinate axis."""
    return math.degrees(math.acos(min(1.0, float(np.max(np.abs(v))))))


def rolled(frame: Frame, t: np.ndarray, angle: float) -> Frame:
    """``frame`` rolled by ``angle`` about x, and the rocket-frame triangles ``t`` with it (in place): the first
    fin then points along +y (roll 0), as in a design file; a mesh's roll reference is otherwise arbitrary."""
    c, s_ = math.cos(angle), math.sin(angle)
    y, z = t[:, :, 1].copy(), t[:, :, 2]
    t[:, :, 1] = np.float32(c) * y + np.float32(s_) * z
    t[:, :, 2] = np.float32(-s_) * y + np.float32(c) * z
    return frame.then(np.array([[1.0, 0.0, 0.0], [0.0, c, s_], [0.0, -s_, c]]), np.zeros(3))
