"""What a synchronous request answers when its call fails in the worker.

A worker process that died (killed, out of memory) is the service's trouble and a retry may
cure it: 503 "Worker lost". An exception raised by the task's own code is a bug: it reaches
the problem handler as an internal error (500, logged with its traceback) and is not
disguised as a lost worker, which had hidden a real defect behind "retry shortly".
"""

from __future__ import annotations

import asyncio
import concurrent.futures as cf
import logging
from collections.abc import Callable
from typing import Any

import pytest
from pebble import ProcessExpired
from starlette.requests import Request

from event_loops import run_in_own_loop
from manual_engine import ManualEngine
from spinlab.execution.calls import Call
from spinlab.execution.executor import Executor, WorkerFailed, worker_died
from spinlab.execution.scheduler import ComputeScheduler


class FailingEngine(ManualEngine):
    """Every call fails at once with ``error``."""

    def __init__(self, error: BaseException) -> None:
        super().__init__(workers=1)
        self.error = error

    def start(
        self,
        fn: Callable[..., Any],
        args: tuple[Any, ...],
        *,
        key: str,
        timeout_s: float | None,
        priority: int,
    ) -> cf.Future[Any]:
        future = super().start(fn, args, key=key, timeout_s=timeout_s, priority=priority)
        future.set_exception(self.error)
        return future


def _request() -> Request:
    async def receive() -> dict[str, Any]:
        await asyncio.sleep(3600)  # the client stays connected
        return {"type": "http.disconnect"}

    return Request({"type": "http", "method": "POST", "path": "/", "headers": []}, receive)


def _run(error: BaseException) -> Any:
    scheduler = ComputeScheduler(FailingEngine(error), max_queued=4, owner_share=1.0)
    executor = Executor(scheduler, queue_timeout_s=5.0)

    async def main() -> Any:
        return await executor.run(_request(), Call("spinlab.tasks.fits:fit", ()))

    try:
        return run_in_own_loop(main())
    finally:
        scheduler.close(close_engine=True)


def test_a_worker_that_died_is_a_retryable_503() -> None:
    with pytest.raises(WorkerFailed) as raised:
        _run(ProcessExpired("Abnormal termination", code=-9))
    assert raised.value.status == 503


def test_an_exception_of_the_task_is_raised_as_itself_and_logged(
    caplog: pytest.LogCaptureFixture,
) -> None:
    with (
        caplog.at_level(logging.ERROR, logger="spinlab.execution"),
        pytest.raises(OverflowError, match="date value out of range"),
    ):
        _run(OverflowError("date value out of range"))
    record = next(r for r in caplog.records if "raised" in r.getMessage())
    assert "spinlab.tasks.fits:fit" in record.getMessage()
    assert record.exc_info is not None and record.exc_info[0] is OverflowError


@pytest.mark.parametrize(
    ("error", "died"),
    [
        (ProcessExpired("Abnormal termination", code=-9), True),
        (cf.process.BrokenProcessPool("a child process terminated abruptly"), True),
        (type("KilledWorker", (Exception,), {})("worker gone"), True),
        (ValueError("bad"), False),
        (ZeroDivisionError(), False),
        (OSError("disk full"), False),
    ],
)
def test_only_the_deaths_of_workers_count_as_lost_workers(error: Exception, died: bool) -> None:
    assert worker_died(error) is died
