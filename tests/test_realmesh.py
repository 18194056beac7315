"""Real meshes other people exported from CAD (../shared/reference/realmesh/, truth from each README line).

Whole rockets: units, axis, nose, fin count and planform within 2 % of the stated dimensions. Parts (a nose
cone alone, fin cans alone) and exploded assemblies: the verdict "incomplete" with the reason, exit code 0.
"""
from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

ROOT = Path(__file__).resolve().parents[1]
# /work/main → /work/shared; a git worktree one level deeper (/work/wt/i10) → /work/shared as well.
CANDIDATES = [ROOT.parent / "shared" / "reference" / "realmesh",
              ROOT.parent.parent / "shared" / "reference" / "realmesh"]
REAL = next((p for p in CANDIDATES if p.is_dir()), CANDIDATES[0])
needs_real = pytest.mark.skipif(not REAL.is_dir(), reason=f"the real meshes are not here ({REAL})")

_cache: dict[str, object] = {}


def load(name, **options):
    key = (name, *sorted(options.items()))
    if key not in _cache:
        _cache[key] = windtunnel.load(REAL / name, **options)
    return _cache[key]


def close(got, want, rel=0.02):
    assert abs(got - want) <= rel * abs(want), (got, want)


def planform(fins):
    p = fins.points
    tip = p[p[:, 1] >= 0.995 * fins.span]       # the tip chord: corners within 0.5 % of the span
    return {"root": fins.root_chord, "span": fins.span, "tip": float(np.ptp(tip[:, 0])),
            "sweep": float(tip[:, 0].min())}


def noses(rocket):
    return [s for s in rocket.body if s.kind == "nose"]


def continuous(rocket):
    for a, b in zip(rocket.body[:-1], rocket.body[1:]):
        assert math.isclose(a.x1, b.x0, abs_tol=1e-9), (a.name, a.x1, b.name, b.x0)
        assert math.isclose(float(a.radius(np.array([a.x1]))[0]), float(b.radius(np.array([b.x0]))[0]),
                            abs_tol=1e-9), (a.name, b.name)


def frame(rocket):
    """(kind, units, axis, nose end) as the mesh was read."""
    info = rocket.mesh.info
    return info["kind"], info["units_assumed"], info["axis"], info["nose"]


@needs_real
def test_epr1_whole_rocket():
    r = load("epr1_sestava.stl", material="PLA")     # one solid material: the verdict is on the geometry
    assert frame(r) == ("whole", "mm", "z", "+")
    close(r.length, 0.4076, 0.005)
    assert len(noses(r)) == 1 and r.body[0].kind == "nose"
    close(r.body[0].r_aft, 0.0125)
    assert [f.count for f in r.fins] == [3]
    p = planform(r.fins[0])
    for key, want in (("root", 60), ("span", 30), ("tip", 24.25), ("sweep", 35.75)):
        close(p[key], want / 1000)
    close(r.fins[0].thickness, 0.0008, 0.05)
    assert len(r.lugs) == 2            # both lug rings, the aft one beside a fin, are lugs, not part of the fin
    close(max(g.x for g in r.lugs) + max(g.length for g in r.lugs), 0.4076, 0.01)
    continuous(r)
    assert windtunnel.analyze(r).verdict != "incomplete"
    # Its nose fits no named shape (a measured profile): a C6 flight (Mach 0.4) still flies, with no wave drag
    from windtunnel.flight.trajectory import fly
    from windtunnel.inputs.motors import find
    from windtunnel.model import MotorMount
    motor, delay = find("C6-5")
    flown = fly(dataclasses.replace(r, motor=MotorMount(motor, x_aft=r.length, delay=delay)))
    assert r.body[0].shape == "table" and 0.2 < flown.max_mach < 0.8


@needs_real
def test_rt_demo_separate_shell_fins_have_their_thickness():
    r = load("rt_demo.stl")
    assert frame(r)[:3] == ("whole", "mm", "z")
    nose = noses(r)
    assert len(nose) == 1 and nose[0].shape == "ellipsoid"
    close(nose[0].length, 0.022)
    close(r.reference_diameter, 0.0138)
    assert [f.count for f in r.fins] == [4]
    p = planform(r.fins[0])
    close(p["root"], 0.020)
    close(p["span"], 0.010)
    assert p["tip"] < 0.02 * 0.020
    close(r.fins[0].thickness, 0.002, 0.05)
    continuous(r)


@needs_real
def test_dom_y_up_rocket():
    r = load("dom_rocket_seated.stl")
    assert frame(r) == ("whole", "mm", "y", "+")
    close(r.length, 0.496, 0.005)
    close(r.reference_diameter, 0.0496)
    assert len(noses(r)) == 1
    assert [f.count for f in r.fins] == [3]
    p = planform(r.fins[0])
    close(p["span"], 0.063)
    close(p["root"], 0.063)
    assert r.lugs                     # the launch lugs are lugs, not fins
    continuous(r)


@needs_real
def test_jorvik_is_read_in_centimetres():
    """Its sizes fit cm (2.68 m to the fins' tips, 140 mm wide, 3 mm fins) and, but for fins 0.05 mm under the usual,
    mm (0.268 m, 14 mm, 0.3 mm): a guess, which --units cm settles (scale.NEAR)."""
    bare = load("jorvik_rocket_assembled.stl")
    assert bare.mass_only and "the units are a guess" in bare.mass_only[0] and "cm: 2.68 m" in bare.mass_only[0]
    r = load("jorvik_rocket_assembled.stl", units="cm")
    assert frame(r)[:3] == ("whole", "cm", "z")
    nose = noses(r)
    assert len(nose) == 1 and nose[0].shape == "parabolic" and math.isclose(nose[0].parameter, 1.0)
    close(nose[0].length, 0.30)
    close(r.reference_diameter, 0.14)
    assert [f.count for f in r.fins] == [4]
    p = planform(r.fins[0])
    for key, want in (("root", 15), ("span", 11), ("tip", 12), ("sweep", 9.5)):
        close(p[key], want / 100)
    close(r.fins[0].thickness, 0.003, 0.05)
    continuous(r)


@needs_real
def test_olx_nose_cone_alone_is_incomplete():
    r = load("olx_nose.stl")
    assert (r.mesh.info["kind"], r.mesh.info["part"]) == ("part", "nose cone")
    nose = noses(r)
    assert len(nose) == 1 and nose[0].shape == "lvhaack"
    close(nose[0].length, 0.072)
    close(nose[0].r_aft, 0.0207)
    a = windtunnel.analyze(r)
    assert a.verdict == "incomplete" and "nose cone alone" in a.reason
    continuous(r)


@needs_real
def test_c18_fin_can_alone_is_incomplete():
    r = load("c18_mala_raketka1.stl")
    assert (r.mesh.info["kind"], r.mesh.info["part"], r.mesh.info["axis"]) == ("part", "fin can", "z")
    assert not noses(r)                # its flat front face is not a nose
    assert [f.count for f in r.fins] == [3]
    p = planform(r.fins[0])
    for key, want in (("root", 80), ("span", 35), ("tip", 38.3)):
        close(p[key], want / 1000)
    close(r.fins[0].thickness, 0.0015, 0.05)
    assert len(r.lugs) == 1            # its launch lug
    a = windtunnel.analyze(r)
    assert a.verdict == "incomplete" and "fin can alone" in a.reason


@needs_real
@pytest.mark.parametrize("name, nose", [("dom_rocket_seated.stl", "-"), ("epr1_sestava.stl", "-"),
                                        ("jorvik_rocket_assembled.stl", "-")])
def test_a_nose_given_at_the_fins_end_says_so_and_a_fin_can_stays_one(name, nose):
    """--nose at the fins' end read a whole rocket as "a fin can alone: ... export the whole assembled rocket": a
    user would export again what was whole. A fin can alone (no pointed end) stays one, whichever end is given."""
    other = "+" if nose == "-" else "-"
    told = {"units": "cm"} if name.startswith("jorvik") else {}   # (its units a guess: mm or cm)
    reason = windtunnel.analyze(load(name, nose=nose, material="PLA", **told)).reason
    assert f"--nose {nose} puts the nose at the fins' end: leave --nose out" in reason and f"--nose {other}" in reason
    assert windtunnel.analyze(load(name, nose=other, material="PLA", **told)).verdict != "incomplete"
    for given in "+-":
        can = windtunnel.analyze(load("c18_mala_raketka1.stl", nose=given))
        assert "a fin can alone: no nose cone" in can.reason and "--nose" not in can.reason


@needs_real
def test_an_axis_given_across_the_rocket_says_so():
    """--axis z on the y-up rocket read it as "not a body of revolution: ... export the whole rocket"."""
    reason = windtunnel.analyze(load("dom_rocket_seated.stl", axis="z", material="PLA")).reason
    assert reason.startswith("Cannot assess the stability: --axis z lies 90° off the mesh's long axis, and the mesh is "
                             "not round about it: leave --axis out")
    assert windtunnel.analyze(load("dom_rocket_seated.stl", axis="y", material="PLA")).verdict != "incomplete"


@needs_real
def test_an_axis_given_across_a_rocket_read_as_faceted_says_the_axis_first():
    """--axis y on the z-long fin can was "faceted as a polygon of about 6 sides: export with more segments": a
    user would export again what only the option turned across. The axis is said first, then what it read."""
    reason = windtunnel.analyze(load("c18_mala_raketka1.stl", axis="y")).reason
    assert reason.startswith("Cannot assess the stability: --axis y lies 90° off the mesh's long axis (does the "
                             "rocket lie along another? leave --axis out"), reason
    assert "read so, the body is faceted as a polygon" in reason
    along = windtunnel.analyze(load("c18_mala_raketka1.stl", axis="z")).reason   # its own axis: the part it is
    assert "a fin can alone" in along and "--axis" not in along


@needs_real
def test_sv_3mf_fin_can_with_guide_tube():
    r = load("sv_engine-mount.3mf", material="PLA")   # built as declared: incomplete as a part
    info = r.mesh.info
    assert (info["kind"], info["part"], info.get("units_declared")) == ("part", "fin can", "mm")
    assert [f.count for f in r.fins] == [4]
    p = planform(r.fins[0])
    for key, want in (("root", 130), ("span", 61), ("tip", 70)):
        close(p[key], want / 1000)
    close(r.fins[0].thickness, 0.003, 0.05)
    assert len(r.lugs) == 1            # the launch-guide tube between two fins
    assert windtunnel.analyze(r).verdict == "incomplete"


@needs_real
def test_cli_json_for_a_part(tmp_path):
    out = subprocess.run([sys.executable, str(ROOT / "cli.py"), "analyze", str(REAL / "olx_nose.stl"), "--json"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["verdict"] == "incomplete" and d["mesh"]["kind"] == "part"
    assert "Traceback" not in out.stderr


@needs_real
def test_json_fin_fields():
    d = windtunnel.analyze(load("jorvik_rocket_assembled.stl", units="cm")).to_dict()
    fins = [c for c in d["components"] if c["kind"] == "fins"]
    assert len(fins) == 1
    for key in ("count", "root_chord", "tip_chord", "span", "sweep_length", "thickness", "cant_deg"):
        assert key in fins[0]
    close(fins[0]["tip_chord"], 0.12)


# --- an exploded assembly, built here: the bundled alpha design with its parts moved apart ----------------

def _alpha():
    return windtunnel.load(ROOT / "examples" / "alpha.toml")


def _write(path, tris):
    path.write_bytes(meshing.stl_bytes(tris / 0.001))
    return path


def test_fins_standing_off_the_body_are_an_exploded_view(tmp_path):
    design = _alpha()
    x, r = meshing.body_profile(design)
    fins = dataclasses.replace(design.fins[0], body_radius=design.fins[0].body_radius + 0.03)
    tris = np.concatenate([meshing.revolve(x, r, 96)] + [meshing.fin_plate(fins, a) for a in fins.fin_angles()])
    rocket = windtunnel.load(_write(tmp_path / "exploded_fins.stl", tris))
    assert rocket.mesh.info["kind"] == "exploded"
    a = windtunnel.analyze(rocket)
    assert a.verdict == "incomplete" and "exploded" in a.reason


@pytest.mark.parametrize("gap", [0.1, 0.3, 0.5, 1.0])
def test_fins_a_glue_clearance_off_the_body_stand_on_it(tmp_path, gap):
    """Fins 3 mm thick 0.1–0.5 mm off the tube (a glue clearance modelled) were "no fin outline could be cut (fins
    drawn as single surfaces?)", 0.5 mm on a 24 mm body an exploded view: they stand on it, said; 1 mm floats."""
    design = _alpha()
    x, r = meshing.body_profile(design)
    fins = dataclasses.replace(design.fins[0], thickness=0.003, body_radius=design.fins[0].body_radius + gap * 1e-3)
    tris = np.concatenate([meshing.revolve(x, r, 96)] + [meshing.fin_plate(fins, a) for a in fins.fin_angles()])
    rocket = windtunnel.load(_write(tmp_path / "clear.stl", tris), material="PLA")
    if gap > 0.5:
        assert rocket.mesh.info["kind"] == "exploded"
        assert "3 fin(s) stand up to 1.0 mm off the body (a glue clearance is at most 0.5 mm)" in rocket.incomplete[0]
        return
    assert rocket.mesh.info["kind"] == "whole" and rocket.incomplete == ()
    assert f"fins stand {gap:.1f} mm off the body (a glue clearance, at most 0.5 mm): read as standing on it, its " \
           "span from its own root" in rocket.warnings
    (got,) = rocket.fins
    close(got.span, fins.span, 0.005)
    close(got.root_chord, fins.root_chord, 0.005)


def _nose_ahead(path, gap):
    """The alpha design as a mesh whose nose stands ``gap`` (m) ahead of its tube, read as solid PLA."""
    design = _alpha()
    nose = design.body[0]
    xs = nose.stations(65)
    tip = meshing.revolve(np.r_[xs, nose.x1], np.r_[nose.radius(xs), 0.0], 96) - np.array([gap, 0.0, 0.0])
    x, r = meshing.body_profile(design)
    aft = x >= nose.x1
    rest = meshing.revolve(np.r_[nose.x1, x[aft]], np.r_[0.0, r[aft]], 96)
    fins = [meshing.fin_plate(design.fins[0], a) for a in design.fins[0].fin_angles()]
    return windtunnel.load(_write(path, np.concatenate([tip, rest] + fins)), material="PLA")


def test_a_nose_floating_ahead_of_the_tube_is_an_exploded_view(tmp_path):
    rocket = _nose_ahead(tmp_path / "exploded_nose.stl", 0.025)   # built as declared: incomplete as exploded
    assert rocket.mesh.info["kind"] == "exploded"
    assert windtunnel.analyze(rocket).verdict == "incomplete"


@pytest.mark.parametrize("shape", ["cube", "two rockets side by side"])
def test_a_shape_that_is_no_body_of_revolution_is_named_so(tmp_path, shape):
    """A cube (or a bar) is no rocket, and two rockets in one file have no one axis: incomplete, saying why
    (not "a body tube alone")."""
    import trimesh
    if shape == "cube":
        tris = trimesh.creation.box(extents=(0.04, 0.04, 0.04)).triangles
    else:
        one = windtunnel.load(ROOT / "meshes" / "alpha.stl").mesh.triangles
        tris = np.concatenate([one, one + np.array([0.0, 0.06, 0.0])])
    rocket = windtunnel.load(_write(tmp_path / "shape.stl", np.asarray(tris)))
    assert rocket.mesh.info["kind"] == "part"
    a = windtunnel.analyze(rocket)
    assert a.verdict == "incomplete" and "not a body of revolution" in a.reason


def test_a_coarsely_faceted_tube_is_still_round(tmp_path):
    """A 12-sided export of a plain tube is a body tube alone, not "not a body of revolution"."""
    x, r = np.array([0.0, 0.0, 0.3, 0.3]), np.array([0.0, 0.012, 0.012, 0.0])   # end faces to the axis
    rocket = windtunnel.load(_write(tmp_path / "tube12.stl", meshing.revolve(x, r, 12)))
    assert rocket.incomplete and "body tube alone" in rocket.incomplete[0]


def test_a_plume_aft_of_the_fins_is_named(tmp_path):
    design = _alpha()
    x, r = meshing.body_profile(design)
    x, r = np.r_[x[:-1], x[-1] + 0.06], np.r_[r[:-1], 0.0]         # a cone to a point, 60 mm aft of the tail
    fins = [meshing.fin_plate(design.fins[0], a) for a in design.fins[0].fin_angles()]
    rocket = windtunnel.load(_write(tmp_path / "plume.stl", np.concatenate([meshing.revolve(x, r, 96)] + fins)))
    assert any("narrows to a point" in w and "plume" in w for w in rocket.warnings)
    assert rocket.mesh.info["kind"] == "whole"


def test_a_motor_tube_sticking_out_a_few_mm_is_a_step_down_to_it(tmp_path):
    """A 1.08 m rocket whose motor tube sticks out 5 mm (two of the 400 stations): its tail was a boat tail of
    "no named shape" (the measured profile as a table). It is a step down to that tube, said; the step's CNα
    (Barrowman's, negative) is kept, so the CP is the one of the same step read as a table."""
    design, k = _alpha(), 4.0
    x, r = meshing.body_profile(design)
    tail = design.length * k
    mmt = meshing.revolve([tail - 0.28, tail + 0.005, tail + 0.005, tail - 0.28], [0.0304, 0.0304, 0.0288, 0.0288],
                          96, closed=True)
    f = design.fins[0]
    fins = dataclasses.replace(f, planform=tuple((a * k, b * k) for a, b in f.planform), body_radius=f.body_radius * k,
                               x_root_le=f.x_root_le * k, thickness=f.thickness * k)
    tris = np.concatenate([meshing.revolve(x * k, r * k, 96), mmt] + [meshing.fin_plate(fins, a) for a in
                                                                       fins.fin_angles()])
    rocket = windtunnel.load(_write(tmp_path / "mmt.stl", tris), material="PLA")
    assert not [w for w in rocket.warnings if "no named shape" in w]
    assert any(w.startswith("the tail steps down at x = 1079.6 mm to a tube 60.8 mm across reaching 5.4 mm further "
                            "aft (a motor tube sticking out?)") for w in rocket.warnings), rocket.warnings
    step, tube = rocket.body[-2:]
    assert (step.kind, tube.kind) == ("transition", "body") and tube.r_fore == tube.r_aft == pytest.approx(0.0304, 1e-3)
    close(windtunnel.analyze(rocket).aero.cp, 0.8853, 0.001)


def test_bundled_meshes_are_whole_rockets():
    for path in sorted((ROOT / "meshes").glob("*.stl")):
        rocket = windtunnel.load(path)
        assert rocket.mesh.info["kind"] == "whole", path
        assert len(noses(rocket)) == 1, path
        continuous(rocket)


def canted_plate(fins, angle, cant):
    """A fin plate turned by ``cant`` about its span line (the radial line through its root mid-chord)."""
    plate = meshing.fin_plate(fins, angle)
    xc = fins.x_root_le + 0.5 * fins.root_chord
    radial = np.array([0.0, math.cos(angle), math.sin(angle)])
    tangential = np.array([0.0, -math.sin(angle), math.cos(angle)])
    rel = plate - np.array([xc, 0.0, 0.0])
    x, t = rel[..., 0], rel @ tangential
    c, s = math.cos(cant), math.sin(cant)
    x2, t2 = x * c - t * s, x * s + t * c
    return (np.array([xc, 0.0, 0.0]) + x2[..., None] * np.array([1.0, 0.0, 0.0])
            + (rel @ radial)[..., None] * radial + t2[..., None] * tangential)


@pytest.mark.parametrize("cant_deg", [10.0, -6.0])
def test_canted_fins_are_measured_in_their_own_plane(tmp_path, cant_deg):
    design = _alpha()
    fins = design.fins[0]
    x, r = meshing.body_profile(design)
    tris = np.concatenate([meshing.revolve(x, r, 96)]
                          + [canted_plate(fins, a, math.radians(cant_deg)) for a in fins.fin_angles()])
    rocket = windtunnel.load(_write(tmp_path / "canted.stl", tris))
    got = rocket.fins[0]
    assert got.count == fins.count
    close(abs(math.degrees(got.cant)), abs(cant_deg), 0.05)
    close(got.root_chord, fins.root_chord)
    close(got.span, fins.span)
    close(got.thickness, fins.thickness, 0.05)
    # Barrowman's normal force does not depend on the cant: the CP is the design's.
    ref = windtunnel.analyze(dataclasses.replace(design, masses=(), motor=None)).aero.cp
    close(windtunnel.analyze(rocket).aero.cp, ref, 0.01)


@needs_real
def test_plain_3mf_reads_as_trimesh_reads_it():
    import trimesh

    from windtunnel.inputs.mesh import read

    path = REAL / "sv_engine-mount.3mf"
    ours, fmt, _ = read.read(path)
    theirs = np.asarray(trimesh.load(str(path), force="mesh", process=False).triangles, dtype=np.float32)
    assert fmt == "3MF" and ours.shape == theirs.shape
    assert np.array_equal(np.sort(ours.reshape(-1, 9), axis=0), np.sort(theirs.reshape(-1, 9), axis=0))
    assert read.declared_unit(path) == "mm"


# --- a copy in the same file: shells occupying the same space ----------------------------------------------

def _same_space(rocket):
    return [r for r in rocket.incomplete if "occupy the same space" in r]


@needs_real
def test_the_real_rocket_twice_a_hundredth_of_a_mm_apart_is_incomplete(tmp_path):
    """The EP-R1 mesh with a copy 0.01 mm off: its mass was twice the rocket's (2.00 cal, not 1.29), GO."""
    one = windtunnel.load(REAL / "epr1_sestava.stl").mesh.triangles
    rocket = windtunnel.load(_write(tmp_path / "dup.stl", np.concatenate([one, one + np.float32(1e-5)])),
                             material="PLA")
    (reason,) = _same_space(rocket)
    assert reason.startswith("8 of the mesh's 8 shells") and "delete the copy in CAD" in reason
    assert windtunnel.analyze(rocket).verdict == "incomplete"


def test_a_copy_triangulated_otherwise_is_incomplete(tmp_path):
    """A part exported twice, faceted differently (no triangle the same): only the shells' volume shows it."""
    design = _alpha()
    x, r = meshing.body_profile(design)
    fins = [meshing.fin_plate(design.fins[0], a) for a in design.fins[0].fin_angles()]
    body = [meshing.revolve(x, r, 96), meshing.revolve(x, r, 97, phase=0.01)]
    rocket = windtunnel.load(_write(tmp_path / "copy.stl", np.concatenate(body + fins)), material="PLA")
    (reason,) = _same_space(rocket)
    assert reason.startswith("2 of the mesh's 5 shells")
    alone = windtunnel.load(_write(tmp_path / "one.stl", np.concatenate(body[:1] + fins)), material="PLA")
    assert _same_space(alone) == [] and alone.mesh.info["kind"] == "whole"


def _nose_in_tube(wall):
    """The alpha design's nose, its 20 mm shoulder in the bore of a hollow tube of ``wall`` (m): (nose, tube)."""
    design = _alpha()
    nose = design.body[0]
    xs = nose.stations(40)
    R, tail = float(nose.radius(nose.x1)), design.length
    nose_tris = meshing.revolve(np.r_[xs, nose.x1, nose.x1 + 0.02, nose.x1 + 0.02],
                                np.r_[nose.radius(xs), R - wall, R - wall, 0.0], 96)
    return nose_tris, meshing.revolve([nose.x1, tail, tail, nose.x1], [R, R, R - wall, R - wall], 96, closed=True)


def test_parts_fitted_into_a_tube_are_no_copy(tmp_path):
    """A nose shoulder in the tube's bore, a centering ring inside it, fins with tabs through its wall and
    a glue fillet overlapping fin and tube: they overlap little or not at all, and stay a rocket."""
    design = _alpha()
    R, wall, tail = float(design.body[0].r_aft), 0.001, design.length
    nose_tris, tube = _nose_in_tube(wall)
    ring = meshing.revolve([tail - 0.05, tail - 0.045, tail - 0.045, tail - 0.05],
                           [R - wall, R - wall, 0.5 * R, 0.5 * R], 96, closed=True)
    fins = dataclasses.replace(design.fins[0], body_radius=R - 0.5 * wall)          # a tab into the wall
    plates = [meshing.fin_plate(fins, a) for a in fins.fin_angles()]
    import trimesh
    fillet = trimesh.creation.box(extents=(0.04, 0.002, 0.002))
    fillet.apply_translation([tail - 0.03, R, 0.0015])
    tris = np.concatenate([nose_tris, tube, ring, *plates, fillet.triangles])
    rocket = windtunnel.load(_write(tmp_path / "fitted.stl", tris), material="PLA")
    assert _same_space(rocket) == []


def test_a_spare_fin_lying_on_the_plate_beside_the_rocket_is_no_part_of_it(tmp_path):
    """A spare fin lying flat beside the tail, touching nothing: it was weighed into the rocket (and read
    as a fourth of its fins, "not evenly spaced"), GO. It is a part apart, as one standing upright is."""
    design = _alpha()
    x, r = meshing.body_profile(design)
    fins = design.fins[0]
    plates = [meshing.fin_plate(fins, a) for a in fins.fin_angles()]
    f = meshing.fin_plate(fins, 0.0)
    # flat across the axis at the tail (its thickness along x), 15 mm out from the fins' tips, between two fins
    spare = np.stack([design.length - fins.thickness / 2 + f[..., 2], f[..., 0] - f[..., 0].mean(),
                      f[..., 1] + fins.span + 0.015], axis=-1)
    turn = math.radians(60.0)
    y, z = spare[..., 1].copy(), spare[..., 2].copy()
    spare[..., 1], spare[..., 2] = math.cos(turn) * y - math.sin(turn) * z, math.sin(turn) * y + math.cos(turn) * z
    whole = [meshing.revolve(x, r, 96)] + plates
    rocket = windtunnel.load(_write(tmp_path / "spare.stl", np.concatenate(whole + [spare])), material="PLA")
    assert rocket.mesh.info["kind"] == "exploded"
    assert any(reason.startswith("a separate part beside the rocket touches no other (") for reason in
               rocket.incomplete), rocket.incomplete
    alone = windtunnel.load(_write(tmp_path / "alone.stl", np.concatenate(whole)), material="PLA")
    assert alone.mesh.info["kind"] == "whole"


def test_a_small_gap_ahead_of_the_tube_is_measured_as_it_is(tmp_path):
    """A nose 1 mm ahead of the tube was "1.4 mm of nothing at x = 69.4 mm", not 70 (the stations' strips,
    from the first one's centre): the gap is where the parts on either side end, from the nose tip."""
    rocket = _nose_ahead(tmp_path / "gap.stl", 0.001)
    nose = _alpha().body[0]
    (reason,) = rocket.incomplete
    assert f"(1.0 mm of nothing at x = {nose.x1 * 1000:.1f} mm:" in reason, reason


# --- a motor modelled in the mesh: weighed as plastic, and counted again with --motor -------------------------

def _motor(tris):
    return [w for w in windtunnel.load(tris, material="PLA").warnings if "the size of a motor" in w]


def _alpha_with(path, inside):
    """The alpha design as a CAD assembly: a nose with its shoulder in a hollow 0.5 mm tube, fins on it, and
    ``inside`` (triangles, m) in the tube."""
    design = _alpha()
    nose_tris, tube = _nose_in_tube(0.0005)
    plates = [meshing.fin_plate(design.fins[0], a) for a in design.fins[0].fin_angles()]
    return _write(path, np.concatenate([nose_tris, tube, *plates, *inside]))


def test_a_motor_modelled_in_the_motor_tube_is_said(tmp_path):
    """A C6 (18 × 70 mm) drawn solid at the tail was weighed as 22 g of PLA, and --motor added the real one: no
    one said so. A hollow motor tube, a hexagonal block, a tapered plug of that size and a small rocket's own
    solid 18 mm body are no motor."""
    tail = _alpha().length
    motor = meshing.revolve([tail - 0.07, tail - 0.07, tail, tail], [0.0, 0.009, 0.009, 0.0], 64)
    (said,) = _motor(_alpha_with(tmp_path / "motor.stl", [motor]))
    assert said.startswith("a closed shell, a solid cylinder 18 mm across and 70 mm long at 200–270 mm from the nose")
    assert "counted twice" in said and "delete the motor from the export" in said and "--mass" in said
    # weighed (--mass, the rocket without its motor): the motor given counts once, and it said "counted twice" and
    # "leave out --motor", which leaves nothing to fly; the share of --mass in the motor's place is what is off
    weighed = [w for w in windtunnel.load(tmp_path / "motor.stl", mass="30 g").warnings if "the size of a motor" in w]
    assert len(weighed) == 1 and "counted twice" not in weighed[0] and "leave out --motor" not in weighed[0]
    assert "part of the airframe's mass is placed where the motor is" in weighed[0]
    tube = meshing.revolve([tail - 0.07, tail, tail, tail - 0.07], [0.0095, 0.0095, 0.009, 0.009], 64, closed=True)
    across = 0.009 / math.sqrt(2.0 * math.pi / (6 * math.sin(math.pi / 3)))    # its corners 18 mm apart
    hexagon = meshing.revolve([tail - 0.07, tail - 0.07, tail, tail], [0.0, across, across, 0.0], 6)
    plug = meshing.revolve([tail - 0.07, tail - 0.07, tail, tail], [0.0, 0.006, 0.009, 0.0], 64)
    for name, part in (("tube", tube), ("hexagon", hexagon), ("plug", plug)):
        assert _motor(_alpha_with(tmp_path / f"{name}.stl", [part])) == [], name
    # a reloadable casing's 21 mm thrust ring, 3 mm of its 70 (its widest point was taken for its size: no motor)
    ringed = meshing.revolve([tail - 0.07, tail - 0.07, tail - 0.003, tail - 0.003, tail, tail],
                             [0.0, 0.009, 0.009, 0.0105, 0.0105, 0.0], 64)
    (said,) = _motor(_alpha_with(tmp_path / "ringed.stl", [ringed]))
    assert said.startswith("a closed shell, a solid cylinder 18 mm across and 70 mm long")
    # a small rocket whose 18 mm body is a solid cylinder (its nose and fins apart): its outside, not a part in it
    design = dataclasses.replace(_alpha(), masses=())
    nose = design.body[0]
    xs = nose.stations(40)
    small = np.concatenate([meshing.revolve(np.r_[xs, nose.x1], np.r_[nose.radius(xs), 0.0], 64),
                            meshing.revolve([nose.x1, nose.x1, tail, tail], [0.0, 0.009, 0.009, 0.0], 64)]
                           + [meshing.fin_plate(dataclasses.replace(design.fins[0], body_radius=0.009), a)
                              for a in design.fins[0].fin_angles()])
    assert _motor(_write(tmp_path / "small.stl", small)) == []
    # a printed solid 24 mm body with a fin-can sleeve over its aft 140 mm: its fore end is the rocket's outside
    solid = meshing.revolve([nose.x1, nose.x1, tail, tail], [0.0, 0.012, 0.012, 0.0], 64)
    sleeve = meshing.revolve([tail - 0.14, tail, tail, tail - 0.14], [0.0135, 0.0135, 0.012, 0.012], 64, closed=True)
    sleeved = np.concatenate([meshing.revolve(np.r_[xs, nose.x1], np.r_[nose.radius(xs) * 0.012 / nose.r_aft, 0.0], 64),
                              solid, sleeve]
                             + [meshing.fin_plate(dataclasses.replace(design.fins[0], body_radius=0.0135), a)
                                for a in design.fins[0].fin_angles()])
    assert _motor(_write(tmp_path / "sleeved.stl", sleeved)) == []


@needs_real
def test_the_real_rt_demo_motor_is_said():
    (said,) = [w for w in load("rt_demo.stl").warnings if "the size of a motor" in w]
    assert said.startswith("a closed shell, a solid cylinder 13 mm across and 47 mm long at 80.6–127.6 mm")


# --- parts a few mm apart along the axis: the shoulder still in the bore, nothing missing on the axis -------------

@needs_real
@pytest.mark.parametrize("gap", [1.0, 2.0])
def test_the_real_rocket_with_its_nose_pulled_off_by_a_mm_or_two_is_exploded(tmp_path, gap):
    """EP-R1 with its nose 2 mm off the tube (the shoulder still in it) read as assembled, GO: only a gap longer
    than the shoulder (nothing on the axis) was seen. Its own fit (0.25 mm between nose and tube) stays whole."""
    from windtunnel.inputs.mesh import read, shells
    tris = read.read(REAL / "epr1_sestava.stl")[0].copy()
    label = shells.labels(tris)
    nose = label == label[np.argmax(tris[:, :, 2].max(axis=1))]       # z up, the nose at +z
    tris[nose, :, 2] += np.float32(gap)
    rocket = windtunnel.load(_write(tmp_path / "pulled.stl", tris * np.float32(0.001)), material="PLA")
    assert rocket.mesh.info["kind"] == "exploded"
    (reason,) = rocket.incomplete
    assert reason.startswith(f"an exploded assembly: the parts stand apart along the axis ({gap + 0.25:.3g} mm of "
                             "air between two shells at x = 50.09 mm, all round it"), reason
    assert load("epr1_sestava.stl", material="PLA").mesh.info["kind"] == "whole"


def test_a_nose_fitted_with_a_tenth_of_a_mm_clearance_is_assembled(tmp_path):
    """A shoulder 0.1 mm under the bore and the nose 0.1 mm ahead of the tube is a fit, not an exploded view."""
    design = _alpha()
    nose_tris, tube = _nose_in_tube(0.0005)
    shoulder, nose = nose_tris.copy(), design.body[0]
    inner = (shoulder[..., 0] >= nose.x1 - 1e-9) & (np.hypot(shoulder[..., 1], shoulder[..., 2]) < nose.r_aft - 4e-4)
    shoulder[..., 1:] *= np.where(inner, 1.0 - 0.0001 / (nose.r_aft - 0.0005), 1.0)[..., None]
    shoulder[..., 0] -= 0.0001
    plates = [meshing.fin_plate(design.fins[0], a) for a in design.fins[0].fin_angles()]
    rocket = windtunnel.load(_write(tmp_path / "fit.stl", np.concatenate([shoulder, tube, *plates])), material="PLA")
    assert rocket.mesh.info["kind"] == "whole" and rocket.incomplete == ()


# --- a mesh far from the origin: float32 arithmetic on the file's offset ------------------------------------------

@needs_real
def test_the_real_rocket_250_m_from_the_origin_reads_as_it_does_at_it(tmp_path):
    """rt_demo moved by (250, 100, 0) m in a binary (float32) STL: each float32 product carried the offset's
    rounding (1/64 mm), a fin's root corner fell off the root, the fins were read with no root chord and every
    command crashed (ZeroDivisionError in the fins' thickness over their root chord). Centred first, in float64,
    it reads as the rocket at the origin does."""
    from windtunnel.inputs.mesh import read
    tris = read.read(REAL / "rt_demo.stl")[0]
    path = tmp_path / "far.stl"
    path.write_bytes(meshing.stl_bytes(tris + np.array([250000.0, 100000.0, 0.0], np.float32)))
    near, far = load("rt_demo.stl"), windtunnel.load(path)
    (fins,) = far.fins
    assert fins.count == 4
    for key in ("root_chord", "span", "thickness"):
        close(getattr(fins, key), getattr(near.fins[0], key), 2e-3)
    close(far.length, near.length, 1e-4)
    assert windtunnel.assess(far).ready == windtunnel.assess(near).ready


def test_a_fin_with_no_root_chord_fails_its_check_rather_than_crashing():
    """A fin outline meeting the body at one corner (as the far rocket's fins were read) has no root chord to
    divide its thickness by: the fins check fails, naming it, instead of a ZeroDivisionError."""
    design = _alpha()
    fins = dataclasses.replace(design.fins[0], kind="freeform", planform=((0.0, 0.0), (-0.02, 3e-5), (0.0, 0.01)))
    checked = windtunnel.assess(dataclasses.replace(design, fins=(fins,)))
    (said,) = [c for c in checked.checks if c.name == "fins" and c.status == "fail"]
    assert "have no root chord" in said.message and checked.ready == "no-go"


@needs_real
def test_a_fin_cut_with_no_root_edge_is_left_out_and_said(tmp_path, monkeypatch):
    """The far rocket read without centring (as before) cut a fin's outline with one corner on the root, and that
    fin stood for the set: such an outline is left out, said, and the set read from the other fins. (The corner
    off the root by the rounding is now taken as on its root, a root tilted by 1/64 mm: ``fins._tilted_root``;
    as the clip alone cut it, it is left out.)"""
    import importlib

    from windtunnel.inputs.mesh import corners as mesh_corners, fins as mesh_fins, read
    mesh_load = importlib.import_module("windtunnel.inputs.mesh.load")   # the module, not the function it exports
    monkeypatch.setattr(mesh_load, "_centred_if_far", lambda tris, lo, hi: (tris, lo, hi))
    tris = read.read(REAL / "rt_demo.stl")[0]
    path = tmp_path / "far.stl"
    path.write_bytes(meshing.stl_bytes(tris + np.array([250000.0, 100000.0, 0.0], np.float32)))
    tilted = windtunnel.load(path, material="PLA")
    assert not any("has no root edge along the body" in w for w in tilted.warnings), tilted.warnings
    close(tilted.fins[0].root_chord, load("rt_demo.stl").fins[0].root_chord, 5e-3)   # float32 250 m out: 1/64 mm
    monkeypatch.setattr(mesh_fins, "_tilted_root", lambda x, y, clipped, delta: clipped)
    # (and its body read at the median ray, as then: read at its polygon's corners, corners.py, 0.03 % wider, the
    # clip no longer cuts that corner off its root)
    monkeypatch.setattr(mesh_corners, "corner_radius", lambda envelope, median: median)
    rocket = windtunnel.load(path, material="PLA")
    assert any("has no root edge along the body" in w for w in rocket.warnings), rocket.warnings
    (fins,) = rocket.fins
    close(fins.root_chord, load("rt_demo.stl").fins[0].root_chord, 2e-3)
    assert windtunnel.assess(rocket).ready == windtunnel.assess(load("rt_demo.stl", material="PLA")).ready


# --- a small loose part ahead of the nose, off the axis: it set the nose tip ------------------------------------

def _rt_demo_with(tmp_path, name, extra_mm):
    """rt_demo.stl (mm, z up, its nose tip at z = 123.6) with the triangles ``extra_mm`` (mm) added."""
    from windtunnel.inputs.mesh import read
    tris = read.read(REAL / "rt_demo.stl")[0]
    path = tmp_path / name
    path.write_bytes(meshing.stl_bytes(np.concatenate([tris, np.asarray(extra_mm, np.float32)])))
    return path


def _cube(size, centre):
    import trimesh
    box = trimesh.creation.box([size] * 3)
    box.apply_translation(centre)
    return box.triangles


@needs_real
@pytest.mark.parametrize("name, extra, where, taken", [
    ("cube", _cube(2.0, (5.0, 0.0, 163.6)), "a separate part touching no other lies outside the rocket along its "
     "axis (2 mm across, 39–41 mm ahead of the nose tip, 5 mm off the axis): ",
     "it is left out of the rocket's outline (the rocket is read from its own nose tip, 127.6 mm long; with it the "
     "mesh is 168.6 mm), but weighed into it"),
    # a lone triangle is an open piece: named as one, whatever the options (test_holefix_findings)
    ("triangle", [[(5.0, 0.0, 163.6), (6.0, 0.0, 163.6), (5.0, 1.0, 163.6)]],
     "a stray open piece lies apart from the rocket (1 triangle, 1 mm across 40 mm ahead of the nose tip, 40.3 mm "
     "from the rocket): ", "left out of its outline and its volume"),
    ("aft triangle", [[(5.0, 0.0, -44.0), (6.0, 0.0, -44.0), (5.0, 1.0, -44.0)]],
     "a stray open piece lies apart from the rocket (1 triangle, 1 mm across 40 mm behind the aft end, 40 mm from "
     "the rocket): ", "left out of its outline and its volume")],
    ids=["cube", "triangle", "aft triangle"])
def test_a_loose_part_off_the_axis_ahead_of_the_nose_or_behind_the_tail_is_no_part_of_the_rocket(tmp_path, run_cli,
                                                                                               name, extra, where,
                                                                                               taken):
    """A 2 mm cube 40 mm ahead of rt_demo's nose tip and 5 mm off its axis (or a lone triangle there) became the
    nose tip: 168.6 mm long, not 127.6, and a --cg measured from the real tip read from the cube's station, so
    "--mass 12 g --cg 95 mm" was STABLE / GO where rt_demo is UNSTABLE / NO-GO. On the axis the same cube is an
    exploded view, and outside the body's radius a spare part; off the axis within it, it is the same: a part
    apart (one behind the tail lengthened the outline). The rocket is read without it, from its own nose tip."""
    path = _rt_demo_with(tmp_path, f"{name}.stl".replace(" ", "_"), extra)
    rocket = windtunnel.load(path, mass="12 g")
    assert rocket.mesh.info["kind"] == "exploded"
    close(rocket.length, load("rt_demo.stl").length, 1e-4)
    close(rocket.fins[0].x_root_le, load("rt_demo.stl").fins[0].x_root_le, 1e-4)
    (reason,) = rocket.incomplete
    assert reason.startswith(where), reason
    assert taken in reason, reason
    extras = tmp_path / "extras.toml"
    extras.write_text('units = { length = "mm", mass = "g" }\n[motor]\ndesignation = "A10-3T"\nmount_diameter = 13.2\n')
    code, out, _ = run_cli("analyze", path, "--mass", "12 g", "--cg", "95 mm", "--with", extras, "--json")
    assert json.loads(out)["ready"] == "incomplete"
    alone = json.loads(run_cli("analyze", REAL / "rt_demo.stl", "--mass", "12 g", "--cg", "95 mm", "--with", extras,
                               "--json")[1])
    assert alone["ready"] == "no-go" and alone["verdict"] == "unstable"


# --- a loose part beside the body, within its length, closed or open ------------------------------------------

def _opened(tris):
    """``tris`` with the triangles of its largest shell round one of its triangles left out (a hole the repair
    cannot fill: one triangle's it fills): an open mesh (no volume), the rest as it was."""
    from windtunnel.inputs.mesh import shells
    label = shells.labels(tris)
    first = tris[np.flatnonzero(label == np.bincount(label).argmax())[0]]
    touching = (tris[:, :, None, :] == first[None, None, :, :]).all(axis=3).any(axis=(1, 2))
    return tris[~(touching & (label == np.bincount(label).argmax()))]


def _lug(centre):
    import trimesh
    lug = trimesh.creation.annulus(1.5, 2.0, 15.0)
    lug.apply_translation(centre)
    return lug.triangles


@needs_real
@pytest.mark.parametrize("closed", [True, False], ids=["closed", "open"])
@pytest.mark.parametrize("extra, where, gap", [
    (_cube(2.0, (10.9, 0.0, 60.0)), "2 mm across at 62.6–64.6 mm from the nose tip, ", 3.0),
    (_cube(2.0, (7.7, 7.7, 10.0)), "2 mm across at 112.6–114.6 mm from the nose tip, ", 2.59),   # between two fins
    (_lug((0.0, -10.9, 60.0)), "15 mm across at 56.1–71.1 mm from the nose tip, ", 2.0)],
    ids=["cube 3 mm off", "cube between fins", "lug 2 mm off"])
def test_a_loose_part_beside_the_body_is_no_part_of_the_rocket(tmp_path, closed, extra, where, gap):
    """A 2 mm cube or a loose launch lug a few mm off rt_demo's tube, within its length, touching nothing: in a
    closed mesh a cube 3 mm off was a spare part (a lug 2 mm off was not: 1/4 of the body radius was asked), and
    in an open one nothing was looked for: a rocket, the piece weighed into it and read as a lug. It is an
    exploded view, its size and place named, the rocket's outline read without it."""
    from windtunnel.inputs.mesh import read
    tris = read.read(REAL / "rt_demo.stl")[0]
    tris = tris if closed else _opened(tris)
    path = tmp_path / "beside.stl"
    path.write_bytes(meshing.stl_bytes(np.concatenate([tris, np.asarray(extra, np.float32)])))
    rocket = windtunnel.load(path, mass="12 g")
    assert rocket.mesh.info["kind"] == "exploded", rocket.incomplete
    (reason,) = [r for r in rocket.incomplete if r.startswith("a separate part beside the rocket touches no other (")]
    assert where in reason, reason
    said = float(reason.split(where)[1].split(" mm from the nearest")[0])
    assert abs(said - gap) <= 0.02, reason
    assert "left out of the rocket's outline, but weighed into it" in reason, reason
    assert rocket.lugs == () and [f.count for f in rocket.fins] == [4]
    close(rocket.length, load("rt_demo.stl").length, 1e-4)


@needs_real
def test_an_open_rocket_with_its_parts_in_place_is_a_rocket(tmp_path):
    """rt_demo opened (one triangle left out): its fins are shells of their own standing on the tube, its motor
    one inside it; nothing is apart, and it reads as the rocket it is."""
    from windtunnel.inputs.mesh import read
    path = tmp_path / "open.stl"
    path.write_bytes(meshing.stl_bytes(_opened(read.read(REAL / "rt_demo.stl")[0])))
    rocket = windtunnel.load(path, mass="12 g")
    assert not rocket.mesh.info["watertight"]
    assert rocket.mesh.info["kind"] == "whole" and rocket.mesh.info["part"] == "rocket", rocket.incomplete
