"""The side of the execution path that runs in worker processes.

:func:`run_call` resolves a :class:`~spinlab.execution.calls.Call`'s task by name, runs it
with the request's time budget (so the services' cooperative checks,
:func:`spinlab.limits.check_time_budget`, work as they do in a request) and turns a domain
error into a :class:`~spinlab.execution.calls.Refusal`. It runs the same way in a process of the
local pool, which terminates the process at the deadline, and in a Dask worker. A Dask worker
runs tasks in threads that cannot be killed, so there a watchdog thread sets the task's stop
flag (:mod:`spinlab.physics.interruption`) at the deadline or when the API sets the task's
cancellation event, and the compiled loops and the fits' loop return.
"""

from __future__ import annotations

import importlib
import logging
import math
import os
import signal
import threading
import time
from collections.abc import Callable
from typing import Any

from pydantic import ValidationError

from spinlab.errors import InputError, LimitExceeded, SpinlabError
from spinlab.execution.calls import Call, Refusal

_log = logging.getLogger("spinlab.execution")

#: Seconds past the budget that a cooperative stop (Dask) may take before the API answers.
STOP_GRACE_S = 1.0

#: Kernels compiled (or loaded from numba's cache) when a worker process starts.
WARM_UP_TASKS = (
    "spinlab.services.coaxial.simulation:warm_up",
    "spinlab.services.orientation.simulation:warm_up",
)


def resolve(task: str) -> Callable[..., Any]:
    """The function named ``"package.module:function"``."""
    module_name, _, name = task.partition(":")
    fn: Callable[..., Any] = getattr(importlib.import_module(module_name), name)
    return fn


def budget_exceeded(call: Call) -> LimitExceeded:
    """The refusal of a computation stopped at its budget (names the limit and the job)."""
    from spinlab.limits import JOBS_ROUTE

    hint = (
        f'Run it as a job instead: POST {JOBS_ROUTE} with {{"kind": "{call.job_kind}", ...}} '
        "and the same parameters."
        if call.job_kind
        else f"Split the work, or run it as a job (POST {JOBS_ROUTE})."
    )
    return LimitExceeded(
        f"The computation ran past the time budget of {call.budget_s:g} s of a synchronous "
        f"request and was stopped. {hint}",
        limit="sync_time_budget_s",
        maximum=call.budget_s,
        job_kind=call.job_kind,
    )


def run_call(call: Call, cancel_event: str | None = None) -> Any:
    """Run ``call`` here; its value, or a Refusal for a domain error."""
    from spinlab.limits import time_budget
    from spinlab.physics import interruption

    fn = resolve(call.task)
    with interruption.watched() as flag, time_budget(call.budget_s):
        watchdog = _Watchdog(flag, call.budget_s if cancel_event else math.inf, cancel_event)
        try:
            return fn(*call.args)
        except interruption.Interrupted:
            return Refusal.of(budget_exceeded(call))
        except SpinlabError as exc:
            return Refusal.of(exc)
        except ValidationError as exc:
            errors = exc.errors()
            where = ".".join(str(p) for p in errors[0]["loc"]) if errors else ""
            message = errors[0]["msg"] if errors else "invalid"
            return Refusal.of(InputError(f"{where}: {message}", field=where))
        finally:
            watchdog.stop()


class _Watchdog:
    """Sets ``flag`` when the budget runs out, or when the named Dask event is set."""

    def __init__(self, flag: Any, budget_s: float, cancel_event: str | None) -> None:
        self._done = threading.Event()
        self._flag = flag
        if cancel_event is None and budget_s == math.inf:
            return
        event = None
        if cancel_event is not None:
            # The worker's client is found only from the task's own thread: the event gets it
            # here, so the watchdog thread can wait on it.
            distributed: Any = importlib.import_module("distributed")
            event = distributed.Event(cancel_event, client=distributed.get_client())
        thread = threading.Thread(
            target=self._watch, args=(budget_s, event), daemon=True, name="spinlab-watchdog"
        )
        thread.start()

    def _watch(self, budget_s: float, event: Any) -> None:
        if event is None:
            if not self._done.wait(budget_s):
                self._flag[0] = 1
            return
        started = time.monotonic()
        while not self._done.is_set():
            try:
                if event.wait(timeout=0.5):
                    self._flag[0] = 1
                    return
            except Exception:  # the scheduler may be unreachable for a moment
                self._done.wait(0.5)
            if time.monotonic() - started >= budget_s:
                self._flag[0] = 1
                return

    def stop(self) -> None:
        self._done.set()


def run_chunk(task: Any, cancel_event: str | None = None) -> Any:
    """A job chunk (:class:`spinlab.jobs.plan.ChunkTask`), stoppable like a call."""
    from spinlab.physics import interruption

    with interruption.watched() as flag:
        watchdog = _Watchdog(flag, math.inf, cancel_event)
        try:
            return task.fn(*task.args)
        finally:
            watchdog.stop()


def worker_started() -> int:
    """A no-op that a new local worker runs after its initializer: its process id."""
    return os.getpid()


def init_local_worker(nice: int, numba_threads: int) -> None:
    """Initializer of a local worker process: lower priority, thread count, warm kernels."""
    # pebble's own SIGTERM handler is Python code, which runs only once a compiled kernel
    # returns; the default action ends the process at once, as a deadline needs.
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if nice:
        try:
            os.nice(nice)
        except OSError:  # not permitted here: run at the API's priority
            _log.debug("could not lower the worker's priority", exc_info=True)
    numba: Any = importlib.import_module("numba")
    if numba_threads:
        numba.set_num_threads(min(numba_threads, int(numba.config.NUMBA_NUM_THREADS)))
    for task in WARM_UP_TASKS:
        try:
            resolve(task)()
        except Exception:  # a failed warm-up only means the first call compiles instead
            _log.exception("warm-up %s failed", task)
