"""Round trips of damper identification: simulate with a known damper, fit (4.2), identify.

Both dampers are simulated with the full equations (1.1)–(1.2) — the flywheel and the fluid
cavity with Chernousko's tensor R — and ω₁ reduced to per-revolution means, the slow trend the
averaged theory describes; the fluid damper also through the averaged law (3.1) and its exact
average, with measurement noise.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import NDArray

from spinlab.fitting.damper_fit import identify_damper_from_fit
from spinlab.fitting.spin_decay import IntervalFit, fit_interval
from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.averaged_decay import decay_law
from spinlab.physics.damper_identification import identify_damper
from spinlab.physics.dampers import (
    FlywheelDamper,
    fluid_cavity_damper,
    fluid_damper,
    flywheel_damper,
)
from spinlab.physics.fluid_damper_motion import simulate_fluid
from spinlab.physics.satellite_motion import simulate

LAM = 0.056
OMEGA0 = math.radians(0.067)
DEG = math.pi / 180.0
DAY = 86_400.0
SIGMA = 0.005 * DEG
AXIS = (0.0, 0.6, 0.8)


def _inside(value: float, interval: tuple[float | None, float | None]) -> bool:
    lo, hi = interval
    return (lo is None or lo <= value) and (hi is None or value <= hi)


def _fitted_range(fit: IntervalFit) -> tuple[float, float]:
    ends = np.abs(fit.fitted_rad_s[[0, -1]])
    return float(ends.min()), float(ends.max())


@pytest.mark.parametrize("r_true", [1.0, 2.0, 4.0])
def test_fluid_damper_is_recovered_exactly_from_noise_free_31(r_true: float) -> None:
    """(3.1) is exponential: the fit of daily samples gives τ = 1/(εα) exactly, and the
    identified R is the true one to 1e-8, inside the interval that the measurement sigma
    0.005 deg/s gives."""
    t = np.arange(0.0, 9.0) * DAY
    damper = fluid_damper(r_true)
    omega = decay_law(LAM, OMEGA0, damper, 0.44 * DEG, t, law="closed-form").omega_rad_s
    fit = fit_interval(t, omega, sigma_rad_s=SIGMA)
    result = identify_damper(
        damper,
        "r22_plus_r33_over_a_s",
        fit.tau_s,
        fit.tau_ci95_s,
        LAM,
        OMEGA0,
        _fitted_range(fit),
        law="closed-form",
    )
    (solution,) = result.solutions
    assert solution.value == pytest.approx(r_true, rel=1e-8)
    lo, hi = solution.interval
    assert lo is not None and hi is not None and lo < r_true < hi


def test_fluid_identification_covers_the_truth_as_often_as_the_interval_of_tau() -> None:
    """Daily measurements with noise 0.005 deg/s (the paper's accuracy), 40 seeds: the interval
    of R is the image of the 95 % interval of τ, so it covers the true R exactly when the
    interval of τ covers the true τ — here 39 times of 40."""
    t = np.arange(0.0, 9.0) * DAY
    damper = fluid_damper(2.0)
    clean = decay_law(LAM, OMEGA0, damper, 0.44 * DEG, t, law="closed-form").omega_rad_s
    tau_true = 1.0 / (2.0 * OMEGA0**2 * 2.0 * (1.0 - LAM) / (4.0 - 3.0 * LAM))
    covered = 0
    for seed in range(40):
        rng = np.random.default_rng(seed)
        fit = fit_interval(t, clean + rng.normal(0.0, SIGMA, t.size), sigma_rad_s=SIGMA)
        result = identify_damper(
            damper,
            "r22_plus_r33_over_a_s",
            fit.tau_s,
            fit.tau_ci95_s,
            LAM,
            OMEGA0,
            _fitted_range(fit),
            law="closed-form",
        )
        (solution,) = result.solutions
        assert _inside(2.0, solution.interval) == _inside(tau_true, fit.tau_ci95_s)
        covered += _inside(2.0, solution.interval)
    assert covered == 39


def test_fluid_exact_average_is_recovered_by_the_refinement() -> None:
    """With cos²β₀ kept the decay is not quite exponential (cos²β₀ = 0.992 at 0.44 deg/s); the
    closed-form inversion is then off by ~1e-4 and the refinement against the fitted law
    recovers R to 1e-6."""
    t = np.arange(0.0, 9.0) * DAY
    damper = fluid_damper(2.0)
    omega = decay_law(LAM, OMEGA0, damper, 0.44 * DEG, t).omega_rad_s
    fit = fit_interval(t, omega, sigma_rad_s=SIGMA)
    closed = identify_damper(
        damper, "r22_plus_r33_over_a_s", fit.tau_s, fit.tau_ci95_s, LAM, OMEGA0, _fitted_range(fit)
    )
    refined = identify_damper_from_fit(
        damper, "r22_plus_r33_over_a_s", t, fit, LAM, OMEGA0, sigma_rad_s=SIGMA
    )
    assert abs(closed.solutions[0].value / 2.0 - 1.0) > 1e-5
    assert refined.solutions[0].value == pytest.approx(2.0, rel=1e-6)
    assert _inside(2.0, refined.solutions[0].interval)


# The cavity whose (3.1) has 1/(εα) = 8.5 d, the paper's mean τ, as in the fluid-damper tests
R_SUM = (4.0 - 3.0 * LAM) / (2.0 * OMEGA0**2 * (1.0 - LAM) * 8.5 * DAY)


@pytest.mark.parametrize(
    "r_shape",
    [np.diag([0.0, 0.5, 0.5]), np.array([[0.4, 0.1, -0.05], [0.1, 0.6, 0.05], [-0.05, 0.05, 0.4]])],
    ids=["R22=R33", "full-tensor"],
)
def test_fluid_cavity_is_recovered_from_the_full_equations(r_shape: NDArray[np.float64]) -> None:
    """Full equations with the cavity for 8 days from 0.45 deg/s → per-revolution means → fit
    → (R₂₂ + R₃₃)/A: within 1e-6 of the truth and inside its ±1.9e-4 interval (measured
    1e-7 and 9e-7). The closed form, which does not see the cos²β₀ = 0.99 curvature of the
    exact average in the fit, is 2.6e-4 off."""
    cavity = fluid_cavity_damper(r_shape * R_SUM)
    sim = simulate_fluid(
        LAM, OMEGA0, cavity, 8.0 * DAY, omega_initial_rad_s=0.45 * DEG, n_samples=11
    )
    assert sim.success
    t = sim.revolution_mid_s
    fit = fit_interval(t, sim.revolution_mean_omega1_rad_s)
    result = identify_damper_from_fit(
        cavity.averaged(), "r22_plus_r33_over_a_s", t, fit, LAM, OMEGA0
    )
    (solution,) = result.solutions
    assert solution.value == pytest.approx(R_SUM, rel=1e-6)
    assert _inside(R_SUM, solution.interval)
    closed = identify_damper(
        cavity.averaged(),
        "r22_plus_r33_over_a_s",
        fit.tau_s,
        fit.tau_ci95_s,
        LAM,
        OMEGA0,
        _fitted_range(fit),
    )
    assert closed.solutions[0].value == pytest.approx(R_SUM * (1 - 2.6e-4), rel=5e-5)


def _trend_fit(damper: FlywheelDamper, days: float) -> tuple[NDArray[np.float64], IntervalFit]:
    sim = simulate(LAM, OMEGA0, damper, days * DAY, omega_initial_rad_s=0.42 * DEG, n_samples=201)
    assert sim.success
    t = sim.revolution_mid_s
    return t, fit_interval(t, sim.revolution_mean_omega1_rad_s)


FLYWHEELS = [
    # (damper, days, {free parameter: relative tolerance on the nearest solution}) — strong
    # friction, the exponential regime of (3.3) with κ₂ = 0, |Ω| ≪ b
    (flywheel_damper(0.02, 0.1, 0.0, AXIS), 10.0, {"j_over_a": 3e-3, "kappa1_per_s": 3e-3}),
    # the spring resonance c = √κ₂·k ≈ 0.26 deg/s inside the run: far from exponential. τ lies
    # at the bottom of the parabola τ(κ₂), where κ₂ is barely determined: its two solutions
    # are 6 % and 1.5 % off, and the interval that holds both is ±15 % wide
    pytest.param(
        flywheel_damper(0.02, 0.008, 2e-5, AXIS),
        8.0,
        {"j_over_a": 3e-3, "kappa1_per_s": 3e-3, "kappa2_per_s2": 0.03},
        marks=pytest.mark.slow,  # ~15 s: the weak-friction κ₁ branch spends its fit budget
    ),
    # friction b ≈ Ω: between the limits of (3.3)
    (flywheel_damper(0.01, 0.003, 0.0, AXIS), 10.0, {"j_over_a": 3e-3, "kappa1_per_s": 3e-3}),
]


@pytest.mark.parametrize(("damper", "days", "free"), FLYWHEELS, ids=["strong", "resonant", "mid"])
def test_flywheel_is_recovered_from_the_full_equations(
    damper: FlywheelDamper, days: float, free: dict[str, float]
) -> None:
    """Full equations → per-revolution means of ω₁ → fit of (4.2) (its 95 % interval reflects
    how far the trend is from exponential) → identification: the true J/A and κ₁ lie inside the
    interval of the solution nearest to them, and within 0.3 % of it (κ₂ at resonance: 3 %)."""
    t, fit = _trend_fit(damper, days)
    for name, rtol in free.items():
        truth = float(getattr(damper, name))
        result = identify_damper_from_fit(damper, name, t, fit, LAM, OMEGA0)
        assert result.success, result.message
        nearest = min(result.solutions, key=lambda s: abs(s.value - truth))
        assert nearest.value == pytest.approx(truth, rel=rtol), (name, result.message)
        assert _inside(truth, nearest.interval), (name, nearest)


def test_closed_form_alone_misses_a_far_from_exponential_decay() -> None:
    """Why the refinement exists: with the resonance inside the run the fitted τ is 5 % shorter
    than the log-rate average of the law, so the closed-form J/A is 5 % high, outside its
    (0.5 %-wide) interval; the refined one is within 0.1 %."""
    damper = flywheel_damper(0.02, 0.008, 2e-5, AXIS)
    t, fit = _trend_fit(damper, 8.0)
    closed = identify_damper(
        damper, "j_over_a", fit.tau_s, fit.tau_ci95_s, LAM, OMEGA0, _fitted_range(fit)
    )
    assert closed.solutions[0].value == pytest.approx(0.02 * 1.053, rel=0.01)
    assert not _inside(0.02, closed.solutions[0].interval)
    refined = identify_damper_from_fit(damper, "j_over_a", t, fit, LAM, OMEGA0)
    assert refined.solutions[0].value == pytest.approx(0.02, rel=1e-3)


def test_spring_free_of_a_free_flywheel_reaches_zero() -> None:
    """κ₂ = 0 in truth: the weak-spring solution's interval reaches κ₂ = 0 (open end)."""
    damper = flywheel_damper(0.01, 0.003, 0.0, AXIS)
    t, fit = _trend_fit(damper, 10.0)
    result = identify_damper_from_fit(damper, "kappa2_per_s2", t, fit, LAM, OMEGA0)
    assert result.solutions[0].interval[0] is None
    assert result.solutions[0].value < 1e-6


def test_refinement_rejects_times_or_fits_that_do_not_match() -> None:
    t = np.arange(0.0, 9.0) * DAY
    omega = decay_law(LAM, OMEGA0, fluid_damper(2.0), 0.44 * DEG, t).omega_rad_s
    fit = fit_interval(t, omega)
    with pytest.raises(ParameterValueError, match="t_s"):
        identify_damper_from_fit(
            fluid_damper(1.0), "r22_plus_r33_over_a_s", t[:-1], fit, LAM, OMEGA0
        )
    flat = fit_interval(t, np.full(t.size, 0.3 * DEG))
    with pytest.raises(ParameterValueError, match="fit"):
        identify_damper_from_fit(fluid_damper(1.0), "r22_plus_r33_over_a_s", t, flat, LAM, OMEGA0)
