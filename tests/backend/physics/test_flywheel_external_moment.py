"""Full equations (1.1)–(1.2) with the flywheel damper and the external moment m₁ of (2.9)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from spinlab.fitting.spin_decay import fit_interval
from spinlab.physics.averaged_decay import flywheel_coefficients
from spinlab.physics.averaged_evolution import averaged_evolution
from spinlab.physics.dampers import flywheel_damper
from spinlab.physics.external_moments import (
    NO_MOMENT,
    external_moment,
    moment_alone_closed_form,
)
from spinlab.physics.satellite_motion import (
    default_atol,
    initial_state_on_precession,
    pack_parameters,
    satellite_rhs,
    simulate,
)

LAM = 0.056
OMEGA0 = math.radians(0.067)
DAY = 86400.0
OMEGA = math.radians(0.42)
AXIS = (0.0, 0.6, 0.8)
DAMPER = flywheel_damper(0.02, 0.008, 2e-5, AXIS)
#: ε = J/A = 0 with κ₁ = 0: the flywheel is decoupled and takes no energy.
UNDAMPED = flywheel_damper(0.0, 0.0, 2e-5, AXIS)


def test_constant_moment_alone_spins_up_linearly() -> None:
    # Axisymmetric carrier, ε = 0: ω̇₁ = M_c/A exactly, whatever the transverse motion does.
    m_over_a = 0.5 * OMEGA / (2 * DAY)
    moment = external_moment(m_over_a, 0.0)
    sim = simulate(
        LAM, OMEGA0, UNDAMPED, 2 * DAY, omega_initial_rad_s=OMEGA, moment=moment, n_samples=201
    )
    assert sim.success
    expected = moment_alone_closed_form(moment, OMEGA, sim.t_s)
    assert expected[-1] == pytest.approx(1.5 * OMEGA)
    np.testing.assert_allclose(sim.omega1_rad_s, expected, rtol=1e-9)
    assert np.all(sim.dissipated == 0.0)


def test_linear_moment_alone_decays_exponentially() -> None:
    k_over_a = 1.0 / (3 * DAY)
    moment = external_moment(0.0, k_over_a)
    sim = simulate(
        LAM, OMEGA0, UNDAMPED, 3 * DAY, omega_initial_rad_s=OMEGA, moment=moment, n_samples=201
    )
    assert sim.success
    np.testing.assert_allclose(sim.omega1_rad_s, OMEGA * np.exp(-k_over_a * sim.t_s), rtol=1e-9)
    assert sim.omega1_rad_s[-1] == pytest.approx(OMEGA / math.e, rel=1e-9)


def test_flywheel_and_linear_moment_decay_rates_add() -> None:
    # κ₂ = 0 and |Ω| ≪ b: the flywheel alone decays nearly exponentially with τ_d = b²/(εa);
    # k/A = 1/τ_d doubles the rate, so τ = 1/(1/τ_d + k/A) = τ_d/2, within O(ε).
    eps = 0.04
    damper = flywheel_damper(eps, 0.05, 0.0, AXIS)
    coef = flywheel_coefficients(LAM, OMEGA0, damper)
    tau_d = coef.b**2 / (coef.eps * coef.a)
    k_over_a = 1.0 / tau_d
    moment = external_moment(0.0, k_over_a)
    duration = 0.5 * tau_d
    alone = simulate(LAM, OMEGA0, damper, duration, omega_initial_rad_s=OMEGA, n_samples=501)
    both = simulate(
        LAM, OMEGA0, damper, duration, omega_initial_rad_s=OMEGA, moment=moment, n_samples=501
    )
    assert alone.success and both.success
    tau_alone = fit_interval(alone.t_s, alone.omega1_rad_s).tau_s
    tau_both = fit_interval(both.t_s, both.omega1_rad_s).tau_s
    assert tau_both < 0.6 * tau_alone  # the moment really brakes
    assert abs(tau_both * (1.0 / tau_alone + k_over_a) - 1.0) < eps
    assert abs(tau_both * (1.0 / tau_d + k_over_a) - 1.0) < eps
    # and the per-revolution trend follows (2.9) with ⟨m₁⟩ = −(k/A)Ω within O(ε)
    law = averaged_evolution(LAM, OMEGA0, damper, OMEGA, both.t_s, moment=moment)
    rel = np.abs(both.omega1_trend_rad_s / law.omega_rad_s - 1.0)
    assert np.nanmax(rel) < eps


def test_jacobi_plus_dissipated_minus_external_work_is_conserved() -> None:
    # Both parts of the moment, the damper, an asymmetry and a state off the precession.
    moment = external_moment(-0.2 * OMEGA / (2 * DAY), 1.0 / (20 * DAY))
    y0 = initial_state_on_precession(LAM, OMEGA0, DAMPER, OMEGA)
    y0 = y0 + np.array([0.1, 0.02, -0.01, 1e-4, -2e-4, 1e-4, 0.05, 1e-4])
    sim = simulate(
        LAM, OMEGA0, DAMPER, 2 * DAY, state0=y0, epsilon_b_over_c=0.02, moment=moment, n_samples=401
    )
    assert sim.success
    scale = abs(sim.jacobi[0])
    assert abs(sim.external_work[-1]) > 0.05 * scale  # the moment does real work
    assert sim.dissipated[-1] > 0.001 * scale
    np.testing.assert_allclose(
        sim.jacobi + sim.dissipated - sim.external_work, sim.jacobi[0], rtol=0, atol=1e-8 * scale
    )
    assert sim.invariant_drift < 1e-8
    assert sim.moment == moment


def test_compiled_kernel_with_moment_reproduces_solve_ivp_with_python_rhs() -> None:
    moment = external_moment(0.3 * OMEGA / DAY, 1.0 / (5 * DAY))
    duration = 0.25 * DAY
    sim = simulate(
        LAM, OMEGA0, DAMPER, duration, omega_initial_rad_s=OMEGA, moment=moment, n_samples=101
    )
    state = initial_state_on_precession(LAM, OMEGA0, DAMPER, OMEGA)
    y0 = np.concatenate([state, [0.0, 0.0, 0.0]])
    p = pack_parameters(LAM, OMEGA0, DAMPER, moment=moment)

    def fun(t: float, y: np.ndarray) -> np.ndarray:
        out = np.empty(11)
        satellite_rhs.py_func(t, y, p, out)
        return out

    atol = default_atol(state, OMEGA0, DAMPER, 1e-10)
    ref = solve_ivp(
        fun,
        (0.0, duration),
        y0,
        method="DOP853",
        rtol=1e-10,
        atol=np.append(atol, atol[8]),
        dense_output=True,
    )
    assert ref.success
    yr = ref.sol(sim.t_s)
    np.testing.assert_allclose(sim.omega1_rad_s, yr[3], rtol=1e-11)
    np.testing.assert_allclose(sim.q_rad, yr[6], atol=1e-9 * np.max(np.abs(yr[6])))
    np.testing.assert_allclose(sim.external_work, yr[10], atol=1e-9 * np.max(np.abs(yr[10])))


def test_zero_moment_adds_exact_zeros_and_keeps_the_moment_free_run() -> None:
    y = np.concatenate([initial_state_on_precession(LAM, OMEGA0, DAMPER, OMEGA), [0.0, 0.0]])
    p = pack_parameters(LAM, OMEGA0, DAMPER, 0.01)
    short, long = np.empty(10), np.empty(11)
    satellite_rhs(0.0, y, p, short)
    satellite_rhs(0.0, np.append(y, 0.0), p, long)
    assert np.array_equal(short, long[:10])
    assert long[10] == 0.0
    # Without a moment W is not integrated: the step control is that of the moment-free run.
    default = simulate(LAM, OMEGA0, DAMPER, 2 * DAY, omega_initial_rad_s=OMEGA, n_samples=201)
    zero = simulate(
        LAM,
        OMEGA0,
        DAMPER,
        2 * DAY,
        omega_initial_rad_s=OMEGA,
        moment=external_moment(0.0, 0.0),
        n_samples=201,
    )
    assert default.moment == NO_MOMENT
    assert np.all(default.external_work == 0.0)
    for name in ("omega1_rad_s", "beta_rad", "q_rad", "jacobi", "dissipated"):
        assert np.array_equal(getattr(default, name), getattr(zero, name))
    assert (default.nfev, default.invariant_drift) == (zero.nfev, zero.invariant_drift)
    # a vanishing moment (W integrated, other steps) agrees to the integration tolerance
    tiny = simulate(
        LAM,
        OMEGA0,
        DAMPER,
        2 * DAY,
        omega_initial_rad_s=OMEGA,
        moment=external_moment(0.0, 1e-30),
        n_samples=201,
    )
    np.testing.assert_allclose(tiny.omega1_rad_s, default.omega1_rad_s, rtol=1e-9)
