"""The slips fixer's findings: everyday slips of a first design file and of OpenRocket files as others save them,
each read as meant or refused in one line naming the file and field, never a silent wrong answer."""
import pytest

from windtunnel import units

from conftest import EXAMPLES

ALPHA = (EXAMPLES / "alpha.toml").read_text()


@pytest.mark.parametrize("typed, inches", [("3 ft 2 in", 38), ("3' 2\"", 38), ("3'2''", 38), ("3 feet 2 inches", 38),
                                           ("5 ft 6 1/2 in", 66.5), ("3 ft, 2 in", 38), ("-1 ft 1 in", -13)])
def test_feet_and_inches_are_read_as_their_sum(typed, inches):
    assert units.parse(typed, "length", "mm") == pytest.approx(inches * 0.0254)


def test_pounds_and_ounces_are_read_as_their_sum():
    assert units.parse("1 lb 4 oz", "mass", "g") == pytest.approx(20 * 0.028349523125)


@pytest.mark.parametrize("typed, said", [("1 m 20 cm", "two quantities"), ("2 in 3 ft", "two quantities"),
                                         ("3 ft 2", "two quantities"), ("3 ft 14 in", '"4 ft 2 in" or "50 in"')])
def test_other_pairs_of_units_are_refused_not_read(typed, said):
    with pytest.raises(units.UnitError, match=said):
        units.parse(typed, "length", "mm")


def test_one_unit_quantities_are_read_as_before():
    for typed, metres in (("24.8 mm", 0.0248), ("1e3 mm", 1.0), ("1 1/2 in", 0.0381), ("7½ in", 0.1905)):
        assert units.parse(typed, "length", "m") == pytest.approx(metres)


def test_a_body_tube_in_feet_and_inches_is_its_length_and_a_metric_pair_is_one_line(write_design, run_cli):
    code, out, _ = run_cli("analyze", write_design(ALPHA.replace("length = 200", 'length = "0 ft 7.874 in"'),
                                                   "alpha.toml"), "--json")
    import json
    assert code == 0 and json.loads(out)["length"] == pytest.approx(0.270, abs=1e-4)
    path = write_design(ALPHA.replace("length = 200", 'length = "1 m 20 cm"'), "metric.toml")
    code, out, err = run_cli("analyze", path)
    assert code == 2 and err.count("\n") == 1 and "metric.toml: component[1].length: '1 m 20 cm' is two" in err


MESH = EXAMPLES.parent / "meshes" / "alpha.stl"


@pytest.mark.parametrize("typed", ["1", "1.0"])
def test_a_bare_infill_of_1_is_asked_as_1_percent_or_a_solid_print(run_cli, typed):
    code, _, err = run_cli("analyze", MESH, "--units", "mm", "--wall", "0.8 mm", "--infill", typed)
    assert code == 2 and err.count("\n") == 1 and 'write "1%" or 100' in err


def test_infill_written_1_percent_is_read_so_and_lighter_than_a_solid_print(run_cli):
    import json
    masses = []
    for typed in ("1%", "100"):
        code, out, err = run_cli("analyze", MESH, "--units", "mm", "--wall", "0.8 mm", "--infill", typed, "--json")
        assert code == 0, err
        masses.append(json.loads(out)["launch"]["mass"])
    assert masses[0] < masses[1]
