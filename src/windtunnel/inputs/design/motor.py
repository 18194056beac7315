"""The ``[motor]`` table: the motor (a file's, or the bundled library's by designation), its delay and where it
sits.
"""
from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

from ... import limits, units
from ...errors import InputError, printable
from ...model import MotorMount
from .. import files, kept_parts, motors
from ..delay_beside import DESIGN, plugged_beside, plugged_word
from .table import _Table


def _motor(t: _Table, base: Path, rocket_length: float, alone: bool = False, seat: float | None = None
           ) -> MotorMount:
    """The ``[motor]`` table's mount, kept by the table's value and the state of the file it names (a file
    changed since is read again)."""
    name = t.data.get("file")
    try:
        state = files.state(files.named_in(base, name)) if isinstance(name, str) else ("designation",)
    except (OSError, ValueError, RuntimeError):   # no state to keep it by: read, and its own error said in its place
        state = None
    if state is None:   # (or a file that changed a moment ago)
        return _read_motor(t, base, rocket_length, None, alone, seat)
    # the folder by its name: a sweep's variant brings a new Path of it, slower to hash and compare than a string
    return kept_parts.part(_read_motor, t, str(base), rocket_length, state, alone, seat)


def _file_digest(t: _Table, motor, name: str) -> None:
    """Refuse a ``digest`` that is not OpenRocket's of the file's curve (motor_digest.py: either of its two forms):
    the design meant another curve than the one the file would fly."""
    from ..motor_digest import digests
    given, own = t.text("digest").strip().lower(), digests(motor)
    if given not in own:
        raise t.error("digest", f"{printable(given)!r} is not the OpenRocket digest of the {motor.designation} "
                                f"curve in {name} (its: {own[0]}): give the file of that curve, or leave digest "
                                "out to fly this file's")


def _read_motor(t: _Table, base: Path | str, rocket_length: float, _file_state=None, alone: bool = False,
                seat: float | None = None) -> MotorMount:
    """The ``[motor]`` table read in the folder ``base`` (``_file_state``: what ``_motor`` keeps it by, unread
    here)."""
    base = Path(base)
    file_name, designation = t.text("file"), t.text("designation")
    if designation is not None and not designation.strip():
        raise t.error("designation", "is empty (give a motor such as \"C6-5\")")
    if file_name is None and designation is None:
        raise t.error("file", "give file = \"….eng\" or designation = \"C6-5\" (or both: that motor of the file)")
    delay = None
    if file_name is not None:
        from ..motor_file import SUFFIXES, choose, load as load_motor_file, own_delay
        if Path(file_name).suffix.lower() not in SUFFIXES:   # never read (nor echo) a file that is not a motor's
            raise t.error("file", "a motor file is a RASP .eng or a RockSim .rse file")
        if re.search(r"[\b\t\n\f\r]", file_name):    # "motors\new.eng": TOML read \n as a newline
            raise t.error("file", f"'{printable(file_name)}' holds a control character: in a \"…\" string a "
                                  "backslash starts an escape; write the path with / or in single quotes ('…')")
        path = files.named_in(base, file_name)
        if not path.is_file():
            from ..motor_catalogue import member
            # a bare name may be a bundled file, or the catalogue's by the name it shows (read by name), as
            # motor_file._read finds one; a name with a folder is that folder's file ("mymotor/…" for mymotors/)
            name = Path(file_name).name if Path(file_name).name == str(Path(file_name)) else None
            bundled = name and (motors.bundled_file(name) or (Path(name) if member(name) is not None else None))
            if bundled is None:
                reason = files.missing(path).removeprefix("no such file").removeprefix("; ")
                if not reason and name:   # "C6.eng": the bundled Estes_C6.eng, or the designation C6
                    from ..motor_file import bundled_like
                    named, meant = bundled_like(name)
                    options = [f'file = "{n}" (bundled)' for n in named] + \
                        ([f'designation = "{meant}" (the bundled library\'s)'] if meant else [])
                    reason = f"did you mean {' or '.join(options)}?" if options else ""
                raise t.error("file", f"motor file not found: {path}" + (f"; {reason}" if reason else ""))
            path = bundled
        if designation is None:
            motor = load_motor_file(path)
            delay = own_delay(motor)   # (its own name's: "B6-4"; a delay given below is flown over it)
            maker = t.text("manufacturer") if t.has("manufacturer") else None
            from ..motor_makers import made_by
            if maker and not made_by(motor, maker):   # the file's Estes C6 flew for a Quest C6 named, unsaid
                raise t.error("manufacturer", f"{maker}, but the motor of {Path(str(path)).name} is the "
                                              f"{motor.manufacturer} {motor.designation}: give the {maker} motor's file, "
                                              "or leave manufacturer out to fly the file's")
        else:   # one motor of a file of several (a database), as --motor FILE:DESIGNATION chooses it
            maker = t.text("manufacturer")
            try:
                motor, delay = choose(path, f"{maker} {designation}" if maker else designation,
                                      maker_as=lambda maker, _: f'manufacturer = "{maker}"')
            except InputError as exc:
                raise t.error("designation", exc.line()) from None
        if t.has("digest"):   # it names one exact curve (an .ork's): beside a file, never left unread
            _file_digest(t, motor, Path(str(path)).name)
    else:
        maker = t.text("manufacturer")
        try:
            motor, delay = motors.find(designation, maker)
        except KeyError as exc:
            raise t.error("designation", _of_another_maker(designation, maker)
                          or motors.not_found(exc, designation, manufacturer=maker)) from None
        if t.has("digest"):   # one bundled curve among several of this designation (as an .ork names it)
            from ..motor_catalogue import by_digest
            exact = by_digest().get(t.text("digest").strip().lower())
            if exact is None or motors.split_designation(exact.designation)[0] != \
                    motors.split_designation(motor.designation)[0]:
                raise t.error("digest", f"no bundled {designation} curve has this OpenRocket digest")
            motor = exact
    drilled_from = None
    if t.has("delay") and plugged_word(t.data["delay"]):   # delay = "P": flown with no charge (a plugged reload)
        try:
            motor, delay = plugged_beside(designation, delay, motor, DESIGN), None
        except ValueError as exc:
            raise t.error("delay", str(exc)) from None
    elif t.has("delay"):
        if isinstance(t.data["delay"], str):   # neither "P" nor a time: P said to be taken too, as fly's --delay
            if re.fullmatch(r"\s*\d+(\.\d+)?\s*([-,]\s*\d+(\.\d+)?\s*)+", t.data["delay"]):   # "6-10", "4,7,10"
                first = re.split(r"\s*[-,]\s*", t.data["delay"].strip())[0]
                raise t.error("delay", f"{t.data['delay']!r} lists several delays (as a motor file writes those "
                                       f"offered): give the one flown, delay = {first} (seconds), or \"P\" for "
                                       "a plugged motor")
            try:
                units.parse(t.data["delay"], "time", "s")
            except units.UnitError as exc:
                raise t.error("delay", f'{exc}, or "P" for a plugged motor (no ejection charge)') from None
        delay, drilled_from = _one_delay(t, designation, delay, t.seconds("delay", limit="delay"), motor,
                                         None if file_name is not None else
                                         lambda name: motors.find(name, t.text("manufacturer")))
        if (own := motors.made_with(motor, delay)) is not None:   # "B6" with delay = 0 is the booster "B6-0"
            motor = replace(own, chosen=motors.made_with_said(motor, own, delay, "the design's"))
    if t.has("position") and t.length("position") == 0:   # "0 from the tail": flush is the default, no position
        raise t.error("position", "is the motor's aft end from the nose tip, so 0 puts it at the tip: leave position "
                                  "out for the motor flush with the aft end")
    x_aft = t.length("position", default=seat or rocket_length, positive=True)   # (seat: a mesh's recessed mount)
    if alone and not t.has("position"):   # a mesh of a part alone (a nose cone) shorter than its motor: not refused,
        x_aft = max(x_aft, motor.length)  # its verdict says what it is (motor_choice.with_motor likewise)
    if x_aft > rocket_length + motor.length:
        raise t.error("position", "puts the motor entirely behind the rocket")
    if x_aft - motor.length < 0:
        said = f"the {motor.length * 1000:g} mm motor reaches ahead of the nose tip"
        if rocket_length < 2.0 * motor.length and t.length_unit in ("mm", "cm"):   # a rocket hardly longer than
            # its motor: a cm file declared mm (1.05 m read 105 mm) is likelier than a motor in the nose
            shown = f"{units.to(rocket_length, t.length_unit):.4g} {t.length_unit}"
            said += f" of a rocket {shown} long: are its lengths in a larger unit than the file's {t.length_unit}?"
        raise t.error("position" if t.has("position") else "file" if file_name else "designation", said)
    # The inner diameter of a motor mount tube, when the motor does not sit in the body tube itself; its length,
    # its aft end at the motor's aft end (the thrust ring's seat), or at the tail where the motor stands out of it
    mount_length = t.length("mount_length", positive=True)
    room = min(x_aft, rocket_length)
    if mount_length is not None and mount_length > room + 1e-9:   # ahead of the nose tip: "190" meant mm, in inches
        u = t.length_unit   # (its fore end past the nose, the motor's reach past it was checked against nothing)
        fits = limits.fitting_unit(units.to(mount_length, u), 0.0, room, exclude=u, readings=("mm", "cm", "in"),
                                   prefer=motor.length)
        hint = f"; did you mean {units.to(mount_length, u):.4g} {fits}?" if fits and not t.written("mount_length") \
            else ""
        raise t.error("mount_length", f"{units.to(mount_length, u):.4g} {u} is longer than the rocket ahead of the "
                                      f"mount's aft end ({units.to(room, u):.4g} {u} from the nose tip){hint}")
    fore = None if mount_length is None else room - mount_length
    return MotorMount(motor=motor, x_aft=x_aft, delay=delay, bore=t.length("mount_diameter", positive=True),
                      drilled_from=drilled_from, mount_fore=fore)


def _one_delay(t: _Table, designation: str | None, named: float | None, given: float, motor, find) \
        -> tuple[float, float | None]:
    """(the delay, the adjustable one it is drilled down from or None) of the [motor] ``delay`` given beside a
    ``designation``: one naming another delay ("C6-5" with delay = 7) or a plugged motor ("C6-P") is two values
    for one thing, refused naming both (it flew 7 s without a word), as fly refuses --delay beside --motor
    (inputs/delay_beside.py); the same delay twice is that delay. (An .ork gives its delay apart from a designation
    that names none; --delay on the command line is another source, over the file's, as other options are.)"""
    if designation is None:
        return given, None
    from ..delay_beside import DESIGN, beside
    try:
        return beside(designation, named, given, motor, DESIGN, find)
    except ValueError as exc:
        raise t.error("delay", str(exc)) from None


def _of_another_maker(designation: str, maker: str | None) -> str:
    """A [motor] ``manufacturer`` none of whose motors has the name: the library's of another maker, said ("" if
    none has it either, or none was given)."""
    try:
        other = motors.find(designation)[0].manufacturer if maker else None
    except KeyError:
        other = None
    designation = motors.without_maker(designation)   # "Estes C6-5": the maker said once, not "the Estes Estes C6-5"
    return (f"no {maker} {designation} in the bundled library; the {other} {designation} is: give manufacturer = "
            f"\"{other}\", or leave it out") if other else ""
