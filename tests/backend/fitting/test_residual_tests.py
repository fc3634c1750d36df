"""The runs test and the Durbin–Watson statistic of residual sequences."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from statsmodels.sandbox.stats.runs import runstest_1samp
from statsmodels.stats.stattools import durbin_watson as sm_durbin_watson

from spinlab.fitting.residual_tests import durbin_watson, runs_test
from spinlab.parameter_checks import ParameterValueError


def _runs(signs: tuple[int, ...]) -> int:
    return 1 + sum(a != b for a, b in itertools.pairwise(signs))


def _enumerated_distribution(n_pos: int, n_neg: int) -> dict[int, float]:
    """P(R = r) by counting every placement of the positive signs."""
    n = n_pos + n_neg
    counts: dict[int, int] = {}
    for positions in itertools.combinations(range(n), n_pos):
        signs = tuple(1 if i in positions else -1 for i in range(n))
        r = _runs(signs)
        counts[r] = counts.get(r, 0) + 1
    total = math.comb(n, n_pos)
    return {r: c / total for r, c in counts.items()}


@pytest.mark.parametrize(
    ("n_pos", "n_neg"), [(1, 1), (1, 2), (2, 2), (2, 3), (3, 3), (2, 5), (4, 3), (5, 5), (6, 4)]
)
def test_exact_p_values_equal_the_enumerated_distribution(n_pos: int, n_neg: int) -> None:
    """Every possible number of runs of every small (n₊, n₋): the exact p-values are the tail
    sums of the distribution found by counting all arrangements."""
    dist = _enumerated_distribution(n_pos, n_neg)
    for r in dist:
        # a sequence with r runs: alternate as long as both signs last, then the rest
        signs = _sequence_with_runs(n_pos, n_neg, r)
        assert _runs(signs) == r
        result = runs_test(np.array(signs, dtype=float))
        assert result is not None
        below = sum(p for k, p in dist.items() if k <= r)
        above = sum(p for k, p in dist.items() if k >= r)
        assert result.n_runs == r
        assert (result.n_positive, result.n_negative) == (n_pos, n_neg)
        assert result.p_value_too_few == pytest.approx(below, rel=1e-12, abs=1e-15)
        assert result.p_value == pytest.approx(min(1.0, 2 * min(below, above)), rel=1e-12)


def _sequence_with_runs(n_pos: int, n_neg: int, r: int) -> tuple[int, ...]:
    for positions in itertools.combinations(range(n_pos + n_neg), n_pos):
        signs = tuple(1 if i in positions else -1 for i in range(n_pos + n_neg))
        if _runs(signs) == r:
            return signs
    raise AssertionError(f"no arrangement with {r} runs")


def test_z_equals_statsmodels_and_p_value_approaches_its_normal_one() -> None:
    """z is statsmodels' uncorrected statistic; for 20,000 balanced random signs the exact and
    the normal p-values agree to 2e-3 (the normal one is what statsmodels reports)."""
    rng = np.random.default_rng(4)
    x = rng.normal(size=20_000)
    result = runs_test(x)
    assert result is not None
    z_sm, p_sm = runstest_1samp(x, cutoff=0.0, correction=False)
    assert result.z == pytest.approx(z_sm, rel=1e-10)
    assert result.p_value == pytest.approx(p_sm, abs=2e-3)


def test_few_runs_give_a_small_one_sided_p_value() -> None:
    """Residuals of a curve of the wrong shape: + + + − − − − + + +."""
    result = runs_test([1, 2, 1, -1, -2, -2, -1, 1, 2, 1])
    assert result is not None
    assert result.n_runs == 3
    assert result.z < 0
    assert result.p_value_too_few < 0.05


def test_zeros_are_left_out_and_one_sign_gives_no_test() -> None:
    assert runs_test([0.0, 1.0, 0.0, -1.0]) == runs_test([1.0, -1.0])
    assert runs_test([1.0, 2.0, 3.0]) is None
    assert runs_test([0.0, 0.0]) is None
    with pytest.raises(ParameterValueError, match="values"):
        runs_test([1.0, math.nan])


@pytest.mark.parametrize("seed", range(5))
def test_durbin_watson_matches_statsmodels(seed: int) -> None:
    x = np.random.default_rng(seed).normal(size=30) * 1e-5
    assert durbin_watson(x) == pytest.approx(float(sm_durbin_watson(x)), rel=1e-12)


def test_durbin_watson_of_tiny_and_degenerate_sequences() -> None:
    """Scaled before squaring: residuals of 1e-170 (an exact fit) must not underflow to 0/0."""
    x = np.array([1.0, -1.0, 1.0, -1.0])
    assert durbin_watson(x * 1e-170) == pytest.approx(durbin_watson(x), rel=1e-12)
    assert durbin_watson(x) == pytest.approx(12.0 / 4.0)
    assert durbin_watson([0.0, 0.0, 0.0]) is None
    assert durbin_watson([1.0]) is None
