"""Full equations (1.1)–(1.2) with the flywheel damper: invariants, exact solutions, baseline."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.averaged_decay import decay_law
from spinlab.physics.conical_precession import conical_precession
from spinlab.physics.dampers import flywheel_damper
from spinlab.physics.satellite_motion import (
    default_atol,
    initial_state_on_precession,
    jacobi_integral,
    pack_parameters,
    satellite_rhs,
    simulate,
)

LAM = 0.056
OMEGA0 = math.radians(0.067)
DAY = 86400.0
OMEGA = math.radians(0.42)
DAMPER = flywheel_damper(0.02, 0.008, 2e-5, (0.0, 0.6, 0.8))


def _matrix(g: float, d: float, b: float) -> np.ndarray:
    """Direction cosines a_ij of §1, written out from the paper."""
    sg, cg, sd, cd, sb, cb = (
        math.sin(g),
        math.cos(g),
        math.sin(d),
        math.cos(d),
        math.sin(b),
        math.cos(b),
    )
    return np.array(
        [
            [-sd * cb, cd * sg + sd * sb * cg, cd * cg - sd * sb * sg],
            [sb, cb * cg, -cb * sg],
            [-cd * cb, -sd * sg + cd * sb * cg, -sd * cg - cd * sb * sg],
        ]
    )


def test_kinematics_11_match_rotation_of_direction_cosines() -> None:
    # Columns of S = (a_ij) are the body axes in the orbital frame, which turns at ω₀ about OX₂:
    # dS/dt = S [ω − ω₀ Sᵀ e₂]×.
    rng = np.random.default_rng(3)
    p = pack_parameters(LAM, OMEGA0, DAMPER)
    for _ in range(5):
        y = np.concatenate(
            [
                rng.uniform(-1, 1, 3) * [3, 0.5, 0.5],
                rng.uniform(-1, 1, 3) * 1e-2,
                [0, 0, 0, 0],
            ]
        )
        out = np.empty(10)
        satellite_rhs.py_func(0.0, y, p, out)
        h = 1e-6
        s_dot = (_matrix(*(y[:3] + h * out[:3])) - _matrix(*(y[:3] - h * out[:3]))) / (2 * h)
        s = _matrix(*y[:3])
        w_rel = y[3:6] - OMEGA0 * s.T @ np.array([0.0, 1.0, 0.0])
        cross = np.array(
            [
                [0, -w_rel[2], w_rel[1]],
                [w_rel[2], 0, -w_rel[0]],
                [-w_rel[1], w_rel[0], 0],
            ]
        )
        np.testing.assert_allclose(s_dot, s @ cross, atol=1e-9)
        np.testing.assert_allclose(s @ s.T, np.eye(3), atol=1e-14)


def test_conical_precession_is_exact_solution_without_damper() -> None:
    # ε = 0: the flywheel decouples, and (2.3) solves the full equations.
    d = flywheel_damper(0.0, 0.008, 2e-5, (0.0, 0.6, 0.8))
    sim = simulate(
        LAM,
        OMEGA0,
        d,
        2 * DAY,
        omega_initial_rad_s=OMEGA,
        gamma0_rad=0.3,
        n_samples=201,
    )
    assert sim.success
    cp = conical_precession(LAM, OMEGA0, OMEGA, gamma0_rad=0.3)
    ref = cp.state(sim.t_s)
    np.testing.assert_allclose(sim.omega1_rad_s, OMEGA, rtol=1e-10)
    np.testing.assert_allclose(sim.beta_rad, cp.beta0_rad, atol=1e-9)
    np.testing.assert_allclose(sim.delta_rad, 0.0, atol=1e-9)
    np.testing.assert_allclose(sim.gamma_rad, ref[0], rtol=1e-9)
    # γ grows to ~10³ rad and carries rtol·|γ| of phase error into ω₂ = ω₀ cos β₀ cos γ
    np.testing.assert_allclose(sim.omega2_rad_s, ref[4], atol=1e-7 * OMEGA0)
    np.testing.assert_allclose(sim.orientation_error_rad, abs(cp.beta0_rad), atol=1e-9)
    np.testing.assert_allclose(sim.omega1_trend_rad_s, OMEGA, rtol=1e-10)


def test_jacobi_integral_conserved_without_dissipation() -> None:
    # κ₁ = 0, ε > 0, with asymmetry and a state off the precession.
    d = flywheel_damper(0.03, 0.0, 4e-5, (0.6, 0.0, 0.8))
    y0 = initial_state_on_precession(
        LAM, OMEGA0, flywheel_damper(0.03, 0.01, 4e-5, (0.6, 0.0, 0.8)), OMEGA
    )
    y0 = y0 + np.array([0.1, 0.02, -0.01, 1e-4, -2e-4, 1e-4, 0.05, 1e-4])
    sim = simulate(LAM, OMEGA0, d, 2 * DAY, state0=y0, epsilon_b_over_c=0.02, n_samples=401)
    assert sim.success
    assert np.all(sim.dissipated == 0.0)
    scale = abs(sim.jacobi[0])
    assert np.max(np.abs(sim.jacobi - sim.jacobi[0])) < 1e-8 * scale
    assert sim.invariant_drift < 1e-8


def test_jacobi_plus_dissipated_energy_conserved_with_dissipation() -> None:
    sim = simulate(LAM, OMEGA0, DAMPER, 3 * DAY, omega_initial_rad_s=OMEGA, epsilon_b_over_c=0.01)
    assert sim.success
    assert np.all(np.diff(sim.dissipated) >= 0.0)
    lost = sim.jacobi[0] - sim.jacobi[-1]
    assert lost > 0.01 * abs(sim.jacobi[0])  # the damper really takes energy out
    np.testing.assert_allclose(
        sim.jacobi + sim.dissipated,
        sim.jacobi[0],
        rtol=0,
        atol=1e-8 * abs(sim.jacobi[0]),
    )


def test_fast_path_reproduces_solve_ivp_with_python_rhs() -> None:
    duration = 0.25 * DAY
    sim = simulate(LAM, OMEGA0, DAMPER, duration, omega_initial_rad_s=OMEGA, n_samples=101)
    y0 = np.concatenate([initial_state_on_precession(LAM, OMEGA0, DAMPER, OMEGA), [0.0, 0.0]])
    p = pack_parameters(LAM, OMEGA0, DAMPER)

    def fun(t: float, y: np.ndarray) -> np.ndarray:
        out = np.empty(10)
        satellite_rhs.py_func(t, y, p, out)
        return out

    # the same sample grid as simulate (it adds revolution boundaries and window ends)
    ref = solve_ivp(
        fun,
        (0.0, duration),
        y0,
        method="DOP853",
        rtol=1e-10,
        atol=default_atol(y0[:8], OMEGA0, DAMPER, 1e-10),
        dense_output=True,
    )
    assert ref.success
    yr = ref.sol(sim.t_s)
    np.testing.assert_allclose(sim.omega1_rad_s, yr[3], rtol=1e-11)
    np.testing.assert_allclose(sim.omega2_rad_s, yr[4], atol=1e-11 * OMEGA)
    np.testing.assert_allclose(sim.q_rad, yr[6], atol=1e-9 * np.max(np.abs(yr[6])))
    np.testing.assert_allclose(sim.gamma_rad, yr[0], rtol=1e-11)
    assert abs(sim.nsteps - (ref.t.size - 1)) <= 0.01 * sim.nsteps


def test_trend_follows_averaged_law_within_order_epsilon_over_decay_time() -> None:
    # ε = 0.02, 9 days ≈ one decay time 1/(ε·α): the O(ε) accuracy of (2.8).
    sim = simulate(LAM, OMEGA0, DAMPER, 9 * DAY, omega_initial_rad_s=OMEGA, n_samples=1001)
    assert sim.success
    law = decay_law(LAM, OMEGA0, DAMPER, OMEGA, sim.t_s)
    rel = np.abs(sim.omega1_trend_rad_s / law.omega_rad_s - 1.0)
    assert sim.omega1_trend_rad_s[-1] < 0.4 * OMEGA  # it has decayed substantially
    assert np.max(rel) < DAMPER.j_over_a
    # halving ε roughly halves the deviation
    d_half = flywheel_damper(0.01, 0.008, 2e-5, (0.0, 0.6, 0.8))
    sim_half = simulate(LAM, OMEGA0, d_half, 18 * DAY, omega_initial_rad_s=OMEGA, n_samples=1001)
    law_half = decay_law(LAM, OMEGA0, d_half, OMEGA, sim_half.t_s)
    rel_half = np.abs(sim_half.omega1_trend_rad_s / law_half.omega_rad_s - 1.0)
    assert 0.25 < np.max(rel_half) / np.max(rel) < 0.75


def test_revolution_means_are_means_of_omega1() -> None:
    period = 2 * math.pi / OMEGA0
    sim = simulate(
        LAM,
        OMEGA0,
        DAMPER,
        3 * period,
        state0=initial_state_on_precession(LAM, OMEGA0, DAMPER, OMEGA)
        + 1e-3 * np.array([0, 1, 1, 0.1, 0, 0, 0, 0]),
        n_samples=30001,
    )
    assert sim.revolution_mean_omega1_rad_s.size == 3
    first = sim.t_s <= period
    mean = np.trapezoid(sim.omega1_rad_s[first], sim.t_s[first]) / period
    assert sim.revolution_mean_omega1_rad_s[0] == pytest.approx(mean, rel=1e-8)
    np.testing.assert_allclose(sim.revolution_mid_s, period * np.array([0.5, 1.5, 2.5]))


def test_jacobi_integral_of_precession_state_is_finite_and_vectorised() -> None:
    y = initial_state_on_precession(LAM, OMEGA0, DAMPER, OMEGA)[:, None].repeat(3, axis=1)
    h = jacobi_integral(y, pack_parameters(LAM, OMEGA0, DAMPER))
    assert h.shape == (3,) and np.all(np.isfinite(h)) and np.ptp(h) == 0.0


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"lam": 1.0}, "lam"),
        ({"lam": 0.0}, "lam"),
        ({"duration_s": -1.0}, "duration_s"),
        ({"omega_initial_rad_s": 100 * OMEGA0}, "omega_rad_s"),
        ({"state0": [0.0] * 8}, "omega_initial_rad_s"),
        ({"omega_initial_rad_s": None, "state0": [0.0] * 7}, "state0"),
        ({"rtol": 1e-2}, "rtol"),
        ({"n_samples": 1}, "n_samples"),
        ({"epsilon_b_over_c": 0.9}, "epsilon_b_over_c"),
    ],
)
def test_simulate_rejects_impossible_inputs(kwargs: dict[str, object], field: str) -> None:
    args: dict[str, object] = {
        "lam": LAM,
        "omega0_rad_s": OMEGA0,
        "damper": DAMPER,
        "duration_s": DAY,
        "omega_initial_rad_s": OMEGA,
    }
    args.update(kwargs)
    with pytest.raises(ParameterValueError) as info:
        simulate(**args)  # type: ignore[arg-type]
    assert info.value.field == field
