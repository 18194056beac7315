"""batch as a club runs it over a folder it did not tidy: a link that leads back into the folder, a second link to
a folder already searched, two students' files of one name."""
import glob
import os
import time
from pathlib import Path

import pytest

import windtunnel
from windtunnel.studies import batch


@pytest.fixture
def club(tmp_path):
    """A club's folder: designs in two subfolders (one name twice), a mesh, an .ork, a README (contents are never
    read by ``expand``)."""
    root = tmp_path / "club"
    for name in ("a/alpha.toml", "b/alpha.toml", "two_stage.toml", "c18.stl", "simple.ork", "README.txt",
                 "b/deep/pods.ork"):
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text("")
    return root


def test_a_recursive_glob_goes_round_no_link_loop(club, monkeypatch):
    """``'club/**/*.toml'`` over a folder holding ``loop -> .`` named each file forty times (glob followed the link
    until the system's limit), a row was named ``club/loop/loop/…/two_stage.toml``, and with a second such link glob
    ran on past a minute. Each file is one row now, by its own path: the files glob finds in the same folder without
    the links; each link is said as left out."""
    monkeypatch.chdir(club.parent)
    expected = {pattern: sorted(p for p in map(Path, glob.glob(pattern, recursive=True))
                                if p.is_file() and p.suffix in batch.suffixes())
                for pattern in ("club/**/*.toml", "club/**/*", "club/**/*.ork")}
    os.symlink(".", club / "loop")
    os.symlink("..", club / "b" / "up")   # (a second loop: with it glob.glob ran past a minute)
    for pattern, files in expected.items():
        started = time.monotonic()
        got, left, notes = batch.expand([pattern])
        assert time.monotonic() - started < 5
        assert got == files and notes == [], (pattern, got, notes)
        assert "club/loop/ (a link to a folder, not followed)" in left and "club/b/up/ (a link to a folder, not " \
            "followed)" in left, left


def test_a_link_to_another_folder_is_still_searched_once(club, tmp_path, monkeypatch):
    """A link to a folder outside (a shared drive's) is followed as glob follows it; a second link to the same folder
    is not searched again."""
    shared = tmp_path / "shared"
    shared.mkdir()
    (shared / "ivy.toml").write_text("")
    os.symlink(shared, club / "shared")
    os.symlink(shared, club / "again")
    monkeypatch.chdir(club.parent)
    got, left, _ = batch.expand(["club/**/ivy.toml"])
    assert got == [Path("club/again/ivy.toml")]   # (the first path to it, in order)
    assert left == ["club/shared/ (a link to a folder, not followed)"]


def test_two_files_of_one_name_get_two_reports_and_batch_says_whose(run_cli, tmp_path):
    """a/alpha.toml and b/alpha.toml (each student's folder) with --report-dir: two reports, neither replacing the
    other, and the one named apart (b-alpha.pdf) said on the terminal, whose table has no report column: a teacher
    was left to guess which PDF was whose."""
    import shutil

    import pypdf

    from conftest import EXAMPLES
    for folder, example in (("a", "alpha.toml"), ("b", "unstable.toml")):
        (tmp_path / folder).mkdir()
        shutil.copy(EXAMPLES / example, tmp_path / folder / "alpha.toml")
    reports = tmp_path / "reports"
    code, out, err = run_cli("batch", tmp_path / "a", tmp_path / "b", "--report-dir", reports, "--workers", "1")
    assert code == 0, err
    assert sorted(p.name for p in reports.iterdir()) == ["alpha.pdf", "b-alpha.pdf"]
    assert f"batch: 1 report named apart from its file, another file's name being the same: " \
           f"{tmp_path / 'b' / 'alpha.toml'} → {reports / 'b-alpha.pdf'}" in err, err
    for report, example in (("alpha.pdf", "alpha.toml"), ("b-alpha.pdf", "unstable.toml")):
        name = windtunnel.load(EXAMPLES / example).name   # each report of its own file's rocket
        assert name in pypdf.PdfReader(reports / report).pages[0].extract_text()
