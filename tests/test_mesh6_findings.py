"""Findings of the mesh6 round on assemblies as CAD users mate them: a fin can's socket drawn tighter than its tube,
the tube short of the socket's floor, read whole (the tight sleeve hid the gap: drawn loose, the same is exploded); a
part pushed into the next was read as drawn and said nothing; an open sheet a boolean left inside a part's solid
made the whole mesh open. Each checked against the seated or published reading, or the loose socket's."""
from __future__ import annotations

import math

import numpy as np
import pytest

import windtunnel
from test_mesh5_findings import DOM, _published, _same_as_published
from test_mesh_cad_findings import REAL, dom_moved, write_stl
from windtunnel import meshing

needs_real = pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")


def _fin(roll: float, x0: float) -> np.ndarray:
    """A fin plate 3 mm thick (m): root 80 mm from ``x0`` at r 20.9 mm (sunk into the can's 21 mm wall), span to
    r 60 mm, its tip 40 mm."""
    import trimesh

    corners = np.array([(x, r, s) for x, r in ((x0, 20.9), (x0 + 80.0, 20.9), (x0 + 80.0, 60.0), (x0 + 40.0, 60.0))
                        for s in (-1.5, 1.5)]) / 1000.0
    plate = trimesh.convex.convex_hull(corners)
    plate.apply_transform(trimesh.transformations.rotation_matrix(roll, [1, 0, 0]))
    return np.asarray(plate.triangles)


def _socketed(socket: float, off: float) -> np.ndarray:
    """A 500 mm rocket (m, nose at x 0) as CAD users mate one: a solid nose 120 mm long, 40 mm across; a tube 1 mm
    thick to x 420; a fin can (OD 42, a 19 mm bore) whose 20 mm deep socket of radius ``socket`` sleeves
    the tube's end, its floor at the tube's end, the can moved ``off`` m aft (negative: pushed on); three fins."""
    x = np.linspace(0.0, 0.12, 13)
    nose = meshing.revolve(np.r_[x, 0.12], np.r_[0.02 * np.sqrt(x / 0.12), 0.0], 64)
    tube = meshing.revolve([0.12, 0.12, 0.42, 0.42], [0.019, 0.020, 0.020, 0.019], 64, closed=True)
    can = meshing.revolve(np.array([0.40, 0.40, 0.50, 0.50, 0.42, 0.42]) + off,
                          [socket, 0.021, 0.021, 0.0095, 0.0095, socket], 64, closed=True)
    fins = [_fin(2.0 * math.pi * k / 3, (0.42 + off) * 1000.0) for k in range(3)]
    return np.concatenate([nose, tube, can, *fins])


def _load(tmp_path, name: str, socket: float, off: float):
    return windtunnel.load(write_stl(tmp_path / f"{name}.stl", _socketed(socket, off)), units="mm", material="PLA")


@pytest.mark.parametrize("off", [3.0, 6.0])
def test_a_socket_drawn_tighter_than_its_tube_off_its_floor_is_exploded_as_a_loose_one_is(tmp_path, off):
    """The can's socket 0.2 mm tighter than the tube (radius 19.8 on 20 mm), the tube's end 3 or 6 mm short of its
    floor, read whole: 1.55 cal (6 mm: 1.57) for 1.536 seated, the rocket 3 mm longer than the one the tube, pushed
    home, makes. The sleeve's shared solid all round was read as a part pushed too far on (and its rays as
    touching), hiding the air at the floor. Drawn loose (radius 20), the same can is exploded, the gap hidden in
    its socket; tight, it now is too, quoting the same air; seated tight, it stays a rocket."""
    loose = _load(tmp_path, "loose", 0.020, off / 1000.0)
    tight = _load(tmp_path, "tight", 0.0198, off / 1000.0)
    seated = _load(tmp_path, "seated", 0.0198, 0.0)
    assert seated.mesh.info["kind"] == "whole" and not seated.incomplete, seated.incomplete
    assert not any(w.startswith("parts pushed into each other") for w in seated.warnings), seated.warnings
    for rocket in (loose, tight):
        assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
        (reason,) = rocket.incomplete
        assert "hidden in its socket" in reason, reason
        assert float(reason.split("(")[1].split(" mm of air")[0]) == pytest.approx(off, abs=0.1), reason
        assert windtunnel.analyze(rocket).verdict == "incomplete"


@pytest.mark.parametrize("socket", [0.020, 0.0198])
def test_a_fin_can_pushed_onto_its_tube_past_the_socket_floor_is_said(tmp_path, socket):
    """The same can pushed 3 mm on, the tube's end in its floor (loose or tight): read as drawn, 3 mm shorter than
    seated, and nothing was said. Now a warning names the parts by where they lie and the solid they share."""
    rocket = _load(tmp_path, "pushed", socket, -0.003)
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete
    assert rocket.length == pytest.approx(0.497, abs=2e-5)
    (said,) = [w for w in rocket.warnings if w.startswith("parts pushed into each other")]
    parts = "the part at x = 120–420 mm and the part at x = 397–497 mm"
    assert f"{parts} share solid all round, about 3 mm deep" in said, said


@needs_real
@pytest.mark.parametrize("which, along, parts", [
    ("nose", -3.0, "the nose (to x = 143.9 mm) and the part at x = 126.2–241.2 mm"),
    ("fin can", 3.0, "the part at x = 224.2–424.2 mm and the part at x = 408.2–493.2 mm")])
def test_a_real_part_pushed_into_the_next_is_said(tmp_path, which, along, parts):
    """dom_rocket_seated's nose pushed 3 mm into its payload tube, and its fin can 3 mm further onto the fuselage,
    read whole, 3.480 and 3.461 cal for 3.498 seated (test_mesh5_findings: within the push in calibers), silent.
    The rocket drawn is 3 mm shorter than the one built: said, naming the two parts (from the nose tip); as
    published, nothing is said."""
    rocket = dom_moved(tmp_path, which, along)
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete
    (said,) = [w for w in rocket.warnings if w.startswith("parts pushed into each other")]
    assert f"{parts} share solid all round" in said and "seat the parts in CAD" in said, said
    assert not any(w.startswith("parts pushed into each other") for w in _published()[0].warnings)


def _disc(centre, radius: float, axis: int, n: int = 24) -> np.ndarray:
    """An open flat disc of ``n`` triangles (a fan) about ``centre`` across file axis ``axis``; its area
    n r² sin(2π/n) / 2."""
    theta = 2.0 * math.pi * np.arange(n) / n
    ring = np.zeros((n, 3))
    u, v = [i for i in range(3) if i != axis]
    ring[:, u], ring[:, v] = radius * np.cos(theta), radius * np.sin(theta)
    ring += centre
    return np.stack([np.broadcast_to(np.asarray(centre, float), (n, 3)), ring, np.roll(ring, -1, axis=0)], axis=1)


def _with_sheet(tmp_path, name: str, sheet: np.ndarray):
    import trimesh

    path = tmp_path / f"sheet_{name}"
    path.write_bytes(meshing.stl_bytes(np.concatenate([trimesh.load(REAL / name).triangles, sheet])
                                       .astype(np.float32)))
    return path


@needs_real
def test_an_open_sheet_inside_a_real_solid_nose_is_set_aside_and_said(tmp_path):
    """A disc 10 mm in radius left open inside dom_rocket_seated's solid nose (y 420, 76.2 mm behind its tip at
    y 496.15) refused the rocket: "the mesh is open (… 24 edges had no partner) … close it in CAD". It is no
    surface of the rocket: set aside, said with its area and place, the rest read as published."""
    rocket = _same_as_published(_with_sheet(tmp_path, DOM.name, _disc([0.0, 420.0, 0.0], 10.0, axis=1)))
    (said,) = [w for w in rocket.warnings if w.startswith("an open sheet lies inside the solid")]
    area = 12 * 10.0 ** 2 * math.sin(2.0 * math.pi / 24)
    assert f"({area:.3g} mm² at 76.2 mm from the nose tip)" in said, said


@needs_real
def test_an_open_sheet_inside_a_real_motor_is_set_aside_and_one_through_the_hull_is_not(tmp_path):
    """Two discs inside rt_demo's solid motor (OpenSCAD's, z -4 to 43): set aside, said, the rocket read as
    published. A disc through dom's nose surface (30 mm in radius on its 24.8) is partly outside: the mesh is
    open, as it was."""
    published = windtunnel.load(REAL / "rt_demo.stl", material="PLA")
    sheets = np.concatenate([_disc([0.0, 0.0, 10.0], 4.0, axis=2), _disc([0.0, 0.0, 30.0], 3.0, axis=2)])
    rocket = windtunnel.load(_with_sheet(tmp_path, "rt_demo.stl", sheets), material="PLA")
    assert rocket.mesh.item.mass == pytest.approx(published.mesh.item.mass, rel=1e-9)
    assert rocket.mesh.item.x == pytest.approx(published.mesh.item.x, abs=1e-9)
    assert windtunnel.analyze(rocket).verdict == windtunnel.analyze(published).verdict
    assert any(w.startswith("2 open sheets lie inside the solid (") for w in rocket.warnings), rocket.warnings
    with pytest.raises(windtunnel.InputError, match="the mesh is open"):
        windtunnel.load(_with_sheet(tmp_path, DOM.name, _disc([0.0, 420.0, 0.0], 30.0, axis=1)), material="PLA")


@needs_real
def test_a_real_rockets_inner_tube_written_inside_out_is_turned_outward_not_taken_as_a_cavity(tmp_path):
    """A motor tube (OD 20.5, ID 19, y 86-200 mm) standing free in dom_rocket_seated's fuselage bore, written
    inside out (one part exported mirrored): kept as a cavity in the air, its 6.6 g taken off the rocket (374.0 g
    for 387.1 g as PLA, 3.545 cal for 3.454), nothing said. Shells were tested inside out only where they make the
    outer envelope. It is turned outward and said; it reads as the same tube wound outward (the independent
    reading)."""
    import trimesh

    tube = meshing.revolve([86.0, 86.0, 200.0, 200.0], [9.5, 10.25, 10.25, 9.5], 64, closed=True)[:, :, [1, 0, 2]]
    dom = np.asarray(trimesh.load(DOM).triangles)
    paths = [tmp_path / f"{name}.stl" for name in ("inward", "outward")]
    for path, wound in zip(paths, (tube, tube[:, ::-1])):     # the swap of two axes mirrors it: inside out
        path.write_bytes(meshing.stl_bytes(np.concatenate([dom, wound]).astype(np.float32)))
    inward, outward = (windtunnel.load(p, material="PLA") for p in paths)
    assert not any("inside out" in w for w in outward.warnings), outward.warnings
    assert any("1 of 5 shells were inside out" in w for w in inward.warnings), inward.warnings
    assert inward.mesh.item.mass == pytest.approx(outward.mesh.item.mass, rel=1e-9)
    assert inward.mesh.item.mass > _published()[0].mesh.item.mass
    assert windtunnel.analyze(inward).launch_margin.calibers == pytest.approx(
        windtunnel.analyze(outward).launch_margin.calibers, abs=1e-9)
