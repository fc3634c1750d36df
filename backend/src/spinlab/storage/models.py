"""SQLAlchemy models (typed 2.0 style) of everything Spinlab stores.

Point series are stored per interval as little-endian float64 arrays (``t_s``, ``omega_rad_s``):
a 100,000-point log is then two rows' worth of bytes instead of 100,000 rows, which keeps
ingest well inside its one-second budget on both SQLite and PostgreSQL. The original upload is
kept byte for byte next to its sha256, so nothing the analyst sent is lost.
"""

from __future__ import annotations

import uuid
from datetime import UTC, datetime
from typing import Any, ClassVar

from sqlalchemy import (
    JSON,
    DateTime,
    Float,
    ForeignKey,
    Integer,
    LargeBinary,
    String,
    Text,
    TypeDecorator,
    UniqueConstraint,
)
from sqlalchemy.engine import Dialect
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship


def new_id() -> str:
    return uuid.uuid4().hex


def utcnow() -> datetime:
    return datetime.now(UTC)


class UTCDateTime(TypeDecorator[datetime]):
    """Timestamps stored in UTC and always read back time-zone aware.

    PostgreSQL keeps the offset; SQLite has no time-zone type and returns naive values,
    which would leave the API's date-times without an offset.
    """

    impl = DateTime(timezone=True)
    cache_ok = True

    def process_bind_param(self, value: datetime | None, dialect: Dialect) -> datetime | None:
        if value is not None and value.tzinfo is not None:
            value = value.astimezone(UTC)
        return value

    def process_result_value(self, value: datetime | None, dialect: Dialect) -> datetime | None:
        if value is not None and value.tzinfo is None:
            value = value.replace(tzinfo=UTC)
        return value


class Base(DeclarativeBase):
    type_annotation_map: ClassVar[dict[Any, Any]] = {
        dict[str, Any]: JSON,
        datetime: UTCDateTime(),
    }


class Dataset(Base):
    __tablename__ = "datasets"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    name: Mapped[str] = mapped_column(String(200))
    filename: Mapped[str | None] = mapped_column(String(255))
    format: Mapped[str] = mapped_column(String(16))
    sha256: Mapped[str] = mapped_column(String(64), index=True)
    # Up to the upload limit: read only by the routes that send it back.
    original: Mapped[bytes] = mapped_column(LargeBinary, deferred=True)
    n_points: Mapped[int] = mapped_column(Integer)
    ingest_options: Mapped[dict[str, Any]] = mapped_column(default=dict)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    created_by: Mapped[str | None] = mapped_column(String(100))
    # The latest revision: 1 is the upload, each append adds one (see DatasetRevision).
    revision: Mapped[int] = mapped_column(Integer, default=1, server_default="1")

    intervals: Mapped[list[Interval]] = relationship(
        back_populates="dataset",
        cascade="all, delete-orphan",
        order_by="Interval.position",
        passive_deletes=True,
    )
    fits: Mapped[list[Fit]] = relationship(
        back_populates="dataset",
        cascade="all, delete-orphan",
        order_by="Fit.created_at",
        passive_deletes=True,
    )


class Interval(Base):
    __tablename__ = "intervals"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    dataset_id: Mapped[str] = mapped_column(
        ForeignKey("datasets.id", ondelete="CASCADE"), index=True
    )
    position: Mapped[int] = mapped_column(Integer)
    label: Mapped[str] = mapped_column(String(200))
    t0: Mapped[datetime | None] = mapped_column()
    start_offset_s: Mapped[float] = mapped_column(default=0.0)
    n_points: Mapped[int] = mapped_column(Integer)
    t_s: Mapped[bytes] = mapped_column(LargeBinary)
    omega_rad_s: Mapped[bytes] = mapped_column(LargeBinary)
    # The revision that created the interval; an append may only extend the last interval.
    revision: Mapped[int] = mapped_column(Integer, default=1, server_default="1")

    dataset: Mapped[Dataset] = relationship(back_populates="intervals")


class Fit(Base):
    __tablename__ = "fits"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    dataset_id: Mapped[str] = mapped_column(
        ForeignKey("datasets.id", ondelete="CASCADE"), index=True
    )
    options: Mapped[dict[str, Any]] = mapped_column()
    result: Mapped[dict[str, Any]] = mapped_column()
    spinlab_version: Mapped[str] = mapped_column(String(40))
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    created_by: Mapped[str | None] = mapped_column(String(100))
    # The dataset revision whose points the fit used.
    revision: Mapped[int] = mapped_column(Integer, default=1, server_default="1")

    dataset: Mapped[Dataset] = relationship(back_populates="fits")


class DatasetRevision(Base):
    """One state of a dataset: revision 1 is the upload, every append adds the next.

    The state after a revision is the intervals created up to it, the last of them cut to
    ``last_interval_n_points``: an append never changes stored points, it only adds intervals
    or extends the last one, so a prefix of the stored series is exactly the earlier state.
    """

    __tablename__ = "dataset_revisions"
    __table_args__ = (UniqueConstraint("dataset_id", "idempotency_key"),)

    dataset_id: Mapped[str] = mapped_column(
        ForeignKey("datasets.id", ondelete="CASCADE"), primary_key=True
    )
    revision: Mapped[int] = mapped_column(Integer, primary_key=True)
    sha256: Mapped[str] = mapped_column(String(64))
    format: Mapped[str] = mapped_column(String(16))
    # The bytes of the append; NULL for revision 1, whose bytes are the dataset's ``original``.
    original: Mapped[bytes | None] = mapped_column(LargeBinary, deferred=True)
    n_points_added: Mapped[int] = mapped_column(Integer)
    n_points: Mapped[int] = mapped_column(Integer)
    n_intervals: Mapped[int] = mapped_column(Integer)
    last_interval_n_points: Mapped[int] = mapped_column(Integer)
    idempotency_key: Mapped[str | None] = mapped_column(String(200))
    # The answer the append got, sent again to a retry with the same idempotency key.
    answer: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    created_by: Mapped[str | None] = mapped_column(String(100))


class Event(Base):
    """Something other tools may follow (``GET /api/v1/events``), written in the transaction
    of what it reports, so that an event exists exactly when its change does; ``seq``, its
    place in the stream (the SSE ``id``), is given after that transaction has committed
    (:mod:`spinlab.storage.events`)."""

    __tablename__ = "events"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    seq: Mapped[int | None] = mapped_column(Integer, index=True, unique=True)
    kind: Mapped[str] = mapped_column(String(40))
    # not a foreign key: the events of a deleted dataset stay in the stream
    dataset_id: Mapped[str | None] = mapped_column(String(32))
    data: Mapped[dict[str, Any]] = mapped_column()
    created_at: Mapped[datetime] = mapped_column(default=utcnow)


class DatasetWatch(Base):
    """A watched dataset: its current interval is refitted and forecast after each append."""

    __tablename__ = "dataset_watches"

    dataset_id: Mapped[str] = mapped_column(
        ForeignKey("datasets.id", ondelete="CASCADE"), primary_key=True
    )
    options: Mapped[dict[str, Any]] = mapped_column()
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    created_by: Mapped[str | None] = mapped_column(String(100))


class WatchForecast(Base):
    """One refit of a watched dataset's current interval and the forecast it gives."""

    __tablename__ = "watch_forecasts"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    dataset_id: Mapped[str] = mapped_column(
        ForeignKey("datasets.id", ondelete="CASCADE"), index=True
    )
    revision: Mapped[int] = mapped_column(Integer)
    interval_label: Mapped[str] = mapped_column(String(200))
    interval_position: Mapped[int] = mapped_column(Integer)
    last_measurement_at: Mapped[datetime] = mapped_column()
    tau_days: Mapped[float | None] = mapped_column(Float)
    omega1_deg_s: Mapped[float | None] = mapped_column(Float)
    respin_due_at: Mapped[datetime | None] = mapped_column()
    result: Mapped[dict[str, Any]] = mapped_column()
    created_at: Mapped[datetime] = mapped_column(default=utcnow)


class Job(Base):
    """A long computation run by the job runner (local pool or Dask distributed)."""

    __tablename__ = "jobs"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    kind: Mapped[str] = mapped_column(String(40), index=True)
    # The analyst's name for the job, shown wherever the job is listed (None: unnamed).
    name: Mapped[str | None] = mapped_column(String(100))
    params: Mapped[dict[str, Any]] = mapped_column()
    status: Mapped[str] = mapped_column(String(16), index=True, default="queued")
    progress_done: Mapped[int] = mapped_column(Integer, default=0)
    progress_total: Mapped[int] = mapped_column(Integer, default=0)
    error: Mapped[str | None] = mapped_column(Text)
    result: Mapped[dict[str, Any] | None] = mapped_column(JSON)
    cancel_requested: Mapped[bool] = mapped_column(default=False)
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    runner_id: Mapped[str | None] = mapped_column(String(64))
    heartbeat_at: Mapped[datetime | None] = mapped_column()
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    started_at: Mapped[datetime | None] = mapped_column()
    finished_at: Mapped[datetime | None] = mapped_column()
    created_by: Mapped[str | None] = mapped_column(String(100))
    # The submitting token's id: the per-token job cap counts by it, since names need not be
    # unique. NULL for jobs from before it was recorded whose name no single token had.
    created_by_token_id: Mapped[str | None] = mapped_column(String(32), index=True)
    # Start of the current attempt and the progress it began with (a resumed job starts with
    # the chunks its earlier attempts stored): the time-left estimate uses this attempt's rate.
    run_started_at: Mapped[datetime | None] = mapped_column()
    run_done_start: Mapped[int] = mapped_column(Integer, default=0)


class ApiToken(Base):
    """A bearer token: only its sha256 is stored; the token itself is shown once."""

    __tablename__ = "api_tokens"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    name: Mapped[str] = mapped_column(String(100))
    role: Mapped[str] = mapped_column(String(16))
    token_sha256: Mapped[str] = mapped_column(String(64), unique=True)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    revoked_at: Mapped[datetime | None] = mapped_column()
    last_used_at: Mapped[datetime | None] = mapped_column()


class Analysis(Base):
    """A stored result of a stateless computation (a simulation, a decay law, a design map):
    its inputs as given and its result as the synchronous route answers it."""

    __tablename__ = "analyses"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    kind: Mapped[str] = mapped_column(String(40), index=True)
    name: Mapped[str] = mapped_column(String(200))
    inputs: Mapped[dict[str, Any]] = mapped_column()
    result: Mapped[dict[str, Any]] = mapped_column()
    spinlab_version: Mapped[str] = mapped_column(String(40))
    created_at: Mapped[datetime] = mapped_column(default=utcnow, index=True)
    created_by: Mapped[str | None] = mapped_column(String(100))
