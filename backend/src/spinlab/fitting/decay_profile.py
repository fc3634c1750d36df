"""Profile of the least-squares objective of the exponential decay law (4.2) over the decay rate.

For a fixed decay rate the model Ω(t) = A·exp(−b·u) of (4.2) is linear in its amplitude A, so
the best amplitude has a closed form and the objective minimised over A,

    S(b) = min_A Σ wᵢ [yᵢ − A·exp(−b·uᵢ)]² ,

is a cheap one-dimensional function. That makes the profile-likelihood confidence interval of
τ a pair of scalar root-finding problems instead of a sequence of nonlinear refits.

Everything here works in the dimensionless variables of :mod:`spinlab.fitting.spin_decay`:
``u`` is time divided by the interval's span (so ``u`` runs from 0 to 1), ``y`` is the rate
divided by a rate scale and ``b`` = span/τ is the decay over the whole interval in e-folds.
``w`` are the weights 1/sᵢ² in the same scaled units (all ones for an unweighted fit).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

__all__ = [
    "ProfileInterval",
    "best_amplitude",
    "decay_factor",
    "inner",
    "profile_interval",
    "profile_objective",
]

#: Largest |b·u| evaluated. Beyond exp(−300) ≈ 5e-131 the curve is zero for every purpose, and
#: capping there keeps the factors and their squares normal doubles: subnormal arithmetic is two
#: orders of magnitude slower. The cap also keeps exp(+b·u) finite for the negative b an
#: unconstrained solver may try.
_MAX_EFOLDS = 300.0

#: Trial points on each side of the optimum lie at geometrically growing distances (ratio 2),
#: so that the crossing nearest to the optimum is bracketed before Brent's method refines it;
#: without a linearised half-width the first distance is 1/64 of max(b, 1).
_GRID_RATIO = 2.0
_GRID_FIRST = 1.0 / 64.0


#: Length from which :func:`inner` avoids BLAS. OpenBLAS splits long dot products over threads;
#: on a machine whose cores are busy the threads wait for each other and one 100,000-element
#: dot product takes milliseconds instead of tens of microseconds.
_BLAS_FREE_FROM = 4096


def inner(a: NDArray[np.float64], b: NDArray[np.float64]) -> float:
    """Σ aᵢbᵢ of two vectors of equal length, without multithreaded BLAS for long vectors."""
    if a.size < _BLAS_FREE_FROM:
        return float(np.dot(a, b))
    return float(np.einsum("i,i->", a, b))


def decay_factor(b: float, u: NDArray[np.float64]) -> NDArray[np.float64]:
    """exp(−b·u) of (4.2), with |b·u| capped at :data:`_MAX_EFOLDS`.

    Parameters
    ----------
    b : float
        Scaled decay rate; ``b >= 0`` for the model, negative values occur only inside the
        unconstrained solver.
    u : ndarray, shape (N,)
        Scaled times, ``u >= 0``.

    Returns
    -------
    ndarray, shape (N,)
        The decay factors, in (0, 1] for b >= 0.
    """
    e: NDArray[np.float64] = np.exp(-np.clip(b * u, -_MAX_EFOLDS, _MAX_EFOLDS))
    return e


@dataclass(frozen=True)
class ProfileInterval:
    """Ends of a confidence interval of the scaled decay rate ``b``, from the profile.

    Attributes
    ----------
    b_lo : float | None
        Lower end; ``None`` when the profile stays below the threshold down to ``b = 0``
        (no decay is compatible with the data).
    b_hi : float | None
        Upper end; ``None`` when the profile stays below the threshold up to ``b_max``
        (arbitrarily fast decay is compatible with the data).
    """

    b_lo: float | None
    b_hi: float | None


def best_amplitude(
    b: float, u: NDArray[np.float64], y: NDArray[np.float64], w: NDArray[np.float64]
) -> float:
    """Closed-form least-squares amplitude of (4.2) for a fixed scaled decay rate ``b``.

    Parameters
    ----------
    b : float
        Scaled decay rate (span/τ), ``b >= 0``.
    u, y, w : ndarray, shape (N,)
        Scaled times in [0, 1] (``u[0] == 0``), scaled rates and weights.

    Returns
    -------
    float
        A = Σ wᵢ yᵢ eᵢ / Σ wᵢ eᵢ² with eᵢ = exp(−b·uᵢ); the denominator is at least w₀ because
        u₀ = 0, so it never vanishes.
    """
    e = decay_factor(b, u)
    we = w * e
    return inner(we, y) / inner(we, e)


def profile_objective(
    b: float, u: NDArray[np.float64], y: NDArray[np.float64], w: NDArray[np.float64]
) -> float:
    """Objective S(b) = Σ wᵢ [yᵢ − A(b)·exp(−b·uᵢ)]² minimised over the amplitude of (4.2).

    The sum is formed from the residuals rather than as Σwy² − (Σwye)²/Σwe², which would lose
    all significant digits when the fit is very good.

    Parameters
    ----------
    b : float
        Scaled decay rate, ``b >= 0``.
    u, y, w : ndarray, shape (N,)
        Scaled times (``u[0] == 0``), scaled rates and weights.

    Returns
    -------
    float
        The profiled weighted residual sum of squares (dimensionless).
    """
    e = decay_factor(b, u)
    we = w * e
    amplitude = inner(we, y) / inner(we, e)
    r = y - amplitude * e
    return inner(w * r, r)


def profile_interval(
    b_hat: float,
    s_min: float,
    delta: float,
    b_max: float,
    u: NDArray[np.float64],
    y: NDArray[np.float64],
    w: NDArray[np.float64],
    *,
    step: float | None = None,
) -> ProfileInterval:
    """Ends of the set {b : S(b) − s_min <= delta} that contains the optimum ``b_hat``.

    The root is sought in g(b) = √(S(b) − s_min) − √delta, which is close to linear in b near
    the optimum (S is close to quadratic there), so Brent's method needs only a few profile
    evaluations. On each side of ``b_hat`` trial points at distances step, 2·step, 4·step, …
    bracket the crossing nearest to the optimum; a side on which the profile never exceeds the
    threshold inside [0, b_max] is open.

    Parameters
    ----------
    b_hat : float
        Scaled decay rate at the minimum of the profile, ``0 <= b_hat <= b_max``.
    s_min : float
        S(b_hat).
    delta : float
        Rise of the profile above ``s_min`` that bounds the confidence set, > 0.
    b_max : float
        Largest scaled decay rate considered (beyond it the curve (4.2) has collapsed onto
        the first sample and the profile is flat).
    u, y, w : ndarray, shape (N,)
        Scaled times, rates and weights.
    step : float, optional
        First trial distance from ``b_hat``, ideally the linearised half-width
        √(delta·[(JᵀWJ)⁻¹]_bb); max(b_hat, 1)/64 when not given.

    Returns
    -------
    ProfileInterval
        The ends in scaled decay rate, ``None`` for an open side.
    """
    root_delta = math.sqrt(delta)

    def excess(b: float) -> float:
        return math.sqrt(max(profile_objective(b, u, y, w) - s_min, 0.0)) - root_delta

    def crossing(inner: float, outer: float) -> float:
        # With nearly exact data, delta can fall below the rounding error of S itself, and
        # the profile then looks "above the threshold" already at the inner point. The set
        # is narrower than the arithmetic resolves: its end is that inner point.
        if excess(inner) >= 0.0:
            return inner
        lo, hi = sorted((inner, outer))
        return float(brentq(excess, lo, hi, xtol=xtol, rtol=1e-10))

    scale = max(b_hat, 1.0)
    first = step if step is not None and math.isfinite(step) and step > 0.0 else None
    if first is None:
        first = _GRID_FIRST * scale
    xtol = 1e-12 * scale

    # Lower side: the trial points stop at b = 0 itself.
    b_lo: float | None = None
    if b_hat > 0.0:
        inner = b_hat
        distance = first
        while True:
            trial = max(b_hat - distance, 0.0)
            if excess(trial) > 0.0:
                b_lo = crossing(inner, trial)
                break
            if trial == 0.0:
                break
            inner = trial
            distance *= _GRID_RATIO

    b_hi: float | None = None
    inner = b_hat
    distance = first
    while True:
        trial = min(b_hat + distance, b_max)
        if excess(trial) > 0.0:
            b_hi = crossing(inner, trial)
            break
        if trial == b_max:
            break
        inner = trial
        distance *= _GRID_RATIO

    return ProfileInterval(b_lo=b_lo, b_hi=b_hi)
