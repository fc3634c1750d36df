"""The API's side of the execution path: run a call in a worker and await its answer.

:meth:`Executor.run` is what an ``async`` route handler awaits. It submits the call to the
scheduler as its token's work, waits up to ``compute_queue_timeout_s`` for a worker (then a
retryable 503), and then for the answer. The worker's own watchdog stops the call at its budget
(a 422 naming ``sync_time_budget_s``); the engine stops it for good a moment later if it did
not (a local worker is terminated and replaced). A client that disconnects, or a server that
shuts down, cancels the call the same way, so no work goes on after nobody waits for it. The
event loop itself only waits: reads are served meanwhile, whatever the workers do.
"""

from __future__ import annotations

import asyncio
import concurrent.futures as cf
import logging
import uuid
from typing import Any

from starlette.requests import Request

from spinlab.errors import SpinlabError
from spinlab.execution.calls import Call, ComputationRefused, Refusal
from spinlab.execution.scheduler import ComputeScheduler, QueueFull, ShuttingDown, Ticket
from spinlab.execution.worker import STOP_GRACE_S, budget_exceeded, run_call

_log = logging.getLogger("spinlab.execution")


class ServiceBusy(SpinlabError):
    """No worker free in time, or the queue is full: retry (503 with ``Retry-After``)."""

    status = 503
    title = "Service busy"
    type_slug = "service-busy"


class ClientGone(SpinlabError):
    """The client closed the connection before the answer (nobody reads this one)."""

    status = 499
    title = "Client closed request"
    type_slug = "client-closed-request"


class WorkerFailed(SpinlabError):
    """The worker process died under the call (killed from outside, out of memory)."""

    status = 503
    title = "Worker lost"
    type_slug = "worker-lost"


RETRY_AFTER_S = 2

#: What the engines raise when the process under a call is gone, rather than the call's own
#: code: pebble's ``ProcessExpired`` (a local worker killed, or out of memory), the standard
#: pool's ``BrokenProcessPool``, and Dask's ``KilledWorker``. Named, not imported, so that the
#: request path imports no cluster client.
WORKER_DEATHS = frozenset({"ProcessExpired", "BrokenProcessPool", "KilledWorker"})


def worker_died(exc: BaseException) -> bool:
    """Whether ``exc`` says the worker process died (a retry may succeed), not the task."""
    return any(kind.__name__ in WORKER_DEATHS for kind in type(exc).__mro__)


class Executor:
    def __init__(self, scheduler: ComputeScheduler, *, queue_timeout_s: float) -> None:
        self.scheduler = scheduler
        self.queue_timeout_s = queue_timeout_s

    def _owner(self, request: Request) -> str:
        principal = getattr(request.state, "principal", None)
        token_id = getattr(principal, "token_id", None)
        return str(token_id) if token_id else "anonymous"

    async def run(self, request: Request, call: Call) -> Any:
        """The value of ``call`` run in a worker (see the module docstring)."""
        loop = asyncio.get_running_loop()
        started: asyncio.Future[None] = loop.create_future()
        key = f"spinlab-sync-{uuid.uuid4().hex}"
        cancel_event = key if self.scheduler.engine.name == "dask" else None

        def on_start() -> None:
            loop.call_soon_threadsafe(_resolve, started)

        try:
            ticket = self.scheduler.submit(
                run_call,
                (call, cancel_event),
                owner=self._owner(request),
                kind="sync",
                key=key,
                # A local worker is terminated at the budget; a Dask task stops itself then.
                timeout_s=call.budget_s + (STOP_GRACE_S if cancel_event else 0.0),
                on_start=on_start,
            )
        except QueueFull:
            raise _busy(
                f"{self.scheduler.max_queued} computations are already waiting for a worker; "
                "retry shortly.",
                limit="compute_queue_max",
                maximum=self.scheduler.max_queued,
            ) from None
        except ShuttingDown:
            raise _busy("The service is shutting down; retry shortly.") from None
        finished = asyncio.wrap_future(ticket.future)
        gone = asyncio.ensure_future(_disconnected(request))
        try:
            done, _ = await asyncio.wait(
                {started, finished, gone},
                timeout=self.queue_timeout_s,
                return_when=asyncio.FIRST_COMPLETED,
            )
            if gone in done:
                raise self._abandon(ticket)
            if not done and self.scheduler.withdraw(ticket):
                raise _busy(
                    f"No worker became free within {self.queue_timeout_s:g} s; retry shortly.",
                    limit="compute_queue_timeout_s",
                    maximum=self.queue_timeout_s,
                )
            done, _ = await asyncio.wait({finished, gone}, return_when=asyncio.FIRST_COMPLETED)
            if finished not in done:
                raise self._abandon(ticket)
            if finished.cancelled():  # stopped by a shutdown, not by this request
                raise ShuttingDown
            value = finished.result()
        except asyncio.CancelledError:
            self.scheduler.cancel(ticket)  # the server is stopping this request
            raise
        except (TimeoutError, cf.TimeoutError):
            raise budget_exceeded(call) from None
        except (cf.CancelledError, ShuttingDown):
            raise _busy("The computation was stopped by a shutdown; retry shortly.") from None
        except SpinlabError:
            raise
        except Exception as exc:
            if not worker_died(exc):
                # The task's own bug: logged with its traceback and answered as the internal
                # error it is, not as a lost worker that a retry would cure.
                _log.error("the task %s raised %r", call.task, exc, exc_info=exc)
                raise
            _log.error("a worker died under %s: %r", call.task, exc)
            raise WorkerFailed(
                "The worker running the computation died; retry shortly.",
            ) from exc
        finally:
            gone.cancel()
        if isinstance(value, Refusal):
            raise ComputationRefused(value)
        return value

    def _abandon(self, ticket: Ticket) -> ClientGone:
        self.scheduler.cancel(ticket)
        return ClientGone("The client closed the connection; the computation was stopped.")

    def begin_shutdown(self) -> None:
        """Answer the computations in flight (503) and refuse new ones: the server stops."""
        self.scheduler.refuse_sync()

    def close(self) -> None:
        self.scheduler.close()


def _resolve(future: asyncio.Future[None]) -> None:
    if not future.done():
        future.set_result(None)


def _busy(detail: str, **extra: Any) -> ServiceBusy:
    return ServiceBusy(detail, retry_after_s=RETRY_AFTER_S, **extra)


async def _disconnected(request: Request) -> None:
    """Return once the client has disconnected (the body has been read already)."""
    while True:
        message = await request.receive()
        if message["type"] == "http.disconnect":
            return
