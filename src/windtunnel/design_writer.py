"""``Rocket`` → an equivalent windtunnel design file (TOML) that ``inputs/design/`` reads back.

Written in millimetres and grams. Parts the design format has no table for (inner tubes, centering rings,
bulkheads, shoulders, …) are already ``MassItem``s in the model and become ``[[mass]]`` items with their
mass, CG and pitch inertia, so analysing the written file gives the same results as the rocket itself.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from . import fin_overlap, tube_pod_overlap
from .errors import InputError, printable
from .model import FinSet, MotorMount, Rocket, Structure
from .outputs import atomic_path
from .units import height_number

MM, G = 1000.0, 1000.0


def _num(value: float) -> str:
    """A TOML number to 12 significant digits, a relative 5e-13: far finer than any part is made or measured (a
    picometre of a metre), and coarse enough that a double's last bits are not printed (an .ork lug's
    -9.99999999999999 mm, its -0.01 m converted, is -10.0)."""
    text = f"{float(value):.12g}"
    return text if any(c in text for c in ".en") else text + ".0"


def _outline(points) -> str:
    """A fin outline's points in mm: a coordinate under 1e-12 of the outline's size (a double's rounding, below
    the 12 digits ``_num`` keeps of it) written 0, as it is; an .ork root end at y = -1.39e-17 m, OpenRocket's
    own noise, was written -1.38777878078e-14 mm, which the design reader refuses (no length is that small)."""
    p = np.asarray(points, dtype=float) * MM
    p[np.abs(p) < 1e-12 * np.abs(p).max()] = 0.0
    return "[" + ", ".join(f"[{_num(x)}, {_num(y)}]" for x, y in p) + "]"


def _str(value: str) -> str:
    """A TOML basic string: JSON's escapes (quotes, backslashes, newlines, controls) are TOML's too; JSON
    leaves DEL raw, which TOML forbids, so it is escaped as well."""
    return json.dumps(value, ensure_ascii=False).replace("\x7f", "\\u007f")


def _comment(text: str) -> str:
    """Text for a ``#`` comment: one line (a newline in a name must not start a new TOML key)."""
    return printable(text)


def _structure(st: Structure, where: str, file: str) -> list[str]:
    lines = []
    if st.density > 0:
        lines.append(f"density = {_num(st.density)}" + (f"   # {_comment(st.material)}" if st.material else ""))
    elif st.mass is None:
        raise InputError(file, where, "has neither a density nor a mass: the design format cannot express it")
    if st.mass is not None:
        if st.mass <= 0:
            raise InputError(file, where, "has a zero mass override: the design format needs a positive mass")
        lines.append(f"mass = {_num(st.mass * G)}")
    if st.cg is not None:
        lines.append(f"cg = {_num(st.cg * MM)}")
    return lines


def _button_structure(lug, where: str, file: str) -> list[str]:
    """A rail button's material; one whose shape the design format cannot give (an .ork's base, post and flange: a
    design file's button is a solid cylinder) with its mass from that shape, said so where it is written."""
    st = lug.structure
    if lug.volume is None or st.mass is not None or st.density <= 0:
        return _structure(st, where, file)
    return _structure(st, where, file) + \
        [f"mass = {_num(st.density * lug.volume * G)}   # its base, post and flange in this material (not weighed)"]


def written_configuration(rocket: Rocket) -> str:
    """Which of an .ork's motor configurations a design file holds (it holds one: its [motor]s are one flight) and
    the file's others, left out: "" for a file of one configuration (none to confuse it with) or none."""
    c = rocket.motor_configuration
    if c is None or not c.said:
        return ""
    listed = ""
    if rocket.source and Path(rocket.source).is_file():
        from .inputs.ork.load import configurations
        listed = ", ".join(f"{o['number']} {o['name']}" for o in configurations(rocket.source)
                           if o["number"] != c.number)
    return f"{c.short()} ({c.why()}); not written: {listed or 'the others'} (export --config N writes one)"


def _header(rocket: Rocket) -> list[str]:
    out = [f"# windtunnel design written from {_comment(rocket.source or 'a Rocket')}"]
    if which := written_configuration(rocket):
        out.append(f"# motor {_comment(which)}")   # (the design file's [motor]s are that one flight)
    out.append("")
    if rocket.warnings:
        out += ["# Notes from reading the original:"] + [f"#   {_comment(w)}" for w in rocket.warnings] + [""]
    out += [f"name = {_str(rocket.name)}"]
    if rocket.incomplete:   # what the format cannot describe keeps the verdict "incomplete"
        out += ["incomplete = [" + ", ".join(_str(reason) for reason in rocket.incomplete) + "]"]
    out += [f"{key} = {_str(value)}" for key, value in (("finish", rocket.finish), ("fin_section", rocket.fin_section))
            if value]
    return out + ["", "[units]", 'length = "mm"', 'mass = "g"', ""]


def to_toml(rocket: Rocket, file: str = "<design>") -> str:
    """The design file text for ``rocket``; InputError for what the format cannot express."""
    return "\n".join(_header(rocket) + _parts(rocket, file) + _launch(rocket)).rstrip() + "\n"


# A design's own [launch] values (SI, ``Rocket.launch_table``) as written back: a rail bare in the file's mm, the rest
# with their units (a bare wind, wind height, site altitude or temperature is refused or asked about in some files);
# the angles bare degrees, as the table reads them
LAUNCH_WRITTEN = {"rail_length": lambda v: _num(v * MM), "wind_height": lambda v: _str(f"{_num(v)} m"),
                  "wind": lambda v: _str(f"{_num(v)} m/s"),
                  "site_altitude": lambda v: _str(f"{height_number(_num(v))} m"),
                  "temperature": lambda v: _str(f"{_num(v)} C"), "turbulence": lambda v: _str(f"{_num(100 * v)}%"),
                  "wind_profile": _str, "seed": str}


def _launch(rocket: Rocket) -> list[str]:
    """The design's own ``[launch]`` table: its rail, wind and site, which its checks are judged in (left out, an
    exported freeform.toml with a 5 m/s wind, NO-GO there, read GO in still air); none for an .ork's or a mesh's."""
    table = rocket.launch_conditions
    if not table:
        return []
    return ["", "[launch]"] + [f"{key} = {LAUNCH_WRITTEN.get(key, _num)(value)}"
                               for key, value in sorted(table.items())]


# OpenRocket's staging events (inputs/ork/staging.py) → the design file's words (inputs/design_stages.py).
SEPARATION_WORDS = {"burnout": "burnout", "ejection": "ejection", "upperignition": "upper_ignition"}
IGNITION_WORDS = {"burnout": "burnout", "ejection": "ejection", "automatic": "ejection"}


def to_toml_staged(full: Rocket, stages: list, events: list, file: str = "<design>") -> str:
    """A multi-stage design file: ``full``'s name and settings, then one ``[[stage]]`` per stage from the top:
    ``stages[j]`` that stage by itself (fore end at 0), ``events[j]`` its separation and ignition."""
    from .stacking import shifted
    out, x0 = _header(full), 0.0
    for j, (stage, ev) in enumerate(zip(stages, events)):
        out += ["[[stage]]", f"name = {_str(ev['name'])}"]
        (separation, sep_delay), (ignition, ign_delay) = ev["separation"], ev["ignition"] or ("automatic", 0.0)
        bottom = j == len(stages) - 1
        if j > 0:
            if separation not in SEPARATION_WORDS:
                raise InputError(file, f"{ev['name']}.separationevent", f"'{separation}' has no design-file word "
                                                                        "(burnout, ejection, upper_ignition)")
            out += [f"separation = {_str(SEPARATION_WORDS[separation])}", f"separation_delay = {_num(sep_delay)}"]
        if bottom and ignition not in ("automatic", "launch") or not bottom and ignition not in IGNITION_WORDS:
            raise InputError(file, f"{ev['name']}.ignitionevent", f"'{ignition}' cannot be written in a design file")
        if not bottom:
            out += [f"ignition = {_str(IGNITION_WORDS[ignition])}", f"ignition_delay = {_num(ign_delay)}"]
        if stage.mass_only and not full.mass_only:   # a [[stage]]'s mass is its parts': it would be another rocket's
            raise InputError(file, ev["name"], f"not writable in a design file: {stage.mass_only[0]}")
        out += [""] + _parts(shifted(stage, x0), file, "stage.", lower=j > 0)
        x0 += stage.length
    return "\n".join(out + _launch(full)).rstrip() + "\n"


def _recovery_size(r) -> list[str]:
    """A recovery device's size lines; one that others open beside (``Recovery.together``, which a design file
    cannot give) is written as one device of their drag area, at its own C_D: what is flown."""
    from .flight.recovery import device_cds
    if r.kind == "parachute":
        d = math.sqrt(4 * device_cds(r) / (math.pi * r.cd)) if r.together else r.diameter
        return [f"diameter = {_num(d * MM)}" + _beside(r, f"a {r.diameter * MM:g} mm canopy")]
    length = device_cds(r) / (r.cd * r.width) if r.together else r.length
    return [f"length = {_num(length * MM)}" + _beside(r, f"a {r.length * MM:g} mm strip"),
            f"width = {_num(r.width * MM)}"]


def _recovery_cd(r, file: str) -> list[str]:
    """The cd line of a device; none for a streamer whose C_D is OpenRocket's estimate on the design file's own
    fabric (the copy estimates the same, and asks what the original asks of a strip written wider than long: a
    written cd is a given one, never asked). On another fabric (an .ork's) the estimate is written, but not of a
    strip wider than long: which way its C_D goes is the open question, not to be written as a given."""
    from .inputs.design.mass_recovery_guides import STREAMER_MATERIAL
    if r.kind == "streamer" and r.material and not r.together:
        if math.isclose(r.material, STREAMER_MATERIAL):
            return [f"# cd left out: {r.cd:.3g}, OpenRocket's estimate for its length, made again as it is read"]
        if r.width > r.length:
            raise InputError(file, f"{r.kind} {r.length * MM:g} x {r.width * MM:g} mm",
                             "written wider than long with its C_D estimated from the length (cd auto): are the "
                             "two swapped? Give its cd or set its length and width the right way round first")
    return [f"cd = {_num(r.cd)}" + (f"   # {r.cd_said}" if r.cd_said else "")]


def _beside(r, own: str) -> str:
    """The comment on a device written with those opening beside it; "" for one alone."""
    if not r.together:
        return ""
    return (f"   # {own} and {len(r.together)} more device{'s' if len(r.together) > 1 else ''} opening with it: "
            "one of their drag areas added")


def _parts(rocket: Rocket, file: str, prefix: str = "", lower: bool = False) -> list[str]:
    """Every table of ``rocket``'s parts, named ``prefix`` + table ("stage.fins"); a ``lower`` stage's body
    starts without a nose."""
    if rocket.drag_overrides:   # the design file builds every part's drag: it would fly another rocket
        typed = rocket.drag_overrides[0]
        raise InputError(file, f"{typed.name}.overridecd", f"a drag coefficient typed in for a part ({typed.cd:g}) "
                                                           "cannot be written in a design file")
    from .moved_parts import within
    rocket = within(rocket, file)   # an override's parts each within its own ends, as a design file holds them
    out = _components(rocket.body, rocket.body[0].x0 if lower else 0.0, prefix + "component", file, pod=lower)
    for o in fin_overlap.overlaps(rocket.fins):   # a design file reading them back refuses them (inputs/design/)
        if o.whole:
            twice = rocket.fins[o.second]
            raise InputError(file, f"fins[{o.second}] '{twice.name}'", f"in the place of the fins '"
                             f"{rocket.fins[o.first].name}' (the same count and roll): a design file gives them once")
    for sets, overlaps, part in ((rocket.tube_fins, tube_pod_overlap.tube_overlaps, "tube fins"),
                                 (rocket.pods, tube_pod_overlap.pod_overlaps, "pods")):   # refused there too
        twice = next((o for o in overlaps(sets) if o.whole), None)
        if twice is not None:
            raise InputError(file, f"{part} '{sets[twice.second].name}'", f"in the place of the {part} '"
                             f"{sets[twice.first].name}' (the same count and roll): a design file gives them once")
    for i, fins in enumerate(rocket.fins):
        out += _fins(fins, f"fins[{i}] '{fins.name}'", file, prefix + "fins", rocket.body[-1].x1) + [""]
    for i, t in enumerate(rocket.tube_fins):
        out += [f"[[{prefix}tube_fins]]", f"name = {_str(t.name)}", f"count = {t.count}",
                f"length = {_num(t.length * MM)}", f"diameter = {_num(2 * t.outer_radius * MM)}",
                f"thickness = {_num((t.outer_radius - t.inner_radius) * MM)}"]
        if t.placed or abs(t.x1 - rocket.body[-1].x1) > 1e-9:   # (left out as _fins leaves it: read alike)
            out.append(f"position = {_num(t.x0 * MM)}")
        if t.roll:
            out.append(f"roll = {_num(math.degrees(t.roll))}")
        out += _finish(t.finish) + _structure(t.structure, f"tube_fins[{i}] '{t.name}'", file) + [""]
    for i, pod in enumerate(rocket.pods):
        out += _pod(pod, f"pod[{i}] '{pod.name}'", file, prefix + "pod")
    for m in rocket.masses:
        if m.mass <= 0:
            continue
        out += [f"[[{prefix}mass]]", f"name = {_str(m.name)}", f"mass = {_num(m.mass * G)}",
                f"position = {_num(m.x * MM)}"]
        if m.inertia > 0:
            out.append(f"inertia = {_num(m.inertia * G * MM * MM)}   # g·mm², about its own CG")
        out.append("")
    if rocket.motor is not None:
        out += _motor(rocket.motor, file, f"[{prefix}motor]", rocket.body[-1].x1) + [""]
    devices = [r for r in (rocket.drogue, rocket.recovery) if r is not None]
    for r in devices:   # a dual deploy's drogue and main as a [[recovery]] list
        out += [f"[[{prefix}recovery]]" if len(devices) > 1 else f"[{prefix}recovery]", f"kind = {_str(r.kind)}"]
        out += _recovery_size(r)
        out += _recovery_cd(r, file)
        out += [f"deploy = {_str(r.deploy)}"] if r.deploy != "ejection" else []
        out += [f"deploy_altitude = \"{height_number(f'{r.deploy_altitude:.15g}')} m\""] \
            if r.deploy_altitude is not None else []
        out += [f"deploy_delay = {_num(r.deploy_delay)}   # s from its event to its opening"] if r.deploy_delay else []
        out += [""]
    for i, lug in enumerate(rocket.lugs):
        if lug.kind == "button":
            out += [f"[[{prefix}lug]]", 'kind = "button"', f"name = {_str(lug.name)}",
                    f"diameter = {_num(lug.length * MM)}", f"height = {_num(lug.outer_diameter * MM)}",
                    f"side_area = {_num(lug.frontal_area * MM * MM)}", f"position = {_num(lug.x * MM)}"]
            out += _finish(lug.finish) + _button_structure(lug, f"lug[{i}] '{lug.name}'", file) + [""]
            continue
        out += [f"[[{prefix}lug]]", f"name = {_str(lug.name)}", f"length = {_num(lug.length * MM)}",
                f"diameter = {_num(lug.outer_diameter * MM)}"]
        if lug.inner_diameter > 0:
            out.append(f"inner_diameter = {_num(lug.inner_diameter * MM)}")
        out.append(f"position = {_num(lug.x * MM)}")
        out += _finish(lug.finish) + _structure(lug.structure, f"lug[{i}] '{lug.name}'", file) + [""]
    return out


def _components(segments, x: float, table: str, file: str, pod: bool = False) -> list[str]:
    """The ``[[component]]`` (or ``[[pod.component]]``) tables of a body stacked aft from ``x``."""
    out = []
    for i, seg in enumerate(segments):
        where = f"{table}[{i}] '{seg.name}'"
        if abs(seg.x0 - x) > 1e-9:
            raise InputError(file, where, f"starts at {seg.x0 * MM:.3f} mm, not where the previous component ends "
                                          f"({x * MM:.3f} mm): design files stack components without gaps")
        if (seg.kind == "nose") != (i == 0) and (seg.kind == "nose" or not pod):
            raise InputError(file, where, "a design file needs exactly one nose cone, first")
        x = seg.x1
        out += [f"[[{table}]]", f"kind = {_str(seg.kind)}", f"name = {_str(seg.name)}"]
        if seg.table is not None:
            raise InputError(file, where, "is a measured profile (no named shape fits it): a design file cannot "
                                          "hold it; export a mesh (.stl) instead")
        if seg.kind != "body":
            out.append(f"shape = {_str(seg.shape)}")
            if seg.parameter is not None:
                out.append(f"parameter = {_num(seg.parameter)}")
        out.append(f"length = {_num(seg.length * MM)}")
        if seg.kind == "transition":
            out += [f"fore_diameter = {_num(2 * seg.r_fore * MM)}", f"aft_diameter = {_num(2 * seg.r_aft * MM)}"]
        else:
            out.append(f"diameter = {_num(2 * seg.r_aft * MM)}")
        if seg.structure.thickness:   # a wall of 0 (an .ork's) is no wall to write
            out.append(f"thickness = {_num(seg.structure.thickness * MM)}")
        elif seg.structure.solid and seg.kind != "body":   # (an .ork's filled part: solid, meant so)
            out.append("solid = true")
        elif seg.kind == "body" and seg.structure.mass is None:
            what = "has a wall of 0 mm (massless)" if seg.structure.thickness == 0 else "is a filled body tube"
            raise InputError(file, where, f"{what}: the design format needs a wall thickness or a mass")
        out += _finish(seg.finish) + _structure(seg.structure, where, file) + [""]
    return out


def _pod(pod, where: str, file: str, table: str = "pod") -> list[str]:
    x0 = pod.body[0].x0 if pod.body else min(f.x_root_le for f in pod.fins)
    out = [f"[[{table}]]", f"name = {_str(pod.name)}", f"count = {pod.count}",
           f"offset = {_num(pod.radial_offset * MM)}",
           f"position = {_num(x0 * MM)}"]
    if pod.roll:
        out.append(f"roll = {_num(math.degrees(pod.roll))}")
    out += [""] + _components(pod.body, x0, f"{table}.component", file, pod=True)
    for i, fins in enumerate(pod.fins):
        out += _fins(fins, f"{where}.fins[{i}] '{fins.name}'", file, f"{table}.fins",
                     max(s.x1 for s in pod.body) if pod.body else None) + [""]
    return out


def _fins(fins: FinSet, where: str, file: str, table: str = "fins", aft: float | None = None) -> list[str]:
    """A fin set's table; its position left out where none was given and it sits flush with ``aft``, the end
    a reader puts it at by default (the rocket's, or its stage's), so the copy is read as the design."""
    if fins.offsets is not None:   # a design file's fins are evenly spaced: written so, they would lift more
        raise InputError(file, where, f"its {fins.count} fins are not evenly spaced in roll: a design file's [[fins]] "
                                      "cannot express it")
    p = fins.points
    lines = [f"[[{table}]]", f"kind = {_str(fins.kind)}", f"name = {_str(fins.name)}", f"count = {fins.count}"]
    trapezoid = fins.kind == "trapezoidal" and len(p) in (3, 4) and np.allclose(p[0], 0) and np.isclose(p[-1, 1], 0)
    if trapezoid:
        root, span, sweep = p[-1, 0], p[1, 1], p[1, 0]
        tip = p[2, 0] - p[1, 0] if len(p) == 4 else 0.0
        lines += [f"root_chord = {_num(root * MM)}", f"tip_chord = {_num(tip * MM)}", f"span = {_num(span * MM)}",
                  f"sweep = {_num(sweep * MM)}"]
    elif fins.kind == "elliptical":
        lines += [f"root_chord = {_num(p[-1, 0] * MM)}", f"span = {_num(p[:, 1].max() * MM)}"]
    else:
        lines[1] = 'kind = "freeform"'
        lines.append(f"points = {_outline(p)}")
    lines.append(f"thickness = {_num(fins.thickness * MM)}")
    if fins.placed or aft is None or abs(fins.x_root_le + fins.root_chord - aft) > 1e-9:
        lines.append(f"position = {_num(fins.x_root_le * MM)}")
    if fins.roll:
        lines.append(f"roll = {_num(math.degrees(fins.roll))}")
    if fins.cant:
        lines.append(f"cant = {_num(math.degrees(fins.cant))}")
    if fins.section:
        lines.append(f'fin_section = "{fins.section}"')
    if fins.bevel is not None:
        lines.append(f"bevel = {_num(fins.bevel * MM)}")
    return lines + _finish(fins.finish) + _structure(fins.structure, where, file)


def _finish(finish: str | None) -> list[str]:
    return [f'finish = "{finish}"'] if finish else []


def _motor(mount: MotorMount, file: str, table: str = "[motor]", tail: float = 0.0) -> list[str]:
    """Name the motor so ``motors.find`` gives back this very motor (checked), else point at its file."""
    from .inputs import motors
    m = mount.motor
    if mount.count > 1:   # a design file's [motor] is one motor: its thrust would be a quarter of the cluster's
        raise InputError(file, "motor", f"a cluster of {mount.count} × {mount.each} cannot be written "
                                        "in a design file, whose [motor] is one motor: analyze and fly the .ork")
    base, _ = motors.split_designation(m.designation)
    lines = [table]
    attempts = []
    if m.delays == ("P",):     # flown plugged ("C6-P"): the designation says so
        attempts.append((f"{base}-P", False))
    if mount.delay is not None:
        attempts.append((f"{base}-{mount.delay:g}", False))
    attempts.append((base, mount.delay is not None))
    for designation, with_delay in attempts:
        try:
            found, _ = motors.find(designation, m.manufacturer)
        except KeyError:
            continue
        exact = found == m
        if not exact:    # another bundled curve of this designation: named by its OpenRocket digest
            from .inputs.motor_catalogue import by_digest
            from .inputs.motor_digest import digests
            digest = digests(m)[0]
            exact = by_digest().get(digest) == m
        if exact:
            lines += [f"designation = {_str(designation)}", f"manufacturer = {_str(m.manufacturer)}"]
            if found != m:
                lines.append(f'digest = "{digest}"   # the bundled curve with this OpenRocket digest')
            if with_delay:
                lines.append(f"delay = {_num(mount.delay)}")
            break
    else:
        source = m.source.removeprefix("bundled:")
        bundled = motors.bundled_file(source) if m.source.startswith("bundled:") else None
        path = bundled or (Path(m.source) if m.source and Path(m.source).is_file() else None)
        from .inputs.motor_file import load as load_motor_file
        if path is None or load_motor_file(path) != m:
            if m.delays == ("P",):   # flown plugged (an .ork's delay "none"), which its design file may not say
                raise InputError(file, "motor", _plugged_why(m, base))
            raise InputError(file, "motor", f"{m.designation} cannot be named in a design file (not a bundled "
                                            "motor nor the first motor of its .eng file)")
        lines.append(f"file = {_str(str(Path(path).resolve()) if bundled is None else path.name)}")
        if mount.delay is not None:
            lines.append(f"delay = {_num(mount.delay)}")
    lines.append(f"position = {_num(mount.x_aft * MM)}   # aft end of the motor from the nose tip")
    if mount.bore is not None:
        lines.append(f"mount_diameter = {_num(mount.bore * MM)}")
    if mount.mount_fore is not None:   # read back from the motor's aft end (or the tail it stands out of)
        lines.append(f"mount_length = {_num((min(mount.x_aft, tail) - mount.mount_fore) * MM)}")
    return lines


def _plugged_why(m, base: str) -> str:
    """Why a motor flown plugged cannot be written: its design file's ``delay = "P"`` is a reload's or a motor sold
    plugged (inputs/delay_beside.as_plugged); OpenRocket's delay "none" is taken for any motor. The Estes C6 was
    "not a bundled motor", which it is."""
    from .inputs import motors
    from .inputs.delay_beside import as_plugged
    try:
        as_plugged(motors.find(base, m.manufacturer)[0], base)
    except (KeyError, ValueError) as exc:
        return (f"the {m.manufacturer} {base} is flown plugged (an .ork's delay 'none'), which a design file cannot "
                f"say ({str(exc).strip(chr(39))}): analyze and fly the .ork, or give it a delay in OpenRocket")
    return f"{m.manufacturer} {base} plugged cannot be named in a design file"


def file_stages(design: str | Path, config: str | None = None):
    """A staged design file's or .ork's (each stage alone, their events), for ``write``; None for one stage.
    ``config``: an .ork's motor configuration (None: its default)."""
    from .inputs import stage_count
    if stage_count(design, config) <= 1:
        return None
    if Path(design).suffix.lower() == ".ork":
        from .inputs.ork.load import stages
        return stages(design, config)
    from .inputs.design_stages import stages
    return stages(design)


def write(rocket: Rocket, path: str | Path, stages=None) -> None:
    """Write ``rocket`` as a windtunnel design file at ``path`` (atomically: never a half-written file);
    ``stages``: (each stage alone, their events) to write it as ``[[stage]]`` groups (``to_toml_staged``)."""
    file = rocket.source or str(path)   # what cannot be expressed is the source's
    text = to_toml(rocket, file) if stages is None else to_toml_staged(rocket, *stages, file)
    with atomic_path(path) as tmp:
        Path(tmp).write_text(text, encoding="utf-8")
