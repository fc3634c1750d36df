"""The satellite-simulation job and the satellite Monte Carlo with the viscous-fluid damper and an
external moment: segment by segment as in one run, the answer of ``POST /orientation/simulate``,
and the dispersion of an entry of the cavity tensor R/A."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from satellite_jobs import fitted_tau_days, run_inline
from spinlab.errors import ParameterError
from spinlab.physics.dampers import fluid_cavity_damper
from spinlab.physics.external_moments import external_moment
from spinlab.physics.fluid_damper_motion import FluidSimulationResult, simulate_fluid
from spinlab.schemas.orientation import OrientationSimulationOut, SimulationRequest
from spinlab.services.jobs import monte_carlo_job as monte_carlo
from spinlab.services.orientation import satellite_simulation_job as satellite_simulation
from spinlab.services.orientation.simulation import compute_simulation
from spinlab.settings import Settings

OMEGA0 = math.radians(0.067)
R_ENTRIES = [0.8, 1.2, 0.8, 0.2, -0.1, 0.1]  # [R₁₁, R₂₂, R₃₃, R₁₂, R₁₃, R₂₃]/A, s
R_MATRIX = np.array([[0.8, 0.2, -0.1], [0.2, 1.2, 0.1], [-0.1, 0.1, 0.8]])
K_PER_DAY = 0.04
FLUID: dict[str, Any] = {
    "lambda": 0.056,
    "omega0_deg_s": 0.067,
    "damper": {"type": "fluid", "r_over_a_s": R_ENTRIES},
    "external_moment": {"linear_per_day": K_PER_DAY},
    "omega_initial_deg_s": 0.42,
}


def test_fluid_segments_reproduce_one_long_run() -> None:
    params = satellite_simulation.SatelliteSimulationParams.model_validate(
        {**FLUID, "duration_days": 1.5, "n_points": 301, "segment_revolutions": 5}
    )
    plan = satellite_simulation.plan_satellite_simulation(params, None)  # type: ignore[arg-type]
    assert plan.total == math.ceil(1.5 * 86400.0 / (5 * 2 * math.pi / OMEGA0))
    done, result = run_inline(plan)
    si = satellite_simulation.si_inputs(params)
    run = satellite_simulation.assemble_run(si, done, plan.total)
    assert isinstance(run, FluidSimulationResult)
    n_run = satellite_simulation.run_samples(301)
    whole = simulate_fluid(
        0.056, OMEGA0, fluid_cavity_damper(R_MATRIX), 1.5 * 86400.0,
        omega_initial_rad_s=math.radians(0.42), n_samples=n_run,
        moment=external_moment(0.0, K_PER_DAY / 86400.0),
    )  # fmt: skip
    # ω₂ oscillates about 0 at the spin rate: compared against its amplitude ~ω₀
    assert run.omega2_rad_s[-1] == pytest.approx(whole.omega2_rad_s[-1], abs=1e-6 * OMEGA0)
    assert run.omega1_rad_s[-1] == pytest.approx(whole.omega1_rad_s[-1], rel=1e-6)
    for name in ("beta_rad", "delta_rad"):  # δ is ~1e-5 rad here: compared in rad
        assert getattr(run, name)[-1] == pytest.approx(getattr(whole, name)[-1], abs=1e-9)
    np.testing.assert_allclose(
        run.revolution_mean_omega1_rad_s, whole.revolution_mean_omega1_rad_s, rtol=1e-8
    )
    # The energies restart in each segment; added up, h₀ + E_d − W is conserved over the run.
    assert run.dissipated[-1] == pytest.approx(float(whole.dissipated[-1]), rel=1e-6)
    assert run.external_work[-1] == pytest.approx(float(whole.external_work[-1]), rel=1e-6)
    assert run.invariant_drift < 1e-8
    OrientationSimulationOut.model_validate(result)
    assert result["damper_type"] == "fluid" and result["segments"] == plan.total
    sync = compute_simulation(
        SimulationRequest.model_validate({**FLUID, "duration_days": 1.5, "n_points": 301}),
        Settings(),
    )
    assert result["omega1_deg_s"][-1] == pytest.approx(sync["omega1_deg_s"][-1], rel=1e-6)
    assert result["tau_exponential_days"] == sync["tau_exponential_days"]
    assert result["fitted_tau_days"] == pytest.approx(sync["fitted_tau_days"], rel=1e-3)


def test_the_job_without_the_tensor_names_it() -> None:
    params = satellite_simulation.SatelliteSimulationParams.model_validate(
        {**FLUID, "duration_days": 1.0, "damper": {"type": "fluid", "r22_plus_r33_over_a": 2.0}}
    )
    with pytest.raises(ParameterError) as info:
        satellite_simulation.plan_satellite_simulation(params, None)  # type: ignore[arg-type]
    assert info.value.extra["field"] == "params.damper.r_over_a_s"


def test_monte_carlo_disperses_an_entry_of_the_tensor_in_the_full_equations() -> None:
    raw = monte_carlo.MonteCarloParams.model_validate(
        {
            "model": "satellite",
            "n_samples": 3,
            "seed": 5,
            "tau_method": "full",
            "base": {**FLUID, "duration_days": 1.0, "n_points": 101},
            "dispersions": [
                {"parameter": "damper.r_over_a_s.1", "scale": 0.2, "relative": True},
                {"parameter": "external_moment.linear_per_day", "scale": 0.01},
            ],
        }
    )
    _, result = run_inline(monte_carlo.plan_monte_carlo(raw, None))  # type: ignore[arg-type]
    assert result["n_valid"] == 3
    r22 = result["parameters"]["damper.r_over_a_s.1"]
    k = result["parameters"]["external_moment.linear_per_day"]
    assert len(set(r22)) == 3 and all(abs(v / 1.2 - 1.0) < 1.0 for v in r22)
    for i in range(3):
        # τ of the fit (4.2) to ω₁ of the full equations of that sample, on its 101 samples
        r = R_MATRIX.copy()
        r[1, 1] = r22[i]
        sim = simulate_fluid(
            0.056, OMEGA0, fluid_cavity_damper(r), 86400.0,
            omega_initial_rad_s=math.radians(0.42), n_samples=101,
            moment=external_moment(0.0, k[i] / 86400.0),
        )  # fmt: skip
        tau = fitted_tau_days(sim.t_s, sim.omega1_rad_s)
        assert result["values"][i] == pytest.approx(tau, rel=1e-12)
        assert 1.0 / (1.0 / 8.0 + k[i]) < tau


def test_monte_carlo_dispersing_a_moment_the_base_lacks_names_it() -> None:
    base = {k: v for k, v in FLUID.items() if k != "external_moment"}
    raw = monte_carlo.MonteCarloParams.model_validate(
        {
            "model": "satellite",
            "n_samples": 2,
            "seed": 1,
            "base": {**base, "duration_days": 1.0, "n_points": 11},
            "dispersions": [{"parameter": "external_moment.linear_per_day", "scale": 0.01}],
        }
    )
    with pytest.raises(ParameterError) as info:
        monte_carlo.plan_monte_carlo(raw, None)  # type: ignore[arg-type]
    assert info.value.extra["field"] == "params.dispersions[0].parameter"
