"""OpenRocket motor mounts → ``MotorMount``s from the bundled library, in the chosen flight configuration;
the first motor to burn is the model's motor, the others fixed masses."""
from __future__ import annotations

import math
import re
from dataclasses import replace

import numpy as np

from ... import limits
from ...errors import InputError
from ...model import MOTOR_MASS_MISSING, STORED_SIMULATION, Motor, MotorConfiguration, MotorMount
from ...stacking import unlit_motor
from .. import motor_makers, motors
from ..delays import PLUGGED, PLUGGED_SECONDS
from .columns import english


def configurations(rocket_el) -> list[dict]:
    """The file's flight configurations in order: number (from 1), id, name (OpenRocket's, else its motors
    as OpenRocket shows them, "[C6-5]"), whether it is marked default and whether it is the default (the last
    marked), and the stages (from 1) with a motor."""
    motors_by_config: dict[str, list[tuple[int, str]]] = {}
    subs = rocket_el.find("subcomponents")
    stages = [] if subs is None else [s for s in subs if s.tag == "stage"]
    for index, stage in enumerate(stages):
        for el in stage.iter("motor"):
            cid = el.get("configid", "")
            delay, plugged, _ = read_delay(el.findtext("delay"))
            text = "P" if plugged or delay is None else f"{delay:g}"
            designation = (el.findtext("designation") or "?").strip()
            motors_by_config.setdefault(cid, []).append((index + 1, f"{designation}-{text}"))
    declared = rocket_el.findall("motorconfiguration")
    # OpenRocket makes a configuration of each motor's configid as it reads the motor (MotorMountHandler.closeElement:
    # rocket.createFlightConfiguration), after the declared ones, which come first in the file: one not declared is
    # still one, named by its motors, marked default by nothing
    ids = {c.get("configid", "") for c in declared}
    undeclared = [cid for cid in motors_by_config if cid and cid not in ids]
    out = []
    for number, (cid, c) in enumerate([(c.get("configid", ""), c) for c in declared]
                                      + [(cid, None) for cid in undeclared], start=1):
        found = motors_by_config.get(cid, [])
        listed = "; ".join(d for _, d in found)
        # OpenRocket shows a name's "{motors}" as the configuration's motors (FlightConfiguration.getName)
        own = "" if c is None else (c.findtext("name") or "").strip()
        name = own.replace("{motors}", listed) or f"[{listed}]"
        out.append({"number": number, "id": cid, "name": name,
                    "marked": c is not None and c.get("default", "").lower() == "true", "declared": c is not None,
                    "motor_stages": sorted({s for s, _ in found}), "motors": [d for _, d in found]})
    # OpenRocket selects each <motorconfiguration default="true"> as it reads it (MotorConfigurationHandler): the
    # last one marked stays selected, the file's default
    last = max((c["number"] for c in out if c["marked"]), default=None)
    for c in out:
        c["default"] = c["number"] == last
    return out


# Java's Double.parseDouble, which OpenRocket's MotorHandler reads a <delay> with: "NaN", "Infinity" (case as
# written), a decimal with an optional f/d suffix; not Python's "nan", "inf" or "1_0" (ten in Python, NaN there)
_JAVA_DOUBLE = re.compile(r"[+-]?(NaN|Infinity|(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?[fFdD]?)")


def _java_double(raw: str) -> float:
    """``raw`` as Double.parseDouble reads it; NaN where it throws (MotorHandler: "Illegal motor delay")."""
    if not _JAVA_DOUBLE.fullmatch(raw):
        return math.nan
    return float(raw.rstrip("fFdD").replace("Infinity", "inf"))


def read_delay(text: str | None) -> tuple[float | None, bool, str]:
    """(delay in s or None, plugged, the text if unreadable else "") of a <delay>. OpenRocket writes a plugged
    motor's as "none" (RockSim's 100 s and more mean the same: no charge); one it reads as NaN ("NaN" too, or
    text that is no number) it ignores, "Motor delay not specified, assuming no ejection charge" (MotorHandler.
    getDelay: Motor.PLUGGED_DELAY, +Infinity, as "Infinity" is); so is one not written, or written empty (its delay
    stays NaN): plugged too, not the best delay a design file's motor without one is flown with."""
    raw = (text or "").strip()
    value = _java_double(raw)
    unreadable = raw if raw and raw.lower() != "none" and math.isnan(value) else ""
    # none written (or empty): MotorHandler's delay stays NaN, "Motor delay not specified, assuming no ejection charge"
    plugged = raw.lower() in ("none", "") or bool(unreadable) or value >= PLUGGED_SECONDS
    return (None if plugged or not math.isfinite(value) else value), plugged, unreadable


def config_text(wanted, file: str) -> str | None:
    """A configuration asked for as --config gives it, text: windtunnel.load(…, config=2) gives its number."""
    if isinstance(wanted, int) and not isinstance(wanted, bool):
        return str(wanted)
    if wanted is not None and not isinstance(wanted, str):
        raise InputError(file, "--config", f"a configuration is its number from 1 or its name, not {wanted!r}")
    return wanted


def choose_configuration(m, rocket_el, wanted: str | int | None = None) -> MotorConfiguration | None:
    """The configuration asked for (its number from 1, or its name), else the file's default, else the first;
    its motors are the ones analysed. With none marked default OpenRocket keeps its own empty configuration
    selected (Rocket's constructor selects it, and only a <motorconfiguration default="true"> changes that:
    MotorConfigurationHandler.endHandler), which flies no motor at all; windtunnel flies the first, and says so
    (MotorConfiguration.chosen_by "first")."""
    wanted = config_text(wanted, m.file)
    configs = configurations(rocket_el)
    if not configs:
        if wanted is not None:
            raise InputError(m.file, "--config", "the design has no motor configurations")
        return None
    made = [c for c in configs if not c["declared"]]
    if made:
        listed = ", ".join(f"{c['number']} {c['name']}" for c in made)
        one = len(made) == 1
        m.say(f"the file declares no <motorconfiguration> for {listed}, yet files motors under "
              f"{'it' if one else 'them'}: OpenRocket makes {'it a configuration' if one else 'them configurations'} "
              "as it reads the motors, and so does windtunnel")
    defaults = [c for c in configs if c["marked"]]
    marked = next((c for c in configs if c["default"]), None)
    if len(defaults) > 1:
        listed = ", ".join(f"{c['number']} {c['name']}" for c in defaults)
        m.say(f"the file marks {len(defaults)} configurations default ({listed}); OpenRocket selects each as it "
              f"reads it, so the last, {marked['number']} {marked['name']}, is its default, and windtunnel's")
    if wanted is None:
        chosen, reason = (marked, "default") if marked is not None else (configs[0], "first")
    else:
        w = wanted.strip()
        chosen = next((c for c in configs if w.isdigit() and int(w) == c["number"]), None) or \
            next((c for c in configs if c["name"].lower() in (w.lower(), f"[{w.lower()}]")), None)
        if chosen is None:
            listed = ", ".join(f"{c['number']} {c['name']}" for c in configs)
            raise InputError(m.file, "--config", f"no configuration {wanted!r}; the file has: {listed}")
        reason = "config_option"
    return MotorConfiguration(number=chosen["number"], count=len(configs), name=chosen["name"], chosen_by=reason,
                              configid=chosen["id"],
                              default=None if marked is None else (marked["number"], marked["name"]))


def stages_off(rocket_el, chosen: MotorConfiguration | None) -> list[int]:
    """The stages (numbered from 1, the nose's) the configuration switches off: its <stage number="i"
    active="false"/> (OpenRocket numbers them from 0; FlightConfiguration's active stages)."""
    if chosen is None:
        return []
    el = next((c for c in rocket_el.findall("motorconfiguration") if c.get("configid", "") == chosen.configid), None)
    off = set()
    for st in ([] if el is None else el.findall("stage")):
        try:
            number = int(st.get("number", ""))
        except ValueError:
            continue   # OpenRocket's handler skips a stage entry it cannot number
        if st.get("active", "true").strip().lower() == "false":
            off.add(number + 1)
    return sorted(off)


def motor_configuration(m, rocket_el, wanted: str | None = None) -> str | None:
    """The id of the configuration ``choose_configuration`` chooses (None: the file has none)."""
    chosen = choose_configuration(m, rocket_el, wanted)
    return None if chosen is None else chosen.configid or None


def motor_mount(m, mm, mount_name: str, mount_aft: float, count: int, stage_index: int,
                bore: float | None = None, rings=(), fore: float | None = None) -> None:
    """The motor ``<motormount> mm`` holds in the chosen configuration, if any, into ``m.out.motors``;
    a motor given for this stage on the command line (``--motor N=…``) replaces it. ``bore``: the inner diameter
    of the mount tube when it is an inner tube; ``rings``: (x0, x1, hole radius) of the centering rings in a body
    tube marked as the mount, which hold the motor when it has no tube of its own; ``fore``: the inner tube's forward
    end, which the motor must not run past (``MotorMount.mount_fore``)."""
    mount_name = m.told_apart(mount_name, stage_index)   # (two stages' mounts of one name, said apart)
    given = m.motor_overrides.get(stage_index + 1)
    if given is not None:
        motor, delay = given
        motor = motor.clustered(count) if count > 1 else motor
        x_aft = mount_aft + _overhang(m, mm, motor, mount_name)
        m.out.motors.append((stage_index, MotorMount(motor=motor, x_aft=x_aft, delay=delay,
                                                     bore=_held(bore, rings, x_aft, motor), count=count,
                                                     mount_fore=fore, mount_aft=mount_aft), mount_name))
        return
    motors_el = mm.findall("motor")
    if not motors_el:
        return
    chosen = next((e for e in motors_el if e.get("configid") == m.config), None)
    if chosen is None:
        if m.config is not None and any(e.get("configid") for e in motors_el):
            # this mount is empty in the chosen configuration (a configid no <motorconfiguration> declares is a
            # configuration of its own: ``configurations``, said by ``choose_configuration``)
            return
        chosen = motors_el[0]
    designation = (chosen.findtext("designation") or "").strip()
    maker = (chosen.findtext("manufacturer") or "").strip() or None
    delay, plugged, unreadable = read_delay(chosen.findtext("delay"))
    if unreadable:
        m.say(f"{mount_name}: its motor's <delay> {unreadable!r} is no number of seconds: flown plugged (no ejection "
              "charge), as OpenRocket reads it (\"Illegal motor delay specified\", \"assuming no ejection charge\");"
              " give the delay in the file, or fly --delay")
    elif not (chosen.findtext("delay") or "").strip():   # (a script's or a converter's file: OpenRocket writes one)
        m.say(f"{mount_name}: its motor has no <delay>: flown plugged (no ejection charge), as OpenRocket reads it "
              "(\"Motor delay not specified, assuming no ejection charge\"); give the delay in the file, or the motor "
              f"with its delay by --motor (\"{designation or 'C6'}-5\" for a 5 s delay)")
    if delay is None and not plugged and (chosen.findtext("delay") or "").strip() or (delay or 0.0) < 0:
        # (OpenRocket fires a negative one at burnout; -Infinity read as no delay picked the C6's 5 s, GO)
        raise InputError(m.file, f"motor in '{mount_name}'.delay", f"{(chosen.findtext('delay') or '').strip()} s: "
                                                                   "an ejection delay is ≥ 0 s after burnout (write "
                                                                   "none for a plugged motor)")
    _delay_named_apart(m, mount_name, designation, delay, plugged)
    digest = (chosen.findtext("digest") or "").strip().lower() or None
    motor = _by_digest(m, digest, delay, mount_name, designation) or \
        _find_motor(m, designation, maker, delay, mount_name, m.number(chosen, "length"), digest,
                    m.number(chosen, "diameter"))
    # OpenRocket: "No motor specified, ignoring"; a digest no bundled curve has names no motor either
    if motor is None and not designation:
        text = " ".join((chosen.text or "").split())[:40]
        read = f" (its text {text!r} is not read: OpenRocket reads the <designation> inside it)" if text else ""
        m.warnings.append(f"{mount_name}: its <motor> names no <designation>{read}; not flown")
        m.mass_missing(f"{mount_name}: its motor names no designation, so {MOTOR_MASS_MISSING} and nothing can be "
                       "flown (give its <designation> in the file, or --motor)",
                       f"a motor in '{mount_name}' that names no designation")
    if motor is None:
        return
    if plugged:   # flown with no ejection charge, as motors.find gives "C6-P"
        motor = replace(motor, delays=(PLUGGED,))
    if count > 1:
        motor = motor.clustered(count)
    overhang = _overhang(m, mm, motor, mount_name)
    if mount_aft + overhang < motor.length:
        raise m.error(mm, "overhang", f"the {1000 * motor.length:g} mm motor {motor.designation} in "
                                      f"'{mount_name}' reaches ahead of the nose tip")
    x_aft = mount_aft + overhang
    m.out.motors.append((stage_index, MotorMount(motor=motor, x_aft=x_aft, delay=delay,
                                                 bore=_held(bore, rings, x_aft, motor), count=count,
                                                 mount_fore=fore, mount_aft=mount_aft), mount_name))


def _delay_named_apart(m, mount: str, designation: str, delay: float | None, plugged: bool) -> None:
    """A warning where the motor's <designation> names a delay ("C6-7") that its <delay> (3.0, or none) is not:
    flown with the <delay>, as OpenRocket reads it (MotorHandler), while the motor bought by that name fires
    at the other (a design file refuses the same two: "designation = "C6-3" names a 3 s delay")."""
    try:
        named = motors.split_designation(designation)[1] if designation else None
    except KeyError:
        return
    if named is None or (delay is not None and abs(named - delay) < 1e-9) or (delay is None and not plugged):
        return
    flown = "plugged (no charge)" if plugged else f"with its {delay:g} s"
    m.warnings.append(f"{mount}: its motor's <designation> {designation!r} names a {named:g} s delay, its <delay> "
                      f"{'none' if plugged else f'{delay:g} s'}: flown {flown}, as OpenRocket flies it (it reads "
                      f"<delay>); a motor bought by that name fires at {named:g} s: correct one of them")


def _held(bore: float | None, rings, x_aft: float, motor: Motor) -> float | None:
    """The bore that holds the motor: the mount tube's, else the tightest hole among the centering rings along
    the motor (each ring's middle between its fore and aft ends; a ring ahead of it, a forward stop, holds
    nothing), else None (it sits in the body tube's bore)."""
    if bore is not None:
        return bore
    holes = [r for x0, x1, r in rings if r > 0 and x_aft - motor.length <= (x0 + x1) / 2 <= x_aft]
    return 2.0 * min(holes) if holes else None


def _overhang(m, mm, motor: Motor, mount: str) -> float:
    """How far the motor's aft end stands out of its mount: a motor wholly behind the mount holds to nothing."""
    overhang = m.number(mm, "overhang", 0.0)
    if overhang > motor.length:
        raise m.error(mm, "overhang", f"{1000 * overhang:g} mm puts the {1000 * motor.length:g} mm motor "
                                      f"{motor.designation} wholly behind '{mount}'")
    return overhang


def _by_digest(m, digest: str | None, delay: float | None, mount: str, designation: str = "") -> Motor | None:
    """The bundled curve whose OpenRocket digest is the .ork's: the very curve OpenRocket flew (OpenRocket looks
    the digest up first, the designation only when no motor has it), said when the designation written is
    another motor's."""
    if not digest:
        return None
    from ..motor_catalogue import by_digest
    motor = by_digest().get(digest)
    if motor is not None and designation and not _names(designation, motor.designation):
        m.warnings.append(f"{mount}: the file's motor designation {designation!r} is not the motor its digest "
                          f"{digest[:8]}… names; flown with the digest's {motor.manufacturer} {motor.designation}, "
                          "as OpenRocket flies it (it looks the digest up first)")
    if motor is not None and delay is not None and not _offers(motor, delay):
        own = motors.made_with(motor, delay)
        if own is not None:   # the .rse's B6 0 s is the booster B6-0, an entry of its own (motor_catalogue)
            m.warnings.append(motors.made_with_said(motor, own, delay, f"{mount}: the .ork's")
                              + "; OpenRocket flies its digest's curve")
            return own
        m.warnings.append(f"{mount}: {motor.manufacturer} {motor.designation} offers no {delay:g} s delay; its curve "
                          f"is used with the {delay:g} s delay from the .ork")
    return motor


def _names(written: str, designation: str) -> bool:
    """Whether a written designation names this motor: the same, its delay aside, a propellant letter or
    spacing apart ("C6-5", "F32T" and "F32" name one motor)."""
    def bare(text: str) -> str:
        try:
            text = motors.split_designation(text)[0]
        except KeyError:
            pass
        return "".join(c for c in text.upper() if c.isalnum())
    a, b = bare(written), bare(designation)
    return a.startswith(b) or b.startswith(a)


def _find_motor(m, designation: str, maker: str | None, delay: float | None, mount: str,
                length: float | None, digest: str | None, diameter: float | None = None) -> Motor | None:
    """No bundled curve has the .ork's digest: the thrust OpenRocket stored in its simulation of this
    configuration when there is one (the catalogue's closest curve named beside), else the catalogue motor of
    this maker and designation (several told apart by the .ork's length); a warning either way."""
    if not designation:
        return None
    if not maker and not motors.of_base(motors.split_designation(designation)[0]):
        designation, maker = _maker_in_designation(m, designation, maker, mount)
    full = f"{designation}-{delay:g}" if delay is not None else designation
    candidates = [c for c in motors.of_base(motors.split_designation(designation)[0])
                  if not maker or motor_makers.made_by(c, maker)]
    stored = stored_thrust(m.root, m.config, m.file) if digest is not None else None
    if stored is not None and not _of_class(designation, stored):
        stored = None       # the stored burn is not this designation's impulse class: the motor was changed since
    if not candidates and stored is not None and stored["motor_mass"] is not None and length and diameter:
        like = Motor(designation=designation, manufacturer=motors.maker_name(maker or ""), diameter=diameter,
                     length=length, delays=() if delay is None else (f"{delay:g}",), propellant_mass=0.0,
                     total_mass=0.0, time=(0.0,), thrust=(0.0,))
        flown = _stored_motor(stored, like)
        if flown.propellant_mass > 0:
            m.warnings.append(f"{mount}: motor {maker or ''} {full} is not in the bundled library; flown with the "
                              f"thrust OpenRocket stored in its simulation '{stored['simulation']}' "
                              f"({flown.total_impulse:.2f} N·s; motor mass {1000 * flown.total_mass:.0f} → "
                              f"{1000 * flown.burnout_mass:.0f} g as stored, to the gram)")
            return flown
    if not candidates:   # its mass sits aft: a margin without it is not the rocket's
        named = f"{(maker + ' ') if maker else ''}{full}"
        m.mass_missing(f"{mount}: its motor {named} is not in the bundled library, so {MOTOR_MASS_MISSING} and "
                       "nothing can be flown (give its thrust curve, --motor FILE.eng, or a motor "
                       "windtunnel motors lists)",
                       f"motor {named} in '{mount}' named but not found in the bundled library")
        return None
    if delay is not None and any(_offers(c, delay) for c in candidates):
        candidates = [c for c in candidates if _offers(c, delay)]
    elif delay is not None:
        m.warnings.append(f"{mount}: bundled {candidates[0].manufacturer} {candidates[0].designation} offers no "
                          f"{delay:g} s delay; its curve and masses are used with the {delay:g} s delay from the .ork")
    if length:
        candidates.sort(key=lambda c: abs(c.length - length))
    if stored is not None:
        scored = sorted((_thrust_mismatch(c, stored), i, c) for i, c in enumerate(candidates))
        candidates = [c for _, _, c in scored]
    motor = candidates[0]
    others = sorted({c.manufacturer for c in candidates} - {motor.manufacturer})
    if not maker and others:   # OpenRocket would ask for the maker; several makers' motors share this designation
        m.warnings.append(f"{mount}: the file names no <manufacturer> for its {full}; flown as {motor.manufacturer}'s "
                          f"({motor.source.rsplit('/', 1)[-1]}, {motor.total_impulse:.2f} N·s, "
                          f"{1000 * motor.total_mass:.1f} g), though {', '.join(others)} make one too: give the "
                          "maker in the file, or --motor")
    if length and abs(length - motor.length) > 0.002:
        m.warnings.append(f"{motor.designation}: bundled motor is {1000 * motor.length:.0f} mm long, the .ork "
                          f"says {1000 * length:.0f} mm")
    if stored is not None:
        flown = _stored_motor(stored, motor)
        masses = (f"motor mass {1000 * flown.total_mass:.0f} → {1000 * flown.burnout_mass:.0f} g as stored, to the "
                  "gram" if stored["motor_mass"] is not None else "the bundled curve's masses")
        m.warnings.append(f"{mount}: no bundled curve has the .ork's motor digest {digest[:8]}…; flown with the "
                          f"thrust OpenRocket stored in its simulation '{stored['simulation']}' "
                          f"({flown.total_impulse:.2f} N·s; {masses}); the closest bundled curve, "
                          f"{motor.manufacturer} {motor.designation} "
                          f"({motor.source.rsplit('/', 1)[-1]}), is {motor.total_impulse:.2f} N·s "
                          f"({100 * (motor.total_impulse / flown.total_impulse - 1):+.0f} %) and its thrust "
                          f"{100 * scored[0][0]:.0f} % RMS of the stored peak apart")
        return flown
    if digest is not None:
        m.warnings.append(f"{mount}: no bundled curve has the .ork's motor digest {digest[:8]}…; matched by "
                          f"designation{' and length' if len(candidates) > 1 else ''} instead: "
                          f"{motor.manufacturer} {motor.designation} ({motor.source.rsplit('/', 1)[-1]}, "
                          f"{motor.total_impulse:.2f} N·s), not necessarily the curve OpenRocket flew")
    return motor


def _maker_in_designation(m, designation: str, maker: str | None, mount: str) -> tuple[str, str | None]:
    """(designation, maker) of a <designation> with its maker's name in its text and no <manufacturer> ("Estes C6",
    as a user types it into OpenRocket's motor field): the maker and the rest, where the rest names the bundled motors
    of that maker and of one designation (one catalogue motor, its delay the .ork's <delay>), said; else as given
    (not found, as OpenRocket, which looks the text up as written, finds nothing either)."""
    named, rest = motors.split_maker(designation)
    if not named or not rest:
        return designation, maker
    found = {(c.manufacturer, motors.split_designation(c.designation)[0])
             for c in motors.of_base(motors.split_designation(rest)[0]) if motor_makers.made_by(c, named)}
    if len(found) != 1:
        return designation, maker
    m.warnings.append(f"{mount}: its motor's <designation> {designation!r} holds its maker's name and the file no "
                      f"<manufacturer>: read as the {named} {rest}; OpenRocket looks {designation!r} up as written and "
                      "finds no motor, so its own simulations of the file fly none: give <manufacturer> in the file")
    return rest, named


def stored_thrust(root, config_id: str | None, file: str = "") -> dict | None:
    """The thrust (and motor mass, when stored) against time since ignition that OpenRocket stored in the first
    simulation of the configuration, when that configuration burns one motor (a staged or clustered thrust is
    not one motor's curve); else None. The numbers are checked as a motor file's are (limits.py)."""
    rocket_el = root.find("rocket")
    config = next((c for c in configurations(rocket_el) if c["id"] == (config_id or "")), None) \
        if rocket_el is not None else None
    sims = root.find("simulations")
    if config is None or len(config["motors"]) != 1 or sims is None:
        return None
    for sim in sims:
        branch = sim.find("flightdata/databranch")
        if (sim.findtext("conditions/configid") or "") != config["id"] or branch is None \
                or sim.get("status", "").lower() == "outdated":
            continue        # an outdated simulation may have flown another motor
        types = english((branch.get("types") or "").split(","))
        if "Time" not in types or "Thrust" not in types:
            continue
        columns = [types.index(n) for n in ("Time", "Thrust", "Motor mass") if n in types]
        rows, step = [], 0.0   # step: the finest decimal the motor mass is written to (0.014 kg: 0.001, the gram)
        for dp in branch.findall("datapoint"):
            values = (dp.text or "").split(",")
            try:
                rows.append([float(values[i]) for i in columns])
            except (ValueError, IndexError):
                continue
            if len(columns) == 3:
                step = min(step or math.inf, _written_step(values[columns[2]]))
        ignition = min((float(e.get("time", "nan")) for e in branch.findall("event")
                        if e.get("type") == "ignition"), default=0.0)
        data = np.array([r for r in rows if r[0] >= ignition and all(map(math.isfinite, r))])
        if len(data) >= 3 and data[0, 1] > 0 and data[0, 0] > ignition:
            data = _from_ignition(data, ignition)
        if len(data) < 3 or data[:, 1].max() <= 0 or data[0, 1] > 0:
            continue
        end = min(int(np.nonzero(data[:, 1])[0][-1]) + 2, len(data))     # the burn and the first zero after it
        data = data[:end]
        if np.any(np.diff(data[:, 0]) <= 0):
            continue
        where = f"simulation '{(sim.findtext('name') or '').strip()}'"
        limits.check_count("thrust_points", len(data), file, where)
        limits.check("burn_time", data[-1, 0] - ignition, file, f"{where} Thrust")
        for value in data[:, 1]:
            limits.check("thrust", value, file, f"{where} Thrust")
        for value in data[:, 2:].ravel():
            limits.check("motor_mass", value, file, f"{where} Motor mass")
        return {"simulation": (sim.findtext("name") or "").strip(), "time": data[:, 0] - ignition,
                "thrust": data[:, 1], "motor_mass": data[:, 2] if len(columns) == 3 else None,
                "mass_step": step if math.isfinite(step) else 0.0}
    return None


def _written_step(text: str) -> float:
    """The step of the last digit a number is written to ("0.014": 0.001, "1.4E-2": 0.001); inf for none."""
    from decimal import Decimal, InvalidOperation
    try:
        exponent = Decimal(text.strip()).as_tuple().exponent
    except InvalidOperation:
        return math.inf
    return 10.0 ** exponent if isinstance(exponent, int) else math.inf


def _from_ignition(data, ignition: float):
    """Stored rows whose first point comes after ignition, already thrusting (OpenRocket 23.09 stores no point at
    t = 0: its first is one step later), with the ignition instant put back: zero thrust, as a RASP curve starts,
    and the motor mass the proportional burn gives there (propellant spent ∝ impulse, as in _stored_motor). Only
    while the first two points still rise from zero since ignition: the line through them meets zero after it
    (an O5500 lit late in the first step: 21 N at 0.01 s, 1236 N at 0.02 s) or at most half the first interval
    before (a K400C's concave rise). A record that starts on its plateau has lost part of its burn, and is left as
    it is (refused)."""
    (t0, f0, *mass0), (t1, f1, *_) = data[0], data[1]
    if not f1 > f0 or t0 - f0 * (t1 - t0) / (f1 - f0) < ignition - (t0 - ignition) / 2:
        return data
    row = [ignition, 0.0]
    if mass0:
        impulse = float(np.sum(np.diff(data[:, 0]) * (data[1:, 1] + data[:-1, 1]) / 2))
        ramp = (t0 - ignition) * f0 / 2
        row.append(mass0[0] + (mass0[0] - data[-1, 2]) * ramp / impulse if impulse > 0 else mass0[0])
    return np.vstack(([row], data))


def _of_class(designation: str, stored: dict) -> bool:
    """Whether the stored burn's impulse is the designation's class (NFPA 1122 letter), within ±5 %."""
    probe = Motor(designation=designation, manufacturer="", diameter=0.0, length=0.0, delays=(), propellant_mass=0.0,
                  total_mass=0.0, time=tuple(map(float, stored["time"])), thrust=tuple(map(float, stored["thrust"])))
    classes = {replace(probe, thrust=tuple(k * f for f in probe.thrust)).impulse_class for k in (0.95, 1.0, 1.05)}
    return any(designation.upper().startswith(c.upper()) for c in classes)


def _thrust_mismatch(motor: Motor, stored: dict) -> float:
    """RMS difference of a motor's thrust from the stored one over both burns, on a 1 ms grid, over the stored
    peak (each curve linear between its points, zero after its end)."""
    time, thrust = stored["time"], stored["thrust"]
    grid = np.arange(0.0, max(float(time[-1]), float(motor.time[-1])), 1e-3)
    ours = np.interp(grid, motor.time, motor.thrust, right=0.0)
    theirs = np.interp(grid, time, thrust, right=0.0)
    return float(np.sqrt(np.mean((ours - theirs) ** 2)) / thrust.max())


def _stored_motor(stored: dict, like: Motor) -> Motor:
    """The motor OpenRocket flew, from its stored thrust and motor mass (proportional burn between them); the
    bundled curve ``like`` gives the size, the delays and, when no mass was stored, the masses."""
    total, burnout, step = like.total_mass, like.burnout_mass, like.mass_step
    if stored["motor_mass"] is not None and stored["motor_mass"][0] > stored["motor_mass"][-1] > 0:
        total, burnout = float(stored["motor_mass"][0]), float(stored["motor_mass"][-1])
        step = stored.get("mass_step", 0.0)   # (OpenRocket writes them to the gram: 14 → 10 g)
    return replace(like, propellant_mass=total - burnout, total_mass=total, mass_curve=None, cg_curve=None,
                   time=tuple(map(float, stored["time"])), thrust=tuple(map(float, stored["thrust"])),
                   source=f"{STORED_SIMULATION} '{stored['simulation']}'", mass_step=step)


def _offers(motor: Motor, delay: float) -> bool:
    return any(d != "P" and float(d) == delay for d in motor.delays)


def clustered_mount(mount: MotorMount, pods: int) -> MotorMount:
    """A mount's motors in each of ``pods`` identical pods as one mount of them all (its cluster × ``pods``; their
    axial place is one): "6×G80" of a 3×G80 cluster in each of 2 pods."""
    if pods == 1:
        return mount
    n = mount.count * pods
    return replace(mount, motor=replace(mount.motor.clustered(pods), designation=f"{n}×{mount.each}"), count=n)


def choose_motor(m, carried: bool = False) -> MotorMount | None:
    """The first motor to burn (the lowest stage's) is the model's motor; later ones are fixed masses.
    ``carried``: none lights on the pad (``staging.unlit_on_pad``): every one is a fixed mass, none burns."""
    found = sorted(m.out.motors, key=lambda item: -item[0])
    if not found:
        return None
    if carried:
        m.out.masses += [unlit_motor(mount, name, "")[0] for _, mount, name in found]
        m.out.unlit_motors = tuple(mount for _, mount, _ in found)
        return None
    (_, mount, mount_name), rest = found[0], found[1:]
    for index, other, other_name in rest:
        item, warning = unlit_motor(other, other_name, f"the {mount.motor.designation} in '{mount_name}'",
                                    same_stage=index == found[0][0])
        m.out.masses.append(item)
        m.warnings.append(warning)
        if index == found[0][0]:   # lit beside it (a core and pods, two mounts): its thrust and burn are missing
            m.incomplete.append(f"{other_name}: its motor {other.motor.designation} burns in the same stage as "
                                f"{mount.motor.designation}, and one burn per stage is modelled")
    m.out.upper_motors = sum(1 for index, _, _ in rest if index != found[0][0])
    m.out.unlit_motors = tuple(other for _, other, _ in rest)
    m.out.beside_motors = tuple(other for index, other, _ in rest if index == found[0][0])
    return mount
