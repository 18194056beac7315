"""The unit a mesh is drawn in when the file does not say: each reading (mm, in, cm, m) tested on what a model
rocket measures (limits.py: its length, its airframe's diameter, the stock its fins are cut from, with --mass
the density over its volume). One reading fitting is taken; two fitting are a guess the mass and a flight are
not given on (a cm reading weighs 1000× a mm one), even where the airframe is a tube sold in just one of them.
Independent numbers: the meshes' own volumes (trimesh) and the stated units of the real meshes' sources.
"""
from __future__ import annotations

import dataclasses
import io
import json
import zipfile
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from windtunnel import meshing

ROOT = Path(__file__).resolve().parents[1]
REAL = next((p for p in (ROOT.parent / "shared" / "reference" / "realmesh",
                         ROOT.parent.parent / "shared" / "reference" / "realmesh") if p.is_dir()), None)


def alpha(scale: float = 1.0, fin_thickness: float | None = None):
    """The Alpha-like design, every length times ``scale`` (its fins ``fin_thickness`` m thick when given)."""
    design = windtunnel.load(ROOT / "examples" / "alpha.toml")
    body = tuple(dataclasses.replace(s, x0=s.x0 * scale, length=s.length * scale, r_fore=s.r_fore * scale,
                                     r_aft=s.r_aft * scale) for s in design.body)
    f = design.fins[0]
    fins = dataclasses.replace(f, planform=tuple((x * scale, y * scale) for x, y in f.planform),
                               x_root_le=f.x_root_le * scale, body_radius=f.body_radius * scale,
                               thickness=fin_thickness or f.thickness * scale)
    return dataclasses.replace(design, body=body, fins=(fins,), lugs=())


def write(path: Path, design, unit_m: float) -> tuple[Path, float]:
    """``design`` as an STL in units of ``unit_m`` metres; (the path, its volume in m³ by trimesh)."""
    import trimesh
    tris = np.asarray(meshing.rocket_mesh(design, lugs=False), np.float64)
    path.write_bytes(meshing.stl_bytes(tris / unit_m))
    flat = tris.reshape(-1, 3)
    return path, float(trimesh.Trimesh(flat, np.arange(len(flat)).reshape(-1, 3), process=False).volume)


def units_note(rocket) -> str:
    return next(w for w in rocket.warnings if w.startswith("units:"))


def test_a_rocket_in_cm_with_ordinary_fins_is_not_weighed_as_one_in_mm(tmp_path, run_cli):
    """A 1.08 m rocket drawn in cm (96 mm body, 8 mm fins) is 108 units long: as a 108 mm rocket in mm (9.6 mm
    body, 0.8 mm fins) it fits a model rocket as well. It was read as mm: its mass 1000× small, its flight a
    toy's. Now both readings are said, the mass is not assessed and no flight is flown; --units cm or the
    weighed --mass (a density only the cm reading makes plausible) gives it."""
    path, volume = write(tmp_path / "big_cm.stl", alpha(4.0), 0.01)
    bare = windtunnel.load(path, material="PLA")
    note = units_note(bare)
    assert "a guess" in note and "mm: 0.108 m" in note and "cm: 1.08 m" in note
    assert bare.mass_only and "the units are a guess" in bare.mass_only[0] and bare.cp_assessed
    doc = windtunnel.analyze(bare).to_dict()
    assert doc["verdict"] == "incomplete" and doc["launch"]["mass"] is None and doc["cp"] is not None
    code, _, err = run_cli("fly", path, "--material", "PLA", "--motor", "A8-3")
    assert code == 2 and "the units are a guess" in err and "Traceback" not in err

    told = windtunnel.load(path, material="PLA", units="cm")
    assert not told.incomplete and told.length == pytest.approx(4 * 0.27, rel=2e-3)
    assert told.mesh.item.mass == pytest.approx(1240.0 * volume, rel=1e-3)      # PLA over trimesh's volume

    weighed = windtunnel.load(path, mass="600 g")       # 77 kg/m³ over its volume in cm, 77,000 in mm
    assert weighed.mesh.info["units_assumed"] == "cm" and not weighed.mass_only
    assert "ruled out: mm" in units_note(weighed) and "kg/m³" in units_note(weighed)


@pytest.mark.parametrize("diameter_mm, sold", [(24.8, True), (23.0, False)])
def test_an_airframe_on_a_sold_tube_makes_a_reading_likelier_not_certain(tmp_path, diameter_mm, sold):
    """A 28 cm rocket with 1 mm fins: in cm (2.8 m, 248 mm wide, 10 mm fins) it fits a big rocket too. On a
    BT-50 (24.8 mm, Estes' catalogue) in mm and on no tube sold in cm, mm is shown, said to be on the BT-50; a
    tube's size was taken to settle it, but a drawing in another unit makes such coincidences (26 mm drawn in cm
    is a BT-80 in inches: GO at 8.67 cal for 2.84), so it stays a guess either way, the mass not assessed."""
    path, _ = write(tmp_path / "short.stl", alpha(diameter_mm / 24.0, fin_thickness=0.001), 0.001)
    rocket = windtunnel.load(path, material="PLA")
    assert rocket.mesh.info["units_assumed"] == "mm"
    assert rocket.mass_only and "give --units" in rocket.mass_only[0]
    assert ("BT-50" in units_note(rocket)) is sold and "a guess" in units_note(rocket)
    assert ("may be a coincidence" in rocket.mass_only[0]) is sold


REAL_UNITS = {   # what each source says it is drawn in (realmesh/README.md); Jorvik's (cm) a guess: below
    "c18_mala_raketka1.stl": "mm", "dom_rocket_seated.stl": "mm", "epr1_sestava.stl": "mm",
    "olx_nose.stl": "mm", "rt_demo.stl": "mm"}


@pytest.mark.skipif(REAL is None, reason="the real meshes are not here")
@pytest.mark.parametrize("name", sorted(REAL_UNITS))
def test_real_meshes_are_read_in_the_unit_their_source_states_without_a_guess(name):
    """Third-party exports with no unit in the file: a 24 mm fin can, a nose cone alone, a BT-5 rocket with
    2 mm fins... each is read in its source's unit, and none is left a guess (the sizes rule the other readings
    out: a 414 mm wide nose, 15–20 mm fins on a small rocket, a 4 m length)."""
    rocket = windtunnel.load(REAL / name)
    assert rocket.mesh.info["units_assumed"] == REAL_UNITS[name]
    assert not rocket.mass_only and "a guess" not in units_note(rocket)


@pytest.mark.skipif(REAL is None, reason="the real meshes are not here")
def test_a_real_rocket_in_cm_that_reads_as_mm_but_for_its_fins_is_a_guess():
    """Jorvik (cm: 2.68 m, 140 mm wide, 3 mm fins) in mm is 0.268 m, 14 mm wide, with 0.3 mm fins: out of the usual
    only by its fins, 0.05 mm under 0.35 mm, as a millimetre mini rocket's with thin fins is. It was read as cm with
    no doubt; nothing in the sizes tells the two apart, so it is a guess, and --units cm gives it."""
    bare = windtunnel.load(REAL / "jorvik_rocket_assembled.stl")
    assert bare.mass_only and "the units are a guess" in bare.mass_only[0]
    # (2.675 m to its fins' swept tips: root 246–261 cm, sweep 9.5, tip 12, README; 2.67 read at the coarse stations)
    assert "cm: 2.68 m fits a model rocket, and mm: 0.268 m, fins 0.3 mm thick is only just outside" in \
        units_note(bare)
    told = windtunnel.load(REAL / "jorvik_rocket_assembled.stl", units="cm")
    assert not told.mass_only and told.reference_diameter == pytest.approx(0.14, rel=0.01)


def test_json_of_a_units_guess_names_it(tmp_path, run_cli):
    path, _ = write(tmp_path / "big_cm.stl", alpha(4.0), 0.01)
    code, out, _ = run_cli("analyze", path, "--json", "--material", "PLA")
    doc = json.loads(out)
    assert code == 0 and doc["mesh"]["units_assumed"] == "mm" and doc["launch"]["mass"] is None
    assert any("the units are a guess" in r for r in doc["incomplete"])


@pytest.mark.skipif(REAL is None, reason="the real meshes are not here")
@pytest.mark.parametrize("name", ["epr1_sestava.stl", "dom_rocket_seated.stl"])
def test_a_3_5_m_rocket_drawn_in_metres_is_not_read_in_inches_unsaid(tmp_path, name):
    """A real mesh scaled to a 3.5 m rocket and written in metres: 3.5 in (89 mm) is also a rocket's length.
    EP-R1 (README: 407.6 long, hull 22.6, fins 0.8 thick; slender) is then 0.19 m wide with 6.9 mm fins in m, and in
    inches 5 mm wide with 0.17 mm fins (no tube nor fin stock is so thin): no reading fits all, so metres (nearest)
    is a guess said so and the mass is not assessed until --units says. dom (496 long, 49.6 wide, thick PETG fins)
    scaled so is 350 mm wide with 30 mm fins in metres (none of limits.py's airframes or fin stock): inches is
    taken, said with why metres is ruled out and how to give --units."""
    import trimesh
    mesh = trimesh.load(REAL / name)
    mesh.apply_scale(3.5 / max(mesh.extents))
    path = tmp_path / name
    mesh.export(path)
    rocket = windtunnel.load(path)
    (note,) = [w for w in rocket.warnings if w.startswith("units: assumed")]
    assert "give --units if that is wrong" in note
    if name.startswith("epr1"):
        assert rocket.length_unit == "m" and rocket.mesh.info["units_inferred"]
        assert any("the units are a guess" in r and "give --units" in r for r in rocket.mass_only), rocket.incomplete
        assert windtunnel.load(path, units="m").mass_only == ()
    else:
        assert rocket.length_unit == "in" and "ruled out: m: 3.5 m long, 350 mm wide, fins 30 mm thick" in note, note


def _alpha_3mf_declared(tmp_path, declared, design=None):
    import cadformats
    mm = (meshing.rocket_mesh(design or alpha()) * 1000).astype(np.float32)
    path = tmp_path / f"alpha_{declared}.3mf"
    with zipfile.ZipFile(io.BytesIO(cadformats.threemf(mm))) as z, zipfile.ZipFile(path, "w") as out:
        for name in z.namelist():        # the millimetre numbers, declared another unit
            out.writestr(name, z.read(name).replace(b'unit="millimeter"', f'unit="{declared}"'.encode()))
    return path


@pytest.mark.parametrize("declared, said", [("micron", "the rocket is 0."), ("meter", "the rocket is 2"),
                                            ("inch", "its sizes as declared (in: 6.86 m long, fins 51 mm thick) are no ")])
def test_a_3mf_declaring_the_wrong_unit_names_the_declaration_and_the_reading_that_fits(tmp_path, run_cli,
                                                                                       declared, said):
    """Millimetre numbers declared micron were refused as "--units: … did you mean --units m", which read
    the numbers as metres: a 127 m rocket ("did you mean --units cm"), and so on. The declaration is named,
    the reading of the file's own numbers that fits is given, and following it reads the rocket. Declared
    inch, its length is a rocket's but not its fins (no rocket has fins 2 in thick, and millimetres fit): it
    was read so, a 6.9 m rocket, GO."""
    path = _alpha_3mf_declared(tmp_path, declared)
    code, _, err = run_cli("analyze", path)
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert f'unit="{declared}" declared in the 3MF: {said}' in err and "did you mean --units mm" in err, err
    code, out, err = run_cli("analyze", path, "--units", "mm")
    assert code == 0, err


def test_a_wrong_declared_unit_is_named_before_the_with_file_measured_against_it(tmp_path, run_cli):
    """Millimetre numbers declared micron with --with: "the 70 mm motor reaches ahead of the nose tip" (of a
    0.3 mm rocket) was the error; the declaration is."""
    path = _alpha_3mf_declared(tmp_path, "micron")
    extras = tmp_path / "extras.toml"
    extras.write_text('units = { length = "mm", mass = "g" }\n[motor]\ndesignation = "C6-3"\n')
    code, _, err = run_cli("analyze", path, "--with", extras)
    assert code == 2 and 'unit="micron" declared in the 3MF' in err and "did you mean --units mm" in err, err


def test_a_mesh_1000_times_too_large_names_micron(tmp_path, run_cli):
    """No reading --units takes fits a rocket exported in micron: said, not asked of --units (not given)."""
    path = tmp_path / "alpha_um.stl"
    path.write_bytes(meshing.stl_bytes(meshing.rocket_mesh(alpha()) * 1e6))
    code, _, err = run_cli("analyze", path)
    assert code == 2 and len(err.strip().splitlines()) == 1 and "--units:" not in err, err
    assert "no unit --units takes (mm, cm, m, in, ft) gives a rocket's length; read as micron it is 0.2" in err, err
    assert "the export is 1000× too large" in err, err


def test_a_mass_given_1000_times_off_is_named_not_the_units(tmp_path, run_cli):
    """--mass 0.056 meant in kg (read as grams): its density over the mesh's volume fits no reading, but the
    shape fits millimetres alone. It said "the units are a guess … give --units"; the mass is the fault."""
    path = tmp_path / "alpha.stl"
    path.write_bytes(meshing.stl_bytes(meshing.rocket_mesh(alpha()) * 1000))
    volume = windtunnel.load(path).mesh.info["volume"]
    grams = float(f"{0.5 * 10.0 * volume * 1000:.3g}")    # about half the lightest density a rocket has
    code, _, err = run_cli("analyze", path, "--mass", f"{grams:g}")
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert f"--mass: {grams:g} g over the mesh's volume (" in err and "cm³ read in mm) is 5 kg/m³, lighter than" \
        in err and f'did you mean --mass "{grams * 1000:g} g"?' in err and "--units" not in err, err


def test_fins_one_printed_wall_thick_leave_mm_and_cm_open(tmp_path, run_cli):
    """The alpha with 0.4 mm fins (one perimeter from a 0.4 mm nozzle) read as a 2.7 m rocket in cm: fins under
    0.5 mm ruled millimetres out. Both readings now fit: a guess, said, the mass not assessed; --units mm is
    not questioned, and a weighed --mass, plausible in mm alone, settles it."""
    path, _ = write(tmp_path / "thin_fins.stl", alpha(fin_thickness=0.0004), 0.001)
    bare = windtunnel.load(path, material="PLA")
    note = units_note(bare)
    assert "assumed mm" in note and "a guess" in note and "mm: 0.27 m and cm: 2.7 m" in note, note
    assert bare.mass_only and "the units are a guess" in bare.mass_only[0]
    told = windtunnel.load(path, material="PLA", units="mm")
    assert not told.incomplete and not any("check the units" in w for w in told.warnings), told.warnings
    weighed = windtunnel.load(path, mass="150 g")
    assert weighed.mesh.info["units_assumed"] == "mm" and not weighed.mass_only
    assert weighed.length == pytest.approx(0.27, rel=2e-3)


def test_a_mass_that_fits_a_reading_the_sizes_ruled_out_names_the_units_first(tmp_path, run_cli):
    """Fins 0.28 mm thick (under any printed wall) rule millimetres out, so the sizes read as cm, where a
    weighed 150 g is 1.4 kg/m³. It said 'did you mean --mass "1.5e+05 g"?' alone; the unit was only assumed
    and the mass fits millimetres, so --units mm is named first."""
    path, _ = write(tmp_path / "thinner_fins.stl", alpha(fin_thickness=0.00028), 0.001)
    code, _, err = run_cli("analyze", path, "--mass", "150g", "--cg", "180mm")
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert "cm³ read in cm) is 1.3" in err and "did you mean --units mm (0.27 m long, 1,3" in err, err
    assert err.index("--units mm") < err.index('--mass "1.5e+05 g"'), err


@pytest.mark.parametrize("unit_m, said", [(1.0, "0.27 mm long"), (0.01, "27 mm long")])
def test_a_wrong_units_option_is_named_before_the_with_file_measured_against_it(tmp_path, run_cli, unit_m, said):
    """A metre (or cm) export with --units mm and --with: "extras.toml: mass[0].position: 120 mm is behind the
    rocket's aft end (at 0.27 mm …)" blamed the extras file; without --with it is --units, as now with it."""
    path, _ = write(tmp_path / "alpha.stl", alpha(), unit_m)
    extras = tmp_path / "extras.toml"
    extras.write_text('units = { length = "mm", mass = "g" }\n[[mass]]\nname = "clay"\nmass = 5\nposition = 120\n')
    alone = run_cli("analyze", path, "--material", "PLA", "--units", "mm")
    code, _, err = run_cli("analyze", path, "--material", "PLA", "--units", "mm", "--with", extras)
    assert code == 2 and len(err.strip().splitlines()) == 1 and "extras.toml" not in err, err
    assert f"alpha.stl: --units: the rocket is {said}" in err and "did you mean --units" in err, err
    assert err == alone[2]


def _thin_finned_alpha_declared_cm(tmp_path):
    """The Alpha's millimetre numbers with 1.5 mm fins, declared centimetre: 2.7 m long with 15 mm fins, sizes
    some rocket has (not refused), but only millimetres fit a model rocket's (as rt_demo.stl's numbers do)."""
    return _alpha_3mf_declared(tmp_path, "centimeter", alpha(fin_thickness=0.0015))


def test_a_declared_unit_the_size_reads_otherwise_is_questioned(tmp_path):
    """A declared unit was trusted unsaid ("units: cm, as the file declares": a 2.7 m rocket), where --units cm
    on the same numbers is questioned. It is questioned as --units is; following the hint reads the rocket."""
    rocket = windtunnel.load(_thin_finned_alpha_declared_cm(tmp_path), material="PLA")
    assert rocket.length_unit == "cm"
    assert units_note(rocket).startswith('units: cm, as the file declares (unit="centimeter"); read so, the rocket '
                                         "is 2.7 m long, but its size reads as mm (0.27 m): check the units"), \
        rocket.warnings
    told = windtunnel.load(_thin_finned_alpha_declared_cm(tmp_path), material="PLA", units="mm")
    assert told.length == pytest.approx(0.27, rel=2e-3) and not any("check the units" in w for w in told.warnings)


@pytest.mark.parametrize("given", [None, "cm"])
def test_a_mass_too_light_for_a_declared_or_given_unit_is_refused(tmp_path, run_cli, given):
    """The density floor (10 kg/m³ over the volume) held only for an inferred unit: 100 g over the 2.7 m
    reading's volume (a declaration, or --units cm) is 1000× too light for any rocket, and was taken. Refused,
    the unit named first (the size questions it too), then the mass."""
    path = _thin_finned_alpha_declared_cm(tmp_path)
    options = ["--units", given] if given else []
    code, _, err = run_cli("analyze", path, "--mass", "100 g", *options)
    how = "as --units gives" if given else "as the file declares"
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert "--mass: 100 g over the mesh's volume (" in err and f"cm³ read in cm, {how}) is " in err, err
    assert "lighter than any rocket" in err and "did you mean --units mm (0.27 m long, " in err, err
    assert err.index("--units mm") < err.index('--mass "1e+05 g"'), err
    assert run_cli("analyze", path, "--mass", "100 g", "--units", "mm")[0] == 0


def test_a_cg_against_a_questioned_unit_names_the_unit_not_another_cg(tmp_path, run_cli):
    """--cg "180 mm" on the rocket read as 2.7 m (the declared cm) was answered 'did you mean "180 cm"?', which
    leads further from the unit's fault: the unit is named."""
    code, _, err = run_cli("analyze", _thin_finned_alpha_declared_cm(tmp_path), "--material", "PLA",
                           "--cg", "180 mm")
    assert code == 2 and "--cg: 180 mm is not a point inside this 27" in err, err
    assert "size reads as mm (0.27 m), not cm: check the units (--units mm)" in err and '"180 cm"' not in err, err


# --- a declared or given unit that makes sizes no rocket has, where no reading fits --------------------------------

def _rt_demo_mm(factor: float = 1.0) -> np.ndarray:
    from windtunnel.inputs.mesh import read
    return read.read(REAL / "rt_demo.stl")[0] * np.float32(factor)


EXTRAS = 'units = { length = "mm", mass = "g" }\n[motor]\ndesignation = "A10-3T"\nmount_diameter = 13.2\n'


@pytest.mark.skipif(REAL is None, reason="the real meshes are not here")
def test_a_3mf_declared_mm_whose_numbers_are_25_4_times_too_large_is_refused(tmp_path, run_cli):
    """rt_demo's numbers × 25.4 (inch numbers converted to mm twice) in a 3MF declaring millimetres: a 3.24 m
    rocket 350 mm wide with fins 51 mm thick was taken as declared, "--mass 15 g --cg 1600 mm" STABLE / GO (the
    same numbers in an STL are a units guess). A declared unit giving fins no rocket has is refused as the one
    giving a width no rocket has was, though no other reading fits; the density floor no longer waits on it."""
    import cadformats
    path = tmp_path / "x25.3mf"
    path.write_bytes(cadformats.threemf(_rt_demo_mm(25.4)))
    extras = tmp_path / "extras.toml"
    extras.write_text(EXTRAS)
    code, out, err = run_cli("analyze", path, "--mass", "15 g", "--cg", "1600 mm", "--with", extras)
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1, (out, err)
    assert ('unit="millimeter" declared in the 3MF: its sizes as declared (mm: 3.24 m long, fins 51 mm thick) are '
            "no model or high-power rocket's; no unit --units takes gives a model rocket's sizes; divided by 25.4 it "
            "is 0.128 m long") in err, err
    with pytest.raises(windtunnel.InputError, match="its sizes as declared"):
        windtunnel.load(path)


@pytest.mark.skipif(REAL is None, reason="the real meshes are not here")
def test_units_given_that_make_fins_no_rocket_has_are_held_to_the_density_and_questioned(tmp_path, run_cli):
    """The same numbers in an STL with --units mm: 15 g over the 3.24 m reading's volume is 0.1 kg/m³, under the
    10 kg/m³ floor, and was taken (the floor waited on a refusal of fins 51 mm thick that only a declared unit
    with another reading fitting got): refused. Without --mass, --units mm is questioned, where it was silent."""
    path = tmp_path / "x25.stl"
    path.write_bytes(meshing.stl_bytes(_rt_demo_mm(25.4)))
    code, _, err = run_cli("analyze", path, "--units", "mm", "--mass", "15 g", "--cg", "1600 mm")
    assert code == 2 and "--mass: 15 g over the mesh's volume (" in err and "lighter than any rocket" in err, err
    rocket = windtunnel.load(path, units="mm", material="PLA")
    # (its fins end at the tube's end, 123.6 in: 3.14 m; 3.11 was their last coarse station's reading)
    assert any(w.startswith("with --units mm the rocket is 3.14 m long, fins 51 mm thick: no model or high-power "
                            "rocket's: check the units") for w in rocket.warnings), rocket.warnings


@pytest.mark.skipif(REAL is None, reason="the real meshes are not here")
def test_a_coarsely_decimated_mesh_is_read_in_the_unit_its_body_fits(tmp_path):
    """EP-R1 decimated by clustering its vertices in 2.5 mm cells: its 0.8 mm fins measure 0.1 mm, so no reading
    fits; the nearest in sum was cm (4.07 m long, only the length out) over mm (0.407 m, only the fins out). The
    length and width are the surest sizes: mm, the body's unit, is taken (still a guess, said)."""
    import trimesh
    mesh = trimesh.load(REAL / "epr1_sestava.stl", process=False)
    mesh.merge_vertices()
    _, cell = np.unique(np.round(mesh.vertices / 2.5), axis=0, return_inverse=True)
    cell = cell.ravel()
    centres = np.zeros((cell.max() + 1, 3))
    np.add.at(centres, cell, mesh.vertices)
    centres /= np.bincount(cell)[:, None]
    faces = cell[mesh.faces]
    faces = faces[(faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2])]
    faces = faces[np.sort(np.unique(np.sort(faces, axis=1), axis=0, return_index=True)[1])]   # each face once
    path = tmp_path / "decimated.stl"
    path.write_bytes(meshing.stl_bytes(centres[faces].astype(np.float32)))
    rocket = windtunnel.load(path, mass="60 g")
    assert rocket.length_unit == "mm" and rocket.length == pytest.approx(0.4076, rel=0.01)
    assert any("the units are a guess" in r for r in rocket.mass_only), rocket.incomplete


def test_a_cg_against_a_unit_given_that_makes_no_rocket_names_the_unit_that_does(run_cli):
    """--units in on the millimetre Alpha reads a 6.86 m rocket, which no rocket is: the warning said only that,
    and --cg "184.3 mm" was answered 'did you mean "184.3 in"?' (a 6.9 m rocket's point) where its size reads as
    mm: the unit that fits is named, in both."""
    from conftest import ROOT
    code, _, err = run_cli("analyze", ROOT / "meshes" / "alpha.stl", "--units", "in", "--cg", "184.3 mm")
    assert code == 2 and "size reads as mm (0.27 m), not in: check the units (--units mm) first" in err, err
    assert '"184.3 in"' not in err
    code, out, err = run_cli("analyze", ROOT / "meshes" / "alpha.stl", "--units", "in")
    assert "with --units in the rocket is 6.86 m long, but its size reads as mm (0.27 m): check the units" in \
        out + err


def test_a_rocket_drawn_in_feet_is_named_in_the_hints(tmp_path, run_cli):
    """The Alpha exported in ft (windtunnel writes ft) read as a 0.886 m rocket, and `--mass "30 g"` was answered
    'did you mean --mass "30 oz"?': 30 g over its 4233 cm³ read in m is 7.09 kg/m³, over the ft reading 250. ft is
    still no reading inferred (a metre rocket reads as a model rocket in ft too): the hints name it, the mass's
    where no other fits, the note's where the metre reading only just fits (fins 11.6 mm thick, near 12.7)."""
    from windtunnel.inputs.mesh import scale
    path, _ = write(tmp_path / "alpha_ft.stl", alpha(), 0.3048)
    code, _, err = run_cli("analyze", path, "--mass", "30 g")
    assert code == 2 and "did you mean --units ft (0.27 m long, 2" in err, err
    feet = 0.3048
    thin = scale.Size(0.6 / feet, 0.041 / feet, 0.0035 / feet)   # 0.6 m long, 41 mm wide, 3.5 mm fins, in ft
    assert scale.infer_units(thin)[:2] == ("m", ("m",))
    note = scale.units_note(thin, "m", ("m",), "")
    assert "fins 11 mm thick is only just inside the usual sizes" in note and "(--units ft)" in note, note
    alpha_ft = scale.Size(0.8858, 0.0787, 0.002 / feet)   # the Alpha in ft: its 6.6 mm fins well inside, no hint
    assert "feet" not in scale.units_note(alpha_ft, "m", ("m",), "")
