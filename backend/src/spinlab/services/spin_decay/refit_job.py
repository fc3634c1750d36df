"""The ``refit`` job: many stored datasets refitted with one set of options.

One chunk per dataset. The series are read from the database by the runner and shipped to the
worker with the chunk, so workers need no database access; the worker runs
:func:`spinlab.services.spin_decay.fits.compute_fit`, the same code as
``POST /datasets/{id}/fits``, and the runner stores the fit in the ``fits`` table in the same
transaction as the chunk, so each refitted dataset has its fit listed beside those made one by
one. A dataset whose fit is rejected (too few points, no convergence) is reported in the
result, not a job failure.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from datetime import datetime
from typing import Any

from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy.orm import Session

from spinlab import __version__
from spinlab.errors import ParameterError, SpinlabError
from spinlab.jobs.plan import ChunkResult, ChunkTask, IndependentChunks, JobKind
from spinlab.jobs.registry import JOB_KINDS
from spinlab.schemas.fits import FitOptions
from spinlab.services.spin_decay.fit_series import SeriesInput
from spinlab.services.spin_decay.fits import compute_fit
from spinlab.storage import repository

SUMMARY_FIELDS = ("n_intervals", "tau_mean_days", "tau_std_days", "tau_weighted_days",
                  "tau_weighted_stderr_days", "chi2", "dof", "p_value")  # fmt: skip


class RefitParams(BaseModel):
    """Datasets to refit and the options of every fit."""

    model_config = ConfigDict(extra="forbid")

    dataset_ids: list[str] = Field(min_length=1, max_length=2000)
    options: FitOptions = Field(default_factory=FitOptions)


def _iso(value: object) -> str:
    if isinstance(value, datetime):
        return value.isoformat()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def refit_dataset(
    dataset_id: str,
    series: list[SeriesInput],
    options: dict[str, Any],
    example: str | None,
) -> ChunkResult:
    """Fit one dataset on a worker; the full fit result, or why it was rejected."""
    try:
        result = compute_fit(series, FitOptions.model_validate(options), example=example)
    except SpinlabError as exc:
        return {"dataset_id": dataset_id, "error": exc.detail, "fit": None}
    fit: dict[str, Any] = json.loads(json.dumps(result, default=_iso))
    return {"dataset_id": dataset_id, "error": None, "fit": fit}


def store_fit(session: Session, _job_id: str, _position: int, chunk: ChunkResult) -> ChunkResult:
    """Store the fit of a finished chunk; the chunk keeps only its summary and the fit's id."""
    fit = chunk.get("fit")
    dataset = repository.get_dataset(session, chunk["dataset_id"])
    # The name as it was when the job ran: the results name datasets, not hex ids.
    named = {"dataset_id": chunk["dataset_id"], "dataset_name": dataset.name if dataset else None}
    if fit is None:
        return {**named, "fit_id": None, "error": chunk["error"]}
    if dataset is None:
        return {**named, "fit_id": None, "error": "The dataset was deleted while the job ran."}
    stored = repository.add_fit(
        session,
        dataset_id=chunk["dataset_id"],
        options=fit["options"],
        result=fit,
        spinlab_version=__version__,
        revision=dataset.revision,
    )
    summary = fit["summary"]
    return {
        **named,
        "fit_id": stored.id,
        "error": None,
        **{k: summary.get(k) for k in SUMMARY_FIELDS},
    }


def plan_refit(raw: BaseModel, session: Session) -> IndependentChunks:
    params = RefitParams.model_validate(raw)
    seen: set[str] = set()
    tasks = []
    options = params.options.model_dump(by_alias=True)
    for i, dataset_id in enumerate(params.dataset_ids):
        field = f"params.dataset_ids[{i}]"
        if dataset_id in seen:
            raise ParameterError(f"{field}: dataset {dataset_id!r} is listed twice", field=field)
        seen.add(dataset_id)
        dataset = repository.get_dataset(session, dataset_id)
        if dataset is None:
            raise ParameterError(f"{field}: no dataset with id {dataset_id!r}", field=field)
        series = [
            SeriesInput(
                label=iv.label,
                t0=iv.t0,
                t_s=repository.unpack_series(iv.t_s),
                omega_rad_s=repository.unpack_series(iv.omega_rad_s),
            )
            for iv in dataset.intervals
        ]
        example = dataset.ingest_options.get("example")
        tasks.append(ChunkTask(i, refit_dataset, (dataset_id, series, options, example)))

    def assemble(done: Mapping[int, ChunkResult]) -> dict[str, Any]:
        items = [done[i] for i in range(len(tasks))]
        return {
            "options": options,
            "n_datasets": len(items),
            "n_fitted": sum(1 for it in items if it.get("fit_id")),
            "n_rejected": sum(1 for it in items if not it.get("fit_id")),
            "items": items,
        }

    return IndependentChunks(tasks=tasks, assemble=assemble)


KIND = JOB_KINDS.register(
    JobKind(
        name="refit",
        summary="Spin-decay fit (4.2) of many stored datasets with one set of options",
        params_model=RefitParams,
        plan=plan_refit,
        on_chunk=store_fit,
        assemble_in_worker=False,
    )
)
