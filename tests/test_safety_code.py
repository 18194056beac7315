"""The safety code a range safety officer reads (safety_code.py): model rocket (NFPA 1122) or high power
(NFPA 1127), the certification level and the FAA class (14 CFR 101.22), from every motor the rocket carries.

Against what windtunnel did not make: real motor files of the thrustcurve catalogue (/work/shared/reference/motors),
their headers' propellant masses and their curves' impulses integrated here, the closed-form totals of clusters and
stages, and OpenRocket's own pods example with motors in its side pods."""
from __future__ import annotations

import json
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import windtunnel
from conftest import EXAMPLES

from test_honest_words import _stack  # noqa: E402  (an .ork of stages, each mount an AeroTech G80-7 cluster)

MOTORS = Path("/work/shared/reference/motors")
PODS = Path("/work/shared/reference/openrocket/pods-airframes-and-winglets.ork")
needs_reference = pytest.mark.skipif(not MOTORS.is_dir(), reason="the reference motor files are not here")


def _eng_block(path: Path, designation: str) -> str:
    """One motor's RASP lines (header and points) from a file of many, as written there."""
    text = path.read_text(errors="replace")
    found = re.search(rf"^{re.escape(designation)} .*?(?=^;|\Z)", text, re.M | re.S)
    assert found, designation
    return found.group(0)


def _eng_numbers(block: str) -> tuple[float, float, float]:
    """(total impulse, certified average thrust, propellant kg) read from a RASP block here: the trapezoid under its
    points from (0, 0), over NFPA 1125's burn time (from 5 % of the peak thrust on the rise to 5 % on the tail); the
    header's propellant."""
    lines = [line.split() for line in block.splitlines() if line.strip() and not line.startswith(";")]
    points = np.array([[0.0, 0.0]] + [list(map(float, p)) for p in lines[1:]])
    impulse = float(np.sum(0.5 * (points[1:, 1] + points[:-1, 1]) * np.diff(points[:, 0])))
    return impulse, impulse / certified_burn_time(points[:, 0], points[:, 1]), float(lines[0][4])


def certified_burn_time(t, f) -> float:
    """NFPA 1125's burn time of a curve: from its thrust first reaching 5 % of the peak to its last falling to 5 %,
    linear between its points (worked here apart from Motor.certified_average_thrust)."""
    level = 0.05 * max(f)
    i = next(k for k in range(len(f)) if f[k] >= level)
    j = max(k for k in range(len(f)) if f[k] >= level)
    start = t[i] - (f[i] - level) / (f[i] - f[i - 1]) * (t[i] - t[i - 1]) if i > 0 else t[i]
    end = t[j] + (f[j] - level) / (f[j] - f[j + 1]) * (t[j + 1] - t[j]) if j + 1 < len(f) else t[j]
    return end - start


def _design(tmp_path: Path, motor_file: Path, extra_mass: float = 60.0) -> Path:
    """The Big Von Karman example (669 g on a G80) flying ``motor_file``; ``extra_mass`` g in its avionics bay."""
    text = (EXAMPLES / "big_vonkarman.toml").read_text()
    text = text.replace('designation = "G80-7"', f'file = "{motor_file}"\ndelay = 7')
    text = text.replace("mass = 60\n", f"mass = {extra_mass:g}\n", 1)
    path = tmp_path / "design.toml"
    path.write_text(text, encoding="utf-8")
    return path


def _safety(run_cli, path) -> tuple[dict, dict]:
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    doc = json.loads(out)
    return doc["safety_code"], next(c for c in doc["checks"] if c["name"] == "safety_code")


@needs_reference
@pytest.mark.parametrize("source, designation, expected, exceeds", [
    # 116 N·s, 77 N, 57 g: a model rocket motor by every limit
    ("AeroTech_G80.eng", "G80", "model", []),
    # its curve gives 156 N·s, 2.6 % under an H's 160 N·s: certified an H, as its designation names, within the 5 % a
    # measured curve strays; and it averages 111 N
    ("thrustcurve-database.eng", "H128W", "high_power", ["motor_impulse", "motor_average_thrust"]),
])
def test_a_real_motor_classes_its_rocket_by_its_file(run_cli, tmp_path, source, designation, expected, exceeds):
    block = _eng_block(MOTORS / source, designation)
    impulse, thrust, propellant = _eng_numbers(block)
    motor_file = tmp_path / f"{designation}.eng"
    motor_file.write_text(block + "\n;\n", encoding="utf-8")
    found, check = _safety(run_cli, _design(tmp_path, motor_file))
    (carried,) = found["carried_motors"]
    assert carried["total_impulse"] == pytest.approx(impulse, rel=1e-6)
    assert carried["average_thrust"] == pytest.approx(thrust, rel=1e-6)
    assert carried["propellant_mass"] == pytest.approx(propellant)
    # the rule applied here to the file's own numbers (NFPA 1122: 160 N·s, 80 N, 125 g a motor) gives the class; a
    # curve averaging within 5 % over 80 N is the model rocket motor its designation names (the G80's 80.2 N)
    named_thrust = float(re.match(r"[A-Z](\d+)", designation)[1])
    over_80 = thrust > 80 and not (thrust <= 84 and named_thrust <= 80)
    over_160 = impulse > 160 or (designation[0] > "G" and impulse >= 0.95 * 160)   # (an H's curve within 5 %)
    assert bool(over_160 or over_80 or propellant > 0.125) is (expected == "high_power")
    assert found["rocket_class"] == expected and found["exceeds"] == exceeds
    assert found["code"] == {"model": "NFPA 1122", "high_power": "NFPA 1127"}[expected]
    assert found["certification_level"] == (0 if expected == "model" else 1)   # a G-size high-power motor: Level 1
    assert found["faa_class"] == 1            # under 125 g of propellant and 1,500 g: FAA Class 1 even so
    assert check["status"] == "info" and check["limit_text"] == found["code"] + (" L1" if exceeds else "")


@needs_reference
def test_a_g_with_more_than_125_g_of_propellant_is_high_power(run_cli, tmp_path):
    """The West Coast Hybrids G55 (a hybrid, its propellant and oxidiser 140.8 g by its .rse) is a G within 160 N·s
    and 80 N: only its propellant, over NFPA 1122's 125 g, makes its rocket high power."""
    rse = MOTORS / "thrustcurve-org-2015" / "WCH_G55.rse"
    engine = ET.parse(rse).getroot().find(".//engine")
    grams, impulse, thrust = (float(engine.get(k)) for k in ("propWt", "Itot", "avgThrust"))
    assert grams > 125 and impulse <= 160 and thrust <= 80
    found, check = _safety(run_cli, _design(tmp_path, rse))
    assert found["carried_motors"][0]["propellant_mass"] == pytest.approx(grams / 1000)
    assert found["carried_motors"][0]["total_impulse"] == pytest.approx(impulse, rel=0.01)
    assert found["rocket_class"] == "high_power" and found["exceeds"] == ["motor_propellant", "propellant"]
    assert found["faa_class"] == 2            # over 125 g: no FAA model rocket either
    assert f"carries {grams:.0f} g of propellant (over 125 g)" in check["message"]


def test_a_motor_file_without_its_propellant_mass_is_said_unknown_never_0_g(run_cli, tmp_path):
    """A user's .eng whose header gives 0 kg of propellant (RASP's field left empty): not a model rocket by 0 g but
    a class not known; a rocket over 1,500 g is high power whatever the propellant."""
    g80 = _eng_block(MOTORS / "AeroTech_G80.eng", "G80") if MOTORS.is_dir() else \
        "G80 29 124 4-7-10 0.0574 0.1049 AT\n0.1 90\n1.4 70\n1.5 0\n"
    lines = g80.splitlines()
    header = lines[0].split()
    header[4] = "0"
    motor_file = tmp_path / "G80-no-propellant.eng"
    motor_file.write_text("\n".join([" ".join(header), *lines[1:]]) + "\n;\n", encoding="utf-8")
    found, check = _safety(run_cli, _design(tmp_path, motor_file))
    assert found["carried_motors"][0]["propellant_mass"] is None
    assert found["installed_propellant_mass"] is None and found["rocket_class"] is None
    assert found["certification_level"] is None and found["faa_class"] is None and found["exceeds"] == []
    assert check["status"] == "warn" and check["value_text"] == "unknown"
    assert "G80's propellant mass" in check["message"] and "gives none" in check["message"]
    heavy, check = _safety(run_cli, _design(tmp_path, motor_file, extra_mass=1200))
    assert heavy["rocket_class"] == "high_power" and heavy["exceeds"] == ["launch_mass"]
    assert heavy["launch_mass"] > 1.5 and heavy["installed_propellant_mass"] is None
    assert heavy["faa_class"] == 2 and check["status"] == "info"


@pytest.mark.parametrize("stages, cluster, n, level", [
    (1, "double", 2, 0),    # 232 N·s and 115 g: a model rocket (each G80 under 80 N)
    (1, "3-ring", 3, 1),    # 349 N·s, 172 g: high power
    (3, "3-ring", 9, 2),    # 1,046 N·s installed: Tripoli's Level 2 (over 640 N·s), though its largest motor is a G
])
def test_clusters_and_stages_total_every_motor_in_closed_form(tmp_path, stages, cluster, n, level):
    from windtunnel.inputs.motors import find
    from windtunnel.safety_code import classify
    path = tmp_path / "stack.ork"
    path.write_text(_stack(stages, cluster), encoding="utf-8")
    rocket = windtunnel.load(path)
    g80 = find("G80-7", "AeroTech")[0]
    found = classify(rocket, 1.0)
    assert sum(m.count for m in found.motors) == n
    assert found.installed_impulse == pytest.approx(n * g80.total_impulse)
    assert found.propellant == pytest.approx(n * g80.propellant_mass)
    assert found.rocket_class == ("model" if level == 0 else "high_power") and found.level == level
    if level:
        assert "installed_impulse" in found.exceeds and "motor_impulse" not in found.exceeds


@pytest.mark.skipif(not PODS.is_file(), reason="the reference OpenRocket files are not here")
def test_side_pod_motors_count_in_the_class(tmp_path, run_cli):
    """OpenRocket's pods example (its 'Wing pods' a pod set of 2) with a G80 in each pod's body: the pods' motors
    were left out of the totals; now 2 × G80 count with the main motor (a second motor of the burning stage: its
    burn is not modelled, so they are carried as unlit, and the verdict is incomplete)."""
    import zipfile
    from windtunnel.inputs.motors import find
    try:
        xml = zipfile.ZipFile(PODS).read(zipfile.ZipFile(PODS).namelist()[0]).decode()
    except zipfile.BadZipFile:
        xml = PODS.read_text()
    config = re.search(r"<motorconfiguration configid=\"([^\"]+)\" default=\"true\">", xml).group(1)
    main_designation = re.search(rf"<motor configid=\"{config}\">.*?<designation>([^<]+)</designation>", xml,
                                 re.S).group(1)
    pod = xml.index("<name>Wing pods</name>")
    body = xml.index("</bodytube>", xml.index("<name>Pod body</name>", pod))
    g80 = (f"<motormount><overhang>0</overhang><motor configid=\"{config}\"><manufacturer>AeroTech</manufacturer>"
           "<designation>G80</designation><delay>7</delay></motor></motormount>")
    path = tmp_path / "pods-with-boosters.ork"
    path.write_text(xml[:body] + g80 + xml[body:], encoding="utf-8")
    rocket = windtunnel.load(path)
    mounts = {m.each: m for m in (rocket.motor, *rocket.unlit_motors)}   # which of the two is "burning" is moot
    assert mounts["G80"].count == 2 and len(mounts) == 2 and rocket.incomplete
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    found = json.loads(out)["safety_code"]
    carried = {m["designation"]: m for m in found["carried_motors"]}
    assert carried["G80"]["count"] == 2 and {m["role"] for m in carried.values()} == {"burning", "unlit"}
    lone = find("G80-7", "AeroTech")[0]
    main_motor = next(m for m in mounts.values() if m.each != "G80").motor
    assert main_motor.designation.startswith(main_designation.split("-")[0])
    assert found["installed_impulse"] == pytest.approx(main_motor.total_impulse + 2 * lone.total_impulse)
    propellant = main_motor.propellant_mass + 2 * lone.propellant_mass
    assert found["installed_propellant_mass"] == pytest.approx(propellant)
    assert (found["rocket_class"] == "high_power") is (propellant > 0.125 or found["installed_impulse"] > 320)


def test_past_o_no_certification_level_covers_it():
    """Three motors of 20,000 N·s each carried together: 60,000 N·s, past Level 3's 40,960 (an O's top) and FAA
    Class 2's: a Class 3 advanced high-power rocket, said as a warning."""
    from windtunnel.model import Motor, MotorMount
    from windtunnel.safety_code import classify
    big = Motor("3×N20000", "X", 0.15, 2.0, ("P",), 3 * 10.0, 3 * 20.0, (0.0, 1.0, 2.0), (0.0, 60000.0, 0.0))
    rocket = windtunnel.load(EXAMPLES / "alpha.toml")
    from dataclasses import replace
    found = classify(replace(rocket, motor=MotorMount(big, 2.0, count=3)), 100.0)
    assert found.installed_impulse == pytest.approx(60000.0)
    assert found.rocket_class == "high_power" and found.level is None and found.beyond and found.faa_class == 3
    assert found.words == ("high power", "NFPA 1127") and "no NAR or Tripoli certification" in found.sentence


def test_the_report_checklist_and_the_terminal_show_the_class(run_cli):
    """A range safety officer reads it on page 1's checklist and in analyze's table: the supersonic example's
    J540R (1,146 N·s, a J) needs Level 2."""
    from test_honest_words import _report_text
    from windtunnel.judging import analysis as analyze_command
    from windtunnel.present import report
    path = EXAMPLES / "supersonic.toml"
    page = _report_text(report.build(analyze_command.run(windtunnel.load(path), design=path)))[0]
    assert "Safety code" in page and "NFPA 1127 L2" in page and "Level 2 certification" in page
    code, out, err = run_cli("analyze", path)
    row = next(line for line in out.splitlines() if line.strip().startswith("safety_code"))
    assert "high power" in row and "J540R" in row and "FAA Class 2" in row


def test_a_heavy_rocket_with_no_motor_is_high_power_its_level_unknown():
    """Over 1,500 g without its motor it is high power whatever motor flies it (NFPA 1122 §4.4.1), but the level
    follows from the motor: not known."""
    from dataclasses import replace
    from windtunnel.safety_code import classify
    rocket = replace(windtunnel.load(EXAMPLES / "alpha.toml"), motor=None)
    found = classify(rocket, 2.0)
    assert found.rocket_class == "high_power" and found.exceeds == ("launch_mass",) and found.level is None
    assert classify(rocket, 0.5).rocket_class is None     # light and motorless: nothing to class it by


def test_a_model_not_of_the_whole_rocket_gives_no_lift_off_mass_to_class_it_by(run_cli, tmp_path):
    """The Alpha with a part its file does not describe: analyze gives no mass of the rocket (``launch.mass``
    null), so the class cannot rest on the mass of the parts modelled ("73 g at lift-off: a model rocket, FAA
    Class 1" was said of a fin can alone with its D12): its lift-off mass is said unknown, as a missing mass's."""
    text = (EXAMPLES / "alpha.toml").read_text()
    path = tmp_path / "alpha-part.toml"
    path.write_text('incomplete = ["its payload section is not described"]\n' + text, encoding="utf-8")
    code, out, err = run_cli("analyze", path, "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["launch"]["mass"] is None and "launch.mass" in doc["not_assessed"]
    found = doc["safety_code"]
    assert found["launch_mass"] is None and found["rocket_class"] is None and found["faa_class"] is None
    check = next(c for c in doc["checks"] if c["name"] == "safety_code")
    assert check["status"] == "warn" and "its lift-off mass" in check["message"]
    whole, _ = _safety(run_cli, EXAMPLES / "alpha.toml")     # the same file whole: its mass known, a model rocket
    assert whole["launch_mass"] > 0 and whole["rocket_class"] == "model"


def test_a_cluster_in_each_pod_is_one_mount_of_every_motor_named_by_one():
    """A 3 × G80 cluster in each of 2 pods lit together: one mount of 6 G80s ("6×G80", each a G80), not a "2×3×G80"
    that the class, the JSON and the checklist would name as one motor ("6 × 2×3×G80")."""
    from windtunnel.inputs.motors import find
    from windtunnel.inputs.ork.motor import clustered_mount
    from windtunnel.model import MotorMount
    from windtunnel.safety_code import Carried
    g80 = find("G80-7", "AeroTech")[0]
    three = clustered_mount(MotorMount(g80, 0.5), 3)
    assert (three.count, three.each) == (3, "G80")
    six = clustered_mount(three, 2)
    assert six.count == 6 and six.each == "G80" and six.motor.designation == "6×G80"
    assert six.motor.total_impulse == pytest.approx(6 * g80.total_impulse)
    assert six.motor.propellant_mass == pytest.approx(6 * g80.propellant_mass)
    carried = Carried(six, "burning")
    assert carried.words == "6 × G80" and carried.impulse == pytest.approx(g80.total_impulse)


JORVIK = Path("/work/shared/reference/realmesh/jorvik_rocket_assembled.stl")


@pytest.mark.skipif(not JORVIK.is_file(), reason="the real meshes are not here")
@pytest.mark.parametrize("options, rocket_class, exceeds", [
    ((), None, []),                          # read as solid PLA (5.85 kg): an assumption, so no class rests on it
    (("--cg", "150cm"), None, []),           # a measured CG settles where the mass is, not how much
    (("--mass", "2000g"), "high_power", ["launch_mass"]),   # weighed: over 1,500 g at lift-off with its F15
])
def test_a_bare_meshs_assumed_mass_decides_no_class(run_cli, options, rocket_class, exceeds):
    """A real mesh (the Jorvik, 1.9 m, 14 cm across) on an F15 (a model rocket motor by every limit): as solid PLA
    it weighs 5.85 kg, and "A high-power rocket (NFPA 1127): 5.85 kg at lift-off … Level 1; FAA Class 2" was said as
    fact of that assumption. Its class is not known until it is weighed (--mass); --cg alone does not weigh it."""
    code, out, err = run_cli("analyze", JORVIK, "--units", "cm", "--motor", "F15-4", "--json", *options)
    assert code == 0, err
    doc = json.loads(out)
    found = doc["safety_code"]
    check = next(c for c in doc["checks"] if c["name"] == "safety_code")
    assert found["rocket_class"] == rocket_class and found["exceeds"] == exceeds
    if rocket_class is None:
        # the assumed weight, over NFPA 1122's 1,500 g, yet not taken (nor shown as the rocket's, --cg or not)
        assert doc["launch"]["mass"] is None and "launch.mass" in doc["not_assessed"]
        assert found["launch_mass"] is None and found["faa_class"] is None and check["status"] == "warn"
        assert "the mesh's build is only assumed: weigh it, --mass" in check["message"]
    else:
        assert math.isclose(found["launch_mass"], doc["launch"]["mass"]) and found["certification_level"] == 1


@pytest.mark.skipif(not JORVIK.is_file(), reason="the real meshes are not here")
def test_a_bare_mesh_on_a_j_motor_is_high_power_whatever_it_weighs(run_cli):
    """A J (over 640 N·s) is a high-power motor and Level 2 by its impulse class alone (NAR, Tripoli): an assumed
    mass changes nothing of that."""
    code, out, err = run_cli("analyze", JORVIK, "--units", "cm", "--motor", "J350W", "--json")
    assert code == 0, err
    found = json.loads(out)["safety_code"]
    assert found["rocket_class"] == "high_power" and found["certification_level"] == 2
    assert "launch_mass" not in found["exceeds"] and "motor_impulse" in found["exceeds"]


def test_a_high_power_rocket_heavier_than_a_third_of_its_thrust_is_no_go(run_cli, write_design):
    """The NAR High Power Rocket Safety Code ("Size"): no heavier at lift-off than a third of the average thrust of
    the motors lit on the pad, their certified average thrust (NFPA 1125's burn time: the H55W's 161 N·s over 2.58 s,
    62.5 N; over the curve's 2.75 s to its last point, 58.6 N). The big von Kármán with 1.5 kg of avionics on it
    weighs 2.19 kg, 21.5 N: 2.9:1, and read GO."""
    text = (EXAMPLES / "big_vonkarman.toml").read_text("utf-8")
    heavy = text.replace("mass = 60\n", "mass = 1500\n", 1).replace('"G80-7"', '"H55W-6"')

    def judged(design: str) -> tuple[dict, dict]:
        code, out, err = run_cli("analyze", write_design(design), "--json")
        assert code == 0, err
        data = json.loads(out)
        return data, {c["name"]: c for c in data["checks"]}
    data, checks = judged(heavy)
    rocket = windtunnel.load(write_design(heavy))
    motor = rocket.motor.motor
    by_hand = motor.total_impulse / certified_burn_time(motor.time, motor.thrust) / (data["launch"]["mass"] * 9.80665)
    assert 2.8 < by_hand < 3.0 and checks["liftoff_weight"]["value"] == pytest.approx(by_hand, rel=1e-9)
    assert checks["liftoff_weight"]["status"] == "fail" and data["ready"] == "no-go"
    assert "allows a lift-off weight of a third of it at most" in checks["liftoff_weight"]["message"]
    # 1.2 kg of avionics: 1.89 kg, 3.4:1, within the code; a model rocket has no such check (its maker's maximum
    # lift-off weight is not in its file)
    assert judged(heavy.replace("mass = 1500\n", "mass = 1200\n"))[1]["liftoff_weight"]["status"] == "pass"
    assert "liftoff_weight" not in judged(text)[1]
