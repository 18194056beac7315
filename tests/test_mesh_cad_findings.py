"""What a CAD tester's meshes showed (print aids, units a tube's size decided, shells counted twice, a nose pulled
off with its shoulder in the bore, a declared unit overridden unsaid): each a reproduction built here (or a real
mesh moved), checked against an independent number or the reading a user must see."""
from __future__ import annotations

import dataclasses
import functools
import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

ROOT = Path(__file__).resolve().parents[1]
REAL = ROOT.parent / "shared" / "reference" / "realmesh"
if not REAL.is_dir():
    REAL = ROOT.parent.parent / "shared" / "reference" / "realmesh"


def alpha():
    return windtunnel.load(ROOT / "examples" / "alpha.toml")


def write_stl(path: Path, triangles_m: np.ndarray, unit_m: float = 0.001) -> Path:
    path.write_bytes(meshing.stl_bytes(triangles_m / unit_m))
    return path


def disc(x0: float, thickness: float, radius: float, centre=(0.0, 0.0)) -> np.ndarray:
    """A closed disc across the x axis from x0 aft (m), about (y, z) ``centre``."""
    tris = meshing.revolve([x0, x0, x0 + thickness, x0 + thickness], [0.0, radius, radius, 0.0], 64)
    return tris + np.array([0.0, *centre])


# --- print aids: a brim, mouse ears, a disc at the nose tip -------------------------------------------------------

def _aid(design, which: str) -> np.ndarray:
    aft = design.length
    if which == "brim":        # a 0.2 mm layer 72 mm across touching the tail
        return disc(aft, 0.0002, 0.036)
    if which == "tip":         # a 0.3 mm disc at the nose tip (printed nose down)
        return disc(-0.0003, 0.0003, 0.02)
    fins = design.fins[0]      # mouse ears: 0.3 mm pads 16 mm across at each fin's trailing tip (flush with the tail)
    reach = fins.body_radius + max(p[1] for p in fins.points)
    return np.concatenate([disc(aft, 0.0003, 0.008, (reach * math.cos(a), reach * math.sin(a)))
                           for a in fins.fin_angles()])


@pytest.mark.parametrize("which, where", [("brim", "tail"), ("ears", "tail"), ("tip", "front")])
def test_a_print_aid_a_layer_thick_is_named_not_read_into_the_fins(tmp_path, which, where):
    """A 0.2 mm brim at the tail lies between the profile's stations (1 mm apart on a 400 mm rocket), so the end
    plate check did not see it, but the fins' planforms are cut from the mesh and took it in: fins of span 20
    read 40 with a 0.2 mm tip, a NO-GO at 0.34 cal became GO at 1.62; mouse ears likewise (1.06, GO). A plate
    far thinner than it stands out at either end makes the rocket incomplete, named as a print aid."""
    design = alpha()
    path = write_stl(tmp_path / f"{which}.stl", np.concatenate([meshing.rocket_mesh(design), _aid(design, which)]))
    mesh = windtunnel.load(path, units="mm", material="PLA")
    assert mesh.mesh.info["part"] == "print aid", mesh.incomplete
    (reason,) = mesh.incomplete
    assert f"thick {'at the ' + where}" in reason and "a print brim, a raft or mouse ears" in reason, reason
    assert windtunnel.analyze(mesh).verdict == "incomplete"
    plain = windtunnel.load(write_stl(tmp_path / "plain.stl", meshing.rocket_mesh(design)), units="mm",
                            material="PLA")
    assert plain.mesh.info["part"] == "rocket" and not plain.incomplete


# --- units only a tube's size decides -------------------------------------------------------------------------------

def test_a_rocket_drawn_in_cm_on_a_26_mm_tube_is_not_taken_for_inches_on_a_bt80(tmp_path):
    """Alpha scaled to a 26 mm tube and drawn in cm is 2.6 units across: in inches a BT-80, so it was read as a
    1.02 m rocket in inches, 8.67 cal and GO, for 2.84 in cm, the only sign a last warning. Both readings fit a
    model rocket; a tube's size alone does not make either confident: incomplete, give --units (which reads it)."""
    design = alpha()
    k = 26.0 / 24.0
    body = tuple(dataclasses.replace(s, x0=s.x0 * k, length=s.length * k, r_fore=s.r_fore * k, r_aft=s.r_aft * k)
                 for s in design.body)
    f = design.fins[0]
    fins = dataclasses.replace(f, planform=tuple((x * k, y * k) for x, y in f.planform), x_root_le=f.x_root_le * k,
                               body_radius=f.body_radius * k, thickness=f.thickness * k)
    design = dataclasses.replace(design, body=body, fins=(fins,), lugs=())
    path = write_stl(tmp_path / "r26_cm.stl", meshing.rocket_mesh(design, lugs=False), unit_m=0.01)
    rocket = windtunnel.load(path, material="PLA")
    note = next(w for w in rocket.warnings if w.startswith("units:"))
    assert rocket.mesh.info["units_assumed"] == "in" and "BT-80" in note and "a guess" in note
    assert rocket.mass_only and "may be a coincidence" in rocket.mass_only[0] and "give --units" in rocket.mass_only[0]
    assert windtunnel.analyze(rocket).verdict == "incomplete"
    told = windtunnel.load(path, material="PLA", units="cm")
    assert not told.incomplete and told.length == pytest.approx(design.length, rel=2e-3)


# --- shells that overlap weighed as their union ---------------------------------------------------------------------

def _shoulder(design, length: float) -> np.ndarray:
    """A solid shoulder 2 mm narrower than the body, wholly inside the solid body tube, ending 1 mm short of the
    nose's base (no face of it on another's)."""
    nose_base = design.body[0].x1
    r = design.body[1].r_fore - 0.001
    return meshing.revolve([nose_base + 0.001, nose_base + 0.001, nose_base + 0.001 + length,
                            nose_base + 0.001 + length], [0.0, r, r, 0.0], 96)


@pytest.mark.parametrize("build", [dict(material="PLA"), dict(material="PLA", wall="1.2 mm", infill=20)])
def test_a_shoulder_pushed_into_a_body_drawn_solid_is_weighed_once(tmp_path, build):
    """A 60 mm shoulder inside a solid tube was weighed twice (648.5 g for the union's 564.1, 2.22 cal for 1.85;
    printed 1.37 cal for 1.04): overlapping shells are weighed as their union. The independent number: the same
    rocket without the shoulder, whose union with it is itself."""
    design = alpha()
    union = windtunnel.load(write_stl(tmp_path / "union.stl", meshing.rocket_mesh(design)), units="mm", **build)
    both = np.concatenate([meshing.rocket_mesh(design), _shoulder(design, 0.06)])
    mesh = windtunnel.load(write_stl(tmp_path / "shoulder.stl", both), units="mm", **build)
    assert mesh.mesh.item.mass == pytest.approx(union.mesh.item.mass, rel=0.005)
    assert mesh.mesh.item.x == pytest.approx(union.mesh.item.x, abs=0.0005)
    assert mesh.mesh.item.inertia == pytest.approx(union.mesh.item.inertia, rel=0.01)
    assert any(w.startswith("shells overlap:") and "weighed once, as their union" in w for w in mesh.warnings)
    if "wall" in build:
        assert any("no wall printed" in w for w in mesh.warnings)


# --- a nose pulled off, its shoulder still in the bore ------------------------------------------------------------

@functools.cache
def _dom_parts() -> tuple:
    """dom_rocket_seated's shells (trimesh), read and split once per test process: each test moves copies."""
    import trimesh

    return tuple(trimesh.load(REAL / "dom_rocket_seated.stl").split(only_watertight=False))


def dom_moved(tmp_path, which: str, along: float):
    """dom_rocket_seated (its axis along y, nose +y) with its nose (the foremost shell) or its fin can (the aftmost)
    moved ``along`` mm along +y, loaded as PLA."""
    import trimesh

    parts = [p.copy() for p in _dom_parts()]
    fore = [p.bounds[0][1] for p in parts]
    moved = int(np.argmax(fore) if which == "nose" else np.argmin(fore))
    parts[moved].apply_translation([0.0, along, 0.0])
    path = tmp_path / f"{which}_moved.stl"
    trimesh.util.concatenate(parts).export(path)
    return windtunnel.load(path, material="PLA")


def dom_nose_pulled(tmp_path, pulled: float):
    """dom_rocket_seated with the nose moved ``pulled`` mm forward, loaded as PLA."""
    return dom_moved(tmp_path, "nose", pulled)


@pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")
@pytest.mark.parametrize("pulled", [0.0, 5.0, 14.5])
def test_a_real_nose_pulled_off_with_its_shoulder_in_the_bore_is_exploded(tmp_path, pulled):
    """dom_rocket_seated (README: 496 mm long, its axis along y, the nose its foremost shell) with the nose pulled
    5–14.5 mm off was read "whole", 3.54–3.60 cal: the shortest air between the two shells anywhere (0.25 mm
    inside the bore) hid the joint's. Seated, it stays a rocket."""
    rocket = dom_nose_pulled(tmp_path, pulled)
    if pulled == 0.0:
        assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete
        return
    assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
    (reason,) = rocket.incomplete
    assert "of air between two shells" in reason and "a part pulled off the next" in reason
    gap = float(reason.split("(")[1].split(" mm of air")[0])     # the parts' closest, all round: more than a fit's
    assert 0.5 < gap <= pulled + 0.5


# --- a unit the file declares, overridden -------------------------------------------------------------------------

def test_units_given_over_a_3mf_declaring_another_are_said(tmp_path):
    """--units cm on a 3MF declaring inch was taken without a word (15.75 cm, 34.4 g against 0.4 m, 564 g)."""
    from cadformats import threemf

    design = alpha()
    path = tmp_path / "inch.3mf"
    path.write_bytes(threemf(meshing.rocket_mesh(design) / 0.0254, unit="inch", drawn_in="inch"))
    rocket = windtunnel.load(path, units="cm", material="PLA")
    (note,) = [w for w in rocket.warnings if "overriding the unit the file declares" in w]
    assert 'unit="inch"' in note and "leave --units out" in note
    assert f"{design.length:.3g} m as declared" in note
    same = windtunnel.load(path, units="in", material="PLA")
    assert not any("overriding" in w for w in same.warnings)


# --- a body too coarse to read fins from; side pods ---------------------------------------------------------------

@pytest.mark.parametrize("around, coarse", [(8, True), (10, True), (12, False)])
def test_a_body_of_under_twelve_facets_is_too_coarse_to_read_fins_from(tmp_path, around, coarse):
    """An octagonal body's fins were read with a root chord of 306 for 80 (and a GO), a decagon's as misassembled:
    a body faceted under 12 sides is said to be too coarse, not read; 12 facets are read as before."""
    design = alpha()
    path = write_stl(tmp_path / f"c{around}.stl", meshing.rocket_mesh(design, around=around, lugs=False))
    rocket = windtunnel.load(path, units="mm", material="PLA")
    assert (rocket.mesh.info["part"] == "coarse body") is coarse, rocket.incomplete
    if coarse:
        (reason,) = rocket.incomplete
        assert f"a polygon of about {around} sides" in reason and "too coarse to read fins from" in reason
    else:
        assert rocket.mesh.info["part"] == "rocket" and not rocket.incomplete


def test_side_pods_too_thick_for_fins_are_named_as_pods(tmp_path):
    """Two round pods 12 mm across along the body were said to be "fins this thick", which they are not."""
    import trimesh

    design = alpha()
    pods = []
    for angle in (math.pi / 3, math.pi):      # between the three fins
        pod = trimesh.creation.cylinder(radius=0.006, height=0.1, sections=48)
        pod.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [0, 1, 0]))
        r = design.fins[0].body_radius + 0.0055
        pod.apply_translation([0.12, r * math.cos(angle), r * math.sin(angle)])
        pods.append(np.asarray(pod.triangles))
    path = write_stl(tmp_path / "pods.stl", np.concatenate([meshing.rocket_mesh(design, lugs=False), *pods]))
    rocket = windtunnel.load(path, units="mm", material="PLA")
    assert rocket.mesh.info["part"] == "thick fins", rocket.incomplete
    (reason,) = rocket.incomplete
    assert "side pods or blisters" in reason and "fins this thick are not modelled" in reason


# --- one fin of a set drawn smaller than the others -----------------------------------------------------------------

def _sized(f, name, count, roll, scale, offsets=None):
    return dataclasses.replace(f, name=name, count=count, roll=roll, offsets=offsets,
                               planform=tuple((x, y * scale) for x, y in f.planform))


def _third_at_half(f):
    """Three fins 120° apart, the third at half span: a pair and the odd fin, at one station."""
    third = 2 * math.pi / 3
    return _sized(f, "pair", 2, f.roll, 1.0, (0.0, third)), _sized(f, "odd fin", 1, f.roll + 2 * third, 0.5)


@pytest.mark.parametrize("count", [3, 4])
def test_a_fin_drawn_another_size_lifts_as_its_own_not_as_the_median_fin(tmp_path, count):
    """The Alpha with its third fin's span drawn at half the others' (a sketch edited in one fin): the median fin
    stood for all three, CP 223.6 mm, 1.82 cal at a 180 mm CG, GO, where Barrowman fin by fin (each lifting as one
    fin × sin² of its angle from the pitch plane, at the least stable roll) gives 212.3 mm, 1.35 cal. Likewise four
    fins, one opposite pair at 60 % span: at the least stable roll they lift as four short fins, not four long ones.
    The mesh of a design whose fins are so now reads as that design does."""
    design = alpha()
    f = design.fins[0]
    if count == 3:
        fins = _third_at_half(f)
    else:
        fins = (_sized(f, "long pair", 2, f.roll, 1.0), _sized(f, "short pair", 2, f.roll + math.pi / 2, 0.6))
    drawn = dataclasses.replace(design, fins=fins)
    truth = windtunnel.analyze(drawn, cg=0.18)
    alike = dataclasses.replace(design, fins=(dataclasses.replace(f, count=count),))
    got, same = (windtunnel.analyze(windtunnel.load(write_stl(tmp_path / f"{name}.stl", meshing.rocket_mesh(r)),
                                                    units="mm", material="PLA"), cg=0.18)
                 for name, r in (("odd", drawn), ("same", alike)))
    assert abs(got.aero.cp - truth.aero.cp) < 1e-3, (got.aero.cp, truth.aero.cp)
    assert abs(got.aero.cn_alpha - truth.aero.cn_alpha) < 0.02 * truth.aero.cn_alpha
    assert same.aero.cp - got.aero.cp > 5e-3   # the smaller fins move the CP forward: not read as the others
    assert any("differ in area" in w and "each size is read as its own fins" in w for w in got.warnings)


@pytest.mark.parametrize("count", [3, 2])
def test_fins_split_by_size_are_not_said_to_restore_in_no_plane_unless_the_whole_set_is_under_three(tmp_path, count):
    """The Alpha's mesh with one fin at half span is read as "2 of the 3 fins" and "1 of the 3 fins" at one station;
    they were said to be "2 fin sets of fewer than three fins ...: none gives a restoring force in its own plane",
    false of the three together. Two fins alone, one at half span (1 + 1 of 2), do restore in no plane: still said."""
    design = alpha()
    f = design.fins[0]
    if count == 3:
        fins = _third_at_half(f)
    else:
        fins = (_sized(f, "one", 1, f.roll, 1.0), _sized(f, "other", 1, f.roll + math.pi, 0.5))
    drawn = dataclasses.replace(design, fins=fins)
    got = windtunnel.analyze(windtunnel.load(write_stl(tmp_path / "odd.stl", meshing.rocket_mesh(drawn)),
                                             units="mm", material="PLA"), cg=0.18)
    assert [x.count for x in got.rocket.fins] == [count - 1, 1] and {x.of_set for x in got.rocket.fins} == {count}
    said = [w for w in got.warnings if "restoring force" in w]
    assert bool(said) == (count < 3), said


def test_an_axis_given_across_the_rocket_is_named_not_the_with_file_it_makes_misfit(tmp_path):
    """``--axis y`` on the Alpha's mesh (long along x) with ``--with meshes/extras/alpha.toml`` was refused as the
    extras file's fault ("mass[0].position: 120 mm is behind the rocket's aft end (at 73.92 mm …)"), where without
    --with the verdict's reason names --axis; the file is right, the axis is not."""
    path = write_stl(tmp_path / "alpha.stl", meshing.rocket_mesh(alpha()))
    extras = ROOT / "meshes" / "extras" / "alpha.toml"
    with pytest.raises(windtunnel.InputError) as caught:
        windtunnel.load(path, units="mm", axis="y", mass="30 g", extras=extras)
    err = caught.value
    assert err.file == str(path) and err.field == "axis", err.line()   # --axis on the command line
    assert err.message.startswith("y lies 90° off the mesh's long axis") and "mass[0].position" in err.message
    assert windtunnel.load(path, units="mm", mass="30 g", extras=extras).mesh.info["kind"] == "whole"


def test_a_cg_refused_on_a_mesh_whose_units_are_a_guess_says_the_units_are_a_guess(tmp_path):
    """The Alpha exported in cm (27 units long: inches and cm fit alike) with ``--cg "180 mm"``: the point was
    refused as outside the rocket ("would sit at -6.556 in"), the inch reading said as if known, where ``--units cm``
    reads it at 1.8 cal. The refusal now names the guess and --units."""
    path = write_stl(tmp_path / "alpha_cm.stl", meshing.rocket_mesh(alpha()), unit_m=0.01)
    extras = ROOT / "meshes" / "extras" / "alpha.toml"
    mesh = windtunnel.load(path, mass="30 g", extras=extras)
    assert mesh.mesh.units_open[1:] == ("cm",), mesh.mesh.units_open
    with pytest.raises(windtunnel.InputError) as caught:
        windtunnel.analyze(mesh, cg=0.18)
    assert "outside the rocket" in caught.value.message
    assert "give --units: the mesh's units are a guess, taken as in" in caught.value.message, caught.value.line()
    assert "cm fits it alike" in caught.value.message
    given = windtunnel.analyze(windtunnel.load(path, units="cm", mass="30 g", extras=extras), cg=0.18)
    assert given.verdict == "stable"
