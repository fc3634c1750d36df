"""The job runner: a thread of the API process that drives queued jobs to completion.

The database is the only shared state, so the runner can die at any moment without losing
more than the chunks it had in flight:

* **Claim.** A queued job is claimed by one conditional ``UPDATE`` (two API replicas never run
  the same job); its attempt count goes up by one.
* **Chunks.** The job's plan is rebuilt from its stored parameters; chunks already stored are
  skipped, the others are submitted to the backend (Dask or the local pool), a bounded number
  at a time so that two jobs share the workers. Each finished chunk is stored at once.
* **Heartbeat and recovery.** Every few seconds the runner stamps its jobs. A running job whose
  stamp is older than ``stale_after_s`` belongs to a runner that died: any runner (this one at
  start-up included) puts it back in the queue, to resume from its stored chunks, or, after
  ``max_attempts`` attempts, fails it with the reason. No job stays ``running`` forever.
* **Database outages.** Every database step is retried with exponential backoff; while the
  database is away, finished chunks wait in their futures or in memory, and they are stored
  when it is back, so the result is not lost.
* **Workers lost.** A chunk whose worker died is submitted again, up to ``chunk_retries`` times;
  a chunk whose own code raised fails the job with that message.
* **Cancellation.** ``DELETE /jobs/{id}`` sets a flag that the runner reads within a second; it
  cancels the job's chunks (their workers stop them while they run) and marks the job
  cancelled.
* **Assembly.** Once every chunk is stored, a worker puts the result together from them
  (:func:`~spinlab.jobs.plan.assemble_job`) and sends it back as JSON, stored as it is: the
  API process computes nothing of a job.
"""

from __future__ import annotations

import logging
import os
import socket
import threading
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import UTC, datetime, timedelta
from typing import Any

from sqlalchemy.exc import SQLAlchemyError
from sqlalchemy.orm import Session, sessionmaker

from spinlab.errors import SpinlabError
from spinlab.jobs.backends import ChunkBackend, ChunkFailed, Handle, WorkerLost, wait_any
from spinlab.jobs.plan import ChunkResult, ChunkTask, JobKind, JobPlan, assemble_job
from spinlab.jobs.registry import JOB_KINDS, JobKinds
from spinlab.storage import jobs_repository as repo
from spinlab.storage.database import EncodedJSON, transaction
from spinlab.storage.models import Job, utcnow

_log = logging.getLogger("spinlab.jobs")


@dataclass(frozen=True)
class RunnerConfig:
    max_jobs: int = 2
    poll_s: float = 0.25
    heartbeat_s: float = 5.0
    stale_after_s: float = 30.0
    max_attempts: int = 3
    chunk_retries: int = 3
    backoff_initial_s: float = 0.5
    backoff_max_s: float = 30.0


@dataclass
class ActiveJob:
    """A job this runner holds: its plan, stored and unsaved chunks, chunks in flight."""

    id: str
    kind: JobKind
    plan: JobPlan
    attempt: int
    completed: dict[int, ChunkResult]
    params: dict[str, Any] = field(default_factory=dict)
    assembly: Handle | None = None  # the worker assembling the result, once every chunk is in
    unsaved: dict[int, ChunkResult] = field(default_factory=dict)
    in_flight: dict[int, Handle] = field(default_factory=dict)
    retries: dict[int, int] = field(default_factory=dict)
    failure: str | None = None
    cancelled: bool = False
    abandoned: bool = False  # another runner holds the job now
    submissions: int = 0


class Backoff:
    """Exponential backoff: 0.5 s, 1 s, 2 s, ... up to a ceiling, reset on success."""

    def __init__(self, initial_s: float, max_s: float) -> None:
        self.initial_s = initial_s
        self.max_s = max_s
        self.failures = 0

    def next_delay(self) -> float:
        delay = min(self.max_s, self.initial_s * 2.0**self.failures)
        self.failures += 1
        return delay

    def reset(self) -> None:
        self.failures = 0


JobFinished = Callable[[str, str, float | None], None]


class JobRunner:
    """Runs jobs in a background thread; ``start()`` at application start, ``stop()`` at exit.

    ``kinds`` is the registry of the kinds it may run (:mod:`spinlab.jobs.registry`); it knows
    nothing else of them.
    """

    def __init__(
        self,
        session_factory: sessionmaker[Session],
        backend_factory: Callable[[], ChunkBackend],
        config: RunnerConfig | None = None,
        *,
        kinds: JobKinds = JOB_KINDS,
        on_finished: JobFinished | None = None,
    ) -> None:
        self.session_factory = session_factory
        self.kinds = kinds
        self.backend_factory = backend_factory
        self.config = config or RunnerConfig()
        self.on_finished = on_finished
        self.runner_id = f"{socket.gethostname()}-{os.getpid()}-{uuid.uuid4().hex[:8]}"
        self.backend: ChunkBackend | None = None
        self.backend_error: str | None = None
        self.active: dict[str, ActiveJob] = {}
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._db_backoff = Backoff(self.config.backoff_initial_s, self.config.backoff_max_s)
        self._last_maintenance = 0.0

    # -- life cycle ----------------------------------------------------------------------
    def start(self) -> None:
        self._thread = threading.Thread(target=self._loop, name="spinlab-job-runner", daemon=True)
        self._thread.start()
        _log.info("job runner started", extra={"runner_id": self.runner_id})

    def stop(self, timeout_s: float = 10.0) -> None:
        """Stop the thread; jobs still running are handed back to the queue to resume."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout_s)
        try:
            self._release_all()
        except SQLAlchemyError:
            _log.warning("could not hand jobs back at shutdown; they will be reclaimed as stale")
        if self.backend is not None:
            try:
                self.backend.close()
            except Exception:
                _log.warning("closing the job backend failed", exc_info=True)
        _log.info("job runner stopped", extra={"runner_id": self.runner_id})

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def _loop(self) -> None:
        backend_backoff = Backoff(1.0, self.config.backoff_max_s)
        while not self._stop.is_set():
            if self.backend is None:
                try:
                    self.backend = self.backend_factory()
                    self.backend_error = None
                    backend_backoff.reset()
                except Exception as exc:
                    self.backend_error = f"{type(exc).__name__}: {exc}"
                    delay = backend_backoff.next_delay()
                    _log.warning("job backend unavailable, retrying in %.1f s: %s", delay, exc)
                    self._stop.wait(delay)
                    continue
            try:
                self._tick(self.backend)
                self._db_backoff.reset()
            except SQLAlchemyError as exc:
                delay = self._db_backoff.next_delay()
                _log.warning(
                    "database unavailable to the job runner, retrying in %.1f s: %s",
                    delay,
                    type(exc).__name__,
                )
                self._stop.wait(delay)
            except Exception:
                _log.exception("job runner step failed")
                self._check_backend()
                self._stop.wait(1.0)

    def _check_backend(self) -> None:
        """After an unexpected error: if the engine is gone, reconnect and resubmit."""
        backend = self.backend
        if backend is None:
            return
        try:
            backend.check()
        except Exception as exc:
            _log.warning("job backend lost, reconnecting: %s", exc)
            self.backend_error = f"{type(exc).__name__}: {exc}"
            self.backend = None
            for job in self.active.values():
                job.in_flight.clear()  # not stored, so they are submitted again
            try:
                backend.close()
            except Exception:
                _log.debug("closing the lost backend failed", exc_info=True)

    # -- one step --------------------------------------------------------------------------
    def _tick(self, backend: ChunkBackend) -> None:
        now_m = time.monotonic()
        if now_m - self._last_maintenance >= min(self.config.heartbeat_s, 1.0):
            self._maintain(now_m)
        self._flush()
        self._claim(backend)
        for job in list(self.active.values()):
            try:
                self._submit(backend, job)
            except Exception as exc:
                backend.check()  # an engine that is gone is reconnected by the loop
                _log.exception("submitting chunks of job %s failed", job.id)
                job.failure = f"Chunks could not be submitted: {exc}"
        handles = [h for job in self.active.values() for h in job.in_flight.values()]
        handles += [job.assembly for job in self.active.values() if job.assembly is not None]
        if not handles:
            self._stop.wait(self.config.poll_s)
        else:
            self._collect(backend, wait_any(handles, self.config.poll_s))
        self._flush()
        self._settle(backend)

    def _maintain(self, now_m: float) -> None:
        """Heartbeat, cancellation flags and recovery of other runners' stale jobs."""
        now = utcnow()
        with transaction(self.session_factory) as session:
            ids = list(self.active)
            if now_m - self._last_maintenance >= self.config.heartbeat_s or not ids:
                repo.heartbeat(session, self.runner_id, ids, now=now)
                reclaimed = repo.reclaim_stale(
                    session,
                    stale_before=now - timedelta(seconds=self.config.stale_after_s),
                    max_attempts=self.config.max_attempts,
                    now=now,
                    exclude_runner=self.runner_id,
                )
                for job_id in reclaimed.requeued:
                    _log.warning("stale job queued again to resume", extra={"job_id": job_id})
                for job_id in reclaimed.failed:
                    _log.error("stale job failed after its last attempt", extra={"job_id": job_id})
                    self._finished(job_id, repo.FAILED, None)
                for job_id in reclaimed.cancelled:
                    self._finished(job_id, repo.CANCELLED, None)
            for job_id, flag in repo.cancel_flags(session, ids).items():
                if flag:
                    self.active[job_id].cancelled = True
        self._last_maintenance = now_m

    def _claim(self, backend: ChunkBackend) -> None:
        free = self.config.max_jobs - len(self.active)
        if free <= 0 or self._stop.is_set():
            return
        with transaction(self.session_factory) as session:
            candidates = repo.queued_job_ids(session, limit=free)
        for job_id in candidates:
            with transaction(self.session_factory) as session:
                if not repo.claim_job(session, job_id, self.runner_id, now=utcnow()):
                    continue
            self._start(job_id)

    def _start(self, job_id: str) -> None:
        with transaction(self.session_factory) as session:
            job = session.get(Job, job_id)
            assert job is not None
            kind = self.kinds.get(job.kind)
            attempt = job.attempts
            try:
                if kind is None:
                    raise SpinlabError(f"Unknown job kind {job.kind!r}.")
                params = kind.params_model.model_validate(job.params)
                plan = kind.plan(params, session)
            except SpinlabError as exc:
                self._fail_now(session, job_id, f"The job cannot start: {exc.detail}")
                return
            except Exception as exc:
                _log.exception("planning job %s failed", job_id)
                self._fail_now(session, job_id, f"The job cannot start: {exc}")
                return
            completed = repo.load_chunks(session, job_id)
            if job.progress_total != plan.total:
                repo.set_progress_total(session, job_id, plan.total)
        self.active[job_id] = ActiveJob(
            job_id, kind, plan, attempt, completed, params=params.model_dump(mode="json")
        )
        _log.info(
            "job started",
            extra={"job_id": job_id, "kind": kind.name, "attempt": attempt,
                   "chunks_stored": len(completed), "chunks_total": plan.total},
        )  # fmt: skip

    def _fail_now(self, session: Session, job_id: str, reason: str) -> None:
        repo.finish_job(
            session, job_id, repo.FAILED, now=utcnow(), error=reason, runner_id=self.runner_id
        )
        _log.error("job failed", extra={"job_id": job_id, "reason": reason})
        self._finished(job_id, repo.FAILED, None)

    def _submit(self, backend: ChunkBackend, job: ActiveJob) -> None:
        if job.failure or job.cancelled:
            return
        window = max(2, 2 * backend.capacity())
        if len(job.in_flight) >= window:
            return
        known = {**job.completed, **job.unsaved}
        for task in job.plan.ready(known):
            if task.position in job.in_flight:
                continue
            if len(job.in_flight) >= window:
                break
            job.submissions += 1
            key = f"spinlab-{job.id}-a{job.attempt}-c{task.position}-s{job.submissions}"
            job.in_flight[task.position] = backend.submit(key, task)

    def _collect(self, backend: ChunkBackend, done: list[Handle]) -> None:
        done_ids = {id(h) for h in done}
        for job in self.active.values():
            for position, handle in list(job.in_flight.items()):
                if id(handle) not in done_ids:
                    continue
                del job.in_flight[position]
                try:
                    job.unsaved[position] = backend.result(handle)
                except WorkerLost as exc:
                    n = job.retries.get(position, 0) + 1
                    job.retries[position] = n
                    _log.warning(
                        "chunk lost with its worker, submitting it again",
                        extra={"job_id": job.id, "chunk": position, "retry": n,
                               "reason": str(exc)},
                    )  # fmt: skip
                    if n > self.config.chunk_retries:
                        job.failure = f"Chunk {position} was lost {n} times with its worker: {exc}"
                except ChunkFailed as exc:
                    job.failure = f"Chunk {position} failed: {exc}"

    def _flush(self) -> None:
        """Store finished chunks (and their side products) and the progress."""
        for job in self.active.values():
            if not job.unsaved:
                continue
            kept: dict[int, ChunkResult] = {}
            try:
                with transaction(self.session_factory) as session:
                    if not repo.owns_job(session, job.id, self.runner_id):
                        job.abandoned = True
                        continue
                    for position, raw in job.unsaved.items():
                        kept[position] = (
                            job.kind.on_chunk(session, job.id, position, raw)
                            if job.kind.on_chunk
                            else raw
                        )
                    repo.save_chunks(session, job.id, kept, now=utcnow())
            except SQLAlchemyError:
                raise  # the database is away: keep the chunks, the loop backs off
            except Exception as exc:
                _log.exception("storing chunks of job %s failed", job.id)
                job.failure = f"The results of chunks could not be stored: {exc}"
                job.unsaved.clear()
                continue
            job.completed.update(kept)
            job.unsaved.clear()

    def _settle(self, backend: ChunkBackend) -> None:
        """Finish the jobs that are complete, failed or cancelled."""
        for job in list(self.active.values()):
            if job.abandoned:
                backend.cancel(list(job.in_flight.values()))
                del self.active[job.id]
                _log.warning("job was taken over by another runner", extra={"job_id": job.id})
            elif job.cancelled or job.failure:
                running = list(job.in_flight.values())
                backend.cancel(running + ([job.assembly] if job.assembly is not None else []))
                status = repo.CANCELLED if job.cancelled else repo.FAILED
                self._finish(job, status, error=None if job.cancelled else job.failure)
            elif len(job.completed) >= job.plan.total and not job.unsaved:
                self._assemble(backend, job)

    def _assemble(self, backend: ChunkBackend, job: ActiveJob) -> None:
        """The job's result: assembled by a worker (submitted, then collected), or here."""
        result: dict[str, Any] | EncodedJSON
        try:
            if not job.kind.assemble_in_worker:
                result = job.plan.combine(job.completed)
            elif job.assembly is None:
                kind = job.kind
                args = (kind.params_model, kind.plan, job.params, job.completed)
                task = ChunkTask(-1, assemble_job, args)
                job.assembly = backend.submit(f"spinlab-{job.id}-a{job.attempt}-assemble", task)
                return
            elif not job.assembly.done():
                return
            else:
                handle, job.assembly = job.assembly, None
                result = EncodedJSON(backend.result(handle)["json"])
        except WorkerLost as exc:
            _log.warning("the assembly of job %s was lost, submitting it again: %s", job.id, exc)
            return
        except Exception as exc:
            _log.exception("assembling job %s failed", job.id)
            self._finish(job, repo.FAILED, error=f"The result could not be assembled: {exc}")
            return
        self._finish(job, repo.SUCCEEDED, result=result)

    def _finish(
        self,
        job: ActiveJob,
        status: str,
        *,
        result: dict[str, Any] | EncodedJSON | None = None,
        error: str | None = None,
    ) -> None:
        with transaction(self.session_factory) as session:
            owned = repo.finish_job(
                session, job.id, status, now=utcnow(), result=result, error=error,
                runner_id=self.runner_id,
            )  # fmt: skip
            row = repo.get_job(session, job.id, with_result=False) if owned else None
            duration = None
            if row is not None and row.started_at is not None and row.finished_at is not None:
                duration = (_aware(row.finished_at) - _aware(row.started_at)).total_seconds()
        del self.active[job.id]
        if owned:
            _log.info("job finished", extra={"job_id": job.id, "status": status, "error": error})
            self._finished(job.id, status, duration)
        else:
            _log.warning("job was taken over by another runner", extra={"job_id": job.id})

    def _finished(self, job_id: str, status: str, duration_s: float | None) -> None:
        if self.on_finished is not None:
            self.on_finished(job_id, status, duration_s)

    def _release_all(self) -> None:
        """At shutdown: store what is finished and queue the held jobs again."""
        if not self.active:
            return
        self._flush()
        with transaction(self.session_factory) as session:
            repo.release_jobs(session, self.runner_id, list(self.active))
        if self.backend is not None:
            for job in self.active.values():
                self.backend.cancel(list(job.in_flight.values()))
        self.active.clear()


def _aware(dt: datetime) -> datetime:
    """SQLite returns naive datetimes; everything stored is UTC."""
    return dt if dt.tzinfo is not None else dt.replace(tzinfo=UTC)
