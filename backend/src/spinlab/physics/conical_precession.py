"""Conical precession of a symmetric satellite on a circular orbit, (2.3) of the damping paper.

For a dynamically symmetric rigid body (axial moment A, equatorial moment C, λ = A/C) the
unperturbed equations (2.1) have the two-parameter family of stationary rotations (2.3)::

    γ = P₀(Ω) t + γ₀,   δ = 0,   β = β₀(Ω) = arcsin(λΩ / (ω₀(4 − 3λ))),
    ω₁ = Ω,   ω₂ = ω₀ cos β₀ cos γ,   ω₃ = −ω₀ cos β₀ sin γ,
    P₀(Ω) = 4(1 − λ)Ω / (4 − 3λ),

which exists for |λΩ| < ω₀|4 − 3λ|. The symmetry axis Ox₁ stays fixed in the orbital frame,
tilted by β₀ from the local vertical in the orbit plane's normal direction; the body spins
about it at the rate Ω. All quantities are in SI units (rad, rad/s, s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab.parameter_checks import (
    ParameterValueError,
    check_finite,
    check_inertia_ratio,
    check_positive,
)

__all__ = [
    "ConicalPrecession",
    "beta0_curve_rad",
    "beta0_rad",
    "check_precession_exists",
    "conical_precession",
    "existence_limit_rad_s",
    "p0_rad_s",
    "precession_exists",
]


def existence_limit_rad_s(lam: float, omega0_rad_s: float) -> float:
    """Largest |Ω| for which the conical precession exists, ω₀|4 − 3λ|/|λ| (condition of (2.3)).

    Parameters
    ----------
    lam : float
        Inertia ratio λ = A/C, 0 < λ < 1.
    omega0_rad_s : float
        Orbital rate ω₀ > 0, rad/s.

    Returns
    -------
    float
        The open bound on |Ω|, rad/s.
    """
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    return omega0 * abs(4.0 - 3.0 * lam) / abs(lam)


def precession_exists(lam: float, omega0_rad_s: float, omega_rad_s: float) -> bool:
    """Existence condition |λΩ| < ω₀|4 − 3λ| of the conical precession (2.3)."""
    omega = check_finite("omega_rad_s", omega_rad_s)
    return abs(omega) < existence_limit_rad_s(lam, omega0_rad_s)


def check_precession_exists(
    lam: float, omega0_rad_s: float, omega_rad_s: float, field: str = "omega_rad_s"
) -> None:
    """Raise :class:`ParameterValueError` naming ``field`` if (2.3) does not exist at Ω."""
    limit = existence_limit_rad_s(lam, omega0_rad_s)
    omega = check_finite(field, omega_rad_s)
    if not abs(omega) < limit:
        raise ParameterValueError(
            field,
            f"no conical precession at |Ω| = {abs(omega):.6g} rad/s: (2.3) requires "
            f"|λΩ| < ω₀|4 − 3λ|, i.e. |Ω| < {limit:.6g} rad/s",
        )


def beta0_rad(lam: float, omega0_rad_s: float, omega_rad_s: float) -> float:
    """Tilt β₀(Ω) = arcsin(λΩ / (ω₀(4 − 3λ))) of the precession axis, formula (2.3)/(2.5).

    Parameters
    ----------
    lam : float
        Inertia ratio λ = A/C, 0 < λ < 1.
    omega0_rad_s : float
        Orbital rate ω₀ > 0, rad/s.
    omega_rad_s : float
        Spin rate Ω about the symmetry axis, rad/s (either sign).

    Returns
    -------
    float
        β₀ in rad, with the sign of Ω.

    Raises
    ------
    ParameterValueError
        If the precession does not exist at this Ω (``field == "omega_rad_s"``).
    """
    check_precession_exists(lam, omega0_rad_s, omega_rad_s)
    return math.asin(lam * omega_rad_s / (omega0_rad_s * (4.0 - 3.0 * lam)))


def beta0_curve_rad(lam: float, omega0_rad_s: float, omega_rad_s: ArrayLike) -> NDArray[np.float64]:
    """β₀(Ω) of (2.3) on an array of Ω, NaN where the precession does not exist.

    Parameters
    ----------
    lam, omega0_rad_s : float
        As in :func:`beta0_rad`.
    omega_rad_s : array_like, shape (n,)
        Spin rates, rad/s.

    Returns
    -------
    ndarray, shape (n,)
        β₀ in rad; NaN for |λΩ| ≥ ω₀|4 − 3λ|.
    """
    limit = existence_limit_rad_s(lam, omega0_rad_s)
    omega = np.asarray(omega_rad_s, dtype=np.float64)
    if not np.all(np.isfinite(omega)):
        raise ParameterValueError("omega_rad_s", "all spin rates must be finite")
    sin_b = lam * omega / (omega0_rad_s * (4.0 - 3.0 * lam))
    out = np.full(omega.shape, np.nan)
    ok = np.abs(omega) < limit
    out[ok] = np.arcsin(sin_b[ok])
    return out


def p0_rad_s(lam: float, omega_rad_s: float) -> float:
    """Rate P₀(Ω) = 4(1 − λ)Ω/(4 − 3λ) of the spin angle γ in the orbital frame, (2.3)/(2.5)."""
    lam = check_inertia_ratio(lam)
    omega = check_finite("omega_rad_s", omega_rad_s)
    return 4.0 * (1.0 - lam) * omega / (4.0 - 3.0 * lam)


@dataclass(frozen=True)
class ConicalPrecession:
    """One member of the family (2.3), fixed by Ω and the initial spin angle γ₀.

    Attributes
    ----------
    lam : float
        Inertia ratio λ = A/C.
    omega0_rad_s : float
        Orbital rate ω₀, rad/s.
    omega_rad_s : float
        Spin rate Ω = ω₁, rad/s.
    gamma0_rad : float
        Spin angle at t = 0, rad.
    beta0_rad : float
        Tilt β₀(Ω), rad.
    p0_rad_s : float
        Rate P₀(Ω) of γ, rad/s.
    """

    lam: float
    omega0_rad_s: float
    omega_rad_s: float
    gamma0_rad: float
    beta0_rad: float
    p0_rad_s: float

    @property
    def cos2_beta0(self) -> float:
        """cos²β₀(Ω), the factor dropped in (3.1) and (3.3)."""
        return math.cos(self.beta0_rad) ** 2

    def state(self, t_s: ArrayLike) -> NDArray[np.float64]:
        """The solution (2.3) at the given times.

        Parameters
        ----------
        t_s : array_like, shape (n,)
            Times, s.

        Returns
        -------
        ndarray, shape (6, n)
            Rows γ, δ, β (rad) and ω₁, ω₂, ω₃ (rad/s).
        """
        t = np.atleast_1d(np.asarray(t_s, dtype=np.float64))
        gamma = self.p0_rad_s * t + self.gamma0_rad
        cb = math.cos(self.beta0_rad)
        out = np.empty((6, t.size))
        out[0] = gamma
        out[1] = 0.0
        out[2] = self.beta0_rad
        out[3] = self.omega_rad_s
        out[4] = self.omega0_rad_s * cb * np.cos(gamma)
        out[5] = -self.omega0_rad_s * cb * np.sin(gamma)
        return out


def conical_precession(
    lam: float, omega0_rad_s: float, omega_rad_s: float, gamma0_rad: float = 0.0
) -> ConicalPrecession:
    """The conical precession (2.3) with spin rate Ω and initial spin angle γ₀.

    Parameters
    ----------
    lam : float
        Inertia ratio λ = A/C, 0 < λ < 1.
    omega0_rad_s : float
        Orbital rate ω₀ > 0, rad/s.
    omega_rad_s : float
        Spin rate Ω, rad/s; must satisfy |λΩ| < ω₀|4 − 3λ|.
    gamma0_rad : float, optional
        Spin angle γ at t = 0, rad.

    Raises
    ------
    ParameterValueError
        For λ outside (0, 1), ω₀ ≤ 0, or an Ω at which (2.3) does not exist.
    """
    gamma0 = check_finite("gamma0_rad", gamma0_rad)
    b0 = beta0_rad(lam, omega0_rad_s, omega_rad_s)
    return ConicalPrecession(
        lam=float(lam),
        omega0_rad_s=float(omega0_rad_s),
        omega_rad_s=float(omega_rad_s),
        gamma0_rad=gamma0,
        beta0_rad=b0,
        p0_rad_s=p0_rad_s(lam, omega_rad_s),
    )
