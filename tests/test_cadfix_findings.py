"""A mesh tester's findings: a unit ruled out by a hair taken as certain; a two-stage stack judged as one rocket; a
motor mount recessed into the tail ignored; a motor fit passed in a unit only guessed; two fins of three not said to
be one missing. Independent numbers: the meshes are built here (trimesh), their sizes and stations chosen."""
from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

ROOT = Path(__file__).resolve().parents[1]


def _alpha(fin_thickness: float | None = None):
    design = windtunnel.load(ROOT / "examples" / "alpha.toml")
    fins = dataclasses.replace(design.fins[0], thickness=fin_thickness or design.fins[0].thickness)
    return dataclasses.replace(design, fins=(fins,), lugs=())


def _stl(path: Path, design, unit_m: float) -> Path:
    path.write_bytes(meshing.stl_bytes(np.asarray(meshing.rocket_mesh(design, lugs=False), np.float64) / unit_m))
    return path


def _note(rocket) -> str:
    return next(w for w in rocket.warnings if w.startswith("units:"))


# --- 1. a unit ruled out only by a hair -------------------------------------------------------------------------

def test_a_mini_rocket_whose_fins_are_just_under_the_usual_is_a_units_guess_not_a_big_rocket_in_cm(tmp_path):
    """The Alpha in mm with 0.3 mm fins (0.05 mm under the 0.35 mm floor): it was read as a 2.7 m rocket in cm,
    weighed 1000× and judged (OVERSTABLE, NO-GO, high power). Length and width fit mm as well as cm does: a guess,
    the mass not assessed, --units named; --units mm gives it."""
    path = _stl(tmp_path / "thin.stl", _alpha(0.0003), 0.001)
    bare = windtunnel.load(path, material="PLA")
    note = _note(bare)
    assert "a guess" in note and "mm: 0.27 m, fins 0.3 mm thick is only just outside the usual sizes" in note, note
    assert bare.mass_only and "the units are a guess" in bare.mass_only[0]
    assert windtunnel.analyze(bare).verdict == "incomplete"
    told = windtunnel.load(path, material="PLA", units="mm")
    assert not told.incomplete and told.length == pytest.approx(0.27, rel=2e-3)


def test_fins_well_under_the_usual_still_rule_the_reading_out(tmp_path):
    """0.28 mm fins (25 % under, thinner than any printed wall) are no near miss: the sizes read as cm alone."""
    rocket = windtunnel.load(_stl(tmp_path / "thinner.stl", _alpha(0.00028), 0.001), material="PLA")
    assert rocket.mesh.info["units_assumed"] == "cm" and "a guess" not in _note(rocket)


def test_a_heavy_mass_that_fits_the_reading_the_shape_ruled_out_names_the_units_first(tmp_path, run_cli):
    """0.28 mm fins rule mm out; a weighed 250 g over the volume in mm is 2,2xx kg/m³ (a solid drawing with its motor:
    above a built rocket's 2,000, inside any rocket's 8,000). It said 'did you mean --mass "250 oz"?' alone,
    dropping --units mm; the README's rule (the mass fits a reading the shape ruled out: --units first) holds."""
    path = _stl(tmp_path / "thinner.stl", _alpha(0.00028), 0.001)
    code, _, err = run_cli("analyze", path, "--mass", "250 g", "--cg", "180 mm")
    assert code == 2 and "did you mean --units mm (0.27 m long, 2,2" in err, err
    assert err.index("--units mm") < err.index('--mass "250'), err


# --- 2. a two-stage stack -------------------------------------------------------------------------------------

def test_a_mesh_of_a_two_stage_stack_is_not_judged_as_one_rocket(run_cli):
    """meshes/two_stage.stl: its sustainer's fins (span 42 on a 24.8 mm body, 265–320 mm of 395) were "3 forward
    fins (canards?)", and the stack judged as one rocket; the sustainer after separation was never assessed."""
    rocket = windtunnel.load(ROOT / "meshes" / "two_stage.stl", material="PLA")
    assert [f.name for f in rocket.fins] == ["3 fins", "3 forward fins (an upper stage's?)"]
    assert any("two-stage stack?" in r and "[[stage]]" in r and "upper stage's own mesh" in r
               for r in rocket.incomplete), rocket.incomplete
    code, out, _ = run_cli("analyze", ROOT / "meshes" / "two_stage.stl", "--material", "PLA", "--motor", "C6-3")
    assert code == 0 and "ready: GO" not in out and "verdict: INCOMPLETE" in out and "upper stage alone" in out


def test_canards_near_the_nose_stay_canards(tmp_path):
    """Canards at a third of the length (the freeform design with a forward set added) are no upper stage."""
    from windtunnel.model import FinSet, Structure
    base = windtunnel.load(ROOT / "examples" / "freeform.toml")
    canards = FinSet(name="canards", count=4, planform=((0, 0), (0.01, 0.02), (0.03, 0.02), (0.03, 0)),
                     x_root_le=0.15, thickness=0.002, body_radius=base.fins[0].body_radius,
                     structure=Structure(density=500))
    design = dataclasses.replace(base, fins=(base.fins[0], canards))
    rocket = windtunnel.load(_stl(tmp_path / "canards.stl", design, 0.001), density=1000)
    assert rocket.fins[1].name.endswith("(canards?)") and not rocket.incomplete


# --- 3. a motor mount recessed into the tail ----------------------------------------------------------------------

def _mounted(path: Path, mount_aft: float) -> Path:
    """A 500 mm rocket (mm), 40 mm body, its 18.4 mm mount tube 70 mm long ending ``mount_aft`` from the nose tip."""
    import trimesh
    from trimesh.creation import annulus, cone

    def at(m, x0, x1):   # a mesh spanning z 0…h, placed at stations x0…x1 (the nose tip at z = 500)
        m = m.copy()
        m.apply_translation([0, 0, (500.0 - x1) - m.bounds[0, 2]])
        return m
    parts = [at(cone(20.0, 100.0, sections=64), 0, 100), at(annulus(19.0, 20.0, 400.0, sections=64), 100, 500),
             at(annulus(9.2, 10.0, 70.0, sections=64), mount_aft - 70, mount_aft),
             at(annulus(10.0, 19.0, 3.0, sections=64), mount_aft - 60, mount_aft - 57),
             at(annulus(10.0, 19.0, 3.0, sections=64), mount_aft - 6, mount_aft - 3)]
    for k in range(3):
        pts = [(r, t, z) for r, z in ((19.8, 0), (69.8, 10), (69.8, 50), (19.8, 80)) for t in (-1.5, 1.5)]
        fin = trimesh.convex.convex_hull(np.array(pts))
        fin.apply_transform(trimesh.transformations.rotation_matrix(2 * math.pi * k / 3, [0, 0, 1]))
        parts.append(fin)
    trimesh.util.concatenate(parts).export(path)
    return path


@pytest.mark.parametrize("mount_aft, motor_aft", [(480.0, 480.0), (500.0, 500.0)])
def test_a_motor_sits_at_the_aft_end_of_a_mount_recessed_into_the_tail(tmp_path, run_cli, mount_aft, motor_aft):
    """The mount 410–480 in a 500 mm body: the C6 was placed flush with the tail (its CG at 465 mm, outside its
    mount) and "fits the mesh's motor mount"; it sits in its mount, its aft end at 480 (CG 445); flush stays flush."""
    path = _mounted(tmp_path / "mounted.stl", mount_aft)
    code, out, err = run_cli("analyze", path, "--material", "PLA", "--motor", "C6-3")
    assert code == 0, err
    row = next(line for line in out.splitlines() if line.strip().startswith("motor C6 "))
    assert row.split()[-2] == f"{motor_aft - 35:.1f}", row
    extras = tmp_path / "extras.toml"
    extras.write_text('units = { length = "mm", mass = "g" }\n[motor]\ndesignation = "C6-3"\n')
    rocket = windtunnel.load(path, material="PLA", extras=extras)
    assert rocket.motor.x_aft == pytest.approx(motor_aft / 1000, abs=2e-4)
    if mount_aft < 500:
        assert "where the mesh's motor mount ends, recessed" in out and "`position`" not in out


# --- 4. a motor fit in a unit only guessed ------------------------------------------------------------------------

def test_a_motor_fit_under_a_units_guess_says_it_depends_on_them(tmp_path, run_cli):
    """A 500 mm rocket drawn in inches (19.7 units: inches or cm): its 18.4 mm mount's bore read in cm is 7.2 mm,
    and the C6 does not fit it; "pass … The C6 fits" was shown beside "the units are a guess"."""
    import trimesh
    mesh = trimesh.load(_mounted(tmp_path / "mm.stl", 500.0))
    mesh.apply_scale(1 / 25.4)
    path = tmp_path / "in.stl"
    mesh.export(path)
    code, out, _ = run_cli("analyze", path, "--motor", "C6-3", "--material", "PLA")
    row = next(line for line in out.splitlines() if line.strip().startswith("motor_fit"))
    assert code == 0 and row.split()[1] == "warn", row
    assert "in in, not as" in row and "in cm: whether it fits depends on the units, a guess: give --units" in row
    code, out, _ = run_cli("analyze", path, "--motor", "C6-3", "--material", "PLA", "--units", "in")
    row = next(line for line in out.splitlines() if line.strip().startswith("motor_fit"))
    assert row.split()[1] == "pass", row


# --- 5. a fin missing from the export -----------------------------------------------------------------------------

@pytest.mark.parametrize("degrees, said", [((0, 120), "where 3 fins 120° apart would, 1 not there"),
                                           ((0, 90, 180), "where 4 fins 90° apart would, 1 not there"),
                                           ((0, 100, 240), None)])
def test_uneven_fins_where_evenly_spaced_ones_would_stand_ask_for_a_missing_fin(tmp_path, degrees, said):
    from windtunnel.inputs.design import from_dict
    design = from_dict({
        "units": {"length": "mm", "mass": "g"},
        "component": [{"kind": "nose", "shape": "ogive", "length": 120, "diameter": 40, "material": "balsa"},
                      {"kind": "body", "length": 400, "diameter": 40, "thickness": 1, "material": "cardboard"}],
        "fins": [{"root_chord": 40, "tip_chord": 20, "span": 40, "sweep": 25, "thickness": 2, "material": "balsa",
                  "count": len(degrees)}]})
    fins = dataclasses.replace(design.fins[0], offsets=tuple(math.radians(d) for d in degrees))
    mesh = windtunnel.load(_stl(tmp_path / "uneven.stl", dataclasses.replace(design, fins=(fins,)), 0.001))
    line = next(w for w in mesh.warnings if "not evenly spaced" in w)
    assert (said in line and "a fin missing from the export?" in line) if said else "missing" not in line, line
