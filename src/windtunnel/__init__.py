"""windtunnel: a virtual wind tunnel and stability analyser for model rockets.

    >>> import windtunnel
    >>> rocket = windtunnel.load("examples/alpha.toml")
    >>> result = windtunnel.analyze(rocket, mach=0.3)
    >>> result.verdict, result.launch_margin.calibers
"""
from __future__ import annotations

from .analysis import Analysis, analyze
from .errors import InputError
from .inputs import load
from .model import BodySegment, FinSet, MassItem, Motor, MotorMount, Recovery, Rocket, Structure

__version__ = "0.1.0"
__all__ = ["load", "analyze", "Analysis", "InputError", "Rocket", "BodySegment", "FinSet", "MassItem",
           "Motor", "MotorMount", "Recovery", "Structure", "__version__"]
