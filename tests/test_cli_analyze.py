"""windtunnel analyze end to end: the default example, JSON keys, --cg and the verdicts."""
import json

import pytest

from conftest import EXAMPLES

REQUIRED = ["name", "length", "reference_diameter", "mach", "cn_alpha", "cp", "lateral_area", "launch", "burnout",
            "memo_rule_ok", "verdict", "components", "warnings"]


def analyze_json(run_cli, *args):
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    return json.loads(out)


def test_default_is_the_bundled_alpha_and_says_so(run_cli):
    code, out, err = run_cli("analyze")
    assert code == 0
    assert "bundled example alpha.toml" in err
    assert "Alpha-like" in out and "verdict:" in out


def test_json_has_the_documented_keys(run_cli):
    data = analyze_json(run_cli, EXAMPLES / "alpha.toml")
    for key in REQUIRED:
        assert key in data
    assert set(data["lateral_area"]) >= {"centroid", "area", "roll_angle_deg"}
    assert set(data["launch"]) >= {"mass", "cg", "margin_cal", "margin_percent"}
    for comp in data["components"]:
        assert set(comp) >= {"name", "kind", "mass", "cg", "cn_alpha", "cp"}
    # consistency of the reported numbers with each other
    d = data["reference_diameter"]
    assert data["launch"]["margin_cal"] == pytest.approx((data["cp"] - data["launch"]["cg"]) / d)
    assert sum(c["mass"] for c in data["components"]) == pytest.approx(data["launch"]["mass"])
    assert sum(c["cn_alpha"] for c in data["components"]) == pytest.approx(data["cn_alpha"])


def test_measured_cg_replaces_the_computed_one(run_cli):
    base = analyze_json(run_cli, EXAMPLES / "alpha.toml")
    given = analyze_json(run_cli, EXAMPLES / "alpha.toml", "--cg", "200 mm")
    assert given["launch"]["cg"] == pytest.approx(0.200)
    # the parts' moment corrected by M Δ at launch, carried by the mass left at burnout (the motor burns where it
    # sits): not the launch shift Δ alone, which put a C6 Alpha's burnout CG 6.8 mm too far forward at --cg 205 mm
    moment = base["launch"]["mass"] * (0.200 - base["launch"]["cg"])
    assert given["burnout"]["cg"] == pytest.approx(base["burnout"]["cg"] + moment / base["burnout"]["mass"])
    assert given["burnout"]["cg"] - 0.200 != pytest.approx(base["burnout"]["cg"] - base["launch"]["cg"])
    bare = analyze_json(run_cli, EXAMPLES / "alpha.toml", "--cg", "200")   # the design's own unit (mm)
    assert bare["launch"]["cg"] == pytest.approx(0.200)


@pytest.mark.parametrize("example, verdict", [("alpha.toml", "stable"), ("four_fin_cone.toml", "stable"),
                                              ("big_vonkarman.toml", "stable"), ("freeform.toml", "stable"),
                                              ("unstable.toml", "unstable")])
def test_bundled_examples(run_cli, example, verdict):
    data = analyze_json(run_cli, EXAMPLES / example)
    assert data["verdict"] == verdict
    assert 0 < data["launch"]["cg"] < data["length"]
    assert data["burnout"]["mass"] < data["launch"]["mass"]


def test_thresholds_are_options(run_cli):
    data = analyze_json(run_cli, EXAMPLES / "alpha.toml", "--min-margin", "2")
    assert data["verdict"] == "marginal"


def test_human_output_uses_the_design_units(run_cli):
    code, out, _ = run_cli("analyze", EXAMPLES / "big_vonkarman.toml")
    assert code == 0 and " cm" in out and " mm" not in out


def test_python_api():
    import windtunnel
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    result = windtunnel.analyze(rocket, mach=0.3)
    assert result.verdict == "stable"
    assert result.to_dict()["name"] == "Alpha-like"


def test_the_lateral_area_is_said_in_whole_units_not_in_e_notation(run_cli):
    """OpenRocket's simple model rocket's lateral area read "area 1.125e+04 mm²" (a :.4g past 9999); it is now
    written as the report writes it, to the whole mm² with thousands grouped, the same area as --json's."""
    ork = EXAMPLES.parent / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"
    code, out, err = run_cli("analyze", str(ork))
    area = analyze_json(run_cli, str(ork))["lateral_area"]["area"] * 1e6   # m² to mm²
    assert code == 0, err
    assert area > 1e4 and f"area {area:,.0f} mm²" in out, out
    assert "e+0" not in out
