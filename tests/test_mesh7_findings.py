"""Findings of the mesh7 round on CAD meshes as other people export them: a part pushed into the next was warned of
with the solid the two share, not the push (a fin can pushed 3 or 6 mm onto its tube: "about 2 mm", its ledge); an
open sheet left in the air of a hollow part (a tube's bore) refused the whole mesh as open, or, small, was named a
stray piece "apart from the rocket" and the rocket exploded. Each checked against the push made, the published
reading, or the refusal as it was."""
from __future__ import annotations

import math

import numpy as np
import pytest

import windtunnel
from test_mesh5_findings import DOM, _same_as_published
from test_mesh6_findings import _disc, _load, _with_sheet
from test_mesh_cad_findings import REAL, dom_moved

needs_real = pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")


def _push_said(rocket) -> float:
    (said,) = [w for w in rocket.warnings if w.startswith("parts pushed into each other")]
    assert "(the one pushed that far into the other)" in said, said
    return float(said.split("share solid all round, about ")[1].split(" mm deep")[0])


@pytest.mark.parametrize("push", [3.0, 6.0])
def test_a_fin_can_pushed_onto_its_tube_is_said_by_its_push(tmp_path, push):
    """test_mesh6_findings' can (its socket floor at the tube's end) pushed 3 or 6 mm on: the rocket that much
    shorter than seated (500 mm), and the warning's depth that push."""
    rocket = _load(tmp_path, "pushed", 0.020, -push / 1000.0)
    assert rocket.length == pytest.approx(0.5 - push / 1000.0, abs=2e-5)
    assert _push_said(rocket) == pytest.approx(push, abs=0.15)


@needs_real
@pytest.mark.parametrize("which, along", [("fin can", 3.0), ("fin can", 6.0), ("nose", -3.0), ("nose", -6.0)])
def test_a_real_part_pushed_into_the_next_is_said_by_its_push(tmp_path, which, along):
    """dom_rocket_seated's fin can pushed 3 or 6 mm further onto the fuselage: the tube's end goes through the can's
    2 mm ledge into its cavity, and both were said "about 2 mm deep" (the solid they share, the ledge). The push is
    said (3, 6 mm); the nose pushed 3 or 6 mm into its payload tube (its base rim recessed: 2.8, 5.7) as well."""
    rocket = dom_moved(tmp_path, which, along)
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete
    assert _push_said(rocket) == pytest.approx(abs(along), abs=0.4)


def _in_bore(radius: float, axis: int = 1) -> np.ndarray:
    """A disc in dom_rocket_seated's fuselage bore (r 21 mm at y 100–250; its axis along y): at y 200."""
    return _disc([0.0, 200.0, 0.0], radius, axis=axis)


@needs_real
@pytest.mark.parametrize("radius, axis, where", [(5.0, 1, "296.2"), (10.0, 1, "296.2"), (15.0, 0, "281.2–311.2")])
def test_an_open_sheet_in_a_real_tubes_bore_is_set_aside_and_said(tmp_path, radius, axis, where):
    """A disc left open in the air of dom_rocket_seated's fuselage bore (r 21): across it 5 mm in radius it was "a
    stray open piece … 16.2 mm from the rocket", the rocket exploded (it lies inside it); 10 mm, the mesh was refused
    as open ("close it in CAD"); along the axis 15 mm the same. It is no surface of the rocket's outside and has no
    volume: set aside, said with its area and place, the rest read as published."""
    rocket = _same_as_published(_with_sheet(tmp_path, DOM.name, _in_bore(radius, axis)))
    (said,) = [w for w in rocket.warnings if w.startswith("an open sheet lies in the air inside the rocket's outline")]
    area = 12 * radius ** 2 * math.sin(2.0 * math.pi / 24)
    assert f"({area:.3g} mm² at {where} mm from the nose tip)" in said, said     # (the tip at y 496.15)
    assert not any("inside the solid" in w for w in rocket.warnings), rocket.warnings


@needs_real
def test_an_open_sheet_through_a_real_tubes_wall_or_beside_it_reads_as_it_did(tmp_path):
    """A disc across the bore and through the wall (30 mm on its 22): partly in solid, the mesh open as it was. One
    beside the rocket (5 mm, 60 mm off its axis), in air outside the outline: a stray piece, exploded, as it was."""
    with pytest.raises(windtunnel.InputError, match="the mesh is open"):
        windtunnel.load(_with_sheet(tmp_path, DOM.name, _in_bore(30.0)), material="PLA")
    beside = windtunnel.load(_with_sheet(tmp_path, DOM.name, _disc([60.0, 200.0, 0.0], 5.0, axis=1)),
                             material="PLA")
    assert beside.mesh.info["kind"] == "exploded"
    (reason,) = beside.incomplete
    assert reason.startswith("a stray open piece lies apart from the rocket (24 triangles, 10 mm across at 296.2 mm")
    assert not any("open sheet" in w for w in beside.warnings), beside.warnings


@needs_real
def test_open_sheets_in_a_real_motor_and_in_the_bore_above_it_are_each_said(tmp_path):
    """rt_demo (OpenSCAD's): a disc inside its solid motor (z -4 to 43) and one in the tube's bore above it (r 6.6
    at z 70): each said as what it is, the rocket read as published."""
    published = windtunnel.load(REAL / "rt_demo.stl", material="PLA")
    sheets = np.concatenate([_disc([0.0, 0.0, 10.0], 4.0, axis=2), _disc([0.0, 0.0, 70.0], 4.0, axis=2)])
    rocket = windtunnel.load(_with_sheet(tmp_path, "rt_demo.stl", sheets), material="PLA")
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete
    assert rocket.mesh.item.mass == pytest.approx(published.mesh.item.mass, rel=1e-9)
    assert rocket.mesh.item.x == pytest.approx(published.mesh.item.x, abs=1e-9)
    assert windtunnel.analyze(rocket).verdict == windtunnel.analyze(published).verdict
    said = [w for w in rocket.warnings if w.startswith("an open sheet lies ")]
    assert [w.split(" (")[0] for w in said] == ["an open sheet lies inside the solid",
                                                "an open sheet lies in the air inside the rocket's outline"], said
