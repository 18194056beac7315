"""Findings of the studies tester: a motor file's folder typed wrong, a sweep's smallest margin, batch's words,
a --vary's bare numbers, a calm dispersion's ground plot."""
from __future__ import annotations

from pathlib import Path

from windtunnel.inputs.motors import bundled_folder

ALPHA = Path(__file__).resolve().parents[1] / "examples" / "alpha.toml"


def _alpha_with_motor_file(tmp_path: Path, file: str) -> Path:
    text = ALPHA.read_text(encoding="utf-8")
    start = text.index("[motor]")
    end = text.index("\n[", start + 1)
    path = tmp_path / "design.toml"
    path.write_text(text[:start] + f'[motor]\nfile = "{file}"\nmount_diameter = 18\n' + text[end:], encoding="utf-8")
    return path


def test_a_motor_file_in_a_folder_that_is_not_there_is_refused_not_the_bundled_one(run_cli, tmp_path):
    (tmp_path / "mymotors").mkdir()
    (tmp_path / "mymotors" / "Estes_C6.eng").write_bytes((bundled_folder() / "Estes_C6.eng").read_bytes())
    design = _alpha_with_motor_file(tmp_path, "mymotor/Estes_C6.eng")   # a slip for mymotors/
    for command in ("analyze", "fly"):
        code, out, err = run_cli(command, design)
        assert code == 2, (command, out)
        assert "motor.file: motor file not found" in err
        assert "there is no folder" in err and "did you mean" in err and "mymotors/Estes_C6.eng?" in err


def test_a_motor_file_in_a_folder_that_lacks_it_is_refused(run_cli, tmp_path):
    (tmp_path / "mymotors").mkdir()
    code, _, err = run_cli("analyze", _alpha_with_motor_file(tmp_path, "mymotors/Estes_C6.eng"))
    assert code == 2 and "motor file not found" in err


def test_a_bare_motor_file_name_still_finds_the_bundled_file(run_cli, tmp_path):
    code, out, _ = run_cli("analyze", _alpha_with_motor_file(tmp_path, "Estes_C6.eng"))
    assert code == 0 and "motor Estes C6" in out
