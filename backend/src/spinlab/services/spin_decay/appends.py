"""Appends to a dataset and its revisions.

An append is parsed in a worker (:func:`parse_rows`, like an upload), then placed and stored
by :func:`store_append` in one transaction of the writing thread that holds the dataset's row
lock, so two appends to one dataset follow each other (the second places its rows after the
first's) and a retried append with the same ``Idempotency-Key`` finds the first one's answer.
"""

from __future__ import annotations

import hashlib
from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from spinlab import units
from spinlab.errors import InputError, NotFound
from spinlab.ingest import DEFAULT_MAX_GAP_S, DEFAULT_SPINUP_THRESHOLD_RAD_S
from spinlab.ingest.append import StoredTail, plan_append
from spinlab.ingest.log_model import ParsedLog
from spinlab.schemas.appends import AppendOut, RevisionList, RevisionOut
from spinlab.schemas.datasets import DatasetDetail
from spinlab.services.spin_decay import datasets
from spinlab.settings import Settings
from spinlab.storage.database import lock_for_write
from spinlab.storage.events import add_event
from spinlab.storage.models import Dataset, DatasetRevision, Interval
from spinlab.storage.repository import pack_series, unpack_series

IDEMPOTENCY_HEADER = "Idempotency-Key"
MAX_IDEMPOTENCY_KEY_LENGTH = 200
MAX_REVISION = 2**31 - 1
"""Largest revision number a request may name (the column is a 32-bit integer)."""


def split_rules(dataset: Dataset) -> tuple[float, float]:
    """The dataset's own spin-up threshold (rad/s) and maximum gap (s), as it was uploaded."""
    options = dataset.ingest_options or {}
    threshold = options.get("spinup_threshold_deg_s")
    gap = options.get("max_gap_days")
    return (
        DEFAULT_SPINUP_THRESHOLD_RAD_S
        if threshold is None
        else units.deg_s_to_rad_s(float(threshold)),
        DEFAULT_MAX_GAP_S if gap is None else units.days_to_s(float(gap)),
    )


def split_rules_api(session: Session, dataset_id: str) -> tuple[float | None, float | None]:
    """The rules in the units of the upload form (deg/s, days); ``None``: the default."""
    dataset = datasets.require_dataset(session, dataset_id)
    options = dataset.ingest_options or {}
    return options.get("spinup_threshold_deg_s"), options.get("max_gap_days")


def parse_rows(
    settings: Settings,
    data: bytes,
    filename: str,
    spinup_threshold_deg_s: float | None,
    max_gap_days: float | None,
) -> ParsedLog:
    """Parse the rows of an append exactly as an upload is parsed (in a worker)."""
    return datasets.parse_upload(
        settings,
        data=data,
        filename=filename,
        name=None,
        spinup_threshold_deg_s=spinup_threshold_deg_s,
        max_gap_days=max_gap_days,
    )


def check_idempotency_key(key: str | None) -> str | None:
    if key is None:
        return None
    if not key or len(key) > MAX_IDEMPOTENCY_KEY_LENGTH or not key.isprintable():
        raise InputError(
            f"The {IDEMPOTENCY_HEADER} header must be 1 to {MAX_IDEMPOTENCY_KEY_LENGTH} "
            "printable characters.",
            field=IDEMPOTENCY_HEADER,
        )
    return key


def _lock_dataset(session: Session, dataset_id: str) -> Dataset:
    """The dataset row, locked until the transaction ends (``BEGIN IMMEDIATE`` on SQLite)."""
    lock_for_write(session)
    stmt = (
        select(Dataset)
        .where(Dataset.id == dataset_id)
        .with_for_update()
        .execution_options(populate_existing=True)
    )
    dataset = session.scalars(stmt).first()
    if dataset is None:
        raise NotFound(f"No dataset with id {dataset_id!r}.", field="dataset_id")
    return dataset


def _replayed(session: Session, dataset_id: str, key: str, sha256: str) -> dict[str, Any] | None:
    row = session.scalars(
        select(DatasetRevision).where(
            DatasetRevision.dataset_id == dataset_id, DatasetRevision.idempotency_key == key
        )
    ).first()
    if row is None:
        return None
    if row.sha256 != sha256:
        raise InputError(
            f"The {IDEMPOTENCY_HEADER} {key!r} was used for revision {row.revision} of this "
            "dataset with a different body: a retry must send the same bytes, a new append "
            "needs a new key.",
            field=IDEMPOTENCY_HEADER,
            revision=row.revision,
        )
    return row.answer


def store_append(
    session: Session,
    settings: Settings,
    dataset_id: str,
    parsed: ParsedLog,
    *,
    data: bytes,
    idempotency_key: str | None,
    created_by: str | None,
) -> tuple[dict[str, Any], bool]:
    """Place and store the parsed rows as the dataset's next revision, in ``session``'s
    transaction (the caller commits). Returns the answer and whether it is a replay."""
    sha256 = hashlib.sha256(data).hexdigest()
    dataset = _lock_dataset(session, dataset_id)
    if idempotency_key is not None:
        previous = _replayed(session, dataset_id, idempotency_key, sha256)
        if previous is not None:
            return previous, True
    intervals = list(
        session.scalars(
            select(Interval)
            .where(Interval.dataset_id == dataset_id)
            .order_by(Interval.position)
            .execution_options(populate_existing=True)
        )
    )
    last = intervals[-1]
    last_t = unpack_series(last.t_s)
    last_w = unpack_series(last.omega_rad_s)
    tail = StoredTail(
        n_intervals=len(intervals),
        n_points=dataset.n_points,
        labels=frozenset(iv.label for iv in intervals),
        first_t0=intervals[0].t0,
        last_t0=last.t0,
        last_start_offset_s=last.start_offset_s,
        last_t_s=float(last_t[-1]),
        last_omega_rad_s=float(last_w[-1]),
    )
    threshold, gap = split_rules(dataset)
    plan = plan_append(
        tail,
        parsed,
        spinup_threshold_rad_s=threshold,
        max_gap_s=gap,
        max_points=settings.max_points_per_dataset,
        max_intervals=settings.max_intervals_per_dataset,
    )
    revision = dataset.revision + 1
    extended: str | None = None
    if plan.extension_t_s.size:
        # Bytes appended to the stored series: the earlier points stay exactly as they were.
        last.t_s = last.t_s + pack_series(plan.extension_t_s)
        last.omega_rad_s = last.omega_rad_s + pack_series(plan.extension_omega_rad_s)
        last.n_points += int(plan.extension_t_s.size)
        extended = last.label
    for offset, new in enumerate(plan.new_intervals):
        row = Interval(
            dataset_id=dataset_id,
            position=len(intervals) + offset,
            label=new.label,
            t0=new.t0,
            start_offset_s=float(new.start_offset_s),
            n_points=int(new.t_s.size),
            t_s=pack_series(new.t_s),
            omega_rad_s=pack_series(new.omega_rad_s),
            revision=revision,
        )
        session.add(row)
        intervals.append(row)
    dataset.n_points += plan.n_points_added
    dataset.revision = revision
    answer = AppendOut(
        dataset_id=dataset_id,
        revision=revision,
        sha256=sha256,
        format=parsed.format,
        n_points_added=plan.n_points_added,
        n_points=dataset.n_points,
        extended_interval=extended,
        new_intervals=[iv.label for iv in plan.new_intervals],
        intervals=[datasets.interval_out(iv) for iv in intervals],
    ).model_dump(mode="json")
    session.add(
        DatasetRevision(
            dataset_id=dataset_id,
            revision=revision,
            sha256=sha256,
            format=parsed.format,
            original=data,
            n_points_added=plan.n_points_added,
            n_points=dataset.n_points,
            n_intervals=len(intervals),
            last_interval_n_points=intervals[-1].n_points,
            idempotency_key=idempotency_key,
            answer=answer,
            created_by=created_by,
        )
    )
    add_event(
        session,
        "append",
        {
            "dataset_id": dataset_id,
            "revision": revision,
            "n_points_added": plan.n_points_added,
            "n_points": dataset.n_points,
            "extended_interval": extended,
            "new_intervals": answer["new_intervals"],
        },
        dataset_id,
    )
    session.flush()
    return answer, False


def list_revisions(session: Session, dataset_id: str) -> RevisionList:
    datasets.require_dataset(session, dataset_id)
    rows = session.scalars(
        select(DatasetRevision)
        .where(DatasetRevision.dataset_id == dataset_id)
        .order_by(DatasetRevision.revision)
    )
    return RevisionList(
        items=[
            RevisionOut(
                revision=r.revision,
                sha256=r.sha256,
                format=r.format,
                n_points_added=r.n_points_added,
                n_points=r.n_points,
                n_intervals=r.n_intervals,
                created_at=r.created_at,
                created_by=r.created_by,
            )
            for r in rows
        ]
    )


def require_revision(session: Session, dataset_id: str, revision: int) -> DatasetRevision:
    row = session.get(DatasetRevision, (dataset_id, revision))
    if row is None:
        datasets.require_dataset(session, dataset_id)
        raise NotFound(f"Dataset {dataset_id!r} has no revision {revision}.", field="revision")
    return row


def dataset_detail_at(session: Session, dataset_id: str, revision: int) -> DatasetDetail:
    """The dataset exactly as it was after ``revision``: its intervals then, cut to their
    points then (a prefix of the stored series, so bit for bit the earlier values)."""
    dataset = datasets.require_dataset(session, dataset_id)
    state = require_revision(session, dataset_id, revision)
    if revision == dataset.revision:
        return datasets.dataset_detail(dataset)
    kept = [iv for iv in dataset.intervals if iv.revision <= revision][: state.n_intervals]
    views = [
        Interval(
            position=iv.position,
            label=iv.label,
            t0=iv.t0,
            start_offset_s=iv.start_offset_s,
            n_points=iv.n_points,
            t_s=iv.t_s,
            omega_rad_s=iv.omega_rad_s,
            revision=iv.revision,
        )
        for iv in kept
    ]
    if views:
        cut = state.last_interval_n_points
        views[-1].n_points = cut
        views[-1].t_s = views[-1].t_s[: 8 * cut]
        views[-1].omega_rad_s = views[-1].omega_rad_s[: 8 * cut]
    detail = datasets.dataset_detail(dataset, views)
    return detail.model_copy(update={"n_points": state.n_points, "revision": revision})


def original_of(session: Session, dataset_id: str, revision: int) -> tuple[bytes, str, str]:
    """The bytes of a revision, their media type and sha256."""
    state = require_revision(session, dataset_id, revision)
    if state.original is None:
        dataset = datasets.require_dataset(session, dataset_id)
        data = dataset.original
    else:
        data = state.original
    media = "application/json" if state.format == "json" else "text/csv"
    return data, media, state.sha256
