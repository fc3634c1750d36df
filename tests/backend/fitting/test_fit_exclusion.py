"""Points excluded from the fit of (4.2): left out of it, still given a residual."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray

from spinlab.examples import salyut7
from spinlab.fitting.spin_decay import fit_interval
from spinlab.parameter_checks import ParameterValueError

DAY = 86_400.0
DEG = math.pi / 180.0
N = 10


def _data() -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    rng = np.random.default_rng(17)
    t = np.linspace(0.0, 9.0, N) * DAY
    return t, 0.42 * DEG * np.exp(-t / (8.0 * DAY)) + rng.normal(0.0, 0.004 * DEG, N)


masks = st.lists(st.booleans(), min_size=N, max_size=N).filter(lambda m: N - sum(m) >= 3)


@settings(max_examples=60, deadline=None)
@given(mask=masks, weighted=st.booleans())
def test_excluding_points_is_fitting_the_others(mask: list[bool], weighted: bool) -> None:
    """Any mask: the estimates, intervals, σ and χ² are those of the fit of the remaining
    points alone, and every point, excluded or not, has its residual against that curve."""
    t, omega = _data()
    sigma = np.where(np.arange(N) % 2 == 0, 0.004, 0.006) * DEG if weighted else None
    excluded = np.array(mask)
    keep = ~excluded
    fit = fit_interval(t, omega, sigma_rad_s=sigma, excluded=excluded, statistics=True)
    alone = fit_interval(
        t[keep], omega[keep], sigma_rad_s=None if sigma is None else sigma[keep], statistics=True
    )
    assert fit.tau_s == pytest.approx(alone.tau_s, rel=1e-10)
    assert fit.omega0_rad_s == pytest.approx(alone.omega0_rad_s, rel=1e-10)
    for end, end_alone in zip(fit.tau_ci95_s, alone.tau_ci95_s, strict=True):
        # an end is None where the interval is open (few points left)
        assert (end is None) == (end_alone is None)
        if end is not None and end_alone is not None:
            assert end == pytest.approx(end_alone, rel=1e-8)
    assert fit.sigma_rad_s == pytest.approx(alone.sigma_rad_s, rel=1e-9)
    assert fit.dof == alone.dof and fit.n_fitted == alone.n_points == int(keep.sum())
    assert fit.n_points == N
    if weighted:
        assert fit.chi2 == pytest.approx(alone.chi2, rel=1e-9)
    np.testing.assert_array_equal(fit.excluded, excluded)
    curve = fit.omega0_rad_s * np.exp(-t / fit.tau_s)
    np.testing.assert_allclose(fit.fitted_rad_s, curve, rtol=1e-12)
    np.testing.assert_allclose(fit.residuals_rad_s, omega - curve, rtol=0, atol=1e-15)
    assert fit.statistics is not None and alone.statistics is not None
    assert fit.statistics.aic == pytest.approx(alone.statistics.aic, rel=1e-9)
    assert fit.statistics.leverage is not None and alone.statistics.leverage is not None
    np.testing.assert_allclose(fit.statistics.leverage[keep], alone.statistics.leverage, rtol=1e-8)


def test_mask_and_indices_are_the_same_exclusion() -> None:
    t, omega = _data()
    by_mask = fit_interval(t, omega, excluded=np.isin(np.arange(N), [2, 7]))
    by_index = fit_interval(t, omega, excluded=[7, 2, 2])
    assert by_index.tau_s == by_mask.tau_s
    np.testing.assert_array_equal(by_index.excluded, by_mask.excluded)
    assert fit_interval(t, omega, excluded=[]).tau_s == fit_interval(t, omega).tau_s


def test_excluding_an_outlier_restores_tau_and_flags_it() -> None:
    """Interval 1 of the paper with its day-4 reading spoilt by +0.05 deg/s (τ off by 13 %):
    excluding it gives the τ of the other four points, and its prediction residual stands out
    (|r| ≈ 15s), while the fitted points stay within 3s."""
    iv = salyut7.PAPER_INTERVALS["interval 1"]
    t = np.array(iv.t_days) * DAY
    clean = np.array(iv.omega1_deg_s) * DEG
    spoilt = clean.copy()
    spoilt[3] += 0.05 * DEG
    reference = fit_interval(t, clean)
    polluted = fit_interval(t, spoilt)
    fit = fit_interval(t, spoilt, excluded=[3], statistics=True)
    assert abs(polluted.tau_s - reference.tau_s) > 0.1 * reference.tau_s
    assert fit.tau_s == pytest.approx(fit_interval(np.delete(t, 3), np.delete(clean, 3)).tau_s)
    assert fit.residuals_rad_s[3] == pytest.approx(
        spoilt[3] - fit.omega0_rad_s * math.exp(-t[3] / fit.tau_s), abs=1e-15
    )
    assert fit.statistics is not None and fit.statistics.standardized_residuals is not None
    z = fit.statistics.standardized_residuals
    assert abs(z[3]) > 5.0
    assert np.all(np.abs(np.delete(z, 3)) < 3.0)


def test_excluding_the_first_point_keeps_omega0_at_t0() -> None:
    t = np.array([0.0, 1.0, 3.0, 4.0, 6.0]) * DAY
    omega = 0.42 * DEG * np.exp(-t / (6.0 * DAY))
    omega[0] = 0.5 * DEG
    fit = fit_interval(t, omega, excluded=[0])
    assert fit.omega0_rad_s == pytest.approx(0.42 * DEG, rel=1e-9)
    assert fit.residuals_rad_s[0] == pytest.approx(0.08 * DEG, rel=1e-8)


def test_domain_warning_counts_fitted_points_only() -> None:
    t, omega = _data()
    omega[4] = 0.9 * DEG
    fit = fit_interval(t, omega, domain_rad_s=(0.1 * DEG, 0.5 * DEG), excluded=[4])
    assert fit.outside_domain[4]
    assert not any("outside the applicability domain" in w for w in fit.warnings)


@pytest.mark.parametrize(
    ("excluded", "match"),
    [
        ([10], "index 10 is out of range"),
        ([-1], "index -1 is out of range"),
        ([1.5], "integers"),
        (np.ones((2, 2), dtype=bool), "one-dimensional"),
        (np.zeros(9, dtype=bool), "one entry per point"),
        (list(range(9)), "at least 2 points, 1 would remain"),
        (["a"], "integers"),
    ],
)
def test_bad_exclusions_are_rejected_before_fitting(excluded: object, match: str) -> None:
    t, omega = _data()
    with pytest.raises(ParameterValueError, match=match) as info:
        fit_interval(t, omega, excluded=excluded)  # type: ignore[arg-type]
    assert info.value.field == "excluded"
