"""``POST /api/v1/orientation/simulate`` of a 10-day run through a real server (target < 1 s).

Starts ``uvicorn`` on a free loopback port with a throw-away SQLite database and a random admin
token, takes the body of the paper's preset (``GET /api/v1/orientation/preset``: λ = 0.056,
ω₀ = 0.067 deg/s, Ω(0) = 0.45 deg/s, 10 days, the flywheel damper, rtol = 1e-10, 2001 points),
and times

(1) the request over HTTP, without and with ``?figures=true`` (best of ``--repeats``), after one
    short warm-up request (the server compiles the integrator in the background at start-up;
    the time until that is done is printed as well);
(2) the same computation in-process
    (``spinlab.services.orientation.simulation.compute_simulation``), the baseline that shows
    what HTTP, validation and JSON add.
"""

from __future__ import annotations

import argparse
import math
import os
import secrets
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx

from spinlab.schemas.orientation import SimulationRequest
from spinlab.services.orientation.simulation import compute_simulation
from spinlab.settings import Settings

TARGET_S = 1.0
BODY_KEYS = ("lambda", "omega0_deg_s", "omega_initial_deg_s", "duration_days", "damper", "rtol")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def _best(fn: Callable[[], Any], repeats: int) -> float:
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def _wait_healthy(client: httpx.Client, server: subprocess.Popen[bytes]) -> None:
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if server.poll() is not None:
            raise SystemExit(f"the server exited with code {server.returncode}")
        try:
            if client.get("/healthz").status_code == 200:
                return
        except httpx.TransportError:
            pass
        time.sleep(0.05)
    raise SystemExit("the server did not become healthy within 60 s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    token = secrets.token_urlsafe(32)
    with tempfile.TemporaryDirectory() as tmp:
        port = _free_port()
        env = dict(
            os.environ,
            SPINLAB_DATABASE_URL=f"sqlite:///{Path(tmp) / 'bench.sqlite3'}",
            SPINLAB_ADMIN_TOKEN=token,
            SPINLAB_LOG_LEVEL="WARNING",
        )
        server = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "uvicorn",
                "spinlab.api.app:create_app",
                "--factory",
                "--port",
                str(port),
                "--log-level",
                "warning",
            ],
            env=env,
        )
        headers = {"Authorization": f"Bearer {token}"}
        try:
            with httpx.Client(
                base_url=f"http://127.0.0.1:{port}", timeout=120, headers=headers
            ) as client:
                started = time.perf_counter()
                _wait_healthy(client, server)
                healthy = time.perf_counter() - started
                preset = client.get("/api/v1/orientation/preset").json()
                body = {key: preset[key] for key in BODY_KEYS} | {"n_points": preset["n_points"]}
                warm = client.post(
                    "/api/v1/orientation/simulate", json=body | {"duration_days": 0.1}
                )
                warm.raise_for_status()
                warmed = time.perf_counter() - started

                def request(figures: bool) -> None:
                    r = client.post(
                        "/api/v1/orientation/simulate",
                        json=body,
                        params={"figures": "true"} if figures else None,
                    )
                    r.raise_for_status()

                plain = _best(lambda: request(False), args.repeats)
                with_figures = _best(lambda: request(True), args.repeats)
                answer = client.post("/api/v1/orientation/simulate", json=body).json()
        finally:
            server.terminate()
            server.wait(10)

    request_model = SimulationRequest.model_validate(body)
    settings = Settings()
    compute_simulation(request_model, settings)
    local = _best(lambda: compute_simulation(request_model, settings), args.repeats)

    print(
        f"run: {body['duration_days']:g} days, rtol {body['rtol']:g}, {body['n_points']} points, "
        f"{answer['nsteps']} steps, {answer['nfev']} evaluations; "
        f"fitted τ = {answer['fitted_tau_days']:.3f} days"
    )
    print(f"server healthy after {healthy:.2f} s; integrator warm after {warmed:.2f} s")
    verdict = "meets" if plain < TARGET_S else "MISSES"
    print(
        f"/simulate over HTTP:               {plain:.3f} s ({verdict} the < {TARGET_S:g} s target)"
    )
    print(f"/simulate?figures=true over HTTP:  {with_figures:.3f} s")
    print(f"in-process compute_simulation:     {local:.3f} s (baseline)")
    print(f"ratio HTTP / in-process: {plain / local:.2f}")


if __name__ == "__main__":
    main()
