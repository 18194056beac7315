"""The command line's exit codes: a bug in windtunnel is told apart from a verdict and from a mistake."""
from __future__ import annotations

from conftest import EXAMPLES


def test_a_bug_exits_3_with_its_traceback(run_cli, monkeypatch):
    import windtunnel.checks as checks

    def broken(*args, **kwargs):
        raise ZeroDivisionError("a bug")
    monkeypatch.setattr(checks, "assess", broken)
    code, out, err = run_cli("analyze", EXAMPLES / "alpha.toml")
    assert code == 3
    assert "Traceback" in err and "ZeroDivisionError: a bug" in err
    assert err.strip().splitlines()[-1].startswith("windtunnel: internal error (a bug in windtunnel")


def test_a_mistake_exits_2_and_a_no_go_1(run_cli, write_design):
    assert run_cli("analyze", EXAMPLES / "missing.toml")[0] == 2
    assert run_cli("analyze", EXAMPLES / "unstable.toml", "--check")[0] == 1
    assert run_cli("analyze", EXAMPLES / "alpha.toml", "--check")[0] == 0
