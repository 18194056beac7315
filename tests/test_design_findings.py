"""The design tester's findings (fix-design): a body tube pasted twice, hints of keys of another table, a design's
one motor, fins' cant, TOML syntax hints, inch marks, the rail's unit."""
from conftest import EXAMPLES

ALPHA = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")


def alpha(old: str, new: str) -> str:
    assert old in ALPHA
    return ALPHA.replace(old, new, 1)


def body_table() -> str:
    start = ALPHA.index('[[component]]\nkind = "body"')
    return ALPHA[start:ALPHA.index("\n\n", start) + 1]


def test_a_body_tube_pasted_twice_is_refused_and_two_named_apart_are_read(run_cli, write_design):
    """The Big Bertha's 522 mm tube given twice read a 1144 mm rocket, GO at 8.27 cal, with no word."""
    tube = body_table()
    code, out, err = run_cli("analyze", write_design(ALPHA.replace(tube, tube + "\n" + tube, 1)))
    assert code == 2 and "component[2]: the same body tube as component[1] before it" in err
    assert "a table pasted twice? With both the rocket is" in err and "Traceback" not in err
    named = ALPHA.replace(tube, tube + "\n" + tube.replace('kind = "body"', 'kind = "body"\nname = "upper"'), 1)
    code, out, err = run_cli("analyze", write_design(named))
    assert code == 0, err


def test_an_unknown_key_that_is_another_tables_says_which_and_an_angle_its_unit(run_cli, write_design):
    """sweep_angle = 40 was "did you mean 'sweep'?", and sweep = 40 then read 40 mm; recovery.delay "did you mean
    'deploy'?" and recovery.mount_diameter "did you mean 'diameter'?" (both [motor] keys); a body's
    inner_diameter "did you mean 'diameter'?" beside its diameter."""
    cases = (
        (alpha("sweep = 20 ", "sweep_angle = 40 "), "fins[0].sweep_angle: unknown key (did you mean 'sweep'? An "
         'angle needs its unit, sweep = "40 deg": a bare sweep is a length in the file\'s unit)'),
        (alpha("[recovery]\n", "[recovery]\ndelay = 3\n"), "recovery.delay: unknown key ('delay' is a key of "
         "[motor], not of [recovery]: write it there; or did you mean 'deploy_delay'?)"),
        (alpha("[recovery]\n", "[recovery]\nmount_diameter = 18\n"), "recovery.mount_diameter: unknown key "
         "('mount_diameter' is a key of [motor], not of [recovery]: write it there)"),
        (alpha("thickness = 0.5\n", "inner_diameter = 23\n"), "component[1].inner_diameter: unknown key (a tube's "
         "wall is given as its thickness, (OD − ID)/2 with OD its diameter: thickness = 0.5)"),
    )
    for text, said in cases:
        code, out, err = run_cli("analyze", write_design(text))
        assert code == 2 and said in err, err


def test_one_motor_array_is_said_as_an_array_and_fly_notes_a_cant_as_analyze_does(run_cli, write_design):
    """[[motor]] once read "motor: given 1 times ([[motor]])"; fly said nothing of a cant analyze notes."""
    code, out, err = run_cli("analyze", write_design(alpha("[motor]\n", "[[motor]]\n")))
    assert code == 2 and "motor: written as an array of tables ([[motor]]) where one table is read: a design " \
                         "holds one motor" in err and "1 times" not in err
    canted = write_design(alpha("sweep = 20 ", 'cant = "2 deg"\nsweep = 20 '))
    note = ("3 trapezoidal fins: a cant of 2° is recorded but not modelled "
            "(it spins the rocket; it does not move the CP)")
    for command in ("analyze", "fly"):
        code, out, err = run_cli(command, canted)
        assert code == 0 and f"warning: {note}" in out, (command, err)


def test_toml_slips_are_said_and_inch_marks_are_inches(run_cli, write_design):
    """Curly quotes were "Invalid value"; a top-level mass beside [[mass]] "Cannot overwrite a value"; two
    [component] tables "Cannot declare ('component',) twice", with no hint; ″ ” '' were unknown units."""
    cases = (
        (alpha('name = "Alpha-like"', "name = “Alpha-like”"), "“ is a curly quote (a word processor's): use "
         "straight quotes"),
        ("mass = 60\n" + ALPHA, "mass is both a key above (mass = …) and this "
         "table's name: keep the [[mass]] table"),
        ('[component]\nkind = "nose"\n[component]\nkind = "body"\n', "[component] is a single table: for several, "
         "write each as [[component]] (double brackets)"),
    )
    for text, said in cases:
        code, out, err = run_cli("analyze", write_design(text))
        assert code == 2 and "TOML syntax error" in err and said in err, err
    path = write_design(ALPHA)
    for rail in ('36"', "36″", "36”", "36''"):   # inch marks, as typed, with the rail's SI length
        code, out, err = run_cli("analyze", path, "--rail", rail)
        assert code == 0 and f"rail exit ({rail} = 0.914 m rail)" in out, err
    # a bare --rail: with the unit it is read in, the design's (was "rail exit (1000 = 1 m rail)")
    code, out, err = run_cli("analyze", path, "--rail", "1000")
    assert code == 0 and "rail exit (1000 mm = 1 m rail)" in out, err
