"""Inputs: every file format becomes the same ``Rocket``."""
from __future__ import annotations

from pathlib import Path

from ..errors import InputError
from ..model import Rocket

MESH_SUFFIXES = {".stl", ".obj", ".ply", ".3mf", ".off", ".glb", ".gltf"}


def load(path: str | Path, **options) -> Rocket:
    """Read a design file (.toml), a mesh (.stl, …) or an OpenRocket file (.ork) into a ``Rocket``.

    ``options`` go to the mesh reader (units, axis, nose, material, density, …).
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if not path.exists():
        raise InputError(str(path), "", "no such file")
    if suffix == ".toml":
        from . import design
        return design.load(path)
    if suffix in MESH_SUFFIXES:
        from . import stl
        return stl.load(path, **options)
    if suffix == ".ork":
        from . import ork
        return ork.load(path)
    raise InputError(str(path), "", f"unknown file type {suffix!r} (expected .toml, .stl or .ork)")
