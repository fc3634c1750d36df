"""Request bounds: body sizes refused before reading, limit helpers, the sync time budget,
and the bound on concurrent changes and computations."""

from __future__ import annotations

import asyncio
import math
from typing import Any

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from event_loops import run_in_own_loop
from spinlab.api.app import create_app
from spinlab.api.problems import install_problem_handlers
from spinlab.api.request_limits import RequestLimitsMiddleware, WriteAdmissionMiddleware
from spinlab.errors import LimitExceeded
from spinlab.limits import (
    check_time_budget,
    require_at_least,
    require_at_most,
    time_budget,
    time_budget_remaining,
)
from spinlab.settings import Settings


def test_declared_body_over_the_limit_is_413_and_stores_nothing(
    settings: Settings, admin_headers: dict[str, str]
) -> None:
    small = settings.model_copy(update={"max_request_bytes": 50_000})
    big = b"t_days,omega1_deg_s\n" + b"".join(b"%d,0.4\n" % i for i in range(10_000))
    with TestClient(create_app(small), headers=admin_headers) as c:
        r = c.post("/api/v1/datasets", files={"file": ("big.csv", big, "text/csv")})
        assert r.status_code == 413
        assert r.headers["content-type"].startswith("application/problem+json")
        assert r.json()["limit"] == "max_request_bytes"
        assert r.json()["max_bytes"] == 50_000
        assert c.get("/api/v1/datasets").json()["total"] == 0


def test_json_body_over_its_own_limit_is_413(
    settings: Settings, admin_headers: dict[str, str]
) -> None:
    small = settings.model_copy(update={"max_json_bytes": 10_000})
    body = {
        "intervals": [{"label": "1", "t_days": list(range(2000)), "omega1_deg_s": [0.4] * 2000}]
    }
    with TestClient(create_app(small), headers=admin_headers) as c:
        r = c.post("/api/v1/fits/spin-decay", json=body)
        assert r.status_code == 413
        assert r.json()["limit"] == "max_json_bytes"


async def _echo_app(scope: Any, receive: Any, send: Any) -> None:
    body = b""
    while True:
        message = await receive()
        body += message.get("body", b"")
        if not message.get("more_body"):
            break
    await send({"type": "http.response.start", "status": 200, "headers": []})
    await send({"type": "http.response.body", "body": b"%d" % len(body)})


def _stream(chunks: int, *, declared: int | None = None) -> tuple[int, bytes, int]:
    """Send ``chunks`` chunks of 1000 bytes through the middleware (bound 5000 bytes)."""
    middleware = RequestLimitsMiddleware(
        _echo_app, max_request_bytes=5000, max_json_bytes=5000, sync_time_budget_s=1.0
    )
    sent = 0
    out: dict[str, Any] = {"body": b""}

    async def receive() -> dict[str, Any]:
        nonlocal sent
        sent += 1
        return {"type": "http.request", "body": b"x" * 1000, "more_body": sent < chunks}

    async def send(message: dict[str, Any]) -> None:
        if message["type"] == "http.response.start":
            out["status"] = message["status"]
        else:
            out["body"] += message.get("body", b"")

    headers = [] if declared is None else [(b"content-length", str(declared).encode())]
    scope = {"type": "http", "method": "POST", "path": "/api/v1/x", "headers": headers}
    run_in_own_loop(middleware(scope, receive, send))
    return out["status"], out["body"], sent


def test_declared_length_over_the_bound_is_refused_without_reading() -> None:
    status, body, read = _stream(10, declared=10_000)
    assert status == 413 and read == 0 and b"max_request_bytes" in body


def test_chunked_body_is_cut_off_when_it_passes_the_bound() -> None:
    status, body, read = _stream(100)
    assert status == 413 and b"max_request_bytes" in body
    assert read == 6  # the sixth chunk crossed 5000 bytes; nothing after it was read


def test_body_within_the_bound_passes() -> None:
    assert _stream(5)[:2] == (200, b"5000")


def test_limit_helpers_name_the_limit_and_the_job_to_use() -> None:
    with pytest.raises(LimitExceeded) as excinfo:
        require_at_most(
            "max_sync_grid_points", 90_000, 40_000, what="The grid", job_kind="design-map"
        )
    exc = excinfo.value
    assert exc.status == 422
    assert exc.extra["limit"] == "max_sync_grid_points"
    assert exc.extra["maximum"] == 40_000
    assert '"kind": "design-map"' in exc.detail and "/api/v1/jobs" in exc.detail
    with pytest.raises(LimitExceeded, match="min_sync_rtol"):
        require_at_least("min_sync_rtol", 1e-14, 1e-12, what="rtol")
    with pytest.raises(LimitExceeded):
        require_at_most("max_sync_samples", math.nan, 10, what="samples")
    require_at_most("max_sync_samples", 10, 10, what="samples")
    require_at_least("min_sync_rtol", 1e-12, 1e-12, what="rtol")


def test_time_budget_stops_a_computation_that_used_it_up() -> None:
    assert time_budget_remaining() == math.inf
    check_time_budget("outside any request")
    with time_budget(0.0), pytest.raises(LimitExceeded) as excinfo:
        check_time_budget("step 3 of 10", job_kind="satellite-simulation")
    assert excinfo.value.extra["limit"] == "sync_time_budget_s"
    assert "satellite-simulation" in excinfo.value.detail
    assert time_budget_remaining() == math.inf


def _budget_app(budget_s: float) -> FastAPI:
    app = FastAPI()
    install_problem_handlers(app)

    @app.get("/api/v1/remaining")
    def remaining() -> dict[str, float]:
        return {"remaining": time_budget_remaining()}

    @app.get("/api/v1/loop")
    def loop() -> dict[str, str]:
        check_time_budget("a loop")
        return {"status": "finished"}

    app.add_middleware(
        RequestLimitsMiddleware,
        max_request_bytes=1000,
        max_json_bytes=1000,
        sync_time_budget_s=budget_s,
    )
    return app


def test_time_budget_reaches_sync_handlers_in_the_thread_pool() -> None:
    with TestClient(_budget_app(7.0)) as c:
        assert 0 < c.get("/api/v1/remaining").json()["remaining"] <= 7.0
        assert c.get("/api/v1/loop").json() == {"status": "finished"}
    with TestClient(_budget_app(1e-9)) as c:
        r = c.get("/api/v1/loop")
        assert r.status_code == 422
        assert r.json()["limit"] == "sync_time_budget_s"


def test_writes_beyond_the_concurrency_bound_wait_then_get_a_retryable_503() -> None:
    release = asyncio.Event()
    running = 0

    async def slow_app(scope: Any, receive: Any, send: Any) -> None:
        nonlocal running
        running += 1
        if scope["method"] == "POST" and scope["path"] == "/api/v1/slow":
            await release.wait()
        await send({"type": "http.response.start", "status": 200, "headers": []})
        await send({"type": "http.response.body", "body": b"done"})

    middleware = WriteAdmissionMiddleware(slow_app, max_concurrent=1, queue_timeout_s=0.2)

    async def call(method: str, path: str) -> tuple[int, dict[bytes, bytes], bytes]:
        out: dict[str, Any] = {"body": b"", "headers": {}}

        async def receive() -> dict[str, Any]:
            return {"type": "http.request", "body": b"", "more_body": False}

        async def send(message: dict[str, Any]) -> None:
            if message["type"] == "http.response.start":
                out["status"] = message["status"]
                out["headers"] = dict(message.get("headers", []))
            else:
                out["body"] += message.get("body", b"")

        scope = {"type": "http", "method": method, "path": path, "headers": []}
        await middleware(scope, receive, send)
        return out["status"], out["headers"], out["body"]

    async def scenario() -> None:
        holder = asyncio.create_task(call("POST", "/api/v1/slow"))
        await asyncio.sleep(0.05)
        status, headers, body = await call("POST", "/api/v1/other")
        assert status == 503 and headers[b"retry-after"] == b"2"
        assert b"max_concurrent_writes" in body
        assert (await call("GET", "/api/v1/read"))[0] == 200  # reads are not queued
        assert (await call("POST", "/healthz"))[0] == 200  # outside the API
        await asyncio.sleep(0.3)  # longer than the queue timeout: the holder keeps running
        release.set()
        assert (await holder)[0] == 200
        assert (await call("POST", "/api/v1/other"))[0] == 200  # its slot was released

    run_in_own_loop(scenario())
