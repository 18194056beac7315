"""The design tester's findings, seventh round (fix-design): hand-written designs whose reading a builder's slip
turns from NO-GO to GO: a boat tail's diameters typed swapped, fins left to default onto a boat tail."""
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
