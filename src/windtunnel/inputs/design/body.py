"""The ``[[component]]`` stack: nose cone, body tubes and transitions, from the nose tip aft in the order listed.
"""
from __future__ import annotations

import math
import shlex
from dataclasses import replace

from ... import limits, shapes, units
from ...errors import InputError
from ...model import BodySegment, Structure
from .. import kept_parts
from .file_units import _units_misplaced, in_metres_unsaid
from .keys import COMPONENT_KEYS, FINISHES
from .overlaps import _tubes_apart
from .table import _Table, _array


def body_of(data: dict, table, file: str, where: str = "", x: float = 0.0, lower: bool = False,
            metres: bool | None = None) -> list[BodySegment]:
    """The ``[[component]]`` stack from ``x`` (``lower``: a lower stage's, without a nose); in a file read in
    ``metres`` for want of ``units`` (default: ``data`` has no ``units``) a component refused is first checked for a
    missed unit (``parts_sized`` checks the whole body, with its motor)."""
    metres = in_metres_unsaid(data) if metres is None else metres
    raw_components = _array(data, "component", file, where + "component")
    if not raw_components and not where and _extras_alone(data):
        raise InputError(file, "component", "missing: this reads as a mesh's --with file (only [[mass]], [motor] "
                                            "and [recovery] tables), not a design: give it with its mesh, "
                                            f"windtunnel analyze ROCKET.stl --with {shlex.quote(file)}")
    if not raw_components:
        raise InputError(file, where + "component", "missing: each stage needs its own body ([[stage.component]] "
                                                    "tables)" if where else "missing: a design needs at least a "
                                                    "nose cone ([[component]] kind = \"nose\")")
    try:
        tables = tuple(table(c, f"{where}component[{i}]", COMPONENT_KEYS) for i, c in enumerate(raw_components))
        body = list(kept_parts.part(_body, tables, x, False, lower))
    except InputError:
        lengths = [c["length"] for c in raw_components if isinstance(c.get("length"), (int, float))
                   and not isinstance(c["length"], bool) and math.isfinite(c["length"])]
        if metres and lengths and min(lengths) > 0:   # a size out of range in a file read in
            from ...plausibility.size import units_missing   # metres: the missing unit is the slip
            _units_misplaced(data, file)
            units_missing(sum(lengths), file, "units" in data)
        raise
    _tubes_apart(raw_components, body, tables, file, where)
    return body


def _extras_alone(data: dict) -> bool:
    """A file of a mesh's --with tables alone (load_extras' keys, some part among them): no design to analyse."""
    return bool(data) and set(data) <= EXTRAS_KEYS and bool(set(data) & {"mass", "motor", "recovery"})


EXTRAS_KEYS = {"units", "mass", "motor", "recovery"}


def _body(tables, x: float = 0.0, pod: bool = False, lower: bool = False) -> tuple[BodySegment, ...]:
    """The components stacked aft from ``x``; a pod's may start without a nose cone (an open or tailed pod),
    and a ``lower`` stage's has none (the nose is stage 1's, the top)."""
    segments: list[BodySegment] = []
    counts: dict[str, int] = {}
    too_thick = None   # (table, index, wall, diameter) of the first part whose wall is wider than its radius
    for i, t in enumerate(tables):
        kind = t.kind("component", ["nose", "body", "transition"])
        if kind is None:
            raise t.error("kind", "missing (nose, body or transition)")
        if kind == "nose" and lower:
            raise t.error("kind", "a nose cone below stage 1: stages are numbered from the top, and only stage 1 "
                                  "(the sustainer) has the nose")
        if kind == "nose" and i != 0:
            raise t.error("kind", "a nose cone must be the first component")
        if i == 0 and kind != "nose" and not (pod or lower):
            raise t.error("kind", "the first component must be the nose cone")
        counts[kind] = counts.get(kind, 0) + 1
        name = t.text("name", kind if counts[kind] == 1 else f"{kind} {counts[kind]}")
        length = t.length("length", required=True, positive=True)
        if kind == "transition":
            r_fore = t.length("fore_diameter", required=True, nonnegative=True, limit="diameter") / 2.0
            r_aft = t.length("aft_diameter", required=True, nonnegative=True, limit="diameter") / 2.0
            if r_fore == r_aft == 0:
                raise t.error("aft_diameter", "a transition needs a non-zero diameter")
            default_shape = "conical"
        else:
            r_aft = t.length("diameter", required=True, positive=True, limit="diameter") / 2.0
            r_fore = 0.0 if kind == "nose" else r_aft
            default_shape = "ogive" if kind == "nose" else "conical"
        shape, parameter = _shape(t, default_shape) if kind != "body" else ("conical", None)
        why = shapes.impossible(shape, length, r_fore, r_aft, parameter)
        if why:
            raise t.error("shape", why)
        structure = _said_solid(t, kind, t.structure(solid_default=kind != "body", extent=(x, x + length)))
        if kind == "body" and structure.thickness is None and structure.mass is None:
            raise t.error("thickness", "missing: a body tube needs its wall thickness")
        # a wall as thick as its radius is a solid part (OpenRocket's "filled", a body tube's too); past it, a slip
        if structure.thickness is not None and structure.thickness > max(r_fore, r_aft) and too_thick is None:
            too_thick = (t, len(segments), structure.thickness, max(r_fore, r_aft) * 2.0)   # said once all are read
        segments.append(BodySegment(kind=kind, name=name, x0=x, length=length, r_fore=r_fore, r_aft=r_aft,
                                    shape=shape, parameter=parameter, structure=structure,
                                    finish=t.text("finish", choices=FINISHES)))
        x += length
    if too_thick is not None:
        raise _wall_past_axis(segments, *too_thick)
    return tuple(segments)


def _said_solid(t: _Table, kind: str, structure: Structure) -> Structure:
    """``structure`` with a nose's or transition's ``solid = true``: solid and meant so (as an .ork's filled part,
    whose export writes it), so no shell check asks for its wall; ``solid = false`` only with its wall."""
    said = t.data.get("solid")
    if said is None:
        return structure
    if not isinstance(said, bool):
        raise t.error("solid", f"expected true or false, got {said!r}")
    if said and kind == "body":
        raise t.error("solid", "a body tube is a tube: give its wall thickness")
    if said and structure.thickness is not None:
        raise t.error("solid", "give either thickness (a hollow part's wall) or solid = true, not both")
    if not said and structure.thickness is None:
        raise t.error("thickness", "missing: solid = false says the part is hollow; give its wall thickness")
    return replace(structure, solid=said)


def _wall_past_axis(segments: list[BodySegment], t: "_Table", i: int, wall: float, wide: float) -> InputError:
    """A wall wider than its part's radius, and where the diameter is the slip (0.945, inches, beside 24 mm
    parts), the reading that gives its neighbour's size: the part before it, else the one after (a nose's)."""
    u = t.length_unit
    said = f"{units.to(wall, u):g} {u} is larger than the radius of its {units.to(wide, u):.4g} {u} diameter"
    near = [(s, "before") for s in reversed(segments[:i])] + [(s, "after") for s in segments[i + 1:]]
    near = [(2.0 * max(s.r_fore, s.r_aft), where) for s, where in near if max(s.r_fore, s.r_aft) > 0]
    if near and wide < 0.5 * min(d for d, _ in near):
        d, where = near[0]
        across = f"{units.to(d, u):.4g} {u}"
        fits = limits.reading_near(units.to(wide, u), d, u)
        said += (f"; did you mean {units.to(wide, u):.4g} {fits} (the part {where} it is {across} across)?" if fits
                 else f"; is the diameter in another unit (the part {where} it is {across} across)?")
    return t.error("thickness", said)


def _shape(t: _Table, default: str) -> tuple[str, float | None]:
    """A nose's or transition's shape and its parameter; a shape's other name ("tangent ogive", "von karman") is
    read as the shape (``shapes.SPELLINGS``), a tangent or secant ogive held to its parameter."""
    raw = t.data.get("shape")
    name = shapes.spelled(raw) if isinstance(raw, str) else None
    shape = shapes.SPELLINGS[name] if name else t.text("shape", default, list(shapes.SHAPES),
                                                       {**shapes.SPELLINGS, **shapes.LOOKALIKES})
    parameter = _shape_parameter(t, shape)
    why = shapes.ogive_named(name, parameter, t.has("parameter")) if name else None
    if why:
        raise t.error("shape", why)
    return shape, parameter


def _shape_parameter(t: _Table, shape: str) -> float | None:
    if shape not in shapes.PARAMETERS:
        if t.has("parameter"):
            raise t.error("parameter", f"the {shape} shape takes no parameter")
        return None
    default, low, high = shapes.PARAMETERS[shape]
    value = t.number("parameter", default)
    if not low <= value <= high and not (shape == "power" and value > 0):
        raise t.error("parameter", f"must be between {low:g} and {high:g} for the {shape} shape (got {value:g})")
    if shape == "power" and value <= 0:
        raise t.error("parameter", f"must be > 0 for the power shape (got {value:g})")
    return value
