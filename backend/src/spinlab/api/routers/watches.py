"""Every watched dataset at a glance: the Watch view of the dashboard reads this."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query, Request, Response

from spinlab.api.computations import run_task
from spinlab.api.dependencies import SettingsDep
from spinlab.api.reads import read
from spinlab.schemas.watches import WatchList
from spinlab.services.spin_decay import watches

router = APIRouter(tags=["datasets"])


@router.get("/watches", response_model=WatchList)
async def list_watches(
    http: Request,
    settings: SettingsDep,
    figures: Annotated[
        bool, Query(description="Include the τ trend as plotly figure JSON")
    ] = False,
) -> Response:
    """Every watched dataset: its latest forecast, the re-spin status now and its τ trend."""
    listing = await read(http, watches.list_watches)
    if figures and listing.items:
        trends = [[p.model_dump(mode="json") for p in item.tau_trend] for item in listing.items]
        charts = await run_task(http, settings, "spinlab.tasks.watches:tau_trend_figures", trends)
        listing = listing.model_copy(
            update={
                "items": [
                    item.model_copy(update={"tau_trend_figure": chart})
                    for item, chart in zip(listing.items, charts, strict=True)
                ]
            }
        )
    return Response(listing.model_dump_json(), media_type="application/json")
