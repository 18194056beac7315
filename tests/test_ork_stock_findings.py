"""Findings of the .ork tester (fixer "ork"): a material named as one of OpenRocket's stock materials but read at a
density far from the stock one (a body tube's Cardboard at 6.8 kg/m³, 0.2 g for 15.4 g) was read without a word."""
import json

from test_ork_findings import _ork

from windtunnel.inputs.ork.stock_materials import far_off

TUBE = '<material type="bulk" density="680.0" group="PaperProducts">Cardboard</material>'


def _analyze(run_cli, path) -> dict:
    return json.loads(run_cli("analyze", path, "--json")[1])


def _first(old: str, new: str):
    return lambda text: text.replace(old, new, 1)   # (the body tube's is the file's first Cardboard)


def test_a_stock_material_far_off_its_density_moving_much_mass_is_incomplete(tmp_path, run_cli):
    """6.8 kg/m³ for the tube's Cardboard (680): 0.2 g for 15.4 g, 21 % of the lift-off mass; it was STABLE, GO."""
    out = _analyze(run_cli, _ork(tmp_path, "d.ork", _first(TUBE, TUBE.replace("680.0", "6.8"))))
    assert out["verdict"] == "incomplete"
    assert "Body tube: its bulk material 'Cardboard' is 6.8 kg/m³ in the file, 1/100 of OpenRocket's stock 680 " \
           "kg/m³ (as if a decimal point moved two places)" in out["reason"]
    assert "56.0 g at lift-off, at the stock densities 71.3 g (21 % of its mass moved)" in out["reason"]
    assert out["reason"].endswith("set the density in OpenRocket.")   # (--cg would not make its mass known)


def test_a_lb_per_cubic_foot_value_and_a_surface_material_in_grams_are_named_as_such(tmp_path, run_cli):
    """Cardboard as 42 (680 kg/m³ in lb/ft³) and the parachute's Ripstop nylon as 67 (its 0.067 kg/m² in g/m²)."""
    out = _analyze(run_cli, _ork(tmp_path, "lb.ork", _first(TUBE, TUBE.replace("680.0", "42.0"))))
    assert "'Cardboard' is 42 kg/m³ in the file, 1/16.2 of OpenRocket's stock 680 kg/m³ (as if lb/ft³ written as " \
           "kg/m³)" in out["reason"]
    chute = '<material type="surface" density="0.067" group="Fabrics">Ripstop nylon</material>'
    out = _analyze(run_cli, _ork(tmp_path, "g.ork", _first(chute, chute.replace("0.067", "67.0"))))
    assert out["verdict"] == "incomplete"
    assert "Parachute: its surface material 'Ripstop nylon' is 67 kg/m² in the file, 1,000× OpenRocket's stock " \
           "0.067 kg/m² (as if g/m² written as kg/m²)" in out["reason"]


def test_a_small_part_far_off_is_a_warning_and_the_margin_stands(tmp_path, run_cli):
    """The launch lug's Cardboard at 68 kg/m³ moves 0.4 g of 56 g: said, read as given, still assessed."""
    lug = '<name>Launch lug</name>'

    def edit(text):
        at = text.index(lug)
        tail = text[at:].replace(TUBE, TUBE.replace("680.0", "68.0"), 1)
        return text[:at] + tail
    out = _analyze(run_cli, _ork(tmp_path, "lug.ork", edit))
    assert out["verdict"] == "stable"
    said = [w for w in out["warnings"] if w.startswith("Launch lug: its bulk material 'Cardboard' is 68 kg/m³")]
    assert said and said[0].endswith("; used as given") and "(as if a decimal point moved one place)" in said[0]


def test_only_stock_names_far_off_are_caught():
    assert far_off("Birch", "bulk", 680.8) is None                    # OpenRocket's own preset Birch
    assert far_off("[material:Kraft phenolic]", "bulk", 958.7) is None
    assert far_off("Paper, kraft glassine, LOC tube avg", "bulk", 8.5) is None   # not a stock name
    assert far_off("kevlar thread 138  (0.4 mm, 1/64 in)", "line", 0.148) == \
        ("Kevlar thread 138 (0.4 mm, 1/64 in)", 0.00014808, "g/m written as kg/m")
