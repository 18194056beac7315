"""A path typed with Windows' backslashes, on a system whose folders are separated by "/": said, with the fix."""
from __future__ import annotations

import os

import pytest

pytestmark = pytest.mark.skipif(os.sep != "/", reason="a backslash separates folders on Windows")


def test_a_relative_windows_path_is_answered_with_its_slashes(run_cli, monkeypatch, tmp_path):
    from conftest import EXAMPLES
    monkeypatch.chdir(EXAMPLES.parent)
    code, _, err = run_cli("analyze", "examples\\alpha.toml")
    assert code == 2 and "did you mean examples/alpha.toml? (folders are separated by / here, not \\)" in err
    code, _, err = run_cli("analyze", "examples/alpha.toml", "--with", "extras\\mine.toml")
    assert code == 2 and "Did you mean" not in err and "extras/mine.toml does not exist either" in err, err
    code, _, err = run_cli("analyze", "examples\\nothere.toml")   # (tester recheck12: a fix offered that is none)
    assert code == 2 and "did you mean" not in err and "examples/nothere.toml does not exist either" in err, err


def test_a_windows_drive_path_asks_for_the_path_on_this_machine(run_cli, tmp_path):
    code, _, err = run_cli("analyze", "C:\\Users\\me\\rocket.toml")
    assert code == 2 and "a Windows path (C:\\…): give the file's path on this machine" in err


def test_a_batch_glob_with_backslashes(run_cli, tmp_path, monkeypatch):
    (tmp_path / "club").mkdir()
    (tmp_path / "club" / "a.toml").write_text("")
    monkeypatch.chdir(tmp_path)
    code, _, err = run_cli("batch", "club\\*.toml", "--workers", "1")
    assert code == 2 and "did you mean club/*.toml?" in err


@pytest.mark.parametrize("args, option", [
    (("report", "ALPHA", "-o", "scratch\\r.pdf"), "-o"),
    (("export", "ALPHA", "-o", "scratch\\r.stl"), "-o"),
    (("fly", "ALPHA", "--plot", "scratch\\r.png"), "--plot"),
    (("sweep", "ALPHA", "--vary", "fins.span=40,50", "-o", "scratch\\r.csv", "--workers", "1"), "-o"),
])
def test_an_output_path_with_backslashes_beside_its_folder_is_refused_with_its_slashes(run_cli, monkeypatch, tmp_path,
                                                                                        args, option):
    """`report alpha.toml -o 'scratch\\r.pdf'` wrote a file named "scratch\\r.pdf" here in silence (tester
    recheck13), where an input so typed is answered with its slashes."""
    from conftest import EXAMPLES
    (tmp_path / "scratch").mkdir()
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli(*(str(EXAMPLES / "alpha.toml") if a == "ALPHA" else a for a in args))
    name = args[args.index(option) + 1]
    assert code == 2 and out == "" and err.strip() == (
        f"windtunnel: error: {name}: {option}: did you mean {name.replace(chr(92), '/')}? (folders are separated by "
        "/ here, not \\)"), err
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["scratch"]   # nothing written
    code, _, err = run_cli("report", EXAMPLES / "alpha.toml", "-o", "C:\\Users\\me\\r.pdf")
    assert code == 2 and "-o: a Windows path (C:\\…): give the file's path on this machine" in err, err


def test_click_s_missing_path_is_shown_as_typed(run_cli, monkeypatch):
    """`--with 'meshes\\extras\\alpha.toml'` was shown as 'meshes\\\\extras\\\\alpha.toml' (click's repr)."""
    from conftest import EXAMPLES
    monkeypatch.chdir(EXAMPLES.parent)
    code, _, err = run_cli("analyze", "meshes/alpha.stl", "--units", "mm", "--with", "meshes\\extras\\alpha.toml")
    assert code == 2 and "File 'meshes\\extras\\alpha.toml' does not exist. Did you mean meshes/extras/alpha.toml? " \
                         "(folders are separated by / here, not \\)" in err, err
