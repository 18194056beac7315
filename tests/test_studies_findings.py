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
