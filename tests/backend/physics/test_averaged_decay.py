"""Averaged decay laws (2.8)/(2.9), (3.1), (3.3): each closed form against its ODE."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.averaged_decay import (
    FlywheelCoefficients,
    averaged_rate,
    closed_form_34,
    decay_law,
    fluid_alpha_per_s,
    fluid_exact_closed_form,
    flywheel_coefficients,
    kappa2_zero_exponential,
    large_omega_35,
    rate_33,
    small_omega_power_law,
    synchronous_limit_s,
)
from spinlab.physics.dampers import fluid_damper, flywheel_damper
from spinlab.physics.resonances import largest_resonance

LAM = 0.056
OMEGA0 = math.radians(0.067)
DAY = 86400.0
FLYWHEEL = flywheel_damper(0.02, 0.008, 2e-5, (0.0, 0.6, 0.8))
FLUID = fluid_damper(1.7)  # (R₂₂ + R₃₃)/A in s: τ ≈ 10 days


def _integrate(rate: Callable[[float], float], w0: float, t: np.ndarray) -> np.ndarray:
    sol = solve_ivp(
        lambda _t, y: [rate(y[0])],
        (0.0, t[-1]),
        [w0],
        method="DOP853",
        t_eval=t,
        rtol=1e-12,
        atol=1e-16 * abs(w0),
    )
    assert sol.success
    return sol.y[0]


@pytest.mark.parametrize("sign", [1.0, -1.0])
@pytest.mark.parametrize("kappa2", [2e-5, 0.0, 1e-3])
def test_closed_form_34_solves_33(sign: float, kappa2: float) -> None:
    d = flywheel_damper(0.02, 0.008, kappa2, (0.0, 0.6, 0.8))
    coef = flywheel_coefficients(LAM, OMEGA0, d)
    w0 = sign * math.radians(0.42)
    t = np.linspace(0.0, 60 * DAY, 61)
    ref = _integrate(lambda w: rate_33(coef, w), w0, t)
    np.testing.assert_allclose(closed_form_34(coef, w0, t), ref, rtol=1e-9)


def test_33_is_the_flywheel_average_with_cos2_dropped() -> None:
    # a, b, c of (3.3) with c = √κ₂(4 − 3λ)/(4(1 − λ)) (ERRATA) reproduce εQ₁ at cos²β₀ = 1.
    coef = flywheel_coefficients(LAM, OMEGA0, FLYWHEEL)
    for w in np.radians([0.05, 0.2, 0.42, 1.0]):
        assert rate_33(coef, w) == pytest.approx(
            averaged_rate(LAM, OMEGA0, FLYWHEEL, w, exact_cos2=False), rel=1e-13
        )


def _coef(a: float, b: float, c: float, eps: float = 0.02) -> FlywheelCoefficients:
    return FlywheelCoefficients(a=a, b=b, c=c, eps=eps)


def test_large_omega_35_solves_its_ode_and_is_the_limit_of_34() -> None:
    coef = _coef(a=1e-9, b=1e-5, c=1e-5)
    w0 = 1e-2
    t = np.linspace(0.0, 0.45 * w0**2 / (2 * coef.eps * coef.a), 50)
    ref = _integrate(lambda w: -coef.eps * coef.a / w, w0, t)
    np.testing.assert_allclose(large_omega_35(coef, w0, t), ref, rtol=1e-10)
    # |Ω| ≫ max(b, c): (3.4) and (3.5) agree to O((b/Ω)², (c/Ω)²)
    np.testing.assert_allclose(closed_form_34(coef, w0, t), large_omega_35(coef, w0, t), rtol=1e-5)


def test_small_omega_power_law_solves_its_ode_and_is_the_limit_of_34() -> None:
    coef = _coef(a=1e-9, b=1e-2, c=1e-1)
    w0 = 1e-4  # ≪ min(c, c²/b) = 0.1
    t = np.linspace(0.0, 3.0 * coef.c**4 / (2 * coef.eps * coef.a * w0**2), 40)
    ref = _integrate(lambda w: -coef.eps * coef.a * w**3 / coef.c**4, w0, t)
    np.testing.assert_allclose(small_omega_power_law(coef, w0, t), ref, rtol=1e-10)
    np.testing.assert_allclose(
        closed_form_34(coef, w0, t), small_omega_power_law(coef, w0, t), rtol=1e-3
    )


def test_kappa2_zero_exponential_solves_its_ode_and_is_the_limit_of_34() -> None:
    coef = _coef(a=1e-9, b=1e-1, c=0.0)
    w0 = 1e-4  # ≪ b
    t = np.linspace(0.0, 3.0 * coef.b**2 / (coef.eps * coef.a), 40)
    ref = _integrate(lambda w: -coef.eps * coef.a * w / coef.b**2, w0, t)
    np.testing.assert_allclose(kappa2_zero_exponential(coef, w0, t), ref, rtol=1e-10)
    np.testing.assert_allclose(
        closed_form_34(coef, w0, t), kappa2_zero_exponential(coef, w0, t), rtol=1e-5
    )


def test_small_omega_power_law_needs_a_spring() -> None:
    with pytest.raises(ParameterValueError) as info:
        small_omega_power_law(_coef(1e-9, 1e-2, 0.0), 1e-3, [0.0, 1.0])
    assert info.value.field == "kappa2_per_s2"


def test_fluid_exponential_31_solves_its_ode() -> None:
    ea = fluid_alpha_per_s(LAM, OMEGA0, FLUID)
    w0 = math.radians(0.4)
    t = np.linspace(0.0, 20 * DAY, 21)
    law = decay_law(LAM, OMEGA0, FLUID, w0, t, law="closed-form")
    np.testing.assert_allclose(law.omega_rad_s, _integrate(lambda w: -ea * w, w0, t), rtol=1e-10)
    np.testing.assert_allclose(law.tau_local_s, 1.0 / ea, rtol=1e-12)
    # α of (3.1) is the exact average with cos²β₀ set to 1
    assert averaged_rate(LAM, OMEGA0, FLUID, w0, exact_cos2=False) == pytest.approx(
        -ea * w0, rel=1e-13
    )


@pytest.mark.parametrize("w0_deg", [0.4, -2.0])
def test_fluid_exact_average_closed_form_solves_its_ode(w0_deg: float) -> None:
    w0 = math.radians(w0_deg)
    t = np.linspace(0.0, 20 * DAY, 21)
    ref = _integrate(lambda w: averaged_rate(LAM, OMEGA0, FLUID, w), w0, t)
    np.testing.assert_allclose(fluid_exact_closed_form(LAM, OMEGA0, FLUID, w0, t), ref, rtol=1e-10)


def test_flywheel_exact_average_law_and_local_tau() -> None:
    w0 = math.radians(0.42)
    t = np.linspace(0.0, 10 * DAY, 41)
    law = decay_law(LAM, OMEGA0, FLYWHEEL, w0, t, law="exact-average")
    assert law.success
    ref = solve_ivp(
        lambda _t, y: [averaged_rate(LAM, OMEGA0, FLYWHEEL, y[0])],
        (0, t[-1]),
        [w0],
        method="LSODA",
        t_eval=t,
        rtol=1e-12,
        atol=1e-18,
    )
    np.testing.assert_allclose(law.omega_rad_s, ref.y[0], rtol=1e-8)
    rates = np.array([averaged_rate(LAM, OMEGA0, FLYWHEEL, w) for w in law.omega_rad_s])
    np.testing.assert_allclose(law.tau_local_s, -law.omega_rad_s / rates, rtol=1e-12)
    # cos²β₀ < 1 slows the decay: the exact average stays above the closed form (3.4)
    closed = decay_law(LAM, OMEGA0, FLYWHEEL, w0, t, law="closed-form")
    assert np.all(law.omega_rad_s[1:] > closed.omega_rad_s[1:])
    assert np.max(np.abs(law.omega_rad_s / closed.omega_rad_s - 1)) < 0.02


def test_synchronous_limit_is_when_the_average_reaches_the_largest_resonance() -> None:
    w0 = math.radians(0.42)
    w_res = largest_resonance(LAM, OMEGA0).omega_rad_s
    limit = synchronous_limit_s(LAM, OMEGA0, FLYWHEEL, w0)

    def hit(_t: float, y: np.ndarray) -> float:
        return y[0] - w_res

    hit.terminal = True  # type: ignore[attr-defined]
    sol = solve_ivp(
        lambda _t, y: [averaged_rate(LAM, OMEGA0, FLYWHEEL, y[0])],
        (0, 100 * DAY),
        [w0],
        method="DOP853",
        events=hit,
        rtol=1e-12,
        atol=1e-18,
    )
    assert limit == pytest.approx(sol.t_events[0][0], rel=1e-7)
    assert synchronous_limit_s(LAM, OMEGA0, FLYWHEEL, 0.9 * w_res) == 0.0
    no_friction = flywheel_damper(0.02, 0.0, 2e-5, (0.0, 0.6, 0.8))
    assert synchronous_limit_s(LAM, OMEGA0, no_friction, w0) == math.inf


def test_decay_law_rejects_bad_inputs() -> None:
    with pytest.raises(ParameterValueError) as info:
        decay_law(LAM, OMEGA0, FLUID, math.radians(0.4), [0.0, 1.0], law="exponential")
    assert info.value.field == "law"
    with pytest.raises(ParameterValueError) as info:
        decay_law(LAM, OMEGA0, FLUID, 100 * OMEGA0, [0.0, 1.0])
    assert info.value.field == "omega_initial_rad_s"
    with pytest.raises(ParameterValueError) as info:
        decay_law(LAM, OMEGA0, FLUID, math.radians(0.4), [1.0, 0.0])
    assert info.value.field == "t_s"
