"""Splitting a log into free-motion intervals, and the checks each interval must pass.

In §4 of the damping paper every free-motion interval of Salyut-7–Kosmos-1686 is bounded by
two consecutive spin-ups, and between them ω₁ only decays, as (4.1) τΩ' + Ω = 0 says. A log
without an ``interval`` column is therefore split where that stops being true:

- at a spin-up: |ω₁| rises from one sample to the next by more than a threshold tied to the
  measurement accuracy, and
- at a gap: two consecutive samples further apart than a maximum silence, which probably hides
  a spin-up that was not sampled.

The sample after the boundary starts the new interval. Times are checked only afterwards,
interval by interval, because the paper's logs have a spin-up and a measurement on one day
(interval 1 ends on 7.10.1986, interval 2 starts then).

All functions work on whole arrays; indices are positions in the log's sample order.
"""

from __future__ import annotations

import operator
from collections.abc import Sequence
from itertools import islice

import numpy as np
from numpy.typing import NDArray


def free_motion_starts(
    t_s: NDArray[np.float64],
    omega_rad_s: NDArray[np.float64],
    *,
    spinup_threshold_rad_s: float,
    max_gap_s: float,
) -> NDArray[np.intp]:
    """First sample of every free-motion interval, by the spin-up and gap rules.

    Parameters
    ----------
    t_s : ndarray, shape (n,)
        Log time of each sample in s, in file order (not necessarily increasing).
    omega_rad_s : ndarray, shape (n,)
        ω₁ of each sample in rad/s.
    spinup_threshold_rad_s : float
        A rise |ω₁[i]| − |ω₁[i−1]| above this (rad/s) makes sample i start an interval.
    max_gap_s : float
        A step t[i] − t[i−1] above this (s) makes sample i start an interval.

    Returns
    -------
    ndarray of intp, shape (k,)
        Increasing start indices; the first is 0. Empty for an empty log.
    """
    if t_s.shape[0] == 0:
        return np.zeros(0, dtype=np.intp)
    # Differences of finite values can overflow to ±inf, which still compare correctly.
    with np.errstate(over="ignore", invalid="ignore"):
        rise = np.diff(np.abs(omega_rad_s))
        step = np.diff(t_s)
    boundary = (rise > spinup_threshold_rad_s) | (step > max_gap_s)
    starts = np.flatnonzero(boundary) + 1
    return np.concatenate((np.zeros(1, dtype=np.intp), starts.astype(np.intp)))


def change_points(values: Sequence[str]) -> NDArray[np.intp]:
    """Index of the first value and of every value that differs from the one before it.

    The comparison runs at C speed (``map`` of ``operator.ne``), without an array of strings:
    a column of 100,000 labels costs milliseconds. Equal neighbours stay equal after any
    per-value transformation, so callers that strip or validate labels need do it only here.
    """
    n = len(values)
    if n == 0:
        return np.zeros(0, dtype=np.intp)
    differs = np.fromiter(
        map(operator.ne, islice(values, 1, None), values), dtype=bool, count=n - 1
    )
    return np.concatenate((np.zeros(1, dtype=np.intp), np.flatnonzero(differs) + 1))


def label_run_starts(labels: Sequence[str]) -> tuple[NDArray[np.intp], int | None]:
    """Start of every run of equal labels, and the first run whose label appeared before.

    Parameters
    ----------
    labels : sequence of str, length n
        The ``interval`` label of each sample, in file order.

    Returns
    -------
    starts : ndarray of intp, shape (k,)
        Index of the first sample of each run of equal consecutive labels.
    repeated : int or None
        Index of the first sample whose run repeats an earlier run's label (the rows of one
        interval are not contiguous), or ``None``.
    """
    if len(labels) == 0:
        return np.zeros(0, dtype=np.intp), None
    array = np.asarray(labels, dtype=str)
    changes = np.flatnonzero(array[1:] != array[:-1]) + 1
    starts = np.concatenate((np.zeros(1, dtype=np.intp), changes.astype(np.intp)))
    seen: set[str] = set()
    for start in starts.tolist():
        label = labels[start]
        if label in seen:
            return starts, start
        seen.add(label)
    return starts, None


def times_since_interval_start(
    t_s: NDArray[np.float64], starts: NDArray[np.intp]
) -> NDArray[np.float64]:
    """Each sample's time minus the time of its interval's first sample.

    Parameters
    ----------
    t_s : ndarray, shape (n,)
        Log time of each sample (any unit).
    starts : ndarray of intp, shape (k,)
        First sample of each interval, increasing, starting with 0.

    Returns
    -------
    ndarray, shape (n,)
        Zero at every interval start. Entries overflow to ±inf when an interval spans more
        than a double can hold; the caller checks.
    """
    lengths = np.diff(np.append(starts, t_s.shape[0]))
    with np.errstate(over="ignore", invalid="ignore"):
        return t_s - np.repeat(t_s[starts], lengths)


def first_unordered_sample(
    t_s: NDArray[np.float64], starts: NDArray[np.intp]
) -> tuple[int, float] | None:
    """First sample not strictly later than its predecessor in the same interval.

    Parameters
    ----------
    t_s : ndarray, shape (n,)
        Time of each sample (any unit), best relative to its interval's start: a step that
        only vanishes in that form, by rounding, is caught too.
    starts : ndarray of intp, shape (k,)
        First sample of each interval, increasing, starting with 0.

    Returns
    -------
    (index, step) or None
        The offending sample and t[index] − t[index−1] (0 for a duplicate time, negative when
        time goes back); ``None`` when every interval is strictly increasing.
    """
    with np.errstate(over="ignore", invalid="ignore"):
        step = np.diff(t_s)
    bad = step <= 0.0
    # A step into the first sample of an interval belongs to no interval.
    bad[starts[1:] - 1] = False
    offending = np.flatnonzero(bad)
    if offending.shape[0] == 0:
        return None
    index = int(offending[0]) + 1
    return index, float(step[index - 1])


def interval_bounds(starts: NDArray[np.intp], n: int) -> list[tuple[int, int]]:
    """``(begin, end)`` slice bounds of every interval of an ``n``-sample log."""
    begins = starts.tolist()
    ends = [*begins[1:], n]
    return list(zip(begins, ends, strict=True))
