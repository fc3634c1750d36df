"""The re-spin planner on the Salyut-7 example and against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.stats import truncnorm

from spinlab.examples import salyut7
from spinlab.fitting.decay_forecast import (
    TAU_NORMAL,
    decay_parameter_samples,
    tau_samples,
)
from spinlab.fitting.respin_plan import (
    TAU_COMMON,
    TAU_PER_INTERVAL,
    RespinPlan,
    plan_respins,
)
from spinlab.fitting.spin_decay import fit_interval
from spinlab.fitting.tau_summary import summarize_taus
from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.applicability import applicability_domain

DAY = 86_400.0
DEG = math.pi / 180.0
M = 100_000
RESTORED = 0.44 * DEG
HORIZON = 90.0 * DAY


def _salyut7_tau() -> tuple[float, float]:
    fits = [
        fit_interval(np.array(iv.t_days) * DAY, np.array(iv.omega1_deg_s) * DEG)
        for iv in salyut7.INTERVALS
    ]
    summary = summarize_taus([f.tau_s for f in fits], [f.tau_stderr_s for f in fits])
    assert summary.tau_mean_s is not None and summary.tau_std_s is not None
    return summary.tau_mean_s, summary.tau_std_s


def _domain() -> tuple[float, float]:
    d = applicability_domain(salyut7.LAMBDA, salyut7.OMEGA0_DEG_S * DEG)
    return d.omega_min_rad_s, d.omega_max_rad_s


def _tau_distribution(mean: float, std: float) -> truncnorm:
    return truncnorm(-mean / std, math.inf, loc=mean, scale=std)


def _plan(confidence: float, model: str = TAU_PER_INTERVAL, seed: int = 1) -> RespinPlan:
    mean, std = _salyut7_tau()
    tau = tau_samples(mean, std, M, seed=seed, distribution=TAU_NORMAL)
    return plan_respins(
        tau, RESTORED, _domain(), RESTORED, HORIZON, confidence=confidence, tau_model=model
    )


@pytest.mark.parametrize(
    ("confidence", "cadence_days", "n_spinups"),
    [(0.95, 7.29, 12), (0.90, 7.92, 11), (0.50, 10.15, 8)],
)
def test_salyut7_cadence_is_the_papers_once_every_7_to_10_days(
    confidence: float, cadence_days: float, n_spinups: int
) -> None:
    """The six refitted τ of the paper (mean 8.50 d, deviation 1.46 d, taken as normal), the
    domain 0.133–0.459 deg/s of λ = 0.056, ω₀ = 0.067 deg/s, spin-ups to 0.44 deg/s and a
    90-day horizon: a re-spin every 7.29 d keeps |Ω| in the domain with 95 % confidence per
    interval, every 7.92 d with 90 %, and every 10.15 d at even odds — the paper's "once every
    7–10 days". The cadence is Q₁₋c(τ)·ln(0.44/0.1332) with the normal quantile."""
    mean, std = _salyut7_tau()
    assert mean / DAY == pytest.approx(8.50, abs=0.005)
    assert std / DAY == pytest.approx(1.46, abs=0.005)
    lo, hi = _domain()
    assert (lo / DEG, hi / DEG) == pytest.approx((0.1332, 0.4585), abs=1e-4)
    plan = _plan(confidence)
    exact = _tau_distribution(mean, std).ppf(1.0 - confidence) * math.log(RESTORED / lo)
    assert plan.cadence_s == pytest.approx(exact, rel=3e-3)
    assert plan.cadence_s / DAY == pytest.approx(cadence_days, abs=0.02)
    assert plan.n_spinups == n_spinups
    assert plan.first_spinup_s == pytest.approx(plan.cadence_s, rel=1e-12)
    times = np.array([e.time_s for e in plan.spinups])
    np.testing.assert_allclose(np.diff(times), plan.cadence_s, rtol=1e-9)
    assert times[-1] < HORIZON <= times[-1] + plan.cadence_s
    # every full interval exits with probability 1 − c (binomial error with M samples ≤ 0.0025)
    full = plan.p_exit_per_interval[:-1]
    np.testing.assert_allclose(full, 1.0 - confidence, atol=0.0025)
    assert plan.success


def test_exit_probabilities_and_delta_omega_match_closed_forms() -> None:
    """With a known τ distribution F: the last, partial interval of length d exits with
    probability F(d/ln(Ω_r/Ω_min)); over the horizon the independent intervals give
    1 − Π(1 − pₖ); each spin-up costs Ω_r(1 − E[exp(−Δ/τ)])."""
    mean, std = _salyut7_tau()
    dist = _tau_distribution(mean, std)
    lo, _ = _domain()
    plan = _plan(0.95)
    last = HORIZON - plan.spinups[-1].time_s
    assert plan.p_exit_per_interval[-1] == pytest.approx(
        dist.cdf(last / math.log(RESTORED / lo)), abs=0.003
    )
    independent = 1.0 - float(np.prod(1.0 - plan.p_exit_per_interval))
    assert plan.p_exit_horizon == pytest.approx(independent, abs=0.004)
    assert plan.p_exit_horizon == pytest.approx(0.46, abs=0.01)
    expected_factor, _ = quad(
        lambda tau: math.exp(-plan.cadence_s / tau) * dist.pdf(tau), 0.0, 20 * mean
    )
    dw = RESTORED * (1.0 - expected_factor)
    for event in plan.spinups[1:]:
        assert event.delta_omega_mean_rad_s == pytest.approx(dw, rel=2e-3)
        assert event.omega_after_rad_s == RESTORED
        # the 5 % quantile of a fresh draw of τ: Monte Carlo error ≈ 0.2 % in Ω
        assert event.omega_before_low_rad_s == pytest.approx(lo, rel=1e-2)
    assert plan.total_delta_omega_mean_rad_s == pytest.approx(
        sum(e.delta_omega_mean_rad_s for e in plan.spinups), rel=1e-9
    )
    assert plan.total_delta_omega_quantile_rad_s > plan.total_delta_omega_mean_rad_s


def test_one_common_tau_exits_in_all_intervals_together() -> None:
    common = _plan(0.95, TAU_COMMON)
    per_interval = _plan(0.95, TAU_PER_INTERVAL)
    assert common.cadence_s == per_interval.cadence_s
    assert common.p_exit_horizon == pytest.approx(0.05, abs=0.002)
    assert per_interval.p_exit_horizon > 8 * common.p_exit_horizon


def test_forecast_jumps_at_every_spinup_and_stays_in_its_band() -> None:
    plan = _plan(0.95)
    f = plan.forecast
    assert f.t_s[0] == 0.0 and f.t_s[-1] == HORIZON
    assert np.all(np.diff(f.t_s) >= 0.0)
    for event in plan.spinups:
        (where,) = np.nonzero(f.t_s == event.time_s)
        assert where.size == 2
        before, after = where
        assert f.median_rad_s[before] == pytest.approx(event.omega_before_median_rad_s, rel=2e-3)
        assert f.median_rad_s[after] == pytest.approx(RESTORED, rel=1e-12)
    assert np.all(f.lower_rad_s <= f.median_rad_s) and np.all(f.median_rad_s <= f.upper_rad_s)
    lo, _ = _domain()
    # 97.5 % of the paths stay above the band's lower edge; Ω_min is crossed by 5 %
    assert float(np.min(f.lower_rad_s)) < lo < float(np.min(f.median_rad_s))


def test_plan_from_one_fit_pairs_the_current_rate_with_tau() -> None:
    """Interval 5 of the paper, planned from its last measurement day (10 d after t₀) with
    (Ω₀, τ) drawn from the fit: the first interval exits with at most 1 − c, using the same
    samples; every later interval with 1 − c within the Monte Carlo error."""
    iv = salyut7.PAPER_INTERVALS["interval 5"]
    fit = fit_interval(np.array(iv.t_days) * DAY, np.array(iv.omega1_deg_s) * DEG)
    assert fit.covariance is not None
    omega0, tau = decay_parameter_samples(fit.omega0_rad_s, fit.tau_s, fit.covariance, M, seed=2)
    now = omega0 * np.exp(-10.0 * DAY / tau)
    plan = plan_respins(
        tau, now, _domain(), RESTORED, 30 * DAY, confidence=0.9, tau_model=TAU_COMMON
    )
    assert plan.first_spinup_s < plan.cadence_s
    assert plan.p_exit_per_interval[0] <= 0.1 + 1e-9
    np.testing.assert_allclose(plan.p_exit_per_interval[1:-1], 0.1, atol=0.003)


def test_rates_outside_the_domain_are_planned_with_a_warning() -> None:
    tau = tau_samples(8.5 * DAY, 1.46 * DAY, 5000, seed=0)
    below = plan_respins(tau, 0.12 * DEG, _domain(), RESTORED, 20 * DAY)
    assert below.first_spinup_s == 0.0 and below.spinups[0].time_s == 0.0
    assert any("spin up now" in w for w in below.warnings)
    above = plan_respins(tau, 0.5 * DEG, _domain(), RESTORED, 20 * DAY)
    assert any("above Ω_max" in w for w in above.warnings)
    few = plan_respins(tau[:100], RESTORED, _domain(), RESTORED, 20 * DAY)
    assert any("only 100 τ samples" in w for w in few.warnings)


def test_no_spinup_within_a_short_horizon() -> None:
    tau = tau_samples(8.5 * DAY, 1.46 * DAY, 5000, seed=0)
    plan = plan_respins(tau, RESTORED, _domain(), RESTORED, 2 * DAY)
    assert plan.n_spinups == 0 and plan.spinups == ()
    assert plan.total_delta_omega_mean_rad_s == 0.0
    assert plan.p_exit_per_interval.shape == (1,) and plan.p_exit_horizon == 0.0


def test_plans_are_reproducible_from_their_seed() -> None:
    a, b = _plan(0.9, seed=3), _plan(0.9, seed=3)
    np.testing.assert_array_equal(a.p_exit_per_interval, b.p_exit_per_interval)
    np.testing.assert_array_equal(a.forecast.lower_rad_s, b.forecast.lower_rad_s)
    assert a.sample_steps == M * (a.n_spinups + 1 + a.forecast.t_s.size)


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"tau_samples_s": [1.0, -1.0]}, "tau_samples_s"),
        ({"tau_samples_s": []}, "tau_samples_s"),
        ({"omega_now_rad_s": 0.0}, "omega_now_rad_s"),
        ({"omega_now_rad_s": [1e-3, 1e-3]}, "omega_now_rad_s"),
        ({"domain_rad_s": (0.0, 1e-2)}, "domain_rad_s"),
        ({"domain_rad_s": (1e-2, 1e-3)}, "domain_rad_s"),
        ({"omega_restored_rad_s": 0.5 * DEG}, "omega_restored_rad_s"),
        ({"omega_restored_rad_s": 0.1 * DEG}, "omega_restored_rad_s"),
        ({"omega_restored_rad_s": 0.13324 * DEG}, "omega_restored_rad_s"),
        ({"horizon_s": 0.0}, "horizon_s"),
        ({"confidence": 1.0}, "confidence"),
        ({"tau_model": "random"}, "tau_model"),
        ({"n_forecast": 1}, "n_forecast"),
    ],
)
def test_bad_plan_inputs_are_rejected(change: dict[str, object], field: str) -> None:
    args: dict[str, object] = {
        "tau_samples_s": np.full(3, 8.5 * DAY),
        "omega_now_rad_s": RESTORED,
        "domain_rad_s": _domain(),
        "omega_restored_rad_s": RESTORED,
        "horizon_s": 3650 * DAY,
    }
    args.update(change)
    with pytest.raises(ParameterValueError) as info:
        plan_respins(**args)  # type: ignore[arg-type]
    assert info.value.field == field


def test_plan_with_samples_of_no_decay() -> None:
    """Posterior samples can hold τ = ∞ (no decay): such paths never exit, and a rate exactly
    at Ω_min is spun up at once whatever τ."""
    lo, hi = _domain()
    tau = np.concatenate((np.full(900, 8.5 * DAY), np.full(100, math.inf)))
    plan = plan_respins(tau, RESTORED, (lo, hi), RESTORED, 30 * DAY, confidence=0.95)
    assert plan.cadence_s == pytest.approx(8.5 * DAY * math.log(RESTORED / lo), rel=1e-12)
    assert np.all(plan.p_exit_per_interval <= 0.9 + 1e-12)
    at_edge = plan_respins(tau, lo, (lo, hi), RESTORED, 30 * DAY)
    assert at_edge.first_spinup_s == 0.0
    assert np.all(np.isfinite(at_edge.forecast.median_rad_s))
