"""Bodies of the append and revision routes of a dataset."""

from __future__ import annotations

from datetime import datetime

from pydantic import BaseModel, Field

from spinlab.schemas.datasets import IntervalOut


class AppendOut(BaseModel):
    dataset_id: str
    revision: int = Field(description="The revision this append created")
    sha256: str = Field(description="sha256 of the appended bytes, hex")
    format: str
    n_points_added: int
    n_points: int = Field(description="Points of the dataset after the append")
    extended_interval: str | None = Field(
        description="Label of the interval the first rows extended; null when they started a "
        "new interval (a spin-up or a long gap at the junction)"
    )
    new_intervals: list[str] = Field(description="Labels of the intervals the rows started")
    intervals: list[IntervalOut]
    refit_job_id: str | None = Field(
        None,
        description="A watched dataset whose current interval holds watch_refit_job_min_points "
        "points or more is refitted by this watch-refit job (GET /api/v1/jobs/{id}), which "
        "stores the forecast when it finishes; null when the refit was done before the answer, "
        "the dataset is not watched, or the answer is a replay",
    )


class RevisionOut(BaseModel):
    revision: int
    sha256: str = Field(description="sha256 of the bytes of this revision (the upload for 1)")
    format: str
    n_points_added: int
    n_points: int = Field(description="Points of the dataset at this revision")
    n_intervals: int
    created_at: datetime
    created_by: str | None


class RevisionList(BaseModel):
    items: list[RevisionOut]
