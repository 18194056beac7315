"""RASP .eng parsing and the bundled motor library."""
import json

import numpy as np
import pytest

from windtunnel.errors import InputError
from windtunnel.inputs import motor_file, motors
from windtunnel.inputs.files import is_number
from windtunnel.model import Motor

C6 = """; comment
C6 18 70 0-3-5-7 0.0108 0.0231 ES
0.5 10.0
1.0 10.0
1.5 0.0
"""


def test_parse_header_and_curve():
    m = motors.parse_eng(C6, "c6.eng")[0]
    assert (m.designation, m.manufacturer, m.delays) == ("C6", "Estes", ("0", "3", "5", "7"))
    assert (m.diameter, m.length) == pytest.approx((0.018, 0.070))
    assert m.time[0] == 0.0 and m.thrust[0] == 0.0      # the curve starts from zero thrust at t = 0
    # trapezoids: 0→0.5 s ramp to 10 N (2.5 N·s), 0.5→1 s at 10 N (5), 1→1.5 s ramp down (2.5)
    assert m.total_impulse == pytest.approx(10.0)
    assert m.burn_time == pytest.approx(1.5)
    assert m.average_thrust == pytest.approx(10.0 / 1.5)
    assert m.impulse_class == "C"


def test_propellant_burns_in_proportion_to_impulse():
    m = motors.parse_eng(C6)[0]
    assert m.mass_at(0.0) == pytest.approx(0.0231)
    assert m.mass_at(0.5) == pytest.approx(0.0231 - 0.0108 * 2.5 / 10)
    assert m.mass_at(1.0) == pytest.approx(0.0231 - 0.0108 * 7.5 / 10)
    assert m.mass_at(5.0) == pytest.approx(0.0231 - 0.0108)


@pytest.mark.parametrize("impulse, letter", [(0.3, "1/8A"), (0.5, "1/4A"), (1.0, "1/2A"), (2.0, "A"), (2.6, "B"),
                                             (9.9, "C"), (20, "D"), (40, "E"), (80, "F"), (160, "G"), (5000, "L")])
def test_impulse_class_letters(impulse, letter):
    """NFPA 1122/1127: A is 1.25–2.5 N·s and each letter doubles."""
    t = (0.0, 1.0, 2.0)
    m = Motor("x", "y", 0.018, 0.07, ("0",), 0.001, 0.01, t, (0.0, impulse, 0.0))
    assert m.impulse_class == letter


def test_library_lookup_with_delay():
    motor, delay = motors.find("C6-5")
    assert (motor.designation, motor.manufacturer, delay) == ("C6", "Estes", 5.0)
    assert motors.find("C6", "Quest")[0].manufacturer == "Quest"
    assert motors.split_designation("G80-P") == ("G80", None)
    with pytest.raises(KeyError):
        motors.find("C6-9")


def test_library_lookup_is_the_first_library_motor_of_the_designation():
    """``find`` (by its index of designations) gives what a scan of the whole library gives: the first motor
    whose designation without its delay matches, in any case and with spaces ignored (its curve; the delays
    offered are the motor's, test_a_motors_delays_are_the_products_not_one_files)."""
    library = motors.library()
    for asked in ("C6-5", "c6", "D12-3", "f 32-6", "M1939W", "1/2A6-2"):
        base = motors.split_designation(asked)[0].upper().replace(" ", "")
        first = next(m for m in library if motors.split_designation(m.designation)[0].upper() == base)
        found = motors.find(asked)[0]
        assert found.source == first.source and found.thrust is first.thrust, asked
    assert motors.of_base("NO SUCH") == ()


def test_a_motors_delays_are_the_products_not_one_files():
    """The AeroTech K1100T's certification .eng lists delay "0" (RASP's placeholder in many high-power
    certification files); its other file lists 6-10-14-18. A bare K1100T is the certification curve with
    the motor's delays, not a booster; K1100T-14 flies the certification curve too (it flew the .rse)."""
    files = [m for m in motors.library() if m.designation == "K1100T"]
    assert sorted(m.delays for m in files) == [("0",), ("6", "10", "14", "18")]
    bare, delay = motors.find("K1100T")
    assert bare.data_source == "cert" and bare.delays == ("6", "10", "14", "18") and delay is None
    assert motors.find("K1100T-14")[0].source == bare.source
    m1939 = motors.find("M1939W")[0]   # cert "0", the other file "P": a plugged motor
    assert m1939.data_source == "cert" and m1939.delays == ("P",)
    assert "0" in motors.find("C6-0")[0].delays   # a real booster delay stays


def test_whole_database_loads():
    found = motors.search()
    assert len(found) >= 880
    assert all(m.total_impulse > 0 and np.all(np.diff(m.time) > 0) for m in found)


def _archive() -> dict[str, str]:
    """thrustcurve.org's files as OpenRocket shipped them (the bundled archive): name → text."""
    import zipfile
    path = motors.bundled_file("thrustcurve-org-2015.zip")
    with zipfile.ZipFile(path) as z:
        return {n: z.read(n).decode("latin-1") for n in z.namelist() if n.endswith((".eng", ".rse"))}


def test_a_repeated_time_is_kept_as_the_step_it_is_with_the_file_s_impulse():
    """A file's repeated time is a vertical step: only its later point kept, the step became a slope from the
    point before and lost impulse (SkyR_K347.eng 1,524.66 N·s of its points' 1,530.87, Cesaroni_M2505.eng
    7,382.96 of 7,395.71). Each such bundled .eng now delivers its own points' trapezoid impulse to 0.01 %."""
    files = _archive()
    checked = 0
    for name, text in files.items():
        if not name.endswith(".eng"):
            continue
        rows = [line.split(";")[0].split() for line in text.splitlines()]
        points = [(float(r[0]), float(r[1])) for r in rows if len(r) == 2 and is_number(r[0]) and is_number(r[1])]
        if len(rows) < 2 or not any(b[0] == a[0] for a, b in zip(points, points[1:])):
            continue
        try:
            (motor,) = motors.parse_eng(text, name)
        except ValueError:   # (a file of several motors: the test above reads the one-motor files)
            continue
        points = ([(0.0, 0.0)] if points[0][0] > 0 else []) + points
        own = sum((t1 - t0) * (f0 + f1) / 2 for (t0, f0), (t1, f1) in zip(points, points[1:]))   # trapezoids
        assert motor.total_impulse == pytest.approx(own, rel=1e-4), name
        checked += 1
    assert checked >= 10


def test_published_files_that_repeat_a_time_load_with_their_rse_twins_impulse():
    """18 of thrustcurve.org's .eng files round two samples to the same time (a step in thrust). They are
    real files OpenRocket reads; each must load strictly, deliver the impulse class its designation names,
    and where the same motor's RockSim file is there (an independent digitisation), its impulse to 2 %."""
    from windtunnel.model import impulse_class_number, named_class
    from windtunnel.inputs import rse
    files = _archive()
    repeated = []
    for name, text in files.items():
        if not name.endswith(".eng"):
            continue
        times = [float(line.split()[0]) for line in text.splitlines()
                 if line.split(";")[0].strip() and is_number(line.split()[0])]
        if any(b == a for a, b in zip(times, times[1:])):
            repeated.append(name)
    assert len(repeated) >= 15, repeated
    twins = 0
    for name in repeated:
        (motor,) = motors.parse_eng(files[name], name)          # strict: no error
        assert np.all(np.diff(motor.time) > 0)
        assert abs(impulse_class_number(motor.total_impulse) - named_class(motor.designation)[0]) <= 1, name
        twin = files.get(name[:-4] + ".rse")
        if twin and name != "Cesaroni_O5100.eng":   # that .rse's last time goes backwards: refused
            other = [m for m in rse.parse_rse(twin, name) if m.designation == motor.designation]
            if other:
                twins += 1
                assert motor.total_impulse == pytest.approx(other[0].total_impulse, rel=0.02), name
    assert twins >= 3


def test_two_transposed_lines_are_read_in_time_order_with_a_note_naming_the_line():
    """Line 4's 0.4 s after line 3's 0.5 s: read as 0.4, 0.5, 1.5 s (as OpenRocket's sortLists reads it),
    the note naming the line; the impulse is then the trapezoids' of the sorted points, worked out here."""
    (m,) = motors.parse_eng(C6.replace("1.0 10.0", "0.4 10.0"), "swapped.eng")
    assert m.time == (0.0, 0.4, 0.5, 1.5) and m.thrust == (0.0, 10.0, 10.0, 0.0)
    assert m.total_impulse == pytest.approx(0.4 * 10 / 2 + 0.1 * 10 + 1.0 * 10 / 2)
    (note,) = m.notes
    assert "swapped.eng" in note and "line 4 (0.4 s after 0.5 s)" in note
    assert motors.parse_eng(C6, "c6.eng")[0].notes == ()


@pytest.mark.parametrize("old, new, message", [
    ("1.5 0.0", "0.4 0.0", "line 5: the time 0.4 s comes after 1 s; in time order the zero thrust at 0.4 s (line 5) "
                           "would move"),
    ("1.0 10.0", "1.6 10.0", "line 5: the time 1.5 s comes after 1.6 s; in time order the zero thrust at 1.5 s "
                             "(line 5) would move")])
def test_a_time_order_that_would_move_the_burnout_is_refused_naming_the_line(old, new, message):
    """The last line's zero thrust at 0.4 s (after 1.0 s), or a sample at 1.6 s before the 1.5 s burnout:
    sorted, the burnout would move (to the start, or inside the burn). The time is wrong, not the order."""
    with pytest.raises(InputError, match=message.replace("(", r"\(").replace(")", r"\)")):
        motors.parse_eng(C6.replace(old, new), "bad.eng")


def _published(name: str):
    """The one motor of thrustcurve.org's file ``name`` in the bundled archive (strict reading)."""
    from windtunnel.inputs import rse
    text = _archive()[name]
    return (rse.parse_rse(text, name) if name.endswith(".rse") else motors.parse_eng(text, name))[0]


@pytest.mark.parametrize("name, point, at", [("AeroTech_J1299.rse", 28, "0.605 s after 0.61 s"),
                                              ("AMW_I315.rse", 6, "0.08 s after 0.12 s")])
def test_published_rse_files_with_two_transposed_samples_fly_sorted(name, point, at):
    """Two of thrustcurve.org's .rse files list one sample before its predecessor. Sorted, the mass (burnt with
    the impulse: the files say auto-calc-mass) falls at every step, and the impulse is that of the same motor's
    .eng, digitised separately with the samples in order, to 0.5 %."""
    m = _published(name)
    (note,) = m.notes
    assert f"data point {point} ({at})" in note and name in note
    assert m.mass_curve is None and np.all(np.diff(m.mass_at(np.array(m.time))) <= 0)
    twin = _published(name[:-4] + ".eng")
    assert twin.notes == () and m.total_impulse == pytest.approx(twin.total_impulse, rel=0.005)


def test_the_databases_i315sk_is_sorted_and_the_catalogue_flies_the_clean_file():
    """The concatenated database repeats the I315 .rse's swap (0.12 s before 0.084 s, line 6 of its entry); its
    motors are read with a note, and the catalogue flies the motor from a file read as written (the .eng)."""
    text = motors.bundled_file("thrustcurve-database.eng").read_text(errors="replace")
    (i315,) = [m for m in motors.parse_eng(text, "db.eng", strict=False) if m.designation == "I315SK"]
    assert "(0.084 s after 0.12 s)" in i315.notes[0]
    for designation in ("I315SK", "J1299N"):
        flown, _ = motors.find(designation)
        assert flown.notes == () and flown.total_impulse == pytest.approx(i315.total_impulse if designation ==
                                                                          "I315SK" else flown.total_impulse)
    # the one catalogue motor read with a note: KBA's K1750 .rse, ending at 90 N of its 2,134 (curve.cut_short)
    assert [(m.designation, "does not end at zero thrust" in m.notes[0]) for m in motors.library() if m.notes] == \
        [("K1750R", True)]


def test_the_cesaroni_o5100_rse_whose_last_time_is_wrong_is_refused():
    """Its curve ends 5.85, 5.89 s, then 5.86 s at zero thrust (the .eng of the same motor ends at 5.9 s):
    sorting cannot mend a wrong number. Refused naming the point; the catalogue flies the .eng."""
    with pytest.raises(InputError, match=r"Cesaroni_O5100.rse: engine O5100 data point 40: the time 5.86 s "
                                         r"comes after 5.89 s"):
        _published("Cesaroni_O5100.rse")
    assert motors.find("O5100")[0].burn_time == pytest.approx(_published("Cesaroni_O5100.eng").burn_time)


def _scaled(text: str, factor: float) -> str:
    """The RASP text with every thrust multiplied by ``factor`` (a curve written in another force unit)."""
    out = []
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 2 and is_number(parts[0]):
            line = f"{parts[0]} {float(parts[1]) * factor:.6g}"
        out.append(line)
    return "\n".join(out)


@pytest.mark.parametrize("factor, status, finding", [(1.0, None, None), (1 / 9.80665, "fail", "below"),
                                                     (4.4482216, "fail", "above"), (1.1, None, None),
                                                     (1.6, "warn", "over the 5–10 N·s of the C its letter names")])
def test_a_curve_at_odds_with_its_designation_fails_motor_curve(factor, status, finding):
    """Estes' own C6 file, and the same curve in kgf (÷ 9.81) or with its newtons taken for lbf (× 4.45): the
    designation says class C (5–10 N·s). A curve 60 % over (14.1 N·s, a D) stays within a class of it: no more a
    no-go, but no longer silent either (test_motor_slips); 10 % over stays in the class."""
    import dataclasses

    from windtunnel import load
    from windtunnel.plausibility.motor_file import motor_curve
    from conftest import EXAMPLES
    text = motors.bundled_file("Estes_C6.eng").read_text()
    (motor,) = motors.parse_eng(_scaled(text, factor), "c6.eng")
    rocket = load(EXAMPLES / "alpha.toml")
    rocket = dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, motor=motor))
    found = motor_curve(rocket)
    if finding is None:
        assert found == []
    else:
        (f,) = found
        assert f.status == status and finding in f.message and f.number == pytest.approx(motor.total_impulse)


def test_a_motor_file_without_propellant_mass_is_said():
    """Estes' C6 with its header's propellant mass written 0: the flight carries the propellant to burnout,
    silently; it is now a motor_curve warning naming the file."""
    import dataclasses

    from windtunnel import load
    from windtunnel.plausibility.motor_file import motor_curve
    from conftest import EXAMPLES
    lines = motors.bundled_file("Estes_C6.eng").read_text().splitlines()
    header = next(i for i, line in enumerate(lines) if line.strip() and not line.startswith(";"))
    fields = lines[header].split()
    fields[4] = "0"
    lines[header] = " ".join(fields)
    (motor,) = motors.parse_eng("\n".join(lines), "c6-no-propellant.eng")
    rocket = load(EXAMPLES / "alpha.toml")
    (f,) = motor_curve(dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, motor=motor)))
    assert f.status == "warn" and "no propellant mass" in f.message and "c6-no-propellant.eng" in f.message


def test_every_catalogue_motor_but_three_broken_files_is_in_its_designations_class():
    """The catalogue's own motors pass motor_curve: the one two classes off is the concatenated database's
    Cesaroni J425BS, whose curve delivers 176 N·s (class H) for a J; the two whose names disagree with their curves
    otherwise warn (the database's K520F, Kosdon's J520F of 646 N·s; the J335 .rse's code J3354-15A for a curve
    averaging 321 N: test_motor_slips); KBA's K1750 .rse ends at 90 N, above zero (not closed)."""
    import dataclasses

    from windtunnel import load
    from windtunnel.plausibility.motor_file import motor_curve
    from conftest import EXAMPLES
    rocket = load(EXAMPLES / "alpha.toml")
    found = {m.designation: [f.status for f in motor_curve(dataclasses.replace(
        rocket, motor=dataclasses.replace(rocket.motor, motor=m))) if f.unit != "s"]    # (propellant: below)
             for m in motors.library()}
    assert {name: statuses for name, statuses in found.items() if statuses} == {
        "J425BS": ["fail"], "K520F": ["warn"], "J3354-15A": ["warn"], "K1750R": ["warn"]}   # (K1750R: not closed)


def _curve_findings(motor, rocket=None):
    import dataclasses

    from windtunnel import load
    from windtunnel.plausibility.motor_file import motor_curve
    from conftest import EXAMPLES
    rocket = rocket or load(EXAMPLES / "alpha.toml")
    return motor_curve(dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, motor=motor)))


def test_a_propellant_mass_too_small_for_the_curve_is_said():
    """The catalogue's Cesaroni J210 flew its .eng's 82.7 g of propellant for 836 N·s (1,031 s of specific
    impulse; its .rse gives 439 g, the database 396 g) without a word: from burnout the flight carried some 300 g
    that had burned (analyze: burnout 1,624 g, 1.65 cal, 5.4 m/s descent; with the database's masses 1,311 g,
    2.29 cal, 4.8 m/s). A propellant mass giving more than 300 s is now a motor_curve warning naming the file, the
    bound and the other files' masses; a Contrail hybrid's says its oxidiser may be left out."""
    import dataclasses

    from windtunnel.plausibility.motor_file import PROPELLANT_ISP
    (j210,) = [m for m in motors.library() if m.designation == "J210" and m.manufacturer == "Cesaroni"]
    isp = j210.total_impulse / (j210.propellant_mass * motors.G0)
    (f,) = [f for f in _curve_findings(j210) if f.limit == f"≤ {PROPELLANT_ISP:.0f} s"]
    assert f.status == "warn" and f.number == pytest.approx(isp) and isp > 1000
    assert "Cesaroni_J210.eng" in f.message and "82.7 g of propellant" in f.message
    assert "396–439 g (Cesaroni_J210.rse, thrustcurve-database.eng)" in f.message
    least = j210.total_impulse / (motors.G0 * PROPELLANT_ISP)
    assert f"at least {(least - j210.propellant_mass) * 1000:.3g} g the motor has burned" in f.message
    (i727,) = [m for m in motors.library() if m.designation == "I727"]
    (h,) = [f for f in _curve_findings(i727) if f.limit == f"≤ {PROPELLANT_ISP:.0f} s"]
    assert "hybrid" in h.message and "Contrail_I727.rse" in h.message and "bundled files" not in h.message
    # The same motor's file with its propellant as the .rse gives it (439 g: 194 s) says nothing of it.
    fixed = dataclasses.replace(j210, propellant_mass=0.439)
    assert not [f for f in _curve_findings(fixed) if f.limit == f"≤ {PROPELLANT_ISP:.0f} s"]
    # Over the catalogue: its solid motors' files under 300 s but four (99 % under 248 s); the rest are hybrids.
    flagged = {(m.manufacturer, m.designation) for m in motors.library() if m.propellant_mass > 0
               and m.total_impulse > m.propellant_mass * motors.G0 * PROPELLANT_ISP}
    assert {d for maker, d in flagged if maker != "Contrail"} == {"J210", "N1100", "L1040LR", "J228"}


def test_a_hybrids_propellant_mass_too_large_for_its_curve_is_said():
    """Contrail_G234.rse gives 498 g of its 544 g hybrid as propellant for 118 N·s (24 s of specific impulse): the
    flight shed it all, leaving a 46 g motor at burnout, on the unsafe side (the burnout margin larger, the descent
    slower). A hybrid (no delay or ejection charge counted in its propellant, as a black-powder file's is) under
    80 s now warns, saying how much lighter the burnout rocket is flown than the motor leaves it; a black-powder
    motor's low figure (Quest's A8, 30 s) does not."""
    import dataclasses

    from windtunnel.plausibility.motor_file import HYBRID_ISP
    (g234,) = [m for m in motors.library() if m.designation == "G234"]
    assert g234.case == "hybrid"
    (f,) = [f for f in _curve_findings(g234) if f.unit == "s"]
    most = g234.total_impulse / (motors.G0 * HYBRID_ISP)
    assert f.status == "warn" and f.limit == f"≥ {HYBRID_ISP:.0f} s" and f.comparison == "at_least"
    assert "Contrail_G234.rse" in f.message and "498 g of propellant" in f.message
    assert f"at least {(g234.propellant_mass - most) * 1000:.3g} g less than the motor leaves it" in f.message
    # the same numbers in a file that does not say hybrid are no hybrid's: a black-powder file's may be so low
    assert not [f for f in _curve_findings(dataclasses.replace(g234, case="")) if f.unit == "s"]
    (a8,) = [m for m in motors.library() if m.designation == "A8" and m.manufacturer == "Quest"]
    assert a8.total_impulse < a8.propellant_mass * motors.G0 * 40 and not _curve_findings(a8)


def test_a_file_of_several_motors_is_refused_naming_them(tmp_path, run_cli):
    """`--motor two.eng` with Estes' C6 and B4 in one file flew the C6 silently; one file per motor is what
    every published file is (none of the bundled archive's 1,700 holds two designations)."""
    folder = motors.bundled_file("Estes_C6.eng").parent
    two = tmp_path / "two.eng"
    two.write_text((folder / "Estes_C6.eng").read_text() + (folder / "Estes_B4.eng").read_text())
    from conftest import EXAMPLES
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", two)
    assert code == 2 and "holds 2 different motors (C6, B4)" in err and "Traceback" not in err
    assert run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", folder / "Estes_C6.eng")[0] == 0


@pytest.mark.parametrize("designation, checked", [("1/4A3-3T", True), ("1/2A6-2", True), ("1/0A6", False),
                                                  ("1/3A6", False)])
def test_motor_curve_reads_only_the_fractional_classes_there_are(designation, checked):
    """1/2A, 1/4A, … halve the class above; "1/0A6" in a file's header was a "math domain error" for the whole
    analysis, "1/3A6" a made-up class: neither names a class, so there is nothing to check it against."""
    import dataclasses

    from windtunnel import load
    from windtunnel.plausibility.motor_file import motor_curve
    from conftest import EXAMPLES
    rocket = load(EXAMPLES / "alpha.toml")
    motor = dataclasses.replace(rocket.motor.motor, designation=designation)   # a C6's 8.8 N·s curve
    found = motor_curve(dataclasses.replace(rocket, motor=dataclasses.replace(rocket.motor, motor=motor)))
    assert (len(found) == 1 and found[0].status == "fail") if checked else found == []


def test_a_curve_in_its_designations_class_is_flown_before_one_a_class_off():
    """AeroTech's H128W: a user's .rse delivers 155.8 N·s (class G), the .eng from its TMT certification test
    177.8 N·s (H, as named). The catalogue flew the .rse (RockSim files first); it now flies the .eng, with
    the delays of both."""
    from windtunnel.model import impulse_class_number
    rse_curve, eng_curve = _published("AeroTech_H128.rse"), _published("AeroTech_H128.eng")
    assert impulse_class_number(rse_curve.total_impulse) == 6 and impulse_class_number(eng_curve.total_impulse) == 7
    flown, _ = motors.find("H128W-10")
    assert flown.impulse_class == "H" and flown.total_impulse == pytest.approx(eng_curve.total_impulse)
    assert set(flown.delays) >= set(rse_curve.delays) | set(eng_curve.delays)


def _rse(flags: str, m: str = "m", cg: str = "cg", scale_m: float = 1.0, scale_cg: float = 1.0) -> str:
    """A one-engine RockSim file (a C6: 23.1 g loaded, 10.8 g of propellant, 70 mm) with ``flags`` in its header
    and its m (propellant left, g) and cg (mm) columns scaled by ``scale_m`` and ``scale_cg``."""
    rows = [(0.0, 0.0, 10.8, 35.0), (0.2, 14.0, 9.4, 36.0), (1.0, 4.4, 4.0, 37.0), (1.86, 0.0, 0.0, 38.0)]
    points = "".join(f'<eng-data t="{t}" f="{f}" {m}="{mass * scale_m:g}" {cg}="{g * scale_cg:g}"/>'
                     for t, f, mass, g in rows)
    return (f'<engine-database><engine-list><engine code="C6" mfg="Estes" dia="18." len="70." initWt="23.1" '
            f'propWt="10.8" delays="3" {flags}><data>{points}</data></engine></engine-list></engine-database>')


def test_an_rse_that_says_auto_calc_is_read_as_openrocket_reads_it():
    """Every thrustcurve.org .rse says auto-calc-mass="1" auto-calc-cg="1": OpenRocket's RockSimMotorLoader then
    burns the mass with the impulse and puts the CG at mid-length, whatever the columns hold. windtunnel read the
    columns, and 18 catalogue files hold placeholders (the H250G's zero CG: 2.70 cal where its .eng gives 2.03)."""
    from windtunnel.inputs import rse
    (auto,) = rse.parse_rse(_rse('auto-calc-mass="1" auto-calc-cg="1"'), "x.rse")
    (given,) = rse.parse_rse(_rse('auto-calc-mass="0" auto-calc-cg="false"'), "x.rse")
    assert auto.mass_curve is None and auto.cg_curve is None and float(auto.cg_at(0.0)) == pytest.approx(0.035)
    assert given.mass_curve[1] == pytest.approx(0.0123 + 0.0094) and given.cg_curve[-1] == pytest.approx(0.038)
    (unflagged,) = rse.parse_rse(_rse(""), "x.rse")    # no flag: OpenRocket computes them too
    assert unflagged.mass_curve is None and unflagged.cg_curve is None
    h250 = _published("AeroTech_H250.rse")
    assert h250.cg_curve is None and float(h250.cg_at(0.5)) == pytest.approx(h250.length / 2)


def test_the_catalogue_k270w_fails_the_margin_its_eng_fails(run_cli):
    """`analyze supersonic.toml --motor K270W --min-margin 2.8` passed at 5.74 cal on the .rse's CG column;
    read as OpenRocket reads the file (auto-calc-cg="1": mid-length) it is 2.53 cal, as with its .eng."""
    import json
    from conftest import EXAMPLES
    code, out, err = run_cli("analyze", EXAMPLES / "supersonic.toml", "--motor", "K270W", "--min-margin", "2.8",
                             "--json")
    found = json.loads(out)
    assert found["ready"] == "no-go" and found["launch"]["margin_cal"] == pytest.approx(2.53, abs=0.01)


@pytest.mark.parametrize("flags, scale_m, scale_cg, message", [
    ('auto-calc-mass="0"', 1e-3, 1.0, "engine C6 m: the mass column runs 0.0108 to 0 g, not the header's initWt "
     "23.1 g to 12.3 g (or its propellant 10.8 g to 0): m in kg? RockSim's m is grams"),
    ('auto-calc-cg="0"', 1.0, 1e-3, "engine C6 cg: the CG column runs 0.035 to 0.038 mm in the 70 mm motor: "
     "cg in m? RockSim's cg is millimetres"),
    ('auto-calc-cg="0"', 1.0, 2.0, "engine C6 cg: 72 mm is outside the 70 mm motor")])
def test_an_rse_whose_own_mass_or_cg_column_is_in_another_unit_is_refused(flags, scale_m, scale_cg, message):
    """A hand-edited .rse that asks for its own columns (auto-calc "0") with m in kg or cg in m flew 407 m for
    379 m, and a margin of 2.41 cal for 1.63: the columns' ends are checked against the header's masses and
    the motor's length."""
    from windtunnel.inputs import rse
    with pytest.raises(InputError) as caught:
        rse.parse_rse(_rse(flags, scale_m=scale_m, scale_cg=scale_cg), "x.rse")
    assert caught.value.line().startswith("x.rse: " + message)


def test_one_designation_twice_with_different_curves_is_refused_naming_the_entries(tmp_path, run_cli):
    """`fly --motor same2_60.eng` (two C6 entries, the second at 60 % of the first's thrust) flew the first without
    a word. None of the archive's 1,721 files holds two entries; the same curve listed again with another delay
    is one motor with both delays."""
    from conftest import EXAMPLES
    weaker = C6.replace("10.0", "6.0")
    twice = tmp_path / "same2.eng"
    twice.write_text(C6 + weaker)
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", twice)
    assert code == 2 and "Traceback" not in err
    assert f"{twice}: entries 1 and 2 are both C6 but differ in their thrust curve (10 and 6 N·s): keep the one " \
           "to fly in a file of its own" in err
    from windtunnel.inputs import motor_file
    twice.write_text(C6 + C6.replace("0-3-5-7", "9"))
    assert motor_file.load(twice).delays == ("0", "3", "5", "7", "9")


@pytest.mark.parametrize("field, delays", [("5,7", ("5", "7")), ("5s", ("5",)), ("3-5-7", ("3", "5", "7")),
                                           ("4-7-10,", ("4", "7", "10")), ("Plugged", ("P",)), ("5-P", ("5", "P")),
                                           ("1000", ("P",)), ("0", ("0",))])
def test_a_delays_field_is_read_as_the_list_it_is_in_either_format(field, delays):
    """`5,7` and `5s` in an .eng header (five of the archive's .eng files write "4,7,10"), `3-5-7` in an .rse
    were read as no delays, and fly called the motor plugged."""
    from windtunnel.inputs import rse
    (eng,) = motors.parse_eng(C6.replace("0-3-5-7", field), "x.eng")
    (rockSim,) = rse.parse_rse(_rse("").replace('delays="3"', f'delays="{field}"'), "x.rse")
    assert eng.delays == rockSim.delays == delays


def test_a_delays_field_that_holds_no_delay_is_refused_naming_it():
    from windtunnel.inputs import rse
    with pytest.raises(InputError, match=r"^x.eng: motor C6 \(line 2\) delays: '-' is not a list of delays: write "
                                         r"seconds as 4-7-10 \(RASP\) or 4,7,10 \(RockSim\), P for plugged"):
        motors.parse_eng(C6.replace("0-3-5-7", "-"), "x.eng")
    with pytest.raises(InputError, match=r"^x.rse: engine C6 delays: 'none' is not a list of delays"):
        rse.parse_rse(_rse("").replace('delays="3"', 'delays="none"'), "x.rse")


def test_fly_warns_of_the_motor_curve_findings_analyze_gives(tmp_path, run_cli):
    """`fly --motor kgf.eng` (Estes' C6 in kgf: 0.90 N·s) flew to 7 m without a word, where analyze's motor_curve
    fails it 3 classes off; a file whose times go back was silent in fly too. fly now warns in analyze's words."""
    from conftest import EXAMPLES
    kgf, swapped = tmp_path / "kgf.eng", tmp_path / "swapped.eng"
    kgf.write_text(_scaled(motors.bundled_file("Estes_C6.eng").read_text(), 1 / 9.80665))
    swapped.write_text(C6.replace("1.0 10.0", "0.4 10.0"))
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", kgf)
    assert code == 0, err
    assert (f"  warning: the C6's thrust curve delivers 0.8991 N·s (class 1/2A), 3 classes below the C its "
            f"designation names: check the curve is in newtons and seconds ({kgf}) (analyze: no-go)") in out
    code, out, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", swapped)
    assert code == 0, err
    assert f"  warning: {swapped}: the thrust curve's times go back at line 4 (0.4 s after 0.5 s)" in out


def test_each_stages_motor_curve_is_checked_naming_the_stage(tmp_path, run_cli):
    """A staged fly and analyze checked only the burning (bottom) motor's curve: a sustainer's file in kgf flew
    and passed without a word. Each stage's motor is now checked, the stage named: fly warns, analyze fails it."""
    from conftest import EXAMPLES
    kgf = tmp_path / "kgf.eng"
    kgf.write_text(_scaled(motors.bundled_file("Estes_C6.eng").read_text(), 1 / 9.80665))
    said = (f"the C6's thrust curve delivers 0.8991 N·s (class 1/2A), 3 classes below the C its designation names: "
            f"check the curve is in newtons and seconds ({kgf})")
    code, out, err = run_cli("fly", EXAMPLES / "two_stage.toml", "--motor", f"1={kgf}")
    assert code == 0 and f"  warning: sustainer: {said} (analyze: no-go)" in out, err
    code, out, err = run_cli("analyze", EXAMPLES / "two_stage.toml", "--motor", f"1={kgf}", "--json")
    import json
    result = json.loads(out)
    check = next(c for c in result["checks"] if c["name"] == "motor_curve")
    assert result["ready"] == "no-go" and check["status"] == "fail" and check["message"].startswith("Stage 1")
    assert said in check["message"]


def test_an_auto_calc_rse_s_columns_are_not_read_at_all():
    """OpenRocket reads no m or cg of an auto-calc file: a placeholder word there is no refusal."""
    from windtunnel.inputs import rse
    (m,) = rse.parse_rse(_rse('auto-calc-mass="1" auto-calc-cg="1"').replace('cg="35"', 'cg="n/a"'), "x.rse")
    assert m.cg_curve is None


def test_a_bad_entry_of_a_file_of_several_motors_is_skipped_unless_asked_for(tmp_path, run_cli):
    """thrustcurve.org's database gives its K975WW's mass in grams, and `windtunnel motors` of the file refused
    all 884 motors for it, as --motor did: no motor of such a file could be listed or flown. The bad entry is
    now said in one line and skipped, and FILE:DESIGNATION flies one motor of the file; the bad one asked for,
    or the file as one motor, is refused as before."""
    from conftest import EXAMPLES
    folder = motors.bundled_file("Estes_C6.eng").parent
    bad = "K975WW 54 728 P 1.316 2598.0 AT\n0.1 1000.0\n1.0 1000.0\n1.5 0.0\n"   # its total mass in grams
    three = tmp_path / "three.eng"
    three.write_text((folder / "Estes_C6.eng").read_text() + bad + (folder / "Estes_B4.eng").read_text())
    said = f"warning: {three}: motor K975WW (line "
    code, out, err = run_cli("motors", three)
    assert code == 0 and said in err and "; left out" in err and "2 motors in" in out, err
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", f"{three}:C6-5")
    assert code == 0 and said in err and "motor Estes C6 (C, 8.82 N·s, burn 1.86 s, delay 5 s)" in out, err
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", f"{three}:K975WW")
    assert code == 2 and err.count("\n") == 1 and f"error: {said[9:]}" in err and "total mass: 2,598,000 g" in err
    assert "did you mean grams? 2,598 g (1,316 g of propellant) in it is 1.56 g/cm³" in err, err   # (its total's)
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", three)
    assert code == 2 and "holds 3 different motors (C6, B4, K975WW): give the one to fly as FILE:DESIGNATION" in err
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", f"{three}:C6-4")
    assert code == 2 and "C6-4: the file's C6 offers no 4 s delay (delays: 0, 3, 5, 7 s)" in err
    # a curve line no 'time thrust' (a hand edit's slip) skips its motor alone too, named
    broken = tmp_path / "broken.eng"
    broken.write_text((folder / "Estes_C6.eng").read_text() + "D12 24 70 0-3-5-7 0.0211 0.0426 ES\n0.1 20\n0.5 abc\n"
                      "1.7 0\n;\n" + (folder / "Estes_B4.eng").read_text())
    code, out, err = run_cli("motors", broken)
    assert code == 0 and "motor D12: expected 'time thrust', got '0.5 abc'; left out" in err and "2 motors in" in out
    one = tmp_path / "one.eng"
    one.write_text(bad)
    assert "K975WW (line 1) total mass" in run_cli("motors", one)[2]


def test_a_databases_other_refused_entries_are_one_line_beside_the_motor_chosen(run_cli):
    """`--motor thrustcurve-database.eng:"Estes C6-5"` printed three warnings, each a paragraph on another
    motor's mass, on every run: the output the user wanted sat under them. They are now one line naming the
    entries; `windtunnel motors FILE` still gives each reason."""
    from conftest import EXAMPLES
    database = motors.bundled_file("thrustcurve-database.eng")
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", f"{database}:Estes C6-5")
    lines = [line for line in err.splitlines() if "warning" in line]
    assert code == 0 and "motor Estes C6 (C, 8.82 N·s" in out, err
    assert len(lines) == 1 and "3 other entries left out, refused by the reader: motor K975WW (line 9585) total " \
        "mass; motor J125 (line 12840)" in lines[0] and "g/cm³" not in lines[0], err
    assert run_cli("motors", database)[2].count("; left out") == 3


def test_aerotechs_delay_letter_for_a_motor_of_a_file_is_explained(tmp_path, run_cli):
    """`--motor database.eng:H128W-M` said "no motor of that designation in the file", which holds the H128W
    (6-10-14): the bundled `--motor H128W-M` explains the letter. So does the file's."""
    from conftest import EXAMPLES
    path = tmp_path / "two.eng"
    path.write_text("H128W 29 194 6-10-14 0.094 0.206 AT\n0.05 150\n1.2 120\n1.3 0\n;\n"
                    "G80 29 124 4-7-10 0.0625 0.1248 AT\n0.05 90\n1.5 70\n1.6 0\n")
    code, _, err = run_cli("analyze", EXAMPLES / "alpha.toml", "--motor", f"{path}:H128W-M")
    assert code == 2 and "'M' is AeroTech's medium delay" in err and "the file's H128W offers 6, 10, 14 s" in err, err


def test_a_certification_files_lone_zero_delay_is_the_products_delays(run_cli, tmp_path):
    """thrustcurve.org's AeroTech_H165.eng lists only "0", RASP's placeholder in certification files: given as the
    motor it flew as a booster (NO-GO, "the H165R-0 is a booster motor") and `delay = 10` failed as a delay it is
    not made with, where the catalogue's H165R offers 10 and 14 s. A lone "0" is read as the catalogue reads it,
    the product's delays; a designation naming its 0 (B6-0) stays a booster."""
    from conftest import EXAMPLES
    h165, _ = motors.find("H165R")
    lines = [f"H165R 29 194 0 {h165.propellant_mass:.4f} {h165.total_mass:.4f} AT"]
    lines += [f"{t:.4f} {f:.3f}" for t, f in zip(h165.time, h165.thrust) if t > 0] + [";"]
    cert = tmp_path / "AeroTech_H165.eng"
    cert.write_text("\n".join(lines) + "\n")
    assert motor_file.load(cert).delays == h165.delays and "10" in h165.delays
    code, out, err = run_cli("analyze", EXAMPLES / "big_vonkarman.toml", "--motor", f"{cert}", "--json")
    checks = {c["name"]: c for c in json.loads(out)["checks"]}
    assert code == 0 and checks["ejection_delay"]["status"] != "fail" and "booster" not in \
        checks["ejection_delay"]["message"], checks["ejection_delay"]
    assert motor_file.load(motors.bundled_file("Estes_B6-0.eng")).delays == ("0",)


RSE_C6 = ('<engine-database>\r\n <engine-list>\r\n<engine code="C6" mfg="Estes" dia="18." len="70." initWt="23.1" '
          'propWt="10.8" delays="0,3,5,7" Itot="8.817" burn-time="1.86" auto-calc-mass="1" auto-calc-cg="1">\r\n'
          '<comments>20 C</comments>\r\n<data>\r\n<eng-data t="0." f="0." m="10.8" cg="35."/>\r\n'
          '<eng-data t="0.2" f="14.09" m="9.4" cg="35."/>\r\n<eng-data t="1.0" f="4.4" m="4" cg="35."/>\r\n'
          '<eng-data t="1.86" f="0." m="0" cg="35."/>\r\n</data>\r\n</engine>\r\n </engine-list>\r\n'
          '</engine-database>\r\n')


@pytest.mark.parametrize("written", [RSE_C6.encode() + b"\x1a",                                   # DOS end-of-file
                                     ('<?xml version="1.0" encoding="UTF-8"?>' + RSE_C6).encode("utf-16")])
def test_an_rse_as_windows_tools_write_it_reads_as_the_clean_file(tmp_path, written):
    """A trailing Ctrl-Z, or UTF-16 (by its byte-order mark) under a "UTF-8" declaration, was refused as "not a
    RockSim engine file"; OpenRocket's Java parser reads both, and a .eng's Ctrl-Z is dropped: so is an .rse's."""
    from windtunnel.inputs import rse
    clean = rse.parse_rse(RSE_C6.encode(), "c6.rse")[0]
    path = tmp_path / "C6.rse"
    path.write_bytes(written)
    (motor,) = motor_file.load_all(path)
    assert (motor.designation, motor.total_impulse) == (clean.designation, clean.total_impulse)


def test_an_rse_with_windows_bytes_and_no_declared_encoding_names_the_byte_and_line(tmp_path):
    """A ° typed in a Windows editor (cp1252 0xb0) in a file that declares no encoding: its byte and line are said,
    not "not a RockSim engine file (not well-formed (invalid token))"."""
    path = tmp_path / "C6.rse"
    path.write_bytes(RSE_C6.replace("20 C", "20 °C").encode("cp1252"))
    with pytest.raises(InputError, match=r"line 4: byte 0xb0 is not UTF-8 and the file declares no other encoding"):
        motor_file.load_all(path)
