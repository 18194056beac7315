"""windtunnel: a virtual wind tunnel and stability analyser for model rockets.

    >>> import windtunnel
    >>> rocket = windtunnel.load("examples/alpha.toml")
    >>> result = windtunnel.analyze(rocket, mach=0.3)
    >>> result.verdict, result.launch_margin.calibers

The names below are imported on first use, so ``windtunnel --help`` does not pay for numpy.
"""
from __future__ import annotations

import importlib

__version__ = "0.1.0"

_EXPORTS = {
    "load": "windtunnel.inputs", "analyze": "windtunnel.analysis", "Analysis": "windtunnel.analysis",
    "InputError": "windtunnel.errors", "Rocket": "windtunnel.model", "BodySegment": "windtunnel.model",
    "FinSet": "windtunnel.model", "MassItem": "windtunnel.model", "Motor": "windtunnel.model",
    "MotorMount": "windtunnel.model", "Recovery": "windtunnel.model", "Structure": "windtunnel.model",
    "LaunchLug": "windtunnel.model", "fly": "windtunnel.flight.trajectory",
}
__all__ = [*_EXPORTS, "__version__"]


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'windtunnel' has no attribute {name!r}")
