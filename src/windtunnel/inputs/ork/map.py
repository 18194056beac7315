"""OpenRocket's component tree (the ``<rocket>`` element) → the one ``Rocket`` model: the tree walk.

OpenRocket stores SI units and angles in degrees. Body components (nose cones, tubes, transitions) stack
aft inside each stage; every other component is placed relative to its parent by ``axialoffset``
(top | middle | bottom | absolute | after). Parts with no aerodynamic shape in the model (inner tubes,
rings, bulkheads, couplers, engine blocks, shoulders, recovery gear, motors of later-igniting stages,
the inner parts of pods) become ``MassItem``s with the mass, CG and pitch inertia OpenRocket's own component
formulas give (OpenRocket 24.12 ``core/rocketcomponent``). What cannot be mapped is named in
``Rocket.warnings``.

The ``Mapper`` holds one mapping's state (the file, the flight configuration, the parts so far, the
warnings) and walks the tree; each kind of component is mapped by plain functions that take the mapper:
ork_read (values, placement), ork_body (segments, shapes, shoulders), ork_fins, ork_parts (inner parts),
ork_recovery, ork_motor and ork_overrides (mass/CG overrides).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ... import fin_overlap, limits, mass as mass_mod, pod_place, tube_pod_overlap
from ...errors import InputError
from ...flight.ejection import by_charge
from ...model import AIRFRAME_CG_MISSING, DragOverride, MassItem, Pod, Rocket, open_front
from ...stacking import unlit_motor
from . import body as ork_body, container as ork_container, fins as ork_fins, motor as ork_motor
from . import motor_like, overrides as ork_overrides, parts as ork_parts, recovery as ork_recovery
from .body import BODY_TAGS
from .elements import keep_the_last, name_unread
from .fins import FIN_TAGS
from .overrides import POD_TAGS
from .read import DENSITY_UNITS, Frame, Reader, kids, name_of
from .staging import launch_waits, stage_events, stage_events_of, unlit_on_pad, unsaid_separations

# Components placed inside a parent, mapped by fn(mapper, el, frame, stage_index, sibling inner tubes).
HANDLERS = {
    "innertube": ork_parts.inner_tube, "tubecoupler": ork_parts.coupler, "centeringring": ork_parts.ring,
    "bulkhead": ork_parts.ring, "engineblock": ork_parts.ring, "launchlug": ork_parts.launch_lug,
    "railbutton": ork_parts.rail_button, "tubefinset": ork_parts.tube_fins,
    "masscomponent": ork_recovery.mass_component, "shockcord": ork_recovery.shock_cord,
    "parachute": ork_recovery.recovery_device, "streamer": ork_recovery.recovery_device,
}

# The inner parts that hold others (OpenRocket InnerTube, TubeCoupler: isCompatible(InternalComponent))
HOLDERS = ("innertube", "tubecoupler")


@dataclass
class _Lists:
    segments: list = field(default_factory=list)
    fins: list = field(default_factory=list)
    lugs: list = field(default_factory=list)
    masses: list = field(default_factory=list)
    motors: list = field(default_factory=list)       # (stage index, MotorMount, mount name)
    recovery: list = field(default_factory=list)     # (stage index, Recovery, name)
    unopened: list = field(default_factory=list)     # (stage index, name) of a device that never opens
    tube_fins: list = field(default_factory=list)
    pods: list = field(default_factory=list)
    upper_motors: int = 0                            # of stages above the burning one (ork/motor.choose_motor)
    unlit_motors: tuple = ()                         # every motor carried as a fixed mass (ork/motor.choose_motor)
    beside_motors: tuple = ()                        # those lit in the burning stage beside the one flown (likewise)
    pod_motors: list = field(default_factory=list)   # MotorMount: a pod set's motors, every pod's together (_pod)
    rings: list = field(default_factory=list)        # (x0, x1, hole radius) of each centering ring (parts.ring)

    def mark(self) -> tuple[int, int, int, int, int, int]:
        return (len(self.segments), len(self.fins), len(self.lugs), len(self.masses), len(self.tube_fins),
                len(self.pods))


def _inner_surface(seg):
    """r(x) of a body segment's inner surface, max(r(x) − t, 0) (OpenRocket Transition.getInnerRadius; a tube's is
    its constant bore); None for a solid or wall-less one (its inside is 0, as read before)."""
    t = seg.structure.thickness
    if not t:
        return None
    return lambda x: np.maximum(seg.radius(x) - t, 0.0)


# The share of the lift-off mass that stock-named materials read far off their stock densities may move and still
# be read as given (warned): 5 %, a small part's mass (a 56 g rocket's 2.8 g, its launch lug and rings together);
# more is a mass (and CG) not known (Mapper._off_stock).
OFF_STOCK_SHARE = 0.05


def off_stock_sentence(part: str, material: str, kind: str, density: float, stock: float, slip: str) -> str:
    """One off-stock material, said: the part, the material, its density as given and OpenRocket's stock one."""
    unit = DENSITY_UNITS[kind]
    ratio = max(density / stock, stock / density)
    ratio = f"{ratio:,.0f}" if ratio >= 100 else f"{ratio:.3g}"
    times = f"{ratio}×" if density > stock else f"1/{ratio} of"
    return (f"{part}: its {kind} material '{material}' is {density:g} {unit} in the file, {times} OpenRocket's stock "
            f"{stock:g} {unit}" + (f" (as if {slip})" if slip else ""))


# MassItem.origin from the least sure up: a sum of parts of several origins is said by the least sure of them
ORIGIN_TRUST = ("assumed", "computed", "weighed", "given", "motor")


class Mapper(Reader):
    def __init__(self, file: str, root, config: str | None = None, motors: dict | None = None):
        super().__init__(file)
        self.wanted_config = config          # --config: a configuration's number or name (None: the default)
        self.motor_overrides = motors or {}  # stage number (from 1) → (Motor, delay) given on the command line
        self.root = root
        self.incomplete: list[str] = []     # why no margin verdict can be given (Rocket.incomplete)
        self.motors_missing: list[str] = []   # Rocket.motors_missing
        self.mass_only: list[str] = []      # the reasons of ``incomplete`` about the mass alone (Rocket.mass_only)
        self.out = _Lists()
        self.config: str | None = None      # the flight configuration whose motors are used (its id)
        self.chosen = None                  # and which it is of the file's, and why (Rocket.motor_configuration)
        self.partial: Rocket | None = None  # the body alone, for radii at a station
        self.drag_overrides: list = []      # (element, name, C_D) per typed-in drag coefficient (ork_overrides.drag)
        self.pod_copies = 1                 # a pod set's sub-mapper: its pods, each with the parts mapped once (_pod)
        self.below: tuple[bool, ...] = ()   # per stage mapped (its index): whether the design has a stage below it
        self.ends = (False, False)          # whether the parts mapped end at the design's nose tip, its tail (build)
        self.stage_labels: list[str] = []   # per stage mapped, how a part's name names it (_label_stages)
        self.shared_names: set[str] = set()   # component names found in more than one stage mapped
        self.motor_like: list[tuple[str, float]] = []   # (name, kg) of mass components named like a motor

    def mass_missing(self, reason: str, motor: str | None = None) -> None:
        """``reason`` in ``incomplete`` and ``mass_only`` (the aerodynamics is whole, the CP stands); ``motor``:
        the missing motor, said whole (``motors_missing``)."""
        self.incomplete.append(reason)
        self.mass_only.append(reason)
        if motor is not None:
            self.motors_missing.append(motor)

    def build(self, stage: int | None, alone: int | None = None) -> Rocket:
        """Stages 1…``stage`` from the nose (None: all), or with ``alone`` that one stage by itself (a spent
        booster after separation)."""
        given_motors = dict(self.motor_overrides)   # (build narrows them to the stages mapped)
        rocket_el = self.root.find("rocket")
        subs = rocket_el.find("subcomponents")
        stages = [] if subs is None else [s for s in subs if s.tag == "stage"]
        if not stages:
            raise InputError(self.file, "rocket", "has no stages (an empty OpenRocket design)")
        if stage is not None and not 1 <= stage <= len(stages):
            raise InputError(self.file, "--stage", f"the design has {len(stages)} stage(s) "
                                                   f"({', '.join(s.findtext('name', '?') for s in stages)}); "
                                                   f"give 1–{len(stages)}")
        self.chosen = ork_motor.choose_configuration(self, rocket_el, self.wanted_config)
        self.config = None if self.chosen is None else self.chosen.configid or None
        on_pad = stage is None and alone is None   # the configuration as it launches, not a stage flown on
        stage, last = self._active_stages(stages, stage, alone)
        chosen = stages if stage is None else stages[:stage]
        self.below = tuple(n < last for n in range(1, len(chosen) + 1))
        # (a stage's interstage coupler reaches into the stage above, its motor tube into the one below)
        self.ends = (alone in (None, 1), alone in (None, len(stages)) and len(chosen) == len(stages))
        if alone is not None:
            chosen = [stages[alone - 1]]
            self.below = (alone < last,)
            self.motor_overrides = {1: self.motor_overrides[alone]} if alone in self.motor_overrides else {}
        if 0 in self.motor_overrides:      # a motor given without its stage: only for a single stage
            if len(chosen) > 1:
                raise InputError(self.file, "--motor", f"the design has {len(chosen)} stages: give each motor "
                                                      "with its stage, e.g. --motor 1=C6-7 --motor 2=C6-0 "
                                                      "(stages numbered from the top)")
            self.motor_overrides = {1: self.motor_overrides[0]}
        unknown = sorted(n for n in self.motor_overrides if not 1 <= n <= len(chosen))
        if unknown:
            raise InputError(self.file, "--motor", f"stage {unknown[0]} is not in the design "
                                                  f"(stages 1–{len(chosen)}, numbered from the top)")
        version = self.root.get("version")
        if version not in ork_container.KNOWN_VERSIONS:   # OpenRocketHandler: "attempting to read file anyway"
            said = f"'s version {version!r} is not one" if version else " has no version, so not one"
            self.say(f"the OpenRocket file{said} this reader knows ({ork_container.KNOWN_VERSIONS[0]}–"
                     f"{ork_container.KNOWN_VERSIONS[-1]}); read as {ork_container.KNOWN_VERSIONS[-1]}, as OpenRocket "
                     "reads an unknown version")
        name_unread(self, rocket_el)
        keep_the_last(self, rocket_el)
        for comp in (c for c in subs if c.tag != "stage"):
            self._loose(comp, "rocket", "stages")
        for number, st in enumerate(stages, 1):   # (OpenRocket numbers its motors' stages with it: it stays one)
            parts = st.find("subcomponents")
            if parts is None or len(parts) == 0:
                self.say(f"stage {number} ('{st.findtext('name', '?')}') has no parts: it adds nothing to the "
                         "rocket, yet counts as a stage, as in OpenRocket (delete it there if it is not meant)")
        if self.chosen is not None and self.motor_overrides:
            self.chosen = replace(self.chosen, replaced=tuple(sorted(self.motor_overrides)))
        self._label_stages(chosen)
        frames = ork_body.stack(self, chosen, stages)
        if not self.out.segments:
            raise InputError(self.file, "rocket", "has no nose cone, body tube or transition")
        # A bare tube forward: no margin of the rocket (open_front), the rule of every input. A spent
        # booster flown alone keeps OpenRocket's reading (its open front counts nothing): how it comes down is
        # assessed, not a margin.
        flat = open_front(self.out.segments)
        if flat is not None and alone is None:
            self.incomplete.append(flat)
        elif self.out.segments[0].kind != "nose":
            self.warnings.append(f"the first body component '{self.out.segments[0].name}' is not a nose cone")
        self.partial = Rocket(name="", body=tuple(self.out.segments))
        stage_parts = []   # (stage name, its parts' refs)
        for index, (st, (frame, comps)) in enumerate(zip(chosen, frames)):
            mark = self.out.mark()
            for spec, seg_index in comps:
                self._body_children(spec, seg_index, index)
            for comp in (c for c in kids(st) if c.tag not in BODY_TAGS):
                if comp.tag in POD_TAGS:
                    self.child(comp, frame, index, [])
                else:
                    self._loose(comp, f"stage '{name_of(st)}'", "nose cones, tubes, transitions and pods")
            subtree = [("seg", i) for _, i in comps] + [r for r in ork_overrides.refs_since(self, mark)
                                                        if r[0] != "seg"]
            ork_overrides.apply(self, st, frame.x0, [], subtree)
            stage_parts.append((index, subtree))
        if len(chosen) > 1:   # two "Trapezoidal Fin Set" rows told apart, as a design file's stack names them
            self._name_with_stage(stage_parts)
        ork_overrides.rocket_level(self, rocket_el, whole=len(chosen) == len(stages))
        unlit = self._unlit_on_pad(len(chosen)) if on_pad else ""
        if on_pad and not unlit:   # a launch motor's ignition delay: the pad's wait, said (staging.launch_waits)
            events = stage_events(self.root, self.config, self.file)[:len(chosen)]
            for said in launch_waits(events, [k for k, _, _ in self.out.motors]) + unsaid_separations(
                    chosen[1:last], self.config):
                self.say(said)
        motor = ork_motor.choose_motor(self, carried=bool(unlit))
        for said in motor_like.sentences(self.motor_like, motor):
            self.say(said)
        recovery, drogue, choices = ork_recovery.choose_recovery(self)
        name = (rocket_el.findtext("name") or "OpenRocket design").strip()
        if alone is not None:
            name = f"{name} ({chosen[0].findtext('name', '?').strip()}, stage {alone} of {len(stages)}, alone)"
        elif stage is not None and stage < len(stages):
            upper = ", ".join(s.findtext("name", "?") for s in chosen)
            name = f"{name} (stage{'s' if stage > 1 else ''} 1–{stage} of {len(stages)}: {upper})" if stage > 1 \
                else f"{name} (stage 1 of {len(stages)}: {upper})"
        ref = (rocket_el.findtext("referencetype") or "maximum").strip()
        if ref not in ("maximum", ""):
            self.warnings.append(f"OpenRocket reference type '{ref}' replaced by the maximum body diameter")
        for sets in [self.out.fins] + [pod.fins for pod in self.out.pods]:   # OpenRocket sums them; we cannot
            self.incomplete += [fin_overlap.sentence(sets, o, lambda k, sets=sets: f"the fins '{sets[k].name}'")
                                for o in fin_overlap.overlaps(sets)]
        for sets, overlaps, part, named in ((self.out.tube_fins, tube_pod_overlap.tube_overlaps, "tubes", "tube fins"),
                                            (self.out.pods, tube_pod_overlap.pod_overlaps, "pods", "pods")):
            self.incomplete += [tube_pod_overlap.sentence(sets, o, lambda k, s=sets, n=named: f"the {n} '{s[k].name}'",
                                                          part) for o in overlaps(sets)]
        # pods far off the axis, or inside the body (pod_place.py: the rule for every input's pods)
        self.incomplete += pod_place.reasons(tuple(self.out.segments), self.out.pods)
        rocket = Rocket(name=name, body=tuple(self.out.segments), fins=tuple(self.out.fins),
                        masses=tuple(m for m in self.out.masses if m.mass > 0), motor=motor, recovery=recovery,
                        lugs=tuple(self.out.lugs), tube_fins=tuple(self.out.tube_fins), pods=tuple(self.out.pods),
                        source=self.file, length_unit="mm", mass_unit="g", drogue=drogue,
                        warnings=tuple(self.warnings), upper_motors=self.out.upper_motors,
                        unlit_motors=self.out.unlit_motors, beside_motors=self.out.beside_motors,
                        pod_motors=tuple(self.out.pod_motors),
                        unopened=tuple(n for i, n in self.out.unopened if i == 0),
                        drag_overrides=tuple(DragOverride(name, cd) for _, name, cd in self.drag_overrides),
                        motor_configuration=self.chosen, unlit=unlit, recovery_choices=choices)
        rocket = by_charge(rocket)   # the devices its motor opens (a plugged one: those at apogee)
        if self.off_stock and not self.at_stock:
            self._off_stock(rocket, stage, alone, given_motors)
        if mass_mod.combine(mass_mod.structure_parts(rocket)).mass <= 0:   # a CG at the nose tip, or the motor's
            self.mass_missing("no part of the airframe has mass in the file (each material's density or "
                              f"mass override is 0), {AIRFRAME_CG_MISSING}: give the parts their materials")
        return replace(rocket, incomplete=tuple(self.incomplete), motors_missing=tuple(self.motors_missing),
                       mass_only=tuple(self.mass_only), warnings=tuple(self.warnings))

    def _off_stock(self, rocket: Rocket, stage: int | None, alone: int | None, motors: dict) -> None:
        """Each stock-named material far off its stock density said (stock_materials.far_off), and the mass they
        move measured: the rocket read again at the stock densities. Moving ``OFF_STOCK_SHARE`` of the lift-off
        mass or more, the rocket's mass is not known (incomplete in its mass alone); less, a warning."""
        twin = Mapper(self.file, self.root, self.wanted_config, motors)
        twin.at_stock = True
        stocked = twin.build(stage, alone)
        given, stock = (mass_mod.at_time(r, 0.0).mass for r in (rocket, stocked))
        moved = abs(stock - given)
        share = moved / max(given, stock)
        said = "; ".join(off_stock_sentence(*found) for found in self.off_stock)
        weighs = (f"read as given the rocket weighs {1000 * given:.1f} g at lift-off, at the stock densities "
                  f"{1000 * stock:.1f} g ({100 * share:.0f} % of its mass moved)")
        if share >= OFF_STOCK_SHARE:
            self.mass_missing(f"{said}: {weighs}: its mass is not known, {AIRFRAME_CG_MISSING}: set the "
                              "density in OpenRocket")
        else:
            self.say(f"{said}: {weighs}; used as given")

    def _unlit_on_pad(self, flown: int) -> str:
        """Why none of the motors of the ``flown`` stages lights on the pad (``staging.unlit_on_pad``); "" if one
        does."""
        events = stage_events(self.root, self.config, self.file)[:flown]
        # a stage's motor in the file (one not found too: its stage has a motor) or given with --motor
        motors = {k: "motor" for k, ev in enumerate(events) if ev["ignition"] is not None}
        motors.update((k, mount.motor.designation) for k, mount, _ in self.out.motors)
        return unlit_on_pad(events, sorted(motors.items()), self.chosen.name if self.chosen is not None else "")

    def _active_stages(self, stages, stage: int | None, alone: int | None) -> tuple[int | None, int]:
        """(the stages 1…N to map, None: all; the stages OpenRocket flies, 1…last). A configuration that switches
        stages off (<stage number=… active="false"/>) is flown by OpenRocket without them: a booster switched off
        leaves the sustainer on the pad alone (1.43 cal, NO-GO, where the whole stack read 2.09, GO). Analysed so,
        and said, unless --stage picks the stages; a stage switched off above one flown is no stack from the nose."""
        off = [k for k in ork_motor.stages_off(self.root.find("rocket"), self.chosen) if k <= len(stages)]
        if not off:
            return stage, len(stages)
        flown = [k for k in range(1, len(stages) + 1) if k not in off]
        config = f"OpenRocket's configuration {self.chosen.name}"

        def named(numbers):
            return ", ".join(f"{k} ({stages[k - 1].findtext('name', '?').strip()})" for k in numbers)
        if flown != list(range(1, len(flown) + 1)) or not flown:
            if stage is None and alone is None:
                flies = f", flying {named(flown)} below it" if flown else ""
                raise InputError(self.file, "--config", f"{config} switches off stage {named(off)}{flies}: windtunnel "
                                                        "analyses stages 1…N from the nose; give --stage N")
            return stage, len(stages)
        if alone is None and stage is not None:
            self.say(f"{config} switches off stage {named(off)}; analysed are stages 1–{stage}, as --stage asks "
                     f"(OpenRocket flies {named(flown)})")
            return stage, len(stages)
        if alone is None:
            self.say(f"{config} switches off stage {named(off)}: analysed as OpenRocket flies it, stage "
                     f"{named(flown)} (--stage {len(stages)} for the whole stack)")
        return len(flown), len(flown)

    def _name_with_stage(self, stage_parts) -> None:
        """Each part's name followed by its stage's, unless it names the stage already ("Booster airframe")."""
        lists = {"seg": self.out.segments, "tube": self.out.tube_fins, "fin": self.out.fins, "lug": self.out.lugs,
                 "mass": self.out.masses, "pod": self.out.pods}
        for index, refs in stage_parts:
            for kind, i in refs:
                part = lists[kind][i]
                lists[kind][i] = replace(part, name=self.in_stage(part.name, index))

    def _label_stages(self, chosen) -> None:
        """Each stage's label in part names (its name; "Booster, stage 3" where two stages share one, numbered
        from the top as --motor numbers them) and the component names found in more than one of them."""
        names = [(st.findtext("name") or f"stage {i + 1}").strip() for i, st in enumerate(chosen)]
        self.stage_labels = [n if names.count(n) == 1 else f"{n}, stage {i + 1}" for i, n in enumerate(names)]
        found = [name for st in chosen for name in {name_of(e) for e in st.iter()
                                                     if e is not st and e.find("name") is not None}]
        self.shared_names = {name for name in found if found.count(name) > 1}

    def in_stage(self, name: str, index: int) -> str:
        """``name`` followed by stage ``index``'s label, unless it names that stage already."""
        label = self.stage_labels[index]
        return name if label.casefold() in name.casefold() else f"{name} ({label})"

    def told_apart(self, name: str, index: int) -> str:
        """A part's name as a message names it: with its stage (``in_stage``) where a part of another stage has the
        same name (two boosters' "Booster motor mount"), else as it is."""
        if len(self.stage_labels) < 2 or index >= len(self.stage_labels) or name not in self.shared_names:
            return name
        return self.in_stage(name, index)

    def _motor_configuration(self, rocket_el) -> str | None:
        """The chosen flight configuration's id (ork_compare asks for it too)."""
        return ork_motor.motor_configuration(self, rocket_el, self.wanted_config)

    def children(self, el, frame: Frame, stage_index: int) -> None:
        """Map the components inside ``el``; "auto" rings among them fit the inner tubes among them."""
        siblings = kids(el)
        tubes = ork_parts.inner_tube_ranges(self, siblings, frame)
        for comp in siblings:
            self.child(comp, frame, stage_index, tubes)

    def child(self, el, frame: Frame, stage_index: int, tubes) -> None:
        tag = el.tag
        handler = HANDLERS.get(tag)
        if tag in FIN_TAGS or (handler is not None and tag not in HOLDERS):
            self.holds_nothing(el)
        if tag in FIN_TAGS:
            ork_fins.fin_set(self, el, frame)
        elif tag in POD_TAGS:
            self._pod(el, frame, stage_index)
        elif handler is not None:
            mark = self.out.mark()
            own, x0 = handler(self, el, frame, stage_index, tubes)
            self._within_rocket(el, mark)
            ork_overrides.apply(self, el, x0, own, ork_overrides.refs_since(self, mark))
        elif tag == "subcomponents" and not len(el):
            return   # a generator's stray empty <subcomponents/>: nothing in it
        else:   # its mass, drag or lift would be missing from the margin (a newer OpenRocket's part, a plugin's)
            what = f"a {tag} inside another component" if tag in BODY_TAGS else f"OpenRocket component <{tag}>"
            self.warnings.append(f"{name_of(el)}: {what} is not mapped; ignored")
            self.incomplete.append(f"{name_of(el)}: {what} is not modelled (its mass and aerodynamics are missing)")

    def _loose(self, el, where: str, holds: str) -> None:
        """A component written straight in the ``where`` (the rocket, a stage), which holds only ``holds``: a fin set
        beside the tubes of a stage, a mass in no tube. OpenRocket ignores it (Rocket, AxialStage.isCompatible;
        ComponentHandler: "cannot be attached"), so its rocket has no such part, while its file says it has one:
        which is built is not known, so no verdict (a tail weight or the fins left out would read too stable)."""
        self.say(f"{name_of(el)}: <{el.tag}> written straight in the {where}, which holds only {holds} in "
                 "OpenRocket: ignored, as OpenRocket ignores it (move it into a tube or nose cone there)")
        self.incomplete.append(f"{name_of(el)}: a <{el.tag}> written straight in the {where} (OpenRocket ignores it "
                               "there): its mass and aerodynamics are missing")

    def holds_nothing(self, el) -> None:
        """Say the components written inside one that holds none (a fin set, a ring, a lug, a mass or recovery
        item): none is mapped, as OpenRocket's ComponentHandler ignores them (isCompatible false: "cannot be
        attached …; ignoring this component and its subcomponents"; earlier releases stop loading the file)."""
        inside = kids(el)
        if not inside:
            return
        listed = ", ".join(f"<{c.tag}> '{name_of(c)}'" for c in inside[:3]) + (" …" if len(inside) > 3 else "")
        self.say(f"{name_of(el)}: {listed} written inside this {el.tag}, which holds no component in OpenRocket: "
                 "ignored with everything inside, as OpenRocket ignores it (move it into a tube or nose cone "
                 "there if it is part of the rocket)")

    def _within_rocket(self, el, mark) -> None:
        """Refuse an inner part, mass or recovery device whose CG, or a lug or rail button whose middle, lies
        outside the rocket, ahead of its nose tip or behind its tail (``ends``: not at a stage's end another stage
        shares, nor in a pod): OpenRocket accepts a nose weight 145 mm ahead of the tip (OVERSTABLE and GO where
        inside the nose it was NO-GO), or a lug 100 mm behind the tail (taken as the rail's guide, 17.4 m/s at rail
        exit for 16.0); a design file refuses either (inputs/design/). A guide is held to its middle as a mass is
        to its CG: one mostly on the body is glued along most of its length and guides (a lug 0.4 mm past the tail,
        34.6 of its 35 mm on the body, is a rocket OpenRocket flies); read as it is, its overhang said."""
        if self.partial is None or not self.partial.body:
            return
        tol = 1e-4   # (0.1 mm: a file's rounding)
        x0 = self.partial.body[0].x0 - tol if self.ends[0] else -math.inf
        x1 = self.partial.body[-1].x1 + tol if self.ends[1] else math.inf
        guides = self.out.lugs[mark[2]:]
        body = (self.partial.body[0].x0, self.partial.body[-1].x1)
        off = [g for g in guides if not x0 <= g.x + g.length / 2 <= x1]
        if off:
            g = off[0]
            self._outside(el, f"'{g.name}' reaches {self._beyond(g.x, g.x + g.length, body)}", body,
                          ": a lug off the body guides nothing on the rail")
        cg = [item for item in self.out.masses[mark[3]:] if item.mass > 0 and not x0 <= item.x <= x1]
        if cg:
            self._outside(el, f"'{cg[0].name}' has its CG {self._beyond(cg[0].x, cg[0].x, body)}", body, "")
        # (one overhanging the tail is read as it is, said by plausibility's review as for every input)

    def _outside(self, el, said: str, body: tuple[float, float], why: str) -> None:
        """Refuse the part ``said`` to lie outside the rocket's ``body`` (its ends, from the nose tip)."""
        raise self.error(el, "axialoffset", f"{said}, outside the rocket ({1000 * body[0]:.4g}–{1000 * body[1]:.4g} "
                                            f"mm from the nose tip){why}; is it in the wrong component, or its "
                                            "offset's sign or size slipped?")

    @staticmethod
    def _beyond(fore: float, aft: float, body: tuple[float, float]) -> str:
        """How far ``fore``–``aft`` reaches past the body's ends ``body``."""
        if fore < body[0]:
            return f"{1000 * (body[0] - fore):.4g} mm ahead of the nose tip"
        return f"{1000 * (aft - body[1]):.4g} mm behind the aft end"

    def _body_children(self, spec: dict, seg_index: int, stage_index: int) -> None:
        """A body component's shoulders, its parts, its motor mount, then its overrides."""
        el = spec["el"]
        seg = self.out.segments[seg_index]
        r_max = max(seg.r_fore, seg.r_aft)
        t = seg.structure.thickness
        m0 = len(self.out.masses)
        ork_body.shoulders(self, spec, seg)
        own = [("seg", seg_index)] + [("mass", i) for i in range(m0, len(self.out.masses))]
        mark, rings = self.out.mark(), len(self.out.rings)
        inside = Frame(seg.x0, seg.length, r_max - t if t else 0.0, outer=seg.radius, name=seg.name,
                       inner=_inner_surface(seg))
        self.children(el, inside, stage_index)
        mm = el.find("motormount")
        if mm is not None and el.tag == "bodytube":   # its own centering rings hold the motor, when it has some
            ork_motor.motor_mount(self, mm, seg.name, seg.x1, 1, stage_index, rings=self.out.rings[rings:])
        ork_overrides.apply(self, el, seg.x0, own, own + ork_overrides.refs_since(self, mark))

    def _pod(self, el, frame: Frame, stage_index: int) -> None:
        """A pod set (OpenRocket PodSet): ``instancecount`` pods, each its own nose, tubes and fins, at a
        radial offset; their inner parts are mass items of the rocket. A pod set's motors belong to the stage
        that holds it (OpenRocket's FlightConfiguration lists every mount of an active stage, pods' too): they
        fire with it when their thrusts add up along the rocket's axis (one pod on the axis, or several evenly
        spaced). Side boosters (a parallel stage) are mapped as pods whose motors are not fired."""
        name = name_of(el)
        count = int(limits.check("pod_count", self.whole(el, "instancecount", 2), self.file,   # PodSet: 2
                                 f"{el.tag} '{name}'.instancecount"))
        sub = Mapper(self.file, self.root)
        sub.config, sub.motor_overrides, sub.pod_copies = self.config, self.motor_overrides, count
        sub.at_stock, sub.off_stock = self.at_stock, self.off_stock   # (one list: its materials are the rocket's)
        specs = [ork_body.body_spec(sub, c, allow_zero=True) for c in kids(el) if c.tag in BODY_TAGS]
        for c in (c for c in kids(el) if c.tag not in BODY_TAGS):   # (PodSet holds body components only;
            if c.tag in POD_TAGS and el.tag != "podset":              # ParallelStage, an AxialStage, pods too)
                self.warnings.append(f"{name_of(c)}: pods on side boosters are not modelled; ignored")
                self.incomplete.append(f"{name_of(c)}: pods on side boosters are not modelled")
            else:
                self._loose(c, f"{el.tag} '{name}'", "nose cones, tubes and transitions"
                            + (" and pods" if el.tag != "podset" else ""))
        x = fore = self.place(el, frame, sum(s["length"] for s in specs))
        for spec in specs:
            spec["x0"] = x
            x += spec["length"]
        solid = [s for s in specs if s["length"] > 0]
        ork_body.resolve_auto_radii(sub, solid)
        segs, own = {}, {}   # a body component's segment, and its own parts (the segment, its shoulders)
        for spec in solid:
            seg = ork_body.segment(sub, spec)
            sub.out.segments.append(seg)
            m0 = len(sub.out.masses)
            ork_body.shoulders(sub, spec, seg)
            segs[id(spec)] = seg
            own[id(spec)] = [("seg", len(sub.out.segments) - 1)] + [("mass", i) for i in range(m0, len(sub.out.masses))]
        sub.partial = Rocket(name="", body=tuple(sub.out.segments)) if sub.out.segments else None
        for spec in specs:
            seg = segs.get(id(spec))
            # (inside a pod's tube as inside the rocket's: an "auto" ring there fits it, and the inner tubes in it)
            t = seg.structure.thickness if seg is not None else None
            pod_frame = Frame(spec["x0"], spec["length"], max(seg.r_fore, seg.r_aft) - t if t else 0.0,
                              outer=seg.radius if seg else None, name=seg.name if seg else "",
                              inner=_inner_surface(seg) if seg else None)
            tubes = ork_parts.inner_tube_ranges(sub, kids(spec["el"]), pod_frame)
            mark = sub.out.mark()
            for c in kids(spec["el"]):
                if c.tag in FIN_TAGS:
                    sub.holds_nothing(c)
                    ork_fins.fin_set(sub, c, pod_frame, in_pod=True)
                elif c.tag in POD_TAGS:
                    sub.warnings.append(f"{name_of(c)}: a pod inside a pod is not modelled; ignored")
                    sub.incomplete.append(f"{name_of(c)}: a pod inside a pod is not modelled")
                else:
                    sub.child(c, pod_frame, stage_index, tubes)
            mm = spec["el"].find("motormount")
            if mm is not None and seg is not None and spec["el"].tag == "bodytube":   # a pod's tube as its mount:
                bore = 2.0 * (seg.r_aft - (seg.structure.thickness or 0.0))   # its bore, not the rocket's tube's
                ork_motor.motor_mount(sub, mm, seg.name, seg.x1, 1, stage_index, bore=bore)
            # its overrides in one pod, as OpenRocket applies them in each (calculateStructure: per instance)
            parts = own.get(id(spec), [])
            ork_overrides.apply(sub, spec["el"], spec["x0"], parts, parts + ork_overrides.refs_since(sub, mark))
        self.drag_overrides += sub.drag_overrides   # each once per pod (ork_overrides.drag: pod_copies)
        offset = self._pod_offset(el, frame, sub.out.segments)
        pod = Pod(name, count, offset, math.radians(self.number(el, "angleoffset", 0.0)), tuple(sub.out.segments),
                  tuple(sub.out.fins))
        self.out.pods.append(pod)
        fired = el.tag == "podset" and (count > 1 or abs(offset) < 1e-9)
        if fired:   # the motors of all ``count`` pods burn together: a cluster on the axis (thrusts, masses × count)
            self.out.motors += [(index, replace(ork_motor.clustered_mount(mount, count), pod=pod), f"{name}: {where}")
                                for index, mount, where in sub.out.motors]
        # The pods' inner parts, lugs and tube fins count as mass (OpenRocket component formulas).
        parts = [mass_mod.lug_part(g) for g in sub.out.lugs] + [mass_mod.tube_fin_part(t) for t in sub.out.tube_fins]
        items = list(sub.out.masses)
        if not fired:   # its motors too, not fired (below): as a fixed mass, as a stage's unlit motor is
            items += [unlit_motor(mount, where, "")[0] for _, mount, where in sub.out.motors]
            # and they count in the rocket's class (safety_code.carried): each mount's motors in every pod
            self.out.pod_motors += [replace(ork_motor.clustered_mount(mount, count), pod=pod)   # fits its pod's tube
                                    for _, mount, _ in sub.out.motors]
        parts += [ork_overrides.mass_part(m) for m in items]
        props = mass_mod.combine(parts)
        inner = []
        if props.mass > 0:
            inner = [("mass", len(self.out.masses))]
            # the lugs' and tube fins' from their material, each item's its own: the sum as sure as the least sure
            origin = min({m.origin for m in items} | ({"computed"} if len(parts) > len(items) else set()),
                         key=ORIGIN_TRUST.index)
            self.out.masses.append(MassItem(f"{name} parts{' ×' + str(count) if count > 1 else ''}",
                                            props.mass * count, props.cg, props.inertia * count, origin))
        self.warnings += [f"{name}: {w}" for w in sub.warnings]
        # the pod set's own overrides: its C_D once per pod; its mass (no mass of its own) all its pods' together
        ork_overrides.apply(self, el, fore, [], [("pod", len(self.out.pods) - 1)] + inner)
        self.incomplete += sub.incomplete
        self.mass_only += sub.mass_only             # a pod's motor not found reads as the main one's
        self.motors_missing += sub.motors_missing
        if not fired and (sub.out.motors or sub.motors_missing):
            why = "side boosters are not modelled" if el.tag != "podset" else \
                f"one pod {round(1000 * offset, 1):g} mm off the axis pushes the rocket sideways"
            self.warnings.append(f"{name}: the motors in a {el.tag} are not fired ({why}); counted as mass only")
            self.incomplete.append(f"{name}: the motors of its {el.tag} are not modelled ({why})")
        if el.tag != "podset":
            self._side_boosters_kept(el, name)
        if sub.out.lugs:
            self.warnings.append(f"{name}: launch lugs on a pod count as mass only (no drag)")
        if sub.out.tube_fins:
            self.warnings.append(f"{name}: tube fins on a pod count as mass only (no lift or drag)")
            self.incomplete.append(f"{name}: the lift of tube fins on a pod is not modelled")

    def _side_boosters_kept(self, el, name: str) -> None:
        """Side boosters (a parallel stage) are flown on for the whole flight: when OpenRocket drops them (their
        separation event in this configuration, StageSeparationConfiguration) the rocket's margin and flight
        after it, and their own fall, are not assessed, so no verdict rests on them (apogee 317 m in OpenRocket,
        246 m with them kept on). Kept on for good ("never"), they are flown as OpenRocket flies them."""
        event, delay = stage_events_of(el, self.config, self.file)
        if event == "never":
            return
        when = f"at {event}{f' + {delay:g} s' if delay else ''}"
        self.warnings.append(f"{name}: side boosters (<{el.tag}>) are flown attached the whole flight; OpenRocket "
                             f"drops them {when}, and the flight after that and their fall are not flown")
        self.incomplete.append(f"{name}: side boosters that OpenRocket drops {when} are kept on here, so the "
                               "rocket's margin and flight without them, and their own fall, are not assessed")

    @staticmethod
    def _parent_radius(frame: Frame) -> float:
        """The outer radius of the component a pod set stands on (its frame's, at either end)."""
        return frame.inner_radius if frame.outer is None else float(np.max(frame.outer(
            np.array([frame.x0, frame.x0 + frame.length]))))

    def _pod_offset(self, el, frame: Frame, segments) -> float:
        """The pod axis's distance from the rocket axis (OpenRocket RadiusMethod): coaxial 0, free = the value,
        relative = value + parent's outer radius + the pod's own, surface = parent's + pod's."""
        p = el.find("radiusoffset")
        value = self.number(el, "radiusoffset", 0.0)
        method = (p.get("method", "relative") if p is not None else "relative").lower()   # PodSet: RELATIVE
        own = max((max(s.r_fore, s.r_aft) for s in segments), default=0.0)
        parent = self._parent_radius(frame)
        if method == "coaxial":
            return 0.0
        if method == "relative":
            return value + parent + own
        if method == "surface":
            return parent + own
        return value
