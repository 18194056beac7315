"""The room a sweep chunk's lock-step flights reuse (flight/scratch.py): reused only once nothing refers to it, so
what a caller keeps of one chunk is never written over by the next."""
from __future__ import annotations

import numpy as np

from windtunnel.checks import FLIGHT_STEP
from windtunnel.flight import lockstep, scratch
from windtunnel.flight.memo_steps import climb_key
from windtunnel.flight.trajectory import recovery_key
from windtunnel.flight.vehicle import vehicle_of

from conftest import EXAMPLES
from test_lockstep import N, still, variants


def test_room_is_reused_once_let_go_and_made_afresh_while_held():
    first = scratch.room("test", (4, 5))
    first[:] = 1.0
    held = scratch.room("test", (2, 3))   # ``first`` still held: a room of its own
    assert held.shape == (2, 3) and not np.shares_memory(first, held)
    del first, held
    again = scratch.room("test", (3, 5))   # none left: the one held, its pages already in place
    assert again.shape == (3, 5) and np.shares_memory(again, scratch._held["test"])
    del again
    larger = scratch.room("test", (1000,))   # larger than the one held: a new one, held from now on
    assert larger.size == 1000 and scratch._held["test"].size == 1000


def test_a_chunk_s_kept_climbs_and_flights_are_not_written_over_by_the_next_chunk():
    """Two chunks flown one after the other, the first's vehicles kept: its climbs and recovery flights are the
    numbers they were before the second flew."""
    def chunk(path, values):
        rockets = variants(path, "fins[0].span", values)
        launches = still(rockets)
        vehicles = [vehicle_of(r, launch.atmosphere) for r, launch in zip(rockets, launches)]
        lockstep.fly_ahead(list(zip(rockets, vehicles, launches)), FLIGHT_STEP)
        return [(v.kept[climb_key(launch, FLIGHT_STEP)], v.kept[recovery_key(launch, FLIGHT_STEP)])
                for v, launch in zip(vehicles, launches)]

    kept = chunk(EXAMPLES / "alpha.toml", np.linspace(0.02, 0.07, N).tolist())
    before = [(c.columns().copy(), f.t.copy(), f.z.copy(), f.mach.copy()) for c, f in kept]
    chunk(EXAMPLES / "supersonic.toml", np.linspace(0.04, 0.08, N).tolist())
    for (c, f), (columns, t, z, mach) in zip(kept, before):
        assert np.array_equal(c.columns(), columns, equal_nan=True)
        assert np.array_equal(f.t, t) and np.array_equal(f.z, z) and np.array_equal(f.mach, mach)
