"""Schema pieces shared by several routers."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import Query
from pydantic import BaseModel, ConfigDict

#: Largest page of a list route, and the largest offset: a bound that keeps the SQL LIMIT and
#: OFFSET inside a 64-bit integer on every database (9223372036854775808 answered 500).
MAX_PAGE = 1000
MAX_OFFSET = 1_000_000_000

Limit = Annotated[int, Query(ge=1, le=MAX_PAGE, description=f"Items per page (1 to {MAX_PAGE})")]
Offset = Annotated[
    int, Query(ge=0, le=MAX_OFFSET, description=f"Items to skip (0 to {MAX_OFFSET:,})")
]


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
