"""Findings of the studies tester: the API's arguments (config as a number, to_json, analyze's options), the local
cluster's size, the JSON's reasons for an incomplete verdict."""
from __future__ import annotations

import pytest

import windtunnel
from windtunnel.errors import InputError

from conftest import ROOT

ORK = ROOT / "tests" / "data" / "ork"
SIMPLE = ORK / "a-simple-model-rocket.ork"
TWO_STAGE = ORK / "two-stage-high-power-rocket.ork"


def test_config_is_a_number_as_on_the_command_line_or_a_name():
    """config=2 was an AttributeError ('int' object has no attribute 'strip'); config='2' worked."""
    assert windtunnel.load(SIMPLE, config=2).motor.motor.designation == "B4" == \
        windtunnel.load(SIMPLE, config="2").motor.motor.designation
    two = windtunnel.analyze(windtunnel.load(TWO_STAGE, config=2))
    assert two.rocket.motor.motor.designation == "I357T"
    for wrong in (2.0, True, [2]):
        with pytest.raises(InputError) as caught:
            windtunnel.load(SIMPLE, config=wrong)
        assert caught.value.field == "config" and f"its number from 1 or its name, not {wrong!r}" in str(caught.value)


def test_local_workers_are_no_more_than_the_tasks_and_more_than_the_cores_is_said(monkeypatch, capsys):
    """--workers 100 on 4 flights started 100 worker processes on 2 cores (34 Dask warnings, never finished)."""
    from windtunnel.studies import engine

    started = []

    class Started(Exception):
        pass

    def local(size):
        started.append(size)
        raise Started

    monkeypatch.setattr(engine, "cores", lambda: 2)
    monkeypatch.setattr(engine, "_local", local)
    with pytest.raises(Started):
        engine.run(lambda chunk: chunk, lambda chunk: (chunk,), list(range(4)), workers=100)
    assert started == [4]
    assert capsys.readouterr().err == ("windtunnel: warning: --workers 100 is more than this machine's 2 cores; "
                                       "4 worker processes used (one per task at most)\n")
    with pytest.raises(Started):
        engine.run(lambda chunk: chunk, lambda chunk: (chunk,), list(range(40)), workers=2)
    assert started[-1] == 2 and capsys.readouterr().err == ""   # as many as the cores: nothing to say

