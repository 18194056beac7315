"""What the terminal, the JSON and the report say when something is missing: a motor named but not found, a model
that is not of a whole rocket, an airframe of no mass, a number typed with a comma, a size no model rocket has,
a main that opens after a free fall. Each test failed on the code before it."""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pytest

import windtunnel
from conftest import ROOT

sys.path.insert(0, str(Path(__file__).parent))
from test_dual_deploy import DROGUE, DUAL, MAIN  # noqa: E402
from test_ork_components import MOUNT, NOSE, nose, ork_xml, tube  # noqa: E402
from test_user_trips import _two_rockets  # noqa: E402

REALMESH = Path("/work/shared/reference/realmesh")
needs_realmesh = pytest.mark.skipif(not REALMESH.is_dir(), reason="the reference meshes are not here")

FINS = ("<trapezoidfinset><name>Fins</name><fincount>3</fincount><rootchord>0.05</rootchord><tipchord>0.03"
        "</tipchord><height>0.04</height><sweeplength>0.02</sweeplength><thickness>0.002</thickness>"
        "<axialoffset method='bottom'>0</axialoffset><material type='bulk' density='700'>B</material>"
        "</trapezoidfinset>")


def mount(designation: str) -> str:
    return ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset>"
            "<material type='bulk' density='700'>P</material><length>0.07</length><outerradius>0.0095"
            "</outerradius><thickness>0.0005</thickness>" + MOUNT.format(overhang=0, designation=designation, delay="3")
            + "</innertube>")


@pytest.fixture
def ork(tmp_path):
    """A nose, a body with fins and a motor mount holding ``designation``; ``massless``: every density 0."""
    def write(designation: str = "C6", massless: bool = False) -> Path:
        text = ork_xml(nose() + tube(children=mount(designation) + FINS))
        if massless:
            text = text.replace('density="1000.0"', 'density="0"').replace('density="500.0"', 'density="0"') \
                .replace("density='700'", "density='0'")
        path = tmp_path / f"{designation}{'-massless' if massless else ''}.ork"
        path.write_text(text, encoding="utf-8")
        return path
    return write


def analysis_json(run_cli, *args) -> dict:
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    return json.loads(out)


# --- 1. a motor the .ork names that no library has ----------------------------------------------------------

def test_a_motor_named_but_not_found_is_not_called_no_motor(run_cli, ork):
    path = ork("Z999")
    code, text, err = run_cli("analyze", path)
    assert code == 0, err
    assert "no motor in the design" not in text.lower()        # it said so, for a design that names one
    doc = analysis_json(run_cli, path)
    motor = next(c for c in doc["checks"] if c["name"] == "motor")
    assert motor["value_text"] == "not flown" and "Estes Z999-3 in 'MMT' named but not found" in motor["message"]
    assert not any("no motor in the design" in w for w in doc["warnings"])
    assert doc["ready"] == "incomplete"
    code, _, err = run_cli("fly", path)
    assert code == 2 and "Z999-3 in 'MMT' named but not found" in err and len(err.strip().splitlines()) == 1


# --- 2. an incomplete model: no CP, CG or margin that reads as the rocket's -------------------------------

def test_a_motor_not_found_keeps_its_cp_but_not_its_cg(run_cli, ork):
    """Only the mass is missing: the CP of the whole aerodynamics stands, the CG and mass do not (the motor's
    mass sits aft), and no margin."""
    path = ork("Z999")
    rocket = windtunnel.load(path)
    cp = windtunnel.analyze(rocket).aero.cp
    doc = analysis_json(run_cli, path)
    assert doc["cp"] == pytest.approx(cp)
    assert doc["launch"]["cg"] is None and doc["launch"]["mass"] is None and doc["launch"]["margin_cal"] is None
    assert {"launch.cg", "launch.mass", "launch.margin_cal", "burnout.cg"} <= set(doc["not_assessed"])
    assert "cp" not in doc["not_assessed"]
    assert [c["mass"] for c in doc["components"] if c["name"] == "Nose"][0] > 0    # each part's own stays


@needs_realmesh
def test_a_nose_cone_alone_gives_no_cp_of_a_rocket(run_cli):
    path = REALMESH / "olx_nose.stl"
    a = windtunnel.analyze(windtunnel.load(path))
    doc = analysis_json(run_cli, path)
    assert doc["verdict"] == "incomplete"
    for key in ("cp", "cn_alpha", "cp_high_alpha", "memo_rule_ok"):
        assert doc[key] is None and key in doc["not_assessed"], key
    assert doc["lateral_area"]["centroid"] is None and "lateral_area.centroid" in doc["not_assessed"]
    assert doc["launch"]["cg"] is None and "launch.cg" in doc["not_assessed"]   # the piece's is no rocket's CG
    own = next(c for c in doc["components"] if c["kind"] == "mass")              # the piece's own stays there
    assert own["cg"] == pytest.approx(a.launch.cg) and own["mass"] == pytest.approx(a.launch.mass)
    assert next(c for c in doc["components"] if c["kind"] == "nose")["cp"] is not None
    _, text, _ = run_cli("analyze", path, "--mach-sweep")
    assert f"{a.aero.cp * 1000:.1f} mm" not in text              # the whole's Barrowman CP, printed nowhere
    assert f"{a.lateral.centroid * 1000:.1f} mm" not in text
    assert "CP, centre of lateral area: not assessed" in text
    assert analysis_json(run_cli, path, "--mach-sweep")["mach_sweep"] is None


# --- 3. an airframe of no mass: no CG at the nose tip, no flight of its motor alone -----------------------

def test_a_massless_airframe_draws_no_cg_and_flies_nothing(run_cli, ork):
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present import report
    from windtunnel.present.report_summary import stations

    path = ork("C6", massless=True)
    rocket = windtunnel.load(path)
    assert rocket.incomplete and rocket.mass_only
    a = analyze_command.run(rocket, design=path)
    assert "cg" not in [s.kind for s in stations(a)]           # it drew "CG 0.0 mm" (or the motor's own CG)
    assert not any(c.name in ("rail_exit_speed", "thrust_to_weight", "descent_rate") for c in a.checks)
    assert "rail_exit" not in a.extras                         # a flight of the 23 g motor alone, as the rocket's
    figures = report.build(a)
    page_one = " ".join(t.get_text() for t in figures[0].texts)
    assert "not predicted" in page_one and "predicted 0.0 mm" not in page_one
    doc = analysis_json(run_cli, path)
    assert doc["launch"]["cg"] is None and doc["ready"] == "incomplete"
    code, _, err = run_cli("fly", path)
    assert code == 2 and "mass: not known" in err
    code, out, _ = run_cli("pivot", path, "--json")
    assert code == 0 and json.loads(out)["launch"]["cg"] is None


# --- 4. one motor-fit row however many findings ------------------------------------------------------------

def test_two_motor_fit_findings_make_one_row(run_cli, write_design):
    """A 70 mm C6 in a 50 mm aft tube, loose in its 38 mm bore: the report showed two "Motor fit" rows (the
    real mesh dom_rocket_seated.stl with --motor C6-5 did)."""
    path = write_design("""
        name = "short tail"
        units = { length = "mm", mass = "g" }
        [[component]]
        kind = "nose"
        length = 100
        diameter = 40
        material = "polystyrene"
        thickness = 2
        [[component]]
        kind = "body"
        length = 200
        diameter = 40
        material = "cardboard"
        thickness = 1
        [[component]]
        kind = "body"
        length = 50
        diameter = 40
        material = "cardboard"
        thickness = 1
        [[fins]]
        count = 3
        root_chord = 50
        tip_chord = 30
        span = 40
        sweep = 20
        thickness = 2
        material = "plywood"
        [motor]
        designation = "C6-5"
        """)
    fits = [c for c in analysis_json(run_cli, path)["checks"] if c["name"] == "motor_fit"]
    assert len(fits) == 1
    assert "reaches 20 mm forward of" in fits[0]["message"] and "sits loose" in fits[0]["message"]


# --- 5. a number typed with a comma -------------------------------------------------------------------------

@pytest.mark.parametrize("typed, words", [
    # either: one sentence saying which number is which reading, never guessed (it asked "is the comma a thousands
    # separator or a decimal comma? write 1000 or 1.000 (a decimal point, no thousands separator)": two sentences,
    # and neither number was tied to its reading)
    ("1,000 mm", ("write 1000 if the comma groups thousands, or 1.000 if it is a decimal comma",)),
    ("1,000.5 mm", ("1000.5", "no thousands separator")),
    ("12,345,678 mm", ("12345678",)),
    ("1.000,5 mm", ("1000.5",)),
    ("1,5 mm", ("'1.5 mm'",)),
])
def test_a_comma_in_a_length_is_refused_with_what_to_write(typed, words):
    from windtunnel import units
    with pytest.raises(units.UnitError) as caught:
        units.parse(typed, "length", "mm")
    for w in words:
        assert w in str(caught.value), str(caught.value)


def test_a_thousands_comma_in_a_design_file_is_asked_about(run_cli, write_design):
    path = write_design('name = "x"\nunits = { length = "mm", mass = "g" }\n[[component]]\nkind = "nose"\n'
                        'length = 1,000\ndiameter = 40\n')
    code, _, err = run_cli("analyze", path)
    assert code == 2 and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert "write 1000 if the comma groups thousands, or 1.000 if it is a decimal comma" in err   # it offered
    # "length = 1.000" alone (1 mm); then "write 1000 or 1.000", which number for which reading left unsaid


@pytest.mark.parametrize("written, wanted", [(",5", "length = 0.5"), ("-,5", "length = -0.5")])
def test_a_decimal_comma_with_no_leading_digit_is_offered_as_toml_takes_it(run_cli, write_design, written, wanted):
    """It suggested 'length = .5', which TOML refuses in turn (a float needs a digit before its point)."""
    import tomllib
    path = write_design('name = "x"\nunits = { length = "mm", mass = "g" }\n[[component]]\nkind = "nose"\n'
                        f'length = {written}\ndiameter = 40\n')
    code, _, err = run_cli("analyze", path)
    assert code == 2 and err.rstrip().endswith(wanted), err
    assert tomllib.loads(wanted)["length"] == pytest.approx(float(written.replace(",", ".")))


@pytest.mark.parametrize("written, wanted, not_said", [
    ("1,000.5", "write 1000.5 (no thousands separator)", "1.000"),        # it asked "1000 or 1.000": its .5 lost
    ("12,345,678", "write 12345678 (no thousands separator)", "in quotes"),   # quoted, it is refused again
])
def test_a_sure_thousands_comma_in_a_design_file_is_named_whole(run_cli, write_design, written, wanted, not_said):
    path = write_design('name = "x"\nunits = { length = "mm", mass = "g" }\n[[component]]\nkind = "nose"\n'
                        f'length = {written}\ndiameter = 40\n')
    code, _, err = run_cli("analyze", path)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert wanted in err and not_said not in err, err


# --- 6. a size no model rocket has -------------------------------------------------------------------------

def test_units_that_make_a_300_m_rocket_are_refused(run_cli):
    mesh = ROOT / "meshes" / "alpha.stl"                        # the tool's own export of examples/alpha.toml
    length = windtunnel.load(mesh).length                      # read in mm, as it was written
    for command in ("analyze", "report", "pivot"):
        code, out, err = run_cli(command, mesh, "--units", "m")
        assert code == 2 and "Traceback" not in err and len(err.strip().splitlines()) == 1, (command, err)
        assert f"--units: the rocket is {length * 1000:.4g} m long" in err and "did you mean --units mm" in err


def test_an_ork_of_no_model_rockets_size_is_refused_without_a_units_table(run_cli, tmp_path):
    """A 30 mm .ork: OpenRocket stores SI, so no reading in inches is offered, nor a design file's units table
    (an .ork has none; it said 'did you mean units = { length = "in" }')."""
    small = NOSE.format(shape="ogive", param=1.0, extra="").replace("<length>0.1</length>", "<length>0.01</length>")
    path = tmp_path / "small.ork"
    path.write_text(ork_xml(small.replace("0.02</aftradius>", "0.004</aftradius>") + tube(length=0.02,
                                                                                          radius="0.004")))
    code, _, err = run_cli("analyze", path)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "the rocket is 30 mm long, outside the 0.05–20 m" in err and "units =" not in err, err


# --- 7. a main opening after a free fall -----------------------------------------------------------------

def _main_opening(run_cli, write_design, motor: str, recovery: str) -> dict:
    path = write_design(DUAL.format(recovery=recovery).replace("F15", motor), f"{motor}.toml")
    return next(c for c in analysis_json(run_cli, path)["checks"] if c["name"] == "main_opening")


def test_a_high_power_main_opening_fast_after_a_free_fall_is_no_go(run_cli, write_design):
    # (plugged motors: a motor's own charge would push the main out where it fires, and nothing would fall free)
    from windtunnel.flight.trajectory import Launch, fly
    main = MAIN.format(altitude="100 m")
    high = _main_opening(run_cli, write_design, "H123W-P", main)          # an H: high power (NFPA 1127)
    path = write_design(DUAL.format(recovery=main).replace("F15", "H123W-P"), "h.toml")
    speed = fly(windtunnel.load(path), Launch(rail_length=1.0), method="memo", dt=0.02).main_deployment.speed
    assert speed > 30 and high["value"] == pytest.approx(speed, rel=0.02)
    assert high["status"] == "fail" and high["limit"] == 25 and "above 30 m/s" in high["message"]   # it was a warning
    assert _main_opening(run_cli, write_design, "H123W-P", DROGUE + main)["status"] == "pass"
    mid = _main_opening(run_cli, write_design, "G80NBT-P", main)   # mid power (79.7 N average): over 50 m/s, four
    assert mid["value"] > 50 and mid["status"] == "fail" and "four times the load" in mid["message"]   # times 25's
    assert math.isfinite(mid["value"])
    fast = _main_opening(run_cli, write_design, "G142-P", main)  # a G averaging 94 N: high power (NFPA 1127)
    assert fast["value"] > 30 and fast["status"] == "fail"


def test_a_drogueless_main_set_above_the_apogee_is_not_said_to_fall_free(run_cli, write_design):
    """No drogue, the main set for 3,000 m on a flight to about 1,300 m: the altimeter fires it at once at apogee
    (main_opening says so), so the first event's check may not say that nothing opens there (it did). (A plugged
    motor: a charge of its own would push the main out where it fires.)"""
    path = write_design(DUAL.format(recovery=MAIN.format(altitude="3000 m")).replace("F15", "H123W-P"))
    checks = {c["name"]: c for c in analysis_json(run_cli, path)["checks"]}
    first, main = checks["deployment_speed"], checks["main_opening"]
    assert "opens there at once" in main["message"]
    assert "nothing opens" not in first["message"] and "falls free" not in first["message"], first
    assert first["status"] == "pass" and first["value"] == pytest.approx(main["value"])   # the one opening


def _massless_simple(tmp_path) -> tuple[Path, Path]:
    """(the reference a-simple-model-rocket.ork, a copy with every part's mass set to 0)."""
    import re

    from windtunnel.inputs.ork import container
    source = ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"
    text = container.read_xml_bytes(source).decode("utf-8")
    text = re.sub(r'density="[^"]*"', 'density="0"', text)
    text = re.sub(r"<(overridemass|mass)>[^<]*</\1>", r"<\1>0</\1>", text)
    path = tmp_path / "massless.ork"
    path.write_text(text, encoding="utf-8")
    return source, path


def test_an_incomplete_ork_compared_gives_no_margin_of_ours_beside_openrockets(run_cli, tmp_path):
    """The reference a-simple-model-rocket.ork with every part's mass set to 0 (an airframe of no mass) and
    --compare: our margins beside OpenRocket's (−2.1 cal, of the motor alone) were numbers in --json, though none
    is the rocket's; OpenRocket's own stored numbers stay, as the file holds them."""
    source, path = _massless_simple(tmp_path)
    doc = analysis_json(run_cli, path, "--compare")
    assert doc["verdict"] == "incomplete"
    ours = doc["openrocket"]["ours"]
    for key in ("margin_cal", "margin_with_body_lift_cal", "margin_at_alpha_cal", "cg", "mass"):
        assert ours[key] is None and f"openrocket.ours.{key}" in doc["not_assessed"], key
    assert doc["openrocket"]["difference"]["margin_cal"] is None
    theirs = analysis_json(run_cli, source, "--compare")["openrocket"]["openrocket"]   # the file as it came
    assert theirs["margin_cal"] > 1 and doc["openrocket"]["openrocket"] == theirs


def test_a_motor_that_names_no_designation_keeps_the_cp_but_not_the_cg(run_cli, tmp_path):
    """Its motor's mass alone is missing (a whole rocket, as a motor not found): the CP of the whole stands, the
    launch CG (of the rocket without its motor) is not the rocket's. It said "not of a whole rocket", CP null."""
    from test_ork_third_party import sparse_xml, write
    mount = ("<innertube><name>Mount</name><length>0.07</length><motormount><motor configid='c1'>Estes:D12"
             "</motor></motormount></innertube>")
    path = write(tmp_path, sparse_xml(mount))
    rocket = windtunnel.load(path)
    doc = analysis_json(run_cli, path)
    assert doc["verdict"] == "incomplete" and rocket.cp_assessed
    assert doc["cp"] == pytest.approx(windtunnel.analyze(rocket).aero.cp) and "cp" not in doc["not_assessed"]
    assert doc["launch"]["cg"] is None and "launch.cg" in doc["not_assessed"]
    # the checks and warnings name that motor, never "no motor in the design" (they did)
    motor = next(c for c in doc["checks"] if c["name"] == "motor")
    assert "a motor in 'mount' that names no designation" in motor["message"].lower(), motor
    assert not any("no motor in the design" in w.lower() for w in doc["warnings"] + [motor["message"]])


# --- a study's table says no more than analyze --json ------------------------------------------------------------

def test_a_batch_row_leaves_empty_what_analyze_json_nulls(run_cli, tmp_path):
    """A bare mesh (its build assumed, so its CG is no answer) and a nose cone alone (no CP of a rocket): the
    batch's columns for them are empty where analyze --json has null (the table gave the solid-PLA CG, the nose's
    CP and centre of lateral area as the rocket's); a complete design keeps every number."""
    import csv
    nose_only = tmp_path / "nose.toml"
    nose_only.write_text('units = { length = "mm" }\n[[component]]\nkind = "nose"\nshape = "ogive"\nlength = 70\n'
                         'diameter = 24\nthickness = 1.5\ndensity = 1050\n', encoding="utf-8")
    for design, stl in ((ROOT / "examples" / "alpha.toml", "alpha.stl"), (nose_only, "nose.stl")):
        code, _, err = run_cli("export", design, "-o", tmp_path / stl)
        assert code == 0, err
    files = [tmp_path / "alpha.stl", tmp_path / "nose.stl", ROOT / "examples" / "alpha.toml"]
    code, _, err = run_cli("batch", *files, "-o", tmp_path / "t.csv", "--workers", "1")
    assert code == 0, err
    rows = {Path(r["file"]).name: r for r in csv.DictReader((tmp_path / "t.csv").open(encoding="utf-8"))}
    for name in ("alpha.stl", "nose.stl"):
        doc = analysis_json(run_cli, tmp_path / name)
        assert doc["verdict"] == "incomplete"
        for column, path in (("launch_cg", "launch.cg"), ("cp", "cp"), ("lateral_area_centroid",
                                                                        "lateral_area.centroid")):
            assert (rows[name][column] == "") == (path in doc["not_assessed"]), (name, column)
    assert "launch.cg" in analysis_json(run_cli, tmp_path / "alpha.stl")["not_assessed"]    # was kept
    assert rows["alpha.stl"]["launch_cg"] == "" and rows["alpha.stl"]["cp"] != ""
    assert rows["nose.stl"]["cp"] == "" and rows["nose.stl"]["lateral_area_centroid"] == ""
    assert all(rows["alpha.toml"][c] != "" for c in ("launch_cg", "cp", "lateral_area_centroid", "launch_margin_cal"))


def test_a_main_set_above_the_apogee_keeps_its_advice_when_it_opens_too_fast(run_cli, write_design):
    """A drogue fired by an H123W-6's charge 4 s before apogee (44 m/s) and a main set for 3,000 m. The main's
    no-go lost "set its altitude below the apogee", and both advised "a drogue" to a rocket that has one. (Corrected:
    the main was flown opening with the climbing drogue, at its 44 m/s, a no-go; its altimeter fires it only as the
    rocket turns down, at the apogee it reaches under the drogue, OpenRocket's altitude event: it opens at almost
    nothing there, and only its height is warned of.)"""
    early = DROGUE.replace('"apogee"', '"ejection"')
    path = write_design(DUAL.format(recovery=early + MAIN.format(altitude="3000 m")).replace("F15", "H123W-6"))
    checks = {c["name"]: c for c in analysis_json(run_cli, path)["checks"]}
    first, main = checks["deployment_speed"], checks["main_opening"]
    assert first["status"] == "fail" and first["value"] > 30
    assert main["status"] == "warn" and main["value"] < 5
    assert "set its altitude below the apogee" in main["message"] and "opens there at once" in main["message"]
    for c in (first, main):
        assert "a drogue" not in c["message"] and "larger drogue" not in c["message"], c["message"]
    assert "a deployment nearer apogee" in first["message"]
    path = write_design(DUAL.format(recovery=MAIN.format(altitude="100 m")).replace("F15", "H123W-P"), "n.toml")
    free = next(c for c in analysis_json(run_cli, path)["checks"] if c["name"] == "main_opening")
    assert free["status"] == "fail" and "(a drogue)" in free["message"]   # at apogee already: the drogue alone


def _stack(stages: int, cluster: str) -> str:
    """An .ork of ``stages`` stages, each a body whose mount holds a G80-7 ``cluster`` (OpenRocket's "single",
    "double", "3-ring", …)."""
    inner = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset><material type='bulk' "
             "density='700'>P</material><length>0.1</length><outerradius>0.0145</outerradius><thickness>0.0005"
             f"</thickness><clusterconfiguration>{cluster}</clusterconfiguration><motormount><overhang>0</overhang>"
             "<motor configid='c1'><manufacturer>AeroTech</manufacturer><designation>G80</designation><delay>7"
             "</delay></motor></motormount></innertube>")
    parts = [nose() + tube(children=inner, radius="0.04")] + [tube(children=inner, radius="0.04")] * (stages - 1)
    return ork_xml("", stages="".join(f"<stage><name>Stage {k}</name><subcomponents>{p}</subcomponents></stage>"
                                      for k, p in enumerate(parts)))


@pytest.mark.parametrize("stages, cluster, high", [
    (1, "double", False),   # two G80s: 77.5 N and 116 N·s each, 232 N·s together (the sum was read as one motor)
    (1, "3-ring", True),    # 349 N·s together: over 320 (NFPA 1127)
    (2, "single", False),   # a G80 lighting a G80: 232 N·s
    (3, "single", True),    # three stages: 349 N·s (only the burning G80 was counted)
])
def test_high_power_counts_every_motor_once_and_together(tmp_path, stages, cluster, high):
    from windtunnel.checks.safety import high_power
    from windtunnel.inputs.motors import find
    path = tmp_path / f"{stages}-{cluster}.ork"
    path.write_text(_stack(stages, cluster), encoding="utf-8")
    rocket = windtunnel.load(path)
    g80 = find("G80-7", "AeroTech")[0]
    n = {"single": 1, "double": 2, "3-ring": 3}[cluster]
    assert g80.total_impulse < 160 and g80.average_thrust < 80 < n * g80.average_thrust or n == 1
    assert n * stages * g80.total_impulse == pytest.approx(
        sum(m.motor.total_impulse for m in (rocket.motor, *rocket.unlit_motors)))
    assert high_power(rocket, 1.0) is high


def test_an_incomplete_ork_compared_shows_not_assessed_in_the_terminal_as_in_json(run_cli, tmp_path):
    """The terminal table of --compare printed our margins, CG and mass (of the motor alone) beside OpenRocket's
    for an airframe of no mass, though --json nulls them; the CP (its aerodynamics is whole) stays, as there."""
    source, path = _massless_simple(tmp_path)

    def table(p):
        code, out, err = run_cli("analyze", p, "--compare")
        assert code == 0, err
        block = out[out.index("OpenRocket comparison:"):]
        return {line.split("  ")[0]: line for line in (raw.strip() for raw in block.splitlines()[2:10])}
    whole, massless = table(source), table(path)
    for label in ("CG (same time)", "margin α 0", "mass (same time)"):
        assert "not assessed" not in whole[label] and "not assessed" in massless[label], massless[label]
        theirs = " ".join(massless[label].split()[-2:])                             # OpenRocket's stays
        assert theirs[0].isdigit() and f" {theirs}" in whole[label], (label, theirs)
    assert "not assessed" not in massless["CP Barrowman α 0"]


def pod_ork(tmp_path, designation: str, main: str | None = "C6") -> Path:
    """The ``ork`` fixture's rocket (its mount holding ``main``, or none) with two side pods, each an inner tube
    holding ``designation``."""
    inner = ("<innertube><name>Pod MMT</name><axialoffset method='bottom'>0</axialoffset><material type='bulk' "
             "density='700'>P</material><length>0.07</length><outerradius>0.0095</outerradius><thickness>0.0005"
             "</thickness>" + MOUNT.format(overhang=0, designation=designation, delay="3") + "</innertube>")
    pod = ("<podset><name>Side pod</name><instancecount>2</instancecount><radiusoffset method='relative'>0"
           "</radiusoffset><axialoffset method='bottom'>0</axialoffset><subcomponents>"
           + tube(name="Pod body", length=0.1, radius="0.01", children=inner) + "</subcomponents></podset>")
    path = tmp_path / f"pod-{designation}-{main}.ork"
    path.write_text(ork_xml(nose() + tube(children=(mount(main) if main else "") + FINS + pod)), encoding="utf-8")
    return path


def test_a_motor_not_found_in_a_pod_reads_as_the_main_ones(run_cli, tmp_path):
    """A pod's motor not found was not in motors_missing / mass_only: 'No motor in the design' for a rocket naming
    one, and the main motor flown as if the rocket's mass were known."""
    rocket = windtunnel.load(pod_ork(tmp_path, "Z999"))
    assert any("Z999-3 in 'Pod MMT'" in w for w in rocket.motors_missing)
    assert any("Z999" in reason for reason in rocket.mass_only)
    doc = analysis_json(run_cli, pod_ork(tmp_path, "Z999"))
    motor = next(c for c in doc["checks"] if c["name"] == "motor")
    assert motor["value_text"] == "not flown" and "Z999-3 in 'Pod MMT' named but not found" in motor["message"]
    assert not any(c["name"] in ("rail_exit_speed", "descent_rate") for c in doc["checks"])   # it was flown
    assert doc["ready"] == "incomplete" and doc["launch"]["mass"] is None
    alone = analysis_json(run_cli, pod_ork(tmp_path, "Z999", main=None))
    motor = next(c for c in alone["checks"] if c["name"] == "motor")
    assert "no motor in the design" not in motor["message"].lower() and "Z999-3 in 'Pod MMT'" in motor["message"]
    code, _, err = run_cli("fly", pod_ork(tmp_path, "Z999"))
    assert code == 2 and "Z999" in err


def test_a_pods_motor_not_fired_is_counted_as_mass_as_it_says(tmp_path):
    """'the motors in a podset are not fired ...; counted as mass': their mass was counted nowhere. (The pods'
    motors are the stage's now, as OpenRocket fires them; beside the main one they are a second burn in the stage,
    counted as a fixed mass, said so.)"""
    from windtunnel.inputs.motors import find
    found, empty = (windtunnel.load(pod_ork(tmp_path, d)) for d in ("C6", "Z999"))
    parts = {m.name: m.mass for m in found.masses}
    c6 = find("C6-3", "Estes")[0].total_mass
    assert parts["Side pod parts ×2"] == pytest.approx({m.name: m.mass for m in empty.masses}["Side pod parts ×2"])
    assert parts["motor 2×C6 (Side pod: Pod MMT)"] == pytest.approx(2 * c6)
    assert any("'Side pod: Pod MMT' is a second motor in the same stage: counted as a fixed mass" in w
               for w in found.warnings)


def test_a_mach_sweep_of_a_model_whose_cp_is_not_assessed_is_not_computed(run_cli, tmp_path, monkeypatch):
    """It was computed on the whole 0–3 grid, then dropped (null in --json, 'not assessed' in the terminal)."""
    from windtunnel.aero import mach_sweep as module
    grids = []
    real = module.mach_sweep
    monkeypatch.setattr(module, "mach_sweep", lambda rocket, machs=None: grids.append(machs) or real(rocket, machs))
    path = pod_ork(tmp_path, "C6")                        # side boosters not modelled: no CP of the rocket
    assert not windtunnel.load(path).cp_assessed
    full = len(module.default_machs())
    assert analysis_json(run_cli, path, "--mach-sweep")["mach_sweep"] is None
    _, text, _ = run_cli("analyze", path, "--mach-sweep")
    assert "CNα and CP against Mach: not assessed" in text
    assert not any(g is not None and len(g) == full for g in grids)
    analysis_json(run_cli, ROOT / "examples" / "alpha.toml", "--mach-sweep")   # a whole rocket's is
    assert any(g is not None and len(g) == full for g in grids)


def test_a_massless_airframes_demo_draws_no_pivot_at_an_unknown_cg(run_cli, ork, tmp_path):
    """`demo --free-flight` of an airframe of no mass drew '(d) pivot at the CG' at the CG of its motor alone (the
    pivot command says 'not known'): that tunnel is left out, and said so."""
    path = ork("C6", massless=True)
    out = tmp_path / "d.gif"
    code, text, err = run_cli("demo", path, "--free-flight", "-o", out, "--duration", "0.2", "--dpi", "30")
    assert code == 0, err
    assert "pivot at the CG" not in text and "the CG is not known" in text
    code, text, err = run_cli("demo", ork("C6"), "--free-flight", "-o", out, "--duration", "0.2", "--dpi", "30")
    assert code == 0 and "(d) pivot at the CG: free flight" in text   # a rocket with its mass keeps it


def test_a_model_missing_a_part_is_not_flown_as_if_whole(run_cli, tmp_path):
    """Side boosters not modelled (their aerodynamics and thrust missing) but a main motor found: the checks and fly
    flew the parts modelled (rail exit, descent rate, a no-go from them) as the rocket's; as an airframe of no mass,
    nothing is flown now, and each says why."""
    path = pod_ork(tmp_path, "C6")
    rocket = windtunnel.load(path)
    assert rocket.motor is not None and not rocket.cp_assessed and not rocket.mass_only
    doc = analysis_json(run_cli, path)
    names = {c["name"] for c in doc["checks"]}
    assert not names & {"rail_exit_speed", "thrust_to_weight", "descent_rate", "deployment_speed", "ejection_delay"}
    motor = next(c for c in doc["checks"] if c["name"] == "motor")
    assert motor["value_text"] == "not flown" and "not of the whole rocket" in motor["message"]
    assert doc["ready"] == "incomplete" and "rail_exit" not in doc
    code, _, err = run_cli("fly", path)
    assert code == 2 and "not of the whole rocket" in err and "burns in the same stage as C6" in err
    assert len(err.strip().splitlines()) == 1
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present import report
    pages = [" ".join(t.get_text() for t in f.texts) for f in report.build(analyze_command.run(rocket, design=path))]
    assert any("Not flown: the model is not of the whole rocket" in p for p in pages)   # no burn of its parts


def test_an_incomplete_flight_configuration_gives_no_margin_of_a_rocket(run_cli, tmp_path):
    """A two-stage .ork whose booster's motor is not found: the flight configurations' row of the full stack gave
    its margins, CG and mass (of the stack without that motor) in the terminal, --json and the report, though the
    analysis of that stack nulls them; the upper stage alone, whole, keeps its numbers."""
    from pypdf import PdfReader
    text = _stack(2, "single")
    at = text.rindex("<designation>G80")                      # the last stage's motor: the booster's
    path = tmp_path / "booster-missing.ork"
    path.write_text(text[:at] + "<designation>Z999" + text[at + len("<designation>G80"):], encoding="utf-8")
    doc = analysis_json(run_cli, path)
    stack, upper = doc["configurations"]
    assert stack["verdict"] == doc["verdict"] == "incomplete" and upper["verdict"] != "incomplete"
    for key, path_in_doc in (("launch_margin_cal", "launch.margin_cal"), ("burnout_margin_cal", "burnout.margin_cal"),
                             ("launch_cg", "launch.cg"), ("launch_mass", "launch.mass")):
        assert path_in_doc in doc["not_assessed"] and stack[key] is None and upper[key] is not None, key
    assert stack["cp"] == pytest.approx(doc["cp"])             # its aerodynamics is whole: the CP stands
    margin = windtunnel.analyze(windtunnel.load(path)).launch_margin.calibers   # what the row said
    _, out, _ = run_cli("analyze", path)
    row = next(line for line in out.splitlines() if line.strip().startswith("full stack"))
    assert f"{margin:.2f}" not in row and "incomplete" in row
    assert f"{upper['launch_margin_cal']:.2f}" in next(line for line in out.splitlines()
                                                       if line.strip().startswith("stage 1 after separation"))
    code, _, err = run_cli("report", path, "-o", tmp_path / "r.pdf")
    assert code == 0, err
    pages = [" ".join(p.extract_text().split()) for p in PdfReader(tmp_path / "r.pdf").pages]
    table = next(p for p in pages if "Every flight configuration" in p)
    assert f"{margin:.2f} cal" not in table and f"{upper['launch_margin_cal']:.2f} cal" in table


# --- 9. a measured CG, a motor not found, one word for a missing mass, pivot's not_assessed ----------------

def _report_text(figures) -> list[str]:
    from matplotlib.text import Text
    return [" ".join(t.get_text() for t in fig.findobj(Text)) for fig in figures]


def test_a_measured_cg_of_a_model_missing_its_motor_is_the_launch_cg_in_every_view(run_cli, ork):
    """--cg on an .ork whose motor is not found: the table said CG "not known" under the warning "launch CG is the
    measured value given with --cg", --json nulled it and the report's sign-off said "not predicted". A balance
    point measured ready to fly, motor in place, is the launch CG the margin needs: every view gives it; the mass,
    the burnout CG (the motor's burn unknown) and every margin stay unassessed."""
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present import report
    path = ork("Z999")
    code, text, err = run_cli("analyze", path, "--cg", "150 mm")
    assert code == 0, err
    launch = next(line for line in text.splitlines() if line.strip().startswith("launch "))
    burnout = next(line for line in text.splitlines() if line.strip().startswith("burnout "))
    assert "150.0 mm" in launch and "not known" in burnout and "shifted by the computed motor burn" not in text
    doc = analysis_json(run_cli, path, "--cg", "150 mm")
    assert doc["launch"]["cg"] == pytest.approx(0.150) and "launch.cg" not in doc["not_assessed"]
    assert doc["burnout"]["cg"] is None and doc["launch"]["mass"] is None and doc["launch"]["margin_cal"] is None
    assert doc["verdict"] == "incomplete"
    pages = _report_text(report.build(analyze_command.run(windtunnel.load(path), cg_text="150 mm", design=path)))
    signed = next(page for page in pages if "fill in by hand" in page)   # (page 1, or page 2 when page 1 is full)
    assert "given 150.0 mm (--cg)" in signed and "not predicted" not in signed
    assert "CG 150.0 mm (given)" in pages[0]                   # page 1 marks it given
    assert "without its motor" not in pages[0] + signed        # the measured CG is of the rocket with its motor
    code, out, _ = run_cli("pivot", path, "--cg", "150 mm", "--json")
    pivot = json.loads(out)
    assert pivot["launch"]["cg"] == pytest.approx(0.150) and pivot["not_assessed"] == ["launch.inertia", "launch.mass"]
    assert analysis_json(run_cli, path)["launch"]["cg"] is None          # without --cg: still not known


def test_a_motor_not_found_reports_the_airframe_without_it_and_no_share_of_the_rocket(run_cli, ork):
    """The report said "Mass breakdown without a motor" and headed its one state "without a motor" for a design
    that names one, and gave each part's share of a total that lacks the motor; the terminal showed "—" for the
    mass the report calls "not assessed"."""
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present import report
    path = ork("Z999")
    a = analyze_command.run(windtunnel.load(path), design=path)
    pages = _report_text(report.build(a))
    assert not any("without a motor" in p for p in pages)
    assert "without its motor" in pages[0]                     # the states column: what the model holds
    parts = pages[1]
    assert "Mass breakdown of the airframe without its motor (named but not found)" in parts
    assert "%" not in parts.split("Components", 1)[1].split("Through the burn")[0]   # no share, table or bars
    assert "not assessed" in parts and "—  " not in parts
    _, text, _ = run_cli("analyze", path)
    rows = [line for line in text.splitlines() if line.strip().startswith(("launch ", "burnout ", "without"))]
    assert len(rows) == 1 and rows[0].strip().startswith("without its motor "), rows   # the one state, as the report
    assert "—" not in rows[0] and rows[0].count("not assessed") == 2, rows     # its mass and its margin
    whole = windtunnel.load(ork("C6"))                          # a found motor keeps its shares
    assert "%" in _report_text(report.build(analyze_command.run(whole, design=path)))[1]


@needs_realmesh
def test_pivot_json_has_not_assessed_for_every_incomplete_model(run_cli):
    """pivot --json had ``not_assessed`` only when the mass was missing; analyze --json has it for every
    incomplete model. A nose cone alone keeps its own numbers in pivot (its test is of the model as it is):
    an empty list; a whole rocket: no key."""
    code, out, err = run_cli("pivot", REALMESH / "olx_nose.stl", "--json")
    doc = json.loads(out)
    assert code == 0 and doc["incomplete"] and doc["not_assessed"] == [], err
    assert doc["launch"]["cg"] is not None and doc["cp"] is not None
    code, out, _ = run_cli("pivot", ROOT / "examples" / "alpha.toml", "--json")
    assert code == 0 and "not_assessed" not in json.loads(out)


# --- 10. the Python API refuses what the commands refuse; no CG of no mass; what a measured CG leaves unknown ----

def _refused(run_cli, *args) -> str:
    """What the command says refusing ``args``: its one line after the file name."""
    code, _, err = run_cli(*args)
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    return err.strip()


def test_windtunnel_fly_refuses_what_the_fly_command_refuses_in_its_words(run_cli, ork, tmp_path):
    """windtunnel.fly flew an airframe of no mass (its 23 g motor alone, to 214 m), a model missing its side
    boosters as if whole, and said "the design has no motor" of one naming a motor not found: it refuses each as
    the command does, with the command's sentence; so do pivot, demo, worksheet and export (to .toml)."""
    for path in (ork("C6", massless=True), ork("Z999"), pod_ork(tmp_path, "C6"), ork("C6")):
        rocket = windtunnel.load(path)
        code, _, err = run_cli("fly", path)
        if code == 0:                                           # a whole rocket flies from both
            assert windtunnel.fly(rocket).apogee.altitude > 0
            continue
        with pytest.raises(ValueError) as refused:
            windtunnel.fly(rocket)
        assert str(refused.value) in _refused(run_cli, "fly", path), (path, str(refused.value))
    assert "has no motor" not in str(pytest.raises(ValueError, windtunnel.fly, windtunnel.load(ork("Z999"))).value)
    two = _two_rockets(tmp_path)
    rocket = windtunnel.load(two)
    for name, call, args in (
            ("pivot", lambda: windtunnel.pivot(rocket), ("pivot", two)),
            ("demo", lambda: windtunnel.demo(rocket, tmp_path / "d.gif"), ("demo", two, "-o", tmp_path / "d.gif")),
            ("worksheet", lambda: windtunnel.worksheet(rocket, tmp_path / "w.pdf"),
             ("worksheet", two, "-o", tmp_path / "w.pdf")),
            ("export", lambda: windtunnel.export(rocket, tmp_path / "two.toml"),
             ("export", two, "-o", tmp_path / "two.toml"))):
        with pytest.raises(ValueError) as refused:
            call()
        assert str(refused.value) in _refused(run_cli, *args), name
    assert not [p.name for p in tmp_path.iterdir() if p.suffix in (".gif", ".pdf", ".toml")]


def test_a_dispersion_flies_no_airframe_of_no_mass(run_cli, ork):
    """dispersion flew the motor of an airframe of no mass alone, sample after sample ("could not be flown", "never
    left the rail: no-go"): it is refused as fly refuses it."""
    path = ork("C6", massless=True)
    assert _refused(run_cli, "dispersion", path, "-n", "2", "--workers", "1").endswith(
        _refused(run_cli, "fly", path).split(": ", 1)[1])


def test_a_group_of_no_mass_has_no_cg(ork):
    """mass.combine gave a group of no mass its CG at the nose tip (0): a position. It is NaN, and an analysis of a
    Rocket of no mass (as a program builds one, no input's reason in it) is incomplete, not a margin about the tip."""
    import dataclasses
    import math

    from windtunnel import mass
    assert math.isnan(mass.combine([]).cg)
    assert math.isnan(mass.combine([mass.Part("empty", "body", 0.0, 0.2, 0.0)]).cg)
    rocket = windtunnel.load(ork("C6", massless=True))
    bare = dataclasses.replace(rocket, motor=None, incomplete=(), mass_only=(), motors_missing=())
    assert mass.combine(mass.structure_parts(bare)).mass == 0
    a = windtunnel.analyze(bare)
    assert math.isnan(a.launch.cg) and a.verdict == "incomplete" and "no part of the rocket has mass" in a.reason
    doc = a.to_dict()
    assert doc["launch"]["cg"] is None and all(c["cg"] is None for c in doc["components"] if c["mass"] == 0)


def test_a_measured_cg_of_a_model_missing_its_motor_says_the_burn_is_missing(run_cli, ork):
    """analyze --cg on an .ork whose motor is not found said "the motor's mass is missing from the CG" beside the
    CG it was given: what is missing is the burn (the burnout CG) and the mass, as the table says ("not known" at
    burnout only). Without --cg the words stay."""
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present import report
    path = ork("Z999")
    without = analysis_json(run_cli, path)["reason"]
    assert "the motor's mass is missing from the CG" in without
    doc = analysis_json(run_cli, path, "--cg", "250 mm")
    assert "missing from the CG" not in doc["reason"] and "burnout CG (the launch CG is the one measured)" in \
        doc["reason"] and doc["burnout"]["cg"] is None and doc["launch"]["cg"] == pytest.approx(0.25)
    assert doc["incomplete"] == [doc["reason"].removeprefix("Cannot assess the stability: ")[:-1]]
    _, text, _ = run_cli("analyze", path, "--cg", "250 mm")
    assert "missing from the CG" not in text
    page_one = _report_text(report.build(analyze_command.run(windtunnel.load(path), cg_text="250 mm", design=path)))[0]
    assert "missing from the CG" not in page_one and "the launch CG is the one measured" in page_one
    massless = analysis_json(run_cli, ork("C6", massless=True), "--cg", "250 mm")["reason"]
    assert "so it has no CG" not in massless and "so it has no burnout CG" in massless


@needs_realmesh
def test_a_fin_can_alone_with_a_motor_gives_no_mass_or_cg_of_a_rocket(run_cli, tmp_path):
    """A fin can alone with a D12 showed "launch 73.1 g 65.2 mm" (its solid-PLA build and the motor: no rocket's)
    beside "not assessed": the rocket's mass and CG are given only when known, in every view; the fin can's own
    mass and CG stay in its components row."""
    import csv

    from pypdf import PdfReader
    path = REALMESH / "c18_mala_raketka1.stl"
    a = windtunnel.analyze(windtunnel.load(path))
    own = next(p for p in a.parts if p.kind == "mass")           # the mesh's own, what the model holds
    doc = analysis_json(run_cli, path, "--motor", "D12-5")
    for key in ("launch.mass", "launch.cg", "burnout.mass", "burnout.cg", "launch.inertia"):
        assert key in doc["not_assessed"], key
    row = next(c for c in doc["components"] if c["kind"] == "mass")
    assert row["mass"] == pytest.approx(own.mass) and row["cg"] == pytest.approx(own.cg)
    _, text, _ = run_cli("analyze", path, "--motor", "D12-5")
    for state in ("launch ", "burnout "):
        line = next(s for s in text.splitlines() if s.strip().startswith(state))
        assert " g " not in line and " mm" not in line and "not assessed" in line, line
    assert "pitch inertia" not in text
    code, _, err = run_cli("report", path, "--motor", "D12-5", "-o", tmp_path / "r.pdf")
    assert code == 0, err
    pages = [" ".join(p.extract_text().split()) for p in PdfReader(tmp_path / "r.pdf").pages]
    states = pages[0].split("at launch at burnout", 1)[1].split("Static margin")[0]
    assert "not assessed not assessed" in states and " g" not in states and "mm" not in states.split("CP")[0]
    # (no mass share in %: the side view's scale, "printed at 100 %", may fall on that page)
    shares = pages[1].replace("printed at 100 %", "").split("Through the burn")[0]
    assert "Mass breakdown at launch" not in pages[1] and "%" not in shares
    code, _, err = run_cli("batch", path, "-o", tmp_path / "t.csv", "--workers", "1")
    assert code == 0, err
    batch = next(csv.DictReader((tmp_path / "t.csv").open(encoding="utf-8")))
    assert batch["launch_mass"] == batch["launch_cg"] == "" and batch["cp"] == ""
    assert analysis_json(run_cli, path)["launch"]["mass"] is None    # without a motor, as with one


def test_windtunnel_worksheet_gives_no_cg_or_cp_its_answer_page_does_not(ork, tmp_path):
    """windtunnel.worksheet's answers gave the CG (its motor's alone, for an airframe of no mass) and the Barrowman CP
    of a model its answer page says gives none ("no CG of the rocket ready to fly"): None there, as analyze."""
    massless = windtunnel.worksheet(windtunnel.load(ork("C6", massless=True)), tmp_path / "m.pdf").to_dict()
    assert massless["launch"]["cg"] is None and massless["cp"] is not None     # its aerodynamics is whole
    whole = windtunnel.worksheet(windtunnel.load(ork("C6")), tmp_path / "w.pdf").to_dict()
    assert whole["launch"]["cg"] == pytest.approx(windtunnel.analyze(windtunnel.load(ork("C6"))).launch.cg)
    parts = windtunnel.worksheet(windtunnel.load(pod_ork(tmp_path, "C6")), tmp_path / "p.pdf").to_dict()
    assert parts["launch"]["cg"] is None and parts["cp"] is None               # side boosters not modelled


def test_a_rocket_built_with_an_airframe_of_no_mass_and_a_motor_has_no_cg(ork):
    """analyze of a Rocket whose airframe has no mass (as a program builds one, no input's reason in it) but which
    carries its motor gave a margin about the motor's CG alone, the rocket's being none: incomplete, as the same
    airframe read from its .ork is, and its CG null."""
    import dataclasses

    rocket = windtunnel.load(ork("C6", massless=True))
    assert rocket.mass_only                                        # the .ork's reading says so itself
    bare = dataclasses.replace(rocket, incomplete=(), mass_only=(), motors_missing=())
    assert bare.motor is not None and bare.motor.motor.total_mass > 0
    a = windtunnel.analyze(bare)
    assert a.verdict == "incomplete" and "no part of the rocket has mass but its motor" in a.reason
    doc = a.to_dict()
    assert doc["launch"]["cg"] is None and doc["launch"]["margin_cal"] is None
    assert windtunnel.analyze(windtunnel.load(ork("C6"))).verdict != "incomplete"   # with its mass: a verdict


def test_windtunnel_fly_refuses_a_rocket_built_with_an_airframe_of_no_mass(ork):
    """windtunnel.fly of that Rocket flew its motor alone (a 23 g C6, hundreds of metres up): refused in analyze's
    words, as the .ork's own reading is refused; the same airframe with its mass flies."""
    import dataclasses

    rocket = windtunnel.load(ork("C6", massless=True))
    bare = dataclasses.replace(rocket, incomplete=(), mass_only=(), motors_missing=())
    with pytest.raises(ValueError) as refused:
        windtunnel.fly(bare)
    assert str(refused.value).startswith(f"{rocket.source}: mass: not known, and a flight needs it: no part of the "
                                         "rocket has mass but its motor")   # the file named, as the command's line
    assert str(refused.value).endswith("give its parts their masses or materials")
    assert windtunnel.fly(windtunnel.load(ork("C6"))).apogee.altitude > 0


def test_a_dispersion_says_a_motor_named_but_not_found_as_analyze_does(run_cli, ork):
    """dispersion said "motor: missing" of an .ork naming a motor no library has: it is named, so it is said as
    analyze says it ("named but not found"), never as a design without one."""
    path = ork("Z999")
    said = _refused(run_cli, "dispersion", path, "-n", "2", "--workers", "1")
    words = "Estes Z999-3 in 'MMT' named but not found"
    assert words in said and "missing" not in said
    assert words in next(c for c in analysis_json(run_cli, path)["checks"] if c["name"] == "motor")["message"]


def test_each_flight_refusal_is_one_sentence_naming_the_file_and_the_field_once(run_cli, ork, tmp_path):
    """The refusals read "mass: its mass is only assumed…", "motor: motor Estes Z999-3…", and windtunnel.fly's
    text named no file. Each now reads "FILE: FIELD: what is wrong, and a flight needs it: …" with the field said
    once, what to give named, and windtunnel.fly's ValueError is the command's line word for word."""
    mesh = ROOT / "meshes" / "alpha.stl"
    cases = [((mesh, "--motor", "C6-5"), "mass", ("--mass", "--material", "--density", "--wall")),
             ((ork("Z999"),), "motor", ("--motor FILE.eng",)),
             ((mesh,), "motor", ("--with extras.toml", "--motor")),
             ((ork("C6", massless=True),), "mass", ("give the parts their materials",))]
    for args, field, remedies in cases:
        code, _, err = run_cli("fly", *args)
        assert code == 2 and len(err.strip().splitlines()) == 1, err
        line = err.strip().removeprefix("windtunnel: error: ")
        path = str(args[0])
        assert line.startswith(f"{path}: {field}: "), line
        said = line.removeprefix(f"{path}: {field}: ")
        assert field not in said.split(", and a flight needs")[0].split(), line   # "mass: its mass", "motor: motor"
        assert ", and a flight needs" in said and all(r in said for r in remedies), line
    from dataclasses import replace

    from windtunnel.inputs.motors import find
    from windtunnel.model import MotorMount
    rocket = windtunnel.load(mesh)
    flown = replace(rocket, motor=MotorMount(find("C6-5", "Estes")[0], rocket.length, delay=5.0))
    code, _, err = run_cli("fly", mesh, "--motor", "C6-5")
    with pytest.raises(ValueError) as refused:
        windtunnel.fly(flown)
    assert f"windtunnel: error: {refused.value}" == err.strip()


def _pods(tmp_path, name: str, designation: str, mount_r: float, pod_r: float, body_r: float = 0.0205) -> Path:
    """Two side pods fired with their stage, each a ``pod_r`` tube holding an inner tube of ``mount_r`` (0.5 mm
    wall) with ``designation``, on a ``body_r`` main tube with no motor of its own."""
    inner = ("<innertube><name>Pod MMT</name><axialoffset method='bottom'>0</axialoffset><material type='bulk' "
             f"density='700'>P</material><length>0.07</length><outerradius>{mount_r}</outerradius><thickness>0.0005"
             "</thickness>" + MOUNT.format(overhang=0, designation=designation, delay="3") + "</innertube>")
    pod = ("<podset><name>Side pod</name><instancecount>2</instancecount><radiusoffset method='relative'>0"
           "</radiusoffset><axialoffset method='bottom'>0</axialoffset><subcomponents>"
           + tube(name="Pod body", length=0.1, radius=str(pod_r), children=inner) + "</subcomponents></podset>")
    path = tmp_path / f"{name}.ork"
    path.write_text(ork_xml(nose().replace("<aftradius>0.02<", f"<aftradius>{body_r}<")
                            + tube(radius=str(body_r), children=FINS + pod)), encoding="utf-8")
    return path


def test_a_pods_motor_fits_its_own_mount_never_the_main_tube(tmp_path):
    """Pods fired with their stage: the motor fit compared the pod's mount with the main tube it is beside, so a
    24 mm pod mount on a 24 mm main tube was a no-go ("wider than the inside of 'Body' it stands in"). The fit
    is now to the pod's own mount and tube: an 18 mm mount refuses a 24 mm motor on a 41 mm main tube, a 24 mm
    one takes it on a 24 mm main tube, and a mount wider than its pod's tube is named against that tube."""
    from windtunnel.plausibility.motor_mount import motor_fit

    def fit(*args):
        (found,) = motor_fit(windtunnel.load(_pods(tmp_path, *args)))
        return found

    small = fit("small", "D12", 0.0095, 0.012)   # 18 mm bore (19 mm tube, 0.5 mm wall), a 24 mm D12
    assert small.status == "fail" and small.bound == pytest.approx(0.018) and "only 18 mm" in small.message
    beside = fit("beside", "D12", 0.0125, 0.016, 0.012)   # its 24 mm bore, on a main tube of 22 mm inside
    assert beside.status == "pass" and beside.bound == pytest.approx(0.024), beside.message
    wide = fit("wide", "D12", 0.0125, 0.012)    # a 24 mm bore in a 24 mm pod tube of 22 mm inside
    assert wide.status == "fail" and "'Pod body' (22 mm)" in wide.message, wide.message


def test_the_openrocket_comparison_says_its_cg_is_not_the_one_given(run_cli):
    """`--config 5 --cg "255 mm" --compare`: page 1 gave the CG 255.0 mm, the comparison "ours CG 257.0 mm" and
    another margin, unlabelled: the comparison is of the parts' CG, as OpenRocket computes it, and says so."""
    ork = ROOT / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"
    for extra, said in (((), False), (("--cg", "255 mm"), True)):
        code, out, err = run_cli("analyze", ork, "--config", "5", "--compare", *extra)
        assert code == 0, err
        assert ("from the CG given with --cg (255.0 mm at launch)" in out) is said, out
