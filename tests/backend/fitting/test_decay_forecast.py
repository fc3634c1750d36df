"""Samples of τ and (Ω₀, τ), and the forecast band of Ω(t) under (4.2)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.stats import lognorm, truncnorm

from spinlab.examples import salyut7
from spinlab.fitting.decay_forecast import (
    TAU_LOGNORMAL,
    TAU_NORMAL,
    decay_parameter_samples,
    forecast_band,
    tau_posterior_samples,
    tau_samples,
)
from spinlab.fitting.spin_decay import fit_interval
from spinlab.parameter_checks import ParameterValueError

DAY = 86_400.0
DEG = math.pi / 180.0


@pytest.mark.parametrize("distribution", [TAU_LOGNORMAL, TAU_NORMAL])
def test_tau_samples_have_the_given_mean_and_deviation(distribution: str) -> None:
    tau = tau_samples(8.5 * DAY, 1.46 * DAY, 400_000, seed=3, distribution=distribution)
    # standard errors of the mean and the deviation: 1.46/√n ≈ 0.0023 d and ≈ 0.002 d
    assert float(np.mean(tau)) / DAY == pytest.approx(8.5, abs=0.01)
    assert float(np.std(tau)) / DAY == pytest.approx(1.46, abs=0.01)
    assert np.all(tau > 0.0)
    np.testing.assert_array_equal(
        tau, tau_samples(8.5 * DAY, 1.46 * DAY, 400_000, seed=3, distribution=distribution)
    )


def test_truncated_normal_tau_follows_the_truncated_distribution() -> None:
    """A spread as large as the mean: the normal is truncated to τ > 0, its quantiles are those
    of scipy's truncnorm."""
    tau = tau_samples(2.0 * DAY, 2.0 * DAY, 200_000, seed=5, distribution=TAU_NORMAL)
    assert np.all(tau > 0.0)
    ref = truncnorm(-1.0, math.inf, loc=2.0, scale=2.0)
    levels = [0.05, 0.25, 0.5, 0.75, 0.95]
    np.testing.assert_allclose(np.quantile(tau / DAY, levels), ref.ppf(levels), rtol=0.01)


def test_tau_samples_reject_bad_input() -> None:
    with pytest.raises(ParameterValueError, match="tau_mean_s"):
        tau_samples(0.0, 1.0, 10, seed=0)
    with pytest.raises(ParameterValueError, match="tau_std_s"):
        tau_samples(1.0, -1.0, 10, seed=0)
    with pytest.raises(ParameterValueError, match="n_samples"):
        tau_samples(1.0, 1.0, 0, seed=0)
    with pytest.raises(ParameterValueError, match="distribution"):
        tau_samples(1.0, 1.0, 10, seed=0, distribution="cauchy")
    np.testing.assert_array_equal(tau_samples(5.0, 0.0, 3, seed=0), [5.0, 5.0, 5.0])


def test_parameter_samples_reproduce_the_fit_covariance() -> None:
    """Interval 5 of the paper: the (ln Ω₀, ln τ) normal has, to first order, the fit's mean and
    covariance (relative errors ≈ 4 % and 16 % here, so second-order terms are ~1 %)."""
    iv = salyut7.PAPER_INTERVALS["interval 5"]
    fit = fit_interval(np.array(iv.t_days) * DAY, np.array(iv.omega1_deg_s) * DEG)
    assert fit.covariance is not None
    omega0, tau = decay_parameter_samples(
        fit.omega0_rad_s, fit.tau_s, fit.covariance, 400_000, seed=1
    )
    assert float(np.median(omega0)) == pytest.approx(fit.omega0_rad_s, rel=1e-3)
    assert float(np.median(tau)) == pytest.approx(fit.tau_s, rel=2e-3)
    np.testing.assert_allclose(np.cov(omega0, tau), fit.covariance, rtol=0.05)
    assert np.all(tau > 0.0)
    # the mirror image: −Ω₀ with the correlation of Ω₀ and τ reversed gives −Ω₀ samples
    mirrored = fit.covariance * np.array([[1.0, -1.0], [-1.0, 1.0]])
    neg, same_tau = decay_parameter_samples(-fit.omega0_rad_s, fit.tau_s, mirrored, 10, seed=1)
    np.testing.assert_allclose(neg, -omega0[:10], rtol=1e-12)
    np.testing.assert_allclose(same_tau, tau[:10], rtol=1e-12)


@pytest.mark.parametrize(
    ("omega0", "tau", "cov", "field"),
    [
        (0.0, 1.0, np.eye(2), "omega0_rad_s"),
        (1.0, math.inf, np.eye(2), "tau_s"),
        (1.0, 1.0, np.eye(3), "covariance"),
        (1.0, 1.0, [[1.0, 0.5], [0.0, 1.0]], "covariance"),
        (1.0, 1.0, [[1.0, 2.0], [2.0, 1.0]], "covariance"),
    ],
)
def test_parameter_samples_reject_bad_input(
    omega0: float, tau: float, cov: object, field: str
) -> None:
    with pytest.raises(ParameterValueError) as info:
        decay_parameter_samples(omega0, tau, cov, 10, seed=0)  # type: ignore[arg-type]
    assert info.value.field == field


def test_band_is_the_law_at_the_quantiles_of_tau() -> None:
    """A known Ω₀ and log-normal τ: the band of Ω(t) is Ω₀·exp(−t/τ_p) at the τ quantiles p of
    the log-normal (Ω increases with τ), up to the Monte Carlo error of those quantiles: at
    p = 0.05 with 200,000 samples ln τ_p has a standard error of 8e-4, which t/τ ≈ 3 at
    20 days makes 2.5e-3 in Ω; the tolerance is four of those."""
    tau = tau_samples(8.5 * DAY, 1.46 * DAY, 200_000, seed=2)
    t = np.linspace(0.0, 20.0, 41) * DAY
    band = forecast_band(t, 0.44 * DEG, tau, confidence=0.9)
    s2 = math.log1p((1.46 / 8.5) ** 2)
    ref = lognorm(s=math.sqrt(s2), scale=8.5 * DAY * math.exp(-0.5 * s2))
    for values, p in ((band.lower_rad_s, 0.05), (band.median_rad_s, 0.5), (band.upper_rad_s, 0.95)):
        np.testing.assert_allclose(values, 0.44 * DEG * np.exp(-t / ref.ppf(p)), rtol=1e-2)
    assert band.n_samples == tau.size and band.confidence == 0.9


def test_band_with_paired_samples_matches_brute_force_quantiles() -> None:
    """Samples of (Ω₀, τ) from a fit: the band at each time is the quantile of the Ω(t) of the
    samples (here formed directly), and a common Ω₀ gives the same as the monotone shortcut."""
    iv = salyut7.PAPER_INTERVALS["interval 4"]
    fit = fit_interval(np.array(iv.t_days) * DAY, np.array(iv.omega1_deg_s) * DEG)
    assert fit.covariance is not None
    omega0, tau = decay_parameter_samples(
        fit.omega0_rad_s, fit.tau_s, fit.covariance, 20_000, seed=4
    )
    t = np.linspace(0.0, 15.0, 16) * DAY
    band = forecast_band(t, omega0, tau)
    values = omega0[:, None] * np.exp(-t[None, :] / tau[:, None])
    np.testing.assert_allclose(band.median_rad_s, np.quantile(values, 0.5, axis=0), rtol=1e-12)
    np.testing.assert_allclose(band.lower_rad_s, np.quantile(values, 0.025, axis=0), rtol=1e-12)
    np.testing.assert_allclose(band.upper_rad_s, np.quantile(values, 0.975, axis=0), rtol=1e-12)
    common = forecast_band(t, fit.omega0_rad_s, tau)
    paired = forecast_band(t, np.full(tau.size, fit.omega0_rad_s), tau)
    for a, b in (
        (common.lower_rad_s, paired.lower_rad_s),
        (common.median_rad_s, paired.median_rad_s),
        (common.upper_rad_s, paired.upper_rad_s),
    ):
        np.testing.assert_allclose(a, b, rtol=1e-6)
    negative = forecast_band(t, -fit.omega0_rad_s, tau)
    np.testing.assert_allclose(negative.lower_rad_s, -common.upper_rad_s, rtol=1e-12)


def test_forecast_rejects_bad_input() -> None:
    with pytest.raises(ParameterValueError, match="t_s"):
        forecast_band([-1.0], 1.0, [1.0])
    with pytest.raises(ParameterValueError, match="tau_samples_s"):
        forecast_band([1.0], 1.0, [0.0])
    with pytest.raises(ParameterValueError, match="omega0_samples_rad_s"):
        forecast_band([1.0], [1.0, 2.0], [1.0])
    with pytest.raises(ParameterValueError, match="confidence"):
        forecast_band([1.0], 1.0, [1.0], confidence=1.0)


def _brute_force_tau_quantiles(
    t: np.ndarray, omega: np.ndarray, fit_tau: float, sigma: float | None, levels: list[float]
) -> np.ndarray:
    """Quantiles of τ from the posterior on a grid of (Ω₀, b = 1/τ), flat priors, Ω₀ summed out
    numerically (and σ analytically for the unweighted case: S(Ω₀, b)^(−N/2)).

    The support of b is that of the sampler: from 0 (τ = ∞) to the fit's collapse bound, where
    exp(−b·t₁) = e⁻⁵⁰; out there the posterior has a low plateau (a curve through the first
    point alone), 0.3 % of the mass for interval 4 unweighted."""
    b_max = 50.0 / float(t[1])
    core = np.linspace(0.0, 4.0, 2001) / fit_tau
    b = np.concatenate((core, np.linspace(core[-1], b_max, 2001)[1:]))
    a = np.linspace(0.4, 1.6, 1201) * float(omega[0])
    s = np.zeros((b.size, a.size))
    for ti, wi in zip(t, omega, strict=True):
        s += (wi - a[None, :] * np.exp(-b[:, None] * ti)) ** 2
    logp = -0.5 * t.size * np.log(s) if sigma is None else -0.5 * s / sigma**2
    density = np.exp(logp - logp.max()).sum(axis=1)
    cdf = np.concatenate(([0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * np.diff(b))))
    cdf /= cdf[-1]
    b_levels = np.interp(1.0 - np.asarray(levels), cdf, b)  # τ = 1/b reverses the order
    out: np.ndarray = 1.0 / b_levels
    return out


@pytest.mark.parametrize("weighted", [False, True], ids=["unweighted", "weighted"])
def test_posterior_samples_of_tau_follow_the_marginal_posterior(weighted: bool) -> None:
    """Interval 4 of the paper: the quantiles of the samples agree with a brute-force
    integration of the posterior over (Ω₀, b) to the Monte Carlo error (±1 %), and the
    central 95 % of them roughly spans the profile interval of the fit."""
    iv = salyut7.PAPER_INTERVALS["interval 4"]
    t = np.array(iv.t_days) * DAY
    omega = np.array(iv.omega1_deg_s) * DEG
    sigma = 0.02 * DEG if weighted else None
    fit = fit_interval(t, omega, sigma_rad_s=sigma)
    tau = tau_posterior_samples(t, omega, fit, 200_000, seed=8, sigma_rad_s=sigma)
    levels = [0.025, 0.25, 0.5, 0.75, 0.975]
    ref = _brute_force_tau_quantiles(t, omega, fit.tau_s, sigma, levels)
    np.testing.assert_allclose(np.quantile(tau, levels), ref, rtol=0.01)
    lo, hi = fit.tau_ci95_s
    assert lo is not None and hi is not None
    assert np.quantile(tau, 0.025) == pytest.approx(lo, rel=0.1)
    assert np.quantile(tau, 0.975) == pytest.approx(hi, rel=0.1)


def test_posterior_gives_no_decay_its_weight() -> None:
    """Nearly flat data: τ = ∞ (b = 0) is compatible with them, and samples reach it or
    beyond any finite bound."""
    t = np.arange(5.0) * DAY
    omega = 0.3 * DEG * (1.0 + np.array([0.0, 0.01, -0.01, 0.005, 0.0]))
    fit = fit_interval(t, omega)
    tau = tau_posterior_samples(t, omega, fit, 10_000, seed=1)
    assert np.mean(tau > 1000 * DAY) > 0.05


def test_posterior_rejects_two_unweighted_points_and_foreign_data() -> None:
    t = np.array([0.0, 5.0]) * DAY
    omega = np.array([0.44, 0.227]) * DEG
    fit = fit_interval(t, omega)
    with pytest.raises(ParameterValueError, match="fit"):
        tau_posterior_samples(t, omega, fit, 10, seed=0)
    assert tau_posterior_samples(t, omega, fit, 10, seed=0, sigma_rad_s=0.005 * DEG).size == 10
    with pytest.raises(ParameterValueError, match="omega_rad_s"):
        tau_posterior_samples(t, omega * 2, fit, 10, seed=0)
