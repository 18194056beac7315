"""windtunnel: a virtual wind tunnel and stability analyser for model rockets.

    >>> import windtunnel
    >>> rocket = windtunnel.load("examples/alpha.toml")
    >>> result = windtunnel.analyze(rocket, mach=0.3)
    >>> print(result.verdict, round(result.launch_margin.calibers, 2))   # the margins' verdict; calibers
    stable 1.63
    >>> windtunnel.assess(rocket).ready                  # go / no-go: the checks analyze prints
    'go'
    >>> round(windtunnel.pivot(rocket).low_alpha.cp, 3)  # the emulated pivot experiment: m from the nose tip
    0.215
    >>> round(windtunnel.fly(rocket).apogee.altitude)    # m
    379

The files: ``windtunnel.report(rocket, "report.pdf")`` (returns the page count), ``demo()``, ``worksheet()``,
``export()``, each with its example in its docstring.

Every result's ``to_dict()`` holds plain Python numbers. The names below are imported on first use,
so ``windtunnel --help`` does not pay for numpy.
"""
import importlib as _importlib   # (private: dir(windtunnel) lists the API alone)

__version__ = "0.1.0"

_EXPORTS = {
    "load": "windtunnel.api", "analyze": "windtunnel.api", "Analysis": "windtunnel.analysis",
    "assess": "windtunnel.api", "fly": "windtunnel.api", "report": "windtunnel.api", "demo": "windtunnel.api",
    "worksheet": "windtunnel.api", "export": "windtunnel.api", "to_json": "windtunnel.api",
    "InputError": "windtunnel.errors", "UnitWarning": "windtunnel.errors",
    "Rocket": "windtunnel.model", "BodySegment": "windtunnel.model",
    "FinSet": "windtunnel.model", "MassItem": "windtunnel.model", "Motor": "windtunnel.model",
    "MotorMount": "windtunnel.model", "Recovery": "windtunnel.model", "Structure": "windtunnel.model",
    "LaunchLug": "windtunnel.model", "Launch": "windtunnel.flight.rail", "Wind": "windtunnel.flight.wind",
    "Atmosphere": "windtunnel.flight.atmosphere",
}
# windtunnel.pivot is the pivot module itself, callable: windtunnel.pivot(rocket) runs the experiment.
_MODULES = ("pivot",)
__all__ = [*_EXPORTS, *_MODULES, "__version__"]


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(_importlib.import_module(_EXPORTS[name]), name)
    if name in _MODULES:
        return _importlib.import_module(f"windtunnel.{name}")
    raise AttributeError(f"module 'windtunnel' has no attribute {name!r}")


def __dir__() -> list[str]:
    """The API (``__all__``): not the submodules loaded so far, nor the names this module imports."""
    return sorted(__all__)
