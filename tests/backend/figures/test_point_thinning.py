"""Min/max thinning of dense series for drawing: bounded, ordered, and keeping every extreme."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from spinlab.figures.point_thinning import (
    MAX_FIGURE_POINTS,
    MAX_TRACE_POINTS,
    thinned_indices,
    trace_budget,
)

series = st.lists(
    st.one_of(st.none(), st.floats(-1e6, 1e6, allow_nan=False)), min_size=0, max_size=3000
)


@settings(max_examples=60, deadline=None)
@given(values=series, budget=st.integers(4, 500))
def test_thinning_keeps_at_most_the_budget_in_time_order_with_the_extremes(
    values: list[float | None], budget: int
) -> None:
    keep = thinned_indices(values, budget)
    assert len(keep) <= budget
    assert np.all(np.diff(keep) > 0)
    if len(values) <= budget:
        assert keep.tolist() == list(range(len(values)))
        return
    assert keep[0] == 0 and keep[-1] == len(values) - 1
    present = [v for v in values if v is not None]
    if present:
        drawn = [values[i] for i in keep if values[i] is not None]
        assert min(present) in drawn and max(present) in drawn


def test_a_single_spike_in_a_long_series_is_drawn() -> None:
    t = np.linspace(0.0, 9.0, 100_500)
    omega = 0.45 * np.exp(-t / 7.0)
    omega[54_321] += 0.2
    keep = thinned_indices(omega.tolist(), MAX_TRACE_POINTS)
    assert len(keep) <= MAX_TRACE_POINTS
    assert 54_321 in keep
    # the curve's shape is kept: the drawn points lie on it and span the whole time range
    drawn = omega[keep]
    assert math.isclose(float(drawn.max()), float(omega.max()))
    assert float(np.max(np.diff(t[keep]))) < 2 * 9.0 / (MAX_TRACE_POINTS // 2)


def test_the_figure_budget_is_shared_by_its_traces() -> None:
    assert trace_budget(1) == MAX_TRACE_POINTS
    assert trace_budget(50) * 50 <= MAX_FIGURE_POINTS
    assert trace_budget(10**6) == 4
