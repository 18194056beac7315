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
