"""The built-in material table (materials.py, "as used by OpenRocket's material database") against the densities
OpenRocket itself saved for its database's materials in the reference .ork files: each material there that carries
one of its database's groups (Woods, PaperProducts, Plastics, …; "Custom" is a user's own) and whose name the table
reads has the table's density. A design file's "cardboard" was pinned before only by windtunnel's own margins
(test_formulas_findings: "0.89 cal, not 1.09"), which would have pinned a wrong density as well."""
from __future__ import annotations

from pathlib import Path

import pytest

from windtunnel import materials
from windtunnel.inputs.ork import container

DATA = Path(__file__).parent / "data" / "ork"


def _database_materials():
    """{name: (density kg/m³, group)} of the bulk materials with an OpenRocket database group in the reference files."""
    found = {}
    for path in sorted(DATA.rglob("*.ork")):
        for el in container.parse(path).iter("material"):
            group = el.get("group")
            if el.get("type") == "bulk" and group and group != "Custom":
                found.setdefault(el.text.strip(), set()).add((float(el.get("density")), group))
    return found


def test_the_table_has_openrockets_density_for_each_of_its_database_materials():
    saved = _database_materials()
    compared = []
    for name, entries in saved.items():
        table = materials.known(name)
        if table is None:
            continue
        for density, group in entries:
            assert materials.density(name) == pytest.approx(density, rel=1e-9), (name, group, table)
        compared.append(table)
    assert {"balsa", "cardboard", "delrin", "polystyrene"} <= set(compared), saved
