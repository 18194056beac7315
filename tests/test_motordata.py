"""What motor files state of their own numbers, and the words about delays (tester "recheck12"): a curve drawn to its
certification's burn time was cut again at NFPA 1125's 5 %, so a 2.77 kg rocket on an I65W (the NAR's 76.3 N, 2.8:1)
read GO at 89 N and the Roadrunner G80 (80.2 N) a high-power motor at 87 N; a RASP header's "P" beside "C6-0" or
"B4-4" made the single-use Estes C6 and B4 "sold plugged"; a reload's delay between its kits was called one no motor
can be drilled to; --delay '' did not say P is taken."""
import json

import pytest

from conftest import EXAMPLES, ROOT
from windtunnel.errors import InputError
from windtunnel.inputs import motor_file, motors
from windtunnel.inputs.motors import parse_eng
from windtunnel.inputs.rse import parse_rse
from windtunnel.sided import sided as over   # (safety_code.over, made every check's)

DATA = ROOT / "tests" / "data" / "motordata"
ALPHA = EXAMPLES / "alpha.toml"
DRAWN = ("The total impulse, peak thrust, average thrust and burn time are the same as the averaged static test data "
         "on the NAR web site in the certification file.")   # wRASP's sentence
# 100 N from 0.05 s to 1 s, then a tail: 5 % of the peak is crossed at 0.0025 s and at 1.7 s, the curve ends at 2.1 s
POINTS = ((0.0, 0.0), (0.05, 100.0), (1.0, 100.0), (1.2, 10.0), (2.0, 2.0), (2.1, 0.0))
IMPULSE = sum((t1 - t0) * (f0 + f1) / 2 for (t0, f0), (t1, f1) in zip(POINTS, POINTS[1:]))


def _rse(comment: str = "", **header) -> str:
    stated = {"avgThrust": f"{IMPULSE / 2.1:.3f}", "burn-time": "2.1", "Itot": f"{IMPULSE:.2f}", **header}
    attributes = " ".join(f'{k}="{v}"' for k, v in stated.items() if v is not None)
    data = "".join(f'<eng-data t="{t}" f="{f}"/>' for t, f in POINTS)
    return (f'<engine-database><engine-list><engine code="G99" mfg="AT" dia="29." len="124." initWt="120." '
            f'propWt="60." delays="4,7" Type="single-use" {attributes}><comments>{comment}</comments><data>{data}'
            "</data></engine></engine-list></engine-database>")


def _check(run_cli, *args) -> dict:
    code, out, err = run_cli("analyze", *args, "--json")
    assert code == 0, err
    return json.loads(out)


def test_a_curve_drawn_to_its_certifications_burn_time_is_not_cut_again(run_cli):
    """hpr54b.toml: the I65W's .rse curve, drawn to the NAR's 630.5 N·s and 8.26 s, cut again at 5 % of its peak
    averaged 89 N, 3.3:1 (GO); the NAR's 76.3 N is 2.8:1, which its certification test's curve gives by NFPA 1125."""
    data = _check(run_cli, DATA / "hpr54b.toml")
    check = next(c for c in data["checks"] if c["name"] == "liftoff_weight")
    assert check["status"] == "fail" and check["value"] == pytest.approx(2.81, abs=0.01), check
    assert "The I65W averages 76 N, 2.8 times the 2.77 kg" in check["message"] and data["ready"] == "no-go"
    flown = motors.find("I65W")[0]
    assert flown.stated_burn == 8.26 and flown.certified_average_thrust == pytest.approx(76.33, abs=0.01)
    test_stand = motor_file.load("AeroTech_I65_1.eng")   # the same motor's certification test (TMT, 1997)
    assert test_stand.stated_burn is None and test_stand.certified_average_thrust == pytest.approx(76.3, abs=0.1)


def test_the_roadrunner_g80_is_the_model_rocket_motor_its_file_states(run_cli):
    """Roadrunner_G80.rse states the NAR's 80.21 N (1.31 s); cut again at 5 %, its curve read 87 N: a high-power
    rocket needing Level 1."""
    found = _check(run_cli, EXAMPLES / "big_vonkarman.toml", "--motor", "G80R")["safety_code"]
    assert found["rocket_class"] == "model" and found["carried_motors"][0]["average_thrust"] == \
        pytest.approx(80.21, abs=0.01), found


def test_an_rse_header_is_the_certifications_only_where_its_comments_say_so():
    """RockSim's avgThrust is its program's impulse over the curve's last time in every thrustcurve.org .rse (the
    Cesaroni I100's 70 N for the 99 N its certification test's curve gives): without wRASP's sentence the curve is
    cut by NFPA 1125; with it the burn time stated is taken."""
    plain = parse_rse(_rse())[0]
    assert plain.stated_burn is None and plain.nfpa_burn_time == pytest.approx(1.6975)
    assert plain.certified_average_thrust == pytest.approx(IMPULSE / 1.6975)
    drawn = parse_rse(_rse(DRAWN))[0]
    assert drawn.stated_burn == 2.1 and drawn.certified_average_thrust == pytest.approx(IMPULSE / 2.1)
    assert parse_rse(_rse(DRAWN, **{"burn-time": None}))[0].stated_burn == 2.1   # none given: the curve's end


@pytest.mark.parametrize("header, said", [
    ({"avgThrust": f"{10 * IMPULSE / 2.1:.1f}"}, "an average thrust of 540"),   # a decimal slip
    ({"burn-time": "21"}, "a burn time of 21 s"),
    ({"burn-time": "0"}, "a burn time of 0 s"),
    ({"avgThrust": "-118"}, "an average thrust of -118 N")])
def test_a_stated_burn_that_contradicts_its_curve_is_refused(header, said):
    """A stated number its curve cannot give decides a go / no-go (the lift-off weight, a model rocket's 80 N), and
    which of the two is the slip cannot be told: refused, naming both; the bundled catalogue leaves it out."""
    with pytest.raises(InputError, match="its comments say its numbers are its certification's") as exc:
        parse_rse(_rse(DRAWN, **header))
    assert said in str(exc.value) and "over NFPA 1125's 1.7 s" in str(exc.value), exc.value
    refused = []
    with pytest.raises(InputError):
        parse_rse(_rse(DRAWN, **header), strict=False, refused=refused)
    assert [name for name, _ in refused] == ["G99"]


def test_an_eng_drawn_to_its_certification_ends_at_its_burn_time():
    """wRASP's sentence in a RASP file's comments (the bundled Estes .eng files, 99 motors of the database) is of the
    motor below it only."""
    text = (f";{DRAWN[:60]}\n;{DRAWN[60:]}\nG99 29 124 4-7 0.06 0.12 AT\n"
            + "".join(f"{t} {f}\n" for t, f in POINTS[1:])
            + "G98 29 124 4-7 0.06 0.12 AT\n" + "".join(f"{t} {f}\n" for t, f in POINTS[1:]))
    drawn, plain = parse_eng(text)
    assert drawn.stated_burn == 2.1 and drawn.certified_average_thrust == pytest.approx(IMPULSE / 2.1)
    assert plain.stated_burn is None and plain.certified_average_thrust == pytest.approx(IMPULSE / 1.6975)
    assert motor_file.load("Estes_C6.eng").stated_burn == pytest.approx(1.86)


def test_a_number_beside_its_limit_is_shown_to_the_side_it_is_on(run_cli, tmp_path):
    """"averages 84 N (over 80 N)" of a G80 at 84.1 N, where one named G80 may average 84 N."""
    assert (over(84.1, 84.0), over(80.21, 80.0), over(499.4, 80.0), over(1.5004, 1.5, 2)) == \
        ("84.1", "80.2", "499", "1.5004")
    assert over(79.0, 80.0) == "79"
    assert (over(2.96, 3.0, 1), over(2.9999, 3.0, 1), over(3.0, 3.0, 1)) == ("2.96", "2.9999", "3.0")   # (a ratio
    # under the lift-off weight's 3 was shown "3.0" beside "≥ 3")
    g80 = tmp_path / "G80.eng"   # flat at 84.65 N: 84.1 N over NFPA 1125's burn
    g80.write_text("G80 29 124 4-7-10 0.05 0.1 AT\n0.01 84.65\n1.39 84.65\n1.4 0\n", "utf-8")
    average = motor_file.load(g80).certified_average_thrust
    assert 84.05 < average < 84.15
    data = _check(run_cli, EXAMPLES / "big_vonkarman.toml", "--motor", g80)
    message = next(c for c in data["checks"] if c["name"] == "safety_code")["message"]
    assert "the G80 averages 84.1 N (over 80 N, more than the 5 % a measured curve strays)" in message, message


@pytest.mark.parametrize("header, delays", [("C6-0 18 70 P", ("0",)), ("B4-4 18 70 P", ("4",)),
                                            ("B4-4 18 70 100", ("4",)), ("B4 18 70 P", ("P",)),
                                            ("K1000T-P 18 70 P", ("P",)), ("C6-0 18 70 0-P", ("0", "P"))])
def test_a_rasp_headers_p_beside_a_named_delay_is_that_delay(header, delays):
    """thrustcurve.org's Estes_C6.eng ("C6-0 18 70 P") and Estes_B4.eng ("B4-4 18 70 P") made the single-use C6 and
    B4 "sold plugged": a designation naming its own delay names it."""
    motor = parse_eng(f"{header} 0.0124 0.0227 E\n0.1 10\n1.0 5\n1.8 0\n")[0]
    assert motor.delays == delays


def test_the_single_use_estes_c6_and_b4_are_not_flown_plugged(run_cli, tmp_path):
    """`--motor B4-P`, `designation = "C6-P"` with its maker, a motor file's C6 flown with --delay P flew plugged with
    no word; refused as single-use, as D12-P is. (A bare "C6-P" is Klima's, sold plugged, flown with a warning that
    the Estes C6 is not.) The motor_charge advice no longer names an Estes "C6-P"."""
    for designation in ("C6", "B4"):
        assert "P" not in motors.find(f"Estes {designation}")[0].delays
    code, out, err = run_cli("fly", ALPHA, "--motor", "B4-P")
    assert code == 2 and "no bundled B4 is sold plugged" in err and "single-use" in err, err
    code, out, err = run_cli("fly", ALPHA, "--delay", "P")   # its file = "Estes_C6.eng"
    assert code == 2 and "the C6 is a single-use motor made with 0, 3, 5, 7 s delays, not plugged" in err, err
    design = tmp_path / "c6p.toml"
    design.write_text(ALPHA.read_text("utf-8").replace('file = "Estes_C6.eng"',
                                                       'designation = "C6-P"\nmanufacturer = "Estes"'), "utf-8")
    code, out, err = run_cli("analyze", design)
    assert code == 2 and "no Estes C6-P" in err, err
    code, out, err = run_cli("fly", ALPHA, "--motor", "C6-P")
    assert code == 0 and "warning: C6-P flies the Klima C6" in out and "is not sold plugged" in out, out
    code, out, err = run_cli("fly", ALPHA, "--motor", "C6-3", "--eject", "apogee")
    assert "fly a motor sold plugged" in out and "C6-P" not in out, out


def test_the_single_use_motors_sold_plugged_are_the_ones_their_files_say():
    """Of the single-use motors, those still offered plugged: the Estes A10-PT and Apogee E6-P (made so), and those
    whose .rse (and thrustcurve.org's .eng) write "P" as RockSim's 100 or 1000 s; none from a RASP header's "P"
    beside a named delay."""
    plugged = {(m.manufacturer, m.designation) for m in motors.library()
               if "P" in m.delays and m.case == "single-use"}
    assert plugged == {("Estes", "A10T"), ("Apogee", "E6"), ("Estes", "E9"), ("Estes", "D11"),
                       ("AeroTech", "I65W"), ("AeroTech", "J125W"), ("Ellis Mountain", "G37"),
                       ("Ellis Mountain", "J110"), ("Roadrunner", "F45R")}


def test_a_reloads_delay_between_its_kits_is_said_to_be_drilled(run_cli):
    """`--motor H128W --delay 11`: "only a reload's delay can be drilled shorter to it; a single-use motor's cannot",
    of a reload (its .rse's Type)."""
    code, out, err = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--motor", "H128W", "--delay", "11")
    assert code == 0 and "The H128W is made with 6, 10, 14 s delays, not 11 s: a reload, its 14 s delay can be " \
        "drilled shorter to it" in out, out
    code, out, err = run_cli("fly", ALPHA, "--delay", "4")
    assert "The C6 is made with 0, 3, 5, 7 s delays, not 4 s: a single-use motor's delay cannot be drilled" in out


def test_a_delay_that_is_no_time_says_p_is_taken_too(run_cli):
    code, out, err = run_cli("fly", ALPHA, "--delay", "")
    assert code == 2 and "'' is not a number with a unit (such as \"5 s\"), or P for a plugged motor" in err, err
    code, out, err = run_cli("fly", ALPHA, "--delay", "99")
    assert code == 2 and "or P" not in err, err


def test_every_maker_code_of_the_bundled_database_is_a_makers_name():
    """The database file's GM (Gorilla's curves, as GR_*.eng) and RTW (headed "RATT Works") were listed as makers of
    their own: `motors H186` showed the H186RT twice, as Gorilla Rocket Motors and as GM."""
    codes = {m.manufacturer for m in motors.library() if m.source.endswith("thrustcurve-database.eng")}
    assert not {"GM", "RTW"} & codes, codes
    assert {"Gorilla Rocket Motors", "RATT Works"} <= codes
