import pytest

from windtunnel import units


@pytest.mark.parametrize("text, kind, expected", [
    ("24.8 mm", "length", 0.0248),
    ("1 in", "length", 0.0254),
    ("0.98 in", "length", 0.98 * 0.0254),
    ("2 ft", "length", 0.6096),
    ("12 g", "mass", 0.012),
    ("1 lb", "mass", 0.45359237),
    ("3oz", "mass", 3 * 0.028349523125),
    ("1e3 mm", "length", 1.0),
])
def test_strings_with_units(text, kind, expected):
    assert units.parse(text, kind, "m") == pytest.approx(expected, rel=1e-12)


def test_bare_numbers_take_the_default_unit():
    assert units.parse(70, "length", "mm") == pytest.approx(0.07)
    assert units.parse("70", "length", "mm") == pytest.approx(0.07)
    assert units.parse(8, "mass", "g") == pytest.approx(0.008)


@pytest.mark.parametrize("bad", ["12 furlongs", "mm", "", "twelve", True, [1, 2]])
def test_not_a_unit(bad):
    with pytest.raises(units.UnitError):
        units.parse(bad, "length", "m")


def test_round_trip_to_display_units():
    assert units.to(units.parse("3.5 in", "length", "m"), "in") == pytest.approx(3.5)


@pytest.mark.parametrize("kind, example", [("speed", '"5 m/s"'), ("density", '"1240 kg/m3"'), ("length", '"24.8 mm"')])
def test_a_quantity_not_read_is_shown_one_of_its_own_kind(kind, example):
    """`--density nan` was told 'such as "24.8 mm"', a length."""
    with pytest.raises(units.UnitError, match=f"is not a number with a unit \\(such as {example}\\)"):
        units.parse("abc", kind, "m")
