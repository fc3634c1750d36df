"""The re-spin planner: when to spin up again so that |Ω| stays in the domain of (4.1)."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query, Request, Response
from starlette.concurrency import run_in_threadpool

from spinlab.api.computations import compute
from spinlab.api.dependencies import SessionDep, SettingsDep
from spinlab.api.problems import FIT_NOT_FOUND
from spinlab.errors import InputError
from spinlab.schemas.planning import RespinPlanOut, RespinPlanRequest
from spinlab.services.spin_decay import stored_fits
from spinlab.services.spin_decay.respin_limits import pre_check

router = APIRouter(prefix="/planning", tags=["planning"])


@router.post("/respin", response_model=RespinPlanOut, responses=FIT_NOT_FOUND)
async def plan_respin(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    request: RespinPlanRequest,
    figures: Annotated[bool, Query(description="Include plotly figure JSON")] = False,
) -> Response:
    """Spin-up dates that keep |Ω| of (4.2) inside the domain of (4.1) with a confidence.

    τ comes from a stored fit (its intervals' mean and spread, or one interval) or is given;
    the schedule, the number of spin-ups, the total Δω and the probability of leaving the
    domain between two spin-ups are evaluated by Monte Carlo over τ. The work (samples ×
    (free intervals + forecast times)) is bounded: past the limit the answer is 422 naming it.
    """
    pre_check(request)
    fit: dict[str, Any] | None = None
    if (request.dataset_id is None) != (request.fit_id is None):
        missing = "fit_id" if request.fit_id is None else "dataset_id"
        raise InputError(
            f"{missing}: a stored fit is named by dataset_id and fit_id.", field=missing
        )
    if request.dataset_id is not None and request.fit_id is not None:
        stored = await run_in_threadpool(
            stored_fits.require_fit, session, request.dataset_id, request.fit_id
        )
        fit = stored.result
    task = "spinlab.tasks.planning:respin_plan"
    return await compute(http, settings, task, request, fit, figures)
