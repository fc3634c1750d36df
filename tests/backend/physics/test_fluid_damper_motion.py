"""Full equations (1.1)–(1.2) with the viscous-fluid damper m = Rω̈ + ω×(Rω̇) of §3, example 1."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import NDArray

from spinlab.fitting.orientation_comparison import compare_with_averaged
from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.averaged_decay import (
    averaged_rate,
    fluid_alpha_per_s,
    fluid_exact_closed_form,
)
from spinlab.physics.conical_precession import conical_precession
from spinlab.physics.dampers import (
    fluid_cavity_damper,
    fluid_cavity_damper_from_tensor,
    flywheel_damper,
)
from spinlab.physics.external_moments import external_moment
from spinlab.physics.fluid_damper_motion import (
    fluid_rhs,
    pack_fluid_parameters,
    simulate_fluid,
)
from spinlab.physics.revolution_means import revolution_means_of
from spinlab.physics.satellite_motion import pack_parameters, satellite_rhs

LAM = 0.056
OMEGA0 = math.radians(0.067)
DAY = 86400.0
# "Paper-like parameters": the Salyut-7 / Kosmos-1686 complex of §4 (λ = 0.056,
# ω₀ = 0.067 deg/s) after a spin-up to Ω(0) = 0.45 deg/s, with the cavity whose averaged law
# (3.1) has 1/(εα) = 8.5 days, the paper's mean τ: (R₂₂ + R₃₃)/A = (4 − 3λ)/(2ω₀²(1 − λ)τ).
OMEGA_START = math.radians(0.45)
TAU = 8.5 * DAY
R_SUM = (4.0 - 3.0 * LAM) / (2.0 * OMEGA0**2 * (1.0 - LAM) * TAU)
# A full tensor with off-diagonal entries and R₂₂ ≠ R₃₃ (R₂₂ + R₃₃ = R_SUM), positive definite.
R_FULL = R_SUM * np.array([[0.4, 0.1, -0.05], [0.1, 0.6, 0.05], [-0.05, 0.05, 0.4]])
# The printed check values: ω₁ in deg/s at days 1, 4 and 8 of the exact averaged law.
CHECK_DAYS = (1.0, 4.0, 8.0)
CHECK_OMEGA1_DEG_S = (0.400459, 0.281915, 0.176297)


def _eps(r_sum: float) -> float:
    """The small parameter of the damper: (R₂₂ + R₃₃)/A times the spin rate P₀(Ω(0))."""
    return r_sum * conical_precession(LAM, OMEGA0, OMEGA_START).p0_rad_s


def _random_states(n: int, seed: int) -> list[NDArray[np.float64]]:
    rng = np.random.default_rng(seed)
    return [
        np.concatenate([rng.uniform(-1, 1, 3) * [3, 0.5, 0.5], rng.uniform(-1, 1, 3) * 1e-2])
        for _ in range(n)
    ]


def _rhs(y6: NDArray[np.float64], p: NDArray[np.float64]) -> NDArray[np.float64]:
    out = np.empty(9)
    fluid_rhs.py_func(0.0, np.concatenate([y6, [0.0, 0.0, 0.0]]), p, out)
    return out


def test_averaged_law_reproduces_the_check_values_and_the_paper_like_tau() -> None:
    damper = fluid_cavity_damper(np.diag([0.0, 0.5, 0.5]) * R_SUM).averaged()
    assert 1.0 / fluid_alpha_per_s(LAM, OMEGA0, damper) == pytest.approx(TAU, rel=1e-14)
    t = np.array(CHECK_DAYS) * DAY
    omega = fluid_exact_closed_form(LAM, OMEGA0, damper, OMEGA_START, t)
    np.testing.assert_allclose(np.degrees(omega), CHECK_OMEGA1_DEG_S, atol=1e-6)


@pytest.mark.parametrize("asym", [0.0, 0.03])
def test_zero_tensor_gives_exactly_the_rigid_body_right_hand_side(asym: float) -> None:
    # R = 0: the moment vanishes identically and the kernel is the flywheel kernel at ε = 0.
    p = pack_fluid_parameters(LAM, OMEGA0, fluid_cavity_damper(np.zeros((3, 3))), asym)
    pf = pack_parameters(LAM, OMEGA0, flywheel_damper(0.0, 0.01, 1e-5, (0, 0.6, 0.8)), asym)
    for y6 in _random_states(8, seed=5):
        out = _rhs(y6, p)
        out_f = np.empty(10)
        satellite_rhs.py_func(0.0, np.concatenate([y6, [0.0] * 4]), pf, out_f)
        assert np.array_equal(out[:6], out_f[:6])
        assert out[6] == 0.0 and out[7] == 0.0


def test_zero_tensor_simulation_is_the_conical_precession() -> None:
    sim = simulate_fluid(
        LAM,
        OMEGA0,
        fluid_cavity_damper(np.zeros((3, 3))),
        2 * DAY,
        omega_initial_rad_s=OMEGA_START,
        gamma0_rad=0.4,
        n_samples=201,
    )
    assert sim.success
    ref = conical_precession(LAM, OMEGA0, OMEGA_START, gamma0_rad=0.4).state(sim.t_s)
    assert np.all(sim.dissipated == 0.0) and np.all(sim.external_work == 0.0)
    np.testing.assert_allclose(sim.omega1_rad_s, OMEGA_START, rtol=1e-10)
    np.testing.assert_allclose(sim.beta_rad, ref[2], atol=1e-9)
    np.testing.assert_allclose(sim.gamma_rad, ref[0], rtol=1e-9)
    np.testing.assert_allclose(sim.omega2_rad_s, ref[4], atol=1e-7 * OMEGA0)
    assert sim.invariant_drift < 1e-9


def test_moment_uses_the_rigid_body_second_derivative() -> None:
    # b of the kernel is d²ω/dt² along the m = 0 equations: compare m = Rb + ω×(Ra) with a
    # central difference of the rigid right-hand side along its own flow.
    p0 = pack_fluid_parameters(LAM, OMEGA0, fluid_cavity_damper(np.zeros((3, 3))), 0.02)
    r = np.array([[0.3, 0.1, -0.05], [0.1, 0.5, 0.02], [-0.05, 0.02, 0.4]])
    pr = pack_fluid_parameters(LAM, OMEGA0, fluid_cavity_damper(r), 0.02)
    inertia = np.array([1.0, 1.02 / LAM, 1.0 / LAM])
    for y6 in _random_states(5, seed=11):
        f = _rhs(y6, p0)[:6]
        h = 1e-3
        second = (_rhs(y6 + h * f, p0)[:6] - _rhs(y6 - h * f, p0)[:6]) / (2 * h)
        m_expected = r @ second[3:6] + np.cross(y6[3:6], r @ f[3:6])
        m_kernel = (_rhs(y6, pr)[3:6] - f[3:6]) * inertia
        np.testing.assert_allclose(
            m_kernel, m_expected, rtol=1e-6, atol=1e-12 * np.abs(m_expected).max()
        )


@pytest.mark.parametrize(
    "r",
    [
        np.diag([0.0, 1.0, 1.0]),
        np.diag([5.0, 0.3, 1.7]),
        np.array([[0.4, 0.1, -0.05], [0.1, 0.6, 0.05], [-0.05, 0.05, 0.4]]),
        np.array([[2.0, 0.9, 0.8], [0.9, 0.5, 0.0], [0.8, 0.0, 0.7]]),
    ],
)
@pytest.mark.parametrize("omega_deg_s", [0.2, 0.45, -0.3])
def test_average_of_the_moment_on_the_precession_is_the_shortcut_of_3_1(
    r: NDArray[np.float64], omega_deg_s: float
) -> None:
    # ⟨ω̇₁⟩ over γ along (2.3) = ⟨m₁⟩/A = −½ω₀²((R₂₂ + R₃₃)/A)P₀cos²β₀: only R₂₂ + R₃₃ enters,
    # the rest of the tensor (R₁₁ and the off-diagonal entries) averages out.
    eig = float(np.min(np.linalg.eigvalsh(r)))
    if eig < 0:
        r = r + (1e-3 - eig) * np.eye(3)
    damper = fluid_cavity_damper(r)
    p = pack_fluid_parameters(LAM, OMEGA0, damper)
    omega = math.radians(omega_deg_s)
    gammas = np.linspace(0.0, 2 * math.pi, 64, endpoint=False)
    rates = [
        _rhs(conical_precession(LAM, OMEGA0, omega, g).state([0.0])[:, 0], p)[3] for g in gammas
    ]
    expected = averaged_rate(LAM, OMEGA0, damper.averaged(), omega)
    assert float(np.mean(rates)) == pytest.approx(expected, rel=1e-12)


def _revolution_deviation(
    r: NDArray[np.float64], days: float
) -> tuple[float, NDArray[np.float64], float]:
    """Largest |mean of ω₁ over a revolution / mean of the averaged law over it − 1|, and the
    per-revolution trend interpolated to the check days, and the largest deviation from the
    exponential (3.1) itself (cos²β₀ ≈ 1)."""
    damper = fluid_cavity_damper(r)
    # a revolution beyond the last check day, so that it lies between two mid-times
    sim = simulate_fluid(
        LAM, OMEGA0, damper, (days + 0.1) * DAY, omega_initial_rad_s=OMEGA_START, n_samples=11
    )
    assert sim.success
    law = revolution_means_of(
        lambda t: fluid_exact_closed_form(LAM, OMEGA0, damper.averaged(), OMEGA_START, t),
        sim.revolution_mid_s,
        2 * math.pi / OMEGA0,
    )
    dev = float(np.max(np.abs(sim.revolution_mean_omega1_rad_s / law - 1.0)))
    ea = fluid_alpha_per_s(LAM, OMEGA0, damper.averaged())
    law_31 = revolution_means_of(
        lambda t: OMEGA_START * np.exp(-ea * t), sim.revolution_mid_s, 2 * math.pi / OMEGA0
    )
    dev_31 = float(np.max(np.abs(sim.revolution_mean_omega1_rad_s / law_31 - 1.0)))
    scale = days / CHECK_DAYS[-1]
    trend = np.interp(
        np.array(CHECK_DAYS) * scale * DAY, sim.revolution_mid_s, sim.revolution_mean_omega1_rad_s
    )
    return dev, trend, dev_31


@pytest.mark.parametrize(
    ("r", "bound"),
    [(np.diag([0.0, 0.5, 0.5]) * R_SUM, 1e-6), (R_FULL, 5e-4)],
    ids=["R22=R33", "full-tensor"],
)
def test_trend_follows_the_averaged_law_3_1_within_order_epsilon(
    r: NDArray[np.float64], bound: float
) -> None:
    # 8 days ≈ one decay time 1/(εα) = 8.5 d: the O(ε) accuracy of (2.8) over t ~ ε⁻¹, here
    # with ε = ((R₂₂ + R₃₃)/A)·P₀ ≈ 0.016. Measured: the revolution means deviate from those of
    # the averaged law by at most 6.6e-8 (R₂₂ = R₃₃: the moment's ω₁ part does not oscillate)
    # and 1.5e-4 (full tensor); at days 1, 4, 8 the interpolated trend is 0.400462, 0.281917,
    # 0.176298 and 0.400411, 0.281883, 0.176274 deg/s against 0.400459, 0.281915, 0.176297
    # (linear interpolation between mid-times adds the law's curvature, ~7e-6).
    eps = _eps(R_SUM)
    assert 0.01 < eps < 0.02
    dev, trend, dev_31 = _revolution_deviation(r, CHECK_DAYS[-1])
    assert dev < min(eps, bound)
    # (3.1) drops cos²β₀ (≥ 0.99 from 0.45 deg/s down): 0.41 % off the full trend, also O(ε)
    assert dev_31 < eps
    np.testing.assert_allclose(np.degrees(trend), CHECK_OMEGA1_DEG_S, rtol=min(eps, 5e-4))


@pytest.mark.parametrize(
    ("r", "lo", "hi"),
    [(np.diag([0.0, 0.5, 0.5]) * R_SUM, 0.15, 0.35), (R_FULL, 0.35, 0.65)],
    ids=["R22=R33:eps^2", "full-tensor:eps"],
)
def test_deviation_from_the_averaged_law_scales_with_epsilon(
    r: NDArray[np.float64], lo: float, hi: float
) -> None:
    # Halving R (and doubling the time, so that Ω covers the same range): the full tensor's
    # deviation halves (O(ε), ratio 0.50 measured), that of R₂₂ = R₃₃ quarters (O(ε²), 0.26).
    dev_half, _, _ = _revolution_deviation(0.5 * r, 2 * CHECK_DAYS[-1])
    dev, _, _ = _revolution_deviation(r, CHECK_DAYS[-1])
    assert lo < dev_half / dev < hi


def test_jacobi_integral_plus_dissipated_energy_is_conserved() -> None:
    # Off the precession, with asymmetry and the full tensor: h₀ + E_d stays constant while the
    # fluid takes out a substantial part of the energy.
    y0 = conical_precession(LAM, OMEGA0, OMEGA_START).state([0.0])[:, 0]
    y0 = y0 + np.array([0.1, 0.02, -0.01, 1e-4, -2e-4, 1e-4])
    sim = simulate_fluid(
        LAM,
        OMEGA0,
        fluid_cavity_damper(R_FULL),
        3 * DAY,
        state0=y0,
        epsilon_b_over_c=0.02,
        n_samples=601,
    )
    assert sim.success
    lost = sim.jacobi[0] - sim.jacobi[-1]
    assert lost > 0.2 * abs(sim.jacobi[0])
    assert sim.dissipated[-1] == pytest.approx(lost, rel=1e-6)
    np.testing.assert_allclose(
        sim.jacobi + sim.dissipated, sim.jacobi[0], rtol=0, atol=3e-9 * abs(sim.jacobi[0])
    )
    assert sim.invariant_drift < 3e-9


def test_tensor_in_si_units_is_divided_by_the_axial_moment() -> None:
    a = 2.0e5
    d = fluid_cavity_damper_from_tensor(R_FULL * a, a)
    np.testing.assert_allclose(d.matrix, R_FULL, rtol=1e-15)
    assert d.averaged().r22_plus_r33_over_a_s == pytest.approx(R_SUM, rel=1e-14)


@pytest.mark.parametrize(
    ("r", "reason"),
    [
        (np.diag([1.0, -0.1, 1.0]), "positive semi-definite"),
        (np.array([[1.0, 0.2, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]), "symmetric"),
        (np.ones((2, 2)), "shape"),
        (np.diag([1.0, math.nan, 1.0]), "finite"),
        ("R", "3×3"),
    ],
)
def test_impossible_tensors_are_rejected(r: object, reason: str) -> None:
    with pytest.raises(ParameterValueError, match=reason) as info:
        fluid_cavity_damper(r)  # type: ignore[arg-type]
    assert info.value.field == "r_over_a_s"


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"lam": 1.2}, "lam"),
        ({"duration_s": 0.0}, "duration_s"),
        ({"omega_initial_rad_s": 100 * OMEGA0}, "omega_rad_s"),
        ({"state0": [0.0] * 6}, "omega_initial_rad_s"),
        ({"omega_initial_rad_s": None, "state0": [0.0] * 8}, "state0"),
        ({"rtol": 1.0}, "rtol"),
        ({"n_samples": 0}, "n_samples"),
        ({"epsilon_b_over_c": -0.6}, "epsilon_b_over_c"),
    ],
)
def test_simulate_fluid_rejects_impossible_inputs(kwargs: dict[str, object], field: str) -> None:
    args: dict[str, object] = {
        "lam": LAM,
        "omega0_rad_s": OMEGA0,
        "damper": fluid_cavity_damper(R_FULL),
        "duration_s": DAY,
        "omega_initial_rad_s": OMEGA_START,
    }
    args.update(kwargs)
    with pytest.raises(ParameterValueError) as info:
        simulate_fluid(**args)  # type: ignore[arg-type]
    assert info.value.field == field


@pytest.mark.parametrize("k_over_a", [0.0, 4e-7])
def test_comparison_with_the_averaged_law_and_the_fitted_tau(k_over_a: float) -> None:
    # The fit (4.2) to ω₁ of the full equations finds the τ of the exact average (cos²β₀
    # lengthens it by about 1 % at 0.45 deg/s over 1/(εα) = 8.5 days); a dissipative external
    # moment −kω₁ adds k/A to the rate: 1/(εα + k/A) = 7.07 days for k/A = 4e-7 1/s.
    moment = external_moment(0.0, k_over_a)
    sim = simulate_fluid(
        LAM,
        OMEGA0,
        fluid_cavity_damper(R_FULL),
        9 * DAY,
        omega_initial_rad_s=OMEGA_START,
        moment=moment,
        n_samples=901,
    )
    cmp = compare_with_averaged(sim)
    assert cmp.tau_exponential_s is not None
    assert cmp.tau_exponential_s == pytest.approx(1.0 / (1.0 / TAU + k_over_a), rel=1e-12)
    assert cmp.tau_fit_s == pytest.approx(cmp.tau_fit_averaged_s, rel=1e-3)
    assert cmp.tau_fit_s == pytest.approx(cmp.tau_exponential_s, rel=0.02)
    assert cmp.max_relative_deviation < _eps(R_SUM)
    np.testing.assert_allclose(cmp.tau_local_s[0], cmp.tau_exponential_s, rtol=1e-12)
    np.testing.assert_allclose(cmp.residual_rad_s, cmp.trend_rad_s - cmp.averaged_rad_s)
    # (3.1) drops cos²β₀ ≥ 0.99 in the domain: within 1 % of the exact average
    assert np.max(np.abs(cmp.closed_form_rad_s / cmp.averaged_rad_s - 1.0)) < 0.01


def test_reduction_to_the_rigid_body_derivatives_is_exact_to_second_order_in_r() -> None:
    # The implicit part of m: with the true ω̇ of Iω̇ = Ia + Rb + ω×(Rω̇) (a 3×3 linear system)
    # instead of the rigid a, m changes by ω×(R(ω̇ − a)) = O(R²): halving R quarters it, while
    # m itself only halves. This is the order the module neglects, the order of the model.
    p0 = pack_fluid_parameters(LAM, OMEGA0, fluid_cavity_damper(np.zeros((3, 3))), 0.02)
    inertia = np.diag([1.0, 1.02 / LAM, 1.0 / LAM])
    for y6 in _random_states(4, seed=23):
        f = _rhs(y6, p0)[:6]
        h = 1e-3
        b = ((_rhs(y6 + h * f, p0)[:6] - _rhs(y6 - h * f, p0)[:6]) / (2 * h))[3:6]
        a = f[3:6]
        w = y6[3:6]
        cross = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
        diffs, moments = [], []
        for scale in (1.0, 0.5):
            r = scale * R_FULL
            m_reduced = r @ b + np.cross(w, r @ a)
            w_dot = np.linalg.solve(inertia - cross @ r, inertia @ a + r @ b)
            m_implicit = r @ b + np.cross(w, r @ w_dot)
            diffs.append(np.linalg.norm(m_implicit - m_reduced))
            moments.append(np.linalg.norm(m_reduced))
        assert diffs[0] / diffs[1] == pytest.approx(4.0, rel=0.02)
        assert moments[0] / moments[1] == pytest.approx(2.0, rel=1e-12)
        # relative size ~ |R/A|·|ω| ≈ 0.02 for these states (rates up to 1e-2 rad/s)
        assert diffs[0] < 2.0 * np.linalg.norm(R_FULL, 2) * np.linalg.norm(w) * moments[0]
