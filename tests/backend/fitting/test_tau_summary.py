"""Tests of the across-interval statistics of τ."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.stats import chi2 as chi2_dist

from spinlab.fitting.tau_summary import summarize_taus
from spinlab.parameter_checks import ParameterValueError

TAUS = [5.0, 8.0, 9.5, 7.0]
ERRS = [0.5, 1.0, 2.0, 0.8]


def test_mean_and_sample_standard_deviation() -> None:
    s = summarize_taus(TAUS, ERRS)
    assert s.n_intervals == 4
    assert s.tau_mean_s == pytest.approx(np.mean(TAUS), rel=1e-14)
    assert s.tau_std_s == pytest.approx(np.std(TAUS, ddof=1), rel=1e-14)
    assert s.used_in_mean == (0, 1, 2, 3)
    assert s.warnings == ()


def test_inverse_variance_weighted_mean_and_chi2_test() -> None:
    s = summarize_taus(TAUS, ERRS)
    w = 1.0 / np.array(ERRS) ** 2
    mean_w = float(np.sum(w * TAUS) / np.sum(w))
    assert s.tau_weighted_s == pytest.approx(mean_w, rel=1e-14)
    assert s.tau_weighted_stderr_s == pytest.approx(1.0 / math.sqrt(np.sum(w)), rel=1e-14)
    chi2 = float(np.sum(w * (np.array(TAUS) - mean_w) ** 2))
    assert s.chi2 == pytest.approx(chi2, rel=1e-12)
    assert s.dof == 3
    assert s.p_value == pytest.approx(float(chi2_dist.sf(chi2, 3)), rel=1e-12)


def test_consistent_taus_are_not_rejected_and_scattered_ones_are() -> None:
    assert summarize_taus([8.0, 8.1, 7.9], [0.5, 0.5, 0.5]).p_value == pytest.approx(
        float(chi2_dist.sf(0.08, 2)), rel=1e-12
    )
    p_scattered = summarize_taus([5.0, 10.0, 15.0], [0.5, 0.5, 0.5]).p_value
    assert p_scattered is not None and p_scattered < 1e-10


def test_intervals_without_stderr_are_left_out_of_weighted_statistics_with_a_warning() -> None:
    s = summarize_taus([5.0, 8.0, 9.5], [0.5, None, math.nan], labels=["a", "b", "c"])
    assert s.tau_mean_s == pytest.approx(np.mean([5.0, 8.0, 9.5]), rel=1e-14)
    assert s.used_in_weighted == (0,)
    assert s.tau_weighted_s == pytest.approx(5.0, rel=1e-14)
    assert s.tau_weighted_stderr_s == pytest.approx(0.5, rel=1e-14)
    assert s.chi2 is None and s.dof is None and s.p_value is None
    assert any("'b'" in w and "no standard error" in w for w in s.warnings)
    assert any("'c'" in w for w in s.warnings)
    assert any("no χ² test" in w for w in s.warnings)


def test_zero_stderr_cannot_be_weighted() -> None:
    s = summarize_taus([5.0, 8.0, 9.0], [0.0, 1.0, 1.0])
    assert s.used_in_weighted == (1, 2)
    assert s.tau_weighted_s == pytest.approx(8.5, rel=1e-14)
    assert any("#1" in w and "zero standard error" in w for w in s.warnings)


def test_infinite_tau_is_left_out_of_every_statistic() -> None:
    s = summarize_taus([5.0, math.inf, 7.0], [0.5, None, 0.5])
    assert s.used_in_mean == (0, 2)
    assert s.tau_mean_s == pytest.approx(6.0, rel=1e-14)
    assert s.tau_weighted_s == pytest.approx(6.0, rel=1e-14)
    assert any("#2" in w and "no decay" in w for w in s.warnings)


def test_single_interval_has_no_standard_deviation() -> None:
    s = summarize_taus([6.0], [0.4])
    assert s.tau_mean_s == 6.0
    assert s.tau_std_s is None
    assert s.tau_weighted_s == pytest.approx(6.0, rel=1e-14)
    assert s.chi2 is None


def test_no_usable_interval_gives_none_everywhere() -> None:
    s = summarize_taus([math.inf], [None])
    assert s.tau_mean_s is None and s.tau_std_s is None and s.tau_weighted_s is None


@pytest.mark.parametrize(
    ("taus", "errs", "field"),
    [
        ([], [], "taus_s"),
        ([5.0, 6.0], [0.5], "tau_stderrs_s"),
        ([5.0, math.nan], [0.5, 0.5], "taus_s"),
        ([5.0, -1.0], [0.5, 0.5], "taus_s"),
        ([5.0, 0.0], [0.5, 0.5], "taus_s"),
        ([5.0, 6.0], [0.5, -0.5], "tau_stderrs_s"),
    ],
)
def test_bad_input_raises_value_error(
    taus: list[float], errs: list[float | None], field: str
) -> None:
    with pytest.raises(ParameterValueError, match=field) as info:
        summarize_taus(taus, errs)
    assert info.value.field == field


def test_labels_of_the_wrong_length_are_rejected() -> None:
    with pytest.raises(ValueError, match="labels"):
        summarize_taus([5.0, 6.0], [0.5, 0.5], labels=["only one"])
