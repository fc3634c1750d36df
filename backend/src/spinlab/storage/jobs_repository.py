"""Repository functions of the job runner: jobs, their stored chunks, claims and heartbeats.

Every function takes a session and never commits: the caller owns the transaction. State
changes that several runners could race for (claiming a queued job, reclaiming a stale one,
cancelling) are single conditional ``UPDATE`` statements whose row count tells who won, so
they are safe on SQLite and PostgreSQL alike without table locks.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime
from typing import Any

from sqlalchemy import ForeignKey, Integer, and_, delete, func, or_, select, update
from sqlalchemy.orm import Mapped, Session, defer, mapped_column

from spinlab.storage.database import EncodedJSON
from spinlab.storage.events import add_event
from spinlab.storage.models import Base, Job, utcnow

QUEUED = "queued"
RUNNING = "running"
SUCCEEDED = "succeeded"
FAILED = "failed"
CANCELLED = "cancelled"
STATUSES = (QUEUED, RUNNING, SUCCEEDED, FAILED, CANCELLED)
FINISHED = (SUCCEEDED, FAILED, CANCELLED)


class JobChunk(Base):
    """The stored result of one finished chunk of a job: what a resumed job does not redo."""

    __tablename__ = "job_chunks"

    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id", ondelete="CASCADE"), primary_key=True)
    position: Mapped[int] = mapped_column(Integer, primary_key=True)
    result: Mapped[dict[str, Any]] = mapped_column()
    finished_at: Mapped[datetime] = mapped_column(default=utcnow)


def add_job(
    session: Session,
    *,
    kind: str,
    params: dict[str, Any],
    progress_total: int,
    created_by: str | None = None,
    created_by_token_id: str | None = None,
    name: str | None = None,
) -> Job:
    job = Job(
        kind=kind,
        name=name,
        params=params,
        status=QUEUED,
        progress_done=0,
        progress_total=progress_total,
        cancel_requested=False,
        attempts=0,
        run_done_start=0,
        created_at=utcnow(),
        created_by=created_by,
        created_by_token_id=created_by_token_id,
    )
    session.add(job)
    session.flush()
    return job


def get_job(session: Session, job_id: str, *, with_result: bool = True) -> Job | None:
    """One job; without ``with_result`` its result (up to tens of MB) is not read."""
    query = select(Job).where(Job.id == job_id)
    if not with_result:
        query = query.options(defer(Job.result))
    return session.scalars(query).one_or_none()


def list_jobs(
    session: Session,
    *,
    status: str | None = None,
    kind: str | None = None,
    limit: int = 100,
    offset: int = 0,
) -> list[Job]:
    """Jobs, newest first, without their results (which are not read)."""
    query = select(Job).options(defer(Job.result)).order_by(Job.created_at.desc(), Job.id)
    if status is not None:
        query = query.where(Job.status == status)
    if kind is not None:
        query = query.where(Job.kind == kind)
    return list(session.scalars(query.limit(limit).offset(offset)))


def count_jobs(session: Session, *, status: str | None = None, kind: str | None = None) -> int:
    query = select(func.count()).select_from(Job)
    if status is not None:
        query = query.where(Job.status == status)
    if kind is not None:
        query = query.where(Job.kind == kind)
    return int(session.scalar(query) or 0)


def count_active(session: Session, *, token: tuple[str, str] | None = None) -> int:
    """Jobs queued or running, all of them or those of ``token`` (its id and name).

    A token's jobs are those recording its id, and those without a token id that record its
    name: jobs from before the id was recorded whose name no single token had (migration 0007).
    """
    query = select(func.count()).select_from(Job).where(Job.status.in_((QUEUED, RUNNING)))
    if token is not None:
        token_id, name = token
        query = query.where(
            or_(
                Job.created_by_token_id == token_id,
                and_(Job.created_by_token_id.is_(None), Job.created_by == name),
            )
        )
    return int(session.scalar(query) or 0)


def count_by_status(session: Session) -> dict[str, int]:
    """Number of jobs in every state (zero for a state without jobs)."""
    counts = dict.fromkeys(STATUSES, 0)
    for status, n in session.execute(select(Job.status, func.count()).group_by(Job.status)):
        counts[str(status)] = int(n)
    return counts


def cancel_job(session: Session, job_id: str, *, now: datetime | None = None) -> None:
    """Cancel a queued job at once; flag a running one for its runner to stop."""
    now = now or utcnow()
    session.execute(
        update(Job)
        .where(Job.id == job_id, Job.status == QUEUED)
        .values(status=CANCELLED, cancel_requested=True, finished_at=now)
    )
    session.execute(
        update(Job).where(Job.id == job_id, Job.status == RUNNING).values(cancel_requested=True)
    )
    session.expire_all()


def queued_job_ids(session: Session, *, limit: int) -> list[str]:
    """Oldest queued jobs first."""
    query = select(Job.id).where(Job.status == QUEUED).order_by(Job.created_at, Job.id).limit(limit)
    return list(session.scalars(query))


def claim_job(session: Session, job_id: str, runner_id: str, *, now: datetime) -> bool:
    """Move a queued job to running for ``runner_id``; False if another runner won it."""
    result = session.execute(
        update(Job)
        .where(Job.id == job_id, Job.status == QUEUED)
        .values(
            status=RUNNING,
            runner_id=runner_id,
            attempts=Job.attempts + 1,
            heartbeat_at=now,
            started_at=func.coalesce(Job.started_at, now),
            run_started_at=now,
            run_done_start=Job.progress_done,
        )
        .execution_options(synchronize_session=False)
    )
    return bool(getattr(result, "rowcount", 0) == 1)


def set_progress_total(session: Session, job_id: str, total: int) -> None:
    session.execute(update(Job).where(Job.id == job_id).values(progress_total=total))


def release_jobs(session: Session, runner_id: str, job_ids: Sequence[str]) -> None:
    """Queue again the jobs a runner holds (a clean shutdown: they resume elsewhere)."""
    if job_ids:
        session.execute(
            update(Job)
            .where(Job.id.in_(list(job_ids)), Job.runner_id == runner_id, Job.status == RUNNING)
            .values(status=QUEUED, runner_id=None)
            .execution_options(synchronize_session=False)
        )


def heartbeat(session: Session, runner_id: str, job_ids: Sequence[str], *, now: datetime) -> None:
    if job_ids:
        session.execute(
            update(Job)
            .where(Job.id.in_(list(job_ids)), Job.runner_id == runner_id, Job.status == RUNNING)
            .values(heartbeat_at=now)
            .execution_options(synchronize_session=False)
        )


def cancel_flags(session: Session, job_ids: Sequence[str]) -> dict[str, bool]:
    """``cancel_requested`` of each job (a job that vanished counts as cancelled)."""
    if not job_ids:
        return {}
    rows = session.execute(select(Job.id, Job.cancel_requested).where(Job.id.in_(list(job_ids))))
    flags = {str(i): bool(c) for i, c in rows}
    return {j: flags.get(j, True) for j in job_ids}


def owns_job(session: Session, job_id: str, runner_id: str) -> bool:
    """Whether ``runner_id`` still holds the job (it may have been reclaimed meanwhile)."""
    owner = session.execute(select(Job.runner_id, Job.status).where(Job.id == job_id)).one_or_none()
    return owner is not None and owner[0] == runner_id and owner[1] == RUNNING


def save_chunks(
    session: Session, job_id: str, results: dict[int, dict[str, Any]], *, now: datetime
) -> None:
    """Store finished chunks (idempotent: a chunk stored before is kept) and the progress."""
    if not results:
        return
    stored = set(
        session.scalars(
            select(JobChunk.position).where(
                JobChunk.job_id == job_id, JobChunk.position.in_(list(results))
            )
        )
    )
    for position, result in results.items():
        if position not in stored:
            session.add(JobChunk(job_id=job_id, position=position, result=result, finished_at=now))
    session.flush()
    done = session.scalar(
        select(func.count()).select_from(JobChunk).where(JobChunk.job_id == job_id)
    )
    session.execute(
        update(Job)
        .where(Job.id == job_id)
        .values(progress_done=int(done or 0), heartbeat_at=now)
        .execution_options(synchronize_session=False)
    )


def load_chunks(session: Session, job_id: str) -> dict[int, dict[str, Any]]:
    rows = session.execute(
        select(JobChunk.position, JobChunk.result).where(JobChunk.job_id == job_id)
    )
    return {int(p): dict(r) for p, r in rows}


def finish_job(
    session: Session,
    job_id: str,
    status: str,
    *,
    now: datetime,
    result: dict[str, Any] | EncodedJSON | None = None,
    error: str | None = None,
    runner_id: str | None = None,
) -> bool:
    """Move a running job to a final state; with ``runner_id``, only if that runner holds it."""
    query = update(Job).where(Job.id == job_id, Job.status == RUNNING)
    if runner_id is not None:
        query = query.where(Job.runner_id == runner_id)
    values: dict[str, Any] = {"status": status, "finished_at": now, "error": error}
    if result is not None:
        values["result"] = result
    if status == SUCCEEDED:
        values["progress_done"] = Job.progress_total
    outcome = session.execute(query.values(**values).execution_options(synchronize_session=False))
    if getattr(outcome, "rowcount", 0) == 1:
        # Finished either way: the result is in the job now, or the job will not resume.
        session.execute(delete(JobChunk).where(JobChunk.job_id == job_id))
        add_event(session, "job-finished", {"job_id": job_id, "status": status})
    return bool(getattr(outcome, "rowcount", 0) == 1)


@dataclass(frozen=True)
class Reclaimed:
    """What :func:`reclaim_stale` did: jobs put back in the queue and jobs given up."""

    requeued: list[str]
    failed: list[str]
    cancelled: list[str]


def reclaim_stale(
    session: Session,
    *,
    stale_before: datetime,
    max_attempts: int,
    now: datetime,
    exclude_runner: str | None = None,
) -> Reclaimed:
    """Recover running jobs whose runner stopped sending heartbeats before ``stale_before``.

    A job with attempts left is queued again and resumes from its stored chunks; a job that
    has used ``max_attempts`` fails with the reason; a job whose cancellation was pending is
    cancelled.
    """
    query = select(Job).where(
        Job.status == RUNNING,
        (Job.heartbeat_at < stale_before) | Job.heartbeat_at.is_(None),
    )
    if exclude_runner is not None:
        query = query.where((Job.runner_id != exclude_runner) | Job.runner_id.is_(None))
    requeued: list[str] = []
    failed: list[str] = []
    cancelled: list[str] = []
    for job in session.scalars(query):
        # The attempt count moves on every claim: a job claimed again meanwhile is left alone.
        guard = update(Job).where(
            Job.id == job.id, Job.status == RUNNING, Job.attempts == job.attempts
        )
        if job.cancel_requested:
            values: dict[str, Any] = {"status": CANCELLED, "finished_at": now}
            bucket = cancelled
        elif job.attempts >= max_attempts:
            last = job.heartbeat_at.isoformat() if job.heartbeat_at else "never"
            values = {
                "status": FAILED,
                "finished_at": now,
                "error": (
                    f"The job runner stopped {job.attempts} times while running this job "
                    f"(last heartbeat {last}); it was given up. Resubmit it to try again."
                ),
            }
            bucket = failed
        else:
            values = {"status": QUEUED, "runner_id": None}
            bucket = requeued
        outcome = session.execute(
            guard.values(**values).execution_options(synchronize_session=False)
        )
        if getattr(outcome, "rowcount", 0) == 1:
            bucket.append(job.id)
            if bucket is not requeued:
                session.execute(delete(JobChunk).where(JobChunk.job_id == job.id))
    session.expire_all()
    return Reclaimed(requeued=requeued, failed=failed, cancelled=cancelled)
