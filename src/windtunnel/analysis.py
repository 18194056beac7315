"""The complete static-stability analysis of a rocket: a pure function from ``Rocket`` to ``Analysis``."""
from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field, fields, replace

import numpy as np

from . import mass as mass_mod
from . import stability
from .aero import tube_fins
from .aero.alpha import kept_model
from .aero.barrowman import (Barrowman, barrowman, edge_lift, fin_lift_not_covered, front_face_cn_alpha, roll_factor,
                             single_fin_cn_alpha)
from .aero.lateral import LateralArea, lateral_area
from .aero.supersonic import MAX_MACH, SUBSONIC_END, SUPERSONIC_START
from .close_fins import stations
from .envelope import Envelope, cp_at_90, envelope
from .model import Rocket
from .plain import plain


@dataclass(frozen=True, init=False)
class Analysis:
    rocket: Rocket
    mach: float
    aero: Barrowman
    lateral: LateralArea
    launch: mass_mod.MassProperties
    burnout: mass_mod.MassProperties
    parts: tuple[mass_mod.Part, ...]
    launch_margin: stability.Margin
    burnout_margin: stability.Margin
    memo_rule_ok: bool
    verdict: str
    reason: str
    thresholds: stability.Thresholds
    warnings: tuple[str, ...] = ()
    extras: dict = field(default_factory=dict)   # results later analyses attach (high-α CP, rail exit, …)
    envelope: Envelope | None = None             # margin against α (None: an incomplete model)
    checks: tuple = ()                           # checks.Check rows, from checks.assess
    ready: str = ""                              # go | no-go | incomplete, from checks.assess
    cg_given: bool = False                       # the launch CG is a balance point the user gave (--cg)
    predicted_cg: float | None = None            # with it, the launch CG the design's parts give (None: no design's)

    def __init__(self, rocket: Rocket, mach: float, aero: Barrowman, lateral: LateralArea,
                 launch: mass_mod.MassProperties, burnout: mass_mod.MassProperties, parts: tuple,
                 launch_margin: stability.Margin, burnout_margin: stability.Margin, memo_rule_ok: bool, verdict: str,
                 reason: str, thresholds: stability.Thresholds, warnings: tuple = (), extras: dict | None = None,
                 envelope: Envelope | None = None, checks: tuple = (), ready: str = "", cg_given: bool = False,
                 predicted_cg: float | None = None):
        # the fields set at once (a frozen dataclass's own __init__ sets them one by one: a sweep's every variant
        # makes one)
        self.__dict__.update(rocket=rocket, mach=mach, aero=aero, lateral=lateral, launch=launch, burnout=burnout,
                             parts=parts, launch_margin=launch_margin, burnout_margin=burnout_margin,
                             memo_rule_ok=memo_rule_ok, verdict=verdict, reason=reason, thresholds=thresholds,
                             warnings=warnings, extras={} if extras is None else extras, envelope=envelope,
                             checks=checks, ready=ready, cg_given=cg_given, predicted_cg=predicted_cg)

    def __repr__(self) -> str:   # one line in a notebook, not every array (summaries.py)
        from .summaries import analysis
        return analysis(self)

    def component_pairs(self) -> list[tuple]:
        """(mass part or None, aerodynamic component or None) per part, paired by the model object they
        are of (never by name: two fin sets may share one), then the aerodynamic components with no mass."""
        aero = list(self.aero.components)
        pairs = []
        for p in self.parts:
            a = next((c for c in aero if p.source is not None and c.part is p.source), None)
            if a is not None:
                aero.remove(a)
            pairs.append((p, a))
        return pairs + [(None, a) for a in aero]

    def to_dict(self) -> dict:
        """The ``--json`` object (its keys: docs/json.md): SI values, positions in metres from the nose tip."""
        r = self.rocket
        components = []
        for p, a in self.component_pairs():
            if r.unrecognised and (p is None or p.mass <= 0):   # a "segment" along no one body's axis
                continue
            if p is None:
                components.append({"name": a.name, "kind": a.kind, "mass": 0.0, "cg": None,
                                   "cn_alpha": a.cn_alpha, "cp": a.cp})
            else:
                components.append({"name": p.name, "kind": p.kind, "mass": p.mass,
                                   "cg": p.cg if p.mass > 0 else None,   # no mass, no CG (the terminal's "—")
                                   "cn_alpha": a.cn_alpha if a else 0.0, "cp": a.cp if a else None})
            part = p.source if p is not None and p.source is not None else getattr(a, "part", None)
            if any(part is f for f in r.fins):           # the rocket's own fin sets, by identity
                components[-1].update(_fin_geometry(part))

        def state(props, m):
            return {"mass": props.mass, "cg": props.cg, "inertia": props.inertia,
                    "margin_cal": m.calibers, "margin_percent": m.percent}

        out = {
            "name": r.name, "source": r.source, "length": r.length, "reference_diameter": r.reference_diameter,
            "mach": self.mach, "cn_alpha": self.aero.cn_alpha, "cp": self.aero.cp,
            "lateral_area": {"centroid": self.lateral.centroid, "area": self.lateral.area,
                             "roll_angle_deg": math.degrees(self.lateral.roll_angle)},
            "launch": state(self.launch, self.launch_margin),
            "burnout": state(self.burnout, self.burnout_margin),
            "memo_rule_ok": self.memo_rule_ok, "verdict": self.verdict, "reason": self.reason,
            "incomplete": list(r.incomplete),
            "margin_bands": margin_bands(self.thresholds),
            "motor": _motor_dict(r), "motor_configuration": configuration_dict(r), "components": components,
            "warnings": list(self.warnings),
        }
        if getattr(r.mesh, "info", None):
            out["mesh"] = dict(r.mesh.info)   # triangles, watertight, units_assumed, axis, volume, …
        out.update(_extras_dict(self.extras))
        out["envelope"] = self.envelope.to_dict() if self.envelope is not None else None
        if self.ready:
            from .ready_line import headline
            out["ready"] = self.ready
            out["ready_reason"] = headline(self)   # why, as analyze's ready line says it: no motor, a failure
            out["checks"] = [c.to_dict() for c in self.checks]
        if unassessed_keys(r):   # no margin, CG (or CP) of what the model cannot assess, for a program reading it
            out["not_assessed"] = null_keys(out, unassessed_keys(r), KEEP + measured_keys(r))
        if r.unrecognised:   # along no one body's axis there is no CP or caliber, as the terminal shows none
            out.update({key: None for key in UNRECOGNISED_NULL if key in out})
        return plain(out)


_FIELDS = frozenset(f.name for f in fields(Analysis))


def changed(analysis: Analysis, **changes) -> Analysis:
    """``dataclasses.replace(analysis, **changes)`` without ``__init__`` run again over every field (an assessment
    copies its analysis a few times, each variant of a sweep as often): an ``Analysis`` has no ``__post_init__``
    and no field left out of ``__init__``, so its fields copied with ``changes`` are the same new Analysis."""
    if type(analysis) is not Analysis:   # a subclass's or a stand-in's own ways: replace's
        return replace(analysis, **changes)
    unknown = changes.keys() - _FIELDS
    if unknown:
        raise TypeError(f"Analysis has no field {', '.join(sorted(unknown))}")
    new = object.__new__(Analysis)   # its fields alone: nothing worked out from the old ones comes along
    old = analysis.__dict__
    new.__dict__.update(old if len(old) == len(_FIELDS) else {name: old[name] for name in _FIELDS}, **changes)
    return new


# What a mesh of no one body (two side by side, a cube) cannot have: its own volume, mass and CG stay.
UNRECOGNISED_NULL = ("cn_alpha", "cp", "cp_high_alpha", "reference_diameter", "memo_rule_ok")


# What an incomplete model has no number for, as the rocket's (``unassessed_keys``): its margins; the rocket's mass
# and CG only when they are known, so when its mass is missing (a motor not found, an airframe of no mass) or it is
# not of the whole rocket (a fin can alone, with or without a motor), its mass, CG and inertia (but a launch CG
# measured with --cg, ``measured_keys``); when its build is assumed (a bare mesh as solid PLA), its CG and the
# pitch inertia about it (where the mass sits is what is not known); when its
# aerodynamics is not all there (a nose cone alone, a component not modelled), its CP, CNα, centre of lateral area
# and memo rule. What it holds stays: each part's own numbers (``components``), a mesh of no one body's own mass and
# CG (shown as the mesh's, ``UNRECOGNISED_NULL``). OpenRocket's own stored numbers (``openrocket.openrocket``) stay
# too; ours beside them (``openrocket.ours``) do not.
MARGIN_KEYS = ("margin_cal", "margin_percent", "margin_with_body_lift_cal", "margin_at_alpha_cal")
MASS_KEYS = ("mass", "cg", "inertia")
AERO_KEYS = ("cp", "cn_alpha", "cn", "centroid", "cp_high_alpha", "memo_rule_ok")
KEEP = ("components", "checks", "motor", "mesh", "margin_bands", "openrocket.openrocket", "site")
NOT_ASSESSED = "not assessed"   # what every view shows in such a number's place


def unassessed_keys(rocket) -> tuple[str, ...]:
    """The keys (above) whose numbers an incomplete ``rocket`` cannot give as the rocket's: the JSON sets them to
    null (``not_assessed``), a study's table leaves their columns empty, as the terminal shows none."""
    if not rocket.incomplete:   # an assumed build whose launch CG is measured (--cg): no mass, nor what rests on it
        return MARGIN_KEYS + MASS_KEYS if rocket.mass_assumed else ()
    whole = rocket.cp_assessed or rocket.unrecognised   # not a part alone, nor a part missing
    mass = MASS_KEYS if rocket.mass_only or not whole else _assumed_keys(rocket.assumed_cg)
    return MARGIN_KEYS + mass + (() if rocket.cp_assessed else AERO_KEYS)


def _assumed_keys(assumed) -> tuple[str, ...]:
    """What an assumed build leaves unknown: the CG and the pitch inertia about it, and the mass too unless it
    was weighed (--mass: every reading then has that mass; bare, solid PLA and a thin shell weigh apart)."""
    if assumed is None:
        return ()
    # weighed: every reading carries the mass given (one reading too: an open mesh spread as a thin shell)
    weighed = all(item.origin == "weighed" for _, item in assumed.readings)
    return ("cg", "inertia") if weighed else MASS_KEYS


def measured_keys(rocket) -> tuple[str, ...]:
    """The dotted paths among ``unassessed_keys`` that ``rocket`` still has a number for: the launch CG measured
    with --cg, of the rocket as it flies with its motor (the CG the margin needs), even when its mass is missing;
    and with it the launch margin, of a rocket otherwise whole (an assumed build: its burnout CG rests on the
    mass, which is not known)."""
    if not rocket.cg_measured:
        return ()
    whole = () if rocket.incomplete else tuple(f"launch.{k}" for k in MARGIN_KEYS) + ("envelope.states.launch.cg",)
    return ("launch.cg",) + whole


def assessed(rocket, path: str) -> bool:
    """Whether ``rocket`` has a number for the dotted ``path`` (``launch.cg``, ``burnout.mass``) as the rocket's,
    as analyze --json has one there (not null): the one rule of ``unassessed_keys`` and ``measured_keys``."""
    if not rocket.incomplete and not rocket.mass_assumed:   # (``unassessed_keys``: none; asked a few times a variant)
        return True
    return path.rsplit(".", 1)[-1] not in unassessed_keys(rocket) or path in measured_keys(rocket)


def cg_assumed(rocket, part) -> bool:
    """Whether ``part``'s CG is only that of the build assumed (``Rocket.assumed_cg``: a bare mesh read as solid, or
    one weighed with --mass and not balanced, spread as a uniform solid): the verdict says the CG is not known, so the
    parts tables show none for it either (a "222.7 mm" there read as a result)."""
    held = rocket.assumed_cg
    return held is not None and part is not None and part.source is held.item


def without_unassessed(row: dict, rocket, missing=None) -> dict:
    """``row`` of flat names (``launch_cg``, ``cp``, ``burnout_margin_cal``) with ``missing`` where an incomplete
    ``rocket`` has no number (``unassessed_keys``), as analyze --json has null: a configuration's row, a study's."""
    keys = unassessed_keys(rocket)
    if not keys:   # a complete rocket has a number everywhere (a new dict, as the one below)
        return dict(row)
    kept = {path.replace(".", "_") for path in measured_keys(rocket)}
    return {k: missing if k not in kept and any(k == key or k.endswith("_" + key) for key in keys) else v
            for k, v in row.items()}


def no_margins(doc) -> None:
    """Every ``margin_cal`` and ``margin_percent`` in the document (nested) set to None, in place."""
    null_keys(doc, MARGIN_KEYS)


def null_keys(doc, keys, keep=()) -> list[str]:
    """Every number under one of ``keys`` in ``doc`` (nested; not inside a dotted path in ``keep``) set to None,
    in place; the dotted paths of those set, sorted (a list's items as ``[]``)."""
    done: set[str] = set()

    def walk(node, path: str) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                here = f"{path}.{key}" if path else key
                if here in keep:
                    continue
                if key in keys and value is not None and not isinstance(value, (dict, list)):
                    node[key] = None
                    done.add(here)
                else:
                    walk(value, here)
        elif isinstance(node, list):
            for item in node:
                walk(item, f"{path}[]")

    walk(doc, "")
    return sorted(done)


def margin_bands(t: stability.Thresholds) -> dict:
    """The verdict's bands in calibers: unstable below the first, marginal below the second, overstable above
    the third (stability.verdict)."""
    return {"unstable_below_cal": t.unstable, "marginal_below_cal": t.stable, "overstable_above_cal": t.overstable}


# Extras that are human text (the terminal's lines) stay out of the data; the flight points are named as in
# ``fly`` (``at_max_mach``: the margin there; ``max_mach`` is the peak Mach number itself).
# the terminal's lines; a flight object; the configuration the verdict is of (checks.with_configurations: the
# reason and ``configurations`` say it); why an unstable one's margin in flight is not assessed (its reason and the
# coverage check say it: flight/max_mach.py); the flight's top speed where that margin is not assessed (fin_flutter's)
_NOT_IN_JSON = ("summary_lines", "openrocket_lines", "launch_notes", "staged_flight", "governing",
                "not_assessed_in_flight", "fastest_unassessed")
_EXTRA_KEYS = {"max_mach": "at_max_mach", "max_q": "at_max_q"}


def _extras_dict(extras: dict) -> dict:
    return {_EXTRA_KEYS.get(k, k): v for k, v in extras.items() if k not in _NOT_IN_JSON}


def _fin_geometry(f) -> dict:
    """A fin set's planform numbers (m, degrees): root and tip chord, span, the sweep length (how far aft of
    the root's leading edge the tip's leading edge is)."""
    p = f.points
    tip = p[p[:, 1] >= 0.995 * f.span]          # corners within 0.5 % of the span (a measured planform)
    return {"count": f.count, "root_chord": f.root_chord, "tip_chord": float(tip[:, 0].max() - tip[:, 0].min()),
            "span": f.span, "sweep_length": float(tip[:, 0].min()), "thickness": f.thickness,
            "cant_deg": math.degrees(f.cant)}


def configuration_dict(r: Rocket) -> dict | None:
    """The .ork motor configuration flown, for --json (MotorConfiguration.to_dict): given for a file of one too,
    so a program reads every file alike; None for other inputs."""
    return None if r.motor_configuration is None else r.motor_configuration.to_dict()


def _motor_dict(r: Rocket) -> dict | None:
    if r.motor is None:
        return None
    m = r.motor.motor
    return {"designation": m.designation, "manufacturer": m.manufacturer, "total_impulse": m.total_impulse,
            "burn_time": m.burn_time, "class": m.certified_class, "delay": r.motor.delay, "position": r.motor.x_aft}


def _parts_cg(given: Rocket, computed: float) -> float | None:
    """The launch CG the parts give, beside one measured (--cg), from ``given`` (the rocket before ``analyze``
    settled its CG) and ``computed`` (its parts' launch CG): None where there is no such prediction (a mass missing
    or only assumed, a mesh's own CG not known: ``Rocket.parts_cg_known``). A mesh already placed to balance at the
    measured CG (``construction.balanced_at``) keeps the one its stated build gave."""
    if given.mesh is not None and given.cg_measured:
        return given.mesh.parts_cg
    return computed if given.parts_cg_known and math.isfinite(computed) else None



def cant_said(rocket) -> list[str]:
    """Each canted fin set's note (the rocket's and its pods'): analyze's and fly's alike."""
    return [f"{f.name}: a cant of {math.degrees(f.cant):g}° is recorded but not modelled (it spins the rocket; it "
            "does not move the CP)" for f in [*rocket.fins, *(f for pod in rocket.pods for f in pod.fins)] if f.cant]

def analyze(rocket: Rocket, mach: float = 0.3, cg: float | None = None,
            thresholds: stability.Thresholds = stability.Thresholds(), alpha: float | None = None,
            margins_only: bool = False, high_alpha: bool = True) -> Analysis:
    """CG, Barrowman CP, centre of lateral area, margins at launch and burnout, and the verdict.

    ``cg`` (m from the nose tip) replaces the computed launch CG with a measured balance point; the
    burnout CG then moves by the computed shift. ``alpha`` (degrees) adds the CP and CN there to the
    extras (``cp_at_alpha``); the CP at 90° (``cp_high_alpha``) is always added. ``cp`` stays Barrowman's.
    ``margins_only``: no CP against α (no ``cp_high_alpha``, no envelope, ``alpha`` not read): an analysis only its
    margins and verdict are read of (a staged design's upper configuration in a study's row,
    ``studies.assess.with_upper_stages``); the rest is as ever (neither of them raises, nor sets the verdict).
    ``high_alpha``: the CP at 90° too (``cp_high_alpha``: the report and the JSON show it; a sweep's row, which
    reads none, makes none).

        >>> import windtunnel
        >>> result = windtunnel.analyze(windtunnel.load("examples/alpha.toml"), mach=0.3)
        >>> print(result.verdict, round(result.launch_margin.calibers, 2))   # the margins' verdict; calibers
        stable 1.63
    """
    warnings = list(rocket.warnings)
    if not 0 <= mach <= MAX_MACH:
        raise ValueError(f"Mach {mach:g} is outside 0–{MAX_MACH:g}, the range the aerodynamics covers")
    if SUBSONIC_END < mach < SUPERSONIC_START:
        warnings.append(f"Mach {mach:g} is transonic: the fin lift slope is interpolated between the subsonic "
                        f"(M ≤ {SUBSONIC_END}) and supersonic (M ≥ {SUPERSONIC_START}) theories, the least "
                        "certain part of the method")
    if (uncovered := fin_lift_not_covered(rocket, mach)) is not None:   # (the margins in flight are not assessed)
        warnings.append(f"{uncovered}: the CNα shown is an upper bound, and no margin in flight is taken at such a "
                        "Mach")
    for fins, ratio, sweep in edge_lift(rocket, mach)[:1]:   # (the margins in flight: checks._edge_bounded)
        warnings.append(f"'{fins.name}': at Mach {mach:g} their leading edge (swept {sweep:.0f}°) is subsonic: the "
                        f"CNα shown is strip theory's, {(1 / ratio - 1) * 100:.0f} % above linear theory's for a "
                        "delta of that sweep (Stewart 1946)")
    if rocket.tube_fins and mach > SUBSONIC_END:
        warnings.append(f"tube fins: their ring-wing lift slope is the subsonic one at Mach {mach:g} too (no "
                        "transonic or supersonic method for them here), and no margin in flight is taken at such a "
                        "Mach")
    given = rocket
    if cg is not None:   # a measured balance point: an assumed mass distribution no longer decides the margin
        rocket = rocket.with_measured_cg()
    aero = barrowman(rocket, mach)
    lateral = lateral_area(rocket)
    launch, burnout, parts = mass_mod.launch_and_burnout(rocket)
    no_mass = mass_mod.unweighed(rocket, parts)   # a Rocket built with an airframe of no mass: no CG
    if no_mass:
        rocket = replace(rocket, incomplete=rocket.incomplete + (no_mass,), mass_only=rocket.mass_only + (no_mass,))
    motor = mass_mod.motor_part(rocket, None)
    parts = parts + ([motor] if motor else [])
    predicted_cg = None
    if cg is not None:
        predicted_cg = None if no_mass else _parts_cg(given, launch.cg)   # (no mass: no CG)
        burnout = mass_mod.MassProperties(burnout.mass, mass_mod.measured_cg(cg, launch, burnout.mass, burnout.cg),
                                          burnout.inertia)
        launch = mass_mod.MassProperties(launch.mass, cg, launch.inertia)
        warnings.append("launch CG is the measured value given with --cg; " + (
            "the burnout CG is not known (the mass is missing)" if rocket.mass_only
            else "the burnout CG is not known (the mass is only assumed)" if rocket.mass_assumed
            # (no motor: none burns, and none is known to have been in when it was balanced)
            else "no motor in the design, so it is the CG ready to fly only if the rocket was balanced with its motor "
                 "in" if rocket.motor is None and not rocket.motors_missing and not rocket.unlit
            else "the burnout CG follows from it, the motor burning where its mount holds it"))
    if rocket.motor is None and not rocket.motors_missing and not rocket.unlit:   # (a motor not flown: its reason
        # in incomplete says so; none lit on the pad: the motor check says so)
        warnings.append(f"no motor in the design (add one: {rocket.motor_advice}): the launch and burnout "
                        "states are the same")
    every_fin = list(rocket.fins) + [f for pod in rocket.pods for f in pod.fins]
    warnings += cant_said(rocket)
    # a set split by size (a mesh's fins drawn in two sizes) restores as the whole set does
    few = [f for f in every_fin if (f.of_set or f.count) < 3]
    shared = _shared_stations(rocket.fins, few)    # sets at one station lift together: a 2 + 2 cross as 4 fins
    crossed = [g for p in rocket.pods for g in _shared_stations(p.fins, few) if not _turns(g, rocket, aero.mach)]
    alone = {id(f) for f in few} - {id(f) for g in shared + crossed for f in g}
    warnings += _few_fins([f for f in few if id(f) in alone], aero.roll)
    warnings += [w for g in shared for w in _station_fins(g, rocket, aero)]
    warnings += _uneven_fins([f for f in rocket.fins if f.count >= 3 and f.lift_depends_on_roll
                              and not any(f is h for g in shared for h in g)], aero.roll)
    warnings += _tube_fin_warnings(rocket)
    d, length = rocket.reference_diameter, rocket.overall_length
    launch_margin = stability.margin(aero.cp, launch.cg, d, length)
    burnout_margin = stability.margin(aero.cp, burnout.cg, d, length)
    warnings += _blunt_front(rocket, aero, launch.cg)
    # the states whose CG is known: not the burnout of an assumed build measured at launch (--cg), whose CG there
    # rests on the unknown mass (checks.burnout_unknown says which way it moves)
    known = rocket.incomplete or assessed(rocket, "burnout.cg")   # (an incomplete model's verdict: its reasons)
    states = (launch, burnout) if known else (launch,)
    at = stability.with_cp_at(mach)   # (the checks' margins are at GO_MACH: each number says its Mach)
    governing, when = min([(launch_margin.calibers, stability.launch_state(rocket) + at)] +
                          ([(burnout_margin.calibers, "at burnout" + at)] if known else []), key=lambda pair: pair[0])
    word, reason = stability.verdict(governing, thresholds, when)
    if rocket.incomplete:   # a confident margin verdict for what the model cannot assess would be wrong
        word, reason = "incomplete", "Cannot assess the stability: " + "; ".join(rocket.incomplete) + "."
    memo_ok = all(stability.memo_rule(p.cg, lateral.centroid, d) for p in states)
    extras, model = _alpha_extras(rocket, mach, aero, lateral, alpha, high_alpha) if not margins_only else ({}, None)
    env = None
    if not rocket.incomplete and not margins_only:   # the margin against α, at launch and burnout (checks.assess
        # adds rail exit)
        cgs = {"launch": launch.cg} if rocket.motor is None or not known else \
            {"launch": launch.cg, "burnout": burnout.cg}
        env = envelope(model, cgs, thresholds.stable)
    return Analysis(rocket=rocket, mach=mach, aero=aero, lateral=lateral, launch=launch, burnout=burnout,
                    parts=tuple(parts), launch_margin=launch_margin, burnout_margin=burnout_margin,
                    memo_rule_ok=memo_ok, verdict=word, reason=reason, thresholds=thresholds,
                    warnings=tuple(warnings), extras=extras, envelope=env, cg_given=cg is not None,
                    predicted_cg=predicted_cg)


def _few_fins(sets, roll: float) -> list[str]:
    """One warning for every fin set of fewer than three fins (a design of many single-fin sets, as OpenRocket
    files of scale models have, would repeat it for each): none gives a restoring force in its own plane."""
    if not sets:
        return []
    governs = f"the roll angle that puts the CP furthest forward governs ({math.degrees(roll):.0f}°)"
    if len(sets) == 1:
        f = sets[0]
        fins = "1 fin gives" if f.count == 1 else f"{f.count} fins give"
        who = fins if f.name.startswith(f"{f.count} fin") else f"{f.name}: {fins}"   # a mesh's "1 fin" names its count
        return [f"{who} no restoring force in {'its' if f.count == 1 else 'their'} own plane; {governs}"]
    names = Counter(f.name for f in sets)
    listed = ", ".join(f"{name} ×{n}" if n > 1 else name for name, n in names.items())
    return [f"{len(sets)} fin sets of fewer than three fins ({listed}): none gives a restoring force in its own "
            f"plane; {governs}"]


def _shared_stations(fins, few) -> list[list]:
    """The stations of ``fins`` (a body's) holding more than one set, one of them of fewer than three fins, and
    three fins or more in all (fewer restore in no plane together either: ``_few_fins`` says so)."""
    if not few:   # (no set of fewer than three: none to group; a sweep's every variant asks)
        return []
    return [g for g in stations(fins) if len(g) > 1 and any(f is h for f in few for h in g)
            and sum(f.count for f in g) >= 3]


def _turns(group, rocket: Rocket, mach: float) -> bool:
    """Whether the sets at one station lift differently at some roll, as the roll search lifts them together: each
    fin's CNα × sin²(ψ_i + θ) summed, N/2 − ½ Re(e^{2iθ} Σ e^{2iψ_i}) a fin (aero/barrowman.py least_lift_roll), the
    same at every roll where the CNα-weighted Σ e^{2iψ_i} is 0 (two 2-fin sets crossed: a 4-fin cross)."""
    weights = [single_fin_cn_alpha(f, rocket.reference_area, mach) for f in group]
    turning = sum(w * np.sum(np.exp(2j * f.fin_angles())) for w, f in zip(weights, group))
    return abs(turning) > 1e-9 * sum(w * f.count for w, f in zip(weights, group))


def _station_fins(group, rocket: Rocket, aero: Barrowman) -> list[str]:
    """The sets at one station judged together (``_turns``): nothing to say where no roll changes their lift; else
    their lift at the governing roll, as uneven fins'."""
    if not _turns(group, rocket, aero.mach):
        return []
    n = sum(f.count for f in group)
    names = Counter(f.name for f in group)
    listed = ", ".join(f"{name} ×{k}" if k > 1 else name for name, k in names.items())
    return [f"{len(group)} fin sets at one station ({listed}), {n} fins together, not evenly spaced in roll, so "
            f"their lift changes with it (each fin's × sin² of its angle from the pitch plane, summed): the roll angle "
            f"that puts the CP furthest forward governs ({math.degrees(aero.roll):.0f}°), where they lift as "
            f"{sum(roll_factor(f, aero.roll) for f in group):.2f} fins, not the {n / 2:g} of {n} evenly spaced"]


def _uneven_fins(sets, roll: float) -> list[str]:
    """A warning for each set of three or more fins not evenly spaced in roll: its lift at the governing roll, from
    each fin's at its own angle (Σ sin²φ_i, aero/barrowman.py roll_factor), against the N/2 of evenly spaced ones
    (Barrowman 1967), which at some rolls it does not reach."""
    return [f"{f.name}: not evenly spaced in roll, so their lift changes with it (each fin's × sin² of its angle "
            f"from the pitch plane, summed): the roll angle that puts the CP furthest forward governs "
            f"({math.degrees(roll):.0f}°), where they lift as {roll_factor(f, roll):.2f} fins, not the "
            f"{f.count / 2:g} of {f.count} evenly spaced" for f in sets]


def _blunt_front(rocket: Rocket, aero: Barrowman, cg: float) -> list[str]:
    """The flat face at the rocket's front that the CP counts (aero/barrowman.py body_components), with its diameter,
    how far forward it puts the CP and the launch margin without it (OpenRocket's): a number that differs from
    OpenRocket's said, not hidden."""
    face = front_face_cn_alpha(rocket)
    if face <= 0 or not aero.cn_alpha > face:
        return []
    first = rocket.body[0]
    without = (aero.cn_alpha * aero.cp - face * first.x0) / (aero.cn_alpha - face)
    if rocket.incomplete or cg is None or not math.isfinite(cg):
        margin = ""
    else:
        margin = f"; without it the launch margin would read {(without - cg) / rocket.reference_diameter:.2f} cal"
    return [f"'{first.name}' starts with a flat face {2000 * first.r_fore:.1f} mm across (a blunt front, not a point): "
            f"its normal force, 2·A_face/A_ref = {face:.2f} at the front (Barrowman 1967's area jump), is counted, "
            f"{1000 * (without - aero.cp):.1f} mm of CP forward{margin}. OpenRocket leaves it out, so an .ork's "
            "--compare differs by that"]


def _tube_fin_warnings(rocket: Rocket) -> list[str]:
    out = []
    for t in rocket.tube_fins:
        gap = tube_fins.separation(t)
        if t.count == 1:
            out.append(f"{t.name}: a single tube fin; its lift is a ring wing's alone (OpenRocket warns alike)")
        elif abs(gap) > 1e-4 * t.outer_radius:
            word = "apart" if gap > 0 else "overlapping"
            out.append(f"{t.name}: the tubes are {1000 * abs(gap):.1f} mm {word}; their lift is summed tube by tube, "
                       "without the interference of tubes that do not touch (OpenRocket TubeFinSetCalc alike)")
    return out


def _alpha_extras(rocket: Rocket, mach: float, aero: Barrowman, lateral: LateralArea, alpha: float | None,
                  high_alpha: bool = True):
    """(extras, the α model): the high-α CP (at 90°, m from the tip; ``high_alpha``) and, when asked, CP and CN at
    ``alpha`` degrees (aero/alpha.py)."""
    if alpha is not None and not 0 <= alpha <= 90:
        raise ValueError(f"angle of attack {alpha}° is outside 0–90°")
    model = kept_model(rocket, mach, aero, lateral)
    out = {"cp_high_alpha": cp_at_90(model)} if high_alpha else {}   # at 90°: the envelope's grid ends there
    if alpha is not None:
        cn, cp = model.cn_and_cp(np.array([math.radians(alpha)]))
        out["cp_at_alpha"] = {"alpha_deg": float(alpha), "cp": float(cp[0]), "cn": float(cn[0])}
    return out, model
