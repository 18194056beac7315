"""Mesh input options and assumptions: units, axis, nose end, mass models, formats, orientation faults."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing, units
from windtunnel.inputs.mesh import solid as mesh_solid

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.fixture(scope="module")
def alpha():
    return windtunnel.load(EXAMPLES / "alpha.toml")


@pytest.fixture(scope="module")
def alpha_tris(alpha):
    return meshing.rocket_mesh(alpha)


def stl(path: Path, tris_m: np.ndarray, unit: str = "mm") -> Path:
    path.write_bytes(meshing.stl_bytes(tris_m / units.LENGTH[unit]))
    return path


def rotate_to_z(tris):
    """The rocket along z, its nose at the − end (x → z, y → x, z → y)."""
    return tris[..., [1, 2, 0]]


def test_units_inferred_from_length(tmp_path, alpha_tris):
    for unit in ("mm", "m", "in"):
        rocket = windtunnel.load(stl(tmp_path / f"{unit}.stl", alpha_tris, unit), density=1000)
        assert rocket.mesh.info["units_assumed"] == unit
        assert rocket.mesh.info["units_inferred"] is True
        assert rocket.length == pytest.approx(0.27, rel=1e-3)
        assert any(f"assumed {unit}" in w for w in rocket.warnings)


def test_a_mini_rocket_in_mm_is_not_taken_for_inches(tmp_path, alpha_tris):
    """90 units long: a 9 cm mini rocket in mm, or 2.3 m in inches; mm is taken and the other reading said."""
    rocket = windtunnel.load(stl(tmp_path / "mini.stl", alpha_tris / 3, "mm"))
    assert rocket.mesh.info["units_assumed"] == "mm"
    note = next(w for w in rocket.warnings if w.startswith("units:"))
    assert "in: 2.29 m" in note


def test_units_option_overrides_and_warns_when_implausible(tmp_path, alpha_tris):
    path = stl(tmp_path / "cm.stl", alpha_tris, "cm")            # 27 long: would be taken as inches
    assert windtunnel.load(path).mesh.info["units_assumed"] == "in"
    rocket = windtunnel.load(path, units="cm")
    assert rocket.length == pytest.approx(0.27, rel=1e-3)
    assert rocket.mesh.info["units_inferred"] is False
    mm = stl(tmp_path / "mm.stl", alpha_tris, "mm")
    from windtunnel.inputs import load   # the bare reader warns of a 270 m "rocket"; the API's load refuses it
    assert any("check the units" in w for w in load(mm, units="m").warnings)
    with pytest.raises(windtunnel.InputError, match=r"270 m long.*units=\"mm\" \(0\.27 m\)"):   # (load's argument)
        windtunnel.load(mm, units="m")


def test_axis_and_nose_found_and_overridable(tmp_path, alpha_tris):
    """Standing along z, nose up or nose down: the same rocket; --axis/--nose give the same when stated."""
    up = rotate_to_z(alpha_tris)
    down = up * np.array([1.0, -1.0, -1.0])           # turned over (a rotation, not a mirror)
    ref = windtunnel.analyze(windtunnel.load(stl(tmp_path / "x.stl", alpha_tris), density=1000))
    for name, tris, nose in (("up", up, "-"), ("down", down, "+")):
        path = stl(tmp_path / f"{name}.stl", tris)
        auto = windtunnel.load(path, density=1000)
        assert auto.mesh.info["axis"] == "z"
        assert auto.mesh.info["nose"] == ("-" if name == "up" else "+")
        given = windtunnel.load(path, density=1000, axis="z", nose="-" if name == "up" else "+")
        for rocket in (auto, given):
            got = windtunnel.analyze(rocket)
            assert got.launch.cg == pytest.approx(ref.launch.cg, abs=1e-4)
            assert got.aero.cp == pytest.approx(ref.aero.cp, abs=1e-4)
    # The wrong nose end on purpose: the fins are then at the front and the CP moves forward.
    wrong = windtunnel.analyze(windtunnel.load(stl(tmp_path / "up.stl", up), density=1000, axis="z", nose="+"))
    assert wrong.aero.cp < ref.aero.cp - 0.05


def test_analyze_and_the_report_say_the_axis_and_nose_end_read(tmp_path, alpha_tris, run_cli):
    """--cg and every position are from the nose tip: analyze's text named the units it assumed but not the
    axis or the nose end found (only --json had them); now one line says both, and whether given or found, as the
    report's inputs page does."""
    from windtunnel.present.report_method import mesh_text
    path = stl(tmp_path / "down.stl", rotate_to_z(alpha_tris) * np.array([1.0, -1.0, -1.0]))   # nose at +z
    code, out, err = run_cli("analyze", path, "--material", "PLA")
    assert code == 0, err
    assert "  mesh: long axis z, nose at the +z end (found; --axis, --nose set them)" in out.splitlines()
    code, out, err = run_cli("analyze", path, "--material", "PLA", "--axis", "z")
    assert "  mesh: long axis z, nose at the +z end (axis given, nose end found)" in out.splitlines()
    rocket = windtunnel.load(path, density=1000, axis="z", nose="+")
    assert rocket.mesh.info["axis_inferred"] is False and rocket.mesh.info["nose_inferred"] is False
    assert "long axis z, nose at the +z end (given)" in mesh_text(rocket.mesh.info, "mm")


def test_no_fins_nose_is_the_narrow_end(tmp_path):
    design = windtunnel.load(EXAMPLES / "alpha.toml")
    import dataclasses
    bare = dataclasses.replace(design, fins=(), lugs=())
    tris = meshing.rocket_mesh(bare)
    rocket = windtunnel.load(stl(tmp_path / "bare.stl", tris[..., ::-1] * np.array([-1, 1, 1])), density=1000)
    assert rocket.body[0].kind == "nose" and rocket.body[0].shape == "ogive"
    assert any("narrower end" in w for w in rocket.warnings)


def test_mass_models(tmp_path, alpha_tris):
    """Solid, measured and 3D-print masses, each checked against trimesh's independent volume and area."""
    import trimesh

    path = stl(tmp_path / "a.stl", alpha_tris)
    tm = trimesh.Trimesh(vertices=alpha_tris.reshape(-1, 3), faces=np.arange(3 * len(alpha_tris)).reshape(-1, 3))
    volume = tm.volume
    solid = windtunnel.load(path, material="PLA").masses[0]
    assert solid.mass == pytest.approx(1240 * volume, rel=1e-4)
    assert windtunnel.load(path, density=1240).masses[0].mass == pytest.approx(solid.mass)
    assert solid.x == pytest.approx(tm.center_mass[0], abs=1e-5)
    measured = windtunnel.load(path, mass="85 g").masses[0]
    assert measured.mass == pytest.approx(0.085)
    assert measured.x == pytest.approx(solid.x)
    # Each part (trimesh's split, independently) ρ[(V − V_in) + f·V_in], V_in its inner offset by the wall (shapely):
    # a fin plate its planform inset by w times t − 2w, the solid body of revolution its meridian section inset by
    # w and revolved (Pappus), none where its walls fill it (A·w ≥ V: the 0.5 mm lug at 0.8 mm, the 2 mm fins too
    # at 1.2 mm). (Area × wall, the thin-shell reading, counted the walls' overlap at edges twice: 3 % heavy.)
    for wall in (0.0008, 0.0012):
        parts = sum(p.volume - (1 - 0.15) * _inner_offset_volume(p, wall) for p in tm.split(only_watertight=False))
        printed = windtunnel.load(path, material="PETG", wall=f"{wall * 1000:g} mm", infill=15).masses[0]
        assert printed.mass == pytest.approx(1270 * parts, rel=0.005)
        assert printed.mass < 1270 * volume


def _inner_offset_volume(part, wall: float) -> float:
    """The volume of a part of the Alpha's mesh deeper than ``wall`` below its surface: 0 where its walls fill it;
    a plate (a fin) its planform's inset times its thickness less two walls; else a solid of revolution about x,
    its meridian section (the widest ring at each station, mirrored) inset and revolved (Pappus)."""
    from shapely.geometry import MultiPoint, Polygon, box
    if part.area * wall >= part.volume:
        return 0.0
    v = part.vertices - part.vertices.mean(axis=0)
    sv, axes = np.linalg.svd(v, full_matrices=False)[1:]
    if sv[2] / sv[1] < 0.2:   # a plate: its thickness along its least direction
        q = v @ axes.T
        return max(np.ptp(q[:, 2]) - 2 * wall, 0.0) * MultiPoint(q[:, :2]).convex_hull.buffer(-wall).area
    x, r = part.vertices[:, 0], np.hypot(part.vertices[:, 1], part.vertices[:, 2])
    ring = {}
    for xi, ri in zip(np.round(x, 9), r):
        ring[xi] = max(ring.get(xi, 0.0), ri)
    top = [(xi, ring[xi]) for xi in sorted(ring)]
    section = Polygon(top + [(xi, -ri) for xi, ri in reversed(top)]).buffer(0)
    inset = section.buffer(-wall).intersection(box(x.min() - 1, 0.0, x.max() + 1, r.max() + 1))
    return 0.0 if inset.is_empty else 2 * np.pi * inset.area * inset.centroid.y


def test_pitch_inertia_of_a_solid_cylinder(tmp_path):
    """A bare cylinder (closed form I = m(3r² + L²)/12 about its centre), as the mesh's own mass item."""
    from windtunnel.meshing import revolve
    r, length = 0.02, 0.4
    tris = revolve(np.array([0.0, 0.0, length, length]), np.array([0.0, r, r, 0.0]), 256)
    item = windtunnel.load(stl(tmp_path / "cyl.stl", tris), density=1000, nose="-", axis="x").masses[0]
    mass = 1000 * math.pi * r * r * length
    assert item.mass == pytest.approx(mass, rel=1e-4)
    assert item.inertia == pytest.approx(mass * (3 * r * r + length**2) / 12, rel=1e-3)
    assert item.x == pytest.approx(length / 2, abs=1e-6)


def test_inverted_normals_do_not_give_negative_mass(tmp_path, alpha_tris):
    ref = windtunnel.load(stl(tmp_path / "a.stl", alpha_tris), density=1000).masses[0]
    inside_out = windtunnel.load(stl(tmp_path / "b.stl", alpha_tris[:, ::-1]), density=1000)
    assert inside_out.masses[0].mass == pytest.approx(ref.mass)
    assert inside_out.masses[0].x == pytest.approx(ref.x)
    assert any("inside out" in w for w in inside_out.warnings)


def test_one_shell_inside_out_is_turned_but_a_cavity_is_kept(tmp_path, alpha):
    """A fin exported inside out is flipped; an inward-facing inner shell (a void) stays a void."""
    body = meshing.revolve(*meshing.body_profile(alpha), 96)
    fins = [meshing.fin_plate(alpha.fins[0], a) for a in alpha.fins[0].fin_angles()]
    good = np.concatenate([body] + fins)
    bad = np.concatenate([body, fins[0][:, ::-1]] + fins[1:])
    ref = windtunnel.load(stl(tmp_path / "good.stl", good), density=1000)
    fixed = windtunnel.load(stl(tmp_path / "bad.stl", bad), density=1000)
    assert fixed.masses[0].mass == pytest.approx(ref.masses[0].mass, rel=1e-6)
    assert any("turned outward" in w for w in fixed.warnings)
    # A void: a small closed cylinder inside the tube, facing inwards, removes its own volume.
    void = meshing.revolve(np.array([0.1, 0.1, 0.15, 0.15]), np.array([0.0, 0.005, 0.005, 0.0]), 48)[:, ::-1]
    hollow = windtunnel.load(stl(tmp_path / "void.stl", np.concatenate([good, void])), density=1000)
    v_void = math.pi * 0.005**2 * 0.05
    assert hollow.masses[0].mass == pytest.approx(ref.masses[0].mass - 1000 * v_void, rel=1e-4)


def test_ascii_obj_and_ply_read_the_same(tmp_path, alpha_tris):
    import trimesh

    ref = windtunnel.load(stl(tmp_path / "a.stl", alpha_tris), density=1000)
    ascii_path = tmp_path / "ascii.stl"
    ascii_path.write_text(meshing.stl_ascii(alpha_tris * 1000), encoding="ascii")
    mesh = trimesh.Trimesh(vertices=alpha_tris.reshape(-1, 3) * 1000,
                           faces=np.arange(3 * len(alpha_tris)).reshape(-1, 3), process=True)
    for path in (ascii_path, tmp_path / "a.obj", tmp_path / "a.ply"):
        if path.suffix != ".stl":
            mesh.export(path)
        got = windtunnel.load(path, density=1000)
        assert got.masses[0].mass == pytest.approx(ref.masses[0].mass, rel=1e-5), path
        assert [f.count for f in got.fins] == [3]


def test_json_has_the_mesh_key(tmp_path, alpha_tris, run_cli):
    path = stl(tmp_path / "a.stl", alpha_tris)
    extras = tmp_path / "extras.toml"
    extras.write_text('[motor]\nfile = "Estes_C6.eng"\n', encoding="utf-8")
    # weighed: a mass only assumed is not flown, and a design file's keys include its flight's (rail_exit, site)
    code, out, err = run_cli("analyze", path, "--json", "--with", extras, "--mass", "40 g")
    assert code == 0, err
    data = json.loads(out)
    mesh = data["mesh"]
    assert mesh["triangles"] == len(alpha_tris)
    assert mesh["watertight"] is True and mesh["units_assumed"] == "mm" and mesh["axis"] == "x"
    assert mesh["nose"] == "-"
    assert mesh["volume"] == pytest.approx(mesh_solid.volume_integrals(alpha_tris, np.zeros(3)).size, rel=1e-5)
    design = json.loads(run_cli("analyze", EXAMPLES / "alpha.toml", "--json")[1])
    assert set(design) <= set(data)                        # the same keys as a design file, plus "mesh"
    assert "mesh" not in design


def test_launch_lug_is_listed_not_lifted(tmp_path, alpha_tris):
    rocket = windtunnel.load(stl(tmp_path / "a.stl", alpha_tris), density=1000)
    assert len(rocket.lugs) == 1
    assert rocket.lugs[0].x == pytest.approx(0.150, abs=0.002)
    assert rocket.lugs[0].outer_diameter == pytest.approx(0.005, rel=0.05)
    assert any("not a fin" in w for w in rocket.warnings)


@pytest.mark.parametrize("name", ["alpha", "four_fin_cone", "freeform"])
def test_hollow_tube_mesh_matches_the_design_with_walls(tmp_path, name):
    """A CAD model with real walls (a solid nose, a 0.6 mm-walled open tube, solid fins): the envelope is the
    outside, the volume integrals count only the walls, and the CG agrees with mass.py's wall integrals."""
    import dataclasses

    from windtunnel.model import Structure

    design = dataclasses.replace(windtunnel.load(EXAMPLES / f"{name}.toml"), lugs=())
    wall = 0.0006
    nose, tube = design.body[0], design.body[1]
    x, r = meshing.body_profile(design)
    inside = x <= nose.x1
    parts = [meshing.revolve(np.append(x[inside], nose.x1), np.append(r[inside], 0.0), 96),
             meshing.revolve(np.array([tube.x0, tube.x1, tube.x1, tube.x0]),
                             np.array([tube.r_fore, tube.r_fore, tube.r_fore - wall, tube.r_fore - wall]), 96,
                             closed=True)]
    for fins in design.fins:
        parts += [meshing.fin_plate(fins, a) for a in fins.fin_angles()]
    rocket = windtunnel.load(stl(tmp_path / "hollow.stl", np.concatenate(parts)), density=1000)
    solid, shell = Structure(density=1000), Structure(density=1000, thickness=wall)
    ref = dataclasses.replace(design, masses=(), motor=None,
                              body=(dataclasses.replace(nose, structure=solid),
                                    dataclasses.replace(tube, structure=shell)),
                              fins=tuple(dataclasses.replace(f, structure=solid) for f in design.fins))
    got, want = windtunnel.analyze(rocket), windtunnel.analyze(ref)
    assert got.launch.mass == pytest.approx(want.launch.mass, rel=0.003)
    assert got.launch.cg == pytest.approx(want.launch.cg, abs=0.002 * design.length)
    assert got.aero.cp == pytest.approx(want.aero.cp, rel=0.002)
    assert rocket.reference_diameter == pytest.approx(design.reference_diameter, rel=0.002)


@pytest.mark.parametrize("case", ["canards", "two fins", "six fins", "fins past the tail"])
def test_other_fin_layouts(tmp_path, case):
    """A second (forward) fin set, 2 and 6 fins, swept fins reaching behind the tail: same count and CP."""
    import dataclasses

    from windtunnel.model import FinSet, Structure

    base = windtunnel.load(EXAMPLES / "freeform.toml")
    fins = base.fins[0]
    layouts = {
        "canards": (fins, FinSet(name="canards", count=4, planform=((0, 0), (0.01, 0.02), (0.03, 0.02), (0.03, 0)),
                                 x_root_le=0.15, thickness=0.002, body_radius=fins.body_radius, roll=0.3,
                                 structure=Structure(density=500))),
        "two fins": (dataclasses.replace(fins, count=2),),
        "six fins": (dataclasses.replace(fins, count=6),),
        "fins past the tail": (dataclasses.replace(fins, x_root_le=base.length - 0.07),),
    }
    design = dataclasses.replace(base, fins=layouts[case])
    rocket = windtunnel.load(stl(tmp_path / "r.stl", meshing.rocket_mesh(design)), density=1000)
    assert [f.count for f in rocket.fins] == [f.count for f in design.fins]
    assert rocket.fins[0].roll == 0.0
    got, ref = windtunnel.analyze(rocket), windtunnel.analyze(design)
    assert got.aero.cp == pytest.approx(ref.aero.cp, rel=0.01)
    assert rocket.length == pytest.approx(design.length, abs=0.001)
    if case == "canards":
        assert any("canards" in w for w in rocket.warnings)
    if case == "fins past the tail":
        assert any("behind the aft end" in w for w in rocket.warnings)


@pytest.mark.parametrize("written", ["1.24g/cm3", "1240 kg/m3", "1240 kg/m³", "1.24 g/cm³", "1.24 g/cc",
                                     "77.41 lb/ft3", "0.044798 lb/in3", "1240"])
def test_density_with_its_unit(tmp_path, alpha_tris, written):
    """--density takes a unit, converted to kg/m³ at the edge ("1.24g/cm3" was "not a valid number")."""
    path = stl(tmp_path / "a.stl", alpha_tris)
    want = windtunnel.load(path, density=1240).masses[0].mass
    assert windtunnel.load(path, density=written).masses[0].mass == pytest.approx(want, rel=1e-4)


@pytest.mark.parametrize("written,said", [
    ("1.24", "1.24 kg/m³ is lighter than any solid (foams are 15–40 kg/m³): densities are in kg/m³, and 1.24 g/cm³ "
             "is --density 1240"),
    ("0.001 g/cm3", "1 kg/m³ is outside 5–25000 kg/m³"),           # its unit given: no bare-g/cm³ advice
    ("1.24 g/l", "unknown density unit 'g/l'")])
def test_density_refused_in_one_line(tmp_path, run_cli, alpha_tris, written, said):
    code, _, err = run_cli("analyze", stl(tmp_path / "a.stl", alpha_tris), "--density", written)
    assert code == 2 and len(err.strip().splitlines()) == 1 and f"--density: {said}" in err, err


def _seated(alpha, hollow: bool):
    """(nose, tube, fins): a nose whose shoulder sits in a hollow tube's bore (its step on the tube's front
    face), or butting onto a solid body (their faces where they meet the same triangles)."""
    nose = alpha.body[0]
    xs = nose.stations(40)
    r, wall, tail = float(nose.radius(nose.x1)), 0.0015, alpha.length
    fins = [meshing.fin_plate(alpha.fins[0], a) for a in alpha.fins[0].fin_angles()]
    if hollow:
        cone = meshing.revolve(np.r_[xs, nose.x1, nose.x1 + 0.02, nose.x1 + 0.02],
                               np.r_[nose.radius(xs), r - wall, r - wall, 0.0], 96)
        tube = meshing.revolve([nose.x1, tail, tail, nose.x1], [r, r, r - wall, r - wall], 96, closed=True)
    else:
        cone = meshing.revolve(np.r_[xs, nose.x1], np.r_[nose.radius(xs), 0.0], 96)
        tube = meshing.revolve([nose.x1, nose.x1, tail, tail], [0.0, r, r, 0.0], 96)
    return cone, tube, np.concatenate(fins)


@pytest.mark.parametrize("hollow", [True, False], ids=["shoulder in a tube's bore", "butting on a solid body"])
def test_a_nose_inside_out_seated_on_the_tube_is_turned(tmp_path, alpha, hollow):
    """Its shoulder lies in the bore, not in the tube's solid: no cavity. Kept as one, the mass was 26 % high
    and the CG 12 mm forward ("193 inward shell(s) … kept as cavities" of 5); butting, the faces where nose and
    body meet were dropped as duplicates, and the mesh refused as open."""
    cone, tube, fins = _seated(alpha, hollow)
    ref = windtunnel.load(stl(tmp_path / "good.stl", np.concatenate([cone, tube, fins])), density=1000)
    fixed = windtunnel.load(stl(tmp_path / "bad.stl", np.concatenate([cone[:, ::-1], tube, fins])), density=1000)
    assert fixed.masses[0].mass == pytest.approx(ref.masses[0].mass, rel=1e-6)
    assert fixed.masses[0].x == pytest.approx(ref.masses[0].x, abs=1e-6)
    assert [w for w in fixed.warnings if "turned outward" in w] == [
        "1 of 5 shells were inside out (their normals pointing inwards), not inside another's solid: turned outward"]


def test_the_one_shell_inside_out_is_counted_when_it_turned_the_whole_mesh(tmp_path, alpha):
    """The largest shell inside out makes the whole mesh's volume negative: all of it is turned first, then
    the others back; one shell was wrong, not the others ("3 of 4 shells")."""
    cone, tube, fins = _seated(alpha, hollow=True)
    ref = windtunnel.load(stl(tmp_path / "good.stl", np.concatenate([cone, tube, fins])), density=1000)
    fixed = windtunnel.load(stl(tmp_path / "bad.stl", np.concatenate([cone, tube[:, ::-1], fins])), density=1000)
    assert fixed.masses[0].mass == pytest.approx(ref.masses[0].mass, rel=1e-6)
    assert any(w.startswith("1 of 5 shells were inside out") for w in fixed.warnings), fixed.warnings
