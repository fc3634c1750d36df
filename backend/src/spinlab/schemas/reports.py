"""Bodies of the replay route."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field


class ReplayRequest(BaseModel):
    """The JSON embedded in a report (``<script id="spinlab-replay">``), as it is."""

    model_config = ConfigDict(extra="allow")

    kind: str = Field(description="Result kind, e.g. 'spin-decay-fit'")
    inputs: dict[str, Any]


class ReplayResult(BaseModel):
    kind: str
    result: dict[str, Any]
