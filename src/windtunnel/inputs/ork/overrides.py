"""OpenRocket's mass and CG overrides, applied to the parts already mapped.

A part is referred to by ``(kind, index)`` into the mapper's lists (``seg``, ``fin``, ``lug``, ``mass``, ``tube``), so
an override can rescale a component's own parts or its whole subtree after they are built.
"""
from __future__ import annotations

from dataclasses import replace

from ... import mass as mass_mod
from ...model import MassItem
from .read import flag, name_of


def mass_part(item: MassItem) -> mass_mod.Part:
    return mass_mod.Part(item.name, "mass", item.mass, item.x, item.inertia)


def read(m, el) -> tuple[float | None, float | None, bool, bool]:
    """(mass, CG from the component's fore end, mass covers subcomponents, CG covers subcomponents)."""
    mass = m.number(el, "overridemass")
    cg = m.number(el, "overridecg")
    legacy = flag(el, "overridesubcomponents")
    sub_mass = flag(el, "overridesubcomponentsmass", legacy)
    sub_cg = flag(el, "overridesubcomponentscg", legacy)
    if mass is not None and mass < 0:
        raise m.error(el, "overridemass", f"must be ≥ 0 (got {mass:g} kg)")
    return mass, cg, sub_mass, sub_cg


def refs_since(m, mark) -> list[tuple[str, int]]:
    """The parts added since ``mark`` (``m.out.mark()``)."""
    s0, f0, l0, m0, t0 = mark
    out = m.out
    return ([("seg", i) for i in range(s0, len(out.segments))]
            + [("tube", i) for i in range(t0, len(out.tube_fins))]
            + [("fin", i) for i in range(f0, len(out.fins))]
            + [("lug", i) for i in range(l0, len(out.lugs))]
            + [("mass", i) for i in range(m0, len(out.masses))])


def _part(m, ref) -> mass_mod.Part:
    kind, i = ref
    if kind == "seg":
        return mass_mod.body_part(m.out.segments[i])
    if kind == "fin":
        return mass_mod.fin_part(m.out.fins[i])
    if kind == "lug":
        return mass_mod.lug_part(m.out.lugs[i])
    if kind == "tube":
        return mass_mod.tube_fin_part(m.out.tube_fins[i])
    return mass_part(m.out.masses[i])


def _set(m, ref, mass: float, cg: float) -> None:
    kind, i = ref
    lists = {"seg": m.out.segments, "fin": m.out.fins, "lug": m.out.lugs, "tube": m.out.tube_fins}
    if kind in lists:
        item = lists[kind][i]
        lists[kind][i] = replace(item, structure=replace(item.structure, mass=mass, cg=cg))
    else:
        item = m.out.masses[i]
        scale = mass / item.mass if item.mass > 0 else 0.0
        m.out.masses[i] = MassItem(item.name, mass, cg, item.inertia * scale)   # origin: the override's, given


def _centre(parts) -> mass_mod.MassProperties:
    """The parts' combined mass and CG; parts with no mass (a tube of zero wall, a coupler of zero
    thickness) at the middle of their own CGs, which are their geometric middles, as OpenRocket's
    SymmetricComponent and RingComponent put a volumeless component's CG at half its length."""
    total = mass_mod.combine(parts)
    if total.mass > 0 or not parts:
        return total
    return mass_mod.MassProperties(0.0, sum(p.cg for p in parts) / len(parts), 0.0)


def _retarget(m, refs, mass: float | None, cg: float | None) -> None:
    """Scale and shift a group of parts so that together they have ``mass`` at ``cg``."""
    if not refs:
        return
    parts = [_part(m, r) for r in refs]
    total = _centre(parts)
    mass = total.mass if mass is None else mass
    cg = total.cg if cg is None else cg
    if total.mass <= 0:
        _set(m, refs[0], mass, cg)
        return
    scale, shift = mass / total.mass, cg - total.cg
    for r, p in zip(refs, parts):
        _set(m, r, p.mass * scale, p.cg + shift)


def apply(m, el, x0: float, own: list, subtree: list) -> None:
    """OpenRocket's overrides: the component's own mass/CG, or (``overridesubcomponents…``) its subtree's,
    the override acting at the subtree's computed CG unless the CG is overridden too."""
    if el.find("overridecd") is not None:   # OpenRocket 22.02+: a drag coefficient typed in for the part
        cd = el.findtext("overridecd", "").strip()[:20]
        m.say(f"{name_of(el)}: its drag coefficient override (<overridecd> {cd}) is not used: windtunnel builds "
              "each part's drag itself, so a flight's drag is not OpenRocket's")
    mass, cg, sub_mass, sub_cg = read(m, el)
    if mass is None and cg is None:
        return
    x_cg = None if cg is None else x0 + cg      # OpenRocket's override CG is from the component's fore end
    _retarget(m, own, None if sub_mass else mass, None if sub_cg else x_cg)
    if not ((sub_mass and mass is not None) or (sub_cg and x_cg is not None)):
        return
    total = _centre([_part(m, r) for r in subtree])
    target_m = mass if sub_mass and mass is not None else total.mass
    target_x = x_cg if sub_cg and x_cg is not None else total.cg
    rest = mass_mod.combine([_part(m, r) for r in subtree if r not in own])
    own_m = target_m - rest.mass
    if not own or own_m < 0:
        if own:
            m.warnings.append(f"{name_of(el)}: mass override {1000 * target_m:.1f} g is lighter than its "
                              "subcomponents; all of them scaled to match")
        _retarget(m, subtree, target_m, target_x)
        return
    own_x = (target_m * target_x - rest.moment) / own_m if own_m > 1e-12 else target_x
    _retarget(m, own, own_m, own_x)


def ignore_rocket_level(m, rocket_el) -> None:
    mass, cg, _, _ = read(m, rocket_el)
    if mass is not None or cg is not None:
        m.warnings.append("rocket-level mass/CG override ignored (override the stages or components instead)")
