"""Findings on parts apart from a real mesh's body: a loose lug a mm or two off a stepped body (inside the widest
part's radius), a nose pulled a few mm off its tube, an exploded assembly named once."""
from __future__ import annotations

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

from test_realmesh import REAL, needs_real


def _with_lug(tmp_path, gap):
    """EP-R1 with a loose launch lug (ID 4.2, OD 5.6, 20 long) ``gap`` mm off its 22.6 mm hull, at 255.6–275.6 mm
    from the nose tip: inside the 25 mm payload tube's radius."""
    import trimesh
    from windtunnel.inputs.mesh import read
    lug = trimesh.creation.annulus(r_min=2.1, r_max=2.8, height=20, sections=32)
    lug.apply_translation([0.0, -(11.3 + 2.8 + gap), 0.0])
    path = tmp_path / f"lug{gap}.stl"
    tris = read.read(REAL / "epr1_sestava.stl")[0]
    path.write_bytes(meshing.stl_bytes(np.concatenate([tris, np.asarray(lug.triangles, np.float32)])))
    return windtunnel.load(path, material="PLA")


@needs_real
@pytest.mark.parametrize("gap", [1.0, 2.0])
def test_a_loose_lug_inside_the_widest_radius_is_no_part_of_the_rocket(tmp_path, gap):
    """Only shells outside the body's widest radius were looked at: a lug 1 mm off EP-R1's 22.6 mm hull (12.3 mm
    from the axis, under the 25 mm payload's 12.5) was read as a protrusion of the rocket, STABLE. The body's
    radius where the lug stands is asked now: a separate part, its gap named."""
    rocket = _with_lug(tmp_path, gap)
    assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
    (reason,) = [r for r in rocket.incomplete if r.startswith("a separate part beside the rocket touches no other (")]
    said = float(reason.split("from the nose tip, ")[1].split(" mm from the nearest")[0])
    assert abs(said - gap) <= 0.05, reason


@needs_real
def test_a_lug_touching_the_body_is_still_part_of_the_rocket(tmp_path):
    """The same lug standing on the hull (no air): a protrusion of the rocket, read whole."""
    rocket = _with_lug(tmp_path, 0.0)
    assert rocket.mesh.info["kind"] == "whole", rocket.incomplete
    assert not rocket.incomplete
