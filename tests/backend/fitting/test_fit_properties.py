"""Property test: any finite, increasing series gets a fit or a clear ValueError/RuntimeError.

The service maps those two to 422; anything else would be a 500.
"""

from __future__ import annotations

import numpy as np
from hypothesis import example, given, settings
from hypothesis import strategies as st

from spinlab.fitting import fit_interval

rates = st.floats(min_value=-1.0, max_value=1.0, allow_nan=False, allow_infinity=False)
gaps = st.floats(min_value=1.0, max_value=5.0 * 86400.0, allow_nan=False, allow_infinity=False)


@settings(max_examples=300, deadline=None)
# Found by this test: weights that underflow (rates far below sigma) divided by zero.
@example(data=[(1.0, 1e-300), (1.0, 1e-301), (1.0, 1e-302)], weighted=True)
@given(
    data=st.lists(st.tuples(gaps, rates), min_size=2, max_size=40),
    weighted=st.booleans(),
)
def test_fit_never_fails_unexpectedly(data: list[tuple[float, float]], weighted: bool) -> None:
    t = np.concatenate([[0.0], np.cumsum([g for g, _ in data[1:]])])
    omega = np.array([w for _, w in data])
    try:
        fit = fit_interval(t, omega, sigma_rad_s=1e-4 if weighted else None)
    except (ValueError, RuntimeError):
        return
    assert fit.fitted_rad_s.shape == omega.shape
    lo, hi = fit.tau_ci95_s
    if lo is not None:
        assert lo <= fit.tau_s
    if hi is not None:
        assert hi >= fit.tau_s
