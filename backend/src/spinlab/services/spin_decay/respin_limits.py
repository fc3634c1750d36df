"""The bound on the work of one synchronous re-spin plan, checked in the API process before the
plan is handed to a worker, and again in the worker once the number of spin-ups is known.

The work is counted in sample-steps, samples × (free intervals + forecast times)
(``RespinPlan.sample_steps`` of :mod:`spinlab.fitting.respin_plan`), about 20–30 ns each.
"""

from __future__ import annotations

from spinlab.errors import LimitExceeded
from spinlab.schemas.planning import RespinPlanRequest

#: Sample-steps of one synchronous plan: ≈ 1–2 s of a worker.
MAX_SYNC_SAMPLE_STEPS = 60_000_000
LIMIT_NAME = "max_sync_respin_sample_steps"


def over_limit(steps: float) -> LimitExceeded:
    """The 422 of a plan whose work would exceed :data:`MAX_SYNC_SAMPLE_STEPS`."""
    return LimitExceeded(
        f"The plan would take {steps:.3g} sample-steps (samples × (free intervals + forecast "
        f"times)), above the limit of {MAX_SYNC_SAMPLE_STEPS:g} ({LIMIT_NAME}) for a "
        "synchronous request. Use fewer n_samples or n_forecast, or a shorter horizon.",
        limit=LIMIT_NAME,
        maximum=MAX_SYNC_SAMPLE_STEPS,
        value=steps,
        field="n_samples",
    )


def pre_check(request: RespinPlanRequest) -> None:
    """The bound known before anything is drawn: samples × (forecast times + 2)."""
    steps = request.n_samples * (request.n_forecast + 2)
    if steps > MAX_SYNC_SAMPLE_STEPS:
        raise over_limit(steps)
