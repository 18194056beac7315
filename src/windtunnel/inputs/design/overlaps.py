"""Parts given twice: a table pasted twice (a body tube, a lug, a fin set in the very place of another) refused;
sets standing partly in one another's place named for ``Rocket.incomplete``.
"""
from __future__ import annotations

from dataclasses import replace

from ... import fin_overlap, pod_place, tube_pod_overlap, units
from ...errors import InputError


def overlaps(fins: tuple, tube_fins: tuple, pods: tuple, file: str, where: str, body: tuple,
             unit: str) -> tuple[str, ...]:
    """``parts``' refusal of sets in one another's very place, and its reasons for ``Rocket.incomplete`` of those
    standing partly in one another's place (fin sets, a pod's, tube fins and pods) and of pods off or in the
    ``body`` (pod_place.py; ``unit``: the file's length unit, its words')."""
    return _fins_apart(fins, file, f"{where}fins") + \
        sum((_fins_apart(pod.fins, file, f"{where}pod[{k}].fins") for k, pod in enumerate(pods)), ()) + \
        _tubes_pods_apart(tube_fins, pods, file, where) + \
        pod_place.reasons(body, pods, unit)   # pods off or in the body


# How a design file's sets standing in one another's place are named (``_apart``): what is in the same place, the
# words for the set and for how they cross, and how to part them
_APART_WORDS = {
    "fins": ("position, count and roll", "fin set", "their roots overlap along the body, at the same count and roll",
             "roll one set apart"),
    "tubes": (tube_pod_overlap.PLACE["tubes"], "set", "each crosses one of them where they overlap along the body",
              "move or roll one set apart"),
    "pods": (tube_pod_overlap.PLACE["pods"], "set", "each crosses one of them where they overlap along the body",
             "move or roll one set apart"),
}


def _lugs_apart(lugs: tuple, file: str, where: str) -> None:
    """Refuse a ``[[lug]]`` in the very place of another of its kind and size (whatever its name): a table pasted
    twice, whose mass and drag would be counted twice. Two guides cannot stand there: the model has every guide on
    the one line the rail runs along."""
    seen: dict = {}
    for j, lug in enumerate(lugs):
        i = seen.setdefault(replace(lug, name=""), j)
        if i != j:
            word = "rail button" if lug.kind == "button" else "lug"
            raise InputError(file, f"{where}[{j}]", f"the same {word} as {where}[{i}] (same position, size and "
                                                    f"material): a table pasted twice? Give each {word} once")


def _fins_apart(fins, file: str, where: str) -> tuple[str, ...]:
    """Refuse a fin set in the very place of another (the same count and roll, the roots overlapping along the
    body: a table pasted twice, whose fins Barrowman's sum would count twice); for ``Rocket.incomplete``, why fin
    sets of which only some fins stand in one another's place cannot be summed (fin_overlap.py)."""
    return _apart(fins, fin_overlap.overlaps(fins), "fins", file, where, fin_overlap.sentence)


def _tubes_pods_apart(tube_fins, pods, file: str, where: str) -> tuple[str, ...]:
    """As ``_fins_apart`` for tube fin sets and pod sets (tube_pod_overlap.py: a tube crossing another's, a pod's
    body another's)."""
    def sentence(part):
        return lambda sets, o, label: tube_pod_overlap.sentence(sets, o, label, part)
    return _apart(tube_fins, tube_pod_overlap.tube_overlaps(tube_fins), "tubes", file, f"{where}tube_fins",
                  sentence("tubes")) + \
        _apart(pods, tube_pod_overlap.pod_overlaps(pods), "pods", file, f"{where}pod", sentence("pods"))


def _apart(sets, found, part: str, file: str, where: str, sentence) -> tuple[str, ...]:
    """Refuse the first of ``found`` (the ``sets``' overlaps) that is a set in the very place of another; the
    others' reasons (``sentence``) for ``Rocket.incomplete``. ``part`` names the members in ``_APART_WORDS``."""
    place, unit, crossing, parting = _APART_WORDS[part]
    for o in found:
        if o.whole:
            first = f"{where}[{o.first}]"
            raise InputError(file, f"{where}[{o.second}]", (
                f"the same {part} as {first} (same {place}): a table pasted twice? Give each {unit} once" if o.same
                else f"in the place of {first}'s {part} ({crossing}): a table pasted twice, then edited? Give each "
                     f"{unit} once, or {parting}"))
    return tuple(sentence(sets, o, lambda k: f"{where}[{k}]") for o in found)


def _tubes_apart(raw: list, body: list, tables, file: str, where: str) -> None:
    """Refuse a body tube written just as the one before it, name and all: a ``[[component]]`` pasted twice (the
    Big Bertha's 522 mm tube twice read a 1144 mm rocket, GO at 8.27 cal), as a pasted fin set or lug is. Two tubes
    of one size joined are built: named apart, they are read as written."""
    for j in range(1, len(raw)):
        if raw[j] == raw[j - 1] and body[j].kind == "body":
            u = tables[j].length_unit
            def said(m: float) -> str:
                return f"{units.to(m, u):.4g} {u}"
            raise InputError(file, f"{where}component[{j}]", (
                f"the same body tube as {where}component[{j - 1}] before it (same length, diameter, wall and "
                f"material): a table pasted twice? With both the rocket is {said(body[-1].x1 - body[0].x0)} long, "
                f"{said(body[j].length)} longer than with one. Give it once; two tubes of one size joined: give "
                "each its own name"))
