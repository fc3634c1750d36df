"""Bounded load test: 50 concurrent clients against a real server on loopback.

For each database (SQLite in WAL mode, then PostgreSQL) a fresh ``uvicorn`` server process is
started with a throw-away database; 50 asynchronous clients, each with an analyst token,
then run for ``--seconds`` (default 60) a mix of

- uploads of small CSV logs (200-2,000 points, two intervals)           15 %
- fits of stored datasets                                              15 %
- reads: dataset list, dataset with points, fit list, original file    50 %
- small simulations: coaxial bodies (T = 25 s, 201 samples) and the
  satellite with its damper (half a day, 201 samples)                  20 %

and every answer is classified: 2xx is a success, 503 is the documented retryable refusal
(counted separately), anything else or a transport error is an error. The script prints
p50/p99 latencies per operation and over all requests, the throughput, the error counts, and
the PostgreSQL/SQLite ratio of the overall p50; it exits non-zero on any error.

PostgreSQL comes from ``SPINLAB_BENCH_POSTGRES_URL`` (default: the test server,
``postgresql+psycopg://postgres@127.0.0.1:5432/test``), where a database of its own is
created and dropped; without a reachable server that half is skipped with a note.

    python bench/bench_load.py [--seconds 60] [--clients 50] [--backend sqlite|postgresql|both]
"""

from __future__ import annotations

import argparse
import asyncio
import os
import random
import secrets
import socket
import subprocess
import sys
import tempfile
import time
import uuid
from collections import defaultdict
from collections.abc import Awaitable, Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import httpx
import numpy as np

DEFAULT_POSTGRES = "postgresql+psycopg://postgres@127.0.0.1:5432/test"
RETRYABLE = 503


@dataclass
class Stats:
    latencies_s: dict[str, list[float]] = field(default_factory=lambda: defaultdict(list))
    errors: dict[str, int] = field(default_factory=lambda: defaultdict(int))
    retryable: dict[str, int] = field(default_factory=lambda: defaultdict(int))
    samples: list[str] = field(default_factory=list)

    def record(self, op: str, seconds: float, status: int | None, detail: str = "") -> None:
        self.latencies_s[op].append(seconds)
        if status is not None and 200 <= status < 300:
            return
        if status == RETRYABLE:
            self.retryable[op] += 1
            return
        self.errors[op] += 1
        if len(self.samples) < 5:
            self.samples.append(f"{op}: {status} {detail[:200]}")


@dataclass
class Shared:
    """Ids the clients have created, for the operations that need one."""

    datasets: list[str] = field(default_factory=list)
    fits: list[tuple[str, str]] = field(default_factory=list)
    coaxial: dict[str, object] = field(default_factory=dict)
    orientation: dict[str, object] = field(default_factory=dict)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def _log_csv(rng: random.Random) -> bytes:
    n = rng.randint(200, 2000)
    half = n // 2
    t = np.concatenate([np.linspace(0, 4.5, half), np.linspace(4.6, 9.1, n - half)])
    w = np.concatenate([0.45 * np.exp(-t[:half] / 8.5), 0.44 * np.exp(-(t[half:] - 4.6) / 8.5)])
    w = w + np.random.default_rng(rng.getrandbits(32)).normal(0.0, 2e-4, n)
    rows = "\n".join(f"{a:.7f},{b:.6f}" for a, b in zip(t, w, strict=True))
    return ("t_days,omega1_deg_s\n" + rows + "\n").encode()


@contextmanager
def _server(database_url: str, admin_token: str, workdir: Path) -> Iterator[str]:
    port = _free_port()
    env = {
        **os.environ,
        "SPINLAB_DATABASE_URL": database_url,
        "SPINLAB_ADMIN_TOKEN": admin_token,
        "SPINLAB_JOB_RUNNER": "false",
        "SPINLAB_FRONTEND_DIST": str(workdir / "no-dist"),
        "SPINLAB_LOG_LEVEL": os.environ.get("SPINLAB_LOG_LEVEL", "WARNING"),
        "OPENBLAS_NUM_THREADS": "1",
    }
    command = [sys.executable, "-m", "uvicorn", "spinlab.api.app:create_app", "--factory"]
    command += ["--host", "127.0.0.1", "--port", str(port), "--log-level", "warning"]
    command += ["--no-access-log"]
    log = (workdir / f"server-{port}.log").open("wb")
    server = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 120
        while True:
            try:
                if httpx.get(f"{base}/readyz", timeout=2).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            if server.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"the server did not start; see {log.name}")
            time.sleep(0.1)
        yield base
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()
        log.close()


async def _seed(client: httpx.AsyncClient, shared: Shared, rng: random.Random) -> None:
    example = await client.post("/api/v1/datasets/examples/salyut7")
    example.raise_for_status()
    shared.datasets.append(example.json()["id"])
    for _ in range(5):
        r = await client.post("/api/v1/datasets", files={"file": ("s.csv", _log_csv(rng))})
        r.raise_for_status()
        shared.datasets.append(r.json()["id"])
    for dataset_id in shared.datasets[:3]:
        fit = await client.post(f"/api/v1/datasets/{dataset_id}/fits")
        fit.raise_for_status()
        shared.fits.append((dataset_id, fit.json()["id"]))
    coaxial = (await client.get("/api/v1/coaxial/preset")).json()["inputs"]
    shared.coaxial = {**coaxial, "n_samples": 201}
    preset = (await client.get("/api/v1/orientation/preset")).json()
    keys = ("lambda", "omega0_deg_s", "omega_initial_deg_s", "damper", "rtol")
    shared.orientation = {k: preset[k] for k in keys} | {"duration_days": 0.5, "n_points": 201}
    # Warm-up: lazily compiled numerics of both simulations.
    (await client.post("/api/v1/coaxial/simulate", json=shared.coaxial)).raise_for_status()
    (await client.post("/api/v1/orientation/simulate", json=shared.orientation)).raise_for_status()


Operation = Callable[[httpx.AsyncClient, Shared, random.Random], Awaitable[httpx.Response]]


async def _upload(c: httpx.AsyncClient, shared: Shared, rng: random.Random) -> httpx.Response:
    r = await c.post("/api/v1/datasets", files={"file": ("log.csv", _log_csv(rng), "text/csv")})
    if r.status_code == 201:
        shared.datasets.append(r.json()["id"])
    return r


async def _fit(c: httpx.AsyncClient, shared: Shared, rng: random.Random) -> httpx.Response:
    dataset_id = rng.choice(shared.datasets)
    r = await c.post(f"/api/v1/datasets/{dataset_id}/fits")
    if r.status_code == 201:
        shared.fits.append((dataset_id, r.json()["id"]))
    return r


async def _list(c: httpx.AsyncClient, shared: Shared, rng: random.Random) -> httpx.Response:
    return await c.get("/api/v1/datasets")


async def _detail(c: httpx.AsyncClient, shared: Shared, rng: random.Random) -> httpx.Response:
    return await c.get(f"/api/v1/datasets/{rng.choice(shared.datasets)}")


async def _fits(c: httpx.AsyncClient, shared: Shared, rng: random.Random) -> httpx.Response:
    dataset_id, _ = rng.choice(shared.fits)
    return await c.get(f"/api/v1/datasets/{dataset_id}/fits")


async def _original(c: httpx.AsyncClient, shared: Shared, rng: random.Random) -> httpx.Response:
    return await c.get(f"/api/v1/datasets/{rng.choice(shared.datasets)}/original")


async def _coaxial(c: httpx.AsyncClient, shared: Shared, rng: random.Random) -> httpx.Response:
    return await c.post("/api/v1/coaxial/simulate", json=shared.coaxial)


async def _orientation(c: httpx.AsyncClient, shared: Shared, rng: random.Random) -> httpx.Response:
    return await c.post("/api/v1/orientation/simulate", json=shared.orientation)


MIX: list[tuple[str, Operation, float]] = [
    ("upload", _upload, 15),
    ("fit", _fit, 15),
    ("list datasets", _list, 15),
    ("dataset detail", _detail, 15),
    ("list fits", _fits, 10),
    ("original", _original, 10),
    ("simulate coaxial", _coaxial, 10),
    ("simulate satellite", _orientation, 10),
]


async def _client(
    base: str, token: str, shared: Shared, stats: Stats, seed: int, deadline: float
) -> None:
    rng = random.Random(seed)
    names = [m[0] for m in MIX]
    operations = {m[0]: m[1] for m in MIX}
    weights = [m[2] for m in MIX]
    headers = {"Authorization": f"Bearer {token}"}
    async with httpx.AsyncClient(base_url=base, headers=headers, timeout=120) as client:
        while time.monotonic() < deadline:
            name = rng.choices(names, weights)[0]
            started = time.perf_counter()
            try:
                r = await operations[name](client, shared, rng)
                stats.record(name, time.perf_counter() - started, r.status_code, r.text)
            except httpx.HTTPError as exc:
                stats.record(name, time.perf_counter() - started, None, repr(exc))


async def _run(base: str, admin_token: str, seconds: float, clients: int) -> tuple[Stats, float]:
    rng = random.Random(6)
    async with httpx.AsyncClient(
        base_url=base, headers={"Authorization": f"Bearer {admin_token}"}, timeout=120
    ) as admin:
        created = await admin.post("/api/v1/tokens", json={"name": "load", "role": "analyst"})
        created.raise_for_status()
        token = created.json()["token"]
        shared = Shared()
        await _seed(admin, shared, rng)
    stats = Stats()
    started = time.monotonic()
    deadline = started + seconds
    await asyncio.gather(
        *(_client(base, token, shared, stats, i, deadline) for i in range(clients))
    )
    return stats, time.monotonic() - started


def _ms(values: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(values), q) * 1000.0)


def _report(label: str, stats: Stats, elapsed: float, clients: int) -> tuple[float, float, int]:
    every = [x for v in stats.latencies_s.values() for x in v]
    errors = sum(stats.errors.values())
    retryable = sum(stats.retryable.values())
    print(
        f"\n{label}: {elapsed:.0f} s, {clients} clients, {len(every)} requests "
        f"({len(every) / elapsed:.1f} /s), errors {errors}, retryable 503 {retryable}"
    )
    print(f"  {'operation':20} {'n':>6} {'p50 ms':>9} {'p99 ms':>9} {'errors':>7} {'503':>5}")
    for name, _, _ in MIX:
        values = stats.latencies_s.get(name, [])
        if values:
            print(
                f"  {name:20} {len(values):6d} {_ms(values, 50):9.1f} {_ms(values, 99):9.1f} "
                f"{stats.errors.get(name, 0):7d} {stats.retryable.get(name, 0):5d}"
            )
    p50, p99 = _ms(every, 50), _ms(every, 99)
    print(f"  {'all':20} {len(every):6d} {p50:9.1f} {p99:9.1f} {errors:7d} {retryable:5d}")
    for sample in stats.samples:
        print(f"  error: {sample}")
    return p50, p99, errors


@contextmanager
def _postgres_database(admin_url: str) -> Iterator[str | None]:
    from sqlalchemy import create_engine, text
    from sqlalchemy.engine import make_url

    url = make_url(admin_url)
    try:
        admin = create_engine(url, isolation_level="AUTOCOMMIT")
        with admin.connect() as conn:
            conn.execute(text("SELECT 1"))
    except Exception as exc:  # the driver raises several kinds for "cannot connect"
        print(
            f"\nPostgreSQL at {url.render_as_string()} unreachable ({type(exc).__name__}): skipped"
        )
        yield None
        return
    name = f"spinlab_bench_{uuid.uuid4().hex[:10]}"
    with admin.connect() as conn:
        conn.execute(text(f'CREATE DATABASE "{name}"'))
    try:
        yield url.set(database=name).render_as_string(hide_password=False)
    finally:
        with admin.connect() as conn:
            conn.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
        admin.dispose()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--clients", type=int, default=50)
    parser.add_argument("--backend", choices=["sqlite", "postgresql", "both"], default="both")
    parser.add_argument(
        "--workdir", type=Path, help="keep the databases and server logs here (default: temporary)"
    )
    args = parser.parse_args()
    admin_token = secrets.token_urlsafe(32)
    results: dict[str, tuple[float, float, int]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        workdir = args.workdir or Path(tmp)
        workdir.mkdir(parents=True, exist_ok=True)
        if args.backend in ("sqlite", "both"):
            url = f"sqlite:///{workdir / 'load.sqlite3'}"
            with _server(url, admin_token, workdir) as base:
                stats, elapsed = asyncio.run(_run(base, admin_token, args.seconds, args.clients))
            results["sqlite"] = _report("SQLite (WAL)", stats, elapsed, args.clients)
        if args.backend in ("postgresql", "both"):
            admin_url = os.environ.get("SPINLAB_BENCH_POSTGRES_URL", DEFAULT_POSTGRES)
            with _postgres_database(admin_url) as url:
                if url is not None:
                    with _server(url, admin_token, workdir) as base:
                        stats, elapsed = asyncio.run(
                            _run(base, admin_token, args.seconds, args.clients)
                        )
                    results["postgresql"] = _report("PostgreSQL", stats, elapsed, args.clients)
    if "sqlite" in results and "postgresql" in results:
        ratio = results["postgresql"][0] / results["sqlite"][0]
        print(
            f"\noverall p50: SQLite {results['sqlite'][0]:.1f} ms, PostgreSQL "
            f"{results['postgresql'][0]:.1f} ms, ratio PostgreSQL/SQLite {ratio:.2f}"
        )
    return 1 if any(r[2] for r in results.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
