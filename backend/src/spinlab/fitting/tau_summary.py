"""Statistics of the decay times τ of (4.2) across free-motion intervals, §4 of the damping paper.

The paper quotes the mean and the standard deviation of τ over the six Salyut-7–Kosmos-1686
intervals (8.5 d and 1.46 d: the sample deviation, with n − 1) and remarks on the unexpectedly
large spread. Besides those two numbers this module gives the inverse-variance weighted mean
and the χ² test of the hypothesis that one τ fits every interval, which puts a number on that
remark.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.stats import chi2 as chi2_dist

from spinlab.parameter_checks import ParameterValueError

__all__ = ["TauSummary", "summarize_taus"]


@dataclass(frozen=True)
class TauSummary:
    """Across-interval statistics of τ, from :func:`summarize_taus`. Seconds throughout.

    Attributes
    ----------
    n_intervals : int
        Number of intervals given.
    used_in_mean : tuple of int
        Indices of the intervals with a finite τ, which enter the mean and the deviation.
    tau_mean_s : float or None
        Arithmetic mean of the finite τ; ``None`` if there is none.
    tau_std_s : float or None
        Sample standard deviation (n − 1 in the denominator) of the finite τ; ``None`` for
        fewer than two.
    used_in_weighted : tuple of int
        Indices of the intervals with a finite τ and a finite positive standard error, which
        enter the weighted statistics.
    tau_weighted_s : float or None
        Inverse-variance weighted mean Σ(τᵢ/sᵢ²)/Σ(1/sᵢ²); ``None`` if no interval qualifies.
    tau_weighted_stderr_s : float or None
        Its standard error (Σ 1/sᵢ²)^(−½).
    chi2 : float or None
        Σ ((τᵢ − τ_w)/sᵢ)² over the weighted intervals: the statistic of the hypothesis that
        one τ fits them all; ``None`` for fewer than two weighted intervals.
    dof : int or None
        Its degrees of freedom, (number of weighted intervals) − 1.
    p_value : float or None
        P(χ²_dof ≥ chi2): small values reject a common τ.
    warnings : tuple of str
        Which intervals were left out of which statistic, and why.
    """

    n_intervals: int
    used_in_mean: tuple[int, ...]
    tau_mean_s: float | None
    tau_std_s: float | None
    used_in_weighted: tuple[int, ...]
    tau_weighted_s: float | None
    tau_weighted_stderr_s: float | None
    chi2: float | None
    dof: int | None
    p_value: float | None
    warnings: tuple[str, ...]


def _name(index: int, labels: Sequence[str] | None) -> str:
    return f"interval {labels[index]!r}" if labels is not None else f"interval #{index + 1}"


def summarize_taus(
    taus_s: Sequence[float],
    tau_stderrs_s: Sequence[float | None],
    *,
    labels: Sequence[str] | None = None,
) -> TauSummary:
    """Mean, sample deviation, weighted mean and χ² consistency test of decay times τ of (4.2).

    Parameters
    ----------
    taus_s : sequence of float, length n >= 1
        Decay time of each interval (s), > 0; ``math.inf`` (an interval without decay) is
        accepted and left out of every statistic with a warning.
    tau_stderrs_s : sequence of float or None, length n
        Standard error of each τ (s). ``None``, NaN or inf mark an interval without an error bar
        (e.g. a two-point fit); a zero error bar (an exact fit) cannot be weighted either.
        Those intervals are left out of the weighted statistics with a warning.
    labels : sequence of str, optional
        Interval names for the warnings; positions (#1, #2, ...) otherwise.

    Returns
    -------
    TauSummary

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) for an empty input, lengths that differ, a τ that is NaN or <= 0, or
        a negative standard error.
    """
    n = len(taus_s)
    if n == 0:
        raise ParameterValueError("taus_s", "needs at least one interval")
    if len(tau_stderrs_s) != n:
        raise ParameterValueError(
            "tau_stderrs_s", f"must have one entry per τ ({n}), got {len(tau_stderrs_s)}"
        )
    if labels is not None and len(labels) != n:
        raise ParameterValueError("labels", f"must have one entry per τ ({n}), got {len(labels)}")

    warnings: list[str] = []
    finite: list[int] = []
    weighted: list[int] = []
    weighted_stderrs: list[float] = []
    for i in range(n):
        tau = float(taus_s[i])
        if math.isnan(tau) or tau <= 0.0:
            raise ParameterValueError("taus_s", f"entry {i} must be positive, got {tau!r}")
        raw = tau_stderrs_s[i]
        stderr = math.nan if raw is None else float(raw)
        if stderr < 0.0:
            raise ParameterValueError(
                "tau_stderrs_s", f"entry {i} must not be negative, got {stderr!r}"
            )
        if math.isinf(tau):
            warnings.append(f"{_name(i, labels)}: no decay (τ = ∞), left out of all statistics")
            continue
        finite.append(i)
        if not math.isfinite(stderr):
            warnings.append(
                f"{_name(i, labels)}: τ has no standard error, left out of the weighted mean "
                "and the χ² test"
            )
        elif stderr == 0.0:
            warnings.append(
                f"{_name(i, labels)}: τ has a zero standard error (exact fit) and cannot be "
                "weighted, left out of the weighted mean and the χ² test"
            )
        else:
            weighted.append(i)
            weighted_stderrs.append(stderr)

    tau_arr = np.array([float(t) for t in taus_s])
    mean = std = None
    if finite:
        sample = tau_arr[finite]
        mean = float(np.mean(sample))
        if sample.size >= 2:
            std = float(np.std(sample, ddof=1))

    tau_w = tau_w_err = chi2 = p_value = None
    dof = None
    if weighted:
        tw = tau_arr[weighted]
        inv_var = 1.0 / np.array(weighted_stderrs) ** 2
        total = float(np.sum(inv_var))
        tau_w = float(np.dot(inv_var, tw) / total)
        tau_w_err = 1.0 / math.sqrt(total)
        if len(weighted) >= 2:
            chi2 = float(np.dot(inv_var, (tw - tau_w) ** 2))
            dof = len(weighted) - 1
            p_value = float(chi2_dist.sf(chi2, dof))
        else:
            warnings.append("only one interval has a standard error: no χ² test of a common τ")

    return TauSummary(
        n_intervals=n,
        used_in_mean=tuple(finite),
        tau_mean_s=mean,
        tau_std_s=std,
        used_in_weighted=tuple(weighted),
        tau_weighted_s=tau_w,
        tau_weighted_stderr_s=tau_w_err,
        chi2=chi2,
        dof=dof,
        p_value=p_value,
        warnings=tuple(warnings),
    )
