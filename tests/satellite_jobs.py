"""What the satellite job tests share: a job's plan run in the test process, and τ of the fit
(4.2) to a simulated ω₁, the value a Monte Carlo sample of ``tau_method="full"`` reports."""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
from numpy.typing import NDArray

from spinlab.fitting.spin_decay import fit_interval
from spinlab.jobs.plan import JobPlan

DAY = 86400.0


def run_inline(plan: JobPlan) -> tuple[dict[int, Any], dict[str, Any]]:
    """Every task of ``plan`` in this process, in an order it allows; the results and combined."""
    done: dict[int, Any] = {}
    while len(done) < plan.total:
        for task in plan.ready(done):
            done[task.position] = task.fn(*task.args)
    return done, plan.combine(done)


def fitted_tau_days(t_s: NDArray[np.float64], omega1_rad_s: NDArray[np.float64]) -> float:
    """τ (days) of the fit (4.2) to ω₁(t), its warnings of a weak fit silenced."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return fit_interval(t_s, omega1_rad_s).tau_s / DAY
