"""What a user trips on when trying windtunnel on real inputs: an incomplete model shows no margin anywhere,
a mesh that is no body of revolution shows its reason and no parts, and the verdict comes first."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from test_design_errors import GOOD
from windtunnel import meshing

ROOT = Path(__file__).resolve().parents[1]
CANDIDATES = [ROOT.parent / "shared" / "reference" / "realmesh",
              ROOT.parent.parent / "shared" / "reference" / "realmesh"]
REAL = next((p for p in CANDIDATES if p.is_dir()), CANDIDATES[0])
needs_real = pytest.mark.skipif(not REAL.is_dir(), reason=f"the real meshes are not here ({REAL})")
ALPHA = ROOT / "examples" / "alpha.toml"
MARGIN = re.compile(r"-?\d+\.\d\d cal\b")      # a margin as the report and the terminal print one


def _two_rockets(tmp_path) -> Path:
    """Two bundled Alpha-like meshes side by side in one file, 60 mm apart (their fins interleave)."""
    one = windtunnel.load(ROOT / "meshes" / "alpha.stl").mesh.triangles
    tris = np.concatenate([one, one + np.array([0.0, 0.06, 0.0], dtype=np.float32)])
    path = tmp_path / "two.stl"
    path.write_bytes(meshing.stl_bytes(tris / 0.001))
    return path


@needs_real
def test_report_of_a_part_prints_no_margin(run_cli, tmp_path):
    """A nose cone alone has a CP and a CG, but no margin: neither the line report prints nor any page of the
    PDF may give one (it did: "incomplete, incomplete, margin -0.46 cal at launch", and margins against α
    and Mach)."""
    from pypdf import PdfReader
    out = tmp_path / "nose.pdf"
    code, _, err = run_cli("report", REAL / "olx_nose.stl", "-o", out)
    assert code == 0
    assert "incomplete — Cannot assess the stability: a nose cone alone" in err and not MARGIN.search(err)
    text = "\n".join(page.extract_text() for page in PdfReader(out).pages)
    assert "not assessed" in text and not MARGIN.search(text), MARGIN.findall(text)


def test_two_rockets_side_by_side_show_the_reason_and_no_parts(run_cli, tmp_path):
    """No one axis runs through two rockets: the profile, "fins" and "lugs" found along the one taken are no
    parts of anything. The reason comes first; no part, fin or protrusion is shown or warned about."""
    path = _two_rockets(tmp_path)
    rocket = windtunnel.load(path)
    assert rocket.fins == () and rocket.lugs == ()
    assert not any("protrusion" in w or "fin" in w or "nose" in w for w in rocket.warnings), rocket.warnings
    code, out, _ = run_cli("analyze", path)
    assert code == 0
    lines = out.splitlines()
    assert lines[2].startswith("  verdict: INCOMPLETE — Cannot assess the stability: not a body of revolution")
    for noise in ("transition", "protrusion", "1 fins", "(lug?)", "CP (Barrowman)", "margin"):
        assert noise not in out, noise
    mass = rocket.masses[0].mass                   # the mesh's own mass is still given
    assert f"mass {mass * 1000:.1f} g" in out
    for command, output in (("pivot", ()), ("demo", ("-o", tmp_path / "demo.gif")),
                            ("worksheet", ("-o", tmp_path / "sheet.pdf"))):
        code, _, err = run_cli(command, path, *output)
        assert code == 2 and f"{command}: not a body of revolution" in err and "Traceback" not in err
    assert not list(tmp_path.glob("demo.gif")) and not list(tmp_path.glob("sheet.pdf"))
    code, _, err = run_cli("fly", path)
    assert code == 2 and "fly: not a body of revolution" in err
    from pypdf import PdfReader
    code, _, err = run_cli("report", path, "-o", tmp_path / "two.pdf")
    pages = [p.extract_text() for p in PdfReader(tmp_path / "two.pdf").pages]
    assert code == 0 and "not a body of revolution" in pages[0]
    sections = [line for p in pages for line in p.splitlines() if "Stability report ·" in line]
    assert sections and not any(name in line for line in sections
                                for name in ("Components", "Angle of attack", "Mach number")), sections


def test_the_verdict_comes_before_the_tables(run_cli):
    """The conclusion is on the first screen, above the components, the checks and the warnings."""
    code, out, _ = run_cli("analyze", ROOT / "examples" / "freeform.toml")
    lines = out.splitlines()
    verdict = next(i for i, line in enumerate(lines) if line.startswith("  verdict: "))
    ready = next(i for i, line in enumerate(lines) if line.startswith("  ready: "))
    table = next(i for i, line in enumerate(lines) if line.lstrip().startswith("component"))
    assert verdict < ready < table <= 8
    assert lines[verdict] == "  verdict: " + "STABLE — " + windtunnel.analyze(
        windtunnel.load(ROOT / "examples" / "freeform.toml")).reason


@needs_real
def test_pivot_of_a_part_says_it_is_incomplete(run_cli):
    code, out, _ = run_cli("pivot", REAL / "c18_mala_raketka1.stl")
    assert code == 0
    assert out.splitlines()[1].startswith("  incomplete — the pivot test of this model as it is")
    assert "fin can alone" in out.splitlines()[1] and "envelope" not in out


@pytest.mark.parametrize("command", ["analyze", "fly"])
def test_another_motor_keeps_the_motor_mount(run_cli, command):
    """--motor puts the new motor in the design's own motor mount (examples/alpha.toml: mount_diameter 18 mm):
    a C6 fits it (it was "sits loose in the bore of 'body' (23 mm) with no motor mount"), a 24 mm D12 does not,
    and fly says so too instead of flying it silently."""
    code, out, _ = run_cli(command, ROOT / "examples" / "alpha.toml", "--motor", "C6-7", "--json")
    assert code == 0
    if command == "analyze":
        import json
        fit = next(c for c in json.loads(out)["checks"] if c["name"] == "motor_fit")
        assert fit["status"] == "pass" and fit["limit"] == pytest.approx(0.018)
    else:
        assert "does not fit" not in out and "sits loose" not in out
    code, out, _ = run_cli(command, ROOT / "examples" / "alpha.toml", "--motor", "D12-5")
    assert code == 0
    assert "The D12 is 24 mm wide, the motor mount's bore only 18 mm: it does not fit" in out if command == "analyze" \
        else ("warning: the D12 is 24 mm wide, the motor mount's bore only 18 mm: it does not fit "
              "(analyze: no-go)") in out


def _inch_alpha(tmp_path) -> Path:
    """The Alpha-like design as a mesh drawn in inches: 10.6 units long, 2 mm fins 0.079 units thick (as
    plausible in cm: 0.8 mm)."""
    rocket = windtunnel.load(ROOT / "examples" / "alpha.toml")
    path = tmp_path / "alpha_in.stl"
    path.write_bytes(meshing.stl_bytes(meshing.rocket_mesh(rocket) / 0.0254))
    return path


def test_a_units_guess_says_so_and_stops_a_verdict_that_depends_on_it(tmp_path, write_design):
    """10.6 units reads as inches or centimetres and nothing in the mesh tells which. A bare mesh's CP does
    not depend on it (it scales with the body), but its mass does (2.54³) and so a flight, and a motor added with
    --with weighs 2.54³ times more against the mesh in cm than in inches: no mass, flight or verdict on a guess;
    --units gives it."""
    path = _inch_alpha(tmp_path)
    bare = windtunnel.load(path, material="PLA")     # built as declared: only the units can stop a verdict
    note = next(w for w in bare.warnings if w.startswith("units:"))
    assert "assumed in" in note and "cm: 0.106 m" in note and "a guess" in note
    assert bare.incomplete == bare.mass_only and "the units are a guess" in bare.incomplete[0]
    assert bare.cp_assessed and not bare.flies_whole
    extras = write_design('units = { length = "mm", mass = "g" }\n[motor]\ndesignation = "C6-5"\n'
                          'mount_diameter = 18\n', name="extras.toml")
    guessed = windtunnel.analyze(windtunnel.load(path, extras=str(extras), material="PLA"))
    assert guessed.verdict == "incomplete" and "the units are a guess" in guessed.reason
    told = windtunnel.analyze(windtunnel.load(path, extras=str(extras), units="in", material="PLA"))
    assert told.verdict != "incomplete"
    mm = windtunnel.load(ROOT / "meshes" / "alpha.stl", extras=str(extras), material="PLA")   # 270 units: mm
    assert not mm.incomplete and not any("a guess" in w for w in mm.warnings)


def test_mesh_options_on_a_design_name_the_option_typed(run_cli, tmp_path):
    code, _, err = run_cli("analyze", ROOT / "examples" / "alpha.toml", "--with", ROOT / "examples" / "alpha.toml")
    assert code == 2 and "--with: applies to mesh input only (.stl, .3mf, .obj, .ply)" in err
    import os
    fifo = tmp_path / "extras.toml"
    os.mkfifo(fifo)
    code, _, err = run_cli("analyze", ROOT / "meshes" / "alpha.stl", "--with", fifo)
    assert code == 2 and "is a FIFO (named pipe), not an extras file" in err


# The fins' design of test_design_errors, over a transition aft of the body tube.
BOATTAIL = GOOD.replace("[[fins]]\n", '[[component]]\nkind = "transition"\nlength = LENGTH\nfore_diameter = 24\n'
                        'aft_diameter = AFT\nthickness = 0.5\nmaterial = "cardboard"\n[[fins]]\nposition = POSITION\n')


@pytest.mark.parametrize("length, aft, position, warned", [(40, 18, 230, True), (0.5, 23.8, 220.5, False),
                                                          (40, 23.9, 230, False)])
def test_fins_on_a_taper_warn_only_when_it_tapers_under_them(run_cli, write_design, length, aft, position, warned):
    """Fins over a real boattail stand on a tapering surface; a mesh's half-millimetre tail step under the
    root's end, or a "transition" that hardly tapers (the real meshes' 0.1 % steps), does not."""
    import json
    path = write_design(BOATTAIL.replace("LENGTH", str(length)).replace("AFT", str(aft))
                        .replace("POSITION", str(position)))
    code, out, _ = run_cli("analyze", path, "--json")
    fins = [c for c in json.loads(out)["checks"] if c["name"] == "fins" and "tapering" in c["message"]]
    assert bool(fins) == warned


@needs_real
def test_real_meshes_tail_steps_are_not_fins_on_a_taper():
    from windtunnel.plausibility import review
    for name in ("rt_demo.stl", "dom_rocket_seated.stl", "sv_engine-mount.3mf"):
        found = review(windtunnel.load(REAL / name))
        assert not any(f.name == "fins" and "tapering" in f.message for f in found), name


def test_forum_picture_of_a_part_keeps_its_margin_line_inside_the_picture():
    """The line under the side view held the whole reason and ran off both edges of the 1200 px picture."""
    from dataclasses import replace

    from windtunnel.present.report_png import forum_figure
    reason = "a fin can alone: no nose cone; export the whole assembled rocket as one file"
    rocket = replace(windtunnel.load(ROOT / "examples" / "alpha.toml"), incomplete=(reason,))
    fig = forum_figure(windtunnel.analyze(rocket))
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    width = fig.bbox.width
    line = next(t for t in fig.texts if t.get_text().startswith("static margin not assessed"))
    box = line.get_window_extent(renderer)
    assert 0 <= box.x0 and box.x1 <= width, (box.x0, box.x1, width)


def test_a_margin_without_a_motor_says_so(run_cli):
    """A mesh (or design) with no motor is not the rocket that flies: a motor in the tail moves the CG aft and
    the margin down (the EP-R1: 3.09 cal as a bare mesh, 2.45 cal in its .ork with its C6). Its verdict and
    checks say "without a motor", not "at launch"."""
    import json
    code, out, _ = run_cli("analyze", ROOT / "meshes" / "alpha.stl", "--material", "PLA", "--json")
    data = json.loads(out)
    assert "without a motor" in data["reason"] and "at launch" not in data["reason"]
    launch = next(c for c in data["checks"] if c["name"] == "margin_launch")
    assert launch["message"] == f"The margin without a motor is {data['launch']['margin_cal']:.2f} cal."
    code, out, _ = run_cli("analyze", ROOT / "examples" / "alpha.toml", "--json")
    assert "at launch" in json.loads(out)["reason"]


@needs_real
def test_a_batch_row_of_a_part_holds_no_margin(run_cli, tmp_path):
    """A batch table is sorted and filtered in a spreadsheet: an incomplete row's margins are empty there
    (null in --json, "—" on the terminal), never the number analyze refuses to judge."""
    import csv
    out = tmp_path / "rows.csv"
    code, text, _ = run_cli("batch", REAL / "c18_mala_raketka1.stl", ROOT / "examples" / "alpha.toml",
                            "--workers", "1", "-o", out)
    assert code == 0
    part, whole = list(csv.DictReader(out.open()))
    assert part["verdict"] == "incomplete" and whole["verdict"] == "stable"
    margins = [k for k in part if k.endswith("margin_cal")]
    assert margins and all(part[k] == "" for k in margins)
    assert float(whole["launch_margin_cal"]) == pytest.approx(
        windtunnel.analyze(windtunnel.load(ROOT / "examples" / "alpha.toml")).launch_margin.calibers, rel=1e-9)
    assert "nan" not in text


def test_a_study_row_says_go_or_no_go(run_cli, tmp_path):
    """The README's sweep flies a D12 in the Alpha-like: a 24 mm motor in its 18 mm mount. Its rows said
    "stable" at 55 mm of span and nothing else; analyze says no-go (motor_fit). A row now gives the go / no-go
    and the failing checks, on the terminal too."""
    import json
    code, out, _ = run_cli("sweep", ROOT / "examples" / "alpha.toml", "--vary", "motor.designation=C6-5,D12-5",
                           "--workers", "1", "--json")
    c6, d12 = json.loads(out)["rows"]
    assert (c6["ready"], c6["failed_checks"]) == ("go", "")
    assert d12["ready"] == "no-go" and "motor_fit" in d12["failed_checks"].split()
    code, out, _ = run_cli("sweep", ROOT / "examples" / "alpha.toml", "--vary", "motor.designation=D12-5",
                           "--workers", "1")
    header, row = out.splitlines()[:2]
    assert "ready" in header.split() and "no-go" in row.split()


@pytest.mark.parametrize("typed, unit", [("36 inches", "36 in"), ('36"', "36 in"), ("3 feet", "3 ft"),
                                         ("5 knots", "5 kn"), ("12 grams", "12 g"), ("2 lbs", "2 lb")])
def test_units_as_people_type_them(typed, unit):
    """'36 inches' was "unknown length unit 'inches'"; it is 36 in, as '36"' is."""
    from windtunnel import units
    kind = {"in": "length", "ft": "length", "kn": "speed", "g": "mass", "lb": "mass"}[unit.split()[1]]
    assert units.parse(typed, kind, "m") == pytest.approx(units.parse(unit, kind, "m"), rel=1e-12)
    with pytest.raises(units.UnitError, match="unknown length unit 'furlongs'"):
        units.parse("3 furlongs", "length", "m")


def test_exporting_a_mesh_as_a_design_file_says_why_not(run_cli, tmp_path):
    """It said "component[0] 'nose': has neither a density nor a mass: the design format cannot express it"."""
    code, _, err = run_cli("export", ROOT / "meshes" / "alpha.stl", "-o", tmp_path / "alpha.toml")
    assert code == 2 and "a mesh cannot be written as a design file" in err
    assert not (tmp_path / "alpha.toml").exists()


@needs_real
def test_a_fin_cans_report_has_no_cp_of_a_rocket(tmp_path):
    """A fin can alone is no rocket: its report gave a CP against α and Mach, and a pivot test, of the fin can
    as if it were one (its tall outline once pushed that page's note onto a page of its own). Now those pages
    are not there, and the components page says why; each part's own CP stays in its table."""
    from pypdf import PdfReader

    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present import report
    rocket = windtunnel.load(REAL / "c18_mala_raketka1.stl")
    report.write(analyze_command.run(rocket), tmp_path / "c18.pdf")
    text = [p.extract_text() for p in PdfReader(tmp_path / "c18.pdf").pages]
    assert not [t for t in text if "Stability report · Angle of attack" in t or "Stability report · Mach" in t]
    components = next(t for t in text if "Stability report · Components" in t)
    assert "Not assessed: the model is not of a whole rocket" in " ".join(components.split())
    cp = windtunnel.analyze(rocket).aero.cp
    assert f"{cp * 1000:.1f} mm" not in " ".join(text)     # the whole's Barrowman CP, on no page


@needs_real
def test_fly_of_a_part_says_it_is_incomplete(run_cli, write_design):
    """A fin can alone with a motor is not flown (it flew as a fin can, said first): a flight of the parts there is
    another rocket's, as an airframe of no mass is not flown; the one line says why."""
    extras = write_design('units = { length = "mm", mass = "g" }\n[motor]\ndesignation = "D12-5"\n',
                          name="extras.toml")
    code, _, err = run_cli("fly", REAL / "c18_mala_raketka1.stl", "--with", extras)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "model: not of the whole rocket, and a flight needs every part: a fin can alone" in err


@needs_real
def test_a_motor_tube_left_sticking_out_is_named():
    """Project Jorvik's scad places its inner motor tube 59.7 cm out of the tail (the realmesh README): a
    tube narrower than the body that far aft of the fins is named, with how far it reaches; the rt_demo's
    motor, 4 mm out, is not."""
    jorvik = windtunnel.load(REAL / "jorvik_rocket_assembled.stl", units="cm")   # (a units guess: mm or cm)
    note = next(w for w in jorvik.warnings if "behind the fins" in w)
    reach = float(re.search(r"reaches ([\d.]+) mm behind", note).group(1))
    assert reach == pytest.approx(597.0, abs=6.0) and "140.0 mm" in note
    for name in ("rt_demo.stl", "epr1_sestava.stl", "dom_rocket_seated.stl"):
        assert not any("behind the fins" in w for w in windtunnel.load(REAL / name).warnings), name
    for path in sorted((ROOT / "meshes").glob("*.stl")):
        assert not any("behind the fins" in w for w in windtunnel.load(path).warnings), path


@needs_real
def test_a_loose_motor_in_an_ork_is_told_how_to_fix_it_in_openrocket():
    """The EP-R1's C6 (18 mm) sits in its 20.8 mm motor-module tube: the advice was a design file's
    "[motor] mount_diameter", which an OpenRocket user has nowhere to type."""
    from windtunnel.plausibility.motor_mount import motor_fit
    loose = [f for f in motor_fit(windtunnel.load(REAL / "epr1_rocket.ork")) if "sits loose" in f.message]
    assert loose and "in OpenRocket" in loose[0].message and "mount_diameter" not in loose[0].message


def test_a_wrong_units_option_is_questioned(tmp_path):
    """--units cm on the bundled mm mesh made it a 2.7 m rocket without a word (2.7 m is a rocket's size);
    its size reads as mm, so that is said. A --units that settles an inches-or-cm guess is not questioned."""
    wrong = windtunnel.load(ROOT / "meshes" / "alpha.stl", units="cm")
    assert any("with --units cm the rocket is 2.7 m long, but its size reads as mm (0.27 m)" in w
               for w in wrong.warnings)
    assert not any("check the units" in w for w in windtunnel.load(ROOT / "meshes" / "alpha.stl", units="mm").warnings)
    settled = windtunnel.load(_inch_alpha(tmp_path), units="cm")
    assert not any("check the units" in w for w in settled.warnings)


def test_analyze_json_gives_no_margin_for_an_incomplete_model(run_cli):
    """A program reading ``--json`` gets no margin for a nose cone alone either (docs/json.md, margin_cal),
    as the terminal says "not assessed"."""
    import json
    nose = Path("/work/shared/reference/realmesh/olx_nose.stl")
    if not nose.exists():
        pytest.skip("the reference meshes are not here")
    code, out, err = run_cli("analyze", nose, "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["verdict"] == "incomplete"
    assert doc["launch"]["margin_cal"] is None and doc["burnout"]["margin_percent"] is None
    assert doc["launch"]["cg"] is None   # a part alone's is no rocket's CG (its own stays in components)


def test_json_of_a_mesh_of_no_one_body_holds_no_segments(run_cli, tmp_path):
    """Two trimesh cylinders side by side: analyze --json gave a "body" segment (and a CP, a caliber) found
    along an axis that is no body's, which the terminal and the report hide. Now only what the mesh itself
    gives: its volume, mass and CG, as the terminal prints them."""
    import json

    import trimesh
    one = trimesh.creation.cylinder(radius=12.0, height=300.0, sections=64)
    two = one.copy()
    two.apply_translation([30.0, 0.0, 0.0])              # 6 mm apart
    pair = trimesh.util.concatenate([one, two])
    path = tmp_path / "pair.stl"
    pair.export(path)
    code, out, _ = run_cli("analyze", path, "--json")
    assert code == 0
    d = json.loads(out)
    assert d["mesh"]["part"] == "not round" and d["verdict"] == "incomplete"
    assert [c["kind"] for c in d["components"]] == ["mass"]          # the mesh's own mass row, no segment
    volume = pair.volume * 1e-9                                    # trimesh's own volume, mm³ → m³
    assert d["mesh"]["volume"] == pytest.approx(volume, rel=1e-6)
    assert d["launch"]["mass"] == pytest.approx(volume * 1240.0, rel=1e-6)   # solid PLA, as warned
    assert d["components"][0]["mass"] == d["launch"]["mass"]
    assert d["launch"]["cg"] == pytest.approx(0.150, abs=1e-6)     # the middle of 300 mm, by symmetry
    for key in ("cp", "cn_alpha", "cp_high_alpha", "reference_diameter", "memo_rule_ok"):
        assert d[key] is None, key
    _, text, _ = run_cli("analyze", path)                          # the terminal says the same numbers
    assert f"mass {d['launch']['mass'] * 1000:.1f} g, CG {d['launch']['cg'] * 1000:.1f} mm" in text


@pytest.mark.parametrize("args", [("fly", ALPHA, "--wind", "20"), ("analyze", ALPHA, "--wind", "15"),
                                  ("dispersion", ALPHA, "-n", "2", "--wind", "20±5", "--workers", "1")])
def test_a_bare_wind_above_the_safety_limit_asks_for_its_unit(run_cli, args):
    """`--wind 20` meant 20 mph (the NAR limit) or km/h far more often than 20 m/s (45 mph): it was flown at
    20 m/s without a word. Above 20 mph (8.94 m/s) a bare number is refused, naming the readings."""
    code, out, err = run_cli(*args)
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1, err
    number = args[-1].split("±")[0] if args[0] != "dispersion" else "20"
    assert f"--wind: {number} has no unit" in err and f'"{number} mph"' in err and f'"{number} m/s"' in err


def test_a_wind_with_its_unit_or_within_the_limit_is_flown(run_cli):
    """20 mph is 8.94 m/s (the limit itself), 20 m/s is flown as asked, and a bare 8 is 8 m/s."""
    for typed, shown in (("20 mph", "wind 8.94 m/s"), ("20 m/s", "wind 20 m/s"), ("8", "wind 8 m/s")):
        code, out, err = run_cli("fly", ALPHA, "--wind", typed)
        assert code == 0 and shown in out, (typed, err)


def test_a_bare_wind_in_the_launch_table_is_asked_for_its_unit_too(run_cli, write_design):
    path = write_design(GOOD + '[motor]\ndesignation = "C6-5"\n[launch]\nwind = 12\n')
    code, _, err = run_cli("fly", path)
    assert code == 2 and f"{path}: launch.wind: 12 has no unit" in err, err


@pytest.mark.parametrize("method", ["point", "memo"])
def test_a_flight_that_flies_no_wind_does_not_head_with_one(run_cli, method):
    """`fly --method memo --wind "5 m/s"` headed its flight "wind 5 m/s from 270°" and said at the very end
    that it flew in still air. The header says still air, and why."""
    code, out, err = run_cli("fly", ALPHA, "--method", method, "--wind", "5 m/s")
    assert code == 0, err
    header = out.splitlines()[3]
    assert header.startswith(f"  still air: the {method} method flies no wind") and "--method rigid" in header
    code, out, err = run_cli("fly", ALPHA, "--wind", "5 m/s")
    assert out.splitlines()[3].startswith("  wind 5 m/s from 270°")


def test_a_designs_own_launch_rail_is_the_one_analyze_and_the_studies_check(run_cli, write_design):
    """A design launched from its own 0.5 m rod ([launch] rail_length): fly left it at 11.6 m/s (below the
    15 m/s guideline), while analyze, batch and sweep checked a 1 m rail — 19.8 m/s, and a safe crosswind of
    9.6 m/s instead of 5.6. All take the file's rail now (--rail still overrides it)."""
    import json
    path = write_design(ALPHA.read_text() + '\n[launch]\nrail_length = "0.5 m"\n', "rod.toml")
    code, out, err = run_cli("fly", path, "--json")
    flown = json.loads(out)["flight"]["rail_exit"]["speed"]
    assert code == 0 and flown < 15.0, err
    code, out, err = run_cli("analyze", path, "--json")
    said = json.loads(out)
    assert said["rail_exit"]["rail_length"] == 0.5 and said["rail_exit"]["speed"] == pytest.approx(flown, rel=1e-3)
    assert any(c["name"] == "rail_exit_speed" and c["status"] == "warn" for c in said["checks"])
    for study in (("batch", path), ("sweep", path, "--vary", "fins[0].span=50:50:1")):
        code, out, err = run_cli(*study, "--workers", "1", "--json")
        assert code == 0 and json.loads(out)["rows"][0]["rail_exit_speed"] == said["rail_exit"]["speed"], study
    code, out, _ = run_cli("analyze", path, "--rail", "1 m", "--json")
    assert json.loads(out)["rail_exit"]["rail_length"] == 1.0
    code, out, _ = run_cli("pivot", path)
    assert f"leaving the rail at {said['rail_exit']['speed']:.1f} m/s" in out


def test_fly_of_a_mesh_takes_the_measured_balance_point(run_cli):
    """fly's incomplete line said "give --cg (measured)", and fly had no --cg ("No such option"). It now
    places the mesh's own mass so the rocket, motor in, balances at the given point: the flight is no longer
    incomplete, and its rail-exit margin is the one analyze gives with the same --cg (there the CG curve is
    shifted to start at the point, here the mass is moved: the two must agree)."""
    import json
    mesh = ROOT / "meshes" / "alpha.stl"
    weighed = ("--mass", "30 g")   # a mass only assumed (solid PLA) is not flown; weighed, only the CG is assumed
    code, out, err = run_cli("fly", mesh, "--motor", "C6-5", *weighed, "--json")
    assumed = json.loads(out)   # a script is told, and given no margin (docs/json.md), as by analyze --json
    assert code == 0 and "the CG is not known" in assumed["incomplete"][0], err
    assert assumed["flight"]["rail_exit"]["margin_cal"] is None and assumed["flight"]["at_max_q"]["margin_cal"] is None
    code, out, err = run_cli("fly", mesh, "--motor", "C6-5", *weighed, "--cg", "185 mm", "--json")
    assert code == 0, err
    flown = json.loads(out)
    assert flown["incomplete"] == []
    code, out, err = run_cli("analyze", mesh, "--motor", "C6-5", *weighed, "--cg", "185 mm", "--json")
    assert code == 0, err
    analysed = json.loads(out)
    assert flown["flight"]["rail_exit"]["margin_cal"] == pytest.approx(analysed["rail_exit"]["margin_cal"], abs=0.01)
    assert analysed["launch"]["cg"] == pytest.approx(0.185)
    # a light mesh with its motor aft cannot balance near the nose: its own mass would sit ahead of the tip
    code, _, err = run_cli("fly", mesh, "--motor", "C6-5", "--mass", "20 g", "--cg", "40 mm")
    assert code == 2 and "outside the rocket" in err and len(err.strip().splitlines()) == 1
    for design in ("alpha.toml", "two_stage.toml"):   # a staged design too: not ignored on its way
        code, _, err = run_cli("fly", ROOT / "examples" / design, "--cg", "185 mm")
        assert code == 2 and "fly flies a design's CG where its parts put it" in err
