"""The recovery devices as page 1 of the report names them: each one's kind, size and C_D, and the event that opens
it. A range safety officer signs by comparing the chute packed in the airframe with the paperwork, so the page
signed names it (the descent checks give only how fast it falls)."""
from __future__ import annotations

from .report_text import length_text

EVENTS = {"ejection": "at the motor's ejection charge", "apogee": "at apogee (electronics)"}


def device_text(d, unit: str) -> str:
    """One device: "parachute Ø 300.0 mm, Cd 0.8", "streamer 1000.0 × 50.0 mm, Cd 0.25 (OpenRocket's estimate …)";
    those opening beside it (``Recovery.together``) after it."""
    def one(r) -> str:
        size = (f"Ø {length_text(r.diameter, unit)}" if r.kind == "parachute" else
                f"{length_text(r.length, unit)} × {length_text(r.width, unit)}")
        said = f" ({r.cd_said})" if r.cd_said else ""
        return f"{r.kind} {size}, Cd {r.cd:.3g}{said}"
    beside = "".join(f", with a {one(r)} opening beside it" for r in d.together)
    return one(d) + beside


def event_text(d, motor: bool = True) -> str:
    """When it opens: "at the motor's ejection charge", "at apogee (electronics)", "at 152 m on the way down", with
    its delay after the event where it has one ("…, 1 s after it"); a rocket with no ``motor`` has no charge to open
    it, and says so."""
    event = f"at {d.deploy_altitude:.0f} m on the way down" if d.deploy == "altitude" else EVENTS.get(d.deploy,
                                                                                                    d.deploy)
    if d.deploy == "ejection" and not motor:
        event += " (no motor flown: no charge to fire it)"
    return event + (f", {d.deploy_delay:g} s after it" if d.deploy_delay else "")


def devices_text(rocket, unit: str) -> str:
    """A rocket's devices in the order they open: "drogue parachute Ø …, Cd 0.8, at apogee (electronics); main
    parachute Ø …, Cd 0.8, at 152 m on the way down"; "none" with no device. A device carried but set never to
    open (``Rocket.unopened``) is named so."""
    rec, drogue = rocket.recovery, rocket.drogue
    never = f" ({', '.join(rocket.unopened)} carried, set never to open)" if rocket.unopened else ""
    if rec is None:
        return "none" + never
    motor = rocket.motor is not None
    main = f"{device_text(rec, unit)}, {event_text(rec, motor)}"
    if drogue is not None:
        return f"drogue {device_text(drogue, unit)}, {event_text(drogue, motor)}; main {main}{never}"
    if rec.deploy == "altitude":   # no drogue: it falls free from apogee to the main's altitude
        return f"main {main} (no drogue: a free fall to it){never}"
    return main + never


def recovery_line(a) -> str:
    """Page 1's recovery line: the flown rocket's devices (a staged stack's last upper stage's), then each spent
    stage's of the staged flight."""
    u = a.rocket.length_unit
    staged = a.extras.get("staged_flight")
    top = staged.last if staged is not None and staged.last is not None else a.rocket
    who = f" of the {staged.flight_stage or 'last upper stage'}" if staged is not None else ""
    text = f"Recovery{who}: {devices_text(top, u)}"
    if staged is not None:
        for p, part in zip(staged.phases, staged.spent_parts):
            text += f"; the spent {p.stage or p.name}'s: {devices_text(part, u)}"
    return text + "."
