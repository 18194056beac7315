"""The stability of each flight configuration of a multi-stage .ork or design file: the full stack, then each
upper stage after separation (stages 1…k from the nose, as ``--stage k`` loads them), for ``analyze`` and ``report``."""
from __future__ import annotations

from .common import load_input, resolve_design


def stage_count(design, inputs) -> int:
    """How many stages an .ork or a design file has (1 for a mesh, or when --stage already picks a
    configuration)."""
    path = resolve_design(design)
    if inputs.get("stage"):
        return 1
    if path.suffix.lower() == ".toml" and path.is_file():
        from ..inputs.design_stages import count
        return max(count(path), 1)
    if path.suffix.lower() != ".ork":
        return 1
    from ..inputs.ork import container
    subs = container.parse(path).find("rocket").find("subcomponents")
    return sum(1 for s in ([] if subs is None else subs) if s.tag == "stage")


def flight_configurations(design, inputs, motor_specs, analyse, full=None) -> list:
    """[(label, Analysis)] from the full stack to stage 1 alone; ``analyse(rocket)`` → Analysis; ``full``:
    the full stack's Analysis when already made. Empty for a single-stage design."""
    n = stage_count(design, inputs)
    if n < 2:
        return []
    out = []
    for k in range(n, 0, -1):
        if k == n and full is not None:
            out.append(("full stack", full))
            continue
        _, rocket = load_input(design, **{**inputs, "stage": k if k < n else None}, motor_specs=motor_specs)
        label = "full stack" if k == n else f"stages 1–{k} after separation" if k > 1 else \
            "stage 1 after separation"
        out.append((label, analyse(rocket)))
    return out


def static(mach: float, min_margin: float, max_margin: float):
    """The analysis of an upper-stage configuration: static (launch = its ignition), no flight from a rail."""
    def analyse(rocket):
        from .. import analyze
        from ..stability import Thresholds
        return analyze(rocket, mach=mach, thresholds=Thresholds(0.0, min_margin, max_margin))
    return analyse


def to_dict(configs) -> list[dict]:
    return [{"configuration": label, "name": a.rocket.name, "stages": len(configs) - i,
             "motor": a.rocket.motor.motor.designation if a.rocket.motor else None,
             "launch_mass": a.launch.mass, "launch_cg": a.launch.cg, "cp": a.aero.cp,
             "launch_margin_cal": a.launch_margin.calibers, "burnout_margin_cal": a.burnout_margin.calibers,
             "verdict": a.verdict} for i, (label, a) in enumerate(configs)]


def render(configs) -> str:
    lines = ["Flight configurations (stability of each; an upper stage's \"launch\" is its ignition)",
             f"  {'configuration':<32}{'motor':<10}{'mass':>9}{'CG':>9}{'CP':>9}{'launch':>9}{'burnout':>9}  verdict",
             f"  {'':<32}{'':<10}{'g':>9}{'mm':>9}{'mm':>9}{'cal':>9}{'cal':>9}"]
    for row in to_dict(configs):
        lines.append(f"  {row['configuration']:<32}{row['motor'] or '—':<10}{row['launch_mass'] * 1000:>9.1f}"
                     f"{row['launch_cg'] * 1000:>9.1f}{row['cp'] * 1000:>9.1f}{row['launch_margin_cal']:>9.2f}"
                     f"{row['burnout_margin_cal']:>9.2f}  {row['verdict']}")
    return "\n".join(lines)
