"""Every command's --help, as a user reads it."""
from __future__ import annotations

import pytest

COMMANDS = ("analyze", "report", "pivot", "demo", "worksheet", "fly", "export", "motors", "sweep", "batch",
            "dispersion")


@pytest.mark.parametrize("command", COMMANDS)
def test_help_shows_no_unbounded_range_as_none(run_cli, command):
    """An option with no bounds (pivot's and demo's --roll) shows no range, not click's "[x<=None]"."""
    code, out, err = run_cli(command, "--help")
    assert code == 0, err
    assert "None" not in out, [line for line in out.splitlines() if "None" in line]
