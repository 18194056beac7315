"""The stability envelope: the static margin against angle of attack, and the crosswind it tolerates.

The memo's point (NASA TM X-52396, fig. 9-17) is that stability must hold at every angle of attack the
rocket meets, not only at α = 0. From the CP against α (``aero/alpha.py``) and the CG of each flight state
(launch, rail exit, burnout) the margin is m(α) = (x_cp(α) − x_cg)/d. Two angles follow: ``alpha_limit``,
where m first falls below the required margin, and ``alpha_unstable``, where it first reaches 0.

A crosswind W meeting the rocket at rail exit, where it is slowest (speed V), gives it α = atan(W/V) as
it turns into the relative wind, so the largest crosswind that keeps the required margin is
``max_crosswind = V · tan(alpha_limit)`` (off a tilted rail V sin α / cos(α − β), ``Envelope.crosswind``), the CP
against α of the states that wind meets there (launch and rail exit: ``AT_RAIL_EXIT``) taken at the rail exit's
Mach (the analysis's own Mach, ``--mach``, only without a rail exit). The burnout state is not met there: at
burnout the rocket flies at its fastest, so a crosswind gives it a fraction of the α it gives at rail exit
(atan(W/V_burnout)), and its CG is the burnt motor's. Its margin against α
stands as the analysis's, at ``--mach`` (as its margin at α = 0, the burnout margin, is), and takes no part in the
crosswind, nor in ``alpha_limit``, once there is a rail exit. The usual limit for
launching is 20 mph, 8.9 m/s (NFPA 1122; the NAR model rocket safety code, its launcher rule).

All states are evaluated on one α grid in one pass (the CP does not depend on the CG), then each crossing
is refined on a fine grid inside its bracket, so the whole envelope costs a few array evaluations.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from .kept import cached
from .limits import SAFETY_CODE_WIND

WIND_LIMIT = SAFETY_CODE_WIND        # m/s: 20 mph, 8.94 m/s (NFPA 1122; NAR safety code)
AT_RAIL_EXIT = ("launch", "rail exit")   # the states a crosswind meets at the rail exit's speed and Mach
COARSE = np.radians(np.arange(0.0, 90.5, 1.0))   # the α grid, rad
FINE = 41                            # points of the refinement inside one coarse step (0.025°)


@dataclass(frozen=True)
class StateEnvelope:
    """One flight state's margin against α and its two critical angles (None: not reached by 90°)."""
    state: str                       # "launch" | "rail exit" | "burnout"
    cg: float                        # m from the nose tip
    margin: np.ndarray               # calibers on ``Envelope.alpha``
    alpha_limit: float | None        # rad: margin first below the required margin
    alpha_unstable: float | None     # rad: margin first at 0

    def to_dict(self) -> dict:
        return {"cg": self.cg, "alpha_limit_deg": _deg(self.alpha_limit),
                "alpha_unstable_deg": _deg(self.alpha_unstable)}


@dataclass(frozen=True, init=False)
class Envelope:
    alpha: np.ndarray                # rad, the grid of the margin curves
    required: float                  # calibers
    cgs: tuple[tuple[str, float], ...]   # (state, its CG, m from the nose tip), in order: ``states``'
    rail_speed: float | None = None  # m/s at rail exit (None: no motor, or it never leaves the rail)
    wind_limit: float = WIND_LIMIT   # m/s at ``wind_height``, where a wind is given (the safety code's 20 mph)
    # the wind profile's mean at the rail's top per m/s at ``wind_height`` (flight/wind.py): the crosswind met at
    # rail exit is the wind at the rail's top, the limit a wind given at 10 m (1: a uniform profile, or none given)
    rail_top_ratio: float = 1.0
    wind_height: float = 10.0        # m (flight/wind.py's REFERENCE_HEIGHT, the anemometer's)
    # the AlphaModel its states are on (at the rail exit's Mach once it has one: with_rail_exit), to add states later
    model: object = field(default=None, compare=False, repr=False)
    # with_rail_exit's on another model: the one the states a crosswind does not meet at rail exit (burnout) stay
    # on, analyze's at its Mach (None: ``model``)
    static_model: object = field(default=None, compare=False, repr=False)
    # the rail's tilt from the vertical (rad) and its lean along the day's wind (gust._lean: sin of its angle from the
    # vertical in the wind's plane, + downwind); None: no wind direction given, the wind's worst bearing is taken
    rail_tilt: float = 0.0
    rail_lean: float | None = None

    def __init__(self, alpha: np.ndarray, required: float, cgs: tuple, rail_speed: float | None = None,
                 wind_limit: float = WIND_LIMIT, model: object = None, static_model: object = None,
                 rail_top_ratio: float = 1.0, wind_height: float = 10.0, rail_tilt: float = 0.0,
                 rail_lean: float | None = None):
        # the fields set at once (a frozen dataclass's own __init__ sets them one by one: a sweep's every variant
        # makes two)
        self.__dict__.update(alpha=alpha, required=required, cgs=cgs, rail_speed=rail_speed, wind_limit=wind_limit,
                             model=model, static_model=static_model, rail_top_ratio=rail_top_ratio,
                             wind_height=wind_height, rail_tilt=rail_tilt, rail_lean=rail_lean)

    # (worked out when first asked: checks.assess replaces analyze's with one at the rail exit's Mach, never asked)
    @cached
    def states(self) -> tuple[StateEnvelope, ...]:
        if self.static_model is None:
            return _states(self.model, dict(self.cgs), self.required)
        found = {}
        for model, met in ((self.model, True), (self.static_model, False)):
            cgs = {name: cg for name, cg in self.cgs if (name in AT_RAIL_EXIT) == met}
            found.update(zip(cgs, _states(model, cgs, self.required)) if cgs else ())
        return tuple(found[name] for name, _ in self.cgs)

    @cached
    def _met(self) -> tuple[StateEnvelope, ...]:
        """The states the crosswind weighs: with a rail exit those it meets there (``AT_RAIL_EXIT``, on ``model``),
        worked out alone when the others are not yet (a sweep's row asks no other: the burnout state, on analyze's
        model, is then never worked out), else every state."""
        if self.rail_speed is None:
            return self.states
        if "states" in self.__dict__:
            return tuple(s for s in self.states if s.state in AT_RAIL_EXIT)
        cgs = {name: cg for name, cg in self.cgs if name in AT_RAIL_EXIT}
        return _states(self.model, cgs, self.required) if cgs else ()

    def _smallest(self, attr: str) -> tuple[float | None, str | None]:
        """The smallest ``attr`` over the states and its state's name: with a rail exit, over those a crosswind
        meets there (``AT_RAIL_EXIT``): its crosswind is the one at rail exit."""
        found = [(getattr(s, attr), i, s.state) for i, s in enumerate(self._met) if getattr(s, attr) is not None]
        return min(found)[::2] if found else (None, None)   # ties: the earlier state

    # (worked out once: the checks, the row and the JSON each ask them; a frozen envelope's states do not change)
    @cached
    def _limit(self) -> tuple[float | None, str | None]:
        return self._smallest("alpha_limit")

    @property
    def alpha_limit(self) -> float | None:
        """The smallest angle, over the states, at which the margin falls below the required one (rad)."""
        return self._limit[0]

    @cached
    def alpha_unstable(self) -> float | None:
        return self._smallest("alpha_unstable")[0]

    @property
    def governing(self) -> str | None:
        """The state whose margin falls below the required one first."""
        return self._limit[1]

    def crosswind(self, alpha: float | None) -> float | None:
        """The crosswind at rail exit that gives angle of attack ``alpha``: W = V·tan α off a plumb rail (inf when α
        is None), off a tilted one the smaller W of its lean (``rail_lean``; none given: the worst bearing)."""
        if self.rail_speed is None:
            return None
        if alpha is None or (alpha >= math.pi / 2 and not self.rail_tilt):
            return math.inf
        if not self.rail_tilt:
            return self.rail_speed * math.tan(alpha)
        # the air met is V r − W e (gust.gust_at): tan α = W cos β / (V − W sin β), β the rail's angle from the
        # vertical in the wind's plane (sin β its lean), so W = V sin α / cos(α − β); over the wind's bearings the
        # smallest is at β = min(α, tilt): downwind, or where the lean along the wind is α itself
        beta = math.asin(self.rail_lean) if self.rail_lean is not None else min(alpha, self.rail_tilt)
        c = math.cos(alpha - beta)
        return self.rail_speed * math.sin(alpha) / c if c > 1e-12 else math.inf

    @property
    def max_crosswind(self) -> float | None:
        return self.crosswind(self.alpha_limit)

    def at_wind_height(self, crosswind: float | None) -> float | None:
        """A ``crosswind`` at the rail's top as the wind given at ``wind_height`` that has it there: what the wind
        limit (given there) is compared with (a 7.0 m/s crosswind at a 1.2 m rail's top is 9.9 m/s at 10 m)."""
        if crosswind is None or not math.isfinite(crosswind):
            return crosswind
        return crosswind / self.rail_top_ratio if self.rail_top_ratio > 0 else math.inf

    @property
    def limit_at_rail_top(self) -> float:
        """The wind limit's mean at the rail's top, on the day's profile: the crosswind at rail exit it allows."""
        return self.wind_limit * self.rail_top_ratio

    def to_dict(self) -> dict:
        return {"mach": getattr(self.model, "mach", None),
                "alpha_limit_deg": _deg(self.alpha_limit), "alpha_unstable_deg": _deg(self.alpha_unstable),
                "max_crosswind": self.max_crosswind, "unstable_crosswind": self.crosswind(self.alpha_unstable),
                "required_margin_cal": self.required, "rail_speed": self.rail_speed, "wind_limit": self.wind_limit,
                "wind_height": self.wind_height, "wind_limit_at_rail_top": self.limit_at_rail_top,
                # the rail its crosswinds are met off (``crosswind``): its tilt, and its lean along the wind
                "rail_angle_deg": math.degrees(self.rail_tilt),
                "rail_lean_deg": None if self.rail_lean is None else math.degrees(math.asin(self.rail_lean)),
                "governing": _key(self.governing), "states": {_key(s.state): s.to_dict() for s in self.states}}


def _key(state: str | None) -> str | None:
    """A state's name as a JSON key and enumeration value: "rail exit" → "rail_exit"."""
    return None if state is None else state.replace(" ", "_")


def _deg(angle: float | None) -> float | None:
    return None if angle is None else math.degrees(angle)


def envelope(model, cgs: dict[str, float], required: float = 1.0, rail_speed: float | None = None,
             wind_limit: float = WIND_LIMIT) -> Envelope:
    """The envelope of ``model`` (an ``aero.alpha.AlphaModel``) for the CG of each state in ``cgs``."""
    return Envelope(alpha=COARSE, required=required, cgs=tuple(cgs.items()), rail_speed=rail_speed,
                    wind_limit=wind_limit, model=model)


def with_rail_exit(env: Envelope, cg: float, speed: float | None, wind_limit: float | None = None,
                   model=None, aloft: tuple | None = None, rail: tuple | None = None) -> Envelope:
    """``env`` with the rail-exit state (its CG) added after the launch and the crosswind taken at its speed
    (against ``wind_limit``, None: ``env``'s). ``model``: the CP against α at the rail exit's Mach
    (``aero.alpha.at_mach``), the launch state's then too: each of their angles is turned into a crosswind met at
    rail exit, at that Mach, not the analysis's (at --mach 0.9 freeform, leaving the rail at Mach 0.05, read
    unstable only from a 10.5 m/s crosswind, 9.0 at its own). None: ``env``'s own. The other states (burnout)
    stand on ``env``'s model (the CP against α does not depend on the CG). Its states are worked out when asked, as
    ``env``'s are (checks.assess never asks those of analyze's ``env`` it replaces). ``aloft``: (the day's Wind, or
    one given at 10 m without one; the rail's top, m): the limit, given at its height, is compared at the rail's
    top on its profile (None: ``env``'s). ``rail``: (its tilt, rad; its lean along the day's wind, None: not known),
    the crosswind taken across it (``Envelope.crosswind``; None: ``env``'s)."""
    others = [pair for pair in env.cgs if pair[0] != "rail exit"]
    cgs = (*(p for p in others if p[0] == "launch"), ("rail exit", cg), *(p for p in others if p[0] != "launch"))
    new = env.model if model is None else model
    # (made afresh, as ``replace`` makes it, without its overhead: no cached property of the old one comes along)
    ratio, height = (env.rail_top_ratio, env.wind_height) if aloft is None else profile_ratio(*aloft)
    return type(env)(alpha=env.alpha, required=env.required, cgs=cgs, rail_speed=speed,
                     wind_limit=env.wind_limit if wind_limit is None else wind_limit, model=new,
                     static_model=None if new is env.model else env.static_model or env.model,
                     rail_top_ratio=ratio, wind_height=height,
                     **dict(zip(("rail_tilt", "rail_lean"), rail or (env.rail_tilt, env.rail_lean))))


def rail_said(env: Envelope) -> str:
    """" off the 20° rail, the wind from behind its lean (no wind direction given: the worst)": the rail the
    crosswind is taken across, "" off a plumb one."""
    if not env.rail_tilt:
        return ""
    tilt = f" off the {math.degrees(env.rail_tilt):.0f}° rail"
    if env.rail_lean is None:
        return f"{tilt}, the wind from behind its lean (no wind direction given: the worst)"
    lean = math.degrees(math.asin(env.rail_lean))
    return f"{tilt}, leaning {abs(lean):.0f}° " + ("across the wind" if abs(lean) < 0.5 else
                                                    "downwind" if lean > 0 else "into the wind")


def profile_ratio(wind, top: float) -> tuple[float, float]:
    """(the mean at ``top`` m per m/s at the wind's reference height, that height) on ``wind``'s profile."""
    return _unit_mean(wind.profile, wind.reference_height, top), wind.reference_height


@lru_cache(maxsize=64, typed=True)   # every variant of a sweep asks it of the same wind and rail (a Wind is costly)
def _unit_mean(profile: str, reference_height: float, top: float) -> float:
    from .flight.wind import Wind
    return Wind(speed=1.0, profile=profile, reference_height=reference_height).mean_speed(top)


def state_key(name: str, cg: float, required: float) -> tuple:
    """A ``StateEnvelope``'s key in its model's ``kept``: a sweep chunk's are worked out together ahead
    (envelope_chunk.py), each as ``_states`` works it out."""
    return ("state", name, cg, required)


def _states(model, cgs: dict[str, float], required: float) -> tuple[StateEnvelope, ...]:
    """Each state's margin on COARSE and its two critical angles (as kept on the model, ``state_key``); the fine
    grids all their crossings look in are evaluated together first (one CP evaluation, ``_keep_fine``)."""
    kept = getattr(model, "kept", None)
    if kept is not None:
        found = tuple(kept.get(state_key(name, cg, required)) for name, cg in cgs.items())
        if None not in found:
            return found
    d = model.reference_diameter
    coarse = coarse_cp(model)
    margins = {name: (coarse - cg) / d for name, cg in cgs.items()}
    brackets = {name: (_bracket(m, required), _bracket(m, 0.0)) for name, m in margins.items()}
    _keep_fine(model, {i for pair in brackets.values() for i in pair})
    return tuple(StateEnvelope(name, float(cg), margins[name], _crossing(model, brackets[name][0], cg, d, required),
                               _crossing(model, brackets[name][1], cg, d, 0.0)) for name, cg in cgs.items())


def coarse_cp(model) -> np.ndarray:
    """The model's CP on COARSE, 0° to 90° (its last point π/2 exactly), kept on the model (``_cp_on``)."""
    return _cp_on(model, 0)


def cp_at_90(model) -> float:
    """The model's CP at 90°, COARSE's last point: of its coarse CP."""
    return float(coarse_cp(model)[-1])


def _cp_on(model, i: int) -> np.ndarray:
    """The model's CP on COARSE (``i`` 0) or on the fine grid between COARSE[i − 1] and COARSE[i]: every state's
    crossings look there, and the CP against α is the same for them all (it does not depend on the CG), so
    each grid's is worked out once and kept on the model (read-only; a model with no ``kept`` works it out)."""
    kept, key = getattr(model, "kept", {}), ("envelope", i)
    if key not in kept:
        cp = np.asarray(model.cp(_angles((i,))))
        cp.setflags(write=False)
        kept[key] = cp
    return kept[key]


def _keep_fine(model, brackets) -> None:
    """The CP on the fine grids of ``brackets`` (COARSE indices; None and 0 have none) not yet kept on the model,
    worked out in one evaluation over them all and kept as ``_cp_on`` keeps each (the CP at an α does not
    depend on the other angles evaluated with it)."""
    kept = getattr(model, "kept", None)
    todo = sorted(i for i in brackets if i and kept is not None and ("envelope", i) not in kept)
    if not todo:
        return
    cp = np.asarray(model.cp(_angles(tuple(todo))))
    cp.setflags(write=False)
    for k, i in enumerate(todo):
        kept[("envelope", i)] = cp[k * FINE:(k + 1) * FINE]


def _bracket(margin: np.ndarray, level: float) -> int | None:
    """The index on COARSE where ``margin`` first drops below ``level`` (NaN, no normal force, counts as below);
    None where it never does."""
    held = margin >= level
    i = int(held.argmin())   # the first False
    return None if held[i] else i


@lru_cache(maxsize=None)
def _grid(i: int) -> np.ndarray:
    """COARSE (``i`` 0), or the fine grid between COARSE[i − 1] and COARSE[i] (``_cp_on``'s); read-only, as each
    is asked for again by every state's crossings there."""
    if i == 0:
        return COARSE
    fine = np.linspace(COARSE[i - 1], COARSE[i], FINE)
    fine.setflags(write=False)
    return fine


@lru_cache(maxsize=1024)
def _angles(grids: tuple[int, ...]):
    """The ``aero.alpha.Angles`` of ``_grid``'s grids ``grids`` one after another: shared, as the envelopes of
    every model evaluate the same few again (what each model's body terms give on them is kept by value). It is
    array-like (its α), for a model that takes an array."""
    from .aero.alpha import Angles
    alpha = _grid(grids[0]) if len(grids) == 1 else np.concatenate([_grid(i) for i in grids])
    return Angles(alpha, shared=True)


def _crossing(model, i: int | None, cg: float, d: float, level: float) -> float | None:
    """The first α where the margin drops below ``level``, from ``i``, the COARSE index where it first does
    (``_bracket``): refined on a fine grid, interpolated."""
    if i is None:
        return None
    if i == 0:
        return 0.0
    fine = _grid(i)
    m = (_cp_on(model, i) - cg) / d
    j = _bracket(m, level)
    j = FINE - 1 if j is None else max(j, 1)
    a0, a1, m0, m1 = float(fine[j - 1]), float(fine[j]), float(m[j - 1]), float(m[j])
    if not (math.isfinite(m0) and math.isfinite(m1)) or m0 == m1:
        return float(a1)
    return float(a0 + (m0 - level) * (a1 - a0) / (m0 - m1))   # linear between the two fine points
