"""Tester motors' findings (2026-12-16): `fly --motor` on an OpenRocket cluster flew one motor where `analyze
--motor` and the file's own configuration fly the cluster."""
import json

import pytest

from test_ork_components import MOUNT, nose, ork_xml, tube

DOUBLE = ("<innertube><name>MMT</name><axialoffset method='bottom'>0</axialoffset>"
          "<material type='bulk' density='700'>P</material><length>0.07</length><outerradius>0.0095"
          "</outerradius><thickness>0.0005</thickness><clusterconfiguration>double</clusterconfiguration>"
          + MOUNT.format(overhang=0, designation="C6", delay="5") + "</innertube>")


def _fly(run_cli, *args) -> dict:
    code, out, err = run_cli("fly", *args, "--json")
    assert code == 0, err
    return json.loads(out)


def test_fly_motor_on_a_cluster_flies_every_tube_of_it(run_cli, tmp_path):
    # two C6 tubes in a 50 mm body: its own C6-5 flies "2×C6" (17.6 N·s), as `analyze --motor C6-5` loads it;
    # `fly --motor C6-5` flew one C6 (8.8 N·s, 23 g) to about half the apogee, its best delay that weaker rocket's
    from windtunnel import load
    from windtunnel.motor_choice import with_motor
    from windtunnel.inputs.motors import find
    path = tmp_path / "double.ork"
    path.write_text(ork_xml(nose() + tube(children=DOUBLE, radius="0.025")), encoding="utf-8")
    own = load(path).motor
    a8, _ = find("A8-3")
    given = with_motor(load(path), a8, 3.0).motor
    assert (own.count, given.count, given.motor.designation) == (2, 2, "2×A8")
    assert given.motor.total_impulse == pytest.approx(2 * a8.total_impulse)
    assert given.motor.total_mass == pytest.approx(2 * a8.total_mass)
    flown = _fly(run_cli, path, "--motor", "C6-5", "--method", "point")["motor"]
    assert flown["designation"] == "2×C6" and flown["total_impulse"] == pytest.approx(own.motor.total_impulse)


RSE = ('<engine-database><engine-list><engine code="X10" mfg="Test" dia="18" len="70" initWt="22" propWt="10" '
       'delays="5" Type="single-use"><data>{points}</data></engine></engine-list></engine-database>')


def _rse(*points) -> str:
    return RSE.format(points="".join(f'<eng-data t="{t}" f="{f}"/>' for t, f in points))


def test_an_rse_point_before_ignition_is_refused_as_an_eng_one_is():
    # (-0.5 s, 10 N), (0.5 s, 10 N), (1 s, 0) was listed as 12.5 N·s, class D, "burn 1.00 s, average 12.5 N" over a
    # 10 N peak, and flown from 0 s with 10 N already on: the flight had 7.5 N·s of the impulse every number used
    from windtunnel.errors import InputError
    from windtunnel.inputs.motors import parse_eng
    from windtunnel.inputs.rse import parse_rse
    with pytest.raises(InputError) as error:
        parse_rse(_rse((-0.5, 10), (0.5, 10), (1.0, 0)), "neg.rse")
    assert error.value.field == "engine X10 data point 1" and "-0.5 s is before ignition" in error.value.message
    with pytest.raises(InputError, match="before ignition"):
        parse_eng("X10 18 70 5 0.010 0.022 Test\n-0.5 10\n0.5 10\n1.0 0\n", "neg.eng")
    assert parse_rse(_rse((0.0, 0), (0.5, 10), (1.0, 0)), "ok.rse")[0].total_impulse == pytest.approx(5.0)


@pytest.mark.parametrize("kind", ["eng", "rse"])
def test_a_curve_running_on_at_zero_thrust_burns_out_where_its_thrust_ends(kind):
    # an Estes C6-like curve with zero points on to 3 s (a test stand's export): "burn 3.00 s, average 2.9 N" and
    # its 5 s charge fired at 8.00 s, not 6.86 s after a burnout at 1.86 s
    from windtunnel.inputs.motors import parse_eng
    from windtunnel.inputs.rse import parse_rse
    points = [(0.1, 14.0), (0.3, 5.0), (1.8, 4.5), (1.86, 0.0), (2.0, 0.0), (2.5, 0.0), (3.0, 0.0)]
    if kind == "eng":
        text = "C6 18 70 5 0.0108 0.0231 Test\n" + "".join(f"{t} {f}\n" for t, f in points)
        tailed, closed = parse_eng(text, "t.eng")[0], parse_eng(text.replace("2.0 0.0\n2.5 0.0\n3.0 0.0\n", ""))[0]
    else:
        tailed, closed = parse_rse(_rse(*points), "t.rse")[0], parse_rse(_rse(*points[:4]), "c.rse")[0]
    assert tailed.burn_time == closed.burn_time == pytest.approx(1.86)
    assert tailed.total_impulse == pytest.approx(closed.total_impulse)
    assert tailed.average_thrust == pytest.approx(closed.average_thrust)
    (note,) = tailed.notes
    assert "goes on at zero thrust after its burnout (zero from 1.86 s to its last point at 3 s)" in note
    assert not closed.notes


@pytest.mark.parametrize("typed,meant", [("Quest A3", "Quest A3T"), ("Quest A3-4", "Quest A3T-4"),
                                         ("Quest B6-4", "Quest B6Q-4")])
def test_a_near_name_keeps_the_maker_it_was_typed_with(typed, meant):
    # "Quest A3": "did you mean A3T?", and A3T typed back flew the Estes A3T (2.22 N·s, 1.01 s), not Quest's (1.67
    # N·s, 2.10 s)
    from windtunnel.inputs.motors import find, not_found
    with pytest.raises(KeyError) as error:
        find(typed)
    assert f"did you mean {meant}?" in not_found(error.value, typed)
    assert find(meant)[0].manufacturer == "Quest"


def test_a_motor_file_in_the_other_format_is_said_to_be_one(tmp_path):
    # an .rse's XML named .eng read "line 1: expected a RASP header … got '<engine-database>'", a RASP file named .rse
    # "XML: not a RockSim engine file (not well-formed (invalid token): line 1, column 0)"
    from windtunnel.errors import InputError
    from windtunnel.inputs.motor_file import load
    eng = "; a C6-like\nC6 18 70 5 0.0108 0.0231 Test\n0.1 14.0\n0.3 5.0\n1.8 4.5\n1.86 0.0\n"
    for name, text, said in (("x.eng", _rse((0.0, 0), (0.5, 10), (1.0, 0)), "is a RockSim .rse file (XML), not a RASP "
                              ".eng file: name it x.rse"),
                             ("y.rse", eng, "is a RASP .eng file, not a RockSim .rse file: name it y.eng")):
        (tmp_path / name).write_text(text, encoding="utf-8")
        with pytest.raises(InputError) as error:
            load(tmp_path / name)
        assert error.value.message == said
    (tmp_path / "z.rse").write_text("<engine-database><engine-list/></engine-database>", encoding="utf-8")
    with pytest.raises(InputError, match="no <engine> found"):
        load(tmp_path / "z.rse")


def test_an_adjustable_delay_in_a_files_delays_field_is_read_as_its_seconds():
    # a header "H128W 29 194 6-10-14A …" was listed with 6, 10 s (its 14 s dropped unsaid), and "14A" alone was
    # refused as "not a list of delays"
    from windtunnel.inputs.delays import read_delays
    assert read_delays("6-10-14A", "x.eng", "delays") == ("6", "10", "14")
    assert read_delays("4,7,10A", "x.rse", "delays") == ("4", "7", "10")
    assert read_delays("14A", "x.eng", "delays") == ("14",)
    assert read_delays("S-M-L", "x.eng", "delays") == ("S", "M", "L")
