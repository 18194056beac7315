"""One JSON vocabulary (docs/json.md): every command's ``--json`` and the API's ``to_dict()`` results.

Each command runs once, in-process, on small inputs; the checks then walk every key of every document:
``schema_version`` leads each one; no key has a space or an upper-case letter; a key naming an angle ends in
``_deg``; every key is documented in docs/json.md, its row naming the command; the same quantity has the same
name, and the same value, wherever two commands give it (a study row's flat name is the nested path joined by "_").
"""
from __future__ import annotations

import json
import math
import re

import pytest
from click.testing import CliRunner

from conftest import EXAMPLES, ROOT

ORK_SIMPLE = str(ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork")
ORK_STAGED = str(ROOT / "tests" / "data" / "ork" / "two-stage-high-power-rocket.ork")
ALPHA = str(EXAMPLES / "alpha.toml")
TWO_STAGE = str(EXAMPLES / "two_stage.toml")
WIND = "5 m/s"

# Words that name an angle (or a direction), as whole words of a key ("triangles" is not "angle").
ANGLE_WORDS = {"alpha", "angle", "roll", "theta", "displacement", "cant", "heading", "azimuth", "elevation",
               "bearing", "from", "tilt", "weathercock", "lean", "direction", "trims", "balances", "release",
               "attack", "pitch", "yaw"}
# Keys with an angle word that are not angles (docs/json.md says what each is): the normal-force slope per
# radian, positions, margins and differences taken *at* an angle of attack, and the curves against it.
NOT_ANGLES = {"cn_alpha", "fin_cn_alpha", "cp_high_alpha", "cp_at_alpha", "cp_at_alpha_difference",
              "cp_at_alpha_difference_percent_of_length", "margin_at_alpha_cal", "cp_vs_alpha"}
KEY = re.compile(r"^[a-z][a-z0-9_]*$")


def _run(*args) -> dict:
    from windtunnel.cli import cli

    result = CliRunner().invoke(cli, [str(a) for a in args], catch_exceptions=False)
    assert result.exit_code == 0, (args, result.output)
    return json.loads(result.stdout)


@pytest.fixture(scope="module")
def docs(tmp_path_factory) -> dict[str, dict]:
    """Every command's --json, by a short name (each command and each option that changes the document)."""
    stl = tmp_path_factory.mktemp("vocabulary") / "alpha.stl"
    CliRunner().invoke(__import__("windtunnel.cli", fromlist=["cli"]).cli, ["export", ALPHA, "-o", str(stl)])
    return {
        "analyze": _run("analyze", ALPHA, "--json"),
        "analyze --alpha --wind": _run("analyze", ALPHA, "--json", "--alpha", "10", "--wind", WIND),
        "analyze --turbulence": _run("analyze", ALPHA, "--json", "--wind", WIND, "--turbulence", "30%"),   # gust
        "analyze --mach-sweep": _run("analyze", ALPHA, "--json", "--mach-sweep"),
        "analyze mesh": _run("analyze", stl, "--json", "--material", "PLA"),
        "analyze bare mesh": _run("analyze", stl, "--json"),      # its CG assumed: incomplete, null margins
        "analyze --compare": _run("analyze", ORK_SIMPLE, "--json", "--compare"),
        "analyze --all-configs": _run("analyze", ORK_SIMPLE, "--json", "--all-configs"),
        "analyze --config": _run("analyze", ORK_SIMPLE, "--json", "--config", "1"),
        "analyze staged": _run("analyze", ORK_STAGED, "--json", "--mach-sweep"),
        "pivot": _run("pivot", ALPHA, "--json"),
        "fly": _run("fly", ALPHA, "--json", "--wind", WIND),
        "fly --turbulence": _run("fly", ALPHA, "--json", "--wind", WIND, "--turbulence", "30%"),   # its gust
        "fly staged": _run("fly", ORK_STAGED, "--json"),
        "analyze staged design": _run("analyze", TWO_STAGE, "--json"),
        "fly staged design": _run("fly", TWO_STAGE, "--json"),
        "fly --all-configs": _run("fly", ORK_SIMPLE, "--json", "--all-configs"),
        "motors": _run("motors", "C6", "--json"),
        "sweep": _run("sweep", ALPHA, "--vary", "fins[0].span=30 mm:40 mm:2", "--fly", "--json", "--workers", "1"),
        "batch": _run("batch", ALPHA, str(EXAMPLES / "unstable.toml"), "--json", "--workers", "1"),
        "batch --report-dir": _run("batch", ALPHA, "--json", "--workers", "1", "--report-dir",
                                   tmp_path_factory.mktemp("reports")),   # adds each row's `report`
        "dispersion": _run("dispersion", ALPHA, "-n", "4", "--wind", WIND, "--json", "--workers", "1"),
        "pivot staged design": _run("pivot", TWO_STAGE, "--json"),
        "sweep staged design": _run("sweep", TWO_STAGE, "--vary", "stage[0].fins[0].span=30 mm:40 mm:2", "--fly",
                                    "--json", "--workers", "1"),
        "batch staged design": _run("batch", TWO_STAGE, "--json", "--workers", "1"),
        "dispersion staged design": _run("dispersion", TWO_STAGE, "-n", "4", "--wind", WIND, "--json",
                                         "--workers", "1"),
    }


@pytest.fixture(scope="module")
def api(tmp_path_factory) -> dict[str, dict]:
    """The Python API's ``to_dict()`` results (no schema_version: that belongs to a printed document)."""
    import windtunnel
    from windtunnel.present import worksheet

    rocket = windtunnel.load(ALPHA)
    gif = tmp_path_factory.mktemp("vocabulary") / "pivot.gif"
    return {"api analyze": windtunnel.analyze(rocket).to_dict(), "api pivot": windtunnel.pivot(rocket).to_dict(),
            "api fly": windtunnel.fly(rocket).to_dict(), "api worksheet": worksheet.build(rocket).to_dict(),
            "api demo": windtunnel.demo(rocket, gif, duration=1, fps=4, dpi=40).to_dict()}


# Objects whose keys are data, not vocabulary: dispersion's P(fail) by check name.
BY_NAME = {"p_fail"}


def walk(value, path=""):
    """(path, key, value) of every key in a document, lists of objects as ``[]``."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield f"{path}.{k}" if path else k, k, v
            if k not in BY_NAME:
                yield from walk(v, f"{path}.{k}" if path else k)
    elif isinstance(value, list):
        for v in value:
            yield from walk(v, path + "[]")


def varied_columns(doc: dict) -> set[str]:
    """A sweep's varied fields: their columns are the design file's own paths (``fins[0].span_mm``)."""
    return {c for c in doc.get("columns", []) for f in doc.get("fields", []) if c.startswith(f["path"])}


def documented() -> set[str]:
    """The key names docs/json.md documents: the first cell, in backticks, of its tables headed "key"
    (not the table of version 1's names)."""
    text = (ROOT / "docs" / "json.md").read_text(encoding="utf-8")
    names, in_keys = set(), False
    for line in text.splitlines():
        cells = [c.strip() for c in line.split("|")]
        if not line.lstrip().startswith("|") or len(cells) < 3:
            in_keys = False
        elif cells[1] == "key":
            in_keys = True
        elif in_keys:
            names.update(_names(cells[1]))
    return names


def _names(cell: str) -> list[str]:
    """The key names in a table's first cell, "…_north" after `spent_stage_K_landing_east` read as
    `spent_stage_K_landing_north`."""
    names = re.findall(r"`([^`]+)`", cell)
    return [names[0].rsplit("_", 1)[0] + n[1:] if n.startswith("…") and names else n for n in names]


def named(key: str) -> str:
    """A key as docs/json.md names it: a stage's number as K (`spent_stage_2_landing_east`, `spent_stage_K_…`)."""
    return re.sub(r"(?<=_)\d+(?=_|$)", "K", key)


def keys(doc: dict):
    exempt = varied_columns(doc)
    for path, key, value in walk(doc):
        if key not in exempt:
            yield path, key, value


def test_every_document_starts_with_the_schema_version(docs):
    for name, doc in docs.items():
        assert list(doc)[0] == "schema_version" and doc["schema_version"] == 2, name


def test_keys_are_plain_snake_case(docs, api):
    for name, doc in {**docs, **api}.items():
        bad = sorted({path for path, key, _ in keys(doc) if not KEY.match(key)})
        assert not bad, (name, bad)


def test_every_angle_is_in_degrees(docs, api):
    for name, doc in {**docs, **api}.items():
        bad = sorted({path for path, key, _ in keys(doc)
                      if ANGLE_WORDS & set(key.split("_")) and not key.endswith("_deg") and key not in NOT_ANGLES})
        assert not bad, (name, bad)


def test_no_human_text_in_the_data(docs, api):
    """Lines for a terminal stay out; a check's value and limit are numbers (with ``unit``)."""
    for name, doc in {**docs, **api}.items():
        assert not [p for p, k, _ in keys(doc) if k.endswith("_lines") or k == "behaviour"], name
        for path, key, value in keys(doc):
            if key == "checks":
                for c in value:
                    assert c["value"] is None or isinstance(c["value"], (int, float)), (name, c)
                    assert c["limit"] is None or isinstance(c["limit"], (int, float)), (name, c)
                    assert c["value"] is not None or c["value_text"], (name, c)


def test_every_key_is_documented(docs, api):
    known = documented()
    missing = {}
    for name, doc in {**docs, **api}.items():
        for path, key, _ in keys(doc):
            if key not in known and named(key) not in known:
                missing.setdefault(key, f"{name}: {path}")
    assert not missing, missing


def flat(doc: dict, path: str = "") -> dict:
    """The nested document as a study row names it: the keys of the path joined by "_"."""
    out = {}
    for k, v in doc.items():
        name = f"{path}_{k}" if path else k
        if isinstance(v, dict):
            out.update(flat(v, name))
        else:
            out[name] = v
    return out


def same(a, b) -> bool:
    if isinstance(a, float) or isinstance(b, float):
        return a == pytest.approx(b, rel=1e-9, abs=1e-12)
    return a == b


def test_a_study_row_names_each_number_as_the_nested_document_does(docs):
    """batch's row of alpha.toml against analyze's document of it: every column that flattens the nested
    JSON has the same value; those that do not are the row's own (docs/json.md, "Study rows")."""
    nested = flat(docs["analyze"])
    row = docs["batch"]["rows"][0]
    row = {c: v for c, v in row.items() if v is not None}   # (every batch row has every column: null, none here)
    shared = [c for c in row if c in nested]
    own = set(row) - set(shared)
    assert own <= {"file", "min_margin_cal", "warning_count", "warning_text", "failed_checks", "warned_checks",
                   "error"}, own
    assert len(shared) >= 12
    for c in shared:
        assert same(row[c], nested[c]), c
    # The go / no-go and the envelope are in the row (issue 15), as analyze gives them.
    assert {"ready", "envelope_max_crosswind", "envelope_alpha_limit_deg"} <= set(shared)
    for column, status in (("failed_checks", "fail"), ("warned_checks", "warn")):
        assert row[column].split() == [c["name"] for c in docs["analyze"]["checks"] if c["status"] == status]
    assert row["warning_text"] == " | ".join(docs["analyze"]["warnings"] + [
        f"{c['name']}: {c['message']}" for c in docs["analyze"]["checks"] if c["status"] == "warn"])


def test_a_dispersion_row_names_the_flight_as_fly_does(docs):
    """A dispersion with no spread flies the nominal flight: its row against ``fly``'s flight and
    conditions in the same wind (rigid body both)."""
    fly = docs["fly"]
    nested = {**flat(fly["flight"]), **flat(fly["conditions"])}
    row = docs["dispersion"]["rows"][0]
    for c in ("apogee_altitude", "max_speed", "max_mach", "landing_east", "landing_north", "landing_distance",
              "landing_bearing_deg", "descent_rate", "alpha_max_deg", "wind_speed", "wind_from_deg",
              "rail_angle_deg"):
        assert row[c] == pytest.approx(nested[c], rel=1e-6, abs=1e-6), c
    assert set(docs["dispersion"]["uncertainties"]) <= set(docs["dispersion"]["columns"])


def test_the_same_quantity_has_the_same_name_and_value_in_every_command(docs, api):
    """The Barrowman CP is ``cp`` everywhere; the launch CG and mass ``launch.cg``, ``launch.mass``; the
    centre of lateral area ``lateral_area.centroid``; a margin ``…margin_cal``."""
    a, p = docs["analyze"], docs["pivot"]
    for doc in (p, docs["analyze --alpha --wind"], api["api analyze"], api["api pivot"], api["api worksheet"]):
        assert doc["cp"] == pytest.approx(a["cp"], rel=1e-12)
        assert doc["launch"]["cg"] == pytest.approx(a["launch"]["cg"], rel=1e-12)
    assert p["launch"]["mass"] == pytest.approx(a["launch"]["mass"], rel=1e-12)
    assert p["lateral_area"]["centroid"] == pytest.approx(a["lateral_area"]["centroid"], rel=1e-12)
    assert p["lateral_area"]["roll_angle_deg"] == a["lateral_area"]["roll_angle_deg"]
    # The flight's margins at max Mach and at rail exit: one name in analyze and in fly.
    for key in ("at_max_mach", "at_max_q", "rail_exit"):
        assert set(a[key]) - {"rail_length"} == set(api["api fly"][key]), key
    # An OpenRocket file's motor configurations, from analyze --all-configs and the default one alone.
    configs = docs["analyze --all-configs"]["motor_configurations"]
    first = docs["analyze --config"]
    assert configs[0]["cp"] == pytest.approx(first["cp"]) and configs[0]["launch_cg"] == pytest.approx(
        first["launch"]["cg"]) and configs[0]["launch_margin_cal"] == pytest.approx(first["launch"]["margin_cal"])
    # A staged file's flight configurations and the Mach sweep, both in one document.
    staged = docs["analyze staged"]
    assert {"configurations", "mach_sweep"} <= set(staged)
    assert staged["configurations"][0]["cp"] == staged["cp"]
    # The staged flight's events have the fields of the single flight's.
    upper = docs["fly staged"]["flight"]["upper_stage"]
    assert set(upper["apogee"]) == set(docs["fly"]["flight"]["apogee"])
    assert docs["fly staged"]["flight"]["apogee_altitude"] == pytest.approx(upper["apogee"]["altitude"])


def test_temperatures_and_degrees_are_the_units_they_say(docs):
    """Independent numbers: the standard day is 15 °C at sea level (ISA); the wind blows from 270° by
    default; leaving a 1 m rail at speed V in a 5 m/s wind (at 10 m; 1/7 power law, so 5·0.1^(1/7) m/s at
    1 m) the rocket meets the relative wind at α = atan(U/V), about 10° — not 0.18 (radians)."""
    c = docs["fly"]["conditions"]
    assert c["ground_temperature_c"] == pytest.approx(15.0)
    assert c["wind"]["from_deg"] == 270.0
    speed = docs["fly"]["flight"]["rail_exit"]["speed"]
    crosswind = 5.0 * 0.1 ** (1 / 7)
    assert docs["fly"]["flight"]["alpha_rail_exit_deg"] == pytest.approx(math.degrees(math.atan(crosswind / speed)),
                                                                         rel=0.05)


COMMANDS = ("analyze", "pivot", "fly", "motors", "sweep", "batch", "dispersion", "worksheet", "demo")


def documented_commands() -> dict[str, set[str]]:
    """Each key docs/json.md documents, with the commands its rows' "commands" cells name (over every row that
    documents it; "all" for every command)."""
    text = (ROOT / "docs" / "json.md").read_text(encoding="utf-8")
    out, column = {}, None
    for line in text.splitlines():
        cells = [c.strip() for c in line.split("|")]
        if not line.lstrip().startswith("|") or len(cells) < 3:
            column = None
        elif cells[1] == "key":
            column = cells.index("commands") if "commands" in cells else None
        elif column is not None and not cells[1].startswith("---"):
            said = set(re.findall(r"[a-z]+", cells[column])) & {*COMMANDS, "all"}
            for name in _names(cells[1]):
                out.setdefault(name, set()).update(said)
    return out


def test_every_key_names_every_command_that_gives_it(docs):
    """docs/json.md's "commands" column left out commands that give a key too (analyze's `rail_exit_speed` and
    `seed`, fly's `status`): each key of each command's document names that command (or "all")."""
    said = documented_commands()
    missing = {}
    for name, doc in docs.items():
        command = name.split()[0]
        for path, key, _ in keys(doc):
            commands = said.get(key, said.get(named(key)))
            if commands is not None and not commands & {command, "all"}:
                missing.setdefault(key, set()).add(f"{command}: {path}")
    assert not missing, missing
