"""The runner's contract: resume from stored chunks, recover stale jobs, survive lost workers and
database outages, fail with the chunk's reason. A thread backend stands in for the process pool
(the real pools are exercised in tests/faults/); the database is real, SQLite and PostgreSQL.
"""

from __future__ import annotations

import concurrent.futures as cf
import threading
import time
from collections.abc import Iterator, Sequence
from datetime import timedelta
from typing import Any

import pytest
from sqlalchemy.exc import OperationalError
from sqlalchemy.orm import Session, sessionmaker

from spinlab.jobs.backends import ChunkFailed, Handle, WorkerLost
from spinlab.jobs.plan import ChunkResult, ChunkTask
from spinlab.jobs.runner import Backoff, JobRunner, RunnerConfig
from spinlab.schemas.jobs import JobCreate
from spinlab.services.jobs import submissions as service
from spinlab.storage import jobs_repository as repo
from spinlab.storage.database import make_engine, make_session_factory, migrate, transaction
from spinlab.storage.models import Job, utcnow

MAP = {"n_a": 6, "n_c": 4, "cells_per_chunk": 8}  # 3 tiles + the candidates chunk
FAST = RunnerConfig(poll_s=0.02, heartbeat_s=0.2, stale_after_s=60, backoff_initial_s=0.05,
                    backoff_max_s=0.2)  # fmt: skip


class ThreadBackend:
    """Chunks on threads, with faults to order: lose a chunk's worker, or fail it."""

    name = "threads"

    def __init__(self, lose: Sequence[int] = (), fail: Sequence[int] = ()) -> None:
        self.pool = cf.ThreadPoolExecutor(2)
        self.submitted: list[int] = []
        self.lose = set(lose)
        self.fail = set(fail)
        self._lock = threading.Lock()

    def capacity(self) -> int:
        return 2

    def submit(self, key: str, task: ChunkTask) -> Handle:
        with self._lock:
            self.submitted.append(task.position)
        future = self.pool.submit(task.fn, *task.args)
        future.position = task.position  # type: ignore[attr-defined]
        return future

    def result(self, handle: Handle) -> ChunkResult:
        assert isinstance(handle, cf.Future)
        position = handle.position  # type: ignore[attr-defined]
        if position in self.lose:
            self.lose.discard(position)
            raise WorkerLost("worker process 4242 died")
        if position in self.fail:
            raise ChunkFailed("the integration stopped: step size too small")
        value: ChunkResult = handle.result()
        return value

    def cancel(self, handles: Sequence[Handle]) -> None:
        for h in handles:
            assert isinstance(h, cf.Future)
            h.cancel()

    def check(self) -> None:
        return None

    def close(self) -> None:
        self.pool.shutdown(wait=True)


@pytest.fixture
def factory(database_url: str) -> Iterator[sessionmaker[Session]]:
    engine = make_engine(database_url)
    migrate(engine)
    yield make_session_factory(engine)
    engine.dispose()


def submit(factory: sessionmaker[Session], params: dict[str, Any] | None = None) -> str:
    with transaction(factory) as session:
        body = JobCreate(kind="design-map", params=params or MAP)
        return service.submit_job(session, body).id


def job(factory: sessionmaker[Session], job_id: str) -> Job:
    with transaction(factory) as session:
        row = session.get(Job, job_id)
        assert row is not None
        session.expunge(row)
        return row


def run_until_finished(
    runner: JobRunner, factory: sessionmaker[Session], job_id: str, timeout_s: float = 60
) -> Job:
    runner.start()
    try:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            row = job(factory, job_id)
            if row.status in repo.FINISHED:
                return row
            time.sleep(0.05)
        raise TimeoutError(job_id)
    finally:
        runner.stop()


def test_job_resumes_from_its_stored_chunks(factory: sessionmaker[Session]) -> None:
    job_id = submit(factory)
    first = ThreadBackend()
    # A first runner stores chunks 0 and 1, then dies without a word (no heartbeat after).
    with transaction(factory) as session:
        assert repo.claim_job(session, job_id, "dead-runner", now=utcnow())
    params = job(factory, job_id).params
    from spinlab.services.coaxial.design_map_job import DesignMapParams, plan_design_map

    plan = plan_design_map(DesignMapParams.model_validate(params), None)  # type: ignore[arg-type]
    done = {t.position: t.fn(*t.args) for t in plan.ready({})[:2]}
    with transaction(factory) as session:
        repo.save_chunks(session, job_id, done, now=utcnow() - timedelta(minutes=5))
        session.query(Job).filter(Job.id == job_id).update(
            {"heartbeat_at": utcnow() - timedelta(minutes=5)}
        )
    runner = JobRunner(factory, lambda: first, FAST)
    row = run_until_finished(runner, factory, job_id)
    assert row.status == repo.SUCCEEDED, row.error
    assert row.attempts == 2 and row.run_done_start == 2
    # Only the chunks that were not stored, then the assembly of the result (position -1),
    # which runs on the backend too.
    assert sorted(first.submitted) == [-1, 2, 3]
    assert row.result is not None and len(row.result["grid"]["metric_full"]) == 6


def test_stale_job_fails_with_a_reason_after_its_last_attempt_and_can_be_resubmitted(
    factory: sessionmaker[Session],
) -> None:
    job_id = submit(factory)
    now = utcnow()
    with transaction(factory) as session:
        for attempt in range(3):
            assert repo.claim_job(session, job_id, f"runner-{attempt}", now=now)
            reclaimed = repo.reclaim_stale(
                session, stale_before=now + timedelta(seconds=1), max_attempts=3, now=now
            )
            if attempt < 2:
                assert reclaimed.requeued == [job_id]
        assert reclaimed.failed == [job_id]
    row = job(factory, job_id)
    assert row.status == repo.FAILED and row.attempts == 3
    assert row.error is not None and "stopped 3 times" in row.error and "Resubmit" in row.error
    with transaction(factory) as session:
        again = service.resubmit_job(session, job_id)
    assert job(factory, again.id).status == repo.QUEUED


def test_only_one_runner_claims_a_job(factory: sessionmaker[Session]) -> None:
    job_id = submit(factory)
    with transaction(factory) as session:
        assert repo.claim_job(session, job_id, "runner-a", now=utcnow())
    with transaction(factory) as session:
        assert not repo.claim_job(session, job_id, "runner-b", now=utcnow())
    assert job(factory, job_id).runner_id == "runner-a"


def test_chunk_lost_with_its_worker_is_submitted_again(factory: sessionmaker[Session]) -> None:
    job_id = submit(factory)
    backend = ThreadBackend(lose=[1])
    row = run_until_finished(JobRunner(factory, lambda: backend, FAST), factory, job_id)
    assert row.status == repo.SUCCEEDED, row.error
    assert sorted(backend.submitted) == [-1, 0, 1, 1, 2, 3]


def test_the_result_is_assembled_on_the_backend_and_again_if_its_worker_dies(
    factory: sessionmaker[Session],
) -> None:
    job_id = submit(factory)
    backend = ThreadBackend(lose=[-1])  # the assembly (position -1) loses its worker once
    row = run_until_finished(JobRunner(factory, lambda: backend, FAST), factory, job_id)
    assert row.status == repo.SUCCEEDED, row.error
    assert sorted(backend.submitted) == [-1, -1, 0, 1, 2, 3]
    assert row.result is not None and len(row.result["grid"]["metric_full"]) == 6


def test_chunk_failure_fails_the_job_with_its_reason(factory: sessionmaker[Session]) -> None:
    job_id = submit(factory)
    backend = ThreadBackend(fail=[2])
    row = run_until_finished(JobRunner(factory, lambda: backend, FAST), factory, job_id)
    assert row.status == repo.FAILED
    assert row.error == "Chunk 2 failed: the integration stopped: step size too small"
    assert row.finished_at is not None


class FlakyDatabase:
    """A session factory whose sessions fail while ``down`` is set, like a restarting server."""

    def __init__(self, factory: sessionmaker[Session]) -> None:
        self.factory = factory
        self.down = False
        self.refused = 0

    def __call__(self) -> Session:
        if self.down:
            self.refused += 1
            raise OperationalError("SELECT 1", {}, Exception("server closed the connection"))
        return self.factory()


def test_result_survives_a_database_outage_during_the_job(
    factory: sessionmaker[Session],
) -> None:
    job_id = submit(factory, {"n_a": 12, "n_c": 4, "cells_per_chunk": 8})
    flaky = FlakyDatabase(factory)
    backend = ThreadBackend()
    runner = JobRunner(flaky, lambda: backend, FAST)  # type: ignore[arg-type]
    runner.start()
    try:
        deadline = time.monotonic() + 60
        while job(factory, job_id).progress_done < 1:
            assert time.monotonic() < deadline
            time.sleep(0.01)
        flaky.down = True
        time.sleep(1.0)  # chunks finish while the database is away
        flaky.down = False
        while job(factory, job_id).status not in repo.FINISHED:
            assert time.monotonic() < deadline
            time.sleep(0.05)
    finally:
        runner.stop()
    row = job(factory, job_id)
    assert row.status == repo.SUCCEEDED, row.error
    assert flaky.refused >= 2  # the runner kept trying, with backoff
    chunks = [p for p in backend.submitted if p >= 0]  # and the assembly, position -1, once
    assert sorted(set(chunks)) == list(range(row.progress_total))
    assert len(chunks) == row.progress_total  # nothing had to be recomputed
    assert backend.submitted.count(-1) == 1


def test_clean_shutdown_hands_running_jobs_back_to_the_queue(
    factory: sessionmaker[Session],
) -> None:
    job_id = submit(factory, {"n_a": 64, "n_c": 16, "cells_per_chunk": 8})
    runner = JobRunner(factory, ThreadBackend, FAST)
    runner.start()
    deadline = time.monotonic() + 60
    while job(factory, job_id).progress_done < 1:
        assert time.monotonic() < deadline
        time.sleep(0.01)
    runner.stop()
    row = job(factory, job_id)
    assert row.status == repo.QUEUED and row.runner_id is None
    assert 1 <= row.progress_done < row.progress_total


def test_backoff_doubles_up_to_its_ceiling_and_resets() -> None:
    b = Backoff(0.5, 4.0)
    assert [b.next_delay() for _ in range(5)] == [0.5, 1.0, 2.0, 4.0, 4.0]
    b.reset()
    assert b.next_delay() == 0.5
