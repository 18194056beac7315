"""Options and helpers shared by the commands."""
from __future__ import annotations

import json
import math
from importlib import resources
from pathlib import Path

import click

from .. import units
from ..errors import InputError


def default_design() -> Path:
    return Path(str(resources.files("windtunnel") / "data" / "examples" / "alpha.toml"))


def resolve_design(design: str | None) -> Path:
    """The design path, or the bundled Alpha-like example (announced on stderr)."""
    if design:
        return Path(design)
    path = default_design()
    click.echo(f"windtunnel: no design given; analysing the bundled example {path.name}", err=True)
    return path


def parse_length(value: str | None, option: str, default_unit: str) -> float | None:
    """A CLI length such as "221 mm" (a bare number is in the design's own length unit)."""
    if value is None:
        return None
    try:
        number = float(value)
    except ValueError:
        try:
            return units.parse(value, "length", default_unit)
        except units.UnitError as exc:
            raise InputError("", option, str(exc)) from None
    return number * units.LENGTH[default_unit]


def to_json(data) -> str:
    """JSON with NaN/inf as null (strict JSON has no NaN) and numpy scalars as numbers."""
    def clean(v):
        if isinstance(v, dict):
            return {k: clean(x) for k, x in v.items()}
        if isinstance(v, (list, tuple)):
            return [clean(x) for x in v]
        if hasattr(v, "item") and not isinstance(v, (str, bytes)):
            v = v.item()
        if isinstance(v, float) and not math.isfinite(v):
            return None
        return v
    return json.dumps(clean(data), indent=2, ensure_ascii=False)
