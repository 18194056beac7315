"""Built-in material densities, kg/m³.

Bulk densities as used by OpenRocket's material database (OpenRocket 15.03 `Databases.java`) and
typical manufacturers' data for 3D-printing filaments.
"""
from __future__ import annotations

DENSITY = {
    "balsa": 170.0,
    "basswood": 500.0,
    "birch": 670.0,
    "birch plywood": 630.0,
    "plywood": 630.0,
    "spruce": 450.0,
    "cardboard": 680.0,
    "kraft phenolic": 950.0,
    "paper": 820.0,
    "fibreglass": 1850.0,
    "fiberglass": 1850.0,
    "carbon fibre": 1780.0,
    "carbon fiber": 1780.0,
    "blue tube": 1300.0,
    "pla": 1240.0,
    "abs": 1040.0,
    "petg": 1270.0,
    "nylon": 1150.0,
    "polystyrene": 1050.0,
    "polycarbonate": 1200.0,
    "acrylic": 1190.0,
    "pvc": 1390.0,
    "styrofoam": 30.0,
    "depron": 40.0,
    "aluminium": 2700.0,
    "aluminum": 2700.0,
    "brass": 8600.0,
    "steel": 7850.0,
    "titanium": 4500.0,
}


def density(name: str) -> float:
    """Density of a named material; KeyError if unknown."""
    return DENSITY[name.strip().lower()]
