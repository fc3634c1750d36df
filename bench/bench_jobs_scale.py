"""Scale-out of jobs on Dask distributed: a 512 × 512 design map with 1 and with 2 workers.

The stack is the deployment's, as local processes: a ``dask scheduler``, worker processes
(``dask worker --nthreads 1``, one core each) and the API (``spinlab serve`` with
``SPINLAB_DASK_ADDRESS``) on a SQLite file. The same map — 262,144 full simulations of the
coaxial equations, 64 chunks of 4,096 cells — is submitted through ``POST /api/v1/jobs`` to a
cluster of 2 workers (the fast path) and then of 1 worker (the baseline); each run starts with a
warm-up job so that imports and kernel loading are not timed. Printed: each job's wall time
(from its start to its end as the API records them), its throughput in cells/s, and the ratio.

Usage: ``python bench/bench_jobs_scale.py [--n 512]`` (``--n 128`` for a quick look).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from datetime import datetime
from pathlib import Path
from typing import Any

import httpx

BIN = Path(sys.executable).parent
TOKEN = "bench-admin-token-0123456789abcdefghijklmn"


def _port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def _start(
    argv: list[str], log: Path, env: dict[str, str] | None = None
) -> subprocess.Popen[bytes]:
    full = {**os.environ, **(env or {}), "PATH": f"{BIN}{os.pathsep}{os.environ['PATH']}"}
    with log.open("ab") as out:
        return subprocess.Popen(
            argv, env=full, stdout=out, stderr=subprocess.STDOUT, start_new_session=True
        )


def _stop(proc: subprocess.Popen[bytes]) -> None:
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def _wait(predicate: Any, timeout_s: float, what: str) -> Any:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            value = predicate()
            if value:
                return value
        except (httpx.HTTPError, OSError):
            pass
        time.sleep(0.2)
    raise TimeoutError(what)


def _run_job(client: httpx.Client, n: int, timeout_s: float) -> dict[str, Any]:
    body = {"kind": "design-map", "params": {"n_a": n, "n_c": n, "cells_per_chunk": 4096}}
    r = client.post("/api/v1/jobs", json=body)
    r.raise_for_status()
    job_id = r.json()["id"]

    def finished() -> dict[str, Any] | None:
        job: dict[str, Any] = client.get(f"/api/v1/jobs/{job_id}?result=false").json()
        return job if job["status"] in ("succeeded", "failed", "cancelled") else None

    job: dict[str, Any] = _wait(finished, timeout_s, f"job {job_id}")
    if job["status"] != "succeeded":
        raise RuntimeError(f"job {job_id} {job['status']}: {job['error']}")
    return job


def _start_api(
    workdir: Path, workers: int, address: str, headers: dict[str, str]
) -> tuple[httpx.Client, subprocess.Popen[bytes]]:
    """The API on a free port; retried on another port if the chosen one was taken meanwhile."""
    for _ in range(3):
        port = _port()
        proc = _start(
            [str(BIN / "spinlab"), "serve", "--host", "127.0.0.1", "--port", str(port)],
            workdir / f"api-{workers}.log",
            {"SPINLAB_DATABASE_URL": f"sqlite:///{workdir / f'bench-{workers}.sqlite3'}",
             "SPINLAB_DASK_ADDRESS": address, "SPINLAB_ADMIN_TOKEN": TOKEN,
             "SPINLAB_FRONTEND_DIST": str(workdir / "no-dist"), "SPINLAB_LOG_LEVEL": "WARNING"},
        )  # fmt: skip
        client = httpx.Client(base_url=f"http://127.0.0.1:{port}", headers=headers, timeout=120)
        with contextlib.suppress(TimeoutError):
            _wait(lambda c=client, p=proc: p.poll() is not None
                  or c.get("/api/v1/jobs").status_code == 200, 60, "API ready")  # fmt: skip
        if proc.poll() is None and client.get("/readyz").status_code == 200:
            return client, proc
        client.close()
        _stop(proc)
    raise RuntimeError("the API did not start")


def measure(n: int, workers: int, workdir: Path) -> tuple[float, int]:
    """Wall time (s) of an n × n map job on ``workers`` worker processes, and its cells."""
    procs: list[subprocess.Popen[bytes]] = []
    port = _port()
    address = f"tcp://127.0.0.1:{port}"
    try:
        procs.append(_start([str(BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port",
                             str(port), "--dashboard-address", f"127.0.0.1:{_port()}"],
                            workdir / f"scheduler-{workers}.log"))  # fmt: skip
        _wait(lambda: socket.create_connection(("127.0.0.1", port), timeout=1), 60, "scheduler")
        for k in range(workers):
            procs.append(_start([str(BIN / "dask"), "worker", address, "--no-nanny",
                                 "--nthreads", "1", "--dashboard-address", f"127.0.0.1:{_port()}",
                                 "--local-directory", str(workdir / f"w{workers}-{k}")],
                                workdir / f"worker-{workers}-{k}.log",
                                {"NUMBA_NUM_THREADS": "1"}))  # fmt: skip
        headers = {"Authorization": f"Bearer {TOKEN}"}
        client, api = _start_api(workdir, workers, address, headers)
        procs.append(api)
        try:
            from distributed import Client

            with Client(address, timeout=30) as dask_client:
                dask_client.wait_for_workers(workers, timeout=60)
            # Warm-up: every worker imports spinlab and loads the compiled kernels.
            for _ in range(2):
                _run_job(client, 2 * 32 * workers, 300)
            load_before = os.getloadavg()[0]
            job = _run_job(client, n, 3600)
            load_after = os.getloadavg()[0]
            started = datetime.fromisoformat(job["started_at"])
            finished = datetime.fromisoformat(job["finished_at"])
            t0 = time.perf_counter()
            full = client.get(f"/api/v1/jobs/{job['id']}")
            fetch_s = time.perf_counter() - t0
            cells = len(full.json()["result"]["grid"]["metric_full"]) * n
            print(f"  result of the {n}x{n} job: {len(full.content) / 1e6:.1f} MB JSON, "
                  f"fetched in {fetch_s:.2f} s; machine load average {load_before:.1f} before, "
                  f"{load_after:.1f} after (other work on the machine slows both)")  # fmt: skip
            return (finished - started).total_seconds(), cells
        finally:
            client.close()
    except Exception:
        for log in sorted(workdir.glob(f"*-{workers}*.log")):
            print(f"--- {log.name}\n{log.read_text(errors='replace')[-3000:]}")
        raise
    finally:
        for proc in reversed(procs):
            _stop(proc)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--n", type=int, default=512, help="grid points per axis (default 512)")
    args = parser.parse_args()
    try:
        import distributed  # noqa: F401
    except ImportError:
        print("distributed is not installed: skipped")
        return 0
    with tempfile.TemporaryDirectory(prefix="spinlab-bench-jobs-") as tmp:
        workdir = Path(tmp)
        fast_s, cells = measure(args.n, 2, workdir)
        print(f"2 Dask workers: {args.n}x{args.n} map ({cells} cells) in {fast_s:.1f} s, "
              f"{cells / fast_s:,.0f} cells/s")  # fmt: skip
        base_s, _ = measure(args.n, 1, workdir)
        print(f"1 Dask worker:  {args.n}x{args.n} map ({cells} cells) in {base_s:.1f} s, "
              f"{cells / base_s:,.0f} cells/s")  # fmt: skip
    print(f"throughput ratio, 2 workers / 1 worker: {base_s / fast_s:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
