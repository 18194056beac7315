"""OpenRocket's staging events: when each stage separates and when each stage's motor ignites.

A stage's ``<separationconfiguration configid=…>`` (else its own ``<separationevent>``/``<separationdelay>``)
says when it drops off the stage above it (OpenRocket StageSeparationConfiguration: burnout, ejection,
upperignition, launch, never); a motor mount's ``<ignitionconfiguration configid=…>`` (else its
``<ignitionevent>``/``<ignitiondelay>``) when its motor lights (OpenRocket IgnitionEvent: automatic, launch,
ejection (1.x) or ejectioncharge (15.03+), burnout, never). Delays are seconds after the event.
"""
from __future__ import annotations

import math

from ... import limits
from ...errors import InputError


def _event(el, wrapper: str, event_tag: str, delay_tag: str, config: str | None, default: str, file: str,
           name: str | None = None):
    """(event, delay) from the configuration's own entry, else the element's defaults; ``name``: the component's
    (a <motormount> has none of its own: its tube's), for the message of a delay refused."""
    own = next((c for c in el.findall(wrapper) if c.get("configid") == config), None)
    source = own if own is not None else el
    event = (source.findtext(event_tag) or default).strip().lower()
    text = (source.findtext(delay_tag) or "0").strip()
    field = f"{(name or el.findtext('name') or '?').strip()}.{delay_tag}"
    try:
        delay = float(text)
    except ValueError:
        delay = math.nan
    if not math.isfinite(delay) or delay < 0:
        raise InputError(file, field, f"is {text!r}; give a delay of 0 s or more")
    # the range a design file's separation_delay and ignition_delay are held to: 1e9 s flew as "waits on the pad"
    return event, limits.check("stage_delay", delay, file, field)


# A stage with no <separationevent> (a hand-made file: OpenRocket saves one for every stage) separates as today's
# OpenRocket reads one (StageSeparationConfiguration's default, info.openrocket.core: EJECTION, the stage's own
# motor's ejection charge); OpenRocket 1.x's default (Stage) was the upper stage's ignition, UPPER_IGNITION.
SEPARATION_DEFAULT = "ejection"


def stage_events_of(stage_el, config: str | None, file: str = "") -> tuple[str, float]:
    """(event, delay) of one stage's separation (an axial stage's, or side boosters') in configuration ``config``."""
    return _event(stage_el, "separationconfiguration", "separationevent", "separationdelay", config,
                  SEPARATION_DEFAULT, file)


def unsaid_separations(lower_stages, config: str | None) -> list[str]:
    """The sentences saying a stage that separates in flight (``lower_stages``: the flown stages below the top)
    names no separation event, so separates at ``SEPARATION_DEFAULT``, where OpenRocket 1.x separated it later."""
    out = []
    for st in lower_stages:
        own = next((c for c in st.findall("separationconfiguration") if c.get("configid") == config), None)
        if (st if own is None else own).findtext("separationevent"):
            continue
        out.append(f"stage '{(st.findtext('name') or '?').strip()}' names no <separationevent> (OpenRocket saves one "
                   "for every stage: a file made by hand?): it separates at its motor's ejection charge, the default "
                   "of today's OpenRocket; OpenRocket 1.x separated it at the upper stage's ignition. Give the event "
                   "to be sure which is flown")
    return out


# OpenRocket 15.03+ saves IgnitionEvent.EJECTION_CHARGE ("First ejection charge of previous stage") as its name in
# lower case without underscores (MotorMountSaver), "ejectioncharge"; OpenRocket 1.x's MotorMount.IgnitionEvent.EJECTION
# as "ejection". One event: read as one (the 24.12 two-stage example so set was refused as "not flown").
IGNITION_SPELLINGS = {"ejectioncharge": "ejection"}


def stage_events(root, config: str | None, file: str = "") -> list[dict]:
    """Per stage from the nose: name, separation (event, delay) and its motor's ignition (event, delay)
    in flight configuration ``config`` (None: each element's defaults)."""
    rocket = root.find("rocket")
    subs = rocket.find("subcomponents")
    out = []
    for st in ([] if subs is None else [s for s in subs if s.tag == "stage"]):
        mount = next((mm for mm in st.iter("motormount")
                      if any(e.get("configid") == config or config is None for e in mm.findall("motor"))), None)
        tube = next((c for c in st.iter() if mount is not None and c.find("motormount") is mount), None)
        ignition = _event(mount, "ignitionconfiguration", "ignitionevent", "ignitiondelay", config, "automatic",
                          file, tube.findtext("name") if tube is not None else None) if mount is not None else None
        if ignition is not None:
            ignition = (IGNITION_SPELLINGS.get(ignition[0], ignition[0]), ignition[1])
        out.append({"name": (st.findtext("name") or "?").strip(),
                    "separation": stage_events_of(st, config, file),
                    "ignition": ignition})
    return out


# When each ignition event lights a motor, as OpenRocket's IgnitionEvent has it: AUTOMATIC is LAUNCH in the bottom
# active stage (AxialStage.isLaunchStage: Rocket.getBottomCoreStage(config)) and EJECTION_CHARGE anywhere else;
# EJECTION_CHARGE and BURNOUT wait for the stage below's charge or burnout; only LAUNCH lights on the pad.
_WAITS = {"automatic": "automatically, which above the bottom stage waits for the ejection charge of the stage below",
          "ejection": "at the ejection charge of the stage below", "burnout": "at the burnout of the stage below",
          "never": "never"}


def unlit_on_pad(events: list[dict], motors: list[tuple[int, str]], configuration: str = "") -> str:
    """Why no motor lights on the pad ("" when one does, or there is none): ``events`` the flown stages'
    (``stage_events``, the bottom stage last), ``motors`` (stage index, designation) of each motor in them.
    OpenRocket then lights nothing and flies nothing (BasicEventSimulationEngine: "No motors ignited")."""
    bottom = len(events) - 1

    def event(k: int) -> str:
        return (events[k]["ignition"] or ("automatic", 0.0))[0]
    if not motors or any(event(k) == "launch" or event(k) == "automatic" and k == bottom for k, _ in motors):
        return ""
    named = "; ".join(f"the {designation} in '{events[k]['name']}' ignites {_WAITS.get(event(k), 'at ' + event(k))}"
                      for k, designation in motors)
    empty = bottom not in {k for k, _ in motors}
    fix = (f"give '{events[bottom]['name']}' a motor, switch it off in this configuration, or set an ignition to "
           "launch" if empty else "set its ignition to automatic or launch")
    where = f" in {configuration}" if configuration else ""
    below = f" ('{events[bottom]['name']}', the bottom stage, has none)" if empty else ""
    return (f"no motor lights on the pad{where}{below}: {named}, so OpenRocket lights nothing and flies nothing "
            f"(\"No motors ignited\"); {fix}")


def launch_waits(events: list[dict], motor_stages) -> list[str]:
    """The sentences saying a motor lit on the pad waits: OpenRocket lights it its ignition delay after launch
    (IgnitionEvent LAUNCH, or AUTOMATIC in the bottom stage, then <ignitiondelay>) and counts every time from launch.
    The rocket only sits on the pad meanwhile, so windtunnel flies it lit at t = 0: the same flight, each time that
    much earlier. ``events``: the flown stages' (``stage_events``), ``motor_stages`` the indices of those with a
    motor."""
    bottom = len(events) - 1
    out = []
    for k in sorted(set(motor_stages)):
        event, delay = events[k]["ignition"] or ("automatic", 0.0)
        if delay > 0 and (event == "launch" or event == "automatic" and k == bottom):
            out.append(f"the motor of '{events[k]['name']}' lights {delay:g} s after launch (its <ignitiondelay>), "
                       "where the rocket only waits on the pad: flown lit at 0 s, the same flight, but its times "
                       f"count from ignition and OpenRocket's from launch: add {delay:g} s to each time here "
                       "(apogee, ejection, landing) to compare them")
    return out
