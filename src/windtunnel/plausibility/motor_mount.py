"""The motors in the rocket: each against the bore it sits in (``motor_fit``: its mount's, its tube's, the parts it
runs through, a mesh's own bore), running past its mount or into a motor carried ahead of it, hanging out behind,
and its nozzle against the aft end (a [motor] position meant as its front: ``_nozzle_inside``,
``stage_motor_position``)."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from .. import geometry, kept, units
from ..limits import RANGES, fitting_unit
from ..model import BodySegment, Rocket, part_alone
from .finding import Finding, IMPERIAL, _text, _text_in, units_table_of, written_unit


WIDE_BORE = 1.15       # a bore this much wider than the motor, with no mount tube, leaves it loose
# m: how far a bore may be under a motor's diameter and still take it. A motor's diameter is its nominal class,
# in whole millimetres in RASP files and the thrustcurve.org catalogue; the tubes sold for a class are written to
# the inch: 29 mm motors fly in mount tubes of 1.14 in bore (28.956 mm, 0.044 mm under), 18 mm ones in BT-20
# (0.710 in, 18.03 mm). 0.1 mm takes those and no bore that is really a size smaller (0.5 mm and more).
MOTOR_FIT = 1e-4
LOOSEST_BORE = 3.0   # motor diameters: the widest bore built round one (an 18 mm motor loose in a BT-60's 41 mm)
RULER_READINGS = ("mm", "cm", "in")   # a motor's other readings: feet is too near metres (3.3×) to tell a loose bore


def extras_metres(rocket) -> str:
    """The words, after a size, saying a mesh's --with file gave it in metres ("" for any other): an extras file
    with no units line reads its bare numbers as metres, which a mesh in mm does not say."""
    return (" as the --with file gives it: its bare numbers are metres unless a `units` line says otherwise"
            if rocket.mesh is not None and rocket.mesh.extras_unit == "m" else "")


def motor_size(unit: str, diameter: float, beside: float | None = None) -> str:
    """A motor's diameter in a file of ``unit``: a metric file's unit ("1.8 cm"), but in an inch or foot file the
    millimetres it is sold by first, "18 mm (0.71 in)" (not "0.7087 in", a size no motor is called by). Set
    ``beside`` a bore (m) to compare it with: the file's unit then gets the digits that tell the two apart."""
    digits = 4 if unit not in IMPERIAL else 2
    if beside is not None:
        digits = apart_digits(unit, diameter, beside, digits)
    said = _text_in(unit, diameter, digits)
    return said if unit not in IMPERIAL else f"{diameter * 1000:.3g} mm ({said})"


def apart_digits(unit: str, a: float, b: float, least: int = 4) -> int:
    """The significant digits (from ``least``, at most 6) that write lengths ``a`` and ``b`` (m) in ``unit`` as
    different numbers: a sentence comparing them must not print "1.1 in" beside "1.14 in" for 29 mm and 28.9 mm."""
    def said(x: float, n: int) -> str:
        return f"{units.to(x, unit):.{n}g}"
    return next((n for n in range(least, 7) if said(a, n) != said(b, n)), least)   # (the same: as few as any)


def _apart(rocket: Rocket, a: float, b: float) -> tuple[str, str]:
    """Lengths ``a`` and ``b`` (m) in the rocket's unit, each with the digits that tell them apart (``apart_digits``):
    a motor 0.01 mm longer than its 12.399 cm tube was "12.4 cm" beside "12.4 cm"."""
    n = apart_digits(rocket.length_unit, a, b)
    return _text_in(rocket.length_unit, a, n), _text_in(rocket.length_unit, b, n)


def holding_tube(body: tuple[BodySegment, ...], x0: float, x1: float) -> BodySegment | None:
    """The body tube of ``body`` (the rocket's, or a pod's) that holds the motor spanning ``x0``…``x1``: the one
    it lies along the most (a motor that overhangs its mount ends in a tail piece behind it), else the last one
    ahead of it."""
    def along(s: BodySegment) -> float:
        return min(s.x1, x1) - max(s.x0, x0)
    tubes = [s for s in body if s.kind == "body" and s.x0 < x1]
    most = max(tubes, key=along, default=None)
    return most if most is None or along(most) > 0 else tubes[-1]


def motor_fit(rocket: Rocket) -> list[Finding]:
    """Every motor the rocket carries against its bore: the burning one, each unlit one (an upper stage's, a second
    in its stage: ``Rocket.unlit_motors``) and the pods' (``pod_motors``). One check, one row: the burning motor's
    finding, a carried one's that fails before it (a motor that does not fit is as unbuildable unlit), or that
    warns (a sustainer's 13 mm motor loose in its 18 mm mount needs the adapter a single stage is told of)."""
    if rocket.mesh is not None and rocket.mesh.info.get("nose_turned"):
        return []   # --nose turned the mesh round (its verdict says so): its motor sits in the nose tip, not its mount
    if rocket.motor is not None and rocket.motor.motor.length > rocket.length and part_alone(rocket):
        return []   # a nose cone alone shorter than its motor (its verdict says so): the motor is in no mount of it
    out = [] if rocket.motor is None else _fit(rocket, rocket.motor)
    carried = [f for mount in (*rocket.unlit_motors, *rocket.pod_motors)
               for f in _fit(rocket, mount, carried=True) if f.status != "pass"]
    found = sorted(out + carried, key=lambda f: f.status != "fail")   # (stable: the burning motor's first)
    found = [f for f in found if f.status != "pass"] if carried else found   # a fail says nothing of one that fits
    if len(found) > 1:   # one check, one row (the report, the JSON's names): the first's numbers, every sentence
        found = [replace(found[0], message="; ".join(f.message for f in found))]
    return found


def _fit(rocket: Rocket, mount, carried: bool = False) -> list[Finding]:
    """One motor against its bore: the mount tube's (or its centering rings') inner diameter, else that of the body
    tube it lies along: the rocket's, or for a pod's motor the pod's own (its axis is not the rocket's). A carried
    motor (``carried``, not burning in this configuration) is named by the tube and the span it sits in."""
    motor = mount.motor
    body = rocket.body if mount.pod is None else mount.pod.body
    tube = holding_tube(body, mount.x_aft - motor.length, mount.x_aft)
    name, holder = motor.designation, "the motor mount"
    if carried:
        u = rocket.length_unit
        span = f"{units.to(mount.x_aft - motor.length, u):.4g}–{units.to(mount.x_aft, u):.4g} {u} from the nose tip"
        pod = f" of pod '{mount.pod.name}'" if mount.pod is not None else ""
        name += (f" carried unlit in '{tube.name}'{pod} ({span})" if tube is not None else f" carried unlit ({span})")
        holder = f"the motor mount of the {name}"
    seen = None   # a mesh's own bore at the motor: its outline is the hull's outside, no bore
    if mount.bore is None and tube is not None and rocket.mesh is not None and mount.pod is None:
        seen = rocket.mesh.motor_bore(mount.x_aft - motor.length, mount.x_aft, tube)
        if seen.diameter is None:
            return [_unseen_bore(rocket, motor, name, seen)]
    if mount.bore is not None:
        bore, where = mount.bore, "the motor mount's bore"
    elif seen is not None:
        bore, where = seen.diameter, seen.where
    elif tube is not None:
        t = tube.structure.thickness or 0.0
        bore, where = 2.0 * (tube.r_fore - t), f"the bore of '{tube.name}'"
    else:   # held to the inside of the parts it runs through, as in a tube: a solid nose gives it no room
        return [_narrowest_part(rocket, mount, body, name) or
                Finding("motor_fit", "warn", motor_size(rocket.length_unit, motor.diameter), "",
                        f"the {name} sits in no body tube")]
    d = motor_size(rocket.length_unit, motor.diameter, beside=bore)
    least = 2 if rocket.length_unit in IMPERIAL else 4   # (as motor_size's: "29 mm (1.1 in) motor  1.1 in bore")
    bore_said = _text_in(rocket.length_unit, bore, apart_digits(rocket.length_unit, motor.diameter, bore, least))
    value, limit = f"{d} motor", f"{bore_said} bore"
    numbers = {"number": motor.diameter, "bound": bore, "unit": "m", "comparison": "at_most"}   # (fit: MOTOR_FIT)
    inner = 2.0 * (tube.r_fore - (tube.structure.thickness or 0.0)) if tube is not None else None
    if mount.bore is not None and inner is not None and bore > inner + 1e-5:   # "54" in an inch file: 54 in
        u = written_unit(rocket) or rocket.length_unit   # (a mesh's --with file's bare 18: 18 m, not "1.8e+04 mm")
        fits = fitting_unit(units.to(bore, u), motor.diameter - MOTOR_FIT, inner, exclude=u,
                            readings=("mm", "cm", "in"))
        hint = f"; did you mean {units.to(bore, u):g} {fits}?" if fits else ""
        return [Finding("motor_fit", "fail", value, f"{_text(rocket, inner)} tube",
                        f"{holder}'s bore ({_text_in(u, bore)}{extras_metres(rocket)}) is wider than the inside of "
                        f"'{tube.name}' ({_text(rocket, inner)}) it stands in: no rocket is built so, its size or "
                        f"unit is off{hint}", bore, inner, "m", "at_most")]
    if mount.bore is None and (open_ := _fit_by_reading(rocket, motor, bore)):   # the mesh's bore, in a unit guessed
        return [Finding("motor_fit", "warn", value, limit, f"the {name} {open_}", **numbers)]
    if motor.diameter > bore + MOTOR_FIT:
        u = written_unit(rocket) if mount.bore is not None else None   # a bore the user typed: its unit's slip?
        fits = u and fitting_unit(units.to(bore, u), motor.diameter - MOTOR_FIT,
                                  inner if inner is not None else LOOSEST_BORE * motor.diameter, exclude=u,
                                  readings=RULER_READINGS)   # (0.71 in a mm file: 0.71 in, 18.03 mm, takes an 18 mm)
        hint = f"; did you mean {units.to(bore, u):g} {fits}?" if fits else ""
        if not hint and (whole := _file_unit_slip(rocket, motor, bore, where)) is not None:
            hint = f"; {whole}"   # the whole file in another unit: its tube is as narrow, so no one field fits
        return [Finding("motor_fit", "fail", value, limit,
                        f"the {name} is {d} wide, {where} only {bore_said}: it does not fit{hint}",
                        **numbers)]
    narrow = _narrowest_part(rocket, mount, body, name)
    if narrow is not None:
        return [narrow]
    if not carried and (clash := _into_motor(rocket, mount, name)) is not None:
        return [clash]
    if (long := _past_mount(rocket, mount, name)) is not None:
        return [long]
    out = [] if carried else _nozzle_inside(rocket, mount)
    if (hanging := _hanging_out(rocket, mount, name)) is not None:
        out.append(hanging)
    if tube is not None and mount.x_aft - motor.length < tube.x0 - 1e-6:
        long, tube_long = _apart(rocket, motor.length, tube.length)
        out.append(Finding("motor_fit", "warn", long, tube_long,
                           f"the {motor.designation} ({long} long) reaches "
                           f"{_text(rocket, tube.x0 - (mount.x_aft - motor.length))} forward of '{tube.name}', the "
                           f"{tube_long} tube it sits in", motor.length, tube.length, "m", "at_most"))
    if (whole := _file_unit_slip(rocket, motor, bore, where)) is not None:
        out.append(Finding("motor_fit", "fail", value, limit, f"the {d} {name} sits in {where} ({_text(rocket, bore)}"
                           f"), {bore / motor.diameter:.3g} times its width, where none is built over "
                           f"{LOOSEST_BORE:g}: {whole}", **numbers))
    elif mount.bore is None and bore > WIDE_BORE * motor.diameter and not (seen and seen.mount):
        out.append(Finding("motor_fit", "warn", value, limit,
                           f"the {d} {name} sits loose in {where} ({_text(rocket, bore)}) with no "
                           f"motor mount: {_mount_hint(rocket)}", **numbers))
    elif bore > WIDE_BORE * motor.diameter:   # a mount of another size: an adapter holds it, or a slip of units
        out.append(Finding("motor_fit", "warn", value, limit,
                           f"the {d} {name} sits loose in {where} ({_text(rocket, bore)}): a motor "
                           "adapter holds it (its mass belongs in the model), or the mount's size or unit is off",
                           **numbers))
    if len(out) > 1:   # one check, one row (the report, the JSON's names): the first's numbers, both sentences
        out = [replace(out[0], message="; ".join(f.message for f in out))]
    unchecked = "" if mount.bore is None or mount.mount_fore is not None or rocket.source.lower().endswith(".ork") \
        else "; its length is not checked"   # ([motor] mount_length gives it: README; one line in the report's table)
    return out or [Finding("motor_fit", "pass", value, limit, f"the {motor.designation} fits {where}{unchecked}",
                           **numbers)]


HELD_SHARE = 0.5   # of a motor's length: held in its mount over less than this, most of it hangs out behind


def _hanging_out(rocket: Rocket, mount, name: str) -> Finding | None:
    """A motor standing out behind its mount tube (``MotorMount.mount_aft``: an .ork's <overhang>) and out of the
    airframe's aft end, held over less than half its length: its thrust is taken by the little held (a slipped
    overhang: 50 mm of a C6's 70 in a 75 mm mount, 55 mm out of the tail). None: most of it is held, no overhang
    is given, or it stands out into the tail parts behind its mount (a tail tube, a boat tail), which hold it."""
    motor = mount.motor
    tail = max((s.x1 for s in rocket.body), default=mount.x_aft)
    if mount.mount_aft is None or mount.x_aft - mount.mount_aft <= 1e-6 or mount.x_aft <= tail + 1e-6:
        return None
    front = mount.x_aft - motor.length
    fore = front if mount.mount_fore is None else max(front, mount.mount_fore)
    held = max(mount.mount_aft - fore, 0.0)
    if held >= HELD_SHARE * motor.length:
        return None
    held_said, half = _apart(rocket, held, HELD_SHARE * motor.length)
    return Finding("motor_fit", "warn", f"{held_said} held", f"≥ {half}",
                   f"the {name} stands {_text(rocket, mount.x_aft - mount.mount_aft)} out behind its mount: "
                   f"{held_said} of its {_text(rocket, motor.length)} held, its aft end "
                   f"{_text(rocket, mount.x_aft - tail)} behind the airframe's aft end; is the mount's overhang off?",
                   held, HELD_SHARE * motor.length, "m", "at_least")


def _file_unit_slip(rocket: Rocket, motor, bore: float, where: str) -> str | None:
    """The words naming a design's units line where its motor says the whole file is in another unit: a bore over
    LOOSEST_BORE motor diameters in the file's unit, that takes the motor read in another unit in which the rocket
    is a model rocket's length too: snugly (within WIDE_BORE: a mount's bore), or within LOOSEST_BORE where the
    file's length is past any usual rocket's and that reading's is not (the Alpha III's mm numbers under units "in":
    a 7.9 m, 323 kg rocket round an 18 mm C6 in an 18 in bore; in mm 312 mm long, an 18 mm bore). A 4 in tube round
    a 29 mm motor with no mount (3.5 times) is no slip: in cm it is 40 mm, and 43 in is a usual length. None: no
    such reading. A bore the motor does not fit at all (an inch kit's 0.736 under units "cm") is read alike, the
    reading taking it snugly."""
    u = written_unit(rocket)
    narrow = bore < motor.diameter - MOTOR_FIT
    if rocket.mesh is not None or u not in units.LENGTH or not (narrow or bore > LOOSEST_BORE * motor.diameter):
        return None
    r, usual = RANGES["rocket_length"], RANGES["usual_rocket_length"].high
    k = units.LENGTH[u]
    odd = rocket.length > usual

    def takes(v: str) -> bool:
        read, long = bore / k * units.LENGTH[v], rocket.length / k * units.LENGTH[v]
        loosest = LOOSEST_BORE if odd and long <= usual and not narrow else WIDE_BORE
        return motor.diameter - MOTOR_FIT <= read <= loosest * motor.diameter and r.low <= long <= r.high
    fits = [v for v in RULER_READINGS if v != u and takes(v)]
    if not fits:
        return None
    v = min(fits, key=lambda x: abs(math.log(bore / k * units.LENGTH[x] / motor.diameter)))   # the snuggest
    as_v = units.LENGTH[v] / k
    return (f"are the file's lengths in {v}, not {u}? Read so the rocket is {_text_in(v, rocket.length * as_v)} "
            f"long, {where} {_text_in(v, bore * as_v)}: change the units line{units_table_of(rocket)} to "
            f"length = \"{v}\"")


def _into_motor(rocket: Rocket, mount, name: str) -> Finding | None:
    """The burning motor running into a motor carried unlit on the axis (an upper stage's alone in its mount: not a
    cluster's, a pod's or one lit beside it): two motors cannot share a length of tube, as a design file's stages are
    refused (inputs/design_stages._no_shared_tube). An .ork with --motor 2=J800-P read GO, "it stands out into the
    tube ahead", its 1219 mm booster motor through the sustainer's J825R."""
    if mount.pod is not None or mount.count != 1:
        return None
    front = mount.x_aft - mount.motor.length
    beside = getattr(rocket, "beside_motors", ())   # (a stand-in rocket of its outline alone has none)
    for other in getattr(rocket, "unlit_motors", ()):
        if other.pod is not None or other.count != 1 or other in beside:
            continue
        ahead = other.x_aft - other.motor.length
        overlap = min(mount.x_aft, other.x_aft) - max(front, ahead)
        if overlap > 1e-4:   # (0.1 mm: a motor flush against the one above it is no overlap, as a design's)
            u = rocket.length_unit

            def span(a: float, b: float) -> str:
                return f"{units.to(a, u):.4g}–{units.to(b, u):.4g} {u}"
            where = f" in '{other.owner}'" if other.owner else ""
            return Finding("motor_fit", "fail", _text(rocket, overlap), "no overlap",
                           f"the {name} ({span(front, mount.x_aft)} from the nose tip) runs {_text(rocket, overlap)} "
                           f"into the {other.motor.designation} carried unlit{where} ({span(ahead, other.x_aft)}): "
                           "two motors cannot share a tube (a shorter motor, or move one)", overlap, 0.0, "m",
                           "at_most")
    return None


# m: how far a motor may run past its mount's fore end and still be held by it: motor files give lengths in whole
# millimetres (an Estes C6's 70 mm, its 2.75 in BT-20 mount 69.85 mm: 0.15 mm over, warned of as a motor standing out)
MOUNT_LENGTH_FIT = 5e-4


def _past_mount(rocket: Rocket, mount, name: str) -> Finding | None:
    """A motor running forward past its mount tube's fore end (``MotorMount.mount_fore``: a design's [motor]
    mount_length, an .ork's inner tube), its aft end free to stand out behind the mount: a fail where a mass stated
    between the two ends would block it (a drogue, a payload), else a warning naming the parts it reaches past. None:
    it fits, or the length is unknown."""
    fore, front = mount.mount_fore, mount.x_aft - mount.motor.length
    if fore is None or front >= fore - MOUNT_LENGTH_FIT:
        return None
    room = mount.x_aft - fore   # the mount's length, and the overhang behind it
    hit = sorted((m for m in rocket.masses if front < m.x < fore and m.origin != "motor"), key=lambda m: m.x)
    into = "; its forward end, " + _text(rocket, front) + " from the nose tip, runs past " + \
        ", ".join(f"'{m.name}' ({_text(rocket, m.x)})" for m in hit) if hit else ""
    # Into a mass stated there (a drogue, a payload, an av-bay) it is no rocket built so; past the open tube ahead, or
    # parts built of a material (a coupler's or a ring's hole may let it through: their shapes are not kept), it may
    # be one, its thrust taken at the aft by a thrust ring or retainer: a warning to check
    blocked = any(m.origin == "given" for m in hit)
    fit = "it does not fit (a longer mount, or a shorter motor)" if blocked else \
        "it stands out into the tube ahead: check that nothing there is in its way and that a thrust ring or " \
        "retainer takes its thrust (or fly a longer mount)"
    long, mount_long = _apart(rocket, mount.motor.length, room)
    return Finding("motor_fit", "fail" if blocked else "warn", long,
                   f"≤ {mount_long}", f"the {name} ({long} long) reaches "
                   f"{_text(rocket, fore - front)} forward of the fore end of its motor mount tube "
                   f"({_text(rocket, fore)} from the nose tip): {fit}{into}{_mount_length_slip(rocket, mount, room)}",
                   mount.motor.length, room, "m", "at_most")


def _mount_length_slip(rocket: Rocket, mount, room: float) -> str:
    """"; did you mean mount_length = 2.75 in?" where a design's mount, too short for its motor, holds it read in
    another unit and fits in the rocket ahead of the motor's aft end (2.75 in a mm file: a 2.75 mm mount for a
    70 mm C6); "" otherwise."""
    u = written_unit(rocket)
    if u is None or rocket.mesh is not None:
        return ""
    fits = fitting_unit(units.to(room, u), mount.motor.length - MOUNT_LENGTH_FIT, mount.x_aft, exclude=u,
                        readings=("mm", "cm", "in"))
    return f"; did you mean mount_length = {units.to(room, u):.4g} {fits}?" if fits else ""


def _fit_by_reading(rocket: Rocket, motor, bore: float) -> str | None:
    """How a motor's fit in a mesh's own ``bore`` (m, in the unit taken) turns on its units, when they are a guess
    and the readings left open disagree (0.72 in a 19.7-unit rocket: an 18 mm motor fits it in inches, not at 7.2 mm
    in cm); None when they agree (then the fit holds whatever the unit) or the unit is not a guess."""
    readings = getattr(rocket.mesh, "units_open", ())
    if len(readings) < 2:
        return None
    taken = units.LENGTH[readings[0]]
    fits = {u: motor.diameter <= bore * units.LENGTH[u] / taken + MOTOR_FIT for u in readings}
    if len(set(fits.values())) < 2:
        return None
    said = {ok: [f"{_text_in('mm', bore * units.LENGTH[u] / taken)} in {u}" for u in readings if fits[u] is ok]
            for ok in (True, False)}
    return (f"fits the mesh's bore as {' or '.join(said[True])}, not as {' or '.join(said[False])}: whether it fits "
            "depends on the units, a guess: give --units")


def _unseen_bore(rocket: Rocket, motor, name: str, seen) -> Finding:
    """The motor of a mesh that shows no bore around it (drawn solid there, or open): not a pass, not a fail."""
    # Each reason worded only for its own case: an open mesh's has no station where it is solid (solid_at None)
    if seen.why == "solid":
        why = f"the mesh is solid on its axis {_text(rocket, seen.solid_at)} from the nose tip, with no inner wall " \
            "there (drawn solid, or plugged)"
    elif seen.why == "open":
        why = "the mesh is open (not watertight), so its inside is not told from its outside and no bore is seen"
    else:
        why = "the mesh has nothing around the motor"
    return Finding("motor_fit", "info", f"{motor_size(rocket.length_unit, motor.diameter)} motor", "bore unknown",
                   f"the bore for the {name} is not known from the mesh: {why}; check that it fits the motor mount "
                   "(or give [motor] mount_diameter in a --with file)")


def _narrowest_part(rocket: Rocket, mount, body: tuple[BodySegment, ...], name: str) -> Finding | None:
    """The fail of a motor wider than the inside of a part it runs through: a body tube's bore, a nose's or a
    transition's (a tail cone's, a boattail's) cavity at each station of the motor's span (its outer radius less
    its wall, ``geometry.inner_radius``; a solid part has none). The narrowest governs; None: it fits every part.
    A mount tube's own wall is not known, so the motor is held to the part's inside (never a false fail). The part
    of a motor that overhangs the tail is in no part (``_nozzle_inside`` and the overhang say that). A mesh's parts
    are its outline only (no wall, no cavity): its motor is held to the tube it lies in alone. OpenRocket checks a
    motor against its mount tube only (its motor chooser's diameter filter), not the parts around it."""
    if rocket.mesh is not None:
        return None
    x0, x1 = mount.x_aft - mount.motor.length, mount.x_aft
    rooms = [room for s in body if min(s.x1, x1) - max(s.x0, x0) > 1e-6
             for room in [_room(s, max(s.x0, x0), min(s.x1, x1))]]
    if not rooms:
        return None
    width, x, seg = min(rooms, key=lambda room: room[0])
    d = mount.motor.diameter
    if not d > width + MOTOR_FIT:
        return None
    into = min(seg.x1, x1) - max(seg.x0, x0)
    aft_end = max(s.x1 for s in body)
    what = _part_word(seg, aft_end)
    at = ("" if seg.kind == "body" else " at its aft end" if x >= seg.x1 - 1e-6 else " at its fore end"
          if x <= seg.x0 + 1e-6 else f" {_text(rocket, x - seg.x0)} aft of its fore end")
    solid = seg.structure.thickness is None and seg.kind != "body"
    inner = _text_in(rocket.length_unit, width, apart_digits(rocket.length_unit, d, width))
    inside = ("which is solid (no wall thickness), with no room for it" if solid else f"which is {inner} inside{at}")
    way = "forward" if x > 0.5 * (x0 + x1) else "aft"
    remedy = f"move the motor {way} or widen " + ("the tail" if what == "tail cone" else f"'{seg.name}'")
    hollow = (f"give '{seg.name}' its wall `thickness` if it is hollow" if rocket.source.lower().endswith(".toml")
              else f"make '{seg.name}' hollow if it is")
    if solid:
        remedy = f"move the motor {way}, or {hollow}"
    if holding_tube(body, x0, x1) is None:   # no tube to move it into: a nose cone and fins alone
        remedy = "add a body tube to hold it (it sits in none)" + (f", or {hollow}" if solid else "")
    called = what if seg.name == what else f"{what} '{seg.name}'"
    size = motor_size(rocket.length_unit, d, beside=width)
    said = f"the {name} ({size}) reaches {_text(rocket, into)} into the {called}, {inside}: {remedy}"
    return Finding("motor_fit", "fail", f"{size} motor", f"{inner} inside", said,
                   d, width, "m", "at_most")


@kept.by_value(64)   # a sweep of other fields asks it of the same segment and span in every variant
def _room(seg: BodySegment, x0: float, x1: float) -> tuple[float, float, BodySegment]:
    """(the narrowest inside diameter of ``seg`` over ``x0``…``x1``, the station of it, the part). A body tube: its
    bore (a tube given no wall, only a measured mass, as thin, as ``_fit`` takes it); a nose or transition: its
    cavity at the span's ends and the segment's own stations between (its narrowest point on a curved profile)."""
    t = seg.structure.thickness
    if seg.kind == "body":
        return 2.0 * (seg.r_fore - (t or 0.0)), x0, seg
    if t is None:   # a solid part: no room at all (anywhere along the span)
        return 0.0, 0.5 * (x0 + x1), seg
    x = seg.stations()
    x = np.concatenate(([x0, x1], x[(x > x0) & (x < x1)]))
    inside = 2.0 * geometry.inner_radius(seg, x)
    i = int(np.argmin(inside))
    return float(inside[i]), float(x[i]), seg


def _part_word(seg: BodySegment, aft_end: float) -> str:
    """What a reader calls the part: a transition narrowing to the tail is its tail cone."""
    if seg.kind == "transition":
        return "tail cone" if seg.r_aft < seg.r_fore and seg.x1 >= aft_end - 1e-9 else "transition"
    return {"nose": "nose cone", "body": "body tube"}.get(seg.kind, seg.kind)


def stage_motor_position(rocket: Rocket, aft_end: str) -> list[Finding]:
    """The burning motor of an upper stage's flight configuration (stages 1…k, stage k's motor lit) against that
    configuration's own aft end, as a single stage's is (``_nozzle_inside``). In the stack it is carried unlit ahead of
    the stages below, where no aft end is its own: a sustainer's ``position = 250`` meant as its front (250 + 70 =
    320, its aft end) read 2.15 cal, GO, for a sustainer of 0.72, NO-GO. ``aft_end``: the words for that end
    ("stage 1's aft end")."""
    return [] if rocket.motor is None else _nozzle_inside(rocket, rocket.motor, aft_end)


def _nozzle_inside(rocket: Rocket, mount, aft_end: str = "") -> list[Finding]:
    """A burning motor whose nozzle lies more than its own diameter ahead of the aft end of the airframe's last tube
    (not a pod's): its exhaust would fill the tube behind it. Most often a position read as the motor's front: a
    design's position that, read so, puts the motor flush with the aft end (``_front_read``) is no-go, the rocket
    judged being another than the one meant. A tail cone behind the last tube is open to the exhaust (a motor
    recessed in a boat tail). ``aft_end``: the words for the rocket's aft end (an upper stage's), else "the tail"."""
    last = max((s for s in rocket.body if s.kind == "body"), key=lambda s: s.x1, default=None)
    if last is None or mount.pod is not None or not last.x1 - mount.x_aft > mount.motor.diameter:
        return []
    inside = last.x1 - mount.x_aft
    inside_said, width = _apart(rocket, inside, mount.motor.diameter)
    tail = (aft_end or "the tail") if last.x1 >= rocket.length - 1e-9 else f"the aft end of '{last.name}'"
    said = (f"the {mount.motor.designation}'s nozzle is {inside_said} ahead of {tail}: its exhaust would "
            "fill the tube; ")
    seat = rocket.mesh.motor_seat() if rocket.mesh is not None else None
    if seat is not None and abs(seat - mount.x_aft) < 1e-5:   # placed at the aft end of the mesh's own mount
        return [Finding("motor_fit", "warn", inside_said, f"≤ {width}",
                        f"the {mount.motor.designation}'s nozzle is {inside_said} ahead of {tail}, where "
                        "the mesh's motor mount ends, recessed (the motor is placed in it): its exhaust would fill "
                        "the tube behind it; a mount drawn short?", inside, mount.motor.diameter, "m", "at_most")]
    # a design's [motor] position, or a mesh's --with file's
    design = rocket.source.lower().endswith(".toml") or rocket.mesh is not None
    flush = _front_read(rocket, mount, last, aft_end) if design else None
    if flush is not None:
        return [Finding("motor_fit", "fail", inside_said, f"≤ {width}",
                        f"the {mount.motor.designation}'s nozzle is {inside_said} ahead of {tail}, and "
                        + flush, inside, mount.motor.diameter, "m", "at_most")]
    said += ("is `position` its front or middle? [motor] position is its aft end from the nose tip" if design
             else "is its mount's position or overhang off?")
    return [Finding("motor_fit", "warn", inside_said, f"≤ {width}", said,
                    inside, mount.motor.diameter, "m", "at_most")]


FRONT_FLUSH = 0.02   # of the motor's length: a position this near "the aft end less the motor" was its front
# What a [motor] position may have been meant as, by the share of the motor's length ahead of its aft end: its
# front, or its middle (a [[mass]]'s position is its CG)
POSITION_READINGS = (("front", 1.0), ("middle", 0.5))
POSITION_READ = "`position` reads as its "   # in the finding's words (fly says what its flight is of then)


def _front_read(rocket: Rocket, mount, last: BodySegment, aft_end: str = "") -> str | None:
    """The words of a design's [motor] position meant as the motor's front or middle: read so, the motor would end
    flush with the aft end (the rocket's, or its last tube's), within FRONT_FLUSH of its length. As [motor] position
    is its aft end, the motor is judged forward of where it was meant, its CG with it: the Alpha's ``position = 200``
    (270 - 70) read STABLE 3.18 cal, GO, for a rocket of 1.63 (a fin span of 20 mm: 1.63 cal, GO, for one of 0.03);
    ``position = 235`` (270 - 35) of a 27 mm span 1.57 cal, GO, for one of 0.78. None: a recess that is no such
    coincidence. ``aft_end``: the words for the rocket's aft end (an upper stage's)."""
    motor = mount.motor
    for reading, share in POSITION_READINGS:
        shift = share * motor.length   # how far forward of where it was meant the motor is judged
        end = next((x for x in (rocket.length, last.x1) if abs(mount.x_aft + shift - x) <= FRONT_FLUSH * motor.length),
                   None)
        if end is not None:
            break
    else:
        return None
    where = (aft_end or "the rocket's aft end") if end == rocket.length else f"the aft end of '{last.name}'"
    # in the unit of the file that holds the position: a mesh's --with file has its own (an inch file's 7.874)
    unit = written_unit(rocket) or rocket.length_unit
    plus = f"its {_text_in(unit, motor.length)} length" if share == 1.0 else \
        f"half its {_text_in(unit, motor.length)}"
    return (f"position {_text_in(unit, mount.x_aft)} plus {plus} is {_text_in(unit, end)}, {where}: {POSITION_READ}"
            f"{reading}, flush there, but [motor] position is its aft end from the nose tip; so every margin here is "
            f"of the motor {_text_in(unit, shift)} forward (the CG forward, the margin overstated): write position = "
            f"{units.to(end, unit):.4g}, or leave it out (flush with the aft end)")


def _mount_hint(rocket: Rocket) -> str:
    """How to give the motor mount in the input the rocket came from."""
    if rocket.source.lower().endswith(".ork"):
        return "add its motor mount tube in OpenRocket (an inner tube marked as motor mount)"
    return "give the mount's inner diameter ([motor] mount_diameter" + (" in the --with file)" if rocket.mesh else ")")
