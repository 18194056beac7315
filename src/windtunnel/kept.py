"""Results of pure functions of frozen values (body segments, a body's tuple of them) kept by value, or kept on
the value itself (a rocket's, for one assessment)."""
from __future__ import annotations

from functools import lru_cache, wraps


def by_value(maxsize: int):
    """``fn`` with the results for the last ``maxsize`` arguments asked kept (``functools.lru_cache``): one
    assessment asks them of the same segments many times, and a sweep of other fields of the same segments in
    every variant. Arguments that cannot be hashed (a segment built by hand with a list) are worked out each
    time. What is kept is shared: a function returning an array returns it read-only."""
    def wrap(fn):
        kept = lru_cache(maxsize=maxsize)(fn)

        @wraps(fn)
        def call(*args, **kwargs):
            try:
                return kept(*args, **kwargs)
            except TypeError:
                try:
                    hash((args, tuple(kwargs.items())))
                except TypeError:   # unhashable arguments: worked out each time
                    return fn(*args, **kwargs)
                raise   # fn's own TypeError, raised once (not worked out a second time)
        call.cache_clear = kept.cache_clear   # nothing kept: a test's fresh result to compare the kept one with
        return call
    return wrap


def on(owner, key, make):
    """``make()``, kept on ``owner`` (a frozen value with a ``kept`` dict: ``model.Rocket``) under ``key``: a result
    of a pure function of it that one assessment asks more than once. An owner with no ``kept`` (a stand-in built
    by hand) has it worked out each time. What is kept is shared: keep only what nobody changes."""
    try:   # (the attribute read, not getattr's call: a sweep's every variant asks some sixty)
        store = owner.kept
        return store[key]
    except KeyError:
        store[key] = value = make()
        return value
    except (AttributeError, TypeError):   # no ``kept`` (or None), or a key that cannot be hashed (an array of Machs)
        return make()


class cached:   # noqa: N801 — used as a decorator, as functools.cached_property is
    """``functools.cached_property`` without its lock: worked out when first read and kept in the instance's
    ``__dict__`` (read after as a plain attribute). Python 3.11's takes a lock at every first read, 1–2 µs each, and
    a sweep's every variant has a dozen such reads of values made for it alone (an α model's term kinds, an
    envelope's limits). Two threads reading it first at once may both work it out: keep only pure functions of
    the instance (3.12's own is so, its lock removed)."""

    def __init__(self, fn):
        self.fn, self.name, self.__doc__ = fn, fn.__name__, fn.__doc__

    def __set_name__(self, owner, name: str) -> None:
        self.name = name

    def __get__(self, instance, owner=None):
        if instance is None:
            return self
        value = instance.__dict__[self.name] = self.fn(instance)
        return value


class Ahead:
    """Results of a pure function of frozen values worked out ahead for a batch (a sweep chunk's, together), found by
    value by the function's own per-value code before it works one out. Only the latest batch's are held: a new
    batch replaces them (a result not found is worked out as ever, so a batch another thread replaced only costs
    time)."""

    def __init__(self):
        self._found: dict = {}

    def keep(self, found: dict) -> None:
        """Hold ``found`` (value → result) in place of the batch before."""
        self._found = found

    def get(self, value):
        """The result kept for ``value``, None when there is none (or ``value`` cannot be hashed)."""
        try:
            return self._found.get(value)
        except TypeError:
            return None


def hash_kept(cls):
    """A frozen dataclass (with a ``__dict__``) whose hash, its own generated one, is worked out once and kept on
    the value: a sweep's variants share such values (a body's segments, a motor mount), and what is kept by value
    hashes them many times a variant, every field each time. The hash is left out of what is pickled or copied
    (``__getstate__``): it is this process's (a string's hash differs in another)."""
    generated = cls.__hash__

    def __hash__(self) -> int:
        try:
            return self.__dict__["_hash"]
        except KeyError:
            found = self.__dict__["_hash"] = generated(self)
            return found

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state.pop("_hash", None)
        return state

    cls.__hash__, cls.__getstate__ = __hash__, __getstate__
    return cls
