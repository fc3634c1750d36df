"""Full equations of motion of two coaxial bodies of variable mass, (2.12)/(2.15) with (2.14).

The state is ``y = (p₂, q₂, r₂, σ, γ, ψ, φ, δ, J, J_s)``: the rates of body 2 in its own axes,
the relative spin σ = δ̇ of body 1, the angles of (2.14), and two quadratures
J = ∫θ² dt (exact nutation angle) and J_s = ∫(γ² + ψ²) dt (small-angle form (3.8)), which give
the time-averaged θ² over the burn to the accuracy of the integrator.

The angles of (2.14) are those of the rotation sequence R = R_X(ψ) R_y(γ) R_z(φ) from OXYZ to
Ox₂y₂z₂ (the only sequence whose body rates give exactly (2.14)); the axis Oz₂ is then
(sin γ, −sin ψ cos γ, cos ψ cos γ) in OXYZ, so the nutation angle θ between OZ and Oz₂ is
exactly cos θ = cos γ cos ψ, and θ² ≈ γ² + ψ² for small angles, (3.8).

The reference solver is SciPy's DOP853; the fast ensemble version of the same right-hand side
lives in :mod:`spinlab.physics.coaxial_ensemble`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from spinlab.parameter_checks import check_positive
from spinlab.physics.coaxial_params import (
    CentreOfMassShift,
    CoaxialParameters,
    ParameterValueError,
)

__all__ = [
    "STATE_NAMES",
    "CoaxialSimulation",
    "coaxial_rhs",
    "initial_state",
    "linear_centre_of_mass_shift",
    "nutation_angle",
    "simulate_coaxial",
]

STATE_NAMES = ("p2", "q2", "r2", "sigma", "gamma", "psi", "phi", "delta", "j_theta2", "j_small2")
N_STATE = len(STATE_NAMES)

#: Bounds on the number of output samples of one simulation.
MIN_SAMPLES = 2
MAX_SAMPLES = 200_001

MassOffset = Callable[[float], float]


def nutation_angle(
    gamma: float | NDArray[np.float64], psi: float | NDArray[np.float64]
) -> NDArray[np.float64]:
    """Exact nutation angle θ between OZ and Oz₂ for the angles of (2.14), rad.

    cos θ = cos γ cos ψ; it is evaluated as atan2(sin θ, cos θ) with
    sin²θ = sin²γ + cos²γ sin²ψ, which keeps full precision for small θ.

    Parameters
    ----------
    gamma, psi : float or ndarray
        Angles γ and ψ of (2.14), rad, of broadcastable shapes.

    Returns
    -------
    ndarray
        θ in [0, π], rad, of the broadcast shape.
    """
    g = np.asarray(gamma, dtype=np.float64)
    p = np.asarray(psi, dtype=np.float64)
    cg = np.cos(g)
    sin_theta = np.sqrt(np.sin(g) ** 2 + (cg * np.sin(p)) ** 2)
    return np.asarray(np.arctan2(sin_theta, cg * np.cos(p)), dtype=np.float64)


def linear_centre_of_mass_shift(
    mass0_kg: float, mass_final_kg: float, rho_c_final_m: float, burn_time_s: float
) -> MassOffset:
    """m(t)ρ_C²(t) for a mass and a centre-of-mass offset that both change linearly, kg·m².

    The origin O of OXYZ is the initial centre of mass, so ρ_C(0) = 0 and
    ρ_C(t) = ρ_Cf t/T; m(t) = m₀ + (m_f − m₀) t/T. The product is the term of (2.12); see
    :class:`~spinlab.physics.coaxial_params.CentreOfMassShift`.
    """
    shift = CentreOfMassShift(mass0_kg, mass_final_kg, rho_c_final_m)
    t_burn = check_positive("burn_time_s", burn_time_s)

    def m_rho_c2(t: float) -> float:
        return shift.m_rho_c2(t, t_burn)

    return m_rho_c2


def initial_state(params: CoaxialParameters) -> NDArray[np.float64]:
    """Initial state vector y(0) of shape (10,) in the order of :data:`STATE_NAMES`."""
    return np.array(
        [
            params.p2_0,
            params.q2_0,
            params.r0_rad_s,
            params.sigma0_rad_s,
            params.gamma0_rad,
            params.psi0_rad,
            params.phi0_rad,
            params.delta0_rad,
            0.0,
            0.0,
        ]
    )


def coaxial_rhs(
    t: float,
    y: NDArray[np.float64],
    a1: float,
    a2: float,
    c1: float,
    c2: float,
    a_rate: float,
    c_rate: float,
    m_delta: float,
    m_rho_c2: MassOffset | None = None,
) -> NDArray[np.float64]:
    """Right-hand side of (2.12) (or (2.15) when ``m_rho_c2`` is None), (2.13) and (2.14).

    Inertias follow the linear laws (3.1): A₁(t) = A₁ − at, C₁(t) = C₁ − ct; A₃ = A₁(t) + A₂,
    C₃ = C₁(t) + C₂. From C₃ṙ₂ + C₁σ̇ = 0 and C₁(ṙ₂ + σ̇) = M_δ follow ṙ₂ = −M_δ/C₂ and
    σ̇ = M_δ(1/C₁ + 1/C₂).

    Parameters
    ----------
    t : float
        Time, s.
    y : ndarray, shape (10,)
        State in the order of :data:`STATE_NAMES`.
    a1, a2, c1, c2 : float
        Initial inertias, kg·m².
    a_rate, c_rate : float
        a and c of (3.1), kg·m²/s.
    m_delta : float
        Internal torque M_δ, N·m.
    m_rho_c2 : callable, optional
        t ↦ m(t)ρ_C²(t), kg·m², the centre-of-mass term of (2.12).

    Returns
    -------
    ndarray, shape (10,)
        dy/dt.
    """
    p, q, r, sigma, gamma, psi, phi = y[0], y[1], y[2], y[3], y[4], y[5], y[6]
    c1t = c1 - c_rate * t
    a3 = a1 - a_rate * t + a2
    c3 = c1t + c2
    a3_eff = a3 if m_rho_c2 is None else a3 - m_rho_c2(t)
    gyro = (c3 - a3) * r + c1t * sigma
    sin_phi = math.sin(phi)
    cos_phi = math.cos(phi)
    cos_g = math.cos(gamma)
    sin_g = math.sin(gamma)
    u = p * cos_phi - q * sin_phi
    cos_p = math.cos(psi)
    sin_t2 = sin_g * sin_g + (cos_g * math.sin(psi)) ** 2
    theta = math.atan2(math.sqrt(sin_t2), cos_g * cos_p)
    return np.array(
        [
            -gyro * q / a3_eff,
            gyro * p / a3_eff,
            -m_delta / c2,
            m_delta / c1t + m_delta / c2,
            p * sin_phi + q * cos_phi,
            u / cos_g,
            r - sin_g / cos_g * u,
            sigma,
            theta * theta,
            gamma * gamma + psi * psi,
        ]
    )


def _theta_rate_event(
    t: float,
    y: NDArray[np.float64],
    a1: float,
    a2: float,
    c1: float,
    c2: float,
    a_rate: float,
    c_rate: float,
    m_delta: float,
    m_rho_c2: MassOffset | None = None,
) -> float:
    """d(cos θ)/dt along (2.14); it crosses zero upwards where θ has a local maximum."""
    p, q, gamma, psi, phi = y[0], y[1], y[4], y[5], y[6]
    gamma_dot = p * math.sin(phi) + q * math.cos(phi)
    u = p * math.cos(phi) - q * math.sin(phi)
    # ψ̇ cos γ = u, so the 1/cos γ of (2.14) cancels here.
    return float(-math.sin(gamma) * math.cos(psi) * gamma_dot - math.sin(psi) * u)


@dataclass(frozen=True)
class CoaxialSimulation:
    """Solution of the full equations over the burn [0, T].

    Attributes
    ----------
    t_s : ndarray, shape (n,)
        Sample times, uniform over [0, T], s.
    p2, q2, r2, sigma : ndarray, shape (n,)
        Rates of body 2 and relative spin σ = δ̇, rad/s.
    gamma, psi, phi, delta : ndarray, shape (n,)
        Angles of (2.14) and relative angle δ, rad.
    theta : ndarray, shape (n,)
        Exact nutation angle (angle between OZ and Oz₂), rad.
    theta_small_angle : ndarray, shape (n,)
        √(γ² + ψ²), the small-angle form (3.8), rad.
    mean_theta2, mean_theta2_small_angle : float
        (1/T)∫θ² dt over the burn, exact and from (3.8), rad².
    final_theta : float
        θ(T), rad.
    max_theta, t_max_theta : float
        Largest θ over [0, T] (local maxima located to solver accuracy) and its time.
    nfev : int
        Right-hand-side evaluations.
    success : bool
        Whether the integrator reached T.
    message : str
        Solver message.
    """

    t_s: NDArray[np.float64]
    p2: NDArray[np.float64]
    q2: NDArray[np.float64]
    r2: NDArray[np.float64]
    sigma: NDArray[np.float64]
    gamma: NDArray[np.float64]
    psi: NDArray[np.float64]
    phi: NDArray[np.float64]
    delta: NDArray[np.float64]
    theta: NDArray[np.float64]
    theta_small_angle: NDArray[np.float64]
    mean_theta2: float
    mean_theta2_small_angle: float
    final_theta: float
    max_theta: float
    t_max_theta: float
    nfev: int
    success: bool
    message: str


def _check_mass_offset(params: CoaxialParameters, m_rho_c2: MassOffset) -> None:
    """Reject a centre-of-mass term that is not finite, negative, or not small enough."""
    for t in np.linspace(0.0, params.burn_time_s, 101):
        value = float(m_rho_c2(float(t)))
        a3 = params.a1 - params.a_rate * t + params.a2
        if not math.isfinite(value) or value < 0.0:
            raise ParameterValueError("m_rho_c2", f"m*rho_C^2 must be finite and >= 0 at t={t}")
        if a3 - value <= 0.0:
            raise ParameterValueError(
                "m_rho_c2", f"A3(t) - m*rho_C^2(t) must stay positive; it is not at t={t}"
            )


def _mass_offset(
    params: CoaxialParameters,
    m_rho_c2: MassOffset | None,
    centre_of_mass: CentreOfMassShift | None,
) -> MassOffset | None:
    if centre_of_mass is None:
        return m_rho_c2
    if m_rho_c2 is not None:
        raise ParameterValueError("centre_of_mass", "give m_rho_c2 or centre_of_mass, not both")
    centre_of_mass.check_against(params)
    shift, t_burn = centre_of_mass, params.burn_time_s

    def offset(t: float) -> float:
        return shift.m_rho_c2(t, t_burn)

    return offset


def check_n_samples(n_samples: int) -> int:
    """Return ``n_samples`` as an int, or raise unless MIN_SAMPLES ≤ n ≤ MAX_SAMPLES."""
    if isinstance(n_samples, bool) or int(n_samples) != n_samples:
        raise ParameterValueError("n_samples", f"must be an integer, got {n_samples!r}")
    n = int(n_samples)
    if not MIN_SAMPLES <= n <= MAX_SAMPLES:
        raise ParameterValueError(
            "n_samples", f"must be between {MIN_SAMPLES} and {MAX_SAMPLES}, got {n}"
        )
    return n


def simulate_coaxial(
    params: CoaxialParameters,
    *,
    n_samples: int = 1001,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    m_rho_c2: MassOffset | None = None,
    centre_of_mass: CentreOfMassShift | None = None,
) -> CoaxialSimulation:
    """Integrate the full equations (2.14) with (2.15) — or (2.12) — over the burn.

    Parameters
    ----------
    params : CoaxialParameters
        Inertias, laws (3.1), burn time and initial state.
    n_samples : int
        Number of uniform output samples over [0, T], both ends included.
    rtol, atol : float
        Tolerances of SciPy's DOP853.
    m_rho_c2 : callable, optional
        t ↦ m(t)ρ_C²(t) in kg·m² (the term of (2.12)); None integrates (2.15).
    centre_of_mass : CentreOfMassShift, optional
        Or the linear laws of the mass and of ρ_C; at most one of the two is given.

    Returns
    -------
    CoaxialSimulation
        With ``success=False`` and the solver's message if the integration stopped early
        (e.g. γ reached ±π/2, where the angles of (2.14) are singular).
    """
    n = check_n_samples(n_samples)
    check_positive("rtol", rtol)
    check_positive("atol", atol)
    m_rho_c2 = _mass_offset(params, m_rho_c2, centre_of_mass)
    if m_rho_c2 is not None:
        _check_mass_offset(params, m_rho_c2)
    t_end = params.burn_time_s
    t_eval = np.linspace(0.0, t_end, n)
    args = (
        params.a1,
        params.a2,
        params.c1,
        params.c2,
        params.a_rate,
        params.c_rate,
        params.m_delta_n_m,
        m_rho_c2,
    )

    def fun(t: float, y: NDArray[np.float64]) -> NDArray[np.float64]:
        return coaxial_rhs(t, y, *args)

    def theta_peak(t: float, y: NDArray[np.float64]) -> float:
        return _theta_rate_event(t, y, *args)

    theta_peak.direction = 1.0  # type: ignore[attr-defined]
    sol = solve_ivp(
        fun,
        (0.0, t_end),
        initial_state(params),
        method="DOP853",
        t_eval=t_eval,
        events=theta_peak,
        rtol=rtol,
        atol=atol,
    )
    y = np.full((N_STATE, n), np.nan)
    y[:, : sol.y.shape[1]] = sol.y
    theta = nutation_angle(y[4], y[5])
    success = bool(sol.status == 0)
    candidates_t = [0.0]
    candidates_theta = [float(theta[0])]
    if success:
        candidates_t.append(t_end)
        candidates_theta.append(float(theta[-1]))
    if sol.t_events is not None and sol.y_events is not None and len(sol.t_events[0]) > 0:
        ye = sol.y_events[0]
        candidates_t.extend(float(v) for v in sol.t_events[0])
        candidates_theta.extend(float(v) for v in nutation_angle(ye[:, 4], ye[:, 5]))
    i_max = int(np.argmax(candidates_theta))
    return CoaxialSimulation(
        t_s=t_eval,
        p2=y[0],
        q2=y[1],
        r2=y[2],
        sigma=y[3],
        gamma=y[4],
        psi=y[5],
        phi=y[6],
        delta=y[7],
        theta=theta,
        theta_small_angle=np.hypot(y[4], y[5]),
        mean_theta2=float(y[8, -1] / t_end),
        mean_theta2_small_angle=float(y[9, -1] / t_end),
        final_theta=float(theta[-1]),
        max_theta=candidates_theta[i_max],
        t_max_theta=candidates_t[i_max],
        nfev=int(sol.nfev),
        success=success,
        message=str(sol.message),
    )
