"""A recovery size implausible for the rocket: one that reads as another unit than the file's (the descent goes as
1/size), a drogue too small for the main to open slowly enough, a parachute far too large; and the parachute that
gives the goal descent rate."""
from __future__ import annotations

import functools
import math

from .. import units
from ..flight.atmosphere import G0
from ..flight.recovery import device_cds, recovery_cds
from ..flight.rail import air_of
from ..flight.results import DEPLOYMENT_SPEED_WARNING
from ..limits import SAFETY_CODE_WIND
from ..model import PARACHUTE_CD
from ..plausibility.finding import written_unit
from ..sentences import article as _article
from .check import Check
from .descent import (DESCENT_FAIL, DESCENT_FLOAT, DESCENT_GOAL, DESCENT_WARN, OPENING_NO_GO, _descent, landing_text,
                      nominal_cd_above_any_canopy, sinking_speed)


def size_check(rocket, flight, low, site: dict | None, burnout_mass: float) -> Check | None:
    """descent_rate's check of a recovery size implausible for the rocket, as analyze and fly both say it: one that
    reads as another unit than the file's (``_size_slip``), of the landing or of the sink once open where it deploys
    too low to open (``low``: the opening_height check; a canopy too large to open in time may be 12 meant in
    inches, read as m): a no-go, where the units are near (inches in a cm file, 2.54×) warned (a chute merely small
    or large reads so too) unless it lands twice as fast as the warning's 6 m/s; else a parachute it lands under
    slower than DESCENT_FLOAT (3000 for 300, or a duration contest's: the drift is what the field must hold),
    warned. ``site``: the air it flew in (flight.rail.site_dict's; None: the standard sea level);
    ``burnout_mass``: the rocket's. None: neither (a dual deploy's main that never opens: said on its own)."""
    opens_low = low is not None and low.status != "pass" and flight.terminal_speed
    rate = flight.terminal_speed if opens_low else flight.descent_rate
    parachute = rocket.recovery.kind == "parachute"
    if not (rate > DESCENT_WARN or (rate < DESCENT_FLOAT and parachute)):
        return None
    slip = _size_slip(rocket, rate, _thin_at(site), sinking_speed(rocket, burnout_mass), flight.method == "memo")
    if slip is not None and opens_low:
        said = slip[0].replace("It lands at", "Once open it would sink at", 1)
        return _descent("fail", rate, f"{said} It deploys too low to open before the ground (opening_height).")
    if slip is not None:
        return _descent("warn" if slip[1] < 5.0 and rate <= 2.0 * DESCENT_WARN else "fail", rate, slip[0])
    if opens_low or rate >= DESCENT_FLOAT or nominal_cd_above_any_canopy(rocket.recovery, rate) is not None:
        return None   # (judged by the opening, the speed, or the cd no canopy has)
    drift, profile = _drift_in(flight, rate, SAFETY_CODE_WIND)
    return Check("descent_rate", "warn", f"{landing_text(rate)} m/s", f"≥ {DESCENT_FLOAT:g} m/s", rate, DESCENT_FLOAT,
                 "m/s", f"It lands at {landing_text(rate)} m/s under the parachute: from its "
                 f"{flight.apogee.altitude:.0f} m apogee it drifts about {drift / 1000:.1f} km in a 20 mph wind "
                 f"({profile}); "
                 f"{_parachute_for(rocket, burnout_mass, site, rate)} would give {DESCENT_GOAL:g} m/s "
                 "(check its size).",
                 "at_least")


def _drift_in(flight, rate: float, speed: float) -> tuple[float, str]:
    """(m, the words of its wind) the rocket drifts sinking at ``rate`` from its apogee in a wind of ``speed`` m/s
    at 10 m on the profile its flights fly (flight/wind.py: the 1/7 power law, Hellmann, held above 274 m, ASCE 7-16
    exposure C; the flight's own where it flew in one): ∫U(z)dz / rate, the wind above 10 m stronger than at it (a
    uniform 20 mph gave 7.2 km from 368 m at 0.5 m/s for the profile's 10.5)."""
    import numpy as np
    from ..flight.wind import Wind
    profile = flight.wind.profile if flight.wind is not None else Wind().profile
    wind = Wind(speed=speed, profile=profile)
    z = np.linspace(0.0, max(flight.apogee.altitude, 0.0), 201)
    u = wind.mean_speed_array(z)
    drift = float(np.sum((u[1:] + u[:-1]) / 2 * np.diff(z))) / rate
    words = "the same at every height" if profile == "uniform" else \
        f"at 10 m, growing with height on the {profile}-law profile the flights use"
    return drift, words


def _thin_air(a) -> float:
    """How much faster the site's air lets a canopy sink than the standard sea level's: √(ρ₀/ρ) (memo eq. 26)."""
    return _thin_at(a.extras.get("site"))


def _thin_at(site: dict | None) -> float:
    """``_thin_air``'s factor of a ``site`` (flight.rail.site_dict's; None: the standard sea level)."""
    site = site or {}
    return _thinner(site.get("site_altitude", 0.0), site.get("ground_temperature_c"))


@functools.lru_cache(maxsize=64)   # (a sweep asks it of every variant on one site)
def _thinner(altitude: float, temperature: float | None) -> float:
    site = {"site_altitude": altitude, "ground_temperature_c": temperature}
    return math.sqrt(air_of(None).state(0.0).density / air_of(site).state(0.0).density)


# The units a recovery size may have been meant in: a metric file's in metric or inches (canopies are sold in
# both); an imperial file's in feet too (a "1" for a 1 ft canopy in an inch file), where a metric file's decimal
# feet are no one's habit (0.45 meant 0.45 m read as 0.45 ft, 137 mm)
SLIP_UNITS = {u: ("mm", "cm", "in", "m") + (("ft",) if u in ("in", "ft") else ()) for u in units.LENGTH}


# Rocket lengths: the widest parachute a unit reading may give where the swap of a drogue and its main is the
# other reading. A main is about a rocket's length across or less (a 1 m rocket on a 0.9–1.2 m main; a heavy 3 m one
# on 3.6 m); 2.5 leaves room for a short heavy one (a judgment, no published bound)
SWAP_PLAUSIBLE = 2.5
# Rocket lengths: the longest streamer a unit reading may give. Long streamers are the duration fliers' (NAR streamer
# duration, S6A: 10:1 strips of 1–1.5 m on 0.3–0.5 m models, 3–5 rocket lengths); 5 takes them, where 600 mm read
# as 600 cm (a 6 m strip on a 525 mm rocket, 11 lengths) is no one's (a judgment, no published bound)
STREAMER_PLAUSIBLE = 5.0


def _size_slip(rocket, rate: float, thin: float = 1.0, sinking: float | None = None,
               memo: bool = False) -> tuple[str, float] | None:
    """(the sentence, the units' ratio) for a design file's recovery size that reads as another unit: a parachute
    of "30" in a millimetre file (meant 30 cm) lands the rocket at 30 m/s, "300" in an inch file (meant mm) at
    0.1 m/s. The descent goes as 1/size (memo eq. 26: V ∝ 1/D, and a streamer's length and width scale together),
    so the reading (larger units for a landing too fast, smaller for one too slow) that brings it into the usual
    range (DESCENT_GOAL/2 … DESCENT_WARN), and nearer the goal than the file's own reading, is named; None if none
    does (a 60 cm canopy landing at 6.6 m/s is small, not in inches: 60 in would give 2.6 m/s, further from the
    4.5 m/s goal). A dual deploy's main and drogue are each read so, both open at landing; a main no larger than
    its drogue is itself the slip, so a reading that makes it the larger and lands in what passes (DESCENT_FLOAT …
    DESCENT_WARN) is named. ``thin``: ``_thin_air``'s factor, which the size is judged without (at 2,000 m the
    same 60 cm canopy lands at 7.3 m/s: the air, not the unit). ``memo``: the flight's descent is eq. 26's."""
    u = written_unit(rocket)   # (a mesh's --with file's: its bare 12 is 12 m, meant 12 in)
    if u not in units.LENGTH:
        return None
    # (``sinking``: eq. 26 under the devices alone at sea level; a landing's own rate does not go as 1/size where
    # the body's drag beside a canopy far too small sets it: 85 m/s in a wind flight under 0.3 mm, not 3,043)
    at_sea = sinking if sinking is not None else rate / thin
    main, drogue = rocket.recovery, rocket.drogue
    areas = {"main": device_cds(main), "drogue": device_cds(drogue)} if drogue is not None else \
        {"": device_cds(main)}
    total = sum(areas.values())
    misordered = drogue is not None and areas["main"] <= areas["drogue"]
    # A drogue larger than its main may be the two sizes swapped rather than a unit: a reading is named then only
    # where it leaves a parachute no wider than SWAP_PLAUSIBLE rocket lengths (610 mm read as 610 cm: a 6.1 m
    # main on a 1.9 m rocket), else the swap is asked
    swapped = misordered and areas["drogue"] > areas["main"] and drogue.kind == main.kind
    low = DESCENT_FLOAT if misordered else DESCENT_GOAL / 2
    fits = []
    for role in areas:
        for other in SLIP_UNITS[u]:
            k = units.LENGTH[other] / units.LENGTH[u]
            if (k > 1) != (at_sea > DESCENT_GOAL) or k == 1:   # too fast: a larger unit; too slow: a smaller
                continue
            read = {**areas, role: areas[role] * k * k}   # (a streamer's length and width alike)
            device = drogue if role == "drogue" else main
            if swapped and device.kind == "parachute" and device.diameter * k > SWAP_PLAUSIBLE * rocket.length:
                continue
            if device.kind == "streamer" and device.length * k > STREAMER_PLAUSIBLE * rocket.length:
                continue
            if drogue is not None and read["main"] <= read["drogue"]:   # a drogue as large as its main is none
                continue
            sink = at_sea * math.sqrt(total / sum(read.values()))
            off = abs(math.log(sink / DESCENT_GOAL))
            if low <= sink <= DESCENT_WARN and (misordered or off < abs(math.log(at_sea / DESCENT_GOAL))):
                fits.append((off, role, other, sink * thin, max(k, 1 / k)))
    under = f"{_sized(drogue, u)} drogue and {_sized(main, u)} main" if drogue is not None else \
        f"{_sized(main, u)} {main.kind}"
    if swapped and not fits and at_sea <= DESCENT_FAIL:   # their sum lands it near right: their order is the slip
        # (ratio 1: no unit apart; as near units, warned)
        return f"{_landing_words(rate, at_sea * thin, under, memo)}: {SWAPPED_ROLES}", 1.0
    if not fits:
        return None
    _, role, other, landing, ratio = min(fits)
    device = drogue if role == "drogue" else main
    whose = f"the {role}'s" if role else "its"
    return (f"{_landing_words(rate, at_sea * thin, under, memo)}: is {whose} {_measure(device)} in {other}, not the "
            f"file's {u}? "
            f"As \"{_size_in(device, u)} {other}\" it would land at {landing:.1f} m/s."), ratio


def _drogue_slip(rocket, sinking: float, thin: float = 1.0) -> tuple[str, float] | None:
    """(the sentence, the units' ratio) for a dual deploy's drogue whose size reads as a larger unit than the
    file's: one so small it leaves the main to open faster than DEPLOYMENT_SPEED_WARNING, where a reading brings
    its own sinking speed (memo eq. 26 under it alone) into a drogue's (faster than DESCENT_GOAL, slow enough for
    the main to open: OPENING_NO_GO) and leaves it smaller than the main. ``sinking``: eq. 26 at sea level under
    what it lands under (main and drogue); ``thin``: as ``_size_slip``'s. None: no such reading."""
    drogue, u = rocket.drogue, written_unit(rocket)
    if drogue is None or u not in units.LENGTH:
        return None
    own = sinking * math.sqrt(recovery_cds(rocket) / device_cds(drogue))   # under the drogue alone, sea level
    if own * thin <= DEPLOYMENT_SPEED_WARNING:
        return None
    middle = math.sqrt(DESCENT_GOAL * OPENING_NO_GO)
    fits = [(abs(math.log(own / k / middle)), other, own * thin / k, k) for other in SLIP_UNITS[u]
            if (k := units.LENGTH[other] / units.LENGTH[u]) > 1 and DESCENT_GOAL <= own / k <= OPENING_NO_GO
            and device_cds(drogue) * k * k < device_cds(rocket.recovery)]
    if not fits:
        return None
    _, other, sink, k = min(fits)
    return (f"Under {_sized(drogue, u)} drogue it sinks at {own * thin:.1f} m/s (memo eq. 26): is its "
            f"{_measure(drogue)} in "
            f"{other}, not the file's {u}? As \"{_size_in(drogue, u)} {other}\" it would sink at {sink:.1f} m/s "
            f"to the main."), k


def _measure(device) -> str:
    """What sizes a recovery device: a parachute's diameter, a streamer's length and width."""
    return "diameter" if device.kind == "parachute" else "length and width"


def _size_in(device, u: str) -> str:
    """A recovery device's size (a parachute's diameter, a streamer's length) as the file writes it, in ``u``."""
    return f"{units.to(device.diameter if device.kind == 'parachute' else device.length, u):.4g}"


def _sized(device, u: str) -> str:
    """"a 0.45 mm", "an 8 mm": the article and the device's size as the file writes it."""
    size = _size_in(device, u)
    return f"{_article(size)} {size} {u}"


SWAPPED_ROLES = ("the drogue is larger than the main: are their sizes swapped? The drogue opens first and should be "
                 "the smaller (a main's canopy from apogee drifts far).")


def swapped_roles(rocket) -> str | None:
    """The question of a dual deploy whose drogue (the first to open, of a design file's [[recovery]] or an .ork's
    device at an event before the main's altitude: one rule for both) has more drag area than its main of the same
    kind, asked even where the two together land it within the limits (``_size_slip`` asks it of a landing too fast,
    beside its unit readings); None otherwise."""
    main, drogue = rocket.recovery, rocket.drogue
    if drogue is None or main is None or drogue.kind != main.kind or device_cds(drogue) <= device_cds(main):
        return None
    u = written_unit(rocket) if written_unit(rocket) in units.LENGTH else rocket.length_unit   # (an .ork's: none)
    return f"With {_sized(drogue, u)} drogue and {_sized(main, u)} main, {SWAPPED_ROLES}"


def _landing_words(rate: float, sink: float, under: str, memo: bool) -> str:
    """The words a slip's sentence opens with: the landing as the flight has it and, where they part, the sinking
    speed under the canopy alone (memo eq. 26, ``sink``): a canopy far too small leaves the body's drag to set
    the landing (85 m/s under 0.3 mm, not 3,043). The memo's flight descends at eq. 26 itself: past DESCENT_FAIL
    that is the canopy's sinking speed, not one the rocket is known to land at."""
    if memo and rate > DESCENT_FAIL:
        return f"It would sink at {landing_text(rate)} m/s under {under}"
    if abs(sink - rate) > 0.05 * rate:
        return (f"It lands at {landing_text(rate)} m/s under {under}, which alone would sink it at "
                f"{landing_text(sink)} m/s (memo eq. 26)")
    return f"It lands at {landing_text(rate)} m/s under {under}"


def _goal_parachute(a, rate: float) -> str:
    """``_parachute_for`` the analysis' rocket, at its burnout mass, in the air its flights flew in."""
    return _parachute_for(a.rocket, a.burnout.mass, a.extras.get("site"), rate)


def _parachute_for(rocket, burnout_mass: float, site: dict | None, rate: float) -> str:
    """The parachute diameter for the goal descent rate: memo eq. 26 solved for D (V ∝ 1/D at a fixed C_D);
    ``site``: the air the flight flew in (a streamer's parachute at its ground's density)."""
    from ..units import to
    rec, u = rocket.recovery, rocket.length_unit
    if rec.kind == "parachute" and rec.diameter > 0 and rocket.drogue is not None:
        # a dual deploy's main: the drogue stays open beside it (recovery_cds), and C_D·S goes as 1/V² (eq. 26)
        need = recovery_cds(rocket) * (rate / DESCENT_GOAL) ** 2 - device_cds(rocket.drogue)
        d = rec.diameter * math.sqrt(max(need, 0.0) / device_cds(rec))
    elif rec.kind == "parachute" and rec.diameter > 0 and rec.together:   # one canopy for all that open with it
        d = rate / DESCENT_GOAL * math.sqrt(4 * device_cds(rec) / (math.pi * rec.cd))   # at its C_D (eq. 26)
    elif rec.kind == "parachute" and rec.diameter > 0:
        d = rec.diameter * rate / DESCENT_GOAL
    else:   # a streamer: the parachute (nominal diameter, model.PARACHUTE_CD) of that weight at the goal rate
        rho = air_of(site).state(0.0).density   # at the ground of the site the flights flew at
        d = math.sqrt(8 * burnout_mass * G0 / (math.pi * rho * PARACHUTE_CD * DESCENT_GOAL**2))
    size = f"{to(d, u):.4g}"
    return f"{_article(size)} {size} {u} parachute"
