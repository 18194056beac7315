"""Findings of the tester "stage" (staging and Mach > 1): a rocket unstable on the pad read INCOMPLETE where its margin
in flight is not covered; an upper stage's max-Mach time on its own motor's clock."""
from __future__ import annotations

from conftest import EXAMPLES, analyzed


def _short_fins(tmp_path, span=45):
    """examples/supersonic.toml with 250/200 × ``span`` mm fins: AR 2s²/A 0.40, whose supersonic lift is not covered
    (β·AR below 1 at Mach 1.5)."""
    text = (EXAMPLES / "supersonic.toml").read_text(encoding="utf-8")
    short = text.replace("root_chord = 160", "root_chord = 250").replace("tip_chord = 50", "tip_chord = 200") \
        .replace("span = 70", f"span = {span}").replace("sweep = 110", "sweep = 50")
    assert short.count("= 250") == 1 and f"span = {span}" in short
    path = tmp_path / "short_fins.toml"
    path.write_text(short, encoding="utf-8")
    return path


def test_a_rocket_unstable_at_launch_is_unstable_though_its_margin_in_flight_is_not_covered(tmp_path, run_cli):
    """−0.79 cal at launch, flying to Mach 1.51 on fins whose lift there is not covered: the verdict read INCOMPLETE
    ("Cannot assess the margin in flight"). The verdict is the smallest margin's, and the launch's is already in
    the unstable band: an unknown one cannot raise it. Now UNSTABLE, the reason saying what is not assessed, the
    coverage row still there."""
    data, checks = analyzed(run_cli, _short_fins(tmp_path))
    assert data["launch"]["margin_cal"] < 0
    assert data["verdict"] == "unstable", data["reason"]
    assert data["reason"].startswith("The CP is 0.79 calibers ahead of the CG at launch")
    assert "Cannot assess the margin in flight at Mach 1.51" in data["reason"]
    assert data["ready"] == "no-go"
    assert checks["coverage"]["status"] == "fail"
    assert checks["coverage"]["message"].startswith("Cannot assess the margin in flight at Mach 1.51")


def test_a_rocket_stable_at_launch_whose_margin_in_flight_is_not_covered_stays_incomplete(tmp_path, run_cli):
    """The same fins with 900 g of nose weight: 1.78 cal at launch, and its margin at Mach 1.18 not covered: the
    verdict cannot be known (the unknown margin may be the smallest), INCOMPLETE as before."""
    path = _short_fins(tmp_path)
    text = path.read_text(encoding="utf-8").replace("mass = 220", "mass = 900").replace("position = 330",
                                                                                         "position = 150")
    path.write_text(text, encoding="utf-8")
    data, checks = analyzed(run_cli, path)
    assert data["launch"]["margin_cal"] > 1
    assert data["verdict"] == "incomplete" and data["ready"] == "incomplete"
    assert data["reason"].startswith("Cannot assess the margin in flight at Mach 1.18")
    assert checks["coverage"]["status"] == "fail"
