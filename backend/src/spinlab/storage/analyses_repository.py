"""Stored analyses: add, list (newest first, by kind, with the succeeded jobs), read, delete."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import Select, delete, func, literal, null, select, union_all
from sqlalchemy.orm import Session

from spinlab.storage.models import Analysis, Job

#: The prefix of the kind of a job listed among the analyses (``job:design-map``).
JOB_PREFIX = "job:"


def add_analysis(
    session: Session,
    *,
    kind: str,
    name: str,
    inputs: dict[str, Any],
    result: dict[str, Any],
    spinlab_version: str,
    created_by: str | None,
    analysis_id: str,
    created_at: datetime,
) -> Analysis:
    row = Analysis(
        id=analysis_id,
        kind=kind,
        name=name,
        inputs=inputs,
        result=result,
        spinlab_version=spinlab_version,
        created_by=created_by,
        created_at=created_at,
    )
    session.add(row)
    session.flush()
    return row


def list_analyses(
    session: Session, *, kind: str | None, limit: int, offset: int, with_jobs: bool = True
) -> tuple[list[tuple[Any, ...]], int]:
    """One page of analyses without their results (newest first), and how many there are.

    With ``with_jobs`` the succeeded jobs are entries too, dated by when they finished and
    of kind ``job:<job kind>``: a row is (id, kind, name, spinlab_version, created_at,
    created_by, is_job), and one ORDER BY over both tables keeps the pages consistent.
    """
    analyses: Select[Any] = select(
        Analysis.id.label("id"),
        Analysis.kind.label("kind"),
        Analysis.name.label("name"),
        Analysis.spinlab_version.label("spinlab_version"),
        Analysis.created_at.label("created_at"),
        Analysis.created_by.label("created_by"),
        literal(False).label("is_job"),
    )
    jobs: Select[Any] = select(
        Job.id.label("id"),
        (literal(JOB_PREFIX) + Job.kind).label("kind"),
        Job.name.label("name"),
        null().label("spinlab_version"),
        Job.finished_at.label("created_at"),
        Job.created_by.label("created_by"),
        literal(True).label("is_job"),
    ).where(Job.status == "succeeded", Job.finished_at.is_not(None))
    if kind is not None and kind.startswith(JOB_PREFIX):
        parts: list[Select[Any]] = [jobs.where(Job.kind == kind.removeprefix(JOB_PREFIX))]
    elif kind is not None:
        parts = [analyses.where(Analysis.kind == kind)]
    else:
        parts = [analyses, jobs] if with_jobs else [analyses]
    both = union_all(*parts).subquery() if len(parts) > 1 else parts[0].subquery()
    stmt = (
        select(both)
        .order_by(both.c.created_at.desc(), both.c.id.desc())
        .limit(limit)
        .offset(offset)
    )
    rows = [tuple(row) for row in session.execute(stmt)]
    total = session.scalar(select(func.count()).select_from(both))
    return rows, int(total or 0)


def get_analysis(session: Session, analysis_id: str) -> Analysis | None:
    return session.get(Analysis, analysis_id)


def delete_analysis(session: Session, analysis_id: str) -> bool:
    result = session.execute(delete(Analysis).where(Analysis.id == analysis_id))
    return bool(getattr(result, "rowcount", 0))
