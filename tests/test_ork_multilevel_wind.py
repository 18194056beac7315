"""An .ork whose saved simulations flew OpenRocket 24.12's multi-level wind is judged in that wind, not in the
unused average model's <windaverage> saved beside it (inputs/ork/stored_wind.py)."""
from __future__ import annotations

import json
import math
import re
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

from windtunnel.inputs.ork import stored_wind
from windtunnel.inputs.ork.load import stored_launch

SIMPLE = Path(__file__).resolve().parents[1] / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"
LEVELS = ('<wind model="multilevel" altituderef="agl"><windlevel altitude="0.0" speed="9.5" direction="1.5708" '
          'standarddeviation="0.95"/><windlevel altitude="100.0" speed="12.0" direction="1.5708" '
          'standarddeviation="1.2"/></wind>')


def _multilevel(tmp_path, model: str = "MultiLevel") -> Path:
    """The simple rocket, every saved run flown in 9.5 m/s at the ground, 12 m/s from 100 m (its <windaverage>
    still OpenRocket's 2 m/s)."""
    with zipfile.ZipFile(SIMPLE) as z:
        text = z.read("rocket.ork").decode("utf-8")
    text = text.replace("<windmodeltype>Average</windmodeltype>", f"<windmodeltype>{model}</windmodeltype>")
    text, n = re.subn(r'<wind model="multilevel".*?</wind>', LEVELS, text, flags=re.S)
    assert n == 5 and "<windaverage>2.0</windaverage>" in text
    path = tmp_path / "multilevel.ork"
    path.write_text(text, encoding="utf-8")
    return path


def test_saved_multilevel_wind_is_the_one_read(tmp_path):
    """At 10 m: 9.5 + 0.1 (12 − 9.5) = 9.75 m/s, σ 0.975 m/s (10 %); it read <windaverage>'s 2 m/s. The same file
    naming the average model keeps reading 2 m/s, 10 %."""
    assert stored_launch(_multilevel(tmp_path))["wind"] == pytest.approx((9.75, 0.1))
    assert stored_launch(_multilevel(tmp_path, "Average"))["wind"] == pytest.approx((2.0, 0.1))


def _conditions(ref: str, levels: list[tuple[float, float, float]]):
    xml = "".join(f'<windlevel altitude="{a}" speed="{s}" direction="{d}" standarddeviation="{0.1 * s}"/>'
                  for a, s, d in levels)
    return ET.fromstring(f'<conditions><windmodeltype>MultiLevel</windmodeltype><windaverage>2.0</windaverage>'
                         f'<wind model="multilevel" altituderef="{ref}">{xml}</wind></conditions>')


def test_levels_as_openrocket_interpolates_them():
    """MultiLevelPinkNoiseWindModel: levels above sea level (msl) are met 10 m above the site; between two, the
    velocity vectors interpolate (5 m/s from the east and from the north, halfway: 5/√2); beyond the ends, the
    end level."""
    msl = _conditions("msl", [(1000.0, 4.0, 0.0), (1100.0, 6.0, 0.0)])
    assert stored_wind.at_height(msl, 1000.0)[0] == pytest.approx(4.2)
    assert stored_wind.at_height(msl, 0.0)[0] == pytest.approx(4.0)      # below the lowest level
    assert stored_wind.at_height(msl, 1500.0)[0] == pytest.approx(6.0)   # above the highest
    turned = _conditions("agl", [(0.0, 5.0, 0.0), (20.0, 5.0, math.pi / 2)])
    speed, turbulence, direction = stored_wind.at_height(turned, 0.0)
    assert speed == pytest.approx(5 / math.sqrt(2)) and direction == pytest.approx(math.pi / 4)
    assert turbulence == pytest.approx(0.5 / speed)
    assert stored_wind.flown(_conditions("agl", []))[0] == 2.0   # no readable level: the average model's


def test_analyze_warns_in_the_saved_multilevel_wind(run_cli, tmp_path):
    """GO in calm air with no word of the designer's 9.5–12 m/s: now judged in 9.75 m/s too, the saved_wind check."""
    code, out, _ = run_cli("analyze", _multilevel(tmp_path), "--json")
    doc = json.loads(out)
    check = next(c for c in doc["checks"] if c["name"] == "saved_wind")
    assert doc["ready"] == "no-go" and check["status"] == "fail"
    assert "(9.75 m/s, turbulence 10 %)" in check["message"] and "In calm air GO" in check["message"]


def test_saved_runs_in_different_winds_give_the_strongest(tmp_path):
    """The simple rocket's default configuration saved twice, in 2 m/s and (a copy) in 9.5 m/s: the winds
    differing, none was read and analyze said nothing of the 9.5 m/s run (margin 0.70 cal there, no-go)."""
    with zipfile.ZipFile(SIMPLE) as z:
        text = z.read("rocket.ork").decode("utf-8")
    run = next(s for s in re.findall(r"<simulation status=.*?</simulation>", text, re.S)
               if "<name>Simulation 4</name>" in s)
    windy = run.replace("<name>Simulation 4</name>", "<name>Windy day</name>").replace(
        "<windaverage>2.0</windaverage>", "<windaverage>9.5</windaverage>")
    path = tmp_path / "two_winds.ork"
    path.write_text(text.replace(run, run + windy), encoding="utf-8")
    assert stored_launch(path)["wind"] == pytest.approx((9.5, 0.1))
    assert stored_launch(path, "1")["wind"] == pytest.approx((2.0, 0.1))   # configuration 1: one run, as before
