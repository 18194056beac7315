"""Run the windtunnel CLI from a checkout: ``python cli.py analyze examples/alpha.toml``."""
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "src"))


NEEDS = (3, 11)   # pyproject's requires-python: tomllib (PEP 680) is in the standard library from 3.11


def _too_old(version):
    """The one line for a Python older than windtunnel needs, else None (an older one met `import tomllib`
    and printed a traceback, "internal error (a bug in windtunnel …)"; this file keeps to syntax it reads)."""
    if tuple(version[:2]) >= NEEDS:
        return None
    return ("windtunnel: needs Python {}.{} or later, and this is {}: make the virtual environment with a newer "
            "one (python3.11 -m venv .venv, ...)".format(NEEDS[0], NEEDS[1], ".".join(map(str, version[:3]))))


def _missing(exc: ModuleNotFoundError) -> None:
    """A dependency that is not installed: one line on how to install them, not a traceback."""
    name = (exc.name or "").split(".")[0]
    if not name or name == "windtunnel":
        raise exc
    here = Path(__file__).resolve().parent
    if sys.prefix != sys.base_prefix:   # in a virtual environment: pip installs into it
        how = "into this virtual environment with `python -m pip install -e .`"
    else:   # the system's Python: recent Debian, Ubuntu and Homebrew ones refuse pip there (PEP 668)
        make = (r"python -m venv .venv && .venv\Scripts\activate" if os.name == "nt"
                else "python3 -m venv .venv && . .venv/bin/activate")
        how = f"in a virtual environment, as the README begins: `{make} && pip install -e .`"
    sys.exit(f"windtunnel: the package {name!r} is not installed; install windtunnel's dependencies {how} in {here}")


if __name__ == "__main__":
    if _too_old(sys.version_info):
        sys.exit(_too_old(sys.version_info))
    try:
        from windtunnel.cli import main
        main()
    except ModuleNotFoundError as exc:
        _missing(exc)
