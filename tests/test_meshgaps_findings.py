"""Findings on parts apart from a real mesh's body: a loose lug a mm or two off a stepped body (inside the widest
part's radius), a nose pulled a few mm off its tube, an exploded assembly named once."""
from __future__ import annotations

from pathlib import Path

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


def _dom_nose_pulled(tmp_path, pull):
    """dom_rocket_seated (Y-up, nose +y) with its nose shell moved ``pull`` mm off along the axis."""
    import trimesh
    dom = trimesh.load(REAL / "dom_rocket_seated.stl")
    parts = dom.split(only_watertight=False)
    nose = max(range(len(parts)), key=lambda i: parts[i].bounds[1][1])
    parts[nose].apply_translation([0.0, pull, 0.0])
    path = tmp_path / f"nose{pull}.stl"
    path.write_bytes(meshing.stl_bytes(np.asarray(trimesh.util.concatenate(parts).triangles, np.float32)))
    return windtunnel.load(path, material="PETG")


@needs_real
def test_a_nose_pulled_far_off_quotes_the_air_outside_it(tmp_path):
    """dom's nose pulled 8 mm off: the exploded message quoted 0.407 mm of air (its closest sector's, a ridge's),
    less the further the nose was pulled; the air outside all round is 8.25 mm (8 mm and its 0.25 mm fit)."""
    rocket = _dom_nose_pulled(tmp_path, 8.0)
    assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
    assert any("the parts stand apart along the axis (8.25 mm of air between two shells" in r
               for r in rocket.incomplete), rocket.incomplete


@needs_real
def test_a_nose_short_of_home_read_as_a_relief_is_said(tmp_path):
    """dom's nose pulled 3 mm off: 3.25 mm of air outside, under the 4 mm relief a 49.6 mm body's seated joint
    may have, read in place, and nothing said. It is read so still, and a warning names the air."""
    rocket = _dom_nose_pulled(tmp_path, 3.0)
    assert rocket.mesh.info["kind"] == "whole", rocket.incomplete
    assert any(w.startswith("a joint at x = ") and "has 3.25 mm of air outside all round" in w
               and "read as a relief" in w for w in rocket.warnings), rocket.warnings


@needs_real
def test_an_exploded_assemblys_protrusions_are_said_once(tmp_path):
    """dom_rocket_seated's four shells laid 40 mm apart along its axis: nine 1.1 mm ridges of the nose shoulder
    (and its lugs) were each said as "a protrusion that is not a fin"; an exploded assembly says them in one line."""
    import trimesh
    parts = trimesh.load(REAL / "dom_rocket_seated.stl").split(only_watertight=False)
    for i, part in enumerate(parts):
        part.apply_translation([0.0, 40.0 * i, 0.0])
    path = tmp_path / "exploded.stl"
    path.write_bytes(meshing.stl_bytes(np.asarray(trimesh.util.concatenate(parts).triangles, np.float32)))
    rocket = windtunnel.load(path, material="PLA")
    assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
    assert not [w for w in rocket.warnings if w.startswith("a protrusion that is not a fin (")], rocket.warnings
    (once,) = [w for w in rocket.warnings if "protrusions that are not fins (" in w]
    assert once.startswith(f"{len(rocket.lugs)} protrusions that are not fins ("), once


def test_strakes_thin_against_their_chord_are_not_called_too_thick(tmp_path):
    """Three strakes 2 mm thick standing out 4.5 mm along 100 mm of alpha's body (2 % of their chord: thin plates
    by Barrowman's measure) were rejected as "fins this thick are not modelled"; they are named as strakes, not
    read as fins, still with no verdict."""
    import math
    import trimesh
    design = windtunnel.load(Path(__file__).resolve().parents[1] / "examples" / "alpha.toml")
    r = design.fins[0].body_radius
    strakes = []
    for angle in (math.pi / 3, math.pi, 5 * math.pi / 3):      # between the three fins
        box = trimesh.creation.box([0.1, 0.005, 0.002])
        box.apply_translation([0.15, r + 0.002, 0.0])
        box.apply_transform(trimesh.transformations.rotation_matrix(angle, [1, 0, 0]))
        strakes.append(np.asarray(box.triangles))
    path = tmp_path / "strakes.stl"
    path.write_bytes(meshing.stl_bytes(np.concatenate([meshing.rocket_mesh(design, lugs=False), *strakes]) / 0.001))
    rocket = windtunnel.load(path, units="mm", material="PLA")
    assert rocket.mesh.info["part"] == "thick fins", rocket.incomplete
    (reason,) = rocket.incomplete
    assert "strakes or low fins, thin against their chord (2.0%)" in reason, reason
    assert "fins this thick are not modelled" not in reason
