"""Schema pieces shared by several routers."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict


class Problem(BaseModel):
    """An RFC 9457 problem detail, with Spinlab's extension members."""

    model_config = ConfigDict(extra="allow")

    type: str
    title: str
    status: int
    detail: str
    field: str | None = None
    line: int | None = None
    column: str | None = None
    limit: str | None = None


FigureJSON = dict[str, Any]
"""A plotly figure as JSON (``{"data": [...], "layout": {...}}``), built on the server."""
