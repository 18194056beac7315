"""A sweep chunk's rockets built from parts kept by their tables' value (inputs/kept_parts.py), against the same
variants built fresh, nothing kept: the same rockets, the same rows to the last digit, every error its own."""
from __future__ import annotations

import copy
import math
import os
import time
import tomllib

import pytest

from windtunnel.errors import InputError
from windtunnel.inputs import design, files, kept_parts
from windtunnel.studies import sweep

from conftest import EXAMPLES

ALPHA = EXAMPLES / "alpha.toml"
FILE = str(ALPHA)


def fresh(build):
    """``build()`` with nothing kept before it (and nothing it reads kept after)."""
    kept_parts._kept.cache_clear()
    try:
        return build()
    finally:
        kept_parts._kept.cache_clear()


def alpha(**tables) -> dict:
    data = tomllib.loads(ALPHA.read_text())
    data.update(copy.deepcopy(tables))
    return data


def mixed_chunk() -> list[dict]:
    """Variants of alpha.toml as a sweep's chunk might hold them: most tables the same in each (shared, as
    vary.apply shares them), the fins varied, their count changed, tube fins and a pod added, two that fail."""
    base = tomllib.loads(ALPHA.read_text())
    fins = base["fins"][0]

    def with_fins(**fields):
        return {**base, "fins": [{**fins, **fields}]}
    return [with_fins(span=40), with_fins(span=45), with_fins(count=4), with_fins(span=-5),
            {**base, "tube_fins": [{"count": 6, "length": 50, "thickness": 0.4, "density": 900}]},
            {**base, "pod": [{"count": 2, "offset": 30, "position": 200,
                              "component": [{"kind": "nose", "length": 20, "diameter": 12, "density": 900},
                                            {"kind": "body", "length": 40, "diameter": 12, "thickness": 0.5,
                                             "density": 700}]}]},
            with_fins(position=400), with_fins(span=40), with_fins(count=3, span=50.0)]


def same(a, b) -> bool:
    """Rows equal to the last digit (NaN as NaN), and in the same words."""
    if isinstance(a, float) and isinstance(b, float):
        return a == b or math.isnan(a) and math.isnan(b)
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    return type(a) is type(b) and a == b


def test_a_chunk_built_from_kept_parts_is_each_variant_built_fresh():
    datas = mixed_chunk()
    kept_parts._kept.cache_clear()
    rows = sweep.chunk_rows(datas, FILE, sweep.SweepOptions())
    alone = [fresh(lambda: sweep.variant_row(d, FILE, sweep.SweepOptions())) for d in datas]
    assert all(same(r, a) for r, a in zip(rows, alone)), [(r, a) for r, a in zip(rows, alone) if not same(r, a)]
    assert "span" in rows[3]["error"] and "behind the rocket" in rows[6]["error"]   # each its own error
    assert "error" not in rows[4] and "error" not in rows[5]


def test_kept_parts_are_the_fresh_ones_and_shared_only_between_rockets():
    datas = mixed_chunk()
    built = []
    for d in datas:
        try:
            built.append(design.from_dict(d, FILE, base=ALPHA.parent))
        except InputError:
            built.append(None)
    for d, rocket in zip(datas, built):
        if rocket is not None:
            assert rocket == fresh(lambda: design.from_dict(d, FILE, base=ALPHA.parent))
    first, again = built[0], built[7]            # the same tables: the same parts, each rocket its own
    assert first is not again and first.fins[0] is again.fins[0] and first.body == again.body
    assert built[8].fins[0] is not first.fins[0]   # 50.0 is not 40, nor is it the file's 50 read as an int
    assert built[8].fins[0] == fresh(lambda: design.from_dict(datas[8], FILE, base=ALPHA.parent)).fins[0]
    # two alike tables read as two parts, told by identity (masses: two fin sets alike stand in one place, refused)
    weight = {"name": "nose weight", "mass": 5, "position": 40}
    twins = design.from_dict(alpha(mass=[weight] * 2), FILE, base=ALPHA.parent)
    assert twins.masses[0] == twins.masses[1] and twins.masses[0] is not twins.masses[1]


def test_a_value_kept_is_told_from_another_of_the_same_python_equality():
    a, b, c = (design.from_dict(alpha(mass=[{"name": "w", "mass": m, "position": 120}]), FILE, base=ALPHA.parent)
               for m in (8, 8.0, 8))
    assert a.masses[0] is c.masses[0] and a.masses[0] is not b.masses[0]   # 8 and 8.0 kept apart
    with pytest.raises(InputError, match="count"):   # true == 1 in Python: a count of true is still refused
        for count in (1, True):
            design.from_dict(alpha(fins=[{**alpha()["fins"][0], "count": count}]), FILE, base=ALPHA.parent)


def test_a_failing_table_is_read_again_and_says_its_own_error():
    data = alpha(fins=[{**alpha()["fins"][0], "span": -5}])
    said = []
    for _ in range(2):
        with pytest.raises(InputError) as caught:
            design.from_dict(data, FILE, base=ALPHA.parent)
        said.append(caught.value.line())
    assert said[0] == said[1] and "fins[0].span" in said[0]


def test_a_motor_file_changed_since_is_read_again(write_design, tmp_path, monkeypatch):
    eng = tmp_path / "m.eng"
    curve = "M1 18 70 5 0.0125 0.0241 Test\n0.1 10.0\n0.5 10.0\n1.0 0.0\n;\n"
    path = write_design(ALPHA.read_text().replace('file = "Estes_C6.eng"', 'file = "m.eng"'), "d.toml")

    def written(text: str, age: float):
        """The motor file rewritten (the same size: only its times tell), modified ``age`` s ago."""
        eng.write_text(text)
        os.utime(eng, (time.time() - age, time.time() - age))
        return design.load(path).motor

    just = written(curve, 0.0)     # changed a moment ago: read every time (its next change may keep its times)
    assert design.load(path).motor is not just and design.load(path).motor == just
    monkeypatch.setattr(files, "SETTLED_NS", 0)    # every file's times settled
    old = written(curve, 100.0)
    assert design.load(path).motor is old                  # kept: not read again
    new = written(curve.replace("0.5 10.0", "0.5 12.5"), 50.0)
    assert new.motor.thrust != old.motor.thrust            # another modified time: read again
    assert new == fresh(lambda: design.load(path)).motor



def test_a_chunk_of_varied_fins_leaves_the_body_and_motor_read_before_kept():
    """A sweep chunk reads its design whole once and then only the varied fin tables (inputs/variant_reader.py):
    more fin sets than any one store holds do not push out the body and motor read before, so the next chunk's
    design read whole has the same objects, which every store by value then finds by identity."""
    from windtunnel.inputs.variant_reader import Reader
    base = alpha()
    fins = base["fins"][0]
    chunk = [base] + [{**base, "fins": [{**fins, "span": 30 + k / 10}]} for k in range(200)]

    def two_chunks():
        read = Reader(FILE, ALPHA.parent)
        rockets = [read.rocket(d) for d in chunk]
        return rockets, Reader(FILE, ALPHA.parent).rocket(base)   # the next chunk's first variant, read whole
    rockets, again = fresh(two_chunks)
    assert all(a is b for a, b in zip(again.body, rockets[0].body, strict=True)) and again.motor is rockets[0].motor
    assert again.fins[0] is not rockets[0].fins[0]   # the fin set read 200 sets ago: pushed out of its own store
    assert again == rockets[0]
