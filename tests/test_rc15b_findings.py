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
