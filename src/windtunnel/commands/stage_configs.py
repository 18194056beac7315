"""The stability of each flight configuration of a multi-stage .ork or design file: the full stack, then each
upper stage after separation (stages 1…k from the nose, as ``--stage k`` loads them), for ``analyze`` and ``report``."""
from __future__ import annotations


def to_dict(configs) -> list[dict]:
    """One row per configuration; an incomplete one's numbers null where analyze --json has them null (no margin,
    nor a missing mass's CG, nor a part's CP as the rocket's: ``analysis.without_unassessed``)."""
    from ..analysis import without_unassessed
    return [without_unassessed({
        "configuration": label, "name": a.rocket.name, "stages": len(configs) - i,
        "motor": a.rocket.motor.motor.designation if a.rocket.motor else None,
        "launch_mass": a.launch.mass, "launch_cg": a.launch.cg, "cp": a.aero.cp,
        "launch_margin_cal": a.launch_margin.calibers, "burnout_margin_cal": a.burnout_margin.calibers,
        # (the stack's boost, and the last upper stage's own burn in the staged flight: checks.with_configurations)
        "max_mach": _at(a, "max_mach", "mach"), "at_max_mach_margin_cal": _at(a, "max_mach", "margin_cal"),
        "at_max_q_margin_cal": _at(a, "max_q", "margin_cal"),
        "verdict": a.verdict}, a.rocket) for i, (label, a) in enumerate(configs)]


def _at(a, point: str, key: str) -> float | None:
    """``key`` of the Analysis' max-Mach or max-q ``point`` where its burn was flown; None where it was not."""
    found = a.extras.get(point)
    return found.get(key) if found else None


def _cell(value: float | None, digits: int, scale: float = 1.0) -> str:
    """A number of the table, nine wide; "—" for one not assessed."""
    return f"{'—' if value is None else f'{value * scale:.{digits}f}':>9}"


def render(configs) -> str:
    lines = ["Flight configurations (stability of each; an upper stage's \"launch\" is its ignition)",
             f"  {'configuration':<32}{'motor':<10}{'mass':>9}{'CG':>9}{'CP':>9}{'launch':>9}{'burnout':>9}  verdict",
             f"  {'':<32}{'':<10}{'g':>9}{'mm':>9}{'mm':>9}{'cal':>9}{'cal':>9}"]
    for row in to_dict(configs):
        lines.append(f"  {row['configuration']:<32}{row['motor'] or '—':<10}"
                     + "".join(_cell(row[k], 1, 1000) for k in ("launch_mass", "launch_cg", "cp"))
                     + "".join(_cell(row[k], 2) for k in ("launch_margin_cal", "burnout_margin_cal"))
                     + f"  {row['verdict']}")
    return "\n".join(lines)
