"""The re-spin planner (``POST /api/v1/planning/respin``)."""

from __future__ import annotations

from typing import Any

from spinlab.schemas.planning import RespinPlanRequest
from spinlab.services.spin_decay import respin_planning
from spinlab.tasks.answers import json_bytes


def respin_plan(request: RespinPlanRequest, fit: dict[str, Any] | None, figures: bool) -> bytes:
    return json_bytes(respin_planning.plan(request, fit, figures=figures))
