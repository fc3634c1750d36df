"""Unit tests of the per-interval fit of the decay law (4.2)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, curve_fit, minimize_scalar
from scipy.stats import chi2 as chi2_dist
from scipy.stats import f as f_dist

from spinlab.fitting import spin_decay
from spinlab.fitting.spin_decay import (
    CI_NONE,
    CI_PROFILE_CHI2,
    CI_PROFILE_F,
    fit_interval,
)
from spinlab.parameter_checks import ParameterValueError

DAY = 86_400.0
DEG = math.pi / 180.0


def _decay(t: ArrayLike, omega0: float, tau: float) -> NDArray[np.float64]:
    out: NDArray[np.float64] = omega0 * np.exp(-np.asarray(t, dtype=np.float64) / tau)
    return out


def _noisy_interval(
    seed: int, n: int = 12, tau: float = 8.0 * DAY, noise: float = 0.004 * DEG
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 9.0 * DAY, n)
    return t, _decay(t, 0.42 * DEG, tau) + rng.normal(0.0, noise, n)


def test_fit_recovers_solution_of_decay_equation_integrated_numerically() -> None:
    """(4.2) is the solution of τΩ̇ + Ω = 0 (4.1): samples of a numerical integration of (4.1)
    must give back τ and Ω₀."""
    tau, omega0 = 7.3 * DAY, 0.44 * DEG
    t = np.array([0.0, 1.0, 2.5, 4.0, 6.0, 9.0]) * DAY
    sol = solve_ivp(
        lambda _t, y: -y / tau, (0.0, t[-1]), [omega0], t_eval=t, rtol=1e-12, atol=1e-16
    )
    fit = fit_interval(t, sol.y[0])
    assert fit.tau_s == pytest.approx(tau, rel=1e-8)
    assert fit.omega0_rad_s == pytest.approx(omega0, rel=1e-9)
    np.testing.assert_allclose(fit.residuals_rad_s, 0.0, atol=1e-13)
    assert fit.warnings == ()


def test_fit_recovers_tau_with_noise_within_its_error_bar() -> None:
    t, omega = _noisy_interval(seed=3)
    fit = fit_interval(t, omega)
    assert fit.tau_stderr_s is not None
    assert abs(fit.tau_s - 8.0 * DAY) < 3.0 * fit.tau_stderr_s
    assert fit.ci_method == CI_PROFILE_F
    lo, hi = fit.tau_ci95_s
    assert lo is not None and hi is not None
    assert lo < fit.tau_s < hi


def test_unweighted_fit_matches_curve_fit_estimates_and_covariance() -> None:
    """The unweighted fit and its covariance s²(JᵀJ)⁻¹, s² = L/(N − 2), agree with curve_fit."""
    t, omega = _noisy_interval(seed=11)
    fit = fit_interval(t, omega)
    popt, pcov = curve_fit(_decay, t, omega, p0=[0.4 * DEG, 7.0 * DAY])
    assert fit.omega0_rad_s == pytest.approx(popt[0], rel=1e-7)
    assert fit.tau_s == pytest.approx(popt[1], rel=1e-7)
    assert fit.covariance is not None
    np.testing.assert_allclose(fit.covariance, pcov, rtol=1e-5)
    assert fit.tau_stderr_s == pytest.approx(math.sqrt(pcov[1, 1]), rel=1e-5)


def test_weighted_fit_with_known_sigma_matches_curve_fit_absolute_sigma() -> None:
    t, omega = _noisy_interval(seed=12)
    sigma = np.full(t.size, 0.004 * DEG)
    sigma[::3] *= 2.0
    fit = fit_interval(t, omega, sigma_rad_s=sigma)
    popt, pcov = curve_fit(
        _decay, t, omega, p0=[0.4 * DEG, 7.0 * DAY], sigma=sigma, absolute_sigma=True
    )
    assert fit.tau_s == pytest.approx(popt[1], rel=1e-7)
    assert fit.covariance is not None
    np.testing.assert_allclose(fit.covariance, pcov, rtol=1e-5)
    assert fit.weighted
    assert fit.chi2 is not None
    assert fit.chi2 == pytest.approx(float(np.sum((fit.residuals_rad_s / sigma) ** 2)), rel=1e-12)
    assert fit.chi2_reduced == pytest.approx(fit.chi2 / (t.size - 2), rel=1e-12)
    assert fit.ci_method == CI_PROFILE_CHI2


def test_scalar_sigma_is_the_same_as_a_constant_array() -> None:
    t, omega = _noisy_interval(seed=5)
    a = fit_interval(t, omega, sigma_rad_s=0.004 * DEG)
    b = fit_interval(t, omega, sigma_rad_s=np.full(t.size, 0.004 * DEG))
    assert a.tau_s == pytest.approx(b.tau_s, rel=1e-12)
    assert a.tau_ci95_s == pytest.approx(b.tau_ci95_s, rel=1e-10)


def test_uniform_sigma_gives_the_unweighted_point_estimate() -> None:
    t, omega = _noisy_interval(seed=6)
    assert fit_interval(t, omega, sigma_rad_s=0.01 * DEG).tau_s == pytest.approx(
        fit_interval(t, omega).tau_s, rel=1e-8
    )


def test_sigma_is_the_papers_root_mean_square_residual() -> None:
    """σ = [L/N]^½ with L the unweighted residual sum of squares, also for a weighted fit."""
    t, omega = _noisy_interval(seed=7)
    for fit in (
        fit_interval(t, omega),
        fit_interval(t, omega, sigma_rad_s=0.004 * DEG),
    ):
        residuals = omega - _decay(t, fit.omega0_rad_s, fit.tau_s)
        np.testing.assert_allclose(fit.residuals_rad_s, residuals, rtol=0, atol=1e-15)
        np.testing.assert_allclose(fit.fitted_rad_s, omega - residuals, rtol=0, atol=1e-15)
        assert fit.sigma_rad_s == pytest.approx(math.sqrt(np.mean(residuals**2)), rel=1e-12)


def _brute_force_profile(
    t: NDArray[np.float64], omega: NDArray[np.float64], sigma: float | None, tau: float
) -> float:
    """Objective at fixed τ, minimised over Ω₀ numerically (no closed form)."""
    w = 1.0 if sigma is None else sigma**-2
    e = np.exp(-t / tau)
    best = minimize_scalar(
        lambda a: w * float(np.sum((omega - a * e) ** 2)),
        bracket=(0.0, 2.0 * float(omega.max())),
        options={"xtol": 1e-14},
    )
    return float(best.fun)


@pytest.mark.parametrize("sigma", [None, 0.004 * DEG])
def test_profile_interval_matches_brute_force_profile(sigma: float | None) -> None:
    """The CI ends are where the profile (with Ω₀ re-optimised numerically) crosses the
    χ²₁ (known sigma) or F(1, N − 2) (estimated sigma) threshold."""
    t, omega = _noisy_interval(seed=8, n=8)
    fit = fit_interval(t, omega, sigma_rad_s=sigma)
    s_min = _brute_force_profile(t, omega, sigma, fit.tau_s)
    n = t.size
    if sigma is None:
        threshold = s_min * (1.0 + float(f_dist.ppf(0.95, 1, n - 2)) / (n - 2))
    else:
        threshold = s_min + float(chi2_dist.ppf(0.95, 1))
    lo, hi = fit.tau_ci95_s
    assert lo is not None and hi is not None

    def excess(tau: float) -> float:
        return _brute_force_profile(t, omega, sigma, tau) - threshold

    assert brentq(excess, 0.5 * lo, fit.tau_s) == pytest.approx(lo, rel=1e-6)
    assert brentq(excess, fit.tau_s, 2.0 * hi) == pytest.approx(hi, rel=1e-6)


def test_negative_spin_decays_in_magnitude() -> None:
    t, omega = _noisy_interval(seed=9)
    pos = fit_interval(t, omega)
    neg = fit_interval(t, -omega)
    assert neg.omega0_rad_s == pytest.approx(-pos.omega0_rad_s, rel=1e-9)
    assert neg.tau_s == pytest.approx(pos.tau_s, rel=1e-9)
    assert neg.tau_ci95_s == pytest.approx(pos.tau_ci95_s, rel=1e-7)


def test_non_positive_samples_do_not_break_the_start() -> None:
    """ln ω₁ is undefined for ω₁ <= 0: the log-linear start must skip those samples."""
    t = np.arange(8.0) * DAY
    omega = _decay(t, 0.05 * DEG, 1.5 * DAY) + np.array([0, 0, 0, 0, -1, 1, -2, 0]) * 1e-4 * DEG
    fit = fit_interval(t, omega)
    assert fit.tau_s == pytest.approx(1.5 * DAY, rel=0.02)


def test_times_not_starting_at_zero_give_omega0_at_t0() -> None:
    """t is measured from t₀; Ω₀ is the curve at t = 0 even if the first sample is later."""
    t = np.array([0.5, 1.0, 3.0, 4.0, 6.0]) * DAY
    fit = fit_interval(t, _decay(t, 0.42 * DEG, 6.0 * DAY))
    assert fit.omega0_rad_s == pytest.approx(0.42 * DEG, rel=1e-9)
    assert fit.tau_s == pytest.approx(6.0 * DAY, rel=1e-9)


def test_large_interval_is_fitted_accurately() -> None:
    rng = np.random.default_rng(21)
    t = np.linspace(0.0, 10.0 * DAY, 100_000)
    omega = _decay(t, 0.42 * DEG, 8.0 * DAY) + rng.normal(0.0, 0.005 * DEG, t.size)
    fit = fit_interval(t, omega, sigma_rad_s=0.005 * DEG)
    assert fit.tau_stderr_s is not None and fit.chi2_reduced is not None
    assert abs(fit.tau_s - 8.0 * DAY) < 4.0 * fit.tau_stderr_s
    assert fit.chi2_reduced == pytest.approx(1.0, abs=0.02)


def test_two_points_exact_fit_warns_instead_of_error_bars() -> None:
    t = np.array([0.0, 5.0]) * DAY
    omega = np.array([0.44, 0.227]) * DEG
    fit = fit_interval(t, omega)
    assert fit.tau_s == pytest.approx(5.0 * DAY / math.log(0.44 / 0.227), rel=1e-9)
    np.testing.assert_allclose(fit.residuals_rad_s, 0.0, atol=1e-15)
    assert fit.dof == 0
    assert fit.omega0_stderr_rad_s is None and fit.tau_stderr_s is None
    assert fit.covariance is None
    assert fit.tau_ci95_s == (None, None)
    assert fit.ci_method == CI_NONE
    assert any("only 2 points" in w for w in fit.warnings)
    assert any("no error bars" in w for w in fit.warnings)


def test_two_points_with_known_sigma_have_error_bars_but_no_quality_check() -> None:
    """With a given measurement sigma the parameter uncertainty follows from it even for an
    exact fit; only the quality of the fit cannot be checked (no χ²/dof)."""
    t = np.array([0.0, 5.0]) * DAY
    omega = np.array([0.44, 0.227]) * DEG
    fit = fit_interval(t, omega, sigma_rad_s=0.005 * DEG)
    assert fit.tau_stderr_s is not None
    # Exact propagation: τ = Δt/ln(ω₀/ω₁), dτ = τ²/Δt · sqrt((σ/ω₀)² + (σ/ω₁)²).
    tau = fit.tau_s
    expected = tau**2 / (5.0 * DAY) * math.hypot(0.005 / 0.44, 0.005 / 0.227)
    assert fit.tau_stderr_s == pytest.approx(expected, rel=1e-6)
    assert fit.chi2_reduced is None
    assert fit.ci_method == CI_PROFILE_CHI2
    assert any("only 2 points" in w for w in fit.warnings)


@pytest.mark.parametrize(
    "omega_deg_s",
    [
        [0.3, 0.3, 0.3, 0.3, 0.3],
        [0.30, 0.31, 0.32, 0.33, 0.34],
        [0.30, 0.32, 0.29, 0.31, 0.33],
    ],
    ids=["constant", "increasing", "noisy-increasing"],
)
def test_flat_or_increasing_data_warn_and_put_tau_at_infinity(
    omega_deg_s: list[float],
) -> None:
    t = np.arange(5.0) * DAY
    omega = np.array(omega_deg_s) * DEG
    fit = fit_interval(t, omega)
    assert math.isinf(fit.tau_s)
    assert fit.tau_stderr_s is None and fit.omega0_stderr_rad_s is None
    assert fit.omega0_rad_s == pytest.approx(float(np.mean(omega)), rel=1e-12)
    assert any("no decay" in w for w in fit.warnings)
    assert fit.tau_ci95_s[1] is None
    assert fit.respin_after_s is None


def test_flat_noisy_data_give_a_lower_bound_on_tau_only() -> None:
    rng = np.random.default_rng(4)
    t = np.linspace(0.0, 5.0 * DAY, 10)
    omega = _decay(t, 0.4 * DEG, 2000.0 * DAY) + rng.normal(0.0, 0.005 * DEG, t.size)
    fit = fit_interval(t, omega)
    lo, hi = fit.tau_ci95_s
    assert hi is None
    assert lo is not None and lo > 5.0 * DAY
    assert any("open above" in w for w in fit.warnings)


def test_curve_collapsing_onto_first_sample_puts_tau_at_its_lower_bound() -> None:
    t = np.arange(4.0) * DAY
    fit = fit_interval(t, np.array([0.4, 0.0, 0.0, 0.0]) * DEG)
    assert fit.tau_s == pytest.approx(DAY / 50.0, rel=1e-6)
    assert fit.tau_stderr_s is None
    assert any("lower bound" in w for w in fit.warnings)
    assert fit.tau_ci95_s[0] is None
    assert any("open below" in w for w in fit.warnings)


def test_points_outside_domain_are_flagged_and_still_fitted() -> None:
    t = np.arange(5.0) * DAY
    omega = _decay(t, 0.50 * DEG, 3.0 * DAY)
    fit = fit_interval(t, omega, domain_rad_s=(0.13 * DEG, 0.46 * DEG))
    # |ω₁| = 0.500, 0.358, 0.257, 0.184, 0.132 deg/s: only the first lies outside.
    np.testing.assert_array_equal(fit.outside_domain, [True, False, False, False, False])
    assert fit.tau_s == pytest.approx(3.0 * DAY, rel=1e-9)
    assert any("outside the applicability domain" in w for w in fit.warnings)
    assert not fit_interval(t, omega).outside_domain.any()


def test_respin_time_is_where_the_curve_falls_below_the_threshold() -> None:
    t = np.arange(6.0) * DAY
    fit = fit_interval(t, _decay(t, 0.42 * DEG, 8.0 * DAY), threshold_rad_s=0.13 * DEG)
    assert fit.respin_after_s is not None
    assert fit.respin_after_s == pytest.approx(8.0 * DAY * math.log(0.42 / 0.13), rel=1e-9)
    assert fit_interval(t, _decay(t, 0.42 * DEG, 8.0 * DAY)).respin_after_s is None
    below = fit_interval(t, _decay(t, 0.10 * DEG, 8.0 * DAY), threshold_rad_s=0.13 * DEG)
    assert below.respin_after_s == 0.0


def test_solver_that_does_not_converge_raises_runtime_error(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(spin_decay, "_MAX_NFEV", 1)
    t, omega = _noisy_interval(seed=2)
    with pytest.raises(RuntimeError, match="did not converge"):
        fit_interval(t, omega * np.exp(np.linspace(0.0, -3.0, t.size)))


def test_result_is_frozen() -> None:
    t, omega = _noisy_interval(seed=1)
    fit = fit_interval(t, omega)
    with pytest.raises(AttributeError):
        fit.tau_s = 1.0  # type: ignore[misc]


T5 = [0.0, 1.0, 2.0, 3.0, 4.0]
W5 = [0.4, 0.35, 0.3, 0.26, 0.22]


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"t_s": [0.0, math.nan, 2.0, 3.0, 4.0]}, "t_s"),
        ({"omega_rad_s": [0.4, 0.35, math.inf, 0.26, 0.22]}, "omega_rad_s"),
        ({"omega_rad_s": [0.4, 0.35, 0.3]}, "omega_rad_s"),
        ({"omega_rad_s": [[0.4, 0.35, 0.3, 0.26, 0.22]]}, "omega_rad_s"),
        ({"omega_rad_s": ["a", "b", "c", "d", "e"]}, "omega_rad_s"),
        ({"t_s": [0.0], "omega_rad_s": [0.4]}, "t_s"),
        ({"t_s": [], "omega_rad_s": []}, "t_s"),
        ({"t_s": [0.0, 1.0, 1.0, 3.0, 4.0]}, "t_s"),
        ({"t_s": [0.0, 2.0, 1.0, 3.0, 4.0]}, "t_s"),
        ({"sigma_rad_s": 0.0}, "sigma_rad_s"),
        ({"sigma_rad_s": -0.01}, "sigma_rad_s"),
        ({"sigma_rad_s": [0.01, 0.01, 0.0, 0.01, 0.01]}, "sigma_rad_s"),
        ({"sigma_rad_s": [0.01, 0.01]}, "sigma_rad_s"),
        ({"sigma_rad_s": math.nan}, "sigma_rad_s"),
        ({"domain_rad_s": (0.3, 0.1)}, "domain_rad_s"),
        ({"domain_rad_s": (-0.1, 0.3)}, "domain_rad_s"),
        ({"domain_rad_s": (0.1,)}, "domain_rad_s"),
        ({"threshold_rad_s": 0.0}, "threshold_rad_s"),
        ({"threshold_rad_s": math.inf}, "threshold_rad_s"),
    ],
)
def test_bad_input_raises_value_error_naming_the_argument(
    kwargs: dict[str, object], field: str
) -> None:
    args: dict[str, object] = {"t_s": T5, "omega_rad_s": W5, **kwargs}
    with pytest.raises(ValueError, match=field) as info:
        fit_interval(args.pop("t_s"), args.pop("omega_rad_s"), **args)  # type: ignore[arg-type]
    assert isinstance(info.value, ParameterValueError)
    assert info.value.field == field


def test_profile_ci_survives_data_more_exact_than_the_profile_resolves() -> None:
    """Regression: a nearly constant ω₁ (J/A = 0 simulation) made brentq see no sign change.

    The rise delta of the profile was below the rounding error of S itself, so the profile
    was already "above the threshold" at the optimum and the bracket had equal signs.
    """
    t = np.linspace(0.0, 2.0 * 86400.0, 200)
    for omega in (
        np.radians(0.45) * (1.0 + 1e-6 * np.sin(t / 5000.0)),
        # Constant to the last digit: the optimum is b = 0 (τ = ∞) and nothing resolves past it.
        np.radians(0.45) * (1.0 + 1e-13 * np.sin(t / 5000.0)),
    ):
        _check_fit_has_consistent_ci(t, omega)


def _check_fit_has_consistent_ci(t: NDArray[np.float64], omega: NDArray[np.float64]) -> None:
    for sigma in (None, np.radians(0.005)):
        fit = fit_interval(t, omega, sigma_rad_s=sigma)
        assert fit.success
        lo, hi = fit.tau_ci95_s
        assert lo is None or lo <= fit.tau_s
        assert hi is None or hi >= fit.tau_s


# --- The χ² test of a stated sigma, and the intervals with the sigma scaled by √χ²ᵣ -------------


def _data_with_chi2(
    n: int, chi2_target: float, sigma: float, seed: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Samples of (4.2) plus residuals whose χ² is ``chi2_target``, orthogonal (in the metric of
    the weights) to the model's tangent plane at the true (Ω₀, τ), so that the fit stays at the
    true parameters and its χ² is the target up to second-order terms."""
    omega0, tau = 0.42 * DEG, 8.0 * DAY
    t = np.linspace(0.0, 9.0 * DAY, n)
    e = np.exp(-t / tau)
    tangent = np.column_stack((e, omega0 * t / tau**2 * e)) / sigma
    z = np.random.default_rng(seed).normal(size=n)
    z -= tangent @ np.linalg.lstsq(tangent, z, rcond=None)[0]
    z *= math.sqrt(chi2_target / float(z @ z))
    return t, omega0 * e + sigma * z


@pytest.mark.parametrize("n", [4, 6, 12, 40])
@pytest.mark.parametrize("side", [0.97, 1.03])
def test_a_weighted_fit_warns_exactly_when_the_chi2_test_rejects_the_sigma_at_1_percent(
    n: int, side: float
) -> None:
    sigma = 0.004 * DEG
    dof = n - 2
    critical = float(chi2_dist.ppf(0.99, dof))
    t, omega = _data_with_chi2(n, side * critical, sigma, seed=n)
    fit = fit_interval(t, omega, sigma_rad_s=sigma)
    assert fit.chi2 == pytest.approx(side * critical, rel=2e-3)
    assert fit.chi2_p_value == pytest.approx(float(chi2_dist.sf(fit.chi2, dof)), rel=1e-12)
    rejected = [w for w in fit.warnings if "χ² test rejects" in w]
    if side > 1:
        assert fit.chi2_p_value < 0.01 and len(rejected) == 1
        assert f"on {dof} degrees of freedom" in rejected[0]
    else:
        assert fit.chi2_p_value > 0.01 and rejected == []


def test_a_sigma_stated_twice_too_small_is_rejected_as_often_as_the_chi2_law_says() -> None:
    # Synthetic data of known σ, stated half as large: χ² is four times a χ²₆ variable, and the
    # test rejects when 4·χ²₆ > χ²₆(0.99), i.e. with probability P(χ²₆ > 16.81/4) ≈ 0.65.
    true_sigma = 0.004 * DEG
    trials, dof = 400, 6
    expected = float(chi2_dist.sf(chi2_dist.ppf(0.99, dof) / 4.0, dof))
    rejected = 0
    for seed in range(trials):
        t, omega = _noisy_interval(seed=1000 + seed, n=dof + 2, noise=true_sigma)
        fit = fit_interval(t, omega, sigma_rad_s=true_sigma / 2)
        warned = any("χ² test rejects" in w for w in fit.warnings)
        assert fit.chi2_p_value is not None
        assert warned == (fit.chi2_p_value < 0.01)
        rejected += warned
    spread = math.sqrt(trials * expected * (1 - expected))
    assert abs(rejected - trials * expected) < 4 * spread, (rejected, trials * expected)


def test_unweighted_fits_and_two_point_fits_have_no_chi2_test_and_no_scaled_interval() -> None:
    t, omega = _noisy_interval(seed=21)
    unweighted = fit_interval(t, omega)
    two = fit_interval(t[:2], omega[:2], sigma_rad_s=0.004 * DEG)
    for fit in (unweighted, two):
        assert fit.chi2_p_value is None and fit.tau_ci95_scaled_s is None
        assert fit.tau_stderr_scaled_s is None and fit.omega0_stderr_scaled_rad_s is None


def _weighted_profile(
    t: NDArray[np.float64], omega: NDArray[np.float64], sigma: NDArray[np.float64], tau: float
) -> float:
    """χ² at fixed τ, minimised over Ω₀ numerically (no closed form, no Spinlab code)."""
    e = np.exp(-t / tau)
    best = minimize_scalar(
        lambda a: float(np.sum(((omega - a * e) / sigma) ** 2)),
        bracket=(0.0, 2.0 * float(omega.max())),
        options={"xtol": 1e-14},
    )
    return float(best.fun)


@pytest.mark.parametrize("seed", [31, 32, 33])
def test_the_scaled_interval_is_the_f_profile_interval_of_the_rescaled_sigma(seed: int) -> None:
    """Independent computation: the χ² profile with Ω₀ re-optimised numerically crosses
    χ²_min·(1 + F(1, N − 2; 0.95)/(N − 2)) at the ends of tau_ci95_scaled; the scaled standard
    errors are curve_fit's with absolute_sigma=False (the covariance times χ²ᵣ)."""
    t, omega = _noisy_interval(seed=seed, n=9, noise=0.02 * DEG)
    sigma = np.full(t.size, 0.004 * DEG)  # understated four to six times
    sigma[::2] *= 1.5
    fit = fit_interval(t, omega, sigma_rad_s=sigma)
    assert fit.chi2_reduced is not None and fit.chi2_reduced > 3
    assert any("χ² test rejects" in w for w in fit.warnings)
    assert fit.tau_ci95_scaled_s is not None
    lo, hi = fit.tau_ci95_scaled_s
    assert lo is not None and hi is not None
    n = t.size
    chi2_min = _weighted_profile(t, omega, sigma, fit.tau_s)
    threshold = chi2_min * (1.0 + float(f_dist.ppf(0.95, 1, n - 2)) / (n - 2))

    def excess(tau: float) -> float:
        return _weighted_profile(t, omega, sigma, tau) - threshold

    assert brentq(excess, 0.3 * lo, fit.tau_s) == pytest.approx(lo, rel=1e-6)
    assert brentq(excess, fit.tau_s, 3.0 * hi) == pytest.approx(hi, rel=1e-6)
    # Wider than the interval that takes the stated sigma as exact, which it contains.
    stated_lo, stated_hi = fit.tau_ci95_s
    assert stated_lo is not None and stated_hi is not None
    assert lo < stated_lo < fit.tau_s < stated_hi < hi
    _, pcov = curve_fit(
        _decay, t, omega, p0=[0.4 * DEG, 7.0 * DAY], sigma=sigma, absolute_sigma=False
    )
    # curve_fit differentiates numerically: agreement to its finite-difference accuracy.
    assert fit.tau_stderr_scaled_s == pytest.approx(math.sqrt(pcov[1, 1]), rel=1e-4)
    assert fit.omega0_stderr_scaled_rad_s == pytest.approx(math.sqrt(pcov[0, 0]), rel=1e-4)
    assert fit.tau_stderr_s is not None
    assert fit.tau_stderr_scaled_s == pytest.approx(
        fit.tau_stderr_s * math.sqrt(fit.chi2_reduced), rel=1e-12
    )


def test_for_a_constant_sigma_the_scaled_interval_is_the_unweighted_one() -> None:
    t, omega = _noisy_interval(seed=41)
    weighted = fit_interval(t, omega, sigma_rad_s=0.001 * DEG)
    unweighted = fit_interval(t, omega)
    assert weighted.tau_ci95_scaled_s == pytest.approx(unweighted.tau_ci95_s, rel=1e-8)
