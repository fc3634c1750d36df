"""Re-spin planning: when to spin the complex up again so that |Ω| stays in the domain of (4.1).

Between spin-ups the rate decays as Ω(t) = Ω_s·exp(−(t − t_s)/τ) (4.2) from the rate Ω_s at the
start of the free interval; the law (4.1) — and the spinning gravity-gradient mode with it —
holds only for Ω_min ≤ |Ω| ≤ Ω_max (:mod:`spinlab.physics.applicability`: 0.133–0.459 deg/s
for the Salyut-7 complexes). The paper reports that the complex had to be re-spun "about once
every 7–10 days" (§4). With τ uncertain, the time at which |Ω| reaches Ω_min,

    T = τ·ln(|Ω_s|/Ω_min),

is uncertain too, and increasing in τ; a spin-up at the (1 − confidence) quantile of T therefore
comes before the exit with probability ``confidence``. The plan (:func:`plan_respins`) is:

* the first spin-up at t₁ = Q₁₋c[τ·ln(|Ω_now|/Ω_min)] over the samples (0 if the rate is already
  that low);
* then every Δ = Q₁₋c[τ]·ln(Ω_r/Ω_min), Ω_r the rate a spin-up restores, until the horizon.

The schedule is then evaluated by Monte Carlo over the τ samples: per free interval the
probability that |Ω| left the domain before the next spin-up, the probability of any exit over
the horizon, |Ω| just before each spin-up, the Δω = Ω_r − |Ω| each one costs and their total,
and a forecast band of |Ω(t)| over the horizon. Two models of τ are offered:

* :data:`TAU_PER_INTERVAL` — every free interval has its own τ, drawn independently from the
  samples: the paper's reading of the spread of the six fitted τ (solar panels turned
  differently in each interval). Exits in different intervals are independent, so the
  probability of at least one exit grows with the number of intervals, roughly
  1 − confidence^n;
* :data:`TAU_COMMON` — one unknown τ for the whole horizon (a single fit's uncertainty):
  every interval exits together, so the horizon's exit probability stays ≈ 1 − confidence.

Cost
----
The Monte Carlo is vectorised over the M samples: each free interval costs a few passes over
them (draws, the decay, quantiles by partition), the forecast a quantile of τ per interval, plus
O(P·M) for the P forecast times of the first interval when its start rates are samples.
``RespinPlan.sample_steps`` = M·(intervals + forecast times) counts that work; measured on the
reference machine (2 shared cores) a sample-step costs about 20–30 ns: a 90-day plan with 11
spin-ups and 201 forecast times takes about 5 µs per sample — 0.05 s for 10,000 samples, 0.5 s
for 100,000, 5 s for 1,000,000. A caller can compare the count with its budget, e.g. run a plan
above ~4·10⁷ sample-steps (≈ 1 s) as a
job. Memory is bounded: the forecast is evaluated in blocks.

Rates are magnitudes |Ω|: the spin-up restores |Ω| = Ω_r and keeps the sense of rotation.
Times are seconds from "now", the date of the current rate; the caller adds the date.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab.fitting.decay_forecast import (
    DecayForecast,
    band_quantiles,
    checked_confidence,
    checked_tau_samples,
)
from spinlab.fitting.fit_inputs import checked_domain
from spinlab.parameter_checks import ParameterValueError, check_positive

__all__ = [
    "MAX_FORECAST_TIMES",
    "MAX_SPINUPS",
    "TAU_COMMON",
    "TAU_PER_INTERVAL",
    "RespinEvent",
    "RespinPlan",
    "plan_respins",
]

#: ``tau_model``: each free interval draws its own τ from the samples.
TAU_PER_INTERVAL = "per-interval"
#: ``tau_model``: one τ per Monte Carlo sample for the whole horizon.
TAU_COMMON = "common"
#: Most spin-ups a plan may contain (beyond, the restored rate is too close to Ω_min).
MAX_SPINUPS = 10_000
#: Most forecast times.
MAX_FORECAST_TIMES = 10_001


@dataclass(frozen=True)
class RespinEvent:
    """One planned spin-up. Seconds from now and rad/s.

    Attributes
    ----------
    time_s : float
        When, s from now.
    omega_before_median_rad_s : float
        Median of |Ω| just before the spin-up.
    omega_before_low_rad_s : float
        The (1 − confidence) quantile of |Ω| just before: with the plan's confidence |Ω| is
        at least this (by construction ≈ Ω_min).
    omega_after_rad_s : float
        |Ω| restored by the spin-up, Ω_r.
    delta_omega_mean_rad_s : float
        Mean Δω = Ω_r − |Ω| just before, over the samples.
    p_exit_before : float
        Probability that |Ω| fell below Ω_min in the free interval that ends here.
    """

    time_s: float
    omega_before_median_rad_s: float
    omega_before_low_rad_s: float
    omega_after_rad_s: float
    delta_omega_mean_rad_s: float
    p_exit_before: float


@dataclass(frozen=True)
class RespinPlan:
    """A schedule of spin-ups and its Monte Carlo evaluation, from :func:`plan_respins`.

    Attributes
    ----------
    spinups : tuple of RespinEvent
        The planned spin-ups in time order (empty when none is due within the horizon).
    n_spinups : int
        len(spinups).
    cadence_s : float
        Planned time between two spin-ups after the first, Q₁₋c[τ]·ln(Ω_r/Ω_min), s.
    first_spinup_s : float
        Planned time of the first spin-up, s from now (may lie beyond the horizon).
    total_delta_omega_mean_rad_s : float
        Mean over the samples of Σ Δω over the spin-ups within the horizon.
    total_delta_omega_quantile_rad_s : float
        Its ``confidence`` quantile: with that confidence the spin-ups cost no more.
    p_exit_per_interval : ndarray, shape (n_spinups + 1,)
        Probability of leaving the domain (|Ω| < Ω_min) in each free interval: before the
        first spin-up, between consecutive ones, and after the last up to the horizon.
    p_exit_max : float
        The largest of them.
    p_exit_horizon : float
        Probability of at least one exit over the horizon.
    forecast : DecayForecast
        Median and central ``confidence`` band of |Ω(t)| from now to the horizon under the
        plan; every spin-up time appears twice, before and after the jump.
    confidence : float
        The confidence of each free interval that the plan was built for.
    tau_model : str
        :data:`TAU_PER_INTERVAL` or :data:`TAU_COMMON`.
    n_samples : int
        Monte Carlo samples M.
    seed : int
        Seed of the per-interval draws of τ.
    sample_steps : int
        M·(free intervals + forecast times), the measure of the work (see the module notes).
    horizon_s : float
        The planning horizon, s.
    domain_rad_s : (float, float)
        (Ω_min, Ω_max).
    omega_restored_rad_s : float
        Ω_r.
    warnings : tuple of str
        What makes the plan weak (a rate already outside the domain, few samples).
    success : bool
        True: a schedule was found (bad inputs raise instead).
    message : str
        The plan in one sentence.
    """

    spinups: tuple[RespinEvent, ...]
    n_spinups: int
    cadence_s: float
    first_spinup_s: float
    total_delta_omega_mean_rad_s: float
    total_delta_omega_quantile_rad_s: float
    p_exit_per_interval: NDArray[np.float64]
    p_exit_max: float
    p_exit_horizon: float
    forecast: DecayForecast
    confidence: float
    tau_model: str
    n_samples: int
    seed: int
    sample_steps: int
    horizon_s: float
    domain_rad_s: tuple[float, float]
    omega_restored_rad_s: float
    warnings: tuple[str, ...]
    success: bool
    message: str


#: Fewer samples than this make the (1 − confidence) quantile rest on a handful of values.
_FEW_SAMPLES = 1000


def _checked_rates_now(omega_now_rad_s: float | ArrayLike, n: int) -> NDArray[np.float64]:
    try:
        rates = np.abs(np.asarray(omega_now_rad_s, dtype=np.float64))
    except (TypeError, ValueError) as exc:
        raise ParameterValueError("omega_now_rad_s", "must be a number or an array") from exc
    if rates.ndim == 0:
        rates = np.full(n, float(rates))
    if rates.shape != (n,):
        raise ParameterValueError(
            "omega_now_rad_s", f"must be a scalar or pair with tau_samples_s, shape ({n},)"
        )
    if not np.all(np.isfinite(rates)) or np.any(rates == 0.0):
        raise ParameterValueError("omega_now_rad_s", "must be finite and non-zero")
    return rates


def plan_respins(
    tau_samples_s: ArrayLike,
    omega_now_rad_s: float | ArrayLike,
    domain_rad_s: Sequence[float],
    omega_restored_rad_s: float,
    horizon_s: float,
    *,
    confidence: float = 0.95,
    tau_model: str = TAU_PER_INTERVAL,
    seed: int = 0,
    n_forecast: int = 201,
) -> RespinPlan:
    """Plan the spin-ups that keep |Ω| of the decay law (4.2) inside the domain of (4.1).

    Parameters
    ----------
    tau_samples_s : array_like, shape (M,)
        Samples of τ, s (> 0; inf for no decay): from
        :func:`~spinlab.fitting.decay_forecast.tau_samples` (mean and spread) or
        :func:`~spinlab.fitting.decay_forecast.decay_parameter_samples` (one fit).
    omega_now_rad_s : float or array_like of shape (M,)
        The current rate (either sign; its magnitude is used), or samples of it paired with
        ``tau_samples_s`` — e.g. Ω₀ⱼ·exp(−(t_now − t₀)/τⱼ) for samples of a fit.
    domain_rad_s : (float, float)
        (Ω_min, Ω_max) on |Ω|, rad/s, 0 <= Ω_min < Ω_max; e.g. from
        :func:`~spinlab.physics.applicability.applicability_domain`.
    omega_restored_rad_s : float
        |Ω| a spin-up restores, rad/s, Ω_min < Ω_r <= Ω_max.
    horizon_s : float
        How far ahead to plan, s (> 0).
    confidence : float, optional
        Probability, per free interval, that |Ω| stays >= Ω_min until the next spin-up.
    tau_model : {"per-interval", "common"}, optional
        Whether each free interval draws its own τ (:data:`TAU_PER_INTERVAL`) or one τ holds
        for the whole horizon (:data:`TAU_COMMON`); see the module notes. The first interval
        always uses the samples as given, paired with ``omega_now_rad_s``.
    seed : int, optional
        Seed of the draws of τ for the later intervals (per-interval model).
    n_forecast : int, optional
        Number of evenly spaced forecast times over [0, horizon], 2 ≤ n ≤ 10,001.

    Returns
    -------
    RespinPlan

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) before any computation for: τ samples that are not positive, rates
        that do not pair or are zero, a domain that is not 0 <= lo < hi or has Ω_min = 0 (the
        rate never reaches it), a restored rate outside (Ω_min, Ω_max], a horizon <= 0, a
        confidence outside (0, 1), an unknown ``tau_model``, a bad ``n_forecast``, or a plan
        that would need more than :data:`MAX_SPINUPS` spin-ups.
    """
    tau = checked_tau_samples(tau_samples_s)
    m = tau.size
    rates_now = _checked_rates_now(omega_now_rad_s, m)
    lo, hi = checked_domain(domain_rad_s)
    if lo == 0.0:
        raise ParameterValueError(
            "domain_rad_s", "Ω_min must be > 0: the decay (4.2) never reaches |Ω| = 0"
        )
    restored = check_positive("omega_restored_rad_s", omega_restored_rad_s)
    if not lo < restored <= hi:
        raise ParameterValueError(
            "omega_restored_rad_s",
            f"must lie in the domain (Ω_min, Ω_max] = ({lo!r}, {hi!r}] rad/s, got {restored!r}",
        )
    horizon = check_positive("horizon_s", horizon_s)
    c = checked_confidence(confidence)
    if tau_model not in (TAU_PER_INTERVAL, TAU_COMMON):
        raise ParameterValueError(
            "tau_model", f"must be {TAU_PER_INTERVAL!r} or {TAU_COMMON!r}, got {tau_model!r}"
        )
    if (
        isinstance(n_forecast, bool)
        or not isinstance(n_forecast, (int, np.integer))
        or not 2 <= n_forecast <= MAX_FORECAST_TIMES
    ):
        raise ParameterValueError(
            "n_forecast", f"must be an integer in [2, {MAX_FORECAST_TIMES}], got {n_forecast!r}"
        )

    warnings: list[str] = []
    level = 1.0 - c
    # The "lower" order statistic: at most a fraction 1 − c of the samples lies below it, and
    # it is defined for samples of τ = ∞ too (no interpolation between inf and a number).
    tau_low = float(np.quantile(tau, level, method="lower"))
    margin = np.log(np.maximum(rates_now, lo) / lo)
    # a rate at Ω_min exits now whatever τ (also τ = ∞, where the product would be NaN)
    with np.errstate(invalid="ignore"):
        exit_now = np.where(margin > 0.0, tau * margin, 0.0)
    first = max(0.0, float(np.quantile(exit_now, level, method="lower")))
    cadence = tau_low * math.log(restored / lo)
    times: NDArray[np.float64] = np.empty(0)
    if first < horizon:
        later = (horizon - first) / cadence
        if not later < MAX_SPINUPS:
            raise ParameterValueError(
                "omega_restored_rad_s",
                f"the plan would need more than {MAX_SPINUPS} spin-ups over the horizon: the "
                "restored rate is too close to Ω_min (or the horizon too long)",
            )
        candidates = first + cadence * np.arange(1 + math.floor(later), dtype=np.float64)
        times = candidates[candidates < horizon]
    if float(np.mean(rates_now < lo)) > level:
        warnings.append(
            "the current rate is already below Ω_min (with more than the allowed probability): "
            "spin up now"
        )
    if float(np.mean(rates_now > hi)) > level:
        warnings.append(
            "the current rate is above Ω_max: the decay law (4.1) is not validated there, and "
            "the first interval is planned with it all the same"
        )
    if m < _FEW_SAMPLES:
        warnings.append(
            f"only {m} τ samples: the {level:g} quantile that sets the schedule rests on "
            f"about {max(1, round(level * m))} of them"
        )

    grid = np.linspace(0.0, horizon, int(n_forecast))
    starts = np.concatenate(([0.0], times))
    ends = np.concatenate((times, [horizon]))
    rng = np.random.default_rng(seed)
    exits = np.zeros(m, dtype=np.bool_)
    total_dw = np.zeros(m)
    p_exit = np.empty(starts.size)
    events: list[RespinEvent] = []
    f_t: list[NDArray[np.float64]] = []
    f_q: list[NDArray[np.float64]] = []
    for k, (t_start, t_end) in enumerate(zip(starts, ends, strict=True)):
        start = rates_now if k == 0 else restored
        tau_k = tau if k == 0 or tau_model == TAU_COMMON else tau[rng.integers(0, m, m)]
        end = start * np.exp(-(t_end - t_start) / tau_k)
        out_k = end < lo
        p_exit[k] = float(np.mean(out_k))
        exits |= out_k
        inside = grid[(grid > t_start) & (grid < t_end)]
        seg_t = np.concatenate(([t_start], inside, [t_end]))
        f_t.append(seg_t)
        f_q.append(band_quantiles(start, tau_k, seg_t - t_start, c))
        if k < times.size:
            dw = restored - end
            total_dw += dw
            events.append(
                RespinEvent(
                    time_s=float(t_end),
                    omega_before_median_rad_s=float(np.median(end)),
                    omega_before_low_rad_s=float(np.quantile(end, level)),
                    omega_after_rad_s=restored,
                    delta_omega_mean_rad_s=float(np.mean(dw)),
                    p_exit_before=p_exit[k],
                )
            )
    q = np.concatenate(f_q, axis=1)
    forecast = DecayForecast(
        t_s=np.concatenate(f_t),
        median_rad_s=q[1],
        lower_rad_s=q[0],
        upper_rad_s=q[2],
        confidence=c,
        n_samples=m,
    )
    n_spinups = len(events)
    message = (
        f"{n_spinups} spin-up(s) within the horizon, the first after {first / 86400.0:.3g} d, "
        f"then every {cadence / 86400.0:.3g} d: in each free interval |Ω| stays >= Ω_min with "
        f"probability {c:g}; over the horizon with probability {1.0 - float(np.mean(exits)):.3g}"
    )
    return RespinPlan(
        spinups=tuple(events),
        n_spinups=n_spinups,
        cadence_s=cadence,
        first_spinup_s=first,
        total_delta_omega_mean_rad_s=float(np.mean(total_dw)),
        total_delta_omega_quantile_rad_s=float(np.quantile(total_dw, c)),
        p_exit_per_interval=p_exit,
        p_exit_max=float(np.max(p_exit)),
        p_exit_horizon=float(np.mean(exits)),
        forecast=forecast,
        confidence=c,
        tau_model=tau_model,
        n_samples=m,
        seed=seed,
        sample_steps=m * (starts.size + int(forecast.t_s.size)),
        horizon_s=horizon,
        domain_rad_s=(lo, hi),
        omega_restored_rad_s=restored,
        warnings=tuple(warnings),
        success=True,
        message=message,
    )
