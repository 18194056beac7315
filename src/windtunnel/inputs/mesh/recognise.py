"""Recognise a rocket in a mesh that is already in the rocket frame (x from the nose tip aft, metres).

Cross-sections give the body's own radius at each station (the median of the outer radius over roll, so
thin fins and lugs, which cover a small part of the circumference, do not count); what stands out beyond
it is grouped into protrusions; thin tall ones big enough are fins (a lug touching one split off), whose
planform is the mesh's own cut by the fin's own plane (through the axis, or turned by its cant). The profile
becomes continuous body segments: tubes, and one nose or transition per stretch between them, each the named
shape that fits it by least squares or else the measured profile as one tabulated segment.

    protrusions.py  what stands out beyond the body, and which section segments are whose
    fins.py         fin plates measured, their planforms cut, grouped into fin sets; the lugs
    profile.py      the measured profile as body segments of named shapes
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ...model import BodySegment, FinSet, LaunchLug
from . import sections as mesh_sections
from .fins import fin_sets, other_parts
from .profile import profile_segments
from .protrusions import Protrusion, find_protrusions, inner_reach, segment_pieces

STATIONS = 400          # axial stations for the profile and the outline
ROLL_BINS = 1024        # rays around the axis per station
POINTED = 0.3           # of the maximum radius: an aft end narrower than this "narrows to a point"
TAIL_TUBE = 1.0         # body diameters: a narrower tube reaching further than this aft of the fins is named


@dataclass
class Recognition:
    stations: mesh_sections.Stations
    radius: np.ndarray                     # body radius at each station
    envelope: np.ndarray                   # (K, bins) outer radius along each ray
    length: float                          # body length (nose tip to the aft end of the body)
    body: tuple[BodySegment, ...]
    fins: tuple[FinSet, ...]
    lugs: tuple[LaunchLug, ...]
    protrusions: list[Protrusion]
    piece: np.ndarray                      # per section segment: protrusion index, or −1 (body)
    warnings: list[str] = field(default_factory=list)
    front_face: bool = False               # the mesh starts with a flat face, not a pointed nose
    fin_members: tuple[tuple[int, ...], ...] = ()   # per fin set, the protrusions that are its fins
    staggered: tuple[str, ...] = ()        # fin sets whose fins stand at different stations (fins.staggered)
    unread: tuple[str, ...] = ()           # fin sets whose planform disagrees with the sections (fins.disagreement)
    holed: tuple[str, ...] = ()            # fin sets with openings through their plates (fins.OPENINGS)


def station_grid(x_min: float, x_max: float, count: int = STATIONS) -> np.ndarray:
    """Station positions at the centres of ``count`` equal strips (never exactly on a flat end face)."""
    dx = (x_max - x_min) / count
    return x_min + (np.arange(count) + 0.5) * dx


def pointed_end(radius: np.ndarray, at_plus: bool = False) -> bool:
    """Whether the body profile ``radius`` (by station) starts near the axis at that end (a nose), not at once at
    full radius (a flat face: a fin can's or a tube's end)."""
    r = radius[::-1] if at_plus else radius
    first = int(np.flatnonzero(r > 0)[0])
    near = r[first: first + max(4, len(r) // 20)]
    return bool(r[first] <= 0.5 * near.max())


def body_radius(envelope: np.ndarray, polygon: bool = True) -> np.ndarray:
    """The median outer radius over roll: the body's own, unaffected by parts covering < ½ of the circumference;
    a CAD export's polygon of a round body, the circle through its corners (corners.py) where ``polygon``."""
    median = np.median(envelope, axis=1)
    if not polygon:
        return median
    from .corners import corner_radius
    return corner_radius(envelope, median)


def turned(rec: Recognition, angle: float) -> Recognition:
    """The recognition seen in a frame rolled by ``angle`` about the axis (sections, roll angles)."""
    dtype = rec.stations.a.dtype
    c, s = dtype.type(math.cos(angle)), dtype.type(math.sin(angle))

    def roll(p):   # y' = c·y + s·z, z' = −s·y + c·z, element-wise (a BLAS product stalls on busy cores)
        return np.column_stack([c * p[:, 0] + s * p[:, 1], c * p[:, 1] - s * p[:, 0]])
    st = dataclasses.replace(rec.stations, a=roll(rec.stations.a), b=roll(rec.stations.b))
    prot = [dataclasses.replace(p, angle=(p.angle - angle) % (2 * math.pi)) for p in rec.protrusions]
    fins = tuple(dataclasses.replace(f, roll=(f.roll - angle) % (2 * math.pi)) for f in rec.fins)
    shift = int(round(angle / (2 * math.pi / rec.envelope.shape[1])))
    return dataclasses.replace(rec, stations=st, protrusions=prot, fins=fins,
                               envelope=np.roll(rec.envelope, -shift, axis=1))   # to the nearest bin


def recognise(tris: np.ndarray, warnings: list[str], stations_count: int = STATIONS,
              bins: int = ROLL_BINS, surfaces: bool = False, unit: str = "mm") -> Recognition:
    """``surfaces``: the file was not closed (open, or closed by repair), and may draw fins as single
    surfaces (``radial_envelope``); ``unit``: the file's, that the notes of its lugs give sizes in."""
    x_min, x_max = float(tris[:, :, 0].min()), float(tris[:, :, 0].max())
    x = station_grid(x_min, x_max, stations_count)
    st = mesh_sections.stations(tris, x)
    env = mesh_sections.radial_envelope(st, bins, surfaces=surfaces)
    radius = body_radius(env)
    if radius.max() <= 0:
        raise ValueError("no body of revolution found")
    prot = find_protrusions(st, env, radius)
    piece = segment_pieces(st, radius, prot, bins)
    inner_reach(st, piece, prot, radius)
    inside = np.flatnonzero(radius > 0)
    k_first, k_last = int(inside.min()), int(inside.max())
    dx = x[1] - x[0]
    if k_last == len(x) - 1:
        length = x_max
    else:
        length = float(x[k_last] + 0.5 * dx)
        warnings.append("parts extend behind the aft end of the body (fins?): the body's end is placed to within "
                        f"{dx * 500:.2f} mm")
    front_face = not pointed_end(radius)   # a fin can or tube alone starts at once at full radius
    start = x_min if k_first == 0 else float(x[k_first] - 0.5 * dx)
    # The aft end lies half a strip behind the last station: continue the profile's last slope to it.
    slope = (radius[k_last] - radius[k_last - 1]) / dx if k_last > k_first else 0.0
    r_end = max(float(radius[k_last] + slope * (length - x[k_last])), 0.0)
    body_x, body_r = x[k_first: k_last + 1], radius[k_first: k_last + 1]
    if front_face:
        px, pr = np.concatenate([[start], body_x, [length]]), np.concatenate([[body_r[0]], body_r, [r_end]])
    else:
        px, pr = np.concatenate([[start], body_x, [length]]), np.concatenate([[0.0], body_r, [r_end]])
    # Gaps (stations with nothing on the axis, between parts apart along it: an exploded view) are bridged
    # at the radius either side so the profile stays one piece; ``classify`` reports them.
    gap = pr <= 0
    gap[0] = gap[-1] = False
    if gap.any():
        pr[gap] = np.interp(px[gap], px[~gap], pr[~gap])
    body = profile_segments(px - x_min, pr, warnings)
    fins, members, staggered, unread, holed = fin_sets(tris, st, radius, prot, piece, warnings, length - x_min)
    lugs = other_parts(prot, {i for m in members for i in m}, float(radius.max()), warnings, fins, unit)
    _report_pointed_tail(body, fins, warnings)
    _report_tail_tube(body, fins, warnings)
    return Recognition(stations=st, radius=radius, envelope=env, length=length - x_min, body=body, fins=fins,
                       lugs=lugs, protrusions=prot, piece=piece, warnings=warnings, front_face=front_face,
                       fin_members=members, staggered=staggered, unread=unread, holed=holed)


def _report_pointed_tail(body: tuple[BodySegment, ...], fins: tuple[FinSet, ...], warnings: list[str]) -> None:
    """A last piece aft of the fins narrowing to a point is most likely a visual plume or a nozzle model."""
    if len(body) < 2 or not fins:
        return
    last, r_max = body[-1], max(max(s.r_fore, s.r_aft) for s in body)
    main = fins[0]
    # From the fin root's trailing edge on (a fitted shape's start may move a little into the tube before it).
    fins_end = main.x_root_le + 0.9 * main.root_chord
    if last.kind == "transition" and last.r_aft < POINTED * last.r_fore and last.x0 >= fins_end \
            and last.r_aft < POINTED * r_max:
        warnings.append(f"'{last.name}': the mesh narrows to a point over the last {last.length * 1000:.1f} mm, aft "
                        "of the fins (a visual flame plume or a motor nozzle model?): modelled as a tail cone, which "
                        "moves the CP forward; remove it from the export if it is not part of the rocket")


def _report_tail_tube(body: tuple[BodySegment, ...], fins: tuple[FinSet, ...], warnings: list[str]) -> None:
    """Narrower tubes reaching more than TAIL_TUBE calibers aft of the fins: most likely a motor or a motor
    tube left in the export (an OpenSCAD model that places the inner tube so). They count, so they are named."""
    if not fins:
        return
    r_max = max(max(s.r_fore, s.r_aft) for s in body)
    fins_end = max(f.x_root_le + f.root_chord for f in fins)
    tail = [s for s in body if s.kind == "body" and s.x0 >= fins_end - 0.02 * r_max and s.r_fore < 0.9 * r_max]
    reach = body[-1].x1 - fins_end
    if tail and reach > TAIL_TUBE * 2 * r_max:
        d = 2 * max(s.r_fore for s in tail)
        warnings.append(f"a tube {d * 1000:.1f} mm across, narrower than the body ({2 * r_max * 1000:.1f} mm), reaches "
                        f"{reach * 1000:.1f} mm behind the fins (a motor or motor tube left in the export?): it "
                        "counts in the mass and the outline, and the step down to it moves the CP forward; remove "
                        "it from the export if the rocket does not fly with it")
