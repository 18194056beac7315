"""Output files are replaced atomically: a failed write leaves the old file and no temporary behind."""
import os
import stat

import pytest

from windtunnel.outputs import atomic_path, write_text


def test_success_replaces_with_normal_permissions(tmp_path):
    target = tmp_path / "out.txt"
    write_text(target, "new")
    assert target.read_text() == "new"
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~mask


def test_failure_keeps_the_old_file_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "report.pdf"
    target.write_text("good old report")
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("half-writ")
            raise RuntimeError("renderer crashed")
    assert target.read_text() == "good old report"
    assert [p.name for p in tmp_path.iterdir()] == ["report.pdf"]
