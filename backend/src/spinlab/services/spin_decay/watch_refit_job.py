"""The ``watch-refit`` job: the refit and forecast of a watched dataset's current interval
when that interval is large.

An append to a watched dataset refits the current interval before it answers while the
interval holds fewer than ``watch_refit_job_min_points`` points (a daily log never gets near
it); from that size on the refit is queued as this job, so the append answers at once, with
the job's id, and the forecast is stored when the job's one chunk is. The job names the
revision, the interval and its number of points, and carries the watch's options: its plan
reads the same points whatever has been appended since (a prefix of the stored series), and
the chunk runs :func:`spinlab.services.spin_decay.watch_forecast.refit_current_interval`, the
code of the refit before the answer.

The forecast is stored in the transaction of the chunk (:func:`store_forecast`) unless the
dataset is no longer watched or a forecast of a later revision is stored already (a later
append whose new interval was small enough to be refitted at once): a slow job never
replaces a newer forecast.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy import func, select
from sqlalchemy.orm import Session

from spinlab.auth.tokens import Principal
from spinlab.errors import ParameterError
from spinlab.jobs.plan import ChunkResult, ChunkTask, IndependentChunks, JobKind
from spinlab.jobs.registry import JOB_KINDS
from spinlab.schemas.watches import WatchRequest
from spinlab.services.spin_decay import watch_forecast, watches
from spinlab.storage import jobs_repository
from spinlab.storage.models import DatasetWatch, WatchForecast

NAME = "watch-refit"


class WatchRefitParams(BaseModel):
    """The points to refit (a revision's current interval) and the watch's options then."""

    model_config = ConfigDict(extra="forbid")

    dataset_id: str
    revision: int = Field(ge=1)
    interval_position: int = Field(ge=0)
    n_points: int = Field(ge=1)
    options: WatchRequest


def params_for(prepared: watches.PreparedRefit) -> WatchRefitParams:
    return WatchRefitParams(
        dataset_id=prepared.dataset_id,
        revision=prepared.revision,
        interval_position=prepared.position,
        n_points=int(prepared.series.t_s.size),
        options=prepared.options,
    )


def queue(session: Session, prepared: watches.PreparedRefit, submitter: Principal | None) -> str:
    """Queue the refit of ``prepared`` as a job (in ``session``'s transaction); its id.

    The job is the appending token's, by id as well as by name, like a job it submits.
    """
    params = params_for(prepared)
    job = jobs_repository.add_job(
        session,
        kind=NAME,
        params=params.model_dump(mode="json", by_alias=True),
        progress_total=1,
        created_by=submitter.name if submitter is not None else None,
        created_by_token_id=submitter.token_id if submitter is not None else None,
        name=None,
    )
    return job.id


def _prepared(params: WatchRefitParams, session: Session) -> watches.PreparedRefit:
    prepared = watches.prepare_interval(
        session,
        params.dataset_id,
        revision=params.revision,
        position=params.interval_position,
        n_points=params.n_points,
        options=params.options,
    )
    if prepared is None:
        raise ParameterError(
            f"params.dataset_id: dataset {params.dataset_id!r} has no interval "
            f"{params.interval_position} of {params.n_points} points any more",
            field="params.dataset_id",
        )
    return prepared


def plan_watch_refit(raw: BaseModel, session: Session) -> IndependentChunks:
    params = WatchRefitParams.model_validate(raw)
    prepared = _prepared(params, session)
    options = prepared.options
    task = ChunkTask(
        0,
        watch_forecast.refit_current_interval,
        (prepared.series, options, options.confidence, options.horizon_days),
    )

    def assemble(done: Mapping[int, ChunkResult]) -> dict[str, Any]:
        return dict(done[0])

    return IndependentChunks(tasks=[task], assemble=assemble)


def store_forecast(
    session: Session, job_id: str, _position: int, chunk: ChunkResult
) -> ChunkResult:
    """Store the forecast of the finished chunk; the job's result says whether it was."""
    job = jobs_repository.get_job(session, job_id)
    assert job is not None  # the runner stores chunks of the jobs it holds
    params = WatchRefitParams.model_validate(job.params)
    summary: dict[str, Any] = {
        "dataset_id": params.dataset_id,
        "revision": params.revision,
        "n_points": params.n_points,
        "tau_days": chunk.get("tau_days"),
        "respin_due_after_last_days": chunk.get("respin_due_after_last_days"),
        "warnings": list(chunk.get("warnings") or []),
    }
    if session.get(DatasetWatch, params.dataset_id) is None:
        return {**summary, "stored": False, "reason": "the dataset is no longer watched"}
    newest = session.scalar(
        select(func.max(WatchForecast.revision)).where(
            WatchForecast.dataset_id == params.dataset_id
        )
    )
    if newest is not None and newest > params.revision:
        return {
            **summary,
            "stored": False,
            "reason": f"a forecast of the later revision {newest} is stored already",
        }
    watches.store_forecast(session, _prepared(params, session), chunk)
    return {**summary, "stored": True, "reason": None}


KIND = JOB_KINDS.register(
    JobKind(
        name=NAME,
        summary="Refit and re-spin forecast of a watched dataset's large current interval "
        "(queued by an append)",
        params_model=WatchRefitParams,
        plan=plan_watch_refit,
        on_chunk=store_forecast,
        assemble_in_worker=False,
        internal=True,
    )
)
