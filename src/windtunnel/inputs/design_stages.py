"""Multi-stage design files: ``[[stage]]`` groups → the Rocket of each flight configuration and the staging events.

Stages are numbered from the top: stage 1 is the sustainer with the nose, each next ``[[stage]]`` stacks aft
of the one before it. A stage holds what a single-stage file holds (``[[stage.component]]``, ``[[stage.fins]]``,
``[[stage.mass]]``, ``[stage.motor]``, ``[stage.recovery]``, lugs, tube fins, pods), read by the same readers
(``design.parts``), with every position from the nose tip of the whole stack and the defaults (fins, motor)
at the stage's own aft end. Its staging events are OpenRocket's (``inputs/ork/staging.py``):

    separation = "burnout" | "ejection" | "upper_ignition"   when it drops off the stage above it, plus
    separation_delay (s)                                      [default: upper_ignition, 0 s; OpenRocket's]
    ignition = "burnout" | "ejection" | "launch"              when its motor lights: the stage below's burnout
    ignition_delay (s)                                        or ejection charge [default: OpenRocket's
                                                              "automatic": launch for the bottom stage,
                                                              the ejection charge below for the others]

The configurations are the ones the ``.ork`` path gives ``flight/staging.fly_staged``: stages 1…k (the lowest
stage's motor burning, those above it fixed masses, stage 1's recovery) and each stage alone, moved so that
its own fore end is at 0.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from ..errors import InputError
from ..model import MotorMount, Rocket
from ..stacking import shifted, unlit_motor
from .. import units
from . import design
from .design import assembly
from .design.body import body_of
from .design.file_units import _tables, in_metres_unsaid
from .design.keys import FINISHES, FIN_SECTIONS, SECTION_SPELLINGS, TOP_KEYS
from .design.table import _Table, _array
from .design.toml_syntax import _read_toml
from .variant_reader import changed_tables, read_again

STAGE_KEYS = {"name", "component", "fins", "mass", "motor", "recovery", "lug", "tube_fins", "pod", "separation",
              "separation_delay", "ignition", "ignition_delay"}
# The design file's words → OpenRocket's event names (flight/staging.py reads those).
SEPARATIONS = {"burnout": "burnout", "ejection": "ejection", "upper_ignition": "upperignition"}
IGNITIONS = {"burnout": "burnout", "ejection": "ejection", "launch": "launch"}
# Top-level tables that belong inside a stage in a staged file.
PER_STAGE = ("component", "fins", "mass", "motor", "recovery", "lug", "tube_fins", "pod")


@dataclass(frozen=True)
class Stage:
    name: str
    x0: float                  # its fore end from the nose tip of the stack
    parts: Rocket              # its own parts, positions from the nose tip of the stack
    separation: tuple          # (OpenRocket event, delay s)
    ignition: tuple


def count(path: str | Path) -> int:
    """How many ``[[stage]]`` groups a design file has (0: a single-stage file)."""
    stages = _read_toml(Path(path), "design file").get("stage")
    return len(stages) if isinstance(stages, list) else 0


class Known:
    """What a sweep chunk's variants read before (``rocket_and_stack``, one variant after another): per stage, its
    inputs and the Stage read, and each stage alone (a spent stage's Rocket). A stage whose table is the very one
    the variant before read (``studies.vary.apply`` copies only the tables it changes), in the same units and
    below the same body, reads the same value: it is taken as read, and its stage alone is the same Rocket, so what
    is kept on it (its drag build-up, its mass parts) is found by every variant of the chunk."""

    def __init__(self):
        self.stages: dict = {}   # stage index → (its inputs, its Stage)
        self.alone: dict = {}    # stage number → (its Stage, the stage count, name, common, its Rocket alone)
        self.upper: dict = {}    # k → (stages 1…k, name, common, the Rocket of that upper configuration)
        # (stage index, what) → (what it was made of, what was made): a stage's parts named in a stack, each part
        # the same object (by identity) as before named the same, and the mass of its motor unlit there
        self.stacked: dict = {}
        # (the file, its top-level tables and values but the stages, its common tables and name): the same objects
        # (or equal strings) read the same, with no error
        self.top: tuple | None = None

    def of(self, key: tuple, inputs: tuple, make):
        """``make()``, or the value (the very object) made before under ``key`` of the same ``inputs`` (each the same
        object, or an equal string)."""
        found = self.stacked.get(key)
        if found is not None and _same(found[0], inputs):
            return found[1]
        value = make()
        self.stacked[key] = (inputs, value)
        return value


def _same(a: tuple, b: tuple) -> bool:
    if len(a) != len(b):
        return False
    for x, y in zip(a, b):   # (a loop: asked some twenty times a variant, a generator's calls cost more)
        if x is not y and not (type(x) is str and x == y):
            return False
    return True


def _inputs(data: dict, file: str, base: Path, st, n: int, body: list) -> tuple:
    """What ``read`` reads a stage's table ``st`` from: the table itself and the units table (by identity: the
    variants' unchanged tables are one object), the file, how many stages, and the body above it (by value)."""
    return st, data.get("units"), "units" not in data, file, base, n, tuple(body)


def _same_inputs(a: tuple, b: tuple) -> bool:
    return a[0] is b[0] and a[1] is b[1] and a[2:] == b[2:]


def read(data: dict, file: str, base: Path, known: Known | None = None) -> list[Stage]:
    """Every ``[[stage]]`` of a design file, from the top; each problem an ``InputError`` naming its field.
    ``known``: the stages a variant before read (``Known``), taken as read where their inputs are the same."""
    stray = [key for key in PER_STAGE if key in data]
    if stray:
        raise InputError(file, stray[0], "a staged design keeps its parts inside its [[stage]] groups "
                                         f"([[stage.{stray[0]}]] or [stage.{stray[0]}])")
    table, _, _ = _tables(data, file)
    raw = _array(data, "stage", file)
    if not raw:
        raise InputError(file, "stage", "is empty: give one [[stage]] per stage, from the top")
    stages, body = [], []
    for i, st in enumerate(raw):
        number, where = i + 1, f"stage {i + 1}."
        inputs = _inputs(data, file, base, st, len(raw), body) if known is not None else None
        found = known.stages.get(i) if inputs is not None else None
        if found is not None and _same_inputs(found[0], inputs):
            stage = found[1]   # read before from the same inputs: the same value, and no error
            body += stage.parts.body
            stages.append(stage)
            continue
        stage = _read_again(found, inputs, data, table, body, file, where) if found is not None else None
        if stage is not None:
            body += stage.parts.body
            stages.append(stage)
            known.stages[i] = (inputs, stage)
            continue
        t = table(st, f"stage {number}", STAGE_KEYS)
        x0 = body[-1].x1 if body else 0.0
        segments = body_of(st, table, file, where, x0, lower=number > 1, metres=in_metres_unsaid(data))
        body += segments
        partial = Rocket(name="", body=tuple(body))
        own = assembly.parts_sized(st, table, base, partial, file, where, top=data)
        for k, fins in enumerate(own["fins"]):
            if fins.x_root_le < x0 - 1e-9:
                raise InputError(file, f"{where}fins[{k}].position", f"puts the fins ahead of stage {number}, "
                                 "on the stage above it (positions are from the nose tip of the whole stack)")
        if own["motor"] is not None and own["motor"].x_aft <= x0 + 1e-9:
            raise InputError(file, f"{where}motor.position", f"puts the motor ahead of stage {number} (positions "
                                                             "are from the nose tip of the whole stack)")
        stages.append(Stage(t.text("name", f"stage {number}"), x0,
                            Rocket(name="", body=tuple(segments), **own),
                            _separation(t, number), _ignition(t, number, len(raw))))
        if inputs is not None:
            known.stages[i] = (inputs, stages[-1])
    return stages


def _read_again(found: tuple, inputs: tuple, data: dict, table, body: list, file: str, where: str) -> Stage | None:
    """The stage read before (``found``: its inputs and Stage) with the fin, mass and lug tables its table (``inputs``
    the same but for the table) changed read alone, as ``design.parts`` reads them (``variant_reader.read_again``):
    the rest of the table the same objects, read the same. None where it differs otherwise, where a table read alone
    fails or puts its fins ahead of the stage (``read`` then reads the stage whole, meeting its error there), or in
    a file read in metres for want of a unit (whose parts are checked against the whole stage's)."""
    old, stage = found
    if old[1] is not inputs[1] or old[2:] != inputs[2:] or in_metres_unsaid(data):
        return None
    changed = changed_tables(old[0], inputs[0])
    if changed is None:
        return None
    parts = stage.parts
    given = {"fins": parts.fins, "masses": parts.masses, "lugs": parts.lugs, "tube_fins": parts.tube_fins,
             "pods": parts.pods}
    try:
        on = Rocket(name="", body=tuple(body) + parts.body)   # ``read``'s ``partial``
        given, overlapping = read_again(given, inputs[0], changed, table, on, file, where)
    except InputError:
        return None
    if any(fins.x_root_le < stage.x0 - 1e-9 for fins in given["fins"]):
        return None
    return replace(stage, parts=replace(parts, fins=given["fins"], masses=given["masses"], lugs=given["lugs"],
                                        **({} if overlapping is None else {"incomplete": overlapping})))


def _separation(t, number: int) -> tuple:
    event = t.text("separation", choices=list(SEPARATIONS))
    delay = t.seconds("separation_delay", limit="stage_delay")   # (bare: seconds; "1500 ms" converted)
    if number == 1 and (event is not None or delay is not None):
        raise t.error("separation" if event is not None else "separation_delay",
                      "stage 1 is the top stage: it separates from nothing (a stage's separation is given in "
                      "the stage that drops off, below it)")
    return SEPARATIONS[event or "upper_ignition"], delay or 0.0


def _ignition(t, number: int, n: int) -> tuple:
    event = t.text("ignition", choices=list(IGNITIONS))
    delay = t.seconds("ignition_delay", limit="stage_delay")   # (bare: seconds; "1500 ms" converted)
    if number == n and event not in (None, "launch"):
        raise t.error("ignition", f"stage {n} is the bottom stage: its motor lights at launch")
    if number == n and delay:   # (a delay of 0 says launch, as is; an .ork's is flown lit at 0 s with a warning)
        raise t.error("ignition_delay", f"stage {n} is the bottom stage: its motor lights at launch, with no "
                                        "delay (an ignition delay is for an upper stage)")
    if number < n and event == "launch":
        raise t.error("ignition", "an upper stage lit at launch (a cluster) is not flown staged; give "
                                  "\"burnout\" or \"ejection\" (the stage below's)")
    return IGNITIONS[event or ("launch" if number == n else "ejection")], delay or 0.0


def _with_motors(stages: list[Stage], motors: dict | None, file: str, chosen: int, unit: str) -> list[Stage]:
    """``motors`` {stage number: (Motor, delay)} in place of theirs; 0 (no stage given) only when the ``chosen``
    configuration is one stage (``unit``: the file's length unit, for what is said)."""
    motors = dict(motors or {})
    if 0 in motors:
        if chosen > 1:
            raise InputError(file, "--motor", f"the design has {chosen} stages: give each motor with its stage, "
                                              "e.g. --motor 1=C6-7 --motor 2=C6-0 (stages numbered from the top)")
        motors = {1: motors.pop(0), **motors}
    unknown = sorted(k for k in motors if not 1 <= k <= len(stages))
    if unknown:
        raise InputError(file, "--motor", f"stage {unknown[0]} is not in the design (stages 1–{len(stages)}, "
                                          "numbered from the top)")
    out = list(stages)
    for k, (motor, delay) in motors.items():
        st = out[k - 1]
        old = st.parts.motor
        mount = MotorMount(motor=motor, x_aft=old.x_aft if old else st.parts.length, delay=delay,
                           bore=old.bore if old else None, mount_fore=old.mount_fore if old else None)
        out[k - 1] = replace(st, parts=replace(st.parts, motor=mount))
    _no_shared_tube(out, file, motors, unit)
    return out


def _no_shared_tube(stages: list[Stage], file: str, given: dict, unit: str) -> None:
    """Refuse a stage's motor reaching forward into the motor of a stage above it: two motors on one axis cannot
    share a length of tube (``given``: the stages whose motor --motor gave)."""
    mounted = [(k, s.parts.motor) for k, s in enumerate(stages, 1) if s.parts.motor is not None]
    for (upper, above), (k, mount) in zip(mounted, mounted[1:]):
        overlap = above.x_aft - (mount.x_aft - mount.motor.length)
        if overlap > 1e-4:   # (0.1 mm: a motor flush against the one above it is no overlap)
            def span(m) -> str:
                return f"{units.to(m.x_aft - m.motor.length, unit):.4g}–{units.to(m.x_aft, unit):.4g} {unit}"
            raise InputError(file, "--motor" if k in given else f"stage {k}.motor",
                             f"the {mount.motor.designation} ({span(mount)}) reaches {units.to(overlap, unit):.4g} "
                             f"{unit} forward into stage {upper}'s {above.motor.designation} ({span(above)}): two "
                             "motors cannot share a tube (move one, or give a shorter motor)")


def _common(data: dict, file: str) -> dict:
    top = _Table(data, "", file, TOP_KEYS, "m", "kg")
    _, length_unit, mass_unit = _tables(data, file)
    return dict(finish=top.text("finish", choices=FINISHES),
                fin_section=top.text("fin_section", choices=FIN_SECTIONS,
                                     spellings=SECTION_SPELLINGS), source=file,
                length_unit=length_unit, mass_unit=mass_unit, incomplete=design._incomplete(data, file))


def _name(data: dict, file: str) -> str:
    top = _Table(data, "", file, TOP_KEYS, "m", "kg")
    return top.text("name", Path(file).stem)   # (as from_dict: the file's own name where none is given)


def _together(stages: list[Stage], name: str, common: dict, known: Known | None = None) -> Rocket:
    """Stages flying as one: the lowest stage's motor burns, the ones above it are fixed masses (as the ``.ork``
    mapper counts them), and stage 1's recovery devices bring the nose section down. ``known``: a sweep chunk's
    readings so far, whose stages taken as read bring the parts named for the stack before."""
    many = len(stages) > 1   # each part then named with its stage's: two "body" rows told apart in every table

    def kept(key: tuple, inputs: tuple, make):
        return make() if known is None else known.of(key, inputs, make)

    def named(k: int, s: Stage, key: str) -> tuple:   # (each part as named before, if it is the same part; the
        # parts as a whole, where they are the very tuple named before: a stage read again, its others left as read)
        parts = getattr(s.parts, key)
        return kept((k, key), (parts, s.name), lambda: tuple(
            kept((k, key, i), (x, s.name), lambda: replace(x, name=f"{x.name} ({s.name})"))
            for i, x in enumerate(parts)))
    field = {key: tuple(x for k, s in enumerate(stages) for x in (named(k, s, key) if many else getattr(s.parts, key)))
             for key in ("body", "fins", "lugs", "tube_fins", "pods", "masses")}
    k_lit, lit = next(((k, s) for k, s in reversed(list(enumerate(stages))) if s.parts.motor is not None),
                      (None, None))
    masses, warnings = list(field.pop("masses")), []
    for k, s in enumerate(stages):
        if s.parts.motor is not None and s is not lit:
            burning = f"the {lit.parts.motor.motor.designation} in '{lit.name}'"
            item, warning = kept((k, "unlit motor", k_lit), (s.parts.motor, s.name, burning),
                                 lambda: unlit_motor(s.parts.motor, s.name, burning))
            masses.append(item)
            warnings.append(warning)
    motor = None if lit is None else kept((k_lit, "motor"), (lit.parts.motor, lit.name),
                                          lambda: replace(lit.parts.motor, owner=lit.name)) if many else lit.parts.motor
    return Rocket(name=name, **field, masses=tuple(masses), motor=motor,
                  recovery=stages[0].parts.recovery, drogue=stages[0].parts.drogue, warnings=tuple(warnings),
                  upper_motors=len(warnings),   # a warning per unlit motor
                  **_with_stages_reasons(common, stages),
                  unlit_motors=tuple(s.parts.motor for s in stages if s.parts.motor is not None and s is not lit))


def _alone(stage: Stage, number: int, n: int, name: str, common: dict, known: Known | None = None) -> Rocket:
    """One stage by itself (a spent booster), its fore end at 0; ``known``: the one made before of the same Stage."""
    if known is not None:
        found = known.alone.get(number)
        if found is not None and found[0] is stage and found[1:4] == (n, name, common):
            return found[4]
        rocket = _alone(stage, number, n, name, common)
        known.alone[number] = (stage, n, name, common, rocket)
        return rocket
    return shifted(replace(stage.parts, name=f"{name} ({stage.name}, stage {number} of {n}, alone)",
                           **_with_stages_reasons(common, [stage])), -stage.x0)


def _with_stages_reasons(common: dict, stages: list[Stage]) -> dict:
    """``common`` with the reasons of its ``incomplete`` followed by the ``stages``' own (``design.parts``': fin sets
    standing in one another's place)."""
    own = tuple(reason for s in stages for reason in s.parts.incomplete)
    # (once each: an exported design lists the reasons its own parts give again, a pod's place)
    return {**common, "incomplete": tuple(dict.fromkeys(common["incomplete"] + own))} if own else common


def _label(name: str, stages: list[Stage], k: int) -> str:
    upper = ", ".join(s.name for s in stages[:k])
    return f"{name} (stage{'s 1–' + str(k) if k > 1 else ' 1'} of {len(stages)}: {upper})"


def build(data: dict, file: str, base: Path, stage: int | None = None, motors: dict | None = None) -> Rocket:
    """Stages 1…``stage`` of a staged design file as one rocket (None: the whole stack)."""
    stages = read(data, file, base)
    n = len(stages)
    if stage is not None and not 1 <= stage <= n:
        raise InputError(file, "--stage", f"the design has {n} stage(s) "
                                          f"({', '.join(s.name for s in stages)}); give 1–{n}")
    k = n if stage is None else stage
    common = _common(data, file)
    stages = _with_motors(stages, motors, file, k, common["length_unit"])
    name = _name(data, file)
    return _together(stages[:k], name if k == n else _label(name, stages, k), common)


def stages(path: str | Path):
    """Each stage by itself from the top (its fore end at 0), and their events, as ``inputs/ork/load.stages``
    gives them (for ``design_writer.to_toml_staged``)."""
    path = Path(path)
    data = _read_toml(path, "design file")
    found = read(data, str(path), path.parent)
    name, common = _name(data, str(path)), _common(data, str(path))
    return ([_alone(s, k, len(found), name, common) for k, s in enumerate(found, 1)],
            [{"name": s.name, "separation": s.separation, "ignition": s.ignition} for s in found])


def stack(path: str | Path, motors: dict | None = None):
    """The staged flight's pieces, as ``inputs/ork/load.stack`` gives them: (phases, parts, events) with
    ``phases[k]`` stages 1…n−k, ``parts[k]`` stage n−k alone, ``events`` per stage from the top."""
    path = Path(path)
    return stack_of(_read_toml(path, "design file"), str(path), path.parent, motors)


def stack_of(data: dict, file: str, base: Path, motors: dict | None = None):
    """``stack`` of a design file's data (a sweep's variant of it), read as from ``file`` in folder ``base``."""
    if "stage" not in data:
        raise InputError(file, "stage", "a staged flight needs [[stage]] groups")
    stages, name, common = _read_all(data, file, base, motors)
    return _pieces(stages, _together(stages, name, common), name, common)


def _read_all(data: dict, file: str, base: Path, motors: dict | None,
              known: Known | None = None) -> tuple[list[Stage], str, dict]:
    """(every stage read, with ``motors`` replacing theirs; the design's name; its common tables). ``known``: the
    common tables and name a variant before read from the same top-level values, taken as read."""
    stages = read(data, file, base, known)
    top = None if known is None else (file, *(x for key, value in data.items() if key != "stage" for x in (key, value)))
    if top is not None and known.top is not None and _same(known.top[0], top):
        common, name = known.top[1]
        return _with_motors(stages, motors, file, len(stages), common["length_unit"]), name, common
    common = _common(data, file)
    stages = _with_motors(stages, motors, file, len(stages), common["length_unit"])
    name = _name(data, file)
    if top is not None:
        known.top = (top, (common, name))
    return stages, name, common


def _pieces(stages: list[Stage], whole: Rocket, name: str, common: dict, known: Known | None = None):
    """``stack_of``'s (phases, parts, events) of ``stages`` read, ``whole`` their stack (``phases[0]``)."""
    n = len(stages)
    phases = [whole] + [_upper(stages, k, _label(name, stages, k), common, known) for k in range(n - 1, 0, -1)]
    parts = [_alone(stages[k - 1], k, n, name, common, known) for k in range(n, 1, -1)]
    events = [{"name": s.name, "separation": s.separation, "ignition": s.ignition} for s in stages]
    return phases, parts, events


def _upper(stages: list[Stage], k: int, label: str, common: dict, known: Known | None) -> Rocket:
    """The upper configuration of stages 1…k (``_together``'s); ``known``: the very Rocket made before of the same
    stages (each the same object: a sweep's variant that leaves them alone), so what is kept on it (its drag build-up,
    its tables, its margins) is found by every variant of the chunk, as a spent stage's is (``_alone``)."""
    upper = tuple(stages[:k])
    if known is None:
        return _together(list(upper), label, common)
    found = known.upper.get(k)
    if found is not None and _same(found[0], upper) and found[1:3] == (label, common):
        return found[3]
    rocket = _together(list(upper), label, common, known)
    known.upper[k] = (upper, label, common, rocket)
    return rocket


def rocket_and_stack(data: dict, file: str, base: Path, known: Known | None = None):
    """(``design.from_dict(data, file, base=base)`` of a staged design's data, its error first as that one raises
    it; ``stack_of(data, file, base)`` with that very Rocket as ``phases[0]``, or the exception that stops it),
    read once: the configurations of stages 1…k are the ones ``from_dict(..., stage=k)`` reads (the same value),
    and the stack, its upper configurations and its spent stages share the parts read, so what is kept on one
    of them (a rocket's ``kept``, a fin set's numbers) is found by every view of it. ``known``: a sweep chunk's
    readings so far (``Known``: the stages a variant leaves as they were, and their spent stages, shared)."""
    _Table(data, "", file, TOP_KEYS, "m", "kg")   # from_dict's first reading, its errors first
    stages, name, common = _read_all(data, file, base, None, known)
    whole = _together(stages, name, common, known)   # ``build``'s, in its order
    try:
        return whole, _pieces(stages, whole, name, common, known)
    except Exception as exc:   # noqa: BLE001 — the staged flight's reading meets it again in its own place
        return whole, exc
