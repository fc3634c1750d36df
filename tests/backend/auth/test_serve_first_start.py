"""`spinlab serve` on an empty database prints a one-click login URL whose token is an admin's;
the next start prints none."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from live_servers import free_port

pytestmark = pytest.mark.slow


def _serve_until_ready(db: Path, port: int) -> tuple[str, subprocess.Popen[str]]:
    env = {
        **{k: v for k, v in os.environ.items() if not k.startswith("SPINLAB_ADMIN_TOKEN")},
        "SPINLAB_DATABASE_URL": f"sqlite:///{db}",
        "SPINLAB_JOB_RUNNER": "false",
        "SPINLAB_FRONTEND_DIST": str(db.parent / "no-dist"),
    }
    command = [sys.executable, "-m", "spinlab.cli", "serve", "--port", str(port)]
    server = subprocess.Popen(
        command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
    )
    assert server.stdout is not None
    printed = ""
    deadline = time.monotonic() + 90

    def read_line() -> str:
        nonlocal printed
        line = server.stdout.readline() if server.stdout is not None else ""
        if not line or time.monotonic() > deadline:
            _stop(server)
            pytest.fail(f"the server stopped before its start-up banner:\n{printed}")
        printed += line
        return line

    while not read_line().startswith("Database:"):
        pass
    if read_line().strip() == "":  # the first-start block follows the banner
        while not read_line().startswith("More tokens"):
            pass
    base = f"http://127.0.0.1:{port}"
    while True:
        try:
            if httpx.get(f"{base}/healthz", timeout=2).status_code == 200:
                return printed, server
        except httpx.HTTPError:
            pass
        if server.poll() is not None or time.monotonic() > deadline:
            _stop(server)
            pytest.fail(f"the server did not come up:\n{printed}")
        time.sleep(0.1)


def _stop(server: subprocess.Popen[str]) -> None:
    server.terminate()
    try:
        server.wait(timeout=15)
    except subprocess.TimeoutExpired:
        server.kill()
        server.wait()
    if server.stdout is not None:
        server.stdout.close()


def test_first_start_prints_a_login_url_with_an_admin_token(tmp_path: Path) -> None:
    db = tmp_path / "first.sqlite3"
    port = free_port()
    printed, server = _serve_until_ready(db, port)
    try:
        match = re.search(rf"http://127\.0\.0\.1:{port}/#token=([A-Za-z0-9_-]{{43}})", printed)
        assert match, printed
        token = match.group(1)
        headers = {"Authorization": f"Bearer {token}"}
        tokens = httpx.get(f"http://127.0.0.1:{port}/api/v1/tokens", headers=headers, timeout=10)
        assert tokens.status_code == 200
        assert [t["role"] for t in tokens.json()["items"]] == ["admin"]
    finally:
        _stop(server)

    printed, server = _serve_until_ready(db, free_port())
    try:
        assert "#token=" not in printed
    finally:
        _stop(server)
