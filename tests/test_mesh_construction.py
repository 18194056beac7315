"""A bare mesh's CG is an assumption (inputs/mesh/construction.py): no margin verdict on it until the user
says how it is built (--cg, --wall/--infill, --material/--density). The CG readings in the reason are checked
against trimesh's own centroids and against the same mesh analysed with that construction declared."""
from __future__ import annotations

import csv
import io
import json
import re
from pathlib import Path

import numpy as np
import pytest

import windtunnel

from conftest import ROOT

REAL = Path("/work/shared/reference/realmesh")
DOM = REAL / "dom_rocket_seated.stl"
needs_real = pytest.mark.skipif(not REAL.is_dir(), reason="the real meshes are not here")
C6 = '[motor]\ndesignation = "C6-3"\n'


def analyze(run_cli, *args):
    code, out, err = run_cli("analyze", *map(str, args), "--json")
    assert code == 0, err
    return json.loads(out)


def readings(reason: str) -> tuple[float, float]:
    """(solid, thin shell) balance points in mm, as the reason states them."""
    solid = re.search(r"as solid PLA the rocket balances at ([\d.]+) mm", reason)
    shell = re.search(r"as a thin shell printed with a 0\.8 mm wall and no infill at ([\d.]+) mm", reason)
    assert solid and shell, reason
    return float(solid.group(1)), float(shell.group(1))


@pytest.fixture
def extras(tmp_path):
    path = tmp_path / "ex.toml"
    path.write_text(C6, encoding="utf-8")
    return path


@needs_real
def test_bare_dom_is_incomplete_with_trimesh_centroids_in_its_reason(run_cli):
    import trimesh
    said = analyze(run_cli, DOM)
    assert said["verdict"] == "incomplete" and said["ready"] == "incomplete"
    assert said["launch"]["margin_cal"] is None and said["burnout"]["margin_cal"] is None
    assert said["envelope"] is None
    (reason,) = [r for r in said["incomplete"] if r.startswith("the CG is not known")]
    solid, shell = readings(reason)
    # Independent: trimesh's volume centroid and area-weighted surface centroid; nose tip at +y (README).
    mesh = trimesh.load(DOM)
    tip = mesh.bounds[1, 1] * 1.0
    area_centroid = (mesh.area_faces[:, None] * mesh.triangles_center).sum(0) / mesh.area_faces.sum()
    assert solid == pytest.approx(tip - mesh.center_mass[1], abs=0.2)
    # The shell reading: walls on the surface, solid where thinner than two (the 0.75 mm fuselage, the fins): between
    # the solid and the bare surface's centroid, within 2.5 % of the parts weighed whole (trimesh's split: each solid
    # where its area × 0.8 mm is more than its volume, else its surface).
    assert tip - mesh.center_mass[1] < shell < tip - area_centroid[1]
    parts = [(p.volume, p.center_mass[1]) if p.area * 0.8 >= p.volume
             else (p.area * 0.8, float(p.area_faces @ p.triangles_center[:, 1]) / p.area)
             for p in mesh.split(only_watertight=False)]
    assert shell == pytest.approx(tip - sum(m * y for m, y in parts) / sum(m for m, _ in parts), rel=0.025)
    assert "--cg" in reason and "--wall" in reason and "--material" in reason


@needs_real
def test_with_a_motor_the_readings_are_the_declared_builds_launch_cgs(run_cli, extras):
    said = analyze(run_cli, DOM, "--with", extras)
    assert said["verdict"] == "incomplete" and said["launch"]["margin_cal"] is None
    solid, shell = readings(said["reason"])
    as_solid = analyze(run_cli, DOM, "--with", extras, "--material", "PLA")
    as_shell = analyze(run_cli, DOM, "--with", extras, "--wall", "0.8 mm", "--infill", "0")
    assert solid == pytest.approx(as_solid["launch"]["cg"] * 1000, abs=0.05)
    assert shell == pytest.approx(as_shell["launch"]["cg"] * 1000, abs=0.05)
    assert readings(analyze(run_cli, DOM)["reason"]) != (solid, shell)   # the motor moves both aft
    # The same motor from --motor: the reason is said again with it in.
    assert readings(analyze(run_cli, DOM, "--motor", "C6-3")["reason"]) == (solid, shell)


@needs_real
@pytest.mark.parametrize("construction", [("--wall", "0.45 mm", "--infill", "5"), ("--cg", "322 mm"),
                                          ("--material", "PLA"), ("--density", "1240"),
                                          ("--mass", "143 g", "--cg", "322 mm")],
                         ids=["print", "cg", "material", "density", "mass-and-cg"])
def test_a_declared_construction_gives_a_verdict(run_cli, extras, construction):
    said = analyze(run_cli, DOM, "--with", extras, *construction)
    assert said["incomplete"] == [] and said["verdict"] != "incomplete"
    assert said["launch"]["margin_cal"] is not None
    if "--cg" in construction:
        assert said["launch"]["cg"] == pytest.approx(0.322)


@needs_real
def test_the_real_print_is_stable_and_the_solid_default_was_not(run_cli, extras):
    """The real rocket (PETG, 5 % infill, one 0.45 mm perimeter) flew on a C6-3: the print model says
    stable; the old solid default said overstable, nearly twice the margin."""
    printed = analyze(run_cli, DOM, "--with", extras, "--material", "PETG", "--wall", "0.45 mm", "--infill", "5")
    solid = analyze(run_cli, DOM, "--with", extras, "--material", "PLA")
    assert printed["verdict"] == "stable"
    assert solid["launch"]["margin_cal"] > 1.8 * printed["launch"]["margin_cal"]


@needs_real
def test_mass_alone_leaves_the_cg_assumed(run_cli, extras):
    said = analyze(run_cli, DOM, "--with", extras, "--mass", "143 g")
    assert said["verdict"] == "incomplete"
    assert "--mass gives the mass, not where it is" in said["reason"]
    (mesh,) = [c for c in said["components"] if c["name"].startswith("mesh")]
    assert mesh["mass"] == pytest.approx(0.143)
    solid = analyze(run_cli, DOM, "--with", extras, "--mass", "143 g", "--material", "PLA")
    assert solid["verdict"] != "incomplete"       # declared one solid material: the same spread, now said
    assert f"as a uniform solid the rocket balances at {solid['launch']['cg'] * 1000:.4g} mm" in said["reason"]


@needs_real
def test_pivot_runs_as_it_is_and_a_measured_cg_settles_it(run_cli, extras):
    code, out, err = run_cli("pivot", DOM, "--with", extras, "--pivots", "40", "--alpha", "0:30:3")
    assert code == 0, err
    assert out.splitlines()[1].startswith("  incomplete — the pivot test of this model as it is, at the CG assumed")
    code, out, err = run_cli("pivot", DOM, "--with", extras, "--pivots", "40", "--alpha", "0:30:3", "--cg", "322 mm",
                             "--json")
    assert code == 0, err
    said = json.loads(out)
    assert said["launch"]["cg"] == pytest.approx(0.322) and said["envelope"] is not None


def test_api_measured_cg_drops_only_the_cg_reason():
    rocket = windtunnel.load(ROOT / "meshes" / "alpha.stl")
    assert rocket.assumed_cg is not None and rocket.assumed_cg.reason in rocket.incomplete
    assert windtunnel.analyze(rocket).verdict == "incomplete"
    measured = windtunnel.analyze(rocket, cg=0.17)
    assert measured.verdict != "incomplete" and measured.rocket.incomplete == ()
    part = windtunnel.load(REAL / "olx_nose.stl") if (REAL / "olx_nose.stl").is_file() else None
    if part is not None:    # a nose cone alone stays incomplete for its own reason
        assert windtunnel.analyze(part, cg=0.03).verdict == "incomplete"


def test_batch_row_of_a_bare_mesh_is_incomplete_with_empty_margins(run_cli, tmp_path):
    out = tmp_path / "results.csv"
    code, _, err = run_cli("batch", ROOT / "meshes" / "alpha.stl", "--workers", "1", "-o", out)
    assert code == 0, err
    (row,) = csv.DictReader(io.StringIO(out.read_text()))
    assert row["verdict"] == "incomplete" and row["ready"] == "incomplete"
    assert row["launch_margin_cal"] == row["burnout_margin_cal"] == row["min_margin_cal"] == ""
    # what is there is still shown (the CP); the CG of an assumed build is not the rocket's, nor is its mass
    # unless weighed (solid PLA and a thin shell weigh apart): empty, as analyze shows "not assessed" and --json null
    assert float(row["cp"]) > 0 and row["launch_cg"] == "" and row["launch_mass"] == ""


@needs_real
def test_a_no_go_names_its_own_failure_not_the_incomplete_reason(run_cli, tmp_path):
    """dom with a C6-3, weighed (a mass only assumed is not flown), and no recovery: the verdict is incomplete
    (the CG is assumed), the rocket no-go because nothing deploys; the ready line said "for the reason above",
    which was the CG's."""
    extras = tmp_path / "ex.toml"
    extras.write_text('[motor]\ndesignation = "C6-3"\n')
    code, out, _ = run_cli("analyze", "/work/shared/reference/realmesh/dom_rocket_seated.stl", "--with", extras,
                           "--mass", "143 g")
    ready = next(line for line in out.splitlines() if line.strip().startswith("ready:"))
    assert "NO-GO" in ready and "for the reason above" not in ready and "recovery" in ready


def test_a_mesh_balanced_at_a_measured_cg_but_not_weighed_is_not_go(run_cli):
    """--cg measured, no --mass: the margin is the measured CG's, but the motor is not flown (its weight only
    assumed), so the rail exit, thrust-to-weight and recovery were never checked; the ready line said "GO"."""
    mesh = (ROOT / "meshes" / "alpha.stl", "--cg", "180 mm", "--with", ROOT / "meshes" / "extras" / "alpha.toml")
    said = json.loads(run_cli("analyze", *mesh, "--json")[1])
    assert said["verdict"] == "stable" and said["ready"] == "incomplete"
    assert {c["name"]: c for c in said["checks"]}["motor"]["value_text"] == "not flown"
    assert json.loads(run_cli("analyze", *mesh, "--mass", "40 g", "--json")[1])["ready"] != "incomplete"


def test_a_mesh_balanced_but_not_weighed_has_no_mass_nor_burnout_cg(run_cli, tmp_path):
    """--cg measured, no --mass: the solid-PLA mass (171.7 g for the 43.5 g Alpha, 4× too heavy) stood as the
    launch mass, the inertia about it and a burnout margin that passed, where the README says the mass is not
    assessed unless weighed. The launch CG and margin stand (measured); the burnout CG rests on the mass."""
    mesh = (ROOT / "meshes" / "alpha.stl", "--cg", "184 mm", "--motor", "C6-5")
    said = json.loads(run_cli("analyze", *mesh, "--json")[1])
    assert said["launch"]["cg"] == pytest.approx(0.184) and said["launch"]["margin_cal"] > 1
    assert said["launch"]["mass"] is None and said["launch"]["inertia"] is None
    assert all(said["burnout"][k] is None for k in ("mass", "cg", "margin_cal"))
    assert {"launch.mass", "burnout.cg", "burnout.margin_cal"} <= set(said["not_assessed"])
    burnout = {c["name"]: c for c in said["checks"]}["margin_burnout"]
    assert burnout["status"] == "info" and "at least the launch's" in burnout["message"]
    out = run_cli("analyze", *mesh)[1]
    assert re.search(r"burnout\s+not assessed\s+not known\s+not assessed", out) and "pitch inertia" not in out
    weighed = json.loads(run_cli("analyze", *mesh, "--mass", "20 g", "--json")[1])
    assert weighed["burnout"]["margin_cal"] > weighed["launch"]["margin_cal"] and "not_assessed" not in weighed
    run_cli("report", *mesh, "-o", tmp_path / "r.pdf")
    import pypdf
    page1 = pypdf.PdfReader(tmp_path / "r.pdf").pages[0].extract_text()
    assert "171.7 g" not in page1 and "not assessed" in page1


@needs_real
def test_a_part_alone_is_not_also_told_its_cg(run_cli):
    code, out, _ = run_cli("analyze", "/work/shared/reference/realmesh/olx_nose.stl")
    verdict = next(line for line in out.splitlines() if line.strip().startswith("verdict:"))
    assert "nose cone alone" in verdict and "CG is not known" not in verdict


@needs_real
def test_the_tables_do_not_show_an_assumed_cg_as_the_cg(run_cli, tmp_path):
    """The states showed "CG 236.3 mm" beside "not assessed": the solid reading, as if it were the rocket's."""
    extras = tmp_path / "ex.toml"
    extras.write_text('[motor]\ndesignation = "C6-3"\n')
    mesh = "/work/shared/reference/realmesh/dom_rocket_seated.stl"
    out = run_cli("analyze", mesh, "--with", extras)[1]
    launch = next(line for line in out.splitlines() if line.strip().startswith("launch "))
    assert "not known" in launch and "236.3" not in launch
    out = run_cli("analyze", mesh, "--with", extras, "--material", "PLA")[1]
    launch = next(line for line in out.splitlines() if line.strip().startswith("launch "))
    assert "236.3 mm" in launch


def test_readings_that_agree_are_said_once_with_trimesh_centroid(run_cli, tmp_path):
    """A rocket whose walls are all thinner than the nominal print's two 0.8 mm walls (a 1 mm cone shell and tube,
    1 mm fins): the print is the solid, and the reason says the one balance point for both readings."""
    import trimesh

    from windtunnel import meshing
    from windtunnel.model import FinSet
    r, t, nose, tail = 0.0124, 0.001, 0.1, 0.4
    parts = [meshing.revolve(np.array([0.0, nose, nose, t * 8.1]), np.array([0.0, r, r - t, 0.0]), 96, closed=True),
             meshing.revolve(np.array([nose, tail, tail, nose]), np.array([r, r, r - t, r - t]), 96, closed=True)]
    fins = FinSet(name="fins", count=3, planform=((0.0, 0.0), (0.025, 0.022), (0.05, 0.022), (0.05, 0.0)),
                  x_root_le=tail - 0.05, thickness=t, body_radius=r)
    tris = np.concatenate(parts + [meshing.fin_plate(fins, a) for a in fins.fin_angles()])
    path = tmp_path / "thin.stl"
    path.write_bytes(meshing.stl_bytes(tris / 0.001))
    said = analyze(run_cli, path)
    (reason,) = [r for r in said["incomplete"] if r.startswith("the CG is not known")]
    found = re.search(r"as solid PLA and as a thin shell printed with a 0\.8 mm wall and no infill the rocket "
                      r"balances at ([\d.]+) mm\)", reason)
    assert found, reason
    mesh = trimesh.Trimesh(vertices=tris.reshape(-1, 3), faces=np.arange(3 * len(tris)).reshape(-1, 3))
    assert float(found.group(1)) == pytest.approx(mesh.center_mass[0] * 1000, abs=0.2)

@needs_real
def test_the_coverage_row_of_a_mesh_of_unknown_cg_says_the_cg_is_missing(run_cli):
    """Its one failing row read "incomplete / every part modelled", where every part is modelled and the build
    (so the CG) is what is not known."""
    said = analyze(run_cli, DOM)
    (row,) = [c for c in said["checks"] if c["name"] == "coverage"]
    assert row["status"] == "fail" and "CG" in row["value_text"] and "CG" in row["limit_text"], row
    assert "part" not in row["value_text"] + row["limit_text"], row
