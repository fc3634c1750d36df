"""Least-squares fit of the spin-decay law (4.2) to one free-motion interval (damping paper, §4).

Between two spin-ups the rate ω₁ about the long axis follows τΩ̇ + Ω = 0 (4.1), whose solution

    Ω(t) = Ω₀·exp(−(t − t₀)/τ)                                                    (4.2)

is fitted by minimising L(Ω₀, τ) = Σᵢ [ω₁⁽ⁱ⁾ − Ω(tᵢ)]² (unweighted, as in the paper) or the χ² with
a per-point measurement sigma. The paper's measure of fit quality is σ = [L(Ω̃₀, τ̃)/N]^½.

Numerics
--------
The fit runs in dimensionless variables — time over the interval's span, rate over the largest
|ω₁| — with parameters (A, b): the amplitude and the decay over the whole span in e-folds,
b = span/τ. In these variables the problem is well scaled whatever the units, and the physical
constraint τ > 0 becomes the simple bound b ≥ 0 (b = 0 is τ = ∞: no decay). The upper bound
b_max is where exp(−b·u) has fallen by e⁻⁵⁰ at the second sample, so the curve has collapsed
onto the first point and a faster decay changes nothing.

The start comes from a log-linear fit of ln|ω₁| (weights ω₁²/σ², the first-order equivalent of
the nonlinear objective) on the samples of the dominant sign; ``scipy.optimize.least_squares``
with the analytic Jacobian then solves the nonlinear problem — Levenberg–Marquardt, and the
bounded trust-region reflective method when the optimum lies on a bound. For a fixed b the
model is linear in A, so the profile of the objective over b is cheap
(:mod:`spinlab.fitting.decay_profile`) and the confidence interval of τ is found by root finding
on it rather than by refitting.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares
from scipy.stats import chi2 as chi2_dist
from scipy.stats import f as f_dist

from spinlab.fitting.decay_profile import (
    best_amplitude,
    decay_factor,
    inner,
    profile_interval,
    profile_objective,
)
from spinlab.fitting.fit_inputs import checked_excluded, checked_fit_inputs
from spinlab.fitting.fit_statistics import FitStatistics, fit_statistics
from spinlab.parameter_checks import ParameterValueError

__all__ = [
    "CHI2_REJECT_LEVEL",
    "CI_NONE",
    "CI_PROFILE_CHI2",
    "CI_PROFILE_F",
    "IntervalFit",
    "fit_interval",
]

#: ``ci_method`` of a weighted fit: the set {τ : χ²_profile(τ) − χ²_min ≤ χ²₁(0.95) = 3.841},
#: valid when the given sigma is the true measurement error.
CI_PROFILE_CHI2 = "profile-likelihood-chi2"
#: ``ci_method`` of an unweighted fit: the error variance is estimated from the residuals, so the
#: set is {τ : (S(τ) − S_min)/(S_min/(N − 2)) ≤ F(1, N − 2; 0.95)}.
CI_PROFILE_F = "profile-likelihood-F"
#: ``ci_method`` when no interval can be computed (an unweighted fit through two points, or
#: data that are exactly constant).
CI_NONE = "none"

_CONFIDENCE = 0.95
#: Level of the χ² goodness-of-fit test of a weighted fit: the stated sigma is rejected when
#: P(χ²_{N−2} ≥ χ²) < 1%, i.e. the residuals are too large for it.
CHI2_REJECT_LEVEL = 0.01
_CHI2_1_95 = float(chi2_dist.ppf(_CONFIDENCE, 1))
#: Decay, in e-folds, by the second sample at which the curve (4.2) counts as collapsed.
_COLLAPSE_EFOLDS = 50.0
#: Condition number of JᵀJ beyond which the covariance of (A, b) is not trusted.
_MAX_CONDITION = 1e12
_MAX_NFEV = 200
#: Largest exponent of exp(b·t₁/span) carrying the amplitude back to t = 0 (overflow guard).
_MAX_EXPONENT = 700.0

_W_TWO_POINTS = (
    "only 2 points: the curve (4.2) passes through both exactly, so there are no residual "
    "degrees of freedom and the quality of the fit cannot be checked"
)
_W_TWO_POINTS_UNWEIGHTED = (
    "no error bars: with 2 points and no measurement sigma the uncertainty of Ω₀ and τ cannot "
    "be estimated (a measurement sigma gives error bars from the measurement accuracy)"
)
_W_NO_DECAY = (
    "no decay: the data are flat or increasing, the least-squares τ is at its bound τ = ∞ "
    "(decay rate 0), so τ and Ω₀ have no error bars"
)
_W_COLLAPSED = (
    "τ at its lower bound: the best curve (4.2) decays to zero before the second sample, "
    "so τ and Ω₀ have no error bars"
)
_W_SINGULAR = "no error bars: the covariance of Ω₀ and τ cannot be estimated (singular Jacobian)"
_W_CI_OPEN_ABOVE = (
    "the 95% confidence interval of τ is open above: the data do not exclude zero decay (τ = ∞)"
)
_W_CI_OPEN_SCALED = (
    "the 95% confidence interval of τ with σ scaled by √χ²ᵣ is open on one side or both (the "
    "scaled interval's ends are null there)"
)
_W_CI_OPEN_BELOW = (
    "the 95% confidence interval of τ is open below: the data do not exclude an arbitrarily "
    "fast decay (τ → 0)"
)


@dataclass(frozen=True)
class IntervalFit:
    """Result of :func:`fit_interval` for one free-motion interval. SI units throughout.

    Attributes
    ----------
    n_points : int
        Number of samples given, N_all, excluded ones included: the length of every per-point
        array below.
    omega0_rad_s : float
        Fitted Ω₀ of (4.2): the curve's value at t = 0 (the interval start t₀), rad/s.
    omega0_stderr_rad_s : float or None
        Standard error of Ω₀ (rad/s); ``None`` when it cannot be estimated (see ``warnings``).
    tau_s : float
        Fitted decay time τ of (4.2), s; ``math.inf`` when the data show no decay.
    tau_stderr_s : float or None
        Standard error of τ from the linearised covariance (s), or ``None``.
    tau_ci95_s : tuple of (float or None, float or None)
        95% profile-likelihood confidence interval (lo, hi) of τ, s. An end is ``None`` when the
        profile never reaches the threshold on that side, i.e. the interval is open: lo = None
        means it extends down to τ → 0, hi = None up to τ = ∞ (a warning says so). Both ends
        are ``None`` when no interval can be computed (then ``ci_method == CI_NONE``).
    ci_method : str
        :data:`CI_PROFILE_CHI2` (weighted fit, known sigma), :data:`CI_PROFILE_F` (unweighted
        fit, sigma estimated from the residuals) or :data:`CI_NONE`.
    covariance : ndarray of shape (2, 2) or None
        Covariance of (Ω₀, τ), units (rad/s)², rad, s²; ``None`` together with the stderrs.
        Unweighted fits scale (JᵀJ)⁻¹ by L/(N − 2); weighted fits take the sigma as exact.
    sigma_rad_s : float
        The paper's quality measure σ = [L/N]^½, with L the unweighted residual sum of squares
        over the N fitted points at the fitted parameters, rad/s (also for a weighted fit).
    fitted_rad_s : ndarray of shape (N_all,)
        Ω(tᵢ) of the fitted curve (4.2), rad/s, at every point (excluded ones too).
    residuals_rad_s : ndarray of shape (N_all,)
        ω₁⁽ⁱ⁾ − Ω(tᵢ), rad/s, at every point: for an excluded point, its residual against the
        curve fitted without it.
    weighted : bool
        Whether a measurement sigma was given.
    chi2 : float or None
        Σ (residualᵢ/σᵢ)² over the fitted points of a weighted fit, ``None`` for an unweighted
        one.
    chi2_reduced : float or None
        chi2/(N − 2) of a weighted fit with N > 2, else ``None``.
    chi2_p_value : float or None
        P(χ²_{N−2} ≥ chi2), the upper tail of the χ² test of the stated sigma (weighted fit,
        N > 2), else ``None``. Below :data:`CHI2_REJECT_LEVEL` the test rejects the sigma, and
        a warning says that the intervals that take it as exact are too narrow.
    omega0_stderr_scaled_rad_s, tau_stderr_scaled_s : float or None
        The standard errors with the sigma scaled by √χ²ᵣ (the covariance times χ²ᵣ, as lmfit
        does by default): what the fit gives if the sigma's scale is estimated from the
        residuals instead of taken as stated. Weighted fits with N > 2 only.
    tau_ci95_scaled_s : tuple of (float or None, float or None) or None
        The 95% profile interval of τ with the sigma so scaled: {τ : (χ²(τ) − χ²_min)/χ²ᵣ ≤
        F(1, N − 2; 0.95)}, the F-based interval of an estimated variance (for a constant
        sigma it equals the unweighted fit's interval). ``None`` when not weighted or N = 2;
        an end is ``None`` where the interval is open.
    dof : int
        Residual degrees of freedom N − 2 (N the fitted points).
    outside_domain : ndarray of bool, shape (N_all,)
        True where |ω₁| lies outside the applicability domain (lo, hi) of (4.1) given as
        ``domain_rad_s``; all False without a domain. Such points are still fitted.
    respin_after_s : float or None
        Time from t₀ at which |Ω(t)| of the fitted curve falls below ``threshold_rad_s`` (s):
        0.0 if it starts below, ``None`` without a threshold or when the curve never falls
        below it (no decay).
    warnings : tuple of str
        Why a result is weak: given instead of error bars when they cannot be estimated
        (two points, flat or increasing data, τ at a bound), open confidence intervals, points
        outside the domain.
    success : bool
        True: the solver converged (a fit that does not converge raises ``RuntimeError``).
    message : str
        The solver's termination message.
    nfev : int
        Number of residual evaluations of the nonlinear solver.
    excluded : ndarray of bool, shape (N_all,)
        True for the points left out of the fit (``excluded`` of :func:`fit_interval`).
    n_fitted : int
        N, the number of points the fit used: ``n_points`` minus the excluded ones.
    statistics : FitStatistics or None
        Correlation, AIC/BIC, Wald intervals, runs test, Durbin–Watson and leverages
        (:func:`~spinlab.fitting.fit_statistics.fit_statistics`), when the fit was asked for
        them with ``statistics=True``; ``None`` otherwise.
    """

    n_points: int
    omega0_rad_s: float
    omega0_stderr_rad_s: float | None
    tau_s: float
    tau_stderr_s: float | None
    tau_ci95_s: tuple[float | None, float | None]
    ci_method: str
    covariance: NDArray[np.float64] | None
    sigma_rad_s: float
    fitted_rad_s: NDArray[np.float64]
    residuals_rad_s: NDArray[np.float64]
    weighted: bool
    chi2: float | None
    chi2_reduced: float | None
    chi2_p_value: float | None
    omega0_stderr_scaled_rad_s: float | None
    tau_stderr_scaled_s: float | None
    tau_ci95_scaled_s: tuple[float | None, float | None] | None
    dof: int
    outside_domain: NDArray[np.bool_]
    respin_after_s: float | None
    warnings: tuple[str, ...]
    success: bool
    message: str
    nfev: int
    excluded: NDArray[np.bool_]
    n_fitted: int
    statistics: FitStatistics | None


def _log_linear_start(
    u: NDArray[np.float64], y: NDArray[np.float64], w: NDArray[np.float64]
) -> float:
    """Scaled decay rate from a weighted straight-line fit of ln|y| against u.

    Only samples of the dominant sign enter (the exponential keeps its sign); a non-positive
    rate cannot be logged. Returns 1.0 (one e-fold over the span) when fewer than two such
    samples remain.
    """
    sign = 1.0 if np.sum(y) >= 0.0 else -1.0
    keep = sign * y > 0.0
    if np.count_nonzero(keep) < 2:
        return 1.0
    uk = u[keep]
    z = np.log(sign * y[keep])
    # Var(ln y) ≈ s²/y², so weights y²/s² make the line fit the first-order image of (4.2).
    wk = w[keep] * y[keep] ** 2
    sw = float(wk.sum())
    um = inner(wk, uk) / sw
    zm = inner(wk, z) / sw
    du = uk - um
    suu = inner(wk * du, du)
    if suu <= 0.0:
        return 1.0
    return -inner(wk * du, z - zm) / suu


def fit_interval(
    t_s: ArrayLike,
    omega_rad_s: ArrayLike,
    *,
    sigma_rad_s: ArrayLike | None = None,
    domain_rad_s: Sequence[float] | None = None,
    threshold_rad_s: float | None = None,
    excluded: ArrayLike | None = None,
    statistics: bool = False,
) -> IntervalFit:
    """Fit Ω(t) = Ω₀·exp(−t/τ), the solution (4.2) of (4.1), to one free-motion interval.

    Minimises L(Ω₀, τ) = Σ [ω₁⁽ⁱ⁾ − Ω(tᵢ)]² as in §4 of the damping paper, or the χ² with the
    given measurement sigma; reports σ = [L/N]^½ (the paper's measure, L unweighted), standard
    errors, and a 95% profile-likelihood interval for τ.

    Parameters
    ----------
    t_s : array_like, shape (N_all,)
        Sample times measured from the interval start t₀ (s), strictly increasing; N_all >= 2.
    omega_rad_s : array_like, shape (N_all,)
        Measured rates ω₁ (rad/s). Either sign; the curve keeps the sign of Ω₀.
    sigma_rad_s : float or array_like of shape (N_all,), optional
        Measurement standard deviation (rad/s) for a weighted fit. ``None`` (default) gives the
        paper's unweighted fit, with the error variance estimated from the residuals.
    domain_rad_s : (float, float), optional
        Applicability domain (lo, hi) on |Ω| (rad/s), used only to flag ``outside_domain``.
    threshold_rad_s : float, optional
        Rate (rad/s, > 0) whose crossing by the fitted |Ω(t)| gives ``respin_after_s``.
    excluded : array_like, optional
        Points to leave out of the fit (outliers): a boolean mask of shape (N_all,) or a
        sequence of 0-based indices (repeats allowed). At least two points must remain. The
        excluded points still get their fitted value and residual against the curve fitted
        without them; σ, χ², the degrees of freedom and the intervals use the N fitted points.
    statistics : bool, optional
        Also compute the :class:`~spinlab.fitting.fit_statistics.FitStatistics` (correlation,
        AIC/BIC, Wald intervals, runs test, Durbin–Watson, leverages). Off by default: it costs
        about as much as a small fit again, which matters to callers fitting thousands of
        intervals.

    Returns
    -------
    IntervalFit
        The fitted parameters, their uncertainties, and per-point values.

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) for non-finite or non-numeric input, shapes that differ, fewer than
        two points, times that do not strictly increase, sigma <= 0, a domain that is not
        0 <= lo < hi, a threshold <= 0, or an ``excluded`` that is not a mask of the right
        shape or indices in range, or leaves fewer than two points; ``field`` names the
        argument.
    RuntimeError
        When the nonlinear least-squares solver does not converge.
    """
    t, omega, sigma, domain, threshold = checked_fit_inputs(
        t_s, omega_rad_s, sigma_rad_s, domain_rad_s, threshold_rad_s
    )
    t_all, omega_all, sigma_all = t, omega, sigma
    excluded_mask = checked_excluded(excluded, t_all.size)
    if excluded is not None:
        keep = ~excluded_mask
        t, omega = t_all[keep], omega_all[keep]
        sigma = None if sigma_all is None else sigma_all[keep]
    n = t.size

    span = float(t[-1] - t[0])
    u = (t - t[0]) / span
    rate_scale = float(np.max(np.abs(omega)))
    if rate_scale == 0.0:
        rate_scale = 1.0
    y = omega / rate_scale
    sqrt_w = np.ones(n) if sigma is None else rate_scale / sigma
    w = sqrt_w**2
    if not (np.all(np.isfinite(w)) and np.all(w > 0.0)):
        # Rates some 150 orders of magnitude below their sigma (or above it): the weights
        # under- or overflow and the weighted problem has no meaning in floating point.
        raise ParameterValueError(
            "sigma_rad_s", "is out of all proportion to the rates: the weights under- or overflow"
        )
    b_max = _COLLAPSE_EFOLDS / float(u[1])

    def residuals(p: NDArray[np.float64]) -> NDArray[np.float64]:
        result: NDArray[np.float64] = sqrt_w * (p[0] * decay_factor(float(p[1]), u) - y)
        return result

    def jacobian(p: NDArray[np.float64]) -> NDArray[np.float64]:
        e = sqrt_w * decay_factor(float(p[1]), u)
        return np.column_stack((e, -p[0] * u * e))

    b_start = min(max(_log_linear_start(u, y, w), 0.0), b_max)
    start = np.array([best_amplitude(b_start, u, y, w), b_start])
    # Levenberg–Marquardt (MINPACK) first: it needs no BLAS, so it stays fast on long intervals
    # when the cores are busy, and it is the cheaper solver for small ones. Only when its
    # optimum leaves 0 <= b <= b_max (no decay, growth, or a curve collapsed onto the first
    # sample) or it fails is the problem solved again with the bounds (trust-region reflective).
    solution = least_squares(
        residuals, start, jac=jacobian, method="lm", x_scale="jac", max_nfev=_MAX_NFEV
    )
    if not (_converged(solution.status, solution.x) and 0.0 <= solution.x[1] <= b_max):
        solution = least_squares(
            residuals,
            start,
            jac=jacobian,
            bounds=(np.array([-np.inf, 0.0]), np.array([np.inf, b_max])),
            method="trf",
            x_scale="jac",
            max_nfev=_MAX_NFEV,
        )
        if not _converged(solution.status, solution.x):
            raise RuntimeError(f"the spin-decay fit did not converge: {solution.message}")

    b = float(solution.x[1])
    s_min = profile_objective(b, u, y, w)
    # Where the objective flattens out towards a bound the solver stops at an arbitrary point of
    # the plateau; a bound that fits as well is reported instead, so that flat data get τ = ∞
    # and a curve that collapses onto the first sample gets τ at its lower bound.
    tolerance = 1e-13 * inner(w, y * y)
    for bound in (0.0, b_max):
        s_bound = profile_objective(bound, u, y, w)
        if bound != b and s_bound <= s_min + tolerance:
            b, s_min = bound, min(s_bound, s_min)
            break
    amplitude = best_amplitude(b, u, y, w)

    warnings: list[str] = []
    at_zero = b == 0.0
    at_collapse = b >= b_max * (1.0 - 1e-9)
    if n == 2:
        warnings.append(_W_TWO_POINTS)
    if at_zero:
        warnings.append(_W_NO_DECAY)
    elif at_collapse:
        warnings.append(_W_COLLAPSED)

    tau = math.inf if at_zero else span / b
    growth_exponent = b * float(t[0]) / span
    if growth_exponent > _MAX_EXPONENT:
        raise ParameterValueError(
            "t_s",
            "the first sample lies so many decay times after t = 0 that Ω₀ = Ω(0) overflows; "
            "measure the times from the interval start",
        )
    omega0 = rate_scale * amplitude * math.exp(growth_exponent)
    fitted_all = rate_scale * amplitude * decay_factor(b, (t_all - t[0]) / span)
    resid_all = omega_all - fitted_all
    resid = resid_all[~excluded_mask]
    dof = n - 2

    normal_inverse = _normal_inverse(amplitude, b, u, sqrt_w)
    covariance = _covariance(
        normal_inverse,
        amplitude,
        b,
        s_min,
        dof,
        weighted=sigma is not None,
        rate_scale=rate_scale,
        span=span,
        t_first=float(t[0]),
    )
    if at_zero or at_collapse:
        covariance = None
    elif n == 2 and sigma is None:
        warnings.append(_W_TWO_POINTS_UNWEIGHTED)
    elif covariance is None:
        warnings.append(_W_SINGULAR)

    ci, ci_method = _tau_interval(
        b, s_min, b_max, span, n, u, y, w, weighted=sigma is not None, normal_inverse=normal_inverse
    )
    if ci_method != CI_NONE:
        if ci[1] is None:
            warnings.append(_W_CI_OPEN_ABOVE)
        if ci[0] is None:
            warnings.append(_W_CI_OPEN_BELOW)

    if domain is None:
        outside = np.zeros(t_all.size, dtype=np.bool_)
    else:
        magnitude = np.abs(omega_all)
        outside = (magnitude < domain[0]) | (magnitude > domain[1])
        n_out = int(np.count_nonzero(outside & ~excluded_mask))
        if n_out:
            warnings.append(
                f"{n_out} of {n} fitted points lie outside the applicability domain of the "
                "decay law (4.1); they are fitted all the same"
            )

    chi2 = None if sigma is None else float(np.sum((resid / sigma) ** 2))
    chi2_reduced = None if chi2 is None or dof == 0 else chi2 / dof
    p_value: float | None = None
    ci_scaled: tuple[float | None, float | None] | None = None
    stderr_scaled: tuple[float | None, float | None] = (None, None)
    if chi2 is not None and chi2_reduced is not None:
        p_value = float(chi2_dist.sf(chi2, dof))
        if p_value < CHI2_REJECT_LEVEL:
            warnings.append(_chi2_rejects_sigma(chi2_reduced, dof, p_value))
        # The same profile with the variance estimated from the residuals: the F-based interval
        # of the unweighted fit applied to the weighted objective (s_min is χ² here).
        scaled, scaled_method = _tau_interval(
            b, s_min, b_max, span, n, u, y, w, weighted=False, normal_inverse=normal_inverse
        )
        if scaled_method != CI_NONE:
            ci_scaled = scaled
            # Open where the stated-sigma interval is closed: the open ends are news.
            if any(s is None and c is not None for s, c in zip(scaled, ci, strict=True)):
                warnings.append(_W_CI_OPEN_SCALED)
        if covariance is not None:
            factor = math.sqrt(chi2_reduced)
            stderr_scaled = (
                factor * math.sqrt(covariance[0, 0]),
                factor * math.sqrt(covariance[1, 1]),
            )
    result = IntervalFit(
        n_points=t_all.size,
        omega0_rad_s=omega0,
        omega0_stderr_rad_s=None if covariance is None else math.sqrt(covariance[0, 0]),
        tau_s=tau,
        tau_stderr_s=None if covariance is None else math.sqrt(covariance[1, 1]),
        tau_ci95_s=ci,
        ci_method=ci_method,
        covariance=covariance,
        sigma_rad_s=math.sqrt(inner(resid, resid) / n),
        fitted_rad_s=fitted_all,
        residuals_rad_s=resid_all,
        weighted=sigma is not None,
        chi2=chi2,
        chi2_reduced=chi2_reduced,
        chi2_p_value=p_value,
        omega0_stderr_scaled_rad_s=stderr_scaled[0],
        tau_stderr_scaled_s=stderr_scaled[1],
        tau_ci95_scaled_s=ci_scaled,
        dof=dof,
        outside_domain=outside,
        respin_after_s=_respin_time(omega0, tau, threshold),
        warnings=tuple(warnings),
        success=True,
        message=str(solution.message),
        nfev=int(solution.nfev),
        excluded=excluded_mask,
        n_fitted=n,
        statistics=None,
    )
    if not statistics:
        return result
    return replace(
        result, statistics=fit_statistics(t_all, omega_all, result, sigma_rad_s=sigma_all)
    )


def _chi2_rejects_sigma(chi2_reduced: float, dof: int, p_value: float) -> str:
    return (
        f"the χ² test rejects the stated measurement sigma at the 1% level (χ²ᵣ = "
        f"{chi2_reduced:.3g} on {dof} degrees of freedom, p = {p_value:.2g}): the error bars and "
        "the interval that take it as exact are too narrow; those with σ·√χ²ᵣ do not"
    )


def _converged(status: int, x: NDArray[np.float64]) -> bool:
    """Whether ``least_squares`` stopped on a convergence test at a finite point."""
    return status > 0 and bool(np.all(np.isfinite(x)))


def _normal_inverse(
    amplitude: float, b: float, u: NDArray[np.float64], sqrt_w: NDArray[np.float64]
) -> NDArray[np.float64] | None:
    """(JᵀWJ)⁻¹ of the scaled model A·exp(−b·u) at (A, b), or None when it is ill-conditioned."""
    e = sqrt_w * decay_factor(b, u)
    g = -amplitude * u * e
    jtj = np.array([[inner(e, e), inner(e, g)], [inner(e, g), inner(g, g)]])
    if not np.all(np.isfinite(jtj)) or np.linalg.cond(jtj) > _MAX_CONDITION:
        return None
    inverse: NDArray[np.float64] = np.linalg.inv(jtj)
    return inverse


def _covariance(
    normal_inverse: NDArray[np.float64] | None,
    amplitude: float,
    b: float,
    s_min: float,
    dof: int,
    *,
    weighted: bool,
    rate_scale: float,
    span: float,
    t_first: float,
) -> NDArray[np.float64] | None:
    """Linearised covariance of (Ω₀, τ), or None when it cannot be estimated.

    cov(A, b) = s²·(JᵀWJ)⁻¹ in the scaled variables, with s² = 1 for a weighted fit (sigma
    taken as exact) and s² = S_min/(N − 2) for an unweighted one; it is then carried to (Ω₀, τ)
    with the Jacobian of Ω₀ = A·exp(b·t₁/span)·scale, τ = span/b.
    """
    if normal_inverse is None or b <= 0.0 or (not weighted and dof == 0):
        return None
    variance = 1.0 if weighted else s_min / dof
    cov_ab = variance * normal_inverse
    growth = math.exp(b * t_first / span)
    g = np.array(
        [
            [rate_scale * growth, rate_scale * amplitude * growth * t_first / span],
            [0.0, -span / b**2],
        ]
    )
    cov: NDArray[np.float64] = g @ cov_ab @ g.T
    return cov


def _tau_interval(
    b: float,
    s_min: float,
    b_max: float,
    span: float,
    n: int,
    u: NDArray[np.float64],
    y: NDArray[np.float64],
    w: NDArray[np.float64],
    *,
    weighted: bool,
    normal_inverse: NDArray[np.float64] | None,
) -> tuple[tuple[float | None, float | None], str]:
    """95% profile-likelihood interval of τ and the name of the method.

    Weighted (sigma known): {τ : S(τ) − S_min ≤ χ²₁(0.95)} with S the χ² profile.
    Unweighted: {τ : (S(τ) − S_min)/(S_min/(N − 2)) ≤ F(1, N − 2; 0.95)}, the exact interval
    for a linear model, and the standard choice when the error variance is estimated.
    """
    if weighted:
        delta = _CHI2_1_95
        method = CI_PROFILE_CHI2
    elif n > 2:
        delta = s_min * _f_quantile(n - 2) / (n - 2)
        method = CI_PROFILE_F
    else:
        return (None, None), CI_NONE
    if delta <= 0.0:
        # Residuals are exactly zero: the profile set is the single point b (for b = 0 that is
        # τ = ∞, which has no interval to report).
        if b == 0.0:
            return (None, None), CI_NONE
        return (span / b, span / b), method
    step = None if normal_inverse is None else math.sqrt(delta * normal_inverse[1, 1])
    ends = profile_interval(b, s_min, delta, b_max, u, y, w, step=step)
    if ends.b_hi is not None and ends.b_hi <= 0.0:
        # The set did not resolve beyond b = 0 (τ = ∞): as for exact data, no interval.
        return (None, None), CI_NONE
    tau_lo = None if ends.b_hi is None else span / ends.b_hi
    tau_hi = None if ends.b_lo is None or ends.b_lo <= 0.0 else span / ends.b_lo
    return (tau_lo, tau_hi), method


@lru_cache(maxsize=256)
def _f_quantile(dof: int) -> float:
    """F(1, dof; 0.95), cached: the distribution call costs more than a small fit."""
    return float(f_dist.ppf(_CONFIDENCE, 1, dof))


def _respin_time(omega0: float, tau: float, threshold: float | None) -> float | None:
    """Time from t₀ at which |Ω₀|·exp(−t/τ) of (4.2) falls below the threshold."""
    if threshold is None or math.isinf(tau):
        return None
    magnitude = abs(omega0)
    if magnitude <= threshold:
        return 0.0
    return tau * math.log(magnitude / threshold)
