"""kept.by_value: results kept by value, unhashable arguments worked out each time, a function's own errors once."""
import copy
import pickle
from dataclasses import astuple, dataclass

import pytest

from windtunnel import kept
from windtunnel.errors import MAX_MESSAGE, MAX_PART, InputError


def test_kept_by_value_keeps_hashable_calls_and_works_out_unhashable_ones_each_time():
    calls = []

    @kept.by_value(8)
    def total(values):
        calls.append(values)
        return sum(values)

    assert total((1, 2)) == total((1, 2)) == 3 and len(calls) == 1
    assert total([1, 2]) == total([1, 2]) == 3 and len(calls) == 3


def test_a_kept_functions_own_type_error_is_raised_once_not_retried():
    calls = []

    @kept.by_value(8)
    def broken(value):
        calls.append(value)
        raise TypeError("its own")

    with pytest.raises(TypeError, match="its own"):
        broken(1.0)
    assert calls == [1.0]


def test_a_long_message_keeps_its_remedy_while_a_huge_file_name_is_cut():
    remedy = "give --motor FILE.eng"
    line = InputError("x" * 5000, "motor", "m" * 400 + remedy).line()
    assert line.endswith(remedy) and line.startswith("x" * (MAX_PART - 1) + "…")
    assert len(InputError("", "f", "y" * 5000).line()) == len("f: ") + MAX_MESSAGE


@kept.hash_kept
@dataclass(frozen=True)
class _Part:   # (at the module's top level: pickled by name)
    name: str
    size: float


def test_a_kept_hash_is_the_values_own_and_goes_with_no_copy_or_pickle():
    """``kept.hash_kept``: the dataclass's own hash, worked out once; a copy or a pickled value (another process's
    strings hash otherwise) works its own out."""
    p = _Part("nose", 0.1)
    assert hash(p) == hash(astuple(p)) == hash(p) and p.__dict__["_hash"] == hash(astuple(p))
    for other in (copy.copy(p), copy.deepcopy(p), pickle.loads(pickle.dumps(p))):
        assert other == p and "_hash" not in other.__dict__ and hash(other) == hash(p)
    assert {p: 1}[_Part("nose", 0.1)] == 1


def test_kept_cached_works_out_once_per_instance_and_reads_as_an_attribute_after():
    calls = []

    class Held:
        def __init__(self, n):
            self.n = n

        @kept.cached
        def double(self):
            """Twice n."""
            calls.append(self.n)
            return 2 * self.n

    a, b = Held(1), Held(5)
    assert (a.double, a.double, b.double) == (2, 2, 10) and calls == [1, 5]
    assert a.__dict__["double"] == 2 and Held.double.__doc__ == "Twice n."
