"""The execution path against a real server process: deadlines, disconnects, fair sharing,
admission and SIGTERM.

One ``spinlab serve`` with two local workers and a 2 s synchronous budget serves the first
tests. A slow computation is a 64 × 64 design map over five times the paper's burn (every cell
a full simulation; several seconds on one core, well inside the request bounds). Worker
processes are found from ``/proc``: the server's fork server is its child, the workers are
the fork server's children; the CPU time they use shows whether any work goes on.
"""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest

from live_stack import (
    TOKEN,
    Service,
    Stack,
    api,
    stack,
    start_api,
    start_scheduler,
    start_worker,
    wait_for_job,
    wait_until,
)

pytestmark = [pytest.mark.slow, pytest.mark.serial]

BUDGET_S = 2.0
SLOW_MAP = {"n_a": 64, "n_c": 64, "base": {"burn_time_s": 125.0}}
MAP = "/api/v1/coaxial/design-map"
CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def _stat(pid: int) -> list[str]:
    with open(f"/proc/{pid}/stat") as f:
        return f.read().rsplit(")", 1)[1].split()


def _children(pid: int) -> list[int]:
    out = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                if int(_stat(int(entry))[1]) == pid:
                    out.append(int(entry))
            except (OSError, IndexError):
                continue
    return out


def workers_of(server: Service) -> set[int]:
    """The worker processes: the children of the server's fork server."""
    found: set[int] = set()
    for child in _children(server.pid):
        try:
            with open(f"/proc/{child}/cmdline", "rb") as f:
                if b"forkserver" in f.read():
                    found.update(_children(child))
        except OSError:
            continue
    return found


def replaced(server: Service, before: set[int]) -> set[int] | None:
    """The workers now, once one of ``before`` has been replaced by a new one."""
    now = workers_of(server)
    return now if len(now) == len(before) and now != before else None


def cpu_seconds(pids: set[int]) -> float:
    total = 0.0
    for pid in pids:
        try:
            fields = _stat(pid)
        except OSError:
            continue
        total += (int(fields[11]) + int(fields[12])) / CLOCK_TICKS
    return total


def quiet(server: Service, *, settle_s: float = 4.0, window_s: float = 1.5) -> float:
    """CPU seconds the workers use over ``window_s`` once a replacement has warmed up."""
    time.sleep(settle_s)
    pids = workers_of(server)
    before = cpu_seconds(pids)
    time.sleep(window_s)
    return cpu_seconds(pids) - before


def compute_gauges(client: httpx.Client) -> dict[str, float]:
    gauges = {}
    for line in client.get("/metrics").text.splitlines():
        if line.startswith("spinlab_compute{"):
            state = line.split('state="', 1)[1].split('"', 1)[0]
            gauges[state] = float(line.rsplit(" ", 1)[1])
    return gauges


def analyst(client: httpx.Client, name: str) -> httpx.Client:
    token = client.post("/api/v1/tokens", json={"name": name, "role": "analyst"}).json()["token"]
    return httpx.Client(
        base_url=str(client.base_url), headers={"Authorization": f"Bearer {token}"}, timeout=60
    )


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Stack, Service, str]]:
    workdir = tmp_path_factory.mktemp("execution-live")
    env = {
        "SPINLAB_DATABASE_URL": f"sqlite:///{workdir / 'db.sqlite3'}",
        "SPINLAB_SYNC_TIME_BUDGET_S": str(BUDGET_S),
        "SPINLAB_JOB_LOCAL_WORKERS": "2",
        "SPINLAB_JOB_RUNNER": "false",
        "SPINLAB_COMPUTE_QUEUE_MAX": "2",
        "SPINLAB_LOG_LEVEL": "WARNING",
    }
    with stack(workdir) as s:
        base = start_api(s, env)
        with api(base) as client:
            # The pool starts with the server; ready once both workers have warmed up.
            wait_until(lambda: client.get("/readyz").status_code == 200, timeout_s=180,
                       what="the workers to start")  # fmt: skip
            r = client.post("/api/v1/coaxial/design-map", json={"n_a": 4, "n_c": 4})
            assert r.status_code == 200, r.text
            wait_until(lambda: len(workers_of(s.services[0])) == 2, timeout_s=30, what="workers")
            wait_until(lambda: quiet(s.services[0], settle_s=0.5) < 0.2, timeout_s=60,
                       what="warm, idle workers")  # fmt: skip
        yield s, s.services[0], base


def test_a_computation_past_its_budget_is_stopped_and_its_worker_replaced(
    server: tuple[Stack, Service, str],
) -> None:
    _, proc, base = server
    before = workers_of(proc)
    with api(base) as client:
        started = time.monotonic()
        r = client.post(MAP, json=SLOW_MAP)
        elapsed = time.monotonic() - started
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    problem = r.json()
    assert problem["limit"] == "sync_time_budget_s" and problem["maximum"] == BUDGET_S
    assert 'POST /api/v1/jobs with {"kind": "design-map"' in problem["detail"]
    assert BUDGET_S <= elapsed < BUDGET_S + 2.0
    after = wait_until(lambda: replaced(proc, before), timeout_s=10, what="a new worker")
    assert len(before - after) == 1 and len(after - before) == 1  # one terminated, one new
    assert quiet(proc) < 0.2  # nothing computes any more


def test_a_client_that_disconnects_stops_its_computation(
    server: tuple[Stack, Service, str],
) -> None:
    _, proc, base = server
    before = workers_of(proc)
    with (
        httpx.Client(base_url=base, headers={"Authorization": f"Bearer {TOKEN}"}, timeout=1.0) as c,
        pytest.raises(httpx.ReadTimeout),
    ):
        c.post(MAP, json=SLOW_MAP)
    # Well before the 2 s budget would have stopped it.
    after = wait_until(
        lambda: replaced(proc, before), timeout_s=1.5, interval_s=0.05, what="a new worker"
    )
    assert len(before - after) == 1
    assert quiet(proc) < 0.2


def test_one_token_holds_its_share_and_a_full_queue_answers_503(
    server: tuple[Stack, Service, str],
) -> None:
    _, _, base = server
    answers: list[httpx.Response] = []
    with api(base) as admin:
        first, second, third = (analyst(admin, f"share-{i}") for i in range(3))

        def post(c: httpx.Client) -> threading.Thread:
            thread = threading.Thread(target=lambda: answers.append(c.post(MAP, json=SLOW_MAP)))
            thread.start()
            return thread

        threads = [post(first), post(first)]
        # Two workers, but one token may hold only one of them: the other request waits.
        wait_until(lambda: compute_gauges(admin) == {"capacity": 2, "queued_jobs": 0,
                                                     "queued_sync": 1, "running": 1},
                   timeout_s=5, interval_s=0.05, what="one running, one queued")  # fmt: skip
        # Another token gets the free worker at once.
        threads.append(
            threading.Thread(target=lambda: answers.append(second.post(MAP, json=SLOW_MAP)))
        )
        threads[-1].start()
        wait_until(lambda: compute_gauges(admin)["running"] == 2, timeout_s=5, interval_s=0.05,
                   what="both workers busy")  # fmt: skip
        # The queue holds two requests; the third waiting one is refused at once.
        threads.append(
            threading.Thread(target=lambda: answers.append(third.post(MAP, json=SLOW_MAP)))
        )
        threads[-1].start()
        wait_until(lambda: compute_gauges(admin)["queued_sync"] == 2, timeout_s=5, interval_s=0.05,
                   what="two queued")  # fmt: skip
        refused = third.post(MAP, json=SLOW_MAP)
        assert refused.status_code == 503, refused.text
        assert refused.headers["retry-after"] == "2"
        assert refused.json()["limit"] == "compute_queue_max"
        for t in threads:
            t.join(timeout=30)
        for c in (first, second, third):
            c.close()
    assert sorted(r.status_code for r in answers) == [422] * 4  # each stopped at its budget


def test_reads_and_health_answer_fast_while_every_worker_runs_the_slowest_work(
    server: tuple[Stack, Service, str],
) -> None:
    _, _, base = server
    stop = threading.Event()
    with api(base) as admin:
        clients = [analyst(admin, f"load-{i}") for i in range(2)]
        upload = admin.post(
            "/api/v1/datasets",
            files={"file": ("a.csv", "t_days,omega1_deg_s\n0,0.42\n1,0.37\n2,0.33\n")},
        )
        assert upload.status_code == 201, upload.text

        def keep_busy(c: httpx.Client) -> None:
            while not stop.is_set():
                c.post(MAP, json=SLOW_MAP)

        threads = [threading.Thread(target=keep_busy, args=(c,)) for c in clients]
        for t in threads:
            t.start()
        wait_until(lambda: compute_gauges(admin)["running"] == 2, timeout_s=10, interval_s=0.05,
                   what="both workers busy")  # fmt: skip
        latencies: dict[str, list[float]] = {"/healthz": [], "/api/v1/datasets": []}
        busy: list[float] = []
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline:
            for path, values in latencies.items():
                t0 = time.perf_counter()
                r = admin.get(path)
                values.append(time.perf_counter() - t0)
                assert r.status_code == 200, r.text
            if len(latencies["/healthz"]) % 10 == 0:
                busy.append(compute_gauges(admin)["running"])
            time.sleep(0.01)
        stop.set()
        for t in threads:
            t.join(timeout=30)
        for c in clients:
            c.close()
    assert np.mean(busy) > 1.8  # the workers were busy all along
    for path, values in latencies.items():
        assert len(values) > 100
        assert np.percentile(values, 99) < 0.100, (path, sorted(values)[-5:])


def test_sigterm_stops_the_server_within_10_s_and_its_job_resumes(tmp_path: Path) -> None:
    env = {
        "SPINLAB_DATABASE_URL": f"sqlite:///{tmp_path / 'db.sqlite3'}",
        "SPINLAB_JOB_LOCAL_WORKERS": "2",
        "SPINLAB_LOG_FORMAT": "json",
    }
    job_body = {"kind": "design-map",
                "params": {"n_a": 64, "n_c": 64, "cells_per_chunk": 128,
                           "base": {"burn_time_s": 100.0}}}  # fmt: skip
    with stack(tmp_path) as s:
        base = start_api(s, env, name="api-1")
        proc = s.services[0]
        outcome: dict[str, Any] = {}
        with api(base) as client:
            job_id = client.post("/api/v1/jobs", json=job_body).json()["id"]
            wait_for_job(client, job_id, timeout_s=120, until=lambda j: j["progress"]["done"] >= 2)

            def long_request() -> None:
                try:
                    outcome["status"] = client.post(MAP, json=SLOW_MAP).status_code
                except httpx.HTTPError as exc:
                    outcome["error"] = exc

            request = threading.Thread(target=long_request)
            request.start()
            wait_until(lambda: compute_gauges(client)["running"] == 2, timeout_s=10,
                       interval_s=0.05, what="the request and the job running")  # fmt: skip
            started = time.monotonic()
            os.kill(proc.pid, signal.SIGTERM)
            assert proc.proc is not None
            proc.proc.wait(timeout=10)
            stopped_in = time.monotonic() - started
            request.join(timeout=5)
        assert stopped_in < 10.0
        # Nothing of the server is left: no worker goes on computing.
        wait_until(lambda: _group_gone(proc.pid), timeout_s=3, what="the process group to end")
        assert outcome.get("status") in (503, None), outcome  # refused, or the connection closed
        base = start_api(s, env, name="api-2")
        with api(base) as client:
            job = wait_for_job(client, job_id, timeout_s=300)
            assert job["status"] == "succeeded", job
            assert job["attempts"] == 2  # handed back at shutdown, resumed by the new process
            assert "job runner stopped" in proc.output()


def _group_gone(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return True
    return False


SLOW_JOB = {
    "kind": "design-map",
    "params": {"n_a": 64, "n_c": 64, "cells_per_chunk": 2048, "base": {"burn_time_s": 125.0}},
}


def _cancel_stops_the_running_chunks(client: httpx.Client, workers: set[int]) -> None:
    """Submit a job of long chunks, cancel it while they run: the workers go quiet."""
    job_id = client.post("/api/v1/jobs", json=SLOW_JOB).json()["id"]
    wait_for_job(client, job_id, timeout_s=60, until=lambda j: j["status"] == "running")

    # A chunk of 2,048 cells over this burn takes many seconds: wait until one is being
    # computed, and note how fast the workers use CPU then (the machine may be shared).
    def computing() -> float | None:
        before = cpu_seconds(workers)
        time.sleep(1.0)
        rate = cpu_seconds(workers) - before
        return rate if rate > 0.1 else None

    busy = wait_until(computing, timeout_s=90, interval_s=0.0, what="a chunk to run")
    assert client.delete(f"/api/v1/jobs/{job_id}").status_code == 202
    job = wait_for_job(client, job_id, timeout_s=10)
    assert job["status"] == "cancelled"
    # The running chunks stopped: a fraction of the CPU they were using, over 1.5 s.
    assert quiet_pids(workers, settle_s=2.0) < max(0.05, 0.3 * 1.5 * busy)


def quiet_pids(pids: set[int], *, settle_s: float, window_s: float = 1.5) -> float:
    time.sleep(settle_s)
    before = cpu_seconds(pids)
    time.sleep(window_s)
    return cpu_seconds(pids) - before


def test_a_cancelled_job_stops_its_running_chunks_on_the_local_pool(tmp_path: Path) -> None:
    env = {"SPINLAB_DATABASE_URL": f"sqlite:///{tmp_path / 'db.sqlite3'}",
           "SPINLAB_JOB_LOCAL_WORKERS": "2"}  # fmt: skip
    with stack(tmp_path) as s:
        base = start_api(s, env)
        with api(base) as client:
            wait_until(lambda: client.get("/readyz").status_code == 200, timeout_s=180,
                       what="the workers to start")  # fmt: skip
            proc = s.services[0]
            workers = workers_of(proc)
            _cancel_stops_the_running_chunks(client, workers)
            # The stopped workers were replaced: the pool is whole again.
            wait_until(lambda: len(workers_of(proc)) == 2, timeout_s=10, what="two workers")


def test_a_cancelled_job_stops_its_running_chunks_on_dask(tmp_path: Path) -> None:
    with stack(tmp_path) as s:
        address = start_scheduler(s)
        worker = start_worker(s, address, "worker-a")
        base = start_api(
            s,
            {"SPINLAB_DATABASE_URL": f"sqlite:///{tmp_path / 'db.sqlite3'}",
             "SPINLAB_DASK_ADDRESS": address},
        )  # fmt: skip
        with api(base) as client:
            wait_until(lambda: client.get("/readyz").status_code == 200, timeout_s=60,
                       what="readiness with the scheduler")  # fmt: skip
            # A first small job makes the worker import the code and load the kernels.
            small = {"kind": "design-map", "params": {"n_a": 4, "n_c": 4}}
            warm = wait_for_job(client, client.post("/api/v1/jobs", json=small).json()["id"],
                                timeout_s=300)  # fmt: skip
            assert warm["status"] == "succeeded", warm
            # A Dask worker runs the chunk in a thread nobody can kill: the chunk's stop flag,
            # set through its cancellation event, is what ends it.
            _cancel_stops_the_running_chunks(client, {worker.pid})
            assert worker.alive()
