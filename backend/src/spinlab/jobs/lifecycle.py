"""Start and stop the job runner with the application, and expose its state to the probes."""

from __future__ import annotations

import socket
from urllib.parse import urlsplit

from sqlalchemy.orm import Session, sessionmaker

from spinlab.execution.scheduler import ComputeScheduler
from spinlab.jobs.backends import ChunkBackend, make_backend
from spinlab.jobs.registry import JobKinds
from spinlab.jobs.runner import JobRunner, RunnerConfig
from spinlab.observability.metrics import Metrics
from spinlab.settings import Settings
from spinlab.storage import jobs_repository
from spinlab.storage.database import transaction


def runner_config(settings: Settings) -> RunnerConfig:
    return RunnerConfig(
        max_jobs=settings.job_max_concurrent,
        poll_s=settings.job_poll_interval_s,
        heartbeat_s=settings.job_heartbeat_s,
        stale_after_s=settings.job_stale_after_s,
        max_attempts=settings.job_max_attempts,
        chunk_retries=settings.job_chunk_retries,
    )


def start_job_runner(
    settings: Settings,
    session_factory: sessionmaker[Session],
    metrics: Metrics,
    scheduler: ComputeScheduler | None,
    kinds: JobKinds,
) -> JobRunner | None:
    """The started runner of this process (None when ``SPINLAB_JOB_RUNNER=false``), running
    the jobs of ``kinds``.

    Its first step recovers the jobs that a previous process left running.
    """
    metrics.count_jobs_with(lambda: _count(session_factory))
    if not settings.job_runner:
        return None

    def backend() -> ChunkBackend:
        return make_backend(settings.dask_address, scheduler)

    def finished(job_id: str, status: str, duration_s: float | None) -> None:
        metrics.observe_job(_kind_of(session_factory, job_id), status, duration_s)

    runner = JobRunner(
        session_factory, backend, runner_config(settings), kinds=kinds, on_finished=finished
    )
    runner.start()
    return runner


def _count(session_factory: sessionmaker[Session]) -> dict[str, int]:
    with transaction(session_factory) as session:
        return jobs_repository.count_by_status(session)


def _kind_of(session_factory: sessionmaker[Session], job_id: str) -> str:
    try:
        with transaction(session_factory) as session:
            job = jobs_repository.get_job(session, job_id)
            return job.kind if job is not None else "unknown"
    except Exception:
        return "unknown"


def scheduler_reachable(address: str, timeout_s: float = 2.0) -> str | None:
    """None if a TCP connection to the Dask scheduler opens, else the reason it did not."""
    parts = urlsplit(address if "://" in address else f"tcp://{address}")
    if not parts.hostname or not parts.port:
        return f"cannot read host and port from {address!r}"
    try:
        with socket.create_connection((parts.hostname, parts.port), timeout=timeout_s):
            return None
    except OSError as exc:
        return f"scheduler {parts.hostname}:{parts.port} unreachable: {exc}"
