"""SQLAlchemy models (typed 2.0 style) of everything Spinlab stores.

Point series are stored per interval as little-endian float64 arrays (``t_s``, ``omega_rad_s``):
a 100,000-point log is then two rows' worth of bytes instead of 100,000 rows, which keeps
ingest well inside its one-second budget on both SQLite and PostgreSQL. The original upload is
kept byte for byte next to its sha256, so nothing the analyst sent is lost.
"""

from __future__ import annotations

import uuid
from datetime import UTC, datetime
from typing import Any

from sqlalchemy import JSON, DateTime, ForeignKey, Integer, LargeBinary, String
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column, relationship


def new_id() -> str:
    return uuid.uuid4().hex


def utcnow() -> datetime:
    return datetime.now(UTC)


class Base(DeclarativeBase):
    type_annotation_map = {dict[str, Any]: JSON, datetime: DateTime(timezone=True)}


class Dataset(Base):
    __tablename__ = "datasets"

    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    name: Mapped[str] = mapped_column(String(200))
    filename: Mapped[str | None] = mapped_column(String(255))
    format: Mapped[str] = mapped_column(String(16))
    sha256: Mapped[str] = mapped_column(String(64), index=True)
    original: Mapped[bytes] = mapped_column(LargeBinary)
    n_points: Mapped[int] = mapped_column(Integer)
    ingest_options: Mapped[dict[str, Any]] = mapped_column(default=dict)
    created_at: Mapped[datetime] = mapped_column(default=utcnow)
    created_by: Mapped[str | None] = mapped_column(String(100))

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

    dataset: Mapped[Dataset] = relationship(back_populates="fits")


__all__ = ["Base", "Dataset", "Fit", "Interval"]
