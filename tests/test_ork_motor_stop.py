"""An .ork motor whose forward end runs into the engine block of its own mount (a slipped <overhang>) is said,
with where it really stands (inputs/ork/parts._into_block)."""
from __future__ import annotations

import zipfile
from pathlib import Path

from windtunnel import load

SIMPLE = Path(__file__).resolve().parents[1] / "tests" / "data" / "ork" / "a-simple-model-rocket.ork"


def _with_overhang(tmp_path, overhang: str) -> Path:
    with zipfile.ZipFile(SIMPLE) as z:
        text = z.read("rocket.ork").decode("utf-8")
    assert text.count("<overhang>0.003</overhang>") == 1
    path = tmp_path / f"overhang{overhang}.ork"
    path.write_text(text.replace("<overhang>0.003</overhang>", f"<overhang>{overhang}</overhang>"), encoding="utf-8")
    return path


def test_motor_into_its_engine_block_is_said(tmp_path):
    """The simple rocket's 75 mm mount (330–405 mm) with its 5 mm block at 332–337 mm: its C6 (70 mm) at
    <overhang> -5 mm would reach forward to 330 mm, 7 mm into the block, read silently; built so it sits at +2 mm.
    At the file's own +3 mm it clears the block by 1 mm: no word."""
    out = "\n".join(load(_with_overhang(tmp_path, "-0.005")).warnings)
    assert ("Inner Tube: the C6's forward end (330 mm from the nose tip) runs 7 mm into 'Engine block' "
            "(332–337 mm), where no motor fits: built so it stops against the block, 7 mm further aft (<overhang> 2 mm,"
            " not -5 mm)") in out
    assert not any("into 'Engine block'" in w for w in load(_with_overhang(tmp_path, "0.003")).warnings)
