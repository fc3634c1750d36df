"""Input checks shared by the numerics (physics and fitting) and the job parameters.

Every check raises :class:`ParameterValueError`, a ``ValueError`` that also carries the name
of the offending parameter in ``field``, so that a caller can tell the user which input is
wrong without parsing the message. The names are the keyword names of the physics functions
(``lam``, ``omega0_rad_s``, ``axis``, ...); the web layer maps them to its own field names.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "ParameterValueError",
    "check_finite",
    "check_inertia_ratio",
    "check_nonnegative",
    "check_positive",
    "check_unit_axis",
]

#: Tolerance on |n| − 1 for a damper axis given as a unit vector.
UNIT_AXIS_TOLERANCE = 1e-6


class ParameterValueError(ValueError):
    """A physically impossible or out-of-range parameter.

    Parameters
    ----------
    field : str
        Name of the parameter, as spelled in the signature of the function that rejected it.
    message : str
        Human-readable reason; it is prefixed with the field name.
    """

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.reason = message


def check_finite(field: str, value: float) -> float:
    """Return ``value`` as a float, or raise if it is not a finite number."""
    try:
        x = float(value)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError(field, f"must be a real number, got {value!r}") from exc
    if not math.isfinite(x):
        raise ParameterValueError(field, f"must be finite, got {x!r}")
    return x


def check_positive(field: str, value: float) -> float:
    """Return ``value`` as a float, or raise unless it is finite and > 0."""
    x = check_finite(field, value)
    if x <= 0.0:
        raise ParameterValueError(field, f"must be positive, got {x!r}")
    return x


def check_nonnegative(field: str, value: float) -> float:
    """Return ``value`` as a float, or raise unless it is finite and >= 0."""
    x = check_finite(field, value)
    if x < 0.0:
        raise ParameterValueError(field, f"must not be negative, got {x!r}")
    return x


def check_inertia_ratio(lam: float, field: str = "lam") -> float:
    """Check λ = A/C, the axial-to-equatorial moment ratio, for 0 < λ < 1.

    The conical precession (2.3) is stable only for 0 < λ < 1 (Chernousko), and the whole
    averaged theory of the damping paper is built on it, so other values are rejected.
    """
    x = check_finite(field, lam)
    if not 0.0 < x < 1.0:
        raise ParameterValueError(
            field, f"the inertia ratio A/C must satisfy 0 < λ < 1 (a prolate body), got {x!r}"
        )
    return x


def check_unit_axis(
    axis: Sequence[float] | NDArray[np.float64], field: str = "axis"
) -> NDArray[np.float64]:
    """Return the damper axis as a float array of shape (3,), or raise.

    The axis must have three finite components and unit length to within
    :data:`UNIT_AXIS_TOLERANCE`; it is not silently normalised, because a non-unit axis
    in an input usually means a unit mistake elsewhere.
    """
    try:
        n = np.asarray(axis, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ParameterValueError(field, "must be a vector of three real numbers") from exc
    if n.shape != (3,):
        raise ParameterValueError(field, f"must have three components, got shape {n.shape}")
    if not np.all(np.isfinite(n)):
        raise ParameterValueError(field, "components must be finite")
    norm = float(np.linalg.norm(n))
    if norm == 0.0:
        raise ParameterValueError(field, "must not be the zero vector")
    if abs(norm - 1.0) > UNIT_AXIS_TOLERANCE:
        raise ParameterValueError(field, f"must be a unit vector, got |n| = {norm:.9g}")
    return n
