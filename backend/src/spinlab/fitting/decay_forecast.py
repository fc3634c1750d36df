"""Forecast of the spin rate under the decay law (4.2) with the uncertainty of Ω₀ and τ.

Ω(t) = Ω₀·exp(−t/τ) (4.2) is certain once Ω₀ and τ are; what is uncertain is τ (and Ω₀). This
module draws samples of them and turns the samples into a forecast band of Ω(t):

* :func:`tau_samples` — τ from a mean and a spread, e.g. the across-interval statistics of
  :mod:`spinlab.fitting.tau_summary` (the paper's 8.50 ± 1.46 d): log-normal with that mean
  and standard deviation (τ > 0, skewed towards long τ as 1/b is when the decay rate b is
  roughly normal), or normal truncated to τ > 0;
* :func:`decay_parameter_samples` — (Ω₀, τ) of one fitted interval, from the fit's estimates
  and covariance (``IntervalFit.covariance``): bivariate normal in (ln|Ω₀|, ln τ) with the
  covariance carried over to first order, cov_ln = D·cov·D, D = diag(1/Ω₀, 1/τ). To first order
  this is the fit's Gaussian, and unlike a normal in (Ω₀, τ) it never draws τ ≤ 0 when the
  error bar of τ is large;
* :func:`tau_posterior_samples` — τ of one fitted interval from its marginal posterior, the
  profile of the objective carried through the Gaussian integral over Ω₀ (flat priors on Ω₀
  and on the decay rate 1/τ; for an unweighted fit the unknown error variance integrated out
  with the prior 1/σ):

      p(b) ∝ (Σ wᵢeᵢ²)^(−½) · exp(−S(b)/2)          weighted (σ known),
      p(b) ∝ (Σ wᵢeᵢ²)^(−½) · S(b)^(−(N − 1)/2)      unweighted,

  with b the decay rate, eᵢ = exp(−b·tᵢ) and S(b) the objective minimised over Ω₀
  (:mod:`spinlab.fitting.decay_profile`). Unlike the Gaussian of the covariance it follows the
  skew of τ on few points, and it gives τ = ∞ its weight when the data do not exclude "no
  decay";
* :func:`forecast_band` — the median and the central ``confidence`` band of Ω(t) over the
  samples, computed in blocks of times so that memory stays bounded whatever the number of
  samples.

Every draw comes from ``numpy.random.default_rng(seed)``: the same seed gives the same samples.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.special import ndtr, ndtri

from spinlab.fitting.decay_profile import decay_factor, inner, profile_objective
from spinlab.fitting.fit_inputs import checked_sigma, checked_vector
from spinlab.parameter_checks import ParameterValueError, check_finite, check_positive

if TYPE_CHECKING:
    from spinlab.fitting.spin_decay import IntervalFit

__all__ = [
    "MAX_SAMPLES",
    "TAU_LOGNORMAL",
    "TAU_NORMAL",
    "DecayForecast",
    "band_quantiles",
    "checked_confidence",
    "checked_samples",
    "checked_tau_samples",
    "decay_parameter_samples",
    "forecast_band",
    "tau_posterior_samples",
    "tau_samples",
]

#: ``distribution`` of :func:`tau_samples`: log-normal with the given mean and deviation.
TAU_LOGNORMAL = "lognormal"
#: ``distribution`` of :func:`tau_samples`: normal truncated to τ > 0.
TAU_NORMAL = "normal"
#: Largest number of Monte Carlo samples accepted (memory: a few arrays of this length).
MAX_SAMPLES = 2_000_000
#: Number of (sample, time) values evaluated at once by the band (≈ 64 MB of doubles).
_BLOCK_VALUES = 8_000_000


def checked_samples(n_samples: int) -> int:
    """``n_samples`` as an int in [1, MAX_SAMPLES], or raise (field "n_samples")."""
    if isinstance(n_samples, bool) or not isinstance(n_samples, (int, np.integer)):
        raise ParameterValueError("n_samples", f"must be an integer, got {n_samples!r}")
    if not 1 <= n_samples <= MAX_SAMPLES:
        raise ParameterValueError("n_samples", f"must lie in [1, {MAX_SAMPLES}], got {n_samples}")
    return int(n_samples)


def checked_confidence(confidence: float) -> float:
    """``confidence`` as a float in (0, 1), or raise (field "confidence")."""
    c = check_finite("confidence", confidence)
    if not 0.0 < c < 1.0:
        raise ParameterValueError("confidence", f"must satisfy 0 < confidence < 1, got {c!r}")
    return c


def tau_samples(
    tau_mean_s: float,
    tau_std_s: float,
    n_samples: int,
    *,
    seed: int,
    distribution: str = TAU_LOGNORMAL,
) -> NDArray[np.float64]:
    """Samples of the decay time τ of (4.2) from its mean and standard deviation.

    Parameters
    ----------
    tau_mean_s : float
        Mean of τ, s (> 0).
    tau_std_s : float
        Standard deviation of τ, s (>= 0; 0 gives n copies of the mean).
    n_samples : int
        Number of samples, 1 ≤ n ≤ :data:`MAX_SAMPLES`.
    seed : int
        Seed of ``numpy.random.default_rng``.
    distribution : {"lognormal", "normal"}
        :data:`TAU_LOGNORMAL`: ln τ normal with σ² = ln(1 + (std/mean)²), μ = ln mean − σ²/2,
        so that τ has exactly the given mean and deviation. :data:`TAU_NORMAL`: normal with
        the given mean and deviation, truncated to τ > 0 (drawn by inverting the truncated
        distribution function; when the truncation matters, the mean of the samples exceeds
        the given one).

    Returns
    -------
    ndarray, shape (n_samples,)
        τ, s, all > 0.

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) for a mean <= 0, a negative deviation, a bad ``n_samples`` or an
        unknown distribution.
    """
    mean = check_positive("tau_mean_s", tau_mean_s)
    std = check_finite("tau_std_s", tau_std_s)
    if std < 0.0:
        raise ParameterValueError("tau_std_s", f"must not be negative, got {std!r}")
    n = checked_samples(n_samples)
    if distribution not in (TAU_LOGNORMAL, TAU_NORMAL):
        raise ParameterValueError(
            "distribution", f"must be {TAU_LOGNORMAL!r} or {TAU_NORMAL!r}, got {distribution!r}"
        )
    rng = np.random.default_rng(seed)
    if std == 0.0:
        return np.full(n, mean)
    if distribution == TAU_LOGNORMAL:
        s2 = math.log1p((std / mean) ** 2)
        out: NDArray[np.float64] = np.exp(rng.normal(math.log(mean) - 0.5 * s2, math.sqrt(s2), n))
        return out
    floor = float(ndtr(-mean / std))
    u = floor + (1.0 - floor) * rng.random(n)
    # u = 1 exactly would give +inf; random() is in [0, 1), so only the floor end can be hit,
    # and there ndtri gives the bound τ = 0 itself, which the maximum keeps off zero.
    tau = mean + std * ndtri(u)
    tiny = np.finfo(np.float64).tiny
    result: NDArray[np.float64] = np.maximum(tau, tiny)
    return result


def decay_parameter_samples(
    omega0_rad_s: float,
    tau_s: float,
    covariance: ArrayLike,
    n_samples: int,
    *,
    seed: int,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Joint samples of (Ω₀, τ) of (4.2) from a fit's estimates and covariance.

    Parameters
    ----------
    omega0_rad_s : float
        Fitted Ω₀, rad/s, non-zero (either sign; the samples keep it).
    tau_s : float
        Fitted τ, s, finite and > 0.
    covariance : array_like, shape (2, 2)
        Covariance of (Ω₀, τ) in (rad/s, s), symmetric positive semi-definite
        (``IntervalFit.covariance``).
    n_samples : int
        Number of samples, 1 ≤ n ≤ :data:`MAX_SAMPLES`.
    seed : int
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    (ndarray, ndarray), each of shape (n_samples,)
        Ω₀ (rad/s) and τ (s) samples, paired: (ln|Ω₀|, ln τ) bivariate normal around the
        estimates with the covariance D·cov·D, D = diag(1/Ω₀, 1/τ).

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) for Ω₀ = 0, τ not finite and positive (a fit without decay has no
        forecast uncertainty to sample), or a covariance that is not a finite symmetric
        positive semi-definite 2 × 2 matrix.
    """
    omega0 = check_finite("omega0_rad_s", omega0_rad_s)
    if omega0 == 0.0:
        raise ParameterValueError("omega0_rad_s", "must not be zero")
    tau = check_positive("tau_s", tau_s)
    n = checked_samples(n_samples)
    try:
        cov = np.asarray(covariance, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError("covariance", "must be a 2 × 2 array of numbers") from exc
    if cov.shape != (2, 2) or not np.all(np.isfinite(cov)):
        raise ParameterValueError("covariance", f"must be a finite 2 × 2 array, got {cov.shape}")
    if not np.allclose(cov, cov.T, rtol=1e-9, atol=0.0):
        raise ParameterValueError("covariance", "must be symmetric")
    d = np.array([1.0 / omega0, 1.0 / tau])
    cov_ln = cov * np.outer(d, d)
    eigenvalues, vectors = np.linalg.eigh(cov_ln)
    if eigenvalues[0] < -1e-12 * max(abs(eigenvalues[1]), 1e-300):
        raise ParameterValueError("covariance", "must be positive semi-definite")
    root = vectors * np.sqrt(np.maximum(eigenvalues, 0.0))
    z = np.random.default_rng(seed).standard_normal((n, 2)) @ root.T
    omega_samples: NDArray[np.float64] = omega0 * np.exp(z[:, 0])
    tau_samples_s: NDArray[np.float64] = tau * np.exp(z[:, 1])
    return omega_samples, tau_samples_s


#: Posterior grid: points over the whole support (a dense grid of as many covers the core),
#: and the fall of the log density, from its peak, at which the support may stop.
_POSTERIOR_POINTS = 2001
_POSTERIOR_REACH = 50.0


def tau_posterior_samples(
    t_s: ArrayLike,
    omega_rad_s: ArrayLike,
    fit: IntervalFit,
    n_samples: int,
    *,
    seed: int,
    sigma_rad_s: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """Samples of τ of one interval from its marginal posterior given the fit's data.

    See the module notes for the density. The flat prior on the decay rate b is taken on
    [0, b_max], b_max the fit's collapse bound (exp(−b·t₁) = e⁻⁵⁰ at the second fitted
    sample): the data cannot exclude a curve that collapses onto the first point, so the
    posterior keeps a low plateau out to there (0.3 % of the mass for the Salyut-7 interval 4,
    unweighted) and would be improper without the bound. The density is tabulated on a grid
    dense over its core and coarse over the tails, cut where it has fallen by e⁻⁵⁰, and
    sampled by inverting its distribution function.

    Parameters
    ----------
    t_s, omega_rad_s : array_like, shape (N_all,)
        The data the fit was made on (s from t₀, rad/s); excluded points are left out.
    fit : IntervalFit
        The fit (:func:`~spinlab.fitting.spin_decay.fit_interval`) of those data.
    n_samples : int
        Number of samples, 1 ≤ n ≤ :data:`MAX_SAMPLES`.
    seed : int
        Seed of ``numpy.random.default_rng``.
    sigma_rad_s : float or array_like, optional
        The sigma of a weighted fit, as given to it.

    Returns
    -------
    ndarray, shape (n_samples,)
        τ, s; ``math.inf`` for samples of decay rate 0.

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) for data that are not those of the fit, an unweighted fit of two
        points (no residual freedom: the posterior is improper), or a bad ``n_samples``.
    """
    t = checked_vector("t_s", t_s)
    omega = checked_vector("omega_rad_s", omega_rad_s)
    if t.shape != fit.fitted_rad_s.shape or omega.shape != t.shape:
        raise ParameterValueError("t_s", f"must be the {fit.n_points} points of the fit")
    if not np.allclose(omega - fit.fitted_rad_s, fit.residuals_rad_s, rtol=1e-9, atol=0.0):
        raise ParameterValueError("omega_rad_s", "are not the rates the fit was made on")
    n = checked_samples(n_samples)
    keep = ~fit.excluded
    tf, yf = t[keep], omega[keep]
    if sigma_rad_s is None and tf.size <= 2:
        raise ParameterValueError(
            "fit", "an unweighted fit of two points leaves no residual freedom: no posterior"
        )
    span = float(tf[-1] - tf[0])
    u = (tf - tf[0]) / span
    scale = float(np.max(np.abs(yf))) or 1.0
    y = yf / scale
    if sigma_rad_s is None:
        w = np.ones(tf.size)
    else:
        w = (scale / checked_sigma(sigma_rad_s, t.size)[keep]) ** 2
    b_hat = 0.0 if math.isinf(fit.tau_s) else span / fit.tau_s
    b_max = 50.0 / float(u[1])

    def log_density(b: float) -> float:
        e = decay_factor(b, u)
        s = profile_objective(b, u, y, w)
        norm_term = -0.5 * math.log(inner(w * e, e))
        if sigma_rad_s is None:
            return norm_term - 0.5 * (tf.size - 1) * math.log(max(s, 1e-300))
        return norm_term - 0.5 * s

    peak = log_density(b_hat)

    def reach(direction: float) -> tuple[float, float]:
        """How far from b_hat the density falls by e⁻² (the core) and by e⁻⁵⁰ (the end)."""
        step = max(b_hat, 1.0) / 256.0
        b, core = b_hat, math.nan
        while True:
            b = min(max(b + direction * step, 0.0), b_max)
            level = log_density(b)
            if math.isnan(core) and level < peak - 2.0:
                core = abs(b - b_hat)
            if level < peak - _POSTERIOR_REACH or b in (0.0, b_max):
                break
            step *= 1.5
        return (abs(b - b_hat) if math.isnan(core) else core), b

    core_lo, lo = reach(-1.0) if b_hat > 0.0 else (0.0, 0.0)
    core_hi, hi = reach(1.0)
    # dense where the probability is, coarse over the tails
    dense = np.linspace(max(lo, b_hat - 8.0 * core_lo), min(hi, b_hat + 8.0 * core_hi), 4001)
    grid = np.unique(np.concatenate((dense, np.linspace(lo, hi, _POSTERIOR_POINTS))))
    logp = np.array([log_density(float(b)) for b in grid])
    density = np.exp(logp - np.max(logp))
    cdf = np.concatenate(([0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * np.diff(grid))))
    cdf /= cdf[-1]
    b = np.interp(np.random.default_rng(seed).random(n), cdf, grid)
    with np.errstate(divide="ignore"):
        tau: NDArray[np.float64] = np.where(b > 0.0, span / np.maximum(b, 1e-300), math.inf)
    return tau


@dataclass(frozen=True)
class DecayForecast:
    """Median and central band of Ω(t) over samples of (Ω₀, τ), from :func:`forecast_band`.

    Attributes
    ----------
    t_s : ndarray, shape (P,)
        Times, s.
    median_rad_s : ndarray, shape (P,)
        Median of Ω(t) over the samples, rad/s.
    lower_rad_s, upper_rad_s : ndarray, shape (P,)
        Quantiles (1 − confidence)/2 and (1 + confidence)/2 of Ω(t), rad/s.
    confidence : float
        Probability content of the band.
    n_samples : int
        Number of samples M behind the quantiles.
    """

    t_s: NDArray[np.float64]
    median_rad_s: NDArray[np.float64]
    lower_rad_s: NDArray[np.float64]
    upper_rad_s: NDArray[np.float64]
    confidence: float
    n_samples: int


def band_quantiles(
    start_rad_s: NDArray[np.float64] | float,
    tau_s: NDArray[np.float64],
    elapsed_s: NDArray[np.float64],
    confidence: float,
) -> NDArray[np.float64]:
    """Quantiles (lower, median, upper) of start·exp(−elapsed/τ) over the samples.

    With one start for all samples the law is monotone in τ (increasing for a positive start),
    so its quantiles are the law applied to the quantiles of τ: O(M) once instead of a
    quantile over M values at every time. With a start per sample the values are formed and
    their quantiles taken in blocks of times, O(P·M log M).

    Parameters
    ----------
    start_rad_s : float or ndarray of shape (M,)
        Ω at elapsed = 0, common or per sample.
    tau_s : ndarray, shape (M,)
        τ of each sample, s.
    elapsed_s : ndarray, shape (P,)
        Times since the start, s (>= 0).
    confidence : float
        Band content.

    Returns
    -------
    ndarray, shape (3, P)
    """
    levels = np.array([0.5 * (1.0 - confidence), 0.5, 0.5 * (1.0 + confidence)])
    start = np.asarray(start_rad_s, dtype=np.float64)
    if start.ndim == 0:
        # decreasing in the decay rate 1/τ for a positive start, increasing for a negative one
        rate_levels = 1.0 - levels if start >= 0.0 else levels
        rates = np.quantile(1.0 / tau_s, rate_levels)
        common: NDArray[np.float64] = float(start) * np.exp(-np.outer(rates, elapsed_s))
        return common
    out = np.empty((3, elapsed_s.size))
    rate = 1.0 / tau_s
    block = max(1, _BLOCK_VALUES // max(tau_s.size, 1))
    for lo in range(0, elapsed_s.size, block):
        dt = elapsed_s[lo : lo + block]
        # (times, samples): the quantile runs along contiguous rows
        values = np.exp(-np.outer(dt, rate))
        values *= start[None, :]
        out[:, lo : lo + dt.size] = np.quantile(values, levels, axis=1)
    return out


def forecast_band(
    t_s: ArrayLike,
    omega0_samples_rad_s: ArrayLike,
    tau_samples_s: ArrayLike,
    *,
    confidence: float = 0.95,
) -> DecayForecast:
    """Median and central band of Ω(t) = Ω₀·exp(−t/τ) (4.2) over samples of (Ω₀, τ).

    Parameters
    ----------
    t_s : array_like, shape (P,)
        Times from the interval start t₀ (the t = 0 of Ω₀), s, >= 0.
    omega0_samples_rad_s : float or array_like of shape (M,)
        Ω₀ per sample (rad/s), paired with ``tau_samples_s``; a scalar for a known Ω₀.
    tau_samples_s : array_like, shape (M,)
        τ per sample, s, > 0 (``math.inf`` allowed: no decay).
    confidence : float, optional
        Probability content of the band, 0 < confidence < 1.

    Returns
    -------
    DecayForecast
        For samples of Ω₀ of either sign the quantiles are of the signed Ω(t).

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) for negative or non-finite times, τ <= 0 or NaN, shapes that do not
        pair, or a confidence outside (0, 1).
    """
    t = checked_vector("t_s", t_s)
    if np.any(t < 0.0):
        raise ParameterValueError("t_s", "times must be >= 0 (measured from t₀)")
    tau = checked_tau_samples(tau_samples_s)
    omega0 = np.asarray(omega0_samples_rad_s, dtype=np.float64)
    if omega0.ndim == 0:
        omega0 = np.full(tau.size, float(omega0))
    if omega0.shape != tau.shape or not np.all(np.isfinite(omega0)):
        raise ParameterValueError(
            "omega0_samples_rad_s",
            f"must be a finite scalar or have the shape of tau_samples_s {tau.shape}",
        )
    c = checked_confidence(confidence)
    q = band_quantiles(omega0, tau, t, c)
    return DecayForecast(
        t_s=t,
        median_rad_s=q[1],
        lower_rad_s=q[0],
        upper_rad_s=q[2],
        confidence=c,
        n_samples=int(tau.size),
    )


def checked_tau_samples(tau_samples_s: ArrayLike) -> NDArray[np.float64]:
    """τ samples as a 1-D array of positive values (inf allowed), at most MAX_SAMPLES."""
    try:
        tau = np.asarray(tau_samples_s, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError("tau_samples_s", "must be an array of numbers") from exc
    if tau.ndim != 1 or tau.size == 0:
        raise ParameterValueError("tau_samples_s", f"must be a non-empty 1-D array, {tau.shape}")
    if tau.size > MAX_SAMPLES:
        raise ParameterValueError("tau_samples_s", f"at most {MAX_SAMPLES} samples")
    if np.any(np.isnan(tau)) or np.any(tau <= 0.0):
        raise ParameterValueError("tau_samples_s", "every τ must be > 0 (inf for no decay)")
    return tau
