"""Full equations against the averaged theory and the fitted decay time.

:func:`compare_with_averaged` sets the slow trend of a full simulation (per-revolution mean of
ω₁) beside the averaged law (2.8)/(2.9) and the closed form (3.4), and the decay time τ that the
spin-decay fitter (4.2) finds on the simulated ω₁ beside the τ the averaged theory predicts:
the local −Ω/Ω̇ of (3.3) and, for κ₂ = 0, the exponential limit 1/(εα), α = a/b². A run with
the viscous-fluid damper (:mod:`spinlab.physics.fluid_damper_motion`) is compared with its exact
average (cos²β₀ kept, with the external moment's ⟨m₁⟩) and with (3.1).

It is a fitting module because it runs the fitter (4.2) on a simulation; the checks of the
inputs of the orientation regime are :mod:`spinlab.physics.orientation_checks`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from spinlab.fitting.spin_decay import fit_interval
from spinlab.physics.averaged_decay import (
    decay_law,
    fluid_alpha_per_s,
    flywheel_coefficients,
    rate_33,
)
from spinlab.physics.averaged_evolution import averaged_evolution
from spinlab.physics.external_moments import (
    averaged_rate_with_moment,
    fluid_with_moment_closed_form,
)
from spinlab.physics.fluid_damper_motion import FluidSimulationResult
from spinlab.physics.satellite_motion import SimulationResult

__all__ = ["AveragedComparison", "compare_with_averaged"]


@dataclass(frozen=True)
class AveragedComparison:
    """Full solution against the averaged theory, on the simulation's samples.

    Attributes
    ----------
    t_s : ndarray, shape (m,)
        The simulation's sample times, s.
    trend_rad_s : ndarray, shape (m,)
        Slow trend of ω₁ (one-revolution running mean), rad/s.
    averaged_rad_s : ndarray, shape (m,)
        Ω(t) of the exact averaged law (cos²β₀ kept) from Ω(0) = ω₁(0), rad/s.
    closed_form_rad_s : ndarray, shape (m,)
        Ω(t) of (3.4) (cos²β₀ ≈ 1) from the same start, rad/s; (3.1) with the external
        moment for the fluid damper.
    residual_rad_s : ndarray, shape (m,)
        trend − averaged, rad/s.
    max_relative_deviation : float
        max |trend − averaged| / |averaged| over the samples where the trend is defined.
    tau_fit_s : float
        τ of the least-squares fit of (4.2) to the simulated ω₁ samples, s.
    tau_fit_averaged_s : float
        τ of the same fit to the averaged law on the same samples, s.
    tau_local_s : ndarray, shape (m,)
        −Ω/Ω̇ of (3.3) along the averaged Ω(t), s. Not monotonic in general: it dips to
        b²/(εa) where Ω crosses c. For the fluid damper −Ω/Ω̇ of (3.1) with the moment.
    tau_exponential_s : float or None
        1/(εα) with α = a/b², the κ₂ = 0, |Ω| ≪ b limit; None when κ₂ > 0. For the fluid
        damper 1/(εα + k/A) of (3.1), None with a constant moment.
    """

    t_s: NDArray[np.float64]
    trend_rad_s: NDArray[np.float64]
    averaged_rad_s: NDArray[np.float64]
    closed_form_rad_s: NDArray[np.float64]
    residual_rad_s: NDArray[np.float64]
    max_relative_deviation: float
    tau_fit_s: float
    tau_fit_averaged_s: float
    tau_local_s: NDArray[np.float64]
    tau_exponential_s: float | None


def compare_with_averaged(sim: SimulationResult | FluidSimulationResult) -> AveragedComparison:
    """Compare a full simulation with the averaged law (2.8)/(2.9), (3.3)/(3.4) and the fit (4.2).

    Raises
    ------
    ValueError
        If the simulation did not succeed (nothing to compare).
    """
    if not sim.success:
        raise ValueError(f"the simulation failed: {sim.message}")
    if isinstance(sim, FluidSimulationResult):
        return _compare_fluid(sim)
    if not sim.moment.is_zero:
        return _compare_flywheel_with_moment(sim)
    t = sim.t_s
    w_start = float(sim.omega1_rad_s[0])
    avg = decay_law(sim.lam, sim.omega0_rad_s, sim.damper, w_start, t, law="exact-average")
    closed = decay_law(sim.lam, sim.omega0_rad_s, sim.damper, w_start, t, law="closed-form")
    trend = sim.omega1_trend_rad_s
    residual = trend - avg.omega_rad_s
    ok = np.isfinite(residual)
    max_rel = (
        float(np.max(np.abs(residual[ok]) / np.abs(avg.omega_rad_s[ok]))) if ok.any() else math.nan
    )
    fit = fit_interval(t, sim.omega1_rad_s)
    fit_avg = fit_interval(t, avg.omega_rad_s)
    coef = flywheel_coefficients(sim.lam, sim.omega0_rad_s, sim.damper)

    def tau_33(w: float) -> float:
        r = rate_33(coef, w)
        return math.inf if r == 0.0 else -w / r

    tau_exp: float | None = None
    if sim.damper.kappa2_per_s2 == 0.0 and coef.a * coef.eps > 0.0:
        tau_exp = coef.b**2 / (coef.eps * coef.a)
    return AveragedComparison(
        t_s=t,
        trend_rad_s=trend,
        averaged_rad_s=avg.omega_rad_s,
        closed_form_rad_s=closed.omega_rad_s,
        residual_rad_s=residual,
        max_relative_deviation=max_rel,
        tau_fit_s=fit.tau_s,
        tau_fit_averaged_s=fit_avg.tau_s,
        tau_local_s=np.array([tau_33(float(w)) for w in avg.omega_rad_s]),
        tau_exponential_s=tau_exp,
    )


def _compare_flywheel_with_moment(sim: SimulationResult) -> AveragedComparison:
    """:func:`compare_with_averaged` for the flywheel with an external moment.

    (3.3)/(3.4) have no term for ⟨m₁⟩, so both laws are (2.9) integrated with it: the exact
    average (cos²β₀ kept) and its cos²β₀ ≈ 1 form, the counterpart of (3.4). The local τ is
    −Ω/Ω̇ of the exact one; no single exponential τ exists.
    """
    t = sim.t_s
    w_start = float(sim.omega1_rad_s[0])
    avg = averaged_evolution(
        sim.lam, sim.omega0_rad_s, sim.damper, w_start, t, moment=sim.moment
    ).omega_rad_s
    closed = averaged_evolution(
        sim.lam, sim.omega0_rad_s, sim.damper, w_start, t, moment=sim.moment, exact_cos2=False
    ).omega_rad_s
    trend = sim.omega1_trend_rad_s
    residual = trend - avg
    ok = np.isfinite(residual)
    max_rel = float(np.max(np.abs(residual[ok]) / np.abs(avg[ok]))) if ok.any() else math.nan
    rates = np.array(
        [
            averaged_rate_with_moment(sim.lam, sim.omega0_rad_s, sim.damper, sim.moment, float(w))
            for w in avg
        ]
    )
    with np.errstate(divide="ignore", invalid="ignore"):
        tau_local = np.where(rates != 0.0, -avg / rates, np.inf)
    return AveragedComparison(
        t_s=t,
        trend_rad_s=trend,
        averaged_rad_s=avg,
        closed_form_rad_s=closed,
        residual_rad_s=residual,
        max_relative_deviation=max_rel,
        tau_fit_s=fit_interval(t, sim.omega1_rad_s).tau_s,
        tau_fit_averaged_s=fit_interval(t, avg).tau_s,
        tau_local_s=np.asarray(tau_local, dtype=np.float64),
        tau_exponential_s=None,
    )


def _compare_fluid(sim: FluidSimulationResult) -> AveragedComparison:
    """:func:`compare_with_averaged` for the viscous-fluid damper (and external moment)."""
    t = sim.t_s
    w_start = float(sim.omega1_rad_s[0])
    damper = sim.damper.averaged()
    avg = averaged_evolution(
        sim.lam, sim.omega0_rad_s, damper, w_start, t, moment=sim.moment
    ).omega_rad_s
    closed = fluid_with_moment_closed_form(
        sim.lam, sim.omega0_rad_s, damper, sim.moment, w_start, t, law="closed-form"
    )
    trend = sim.omega1_trend_rad_s
    residual = trend - avg
    ok = np.isfinite(residual)
    max_rel = float(np.max(np.abs(residual[ok]) / np.abs(avg[ok]))) if ok.any() else math.nan
    rate = fluid_alpha_per_s(sim.lam, sim.omega0_rad_s, damper) + sim.moment.linear_over_a_per_s
    m = sim.moment.constant_over_a_rad_s2
    with np.errstate(divide="ignore"):
        tau_local = np.where(rate * avg - m != 0.0, avg / (rate * avg - m), np.inf)
    tau_exp = 1.0 / rate if m == 0.0 and rate > 0.0 else None
    return AveragedComparison(
        t_s=t,
        trend_rad_s=trend,
        averaged_rad_s=avg,
        closed_form_rad_s=closed,
        residual_rad_s=residual,
        max_relative_deviation=max_rel,
        tau_fit_s=fit_interval(t, sim.omega1_rad_s).tau_s,
        tau_fit_averaged_s=fit_interval(t, avg).tau_s,
        tau_local_s=np.asarray(tau_local, dtype=np.float64),
        tau_exponential_s=tau_exp,
    )
