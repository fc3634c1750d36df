"""Spinlab's services as real local processes, for the deployment and fault tests.

Every process is started by the test in its own session (so that one ``killpg`` ends it with its
children, like a container being killed) and stopped by its own pid at the end. Ports are free
ones chosen at start, never the defaults, so the tests can run beside a developer's server.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
TOKEN = "live-stack-admin-token-0123456789abcdefghij"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def wait_until(
    predicate: Callable[[], Any], *, timeout_s: float, what: str, interval_s: float = 0.1
) -> Any:
    """Poll ``predicate`` until it returns something truthy; fail after ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    last_error: Exception | None = None
    while time.monotonic() < deadline:
        try:
            value = predicate()
            if value:
                return value
        except Exception as exc:  # the service may not be up yet
            last_error = exc
        time.sleep(interval_s)
    raise TimeoutError(f"timed out after {timeout_s} s waiting for {what} (last: {last_error!r})")


@dataclass
class Service:
    """One process of the stack, its output going to a log file."""

    name: str
    argv: Sequence[str]
    env: dict[str, str]
    log: Path
    cwd: Path = REPO
    proc: subprocess.Popen[bytes] | None = None

    def start(self) -> Service:
        env = {**os.environ, **self.env}
        env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
        handle = self.log.open("ab")
        self.proc = subprocess.Popen(
            list(self.argv),
            env=env,
            cwd=self.cwd,
            stdout=handle,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        handle.close()
        return self

    @property
    def pid(self) -> int:
        assert self.proc is not None
        return self.proc.pid

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def kill_group(self, sig: int = signal.SIGKILL) -> None:
        """Signal the process and every child it started (its session's process group)."""
        if self.alive():
            os.killpg(self.pid, sig)
            assert self.proc is not None
            self.proc.wait(timeout=30)

    def stop(self) -> None:
        if not self.alive():
            return
        assert self.proc is not None
        os.killpg(self.pid, signal.SIGTERM)
        try:
            self.proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(self.pid, signal.SIGKILL)
            self.proc.wait(timeout=15)

    def output(self) -> str:
        return self.log.read_text(errors="replace") if self.log.exists() else ""


@dataclass
class Stack:
    """The services started by one test, stopped in reverse order."""

    workdir: Path
    services: list[Service] = field(default_factory=list)

    def add(self, name: str, argv: Sequence[str], env: dict[str, str] | None = None) -> Service:
        service = Service(name, argv, env or {}, self.workdir / f"{name}.log")
        self.services.append(service)
        return service.start()

    def stop_all(self) -> None:
        for service in reversed(self.services):
            service.stop()

    def logs(self) -> str:
        return "\n".join(f"--- {s.name}\n{s.output()[-4000:]}" for s in self.services)


@contextmanager
def stack(workdir: Path) -> Iterator[Stack]:
    s = Stack(workdir)
    try:
        yield s
    except BaseException:
        print(s.logs())
        raise
    finally:
        s.stop_all()


def start_scheduler(s: Stack) -> str:
    port = free_port()
    s.add(
        "scheduler",
        [str(BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", str(port),
         "--dashboard-address", f"127.0.0.1:{free_port()}"],
    )  # fmt: skip
    address = f"tcp://127.0.0.1:{port}"
    wait_until(lambda: _tcp_open("127.0.0.1", port), timeout_s=60, what="the Dask scheduler")
    return address


def start_worker(s: Stack, address: str, name: str) -> Service:
    """A Dask worker without a nanny: killing it kills the worker, nobody restarts it."""
    return s.add(
        name,
        [str(BIN / "dask"), "worker", address, "--no-nanny", "--nthreads", "1",
         "--name", name, "--dashboard-address", f"127.0.0.1:{free_port()}",
         "--local-directory", str(s.workdir / name)],
        {"NUMBA_NUM_THREADS": "1"},
    )  # fmt: skip


def start_api(s: Stack, env: dict[str, str], name: str = "api") -> str:
    """The API on a free port; another port is tried if the chosen one was taken meanwhile."""
    for _ in range(3):
        port = free_port()
        service = s.add(
            name,
            [str(BIN / "spinlab"), "serve", "--host", "127.0.0.1", "--port", str(port)],
            {"SPINLAB_ADMIN_TOKEN": TOKEN, "SPINLAB_FRONTEND_DIST": str(s.workdir / "no-dist"),
             **env},
        )  # fmt: skip
        base = f"http://127.0.0.1:{port}"
        with api(base) as client:
            # Our token proves the answer comes from our process, not a stranger on the port.
            ours = wait_until(
                lambda c=client, p=service: not p.alive()
                or c.get("/api/v1/jobs").status_code == 200,
                timeout_s=60, what=f"{name} to answer",
            )  # fmt: skip
        if ours and service.alive():
            return base
        service.stop()
        s.services.remove(service)
    raise RuntimeError(f"{name} did not start")


def _tcp_open(host: str, port: int) -> bool:
    try:
        with socket.create_connection((host, port), timeout=1):
            return True
    except OSError:
        return False


def api(base: str) -> httpx.Client:
    return httpx.Client(base_url=base, headers={"Authorization": f"Bearer {TOKEN}"}, timeout=30)


def wait_for_job(
    client: httpx.Client,
    job_id: str,
    *,
    timeout_s: float,
    until: Callable[[dict[str, Any]], bool] | None = None,
) -> dict[str, Any]:
    """Poll a job until it is finished (or ``until`` holds); returns its last state."""

    def poll() -> dict[str, Any] | None:
        r = client.get(f"/api/v1/jobs/{job_id}", params={"result": "false"})
        if r.status_code != 200:
            return None
        job: dict[str, Any] = r.json()
        finished = job["status"] in ("succeeded", "failed", "cancelled")
        return job if (until(job) if until else finished) or finished else None

    job: dict[str, Any] = wait_until(poll, timeout_s=timeout_s, what=f"job {job_id}",
                                     interval_s=0.2)  # fmt: skip
    return job


def dump(value: Any) -> str:
    return json.dumps(value, indent=1)[:2000]
