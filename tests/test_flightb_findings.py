"""Flight findings of the 2026-12-16 round: a canopy opened far too fast on a rocket that is not high-power was GO
(the big Von Kármán on an F32-15 opens 8 s after apogee at 63.6 m/s)."""
from conftest import EXAMPLES, analyzed


def test_an_opening_at_four_times_the_load_that_warns_is_a_no_go_on_any_rocket(run_cli):
    """The F32's 15 s delay on a 560 g rocket whose ideal is 6.9 s: 63.6 m/s, q = 2.5 kPa, over six times the load
    at the 25 m/s that warns. It was only warned (a no-go needed a high-power rocket, above 30 m/s)."""
    data, checks = analyzed(run_cli, EXAMPLES / "big_vonkarman.toml", "--motor", "F32-15")
    assert checks["safety_code"]["value_text"] == "model", checks["safety_code"]   # not high-power
    opening = checks["deployment_speed"]
    assert opening["value"] > 2 * 25 and opening["status"] == "fail", opening
    assert (opening["limit"], opening["fail_limit"]) == (25, 50)
    assert data["ready"] == "no-go"
    said = run_cli("fly", EXAMPLES / "big_vonkarman.toml", "--motor", "F32-15")[1]
    assert "m/s: risk of a torn canopy or zippered tube (analyze: no-go)" in said, said   # (fly's own flight)


def test_an_early_opening_under_that_still_only_warns(run_cli):
    """The Alpha on a C6-3 opens 2.5 s before apogee at about 27 m/s: a warning, as before."""
    data, checks = analyzed(run_cli, EXAMPLES / "alpha.toml", "--motor", "C6-3")
    opening = checks["deployment_speed"]
    assert 25 < opening["value"] < 50 and opening["status"] == "warn", opening
    assert data["ready"] == "go"


def test_fly_names_no_ideal_delay_for_a_motor_still_burning_at_apogee(run_cli):
    """The unstable example in 3 m/s peaks at 1.70 s within its C6's 1.86 s burn: fly printed "best delay 3 s
    (ideal -0.16 s)", a delay no motor has; analyze's ejection_delay already said none is ideal."""
    code, out, err = run_cli("fly", EXAMPLES / "unstable.toml", "--wind", "3 m/s")
    assert code == 0, err
    assert "burnout             none: it peaked at" in out, out
    row = next(line for line in out.splitlines() if line.strip().startswith("best delay"))
    assert "no delay is ideal: its motor still burns at apogee" in row and "ideal -" not in row, row


def test_an_underscore_for_the_delays_hyphen_is_offered_the_motor(run_cli):
    """`--motor C6_5` (a file name's underscore) was "give its thrust-curve file instead", where C6 5, C65 and
    C-6-5 were each offered C6-5."""
    from windtunnel.inputs.motor_names import respelt
    assert (respelt("C6_5"), respelt("D_12_5"), respelt("C6_P")) == ("C6-5", "D12-5", "C6-P")
    code, _, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "C6_5")
    assert code == 2 and "did you mean C6-5?" in err, err


def test_a_maker_after_the_designation_is_offered_the_motor(run_cli):
    """`--motor "C6-5 Estes"` (also "D12-5 (Estes)", "Estes:C6-5") was "give its thrust-curve file instead"."""
    for typed, meant in (("C6-5 Estes", "Estes C6-5"), ("D12-5 (Estes)", "Estes D12-5"), ("Estes:C6-5", "Estes C6-5"),
                         ("1/2A6-2 Estes", "Estes 1/2A6-2")):
        code, _, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", typed)
        assert code == 2 and f"did you mean {meant}?" in err, (typed, err)
    code, _, err = run_cli("fly", EXAMPLES / "alpha.toml", "--motor", "C6-5 Foo")   # no maker: no guess
    assert code == 2 and "did you mean" not in err, err


def test_a_charge_fired_far_from_apogee_leads_the_opening_it_fails(run_cli):
    """The Alpha on a booster's C6-0: its charge fires at burnout, opening the chute at 132 m/s. With the 50 m/s
    no-go the opening fails too, and led the ready line with "slow it first (a drogue ...)"; the cause and its remedy
    (fly a C6-5) lead it now."""
    data, checks = analyzed(run_cli, EXAMPLES / "alpha.toml", "--motor", "C6-0")
    assert checks["deployment_speed"]["status"] == "fail" and checks["ejection_delay"]["status"] == "fail"
    assert data["ready"] == "no-go"
    assert data["ready_reason"].startswith("The C6-0 is a booster motor"), data["ready_reason"]
