"""Request and response bodies of the job routes."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

JobStatus = Literal["queued", "running", "succeeded", "failed", "cancelled"]
SubmittedKindName = Literal["design-map", "satellite-simulation", "monte-carlo", "refit"]
"""The kinds a client may submit."""
JobKindName = Literal["design-map", "satellite-simulation", "monte-carlo", "refit", "watch-refit"]
"""Every kind a job may have: ``watch-refit`` jobs are queued by appends to a watched dataset
whose current interval is large."""
JOB_NAME_MAX = 100


class JobCreate(BaseModel):
    """A job to queue: its kind and the kind's parameters (``GET /jobs/kinds`` lists them)."""

    model_config = ConfigDict(extra="forbid")

    kind: SubmittedKindName
    name: str | None = Field(
        None,
        min_length=1,
        max_length=JOB_NAME_MAX,
        description="The analyst's name for the job (one line), shown wherever it is listed",
    )
    params: dict[str, Any] = Field(default_factory=dict)

    @field_validator("name")
    @classmethod
    def _one_line(cls, name: str | None) -> str | None:
        if name is None:
            return None
        if any(ord(ch) < 32 or ord(ch) == 127 for ch in name):
            raise ValueError("a job name is one line of text, without control characters")
        stripped = name.strip()
        if not stripped:
            raise ValueError("a job name needs at least one character that is not a space")
        return stripped


class JobAccepted(BaseModel):
    """The queued job; poll ``GET /api/v1/jobs/{id}`` for its progress."""

    id: str
    kind: JobKindName
    name: str | None = Field(description="The analyst's name for the job, or null")
    status: JobStatus


class JobProgress(BaseModel):
    done: int = Field(description="Chunks finished")
    total: int = Field(description="Chunks in the job")


class JobOut(BaseModel):
    """A job's state. ``result`` is set once it succeeded; ``error`` says why it failed."""

    id: str
    kind: JobKindName
    name: str | None = Field(description="The analyst's name for the job, or null")
    status: JobStatus
    progress: JobProgress
    eta_s: float | None = Field(
        description="Estimated seconds left (running jobs, from the current attempt's rate)"
    )
    error: str | None
    result: dict[str, Any] | None = Field(
        description="The kind's result; null unless succeeded (or omitted with ?result=false)"
    )
    params: dict[str, Any] = Field(description="The parameters as validated and stored")
    cancel_requested: bool
    attempts: int = Field(description="Times a runner started the job (> 1 after a recovery)")
    created_by: str | None = Field(description="Name of the token that submitted the job")
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None


class JobList(BaseModel):
    items: list[JobOut] = Field(description="Newest first, without results")
    total: int


class JobKindOut(BaseModel):
    kind: SubmittedKindName
    summary: str
    params_schema: dict[str, Any] = Field(description="JSON Schema of the kind's params")


class JobKindList(BaseModel):
    items: list[JobKindOut]
