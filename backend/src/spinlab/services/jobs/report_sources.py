"""What the figures and report of a finished job are made of, read in the API process.

A job's figures and report are built in a worker (:mod:`spinlab.tasks.reports`); the database
is read here first, into :class:`JobSource`, so that workers need no database.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from sqlalchemy.orm import Session

from spinlab.errors import Conflict
from spinlab.services.jobs.submissions import require_job
from spinlab.services.spin_decay.report_sources import MAX_REPLAY_POINTS
from spinlab.storage import jobs_repository as jobs_repo
from spinlab.storage import repository
from spinlab.storage.models import Job

KIND = "job"


@dataclass(frozen=True)
class JobSource:
    """What a job's figures and report are made of, read from the database beforehand."""

    job: Job
    refit_entries: list[dict[str, Any]] | None
    replay: dict[str, Any]


def job_source(session: Session, job_id: str) -> JobSource:
    """Read a succeeded job with what its report needs (404 if unknown, 409 if not done)."""
    job = require_succeeded(session, job_id)
    entries = refit_entries(session, job.result or {}) if job.kind == "refit" else None
    replay = replay_payload(session, job)
    session.expunge(job)
    return JobSource(job, entries, replay)


def require_succeeded(session: Session, job_id: str) -> Job:
    """The job with its result; 404 if unknown, 409 unless it has succeeded."""
    job = require_job(session, job_id, with_result=True)
    if job.status != jobs_repo.SUCCEEDED or job.result is None:
        raise Conflict(
            f"Job {job_id!r} is {job.status}: its figures and report exist once it succeeded.",
            field="job_id",
            job_status=job.status,
        )
    return job


def refit_entries(session: Session, result: dict[str, Any]) -> list[dict[str, Any]]:
    """Each refitted dataset: display label, name, file hash, job item and stored fit."""
    entries = []
    for item in result["items"]:
        dataset = repository.get_dataset(session, item["dataset_id"])
        fit_id = item.get("fit_id")
        fit = repository.get_fit(session, item["dataset_id"], fit_id) if fit_id else None
        name = dataset.name if dataset is not None else "(deleted dataset)"
        entries.append(
            {
                "item": item,
                # Two uploads of one log share a name: the id tells them apart.
                "label": f"{name} · {item['dataset_id'][:8]}",
                "name": name,
                "sha256": dataset.sha256 if dataset is not None else None,
                "fit": fit.result if fit is not None else None,
            }
        )
    return entries


def _dataset_series(session: Session, dataset_id: str) -> dict[str, Any] | None:
    dataset = repository.get_dataset(session, dataset_id)
    if dataset is None:
        return None
    return {
        "dataset_id": dataset_id,
        "example": dataset.ingest_options.get("example"),
        "intervals": [
            {
                "label": iv.label,
                "t0": iv.t0.isoformat() if iv.t0 is not None else None,
                "t_s": repository.unpack_series(iv.t_s).tolist(),
                "omega_rad_s": repository.unpack_series(iv.omega_rad_s).tolist(),
            }
            for iv in dataset.intervals
        ],
    }


def replay_payload(session: Session, job: Job) -> dict[str, Any]:
    """The JSON a report embeds: the job's kind and parameters (and a refit's series)."""
    payload: dict[str, Any] = {"kind": KIND, "inputs": {"kind": job.kind, "params": job.params}}
    if job.kind == "refit":
        datasets = [repository.get_dataset(session, i) for i in job.params["dataset_ids"]]
        points = sum(d.n_points for d in datasets if d is not None)
        payload["n_points"] = points
        if points <= MAX_REPLAY_POINTS:
            found = (_dataset_series(session, d.id) for d in datasets if d is not None)
            payload["datasets"] = [d for d in found if d is not None]
        else:
            payload["datasets"] = None
    return payload
