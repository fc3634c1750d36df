"""Checks of the inputs of the spin-decay fit (4.2), run before any solver.

Every check raises :class:`~spinlab.parameter_checks.ParameterValueError` (a
``ValueError``) whose ``field`` is the keyword name of the argument of
:func:`spinlab.fitting.spin_decay.fit_interval`, so the web layer can say which input is wrong.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab.parameter_checks import ParameterValueError, check_positive

__all__ = [
    "FitInputs",
    "checked_domain",
    "checked_excluded",
    "checked_fit_inputs",
    "checked_sigma",
    "checked_vector",
]


def checked_vector(field: str, values: ArrayLike) -> NDArray[np.float64]:
    """``values`` as a one-dimensional float array of finite numbers, or raise."""
    try:
        x = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError(field, "must be an array of real numbers") from exc
    if x.ndim != 1:
        raise ParameterValueError(field, f"must be one-dimensional, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ParameterValueError(field, "must contain only finite numbers (no NaN or inf)")
    return x


def checked_sigma(sigma_rad_s: ArrayLike, n: int) -> NDArray[np.float64]:
    """Measurement sigma, a scalar or one value per point, as an array of shape (n,) of
    finite positive numbers, or raise."""
    try:
        s = np.asarray(sigma_rad_s, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError("sigma_rad_s", "must be a number or an array of numbers") from exc
    if s.ndim == 0:
        s = np.full(n, float(s))
    elif s.shape != (n,):
        raise ParameterValueError(
            "sigma_rad_s", f"must be a scalar or have shape ({n},) like omega_rad_s, got {s.shape}"
        )
    if not np.all(np.isfinite(s)):
        raise ParameterValueError("sigma_rad_s", "must be finite")
    if np.any(s <= 0.0):
        raise ParameterValueError("sigma_rad_s", "must be positive")
    return s


def checked_domain(domain_rad_s: Sequence[float]) -> tuple[float, float]:
    """Applicability domain (lo, hi) on |Ω| with finite 0 <= lo < hi, or raise."""
    try:
        lo, hi = (float(v) for v in domain_rad_s)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError("domain_rad_s", "must be a pair (lo, hi) of numbers") from exc
    if not (math.isfinite(lo) and math.isfinite(hi)) or not 0.0 <= lo < hi:
        raise ParameterValueError(
            "domain_rad_s", f"must satisfy 0 <= lo < hi with finite ends, got ({lo!r}, {hi!r})"
        )
    return lo, hi


def checked_excluded(excluded: ArrayLike | None, n: int) -> NDArray[np.bool_]:
    """The points to leave out of a fit as a boolean mask of shape (n,), or raise.

    ``excluded`` is ``None`` (no point), a boolean mask of shape (n,) or a sequence of 0-based
    indices (repeats allowed, negative ones rejected); at least two points must remain.
    """
    mask = np.zeros(n, dtype=np.bool_)
    if excluded is None:
        return mask
    try:
        values = np.asarray(excluded)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError("excluded", "must be a boolean mask or point indices") from exc
    if values.ndim != 1:
        raise ParameterValueError("excluded", f"must be one-dimensional, got shape {values.shape}")
    if values.dtype == np.bool_:
        if values.shape != (n,):
            raise ParameterValueError(
                "excluded", f"a mask must have one entry per point ({n}), got {values.size}"
            )
        mask[:] = values
    elif values.size:
        if not np.issubdtype(values.dtype, np.integer):
            raise ParameterValueError("excluded", "indices must be integers")
        bad = values[(values < 0) | (values >= n)]
        if bad.size:
            raise ParameterValueError(
                "excluded", f"index {int(bad[0])} is out of range: the interval has {n} points"
            )
        mask[values] = True
    remaining = n - int(np.count_nonzero(mask))
    if remaining < 2:
        raise ParameterValueError(
            "excluded", f"a fit needs at least 2 points, {remaining} would remain"
        )
    return mask


class FitInputs(NamedTuple):
    """The checked arguments of :func:`~spinlab.fitting.spin_decay.fit_interval`."""

    t: NDArray[np.float64]
    omega: NDArray[np.float64]
    sigma: NDArray[np.float64] | None
    domain: tuple[float, float] | None
    threshold: float | None


def checked_fit_inputs(
    t_s: ArrayLike,
    omega_rad_s: ArrayLike,
    sigma_rad_s: ArrayLike | None,
    domain_rad_s: Sequence[float] | None,
    threshold_rad_s: float | None,
) -> FitInputs:
    """All arguments of the fit checked: finite, matching shapes, N >= 2, strictly increasing
    times, sigma > 0, 0 <= lo < hi, threshold > 0. Raises ParameterValueError otherwise."""
    t = checked_vector("t_s", t_s)
    omega = checked_vector("omega_rad_s", omega_rad_s)
    if t.shape != omega.shape:
        raise ParameterValueError(
            "omega_rad_s", f"must have the same shape as t_s, got {omega.shape} and {t.shape}"
        )
    if t.size < 2:
        raise ParameterValueError("t_s", f"a fit needs at least 2 points, got {t.size}")
    if np.any(np.diff(t) <= 0.0):
        raise ParameterValueError("t_s", "times must be strictly increasing")
    return FitInputs(
        t=t,
        omega=omega,
        sigma=None if sigma_rad_s is None else checked_sigma(sigma_rad_s, t.size),
        domain=None if domain_rad_s is None else checked_domain(domain_rad_s),
        threshold=(
            None if threshold_rad_s is None else check_positive("threshold_rad_s", threshold_rad_s)
        ),
    )
