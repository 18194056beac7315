"""Third-party OpenRocket files against the flights OpenRocket stored in them.

centuri-arrow-300.ork: Jonathon Hill's Centuri Arrow 300 (compwright/openrocket-file-utils, MIT;
resources/CenturiArrow300/rocket.ork, OpenRocket 23.09), abridged (ids, presets, appearances and flight
warnings dropped). Three stages; the sustainer's motor sits in a one-pod pod set on the axis (its tube
reaches back into the next stage's "Gap" tube), each fin set is one fin.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from test_ork_third_party import sparse_xml

from windtunnel import analyze, load

DATA = Path(__file__).parent / "data" / "ork" / "third-party"
CENTURI = DATA / "centuri-arrow-300.ork"
PODS = DATA.parent / "pods-airframes-and-winglets.ork"     # OpenRocket 24.12, stored flights

# The script rocket's tube with a pod set of ``count`` pods ``offset`` off the axis, each tube a C6's mount.
POD = ("<podset><name>Pods</name><instancecount>{count}</instancecount>"
       "<radiusoffset method='free'>{offset}</radiusoffset><axialoffset method='bottom'>0.0</axialoffset>"
       "<subcomponents><bodytube><name>Pod tube</name><length>0.08</length><radius>0.0095</radius>"
       "<motormount><motor configid='c1'><manufacturer>Estes</manufacturer><designation>C6</designation>"
       "<delay>5</delay></motor></motormount></bodytube></subcomponents></podset>")


def _stored(path):
    from windtunnel.inputs.ork import container
    from windtunnel.inputs.ork.load import configurations
    numbers = {c["id"]: c["number"] for c in configurations(path)}
    for sim in container.parse(path).find("simulations"):
        yield numbers[sim.findtext("conditions/configid")], float(sim.find("flightdata").get("maxaltitude"))


def test_the_staged_apogees_openrocket_stored(run_cli, monkeypatch):
    """All three configurations, each three stages: OpenRocket's stored apogees (1 m rod, as here) within 3 %
    (measured +0.7, +2.2, +2.2 %). Before, the sustainer's motor in its pod was not read (no flight at all:
    "stage 1 has no motor"), and with it read but the pod's front face taken as open, 11 % low. Flown with the
    motors OpenRocket flew, its digests' (the B6 .rse's 18.2 g with its 0 s, where windtunnel flies the 15.6 g B6-0
    booster made with it: motors.made_with), so that the flights, not the motors, are compared."""
    from windtunnel.inputs import motors
    monkeypatch.setattr(motors, "made_with", lambda m, delay: None)
    errors = []
    for number, stored in _stored(CENTURI):
        code, out, err = run_cli("fly", CENTURI, "--config", number, "--json")
        assert code == 0, err
        errors.append(json.loads(out)["flight"]["apogee_altitude"] / stored - 1)
    assert len(errors) == 3 and max(abs(e) for e in errors) < 0.03, errors


def test_an_inline_pods_front_hides_behind_its_parent_tube():
    """OpenRocket's pressure drag (BarrowmanCalculator.calculatePressureCD, calculateBaseCD) with
    SymmetricComponent.getPreviousSymmetricComponent: a pod on the axis follows the tube it is attached to, so its
    19.3 mm front inside the 23.1 mm tube is no blunt face; its aft end is a base. Here no face is blunt (the nose
    is pointed, every step goes down) and the base areas are the pod's end, the step from the body tube to the
    Gap tube and the rocket's tail: base C_D (0.12 + 0.13 M²)·Σ area / A_ref."""
    from windtunnel.flight import drag
    rocket = load(CENTURI)
    R, r = 0.0115316, 0.0096393
    terms = drag.build(rocket).terms(0.2, 1e6)
    assert terms.stagnation == pytest.approx(0.0, abs=1e-12)
    base_area = math.pi * r**2 + math.pi * (R**2 - r**2) + math.pi * r**2
    assert terms.base == pytest.approx((0.12 + 0.13 * 0.2**2) * base_area / (math.pi * R**2), rel=1e-6)



def test_a_motor_in_a_pods_tube_is_held_by_that_tube():
    """The Centuri's sustainer by itself: its motor sits in the pod's tube (ST-730: 9.6393 mm radius, 0.5588 mm wall
    in the file), the pod's mount. It was checked against the bore of the body tube around the pod (ST-8157, 22 mm)
    and called loose "with no motor mount"."""
    from windtunnel.plausibility.motor_mount import motor_fit
    rocket = load(CENTURI, stage=1)
    assert rocket.motor.bore == pytest.approx(2 * (0.0096393 - 0.0005588), rel=1e-6)
    (fit,) = motor_fit(rocket)
    assert fit.status == "pass" and "motor mount's bore" in fit.message, fit.message


def test_an_inline_pod_flush_behind_the_tail_hides_behind_it_too(tmp_path):
    """getPreviousSymmetricComponent gives a pod on the axis its parent tube wherever the pod starts behind the
    tube's front, so one flush behind the body's aft end (a 9.5 mm pod on a 12.5 mm tube) has no blunt face either:
    it was counted as one, the pressure drag of a flat 19 mm disc added."""
    from windtunnel.flight import drag
    path = tmp_path / "pods.ork"
    path.write_text(sparse_xml(POD.format(count=1, offset=0.0).replace("'bottom'>0.0<", "'bottom'>0.08<")),
                    encoding="utf-8")
    rocket = load(path)
    assert rocket.pods[0].body[0].x0 == pytest.approx(rocket.body[-1].x1)
    assert drag.build(rocket).terms(0.2, 1e6).stagnation == pytest.approx(0.0, abs=1e-12)

@pytest.mark.parametrize("count,offset,fired", [(1, 0.0, "C6"), (2, 0.025, "2×C6"), (1, 0.025, None)])
def test_a_pod_sets_motor_is_its_stages(tmp_path, count, offset, fired):
    """OpenRocket's FlightConfiguration fires every mount of the stage, a pod's too: on the axis, or several pods
    evenly spaced, their thrusts add up along it (a cluster, masses × count). One pod off the axis pushes the rocket
    sideways: counted as mass, the verdict incomplete. Before, the motor in a pod's body tube was not read at all:
    a verdict given for a rocket without its motor's mass."""
    path = tmp_path / "pods.ork"
    path.write_text(sparse_xml(POD.format(count=count, offset=offset)), encoding="utf-8")
    rocket = load(path)
    c6 = 0.0231                                             # Estes C6's loaded mass (the bundled curve)
    if fired:
        assert rocket.motor.motor.designation == fired and rocket.motor.count == count
        assert rocket.motor.motor.total_mass == pytest.approx(count * c6, rel=0.02)
        assert rocket.motor.x_aft == pytest.approx(0.4)     # the pods' aft end, flush with the body's
        assert not rocket.incomplete
    else:
        assert rocket.motor is None and analyze(rocket).verdict == "incomplete"
        assert any("25 mm off the axis" in r for r in rocket.incomplete)
        (parts,) = [m for m in rocket.masses if m.name == "Pods parts"]
        assert parts.mass > c6 * 0.98                        # its motor is in the CG, as mass


def test_every_command_runs_on_the_centuri(tmp_path, run_cli):
    for args in [("analyze",), ("analyze", "--json"), ("analyze", "--all-configs"), ("fly", "--all-configs"),
                 ("pivot",), ("export", "-o", tmp_path / "c.stl")]:
        code, out, err = run_cli(*args, CENTURI)
        assert code == 0 and "Traceback" not in err, (args, err)
    code, out, err = run_cli("export", "-o", tmp_path / "c.toml", CENTURI)    # the massless Gap tube
    assert code == 2 and err.count("\n") == 1 and "'Gap'" in err and "wall of 0 mm" in err



def test_many_single_fin_sets_are_one_warning_naming_them():
    # The Centuri's fins are single-fin sets (each its own colour), four at 90° at each station: a 4-fin cross each,
    # lifting alike at every roll, once warned "12 fin sets of fewer than three fins ...: none gives a restoring
    # force in its own plane" (find_odd 4). Two opposite fins of each left: one warning for them all, not one each.
    import dataclasses
    from windtunnel import analyze, load
    rocket = load(CENTURI)
    assert not [w for w in analyze(rocket).warnings if "restoring force" in w]

    def pair(fins):   # the first fin of each station and the one opposite it
        first: dict = {}
        for f in fins:
            first.setdefault(f.x_root_le, f)
        apart = [abs(f.roll - first[f.x_root_le].roll) for f in fins]
        return tuple(f for f, d in zip(fins, apart) if d < 1e-6 or abs(d - math.pi) < 1e-6)
    halved = dataclasses.replace(rocket, fins=pair(rocket.fins),
                                 pods=tuple(dataclasses.replace(p, fins=pair(p.fins)) for p in rocket.pods))
    few = [f for f in list(halved.fins) + [f for pod in halved.pods for f in pod.fins] if f.count < 3]
    assert len(few) > 1
    said = [w for w in analyze(halved).warnings if "restoring force" in w]
    assert len(said) == 1
    assert said[0].startswith(f"{len(few)} fin sets") and all(f.name in said[0] for f in few)


NEVER = """<?xml version="1.0" encoding="utf-8"?>
<openrocket version="1.4" creator="written here after a team's OpenRocket 15.03 design">
  <rocket><name>Dual deploy</name>
    <subcomponents><stage><name>Sustainer</name><subcomponents>
      <nosecone><name>Nose</name><length>0.3</length><shape>ogive</shape><aftradius>0.04</aftradius>
        <subcomponents><parachute><name>Spare</name><diameter>0.3</diameter><deployevent>never</deployevent>
        </parachute></subcomponents></nosecone>
      <bodytube><name>Body</name><length>1.0</length><radius>0.04</radius>
        <subcomponents>
          <parachute><name>Main</name><diameter>1.5</diameter><deployevent>altitude</deployevent>
            <deployaltitude>150</deployaltitude></parachute>
          <parachute><name>Drogue</name><diameter>0.6</diameter><deployevent>apogee</deployevent></parachute>
          <trapezoidfinset><name>Fins</name><fincount>4</fincount><rootchord>0.15</rootchord><tipchord>0.06</tipchord>
            <height>0.08</height><sweeplength>0.08</sweeplength></trapezoidfinset>
          <innertube><name>Mount</name><length>0.3</length><outerradius>0.0205</outerradius><thickness>0.001</thickness>
            <motormount><motor configid="c1"><manufacturer>Cesaroni</manufacturer><designation>H123</designation>
              <delay>0</delay></motor></motormount></innertube>
        </subcomponents></bodytube>
    </subcomponents></stage></subcomponents>
  </rocket>
</openrocket>
"""


def test_a_parachute_that_never_deploys_does_not_end_the_climb(tmp_path):
    """OpenRocket's DeploymentConfiguration "never": packed and carried, never opened (a team's 15.03 file kept a
    spare 0.3 m chute so, beside an apogee drogue and an altitude main, on a motor of delay 0). Before, "never" read
    as the motor's ejection, so the charge at burnout cut the climb (the team's O3400 flight: 2.7 km, not 9.9 km)."""
    from windtunnel.flight.trajectory import fly
    path = tmp_path / "dual.ork"
    path.write_text(NEVER, encoding="utf-8")
    rocket = load(path)
    assert (rocket.recovery.diameter, rocket.recovery.deploy) == (1.5, "altitude")
    assert (rocket.drogue.diameter, rocket.drogue.deploy) == (0.6, "apogee")
    assert any(w.startswith("Spare: deploys never") for w in rocket.warnings)
    flight = fly(rocket)
    assert flight.ejection.time == pytest.approx(flight.apogee.time, abs=0.05)
    assert flight.ejection.time > flight.burnout.time + 2


@pytest.mark.parametrize("event", ["lowerstageseparation", " lowerstageseparation\n"])
def test_a_device_waiting_for_a_stage_below_that_is_not_there_never_opens(tmp_path, event):
    """OpenRocket's DeployEvent.LOWER_STAGE_SEPARATION opens a device when the stage below its own separates: a
    single-stage rocket's never does (before, any event not known here was read as the motor's ejection)."""
    path = tmp_path / "lss.ork"
    path.write_text(NEVER.replace("<deployevent>apogee</deployevent>", f"<deployevent>{event}</deployevent>"),
                    encoding="utf-8")
    rocket = load(path)
    assert rocket.drogue is None and rocket.recovery.diameter == 1.5   # the main alone, at its altitude
    assert any(w.startswith("Drogue: deploys when the stage below separates, but no stage is below it: it never "
                            "opens") for w in rocket.warnings)


def test_a_fall_under_devices_set_never_to_open_names_them(tmp_path):
    """Every device set "never": the descent check said "No recovery device", though the user fitted three."""
    from windtunnel.checks import assess
    path = tmp_path / "never.ork"
    path.write_text(NEVER.replace("<deployevent>apogee</deployevent>", "<deployevent>never</deployevent>")
                    .replace("<deployevent>altitude</deployevent>", "<deployevent>never</deployevent>"),
                    encoding="utf-8")
    rocket = load(path)
    assert rocket.recovery is None and set(rocket.unopened) == {"Spare", "Main", "Drogue"}
    descent = next(c for c in assess(analyze(rocket)).checks if c.name == "descent_rate")
    assert descent.status == "fail" and "never open (its deployment event)" in descent.message
    assert "No recovery device" not in descent.message and "'Main'" in descent.message


@pytest.mark.parametrize("event, words", [
    ("launch", "'launch' opens it on the pad: not flown here"),
    ("apog\u00e9e", "'apog\u00e9e' is not an OpenRocket deployment event (ejection, apogee, altitude, "),
    # OpenRocket reads only the exact name (DocumentConfig.findEnum), and would open it at its ejection default
    ("APOGEE", "'APOGEE' is not an OpenRocket deployment event"),
])
def test_a_deployment_event_not_flown_is_one_line(tmp_path, run_cli, event, words):
    path = tmp_path / "event.ork"
    path.write_text(NEVER.replace("<deployevent>apogee</deployevent>", f"<deployevent>{event}</deployevent>"),
                    encoding="utf-8")
    code, _, err = run_cli("analyze", path)
    assert code == 2 and f"{path}: Drogue.deployevent: {words}" in err, err


def test_a_saved_flight_in_other_air_is_said(tmp_path, run_cli):
    """An OpenRocket 15.03 file (tpowell11/openrocket-to-scad) flew its stored simulation in an extended ISA of
    1330 hPa at sea level: 31 % denser air than the standard day, and ours, which flies the standard day, came out
    14 % above its apogee (+1.9 % in its air). The flight says so, once, as it says another rod or site."""
    sims = ("<simulations><simulation status='uptodate'><name>Humid day</name><conditions><configid>c1</configid>"
            "<launchrodlength>1.0</launchrodlength><launchaltitude>0</launchaltitude><atmosphere model='extendedisa'>"
            "<basetemperature>285.9</basetemperature><basepressure>{p}</basepressure></atmosphere></conditions>"
            "</simulation></simulations>")
    for pressure, said in ((133000.0, True), (101400.0, False)):
        path = tmp_path / "air.ork"
        path.write_text(NEVER.replace("<name>Dual deploy</name>", "<name>Dual deploy</name><motorconfiguration "
                                      "configid='c1' default='true'/>")
                        .replace("</rocket>", "</rocket>" + sims.format(p=pressure)), encoding="utf-8")
        code, out, err = run_cli("fly", path)
        assert code == 0, err
        assert (out.count("1330 hPa at sea level") == 1) is said and ("standard 1013 hPa" in out) is said


def test_a_saved_flight_in_a_high_sites_own_air_is_not_called_other_air(tmp_path, run_cli):
    """OpenRocket's ExtendedISAModel(launch altitude, temperature, pressure) takes the pressure at the launch site,
    not at sea level: a 1500 m site at USSA76's 845.56 hPa there (its published table) is the standard day, and was
    called air of "846 hPa at sea level" against the standard 1013 hPa. 10 % above it is other air, said so."""
    sims = ("<simulations><simulation status='uptodate'><name>High site</name><conditions><configid>c1</configid>"
            "<launchrodlength>1.0</launchrodlength><launchaltitude>1500</launchaltitude><atmosphere "
            "model='extendedisa'><basetemperature>278.4</basetemperature><basepressure>{p}</basepressure>"
            "</atmosphere></conditions></simulation></simulations>")
    for pressure, said in ((84556.0, False), (1.1 * 84556.0, True)):
        path = tmp_path / "high.ork"
        path.write_text(NEVER.replace("<name>Dual deploy</name>", "<name>Dual deploy</name><motorconfiguration "
                                      "configid='c1' default='true'/>")
                        .replace("</rocket>", "</rocket>" + sims.format(p=pressure)), encoding="utf-8")
        code, out, err = run_cli("fly", path, "--site-altitude", "1500 m")
        assert code == 0, err
        assert ("extended ISA" in out) is said and ("930 hPa at its 1500 m site" in out) is said, out


def _without_first_points(tmp_path, drop: int, first_thrust: float | None = None):
    """The pods file (OpenRocket 24.12) with the first ``drop`` datapoints of every simulation removed (and the
    thrust of the first one left set to ``first_thrust``)."""
    import xml.etree.ElementTree as ET

    from windtunnel.inputs.ork import container
    root = container.parse(PODS)
    for branch in root.iter("databranch"):
        for point in branch.findall("datapoint")[:drop]:
            branch.remove(point)
        if first_thrust is not None:
            first, column = branch.find("datapoint"), branch.get("types").split(",").index("Thrust")
            values = first.text.split(",")
            values[column] = str(first_thrust)
            first.text = ",".join(values)
    path = tmp_path / f"cut{drop}.ork"
    path.write_bytes(ET.tostring(root))
    return path


def test_a_stored_thrust_that_starts_one_step_after_ignition_is_flown(tmp_path):
    """OpenRocket 23.09 stores no datapoint at ignition: its first is one time step later, already thrusting (a
    team's K400C file: 227.6 N at 0.01 s, then 438 N). That stored thrust was refused as not starting from zero, so
    a motor no bundled curve has (the K400C; here the pods file's Quest C12) had no mass and no flight: "incomplete".
    The ignition instant is put back (zero thrust, as a RASP curve starts): the pods file with its t = 0 rows
    removed flies as the whole file does (OpenRocket's stored apogee within 1 %, the same as the whole file)."""
    from windtunnel.flight.trajectory import Launch, fly
    whole, cut = load(PODS, config="4"), load(_without_first_points(tmp_path, 1), config="4")
    assert cut.motor is not None and "flown with the thrust OpenRocket stored" in " ".join(cut.warnings)
    assert cut.motor.motor.total_impulse == pytest.approx(whole.motor.motor.total_impulse, rel=1e-9)
    assert cut.motor.motor.total_mass == pytest.approx(whole.motor.motor.total_mass, abs=5e-4)   # stored to 1 g
    stored = next(float(s.find("flightdata").get("maxaltitude")) for s in container_sims(PODS)
                  if s.findtext("conditions/configid") == _config_id(PODS, 4))
    apogee = fly(cut, Launch(rail_length=1.0)).apogee.altitude
    assert apogee == pytest.approx(fly(whole, Launch(rail_length=1.0)).apogee.altitude, rel=2e-3)
    assert apogee == pytest.approx(stored, rel=0.01)


def test_a_stored_thrust_lit_late_in_its_first_step_is_flown(tmp_path):
    # A team's AeroTech O5500 (OpenRocket 23.09): 21 N at 0.01 s, 1236 N at 0.02 s, the rise starting just before
    # its first point; here the C12's first point (8 ms) so nearly zero that its rise meets zero 0.02 ms before it.
    cut = load(_without_first_points(tmp_path, 1, first_thrust=0.002), config="4")
    assert cut.motor is not None and "flown with the thrust OpenRocket stored" in " ".join(cut.warnings)


def test_a_stored_thrust_that_starts_on_its_plateau_is_not_flown_from_zero(tmp_path):
    # A record whose first rows are lost up to the C12's plateau (10.4 N at 0.061 s, falling) has lost part of the
    # burn: no curve from ignition, still refused (the motor is not bundled: incomplete).
    cut = load(_without_first_points(tmp_path, 12), config="4")
    assert cut.motor is None and analyze(cut).verdict == "incomplete"


def container_sims(path):
    from windtunnel.inputs.ork import container
    return list(container.parse(path).find("simulations"))


def _config_id(path, number):
    from windtunnel.inputs.ork import container
    return container.parse(path).find("rocket").findall("motorconfiguration")[number - 1].get("configid")


def _renamed_columns(tmp_path, names: dict, name: str):
    """The pods file with its stored flights' column names replaced by ``names`` (English → another language)."""
    import xml.etree.ElementTree as ET

    from windtunnel.inputs.ork import container
    root = container.parse(PODS)
    for branch in root.iter("databranch"):
        branch.set("types", ",".join(names.get(t, t) for t in branch.get("types").split(",")))
    path = tmp_path / name
    path.write_bytes(ET.tostring(root))
    return path


def test_stored_flights_saved_by_a_portuguese_openrocket_are_read(tmp_path):
    """OpenRocket names a databranch's columns in the language it ran in (a Brazilian team's 24.12 file: "Tempo",
    "Impulso", "Localização do CP", …, OpenRocket's messages_pt.properties). Read by the English names only, the
    comparison said the file "stores no simulation data" and the Quest C12, no bundled curve, was not flown
    (incomplete). With the pods file's columns so renamed, both are what they are in English."""
    from windtunnel.inputs.ork import compare_with_openrocket
    from windtunnel.inputs.ork.columns import READ, TRANSLATIONS
    path = _renamed_columns(tmp_path, dict(zip(READ, TRANSLATIONS["pt"])), "pt.ork")
    whole, pt = load(PODS, config="4"), load(path, config="4")
    assert pt.motor is not None and pt.motor.motor.total_impulse == pytest.approx(whole.motor.motor.total_impulse)
    ours, theirs = (compare_with_openrocket(analyze(r), "4").extras["openrocket"] for r in (pt, whole))
    assert ours is not None and ours["openrocket"] == theirs["openrocket"]


def test_stored_flights_in_a_language_not_read_are_said_to_be(tmp_path):
    # Swedish names (OpenRocket ships no Swedish): no comparison, and not "stores no simulation data", which it does.
    from windtunnel.inputs.ork import compare_with_openrocket
    path = _renamed_columns(tmp_path, {"Time": "Tid", "CP location": "Tryckcentrum", "Thrust": "Dragkraft"}, "sv.ork")
    (line,) = compare_with_openrocket(analyze(load(path, config="1")), "1").extras["openrocket_lines"]
    assert "in a language windtunnel does not read" in line and "'Tid'" in line


def test_a_saved_flights_hot_day_is_said_and_its_option_flies_it(tmp_path, run_cli):
    """A saved run in an extended ISA of 35 °C (308.15 K, OpenRocket's <basetemperature> at the launch site) on a
    1500 m site was flown at 15 °C with no word: the notes named the rod and site but not the air, and following the
    site's note flew the standard day's 5.3 °C there. Now the temperature is noted too, and the options the notes
    give fly the saved run's own site and air (no note left); a run at its site's standard temperature is not
    noted."""
    sims = ("<simulations><simulation status='uptodate'><name>Hot day</name><conditions><configid>c1</configid>"
            "<launchrodlength>1.0</launchrodlength><launchaltitude>1500</launchaltitude><atmosphere "
            "model='extendedisa'><basetemperature>{t}</basetemperature><basepressure>84556</basepressure>"
            "</atmosphere></conditions></simulation></simulations>")
    path = tmp_path / "hot.ork"
    for kelvin, said in ((308.15, True), (278.4, False)):
        path.write_text(NEVER.replace("<name>Dual deploy</name>", "<name>Dual deploy</name><motorconfiguration "
                                      "configid='c1' default='true'/>")
                        .replace("</rocket>", "</rocket>" + sims.format(t=kelvin)), encoding="utf-8")
        code, out, err = run_cli("fly", path, "--json")
        assert code == 0, err
        notes = json.loads(out)["notes"]
        assert any('--site-altitude "1500 m"' in n for n in notes), notes
        assert any('flew in 35.0 °C' in n and '--temperature "35 C"' in n for n in notes) is said, notes
    path.write_text(path.read_text(encoding="utf-8").replace("278.4", "308.15"), encoding="utf-8")
    code, out, err = run_cli("fly", path, "--json", "--site-altitude", "1500 m", "--temperature", "35 C")
    assert code == 0, err
    flown = json.loads(out)
    assert flown["notes"] == [] and flown["conditions"]["ground_temperature_c"] == pytest.approx(308.15 - 273.15)


def test_a_saved_negative_rod_angle_is_a_tilt_to_the_other_side(tmp_path, run_cli):
    """OpenRocket's launch rod angle is signed (its GUI takes ±60°; SimulationStatus rotates the rod by it), a
    negative one leaning the rod away from its direction, the wind's by default. A saved −10° was dropped as
    implausible: no note, where +10° is noted (the simple rocket deploys at 13.7 m/s off a 10° rod, 9.6 vertical),
    and --compare flew a rail at "-10° from vertical". Now it is the 10° tilt leaning downwind: noted with its
    --angle and the side it leans (as a rod pointed north of its own, not into the wind), and flown beside
    OpenRocket's towards the bearing opposite the wind's."""
    from windtunnel.inputs.ork import container
    from windtunnel.inputs.ork.stored_flight import stored_launch
    sims = ("<simulations><simulation status='uptodate'><name>Tilted</name><conditions><configid>c1</configid>"
            "<launchrodlength>1.0</launchrodlength><launchintowind>{into}</launchintowind>"
            "<launchrodangle>{a}</launchrodangle><launchroddirection>{d}</launchroddirection>"
            "<windaverage>2.0</windaverage><winddirection>1.5707963267948966</winddirection>"
            "</conditions></simulation></simulations>")
    wind_from = math.degrees(1.5707963267948966)   # OpenRocket's wind direction: where it blows from, 90°
    path = tmp_path / "tilted.ork"
    for into, saved, direction, leans in (("true", "-10.0", "90.0", (wind_from + 180.0) % 360.0),
                                          ("true", "10.0", "90.0", None), ("false", "10.0", "0.0", 0.0)):
        path.write_text(NEVER.replace("<name>Dual deploy</name>", "<name>Dual deploy</name><motorconfiguration "
                                      "configid='c1' default='true'/>")
                        .replace("</rocket>", "</rocket>" + sims.format(into=into, a=saved, d=direction)),
                        encoding="utf-8")
        code, out, err = run_cli("fly", path, "--json")
        assert code == 0, err
        notes = json.loads(out)["notes"]
        assert any("a rod 10° from vertical" in n and "--angle 10 " in n for n in notes), notes
        assert any("not into its wind" in n for n in notes) is (leans is not None), notes
        assert leans is None or any(f"leaning towards {leans:.0f}°" in n for n in notes), notes
        launch = stored_launch(container.parse(path).find("simulations/simulation"))[0]
        assert launch.angle == pytest.approx(math.radians(10.0))
        assert launch.bearing == (None if leans is None else pytest.approx(leans)), launch
