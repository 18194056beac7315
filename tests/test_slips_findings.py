"""Slips recheck13 found: a bare --site-altitude in an inch design flown as metres (a 5 km site), a motor-file hint
that dropped the folder, turbulence read by two rules, backslash output paths written in silence, ASCII STL and PLY
errors with no line, and three values of an option "given twice"."""
import json
from pathlib import Path

import pytest

import windtunnel

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"


def refused(run_cli, *args) -> str:
    """The one error line of a command that must refuse its input (exit 2, nothing on stdout)."""
    code, out, err = run_cli(*args)
    assert code == 2 and out == "" and "Traceback" not in err, (code, out, err)
    assert len(err.strip().splitlines()) == 1, err
    return err.strip()


def _in_inches(write_design):
    """The Alpha-like example written in inches (as recheck13's a_in.toml)."""
    return write_design(ALPHA.read_text().replace('length = "mm"', 'length = "in"'), "alpha_in.toml")


@pytest.mark.parametrize("command", [("fly",), ("analyze",), ("report", "-o", "r.pdf")])
def test_a_bare_site_altitude_in_an_inch_design_is_refused_as_its_launch_table_is(run_cli, write_design, tmp_path,
                                                                                   command, monkeypatch):
    """`fly a_in.toml --site-altitude 5280` flew "site 5280 m, -19.3 °C" (meant in feet: 1609 m) where the file's
    own `site_altitude = 5280` is refused."""
    monkeypatch.chdir(tmp_path)
    path = _in_inches(write_design)
    line = refused(run_cli, command[0], path, *command[1:], "--site-altitude", "5280")
    assert line == ('windtunnel: error: --site-altitude: a bare 5280 reads as 5280 in, the design\'s length unit: '
                    'give the unit, "5280 m" or "5280 ft"')
    table = write_design(path.read_text().replace("[motor]", "[launch]\nsite_altitude = 5280\n\n[motor]"), "t.toml")
    assert "launch.site_altitude: a bare 5280 reads as 5280 in" in refused(run_cli, command[0], table, *command[1:])


def test_a_site_altitude_with_its_unit_or_a_bare_zero_flies_in_any_design(run_cli):
    path = ALPHA   # (millimetres)
    code, out, err = run_cli("fly", path, "--site-altitude", "5280 ft", "--json")
    assert code == 0, err
    assert json.loads(out)["conditions"]["site_altitude"] == pytest.approx(5280 * 0.3048)
    code, out, err = run_cli("fly", path, "--site-altitude", "0", "--json")   # sea level in any unit
    assert code == 0 and json.loads(out)["conditions"]["site_altitude"] == 0.0, err


def test_a_motor_file_given_where_parts_or_a_rocket_go_is_pointed_to_by_its_path_as_typed(run_cli, tmp_path,
                                                                                          monkeypatch):
    """`--with scratch/my_c6.eng` said "give it with --motor my_c6.eng", which is "no such file" from there."""
    motors = Path(windtunnel.__file__).parent / "data" / "motors"
    (tmp_path / "my motors").mkdir()
    (tmp_path / "my motors" / "my_c6.eng").write_bytes((motors / "Estes_C11.eng").read_bytes())
    monkeypatch.chdir(tmp_path)
    mesh = EXAMPLES.parent / "meshes" / "alpha.stl"
    line = refused(run_cli, "analyze", mesh, "--units", "mm", "--material", "PLA", "--with", "my motors/my_c6.eng")
    assert "give it with --motor 'my motors/my_c6.eng', or name it in a --with file beside it" in line, line
    line = refused(run_cli, "analyze", "my motors/my_c6.eng")
    assert "--motor 'my motors/my_c6.eng'), or list its motors (windtunnel motors 'my motors/my_c6.eng')" in line
    code, _, err = run_cli("analyze", mesh, "--units", "mm", "--material", "PLA", "--motor", "my motors/my_c6.eng")
    assert code == 0, err


def _windy(write_design, turbulence: str):
    return write_design(ALPHA.read_text().replace("[motor]", f'[launch]\nwind = "4 m/s"\nturbulence = {turbulence}'
                                                             "\n\n[motor]"), "windy.toml")


@pytest.mark.parametrize("command", [("fly",), ("analyze",), ("dispersion", "-n", "2", "--workers", "1")])
def test_a_design_s_bare_turbulence_fraction_is_said_as_the_option_s_is(run_cli, write_design, command):
    """A design's `turbulence = 0.1` flew 10 % in silence where `--turbulence 0.1` warns."""
    code, _, err = run_cli(command[0], _windy(write_design, "0.1"), *command[1:])
    assert code == 0, err
    assert "launch.turbulence = 0.1 is read as the fraction 10 %; write 10% or 0.1% to say which" in err, err
    code, _, err = run_cli(command[0], _windy(write_design, '"10%"'), *command[1:])
    assert code == 0 and "turbulence" not in err, err


def test_a_bare_turbulence_of_1_is_1_percent_in_the_option_and_the_design_alike(run_cli, write_design):
    """--turbulence 1 was refused ("a bare 1 reads as a fraction, 100 %") where the README says a bare number of 1
    or more is a percentage."""
    def flown(path, *args):
        code, out, err = run_cli("fly", path, "--json", *args)
        assert code == 0 and "warning: " not in err, err
        return json.loads(out)["conditions"]["wind"]["turbulence"]
    assert flown(_windy(write_design, "1")) == flown(ALPHA, "--wind", "4", "--turbulence", "1") == \
        flown(ALPHA, "--wind", "4", "--turbulence", "1%") == pytest.approx(0.01)
    line = refused(run_cli, "fly", _windy(write_design, "0.9"))
    assert line.endswith('launch.turbulence: a bare 0.9 reads as a fraction, 90 %, outside 0–50 % (a turbulence '
                         'intensity σ/U): write "0.9%" for 0.9 percent'), line


STL_HEAD = "solid x\nfacet normal 0 0 1\nouter loop\n"
PLY_HEAD = ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n")


@pytest.mark.parametrize("name, text, said", [
    ("a.stl", STL_HEAD + "vertex 0 0 0\nvertex 1 0 abc\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n",
     "line 5: malformed ASCII STL: a vertex needs x, y and z as numbers (got 'vertex 1 0 abc')"),
    ("a.stl", STL_HEAD.replace("\n", "\r\n") + "vertex 0 0 0\r\nvertex 1 0 0\r\nendloop\r\nendfacet\r\n"
     "facet normal 0 0 1\r\n", "line 2: malformed ASCII STL: this facet has 2 'vertex x y z' lines; a facet needs 3"),
    ("a.stl", STL_HEAD + "vertex 0 0 0\nvertex 1,5 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n",
     "line 5: malformed ASCII STL: its coordinates are written with decimal commas"),
    ("a.ply", PLY_HEAD + "0 0 0\n1 0 x\n0 1 0\n3 0 1 2\n",
     "line 11: malformed ASCII PLY vertex: 'x' is not a number, where the header says one is"),
    ("a.ply", PLY_HEAD + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n",
     "line 13: malformed ASCII PLY face: '1.5' is not a whole number (in its vertex_indices list)"),
    ("a.ply", PLY_HEAD + "0 0 0 1 0 0\n0 1 0\n3.0 0 1 2\n",
     "line 12: malformed ASCII PLY face: '3.0' is not a whole number (the count of a list)"),
])
def test_an_ascii_stl_or_ply_error_names_its_line(run_cli, tmp_path, name, text, said):
    """ASCII STL said "1 facets but 2 readable vertex lines", PLY "a value is not a number … where the header says
    one is", neither naming the line, where OBJ's errors name theirs."""
    path = tmp_path / name
    path.write_bytes(text.encode())
    line = refused(run_cli, "analyze", path, "--units", "mm")
    assert line.startswith(f"windtunnel: error: {path}: {said}"), line


def test_an_option_given_three_times_says_so_naming_each(run_cli):
    """Three --rail values were "given twice"."""
    line = refused(run_cli, "fly", ALPHA, "--rail", "1 m", "--rail", "2 m", "--rail", "3 m")
    assert line == ("windtunnel: error: --rail: given 3 times, '1 m', '2 m' and '3 m': give it once (all but one "
                    "would be dropped in silence)")
    line = refused(run_cli, "batch", ALPHA, "-o", "a\\b.csv", "--output", "b.csv")
    assert "--output: given twice, 'a\\b.csv' and 'b.csv'" in line   # as typed: no backslash doubled


def test_a_quantity_given_twice_alike_is_one_value(run_cli, tmp_path):
    """--wind-limit "20 mph" --wind-limit 20mph was refused as "given twice" with different values: a number and its
    unit, spaced or not, are one; two quantities that differ (or a path: "a b.csv" is not "ab.csv") still are not."""
    once = run_cli("analyze", ALPHA, "--json", "--wind-limit", "20 mph")
    twice = run_cli("analyze", ALPHA, "--json", "--wind-limit", "20 mph", "--wind-limit", "20mph")
    assert twice[0] == 0 and json.loads(twice[1]) == json.loads(once[1])
    assert "given twice, '20 mph' and '10 mph'" in refused(run_cli, "analyze", ALPHA, "--wind-limit", "20 mph",
                                                            "--wind-limit", "10 mph")
    paths = refused(run_cli, "batch", ALPHA, "-o", str(tmp_path / "a b.csv"), "-o", str(tmp_path / "ab.csv"))
    assert "given twice, 'a b.csv' and 'ab.csv'" in paths.replace(str(tmp_path) + "/", "")
