"""A multi-stage design's flight configurations, each judged as analyze judges the whole."""
from __future__ import annotations

from ..motor_choice import stage_of
from .load import load_input, resolve_design


def stage_count(design, inputs) -> int:
    """How many stages an .ork or a design file has (1 for a mesh, or when --stage already picks a
    configuration)."""
    from ..inputs import stage_count as count
    return 1 if inputs.get("stage") else count(resolve_design(design), inputs.get("config"))


def flight_configurations(design, inputs, motor_specs, analyse, full=None) -> list:
    """[(label, Analysis)] from the full stack to stage 1 alone (``configurations.each``), each configuration
    read with the command's input options; empty for a single-stage design."""
    from .. import configurations
    n = stage_count(design, inputs)

    def load_stage(k):   # stages 1…k: the --motor of a stage below them is not theirs
        specs = [spec for spec in motor_specs or () if stage_of(spec) <= k]
        return load_input(design, **{**inputs, "stage": k if k < n else None}, motor_specs=specs)[1]
    return configurations.each(n, load_stage, analyse, full)

