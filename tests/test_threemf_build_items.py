"""Every build item of a 3MF file is read, whatever its ``partnumber``: trimesh keyed the build by it, so three
items placing one fin object, each ``partnumber="fin"``, read as one fin (UNSTABLE −5.47 for the STL's
STABLE 2.62), and two whole rockets on the plate, both named after their STL, as one rocket (STABLE/GO).
"""
from __future__ import annotations

import json

import numpy as np
import pytest

import cadformats
from conftest import ROOT

ALPHA = ROOT / "meshes" / "alpha.stl"


def _alpha():
    from windtunnel.inputs.mesh import read
    return read.read(ALPHA)[0]


def _package(objects: list[np.ndarray], items: list[tuple[int, str, str]]) -> bytes:
    """A 3MF package of ``objects`` (triangles, ids 1…) placed by ``items`` (object id, partnumber, transform)."""
    resources = "".join(f'<object id="{k}" type="model">{cadformats._mesh_xml(*cadformats.indexed(tris))}</object>'
                        for k, tris in enumerate(objects, 1))
    build = "".join(f'<item objectid="{oid}" partnumber="{name}" transform="{place}"/>' for oid, name, place in items)
    model = (f'<?xml version="1.0" encoding="UTF-8"?>\n<model unit="millimeter" {cadformats.NAMESPACES}>'
             f"<resources>{resources}</resources><build>{build}</build></model>")
    return cadformats.package(model)


def _turned(degrees: float) -> str:
    """A turn about the rocket's axis (x), as a 3MF transform."""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return cadformats._transform(np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]]), np.zeros(3))


def _analysed(run_cli, path) -> dict:
    code, out, err = run_cli("analyze", path, "--material", "PLA", "--json")
    assert code == 0, err
    return json.loads(out)


def test_items_sharing_a_partnumber_are_each_a_fin(run_cli, tmp_path):
    """The alpha's body and one fin object placed three times, each item ``partnumber="fin"``: three fins
    and the STL's margin, as the same file without the partnumbers reads."""
    from windtunnel.inputs.mesh import read
    shells = cadformats.shells(_alpha())
    fin = next(s for s in shells if s[..., 1].min() > 11 and abs(s[..., 2]).max() < 2)     # the fin at roll 0
    body = np.concatenate([s for s in shells if s is not fin and len(s) > 12])
    path = tmp_path / "fin_items.3mf"
    path.write_bytes(_package([body, fin], [(1, "body", _turned(0))] +
                              [(2, "fin", _turned(angle)) for angle in (0, 120, 240)]))
    assert len(read.read(path)[0]) == len(body) + 3 * len(fin)
    got, stl = _analysed(run_cli, path), _analysed(run_cli, ALPHA)
    fins = [c for c in got["components"] if c["kind"] == "fins"]
    assert len(fins) == 1 and fins[0]["count"] == 3
    assert got["launch"]["margin_cal"] == pytest.approx(stl["launch"]["margin_cal"], abs=0.01)


def test_two_rockets_with_one_partnumber_are_two_bodies(run_cli, tmp_path):
    """Two alphas side by side on the plate, both items named after the STL: two bodies, which the README
    says is no one rocket (incomplete), not one rocket STABLE."""
    path = tmp_path / "two.3mf"
    beside = cadformats._transform(np.eye(3), np.array([0.0, 150.0, 0.0]))
    path.write_bytes(_package([_alpha()], [(1, "alpha.stl", _turned(0)), (1, "alpha.stl", beside)]))
    got = _analysed(run_cli, path)
    assert got["verdict"] == "incomplete" and "two bodies side by side" in got["reason"]
