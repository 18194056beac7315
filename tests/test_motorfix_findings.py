"""Findings of the tester "contest" about the motor library: which catalogue entry a delay picks, .rse files with no
delays, a .eng header in grams, and Cesaroni names typed back as listed."""
from __future__ import annotations

import json

import pytest

from conftest import EXAMPLES
from windtunnel.inputs import motors


def test_an_entry_s_delays_are_its_own_files_and_a_delay_picks_the_entry_that_offers_it(run_cli):
    """AeroTech's F32 of 90 mm (AeroTech_F32.rse: 4, 6, 8 s) and of 124 mm (AeroTech_F32_1.rse: 5, 10, 15 s) are two
    catalogue entries, but their delays were merged by maker, designation and diameter: both listed 4, 5, 6, 8, 10,
    15 s, and "AeroTech F32-15" flew the 90 mm curve (56.92 N·s) with a 15 s delay it is not made with: GO."""
    aerotech = {m.source.rsplit("/", 1)[-1]: m.delays for m in motors.search("AeroTech F32")}
    assert aerotech == {"AeroTech_F32.rse": ("4", "6", "8"), "AeroTech_F32_1.rse": ("5", "10", "15")}
    for name in ("AeroTech F32-15", "F32-15", "F32-10"):
        flown, delay = motors.find(name)
        assert flown.source.endswith("AeroTech_F32_1.rse") and flown.length == pytest.approx(0.124), name
        assert f"which F32 alone names, offers no {delay:g} s delay (delays 4, 6, 8 s); give its file (--motor " \
               "AeroTech_F32_1.rse)" in flown.chosen
    assert motors.find("F32-6")[0].source.endswith("AeroTech_F32.rse") and motors.find("F32-6")[0].chosen == ""
    with pytest.raises(KeyError, match=r"no bundled AeroTech F32 offers a 7 s delay \(delays: 4, 6, 8 for the 24 × 90 "
                                       r"mm AeroTech F32 \(AeroTech_F32.rse\); 5, 10, 15 for the 24 × 124 mm"):
        motors.find("AeroTech F32-7")
    code, out, err = run_cli("analyze", EXAMPLES / "big_vonkarman.toml", "--motor", "AeroTech F32-15", "--json")
    data = json.loads(out)
    assert code == 0 and data["motor"]["total_impulse"] == pytest.approx(79.2, abs=0.01), err
    said = {c["name"]: c for c in data["checks"]}["motor_curve"]
    assert said["status"] == "warn" and said["message"].startswith("F32-15 flies the AeroTech F32 (24 × 124 mm")


def test_a_placeholder_entry_takes_its_namesakes_delays_and_says_whose():
    """The K1100T's certification .eng (398 mm) lists RASP's placeholder 0; its .rse (410 mm) 6-10-14-18: the .eng's
    entry flies those, now said as a motor file's are."""
    bare = motors.find("K1100T")[0]
    assert bare.delays == ("6", "10", "14", "18")
    assert bare.delays_from.startswith("the bundled AeroTech K1100T's of 410 mm (AeroTech_K1100.rse)")


@pytest.mark.parametrize("attribute", ['', 'delays="" '])
def test_an_rse_with_no_delays_lists_none_and_is_not_plugged(run_cli, tmp_path, attribute):
    """A RockSim engine with no delays attribute (four of thrustcurve.org's: AeroTech_I225.rse …) or delays="" was
    flown plugged: big_vonkarman with --motor AeroTech_I225.rse printed "delays —" and hit the ground at 98 m/s,
    where --motor I225FJ flies 6, 10, 14 s. None listed now reads as an .eng's placeholder 0: the bundled motor's
    delays where it has some, else "none listed" and the charge not judged."""
    code, out, err = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--motor", "AeroTech_I225.rse")
    assert code == 0 and "delays 6, 10, 14 s)" in out.splitlines()[1] and "nothing deployed" not in out, out
    assert "its delays are the bundled AeroTech I225FJ's (38 mm; windtunnel motors I225FJ lists them), as " \
           "AeroTech_I225.rse lists no delays" in out
    rows = run_cli("motors", "K1750")[1].splitlines()
    assert [r.split("  ")[-1].strip() for r in rows[2:4]] == ["none listed", "none listed"], rows
    engine = (f'<engine-database><engine-list><engine code="E42X" mfg="Aerotech" dia="24." len="70." initWt="60." '
              f'propWt="22.7" {attribute}Type="single-use"><data><eng-data t="0.1" f="40."/><eng-data t="1.0" f="40."/>'
              '<eng-data t="1.1" f="0."/></data></engine></engine-list></engine-database>')
    path = tmp_path / "e42x.rse"
    path.write_text(engine)
    assert "none listed" in run_cli("motors", path)[1].splitlines()[2]
    data = json.loads(run_cli("analyze", EXAMPLES / "big_vonkarman.toml", "--motor", path, "--json")[1])
    eject = {c["name"]: c for c in data["checks"]}["ejection_delay"]
    assert eject["status"] == "warn" and "The E42X's file lists no delays" in eject["message"]
    assert data["ready"] == "incomplete"


F39 = "F39T 24 70 3-6-9 {prop} {total} AT\n0.05 40\n0.5 45\n1.0 40\n1.33 0\n"


def test_a_header_in_grams_is_said_so_and_a_motor_too_heavy_for_its_impulse_is_refused():
    """An F39 header with its masses in grams (22.7 59 for 0.0227 0.059 kg) was answered "did you mean inches? 24 ×
    70 in is a 609.6 × 1778.0 mm motor", and a file so 'fixed' (610 × 1778 mm, 59 kg) flown: 49.7 N·s from 59 kg is
    0.09 s of specific impulse, where the 2,662 bundled curves give 8.3–160 s. The grams reading (1.86 g/cm³) is
    said; the inches one is not (it leaves the impulse per kg as it is); a curve too small for its mass is refused."""
    from windtunnel.errors import InputError
    with pytest.raises(InputError) as grams:
        motors.parse_eng(F39.format(prop="22.7", total="59"), "f39.eng")
    assert grams.value.message.endswith("did you mean grams? 59 g (22.7 g of propellant) in it is 1.86 g/cm³: a RASP "
                                        "header's masses are kg: write 0.0227 0.059 (propellant, total)")
    assert "inches" not in grams.value.message
    fixed = F39.format(prop="22.7", total="59").replace("24 70", "609.6 1778.0")
    with pytest.raises(InputError, match=r"the curve's 4\d.\d+ N·s is too little for 59,000 g \(0.0\d+ s of specific "
                                         r"impulse for the whole motor; published motors: at least 8\): a mass in "
                                         r"another unit\?"):
        motors.parse_eng(fixed, "f39.eng")
    # RockSim's masses are grams: one written in kg is said so
    from windtunnel.inputs.rse import parse_rse
    rse = ('<engine-database><engine-list><engine code="F39" mfg="AT" dia="24." len="70." initWt="0.059" '
           'propWt="0.0227" delays="3,6,9"><data><eng-data t="0.05" f="40."/><eng-data t="1.0" f="40."/>'
           '<eng-data t="1.33" f="0."/></data></engine></engine-list></engine-database>')
    with pytest.raises(InputError, match=r'did you mean kilograms\? 59 g \(22.7 g of propellant\) in it is 1.86 g/cm³: '
                                         r'RockSim\'s initWt and propWt are grams: write initWt="59" propWt="22.7"$'):
        parse_rse(rse, "f39.rse")
    assert motors.parse_eng(F39.format(prop="0.0227", total="0.059"), "f39.eng")[0].total_mass == 0.059


def test_every_name_the_library_lists_is_that_motor_typed_back(run_cli):
    """Cesaroni's 68-F240-VM-15A (its file's settings 3, 5, 6, 8, 9, 10 s), 56-F31-CL-12A, 68-F79-SS-13A and 40
    more names `windtunnel motors` lists were refused typed back ("no bundled 68-F240-VM-15A offers a 15 s delay"):
    the 15A read as a delay asked for. A listed name is that motor: its named setting flown where its file offers
    it (53-F32-WH-12A: 12 s, as shipped), else its file's settings, as with none given. Names with spaces (Quest's
    Micro Maxx, Cesaroni's 232 H123-14A) were not found at all."""
    refused = []
    for m in motors.search():
        try:
            motors.find(m.designation, m.manufacturer)
        except KeyError:
            refused.append(m.designation)
    assert refused == []
    f240, delay = motors.find("68-F240-VM-15A")
    assert delay is None and f240.delays == ("3", "5", "6", "8", "9", "10") and f240.adjustable is None
    assert motors.find("53-F32-WH-12A")[1] == 12.0 and motors.find("Micro Maxx")[0].manufacturer == "Quest"
    data = json.loads(run_cli("analyze", EXAMPLES / "big_vonkarman.toml", "--motor", "68-F240-VM-15A", "--json")[1])
    eject = {c["name"]: c for c in data["checks"]}["ejection_delay"]
    assert eject["message"].startswith("The 8 s delay (none given: the 68-F240-VM-15A's closest to apogee, flown)")


def test_a_row_names_each_warned_check_once():
    """A sweep row for a cut-short curve listed "motor_curve motor_curve" in warned_checks (one check, two findings)."""
    from types import SimpleNamespace

    from windtunnel.studies.rows import check_names
    checks = [SimpleNamespace(name=n, status=s) for n, s in
              (("motor_curve", "warn"), ("margin_launch", "pass"), ("motor_curve", "warn"), ("overstable", "warn"))]
    assert check_names(SimpleNamespace(checks=checks), "warn") == "motor_curve overstable"


def test_two_motors_for_one_stage_are_not_told_of_a_stage_form_never_typed(run_cli):
    """`fly alpha.toml --motor C6-5 --motor C6-7` said "STAGE=MOTOR is for a staged flight" though none was typed."""
    code, _, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "C6-5", "--motor", "C6-7")
    assert code == 2 and err.strip().endswith("--motor: given twice, 'C6-5' and 'C6-7': a rocket of one stage flies one "
                                              "motor; give one --motor MOTOR (several are for a staged design, one a "
                                              "stage: --motor STAGE=MOTOR)"), err
