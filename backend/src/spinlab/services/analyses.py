"""Stored analyses: what the API process does around a computation stored with its inputs.

A kind names the synchronous route whose body ``inputs`` is and whose task computes it; the
computation runs in a worker through the same task as that route (so with the same bounds and
deadline), and its answer is stored here with the validated inputs.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any

import pydantic_core
from pydantic import BaseModel, ValidationError
from sqlalchemy.orm import Session

from spinlab import __version__
from spinlab.errors import InputError, NotFound
from spinlab.schemas.analyses import (
    AnalysisCreate,
    AnalysisList,
    AnalysisListItem,
    AnalysisOut,
    EntryLinks,
)
from spinlab.schemas.coaxial import DesignMapRequest, SimulateRequest
from spinlab.schemas.orientation import DecayLawRequest, SimulationRequest
from spinlab.storage import analyses_repository as repo
from spinlab.storage.models import Analysis, new_id, utcnow


@dataclass(frozen=True)
class Kind:
    """How a kind is computed: its request model, its tasks and the job kind past its limits."""

    request: type[BaseModel]
    task: str
    report_task: str
    job_kind: str | None


KINDS: dict[str, Kind] = {
    "orientation-simulation": Kind(
        SimulationRequest,
        "spinlab.tasks.orientation:simulate",
        "spinlab.tasks.orientation:simulation_report",
        "satellite-simulation",
    ),
    "decay-law": Kind(
        DecayLawRequest,
        "spinlab.tasks.orientation:decay_law",
        "spinlab.tasks.orientation:decay_law_report",
        None,
    ),
    "coaxial-simulation": Kind(
        SimulateRequest,
        "spinlab.tasks.coaxial:simulate",
        "spinlab.tasks.coaxial:simulation_report",
        None,
    ),
    "design-map": Kind(
        DesignMapRequest,
        "spinlab.tasks.coaxial:design_map",
        "spinlab.tasks.coaxial:design_map_report",
        "design-map",
    ),
}


def request_of(kind: str, inputs: dict[str, Any]) -> BaseModel:
    """``inputs`` validated as the body of the kind's route (422 naming ``inputs.<field>``)."""
    try:
        return KINDS[kind].request.model_validate(inputs)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first.get("loc", ()))
        field = f"inputs.{where}" if where else "inputs"
        raise InputError(f"{field}: {first.get('msg')}", field=field) from exc


@dataclass(frozen=True)
class PreparedAnalysis:
    kind: str
    name: str
    request: BaseModel
    analysis_id: str
    created_at: datetime


def prepare(body: AnalysisCreate) -> PreparedAnalysis:
    return PreparedAnalysis(body.kind, body.name, request_of(body.kind, body.inputs), new_id(),
                            utcnow())  # fmt: skip


def store(
    session: Session, prepared: PreparedAnalysis, answer: bytes, *, created_by: str | None
) -> AnalysisOut:
    result: dict[str, Any] = pydantic_core.from_json(answer)
    result.pop("figures", None)
    row = repo.add_analysis(
        session,
        kind=prepared.kind,
        name=prepared.name,
        inputs=prepared.request.model_dump(mode="json", by_alias=True),
        result=result,
        spinlab_version=__version__,
        created_by=created_by,
        analysis_id=prepared.analysis_id,
        created_at=prepared.created_at,
    )
    return analysis_out(row)


def analysis_out(row: Analysis, figures: dict[str, Any] | None = None) -> AnalysisOut:
    return AnalysisOut(
        id=row.id,
        kind=row.kind,
        name=row.name,
        spinlab_version=row.spinlab_version,
        created_at=row.created_at,
        created_by=row.created_by,
        inputs=row.inputs,
        result=row.result,
        figures=figures,
    )


#: The dashboard's view of a stored analysis, by kind (a coaxial simulation has none).
DASHBOARD_VIEWS: dict[str, str] = {
    "orientation-simulation": "#/orientation/{id}",
    "decay-law": "#/orientation/{id}",
    "design-map": "#/design-space/{id}",
}
#: A design-map job opens in Design space, as its synchronous map does; other jobs in Jobs.
JOB_DASHBOARD_VIEWS: dict[str, str] = {"design-map": "#/design-space/job/{id}"}


def entry_links(entry_id: str, kind: str, *, is_job: bool) -> EntryLinks:
    if is_job:
        job_view = JOB_DASHBOARD_VIEWS.get(kind.removeprefix(repo.JOB_PREFIX), "#/jobs/{id}")
        return EntryLinks(
            api=f"/api/v1/jobs/{entry_id}",
            report=f"/api/v1/jobs/{entry_id}/report.html",
            dashboard=job_view.format(id=entry_id),
        )
    view = DASHBOARD_VIEWS.get(kind)
    return EntryLinks(
        api=f"/api/v1/analyses/{entry_id}",
        report=f"/api/v1/analyses/{entry_id}/report.html",
        dashboard=None if view is None else view.format(id=entry_id),
    )


def list_analyses(
    session: Session, kind: str | None, limit: int, offset: int, with_jobs: bool = True
) -> AnalysisList:
    rows, total = repo.list_analyses(
        session, kind=kind, limit=limit, offset=offset, with_jobs=with_jobs
    )
    items = []
    for entry_id, entry_kind, name, version, created_at, created_by, is_job in rows:
        job = bool(is_job)
        items.append(
            AnalysisListItem(
                id=entry_id,
                kind=entry_kind,
                # An unnamed job is listed by its kind, as the Jobs workspace lists it.
                name=name or f"{entry_kind.removeprefix(repo.JOB_PREFIX)} job",
                spinlab_version=version,
                created_at=created_at,
                created_by=created_by,
                job_id=entry_id if job else None,
                links=entry_links(entry_id, entry_kind, is_job=job),
            )
        )
    return AnalysisList(items=items, total=total)


def require_analysis(session: Session, analysis_id: str) -> Analysis:
    row = repo.get_analysis(session, analysis_id)
    if row is None:
        raise NotFound(f"No analysis {analysis_id!r}.", field="analysis_id")
    session.expunge(row)
    return row


def get_analysis(session: Session, analysis_id: str) -> AnalysisOut:
    return analysis_out(require_analysis(session, analysis_id))


def delete_analysis(session: Session, analysis_id: str) -> None:
    if not repo.delete_analysis(session, analysis_id):
        raise NotFound(f"No analysis {analysis_id!r}.", field="analysis_id")
