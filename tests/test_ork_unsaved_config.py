"""A motor configuration with no saved simulation of its own is judged in the wind, and from the rod, that all the
file's other saved simulations agree on, and said so; where they disagree, in calm air (from the rail flown), said
so (saved_wind.launch_of, saved_wind.others_note). Copies of OpenRocket's reference files with the default
configuration's simulation removed, read with the values the file stores."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from windtunnel.inputs.ork import container
from windtunnel.inputs.ork.load import stored_launch
from windtunnel.inputs.ork.motor import motor_configuration
from windtunnel.inputs.ork.read import Reader

DATA = Path(__file__).resolve().parent / "data" / "ork"
PODS = DATA / "pods-airframes-and-winglets.ork"
SIMPLE = DATA / "a-simple-model-rocket.ork"


def _unsaved(source: Path, out: Path, **conditions) -> Path:
    """``source`` as plain XML without its default configuration's saved simulation; ``conditions``: tag → text set
    in each other simulation's <conditions> (the first only, for a key ending in ``_first``)."""
    root = container.parse(source)
    default = motor_configuration(Reader(str(source)), root.find("rocket"))
    sims = root.find("simulations")
    own = [s for s in sims if s.findtext("conditions/configid") == default]
    assert len(own) == 1 and len(sims) > 2
    sims.remove(own[0])
    for tag, text in conditions.items():
        for sim in (sims[:1] if tag.endswith("_first") else sims):
            sim.find(f"conditions/{tag.removesuffix('_first')}").text = text
    ET.ElementTree(root).write(out, encoding="utf-8", xml_declaration=True)
    return out


def _ready(out: str) -> str:
    return next(line for line in out.splitlines() if line.strip().startswith("ready:"))


def test_an_unsaved_configuration_is_judged_in_the_wind_its_file_s_others_agree_on(tmp_path, run_cli):
    """The pods example's default flies NO-GO in its own saved 2.24 m/s (GO in calm air). Without its simulation,
    its four others (all 2.24 m/s, 1.22 m rod) read a bare GO of calm air before; now the same NO-GO as the file
    with its own, named as theirs, and a note saying so; --wind 0 still judges calm air alone."""
    path = _unsaved(PODS, tmp_path / "pods.ork")
    launch = stored_launch(path)
    assert launch["wind"] is None and launch["rods"] == []   # (none of its own)
    assert launch["others"]["wind"] == stored_launch(PODS)["wind"]
    assert launch["others"]["rod"] == stored_launch(PODS)["rod"]
    _, own, _ = run_cli("analyze", PODS)
    _, out, _ = run_cli("analyze", path)
    assert "NO-GO" in _ready(own) and "NO-GO" in _ready(out)
    assert "saved simulations of the file's other configurations (2.24 m/s" in _ready(out)
    assert ("No saved OpenRocket simulation of this configuration; the file's others flew in 2.24 m/s from a 1.22 m "
            "rod; judged in that wind too") in out
    _, calm, _ = run_cli("analyze", path, "--wind", "0")
    assert "ready: GO" in _ready(calm)
    _, flown, _ = run_cli("fly", path)
    assert "saved simulations of the file's other configurations flew in wind (2.24 m/s" in flown


def test_others_that_disagree_on_the_wind_leave_calm_air_with_a_warning(tmp_path, run_cli):
    """One of the four flown in 6 m/s instead: no one wind is this configuration's day, so calm air (GO, as the
    reference's --wind 0), the disagreement the warning beside the verdict (and batch's warning_text); a --wind
    given is the day judged, and nothing is warned."""
    path = _unsaved(PODS, tmp_path / "split.ork", windaverage_first="6.0")
    assert stored_launch(path)["others"]["wind"] is None
    _, out, _ = run_cli("analyze", path)
    _, calm, _ = run_cli("analyze", PODS, "--wind", "0")
    assert "ready: GO" in _ready(out) and "ready: GO" in _ready(calm)
    said = ("No saved OpenRocket simulation of this configuration, and the file's others disagree on the wind "
            "(2.24 m/s and 6 m/s): judged in calm air, not in theirs")
    assert f"the first: {said}" in _ready(out)
    assert "the file's others flew in 2.24 m/s and 6 m/s from a 1.22 m rod" in out
    _, windy, _ = run_cli("analyze", path, "--wind", "1 m/s")
    assert said not in windy
    csv = tmp_path / "rows.csv"
    assert run_cli("batch", path, "-o", csv)[0] == 0
    assert said in csv.read_text(encoding="utf-8")


def test_an_unsaved_configuration_is_judged_from_the_rod_its_file_s_others_agree_on(tmp_path, run_cli):
    """The simple rocket's default is NO-GO from a 0.3 m rod (--rail "0.3 m" on the reference file). Its others
    all saved in calm air from 0.3 m: no --rail given, it is now judged from that rod too (saved_rod), not only
    from the 1 m default."""
    path = _unsaved(SIMPLE, tmp_path / "simple.ork", windaverage="0.0", launchrodlength="0.3")
    assert stored_launch(path)["others"]["rod"] == pytest.approx(0.3)
    _, short, _ = run_cli("analyze", SIMPLE, "--rail", "0.3 m", "--wind", "0")
    _, long, _ = run_cli("analyze", path, "--rail", "1 m")
    _, out, _ = run_cli("analyze", path)
    assert "NO-GO" in _ready(short) and "ready: GO" in _ready(long)
    assert "NO-GO" in _ready(out)
    assert "Judged from the 0.3 m rod of OpenRocket's saved simulations of the file's other configurations" in out
    assert "the file's others flew in calm air from a 0.3 m rod; judged from that rod too" in out


def test_others_that_disagree_on_the_rod_leave_the_rail_flown_with_a_warning(tmp_path, run_cli):
    """One of the simple rocket's four others launched from 0.3 m, the rest from OpenRocket's 1 m: judged from the
    1 m rail (GO, as the reference file is from its own 1 m) with the saved_rod warning; --rail given, none."""
    path = _unsaved(SIMPLE, tmp_path / "rods.ork", launchrodlength_first="0.3")
    assert stored_launch(path)["others"]["rod"] is None
    _, own, _ = run_cli("analyze", SIMPLE, "--wind", "0")
    _, out, _ = run_cli("analyze", path, "--wind", "0")
    assert "ready: GO" in _ready(own) and "ready: GO" in _ready(out)
    said = ("No saved OpenRocket simulation of this configuration, and the file's others disagree on the rod "
            "(0.3 m and 1 m): judged from the 1 m rail, not in theirs; --rail gives the day's.")
    assert "saved_rod" in out and said in out
    assert said not in run_cli("analyze", path, "--wind", "0", "--rail", "1 m")[1]
