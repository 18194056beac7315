"""Findings of recheck15 fixed on fix-rc15b: a motor name short of its propellant letter, small fins in an inch
file, API writers' output paths, a --with file's missing mass unit, ASCII PLY lines, and cosmetic words."""
from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def test_a_base_one_maker_files_exactly_names_the_others_with_letters(run_cli, write_design):
    """"G125-14A" was refused as "no bundled G125 offers a 14 s delay (delays: 1, P)": the bare G125 is Sky Ripper's
    38 mm motor, while AeroTech's G125T-14A and Cesaroni's G125-RL both offer 14 s. With manufacturer = "AeroTech"
    it offered Cesaroni's motor and "G125T-14A-14A"."""
    code, _, err = run_cli("analyze", ALPHA, "--motor", "G125-14A")
    assert code == 2 and ("no bundled G125 offers a 14 s delay (delays: 1, P); did you mean G125T-14A (AeroTech, "
                          "29 mm) or G125-RL-14A (Cesaroni, 29 mm)?") in err
    code, _, err = run_cli("analyze", ALPHA, "--motor", "G125-7")
    assert code == 2 and "did you mean G125T-7 (AeroTech, 29 mm) or G125-RL-7 (Cesaroni, 29 mm)?" in err
    text = ALPHA.read_text().replace('file = "Estes_C6.eng"', 'manufacturer = "AeroTech"\ndesignation = "G125-14A"')
    assert 'designation = "G125-14A"' in text
    code, _, err = run_cli("analyze", write_design(text))
    assert code == 2 and err.rstrip().endswith("did you mean G125T-14A? (windtunnel motors lists them)"), err
    code, _, err = run_cli("analyze", ALPHA, "--motor", "H128-14A")
    assert code == 2 and "did you mean H128W-14A? (windtunnel motors lists them)" in err


# An Estes Alpha III in inches (BT-50), its fins' root and thickness filled in by each case
INCH_FINS = """
units = { length = "in", mass = "oz" }
[[component]]
kind = "nose"
length = 2.75
diameter = 0.976
thickness = "1/16 in"
material = "polystyrene"
[[component]]
kind = "body"
length = 9.0
diameter = 0.976
thickness = 0.021
material = "cardboard"
[[fins]]
count = 3
root_chord = ROOT
tip_chord = 1.0
span = 1.75
sweep = 1.2
thickness = THICK
material = "balsa"
[motor]
designation = "C6-5"
mount_diameter = 0.72
"""


def test_small_fins_of_sheet_stock_in_an_inch_file_are_not_a_unit_slip(run_cli, write_design):
    """1/8 in balsa on a 3/4 in root (17 %) was refused, "did you mean "0.125 cm"?", and 3/16 in on a 1 in root
    (19 %), where "1/8" on the same fin was accepted: a sheet's thickness up to a block's 30 % of the root is a fin
    built, however the number is written; 0.4 in (no sheet) on a 2.5 in root, 10 mm, is still a slip."""
    def analysed(root: str, thick: str):
        return run_cli("analyze", write_design(INCH_FINS.replace("ROOT", root).replace("THICK", thick)))
    for root, thick in (("0.75", "0.125"), ("1.0", "0.1875"), ("1.0", "0.188"), ("0.75", '"1/8"'), ("2.0", "0.375")):
        code, _, err = analysed(root, thick)
        assert code in (0, 1) and "thicker than fins are built" not in err, (root, thick, err)
    for thick in ("0.4", '"0.4"', '"2/5"'):   # one rule, a bare number or a string without its unit
        code, _, err = analysed("2.5", thick)
        assert code == 2 and "0.4 in is thicker than fins are built: 16 % of the 2.5 in root chord" in err, thick
    code, _, err = analysed("0.75", "0.25")   # 1/4 in on a 3/4 in root: 33 %, a block, though of a sheet
    assert code == 2 and 'did you mean "0.25 cm"?' in err


def test_the_api_writers_refuse_the_output_paths_their_commands_refuse(tmp_path, monkeypatch):
    """windtunnel.report(rocket, "scratch\\\\r.pdf") wrote a file named "scratch\\r.pdf" where `report -o` refuses it:
    every writer checks its path as its command's -o does, before anything is computed."""
    import re

    import pytest

    import windtunnel
    from windtunnel.errors import InputError
    (tmp_path / "scratch").mkdir()
    monkeypatch.chdir(tmp_path)
    rocket = windtunnel.load(ALPHA)
    slip = "did you mean scratch/r.{}? (folders are separated by / here, not \\)"
    for write, suffix in ((lambda p: windtunnel.report(rocket, p), "pdf"),
                          (lambda p: windtunnel.worksheet(rocket, p), "pdf"),
                          (lambda p: windtunnel.demo(rocket, p, duration=0.2, dpi=30), "gif"),
                          (lambda p: windtunnel.export(rocket, p), "stl"),
                          (lambda p: windtunnel.export(rocket, p), "toml")):
        with pytest.raises(InputError, match=re.escape(f"path: {slip.format(suffix)}")):
            write(f"scratch\\r.{suffix}")
        with pytest.raises(InputError, match="path: the folder nowhere does not exist"):
            write(f"nowhere/r.{suffix}")
    with pytest.raises(InputError, match=r"png: did you mean scratch/r.png\?"):
        windtunnel.report(rocket, "r.pdf", png="scratch\\r.png")
    with pytest.raises(InputError, match="path: the worksheet is written as .pdf"):
        windtunnel.worksheet(rocket, "sheet.png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scratch"]   # nothing written


def test_a_with_files_missing_mass_unit_is_said_to_go_in_that_file(run_cli, tmp_path):
    """A mesh's --with file of bare masses (an 8 g parachute read as 8 kg) was told "meshes/alpha.stl: mass: …; did you
    mean units = { mass = "g" }", as if the mesh had a units table: the hint names the --with file it goes in."""
    from conftest import ROOT
    extras = tmp_path / "extras.toml"
    extras.write_text('[motor]\ndesignation = "C6-5"\nmount_diameter = 0.018\n[recovery]\nkind = "parachute"\n'
                      'diameter = 0.3\n[[mass]]\nname = "parachute"\nmass = 8\nposition = 0.12\n')
    code, _, err = run_cli("analyze", ROOT / "meshes" / "alpha.stl", "--units", "mm", "--material", "PETG", "--wall",
                           "1.2 mm", "--infill", "20", "--with", extras)
    assert code == 2 and err.rstrip().endswith(f'did you mean units = {{ mass = "g" }} (or mass = "oz") in the --with '
                                               f"file {extras}?"), err


PLY_HEAD = ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "element face FACES\nproperty list uchar int vertex_indices\nend_header\n")


def test_an_ascii_ply_rows_error_names_its_line(run_cli, tmp_path):
    """A short vertex line (line 12: "0 1") was "face 0: has 0 corners" (its z taken from the face line), a face of
    a vertex that is not there "face 0: refers to vertex 7 …": both now name the line, the first as the vertex's."""
    cases = (("0 0 0\n1 0 0\n0 1\n3 0 1 2\n", 1, "line 12: malformed ASCII PLY vertex: the line is short: 2 numbers, "
              "where each vertex has 3 (x, y, z)"),
             ("0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", 1, "line 13: face 0 refers to vertex 7, which does not exist (the "
              "file has 3 vertices)"),
             ("0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n\n3 0 1\n3 1 2 0\n", 3, "line 15: malformed ASCII PLY face: face 1 runs "
              "onto the next line (a number missing, or one too many)"),
             ("0 0 0\n1 0 0 0 1 0\n3 0 1 2\n2 0 1\n", 2, "line 13: face 1 has 2 corners; a face needs at least 3"))
    for body, faces, said in cases:
        path = tmp_path / "a.ply"
        path.write_text(PLY_HEAD.replace("FACES", str(faces)) + body)
        code, _, err = run_cli("analyze", path, "--units", "mm")
        assert code == 2 and err.strip() == f"windtunnel: error: {path}: {said}", err


def test_cosmetic_words_of_options_exports_and_a_rocket_without_a_motor(run_cli, write_design, tmp_path):
    """`report -o a.pdf -o b.pdf` named "--output"; an .ork's lug at -0.01 m was exported as -9.99999999999999; a
    no-motor analyze labelled its rows launch and burnout beside "without a motor"; a bare --site-altitude of an .ork
    was in "the design's length unit"."""
    from conftest import ROOT
    from windtunnel.design_writer import _num
    code, _, err = run_cli("report", ALPHA, "-o", tmp_path / "a.pdf", "-o", tmp_path / "b.pdf")
    assert code == 2 and err.startswith("windtunnel: error: -o: given twice"), err
    code, _, err = run_cli("report", ALPHA, "-o", tmp_path / "a.pdf", "--output", tmp_path / "b.pdf")
    assert code == 2 and err.startswith("windtunnel: error: -o/--output: given twice"), err
    assert (_num(-0.00999999999999999 * 1000), _num(0.1 + 0.2), _num(123.456789012), _num(2.5e-7)) == \
        ("-10.0", "0.3", "123.456789012", "2.5e-07")   # a double's last bits dropped, never a real digit
    text = ALPHA.read_text()
    bare = text[:text.index("[motor]")] + text[text.index("[recovery]"):]
    code, out, _ = run_cli("analyze", write_design(bare, "nomotor.toml"))
    states = ("  launch  ", "  burnout  ", "  without")
    rows = [line.split()[:3] for line in out.splitlines() if line.startswith(states)]
    assert rows == [["without", "a", "motor"]], rows
    assert "pitch inertia about the CG: " in out and out.split("pitch inertia about the CG: ")[1].split("\n")[0] \
        .endswith("kg·m² without a motor")
    ork = ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"
    code, _, err = run_cli("fly", ork, "--site-altitude", "1500")
    assert code == 2 and ("a bare 1500 reads as 1500 mm, the unit an .ork's bare lengths are read in here: give the "
                          'unit, "1500 m" or "1500 ft"') in err, err
