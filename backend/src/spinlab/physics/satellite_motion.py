"""Full equations of motion (1.1)–(1.2) of the satellite with the flywheel damper.

The carrier is a rigid body with principal moments A, C + εB, C (λ = A/C) on a circular orbit
with rate ω₀, under the gravity-gradient torque; the flywheel (example 2 of §3) has axial moment
J = εA on the body-fixed unit axis n, friction κ₁ and spring κ₂. Everything is written per unit
A. With K = Iω + εq̇n the absolute angular momentum (I = diag(1, (1 + εB/C)/λ, 1/λ)):

    γ̇ = ω₁ − tan β (ω₂ cos γ − ω₃ sin γ)
    δ̇ = (ω₂ cos γ − ω₃ sin γ)/cos β − ω₀                 kinematics (1.1)
    β̇ = ω₂ sin γ + ω₃ cos γ
    K̇ + ω × K = 3ω₀² e × Ie,   e = (a₃₁, a₃₂, a₃₃)      Euler–Lagrange (1.1) with (1.2)
    q̈ + κ₁q̇ + κ₂q + n·ω̇ = 0                             damper (ERRATA form)

An external moment m_ext = (m₁, 0, 0) about Ox₁ (the ⟨m₁⟩ of (2.9),
:mod:`spinlab.physics.external_moments`: m₁/A = M_c/A − (k/A)ω₁) is added to the right-hand
side of the body's equation, as in :mod:`spinlab.physics.fluid_damper_motion`.

The state also carries the energy dissipated by the damper, E_d with Ė_d = εκ₁q̇², and
∫ω₁dt, from which the per-revolution means of ω₁ are exact differences. The Jacobi integral

    h = ½ω·Iω + ½εq̇² + εq̇(n·ω) − ω₀K·e₂ + (3/2)ω₀² e·Ie + ½εκ₂q²,  e₂ = (a₂₁, a₂₂, a₂₃)

(T − ω₀K·X₂ − U in the orbital frame, which turns uniformly about X₂) obeys
ḣ = −εκ₁q̇² + (ω − ω₀e₂)·m_ext: the damper drains it, the external moment does the work
W = ∫(ω₁ − ω₀a₂₁)m₁dt on the motion relative to the orbital frame. With a non-zero moment the
state carries W too, so h + E_d − W is conserved; without one the state and the arithmetic are
those of the moment-free equations, bit for bit. The loop runs compiled
(:mod:`spinlab.physics.rk_dop853`); the input checks, the start and the sampling of a run, which
the fluid damper shares, are in :mod:`spinlab.physics.motion_run`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import partial

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab.physics import motion_run
from spinlab.physics.conical_precession import conical_precession
from spinlab.physics.dampers import FlywheelDamper, flywheel_periodic_solution
from spinlab.physics.external_moments import NO_MOMENT, ExternalMoment
from spinlab.physics.rk_dop853 import Dop853Work, dop853_integrate

__all__ = [
    "N_STATE",
    "SimulationResult",
    "carrier_kinematics",
    "default_atol",
    "direction_cosines",
    "initial_state_on_precession",
    "jacobi_integral",
    "orientation_error_rad",
    "pack_parameters",
    "rigid_jacobi_integral",
    "satellite_rhs",
    "simulate",
]

#: Physical state: γ, δ, β, ω₁, ω₂, ω₃, q, q̇.
N_STATE = 8
#: Integrated state: the physical state plus E_d and ∫ω₁dt.
N_INTEGRATED = 10
#: With an external moment the state also carries its work W, after ∫ω₁dt.
N_INTEGRATED_WITH_MOMENT = 11


def pack_parameters(
    lam: float,
    omega0_rad_s: float,
    damper: FlywheelDamper,
    epsilon_b_over_c: float = 0.0,
    moment: ExternalMoment = NO_MOMENT,
) -> NDArray[np.float64]:
    """Parameter vector of :func:`satellite_rhs`.

    [λ, ω₀, ε, κ₁, κ₂, n₁, n₂, n₃, εB/C, M_c/A (rad/s²), k/A (1/s)] (the moment of (2.9)).
    """
    n = damper.axis
    return np.array(
        [
            lam,
            omega0_rad_s,
            damper.j_over_a,
            damper.kappa1_per_s,
            damper.kappa2_per_s2,
            n[0],
            n[1],
            n[2],
            epsilon_b_over_c,
            moment.constant_over_a_rad_s2,
            moment.linear_over_a_per_s,
        ]
    )


@numba.njit(cache=True, nogil=True, inline="always")
def carrier_kinematics(
    y: NDArray[np.float64], w0: float, out: NDArray[np.float64]
) -> tuple[float, float, float, float, float, float, float]:  # pragma: no cover - compiled
    """Kinematic equations (1.1) of γ, δ, β, written into ``out[0:3]``, for any damper.

    Parameters
    ----------
    y : ndarray, shape (≥ 6,)
        γ, δ, β (rad), ω₁, ω₂, ω₃ (rad/s), then the damper's state.
    w0 : float
        Orbital rate ω₀, rad/s.
    out : ndarray, shape of ``y``
        Receives γ̇, δ̇, β̇ in its first three entries.

    Returns
    -------
    tuple of float
        sin γ, cos γ, sin β, cos β and the direction cosines a₃₁, a₃₂, a₃₃ of §1 (the local
        vertical e of the gravity-gradient torque (1.2)), which the dynamics reuse. Inlined,
        so a right-hand side costs what it did with these lines written in it.
    """
    g = y[0]
    d = y[1]
    b = y[2]
    w1 = y[3]
    w2 = y[4]
    w3 = y[5]
    sg = math.sin(g)
    cg = math.cos(g)
    sd = math.sin(d)
    cd = math.cos(d)
    sb = math.sin(b)
    cb = math.cos(b)
    a31 = -cd * cb
    a32 = -sd * sg + cd * sb * cg
    a33 = -sd * cg - cd * sb * sg
    tt = w2 * cg - w3 * sg
    out[0] = w1 - sb / cb * tt
    out[1] = tt / cb - w0
    out[2] = w2 * sg + w3 * cg
    return sg, cg, sb, cb, a31, a32, a33


@numba.njit(cache=True, nogil=True)
def satellite_rhs(
    t: float, y: NDArray[np.float64], p: NDArray[np.float64], out: NDArray[np.float64]
) -> None:  # pragma: no cover - compiled; the same code runs as the plain-Python baseline
    """Right-hand side of (1.1)–(1.2) with the flywheel damper, written into ``out``.

    The external moment m₁ = M_c − kω₁ of (2.9) about Ox₁ enters the body's equation (1.1);
    with M_c = k = 0 it adds an exact zero, so the moment-free result is unchanged.

    Parameters
    ----------
    t : float
        Time, s (the system is autonomous in the orbital frame).
    y : ndarray, shape (10,) or (11,)
        γ, δ, β (rad), ω₁, ω₂, ω₃ (rad/s), q (rad), q̇ (rad/s), E_d (1/s²), ∫ω₁dt (rad) and,
        with 11 entries, the external work W (1/s²).
    p : ndarray, shape (11,)
        From :func:`pack_parameters`.
    out : ndarray, shape of ``y``
        dy/dt.
    """
    lam = p[0]
    w0 = p[1]
    eps = p[2]
    k1 = p[3]
    k2 = p[4]
    n1 = p[5]
    n2 = p[6]
    n3 = p[7]
    mc = p[9]
    kk = p[10]
    i1 = 1.0
    i2 = (1.0 + p[8]) / lam
    i3 = 1.0 / lam
    w1 = y[3]
    w2 = y[4]
    w3 = y[5]
    q = y[6]
    qd = y[7]
    _, _, sb, _, a31, a32, a33 = carrier_kinematics(y, w0, out)
    k_1 = i1 * w1 + eps * qd * n1
    k_2 = i2 * w2 + eps * qd * n2
    k_3 = i3 * w3 + eps * qd * n3
    g3 = 3.0 * w0 * w0
    me1 = mc - kk * w1
    r1 = g3 * (i3 - i2) * a32 * a33 - (w2 * k_3 - w3 * k_2) + me1
    r2 = g3 * (i1 - i3) * a33 * a31 - (w3 * k_1 - w1 * k_3)
    r3 = g3 * (i2 - i1) * a31 * a32 - (w1 * k_2 - w2 * k_1)
    fq = -k1 * qd - k2 * q
    # (I − ε n nᵀ) ω̇ = R − ε n f_q, solved by Sherman–Morrison: I is diagonal.
    v1 = (r1 - eps * n1 * fq) / i1
    v2 = (r2 - eps * n2 * fq) / i2
    v3 = (r3 - eps * n3 * fq) / i3
    nu = n1 * n1 / i1 + n2 * n2 / i2 + n3 * n3 / i3
    coef = eps * (n1 * v1 + n2 * v2 + n3 * v3) / (1.0 - eps * nu)
    dw1 = v1 + coef * n1 / i1
    dw2 = v2 + coef * n2 / i2
    dw3 = v3 + coef * n3 / i3
    out[3] = dw1
    out[4] = dw2
    out[5] = dw3
    out[6] = qd
    out[7] = fq - (n1 * dw1 + n2 * dw2 + n3 * dw3)
    out[8] = eps * k1 * qd * qd
    out[9] = w1
    if y.shape[0] > 10:
        # Ẇ = (ω − ω₀e₂)·m_ext, e₂ = (a₂₁, a₂₂, a₂₃), a₂₁ = sin β
        out[10] = (w1 - w0 * sb) * me1


@numba.njit(cache=True, nogil=True)
def _drive(
    work: Dop853Work, p: NDArray[np.float64], stop: NDArray[np.int64]
) -> bool:  # pragma: no cover - compiled
    """Run the integration; False if ``stop[0]`` was set before it ended (see interruption)."""
    return dop853_integrate(satellite_rhs, work, p, stop)


def direction_cosines(
    gamma: NDArray[np.float64], delta: NDArray[np.float64], beta: NDArray[np.float64]
) -> tuple[NDArray[np.float64], ...]:
    """a₁₁, a₂₁, a₂₂, a₂₃, a₃₁, a₃₂, a₃₃ of §1 from the angles γ, δ, β (rad), shapes kept."""
    sg, cg = np.sin(gamma), np.cos(gamma)
    sd, cd = np.sin(delta), np.cos(delta)
    sb, cb = np.sin(beta), np.cos(beta)
    a11 = -sd * cb
    a21 = sb
    a22 = cb * cg
    a23 = -cb * sg
    a31 = -cd * cb
    a32 = -sd * sg + cd * sb * cg
    a33 = -sd * cg - cd * sb * sg
    return a11, a21, a22, a23, a31, a32, a33


def rigid_jacobi_integral(
    states: ArrayLike, lam: float, omega0_rad_s: float, epsilon_b_over_c: float = 0.0
) -> NDArray[np.float64]:
    """Jacobi integral of the carrier alone, per unit A (1/s²): shape (≥ 6, m) → (m,).

    h₀ = ½ω·Iω − ω₀(Iω)·e₂ + (3/2)ω₀² e·Ie with I = diag(1, (1 + εB/C)/λ, 1/λ), from the rows
    γ, δ, β, ω₁, ω₂, ω₃ of ``states``. Along (1.1) with a non-gravitational moment M (per
    unit A) it changes at the rate dh₀/dt = (ω − ω₀e₂)·M.
    """
    y = np.asarray(states, dtype=np.float64)
    inertia = np.array([1.0, (1.0 + epsilon_b_over_c) / lam, 1.0 / lam])
    _, a21, a22, a23, a31, a32, a33 = direction_cosines(y[0], y[1], y[2])
    w = y[3:6]
    k = inertia[:, None] * w
    e = np.vstack([a31, a32, a33])
    e2 = np.vstack([a21, a22, a23])
    result: NDArray[np.float64] = (
        0.5 * np.einsum("im,im->m", k, w)
        - omega0_rad_s * np.einsum("im,im->m", k, e2)
        + 1.5 * omega0_rad_s**2 * np.einsum("i,im->m", inertia, e * e)
    )
    return result


def orientation_error_rad(delta: ArrayLike, beta: ArrayLike) -> NDArray[np.float64]:
    """Angle between Ox₁ and the local vertical −OX₃, arccos(cos δ cos β), rad (shape kept)."""
    d = np.asarray(delta, dtype=np.float64)
    b = np.asarray(beta, dtype=np.float64)
    # atan2 form: accurate for the small angles of the orientation regime
    a11 = -np.sin(d) * np.cos(b)
    a21 = np.sin(b)
    return np.asarray(np.arctan2(np.hypot(a11, a21), np.cos(d) * np.cos(b)), dtype=np.float64)


def jacobi_integral(states: ArrayLike, p: NDArray[np.float64]) -> NDArray[np.float64]:
    """Jacobi integral h per unit A (1/s²) of the states, shape (8 or 10, m) → (m,).

    The carrier's :func:`rigid_jacobi_integral` plus the flywheel's kinetic, coupling and
    spring terms ½εq̇² + εq̇(n·ω) − ω₀εq̇(n·e₂) + ½εκ₂q².
    """
    y = np.asarray(states, dtype=np.float64)
    w0, eps, k2 = p[1], p[2], p[4]
    n = p[5:8]
    _, a21, a22, a23, _, _, _ = direction_cosines(y[0], y[1], y[2])
    w = y[3:6]
    q, qd = y[6], y[7]
    e2 = np.vstack([a21, a22, a23])
    flywheel = (
        0.5 * eps * qd**2 + eps * qd * (n @ w) - w0 * eps * qd * (n @ e2) + 0.5 * eps * k2 * q**2
    )
    result: NDArray[np.float64] = rigid_jacobi_integral(y, p[0], w0, p[8]) + flywheel
    return result


def initial_state_on_precession(
    lam: float,
    omega0_rad_s: float,
    damper: FlywheelDamper,
    omega_rad_s: float,
    gamma0_rad: float = 0.0,
) -> NDArray[np.float64]:
    """State on the conical precession (2.3) with the flywheel on its periodic solution (3.2).

    Returns
    -------
    ndarray, shape (8,)
        γ, δ, β (rad), ω₁, ω₂, ω₃ (rad/s), q (rad), q̇ (rad/s).
    """
    cp = conical_precession(lam, omega0_rad_s, omega_rad_s, gamma0_rad)
    body = cp.state([0.0])[:, 0]
    q, qd = flywheel_periodic_solution(damper, omega0_rad_s, cp.p0_rad_s, cp.beta0_rad, gamma0_rad)
    return np.concatenate([body, [q, qd]])


@dataclass(frozen=True)
class SimulationResult(motion_run.MotionResult):
    """Solution of (1.1)–(1.2) with the flywheel damper, sampled on a uniform grid.

    The carrier's series and the bookkeeping are those of
    :class:`~spinlab.physics.motion_run.MotionResult`; ``jacobi`` is h of
    :func:`jacobi_integral` and ``dissipated`` the energy E_d(t) dissipated by the flywheel's
    friction since the start.

    Attributes
    ----------
    q_rad, qdot_rad_s : ndarray, shape (m,)
        The flywheel's angle and rate.
    damper : FlywheelDamper
    """

    q_rad: NDArray[np.float64]
    qdot_rad_s: NDArray[np.float64]
    damper: FlywheelDamper


def default_atol(
    state0: NDArray[np.float64], omega0_rad_s: float, damper: FlywheelDamper, rtol: float
) -> NDArray[np.float64]:
    """Absolute tolerances rtol × (typical size of each component), shape (10,).

    Angles are measured against 1 rad, rates against max(|ω|, ω₀), the flywheel angle against
    the rate scale over the fastest of P₀, κ₁, √κ₂, the energy against the rate scale squared
    and ∫ω₁dt against one orbital revolution's worth of it. The external work W, when the
    state carries it, is an energy too: :func:`simulate` appends the rate scale squared.
    """
    w_ref = max(float(np.max(np.abs(state0[3:6]))), omega0_rad_s)
    fast = max(abs(state0[3]), damper.kappa1_per_s, math.sqrt(damper.kappa2_per_s2), omega0_rad_s)
    q_ref = max(w_ref / fast, abs(state0[6]))
    scales = [1.0, 1.0, 1.0, w_ref, w_ref, w_ref, q_ref, max(w_ref, abs(state0[7])), w_ref**2]
    scales.append(w_ref * 2.0 * math.pi / omega0_rad_s)
    return rtol * np.array(scales)


def simulate(
    lam: float,
    omega0_rad_s: float,
    damper: FlywheelDamper,
    duration_s: float,
    *,
    omega_initial_rad_s: float | None = None,
    state0: ArrayLike | None = None,
    gamma0_rad: float = 0.0,
    epsilon_b_over_c: float = 0.0,
    moment: ExternalMoment = NO_MOMENT,
    n_samples: int = 2001,
    rtol: float = 1e-10,
) -> SimulationResult:
    """Integrate (1.1)–(1.2) with the flywheel damper over [0, duration_s].

    Parameters
    ----------
    lam : float
        λ = A/C, 0 < λ < 1.
    omega0_rad_s : float
        Orbital rate ω₀ > 0, rad/s.
    damper : FlywheelDamper
        From :func:`spinlab.physics.dampers.flywheel_damper` (κ₁ = 0 switches dissipation off,
        ε = 0 decouples it).
    duration_s : float
        Length of the run, s (> 0).
    omega_initial_rad_s : float, optional
        Start on the conical precession (2.3) with this Ω and the flywheel on (3.2).
    state0 : array_like of shape (8,), optional
        Or start from this state (γ, δ, β, ω₁, ω₂, ω₃, q, q̇); exactly one of the two is given.
    gamma0_rad : float, optional
        Initial spin angle for the precession start.
    epsilon_b_over_c : float, optional
        Asymmetry εB/C: the moment about Ox₂ is C + εB. |εB/C| ≤ 0.5.
    moment : ExternalMoment, optional
        External moment about Ox₁ of (2.9) (per unit A); none by default.
    n_samples : int, optional
        Number of uniformly spaced output samples, 2 ≤ n ≤ 200001.
    rtol : float, optional
        Relative tolerance of DOP853, 1e-13 ≤ rtol ≤ 1e-3.

    Returns
    -------
    SimulationResult
        ``success`` False (with ``message``) when the integrator stopped early.

    Raises
    ------
    ParameterValueError
        For impossible inputs; ``field`` names the parameter.
    """
    run = motion_run.check_run_inputs(
        lam, omega0_rad_s, duration_s, epsilon_b_over_c, n_samples, rtol
    )
    lam, omega0, asym, rt = run.lam, run.omega0_rad_s, run.epsilon_b_over_c, run.rtol
    precession = partial(initial_state_on_precession, lam, omega0, damper, gamma0_rad=gamma0_rad)
    y0 = motion_run.start_state(
        omega_initial_rad_s, state0, precession, N_STATE, "γ, δ, β, ω₁..ω₃, q, q̇"
    )
    p = pack_parameters(lam, omega0, damper, asym, moment)
    atol = default_atol(y0, omega0, damper, rt)
    # Without a moment W ≡ 0 is not integrated: the step control (an RMS over the state)
    # and so the result stay exactly those of the moment-free equations.
    extra = [0.0, 0.0] if moment.is_zero else [0.0, 0.0, 0.0]
    if not moment.is_zero:
        atol = np.append(atol, atol[8])
    sampled = motion_run.integrate_sampled(
        _drive, np.concatenate([y0, extra]), p, atol, run, omega1_integral_row=9
    )
    ys = sampled.states
    e_d = ys[8]
    w_ext = np.zeros_like(e_d) if moment.is_zero else ys[10]
    return motion_run.motion_result(
        SimulationResult,
        run,
        sampled,
        orientation_error=orientation_error_rad(ys[1], ys[2]),
        jacobi=jacobi_integral(ys, p),
        dissipated=e_d,
        external_work=w_ext,
        moment=moment,
        q_rad=ys[6],
        qdot_rad_s=ys[7],
        damper=damper,
    )
