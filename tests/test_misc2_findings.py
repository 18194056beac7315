"""Round-2 fixes (2026-12-16): a late ejection's fall in fly's max speed, a sheet material weighing a mesh drawn
solid, demo's free flight about an assumed CG, and a maker with a class in `motors`."""
import json
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
LEAD = '\n[[mass]]\nname = "lead"\nmass = 250\nposition = 60\n'


def test_fly_max_speed_and_max_q_are_the_climbs_a_faster_fall_before_ejection_named_apart(run_cli, tmp_path):
    # Alpha + 250 g of lead on a C6-3: it peaks at 3.1 s and the charge fires at 4.9 s, falling at 16.7 m/s; the
    # climb's max is 12.8 m/s (as the dynamic-stability row says). "max speed 16.7 m/s" and "max q at 4.86 s" (its
    # margin that of a rocket falling after apogee) were the fall's
    heavy = tmp_path / "heavy.toml"
    heavy.write_text((EXAMPLES / "alpha.toml").read_text(encoding="utf-8") + LEAD, encoding="utf-8")
    code, out, err = run_cli("fly", str(heavy), "--json")
    assert code == 0, err
    f = json.loads(out)["flight"]
    peak = f["ballistic_apogee"] or f["apogee"]
    climb = f["dynamic_stability"]["at_max_speed"]["airspeed"]
    assert abs(f["ascent_max_speed"] - climb) < 0.05
    assert f["at_max_q"]["time"] <= peak["time"] and f["at_max_mach"]["time"] <= peak["time"]
    fall = f["fall_before_ejection"]
    assert fall is not None and fall["time"] > peak["time"] and fall["speed"] > f["ascent_max_speed"] + 1
    assert f["max_speed"] == fall["speed"]   # (``max_speed`` keeps its meaning: the highest up to the ejection)
    code, out, err = run_cli("fly", str(heavy))
    line = next(s for s in out.splitlines() if s.strip().startswith("max speed"))
    assert f"{f['ascent_max_speed']:.1f} m/s" in line
    assert any(s.strip().startswith("fall to ejection") and f"{fall['speed']:.1f} m/s" in s
               for s in out.splitlines())
    # a plain Alpha ejects near its apogee: no fall named, the climb's max the max
    code, out, err = run_cli("fly", str(EXAMPLES / "alpha.toml"), "--json")
    f = json.loads(out)["flight"]
    assert f["fall_before_ejection"] is None and f["ascent_max_speed"] == f["max_speed"]


def test_a_fall_to_the_ground_with_nothing_deployed_is_not_called_the_fall_to_ejection(run_cli, tmp_path):
    # Alpha + 250 g of lead on a C6-7: the charge would fire at 8.9 s, after it has landed. fly said "fall to
    # ejection … what the deployment meets" beside "impact speed … (nothing deployed)": no deployment meets it
    heavy = tmp_path / "heavy.toml"
    heavy.write_text((EXAMPLES / "alpha.toml").read_text(encoding="utf-8") + LEAD, encoding="utf-8")
    code, out, err = run_cli("fly", str(heavy), "--motor", "C6-7", "--json")
    assert code == 0, err
    f = json.loads(out)["flight"]
    assert f["ejection"] is None and f["fall_before_ejection"] is not None
    code, out, err = run_cli("fly", str(heavy), "--motor", "C6-7")
    rows = [s.strip() for s in out.splitlines()]
    assert not any(s.startswith("fall to ejection") or "what the deployment meets" in s for s in rows)
    assert any(s.startswith("impact speed") and f"{f['landing']['speed']:.1f} m/s (nothing deployed)" in s
               for s in rows)


def test_a_sheet_material_on_a_mesh_drawn_solid_says_it_weighs_a_solid_block(run_cli, tmp_path):
    # meshes/alpha.stl is drawn solid: --material cardboard weighed it as a solid card block (81.5 g) unsaid, what
    # no card rocket is; its 1 mm walls weigh what --wall "1 mm" --infill 0 gives. Drawn as a 1 mm tube with a
    # solid cone and 3 mm fins, it is weighed as drawn, unquestioned; PLA (printed or moulded solid) is no sheet
    from test_cadfacet_findings import _rocket

    def said(*args):
        code, out, err = run_cli("analyze", *args)
        assert code == 0, err
        return out
    out = said(Path("meshes/alpha.stl").resolve(), "--material", "cardboard")
    solid = next(s for s in out.splitlines() if s.strip().startswith("mesh (solid cardboard)")).split()[3]
    walls = said(Path("meshes/alpha.stl").resolve(), "--material", "cardboard", "--wall", "1 mm", "--infill", "0")
    wall = next(s for s in walls.splitlines() if s.strip().startswith("mesh print")).split()[-4]
    line = next(s for s in out.splitlines() if "sheet or tube stock" in s)
    assert f"({solid} g)" in line and f"would weigh {float(wall):.3g} g" in line and '--wall "1 mm"' in line, line
    assert "sheet or tube stock" not in said(Path("meshes/alpha.stl").resolve(), "--material", "PLA")
    hollow = _rocket(tmp_path / "hollow.stl", 18.0, 128)
    assert "sheet or tube stock" not in said(hollow, "--material", "cardboard")


def test_demo_free_flight_about_an_assumed_cg_says_so_in_its_caption(run_cli, tmp_path):
    # meshes/alpha.stl bare: its CG "not known" on demo's first line, the 160.7 mm of it as solid PLA drawn and
    # swung about in panel (d) "pivot at the CG: free flight … swinging back to 0°", only the legend saying "assumed"
    def tunnel_d(design):
        code, out, err = run_cli("demo", design, "--free-flight", "-o", tmp_path / "d.gif", "--duration", "0.1",
                                 "--fps", "10", "--dpi", "30")
        assert code == 0, err
        return next(s for s in out.splitlines() if s.strip().startswith("(d)"))
    line = tunnel_d(Path("meshes/alpha.stl").resolve())
    assert "assumed CG" in line and "only if the real CG is there" in line, line
    line = tunnel_d(EXAMPLES / "alpha.toml")   # a design's CG is its parts': no word of an assumption
    assert "(d) pivot at the CG: free flight" in line and "assumed" not in line, line


@pytest.mark.parametrize("query", ["Estes E", "estes e", "Estes 1/2A", "AeroTech G"])
def test_motors_takes_a_maker_and_a_class(run_cli, query):
    # "motors Estes E" was refused ("no motor 'Estes E' in the bundled library") while "motors estes" and
    # "motors E" both list: it lists the maker's motors of that class, those both lists have
    def listed(*words):
        code, out, err = run_cli("motors", *words, "--json")
        assert code == 0, err
        return {(m["manufacturer"], m["designation"]) for m in json.loads(out)["motors"]}
    maker, klass = query.rsplit(" ", 1)
    both = listed(maker) & listed(klass)
    assert both and listed(*query.split()) == both
    assert listed("AeroTech", "H128") == {m for m in listed("AeroTech") if m[1].startswith("H128")}   # (a prefix)
