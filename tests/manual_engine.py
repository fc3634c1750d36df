"""An engine that runs nothing by itself: it records what was started, and the test finishes
each call (see tests/backend/execution)."""

from __future__ import annotations

import concurrent.futures as cf
from collections.abc import Callable
from typing import Any


class ManualEngine:
    name = "local"

    def __init__(self, workers: int) -> None:
        self.workers = workers
        self.started: list[tuple[str, cf.Future[Any]]] = []
        self.cancelled: list[str] = []
        self.closed = False

    def capacity(self) -> int:
        return self.workers

    def start(
        self,
        fn: Callable[..., Any],
        args: tuple[Any, ...],
        *,
        key: str,
        timeout_s: float | None,
        priority: int,
    ) -> cf.Future[Any]:
        future: cf.Future[Any] = cf.Future()
        future.set_running_or_notify_cancel()
        self.started.append((key, future))
        return future

    def cancel(self, future: cf.Future[Any]) -> None:
        key = next(k for k, f in self.started if f is future)
        self.cancelled.append(key)
        future.set_exception(cf.CancelledError())

    def close(self) -> None:
        self.closed = True

    def finish(self, key: str, value: Any = "done") -> None:
        dict(self.started)[key].set_result(value)

    def keys(self) -> list[str]:
        return [k for k, _ in self.started]
