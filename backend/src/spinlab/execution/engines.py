"""Where calls run: a local pool of persistent worker processes, or a Dask cluster.

An engine starts a function on a worker and hands back a :class:`concurrent.futures.Future`;
:meth:`Engine.cancel` stops it even while it runs. The scheduler
(:mod:`spinlab.execution.scheduler`) decides what to start and when; an engine only starts.

* :class:`LocalEngine` (the embedded default) is a ``pebble.ProcessPool``: persistent processes
  started from a fork server that has the numerics imported, so a replacement is ready in
  milliseconds, each warming its kernels once. Unlike ``concurrent.futures.ProcessPoolExecutor``
  (whose pool breaks as a whole when one child dies) and loky (which can neither time out nor
  cancel a running task), pebble terminates and replaces only the worker of a task that runs
  past its timeout or is cancelled, and every other task goes on.
* :class:`DaskEngine` (``SPINLAB_DASK_ADDRESS``) submits to the cluster with a priority above
  job chunks. A Dask task runs in a worker thread that cannot be killed, so a cancelled or
  timed-out call also sets a ``distributed.Event`` named after its key, which the task's
  watchdog (:mod:`spinlab.execution.worker`) turns into the stop flag of the compiled loops.
"""

from __future__ import annotations

import concurrent.futures as cf
import importlib
import logging
import multiprocessing
import threading
import time
from collections.abc import Callable
from typing import Any, Protocol

_log = logging.getLogger("spinlab.execution")

#: Modules the fork server imports once, so that every worker starts with them loaded.
PRELOAD = [
    "spinlab.execution.worker",
    "spinlab.tasks.coaxial",
    "spinlab.tasks.orientation",
    "spinlab.tasks.fits",
    "spinlab.tasks.datasets",
    "spinlab.tasks.reports",
    "spinlab.services.jobs.kinds",
]


class Engine(Protocol):
    name: str

    def capacity(self) -> int:
        """How many calls can run at once."""
        ...

    def ready(self) -> bool:
        """Whether the workers have started (and warmed their kernels)."""
        ...

    def start(
        self,
        fn: Callable[..., Any],
        args: tuple[Any, ...],
        *,
        key: str,
        timeout_s: float | None,
        priority: int,
    ) -> cf.Future[Any]:
        """Run ``fn(*args)`` on a worker; a timeout stops it and fails the future."""
        ...

    def cancel(self, future: cf.Future[Any]) -> None:
        """Stop the call, running or not."""
        ...

    def close(self) -> None: ...


class LocalEngine:
    """``workers`` local processes (see the module docstring)."""

    name = "local"

    def __init__(
        self,
        workers: int,
        *,
        nice: int = 0,
        numba_threads: int = 0,
        warm: bool = True,
        start_method: str = "forkserver",
    ) -> None:
        from pebble import ProcessPool

        from spinlab.execution.worker import init_local_worker, worker_started

        self.workers = max(1, workers)
        context = multiprocessing.get_context(start_method)
        if start_method == "forkserver":
            context.set_forkserver_preload(PRELOAD)
        self._pool: Any = ProcessPool(
            max_workers=self.workers,
            context=context,
            initializer=init_local_worker,
            initargs=(nice, numba_threads),
        )
        # Start every worker now, so the first requests do not wait for the warm-up (or, with
        # ``warm`` False, on the first call).
        self._warm = [self._pool.schedule(worker_started) for _ in range(self.workers * warm)]

    def capacity(self) -> int:
        return self.workers

    def ready(self) -> bool:
        return all(f.done() for f in self._warm)

    def start(
        self,
        fn: Callable[..., Any],
        args: tuple[Any, ...],
        *,
        key: str,
        timeout_s: float | None,
        priority: int,
    ) -> cf.Future[Any]:
        future: cf.Future[Any] = self._pool.schedule(fn, args=args, timeout=timeout_s)
        return future

    def cancel(self, future: cf.Future[Any]) -> None:
        future.cancel()  # pebble terminates the worker of a running task and starts another

    def close(self) -> None:
        self._pool.stop()  # terminates the workers, whatever they run
        self._pool.join(timeout=5)


class DaskEngine:
    """Calls on the Dask cluster at ``address`` (see the module docstring)."""

    name = "dask"

    def __init__(self, address: str, *, connect_timeout_s: float = 10.0) -> None:
        self.address = address
        self.connect_timeout_s = connect_timeout_s
        self._client: Any = None
        self._capacity = (0.0, 1)
        self._keys: dict[int, tuple[str, Any]] = {}
        self._lock = threading.Lock()
        self._connecting = threading.Lock()
        self._results = cf.ThreadPoolExecutor(max_workers=4, thread_name_prefix="spinlab-dask")

    @property
    def client(self) -> Any:
        """The cluster's client, connected on first use (the scheduler may start after us)."""
        with self._connecting:
            if self._client is None:
                from distributed import Client

                self._client = Client(  # type: ignore[no-untyped-call]
                    self.address, timeout=self.connect_timeout_s, set_as_default=False
                )
            return self._client

    def ready(self) -> bool:
        return True  # the scheduler's reachability is the readiness check of Dask

    def capacity(self) -> int:
        checked, value = self._capacity
        if time.monotonic() - checked > 2.0:
            try:
                value = max(1, sum(int(n) for n in self.client.nthreads().values()))
            except Exception:  # the scheduler may be restarting: keep the last answer
                _log.debug("cannot read the cluster's threads", exc_info=True)
            self._capacity = (time.monotonic(), value)
        return value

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
        remote = self.client.submit(fn, *args, key=key, priority=priority, pure=False)
        with self._lock:
            self._keys[id(future)] = (key, remote)

        def transfer() -> None:
            try:
                value = remote.result()
            except BaseException as exc:  # the task's own error, or the cluster's
                if not future.done():
                    future.set_exception(exc)
            else:
                if not future.done():
                    future.set_result(value)

        remote.add_done_callback(lambda _f: self._results.submit(transfer))
        if timeout_s is not None:
            timer = threading.Timer(timeout_s, self._expire, args=(future,))
            timer.daemon = True
            timer.start()
            future.add_done_callback(lambda _f: timer.cancel())
        future.add_done_callback(lambda f: self._forget(f))
        return future

    def _forget(self, future: cf.Future[Any]) -> None:
        with self._lock:
            self._keys.pop(id(future), None)

    def _stop_remote(self, future: cf.Future[Any]) -> None:
        with self._lock:
            entry = self._keys.get(id(future))
        if entry is None:
            return
        key, remote = entry
        try:
            distributed: Any = importlib.import_module("distributed")
            distributed.Event(key, client=self.client).set()
            self.client.cancel([remote], force=True)
        except Exception:
            _log.warning("could not stop Dask task %s", key, exc_info=True)

    def _expire(self, future: cf.Future[Any]) -> None:
        self._stop_remote(future)
        if not future.done():
            future.set_exception(TimeoutError("the call ran past its timeout"))

    def cancel(self, future: cf.Future[Any]) -> None:
        self._stop_remote(future)
        if not future.done():
            future.set_exception(cf.CancelledError())

    def close(self) -> None:
        self._results.shutdown(wait=False, cancel_futures=True)
        if self._client is None:
            return
        try:
            self._client.close(timeout=3)
        except Exception:
            _log.debug("closing the Dask client failed", exc_info=True)
