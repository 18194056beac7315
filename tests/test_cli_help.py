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


def test_every_paper_option_takes_any_case(run_cli):
    """`--paper A4` was refused where `a4` worked: each command that takes --paper reads it in any case."""
    import importlib

    params = {name: importlib.import_module(f"windtunnel.commands.{name}").command.params for name in COMMANDS}
    taking = {name: p for name, ps in params.items() for p in ps if p.name == "paper"}
    assert set(taking) == {"report", "batch", "worksheet"}
    for name, param in taking.items():
        assert param.type_cast_value(None, "A4") == "a4" and param.type_cast_value(None, "Letter") == "letter", name
    code, out, err = run_cli("worksheet", "--paper", "A3")
    assert code == 2 and "--paper" in err
