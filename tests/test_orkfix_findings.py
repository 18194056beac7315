"""Findings of the tester ork (fixer ork's round): a booster separating under an unpowered sustainer, motors filed
under configurations the file does not declare, inner tubes sticking out of their body tube, a motor hanging out
of its mount, zero-length body tubes, and an .ork's own words for a missing motor."""
from __future__ import annotations

import json

from test_ork16_findings import SIMPLE, TWO_STAGE, edited

FIRST = "cf7a0b8c-19e9-4112-912f-505bc8e01067"   # the two-stage file's configuration 1 (its booster: at burnout)


# 1. The sustainer's motor taken out: the whole stack flew unstaged, to the wrong apogee, landing on the wrong chute

def _no_sustainer_motor(rocket) -> None:
    sustainer = next(s for s in rocket.find("subcomponents") if s.tag == "stage")
    for mount in sustainer.iter("motormount"):
        for m in [m for m in mount.findall("motor") if m.get("configid") == FIRST]:
            mount.remove(m)


def test_a_booster_separating_under_an_unpowered_sustainer_is_not_flown_whole(run_cli, tmp_path):
    path = edited(tmp_path, TWO_STAGE, _no_sustainer_motor)
    said = ("the Booster separates at its motor's burnout, and the Sustainer above it has no motor in this "
            "configuration: an upper stage coasting on unpowered after a separation is not flown")
    code, out, err = run_cli("fly", path)
    assert code == 2 and said in err, (out, err)
    code, out, err = run_cli("analyze", path, "--json")
    assert code in (0, 1), err
    got = json.loads(out)
    recovery = next(c for c in got["checks"] if c["name"] == "recovery")
    assert recovery["status"] == "info" and said in recovery["message"], recovery
    # a flight not flown is no go: its recovery is not known (it was GO, with the recovery "not assessed")
    assert got["ready"] == "incomplete" and said in got["ready_reason"], (got["ready"], got["ready_reason"])


# 2. Motors filed under configurations the file does not declare: OpenRocket makes each one (MotorMountHandler)

def _declared_only(keep: int):
    def edit(rocket) -> None:
        for c in rocket.findall("motorconfiguration")[keep:]:
            rocket.remove(c)
    return edit


def test_configurations_the_motors_name_but_the_file_does_not_declare_are_configurations(run_cli, tmp_path):
    bare = edited(tmp_path, SIMPLE, _declared_only(0), "bare.ork")
    code, out, err = run_cli("analyze", bare, "--config", "4")
    assert code in (0, 1), err
    assert "configuration 4 of 5, [C6-5]: chosen with --config" in out
    assert ("warning: the file declares no <motorconfiguration> for 1 [A8-3], 2 [B4-4], 3 [C6-3], 4 [C6-5], "
            "5 [C6-7], yet files motors under them: OpenRocket makes them configurations") in out
    code, out, err = run_cli("analyze", bare)
    assert "configuration 1 of 5, [A8-3]: the first, as the file marks none its default" in out


def test_a_partly_declared_file_lists_every_configuration_its_motors_name(run_cli, tmp_path):
    from windtunnel.inputs.ork.load import configurations
    ids = []

    def edit(rocket) -> None:   # the default kept, the other four's <motorconfiguration> removed
        ids.extend(c.get("configid") for c in rocket.findall("motorconfiguration"))
        for c in [c for c in rocket.findall("motorconfiguration") if c.get("default") != "true"]:
            rocket.remove(c)
    partial = edited(tmp_path, SIMPLE, edit, "partial.ork")
    found = configurations(partial)
    assert len(found) == 5 and {c["id"] for c in found} == set(ids)
    assert [c["declared"] for c in found] == [True, False, False, False, False]
    code, out, err = run_cli("analyze", partial, "--all-configs")
    assert code in (0, 1), err
    assert ": 5 motor configurations" in out and "1* [C6-5]" in out and "5  [C6-7]" in out


# 5. A zero-length body tube in the main stack was refused ("must be > 0"); OpenRocket reads it, and it adds nothing

def _phantom_after_nose(holds: str = ""):
    import xml.etree.ElementTree as ET

    def edit(rocket) -> None:
        stage = rocket.find("subcomponents/stage/subcomponents")
        tube = ET.fromstring("<bodytube><name>Phantom</name><id>0000-phantom</id><length>0.0</length>"
                             f"<thickness>0.001</thickness><radius>auto</radius>{holds}</bodytube>")
        stage.insert(1, tube)
    return edit


def test_a_zero_length_body_tube_adds_nothing(run_cli, tmp_path):
    from windtunnel import analyze, load
    path = edited(tmp_path, SIMPLE, _phantom_after_nose())
    with_it, without = analyze(load(path)), analyze(load(SIMPLE))
    assert with_it.launch_margin.calibers == without.launch_margin.calibers
    assert with_it.launch.mass == without.launch.mass
    code, out, err = run_cli("analyze", path)
    assert code in (0, 1), err
    assert "warning: Phantom: a body tube of length 0; it adds nothing to the rocket, as in OpenRocket" in out


def test_a_zero_length_body_tube_holding_parts_is_refused_by_name(run_cli, tmp_path):
    path = edited(tmp_path, SIMPLE, _phantom_after_nose(
        "<subcomponents><masscomponent><name>Weight</name><mass>0.01</mass><length>0.01</length>"
        "<radius>0.005</radius></masscomponent></subcomponents>"))
    code, _, err = run_cli("analyze", path)
    assert code == 2
    assert "bodytube 'Phantom'.length: is 0 m, and the tube holds 'Weight': parts on a tube of no length" in err


# 3. An inner tube longer than its body tube: GO with no word, or blamed on the engine block inside it

def _first(component: str, field: str, metres: float):
    """An edit setting ``field`` of the first ``component`` to ``metres``."""
    def edit(rocket) -> None:
        next(rocket.iter(component)).find(field).text = str(metres)
    return edit


def test_an_inner_tube_reaching_ahead_of_the_nose_tip_is_refused_by_its_own_length(run_cli, tmp_path):
    path = edited(tmp_path, SIMPLE, _first("innertube", "length", 0.45))
    code, _, err = run_cli("analyze", path)
    assert code == 2
    assert ("innertube 'Inner Tube'.length: the 450 mm tube, placed bottom 5 mm in the 300 mm 'Body tube', reaches "
            "45 mm ahead of the nose tip, outside the rocket") in err, err


def test_an_inner_tube_reaching_past_its_body_tube_into_the_nose_is_said(run_cli, tmp_path):
    path = edited(tmp_path, SIMPLE, _first("innertube", "length", 0.35))
    code, out, err = run_cli("analyze", path)
    assert code in (0, 1), err
    assert ("warning: Inner Tube: the 350 mm tube, placed bottom 5 mm in the 300 mm 'Body tube', reaches 45 mm "
            "ahead of it, into the part ahead; read as placed") in out
    code, out, _ = run_cli("analyze", SIMPLE)   # its 75 mm motor tube standing 5 mm out of the tail: nothing said
    assert "Inner Tube: the" not in out


# 4. A motor mostly hanging out of its mount (<overhang> 50 mm of a 70 mm C6 in a 75 mm tube) passed motor_fit

def test_a_motor_mostly_behind_its_mount_is_said_with_its_numbers(run_cli, tmp_path):
    code, out, err = run_cli("analyze", edited(tmp_path, SIMPLE, _first("motormount", "overhang", 0.05)), "--json")
    assert code in (0, 1), err
    fit = next(c for c in json.loads(out)["checks"] if c["name"] == "motor_fit")
    assert fit["status"] == "warn", fit
    assert ("The C6 stands 50 mm out behind its mount: 20 mm of its 70 mm held, its aft end 55 mm behind the "
            "airframe's aft end") in fit["message"], fit


def test_a_motor_standing_a_little_out_of_its_mount_still_fits(run_cli, tmp_path):
    code, out, err = run_cli("analyze", edited(tmp_path, SIMPLE, _first("motormount", "overhang", 0.02)), "--json")
    fit = next(c for c in json.loads(out)["checks"] if c["name"] == "motor_fit")
    assert fit["status"] == "pass", fit


# 6. An .ork's own words: a configuration left with no motor beside a stored run that flew; fins on a transition

def _default_motor_removed(rocket) -> None:
    default = next(c.get("configid") for c in rocket.findall("motorconfiguration") if c.get("default") == "true")
    for mount in rocket.iter("motormount"):
        for m in [m for m in mount.findall("motor") if m.get("configid") == default]:
            mount.remove(m)


def test_compare_says_the_configuration_lost_the_motor_its_stored_run_flew(run_cli, tmp_path):
    code, out, err = run_cli("analyze", edited(tmp_path, SIMPLE, _default_motor_removed), "--compare")
    assert code in (0, 1), err
    assert ("flight: not flown beside OpenRocket's (configuration 4 has no motor in the file, where OpenRocket's "
            "stored run flew one, to 317 m: a run of an earlier version of the design?") in out, out
    assert "[motor] in the design file" not in out


def test_a_flight_of_no_motor_names_the_input_s_way_to_add_one(tmp_path):
    import pytest

    from windtunnel import load
    from windtunnel.flight.rail import Launch
    from windtunnel.flight.trajectory import fly
    rocket = load(edited(tmp_path, SIMPLE, _default_motor_removed))
    with pytest.raises(ValueError, match=r"a flight needs one \(a motor in the OpenRocket design's motor "
                                         r"configuration\)"):
        fly(rocket, Launch())


def _fins_on_a_transition(rocket) -> None:
    import xml.etree.ElementTree as ET
    stage = rocket.find("subcomponents/stage/subcomponents")
    tube = next(c for c in stage if c.tag == "bodytube" and c.find("subcomponents/trapezoidfinset") is not None)
    fins = tube.find("subcomponents/trapezoidfinset")
    tube.find("subcomponents").remove(fins)
    tail = ET.fromstring("<transition><name>Boattail</name><id>0000-boattail</id><finish>normal</finish>"
                         "<material type='bulk' density='680.0'>Cardboard</material><length>0.06</length>"
                         "<thickness>0.001</thickness><shape>conical</shape><foreradius>auto</foreradius>"
                         "<aftradius>0.01</aftradius><subcomponents/></transition>")
    tail.find("subcomponents").append(fins)
    stage.insert(list(stage).index(tube) + 1, tail)


def test_fins_on_a_transition_name_what_their_root_should_stand_on(run_cli, tmp_path):
    code, out, err = run_cli("analyze", edited(tmp_path, SIMPLE, _fins_on_a_transition))
    assert code in (0, 1), err
    row = next(line for line in out.splitlines() if line.split()[:1] == ["fins"] and "transition" in line)
    assert row.split()[:5] == ["fins", "warn", "Trapezoidal", "fin", "set"] and "  root on a cylinder  " in row, row
    assert "on a body tube" not in row
