"""The full equations beside the averaged law (2.8) across resonances of (2.7)/(2.6).

The averaged law holds with error O(ε) inside each interval between resonant points (§2, after
(2.8)); passing a resonant point may increase the error. :func:`full_equations_across_resonance`
runs the full equations (1.1)–(1.2) from any Ω₀ — also below the largest resonance — with the
flywheel or the viscous-fluid damper, integrates (2.8) from the same Ω₀ through the resonances
(:func:`~spinlab.physics.averaged_evolution.averaged_evolution`), and measures the deviation of
the per-revolution means of ω₁ from the averaged law's means over the same revolutions, on
each stretch between two passages. That is the figure "full equations beside (2.8) across a
resonance" and its numbers.

What it shows for the Salyut-7 parameters (λ = 0.056, ω₀ = 0.067 deg/s, a cavity with
1/(εα) = 8.5 days, tested in ``tests/backend/physics/test_resonance_crossing.py``): for a
symmetric body the l = 1 and l = 2 passages leave the deviation at its O(ε) level (the damper's
moment has only the first harmonic of ψ in the orbital frame's terms); with an asymmetry εB/C
the gravity-gradient moment has the second harmonic, and the passage through the l = 2
resonance at Ω = 0.99ω₀ multiplies the deviation by about five to ten.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from spinlab.physics.averaged_evolution import AveragedEvolution, averaged_evolution
from spinlab.physics.dampers import Damper, FluidCavityDamper, FlywheelDamper
from spinlab.physics.external_moments import NO_MOMENT, ExternalMoment
from spinlab.physics.fluid_damper_motion import FluidSimulationResult, simulate_fluid
from spinlab.physics.resonances import Resonance
from spinlab.physics.revolution_means import revolution_means_of
from spinlab.physics.satellite_motion import SimulationResult, simulate

__all__ = [
    "DeviationSegment",
    "ResonanceCrossingComparison",
    "compare_across_resonance",
    "full_equations_across_resonance",
]


@dataclass(frozen=True)
class DeviationSegment:
    """The deviation of the full equations from (2.8) between two consecutive passages.

    Attributes
    ----------
    t_start_s, t_end_s : float
        The stretch: from the start or a passage to the next passage or the end, s.
    resonance_at_start : Resonance or None
        The resonance passed at ``t_start_s`` (None for the first stretch).
    n_revolutions : int
        Complete revolutions inside the stretch (those straddling a passage are left out).
    max_abs_deviation : float
        max |mean ω₁ / law mean − 1| over them (NaN without a revolution).
    mean_deviation : float
        The mean of (mean ω₁ / law mean − 1) over them.
    """

    t_start_s: float
    t_end_s: float
    resonance_at_start: Resonance | None
    n_revolutions: int
    max_abs_deviation: float
    mean_deviation: float


@dataclass(frozen=True)
class ResonanceCrossingComparison:
    """A run of the full equations and of (2.8) from the same Ω₀, across resonances.

    Attributes
    ----------
    simulation : SimulationResult or FluidSimulationResult
        The full equations (sampled; ``omega1_trend_rad_s`` is the curve to draw).
    evolution : AveragedEvolution
        (2.8) on the simulation's sample times, with the resonances (marks), the passages and
        any stop or approach.
    revolution_mid_s : ndarray, shape (k,)
        Mid-times of the complete revolutions, s.
    full_mean_rad_s, averaged_mean_rad_s : ndarray, shape (k,)
        Means of ω₁ of the full equations and of Ω of (2.8) over each revolution, rad/s.
    relative_deviation : ndarray, shape (k,)
        full / averaged − 1.
    segments : tuple of DeviationSegment
        The deviation on each stretch between passages.
    max_deviation_before, max_deviation_after : float
        max |deviation| before the first passage and after it (NaN where there is none).
    """

    simulation: SimulationResult | FluidSimulationResult
    evolution: AveragedEvolution
    revolution_mid_s: NDArray[np.float64]
    full_mean_rad_s: NDArray[np.float64]
    averaged_mean_rad_s: NDArray[np.float64]
    relative_deviation: NDArray[np.float64]
    segments: tuple[DeviationSegment, ...]
    max_deviation_before: float
    max_deviation_after: float


def _segment(
    mid: NDArray[np.float64],
    dev: NDArray[np.float64],
    half: float,
    a: float,
    b: float,
    res: Resonance | None,
) -> DeviationSegment:
    sel = (mid - half >= a) & (mid + half <= b) & np.isfinite(dev)
    n = int(np.count_nonzero(sel))
    worst = float(np.max(np.abs(dev[sel]))) if n else math.nan
    mean = float(np.mean(dev[sel])) if n else math.nan
    return DeviationSegment(a, b, res, n, worst, mean)


def full_equations_across_resonance(
    lam: float,
    omega0_rad_s: float,
    damper: FluidCavityDamper | FlywheelDamper,
    omega_initial_rad_s: float,
    duration_s: float,
    *,
    epsilon_b_over_c: float = 0.0,
    moment: ExternalMoment = NO_MOMENT,
    gamma0_rad: float = 0.0,
    n_samples: int = 2001,
    rtol: float = 1e-10,
    l_max: int = 8,
    m_max: int | None = None,
) -> ResonanceCrossingComparison:
    """Run (1.1)–(1.2) and (2.8) from Ω₀ over ``duration_s``; compare them per revolution.

    Parameters
    ----------
    lam, omega0_rad_s : float
        λ = A/C (0 < λ < 1) and ω₀ > 0 (rad/s).
    damper : FluidCavityDamper or FlywheelDamper
        The full equations of :mod:`~spinlab.physics.fluid_damper_motion` or of
        :mod:`~spinlab.physics.satellite_motion`; (2.8) uses the fluid damper's (R₂₂ + R₃₃)/A.
    omega_initial_rad_s : float
        Ω₀, rad/s: the full equations start on the conical precession (2.3) there; any value
        inside its existence range, also below the largest resonance.
    duration_s : float
        Length of both runs, s.
    epsilon_b_over_c : float, optional
        Asymmetry of the full equations (it has no first-order effect on (2.8), §2).
    moment : ExternalMoment, optional
        External moment about Ox₁ of (2.9), in both.
    gamma0_rad, n_samples, rtol : optional
        As in the simulations.
    l_max, m_max : int, optional
        Harmonics of the resonances, as in
        :func:`~spinlab.physics.averaged_evolution.averaged_evolution`.

    Returns
    -------
    ResonanceCrossingComparison

    Raises
    ------
    ParameterValueError
        For impossible inputs (``field`` names the parameter).
    RuntimeError
        If the full integration stopped early.
    """
    sim: SimulationResult | FluidSimulationResult
    averaged_damper: Damper
    if isinstance(damper, FluidCavityDamper):
        sim = simulate_fluid(
            lam,
            omega0_rad_s,
            damper,
            duration_s,
            omega_initial_rad_s=omega_initial_rad_s,
            gamma0_rad=gamma0_rad,
            epsilon_b_over_c=epsilon_b_over_c,
            moment=moment,
            n_samples=n_samples,
            rtol=rtol,
        )
        averaged_damper = damper.averaged()
    else:
        sim = simulate(
            lam,
            omega0_rad_s,
            damper,
            duration_s,
            omega_initial_rad_s=omega_initial_rad_s,
            gamma0_rad=gamma0_rad,
            epsilon_b_over_c=epsilon_b_over_c,
            moment=moment,
            n_samples=n_samples,
            rtol=rtol,
        )
        averaged_damper = damper
    if not sim.success:
        raise RuntimeError(f"the full equations stopped early: {sim.message}")
    return compare_across_resonance(
        sim, averaged_damper, omega_initial_rad_s, moment=moment, l_max=l_max, m_max=m_max
    )


def compare_across_resonance(
    sim: SimulationResult | FluidSimulationResult,
    averaged_damper: Damper,
    omega_initial_rad_s: float,
    *,
    moment: ExternalMoment = NO_MOMENT,
    l_max: int = 8,
    m_max: int | None = None,
) -> ResonanceCrossingComparison:
    """Compare a finished run of the full equations with (2.8) from the same Ω₀, per revolution.

    ``averaged_damper`` is the damper of (2.8) (the fluid cavity's (R₂₂ + R₃₃)/A); the other
    arguments as in :func:`full_equations_across_resonance`, which runs the simulation first.
    """
    lam, omega0_rad_s = sim.lam, sim.omega0_rad_s

    def evolve(times: NDArray[np.float64]) -> AveragedEvolution:
        return averaged_evolution(
            lam,
            omega0_rad_s,
            averaged_damper,
            omega_initial_rad_s,
            times,
            moment=moment,
            l_max=l_max,
            m_max=m_max,
        )

    def law(times: NDArray[np.float64]) -> NDArray[np.float64]:
        order = np.argsort(times, kind="stable")
        out = np.empty_like(times)
        out[order] = evolve(times[order]).omega_rad_s
        return out

    evolution = evolve(sim.t_s)
    period = 2.0 * math.pi / sim.omega0_rad_s
    mid = sim.revolution_mid_s
    full = sim.revolution_mean_omega1_rad_s
    averaged = revolution_means_of(law, mid, period) if mid.size else np.zeros(0)
    with np.errstate(divide="ignore", invalid="ignore"):
        dev = np.asarray(full / averaged - 1.0, dtype=np.float64)
    edges = [0.0, *(p.t_s for p in evolution.passages), float(sim.t_s[-1])]
    starts: list[Resonance | None] = [None, *(p.resonance for p in evolution.passages)]
    segments = tuple(
        _segment(mid, dev, 0.5 * period, a, b, r)
        for a, b, r in zip(edges[:-1], edges[1:], starts, strict=True)
    )
    after = [s.max_abs_deviation for s in segments[1:] if s.n_revolutions]
    return ResonanceCrossingComparison(
        simulation=sim,
        evolution=evolution,
        revolution_mid_s=mid,
        full_mean_rad_s=full,
        averaged_mean_rad_s=averaged,
        relative_deviation=dev,
        segments=segments,
        max_deviation_before=segments[0].max_abs_deviation,
        max_deviation_after=max(after) if after else math.nan,
    )
