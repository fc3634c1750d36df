"""Faults survived, with real processes: a Dask worker, the API and the database killed mid-job.

Each test runs a 64 × 64 design map (4,096 full simulations, 65 chunks) and checks the result
cell by cell against the map computed directly in the test process.
"""

from __future__ import annotations

import os
import signal
import sys
from pathlib import Path

import numpy as np
import pytest
from sqlalchemy import create_engine, text

from live_stack import (
    api,
    free_port,
    stack,
    start_api,
    start_scheduler,
    start_worker,
    wait_for_job,
    wait_until,
)
from spinlab.physics.coaxial_design_map import compute_design_map
from spinlab.physics.coaxial_presets import PAPER_DELTA_A_RANGE, PAPER_DELTA_C_RANGE, paper_example

pytestmark = pytest.mark.slow

N = 64
JOB = {"kind": "design-map", "params": {"n_a": N, "n_c": N, "cells_per_chunk": 64}}
FAST_RECOVERY = {
    "SPINLAB_JOB_HEARTBEAT_S": "0.5",
    "SPINLAB_JOB_STALE_AFTER_S": "3",
    "SPINLAB_LOG_FORMAT": "json",
}


@pytest.fixture(scope="module")
def reference() -> np.ndarray:
    ref = compute_design_map(paper_example(), PAPER_DELTA_A_RANGE, PAPER_DELTA_C_RANGE, N, N)
    return ref.metric_full


def _result_matches(client: object, job_id: str, reference: np.ndarray) -> None:
    job = client.get(f"/api/v1/jobs/{job_id}").json()  # type: ignore[attr-defined]
    assert job["status"] == "succeeded", job["error"]
    got = np.array(job["result"]["grid"]["metric_full"], dtype=np.float64)
    np.testing.assert_allclose(got, reference, rtol=1e-8, atol=1e-14)


def _reset(url: str) -> None:
    engine = create_engine(url)
    with engine.begin() as conn:
        conn.execute(text("DROP SCHEMA public CASCADE"))
        conn.execute(text("CREATE SCHEMA public"))
    engine.dispose()


def test_job_completes_when_a_dask_worker_is_killed_mid_job(
    tmp_path: Path, reference: np.ndarray
) -> None:
    with stack(tmp_path) as s:
        address = start_scheduler(s)
        victim = start_worker(s, address, "worker-a")
        start_worker(s, address, "worker-b")
        base = start_api(
            s,
            {"SPINLAB_DATABASE_URL": f"sqlite:///{tmp_path / 'db.sqlite3'}",
             "SPINLAB_DASK_ADDRESS": address, **FAST_RECOVERY},
        )  # fmt: skip
        with api(base) as client:
            wait_until(
                lambda: client.get("/readyz").json()["checks"].get("scheduler") == "ok",
                timeout_s=30, what="readiness with the scheduler",
            )  # fmt: skip
            job_id = client.post("/api/v1/jobs", json=JOB).json()["id"]
            job = wait_for_job(client, job_id, timeout_s=120,
                               until=lambda j: j["progress"]["done"] >= 4)  # fmt: skip
            assert job["status"] == "running", job
            os.kill(victim.pid, signal.SIGKILL)
            victim.proc.wait(timeout=10)  # type: ignore[union-attr]
            job = wait_for_job(client, job_id, timeout_s=180)
            assert job["status"] == "succeeded", job
            assert job["progress"] == {"done": 65, "total": 65}
            _result_matches(client, job_id, reference)


def test_api_killed_mid_job_resumes_after_restart(tmp_path: Path, reference: np.ndarray) -> None:
    env = {
        "SPINLAB_DATABASE_URL": f"sqlite:///{tmp_path / 'db.sqlite3'}",
        "SPINLAB_JOB_LOCAL_WORKERS": "2",
        **FAST_RECOVERY,
    }
    with stack(tmp_path) as s:
        base = start_api(s, env, name="api-1")
        with api(base) as client:
            job_id = client.post("/api/v1/jobs", json=JOB).json()["id"]
            job = wait_for_job(client, job_id, timeout_s=120,
                               until=lambda j: j["progress"]["done"] >= 8)  # fmt: skip
            assert job["status"] == "running", job
        # The whole process group at once: the API and its pool, as when a container dies.
        s.services[0].kill_group(signal.SIGKILL)
        engine = create_engine(env["SPINLAB_DATABASE_URL"])
        with engine.connect() as conn:
            status, done = conn.execute(
                text("SELECT status, progress_done FROM jobs WHERE id = :i"), {"i": job_id}
            ).one()
        engine.dispose()
        assert status == "running" and done >= 8

        base = start_api(s, env, name="api-2")
        with api(base) as client:
            job = wait_for_job(client, job_id, timeout_s=180)
            assert job["status"] == "succeeded", job
            assert job["attempts"] == 2
            _result_matches(client, job_id, reference)
            assert "stale job queued again to resume" in s.services[-1].output()


def test_database_outage_mid_job_loses_no_result(
    tmp_path: Path, postgres_url: str, reference: np.ndarray
) -> None:
    _reset(postgres_url)
    from sqlalchemy.engine import make_url

    target = make_url(postgres_url)
    proxy_port = free_port()
    proxied = target.set(host="127.0.0.1", port=proxy_port).render_as_string(hide_password=False)
    proxy_argv = [sys.executable, str(Path(__file__).parent / "tcp_proxy.py"), str(proxy_port),
                  target.host or "127.0.0.1", str(target.port or 5432)]  # fmt: skip
    with stack(tmp_path) as s:
        proxy = s.add("db-proxy", proxy_argv)
        wait_until(lambda: _connects(proxied), timeout_s=20, what="the proxy")
        base = start_api(
            s, {"SPINLAB_DATABASE_URL": proxied, "SPINLAB_JOB_LOCAL_WORKERS": "2", **FAST_RECOVERY}
        )
        with api(base) as client:
            job_id = client.post("/api/v1/jobs", json=JOB).json()["id"]
            wait_for_job(client, job_id, timeout_s=120, until=lambda j: j["progress"]["done"] >= 4)
            proxy.kill_group(signal.SIGKILL)
            # While the database is away, requests are answered 503, never 500.
            r = client.get(f"/api/v1/jobs/{job_id}")
            assert r.status_code == 503, r.text
            assert r.headers["content-type"].startswith("application/problem+json")
            wait_until(lambda: client.get("/readyz").status_code == 503, timeout_s=10,
                       what="/readyz to report the outage")  # fmt: skip
            import time

            time.sleep(4.0)  # chunks keep finishing meanwhile; the runner backs off
            s.add("db-proxy-2", proxy_argv)
            wait_until(lambda: _connects(proxied), timeout_s=20, what="the proxy again")
            job = wait_for_job(client, job_id, timeout_s=180)
            assert job["status"] == "succeeded", job
            _result_matches(client, job_id, reference)
        assert "database unavailable to the job runner" in s.services[1].output()


def _connects(url: str) -> bool:
    engine = create_engine(url)
    try:
        with engine.connect() as conn:
            conn.execute(text("SELECT 1"))
        return True
    finally:
        engine.dispose()
