"""An .ork motor whose forward end would run into the engine block of its own mount stops against it: flown
there, and said (inputs/ork/parts._into_block)."""
from __future__ import annotations

import zipfile
from pathlib import Path

import pytest

from windtunnel import load

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "ork"
SIMPLE = DATA / "a-simple-model-rocket.ork"


def _with_overhang(tmp_path, overhang: str) -> Path:
    with zipfile.ZipFile(SIMPLE) as z:
        text = z.read("rocket.ork").decode("utf-8")
    assert text.count("<overhang>0.003</overhang>") == 1
    path = tmp_path / f"overhang{overhang}.ork"
    path.write_text(text.replace("<overhang>0.003</overhang>", f"<overhang>{overhang}</overhang>"), encoding="utf-8")
    return path


def test_motor_into_its_engine_block_stops_against_it(tmp_path):
    """The simple rocket's 75 mm mount (330–405 mm) with its 5 mm block at 332–337 mm: its C6 (70 mm) at
    <overhang> -5 mm reached forward to 330 mm, 7 mm into the block, read there silently; it sits at +2 mm, its aft
    end at 407 mm. At the file's own +3 mm it clears the block by 1 mm: as placed, no word."""
    rocket = load(_with_overhang(tmp_path, "-0.005"))
    assert ("Inner Tube: the C6's forward end (330 mm from the nose tip) would run 7 mm into 'Engine block' "
            "(332–337 mm), where no motor fits: flown where it stops against the block, 7 mm further aft (<overhang> "
            "2 mm, not -5 mm)") in "\n".join(rocket.warnings)
    assert rocket.motor.x_aft == pytest.approx(0.407)
    clear = load(_with_overhang(tmp_path, "0.003"))
    assert clear.motor.x_aft == pytest.approx(0.408) and not any("Engine block'" in w for w in clear.warnings)


def test_the_pods_example_quest_d16_sits_against_its_block():
    """OpenRocket's pods example flies a Quest D16 (79.7 mm) in its 69.85 mm mount at the C6's 6.35 mm overhang:
    9.85 mm into the block, launch margin 1.03 cal, GO. Against the block the motor's aft end is 9.85 mm further
    aft (0.94 cal: no-go); the C6 of its default configuration is placed as the file says."""
    d16, c6 = load(DATA / "pods-airframes-and-winglets.ork", config="5"), load(DATA / "pods-airframes-and-winglets.ork")
    assert d16.motor.x_aft - (d16.motor.mount_aft + 0.00635) == pytest.approx(0.00985, abs=1e-5)
    assert c6.motor.x_aft - c6.motor.mount_aft == pytest.approx(0.00635)
