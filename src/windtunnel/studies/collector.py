"""Python's cyclic garbage collector paused while a study's chunk runs.

A sweep chunk makes hundreds of thousands of short-lived objects (every variant's rocket, parts, checks and
rows); each few hundred of them start a collection, and the full ones rescan everything alive (the chunk's
variants and the kept results): about a fifth of a chunk's time. Reference counting frees nearly all of it as
ever; what only the collector frees (cycles) waits for the chunk's end, a bounded amount (measured: a
1,000-variant chunk's peak memory +4 %). Chunks in threads of one worker pause it together: the last to end
resumes it, and only if it was running before the first began.
"""
from __future__ import annotations

import gc
import threading
from functools import wraps

_lock = threading.Lock()
_running = 0          # chunks inside ``paused`` now
_was_enabled = False  # the collector's state when the first of them began


def paused(fn):
    """``fn`` run with the cyclic collector off (see the module's docstring)."""
    @wraps(fn)
    def call(*args, **kwargs):
        global _running, _was_enabled
        with _lock:
            if _running == 0:
                _was_enabled = gc.isenabled()
                gc.disable()
            _running += 1
        try:
            return fn(*args, **kwargs)
        finally:
            with _lock:
                _running -= 1
                if _running == 0 and _was_enabled:
                    gc.enable()
    return call
