"""Request and response bodies of the dataset routes."""

from __future__ import annotations

from datetime import datetime

from pydantic import BaseModel, Field


class IntervalPoints(BaseModel):
    t_days: list[float] = Field(description="Days since the interval's first sample")
    omega1_deg_s: list[float]


class IntervalOut(BaseModel):
    label: str
    t0: datetime | None = Field(description="Date of the interval's first sample, if known")
    n_points: int
    start_offset_days: float = Field(
        0.0, description="Log time of the interval's first sample (auto-split logs)"
    )


class IntervalWithPoints(IntervalOut):
    points: IntervalPoints


class DatasetOut(BaseModel):
    id: str
    name: str
    filename: str | None
    format: str
    sha256: str = Field(description="sha256 of the uploaded bytes, hex")
    n_points: int
    created_at: datetime
    revision: int = Field(
        1, description="The revision shown: 1 is the upload, each append adds one"
    )
    intervals: list[IntervalOut]


class DatasetDetail(DatasetOut):
    intervals: list[IntervalWithPoints]  # type: ignore[assignment]


class DatasetList(BaseModel):
    items: list[DatasetOut]
    total: int
