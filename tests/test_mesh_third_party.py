"""What meshes made by other people's tools do that ours did not: each test a reproduction, built here, of
something a third-party export (OpenSCAD, Blender, …) showed, checked against an independent number.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import geometry, meshing
from windtunnel.aero import barrowman

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def write_stl(path: Path, triangles_m: np.ndarray) -> Path:
    path.write_bytes(meshing.stl_bytes(triangles_m * 1000.0))     # in mm, as CAD tools write
    return path


def fins_cn_alpha(rocket, mach: float = 0.0) -> float:
    return sum(c.cn_alpha for c in barrowman.barrowman(rocket, mach=mach).components if c.kind == "fins")


def test_swept_fins_on_a_coarsely_faceted_body_keep_their_mid_chord_sweep(tmp_path, monkeypatch):
    """OpenSCAD's $fn = 25 body: the axis fitted to it is off by ~1e-5 rad, so a straight fin tip came out as
    two corners a micron apart in height, the tip was read as one corner and the mid-chord sweep from the
    wrong end of it (cos 0.94 for 0.82): the fins' CNα 5 % high, the CP aft, the margin too large."""
    monkeypatch.setattr(meshing, "_ring_radius", lambda r, n: r)   # its corners on the circle, as OpenSCAD's
    design = windtunnel.load(EXAMPLES / "alpha.toml")
    swept = dataclasses.replace(design.fins[0], planform=((0.0, 0.0), (0.04, 0.04), (0.065, 0.04), (0.05, 0.0)))
    design = dataclasses.replace(design, fins=(swept,))
    mesh = windtunnel.load(write_stl(tmp_path / "faceted.stl", meshing.rocket_mesh(design, around=25)), units="mm")
    measured = geometry.fin_planform(mesh.fins[0]).midchord_sweep_cos
    assert measured == pytest.approx(geometry.fin_planform(swept).midchord_sweep_cos, abs=0.005)
    # Barrowman on the design's exact planform: the independent number.
    assert fins_cn_alpha(mesh) == pytest.approx(fins_cn_alpha(design), rel=0.005)


def test_a_strip_along_one_side_does_not_tilt_the_centre_line(tmp_path):
    """An Estes LTV Scout scale model (OpenSCAD) has two wiring conduits along one side of its lower body:
    they tilt the principal axis by 0.15°, and the section circles meant to correct it came back to the
    tilted axis (their points were chosen at the body's radius from that axis), so one of four fins read as
    a lug. Here: the Alpha design with a 6 mm strip along 60 % of its body, between two fins; the rocket is
    built along x, so the true axis is known."""
    import math

    import trimesh

    design = windtunnel.load(EXAMPLES / "alpha.toml")
    length = max(s.x0 + s.length for s in design.body)
    radius = max(max(s.r_fore, s.r_aft) for s in design.body)
    strip = trimesh.creation.cylinder(radius=0.003, height=0.6 * length, sections=64)
    strip.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [0, 1, 0]))     # along x
    roll = design.fins[0].roll + math.pi / design.fins[0].count
    strip.apply_translation([0.98 * length - 0.3 * length, radius * math.cos(roll), radius * math.sin(roll)])
    tris = np.concatenate([meshing.rocket_mesh(design, lugs=False), strip.triangles.astype(np.float32)])
    mesh = windtunnel.load(write_stl(tmp_path / "strip.stl", tris), units="mm")
    axis = np.asarray(mesh.mesh.info["axis_vector"])
    assert math.degrees(math.acos(min(1.0, abs(axis[0])))) < 0.01      # 0.08° on the old fit
    assert [f.count for f in mesh.fins] == [design.fins[0].count]
    assert fins_cn_alpha(mesh) == pytest.approx(fins_cn_alpha(design), rel=0.005)


def single_surface_fins(design, outline, cant: float = 0.0) -> np.ndarray:
    """The design's body with its fins as single surfaces (triangle fans of ``outline``, no thickness),
    canted by ``cant`` rad about each fin's mid-chord span line."""
    import math

    fins = design.fins[0]
    body = meshing.rocket_mesh(dataclasses.replace(design, fins=()), lugs=False)
    x_mid = fins.x_root_le + 0.5 * fins.root_chord
    surfaces = []
    for roll in fins.fin_angles():
        c, s = math.cos(roll), math.sin(roll)
        corner = []
        for x, y in outline:
            along = fins.x_root_le + x - x_mid
            # the fin's plane turned by the cant about its span line: tangential offset grows with the chord
            t = along * math.sin(cant)
            rad = fins.body_radius + y
            corner.append(np.array([x_mid + along * math.cos(cant), rad * c - t * s, rad * s + t * c]))
        surfaces += [[corner[0], corner[k], corner[k + 1]] for k in range(1, len(corner) - 1)]
    return np.concatenate([body, np.asarray(surfaces, np.float32)])


@pytest.mark.parametrize("corners", [None, [0, -2, -1]])
def test_fins_drawn_as_single_surfaces_are_measured(tmp_path, corners):
    """Blender models (a ground-station rocket; a procedural low-poly one, OBJ) draw fins as planes with no
    thickness: edge-on they fell between the rays of the section envelope, so the rocket read as 'no fins: a
    nose and body without fins'; a triangle fin whose open edges the repair closed into a flat pancake gave a
    0.6 mm sliver as its outline, and a verdict. Here: the Alpha body with its three fins as single surfaces
    (its planform, or a triangle on its root): the fins are found, their outline is the surface itself, and
    their CNα is Barrowman's on the exact planform."""
    design = windtunnel.load(EXAMPLES / "alpha.toml")
    outline = np.asarray(design.fins[0].planform)
    outline = outline if corners is None else outline[corners]
    fins = dataclasses.replace(design.fins[0], planform=tuple(map(tuple, outline)))
    drawn = dataclasses.replace(design, fins=(fins,))
    mesh = windtunnel.load(write_stl(tmp_path / "planes.stl", single_surface_fins(drawn, outline)), units="mm",
                           mass="50 g")
    assert mesh.mesh.info["part"] == "rocket"
    assert [f.count for f in mesh.fins] == [design.fins[0].count]
    assert fins_cn_alpha(mesh) == pytest.approx(fins_cn_alpha(drawn), rel=0.01)


def test_fins_that_cannot_be_measured_are_named_not_called_missing(tmp_path):
    """Single-surface fins canted 5°, so no plane through the axis holds them and no outline can be cut: the
    rocket is incomplete for the reason that its fins are there and unmeasured (not 'no fins'), and no fin's
    lift is silently left out of a verdict."""
    import math

    design = windtunnel.load(EXAMPLES / "alpha.toml")
    tris = single_surface_fins(design, np.asarray(design.fins[0].planform), cant=math.radians(5.0))
    mesh = windtunnel.load(write_stl(tmp_path / "canted.stl", tris), units="mm", mass="50 g")
    assert mesh.mesh.info["part"] == "unmeasured fins"
    assert mesh.incomplete and "fin-sized plate(s) stand out from the body" in mesh.incomplete[0]
    assert not any("no fins" in w for w in mesh.warnings + mesh.incomplete)
    assert windtunnel.analyze(mesh).verdict == "incomplete"


@pytest.mark.parametrize("nose_length", [0.2, 0.20375])
def test_a_cone_meeting_its_tube_between_two_stations_is_a_cone(tmp_path, nose_length):
    """OpenSCAD's cylinder(r1, r2=0) on a cylinder at $fn = 20 (a 3 m rocket drawn in metres): the cone ends
    between two of the 400 stations, and a fit whose end could only move aft of the tube's first station
    called it "no named shape" (the table) or a parabola. A cone's Barrowman CNα of 2 at 2/3 of its length,
    and that length to an eighth of a station (7.5 mm / 8), are the independent numbers."""
    tris = meshing.revolve([0.0, nose_length, 3.0, 3.0], [0.0, 0.1, 0.1, 0.0], 20)
    rocket = windtunnel.load(write_stl(tmp_path / "cone.stl", tris), units="mm")
    nose = rocket.body[0]
    assert nose.kind == "nose" and nose.shape == "conical"
    assert nose.length == pytest.approx(nose_length, abs=3.0 / 400 / 8)
    assert not any("no named shape" in w for w in rocket.warnings)
    (cone,) = [c for c in barrowman.barrowman(rocket, mach=0.0).components if c.kind == "nose"]
    assert cone.cn_alpha == pytest.approx(2.0) and cone.cp == pytest.approx(2 / 3 * nose_length, rel=0.01)


def _fin_can(tmp_path):
    """A fin can alone: four fins 2.5 mm thick along 55 mm of a 60 mm tube 24 mm across, flat ends (no nose)."""
    radius, length = 0.012, 0.060
    x, r = np.array([0.0, 0.0, length, length]), np.array([0.0, radius, radius, 0.0])
    fins = windtunnel.model.FinSet(name="fins", count=4, planform=((0.0, 0.0), (0.02, 0.03), (0.045, 0.03),
                                                                  (0.055, 0.0)),
                                   x_root_le=length - 0.055, thickness=0.0025, body_radius=radius)
    tris = np.concatenate([meshing.revolve(x, r, 96)] + [meshing.fin_plate(fins, a) for a in fins.fin_angles()])
    return write_stl(tmp_path / "fin_can.stl", tris), fins


def test_a_fin_can_whose_fins_run_its_length_is_a_fin_can_not_unround(tmp_path):
    """Rockit (Giles Hall, OpenSCAD) makes a fin can whose four 2 mm fins run 99 % of its 32 mm tube: the fins
    covered 8 % of the rays round the axis at every station, a launch lug 5 % more, so the outline's 10th to
    90th percentile spread (25 % of the radius) called the can "not a body of revolution … two bodies side by
    side?". Here: four fins 2.5 mm thick on a 12 mm tube, along 55 of its 60 mm (12 % of the rays, a closed
    form: 4 · 2 · asin(t/2 / r) / 2π); the can is said to be a fin can, its fins measured."""
    import math

    path, fins = _fin_can(tmp_path)
    share = 4 * 2 * math.asin(fins.thickness / 2 / fins.body_radius) / (2 * math.pi)
    assert share > 0.10                       # more than the 10th–90th percentile spread leaves out
    can = windtunnel.load(path, units="mm")
    assert can.mesh.info["kind"] == "part"
    assert can.incomplete and can.incomplete[0].startswith("a fin can alone"), can.incomplete
    assert len(can.fins) == 1 and can.fins[0].count == 4
    # Barrowman on the planform drawn: the independent number.
    assert fins_cn_alpha(can) == pytest.approx(fins_cn_alpha(dataclasses.replace(can, fins=(fins,))), rel=0.03)


def _ss21_transition():
    """SS21's transition as the tests below draw it, along x: a cone 24 → 11 mm across, 23.3 mm long, bored
    10.4 mm through."""
    x = np.array([0.0, 0.0, 0.0233, 0.0233])
    r = np.array([0.0052, 0.012, 0.0055, 0.0052])
    return meshing.revolve(x, r, 128, closed=True)


def test_a_short_hollow_part_is_round_about_its_own_axis(tmp_path):
    """SmoothDragon's SS21 transition (OpenSCAD): a cone 23.95 → 11 mm across, 23.3 mm long, bored 10.42 mm
    through. Its principal moments are close, so the axis is the one it is most nearly a body of revolution
    about; the circle fitted to each cross-section went through the bore and the outside alike and fitted
    neither, a sideways axis won, and the part was "not a body of revolution". Here the same kind of part,
    built along z: its axis is z, and it is a transition alone, its length and diameters as drawn."""
    tris = _ss21_transition()[:, :, [1, 2, 0]]            # the part's axis along z
    part = windtunnel.load(write_stl(tmp_path / "transition.stl", tris), units="mm")
    assert part.incomplete and part.incomplete[0].startswith("a transition or body part alone"), part.incomplete
    (cone,) = part.body
    assert cone.length == pytest.approx(0.0233, rel=0.01)
    assert sorted([2 * cone.r_fore, 2 * cone.r_aft]) == pytest.approx([0.011, 0.024], rel=0.02)


def test_a_part_shorter_than_any_rocket_leaves_its_units_a_guess(tmp_path):
    """The same SS21 transition without --units: 23.3 mm is shorter than any whole rocket, so mm was "ruled
    out" and cm (a 4.8 kg cone) assumed as if the size had settled it. A part alone may be shorter than a
    rocket: both readings fit it, and its mass is marked as a guess. A part whose other sizes still rule a
    reading out (a 4-fin can read in cm has 20 mm thick fins) keeps its one unit."""
    part = windtunnel.load(write_stl(tmp_path / "transition.stl", _ss21_transition()))
    guess = [s for s in part.incomplete if "units are a guess" in s]
    assert guess and "mm: 0.0233 m" in guess[0] and "cm: 0.233 m" in guess[0], part.incomplete
    assert part.mass_only == tuple(guess) and "?" in part.masses[0].name
    can = windtunnel.load(_fin_can(tmp_path)[0])
    assert can.length_unit == "mm" and not any("units are a guess" in s for s in can.incomplete), can.incomplete


def _bt5_nose(scale: float = 1.0) -> np.ndarray:
    """rt_demo's nose cone alone (realmesh README: an ellipsoid 22 mm long on a BT-5, 13.8 mm across), on a 9 mm
    shoulder 12.4 mm across, every length times ``scale``; along x, tip at 0."""
    a = np.linspace(0.0, 0.5 * np.pi, 24)
    x = np.concatenate([0.022 * (1.0 - np.cos(a)), [0.022, 0.031, 0.031]])
    r = np.concatenate([0.0069 * np.sin(a), [0.0062, 0.0062, 0.0]])
    return meshing.revolve(x * scale, r * scale, 96)


@pytest.mark.parametrize("scale, also", [(1.0, ("cm: 0.31 m",)), (0.8, ("in: 0.63 m", "cm: 0.248 m"))])
def test_a_small_nose_cone_alone_is_read_in_the_first_unit_a_part_fits(tmp_path, scale, also):
    """rt_demo's 31 mm nose cone exported alone in mm read "length 31.00 in", 844 oz, the guess "cm: 0.31 m fits a
    model rocket, and in: 0.787 m, 350 mm wide is only just outside" and mm "ruled out" (worksheet: 16 sheets):
    the part rule ran only where one reading fitted a rocket, not where a near miss (in) or a second reading made
    it a guess already. Its readings are those that fit a part alone, mm first; at 0.8 scale in and cm fit a rocket
    alike, mm (24.8 mm) was not named. Independent number: the length drawn."""
    nose = windtunnel.load(write_stl(tmp_path / "nose.stl", _bt5_nose(scale)))
    assert nose.mesh.info["part"] == "nose cone" and nose.length_unit == "mm", nose.length_unit
    assert nose.length == pytest.approx(0.031 * scale, rel=0.01)
    guess = [s for s in nose.incomplete if "units are a guess" in s]
    assert guess and f"mm: {0.031 * scale:.3g} m" in guess[0] and all(a in guess[0] for a in also), guess
    assert not any("ruled out: mm" in w for w in nose.warnings), nose.warnings
    assert nose.masses[0].name.endswith("in mm?)"), nose.masses[0].name


def test_a_small_nose_cone_alone_weighed_is_read_in_the_unit_its_mass_fits(tmp_path, run_cli):
    """The same 31 mm nose weighed, --mass "2 g", was refused: "2 g over the mesh's volume (… read in in) is 0.104
    kg/m³ …; did you mean --mass "2000 g"?", the mass check asking a whole rocket's sizes of a part. Only mm fits
    the part with that mass (1.6 g/cm³ over its volume, 1.7 kg/m³ in cm): taken, as a rocket's one reading is.
    Independent numbers: the length drawn and the mass given."""
    path = write_stl(tmp_path / "nose.stl", _bt5_nose())
    code, out, err = run_cli("analyze", path, "--mass", "2 g")
    assert code == 0 and "a nose cone alone" in out and "length 31.0 mm" in out, err
    nose = windtunnel.load(path, mass="2 g")
    assert nose.length_unit == "mm" and nose.masses[0].mass == pytest.approx(0.002)
    assert not any("units are a guess" in s for s in nose.incomplete), nose.incomplete


def test_a_part_shorter_than_any_rocket_is_analysed_in_the_units_given(run_cli, tmp_path):
    """Given --units mm as the note asks, the 23.3 mm transition was refused on loading ("the rocket is 23.3 mm
    long, outside the 0.05–20 m …; did you mean --units cm?"): a whole rocket's length asked of a part. It is
    shown as the part it is, with no verdict; a whole rocket that short is still refused."""
    path = write_stl(tmp_path / "transition.stl", _ss21_transition())
    code, out, err = run_cli("analyze", path, "--units", "mm")
    assert code == 0 and "a transition or body part alone" in out and "length 23.3 mm" in out, err
    design = windtunnel.load(EXAMPLES / "alpha.toml")
    small = write_stl(tmp_path / "small.stl", meshing.rocket_mesh(design) / 10)       # a 27 mm Alpha
    code, _, err = run_cli("analyze", small, "--units", "mm")
    assert code == 2 and "long, outside the 0.05–20 m" in err, err


def test_units_given_to_a_part_are_questioned_as_the_parts(run_cli, tmp_path):
    """--units on a part alone was weighed against a whole rocket: the 23.3 mm transition in mm was "the rocket is
    0.0233 m long: check the units", in metres "the rocket is 23.3 m long …; did you mean --units in (0.592 m)?"
    (its length against a 0.5 m rocket's). The sentences name the part, a part's shortness is not questioned, and
    the unit named is the one its 24 mm width fits an airframe in (limits.py airframe_diameter: mm, not in)."""
    path = write_stl(tmp_path / "transition.stl", _ss21_transition())
    code, out, err = run_cli("analyze", path, "--units", "mm")
    assert code == 0 and "check the units" not in out and "rocket is" not in out, out
    code, out, err = run_cli("analyze", path, "--units", "m")
    assert code == 2 and "the transition is 23.3 m long, longer than any model" in err, err
    assert "did you mean --units mm (0.0233 m)?" in err, err
    code, out, err = run_cli("analyze", path, "--units", "in")   # 606 mm wide: a part of no model rocket
    assert "the transition is 0.592 m long, but its size reads as mm (0.0233 m) or cm (0.233 m)" in out, out


@pytest.mark.skipif(not Path("/work/shared/reference/realmesh").is_dir(), reason="the real meshes are not here")
def test_units_given_to_a_real_nose_cone_name_the_nose_cone(run_cli):
    """olx_nose.stl (README: an LV-Haack nose 72 long on a 15 mm shoulder, 41.4 mm across) in cm."""
    nose = "/work/shared/reference/realmesh/olx_nose.stl"
    code, out, err = run_cli("analyze", nose, "--units", "cm")
    assert code == 0 and "the nose cone is 0.87 m long, but its size reads as mm (0.087 m)" in out, out
    assert "rocket is" not in out


def _with_disc(design, x0: float, thickness: float, radius: float) -> np.ndarray:
    """The design's mesh with a disc (a print brim, a base plate) across the axis from x0 on."""
    disc = meshing.revolve([x0, x0, x0 + thickness, x0 + thickness], [0.0, radius, radius, 0.0], 64)
    return np.concatenate([meshing.rocket_mesh(design), disc])


@pytest.mark.parametrize("end", ["tail", "front"])
def test_a_thin_plate_at_an_end_is_named_not_read_as_a_flare(tmp_path, end):
    """A 1 mm disc 50 mm across touching the tail (a print brim, a stand) was read as a flare: its width the
    reference diameter, its Barrowman term moving the CP 38 mm aft, and EP-R1's NO-GO at 0.90 cal became a GO
    at 1.06 cal. A plate across the axis shorter than it stands out, at either end, makes the rocket
    incomplete, named; a motor retainer's lip (3 mm long, 1.5 mm out) is no plate and stays a rocket."""
    design = windtunnel.load(EXAMPLES / "alpha.toml")
    x0 = design.length - 0.0005 if end == "tail" else -0.0005
    mesh = windtunnel.load(write_stl(tmp_path / "brim.stl", _with_disc(design, x0, 0.001, 0.025)), units="mm",
                           material="PLA")
    assert mesh.mesh.info["part"] == "end plate"
    assert mesh.incomplete and f"mm across, at the {end}: a print brim or a stand?" in mesh.incomplete[0]
    assert "a plate at most 1.0 mm thick, 50.0 mm across" in mesh.incomplete[0]
    assert windtunnel.analyze(mesh).verdict == "incomplete"
    lip = _with_disc(design, design.length - 0.003, 0.003, 0.0135)
    retainer = windtunnel.load(write_stl(tmp_path / "lip.stl", lip), units="mm", material="PLA")
    assert retainer.mesh.info["part"] == "rocket" and not retainer.incomplete


@pytest.mark.parametrize("thickness", [0.010, 0.011])
def test_identical_thick_fins_are_read_alike_and_named(tmp_path, thickness):
    """Three identical fins 10 mm thick (30 mm span) on a 24 mm body stand out about 3 times their width, the
    plate limit: the roll bins cut each a little differently, so one was read as a fin and two as lugs ("1
    fins", CNα 0.00, UNSTABLE −4.59 cal); 11 mm ones were "a nose and body without fins". Rotational copies
    are read alike, and fins too thick to be plates make the rocket incomplete, saying so."""
    design = windtunnel.load(EXAMPLES / "alpha.toml")
    thick = dataclasses.replace(design.fins[0], planform=((0.0, 0.0), (0.0, 0.03), (0.05, 0.03), (0.05, 0.0)),
                                thickness=thickness)
    design = dataclasses.replace(design, fins=(thick,))
    mesh = windtunnel.load(write_stl(tmp_path / "thick.stl", meshing.rocket_mesh(design)), units="mm",
                           material="PLA")
    assert len({p.plate for p in mesh.mesh.recognition.protrusions}) == 1
    assert mesh.mesh.info["part"] == "thick fins" and not mesh.fins
    assert mesh.incomplete and mesh.incomplete[0].startswith(f"3 protrusions {thickness * 1000:.0f}.")
    assert "of the body diameter" in mesh.incomplete[0] and "fins this thick are not modelled" in mesh.incomplete[0]
    assert windtunnel.analyze(mesh).verdict == "incomplete"


def test_single_surface_fins_with_a_material_are_refused_saying_why(tmp_path):
    """Fins drawn as planes (read, as the README says) leave the mesh open: --material was refused as "the
    mesh is open … close it in CAD", not naming the fins; it now says they have no thickness, and what to
    give. With --mass the rocket is read as before."""
    from windtunnel.errors import InputError

    design = windtunnel.load(EXAMPLES / "alpha.toml")
    path = write_stl(tmp_path / "planes.stl", single_surface_fins(design, np.asarray(design.fins[0].planform)))
    with pytest.raises(InputError) as refused:
        windtunnel.load(path, units="mm", material="PLA")
    assert refused.value.field == "material"   # (windtunnel.load names its argument)
    assert "the fins are single surfaces with no thickness" in str(refused.value)
    assert "give --mass" in str(refused.value)
    assert windtunnel.load(path, units="mm", mass="50 g").mesh.info["part"] == "rocket"
