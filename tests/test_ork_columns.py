"""A stored flight's columns read whatever language OpenRocket saved them in (inputs/ork/columns.py).

The reference is the pods file's own stored flights (OpenRocket 24.12, English names): renamed column by column
into each language's names as OpenRocket's messages_<lang>.properties give them, the same numbers are read.
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from test_ork_stored_flights import PODS

from windtunnel.inputs.ork import container
from windtunnel.inputs.ork.columns import READ, TRANSLATIONS, english, unread_language
from windtunnel.inputs.ork.compare import stored_point
from windtunnel.inputs.ork.motor import stored_thrust


def _renamed(root, names: dict):
    """A copy of ``root`` with every databranch's column names replaced by ``names``, written as OpenRocket
    writes them (the names comma-joined in ``types``)."""
    copy = ET.fromstring(ET.tostring(root))
    for branch in copy.iter("databranch"):
        branch.set("types", ",".join(names.get(t, t) for t in branch.get("types").split(",")))
    return copy


def _config_ids(root):
    return [c.get("configid") for c in root.find("rocket").findall("motorconfiguration")]


def _same(a, b):
    assert a.keys() == b.keys()
    for key in a:
        x, y = a[key], b[key]
        if isinstance(x, float) and math.isnan(x):
            assert math.isnan(y), key
        elif isinstance(x, np.ndarray):
            np.testing.assert_array_equal(x, y)
        else:
            assert x == y, key


@pytest.mark.parametrize("language", sorted(TRANSLATIONS))
def test_each_language_reads_the_numbers_the_english_names_do(language):
    root = container.parse(PODS)
    names = {english_name: name for english_name, name in zip(READ, TRANSLATIONS[language]) if name}
    renamed = _renamed(root, names)
    assert any(n in b.get("types").split(",") for b in renamed.iter("databranch") for n in names.values())
    ids = _config_ids(root)
    points = 0
    for config_id in ids:
        ours, theirs = stored_point(renamed, config_id, 1, None), stored_point(root, config_id, 1, None)
        assert (ours is None) == (theirs is None)
        if theirs is not None:
            _same(ours, theirs)
            points += 1
        thrust, english_thrust = stored_thrust(renamed, config_id), stored_thrust(root, config_id)
        assert (thrust is None) == (english_thrust is None)
        if english_thrust is not None:
            _same(thrust, english_thrust)
    assert points > 0                                   # the file's flights are compared, not skipped
    assert any(stored_thrust(root, c) is not None for c in ids)


def test_no_name_is_read_as_two_columns():
    """A name two languages (or a language and English) give to different columns would be misread in one of
    them: every name maps to one column, and no translation is another column's English name."""
    seen: dict[str, str] = {}
    for language, names in TRANSLATIONS.items():
        assert len(names) == len(READ), language
        for english_name, name in zip(READ, names):
            if name is None:
                continue
            assert name == name.strip() and "," not in name, (language, name)   # types are comma-joined
            assert seen.setdefault(name, english_name) == english_name, (language, name)
            assert name not in READ or name == english_name, (language, name)


def test_a_trailing_space_and_the_english_fallback_are_read():
    # OpenRocket keeps a value's trailing space ("posizione CP " in messages_it.properties) and writes the
    # English name for a key its language lacks (German has no TYPE_MOTOR_MASS).
    types = ["Zeit", "posizione CP ", "Motor mass", "Schub", "Höhe"]
    assert english(types) == ["Time", "CP location", "Motor mass", "Thrust", "Höhe"]
    assert not unread_language(types)
    assert unread_language(["Tid", "Höjd"]) and not unread_language([""])
