"""Where chunks run: a Dask distributed cluster, or a local process pool.

Both backends offer the same small interface to the runner: submit a chunk, ask which handles
are done, take a result, cancel. A result is either the chunk's value, :class:`ChunkFailed`
(the chunk's own code raised: the job fails with that message) or :class:`WorkerLost` (the
process running it died: the runner submits the chunk again).

* :class:`DaskBackend` (``SPINLAB_DASK_ADDRESS`` set) connects a client to the scheduler. Dask
  already moves the tasks of a worker that dies to the others; a task that kills workers
  repeatedly ends in ``KilledWorker``, which is reported as a lost worker.
* :class:`LocalPoolBackend` (the embedded default of ``make run``) is a
  ``ProcessPoolExecutor`` started with ``spawn``: no extra service, and a crashed child only
  breaks the pool, which is rebuilt for the chunks that were in it.
"""

from __future__ import annotations

import concurrent.futures as cf
import logging
import multiprocessing
import os
import time
from collections.abc import Sequence
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Protocol

from spinlab.jobs.plan import ChunkResult, ChunkTask

_log = logging.getLogger("spinlab.jobs")


class ChunkFailed(Exception):
    """The chunk's code raised; ``str(self)`` is the reason shown to the analyst."""


class WorkerLost(Exception):
    """The process running the chunk died (killed, out of memory) or the cluster dropped it."""


class Handle(Protocol):
    def done(self) -> bool: ...


class ChunkBackend(Protocol):
    """What the runner needs of an execution engine."""

    name: str

    def capacity(self) -> int:
        """How many chunks can run at once (worker threads in total)."""
        ...

    def submit(self, key: str, task: ChunkTask) -> Handle: ...

    def result(self, handle: Handle) -> ChunkResult:
        """The value of a done handle; raises ChunkFailed or WorkerLost."""
        ...

    def cancel(self, handles: Sequence[Handle]) -> None: ...

    def check(self) -> None:
        """Raise if the engine cannot be reached (used by readiness probes)."""
        ...

    def close(self) -> None: ...


def _describe(exc: BaseException) -> str:
    """The reason shown for a failed chunk: the message of the numerics' ValueError or
    RuntimeError as it is, anything else with its type (it is a bug, not a bad input)."""
    text = str(getattr(exc, "detail", "") or exc)
    if isinstance(exc, ValueError | RuntimeError) and text:
        return text
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _run_chunk(task: ChunkTask) -> ChunkResult:
    return task.fn(*task.args)


def _init_local_worker() -> None:
    # One chunk per process at a time: the numba kernels stay on one thread each, so N
    # processes use N cores instead of fighting over them.
    import numba

    numba.set_num_threads(1)


class LocalPoolBackend:
    """Chunks in a pool of ``workers`` local processes."""

    name = "local"

    def __init__(self, workers: int) -> None:
        self.workers = max(1, workers)
        self._pool: cf.ProcessPoolExecutor | None = None

    def _executor(self) -> cf.ProcessPoolExecutor:
        if self._pool is None:
            self._pool = cf.ProcessPoolExecutor(
                max_workers=self.workers,
                mp_context=multiprocessing.get_context("spawn"),
                initializer=_init_local_worker,
            )
        return self._pool

    def capacity(self) -> int:
        return self.workers

    def submit(self, key: str, task: ChunkTask) -> Handle:
        try:
            return self._executor().submit(_run_chunk, task)
        except BrokenProcessPool:
            self._discard()
            return self._executor().submit(_run_chunk, task)

    def result(self, handle: Handle) -> ChunkResult:
        assert isinstance(handle, cf.Future)
        try:
            value: ChunkResult = handle.result(timeout=0)
        except BrokenProcessPool as exc:
            self._discard()
            raise WorkerLost(f"a local worker process died: {exc}") from exc
        except cf.CancelledError as exc:
            raise WorkerLost("the chunk was cancelled") from exc
        except Exception as exc:
            raise ChunkFailed(_describe(exc)) from exc
        return value

    def _discard(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None

    def cancel(self, handles: Sequence[Handle]) -> None:
        for h in handles:
            assert isinstance(h, cf.Future)
            h.cancel()

    def check(self) -> None:
        return None

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None


class DaskBackend:
    """Chunks on a Dask distributed cluster at ``address``."""

    name = "dask"

    def __init__(self, address: str, *, connect_timeout_s: float = 10.0) -> None:
        from distributed import Client

        self.address = address
        self.client: Any = Client(  # type: ignore[no-untyped-call]
            address, timeout=connect_timeout_s, set_as_default=False
        )

    def capacity(self) -> int:
        try:
            threads = self.client.nthreads()
        except Exception:  # the scheduler may be restarting: assume one slot
            return 1
        return max(1, sum(int(n) for n in threads.values()))

    def submit(self, key: str, task: ChunkTask) -> Handle:
        future: Handle = self.client.submit(_run_chunk, task, key=key, pure=False)
        return future

    def result(self, handle: Handle) -> ChunkResult:
        from distributed import KilledWorker

        future: Any = handle
        status = future.status
        if status == "cancelled" or status == "lost":
            raise WorkerLost(f"the cluster dropped the chunk ({status})")
        try:
            value: ChunkResult = future.result(timeout=30)
        except KilledWorker as exc:
            raise WorkerLost(f"workers died running the chunk: {exc}") from exc
        except (cf.CancelledError, TimeoutError, OSError) as exc:
            raise WorkerLost(f"the chunk was lost by the cluster: {exc!r}") from exc
        except Exception as exc:
            raise ChunkFailed(_describe(exc)) from exc
        return value

    def cancel(self, handles: Sequence[Handle]) -> None:
        if handles:
            try:
                self.client.cancel(list(handles), force=True)
            except Exception:
                _log.warning("could not cancel %d Dask futures", len(handles), exc_info=True)

    def check(self) -> None:
        self.client.scheduler_info()
        if self.client.status != "running":
            raise ConnectionError(f"Dask client is {self.client.status}")

    def close(self) -> None:
        self.client.close(timeout=5)


def make_backend(dask_address: str | None, local_workers: int) -> ChunkBackend:
    """The Dask backend when an address is configured, else the local pool."""
    if dask_address:
        return DaskBackend(dask_address)
    return LocalPoolBackend(local_workers)


def default_local_workers() -> int:
    return max(1, (os.cpu_count() or 1))


def wait_any(handles: Sequence[Handle], timeout_s: float) -> list[Handle]:
    """The handles done within ``timeout_s`` (polling: both kinds of future answer .done())."""
    deadline = time.monotonic() + timeout_s
    while True:
        done = [h for h in handles if h.done()]
        if done or time.monotonic() >= deadline:
            return done
        time.sleep(0.02)
