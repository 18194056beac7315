"""Whether a design flies staged, and the staged flight's pieces, from a design file or an ``.ork`` alike."""
from __future__ import annotations

from pathlib import Path


def flies_staged(path: Path, config: str | None = None) -> bool:
    """A design file of more than one ``[[stage]]``, or an .ork whose motor configuration ``config`` (None: its
    default) has motors in more than one stage."""
    if path.suffix.lower() == ".toml" and path.is_file():
        from .design_stages import count
        return count(path) > 1
    if path.suffix.lower() != ".ork":
        return False
    from .ork import container
    from .ork.load import flown_stages
    from .ork.motor import configurations, motor_configuration
    from .ork.read import Reader
    root = container.parse(path)
    reader = Reader(str(path))
    reader.warnings = []
    chosen = motor_configuration(reader, root.find("rocket"), config)
    found = next((c for c in configurations(root.find("rocket")) if c["id"] == chosen), None)
    flown = flown_stages(root, config)   # a stage the configuration switches off does not fly
    if found is None:
        return False
    lit = [s for s in found["motor_stages"] if s <= flown]
    return len(lit) > 1 or any(k > 1 and drops_alone(root, k, chosen, path) for k in lit)


def drops_alone(root, k: int, config: str | None, path: Path) -> bool:
    """Whether stage ``k`` (from the nose, 2 or more) separates by its own motor's events (OpenRocket
    StageSeparationConfiguration: at launch, its motor's burnout or ejection charge) and not only when the stage
    above lights: with no motor above, OpenRocket still drops it there and the stages above coast on alone."""
    from .ork.staging import stage_events_of
    stages = [s for s in root.find("rocket").find("subcomponents") if s.tag == "stage"]
    return stage_events_of(stages[k - 1], config, str(path))[0] in ("launch", "burnout", "ejection")


def stack(path: Path, config: str | None = None, motors: dict | None = None):
    """The staged flight's pieces (phases, parts, events: ``flight/staging.fly_staged``'s) of a design file or an
    .ork in its motor configuration ``config``; ``motors``: motors replacing some stages' by stage number."""
    if path.suffix.lower() == ".toml":
        from .design_stages import stack as of_design
        return of_design(path, motors)
    from .ork.load import stack as of_ork
    return of_ork(path, config, motors)
