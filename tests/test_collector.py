"""The cyclic garbage collector paused while a study's chunk runs, and as it was afterwards."""
import gc
import threading

import pytest

from windtunnel.studies.collector import paused


@pytest.fixture(autouse=True)
def collector_restored():
    was = gc.isenabled()
    yield
    (gc.enable if was else gc.disable)()


def test_paused_inside_and_resumed_after_even_when_the_chunk_fails():
    gc.enable()
    inside = paused(gc.isenabled)
    assert inside() is False and gc.isenabled()

    @paused
    def failing():
        raise ValueError("a variant's bug")
    with pytest.raises(ValueError):
        failing()
    assert gc.isenabled()


def test_left_off_when_it_was_off_before():
    gc.disable()
    assert paused(lambda: 1)() == 1 and not gc.isenabled()


def test_chunks_in_threads_resume_it_only_when_the_last_ends():
    gc.enable()
    first_in, second_done, states = threading.Event(), threading.Event(), []

    @paused
    def long_chunk():
        first_in.set()
        second_done.wait(5)
        states.append(gc.isenabled())   # the other chunk has ended: still paused for this one

    @paused
    def short_chunk():
        states.append(gc.isenabled())

    t = threading.Thread(target=long_chunk)
    t.start()
    first_in.wait(5)
    short_chunk()
    second_done.set()
    t.join(5)
    assert states == [False, False] and gc.isenabled()
