"""The design tester's findings, seventh round (fix-design): hand-written designs whose reading a builder's slip
turns from NO-GO to GO: a boat tail's diameters typed swapped, fins left to default onto a boat tail; and two
refusals that named the wrong thing (a freeform fin drawn forward, a motor at position 0)."""
from conftest import EXAMPLES, analyzed

ALPHA = (EXAMPLES / "alpha.toml").read_text(encoding="utf-8")
FINS = '[[fins]]\nkind = "trapezoidal"'
TAIL = ('[[component]]\nkind = "transition"\nname = "boat tail"\nlength = 30\nfore_diameter = {}\naft_diameter = {}\n'
        'thickness = 1.5\nmaterial = "polystyrene"\n\n')
NOSE_WEIGHT = '\n[[mass]]\nname = "nose weight"\nmass = 3\nposition = 40\n'


def _boat_tailed(fore: str, aft: str) -> str:
    """The Alpha with a 30 mm boat tail behind its tube, its fins ahead of it, its motor at the new tail."""
    assert FINS in ALPHA and "# position = 270 " in ALPHA
    return (ALPHA.replace(FINS, TAIL.format(fore, aft) + FINS + "\nposition = 200", 1)
            .replace("# position = 270 ", "position = 270 ", 1) + NOSE_WEIGHT)


def _checks(data: dict, name: str) -> list[dict]:
    return [c for c in data["checks"] if c["name"] == name]


def test_a_boat_tail_with_its_diameters_swapped_leaves_ready_incomplete(run_cli, write_design):
    """A 24 → 19 mm boat tail typed fore_diameter = 19, aft_diameter = 24 read as a flare behind a step down:
    STABLE 1.10 cal, GO, its step warned as 0.075 cal. As meant it is 0.92 cal, NO-GO (Barrowman's negative tail cone
    lift, eq. 3-64). Read the other way round it meets the body exactly: now both readings are said."""
    meant, _ = analyzed(run_cli, write_design(_boat_tailed("24", "19"), "meant.toml"))
    assert meant["ready"] == "no-go" and round(meant["launch"]["margin_cal"], 2) == 0.92
    assert not any("did you swap" in c["message"] for c in meant["checks"])
    data, _ = analyzed(run_cli, write_design(_boat_tailed("19", "24")))
    assert round(data["launch"]["margin_cal"], 2) == 1.10 and data["ready"] == "incomplete"
    swap = [c for c in _checks(data, "body") if "did you swap" in c["message"]]
    assert len(swap) == 1 and swap[0]["undecided"] is True
    assert swap[0]["message"] == (
        "One reading of the design is GO, the other NO-GO: 'boat tail' is written fore_diameter = 19, aft_diameter = "
        "24 (mm); the other way round it meets 'body' (24 mm) ahead of it, where as written it steps: fore_diameter is "
        "its end toward the nose, did you swap them? Read so, the launch margin is 0.92 cal, not 1.10; that is below "
        "the 1 cal required.")


def test_a_swapped_boat_tail_that_flips_nothing_is_said_with_its_margin(write_design):
    """Big Von Kármán's boat tail swapped read 3.20 cal with a step warning of 0.15 cal: it is asked about, with the
    margin as meant, the example's own 2.83 cal; both readings GO, so a warning, not undecided."""
    import windtunnel
    from windtunnel.plausibility import review
    big = (EXAMPLES / "big_vonkarman.toml").read_text(encoding="utf-8")
    assert "fore_diameter = 5.4\naft_diameter = 3.4" in big
    swapped = big.replace("fore_diameter = 5.4\naft_diameter = 3.4", "fore_diameter = 3.4\naft_diameter = 5.4")
    found = [f for f in review(windtunnel.load(write_design(swapped))) if "did you swap" in f.message]
    assert len(found) == 1 and found[0].status == "warn"
    assert found[0].message.endswith("did you swap them? Read so, the launch margin is 2.83 cal, not 3.20")
    assert not [f for f in review(windtunnel.load(EXAMPLES / "big_vonkarman.toml")) if "did you swap" in f.message]


def _fins_left_to_default(position: str = "") -> str:
    """The Alpha with the 24 → 19 mm boat tail, 35 mm fins and their position left out (or ``position``)."""
    assert "span = 50 " in ALPHA
    return (ALPHA.replace(FINS, TAIL.format("24", "19") + FINS + position, 1).replace("span = 50 ", "span = 35 ", 1)
            .replace("# position = 270 ", "position = 270 ", 1))


def test_fins_left_to_default_onto_a_boat_tail_leave_ready_incomplete(run_cli, write_design):
    """Fins with no position sit flush with the aft end: behind a boat tail, 30 of their 50 mm root on it. Read so
    the rocket was STABLE 1.92 cal, GO, said only to "stand on a transition"; ending at the boat tail's front, as
    built fins and OpenRocket's (flush with their own tube's end) do, it is 0.82 cal, NO-GO."""
    data, checks = analyzed(run_cli, write_design(_fins_left_to_default()))
    assert round(data["launch"]["margin_cal"], 2) == 1.92 and data["ready"] == "incomplete"
    assert checks["fins"]["undecided"] is True and checks["fins"]["message"] == (
        "One reading of the design is GO, the other NO-GO: '3 trapezoidal fins' have no position, so they sit flush "
        "with the aft end, 30 mm of their root on 'boat tail', a tapering surface the model takes at one radius: "
        "give their position (their root's leading edge from the nose tip); ending at the front of 'boat tail' "
        "(position = 220) the launch margin is 0.82 cal, not 1.92; that is below the 1 cal required.")
    ahead, _ = analyzed(run_cli, write_design(_fins_left_to_default("\nposition = 220"), "ahead.toml"))
    assert ahead["ready"] == "no-go" and round(ahead["launch"]["margin_cal"], 2) == 0.82


def test_fins_placed_on_a_boat_tail_on_purpose_are_read_as_placed(write_design):
    """A position given flush with the tail (fins on a V-2's tail cone) is the builder's: the old words, no second
    reading. An export of the default keeps its position left out, so the copy is asked about alike."""
    import windtunnel
    from windtunnel.plausibility import review
    placed = windtunnel.load(write_design(_fins_left_to_default("\nposition = 250"), "placed.toml"))
    fins = [f for f in review(placed) if f.name == "fins"]
    assert [f.message for f in fins] == ["'3 trapezoidal fins' stand on a transition: their root follows a tapering "
                                         "surface the model takes at one radius"] and not fins[0].undecided
    from windtunnel.design_writer import to_toml
    default = windtunnel.load(write_design(_fins_left_to_default()))
    assert not default.fins[0].placed and placed.fins[0].placed
    assert "position = 250" not in to_toml(default) and "position = 250" in to_toml(placed)


def test_a_freeform_fin_drawn_forward_names_its_points_not_its_thickness(run_cli, write_design):
    """Points running forward from the root leading edge ([[0,0],[-20,50],[-40,50],[-50,0]]) were refused as
    "fins[0].thickness: is thicker than the fin's root chord (0 mm)" though the 2 mm plate is fine: the root's
    trailing edge lay at x = -50 mm, ahead of its leading edge."""
    fins = ('[[fins]]\nkind = "freeform"\ncount = 3\npoints = [[0,0],[-20,50],[-40,50],[-50,0]]\nthickness = 2\n'
            'material = "balsa"\n')
    start, end = ALPHA.index("[[fins]]"), ALPHA.index("[[mass]]")
    code, out, err = run_cli("analyze", write_design(ALPHA[:start] + fins + "\n" + ALPHA[end:]))
    assert code == 2 and out == "" and "Traceback" not in err
    assert err.strip().endswith(
        "fins[0].points: the root's trailing edge (the last point, x = -50 mm) lies ahead of its leading edge: x is "
        "measured aft from the root leading edge (x = 0), so the root ends at a positive x")


def test_a_motor_at_position_zero_is_told_what_position_is(run_cli, write_design):
    """`[motor] position = 0` (meant "0 from the tail", flush) said only "must be > 0 (got 0 mm)"."""
    code, out, err = run_cli("analyze", write_design(ALPHA.replace("# position = 270 ", "position = 0 ", 1)))
    assert code == 2 and out == "" and err.strip().endswith(
        "motor.position: is the motor's aft end from the nose tip, so 0 puts it at the tip: leave position out for "
        "the motor flush with the aft end")


def test_a_nose_weight_in_grams_typed_in_a_file_of_ounces_is_asked_about(write_design):
    """Big Von Kármán in ounces with 5 cm fins and a 30 g nose weight typed `mass = 30`: read as 30 oz (850 g, 1.3
    times the rest of the rocket with its motor), OVERSTABLE 5.22 cal, GO; as the 30 g meant, 0.80 cal, NO-GO. Now
    asked, with the margin read in grams (one reading GO, the other NO-GO); written with its unit, it is not."""
    import windtunnel
    from windtunnel.plausibility import review
    big = (EXAMPLES / "big_vonkarman.toml").read_text(encoding="utf-8")
    for old, new in (('mass = "g"', 'mass = "oz"'), ("mass = 60", "mass = 2.1"), ("mass = 40", "mass = 1.4"),
                     ("span = 10\n", "span = 5\n")):
        assert old in big
        big = big.replace(old, new)
    weight = '\n[[mass]]\nname = "nose weight"\nmass = {}\nposition = 15\n'
    found = [f for f in review(windtunnel.load(write_design(big + weight.format("30")))) if "times all" in f.message]
    assert len(found) == 1 and found[0].undecided and found[0].message == (
        "'nose weight' (30 oz, 850 g) weighs 1.3 times all the rest of the rocket with its motor: did you mean mass = "
        '"30 g"? Write it with its unit either way ("30 oz" for a payload that heavy). Read so, the launch margin is '
        "0.80 cal, not 5.22")
    written = windtunnel.load(write_design(big + weight.format('"30 oz"'), "written.toml"))
    assert not [f for f in review(written) if "times all" in f.message]
