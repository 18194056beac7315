"""OpenRocket packed items → ``MassItem``s (mass components, shock cords, parachutes, streamers), and the
recovery device the descent uses."""
from __future__ import annotations

import math
from dataclasses import replace

from ... import limits
from ...errors import InputError
from ...flight.recovery import streamer_cd
from ...model import PARACHUTE_CD, MassItem, Recovery
from .motor_like import named_like_a_motor
from .read import Frame, name_of

# OpenRocket's DeploymentConfiguration.DeployEvent names, as its files write them
DEPLOY_EVENTS = ("ejection", "apogee", "altitude", "lowerstageseparation", "launch", "never")
NEVER = {"never": "deploys never in this configuration (OpenRocket's deployevent)",
         "lowerstageseparation": "deploys when the stage below separates, but no stage is below it: it never opens"}
MAX_LINES = 64           # a parachute's shroud lines: 4–24 on model canopies; more is a slip (100000)


def _packed(m, el, frame: Frame, name: str, mass: float, origin: str = "computed") -> tuple[list, float]:
    """Add a packed item (CG at the middle of its packed length); (its reference, its fore end). ``origin``:
    ``MassItem.origin`` (a mass component's is given, a cord's or a canopy's computed from its material)."""
    length = m.default(el, "packedlength", 0.025, "MassObject's packed length")   # MassObject(): 25 × 12.5 mm
    radius = m.length(el, "packedradius", 0.0125)
    x0 = m.place(el, frame, length)
    m.out.masses.append(MassItem(name, mass, x0 + length / 2, mass * (radius**2 / 4 + length**2 / 12), origin=origin))
    return [("mass", len(m.out.masses) - 1)], x0


def mass_component(m, el, frame: Frame, stage_index: int, tubes) -> tuple[list, float]:
    mass = m.number(el, "mass", None)   # kg (OpenRocket stores SI)
    if mass is None:   # a nose weight left empty weighs nothing: said, as each other default taken is
        m.say(f"{name_of(el)}: no <mass> in the file; OpenRocket's default 0 g used (MassComponent's)")
        mass = 0.0
    if mass < 0:
        raise m.error(el, "mass", f"must be ≥ 0 (got {1000 * mass:g} g, {mass:g} kg)")
    if mass > limits.RANGES["mass"].high:
        limits.check("mass", mass, m.file, m.field(el, "mass"))
    if mass > 0 and named_like_a_motor(name_of(el, "")):   # (said beside the motor chosen: motor_like.py)
        m.motor_like.append((name_of(el, ""), mass))
    return _packed(m, el, frame, name_of(el, "mass"), mass, origin="given")


def shock_cord(m, el, frame: Frame, stage_index: int, tubes) -> tuple[list, float]:
    name = name_of(el, "shock cord")
    density, _ = m.material(el, kind="line")   # kg/m
    return _packed(m, el, frame, name, density * m.length(el, "cordlength", 0.4))   # ShockCord(): 0.4 m


def recovery_device(m, el, frame: Frame, stage_index: int, tubes) -> tuple[list, float]:
    """Parachute: canopy area × surface density + lines × line density (OpenRocket Parachute). Every number it
    is flown with is refused, naming it, unless finite, positive (its lines may be none) and plausible."""
    name = name_of(el)
    density, material = m.material(el, kind="surface")    # kg/m²
    # "auto", or "auto 0.8" (the last value beside the flag, DoubleSetter's separator): OpenRocket's own CD
    automatic = (el.findtext("cd") or "auto").strip().lower().startswith("auto")
    given = None if automatic else limits.check("drag_coefficient", m.number(el, "cd"), m.file, m.field(el, "cd"))
    if el.tag == "parachute":
        d = _size(m, el, m.default(el, "diameter", 0.3, "Parachute's"), "diameter")
        count = m.whole(el, "linecount", 6)   # Parachute(): 6 lines of 0.3 m
        if not 0 <= count <= MAX_LINES:
            raise m.error(el, "linecount", f"{count} shroud lines is outside 0–{MAX_LINES}")
        lines = count * m.length(el, "linelength", 0.3)
        line_density = m.material(el, "linematerial", "line")[0] if lines > 0 else 0.0
        mass = density * math.pi * d * d / 4 + lines * line_density
        rec = Recovery(kind="parachute", diameter=d, cd=PARACHUTE_CD if given is None else given)
    else:
        length = _size(m, el, m.length(el, "striplength", required=True), "striplength")
        width = _size(m, el, m.length(el, "stripwidth", required=True), "stripwidth")
        mass = density * length * width
        rec = Recovery(kind="streamer", length=length, width=width, cd=given or streamer_cd(length, density))
        if given is None:   # OpenRocket flies its own estimate, not a fixed default: so is it flown here
            rec = replace(rec, cd_said=f"OpenRocket's estimate for its {length:g} m length and {1000 * density:g} "
                                       f"g/m² {material or 'material'}", material=density)
            m.say(f"{name}: its cd is auto: flown at {rec.cd:.3f}, {rec.cd_said} (Streamer.getComponentCD)")
    # The flight configuration's own <deploymentconfiguration>, else the device's defaults (OpenRocket
    # DeploymentConfiguration: ejection, apogee, altitude, lowerstageseparation, never).
    own = next((c for c in el.findall("deploymentconfiguration") if c.get("configid") == m.config), None)
    source = own if own is not None else el
    event = _deploy_event(m, source, name, stage_index)
    if event == "apogee":
        rec = replace(rec, deploy="apogee")
    elif event == "altitude":   # a main opening on the way down (dual deploy), metres above the site
        # a configuration's own entry starts from the device's (DeploymentConfigurationHandler clones it), which
        # starts at DeploymentConfiguration's 200 m: a file with none was refused "0 m is outside 30–20000 m"
        altitude = m.number(source, "deployaltitude", m.number(el, "deployaltitude", None))
        if altitude is None:
            m.say(f"{name}: it opens at an altitude, but no <deployaltitude> is in the file; OpenRocket's default "
                  "200 m used (DeploymentConfiguration's)")
            altitude = 200.0
        altitude = limits.check("deploy_altitude", altitude, m.file, f"{name}.deployaltitude")
        rec = replace(rec, deploy="altitude", deploy_altitude=altitude)
    # OpenRocket DeploymentConfiguration's deployDelay: the seconds from the event to the opening
    rec = replace(rec, deploy_delay=limits.check("deploy_delay", m.number(source, "deploydelay", 0.0), m.file,
                                                 f"{name}.deploydelay"))
    own = _packed(m, el, frame, name, mass)
    if event in NEVER:   # packed and carried, never opened: its mass only, no descent under it
        m.warnings.append(f"{name}: {NEVER[event]}; counted as mass")
        m.out.unopened.append((stage_index, name))
    else:
        m.out.recovery.append((stage_index, rec, name))
    return own


def _size(m, el, value: float, tag: str) -> float:
    """A canopy's diameter or a streamer's length or width: more than nothing, and a part's size."""
    if value <= 0:
        raise m.error(el, tag, f"must be > 0 (got {value:g} m): a device of no size slows nothing")
    return limits.check("diameter" if tag == "diameter" else "length", value, m.file, m.field(el, tag))


def _deploy_event(m, source, name: str, stage_index: int) -> str:
    """The device's OpenRocket deployment event: ejection, apogee, altitude, never, or lowerstageseparation with
    no stage below (which never comes); an InputError for one not flown here, or not OpenRocket's."""
    # as OpenRocket's DocumentConfig.findEnum matches it: the name exactly, lower case, no underscores ("APOGEE" is
    # none there, and its device would open at the ejection default)
    event = (source.findtext("deployevent") or "ejection").strip()
    if event not in DEPLOY_EVENTS:
        raise InputError(m.file, f"{name}.deployevent", f"{event!r} is not an OpenRocket deployment event "
                                                        f"({', '.join(DEPLOY_EVENTS)})")
    below = stage_index < len(m.below) and m.below[stage_index]
    if event == "lowerstageseparation" and not below:   # (DeployEvent.LOWER_STAGE_SEPARATION: only the stage
        return event                                    # below its own separating opens it: it never opens)
    if event in ("launch", "lowerstageseparation"):
        opens = "on the pad" if event == "launch" else "when the stage below separates, under power"
        raise InputError(m.file, f"{name}.deployevent", f"'{event}' opens it {opens}: not flown here (ejection, "
                                                        "apogee, altitude and never are: set one in OpenRocket)")
    return event


def choose_recovery(m) -> tuple[Recovery | None, Recovery | None, tuple]:
    """(what brings the nose section down, the drogue before it, ``Rocket.recovery_choices``): the top stage's
    largest parachute (or streamer) opening at an altitude on the way down (the main), the largest of the others
    opening first (its drogue); with none at an altitude, its largest. The others of its stage that open with
    either, at its event and delay, are flown beside it
    (``Recovery.together``: two parachutes at the ejection, their drag areas adding, as OpenRocket flies every
    deployed device). Devices at the motor's ejection beside others at apogee: the choice with a charge, and the
    one without (a plugged motor's, the apogee devices'), for the motor flown to decide."""
    found = m.out.recovery
    if not found:
        return None, None, ()
    top = min(i for i, _, _ in found)
    mine = [(r, n) for i, r, n in found if i == top]
    charged = _choose(m, mine)
    without = [(r, n) for r, n in mine if r.deploy != "ejection"]
    # (a main at its altitude alone left: the plugged flight's free fall to it, as unfired_main says it)
    plugged = _choose(m, without) if len(without) < len(mine) and any(r.deploy == "apogee" for r, _ in without) \
        else None
    if len(found) > len(charged[2]):
        m.warnings.append(f"{len(found)} recovery devices; descent uses {_descent(*charged)}"
                          + (f" at the motor's ejection; with no charge (a plugged motor) {_descent(*plugged)} at "
                             "apogee, as OpenRocket opens each at its own event" if plugged is not None else ""))
    choices = () if plugged is None else ((charged[0], charged[1]), (plugged[0], plugged[1]))
    return charged[0], charged[1], choices


def _choose(m, mine) -> tuple:
    """(recovery, drogue, the names flown, the main's name, the drogue's name) of ``mine`` ((Recovery, name) of
    the top stage): ``choose_recovery``'s rule."""
    def largest(devices):
        return max(devices, key=lambda rn: (rn[0].kind == "parachute", rn[0].diameter, rn[0].length))
    # By role, as a design file's [[recovery]] (inputs/design/assembly._recoveries): the one at an altitude on the way
    # down is the main, whatever its size, and the first to open its drogue; a drogue larger than its main is then
    # asked "swapped?" (checks/sizes), where keeping the largest flew the big one from apogee and dropped the main.
    mains = [(r, n) for r, n in mine if r.deploy == "altitude"]
    rec, name = largest(mains or mine)
    drogue = drogue_name = None
    first = [(r, n) for r, n in mine if r.deploy != "altitude"]
    if rec.deploy == "altitude" and first:
        drogue, drogue_name = largest(first)
    flown = []   # the names flown, each device with those opening beside it
    rec = _together(m, rec, name, mine, flown)
    if drogue is not None:
        drogue = _together(m, drogue, drogue_name, mine, flown)
    # The climb ends at the first deployment: the motor's charge if any device waits for it.
    if any(r.deploy == "ejection" for r, _ in mine):
        if drogue is not None:
            drogue = replace(drogue, deploy="ejection")
        elif rec.deploy != "altitude":
            rec = replace(rec, deploy="ejection")
    return rec, drogue, flown, name, drogue_name


def _descent(rec, drogue, flown, name, drogue_name) -> str:
    """"'Drogue', then 'Main' (with 'Spare')": the devices one choice flies."""
    return (f"'{drogue_name}', then '{name}'" if drogue is not None else f"'{name}'") \
        + (f" (with {_listed(flown[2 if drogue is not None else 1:])})"
           if len(flown) > (2 if drogue is not None else 1) else "")


def _together(m, rec: Recovery, name: str, mine, flown: list) -> Recovery:
    """``rec`` with the others of ``mine`` ((Recovery, name) of its stage) that open when it does, said; the
    names flown added to ``flown``."""
    def when(r):
        return r.deploy, r.deploy_altitude, r.deploy_delay
    beside = [(r, n) for r, n in mine if r is not rec and when(r) == when(rec)]
    flown += [name] + [n for _, n in beside]
    if not beside:
        return rec
    event = f"at {rec.deploy_altitude:g} m on the way down" if rec.deploy == "altitude" else \
        {"ejection": "at the motor's ejection", "apogee": "at apogee"}[rec.deploy]
    delay = f", {rec.deploy_delay:g} s after it" if rec.deploy_delay else ""
    m.warnings.append(f"{_listed([name] + [n for _, n in beside])} open together {event}{delay}: flown together, "
                      "their drag areas adding (as OpenRocket flies every deployed device)")
    return replace(rec, together=tuple(r for r, _ in beside))


def _listed(names: list[str]) -> str:
    """'A', 'A' and 'B', 'A', 'B' and 'C'."""
    quoted = [f"'{n}'" for n in names]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]
