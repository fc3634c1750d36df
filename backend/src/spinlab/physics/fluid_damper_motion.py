"""Full equations (1.1)–(1.2) with the viscous-fluid damper of §3, example 1, and external moments.

At small Reynolds numbers (Chernousko's high-viscosity approximation) a cavity with viscous
fluid turns the satellite into a rigid body acted on by the extra moment

    m = Rω̈ + ω × (Rω̇),                                                    (§3, example 1)

R the constant symmetric positive definite tensor of the cavity (kg·m²·s). It is the
body-frame derivative of Rω̇ plus ω × Rω̇, i.e. the absolute rate of change of −(angular
momentum of the fluid's relative motion) = Rω̇: the fluid lags the body.

Why the system is reduced to first order in R
---------------------------------------------
Read with the actual ω̇ and ω̈, Iω̇ + ω×Iω = G + Rω̈ + ω×(Rω̇) is implicit in ω̇ and of second
order in ω: it has parasitic solutions ω̇ ∝ e^(t·A/R) that grow on the time R/A (about 2 s for
the Salyut-7 parameters), like the runaway solutions of the Abraham–Lorentz equation. Those are
an artefact: Chernousko's moment is the first term of an expansion in 1/ν (ν the viscosity),
valid only to first order in R. The paper therefore evaluates ω̇ and ω̈ in m "by the equations
of motion with m = 0" (a_i and b_i of example 1), and so does this module, in closed form:

    a = ω̇⁽⁰⁾ = I⁻¹(G − ω × Iω),          G = 3ω₀² e × Ie,  e = (a₃₁, a₃₂, a₃₃)
    b = ω̈⁽⁰⁾ = I⁻¹(Ġ − a × Iω − ω × Ia),  Ġ = 3ω₀²(ė × Ie + e × Iė),  ė = e × (ω − ω₀e₂)
    ω̇ = a + I⁻¹(m + m_ext),               m = Rb + ω × (Ra)

with e₂ = (a₂₁, a₂₂, a₂₃) (the orbital frame turns at ω₀ about OX₂) and m_ext the external
moment of :mod:`spinlab.physics.external_moments` about Ox₁. Along the true motion ω̇ = a + O(R),
so the moment is exact to O(R²) = O(ε²): the order of the model itself, and the same order
that the averaged law (2.8) neglects. The system stays explicit, of the order of the rigid body,
with no fast modes: the step size is set by the spin and the orbit, not by R/A.

Energy bookkeeping
------------------
The carrier's Jacobi integral h₀ (:func:`~spinlab.physics.satellite_motion.rigid_jacobi_integral`)
changes at the rate (ω − ω₀e₂)·(m + m_ext). The state carries E_d = −∫(ω − ω₀e₂)·m dt (the energy
the fluid takes out, which grows on average: ⟨·⟩ along (2.3) is ½ω₀²(R₂₂ + R₃₃)P₀²cos²β₀ ≥ 0)
and W = ∫(ω − ω₀e₂)·m_ext dt (the work of the external moment), so h₀ + E_d − W is conserved.

Everything is per unit A: R/A in s, energies in 1/s². The loop runs compiled
(:mod:`spinlab.physics.rk_dop853`); the input checks, the start and the sampling of a run, which
the flywheel shares, are in :mod:`spinlab.physics.motion_run`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab.physics import motion_run
from spinlab.physics.conical_precession import conical_precession
from spinlab.physics.dampers import FluidCavityDamper
from spinlab.physics.external_moments import NO_MOMENT, ExternalMoment
from spinlab.physics.rk_dop853 import Dop853Work, dop853_integrate
from spinlab.physics.satellite_motion import (
    carrier_kinematics,
    orientation_error_rad,
    rigid_jacobi_integral,
)

__all__ = [
    "N_FLUID_STATE",
    "FluidSimulationResult",
    "fluid_default_atol",
    "fluid_rhs",
    "pack_fluid_parameters",
    "simulate_fluid",
]

#: Physical state: γ, δ, β, ω₁, ω₂, ω₃.
N_FLUID_STATE = 6
#: Integrated state: the physical state plus E_d, W and ∫ω₁dt.
N_FLUID_INTEGRATED = 9


def pack_fluid_parameters(
    lam: float,
    omega0_rad_s: float,
    damper: FluidCavityDamper,
    epsilon_b_over_c: float = 0.0,
    moment: ExternalMoment = NO_MOMENT,
) -> NDArray[np.float64]:
    """Parameter vector of :func:`fluid_rhs`.

    [λ, ω₀, εB/C, R₁₁, R₂₂, R₃₃, R₁₂, R₁₃, R₂₃ (all R/A, s), M_c/A (rad/s²), k/A (1/s)].
    """
    r = damper.matrix
    return np.array(
        [
            lam,
            omega0_rad_s,
            epsilon_b_over_c,
            r[0, 0],
            r[1, 1],
            r[2, 2],
            r[0, 1],
            r[0, 2],
            r[1, 2],
            moment.constant_over_a_rad_s2,
            moment.linear_over_a_per_s,
        ]
    )


@numba.njit(cache=True, nogil=True)
def fluid_rhs(
    t: float, y: NDArray[np.float64], p: NDArray[np.float64], out: NDArray[np.float64]
) -> None:  # pragma: no cover - compiled; the same code runs as .py_func in the tests
    """Right-hand side of (1.1)–(1.2) with the fluid damper's moment, written into ``out``.

    Parameters
    ----------
    t : float
        Time, s (the system is autonomous in the orbital frame).
    y : ndarray, shape (9,)
        γ, δ, β (rad), ω₁, ω₂, ω₃ (rad/s), E_d, W (1/s²), ∫ω₁dt (rad).
    p : ndarray, shape (11,)
        From :func:`pack_fluid_parameters`.
    out : ndarray, shape (9,)
        dy/dt.
    """
    lam = p[0]
    w0 = p[1]
    i1 = 1.0
    i2 = (1.0 + p[2]) / lam
    i3 = 1.0 / lam
    r11 = p[3]
    r22 = p[4]
    r33 = p[5]
    r12 = p[6]
    r13 = p[7]
    r23 = p[8]
    mc = p[9]
    kk = p[10]
    w1 = y[3]
    w2 = y[4]
    w3 = y[5]
    sg, cg, sb, cb, a31, a32, a33 = carrier_kinematics(y, w0, out)
    a21 = sb
    a22 = cb * cg
    a23 = -cb * sg
    # a = ω̇ of the rigid body (m = 0), written as the flywheel kernel writes it for ε = 0
    g3 = 3.0 * w0 * w0
    k_1 = i1 * w1
    k_2 = i2 * w2
    k_3 = i3 * w3
    x1 = (g3 * (i3 - i2) * a32 * a33 - (w2 * k_3 - w3 * k_2)) / i1
    x2 = (g3 * (i1 - i3) * a33 * a31 - (w3 * k_1 - w1 * k_3)) / i2
    x3 = (g3 * (i2 - i1) * a31 * a32 - (w1 * k_2 - w2 * k_1)) / i3
    # b = ω̈ of the rigid body: ė = e × (ω − ω₀e₂)
    u1 = w1 - w0 * a21
    u2 = w2 - w0 * a22
    u3 = w3 - w0 * a23
    e1d = a32 * u3 - a33 * u2
    e2d = a33 * u1 - a31 * u3
    e3d = a31 * u2 - a32 * u1
    b1 = (g3 * (i3 - i2) * (e2d * a33 + a32 * e3d) - (i3 - i2) * (x2 * w3 + w2 * x3)) / i1
    b2 = (g3 * (i1 - i3) * (e3d * a31 + a33 * e1d) - (i1 - i3) * (x3 * w1 + w3 * x1)) / i2
    b3 = (g3 * (i2 - i1) * (e1d * a32 + a31 * e2d) - (i2 - i1) * (x1 * w2 + w1 * x2)) / i3
    # m = Rb + ω × (Ra)
    ra1 = r11 * x1 + r12 * x2 + r13 * x3
    ra2 = r12 * x1 + r22 * x2 + r23 * x3
    ra3 = r13 * x1 + r23 * x2 + r33 * x3
    m1 = r11 * b1 + r12 * b2 + r13 * b3 + (w2 * ra3 - w3 * ra2)
    m2 = r12 * b1 + r22 * b2 + r23 * b3 + (w3 * ra1 - w1 * ra3)
    m3 = r13 * b1 + r23 * b2 + r33 * b3 + (w1 * ra2 - w2 * ra1)
    me1 = mc - kk * w1
    out[3] = x1 + (m1 + me1) / i1
    out[4] = x2 + m2 / i2
    out[5] = x3 + m3 / i3
    out[6] = -(u1 * m1 + u2 * m2 + u3 * m3)
    out[7] = u1 * me1
    out[8] = w1


@numba.njit(cache=True, nogil=True)
def _drive(
    work: Dop853Work, p: NDArray[np.float64], stop: NDArray[np.int64]
) -> bool:  # pragma: no cover - compiled
    """Run the integration; False if ``stop[0]`` was set before it ended (see interruption)."""
    return dop853_integrate(fluid_rhs, work, p, stop)


@dataclass(frozen=True)
class FluidSimulationResult(motion_run.MotionResult):
    """Solution of (1.1)–(1.2) with the fluid damper, sampled on a uniform grid.

    The series and the bookkeeping are those of :class:`~spinlab.physics.motion_run.MotionResult`;
    ``jacobi`` is the carrier's Jacobi integral h₀(t) and ``dissipated`` the energy E_d(t) taken
    out by the fluid since the start. One right-hand-side evaluation (``nfev``) costs about as
    much as one of the flywheel kernel.

    Attributes
    ----------
    damper : FluidCavityDamper
    """

    damper: FluidCavityDamper


def fluid_default_atol(
    state0: NDArray[np.float64], omega0_rad_s: float, rtol: float
) -> NDArray[np.float64]:
    """Absolute tolerances rtol × (typical size of each component), shape (9,).

    Angles against 1 rad, rates against max(|ω|, ω₀), energies against that rate squared and
    ∫ω₁dt against one orbital revolution's worth of it.
    """
    w_ref = max(float(np.max(np.abs(state0[3:6]))), omega0_rad_s)
    scales = [1.0, 1.0, 1.0, w_ref, w_ref, w_ref, w_ref**2, w_ref**2]
    scales.append(w_ref * 2.0 * math.pi / omega0_rad_s)
    return rtol * np.array(scales)


def simulate_fluid(
    lam: float,
    omega0_rad_s: float,
    damper: FluidCavityDamper,
    duration_s: float,
    *,
    omega_initial_rad_s: float | None = None,
    state0: ArrayLike | None = None,
    gamma0_rad: float = 0.0,
    epsilon_b_over_c: float = 0.0,
    moment: ExternalMoment = NO_MOMENT,
    n_samples: int = 2001,
    rtol: float = 1e-10,
) -> FluidSimulationResult:
    """Integrate (1.1)–(1.2) with the viscous-fluid damper over [0, duration_s].

    Parameters
    ----------
    lam : float
        λ = A/C, 0 < λ < 1.
    omega0_rad_s : float
        Orbital rate ω₀ > 0, rad/s.
    damper : FluidCavityDamper
        The cavity tensor R/A (s), from :func:`~spinlab.physics.dampers.fluid_cavity_damper`;
        R = 0 is the rigid body.
    duration_s : float
        Length of the run, s (> 0).
    omega_initial_rad_s : float, optional
        Start on the conical precession (2.3) with this Ω.
    state0 : array_like of shape (6,), optional
        Or start from this state (γ, δ, β, ω₁, ω₂, ω₃); exactly one of the two is given.
    gamma0_rad : float, optional
        Initial spin angle for the precession start.
    epsilon_b_over_c : float, optional
        Asymmetry εB/C, |εB/C| ≤ 0.5.
    moment : ExternalMoment, optional
        External moment about Ox₁ (per unit A).
    n_samples : int, optional
        Uniform output samples, 2 ≤ n ≤ 200001.
    rtol : float, optional
        Relative tolerance of DOP853, 1e-13 ≤ rtol ≤ 1e-3.

    Returns
    -------
    FluidSimulationResult
        ``success`` False (with ``message``) when the integrator stopped early.

    Raises
    ------
    ParameterValueError
        For impossible inputs; ``field`` names the parameter.

    Notes
    -----
    Cost (measured on one core, rtol 1e-10, 2001 samples, once compiled): the step is a fixed
    fraction of the spin period 2π/P₀, so the work grows linearly with |Ω| — about 2.5e4
    right-hand-side evaluations per simulated day per deg/s of Ω (1.1e4 per day for a 10-day
    decay from 0.45 deg/s on the Salyut-7 orbit, 6 ms per day; 4.4e4 and 22 ms per day at
    2 deg/s), and 1.7 times as many at rtol 1e-12. One evaluation costs about what one of the
    flywheel kernel does.
    """
    run = motion_run.check_run_inputs(
        lam, omega0_rad_s, duration_s, epsilon_b_over_c, n_samples, rtol
    )
    lam, omega0, asym, rt = run.lam, run.omega0_rad_s, run.epsilon_b_over_c, run.rtol

    def on_precession(omega: float) -> NDArray[np.float64]:
        """The rigid body's state on the conical precession (2.3) with Ω = omega."""
        return conical_precession(lam, omega0, omega, gamma0_rad).state([0.0])[:, 0]

    y0 = motion_run.start_state(
        omega_initial_rad_s, state0, on_precession, N_FLUID_STATE, "γ, δ, β, ω₁, ω₂, ω₃"
    )
    p = pack_fluid_parameters(lam, omega0, damper, asym, moment)
    y_full = np.concatenate([y0, [0.0, 0.0, 0.0]])
    atol = fluid_default_atol(y0, omega0, rt)
    sampled = motion_run.integrate_sampled(_drive, y_full, p, atol, run, omega1_integral_row=8)
    ys = sampled.states
    h = rigid_jacobi_integral(ys, lam, omega0, asym)
    return motion_run.motion_result(
        FluidSimulationResult,
        run,
        sampled,
        orientation_error=orientation_error_rad(ys[1], ys[2]),
        jacobi=h,
        dissipated=ys[6],
        external_work=ys[7],
        moment=moment,
        damper=damper,
    )
