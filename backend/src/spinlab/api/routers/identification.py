"""Damper identification: the damper parameter whose averaged law reproduces a fitted τ."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, Request, Response
from starlette.concurrency import run_in_threadpool

from spinlab.api.computations import compute
from spinlab.api.dependencies import SessionDep, SettingsDep
from spinlab.api.problems import FIT_NOT_FOUND
from spinlab.errors import InputError
from spinlab.schemas.identification import IdentifyOut, IdentifyRequest
from spinlab.services.spin_decay import stored_fits

router = APIRouter(prefix="/orientation", tags=["orientation"])


@router.post("/identify", response_model=IdentifyOut, responses=FIT_NOT_FOUND)
async def identify_damper(
    http: Request, session: SessionDep, settings: SettingsDep, request: IdentifyRequest
) -> Response:
    """The one damper parameter left free (fluid: (R₂₂ + R₃₃)/A; flywheel: J/A, κ₁ or κ₂)
    that reproduces a fitted τ through the averaged law (2.8)/(2.9), with the interval
    propagated from τ's.

    From a stored fit the value is refined against fits of (4.2) to the law at the fit's own
    times (a flywheel's weak-friction κ₁ can take seconds; the synchronous budget applies);
    from a given τ the closed form (3.1)/(3.3) averaged over the measured rates is inverted.
    """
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
    return await compute(http, settings, "spinlab.tasks.identification:identify", request, fit)
