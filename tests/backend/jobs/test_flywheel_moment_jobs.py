"""The satellite-simulation job and the satellite Monte Carlo with the flywheel damper and an
external moment: segment by segment as in one run (the work W added up over the segments), and
the moment dispersed in the full equations."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from satellite_jobs import fitted_tau_days, run_inline
from spinlab.physics.dampers import flywheel_damper
from spinlab.physics.external_moments import external_moment
from spinlab.physics.satellite_motion import SimulationResult, simulate
from spinlab.schemas.orientation import OrientationSimulationOut
from spinlab.services.jobs import monte_carlo_job as monte_carlo
from spinlab.services.orientation import satellite_simulation_job as satellite_simulation

OMEGA0 = math.radians(0.067)
DAY = 86400.0
K_PER_DAY = 0.04
M_PER_DAY = -0.01
DAMPER = flywheel_damper(0.043, 0.02, 0.0, (0.0, 1.0, 0.0))
BASE: dict[str, Any] = {
    "lambda": 0.056,
    "omega0_deg_s": 0.067,
    "damper": {
        "type": "flywheel",
        "j_over_a": 0.043,
        "kappa1_per_s": 0.02,
        "kappa2_per_s2": 0.0,
        "axis": [0.0, 1.0, 0.0],
    },
    "external_moment": {"linear_per_day": K_PER_DAY, "constant_deg_s_per_day": M_PER_DAY},
    "omega_initial_deg_s": 0.42,
}
MOMENT = external_moment(math.radians(M_PER_DAY) / DAY, K_PER_DAY / DAY)


def test_flywheel_segments_with_a_moment_reproduce_one_long_run() -> None:
    params = satellite_simulation.SatelliteSimulationParams.model_validate(
        {**BASE, "duration_days": 1.5, "n_points": 301, "segment_revolutions": 5}
    )
    plan = satellite_simulation.plan_satellite_simulation(params, None)  # type: ignore[arg-type]
    done, result = run_inline(plan)
    si = satellite_simulation.si_inputs(params)
    run = satellite_simulation.assemble_run(si, done, plan.total)
    assert isinstance(run, SimulationResult) and run.moment == MOMENT
    whole = simulate(
        0.056, OMEGA0, DAMPER, 1.5 * DAY, omega_initial_rad_s=math.radians(0.42),
        n_samples=satellite_simulation.run_samples(301), moment=MOMENT,
    )  # fmt: skip
    assert run.omega1_rad_s[-1] == pytest.approx(whole.omega1_rad_s[-1], rel=1e-6)
    np.testing.assert_allclose(
        run.revolution_mean_omega1_rad_s, whole.revolution_mean_omega1_rad_s, rtol=1e-8
    )
    # W restarts in each segment; added up, h + E_d − W is conserved over the run.
    assert abs(whole.external_work[-1]) > 0.01 * abs(whole.jacobi[0])
    assert run.external_work[-1] == pytest.approx(float(whole.external_work[-1]), rel=1e-6)
    assert run.dissipated[-1] == pytest.approx(float(whole.dissipated[-1]), rel=1e-6)
    assert run.invariant_drift < 1e-8
    OrientationSimulationOut.model_validate(result)
    assert result["damper_type"] == "flywheel" and result["invariant_drift"] < 1e-8


def test_monte_carlo_disperses_the_moment_in_the_flywheel_full_equations() -> None:
    raw = monte_carlo.MonteCarloParams.model_validate(
        {
            "model": "satellite",
            "n_samples": 3,
            "seed": 7,
            "tau_method": "full",
            "base": {**BASE, "duration_days": 1.0, "n_points": 101},
            "dispersions": [{"parameter": "external_moment.linear_per_day", "scale": 0.01}],
        }
    )
    _, result = run_inline(monte_carlo.plan_monte_carlo(raw, None))  # type: ignore[arg-type]
    assert result["n_valid"] == 3
    k = result["parameters"]["external_moment.linear_per_day"]
    assert len(set(k)) == 3
    for i in range(3):
        sim = simulate(
            0.056, OMEGA0, DAMPER, DAY, omega_initial_rad_s=math.radians(0.42), n_samples=101,
            moment=external_moment(MOMENT.constant_over_a_rad_s2, k[i] / DAY),
        )  # fmt: skip
        tau = fitted_tau_days(sim.t_s, sim.omega1_rad_s)
        assert result["values"][i] == pytest.approx(tau, rel=1e-12)
