"""Small repository functions over the storage models.

Every function takes the request's session and never commits: the caller owns the
transaction (see ``spinlab.api.dependencies.get_session``).
"""

from __future__ import annotations

from collections.abc import Sequence
from datetime import datetime
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray
from sqlalchemy import delete, func, select
from sqlalchemy.orm import Session, selectinload

from spinlab.storage.database import EncodedJSON
from spinlab.storage.models import (
    Dataset,
    DatasetRevision,
    DatasetWatch,
    Fit,
    Interval,
    WatchForecast,
)


class IntervalSeries(Protocol):
    """What the repository needs to know of one parsed free-motion interval."""

    @property
    def label(self) -> str: ...
    @property
    def t0(self) -> datetime | None: ...
    @property
    def start_offset_s(self) -> float: ...
    @property
    def t_s(self) -> NDArray[np.float64]: ...
    @property
    def omega_rad_s(self) -> NDArray[np.float64]: ...


def pack_series(values: NDArray[np.float64]) -> bytes:
    """Little-endian float64 bytes: the storage format of point series."""
    return np.ascontiguousarray(values, dtype="<f8").tobytes()


def unpack_series(blob: bytes) -> NDArray[np.float64]:
    return np.frombuffer(blob, dtype="<f8").astype(np.float64)


def add_dataset(
    session: Session,
    *,
    name: str,
    filename: str | None,
    format: str,
    sha256: str,
    original: bytes,
    ingest_options: dict[str, Any],
    intervals: Sequence[IntervalSeries],
    created_by: str | None = None,
) -> Dataset:
    dataset = Dataset(
        name=name,
        filename=filename,
        format=format,
        sha256=sha256,
        original=original,
        ingest_options=ingest_options,
        n_points=sum(len(iv.t_s) for iv in intervals),
        created_by=created_by,
    )
    dataset.intervals = [
        Interval(
            position=position,
            label=iv.label,
            t0=iv.t0,
            start_offset_s=float(iv.start_offset_s),
            n_points=len(iv.t_s),
            t_s=pack_series(iv.t_s),
            omega_rad_s=pack_series(iv.omega_rad_s),
        )
        for position, iv in enumerate(intervals)
    ]
    session.add(dataset)
    session.flush()
    # The upload is revision 1; its bytes are the dataset's ``original``, not stored twice.
    session.add(
        DatasetRevision(
            dataset_id=dataset.id,
            revision=1,
            sha256=sha256,
            format=format,
            original=None,
            n_points_added=dataset.n_points,
            n_points=dataset.n_points,
            n_intervals=len(dataset.intervals),
            last_interval_n_points=dataset.intervals[-1].n_points if dataset.intervals else 0,
            created_at=dataset.created_at,
            created_by=created_by,
        )
    )
    session.flush()
    return dataset


def list_datasets(session: Session, *, limit: int = 1000, offset: int = 0) -> list[Dataset]:
    """Datasets with their intervals' labels and sizes, not their points (a list shows none)."""
    summary = (Interval.label, Interval.t0, Interval.n_points, Interval.start_offset_s)
    stmt = (
        select(Dataset)
        .options(selectinload(Dataset.intervals).load_only(*summary))
        .order_by(Dataset.created_at.desc(), Dataset.id)
        .limit(limit)
        .offset(offset)
    )
    return list(session.scalars(stmt))


def count_datasets(session: Session) -> int:
    return int(session.scalar(select(func.count()).select_from(Dataset)) or 0)


def get_dataset(session: Session, dataset_id: str) -> Dataset | None:
    stmt = select(Dataset).options(selectinload(Dataset.intervals)).where(Dataset.id == dataset_id)
    return session.scalars(stmt).first()


def dataset_exists(session: Session, dataset_id: str) -> bool:
    return session.scalar(select(Dataset.id).where(Dataset.id == dataset_id)) is not None


def delete_dataset(session: Session, dataset_id: str) -> bool:
    # Children go first explicitly so the delete is complete on SQLite connections that
    # were opened without the foreign-key pragma (e.g. by external tools).
    session.execute(delete(Fit).where(Fit.dataset_id == dataset_id))
    for child in (WatchForecast, DatasetWatch, DatasetRevision):
        session.execute(delete(child).where(child.dataset_id == dataset_id))
    session.execute(delete(Interval).where(Interval.dataset_id == dataset_id))
    result = session.execute(delete(Dataset).where(Dataset.id == dataset_id))
    return bool(result.rowcount)  # type: ignore[attr-defined]


def add_fit(
    session: Session,
    *,
    dataset_id: str,
    options: dict[str, Any],
    result: dict[str, Any] | EncodedJSON,
    spinlab_version: str,
    created_by: str | None = None,
    fit_id: str | None = None,
    created_at: datetime | None = None,
    revision: int = 1,
) -> Fit:
    """A new fit row; ``fit_id`` and ``created_at`` default to a new id and now."""
    fit = Fit(
        dataset_id=dataset_id,
        options=options,
        result=result,
        spinlab_version=spinlab_version,
        created_by=created_by,
        revision=revision,
    )
    if fit_id is not None:
        fit.id = fit_id
    if created_at is not None:
        fit.created_at = created_at
    session.add(fit)
    session.flush()
    return fit


def list_fits(
    session: Session, dataset_id: str, *, limit: int | None = None, offset: int = 0
) -> list[Fit]:
    stmt = select(Fit).where(Fit.dataset_id == dataset_id).order_by(Fit.created_at, Fit.id)
    return list(session.scalars(stmt.limit(limit).offset(offset)))


def get_fit(session: Session, dataset_id: str, fit_id: str) -> Fit | None:
    stmt = select(Fit).where(Fit.dataset_id == dataset_id, Fit.id == fit_id)
    return session.scalars(stmt).first()
