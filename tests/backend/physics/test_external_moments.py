"""External moments about Ox₁ in the averaged law (2.9) and in the full equations (1.1)–(1.2)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from spinlab.fitting.spin_decay import fit_interval
from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.dampers import FluidDamper, fluid_cavity_damper
from spinlab.physics.external_moments import (
    averaged_rate_with_moment,
    constant_moment_for_tau,
    external_moment,
    external_moment_from_si,
    fluid_with_moment_closed_form,
    linear_moment_for_tau,
    moment_alone_closed_form,
    required_external_moments,
)
from spinlab.physics.fluid_damper_motion import simulate_fluid
from spinlab.physics.revolution_means import revolution_means_of

LAM = 0.056
OMEGA0 = math.radians(0.067)
DAY = 86400.0
OMEGA_START = math.radians(0.42)
# (R₂₂ + R₃₃)/A of a cavity with 1/(εα) = 8.5 days, as in the Salyut-7 preset.
R_SUM = (4.0 - 3.0 * LAM) / (2.0 * OMEGA0**2 * (1.0 - LAM) * 8.5 * DAY)
T = np.linspace(0.0, 10 * DAY, 201)
PERIOD = 2 * math.pi / OMEGA0


def _averaged_ode(
    damper: FluidDamper | None, m: float, k: float, exact: bool, w0: float = OMEGA_START
) -> NDArray[np.float64]:
    moment = external_moment(m, k)
    sol = solve_ivp(
        lambda _t, y: [averaged_rate_with_moment(LAM, OMEGA0, damper, moment, y[0], exact)],
        (0.0, T[-1]),
        [w0],
        method="DOP853",
        t_eval=T,
        rtol=1e-12,
        atol=1e-16,
    )
    assert sol.success
    return np.asarray(sol.y[0])


@pytest.mark.parametrize(
    ("m", "k"),
    [(-8e-9, 0.0), (5e-9, 0.0), (0.0, 1.5e-6), (-4e-9, 1e-6), (1e-8, 2e-6)],
)
def test_moment_alone_closed_form_solves_the_averaged_law(m: float, k: float) -> None:
    expected = _averaged_ode(None, m, k, exact=True)
    got = moment_alone_closed_form(external_moment(m, k), OMEGA_START, T)
    np.testing.assert_allclose(got, expected, rtol=1e-10)
    if k == 0.0:
        # linear in t: Ω₀ + (M_c/A)t
        np.testing.assert_allclose(got, OMEGA_START + m * T, rtol=1e-15)


@pytest.mark.parametrize(("m", "k"), [(0.0, 0.0), (-5e-9, 0.0), (0.0, 1e-6), (8e-9, 5e-7)])
def test_fluid_31_with_moment_closed_form_solves_the_averaged_law(m: float, k: float) -> None:
    damper = FluidDamper(R_SUM)
    expected = _averaged_ode(damper, m, k, exact=False)
    got = fluid_with_moment_closed_form(
        LAM, OMEGA0, damper, external_moment(m, k), OMEGA_START, T, law="closed-form"
    )
    np.testing.assert_allclose(got, expected, rtol=1e-10)


@pytest.mark.parametrize("k", [0.0, 5e-7, 2e-6])
@pytest.mark.parametrize("w0_deg_s", [0.42, 1.5, -0.9])
def test_fluid_exact_average_with_linear_moment_is_the_bernoulli_solution(
    k: float, w0_deg_s: float
) -> None:
    # cos²β₀ kept: Ω̇ = −(εα + K)Ω + εαν²Ω³; at 1.5 deg/s cos²β₀ ≈ 0.9, so the cubic matters.
    damper = FluidDamper(R_SUM)
    w0 = math.radians(w0_deg_s)
    expected = _averaged_ode(damper, 0.0, k, exact=True, w0=w0)
    got = fluid_with_moment_closed_form(
        LAM, OMEGA0, damper, external_moment(0.0, k), w0, T, law="exact-average"
    )
    np.testing.assert_allclose(got, expected, rtol=1e-10)


def test_exact_average_with_a_constant_moment_has_no_closed_form() -> None:
    with pytest.raises(ParameterValueError) as info:
        fluid_with_moment_closed_form(
            LAM, OMEGA0, FluidDamper(R_SUM), external_moment(1e-13), OMEGA_START, T, "exact-average"
        )
    assert info.value.field == "law"


@pytest.mark.parametrize(("m", "k"), [(-8e-9, 0.0), (0.0, 1.5e-6), (6e-9, 1e-6)])
@pytest.mark.parametrize("asym", [0.0, 0.02])
def test_full_equations_with_the_moment_alone_follow_its_closed_form(
    m: float, k: float, asym: float
) -> None:
    # R = 0: the moment is the only non-gravitational one. For a symmetric body ω̇₁ = m₁/A
    # exactly; with the asymmetry εB the revolution means follow within O(εB/C) of the law.
    moment = external_moment(m, k)
    sim = simulate_fluid(
        LAM,
        OMEGA0,
        fluid_cavity_damper(np.zeros((3, 3))),
        6 * DAY,
        omega_initial_rad_s=OMEGA_START,
        epsilon_b_over_c=asym,
        moment=moment,
        n_samples=301,
    )
    assert sim.success
    law_mean = revolution_means_of(
        lambda t: moment_alone_closed_form(moment, OMEGA_START, t), sim.revolution_mid_s, PERIOD
    )
    rel = np.abs(sim.revolution_mean_omega1_rad_s / law_mean - 1.0)
    if asym == 0.0:
        np.testing.assert_allclose(
            sim.omega1_rad_s, moment_alone_closed_form(moment, OMEGA_START, sim.t_s), rtol=1e-9
        )
        assert np.max(rel) < 1e-9
    else:
        assert np.max(rel) < asym
    # the work of the moment is the energy it put in: h₀ + E_d − W is conserved
    assert sim.invariant_drift < 1e-8
    assert np.all(sim.dissipated == 0.0)
    assert abs(sim.external_work[-1]) > 0.01 * abs(sim.jacobi[0])


def test_full_equations_with_fluid_damper_and_linear_moment_follow_the_bernoulli_law() -> None:
    moment = external_moment(0.0, 4e-7)
    damper = fluid_cavity_damper(np.diag([0.2, 0.5, 0.5]) * R_SUM)
    sim = simulate_fluid(
        LAM, OMEGA0, damper, 6 * DAY, omega_initial_rad_s=OMEGA_START, moment=moment, n_samples=11
    )
    law = revolution_means_of(
        lambda t: fluid_with_moment_closed_form(
            LAM, OMEGA0, damper.averaged(), moment, OMEGA_START, t, "exact-average"
        ),
        sim.revolution_mid_s,
        PERIOD,
    )
    assert np.max(np.abs(sim.revolution_mean_omega1_rad_s / law - 1.0)) < 1e-5
    assert sim.invariant_drift < 1e-8


@pytest.mark.parametrize("tau_days", [5.9, 8.5, 10.0])
def test_linear_moment_for_tau_gives_that_tau_in_the_full_equations(tau_days: float) -> None:
    # §4's ruling, redone: a dissipative moment −kω₁ alone would need k/A = 1/τ
    # (1.96e-6 1/s for 5.9 days, 1.16e-6 1/s for 10 days). The fit (4.2) to ω₁ of the full
    # equations with that moment returns τ.
    tau = tau_days * DAY
    k = linear_moment_for_tau(tau)
    assert k == pytest.approx(1.0 / tau, rel=1e-15)
    sim = simulate_fluid(
        LAM,
        OMEGA0,
        fluid_cavity_damper(np.zeros((3, 3))),
        6 * DAY,
        omega_initial_rad_s=OMEGA_START,
        moment=external_moment(0.0, k),
        n_samples=7,
    )
    fit = fit_interval(sim.t_s, sim.omega1_rad_s)
    assert fit.tau_s == pytest.approx(tau, rel=1e-7)


@pytest.mark.parametrize("tau_days", [5.9, 10.0])
@pytest.mark.parametrize("interval_days", [1e-3, 6.0, 9.0])
def test_constant_moment_for_tau_removes_the_same_spin_over_the_interval(
    tau_days: float, interval_days: float
) -> None:
    tau, interval = tau_days * DAY, interval_days * DAY
    m = constant_moment_for_tau(tau, OMEGA_START, interval)
    assert m < 0.0
    end = moment_alone_closed_form(external_moment(m), OMEGA_START, [interval])[0]
    assert end == pytest.approx(OMEGA_START * math.exp(-interval / tau), rel=1e-12)
    if interval_days < 1.0:
        # a short interval: the initial slope −Ω₀/τ of the exponential law
        assert m == pytest.approx(-OMEGA_START / tau, rel=1e-3)


def test_required_moments_in_si_units() -> None:
    # With an assumed axial moment A = 2e5 kg·m² (an illustration; the paper gives no A), the
    # 5.92-day decay of interval 1 (0.42 deg/s over 6 days) needs k = 0.39 N·m·s or a constant
    # braking moment of 1.8e-3 N·m.
    req = required_external_moments(5.92 * DAY, OMEGA_START, 6 * DAY, a_kg_m2=2e5)
    assert req.linear_over_a_per_s == pytest.approx(1.0 / (5.92 * DAY), rel=1e-15)
    assert req.linear_n_m_s == pytest.approx(2e5 / (5.92 * DAY), rel=1e-15)
    assert req.constant_n_m == pytest.approx(req.constant_over_a_rad_s2 * 2e5, rel=1e-15)
    assert req.linear_n_m_s == pytest.approx(0.391, rel=1e-3)
    assert req.constant_n_m == pytest.approx(-1.8017e-3, rel=1e-4)
    assert required_external_moments(5.92 * DAY, OMEGA_START, 6 * DAY).constant_n_m is None


def test_moment_from_si_units_is_divided_by_the_axial_moment() -> None:
    moment = external_moment_from_si(-2.0e-3, 0.5, 2e5)
    assert moment.constant_over_a_rad_s2 == pytest.approx(-1e-8, rel=1e-15)
    assert moment.linear_over_a_per_s == pytest.approx(2.5e-6, rel=1e-15)
    assert moment.averaged(0.01) == pytest.approx(-1e-8 - 2.5e-8, rel=1e-15)


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: external_moment(0.0, -1e-6), "linear_over_a_per_s"),
        (lambda: external_moment(math.inf, 0.0), "constant_over_a_rad_s2"),
        (lambda: external_moment_from_si(1.0, 1.0, 0.0), "a_kg_m2"),
        (lambda: linear_moment_for_tau(0.0), "tau_s"),
        (lambda: constant_moment_for_tau(DAY, OMEGA_START, -1.0), "interval_s"),
        (lambda: moment_alone_closed_form(external_moment(1.0), OMEGA_START, [-1.0]), "t_s"),
    ],
)
def test_impossible_inputs_are_rejected(call: object, field: str) -> None:
    with pytest.raises(ParameterValueError) as info:
        call()  # type: ignore[operator]
    assert info.value.field == field
