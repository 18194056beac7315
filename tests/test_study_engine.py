"""The study engine on real Dask: a LocalCluster, and a `dask scheduler` with two `dask worker` processes on
127.0.0.1 — the same table as this process alone, whatever ran it."""
from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys

import pytest

from windtunnel.studies import engine

from conftest import EXAMPLES, ROOT

SWEEP = ("sweep", EXAMPLES / "alpha.toml", "--vary", "fins[0].span=30 mm:60 mm:5", "--vary",
         "motor.designation=C6-5,D12-5")
WAIT = 60.0   # s, the longest any start-up may take on a busy 2-core machine


def _sweep_csv(run_cli, tmp_path, name, *engine_args) -> str:
    out = tmp_path / name
    code, _, err = run_cli(*SWEEP, "-o", out, *engine_args)
    assert code == 0, err
    return out.read_text()


@pytest.fixture(scope="module")
def local_table(tmp_path_factory):
    """The sweep's CSV run in this process (--workers 1), the reference for the clusters."""
    from windtunnel.cli import main
    out = tmp_path_factory.mktemp("local") / "w1.csv"
    main([str(a) for a in SWEEP] + ["-o", str(out), "--workers", "1"])
    return out.read_text()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def dask_cluster():
    """A real `dask scheduler` and two single-threaded `dask worker` processes on 127.0.0.1; always stopped."""
    from distributed import Client

    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}   # this checkout's windtunnel on every process
    dask = [sys.executable, "-m", "dask"]
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "env": env}
    procs = [subprocess.Popen(dask + ["scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                              **quiet)]
    try:
        for _ in range(2):
            procs.append(subprocess.Popen(dask + ["worker", address, "--host", "127.0.0.1", "--nthreads", "1",
                                                  "--no-nanny", "--no-dashboard"], **quiet))
        with Client(address, timeout=WAIT) as client:
            client.wait_for_workers(2, timeout=WAIT)
        yield address
    finally:
        for p in reversed(procs):   # workers first, then the scheduler; SIGINT is their own quick shutdown
            p.send_signal(signal.SIGINT)
        for p in reversed(procs):   # a worker busy closing its threads may take longer: then it is killed
            try:
                p.wait(timeout=3)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=10)


def test_two_local_worker_processes_give_the_same_table(run_cli, tmp_path, local_table, recwarn):
    """… and distributed says nothing of port 8787 when another cluster's dashboard (Jupyter's) holds it."""
    with socket.socket() as held:
        try:
            held.bind(("127.0.0.1", 8787))
            held.listen()
        except OSError:
            pass   # something else holds it already: the same case
        assert _sweep_csv(run_cli, tmp_path, "w2.csv", "--workers", "2") == local_table
    assert not [w for w in recwarn if "8787" in str(w.message)]
    assert local_table.count("\n") == 11 and ",error" in local_table.splitlines()[0]


def test_a_real_scheduler_and_two_workers_give_the_same_table(run_cli, tmp_path, local_table, dask_cluster):
    assert _sweep_csv(run_cli, tmp_path, "sched.csv", "--scheduler", dask_cluster, "--timeout", "30") == local_table


def test_a_batch_on_the_scheduler_equals_the_batch_here(run_cli, tmp_path, dask_cluster):
    files = [EXAMPLES, tmp_path / "missing.toml"]
    code, here, err = run_cli("batch", *files, "--workers", "1", "--json")
    assert code == 0, err
    code, there, err = run_cli("batch", *files, "--scheduler", dask_cluster, "--json")
    assert code == 0, err
    assert there == here and '"error": "' in here   # the missing file's row, in both


DISPERSION = ("dispersion", EXAMPLES / "alpha.toml", "-n", "10", "--wind", "4 m/s±2", "--wind-from", "270±30",
              "--mass", "±2%", "--cg", "±3 mm", "--cd", "±5%", "--angle", "±1", "--impulse", "±3%",
              "--turbulence", "10%", "--seed", "11")


def test_a_dispersion_is_the_same_on_one_two_workers_and_the_scheduler(run_cli, tmp_path, dask_cluster):
    """Sample i is seeded from --seed and i alone: how many processes flew it, in which order, does not matter."""
    tables = []
    for name, args in (("w1", ("--workers", "1")), ("w2", ("--workers", "2")),
                       ("sched", ("--scheduler", dask_cluster, "--timeout", "30"))):
        out = tmp_path / f"{name}.csv"
        code, _, err = run_cli(*DISPERSION, "-o", out, *args)
        assert code == 0, err
        tables.append(out.read_text())
    assert tables[0] == tables[1] == tables[2]
    assert tables[0].count("\n") == 11
    code, _, err = run_cli(*DISPERSION[:-1], "12", "-o", tmp_path / "other.csv", "--workers", "1")
    assert (tmp_path / "other.csv").read_text() != tables[0]   # another seed, other flights


def test_chunks_cover_every_item_once_in_order():
    items = list(range(1003))
    for workers in (1, 2, 7):
        chunks = engine.chunked(items, workers)
        assert [x for c in chunks for x in c] == items
        assert max(map(len, chunks)) <= engine.MAX_CHUNK
        assert len(chunks) >= engine.CHUNKS_PER_WORKER * workers   # work for every worker to the end
    assert engine.chunked([], 2) == [] and engine.chunked([1], 4) == [[1]]


def test_chunks_no_smaller_than_asked_while_every_worker_has_one():
    items = list(range(1000))
    assert [len(c) for c in engine.chunked(items, 2, least=250)] == [250] * 4
    assert [len(c) for c in engine.chunked(items[:100], 2, least=250)] == [50, 50]   # one for each worker
    assert len(engine.chunked(items, 16, least=250)) == 16   # a big cluster: no worker idle
    assert [x for c in engine.chunked(items[:999], 3, least=250) for x in c] == items[:999]
    assert [len(c) for c in engine.chunked(items * 3, 2, least=1000, most=1000)] == [1000] * 3   # a sweep's


def test_the_default_runs_a_short_study_here_without_a_cluster(run_cli, tmp_path, local_table, monkeypatch):
    """Without --workers a study this short is not worth starting processes for: this process runs it."""
    def no_cluster(workers):
        raise AssertionError("a local cluster was started for a study of a few milliseconds")
    monkeypatch.setattr(engine, "_local", no_cluster)
    assert _sweep_csv(run_cli, tmp_path, "auto.csv") == local_table


def test_help_and_analyze_do_not_import_dask():
    code = ("import sys, runpy; sys.argv = ['windtunnel'] + sys.argv[1:]\n"
            "from windtunnel.cli import main\n"
            "try:\n    main(sys.argv[1:])\nexcept SystemExit:\n    pass\n"
            "print('DASK' if any(m.split('.')[0] in ('dask', 'distributed') for m in sys.modules) else 'NONE')")
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    for args in (["--help"], ["analyze", str(EXAMPLES / "alpha.toml"), "--json"]):
        out = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True, env=env,
                             timeout=60).stdout
        assert out.strip().endswith("NONE"), out[-200:]


def test_a_local_cluster_s_workers_keep_quiet_while_they_compute():
    """The workers of the engine's own cluster run without the wake-ups that slow a chunk (engine.QUIET_WORKERS)."""
    def settings():
        import dask
        return {key: dask.config.get(key) for key in engine.QUIET_WORKERS}
    with engine._local(1) as client:
        assert list(client.run(settings).values()) == [engine.QUIET_WORKERS]
