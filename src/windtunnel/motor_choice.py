"""A motor as ``--motor`` names it ("C6-5", "2=C6-0", a .eng or .rse file, "database.eng:C6-5"), resolved and put in
a rocket in place of its own: the commands' ``--motor`` and ``windtunnel.load(motors=…)`` alike (below both, so the
Python API does not import the command line's modules)."""
from __future__ import annotations

import dataclasses
from pathlib import Path

import click

from .errors import InputError, printable


def motored(path, options: dict, motor_specs=()):
    """``inputs.load(path, **options)`` with the ``--motor`` values ``motor_specs`` in place of its motors: each
    stage's for a multi-stage design or .ork, else the one motor (load_input's, and ``windtunnel.load(motors=…)``)."""
    from .inputs import load
    motors = stage_motors(motor_specs)
    per_stage = bool(motors) and is_multistage(path)
    rocket = load(path, **options, **({"motors": motors} if per_stage else {}))
    if motors and not per_stage:
        if set(motors) - {0, 1}:
            raise InputError(str(path), "--motor", "a design file or mesh has one stage: give --motor MOTOR")
        motor, delay = motors.get(1) or motors[0]
        rocket = with_motor(rocket, motor, delay)
    return rocket


def with_motor(rocket, motor, delay):
    """The rocket with ``motor`` in place of its own: at its motor's aft end (else a mesh's mount's aft end,
    recessed into the tail, else flush with the tail) and in its motor mount tube, whose bore the new motor must fit
    as the old one did."""
    from .model import MotorMount, part_alone
    old = rocket.motor
    seat = rocket.mesh.motor_seat() if old is None and rocket.mesh is not None else None   # a mount recessed
    x_aft = old.x_aft if old else seat or rocket.length
    if x_aft < motor.length and part_alone(rocket):   # a nose cone alone shorter than its motor: not refused, its
        x_aft = motor.length                           # verdict says what it is (its motor not flown, nor fitted)
    elif x_aft < motor.length:    # as a design file's [motor] is refused (inputs/design/), before any mass check
        raise InputError("", "--motor", f"the {motor.length * 1000:g} mm motor reaches ahead of the nose tip")
    count = old.count if old else 1   # an .ork cluster: every tube of it takes the motor, as --motor N=… loads it
    rocket = dataclasses.replace(rocket, motor=MotorMount(motor=motor.clustered(count) if count > 1 else motor,
                                                          x_aft=x_aft, count=count,
                                                          delay=delay, bore=old.bore if old else None,
                                                          pod=old.pod if old else None,   # in a pod: its mount
                                                          mount_fore=old.mount_fore if old else None,
                                                          mount_aft=old.mount_aft if old else None))
    from .flight.ejection import by_charge
    rocket = by_charge(rocket)   # an .ork's devices this motor opens (a plugged one: those at apogee)
    if rocket.assumed_cg is None:
        return rocket
    from .inputs.mesh.construction import restate
    return restate(rocket)     # the CG readings of an assumed mesh build, with this motor in


def is_multistage(path: Path) -> bool:
    """An input whose motors are given per stage: an .ork, or a design file with ``[[stage]]`` groups."""
    suffix = path.suffix.lower()
    if suffix == ".toml" and path.is_file():
        from .inputs.design_stages import count
        return count(path) > 0
    return suffix == ".ork"


def by_stage(specs, option: str, what: str, example: str) -> dict[int, str]:
    """``--motor`` / ``--cd`` values → {stage number (0: not given) → the value's text}: "C6-5" or "2=C6-0"
    (``what``: the value's name in messages, "MOTOR"; ``example``: a STAGE=value one, "2=C6-0")."""
    out = {}
    for spec in specs or ():
        stage, _, value = spec.partition("=") if "=" in spec else ("0", "", spec)
        if not stage.strip().isdigit() or int(stage) < 0 or not value.strip():
            raise InputError("", option, f"{spec!r}: give {what} or STAGE={what}, e.g. {example}")
        if "=" in spec and int(stage) == 0:
            raise InputError("", option, f"{spec!r}: stages are numbered from 1 (the top), e.g. {example}")
        if out.get(int(stage), value.strip()) != value.strip():   # both named, as any option's two are (cli.py)
            twice = f"{out[int(stage)]!r} and {value.strip()!r}: give one"
            raise InputError("", option, f"stage {int(stage)} is given twice, {twice}" if int(stage)
                             else f"given twice, {twice}")
        out[int(stage)] = value.strip()
    return out


def stage_of(motor_spec: str) -> int:
    """The stage a ``--motor`` value names ("2=C6-0" → 2; 0 for one given without its stage)."""
    return next(iter(by_stage([motor_spec], "--motor", "MOTOR", "2=C6-0")))


def stage_motors(specs) -> dict:
    """``--motor`` values → {stage number (0: not given) → (Motor, delay)}: "C6-5", "2=C6-0" or a .eng file."""
    return {stage: motor_from_spec(motor) for stage, motor in by_stage(specs, "--motor", "MOTOR", "2=C6-0").items()}


def motor_from_spec(spec: str):
    """(Motor, delay) for a bundled designation ("D12-5", "Estes C6-P") or a RASP .eng / RockSim .rse file."""
    from .inputs import motor_file, motors
    chosen = motor_file.file_and_designation(spec)
    if chosen:     # one motor of a file of several ("database.eng:C6-5"), its bad other entries said and skipped
        left_out: list = []
        motor, delay = motor_file.choose(*chosen, left_out=left_out)
        _say_others_left_out(chosen[0], left_out)
        return motor, delay
    if motor_file.looks_like_a_file(spec):
        motor = motor_file.load(spec)
        return motor, motor_file.own_delay(motor)   # (a "B6-4" file's 4 s)
    try:
        return motors.find(spec)
    except KeyError as exc:
        raise InputError("", "--motor", motors.not_found(exc, spec)) from None


def say_left_out(refusals) -> None:
    """One line each for the entries of a motor file the reader refused and a command skipped."""
    for exc in refusals:
        click.echo(f"windtunnel: warning: {exc.line()}; left out", err=True)


def _say_others_left_out(path, refusals) -> None:
    """The entries of a database the reader refused, beside the one motor chosen from it: one line naming them
    (three lines of another motor's reasons on every run buried the output); `motors FILE` gives each reason."""
    if len(refusals) < 2:
        say_left_out(refusals)
    elif refusals:
        names = "; ".join(printable(exc.field, 60) for exc in refusals)
        click.echo(f"windtunnel: warning: {printable(str(path), 240)}: {len(refusals)} other entries left out, "
                   f"refused by the reader: {names} (`windtunnel motors FILE` says why)", err=True)
