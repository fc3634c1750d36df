"""Fixtures shared by the whole suite: databases (SQLite and PostgreSQL) and API clients.

API clients carry a bearer token: ``client`` sends the admin token that ``settings``
configures (``ADMIN_TOKEN``); ``role_headers`` gives the headers of a fresh viewer, analyst
and admin token of that client's server. ``live_api`` is a real server process (uvicorn on
a free loopback port, throw-away SQLite, the built dashboard if there is one) for the tests
that need HTTP over a socket.

PostgreSQL tests use ``SPINLAB_TEST_POSTGRES_URL`` (default: the local server's ``test``
database). Each test session creates its own throw-away database there and drops it after.
When the server cannot be reached the PostgreSQL cases are skipped, unless
``SPINLAB_REQUIRE_POSTGRES=1`` (set by CI), where they fail instead.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
import urllib.error
import urllib.request
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pytest
from hypothesis import settings as hypothesis_settings
from pydantic import SecretStr
from sqlalchemy import create_engine, text
from sqlalchemy.engine import make_url

from live_servers import ADMIN_TOKEN, free_port, reset_postgres
from spinlab.settings import Settings

if TYPE_CHECKING:
    from fastapi.testclient import TestClient

    from spinlab.execution.engines import Engine

REPO_ROOT = Path(__file__).resolve().parents[1]
POSTGRES_URL = os.environ.get(
    "SPINLAB_TEST_POSTGRES_URL", "postgresql+psycopg://postgres@127.0.0.1:5432/test"
)
REQUIRE_POSTGRES = os.environ.get("SPINLAB_REQUIRE_POSTGRES") == "1"

# Hypothesis' per-example deadline is a timing assertion: on a loaded CI machine the first
# example of a test (numba loading its cache, a worker warming up) can take seconds, so it
# would fail tests whose logic is right. Slowness is measured in bench/, not here.
hypothesis_settings.register_profile("spinlab", deadline=None)
hypothesis_settings.load_profile("spinlab")


def pytest_configure(config: pytest.Config) -> None:
    """Before parallel test processes start, compile the numba kernels once into their
    on-disk cache. In a fresh clone every test process and each of its workers otherwise
    compiled the same kernels at the same time, on two cores, in its first test."""
    if hasattr(config, "workerinput") or not config.getoption("numprocesses", None):
        return
    from spinlab.execution.worker import WARM_UP_TASKS, resolve

    for task in WARM_UP_TASKS:
        resolve(task)()


@pytest.fixture(scope="session")
def postgres_url() -> Iterator[str]:
    """URL of a fresh PostgreSQL database for this test session."""
    admin_url = make_url(POSTGRES_URL)
    try:
        admin = create_engine(admin_url, isolation_level="AUTOCOMMIT")
        with admin.connect() as conn:
            conn.execute(text("SELECT 1"))
    except Exception as exc:  # the driver raises several kinds for "cannot connect"
        if REQUIRE_POSTGRES:
            pytest.fail(f"PostgreSQL at {admin_url!r} is required but unreachable: {exc}")
        pytest.skip(f"PostgreSQL unreachable ({exc.__class__.__name__}); set it up to run")
    name = f"spinlab_test_{uuid.uuid4().hex[:12]}"
    with admin.connect() as conn:
        conn.execute(text(f'CREATE DATABASE "{name}"'))
    try:
        yield admin_url.set(database=name).render_as_string(hide_password=False)
    finally:
        with admin.connect() as conn:
            conn.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
        admin.dispose()


@pytest.fixture(params=["sqlite", "postgresql"])
def database_url(request: pytest.FixtureRequest, tmp_path: Path) -> str:
    """Each storage test runs once on SQLite and once on PostgreSQL."""
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'spinlab.sqlite3'}"
    url: str = request.getfixturevalue("postgres_url")
    reset_postgres(url)
    return url


@pytest.fixture
def settings(tmp_path: Path) -> Settings:
    return Settings(
        database_url=f"sqlite:///{tmp_path / 'api.sqlite3'}",
        frontend_dist=tmp_path / "no-dist",
        admin_token=SecretStr(ADMIN_TOKEN),
    )


@pytest.fixture
def admin_headers() -> dict[str, str]:
    """The ``Authorization`` header of the configured admin token."""
    return {"Authorization": f"Bearer {ADMIN_TOKEN}"}


@pytest.fixture(scope="session")
def compute_engine() -> Iterator[Engine]:
    """One local pool of worker processes for every in-process app of the session.

    Each app of a test would otherwise start (and warm) a pool of its own; the apps share this
    one, each with its own scheduler, so the computations of every API test run in worker
    processes as they do in a server.
    """
    from spinlab.execution.engines import LocalEngine

    engine = LocalEngine(2, nice=0, numba_threads=1, warm=False)
    try:
        yield engine
    finally:
        engine.close()


class _SharedEngine:
    """The session's engine, lent to an app: closing the app leaves it running."""

    def __init__(self, engine: Engine) -> None:
        self.engine = engine
        self.name = engine.name

    def capacity(self) -> int:
        return self.engine.capacity()

    def ready(self) -> bool:
        return self.engine.ready()

    def start(self, fn: Any, args: tuple[Any, ...], **kwargs: Any) -> Any:
        return self.engine.start(fn, args, **kwargs)

    def cancel(self, future: Any) -> None:
        self.engine.cancel(future)

    def close(self) -> None:
        return None


@pytest.fixture(scope="session", autouse=True)
def _apps_share_one_pool(compute_engine: Engine) -> Iterator[None]:
    """Every in-process app without a Dask address computes on the session's pool.

    Starting (and warming) a pool of worker processes per app would cost seconds of CPU for
    each test that creates one.
    """
    from spinlab.api import app as app_module

    original = app_module.compute_engine

    def shared(settings: Settings) -> Engine:
        if settings.dask_address:
            return original(settings)
        return _SharedEngine(compute_engine)  # type: ignore[return-value]

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(app_module, "compute_engine", shared)
        yield


@pytest.fixture
def client(
    settings: Settings, admin_headers: dict[str, str], compute_engine: Engine
) -> Iterator[TestClient]:
    # Imported here so that numerics tests do not need the web layer to import.
    from fastapi.testclient import TestClient

    from spinlab.api.app import create_app

    with TestClient(
        create_app(settings, engine=compute_engine),
        raise_server_exceptions=False,
        headers=admin_headers,
    ) as c:
        yield c


@pytest.fixture
def storage_client(
    database_url: str, settings: Settings, admin_headers: dict[str, str], compute_engine: Engine
) -> Iterator[TestClient]:
    """:func:`client` on each database: once on SQLite, once on PostgreSQL."""
    from fastapi.testclient import TestClient

    from spinlab.api.app import create_app

    on_db = settings.model_copy(update={"database_url": database_url})
    with TestClient(
        create_app(on_db, engine=compute_engine),
        raise_server_exceptions=False,
        headers=admin_headers,
    ) as c:
        yield c


@pytest.fixture
def role_headers(client: TestClient) -> dict[str, dict[str, str]]:
    """``Authorization`` headers of a new token per role, created through the API."""
    headers = {}
    for role in ("viewer", "analyst", "admin"):
        r = client.post("/api/v1/tokens", json={"name": f"test-{role}", "role": role})
        assert r.status_code == 201, r.text
        headers[role] = {"Authorization": f"Bearer {r.json()['token']}"}
    return headers


def wait_healthy(base_url: str, process: subprocess.Popen[bytes], timeout_s: float = 90.0) -> None:
    """Poll ``/healthz`` until it answers; fail with the server's exit code otherwise."""
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            with urllib.request.urlopen(f"{base_url}/healthz", timeout=2) as response:
                if response.status == 200:
                    return
        except (urllib.error.URLError, OSError):
            pass
        if process.poll() is not None or time.monotonic() > deadline:
            raise RuntimeError(f"server at {base_url} did not start (exit code {process.poll()})")
        time.sleep(0.1)


@pytest.fixture(scope="session")
def live_api(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """Base URL of a Spinlab server process whose admin token is ``ADMIN_TOKEN``."""
    workdir = tmp_path_factory.mktemp("live-api")
    port = free_port()
    base_url = f"http://127.0.0.1:{port}"
    env = {
        **os.environ,
        "SPINLAB_DATABASE_URL": f"sqlite:///{workdir / 'live.sqlite3'}",
        "SPINLAB_ADMIN_TOKEN": ADMIN_TOKEN,
        "SPINLAB_FRONTEND_DIST": str(REPO_ROOT / "frontend" / "dist"),
        "SPINLAB_JOB_RUNNER": "false",
    }
    command = [sys.executable, "-m", "uvicorn", "spinlab.api.app:create_app", "--factory"]
    command += ["--host", "127.0.0.1", "--port", str(port), "--log-level", "warning"]
    with (workdir / "server.log").open("wb") as log:
        server = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        try:
            wait_healthy(base_url, server)
        except RuntimeError as exc:
            output = (workdir / "server.log").read_text(errors="replace")[-3000:]
            pytest.fail(f"{exc}:\n{output}")
        yield base_url
    finally:
        server.terminate()
        try:
            server.wait(timeout=15)
        except subprocess.TimeoutExpired:
            server.kill()
            server.wait()
