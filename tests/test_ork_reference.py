"""The reference OpenRocket designs: every one loads and analyses; our CG and CP against the values
OpenRocket stored in the files; and the design-file export gives back the same analysis."""
from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from windtunnel import analyze, design_writer, load
from windtunnel.inputs.ork import compare_with_openrocket

DATA = Path(__file__).parent / "data" / "ork"
FILES = sorted(DATA.glob("*.ork"))
CONFIGS = [(f, None) for f in FILES] + [(DATA / "two-stage-high-power-rocket.ork", 1)]


def test_reference_files_are_all_here():
    assert len(FILES) == 6


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_every_reference_file_loads_and_analyses(path):
    rocket = load(path)
    result = analyze(rocket)
    assert rocket.length > 0 and result.launch.mass > 0
    assert math.isfinite(result.launch.cg) and 0 < result.launch.cg < rocket.length
    assert result.verdict in ("unstable", "marginal", "stable", "overstable")
    assert rocket.motor is not None


def comparison(path, stage=None):
    rocket = load(path, stage=stage) if stage else load(path)
    return rocket, compare_with_openrocket(analyze(rocket)).extras["openrocket"]


def test_simple_model_rocket_agrees_with_openrocket():
    """CG at the same time after ignition within 2 % of the length. OpenRocket's stored CP is at the
    flight's angle of attack (7.3° on leaving the rod, in wind), where its body-lift term K·A_plan/A_ref·sin²α
    pulls the CP forward; with that term added to our geometry the CPs agree within 2 % too, while our
    α = 0 Barrowman CP lies 18 mm (4.6 % of the length) behind the stored one, all of it that term."""
    rocket, c = comparison(DATA / "a-simple-model-rocket.ork")
    length = rocket.length
    assert c["simulation"] == "Simulation 4"          # the default motor configuration, C6-5
    assert abs(c["difference"]["cg"]) < 0.02 * length
    assert abs(c["cp_with_body_lift_difference"]) < 0.02 * length
    assert c["alpha_deg"] > 5
    assert 0 < c["difference"]["cp"] < 0.06 * length   # α = 0 CP behind the α = 7° one, as body lift predicts
    assert abs(c["difference"]["mass"]) < 0.002       # stored to the gram


def test_upper_stage_at_near_zero_alpha_agrees_closely():
    """The sustainer alone, just after separation, flies at α ≈ 0.1°: here the stored CP is OpenRocket's
    Barrowman CP, and ours is within 0.5 % of the length (independent code, same method)."""
    rocket, c = comparison(DATA / "two-stage-high-power-rocket.ork", stage=1)
    assert c["alpha_deg"] < 1
    assert abs(c["difference"]["cp"]) < 0.005 * rocket.length
    assert abs(c["difference"]["cg"]) < 0.005 * rocket.length
    assert abs(c["difference"]["margin_cal"]) < 0.05


def test_full_two_stage_stack_cg():
    rocket, c = comparison(DATA / "two-stage-high-power-rocket.ork")
    assert abs(c["difference"]["cg"]) < 0.005 * rocket.length
    assert abs(c["cp_with_body_lift_difference"]) < 0.01 * rocket.length


def test_file_without_simulation_data_says_so(tmp_path):
    """simplerocket-v1.2.ork keeps an outdated run's summary (apogee 47.272 m) and no time series: it was said to
    store "no simulation data"; a file with no <simulations> at all is."""
    import gzip
    import re
    result = compare_with_openrocket(analyze(load(DATA / "simplerocket-v1.2.ork")))
    line = result.extras["openrocket_lines"][0]   # (its summary then set beside our flight: test_ork_compare_flight)
    assert "'Simulation 1' for this motor configuration (outdated) keeps its summary only, no flight data" in line
    assert result.extras["openrocket"]["summary_only"] is True
    text = gzip.open(DATA / "simplerocket-v1.2.ork").read().decode("utf-8")
    bare = tmp_path / "bare.ork"
    bare.write_text(re.sub(r"<simulations>.*</simulations>", "", text, flags=re.S), encoding="utf-8")
    result = compare_with_openrocket(analyze(load(bare)))
    assert any("stores no simulation data" in line for line in result.extras["openrocket_lines"])


def test_cli_compare_prints_both_and_json(run_cli):
    code, out, err = run_cli("analyze", DATA / "a-simple-model-rocket.ork", "--compare")
    assert code == 0, err
    assert "OpenRocket comparison" in out and "CG (same time)" in out and "CP at α 7.3° (ours)" in out
    assert "CP Barrowman α 0" in out
    code, out, err = run_cli("analyze", DATA / "two-stage-high-power-rocket.ork", "--stage", "1", "--compare",
                             "--json")
    assert code == 0, err
    data = json.loads(out)
    assert data["openrocket"]["openrocket"]["cp"] == pytest.approx(1.15)
    assert "stage 1 of 2" in data["name"]


def flat(value, prefix=""):
    if isinstance(value, dict):
        return {k2: v2 for k, v in value.items() for k2, v2 in flat(v, f"{prefix}.{k}").items()}
    if isinstance(value, (list, tuple)):
        return {k2: v2 for i, v in enumerate(value) for k2, v2 in flat(v, f"{prefix}[{i}]").items()}
    return {prefix: value}


@pytest.mark.parametrize("path,stage", CONFIGS, ids=lambda v: v.stem if isinstance(v, Path) else str(v))
def test_design_file_round_trip_gives_the_same_analysis(tmp_path, path, stage):
    rocket = load(path, stage=stage) if stage else load(path)
    out = tmp_path / "design.toml"
    design_writer.write(rocket, out)
    again = load(out)
    a, b = flat(analyze(rocket).to_dict()), flat(analyze(again).to_dict())
    # Name, source and notes differ by construction, and so does which of the .ork's motor configurations it
    # was (a design file has one motor, none to choose among); the lateral-area roll angle is a tie between
    # equivalent rolls of a 3-fin set (its centroid, compared, is the same).
    skip = (".name", ".source", ".lateral_area.roll_angle_deg")
    keys = [k for k in a if k not in skip and not k.startswith((".warnings", ".motor_configuration"))]
    assert rocket.motor_configuration is not None and again.motor_configuration is None
    assert set(keys) <= set(b)
    for k in keys:
        if isinstance(a[k], float):
            assert b[k] == pytest.approx(a[k], rel=1e-9, abs=1e-12, nan_ok=True), k
        else:
            assert b[k] == a[k], k
    assert len(again.masses) == len([m for m in rocket.masses if m.mass > 0])


def test_export_writes_nothing_on_failure(tmp_path):
    from windtunnel.errors import InputError
    from dataclasses import replace
    rocket = load(DATA / "a-simple-model-rocket.ork")
    target = tmp_path / "x.toml"
    no_nose = replace(rocket, body=(replace(rocket.body[1], x0=0.0),))
    with pytest.raises(InputError, match="exactly one nose cone, first"):
        design_writer.write(no_nose, target)
    gap = replace(rocket, body=(rocket.body[0], replace(rocket.body[1], x0=0.11)))
    with pytest.raises(InputError, match="without gaps"):
        design_writer.write(gap, target)
    assert not list(tmp_path.iterdir())        # nothing written, not even a temporary file


def test_cli_export_then_analyse_gives_the_same_numbers(tmp_path, run_cli):
    source = DATA / "a-simple-model-rocket.ork"
    target = tmp_path / "simple.toml"
    code, out, err = run_cli("export", source, "-o", target)
    assert code == 0, err
    results = []
    for path in (source, target):
        code, out, err = run_cli("analyze", path, "--json")
        assert code == 0, err
        results.append(json.loads(out))
    for key in ("cp", "cn_alpha", "length", "reference_diameter"):
        assert results[1][key] == pytest.approx(results[0][key], rel=1e-9)
    for state in ("launch", "burnout"):
        for key in ("mass", "cg", "inertia", "margin_cal"):
            assert results[1][state][key] == pytest.approx(results[0][state][key], rel=1e-9)


EXAMPLES = sorted((Path(__file__).parents[1] / "src" / "windtunnel" / "data" / "examples").glob("*.toml"))


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_design_writer_round_trips_design_files_too(tmp_path, path):
    rocket = load(path)
    out = tmp_path / "again.toml"
    design_writer.write(rocket, out)
    assert analyze(load(out)).to_dict()["launch"] == pytest.approx(analyze(rocket).to_dict()["launch"], rel=1e-9)


def test_design_writer_keeps_a_user_motor_file(tmp_path):
    from windtunnel.inputs.motors import bundled_file
    (tmp_path / "src").mkdir()
    (tmp_path / "src" / "mine.eng").write_text(bundled_file("Estes_C6.eng").read_text().replace("C6", "X6"))
    design = tmp_path / "src" / "d.toml"
    design.write_text('[[component]]\nkind = "nose"\nlength = 0.1\ndiameter = 0.025\ndensity = 1000\n'
                      '[[component]]\nkind = "body"\nlength = 0.3\ndiameter = 0.025\nthickness = 0.001\n'
                      'density = 700\n[motor]\nfile = "mine.eng"\n')
    rocket = load(design)
    out = tmp_path / "elsewhere" / "d.toml"
    out.parent.mkdir()
    design_writer.write(rocket, out)
    again = load(out)
    assert again.motor == rocket.motor and again.motor.motor.designation == "X6"


@pytest.mark.parametrize("path,motor", [("openrocket-12.03/a-simple-model-rocket-1.4.ork", "A8"),
                                        ("openrocket-0.9/roll-stabilized-rocket-1.0.ork", "D12")])
def test_an_early_openrocket_file_agrees_with_its_stored_simulation(path, motor):
    """File formats 1.4 (OpenRocket 12.03) and 1.0 (0.9.7): places by <position type=…> alone, motor configurations
    with no stages, the motor mount's ignition inside it, elliptical fins canted 5°. Each one's Simulation 1
    flew the first configuration; at the first point with a CP (α 8.6° and 2.2°) OpenRocket stored CG 244.72
    and 292.99 mm, mass 62.913 and 134.09 g, CP 298.63 and 299.03 mm."""
    rocket = load(DATA / path, config="1")
    c = compare_with_openrocket(analyze(rocket), "1").extras["openrocket"]
    assert c["simulation"] == "Simulation 1" and rocket.motor.motor.designation.startswith(motor)
    assert abs(c["difference"]["cg"]) < 0.002 * rocket.length
    assert abs(c["difference"]["mass"]) < 0.0005
    assert abs(c["cp_with_body_lift_difference"]) < 0.005 * rocket.length


def test_a_stored_simulation_of_another_version_of_the_design_is_asked_about(tmp_path):
    """The simple model rocket's nose given a 30 g mass override after its simulation was stored, still marked up
    to date: --compare showed "mass +16.4 g" with no word that the stored flight is of the design before the edit
    (the ork tester). The reference files themselves agree within 2 % and are not asked about."""
    import xml.etree.ElementTree as ET

    from windtunnel.inputs.ork import container
    root = container.parse(DATA / "a-simple-model-rocket.ork")
    ET.SubElement(next(root.iter("nosecone")), "overridemass").text = "0.03"
    path = tmp_path / "edited.ork"
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")

    def lines(p):
        return compare_with_openrocket(analyze(load(p))).extras["openrocket_lines"]
    said = [line for line in lines(path) if "earlier version of the design" in line]
    assert len(said) == 1 and said[0].startswith("  the stored run differs from this design more than the two "
                                                 "models do (the masses by +2"), said
    for f in FILES:
        assert not [line for line in lines(f) if "earlier version" in line], f


def test_a_stored_simulation_far_off_in_cp_margin_and_apogee_is_asked_about(tmp_path):
    """The simple model rocket's fins moved 200 mm forward after its run was stored: the masses agree, but its CP,
    margin and apogee do not, far past what the two models differ by (the ork tester's: CP −103 mm, −3.57 cal,
    −92 %); the question was asked only of the masses. Now one line names each."""
    import xml.etree.ElementTree as ET

    from windtunnel.inputs.ork import container
    root = container.parse(DATA / "a-simple-model-rocket.ork")
    fins = next(root.iter("trapezoidfinset"))
    offset = fins.find("axialoffset")
    offset.text = str(float(offset.text) - 0.2)
    fins.find("position").text = offset.text
    path = tmp_path / "edited.ork"
    path.write_text(ET.tostring(root, encoding="unicode"), encoding="utf-8")
    said = [line for line in compare_with_openrocket(analyze(load(path))).extras["openrocket_lines"]
            if "earlier version of the design" in line]
    assert len(said) == 1, said
    assert all(f"the {what} by -" in said[0] for what in ("CP at α", "margin at α", "apogee")), said
    assert "masses" not in said[0]
