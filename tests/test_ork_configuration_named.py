"""Every view of an .ork names the motor configuration it covers: which of how many, its name as --all-configs
shows it, why it was chosen (the file's default, --config, the first when the file marks none) and that others
exist. A tester found analyze, fly, the report and their JSON gave the motor only: "Estes C6" is three of the
simple rocket's five configurations, and the two-stage file's second (I357T/I59WN, 1380 m) is another flight
from its default (H148R×2, 671 m)."""
from __future__ import annotations

import json
import zipfile
from pathlib import Path

import pytest

from windtunnel import load

DATA = Path(__file__).parent / "data" / "ork"
SIMPLE = DATA / "a-simple-model-rocket.ork"      # five configurations, the fourth ([C6-5]) the default
TWO_STAGE = DATA / "two-stage-high-power-rocket.ork"   # two, the first the default
SINGLE = DATA / "tube-fin-rocket.ork"            # one


def no_default(tmp_path: Path, source: Path = SIMPLE) -> Path:
    """``source`` with default="true" taken off every configuration."""
    with zipfile.ZipFile(source) as z:
        members = {n: z.read(n) for n in z.namelist()}
    text = members["rocket.ork"].decode("utf-8")
    assert 'default="true"' in text
    members["rocket.ork"] = text.replace(' default="true"', "").encode("utf-8")
    path = tmp_path / source.name
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in members.items():
            z.writestr(name, data)
    return path


def test_the_rocket_carries_which_configuration_it_is_and_why():
    c = load(SIMPLE).motor_configuration
    assert (c.number, c.count, c.name, c.chosen_by, c.default) == (4, 5, "[C6-5]", "default", (4, "[C6-5]"))
    asked = load(SIMPLE, config="[B4-4]").motor_configuration
    assert (asked.number, asked.name, asked.chosen_by) == (2, "[B4-4]", "config_option")
    assert asked.words() == ("configuration 2 of 5, [B4-4]: chosen with --config; the file's default is 4, [C6-5] "
                             "(others: --config N, --all-configs)")
    assert load(DATA.parent.parent.parent / "examples" / "alpha.toml").motor_configuration is None


def test_analyze_names_the_default_configuration_in_its_header_and_json(run_cli):
    code, out, err = run_cli("analyze", SIMPLE)
    assert code == 0, err
    header = out.split("verdict:")[0]
    assert "configuration 4 of 5, [C6-5]: the file's default (others: --config N, --all-configs)" in header
    code, out, err = run_cli("analyze", SIMPLE, "--json")
    assert json.loads(out)["motor_configuration"] == {
        "config": 4, "count": 5, "name": "[C6-5]", "chosen_by": "default", "default_config": 4,
        "configid": load(SIMPLE).motor_configuration.configid, "motor_replaced_stages": []}


def test_a_configuration_asked_for_is_said_so_with_the_files_default(run_cli):
    code, out, err = run_cli("analyze", SIMPLE, "--config", "2")
    assert code == 0, err
    assert "configuration 2 of 5, [B4-4]: chosen with --config; the file's default is 4, [C6-5]" in out
    code, out, err = run_cli("analyze", SIMPLE, "--config", "3", "--motor", "B4-4")
    assert "configuration 3 of 5, [C6-3], stage 1's motor replaced by --motor: chosen with --config; the file's " \
           "default is 4, [C6-5]" in out
    assert json.loads(run_cli("analyze", SIMPLE, "--config", "3", "--motor", "B4-4", "--json")[1])[
        "motor_configuration"]["motor_replaced_stages"] == [1]


def test_a_file_marking_no_default_flies_the_first_and_says_so(run_cli, tmp_path):
    """OpenRocket keeps its own empty configuration (no motors) selected when none is marked default; windtunnel
    flies the first, which analyze did before too, but silently."""
    path = no_default(tmp_path)
    code, out, err = run_cli("analyze", path)
    assert code == 0, err
    assert "motor Estes A8" in out
    assert "configuration 1 of 5, [A8-3]: the first, as the file marks none its default" in out
    doc = json.loads(run_cli("analyze", path, "--json")[1])["motor_configuration"]
    assert (doc["config"], doc["chosen_by"], doc["default_config"]) == (1, "first", None)
    code, out, err = run_cli("analyze", path, "--all-configs")
    assert "*" not in out and "the file marks none its default: without --config, the first" in out


def test_fly_names_the_configuration_single_and_staged(run_cli):
    code, out, err = run_cli("fly", SIMPLE)
    assert code == 0, err
    assert out.splitlines()[2].strip().startswith("configuration 4 of 5, [C6-5]: the file's default")
    assert json.loads(run_cli("fly", SIMPLE, "--json")[1])["motor_configuration"]["config"] == 4
    code, out, err = run_cli("fly", TWO_STAGE, "--config", "2")
    assert code == 0, err
    assert ("configuration 2 of 2, [I59WN-P; I357T-14]: chosen with --config; the file's default is 1, "
            "[H148R-0; H148R-0]") in out.splitlines()[1]
    doc = json.loads(run_cli("fly", TWO_STAGE, "--config", "2", "--json")[1])
    assert doc["staged"] and doc["motor_configuration"]["config"] == 2
    assert doc["motor_configuration"]["default_config"] == 1


def test_a_file_of_one_configuration_is_quiet_on_the_terminal_but_not_in_json(run_cli):
    """Nothing else could be flown, and the motor line says what flies; a program still reads the same key."""
    code, out, err = run_cli("analyze", SINGLE)
    assert code == 0, err
    assert "configuration 1 of 1" not in out and "--all-configs" not in out
    doc = json.loads(run_cli("analyze", SINGLE, "--json")[1])["motor_configuration"]
    assert (doc["config"], doc["count"], doc["chosen_by"]) == (1, 1, "default")


def test_a_design_file_has_no_motor_configuration(run_cli):
    root = DATA.parent.parent.parent
    code, out, err = run_cli("analyze", root / "examples" / "alpha.toml", "--json")
    assert code == 0, err
    assert json.loads(out)["motor_configuration"] is None


def test_the_reports_first_page_names_the_configuration(run_cli, tmp_path):
    pdfium = pytest.importorskip("pypdfium2")
    pdf_path = tmp_path / "r.pdf"
    code, out, err = run_cli("report", TWO_STAGE, "--config", "2", "-o", pdf_path)
    assert code == 0, err
    pdf = pdfium.PdfDocument(str(pdf_path))
    first = " ".join(pdf[0].get_textpage().get_text_range().split())
    assert ("Motor configuration 2 of 2, [I59WN-P; I357T-14]: chosen with --config; the file's default is 1, "
            "[H148R-0; H148R-0] (others: --config N, --all-configs)") in first
    # the sign-off names it too: the signature is for this configuration's flight
    signed = " ".join(" ".join(pdf[i].get_textpage().get_text_range().split()) for i in range(len(pdf)))
    assert "For Two stage high power rocket, configuration 2 of 2, [I59WN-P; I357T-14], report of" in signed


def test_the_sign_off_names_a_motor_replaced_by_the_option(run_cli, tmp_path):
    """The line a range safety officer signs said "configuration 2 of 5, [B4-4]" of a report flown on --motor C6-3."""
    pdfium = pytest.importorskip("pypdfium2")
    pdf_path = tmp_path / "r.pdf"
    code, _, err = run_cli("report", SIMPLE, "--config", "2", "--motor", "C6-3", "-o", pdf_path)
    assert code == 0, err
    pdf = pdfium.PdfDocument(str(pdf_path))
    signed = " ".join(" ".join(pdf[i].get_textpage().get_text_range().split()) for i in range(len(pdf)))
    assert "For A simple model rocket, configuration 2 of 5, [B4-4], stage 1's motor replaced by --motor, report" \
        in signed


def test_dispersion_names_the_configuration_it_flies_and_takes_config(run_cli):
    """A dispersion of the simple rocket flew its default C6-5 with no word of it, and no other could be asked."""
    spread = ("-n", "3", "--workers", "1", "--wind", "3 m/s±1")
    code, out, err = run_cli("dispersion", SIMPLE, *spread)
    assert code == 0, err
    # (dispersion has no --all-configs: the line names only what it takes)
    assert out.splitlines()[1].strip() == "configuration 4 of 5, [C6-5]: the file's default (others: --config N)"
    code, out, err = run_cli("dispersion", SIMPLE, *spread, "--config", "2", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert (doc["motor_configuration"]["config"], doc["motor_configuration"]["name"]) == (2, "[B4-4]")
    # the B4-4 flies lower than the default C6-5: the configuration asked for is the one flown
    default = json.loads(run_cli("dispersion", SIMPLE, *spread, "--json")[1])
    assert doc["summary"]["percentiles"]["apogee_altitude"]["p50"] < \
        default["summary"]["percentiles"]["apogee_altitude"]["p50"]
    code, out, err = run_cli("dispersion", TWO_STAGE, *spread, "--config", "2", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["staged"] and doc["motor_configuration"]["config"] == 2


def test_all_configs_refuses_a_motor_that_would_mislabel_every_row(run_cli):
    """Each row is named by its configuration's motors ("[A8-3]"); with --motor D12-5 all five flew the D12."""
    code, out, err = run_cli("analyze", SIMPLE, "--all-configs", "--motor", "D12-5")
    assert code == 2 and "--motor" in err and "Traceback" not in err


def test_stages_whose_motors_are_replaced_are_said_in_words():
    """A two-stage .ork with --motor 1=… --motor 2=… said "stage 1, 2's motor replaced by --motor"."""
    from windtunnel.model import MotorConfiguration
    said = [MotorConfiguration(1, 2, "[H148R-0]", "default", replaced=r).short() for r in ((), (2,), (1, 2), (1, 2, 3))]
    assert said == ["configuration 1 of 2, [H148R-0]", "configuration 1 of 2, [H148R-0], stage 2's motor replaced by "
                    "--motor", "configuration 1 of 2, [H148R-0], stages 1 and 2's motors replaced by --motor",
                    "configuration 1 of 2, [H148R-0], stages 1, 2 and 3's motors replaced by --motor"]
