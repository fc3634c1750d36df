"""Full equations (2.12)/(2.15) with (2.14): invariants, exact θ, and the inertia-ratio fact."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from numpy.typing import NDArray
from scipy.integrate import quad, solve_ivp

from spinlab.physics.coaxial_analytic import boundary_slope
from spinlab.physics.coaxial_equations import (
    coaxial_rhs,
    linear_centre_of_mass_shift,
    nutation_angle,
    simulate_coaxial,
)
from spinlab.physics.coaxial_params import CoaxialParameters, ParameterValueError
from spinlab.physics.coaxial_presets import paper_example


def _rot_x(a: float) -> NDArray[np.float64]:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot_y(a: float) -> NDArray[np.float64]:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rot_z(a: float) -> NDArray[np.float64]:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@pytest.mark.parametrize(
    ("delta_a", "delta_c", "r0", "m_delta"),
    [(0.5, 0.05, 0.0, 0.0), (1.0, 0.3, 0.7, 0.0), (0.3, 0.1, -0.4, 0.02)],
)
def test_transverse_rate_and_g_are_conserved_under_2_15(
    delta_a: float, delta_c: float, r0: float, m_delta: float
) -> None:
    # (3.3): Ġ = 0 — the transverse rate only turns, whatever the inertia laws and M_δ.
    p = replace(paper_example(delta_a, delta_c), r0_rad_s=r0, m_delta_n_m=m_delta)
    sim = simulate_coaxial(p, n_samples=401)
    rate = np.hypot(sim.p2, sim.q2)
    np.testing.assert_allclose(rate, p.transverse_rate_rad_s, rtol=1e-8)
    np.testing.assert_allclose(rate / abs(p.omega), abs(p.g0), rtol=1e-8)


def test_transverse_rate_is_conserved_under_2_12_with_a_centre_of_mass_shift() -> None:
    p = paper_example(0.5, 0.05)
    shift = linear_centre_of_mass_shift(60.0, 40.0, 0.15, p.burn_time_s)
    sim = simulate_coaxial(p, n_samples=401, m_rho_c2=shift)
    np.testing.assert_allclose(np.hypot(sim.p2, sim.q2), 1.1, rtol=1e-8)

    # The phase of (p₂, q₂) turns at Λ(t) = C₁(t)σ₀/(A₃(t) − mρ_C²(t)) (r₀ = 0): the reduced
    # inertia of (2.12) speeds the nutation up.
    def rate(t: float) -> float:
        return -(p.c1 - p.c_rate * t) * p.sigma0_rad_s / (p.a_total - p.a_rate * t - shift(t))

    phase_end = quad(rate, 0.0, p.burn_time_s, epsabs=1e-12, epsrel=1e-12)[0]
    expected = (p.omega * p.g0) * np.array([math.sin(phase_end), math.cos(phase_end)])
    np.testing.assert_allclose([sim.p2[-1], sim.q2[-1]], expected, atol=1e-7)
    plain = simulate_coaxial(p, n_samples=401)
    assert abs(plain.mean_theta2 - sim.mean_theta2) > 1e-4


def test_centre_of_mass_term_larger_than_a3_is_rejected() -> None:
    p = paper_example(0.5, 0.05)
    with pytest.raises(ParameterValueError) as info:
        simulate_coaxial(p, m_rho_c2=lambda t: 10.0 * t)
    assert info.value.field == "m_rho_c2"


def test_constant_internal_torque_gives_closed_form_r2_and_sigma() -> None:
    # ṙ₂ = −M_δ/C₂, σ̇ = M_δ(1/C₁(t) + 1/C₂) from (2.13) and the third equation of (2.15).
    p = replace(paper_example(0.5, 0.2), r0_rad_s=0.3, m_delta_n_m=0.05)
    sim = simulate_coaxial(p, n_samples=201)
    t = sim.t_s
    c = p.c_rate
    np.testing.assert_allclose(sim.r2, 0.3 - 0.05 * t / p.c2, rtol=1e-10, atol=1e-12)
    sigma = 20.0 + 0.05 * t / p.c2 - 0.05 / c * np.log1p(-c * t / p.c1)
    np.testing.assert_allclose(sim.sigma, sigma, rtol=1e-10)
    np.testing.assert_allclose(np.gradient(sim.delta, t)[1:-1], sim.sigma[1:-1], rtol=1e-4)


def test_exact_theta_matches_a_directly_integrated_body_axis() -> None:
    # Integrate the attitude matrix Ṙ = R[ω₂]× beside the dynamics, with no Euler angles:
    # its (3,3) entry is cos θ, and the whole matrix equals R_X(ψ)R_y(γ)R_z(φ) of (2.14).
    p = replace(paper_example(0.6, 0.08), r0_rad_s=0.5, phi0_rad=0.3, s0_rad=0.4)
    args = (p.a1, p.a2, p.c1, p.c2, p.a_rate, p.c_rate, 0.0, None)

    def rhs(t: float, z: NDArray[np.float64]) -> NDArray[np.float64]:
        y = np.concatenate([z[:4], np.zeros(6)])
        dy = coaxial_rhs(t, y, *args)
        w = z[[0, 1, 2]]
        R = z[4:].reshape(3, 3)
        skew = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
        return np.concatenate([dy[:4], (R @ skew).ravel()])

    R0 = _rot_x(p.psi0_rad) @ _rot_y(p.gamma0_rad) @ _rot_z(p.phi0_rad)
    z0 = np.concatenate([[p.p2_0, p.q2_0, p.r0_rad_s, p.sigma0_rad_s], R0.ravel()])
    sim = simulate_coaxial(p, n_samples=301)
    direct = solve_ivp(
        rhs,
        (0.0, p.burn_time_s),
        z0,
        method="DOP853",
        t_eval=sim.t_s,
        rtol=1e-11,
        atol=1e-13,
    )
    R = direct.y[4:].T.reshape(-1, 3, 3)
    theta_direct = np.arctan2(np.hypot(R[:, 0, 2], R[:, 1, 2]), R[:, 2, 2])
    np.testing.assert_allclose(sim.theta, theta_direct, atol=1e-8)
    for i in (0, 150, 300):
        expected = _rot_x(sim.psi[i]) @ _rot_y(sim.gamma[i]) @ _rot_z(sim.phi[i])
        np.testing.assert_allclose(R[i], expected, atol=1e-8)


def test_small_angle_form_3_8_is_close_to_exact_theta_for_small_angles() -> None:
    g = np.array([0.0, 1e-3, 0.01, 0.1])
    exact = nutation_angle(g, g)
    small = np.hypot(g, g)
    # θ and √(γ² + ψ²) differ at third order in the angles.
    assert np.all(np.abs(exact - small) <= small**3)
    assert abs(exact[-1] - small[-1]) > 1e-5
    assert nutation_angle(0.0, 0.0) == 0.0
    assert float(nutation_angle(1e-9, 0.0)) == pytest.approx(1e-9, rel=1e-12)


@pytest.mark.parametrize("delta_c", [0.05, 0.12, 0.17])
def test_points_on_the_line_4_10_give_exactly_the_constant_inertia_motion(
    delta_c: float,
) -> None:
    # With r₀ = 0 only C₁(t)/A₃(t) enters (2.15); on Δ_A = kΔ_C, k = A/C₁, the ratio is constant.
    base = paper_example()
    k = boundary_slope(base.a_total, base.c1)
    const = simulate_coaxial(base, n_samples=501)
    on_line = simulate_coaxial(paper_example(k * delta_c, delta_c), n_samples=501)
    off_line = simulate_coaxial(paper_example(k * delta_c, 0.5 * delta_c), n_samples=501)
    for name in ("p2", "q2", "gamma", "psi", "phi", "theta"):
        np.testing.assert_allclose(getattr(on_line, name), getattr(const, name), atol=2e-8)
    assert on_line.mean_theta2 == pytest.approx(const.mean_theta2, rel=1e-8)
    assert np.max(np.abs(off_line.theta - const.theta)) > 1e-2


def test_maximum_of_theta_is_located_between_samples() -> None:
    p = paper_example(0.5, 0.05)
    coarse = simulate_coaxial(p, n_samples=11)
    fine = simulate_coaxial(p, n_samples=20001)
    assert coarse.max_theta == pytest.approx(fine.max_theta, abs=1e-9)
    assert coarse.max_theta >= float(np.max(fine.theta)) - 1e-12
    assert coarse.max_theta - float(np.max(fine.theta)) < 1e-6
    assert fine.theta[0] == pytest.approx(nutation_angle(0.1, 0.1), rel=1e-15)


def test_n_samples_is_validated() -> None:
    with pytest.raises(ParameterValueError) as info:
        simulate_coaxial(paper_example(), n_samples=1)
    assert info.value.field == "n_samples"


def test_parameters_type_is_frozen() -> None:
    p = paper_example()
    assert isinstance(p, CoaxialParameters)
    with pytest.raises(AttributeError):
        p.a1 = 3.0  # type: ignore[misc]
