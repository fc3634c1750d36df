"""The token gate answers before any of the request body is read."""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI

from event_loops import run_in_own_loop
from spinlab.api.app import create_app
from spinlab.settings import Settings


async def _call(
    app: FastAPI, method: str, path: str, headers: list[tuple[bytes, bytes]]
) -> tuple[int, int]:
    """Send a request with a 10 MB body in 1 MB chunks; return (status, chunks read)."""
    chunks_read = 0

    async def receive() -> dict[str, Any]:
        nonlocal chunks_read
        chunks_read += 1
        return {"type": "http.request", "body": b"x" * 1_000_000, "more_body": chunks_read < 10}

    status = 0

    async def send(message: dict[str, Any]) -> None:
        nonlocal status
        if message["type"] == "http.response.start":
            status = message["status"]

    scope = {
        "type": "http",
        "asgi": {"version": "3.0"},
        "http_version": "1.1",
        "method": method,
        "path": path,
        "raw_path": path.encode(),
        "query_string": b"",
        "root_path": "",
        "scheme": "http",
        "server": ("127.0.0.1", 8000),
        "client": ("127.0.0.1", 50000),
        "headers": [(b"content-type", b"multipart/form-data; boundary=b"), *headers],
    }
    await app(scope, receive, send)  # type: ignore[arg-type]
    return status, chunks_read


def _run(
    settings: Settings, method: str, path: str, headers: list[tuple[bytes, bytes]]
) -> tuple[int, int]:
    app = create_app(settings)

    async def main() -> tuple[int, int]:
        async with app.router.lifespan_context(app):
            return await _call(app, method, path, headers)

    return run_in_own_loop(main())


def test_upload_without_token_is_refused_unread(settings: Settings) -> None:
    status, chunks = _run(settings, "POST", "/api/v1/datasets", [])
    assert status == 401
    assert chunks == 0


def test_upload_with_unknown_token_is_refused_unread(settings: Settings) -> None:
    headers = [(b"authorization", b"Bearer " + b"Z" * 43)]
    status, chunks = _run(settings, "POST", "/api/v1/datasets", headers)
    assert status == 401
    assert chunks == 0


def test_upload_of_a_known_token_reaches_the_route(
    settings: Settings, admin_headers: dict[str, str]
) -> None:
    headers = [(b"authorization", admin_headers["Authorization"].encode())]
    status, chunks = _run(settings, "POST", "/api/v1/datasets", headers)
    assert chunks > 0
    assert status in (400, 422)  # read, then rejected as a malformed form
