"""The full fit report of (4.2) against lmfit and statsmodels on the same data.

lmfit fits the same model by its own Levenberg–Marquardt; its covariance, correlation, χ², AIC,
BIC and profile (F-test) confidence interval are compared with ours. statsmodels gives the
hat-matrix diagonal, the studentized residuals, the t-based Wald intervals and Durbin–Watson of
the model linearised at the optimum: at a least-squares optimum the residuals are orthogonal to
the Jacobian J, so an ordinary (or weighted) regression of the residuals on J has zero
coefficients and the same residuals, and its influence measures are those of the nonlinear fit.
"""

from __future__ import annotations

import math
import warnings

import lmfit
import numpy as np
import pytest
import statsmodels.api as sm
from numpy.typing import NDArray
from statsmodels.stats.stattools import durbin_watson as sm_durbin_watson

from spinlab.examples import salyut7
from spinlab.fitting.fit_statistics import (
    WALD_NORMAL,
    WALD_STUDENT_T,
    covariance_deg_s_days,
    covariance_in_units,
    fit_statistics,
)
from spinlab.fitting.spin_decay import IntervalFit, fit_interval
from spinlab.parameter_checks import ParameterValueError

DAY = 86_400.0
DEG = math.pi / 180.0


def _decay(t: NDArray[np.float64], omega0: float, tau: float) -> NDArray[np.float64]:
    out: NDArray[np.float64] = omega0 * np.exp(-t / tau)
    return out


def _data(seed: int, n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(0.0, 9.0, n)) * DAY
    t[0] = 0.0
    return t, _decay(t, 0.42 * DEG, 8.0 * DAY) + rng.normal(0.0, 0.004 * DEG, n)


def _lmfit(
    t: NDArray[np.float64],
    omega: NDArray[np.float64],
    sigma: NDArray[np.float64] | None,
    tau_start: float = 5.0 * DAY,
) -> lmfit.model.ModelResult:
    model = lmfit.Model(_decay)
    params = model.make_params(omega0=float(omega[0]), tau=tau_start)
    return model.fit(
        omega,
        params,
        t=t,
        weights=None if sigma is None else 1.0 / sigma,
        scale_covar=sigma is None,
        method="leastsq",
        fit_kws={"xtol": 1e-14, "ftol": 1e-14},
    )


def _jacobian(t: NDArray[np.float64], fit: IntervalFit) -> NDArray[np.float64]:
    """∂Ω/∂(Ω₀, τ) of (4.2) at the fitted parameters, SI."""
    e = np.exp(-t / fit.tau_s)
    return np.column_stack((e, fit.omega0_rad_s * t * e / fit.tau_s**2))


CASES = [(seed, n) for seed in (1, 2, 3) for n in (5, 8, 30)]


@pytest.mark.parametrize(("seed", "n"), CASES)
@pytest.mark.parametrize("weighted", [False, True], ids=["unweighted", "weighted"])
def test_statistics_agree_with_lmfit(seed: int, n: int, weighted: bool) -> None:
    t, omega = _data(seed, n)
    sigma = np.where(np.arange(n) % 3 == 0, 0.008, 0.004) * DEG if weighted else None
    fit = fit_interval(t, omega, sigma_rad_s=sigma, statistics=True)
    stats = fit.statistics
    assert stats is not None
    ref = _lmfit(t, omega, sigma)
    assert ref.success
    assert fit.tau_s == pytest.approx(ref.params["tau"].value, rel=1e-7)
    assert fit.omega0_rad_s == pytest.approx(ref.params["omega0"].value, rel=1e-7)
    # lmfit's covariance comes from MINPACK's finite-difference Jacobian: good to ~1e-5
    assert fit.covariance is not None
    np.testing.assert_allclose(fit.covariance, ref.covar, rtol=1e-4)
    assert stats.correlation == pytest.approx(ref.params["tau"].correl["omega0"], rel=1e-4)
    assert stats.chi2 == pytest.approx(ref.chisqr, rel=1e-9)
    assert stats.aic == pytest.approx(ref.aic, rel=1e-9, abs=1e-9)
    assert stats.bic == pytest.approx(ref.bic, rel=1e-9, abs=1e-9)
    assert stats.n_fitted == ref.ndata == n
    assert stats.wald_method == (WALD_NORMAL if weighted else WALD_STUDENT_T)


@pytest.mark.parametrize(("seed", "n"), [(1, 5), (2, 8), (3, 30), (4, 12)])
def test_profile_interval_agrees_with_lmfit_conf_interval(seed: int, n: int) -> None:
    """lmfit's conf_interval refits Ω₀ at each trial τ and applies the F-test: the same set as
    the unweighted profile interval, which the fit finds on the closed-form profile."""
    t, omega = _data(seed, n)
    fit = fit_interval(t, omega)
    ref = _lmfit(t, omega, None)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # lmfit's own warnings on its bracketing steps
        ci = lmfit.conf_interval(ref, ref, p_names=["tau"], sigmas=[0.95])
    lo = next(v for p, v in ci["tau"] if p == 0.95 and v < fit.tau_s)
    hi = next(v for p, v in ci["tau"] if p == 0.95 and v > fit.tau_s)
    assert fit.tau_ci95_s[0] == pytest.approx(lo, rel=1e-4)
    assert fit.tau_ci95_s[1] == pytest.approx(hi, rel=1e-4)


@pytest.mark.parametrize(("seed", "n"), CASES)
def test_unweighted_influence_agrees_with_statsmodels_ols(seed: int, n: int) -> None:
    t, omega = _data(seed, n)
    fit = fit_interval(t, omega, statistics=True)
    stats = fit.statistics
    assert stats is not None and stats.leverage is not None
    assert stats.standardized_residuals is not None
    ols = sm.OLS(fit.residuals_rad_s, _jacobian(t, fit)).fit()
    np.testing.assert_allclose(ols.params / [fit.omega0_rad_s, fit.tau_s], 0.0, atol=1e-6)
    influence = ols.get_influence()
    np.testing.assert_allclose(stats.leverage, influence.hat_matrix_diag, rtol=1e-7)
    assert float(np.sum(stats.leverage)) == pytest.approx(2.0, rel=1e-10)
    # the fit's optimum is converged to ~1e-8, so the residuals carry that much of J
    np.testing.assert_allclose(
        stats.standardized_residuals, influence.resid_studentized_internal, rtol=0, atol=1e-5
    )
    # Wald: estimate ± t(N − 2)·stderr, the linearised regression's t-interval around 0
    half = ols.conf_int(alpha=0.05)[:, 1]
    assert stats.omega0_wald_ci95_rad_s is not None and stats.tau_wald_ci95_s is not None
    np.testing.assert_allclose(
        stats.omega0_wald_ci95_rad_s,
        (fit.omega0_rad_s - half[0], fit.omega0_rad_s + half[0]),
        rtol=1e-7,
    )
    np.testing.assert_allclose(
        stats.tau_wald_ci95_s, (fit.tau_s - half[1], fit.tau_s + half[1]), rtol=1e-7
    )
    assert stats.durbin_watson == pytest.approx(
        float(sm_durbin_watson(fit.residuals_rad_s)), rel=1e-10
    )


@pytest.mark.parametrize(("seed", "n"), CASES)
def test_weighted_leverage_agrees_with_statsmodels_wls(seed: int, n: int) -> None:
    t, omega = _data(seed, n)
    sigma = np.where(np.arange(n) % 2 == 0, 0.008, 0.003) * DEG
    fit = fit_interval(t, omega, sigma_rad_s=sigma, statistics=True)
    stats = fit.statistics
    assert stats is not None and stats.leverage is not None
    assert stats.standardized_residuals is not None
    # weighted least squares is ordinary least squares of the whitened data (statsmodels'
    # WLS has no influence measures, the OLS of the whitened problem has)
    whitened = sm.OLS(fit.residuals_rad_s / sigma, _jacobian(t, fit) / sigma[:, None]).fit()
    influence = whitened.get_influence()
    np.testing.assert_allclose(stats.leverage, influence.hat_matrix_diag, rtol=1e-7)
    # with the sigma taken as exact, the scale is 1 instead of the estimated one
    scale = math.sqrt(float(whitened.scale))
    np.testing.assert_allclose(
        stats.standardized_residuals,
        influence.resid_studentized_internal * scale,
        rtol=0,
        atol=1e-5,
    )
    assert stats.durbin_watson == pytest.approx(
        float(sm_durbin_watson(fit.residuals_rad_s / sigma)), rel=1e-10
    )
    assert stats.wald_quantile == pytest.approx(1.959964, rel=1e-6)


def test_salyut7_intervals_have_a_complete_report() -> None:
    """The six intervals of the paper: every statistic is there, the runs tests are exact on
    3 to 6 points, and the Wald and profile intervals of τ differ (the model is not linear in
    τ on so few points) but overlap."""
    for iv in salyut7.INTERVALS:
        t = np.array(iv.t_days) * DAY
        omega = np.array(iv.omega1_deg_s) * DEG
        fit = fit_interval(t, omega, statistics=True)
        stats = fit.statistics
        assert stats is not None, iv.label
        assert stats.correlation is not None and -1.0 < stats.correlation < 0.0
        assert stats.runs is not None and 0.0 < stats.runs.p_value <= 1.0
        assert stats.leverage is not None
        assert float(np.sum(stats.leverage)) == pytest.approx(2.0, rel=1e-9)
        assert stats.tau_wald_ci95_s is not None
        lo, hi = fit.tau_ci95_s
        assert lo is not None and hi is not None
        assert stats.tau_wald_ci95_s[0] < hi and lo < stats.tau_wald_ci95_s[1]


def test_covariance_converts_to_deg_s_and_days() -> None:
    t, omega = _data(5, 10)
    fit = fit_interval(t, omega)
    assert fit.covariance is not None
    ref = _lmfit(t / DAY, omega / DEG, None, tau_start=5.0)
    np.testing.assert_allclose(covariance_deg_s_days(fit.covariance), ref.covar, rtol=1e-4)
    np.testing.assert_allclose(
        covariance_in_units(fit.covariance, 1.0, 1.0), fit.covariance, rtol=0
    )
    with pytest.raises(ParameterValueError, match="covariance"):
        covariance_in_units(np.eye(3), DEG, DAY)
    with pytest.raises(ParameterValueError, match="time_unit_s"):
        covariance_in_units(fit.covariance, DEG, 0.0)


def test_statistics_are_not_computed_unless_asked() -> None:
    t, omega = _data(6, 8)
    assert fit_interval(t, omega).statistics is None


def test_statistics_reject_data_that_are_not_the_fits() -> None:
    t, omega = _data(7, 8)
    fit = fit_interval(t, omega)
    with pytest.raises(ParameterValueError, match="omega_rad_s"):
        fit_statistics(t, omega * 1.01, fit)
    with pytest.raises(ParameterValueError, match="omega_rad_s"):
        fit_statistics(t[:-1], omega[:-1], fit)
    with pytest.raises(ParameterValueError, match="sigma_rad_s"):
        fit_statistics(t, omega, fit, sigma_rad_s=0.004 * DEG)


def test_degenerate_fits_report_what_cannot_be_computed() -> None:
    """Two points: no residual freedom (no standardized residuals, no runs test); flat data:
    τ = ∞ at the bound, no covariance, but leverages at the bound still exist."""
    two = fit_interval(np.array([0.0, 5.0]) * DAY, np.array([0.44, 0.227]) * DEG, statistics=True)
    assert two.statistics is not None
    assert two.statistics.standardized_residuals is None
    assert two.statistics.runs is None and two.statistics.warnings
    assert two.statistics.correlation is None and two.statistics.tau_wald_ci95_s is None
    t = np.arange(6.0) * DAY
    flat = fit_interval(t, 0.3 * DEG * (1.0 + 1e-3 * t / DAY), statistics=True)
    assert math.isinf(flat.tau_s)
    assert flat.statistics is not None
    assert flat.statistics.correlation is None
    assert flat.statistics.runs is not None and flat.statistics.runs.n_runs == 2
    assert flat.statistics.leverage is not None
    assert float(np.sum(flat.statistics.leverage)) == pytest.approx(2.0, rel=1e-9)
