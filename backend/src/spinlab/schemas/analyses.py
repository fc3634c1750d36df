"""Request and response bodies of stored analyses (``/api/v1/analyses``)."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from spinlab.schemas.common import FigureJSON

AnalysisKind = Literal["orientation-simulation", "decay-law", "coaxial-simulation", "design-map"]
#: The kind of a succeeded job as an entry of the list of analyses: ``job:<job kind>``.
JobEntryKind = Literal["job:design-map", "job:satellite-simulation", "job:monte-carlo", "job:refit"]


class AnalysisCreate(BaseModel):
    """A computation to run and store: its kind and the body of its synchronous route.

    ``inputs`` is the body of ``POST /orientation/simulate`` (orientation-simulation),
    ``/orientation/decay-law`` (decay-law), ``/coaxial/simulate`` (coaxial-simulation) or
    ``/coaxial/design-map`` (design-map), with the same bounds.
    """

    model_config = ConfigDict(extra="forbid")

    kind: AnalysisKind
    name: str = Field(min_length=1, max_length=200, description="What the analyst calls it")
    inputs: dict[str, Any] = Field(default_factory=dict)


class AnalysisSummary(BaseModel):
    id: str
    kind: AnalysisKind
    name: str
    spinlab_version: str
    created_at: datetime
    created_by: str | None = Field(description="Name of the token that stored it")


class AnalysisOut(AnalysisSummary):
    inputs: dict[str, Any] = Field(description="The inputs as validated (defaults filled in)")
    result: dict[str, Any] = Field(description="The answer of the kind's synchronous route")
    figures: dict[str, FigureJSON] | None = None


class EntryLinks(BaseModel):
    """Where an entry of the list is read, reported and shown."""

    api: str = Field(description="The stored analysis or job, in this API")
    report: str = Field(description="Its self-contained HTML report")
    dashboard: str | None = Field(
        description="The dashboard's address of the view showing it (a hash of `/`), if any"
    )


class AnalysisListItem(BaseModel):
    """A stored analysis, or a succeeded job (kind ``job:<job kind>``, with ``job_id``)."""

    id: str
    kind: AnalysisKind | JobEntryKind
    name: str
    spinlab_version: str | None = Field(description="None for a job")
    created_at: datetime = Field(description="When the result was stored (a job: finished)")
    created_by: str | None = Field(description="Name of the token that stored or submitted it")
    job_id: str | None = Field(default=None, description="The job's id, for a job entry")
    links: EntryLinks


class AnalysisList(BaseModel):
    items: list[AnalysisListItem] = Field(description="Newest first, without results")
    total: int
