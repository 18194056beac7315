"""Where a study's chunks run: in this process, on a local Dask cluster, or on an existing one.

A study is a list of chunks, each the arguments of one top-level function (``sweep.run_chunk``,
``batch.run_chunk``) that returns a list of rows; the engine returns the rows in chunk order, so the table
does not depend on how many workers ran it or in which order they finished.

- ``scheduler`` (an address such as ``tcp://10.0.0.5:8786``): the chunks go to that Dask cluster; its
  workers must have the same windtunnel installed.
- ``workers=1``: this process, no cluster.
- ``workers=N``: a ``dask.distributed.LocalCluster`` of N single-threaded worker processes.
- ``workers=None`` (the default): the first chunk runs here and times the study; a local cluster of one
  process per core takes the rest only when that saves time (starting one costs seconds).

Items carry their index in the study (a variant's grid number, a file's place), so a function that needs
randomness (a Monte Carlo dispersion) seeds item i from the study's seed and i alone: its results then do
not depend on the chunking, the number of workers or their order either.

Dask is imported here only, and only when a cluster is used.
"""
from __future__ import annotations

import logging
import math
import os
import sys
import time
from contextlib import contextmanager

from ..errors import InputError

CHUNKS_PER_WORKER = 8       # chunks per worker: the last ones balance the load (a worker slowed by its machine
#                             hands on what it has not begun); each chunk is one task
MAX_CHUNK = 250             # items per task unless a study asks otherwise, so the progress bar moves
CLUSTER_START = 3.0         # s, about what starting and closing a local cluster of spawned processes costs


def chunked(items: list, workers: int, least: int = 1, most: int = MAX_CHUNK) -> list[list]:
    """``items`` in contiguous chunks: about CHUNKS_PER_WORKER per worker, at most ``most`` each, and none
    under ``least`` (a study whose chunks cost less per item the larger they are: a sweep's variants worked
    together) unless that would leave a worker without one."""
    if not items:
        return []
    workers = max(workers, 1)
    floor = min(least, math.ceil(len(items) / workers))
    size = max(1, min(most, max(floor, math.ceil(len(items) / (CHUNKS_PER_WORKER * workers)))))
    return [items[i:i + size] for i in range(0, len(items), size)]


def cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def run(fn, make_args, items: list, workers: int | None = None, scheduler: str | None = None,
        progress: bool = False, timeout: float = 10.0, label: str = "study", least: int = 1,
        most: int = MAX_CHUNK) -> list:
    """``fn(*make_args(chunk))`` over ``items`` in chunks (``chunked``'s: at most ``most`` items, none under
    ``least`` unless a worker would have none), concatenated in order (one result per item)."""
    from .. import limits

    if workers is not None:
        workers = int(limits.check("study_workers", workers, "", "--workers"))
        if scheduler is not None:
            raise InputError("", "--workers", "sets up a cluster on this machine; with --scheduler the cluster's "
                             "own workers run the study")
    timeout = limits.check("study_timeout", timeout, "", "--timeout")
    size = workers or (cores() if scheduler is None else 1)
    with _progress(len(items), progress, label) as advance:
        if scheduler is not None:
            with _client(scheduler, timeout) as client:
                n = len(client.scheduler_info(n_workers=-1)["workers"])
                return _on_cluster(client, fn, make_args, chunked(items, n, least, most), advance)
        chunks = chunked(items, size, least, most)
        size = min(size, len(chunks))   # a worker process with no task would only cost its start
        if workers is not None and workers > cores():
            _warn_oversubscribed(workers, size)
        if size == 1 or len(chunks) == 1:
            return _here(fn, make_args, chunks, advance)
        if workers is None:   # time the first chunk here; a cluster only when the rest is worth its start
            start = time.perf_counter()
            first = _here(fn, make_args, chunks[:1], advance)
            rest = (time.perf_counter() - start) * (len(chunks) - 1)
            if rest < CLUSTER_START + rest / size:
                return first + _here(fn, make_args, chunks[1:], advance)
            chunks = chunked(items[len(first):], size, least, most)
            with _local(min(size, len(chunks))) as client:
                return first + _on_cluster(client, fn, make_args, chunks, advance)
        with _local(size) as client:
            return _on_cluster(client, fn, make_args, chunks, advance)


def _warn_oversubscribed(workers: int, used: int) -> None:
    """One line: more worker processes than cores only share them (each also costs its start and its memory)."""
    import click
    n = cores()
    click.echo(f"windtunnel: warning: --workers {workers} is more than this machine's {n} core{'s' * (n != 1)}; "
               f"{used} worker process{'es' * (used != 1)} used (one per task at most)", err=True)


def _here(fn, make_args, chunks, advance) -> list:
    out = []
    for chunk in chunks:
        rows = fn(*make_args(chunk))
        advance(len(rows))
        out += rows
    return out


def _on_cluster(client, fn, make_args, chunks, advance) -> list:
    from distributed import as_completed

    futures = [client.submit(fn, *make_args(chunk), pure=False) for chunk in chunks]
    try:
        for future in as_completed(futures):
            if future.status == "error":
                _raise_remote(future)
            advance(len(future.result()))
        return [row for future in futures for row in future.result()]
    finally:
        client.cancel(futures)


def _raise_remote(future) -> None:
    """A task that failed on the cluster: a scheduler or worker without this windtunnel is the user's set-up,
    said in one line; anything else is our own bug, with its traceback."""
    exc = future.exception()
    cause = exc if isinstance(exc, ModuleNotFoundError) else exc.__cause__
    if isinstance(cause, ModuleNotFoundError):
        raise InputError("", "--scheduler", f"the cluster cannot run windtunnel's study ({cause}): install the "
                         "same windtunnel on the scheduler and every worker") from None
    future.result()


# A worker's own periodic wake-ups (its statistical profiler every 10 ms, the event loop's tick every 20 ms, the
# system and memory monitors) each take the GIL from the thread computing a chunk: measured, a sweep chunk's CPU
# +30–60 % in a worker against a plain process, and as a plain process with these. A local cluster has no
# dashboard to show what they gather; the memory monitor still checks each second. (README: the same for a cluster.)
QUIET_WORKERS = {"distributed.worker.profile.enabled": False, "distributed.admin.tick.interval": "1s",
                 "distributed.admin.system-monitor.interval": "1s", "distributed.worker.memory.monitor-interval": "1s"}


@contextmanager
def _local(workers: int):
    import dask
    from distributed import Client, LocalCluster

    # No dashboard; the scheduler's own HTTP routes on a free port, not 8787 (a Jupyter cluster's dashboard may
    # hold it: distributed would warn "Port 8787 is already in use" into the study's output). Its logs only when
    # critical: a worker whose heartbeat meets the scheduler closing on Ctrl-C logs an ERROR with a traceback, and
    # what fails in a study reaches this process as the task's own exception.
    with dask.config.set(QUIET_WORKERS):
        with _interrupt_ignored():   # by the worker processes it starts
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                                   dashboard_address=None, scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
                                   silence_logs=logging.CRITICAL)
        with cluster, Client(cluster) as client:
            yield client


@contextmanager
def _interrupt_ignored():
    """Ctrl-C ignored here while it lasts, and for good by the processes started meanwhile (a process started with
    SIGINT ignored keeps it so: Python sets its KeyboardInterrupt only where the signal is not ignored). A
    terminal sends Ctrl-C to a local cluster's workers too: each would die with its own traceback, where this
    process alone stops the study and closes them."""
    import signal
    import threading
    if threading.current_thread() is not threading.main_thread():   # (only the main thread sets a handler)
        yield
        return
    held = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:   # (None: a handler not set from Python, the default one)
        signal.signal(signal.SIGINT, signal.SIG_DFL if held is None else held)


@contextmanager
def _client(address: str, timeout: float):
    """A client of the Dask scheduler at ``address``, with at least one worker, within ``timeout`` seconds."""
    from distributed import Client

    address = address if "://" in address else f"tcp://{address}"
    try:
        _handshake(address, timeout)
        client = Client(address, timeout=timeout)
    except (OSError, TimeoutError, ValueError, TypeError) as exc:   # (TypeError: tls:// without Dask's TLS set-up)
        detail = f" ({exc})" if isinstance(exc, (ValueError, TypeError)) else ""
        raise InputError("", "--scheduler", f"cannot reach a Dask scheduler at {address} within "
                         f"{timeout:g} s{detail}") from None
    try:
        try:
            client.wait_for_workers(1, timeout=timeout)
        except TimeoutError:
            raise InputError("", "--scheduler", f"the Dask scheduler at {address} has no workers "
                             f"(none joined within {timeout:g} s)") from None
        yield client
    finally:
        client.close()


class _NotDask(Exception):
    pass


RETRY = 0.2   # s between attempts to connect while the scheduler may still be starting


def _handshake(address: str, timeout: float) -> None:
    """Dask's handshake with ``address``, all of it within ``timeout`` s: OSError when nothing accepts the
    connection, InputError when something does but does not answer as Dask. distributed's own connect bounds the
    connection by its timeout, then waits for the peer's handshake with none (a port that accepts and never
    replies hangs it for good), and reads the first bytes an HTTP server sends as a message's length (an
    allocation of exabytes); so the handshake is tried here first, bounded. In a thread of its own: an event
    loop may be running in this one (a notebook)."""
    import asyncio
    from concurrent.futures import ThreadPoolExecutor

    from distributed.comm.addressing import parse_address
    from distributed.comm.registry import get_backend
    from distributed.security import Security

    async def exchange():
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout
        scheme, location = parse_address(address)
        connector = get_backend(scheme).get_connector()
        while True:
            try:
                comm = await asyncio.wait_for(connector.connect(location, **Security().get_connection_args("client")),
                                              deadline - loop.time())
                break
            except (OSError, TimeoutError):
                if loop.time() + RETRY >= deadline:
                    raise OSError(f"nothing accepted a connection to {address}") from None
                await asyncio.sleep(RETRY)
        try:
            await asyncio.wait_for(comm.write(comm.handshake_info()), deadline - loop.time())
            reply = await asyncio.wait_for(comm.read(), deadline - loop.time())
        except TimeoutError:
            raise _NotDask(f"no Dask handshake within {timeout:g} s") from None
        except Exception:   # whatever its bytes made of Dask's framing: closed, garbled, absurd lengths
            raise _NotDask("its reply is not Dask's protocol") from None
        finally:
            comm.abort()
        if not isinstance(reply, dict) or "pickle-protocol" not in reply:   # (Comm.handshake_info's keys)
            raise _NotDask("an unknown handshake")

    with ThreadPoolExecutor(1) as pool:
        try:
            pool.submit(asyncio.run, exchange()).result()
        except _NotDask as exc:
            raise InputError("", "--scheduler", f"{address} answers, but not as a Dask scheduler ({exc})") from None


@contextmanager
def _progress(total: int, show: bool, label: str):
    """``advance(n)`` for a progress bar on stderr; a no-op when ``show`` is false or stderr is no terminal."""
    if not show or not sys.stderr.isatty():
        yield lambda n: None
        return
    import click
    # the bar's own carriage returns and cursor codes, past the terminal's escaping of control characters (cli.py)
    stream = getattr(sys.stderr, "unescaped", sys.stderr)
    with click.progressbar(length=total, label=label, file=stream, show_pos=True) as bar:
        yield bar.update
