"""The full equations of motion (1.1)–(1.2) as a request: bounds, pricing, run, comparison.

A request is checked against the physics and the synchronous bounds (samples, tolerance,
duration, the time budget priced by a trial run) before the run; the run is compared with the
averaged law and decimated to the requested points, in API units. A run that starts below the
largest resonance of (2.7), or reaches it, is compared with (2.8) integrated between and
through the resonances (§2, after (2.8)), per revolution and stretch by stretch between the
passages: what the full equations actually do there.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from typing import Any

import numpy as np

from spinlab import units
from spinlab.errors import ComputationFailed, LimitExceeded, ParameterError, rename_field
from spinlab.figures import orientation as orientation_figures
from spinlab.fitting.orientation_comparison import AveragedComparison, compare_with_averaged
from spinlab.fitting.spin_decay import fit_interval
from spinlab.json_numbers import finite_or_none, series_json
from spinlab.limits import require_at_least, require_at_most, time_budget_remaining
from spinlab.physics.applicability import ApplicabilityDomain
from spinlab.physics.averaged_decay import decay_law
from spinlab.physics.averaged_evolution import averaged_evolution
from spinlab.physics.conical_precession import beta0_rad, p0_rad_s
from spinlab.physics.dampers import FluidCavityDamper, FlywheelDamper, flywheel_damper
from spinlab.physics.external_moments import ExternalMoment, fluid_with_moment_closed_form
from spinlab.physics.fluid_damper_motion import FluidSimulationResult, simulate_fluid
from spinlab.physics.resonance_crossing import (
    DeviationSegment,
    ResonanceCrossingComparison,
    compare_across_resonance,
)
from spinlab.physics.satellite_motion import SimulationResult, simulate
from spinlab.schemas.orientation import OrientationSimulationOut, SimulationRequest
from spinlab.services.orientation.applicability import (
    applicability_json,
    domain_of,
    domain_warnings,
    resonance_json,
)
from spinlab.services.orientation.dampers import averaged_damper_of, full_damper_from
from spinlab.services.orientation.evolution import (
    evolution_json,
    evolution_warnings,
    moment_from,
    needs_evolution,
)
from spinlab.services.orientation.field_errors import api_fields, guarded
from spinlab.services.orientation.inputs import (
    checked_inputs,
    days,
    deg,
    finite_series_json,
    synchronous_limit_days,
)
from spinlab.services.orientation.preset import (
    PRESET_AXIS,
    PRESET_FLYWHEEL,
    PRESET_LAMBDA,
    PRESET_OMEGA0_DEG_S,
    PRESET_OMEGA_INITIAL_DEG_S,
)
from spinlab.settings import Settings

_log = logging.getLogger("spinlab.orientation")

SIMULATION_JOB = "satellite-simulation"
"""The job kind that takes a simulation too large for one request."""

#: Fewest samples a simulation is run with, whatever ``n_points`` asks for: the fitted τ and
#: the comparison with the averaged law are computed on the run, before decimation.
MIN_RUN_SAMPLES = 2001
#: Right-hand-side evaluations per second assumed when a run is priced against the request's
#: time budget: a fifth of what the compiled integrator does on a 2-core machine (about
#: 2 million per second, post-processing included), so a refusal is never a close call.
EVALUATIONS_PER_SECOND = 400_000.0
#: Orbital revolutions of the trial run that prices a simulation.
TRIAL_REVOLUTIONS = 2
#: A run shorter than the trial revolutions is priced by its first 1/TRIAL_PARTS instead (a
#: run of a few revolutions at a fast spin otherwise ran unpriced, for a minute).
TRIAL_PARTS = 16
#: Half the width of DOP853's stability interval on the negative real axis: the step size
#: can never exceed about this over the fastest decay rate of the damper.
STABILITY_LIMIT = 6.0
#: Right-hand-side evaluations per accepted DOP853 step (12 stages, FSAL).
EVALUATIONS_PER_STEP = 12


FullDamper = FlywheelDamper | FluidCavityDamper
FullResult = SimulationResult | FluidSimulationResult


def full_inputs(request: SimulationRequest) -> tuple[FullDamper, ExternalMoment]:
    """The damper and the external moment of the full equations, after their checks."""
    return full_damper_from(request.damper), moment_from(request.external_moment)


def integrate(
    lam: float,
    omega0: float,
    damper: FullDamper,
    moment: ExternalMoment,
    duration: float,
    *,
    omega_initial_rad_s: float | None = None,
    state0: list[float] | None = None,
    gamma0_rad: float,
    epsilon_b_over_c: float,
    n_samples: int,
    rtol: float,
) -> FullResult:
    """(1.1)–(1.2) with either damper: :func:`simulate` or :func:`simulate_fluid`."""
    if isinstance(damper, FluidCavityDamper):
        return simulate_fluid(
            lam,
            omega0,
            damper,
            duration,
            omega_initial_rad_s=omega_initial_rad_s,
            state0=state0,
            gamma0_rad=gamma0_rad,
            epsilon_b_over_c=epsilon_b_over_c,
            moment=moment,
            n_samples=n_samples,
            rtol=rtol,
        )
    return simulate(
        lam,
        omega0,
        damper,
        duration,
        omega_initial_rad_s=omega_initial_rad_s,
        state0=state0,
        gamma0_rad=gamma0_rad,
        epsilon_b_over_c=epsilon_b_over_c,
        moment=moment,
        n_samples=n_samples,
        rtol=rtol,
    )


def price_simulation(request: SimulationRequest, *, runs: int = 1, field_prefix: str = "") -> None:
    """Every work check of :func:`run_simulation` (the trial run included), for ``runs`` such
    runs one after the other, without the run itself: the replay of a job prices its
    simulations with it. A refusal names the request's field under ``field_prefix``."""
    try:
        damper, moment = full_inputs(request)
        lam, omega0, omega_initial, duration = checked_inputs(
            request, averaged_damper_of(damper), through_resonances=True
        )
        _check_work(request, lam, omega0, damper, moment, omega_initial, duration, runs=runs)
    except (LimitExceeded, ParameterError) as exc:
        field = exc.extra.get("field")
        if field:
            rename_field(exc, field_prefix + field)
        raise


def _check_work(
    request: SimulationRequest,
    lam: float,
    omega0: float,
    damper: FullDamper,
    moment: ExternalMoment,
    omega_initial: float,
    duration: float,
    *,
    runs: int = 1,
) -> None:
    """Refuse a run that would not finish within the request's time budget.

    Three prices: two lower bounds checked before anything runs — stability (an explicit step
    cannot exceed STABILITY_LIMIT over the damper's fastest rate) and the spin (no step of an
    accurate solution spans more than a turn of the body, 2π/|Ω|) — then the evaluations of a
    trial run over the first revolutions (or the first 1/TRIAL_PARTS of a shorter run), scaled
    to the whole duration (Ω only decays, so later revolutions take no more steps than the
    first). Every run is priced, however short. The fluid damper's equations are reduced to
    first order in R (:mod:`~spinlab.physics.fluid_damper_motion`): they have no fast mode, so
    only the spin and the trial run price them.
    """
    remaining = time_budget_remaining()
    if not math.isfinite(remaining):
        return
    budget_evaluations = max(remaining, 0.0) * EVALUATIONS_PER_SECOND / runs
    fastest = (
        max(damper.kappa1_per_s, math.sqrt(damper.kappa2_per_s2))
        if isinstance(damper, FlywheelDamper)
        else 0.0
    )
    bound = duration * fastest / STABILITY_LIMIT * EVALUATIONS_PER_STEP
    _require_evaluations(bound, budget_evaluations)
    turns = duration * max(abs(omega_initial), omega0) / (2.0 * math.pi)
    _require_evaluations(turns * EVALUATIONS_PER_STEP, budget_evaluations)
    trial = min(TRIAL_REVOLUTIONS * 2.0 * math.pi / omega0, duration / TRIAL_PARTS)
    with api_fields():
        run = integrate(
            lam,
            omega0,
            damper,
            moment,
            trial,
            omega_initial_rad_s=omega_initial,
            gamma0_rad=math.radians(request.gamma0_deg),
            epsilon_b_over_c=request.epsilon_b_over_c,
            n_samples=2,
            rtol=request.rtol,
        )
    _require_evaluations(run.nfev * duration / trial, budget_evaluations)


def _require_evaluations(evaluations: float, budget: float) -> None:
    require_at_most(
        "sync_time_budget_s",
        evaluations / EVALUATIONS_PER_SECOND,
        budget / EVALUATIONS_PER_SECOND,
        what="The estimated integration time",
        job_kind=SIMULATION_JOB,
        field="duration_days",
        unit="s",
    )


def _run_samples(n_points: int) -> tuple[int, int]:
    """Samples of the run and the decimation step, so that the requested points are a subset."""
    step = max(1, math.ceil((MIN_RUN_SAMPLES - 1) / (n_points - 1)))
    return (n_points - 1) * step + 1, step


def run_simulation(request: SimulationRequest, settings: Settings) -> FullResult:
    """Check the request against the physics and the synchronous bounds, then integrate."""
    require_at_most(
        "max_sync_samples",
        request.n_points,
        settings.max_sync_samples,
        what="The number of output points",
        job_kind=SIMULATION_JOB,
        field="n_points",
    )
    require_at_least(
        "min_sync_rtol",
        request.rtol,
        settings.min_sync_rtol,
        what="The relative tolerance",
        job_kind=SIMULATION_JOB,
        field="rtol",
    )
    damper, moment = full_inputs(request)
    # Below the largest resonance too: the answer then lays the run beside (2.8) across them.
    lam, omega0, omega_initial, duration = checked_inputs(
        request, averaged_damper_of(damper), through_resonances=True
    )
    require_at_most(
        "max_sync_duration_s",
        duration,
        settings.max_sync_duration_s,
        what="The simulated duration",
        job_kind=SIMULATION_JOB,
        field="duration_days",
        unit="days",
        per_unit=units.DAY,
    )
    _check_work(request, lam, omega0, damper, moment, omega_initial, duration)
    n_run, _ = _run_samples(request.n_points)
    try:
        with api_fields():
            sim = integrate(
                lam,
                omega0,
                damper,
                moment,
                duration,
                omega_initial_rad_s=omega_initial,
                gamma0_rad=math.radians(request.gamma0_deg),
                epsilon_b_over_c=request.epsilon_b_over_c,
                n_samples=n_run,
                rtol=request.rtol,
            )
    except ParameterError:
        raise
    except ValueError as exc:
        # The flywheel's periodic solution (3.2) does not exist (undamped spring at resonance).
        raise ParameterError(f"damper: {exc}", field="damper") from exc
    if not sim.success:
        raise ComputationFailed(
            f"The integration of the full equations stopped early: {sim.message}",
            field="duration_days",
        )
    return sim


def _warnings(sim: FullResult, domain: ApplicabilityDomain) -> list[str]:
    out: list[str] = []
    if sim.revolution_mid_s.size == 0:
        out.append(
            "The run is shorter than one orbital revolution: ω₁ has no per-revolution trend "
            "and the residuals are undefined."
        )
    out.extend(domain_warnings(domain, sim.omega1_rad_s))
    return out


def _comparison_without_fit(sim: FullResult) -> AveragedComparison:
    """The comparison of :func:`compare_with_averaged` without the two fits of (4.2)."""
    start = float(sim.omega1_rad_s[0])
    with api_fields():
        if isinstance(sim, FluidSimulationResult):
            damper = sim.damper.averaged()
            lam, omega0, moment = sim.lam, sim.omega0_rad_s, sim.moment
            exact = averaged_evolution(lam, omega0, damper, start, sim.t_s, moment=moment)
            averaged = exact.omega_rad_s
            closed = fluid_with_moment_closed_form(lam, omega0, damper, moment, start, sim.t_s)
            tau_local = np.full(sim.t_s.shape, math.nan)
        elif not sim.moment.is_zero:
            # (3.3)/(3.4) have no ⟨m₁⟩: (2.9) with it, cos²β₀ kept and ≈ 1
            lam, omega0, moment = sim.lam, sim.omega0_rad_s, sim.moment
            exact = averaged_evolution(lam, omega0, sim.damper, start, sim.t_s, moment=moment)
            averaged = exact.omega_rad_s
            closed = averaged_evolution(
                lam, omega0, sim.damper, start, sim.t_s, moment=moment, exact_cos2=False
            ).omega_rad_s
            tau_local = np.full(sim.t_s.shape, math.nan)
        else:
            law = decay_law(sim.lam, sim.omega0_rad_s, sim.damper, start, sim.t_s)
            averaged = law.omega_rad_s
            cf = decay_law(sim.lam, sim.omega0_rad_s, sim.damper, start, sim.t_s, "closed-form")
            closed, tau_local = cf.omega_rad_s, cf.tau_local_s
    return AveragedComparison(
        t_s=sim.t_s,
        trend_rad_s=sim.omega1_trend_rad_s,
        averaged_rad_s=averaged,
        closed_form_rad_s=closed,
        residual_rad_s=sim.omega1_trend_rad_s - averaged,
        max_relative_deviation=math.nan,
        tau_fit_s=math.nan,
        tau_fit_averaged_s=math.nan,
        tau_local_s=tau_local,
        tau_exponential_s=None,
    )


def _crossing(sim: FullResult) -> ResonanceCrossingComparison | None:
    """The run beside (2.8) across the resonances, when it starts below the largest or meets it."""
    damper = averaged_damper_of(sim.damper)
    start = float(sim.omega1_rad_s[0])
    if not needs_evolution(sim.lam, sim.omega0_rad_s, damper, start, float(sim.t_s[-1])):
        return None
    with api_fields():
        return compare_across_resonance(sim, damper, start, moment=sim.moment)


def _comparison_across(
    sim: FullResult, crossing: ResonanceCrossingComparison
) -> tuple[AveragedComparison, list[str]]:
    """The comparison with (2.8) integrated through the resonances (NaN after a stop)."""
    base = _comparison_without_fit(sim)
    averaged = crossing.evolution.omega_rad_s
    notes = []
    try:
        with np.errstate(all="ignore"):
            tau_fit = fit_interval(sim.t_s, sim.omega1_rad_s).tau_s
    except (ValueError, RuntimeError) as exc:
        tau_fit = math.nan
        notes.append(f"The spin-decay fit (4.2) of the simulated ω₁ failed ({exc}): no τ.")
    comparison = dataclasses.replace(
        base,
        averaged_rad_s=averaged,
        residual_rad_s=sim.omega1_trend_rad_s - averaged,
        tau_fit_s=tau_fit,
    )
    return comparison, notes


def _segment_json(s: DeviationSegment) -> dict[str, Any]:
    return {
        "t_start_days": s.t_start_s / units.DAY,
        "t_end_days": s.t_end_s / units.DAY,
        "resonance_at_start": None
        if s.resonance_at_start is None
        else resonance_json(s.resonance_at_start),
        "n_revolutions": s.n_revolutions,
        "max_abs_deviation": finite_or_none(s.max_abs_deviation),
        "mean_deviation": finite_or_none(s.mean_deviation),
    }


def crossing_json(crossing: ResonanceCrossingComparison) -> dict[str, Any]:
    """The ``across_resonance`` field: per-revolution means of both, their deviation, stretches."""
    return {
        "revolution_mid_days": finite_series_json(crossing.revolution_mid_s, units.DAY),
        "full_mean_deg_s": series_json(crossing.full_mean_rad_s, units.DEG),
        "averaged_mean_deg_s": series_json(crossing.averaged_mean_rad_s, units.DEG),
        "relative_deviation": series_json(crossing.relative_deviation),
        "segments": [_segment_json(s) for s in crossing.segments],
        "max_deviation_before": finite_or_none(crossing.max_deviation_before),
        "max_deviation_after": finite_or_none(crossing.max_deviation_after),
    }


def simulation_json(
    request: SimulationRequest, sim: FullResult, domain: ApplicabilityDomain
) -> dict[str, Any]:
    """The simulation against the averaged theory, decimated to ``n_points``, in API units."""
    warnings = _warnings(sim, domain)
    crossing = _crossing(sim)
    evolution = None if crossing is None else evolution_json(crossing.evolution)
    if crossing is not None:
        comparison, notes = _comparison_across(sim, crossing)
        warnings.extend(notes)
    else:
        try:
            comparison = compare_with_averaged(sim)
        except (ValueError, RuntimeError) as exc:
            # The fit (4.2) of a ω₁ that does not decay (ε = 0) can fail; the rest still stands.
            comparison = _comparison_without_fit(sim)
            warnings.append(f"The spin-decay fit (4.2) of the simulated ω₁ failed ({exc}): no τ.")
    if evolution is not None:
        warnings.extend(evolution_warnings(evolution))
    _, step = _run_samples(request.n_points)
    pick = slice(None, None, step)
    lam, omega0 = sim.lam, sim.omega0_rad_s
    omega_start = float(sim.omega1_rad_s[0])
    # A revolution mean exists only between the first and the last mid-revolution time; the
    # trend held constant beyond them would show the decay over half a revolution as a residual.
    mids = sim.revolution_mid_s
    interior = (
        (sim.t_s >= mids[0]) & (sim.t_s <= mids[-1]) if mids.size else np.zeros(sim.t_s.shape, bool)
    )
    trend = np.where(interior, comparison.trend_rad_s, np.nan)
    # (2.8) has no value after a singular point it stops at: neither has the residual.
    compared = interior & np.isfinite(comparison.averaged_rad_s)
    residual = np.where(compared, comparison.residual_rad_s, np.nan)
    deviation = (
        float(np.max(np.abs(residual[compared]) / np.abs(comparison.averaged_rad_s[compared])))
        if compared.any()
        else None
    )
    return {
        "t_days": finite_series_json(sim.t_s[pick], units.DAY),
        "omega1_deg_s": finite_series_json(sim.omega1_rad_s[pick], units.DEG),
        "omega1_trend_deg_s": series_json(trend[pick], units.DEG),
        "averaged_deg_s": series_json(comparison.averaged_rad_s[pick], units.DEG),
        "closed_form_deg_s": finite_series_json(comparison.closed_form_rad_s[pick], units.DEG),
        "residual_deg_s": series_json(residual[pick], units.DEG),
        "orientation_error_deg": finite_series_json(sim.orientation_error_rad[pick], units.DEG),
        "beta_deg": finite_series_json(sim.beta_rad[pick], units.DEG),
        "delta_deg": finite_series_json(sim.delta_rad[pick], units.DEG),
        "tau_local_days": series_json(comparison.tau_local_s[pick], units.DAY),
        "fitted_tau_days": days(comparison.tau_fit_s),
        "fitted_tau_averaged_days": days(comparison.tau_fit_averaged_s),
        "tau_exponential_days": days(comparison.tau_exponential_s),
        "max_relative_deviation": finite_or_none(deviation),
        "invariant_drift": finite_or_none(sim.invariant_drift),
        "beta0_initial_deg": deg(beta0_rad(lam, omega0, omega_start)),
        "p0_initial_deg_s": deg(p0_rad_s(lam, omega_start)),
        "synchronous_limit_days": synchronous_limit_days(
            lam, omega0, averaged_damper_of(sim.damper), omega_start
        ),
        "damper_type": "fluid" if isinstance(sim, FluidSimulationResult) else "flywheel",
        "applicability": applicability_json(domain, omega0),
        "n_samples_run": int(sim.t_s.size),
        "nfev": sim.nfev,
        "nsteps": sim.nsteps,
        "success": sim.success,
        "message": sim.message,
        "evolution": evolution,
        "across_resonance": None if crossing is None else crossing_json(crossing),
        "warnings": warnings,
    }


@guarded
def compute_simulation(request: SimulationRequest, settings: Settings) -> dict[str, Any]:
    """Integrate (1.1)–(1.2) and compare with the averaged law; JSON types in API units."""
    sim = run_simulation(request, settings)
    domain = domain_of(sim.lam, sim.omega0_rad_s)
    return simulation_json(request, sim, domain)


def simulation_figures(request: SimulationRequest, result: dict[str, Any]) -> dict[str, Any]:
    return orientation_figures.simulation_figures(
        result,
        lam=request.lam,
        omega0_deg_s=request.omega0_deg_s,
        external_moment=not moment_from(request.external_moment).is_zero,
    )


def simulation_result(
    request: SimulationRequest, settings: Settings, *, figures: bool = False
) -> OrientationSimulationOut:
    result = compute_simulation(request, settings)
    if figures:
        result["figures"] = simulation_figures(request, result)
    return OrientationSimulationOut.model_validate(result)


def warm_up() -> None:
    """Compile (or load from numba's cache) the satellite integrator; run by each worker."""
    try:
        damper = flywheel_damper(axis=PRESET_AXIS, **PRESET_FLYWHEEL)
        simulate(
            PRESET_LAMBDA,
            units.deg_s_to_rad_s(PRESET_OMEGA0_DEG_S),
            damper,
            600.0,
            omega_initial_rad_s=units.deg_s_to_rad_s(PRESET_OMEGA_INITIAL_DEG_S),
            n_samples=3,
        )
        _log.info("orientation integrator compiled")
    except Exception:  # a failed warm-up only means the first request compiles instead
        _log.exception("warm-up of the orientation integrator failed")
