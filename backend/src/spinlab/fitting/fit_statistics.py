"""The full statistics of one fit of the decay law (4.2), as lmfit and statsmodels report them.

:func:`fit_statistics` takes the data and the :class:`~spinlab.fitting.spin_decay.IntervalFit`
of one free-motion interval and adds what an analyst checks before trusting a τ:

* the correlation of Ω₀ and τ, from the covariance the fit already holds (SI units;
  :func:`covariance_in_units` converts it to deg/s and days);
* AIC and BIC in lmfit's convention, −2 ln L replaced by N ln(χ²/N):

      AIC = N ln(χ²/N) + 2k,   BIC = N ln(χ²/N) + k ln N,   k = 2 parameters,

  with N the number of fitted points and χ² the weighted residual sum of squares (the
  unweighted L(Ω₀, τ) of §4 for an unweighted fit), floored at 1e-250·N as lmfit does. These
  differ from statsmodels' −2 ln L + 2k by the constant N(ln 2π + 1), which cancels when two
  models of the same data are compared;
* Wald intervals estimate ± q·stderr beside the profile interval of τ that the fit holds
  (``IntervalFit.tau_ci95_s``): q is Student's t(N − 2; 0.975) when the error variance is
  estimated from the residuals (unweighted), the normal 1.960 when the sigma is taken as exact
  (weighted) — the same two cases as the profile's F and χ² thresholds, so that for a model
  linear in its parameters the Wald and profile intervals coincide, and their difference
  measures how far (4.2) is from linear in τ on these data;
* the runs test and the Durbin–Watson statistic of the residuals in time order
  (:mod:`spinlab.fitting.residual_tests`);
* the leverage of each point, the diagonal of the hat matrix H = J(JᵀWJ)⁻¹JᵀW of the
  linearised model at the optimum, and the standardized residuals rᵢ/(s√(1 − hᵢ)).

Points excluded from the fit (``IntervalFit.excluded``) are not in the hat matrix; for them the
same quadratic form xᵢ(JᵀWJ)⁻¹xᵢᵀ is reported — the variance of the fitted curve at that point
in units of s² — and the residual is standardized as a prediction, rᵢ/(s√(1 + hᵢ)), so that an
excluded point can be judged against the curve fitted without it. Every other statistic uses
the fitted points only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.stats import norm
from scipy.stats import t as student_t

from spinlab.fitting.fit_inputs import checked_sigma, checked_vector
from spinlab.fitting.residual_tests import RunsTest, durbin_watson, runs_test
from spinlab.parameter_checks import ParameterValueError
from spinlab.units import DAY, DEG

if TYPE_CHECKING:
    from spinlab.fitting.spin_decay import IntervalFit

__all__ = [
    "N_PARAMETERS",
    "WALD_NORMAL",
    "WALD_STUDENT_T",
    "FitStatistics",
    "covariance_deg_s_days",
    "covariance_in_units",
    "fit_statistics",
]

#: Free parameters of (4.2): Ω₀ and τ.
N_PARAMETERS = 2
#: ``wald_method`` of an unweighted fit: estimate ± t(N − 2; 0.975)·stderr.
WALD_STUDENT_T = "student-t"
#: ``wald_method`` of a weighted fit (sigma exact): estimate ± 1.960·stderr.
WALD_NORMAL = "normal"

_CONFIDENCE = 0.95
_Z_95 = float(norm.ppf(0.5 + _CONFIDENCE / 2.0))
#: Condition number of JᵀWJ beyond which the leverages are not computed.
_MAX_CONDITION = 1e12
_W_NO_LEVERAGE = (
    "no leverages: the Jacobian of (4.2) at the fitted parameters is singular (τ at a bound or "
    "a curve through zero)"
)
_W_NO_RUNS = (
    "no runs test: the residuals do not take both signs (or there are fewer than two non-zero "
    "residuals)"
)


@dataclass(frozen=True)
class FitStatistics:
    """Statistics of one fit of (4.2), from :func:`fit_statistics`. SI units throughout.

    Attributes
    ----------
    n_fitted : int
        N, the number of points the fit used (excluded points left out).
    n_parameters : int
        k = 2 (Ω₀ and τ).
    correlation : float or None
        Correlation coefficient of Ω₀ and τ, cov(Ω₀, τ)/(σ_Ω₀σ_τ); ``None`` without a
        covariance.
    chi2 : float
        The χ² that enters AIC and BIC: Σ(rᵢ/σᵢ)² weighted, Σrᵢ² (the L of §4, rad²/s²)
        unweighted.
    aic, bic : float
        N ln(χ²/N) + 2k and N ln(χ²/N) + k ln N (lmfit's convention, see the module notes).
        Unweighted they depend on the unit of the rates through ln χ²: compare them only
        between fits of the same data in the same units.
    wald_method : str
        :data:`WALD_STUDENT_T` or :data:`WALD_NORMAL`.
    wald_quantile : float or None
        The q of the Wald intervals; ``None`` without a covariance.
    omega0_wald_ci95_rad_s : (float, float) or None
        Ω₀ ± q·stderr, rad/s.
    tau_wald_ci95_s : (float, float) or None
        τ ± q·stderr, s. Its lower end can be negative where the linear approximation fails
        (compare ``IntervalFit.tau_ci95_s``, the profile interval, which never is).
    runs : RunsTest or None
        Runs test of the signs of the fitted points' residuals in time order; ``None`` when it
        is undefined (see ``warnings``).
    durbin_watson : float or None
        Durbin–Watson statistic of the fitted points' residuals (divided by sigma when
        weighted); ``None`` for all-zero residuals.
    leverage : ndarray of shape (N_all,) or None
        hᵢ = xᵢ(JᵀWJ)⁻¹xᵢᵀ for every point given, xᵢ the row of the weighted Jacobian of
        (4.2) at the fitted parameters. For fitted points it is the hat-matrix diagonal (their
        sum is 2); for excluded points the variance of the fitted curve there over s².
        ``None`` when JᵀWJ is singular.
    standardized_residuals : ndarray of shape (N_all,) or None
        rᵢ/(sᵢ√(1 − hᵢ)) for fitted points and rᵢ/(sᵢ√(1 + hᵢ)) for excluded ones, with
        sᵢ = σᵢ (weighted, sigma exact) or s = [L/(N − 2)]^½ (unweighted). ``None`` without
        leverages, for an unweighted fit with N = 2, or when some fitted hᵢ = 1.
    warnings : tuple of str
        Which statistics could not be computed, and why.
    """

    n_fitted: int
    n_parameters: int
    correlation: float | None
    chi2: float
    aic: float
    bic: float
    wald_method: str
    wald_quantile: float | None
    omega0_wald_ci95_rad_s: tuple[float, float] | None
    tau_wald_ci95_s: tuple[float, float] | None
    runs: RunsTest | None
    durbin_watson: float | None
    leverage: NDArray[np.float64] | None
    standardized_residuals: NDArray[np.float64] | None
    warnings: tuple[str, ...]


@lru_cache(maxsize=256)
def _t_quantile(dof: int) -> float:
    """t(dof; 0.975), cached: the distribution call costs more than a small fit."""
    return float(student_t.ppf(0.5 + _CONFIDENCE / 2.0, dof))


def covariance_in_units(
    covariance: ArrayLike, rate_unit_rad_s: float, time_unit_s: float
) -> NDArray[np.float64]:
    """The covariance of (Ω₀, τ) expressed with other units of rate and time.

    Parameters
    ----------
    covariance : array_like, shape (2, 2)
        Covariance of (Ω₀ in rad/s, τ in s), e.g. ``IntervalFit.covariance``.
    rate_unit_rad_s : float
        The new unit of rate in rad/s (π/180 for deg/s), > 0.
    time_unit_s : float
        The new unit of time in s (86400 for days), > 0.

    Returns
    -------
    ndarray, shape (2, 2)
        D·cov·D with D = diag(1/rate_unit, 1/time_unit).

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) for a covariance that is not a finite 2 × 2 array or a unit <= 0.
    """
    try:
        cov = np.asarray(covariance, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError("covariance", "must be a 2 × 2 array of numbers") from exc
    if cov.shape != (2, 2) or not np.all(np.isfinite(cov)):
        raise ParameterValueError("covariance", f"must be a finite 2 × 2 array, got {cov.shape}")
    for field, unit in (("rate_unit_rad_s", rate_unit_rad_s), ("time_unit_s", time_unit_s)):
        if not (math.isfinite(unit) and unit > 0.0):
            raise ParameterValueError(field, f"must be finite and positive, got {unit!r}")
    d = np.array([1.0 / rate_unit_rad_s, 1.0 / time_unit_s])
    out: NDArray[np.float64] = cov * np.outer(d, d)
    return out


def covariance_deg_s_days(covariance: ArrayLike) -> NDArray[np.float64]:
    """The covariance of (Ω₀, τ) in ((deg/s)², deg/s·day, day²), from SI.

    See :func:`covariance_in_units`.
    """
    return covariance_in_units(covariance, DEG, DAY)


def _checked_pair(
    t_s: ArrayLike, omega_rad_s: ArrayLike, fit: IntervalFit
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    t = checked_vector("t_s", t_s)
    omega = checked_vector("omega_rad_s", omega_rad_s)
    n = fit.fitted_rad_s.size
    if t.shape != (n,) or omega.shape != (n,):
        raise ParameterValueError(
            "omega_rad_s",
            f"t_s and omega_rad_s must be the {n} points the fit was made on, got "
            f"{t.shape} and {omega.shape}",
        )
    if not np.allclose(omega - fit.fitted_rad_s, fit.residuals_rad_s, rtol=1e-9, atol=0.0):
        raise ParameterValueError("omega_rad_s", "are not the rates the fit was made on")
    return t, omega


def _jacobian_rows(
    t: NDArray[np.float64], fit: IntervalFit, fitted: NDArray[np.bool_]
) -> NDArray[np.float64] | None:
    """Rows [eᵢ, tᵢeᵢ/span] of the Jacobian of (4.2), up to column scales, or None.

    The hat matrix does not change when a column is scaled or the model reparametrised, so the
    derivative with respect to τ is taken in the decay rate 1/τ (defined at τ = ∞ too) and
    divided by −Ω₀; the decay factor is taken from the first fitted sample, which keeps it in
    (0, 1] on the fitted points.
    """
    if fit.omega0_rad_s == 0.0:
        return None
    tf = t[fitted]
    span = float(tf[-1] - tf[0])
    rate = 0.0 if math.isinf(fit.tau_s) else 1.0 / fit.tau_s
    u = (t - tf[0]) / span
    e = np.exp(-np.clip(rate * span * u, -300.0, 300.0))
    return np.column_stack((e, u * e))


def fit_statistics(
    t_s: ArrayLike,
    omega_rad_s: ArrayLike,
    fit: IntervalFit,
    *,
    sigma_rad_s: ArrayLike | None = None,
) -> FitStatistics:
    """Correlation, AIC/BIC, Wald intervals, runs test, Durbin–Watson and leverages of a fit.

    Parameters
    ----------
    t_s, omega_rad_s : array_like, shape (N_all,)
        The times (s, from t₀) and rates (rad/s) the fit was made on, excluded points included.
    fit : IntervalFit
        The result of :func:`~spinlab.fitting.spin_decay.fit_interval` on those data.
    sigma_rad_s : float or array_like of shape (N_all,), optional
        The measurement sigma of a weighted fit (rad/s), as given to the fit.

    Returns
    -------
    FitStatistics

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) when the data are not those of the fit, or a sigma is given for an
        unweighted fit or missing for a weighted one.
    """
    t, _ = _checked_pair(t_s, omega_rad_s, fit)
    n_all = t.size
    if fit.weighted != (sigma_rad_s is not None):
        raise ParameterValueError(
            "sigma_rad_s",
            "give the sigma of a weighted fit, and none for an unweighted one",
        )
    sigma = None if sigma_rad_s is None else checked_sigma(sigma_rad_s, n_all)
    sqrt_w = np.ones(n_all) if sigma is None else 1.0 / sigma
    fitted = ~fit.excluded
    n = int(np.count_nonzero(fitted))
    warnings: list[str] = []

    r = fit.residuals_rad_s
    rw = r * sqrt_w
    chi2 = float(np.sum(rw[fitted] ** 2))
    floored = max(chi2, 1e-250 * n)
    neg2_log_likelihood = n * math.log(floored / n)
    aic = neg2_log_likelihood + 2.0 * N_PARAMETERS
    bic = neg2_log_likelihood + math.log(n) * N_PARAMETERS

    dof = n - N_PARAMETERS
    wald_method = WALD_NORMAL if fit.weighted else WALD_STUDENT_T
    cov = fit.covariance
    correlation = q = omega0_wald = tau_wald = None
    if cov is not None:
        denominator = math.sqrt(cov[0, 0] * cov[1, 1])
        correlation = float(cov[0, 1] / denominator) if denominator > 0.0 else None
        q = _Z_95 if fit.weighted else _t_quantile(dof)
        se_omega0, se_tau = math.sqrt(cov[0, 0]), math.sqrt(cov[1, 1])
        omega0_wald = (fit.omega0_rad_s - q * se_omega0, fit.omega0_rad_s + q * se_omega0)
        tau_wald = (fit.tau_s - q * se_tau, fit.tau_s + q * se_tau)

    runs = runs_test(r[fitted])
    if runs is None:
        warnings.append(_W_NO_RUNS)
    dw = durbin_watson(rw[fitted])

    leverage = standardized = None
    rows = _jacobian_rows(t, fit, fitted)
    if rows is not None:
        jw = rows * sqrt_w[:, None]
        jf = jw[fitted]
        normal = jf.T @ jf
        if np.all(np.isfinite(normal)) and np.linalg.cond(normal) <= _MAX_CONDITION:
            inverse = np.linalg.inv(normal)
            leverage = np.einsum("ij,jk,ik->i", jw, inverse, jw)
    if leverage is None:
        warnings.append(_W_NO_LEVERAGE)
    elif fit.weighted or dof > 0:
        scale = 1.0 if fit.weighted else math.sqrt(chi2 / dof)
        spread = np.where(fitted, 1.0 - leverage, 1.0 + leverage)
        if np.all(spread > 1e-12):
            standardized = rw / (scale * np.sqrt(spread))

    return FitStatistics(
        n_fitted=n,
        n_parameters=N_PARAMETERS,
        correlation=correlation,
        chi2=chi2,
        aic=aic,
        bic=bic,
        wald_method=wald_method,
        wald_quantile=q,
        omega0_wald_ci95_rad_s=omega0_wald,
        tau_wald_ci95_s=tau_wald,
        runs=runs,
        durbin_watson=dw,
        leverage=leverage,
        standardized_residuals=standardized,
        warnings=tuple(warnings),
    )
