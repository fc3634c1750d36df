"""Fixtures of the browser end-to-end tests: the real Spinlab server and headless Chromium.

The server runs as a subprocess (``uvicorn spinlab.api.app:create_app --factory``) on a free
port, with a throw-away SQLite database, the built dashboard from ``frontend/dist`` and a random
initial admin token; it is started once per session and stopped after. The admin token creates
an analyst token, and the ``page`` fixture signs in with it through the one-click login URL
(``/#token=...``), as an analyst does. Chromium is the system's (``/usr/bin/chromium``, or
``SPINLAB_CHROMIUM``): Playwright's own browser downloads are not used.

Without a built dashboard the tests are skipped, except under CI (``CI`` set), where they fail:
there the build is part of ``make test``.
"""

from __future__ import annotations

import json
import os
import secrets
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest
from playwright.sync_api import Browser, ConsoleMessage, Page, expect, sync_playwright

REPO_ROOT = Path(__file__).resolve().parents[2]
FRONTEND_DIST = REPO_ROOT / "frontend" / "dist"
ARTIFACTS = REPO_ROOT / "artifacts" / "e2e"
CHROMIUM = Path(os.environ.get("SPINLAB_CHROMIUM", "/usr/bin/chromium"))
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
SERVER_START_TIMEOUT_S = 180.0
# Generous waits: the machine that runs the suite may be busy with other work; an answer that
# never comes still fails.
TIMEOUT_MS = 60_000

expect.set_options(timeout=TIMEOUT_MS)


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        port: int = sock.getsockname()[1]
        return port


def _healthy(base_url: str) -> bool:
    """Ready, not only up: the first computation of a test then finds warm workers (a cold
    pool made it wait about 20 s, past the tests' waits)."""
    try:
        with urllib.request.urlopen(f"{base_url}/readyz", timeout=2) as response:
            return bool(response.status == 200)
    except (urllib.error.URLError, OSError):
        return False


@pytest.fixture(scope="session")
def frontend_dist() -> Path:
    """The built dashboard; skipped (failed under CI) when it has not been built."""
    if not (FRONTEND_DIST / "index.html").is_file():
        reason = (
            f"{FRONTEND_DIST.relative_to(REPO_ROOT)}/index.html is missing: "
            "build the dashboard with `npm --prefix frontend run build`"
        )
        if os.environ.get("CI"):
            pytest.fail(reason)
        pytest.skip(reason)
    return FRONTEND_DIST


@dataclass(frozen=True)
class LiveServer:
    base_url: str
    admin_token: str


@pytest.fixture(scope="session")
def live_server(
    frontend_dist: Path, tmp_path_factory: pytest.TempPathFactory
) -> Iterator[LiveServer]:
    """A Spinlab server serving the built dashboard and the API, with its admin token."""
    workdir = tmp_path_factory.mktemp("e2e-server")
    port = _free_port()
    base_url = f"http://127.0.0.1:{port}"
    admin_token = secrets.token_urlsafe(32)
    env = {
        **os.environ,
        "SPINLAB_DATABASE_URL": f"sqlite:///{workdir / 'e2e.sqlite3'}",
        "SPINLAB_FRONTEND_DIST": str(frontend_dist),
        "SPINLAB_ADMIN_TOKEN": admin_token,
        # The workers at the test process's own priority: the tests run beside other test
        # processes, and niced workers would wait behind them (a Monte Carlo study took 4 min).
        "SPINLAB_COMPUTE_WORKER_NICE": "0",
    }
    log_path = workdir / "server.log"
    command = [
        sys.executable,
        "-m",
        "uvicorn",
        "spinlab.api.app:create_app",
        "--factory",
        "--host",
        "127.0.0.1",
        "--port",
        str(port),
        "--log-level",
        "warning",
    ]
    with log_path.open("wb") as log:
        server = subprocess.Popen(
            command, env=env, cwd=REPO_ROOT, stdout=log, stderr=subprocess.STDOUT
        )
        try:
            deadline = time.monotonic() + SERVER_START_TIMEOUT_S
            while not _healthy(base_url):
                if server.poll() is not None or time.monotonic() > deadline:
                    log.flush()
                    output = log_path.read_text(errors="replace")[-4000:]
                    pytest.fail(
                        f"the server was not ready at {base_url}/readyz "
                        f"(exit code {server.poll()}):\n{output}"
                    )
                time.sleep(0.2)
            yield LiveServer(base_url=base_url, admin_token=admin_token)
        finally:
            server.terminate()
            try:
                server.wait(timeout=15)
            except subprocess.TimeoutExpired:
                server.kill()
                server.wait()


@pytest.fixture(scope="session")
def analyst_token(live_server: LiveServer) -> str:
    """A token with the analyst role (upload, fit), created by the admin through the API."""
    request = urllib.request.Request(
        f"{live_server.base_url}/api/v1/tokens",
        data=json.dumps({"name": "e2e-analyst", "role": "analyst"}).encode(),
        headers={
            "Authorization": f"Bearer {live_server.admin_token}",
            "Content-Type": "application/json",
        },
        method="POST",
    )
    with urllib.request.urlopen(request, timeout=10) as response:
        created: dict[str, object] = json.load(response)
    token = created["token"]
    assert isinstance(token, str)
    return token


@pytest.fixture(scope="session")
def browser() -> Iterator[Browser]:
    """Headless system Chromium, shared by all tests of the session."""
    if not CHROMIUM.is_file():
        pytest.fail(f"Chromium not found at {CHROMIUM}: install the Debian `chromium` package")
    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(
            executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, headless=True
        )
        try:
            yield chromium
        finally:
            chromium.close()


@pytest.fixture(scope="session")
def artifacts_dir() -> Path:
    """``artifacts/e2e`` at the repository root, for screenshots."""
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS


@pytest.fixture
def anonymous_page(browser: Browser, live_server: LiveServer) -> Iterator[Page]:
    """A fresh browser context on the live server, not signed in; uncaught page errors and
    console errors fail the test."""
    context = browser.new_context(
        base_url=live_server.base_url,
        viewport={"width": 1440, "height": 1000},
        accept_downloads=True,
    )
    context.set_default_timeout(TIMEOUT_MS)
    page = context.new_page()
    problems: list[str] = []

    def on_console(message: ConsoleMessage) -> None:
        # A rejected request is logged by Chromium as "Failed to load resource"; the page
        # shows it to the analyst, which is what the tests check.
        if message.type == "error" and not message.text.startswith("Failed to load resource"):
            problems.append(f"console error: {message.text}")

    page.on("console", on_console)
    page.on("pageerror", lambda error: problems.append(f"uncaught page error: {error}"))
    try:
        yield page
    finally:
        context.close()
    assert not problems, "\n".join(problems)


@pytest.fixture
def page(anonymous_page: Page, analyst_token: str) -> Page:
    """The dashboard, signed in as an analyst through the one-click login URL."""
    anonymous_page.goto(f"/#token={analyst_token}")
    expect(anonymous_page.get_by_test_id("spin-decay-workspace")).to_be_visible()
    return anonymous_page
