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

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

__all__ = [
    "ProfileInterval",
    "best_amplitude",
    "decay_factor",
    "profile_interval",
    "profile_objective",
]

#: Largest exponent b·u evaluated: exp(−700) ≈ 1e-304 is still a normal double, and stopping
#: there keeps the sums out of subnormal arithmetic, which is two orders of magnitude slower
#: and changes nothing at this level.
_MAX_EFOLDS = 700.0

#: The spacing of trial points on each side of the optimum, as fractions of the distance scale:
#: the first crossing of the threshold nearest to the optimum is bracketed on this geometric grid
#: before Brent's method refines it.
_GRID_RATIO = 2.0
_GRID_FIRST = 1.0 / 64.0


def decay_factor(b: float, u: NDArray[np.float64]) -> NDArray[np.float64]:
    """exp(−b·u) of (4.2), with the exponent capped at :data:`_MAX_EFOLDS`.

    Parameters
    ----------
    b : float
        Scaled decay rate, ``b >= 0``.
    u : ndarray, shape (N,)
        Scaled times, ``u >= 0``.

    Returns
    -------
    ndarray, shape (N,)
        The decay factors, in (0, 1].
    """
    e: NDArray[np.float64] = np.exp(-np.minimum(b * u, _MAX_EFOLDS))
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
    return float(np.dot(we, y) / np.dot(we, e))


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
    amplitude = np.dot(we, y) / np.dot(we, e)
    r = y - amplitude * e
    return float(np.dot(w * r, r))


def profile_interval(
    b_hat: float,
    threshold: float,
    b_max: float,
    u: NDArray[np.float64],
    y: NDArray[np.float64],
    w: NDArray[np.float64],
) -> ProfileInterval:
    """Ends of the set {b : S(b) <= threshold} that contains the optimum ``b_hat``.

    On each side of ``b_hat`` the profile is sampled on a geometric grid of distances until it
    exceeds ``threshold``; the crossing nearest to the optimum is then located with Brent's
    method. A side on which the profile never exceeds the threshold inside [0, b_max] is open.

    Parameters
    ----------
    b_hat : float
        Scaled decay rate at the minimum of the profile, ``0 <= b_hat <= b_max``.
    threshold : float
        Level of the profile that bounds the confidence set; must exceed S(b_hat).
    b_max : float
        Largest scaled decay rate considered (beyond it the curve (4.2) has collapsed onto
        the first sample and the profile is flat).
    u, y, w : ndarray, shape (N,)
        Scaled times, rates and weights.

    Returns
    -------
    ProfileInterval
        The ends in scaled decay rate, ``None`` for an open side.
    """

    def excess(b: float) -> float:
        return profile_objective(b, u, y, w) - threshold

    scale = max(b_hat, 1.0)
    xtol = 1e-12 * scale

    # Lower side: distances b_hat·2⁻⁶ … b_hat, the last trial point being b = 0 itself.
    b_lo: float | None = None
    if b_hat > 0.0:
        inner = b_hat
        distance = _GRID_FIRST * b_hat
        while True:
            trial = max(b_hat - distance, 0.0)
            if excess(trial) > 0.0:
                b_lo = float(brentq(excess, trial, inner, xtol=xtol, rtol=1e-12))
                break
            if trial == 0.0:
                break
            inner = trial
            distance *= _GRID_RATIO

    b_hi: float | None = None
    inner = b_hat
    distance = _GRID_FIRST * scale
    while True:
        trial = min(b_hat + distance, b_max)
        if excess(trial) > 0.0:
            b_hi = float(brentq(excess, inner, trial, xtol=xtol, rtol=1e-12))
            break
        if trial == b_max:
            break
        inner = trial
        distance *= _GRID_RATIO

    return ProfileInterval(b_lo=b_lo, b_hi=b_hi)
