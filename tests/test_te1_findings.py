"""Findings of a teacher's trial of meshes (te1): a mesh's motor bore is its own inner wall, not its outline."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing
from windtunnel.motor_choice import with_motor
from windtunnel.inputs.motors import find
from windtunnel.plausibility.motor_mount import motor_fit

ROOT = Path(__file__).resolve().parents[1]
CANDIDATES = [ROOT.parent / "shared" / "reference" / "realmesh",
              ROOT.parent.parent / "shared" / "reference" / "realmesh"]
REAL = next((p for p in CANDIDATES if p.is_dir()), CANDIDATES[0])
needs_real = pytest.mark.skipif(not REAL.is_dir(), reason=f"the real meshes are not here ({REAL})")


def _scaled_epr1(tmp_path, factor: float) -> Path:
    """EP-R1 (README: an 18.6 mm motor module along its aft 70 mm in a 22.6 mm hull) scaled by ``factor``."""
    rocket = windtunnel.load(REAL / "epr1_sestava.stl")
    path = tmp_path / f"epr1_x{factor:g}.stl"
    path.write_bytes(meshing.stl_bytes(rocket.mesh.triangles * np.float32(1000.0 * factor)))
    return path


def _fit(run_cli, path, motor: str, *options: str) -> dict:
    code, out, _ = run_cli("analyze", path, "--motor", motor, "--json", *options)
    assert code == 0
    return next(c for c in json.loads(out)["checks"] if c["name"] == "motor_fit")


@needs_real
def test_a_mesh_motor_is_fitted_to_its_motor_module_not_the_hull_outside(run_cli, tmp_path):
    """EP-R1 at 110 %: the D12 (24 mm) "fits the bore of 'body 2'" (24.85 mm, the hull's outside); its motor module
    is 20.5 mm inside. Unscaled, its C6 "sits loose in the bore of 'body 2' (22.59 mm)"; it fits its 18.6 mm module."""
    big = _fit(run_cli, _scaled_epr1(tmp_path, 1.1), "D12-3", "--units", "mm", "--cg", "290 mm", "--mass", "60 g")
    assert big["status"] == "fail" and big["limit"] == pytest.approx(1.1 * 0.01859, abs=1e-4)
    assert big["message"] == "The D12 is 24 mm wide, the mesh's motor mount only 20.46 mm: it does not fit."
    real = _fit(run_cli, REAL / "epr1_sestava.stl", "C6-3", "--cg", "255.7 mm", "--mass", "51.6 g")
    assert real["status"] == "pass" and real["message"] == "The C6 fits the mesh's motor mount."
    assert real["limit"] == pytest.approx(0.01859, abs=1e-4)


@needs_real
def test_a_mesh_motor_held_by_rings_is_fitted_to_their_hole(tmp_path):
    """dom_rocket_seated holds its C6 in printed rings (an 18 mm hole, a 14 mm engine block ahead of it) in a 44 mm
    tube: the ring's hole is the bore, found between the sections (it is thinner than their spacing)."""
    rocket = windtunnel.load(REAL / "dom_rocket_seated.stl", material="PLA")
    (fit,) = motor_fit(with_motor(rocket, find("C6-3")[0], 3.0))
    assert fit.status == "pass" and fit.bound == pytest.approx(0.0179, abs=2e-4), fit


def test_a_mesh_drawn_solid_gives_no_bore(tmp_path):
    """The Alpha drawn solid (meshing.rocket_mesh: an outline) "fit" its C6 in its 24 mm outside: the mesh shows no
    bore, so the fit is not judged (info, not a pass)."""
    path = tmp_path / "alpha.stl"
    path.write_bytes(meshing.stl_bytes(meshing.rocket_mesh(windtunnel.load(ROOT / "examples" / "alpha.toml"))
                                       / 0.001))
    (fit,) = motor_fit(with_motor(windtunnel.load(path, units="mm", material="PLA"), find("C6-5")[0], 5.0))
    assert fit.status == "info" and fit.limit == "bore unknown"
    assert fit.message.startswith("the bore for the C6 is not known from the mesh: the mesh is solid on its axis")


# --- a joint's allowance grows with the rocket --------------------------------------------------------------------

@needs_real
@pytest.mark.parametrize("factor", [1.2, 1.5])
def test_a_scaled_rocket_is_not_called_exploded(tmp_path, factor):
    """EP-R1 at 120 % and 150 % was "an exploded assembly … (1.4 mm of air … a fit's clearance is at most 0.5 mm)";
    unscaled its seated nose joint (1.17 mm of air, 1.69 mm outside) reads whole: the allowance, fixed in mm, now
    grows with the body's diameter, so the same joint drawn larger reads whole too."""
    rocket = windtunnel.load(_scaled_epr1(tmp_path, factor), material="PLA")
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete


def _pulled(tmp_path, name: str, up: int, mm: float, suffix: str = ".stl", **write) -> Path:
    """A real mesh with its foremost shell (the nose) moved ``mm`` forward along the file axis ``up``."""
    import trimesh

    parts = trimesh.load(REAL / name).split(only_watertight=False)
    nose = max(range(len(parts)), key=lambda i: parts[i].bounds[0][up])
    parts[nose].apply_translation([mm if axis == up else 0.0 for axis in range(3)])
    tris = np.asarray(trimesh.util.concatenate(list(parts)).triangles, dtype=np.float32)
    path = tmp_path / f"pulled{suffix}"
    if suffix == ".3mf":
        from cadformats import threemf
        path.write_bytes(threemf(tris, **write))
    else:
        path.write_bytes(meshing.stl_bytes(tris))
    return path


@needs_real
def test_a_nose_pulled_off_says_the_allowance_it_exceeds(tmp_path):
    """dom_rocket_seated's nose pulled 5 mm off is still exploded, and the message states the rule it broke, on
    this body (49.6 mm across: a relief 2 mm × 49.6 / 25), not a fixed "fit's clearance is at most 0.5 mm"."""
    rocket = windtunnel.load(_pulled(tmp_path, "dom_rocket_seated.stl", 1, 5.0), material="PLA")
    (reason,) = rocket.incomplete
    assert "of air between two shells" in reason and "a fit's clearance is at most 0.5 mm" not in reason
    assert "a relief's is at most 4 mm on a body 49.6 mm across" in reason, reason


@needs_real
def test_an_implausible_declared_unit_leads_the_reasons(tmp_path):
    """Millimetre numbers declared inch in a 3MF (EP-R1, its nose pulled 5 mm off: 10.7 m long) said only "an
    exploded assembly", the unit a warning below: the unit comes first."""
    path = _pulled(tmp_path, "epr1_sestava.stl", 2, 5.0, ".3mf", unit="inch", drawn_in="inch")
    (reason,) = windtunnel.load(path, material="PLA").incomplete
    assert reason.startswith('read in the unit the file declares (unit="inch"), the rocket is 10.5 m long, but its '
                             "size reads as mm (0.413 m): check the units (--units mm?); read so, an exploded "
                             "assembly"), reason


# --- launch lugs at several rolls ---------------------------------------------------------------------------------

def _with_lugs(tmp_path, width: float, rolls) -> Path:
    """The Alpha drawn solid with round rods ``width`` across, 50 mm long, standing on its body at ``rolls``."""
    import math

    import trimesh

    design = windtunnel.load(ROOT / "examples" / "alpha.toml")
    rods = []
    for angle in rolls:
        rod = trimesh.creation.cylinder(radius=width / 2, height=0.05, sections=32)
        rod.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, [0, 1, 0]))
        r = design.fins[0].body_radius + width / 2 - 0.0005
        rod.apply_translation([0.15, r * math.cos(math.radians(angle)), r * math.sin(math.radians(angle))])
        rods.append(np.asarray(rod.triangles))
    path = tmp_path / "lugs.stl"
    path.write_bytes(meshing.stl_bytes(np.concatenate([meshing.rocket_mesh(design, lugs=False), *rods]) / 0.001))
    return path


def test_two_launch_lugs_at_two_rolls_are_lugs(tmp_path):
    """Two 5 mm lugs at rolls 60° and 180° over the same stretch were "2 protrusions … side pods or blisters, or
    fins this thick"; one lug read as a lug. Lug-sized (at most 40 % of the body diameter and 16 mm), they are lugs."""
    rocket = windtunnel.load(_with_lugs(tmp_path, 0.005, (60, 180)), units="mm", material="PLA")
    assert rocket.mesh.info["kind"] == "whole" and not rocket.incomplete, rocket.incomplete
    assert len(rocket.lugs) == 2
    pods = windtunnel.load(_with_lugs(tmp_path, 0.012, (60, 180)), units="mm", material="PLA")
    assert "side pods or blisters" in pods.incomplete[0], pods.incomplete


# --- words -------------------------------------------------------------------------------------------------------

@needs_real
def test_nose_given_at_a_nose_cones_base_is_named_first():
    """olx_nose.stl with --nose - (its flat base) read as "a transition or body part alone", not saying why."""
    (reason,) = windtunnel.load(REAL / "olx_nose.stl", nose="-").incomplete
    assert reason.startswith("--nose - puts the nose at its flat end: leave --nose out (the pointed end is taken), "
                             "or give --nose + (so, a transition or body part alone"), reason
    assert windtunnel.load(REAL / "olx_nose.stl", nose="+").incomplete[0].startswith("a nose cone alone")


def test_a_single_fin_is_named_once(tmp_path):
    """A mesh's one fin was "1 fins", warned of as "1 fins: 1 fin(s) give no restoring force in their own plane"."""
    import dataclasses

    from windtunnel.analysis import analyze

    design = windtunnel.load(ROOT / "examples" / "alpha.toml")
    one = dataclasses.replace(design, fins=(dataclasses.replace(design.fins[0], count=1),))
    path = tmp_path / "one_fin.stl"
    path.write_bytes(meshing.stl_bytes(meshing.rocket_mesh(one, lugs=False) / 0.001))
    rocket = windtunnel.load(path, units="mm", material="PLA")
    assert rocket.fins[0].name == "1 fin"
    (few,) = [w for w in analyze(rocket).warnings if "restoring force" in w]
    assert few.startswith("1 fin gives no restoring force in its own plane"), few
