"""Thinning of a dense measured series for drawing, so that a figure's size is bounded.

A figure of one interval of 100,500 measurements made a 14 MB report: every point went into the
figure JSON twice (decay and residuals) although a chart a thousand pixels wide cannot show more
than a few thousand. A series longer than its budget is cut into equal-count bins along time and
each bin keeps its smallest and its largest value, in time order (min/max decimation, as
oscilloscopes and plotly-resampler draw long signals). Unlike every-k-th sampling, this keeps
every spike and the envelope of the noise, so an outlier or a re-spin jump is still seen; the
fitted curve is drawn from the model, not from the points, and stays exact.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

#: Points one measured trace draws at most.
MAX_TRACE_POINTS = 2_000
#: Measured points one figure draws at most, over all its traces: 50 intervals drawn
#: (``max_figure_intervals``) share it, so a figure's JSON stays below about 1.5 MB.
MAX_FIGURE_POINTS = 20_000


def trace_budget(n_traces: int) -> int:
    """Points each of ``n_traces`` measured traces of one figure may draw."""
    return max(4, min(MAX_TRACE_POINTS, MAX_FIGURE_POINTS // max(1, n_traces)))


def thinned_indices(values: Sequence[float | None], budget: int) -> NDArray[np.intp]:
    """Indices (increasing) of at most ``budget`` points of ``values`` that draw like all of them.

    Parameters
    ----------
    values : sequence of float or None, shape (n,)
        The series in time order; None (or NaN) entries are never chosen as a bin's extreme
        unless the whole bin is missing.
    budget : int
        Most points to keep, at least 4 (the first, the last, one bin's min and max).

    Returns
    -------
    ndarray of intp
        All indices when ``n <= budget``; otherwise the first and last index and, for each of
        ``(budget - 2) // 2`` consecutive bins of equal count (the last may be shorter), the
        index of its minimum and of its maximum.
    """
    if budget < 4:
        raise ValueError(f"budget must be at least 4 points, got {budget}")
    n = len(values)
    if n <= budget:
        return np.arange(n, dtype=np.intp)
    y = np.array([np.nan if v is None else v for v in values], dtype=np.float64)
    n_bins = (budget - 2) // 2
    width = -(-n // n_bins)
    # Pad to whole bins; a missing value is never a bin's extreme (±inf loses both contests).
    padded = np.full(n_bins * width, np.nan)
    padded[:n] = y
    bins = padded.reshape(n_bins, width)
    missing = np.isnan(bins)
    offsets = np.arange(n_bins, dtype=np.intp) * width
    lowest = offsets + np.argmin(np.where(missing, np.inf, bins), axis=1)
    highest = offsets + np.argmax(np.where(missing, -np.inf, bins), axis=1)
    keep = np.concatenate(([0, n - 1], lowest, highest))
    return np.unique(keep[keep < n]).astype(np.intp)


def thinning_note(drawn: int, total: int) -> str:
    """The line a hover label or subtitle gives a thinned trace."""
    return f"{drawn:,} of {total:,} points drawn (min and max per time bin)"
