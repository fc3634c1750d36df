"""The job kinds computed chunk by chunk agree with the numerics run in one piece."""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from typing import Any

import numpy as np
import pytest

from spinlab.errors import ParameterError
from spinlab.fitting.spin_decay import fit_interval
from spinlab.jobs.plan import JobPlan
from spinlab.physics.averaged_decay import decay_law
from spinlab.physics.coaxial_design_map import Candidate, compute_design_map
from spinlab.physics.coaxial_ensemble import integrate_ensemble
from spinlab.physics.coaxial_params import coaxial_parameters
from spinlab.physics.coaxial_presets import PAPER_DELTA_A_RANGE, PAPER_DELTA_C_RANGE, paper_example
from spinlab.physics.dampers import flywheel_damper
from spinlab.physics.satellite_motion import simulate
from spinlab.schemas.orientation import OrientationSimulationOut, SimulationRequest
from spinlab.services.coaxial import design_map_job as design_map
from spinlab.services.jobs import monte_carlo_job as monte_carlo
from spinlab.services.orientation import satellite_simulation_job as satellite_simulation
from spinlab.services.orientation.simulation import compute_simulation
from spinlab.settings import Settings

SATELLITE: dict[str, Any] = {
    "lambda": 0.056,
    "omega0_deg_s": 0.067,
    "damper": {"type": "flywheel", "j_over_a": 0.02, "kappa1_per_s": 0.008,
               "kappa2_per_s2": 2e-5, "axis": [0.0, 0.6, 0.8]},
    "omega_initial_deg_s": 0.42,
}  # fmt: skip
DAMPER = flywheel_damper(0.02, 0.008, 2e-5, (0.0, 0.6, 0.8))
OMEGA0 = math.radians(0.067)


def run_inline(plan: JobPlan) -> dict[str, Any]:
    """Every chunk in order, in this process, as a runner with one worker would."""
    done: dict[int, Any] = {}
    while len(done) < plan.total:
        ready = plan.ready(done)
        assert ready, "a plan must always have a ready chunk until it is complete"
        for task in ready:
            done[task.position] = task.fn(*task.args)
    return plan.combine(done)


@pytest.mark.parametrize(
    ("n_a", "n_c", "cells"),
    [(2, 2, 4), (7, 9, 16), (5, 40, 64), (3, 3, 4), (128, 128, 410), (256, 256, 1639),
     (300, 40, 4096), (3, 200, 300), (65, 64, 256)],
)  # fmt: skip
def test_tiles_cover_the_grid_once_and_are_at_least_two_by_two(
    n_a: int, n_c: int, cells: int
) -> None:
    seen = np.zeros((n_a, n_c), dtype=int)
    for r0, r1, c0, c1 in design_map.tiles(n_a, n_c, cells):
        assert r1 - r0 >= 2 and c1 - c0 >= 2
        seen[r0:r1, c0:c1] += 1
    assert np.all(seen == 1)


@pytest.mark.parametrize(("n_a", "n_c", "cells"), [(128, 128, 410), (256, 256, 1639),
                                                   (512, 128, 4096), (90, 90, 256)])  # fmt: skip
def test_the_first_chunk_of_a_large_map_is_small(n_a: int, n_c: int, cells: int) -> None:
    """The page shows the first progress and a time left within seconds of submitting."""
    spans = design_map.tiles(n_a, n_c, cells)
    r0, r1, c0, c1 = spans[0]
    assert (r1 - r0) * (c1 - c0) <= max(design_map.FIRST_CHUNK_CELLS, 2 * n_c)
    assert max((b - a) * (d - c) for a, b, c, d in spans) <= max(cells, 2 * n_c) + n_c


def test_design_map_job_matches_the_map_computed_in_one_piece() -> None:
    cands = [{"label": "A", "delta_a": 0.3, "delta_c": 0.25}, {"label": "G", "delta_a": 0.9,
              "delta_c": 0.02}]  # fmt: skip
    raw = design_map.DesignMapParams(n_a=7, n_c=9, cells_per_chunk=8, candidates=cands)
    plan = design_map.plan_design_map(raw, None)  # type: ignore[arg-type]
    assert plan.total == len(design_map.tiles(7, 9, 8)) + 1
    result = run_inline(plan)
    ref = compute_design_map(
        paper_example(), PAPER_DELTA_A_RANGE, PAPER_DELTA_C_RANGE, 7, 9,
        candidates=[Candidate(c["label"], c["delta_a"], c["delta_c"]) for c in cands],
    )  # fmt: skip
    grid = result["grid"]
    np.testing.assert_allclose(np.array(grid["metric_full"]), ref.metric_full, rtol=1e-9,
                               atol=1e-15)  # fmt: skip
    np.testing.assert_allclose(
        np.array(grid["metric_averaged"]), ref.metric_averaged, rtol=1e-12, atol=1e-15
    )
    np.testing.assert_array_equal(grid["delta_a"], ref.delta_a)
    np.testing.assert_allclose(np.array(grid["criterion"]), ref.criterion, rtol=1e-15)
    np.testing.assert_array_equal(np.array(grid["region"]), ref.region)
    assert result["constant_inertia"]["metric_full"] == pytest.approx(
        ref.constant_inertia_full, rel=1e-12
    )
    assert result["line"]["delta_a"] == pytest.approx(list(ref.line_delta_a), rel=1e-15)
    assert [c["label"] for c in result["candidates"]] == [c.label for c in ref.candidates]
    assert result["k"] == pytest.approx(ref.k, rel=1e-15)
    assert result["success"] and result["n_failed_cells"] == 0


def test_design_map_rejects_a_range_beyond_the_initial_inertia_naming_the_field() -> None:
    raw = design_map.DesignMapParams(n_a=4, n_c=4, delta_c_range=(0.0, 2.0))
    with pytest.raises(ParameterError) as info:
        design_map.plan_design_map(raw, None)  # type: ignore[arg-type]
    assert info.value.extra["field"] == "params.delta_c_range"


def test_satellite_segments_reproduce_one_long_run() -> None:
    params = satellite_simulation.SatelliteSimulationParams.model_validate(
        {**SATELLITE, "duration_days": 2.0, "n_points": 401, "segment_revolutions": 7}
    )
    plan = satellite_simulation.plan_satellite_simulation(params, None)  # type: ignore[arg-type]
    duration = 2 * 86400.0
    assert plan.total == math.ceil(duration / (7 * 2 * math.pi / OMEGA0))
    done: dict[int, Any] = {}
    while len(done) < plan.total:
        for task in plan.ready(done):
            done[task.position] = task.fn(*task.args)
    si = satellite_simulation.si_inputs(params)
    run = satellite_simulation.assemble_run(si, done, plan.total)
    n_run = satellite_simulation.run_samples(401)
    assert run.t_s.size == n_run and run.t_s[-1] == pytest.approx(duration, rel=1e-12)
    whole = simulate(0.056, OMEGA0, DAMPER, duration, omega_initial_rad_s=math.radians(0.42),
                     n_samples=n_run)  # fmt: skip
    for name in ("omega1_rad_s", "omega2_rad_s", "omega3_rad_s", "q_rad", "beta_rad"):
        assert getattr(run, name)[-1] == pytest.approx(getattr(whole, name)[-1], rel=1e-6,
                                                       abs=1e-12)  # fmt: skip
    # Segments hold whole revolutions: the per-revolution means are those of the whole run.
    np.testing.assert_allclose(
        run.revolution_mean_omega1_rad_s, whole.revolution_mean_omega1_rad_s, rtol=1e-7
    )
    np.testing.assert_allclose(run.revolution_mid_s, whole.revolution_mid_s, rtol=1e-12)
    assert run.invariant_drift < 1e-7
    assert run.dissipated[-1] == pytest.approx(float(whole.dissipated[-1]), rel=1e-6)
    # The answer is that of POST /orientation/simulate, with the same decay time.
    result = plan.combine(done)
    OrientationSimulationOut.model_validate(result)
    assert len(result["t_days"]) == 401 and result["segments"] == plan.total
    sync = compute_simulation(
        SimulationRequest.model_validate({**SATELLITE, "duration_days": 2.0, "n_points": 401}),
        Settings(),
    )
    assert result["fitted_tau_days"] == pytest.approx(sync["fitted_tau_days"], rel=1e-3)
    assert result["omega1_deg_s"][-1] == pytest.approx(sync["omega1_deg_s"][-1], rel=1e-6)


def test_satellite_simulation_may_run_past_the_synchronous_limit() -> None:
    # As the synchronous route: beyond the limit the run passes the largest resonance, and the
    # answer lays it beside (2.8) through the resonances. Planning runs nothing.
    params = satellite_simulation.SatelliteSimulationParams.model_validate(
        {**SATELLITE, "duration_days": 60.0}
    )
    plan = satellite_simulation.plan_satellite_simulation(params, None)  # type: ignore[arg-type]
    # 964.8 orbits in segments of ⌈964.8/50⌉ = 20: 48 whole segments and a shorter last one
    assert plan.total == 49


def _mc(**kw: Any) -> monte_carlo.MonteCarloParams:
    return monte_carlo.MonteCarloParams.model_validate(kw)


def test_coaxial_monte_carlo_values_are_those_of_each_drawn_sample() -> None:
    raw = _mc(
        model="coaxial", n_samples=12, seed=7, metric="max_theta", samples_per_chunk=5,
        dispersions=[
            {"parameter": "a1", "scale": 0.02, "relative": True},
            {"parameter": "gamma0_rad", "distribution": "uniform", "scale": 0.02},
        ],
    )  # fmt: skip
    plan = monte_carlo.plan_monte_carlo(raw, None)  # type: ignore[arg-type]
    assert plan.total == 3
    result = run_inline(plan)
    assert result["n_invalid"] == 0 and result["n_valid"] == 12
    for i in (0, 11):
        inputs = {**paper_example().__dict__}
        a1 = result["parameters"]["a1"][i]
        gamma0 = result["parameters"]["gamma0_rad"][i]
        params = coaxial_parameters(
            a1=a1, a2=2.5, c1=0.9, c2=0.3, delta_a=0.0, delta_c=0.0, burn_time_s=25.0,
            sigma0_rad_s=20.0, gamma0_rad=gamma0, psi0_rad=0.1, transverse_rate_rad_s=1.1,
        )  # fmt: skip
        assert inputs["a1"] == 2.5  # the nominal is the paper's example
        ens = integrate_ensemble(params, [0.0], [0.0])
        assert result["values"][i] == pytest.approx(float(ens.max_theta[0]), rel=1e-12)
    values = np.array(result["values"])
    for p in ("5", "50", "95"):
        assert result["percentiles"][p] == pytest.approx(np.percentile(values, float(p)), rel=1e-14)
    assert sum(result["histogram"]["counts"]) == 12
    again = run_inline(monte_carlo.plan_monte_carlo(raw, None))  # type: ignore[arg-type]
    assert again["values"] == result["values"]  # the seed fixes the study
    spread = np.array(result["parameters"]["gamma0_rad"])
    assert np.all(np.abs(spread - 0.1) <= 0.02)


def test_monte_carlo_reports_invalid_samples_with_their_reason() -> None:
    raw = _mc(model="coaxial", n_samples=40, seed=3,
              dispersions=[{"parameter": "c1", "scale": 1.0}])  # fmt: skip
    result = run_inline(monte_carlo.plan_monte_carlo(raw, None))  # type: ignore[arg-type]
    negative = sum(1 for c in result["parameters"]["c1"] if c <= 0)
    assert negative > 0
    assert result["n_invalid"] >= negative
    assert result["n_valid"] + result["n_invalid"] == 40
    assert any("c1" in item["reason"] for item in result["invalid"])
    assert all(result["values"][item["sample"]] is None for item in result["invalid"])


def test_satellite_monte_carlo_gives_tau_of_the_averaged_law() -> None:
    raw = _mc(
        model="satellite", n_samples=4, seed=11, tau_method="averaged",
        base={**SATELLITE, "duration_days": 4.0, "n_points": 50},
        dispersions=[{"parameter": "damper.kappa1_per_s", "scale": 0.1, "relative": True}],
    )  # fmt: skip
    result = run_inline(monte_carlo.plan_monte_carlo(raw, None))  # type: ignore[arg-type]
    assert result["quantity"] == "tau" and result["unit"] == "day"
    assert result["n_valid"] == 4
    kappa1 = result["parameters"]["damper.kappa1_per_s"][2]
    damper = flywheel_damper(0.02, kappa1, 2e-5, (0.0, 0.6, 0.8))
    t = np.linspace(0.0, 4 * 86400.0, 50)
    law = decay_law(0.056, OMEGA0, damper, math.radians(0.42), t)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        expected = fit_interval(t, law.omega_rad_s).tau_s / 86400.0
    assert result["values"][2] == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize(
    ("params", "field"),
    [
        ({"model": "coaxial", "dispersions": [{"parameter": "lam", "scale": 0.1}]},
         "params.dispersions[0].parameter"),
        ({"model": "coaxial", "base": {"a1": -1.0}, "dispersions": [{"parameter": "a1",
          "scale": 0.1}]}, "params.base.a1"),
        ({"model": "satellite", "base": {"lambda": 0.5}, "dispersions": [{"parameter":
          "lambda", "scale": 0.1}]}, "params.base.omega0_deg_s"),
        ({"model": "satellite", "base": {**SATELLITE, "duration_days": 60.0}, "dispersions": [
          {"parameter": "lambda", "scale": 0.01}]}, "params.base.duration_days"),
    ],
)  # fmt: skip
def test_monte_carlo_bad_parameters_name_the_field(params: Mapping[str, Any], field: str) -> None:
    with pytest.raises(ParameterError) as info:
        monte_carlo.plan_monte_carlo(_mc(**params), None)  # type: ignore[arg-type]
    assert info.value.extra["field"] == field
