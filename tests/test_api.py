"""The Python API: every experiment and file from ``import windtunnel``, plain floats in every to_dict()."""
import json
import math
import os
import subprocess
import sys

import pytest

import windtunnel

from conftest import EXAMPLES, ROOT

API = ("load", "analyze", "assess", "fly", "pivot", "report", "demo", "worksheet", "export")


def only_plain(data, where="") -> None:
    """Fail on any numpy value anywhere in ``data`` (json.dumps accepts np.float64's float subclass)."""
    if isinstance(data, dict):
        for k, v in data.items():
            only_plain(v, f"{where}.{k}")
    elif isinstance(data, list):
        for i, v in enumerate(data):
            only_plain(v, f"{where}[{i}]")
    else:
        assert type(data) in (float, int, bool, str, type(None)), (where, type(data))


@pytest.fixture(scope="module")
def rocket():
    return windtunnel.load(EXAMPLES / "alpha.toml")


def test_the_api_is_listed_and_documented():
    names = dir(windtunnel)
    for name in API:
        assert name in names and name in windtunnel.__all__
        obj = getattr(windtunnel, name)
        doc = (obj.run if name == "pivot" else obj).__doc__ or ""
        assert ">>>" in doc, name      # the README: "each docstring has an example"
    assert callable(windtunnel.pivot) and callable(windtunnel.pivot.run)


def test_assess_gives_the_go_or_no_go_analyze_prints(run_cli, write_design):
    """windtunnel.analyze gives the margins' verdict only: a script trusting "stable" missed every failing check
    (a 45 mm parachute on the Alpha: stable, and a no-go). windtunnel.assess is analyze's whole assessment."""
    design = write_design((EXAMPLES / "alpha.toml").read_text().replace("diameter = 300", "diameter = 45"))
    static, checked = windtunnel.analyze(windtunnel.load(design)), windtunnel.assess(design)
    assert static.verdict == checked.verdict == "stable" and not static.ready and checked.ready == "no-go"
    printed = json.loads(run_cli("analyze", design, "--json")[1])
    got = checked.to_dict()
    only_plain(got)
    assert got["ready"] == printed["ready"] and got["checks"] == printed["checks"]


def test_assess_flies_a_staged_design_in_stages_as_analyze_does(run_cli):
    """assess() flew a [[stage]] design as one rocket on its booster: the two-stage example's checks were of the
    C6-0 ejecting at burnout (86.7 m/s), and a spent booster whose recovery never deploys was a go."""
    for design in (EXAMPLES / "two_stage.toml", ROOT / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork"):
        printed = json.loads(run_cli("analyze", design, "--json")[1])
        got = windtunnel.assess(design).to_dict()
        assert got["checks"] == printed["checks"] and got["ready"] == printed["ready"], design
        assert any(c["name"] == "staging_2" for c in got["checks"])
    with pytest.raises(ValueError, match="staged design is assessed flying in stages"):
        windtunnel.assess(windtunnel.load(EXAMPLES / "two_stage.toml"))


def test_results_are_plain_python(rocket, tmp_path):
    only_plain(windtunnel.analyze(rocket).to_dict())
    exp = windtunnel.pivot(rocket)
    only_plain(exp.to_dict())
    assert exp.to_dict() == windtunnel.pivot.run(rocket).to_dict()
    only_plain(windtunnel.fly(rocket).to_dict())
    demo = windtunnel.demo(rocket, tmp_path / "d.gif", duration=0.2, dpi=30)
    only_plain(demo.to_dict())
    assert demo.to_dict()["tunnels"][0]["outcome"] == "returns"
    json.dumps(demo.to_dict())


def test_files_from_python(rocket, tmp_path):
    assert windtunnel.report(EXAMPLES / "alpha.toml", tmp_path / "r.pdf") >= 3
    assert (tmp_path / "r.pdf").read_bytes()[:5] == b"%PDF-"
    sheet = windtunnel.worksheet(rocket, tmp_path / "w.pdf")
    assert sheet.sheets == 1 and (tmp_path / "w.pdf").exists()
    only_plain(sheet.to_dict())
    out = windtunnel.export(rocket, tmp_path / "a.stl")
    back = windtunnel.load(out)
    assert back.length == pytest.approx(rocket.length, rel=1e-3)
    with pytest.raises(ValueError):
        windtunnel.export(rocket, tmp_path / "a.docx")


def test_cli_shim_without_the_dependencies_says_how_to_install(tmp_path):
    """``python -S`` hides site-packages, as a checkout without ``pip install`` has no click."""
    probe = subprocess.run([sys.executable, "-S", "-c", "import click"], capture_output=True)
    if probe.returncode == 0:
        pytest.skip("click is importable without site-packages here")
    run = subprocess.run([sys.executable, "-S", str(ROOT / "cli.py"), "analyze"], capture_output=True, text=True,
                         cwd=tmp_path)
    lines = run.stderr.strip().splitlines()
    assert run.returncode == 1 and len(lines) == 1 and "'click' is not installed" in lines[0]
    # not a bare `python -m pip install -e .`, which recent Debian, Ubuntu and Homebrew Pythons refuse (PEP 668)
    assert ("in a virtual environment, as the README begins: `python3 -m venv .venv && . .venv/bin/activate && "
            "pip install -e .`" in lines[0]) == (os.name != "nt")


def test_cli_shim_in_a_virtual_environment_says_pip(monkeypatch):
    """In a virtual environment pip installs: the shim says so, not to make another."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("checkout_cli", ROOT / "cli.py")
    shim = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(shim)
    monkeypatch.setattr(sys, "prefix", sys.base_prefix + "-venv")
    with pytest.raises(SystemExit) as said:
        shim._missing(ModuleNotFoundError("No module named 'click'", name="click"))
    assert str(said.value.code).startswith("windtunnel: the package 'click' is not installed; install windtunnel's "
                                           "dependencies into this virtual environment with `python -m pip install "
                                           "-e .` in ")


def test_a_report_from_python_is_the_command_s_on_the_design_s_own_rail(tmp_path, run_cli):
    """``windtunnel.report(path)`` assesses the design as ``windtunnel report`` does, from its own
    ``[launch]`` rail: a 0.5 m rod leaves the Alpha slower, and the crosswind it stands is smaller. It used to
    fly a 1 m rail whatever the file said, and gave no checks."""
    import re

    import pypdf
    text = (EXAMPLES / "alpha.toml").read_text().replace("[motor]", '[launch]\nrail_length = "0.5 m"\n\n[motor]')
    design = tmp_path / "rod.toml"
    design.write_text(text.replace('file = "Estes_C6.eng"', 'designation = "C6-5"'))

    def crosswind(pdf) -> str:
        page = pypdf.PdfReader(pdf).pages[0].extract_text()
        assert "Rail-exit speed" in page   # the checks are there
        return re.search(r"crosswind at rail exit, m/s · max ([0-9.]+)", page).group(1)
    windtunnel.report(design, tmp_path / "api.pdf")
    assert run_cli("report", design, "-o", tmp_path / "cmd.pdf")[0] == 0
    windtunnel.report(EXAMPLES / "alpha.toml", tmp_path / "one_metre.pdf")
    assert crosswind(tmp_path / "api.pdf") == crosswind(tmp_path / "cmd.pdf") != crosswind(tmp_path / "one_metre.pdf")


def test_a_report_from_python_takes_a_launch_as_the_command_takes_rail_and_site(tmp_path, run_cli):
    """``launch=`` gives a Rocket the rail and air ``--rail``, ``--site-altitude`` and ``--temperature`` give
    the command: the same rail exit and landing in both; a wind or an angle is flown and checked, not dropped."""
    from windtunnel.api import assess
    from windtunnel.flight.trajectory import Launch
    from windtunnel.flight.rail import site_air
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    launch = Launch(rail_length=0.5, atmosphere=site_air({"site_altitude": 1400.0, "temperature": 35.0}))
    ours = assess(rocket, launch).to_dict()
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--json", "--rail", "0.5 m",
                             "--site-altitude", "1400 m", "--temperature", "35 C")
    assert code == 0, err
    theirs = json.loads(out)
    assert ours["rail_exit"]["speed"] == pytest.approx(theirs["rail_exit"]["speed"], rel=1e-9)
    descent = [next(c["value"] for c in d["checks"] if c["name"] == "descent_rate") for d in (ours, theirs)]
    assert descent[0] == pytest.approx(descent[1], rel=1e-9)
    assert ours["rail_exit"]["speed"] < assess(rocket).to_dict()["rail_exit"]["speed"]   # 0.5 m, not 1 m
    assert windtunnel.report(rocket, tmp_path / "site.pdf", launch=launch) >= 3
    # a launcher's tilt is checked as a file's rail_angle is (it was refused while the checks dropped it)
    tilted = assess(rocket, Launch(angle=math.radians(35)))
    assert tilted.ready == "no-go" and [c.status for c in tilted.checks if c.name == "rail_angle"] == ["fail"]


def test_the_api_fly_of_a_staged_design_is_refused_not_flown_on_its_booster():
    """`windtunnel.fly("two_stage.toml")` flew the stack as one rocket on its booster alone (101 m, deploying at
    86 m/s), where `windtunnel fly` flies it staged (568 m): its docstring promises the command's flight. A
    staged design is now refused, naming the way; one stage of it flies."""
    from conftest import EXAMPLES
    with pytest.raises(ValueError, match="a staged design flies in stages: `windtunnel fly PATH` flies it so"):
        windtunnel.fly(EXAMPLES / "two_stage.toml")
    assert windtunnel.fly(windtunnel.load(EXAMPLES / "two_stage.toml", stage=1)).apogee.altitude > 100


def test_every_api_docstring_example_is_true(tmp_path, monkeypatch):
    """The docstrings' examples, run as doctests where the README runs them (a checkout's root: here a copy of
    what they read, so the files they write land in tmp): windtunnel.report said it returns 5 where it returns 7,
    and load's, analyze's and fly's lines showed no output at all."""
    import doctest
    import shutil
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    (tmp_path / "meshes").mkdir()
    shutil.copy(ROOT / "meshes" / "alpha.stl", tmp_path / "meshes")
    monkeypatch.chdir(tmp_path)
    finder, runner = doctest.DocTestFinder(recurse=False), doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    docs = [windtunnel, *((windtunnel.pivot.run if name == "pivot" else getattr(windtunnel, name)) for name in API)]
    tests = [t for obj in docs for t in finder.find(obj, globs={}) if t.examples]
    assert len(tests) == len(docs)   # each has its examples
    for test in tests:
        runner.run(test)
    assert runner.summarize(verbose=False).failed == 0
    assert {"alpha-report.pdf", "pivot.gif", "sheet.pdf", "alpha.stl"} <= {p.name for p in tmp_path.iterdir()}


def test_to_dict_is_what_json_prints_but_its_schema_version(run_cli):
    """The README: `checked.to_dict()` is what --json prints but its "schema_version", and its inf or nan (null in
    strict JSON): the Alpha's unstable_crosswind is inf (no crosswind makes it unstable), null in --json."""
    from windtunnel.plain import SCHEMA_VERSION, to_json
    got = windtunnel.assess(EXAMPLES / "alpha.toml").to_dict()
    printed = json.loads(run_cli("analyze", EXAMPLES / "alpha.toml", "--json")[1])
    assert printed.pop("schema_version") == SCHEMA_VERSION and set(printed) == set(got)
    assert got["envelope"]["unstable_crosswind"] == float("inf") and printed["envelope"]["unstable_crosswind"] is None
    assert json.loads(to_json(got)) == {"schema_version": SCHEMA_VERSION, **printed}


def _alpha_launched(write_design, launch: str, name: str = "launched.toml"):
    """The Alpha with a ``[launch]`` table (its motor from the bundled library: the file is written elsewhere)."""
    text = (EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"', 'designation = "C6-5"')
    return write_design(text + "\n[launch]\n" + launch + "\n", name)


def test_a_loaded_rocket_is_assessed_on_its_file_s_own_launch(run_cli, write_design):
    """`assess(load(path))` was a GO where `analyze path` is a NO-GO: a Rocket carried nothing of the file's
    [launch], so a 25 mph wind and a 35° launcher were dropped without a word. The Rocket load reads now carries
    its [launch]: a Rocket, a path and the command agree; a caller's Launch replaces it, as the options do."""
    from windtunnel.flight.trajectory import Launch
    from windtunnel.flight.wind import Wind
    design = _alpha_launched(write_design, 'wind = "25 mph"\nrail_angle = 35')
    printed = json.loads(run_cli("analyze", design, "--json")[1])
    failed = {c["name"] for c in printed["checks"] if c["status"] == "fail"}
    assert printed["ready"] == "no-go" and {"launch_wind", "rail_angle"} <= failed
    for got in (windtunnel.assess(windtunnel.load(design)).to_dict(), windtunnel.assess(design).to_dict()):
        assert got["ready"] == "no-go" and got["checks"] == printed["checks"]
    assert windtunnel.assess(windtunnel.load(design), Launch()).ready == "go"   # the whole launch replaced
    # a caller's wind is flown and checked as analyze --wind flies and checks it (it was refused: "still air")
    windy = windtunnel.assess(EXAMPLES / "alpha.toml", Launch(wind=Wind(speed=5.0))).to_dict()
    cli = json.loads(run_cli("analyze", EXAMPLES / "alpha.toml", "--json", "--wind", "5 m/s")[1])
    assert windy["checks"] == cli["checks"] and any(c["name"] == "margin_in_wind" for c in windy["checks"])


def test_fly_flies_from_the_file_s_own_launch_as_the_command(run_cli, write_design):
    """`windtunnel.fly(path)` flew a 1 m rail at sea level in still air whatever the file's [launch] said (378.9 m
    and a 19.8 m/s rail exit where `fly` flies 412.5 m off its 2 m rail, 1200 m up, 35 °C, in a 6 m/s wind,
    landing 1032 m away), and gave none of the command's warnings (a 25 mph wind: "do not launch")."""
    from windtunnel.flight.trajectory import Launch
    site = _alpha_launched(write_design, 'rail_length = "2 m"\nwind = "6 m/s"\nsite_altitude = "1200 m"\n'
                                         'temperature = "35 C"', "site.toml")
    windy = _alpha_launched(write_design, 'wind = "25 mph"\nrail_angle = 35', "windy.toml")
    for design in (site, windy):
        printed = json.loads(run_cli("fly", design, "--json")[1])["flight"]
        for got in (windtunnel.fly(design).to_dict(), windtunnel.fly(windtunnel.load(design)).to_dict()):
            for key in ("apogee", "rail_exit", "landing", "landing_distance", "alpha_max_deg"):
                assert got[key] == pytest.approx(printed[key], rel=1e-9), (design.name, key)
            assert got["warnings"] == printed["warnings"], design.name
    assert windtunnel.fly(windtunnel.load(site)).apogee.altitude > 410
    assert windtunnel.fly(windtunnel.load(site), Launch()).apogee.altitude < 380   # a caller's launch replaces it
    assert any("do not launch" in w for w in windtunnel.fly(windy).warnings)


def test_analyze_and_pivot_take_a_path_as_the_others_do():
    """`windtunnel.analyze(path)` raised AttributeError ('str' object has no attribute 'warnings') and
    `windtunnel.pivot(path)` AttributeError ('unrecognised'), where assess, fly, report and the writers take one."""
    path = EXAMPLES / "alpha.toml"
    rocket = windtunnel.load(path)
    for given in (path, str(path)):
        assert windtunnel.analyze(given, mach=0.5).to_dict() == windtunnel.analyze(rocket, mach=0.5).to_dict()
        assert windtunnel.pivot(given).to_dict() == windtunnel.pivot.run(rocket).to_dict()
    assert windtunnel.analyze(path).verdict == "stable"
    with pytest.raises(windtunnel.InputError, match="no_such_design.toml: no such file"):
        windtunnel.analyze("no_such_design.toml")


def test_the_readme_names_the_commands_with_a_function_and_those_without():
    """The README said "every command has its function (`dir(windtunnel)` lists them)": sweep, batch, dispersion and
    motors have none, and dir() listed `annotations` and `importlib` beside the API."""
    import re

    from windtunnel.cli import COMMANDS
    names = dir(windtunnel)
    assert "annotations" not in names and "importlib" not in names and names == sorted(windtunnel.__all__)
    readme = " ".join((ROOT / "README.md").read_text().split())
    listed = r"(`\w+`(?:, `\w+`)* and `\w+`)"
    having, without = (set(re.findall(r"`(\w+)`", re.search(f"{listed} {words}", readme).group(1)))
                       for words in ("have their functions", "are commands only"))
    assert having | without == set(COMMANDS) and not having & without
    assert all(callable(getattr(windtunnel, name)) for name in having)
    assert not any(hasattr(windtunnel, name) for name in without)


def test_fly_s_to_dict_is_fly_s_flight_with_its_charge(run_cli, write_design):
    """docs/json.md: `windtunnel.fly(…).to_dict()` is the `flight` object of `fly --json`; it lacked `charge`, where
    the motor's charge fires ahead of a device that opens a deploy delay later."""
    text = (EXAMPLES / "alpha.toml").read_text().replace('file = "Estes_C6.eng"', 'designation = "C6-5"')
    design = write_design(text.replace("cd = 0.8", 'cd = 0.8\ndeploy_delay = "1 s"'))
    printed = json.loads(run_cli("fly", design, "--json")[1])["flight"]
    got = windtunnel.fly(design).to_dict()
    assert set(got) == set(printed) and printed["charge"] is not None
    assert got["charge"] == pytest.approx(printed["charge"], rel=1e-9)
    assert got["charge"]["time"] == pytest.approx(got["ejection"]["time"] - 1.0)
    assert windtunnel.fly(EXAMPLES / "alpha.toml").to_dict()["charge"] is None   # the charge opens it at once


def test_json_md_names_the_api_results_that_are_the_command_s_documents(run_cli):
    """docs/json.md said `windtunnel.analyze(…).to_dict()` gives analyze --json's keys: it lacks the checks, ready,
    rail_exit, … that `assess(…).to_dict()` gives."""
    row = next(line for line in (ROOT / "docs" / "json.md").read_text().splitlines() if line.startswith("| Python API"))
    printed = json.loads(run_cli("analyze", EXAMPLES / "alpha.toml", "--json")[1])
    printed.pop("schema_version")
    assert set(windtunnel.assess(EXAMPLES / "alpha.toml").to_dict()) == set(printed)
    static = set(printed) - set(windtunnel.analyze(EXAMPLES / "alpha.toml").to_dict())
    pivot = json.loads(run_cli("pivot", EXAMPLES / "alpha.toml", "--json")[1])
    pivot_only = set(pivot) - {"schema_version"} - set(windtunnel.pivot(EXAMPLES / "alpha.toml").to_dict())
    assert "`windtunnel.assess(…).to_dict()` is `analyze`'s document" in row and static and pivot_only
    for key in static | pivot_only:   # each key the API's result lacks, named
        assert f"`{key}`" in row, key


def test_the_api_s_arguments_are_held_to_the_command_s_limits(run_cli, tmp_path):
    """`Launch(rail_length=-3)` was assessed (no rail exit), a 36 m rail was a GO where --rail refuses rails over 10 m,
    and `Launch(rail_length="2 m")` or `analyze(mach="0.3")` failed with a TypeError: each is now one line naming
    the argument, an InputError as the command's (not a ValueError: the README says which is raised)."""
    from windtunnel.flight.trajectory import Launch
    from windtunnel.flight.wind import Wind
    path = EXAMPLES / "alpha.toml"
    cases = [(lambda: windtunnel.assess(path, Launch(rail_length=-3)),
              "launch.rail_length: -3 m is outside 0.3–10 m (a launch rail or rod)"),
             (lambda: windtunnel.assess(path, Launch(rail_length=36)),
              "launch.rail_length: 36 m is outside 0.3–10 m"),
             (lambda: windtunnel.fly(path, Launch(rail_length="2 m")),
              "launch.rail_length: expected a number in SI units, got '2 m'"),
             (lambda: windtunnel.fly(path, Launch(angle=math.radians(70))),
              "launch.angle: 1.22173 rad: 70 ° is outside 0–60 °"),
             (lambda: windtunnel.report(path, tmp_path / "r.pdf", launch=Launch(wind=Wind(speed=40.0))),
              "launch.wind.speed: 40 m/s is outside 0–30 m/s"),
             (lambda: windtunnel.analyze(path, mach="0.3"), "mach: expected a number in SI units, got '0.3'"),
             (lambda: windtunnel.pivot(path, mach=3.5), "mach: 3.5 is outside 0–3")]
    for call, line in cases:
        with pytest.raises(windtunnel.InputError) as refused:
            call()
        assert str(refused.value).startswith(line), str(refused.value)
    assert not issubclass(windtunnel.InputError, ValueError)
    with pytest.raises(windtunnel.InputError) as refused:
        windtunnel.analyze(path, mach=3.5)
    said = run_cli("analyze", path, "--mach", "3.5")[2]   # the command's own line, but the option's name
    assert str(refused.value).removeprefix("mach: ") in said


def test_the_api_load_refuses_the_rocket_every_command_refuses(run_cli):
    # a millimetre export read as metres is a 270 m rocket: analyze refuses it; windtunnel.load gave a Rocket that
    # windtunnel.analyze called "stable 2.62 cal"
    mesh = str(ROOT / "meshes" / "alpha.stl")
    code, _, err = run_cli("analyze", mesh, "--units", "m", "--material", "PLA")
    assert code == 2 and "--units mm (0.27 m)" in err
    # (said as load's argument, units="mm", as load's other refusals are: a correction of --units's wording)
    with pytest.raises(windtunnel.InputError, match=r": units: the rocket is 270 m long.*units=\"mm\""):
        windtunnel.load(mesh, units="m", material="PLA")
