"""Findings of the API tester: report() of an Analysis signed with no checks, fly's launch_cg, assess's cg, the
API's wrong exception types and misleading messages, to_json."""
import json
import math

import pytest

import windtunnel

from conftest import EXAMPLES, ROOT

ALPHA = EXAMPLES / "alpha.toml"
MESH = ROOT / "meshes" / "alpha.stl"
MESH_EXTRAS = ROOT / "meshes" / "extras" / "alpha.toml"


def refusal(call) -> str:
    with pytest.raises(windtunnel.InputError) as refused:
        call()
    return str(refused.value)


def _pdf_text(path) -> str:
    import pypdf
    return "\n".join(p.extract_text() for p in pypdf.PdfReader(path).pages)


def test_a_report_of_an_analysis_carries_the_checks_and_go_no_go(tmp_path, run_cli):
    """report(analyze(alpha, cg=0.2)) drew a signable MARGINAL report with no go / no-go, where report --cg 200mm
    says "MARGINAL · NO-GO": an Analysis with no checks is now assessed in its own conditions, as the CLI's."""
    pdf = tmp_path / "api.pdf"
    windtunnel.report(windtunnel.analyze(ALPHA, cg=0.2), pdf)
    cli = tmp_path / "cli.pdf"
    assert run_cli("report", ALPHA, "--cg", "200mm", "-o", cli)[0] == 0
    assert "MARGINAL · NO-GO" in _pdf_text(pdf) and "MARGINAL · NO-GO" in _pdf_text(cli)
    assert "STABLE · GO" in _pdf_text(_reported(windtunnel.analyze(ALPHA), tmp_path / "go.pdf"))


def _reported(analysis, path):
    windtunnel.report(analysis, path)
    return path


def test_assess_takes_the_measured_cg_as_analyze_cg_does(run_cli):
    """assess() had no cg (a TypeError) where analyze --cg 200mm is NO-GO at 0.98 cal: assess(cg=0.2) now is."""
    checked = windtunnel.assess(ALPHA, cg=0.2)
    code, out, _ = run_cli("analyze", ALPHA, "--cg", "200mm")
    assert checked.ready == "no-go" and "ready: NO-GO — The margin at launch is 0.98 cal" in out
    assert f"{checked.launch_margin.calibers:.2f}" == "0.98"
    assert windtunnel.assess(ALPHA).ready == "go"
    assert refusal(lambda: windtunnel.assess(ALPHA, cg=7.5)).startswith("cg: 7.5 m is not a point inside")


def test_fly_launch_cg_is_fly_cg_refused_for_a_design_and_flown_for_a_mesh(run_cli):
    """fly(design, launch_cg=0.215) gave a rail-exit margin at that CG on a flight that did not fly it, where fly --cg
    refuses a design: refused so now; a mesh is balanced there and flown so, as fly --cg flies it."""
    said = refusal(lambda: windtunnel.fly(ALPHA, launch_cg=0.215))
    assert said.startswith(f"{ALPHA}: launch_cg: places a mesh's own mass so the rocket balances there; fly flies "
                           "a design's CG where its parts put it")
    mesh = windtunnel.load(MESH, material="PLA", extras=str(MESH_EXTRAS))
    flight = windtunnel.fly(mesh, launch_cg=0.2)
    _, out, _ = run_cli("fly", MESH, "--material", "PLA", "--with", MESH_EXTRAS, "--cg", "200mm")
    rail = flight.rail_exit
    assert f"margin there      {rail.margin_calibers:.2f} cal (CG {rail.cg * 1000:.1f} mm" in out


def test_a_wrong_type_is_one_input_error_naming_the_argument():
    """Launch(wind=5) raised AttributeError, Atmosphere(site_altitude="1400 m") a TypeError, load(None) and
    analyze(42) pathlib's TypeError: each is one InputError naming the argument."""
    from windtunnel.flight.atmosphere import Atmosphere
    from windtunnel.flight.trajectory import Launch
    assert refusal(lambda: windtunnel.fly(ALPHA, launch=Launch(wind=5))).startswith(
        "launch.wind: expected a windtunnel.flight.wind.Wind, such as Wind(speed=5) for 5 m/s")
    assert refusal(lambda: windtunnel.assess(ALPHA, launch=Launch(wind=5))).startswith("launch.wind: expected")
    assert refusal(lambda: Atmosphere(site_altitude="1400 m")) == \
        "Atmosphere.site_altitude: expected a number of metres above sea level, got '1400 m'"
    assert refusal(lambda: windtunnel.load(None)).startswith("path: expected a file path")
    assert refusal(lambda: windtunnel.load(3)).startswith("path: expected a file path")
    assert refusal(lambda: windtunnel.analyze(42)).startswith("design: expected a windtunnel Rocket or a file path")
    assert math.isclose(Atmosphere(site_altitude=1400).site_altitude, 1400)


def test_a_wall_no_printer_prints_is_refused_with_the_unit_likely_meant(run_cli):
    """--wall 0.0008 (metres meant) was read as 0.8 µm, the print weighed 0.0 g and judged MARGINAL, NO-GO: a wall
    outside 0.1–20 mm is refused, naming the value likely meant, on the command line and in the API."""
    code, _, err = run_cli("analyze", MESH, "--material", "PLA", "--wall", "0.0008", "--infill", "0",
                           "--with", MESH_EXTRAS)
    assert code == 2 and err.strip().endswith("--wall: 0.0008 mm is no printed wall (one from 0.1 to 20 mm; a bare "
                                              "number is in mm); did you mean 0.0008 m = 0.8 mm?")
    said = refusal(lambda: windtunnel.load(MESH, material="PLA", wall=0.0008, infill=0))
    assert "0.0008 mm is no printed wall" in said and said.endswith("did you mean 0.0008 m = 0.8 mm?")
    assert "800 mm is no printed wall" in refusal(lambda: windtunnel.load(MESH, material="PLA", wall="800"))
    assert windtunnel.analyze(windtunnel.load(MESH, material="PLA", wall="0.45 mm", infill=5)).launch.mass > 0


def test_the_api_s_messages_name_the_argument_its_unit_and_a_true_route():
    """alpha="5 deg" was "expected a number in SI units" (alpha is degrees); load(mesh, motors=[…]) said --motor
    applies to .ork and .toml only (analyze mesh --motor works); load's fields were the CLI's (--infill, a missing
    extras ''); a staged Rocket's fly hinted load(path, stage=N) for the stack it was."""
    assert refusal(lambda: windtunnel.analyze(ALPHA, alpha="5 deg")) == \
        "alpha: expected an angle of attack in degrees, got '5 deg'"
    assert windtunnel.load(MESH, material="PLA", motors=["C6-3"]).motor.motor.designation == "C6"
    assert windtunnel.load(MESH, material="PLA", motors="C6-3").motor.delay == 3
    assert refusal(lambda: windtunnel.load(MESH, infill=5)).startswith(f"{MESH}: infill: needs --wall")
    assert refusal(lambda: windtunnel.load(MESH, extras="nofile.toml")) == "nofile.toml: extras: no such file"
    with pytest.raises(ValueError) as staged:
        windtunnel.fly(windtunnel.load(EXAMPLES / "two_stage.toml", stage=2))
    assert "windtunnel.load(path, stage=N) is stages 1…N (from the nose) alone" in str(staged.value)


def test_to_json_writes_what_the_command_writes_null_for_inf():
    """json.dumps(assess(alpha).to_dict()) wrote Infinity (envelope.unstable_crosswind), no JSON: to_json writes the
    --json document, null there, led by schema_version."""
    checked = windtunnel.assess(ALPHA)
    assert math.isinf(checked.to_dict()["envelope"]["unstable_crosswind"])
    def strict(constant):
        raise ValueError(constant)
    document = json.loads(windtunnel.to_json(checked), parse_constant=strict)
    assert document["schema_version"] == 2 and document["envelope"]["unstable_crosswind"] is None
    assert document["ready"] == "go"
