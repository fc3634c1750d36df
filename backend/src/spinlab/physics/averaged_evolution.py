"""The averaged evolution (2.8) between and through the resonances of (2.7) or (2.6).

§2 of the damping paper (ERRATA: "after (2.8)"): the conditions (2.6)/(2.7) fail only at
isolated resonant points of the Ω axis; inside each interval between consecutive resonant
points the truncated equation Ω̇ = εQ₁(Ω) (2.8) describes the quasi-stationary rotations with
error O(ε) over times ~ε⁻¹. A solution of (2.8) may pass through a resonant point if that point
is not singular for (2.8); the error may grow there. This module integrates

    Ω̇ = F(Ω) = εQ₁(Ω) + ⟨m₁⟩/A        ((2.9), with the external moment of
                                       :mod:`spinlab.physics.external_moments`)

across the whole Ω axis and reports what happens at each resonant point:

* a **passage** (the point is regular: F(Ω_r) ≠ 0, so the solution crosses it in finite time):
  the resonance (Ω, l, m) and the time, and the integration goes on;
* a **stop** where the solution reaches a singular point in finite time: Ω = 0, where P₀ = 0
  ((2.7) requires P₀ ≠ 0: the spin angle ψ no longer turns and there is nothing to average
  over — reached only under a constant braking moment), or the existence limit
  |λΩ| = ω₀|4 − 3λ| of the conical precession (2.3) (under a spin-up moment);
* an **approach**: a resonant point where F vanishes (an equilibrium of (2.8), always the case
  for Ω = 0 without a constant moment) cannot be passed, a 1-D autonomous equation approaches
  its equilibria only asymptotically; the result names the singular point the solution tends
  to. Resonances of orders above ``l_max`` accumulate at Ω = 0 and are not listed.

The laws are odd in Ω, so the resonances Ω_r > 0 of :func:`~spinlab.physics.resonances.resonances`
act at ±Ω_r.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp

from spinlab.parameter_checks import (
    ParameterValueError,
    check_inertia_ratio,
    check_positive,
)
from spinlab.physics.conical_precession import check_precession_exists, existence_limit_rad_s
from spinlab.physics.dampers import Damper
from spinlab.physics.external_moments import (
    NO_MOMENT,
    ExternalMoment,
    averaged_rate_with_moment,
)
from spinlab.physics.resonances import Resonance, resonances

__all__ = [
    "AveragedEvolution",
    "ResonancePassage",
    "SingularPoint",
    "averaged_evolution",
    "resonant_intervals",
]

#: Relative tolerance of the integration of (2.8).
RTOL = 1e-11
#: Points per interval of the search for a zero of F between the final Ω and the next
#: resonant point (to tell an approach to an equilibrium from one to a resonance).
ZERO_SEARCH_POINTS = 2001


@dataclass(frozen=True)
class ResonancePassage:
    """A solution of (2.8) crossing a regular resonant point.

    Attributes
    ----------
    resonance : Resonance
        The resonance crossed (Ω_r > 0 as listed by :func:`~spinlab.physics.resonances.resonances`).
    omega_rad_s : float
        The signed Ω at the crossing, ±Ω_r, rad/s.
    t_s : float
        Time of the crossing, s.
    direction : {"down", "up"}
        Whether |Ω| decreases or increases there.
    rate_rad_s2 : float
        F(Ω_r) = Ω̇ at the crossing, rad/s².
    """

    resonance: Resonance
    omega_rad_s: float
    t_s: float
    direction: Literal["down", "up"]
    rate_rad_s2: float


@dataclass(frozen=True)
class SingularPoint:
    """A point of the Ω axis that (2.8) cannot carry a solution through.

    Attributes
    ----------
    kind : {"P0 = 0", "equilibrium at a resonance", "existence limit"}
        Ω = 0 (condition P₀ ≠ 0 of (2.7)); a resonance where F = 0; the bound of (2.3).
    omega_rad_s : float
        The signed Ω of the point, rad/s.
    resonance : Resonance or None
        The resonance, for "equilibrium at a resonance".
    t_s : float or None
        When the solution reached it (a stop); None when it only tends to it (an approach).
    message : str
    """

    kind: Literal["P0 = 0", "equilibrium at a resonance", "existence limit"]
    omega_rad_s: float
    resonance: Resonance | None
    t_s: float | None
    message: str


@dataclass(frozen=True)
class AveragedEvolution:
    """Ω(t) of (2.8)/(2.9) across the resonances, with the events on the way.

    Attributes
    ----------
    t_s : ndarray, shape (m,)
        Output times, s.
    omega_rad_s : ndarray, shape (m,)
        Ω(t), rad/s; NaN after a stop.
    resonances : tuple of Resonance
        Every resonance of (2.7) (or (2.6)) with its Ω_r > 0, sorted: the marks of a figure.
    intervals_rad_s : tuple of (float, float)
        The intervals of |Ω| between consecutive resonant points, from 0 to the existence
        limit, rad/s; inside each, (2.8) holds with error O(ε) over t ~ ε⁻¹.
    passages : tuple of ResonancePassage
        The regular resonant points crossed, in time order.
    stop : SingularPoint or None
        The singular point reached in finite time, where the integration stopped.
    approach : SingularPoint or None
        The singular point the solution tends to without reaching it (when there is one).
    success : bool
        False only if the integrator failed (a stop is a success).
    message : str
    """

    t_s: NDArray[np.float64]
    omega_rad_s: NDArray[np.float64]
    resonances: tuple[Resonance, ...]
    intervals_rad_s: tuple[tuple[float, float], ...]
    passages: tuple[ResonancePassage, ...]
    stop: SingularPoint | None
    approach: SingularPoint | None
    success: bool
    message: str


def resonant_intervals(
    found: tuple[Resonance, ...], lam: float, omega0_rad_s: float
) -> tuple[tuple[float, float], ...]:
    """Intervals of |Ω| between consecutive resonant points (0, the resonances, the limit)."""
    points = sorted({0.0, *(r.omega_rad_s for r in found)})
    points.append(existence_limit_rad_s(lam, omega0_rad_s))
    return tuple((lo, hi) for lo, hi in itertools.pairwise(points) if hi > lo)


def _crossing(
    level: float, sign: float, terminal: bool
) -> Callable[[float, NDArray[np.float64]], float]:
    """Event sign·Ω − level for solve_ivp: sign·Ω, not |Ω|, so that a step overshooting Ω = 0
    still sees the crossings before it."""

    def event(_t: float, y: NDArray[np.float64]) -> float:
        return sign * float(y[0]) - level

    event.terminal = terminal  # type: ignore[attr-defined]
    event.direction = 0.0  # type: ignore[attr-defined]
    return event


def averaged_evolution(
    lam: float,
    omega0_rad_s: float,
    damper: Damper | None,
    omega_initial_rad_s: float,
    t_s: ArrayLike,
    *,
    moment: ExternalMoment = NO_MOMENT,
    exact_cos2: bool = True,
    l_max: int = 8,
    m_max: int | None = None,
) -> AveragedEvolution:
    """Integrate (2.8)/(2.9) from Ω₀ over ``t_s``, through the regular resonant points.

    Parameters
    ----------
    lam, omega0_rad_s : float
        λ = A/C (0 < λ < 1) and ω₀ > 0 (rad/s).
    damper : FluidDamper, FlywheelDamper or None
        The damper of Q₁ (None: no damper, only the external moment).
    omega_initial_rad_s : float
        Ω(0), rad/s, non-zero and inside the existence range of (2.3); any interval, also below
        the largest resonance.
    t_s : array_like, shape (m,)
        Output times, s, non-decreasing, starting at 0 or later.
    moment : ExternalMoment, optional
        The ⟨m₁⟩ term of (2.9).
    exact_cos2 : bool, optional
        Keep cos²β₀(Ω) in Q₁ (True) or drop it as (3.1)/(3.3) do.
    l_max, m_max : int, optional
        Harmonics of the resonance conditions: (2.7) for l = 1..l_max, or (2.6) with
        |l| ≤ l_max, |m| ≤ m_max when ``m_max`` is given.

    Returns
    -------
    AveragedEvolution

    Raises
    ------
    ParameterValueError
        For impossible inputs; ``field`` names the parameter.
    """
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    check_precession_exists(lam, omega0, omega_initial_rad_s, field="omega_initial_rad_s")
    w0 = float(omega_initial_rad_s)
    if w0 == 0.0:
        raise ParameterValueError("omega_initial_rad_s", "Ω = 0 is a resonance (P₀ ≠ 0, (2.7))")
    t = np.atleast_1d(np.asarray(t_s, dtype=np.float64))
    if t.ndim != 1 or t.size == 0 or not np.all(np.isfinite(t)) or t[0] < 0:
        raise ParameterValueError("t_s", "times must be finite, >= 0 and at least one")
    if np.any(np.diff(t) < 0):
        raise ParameterValueError("t_s", "times must be non-decreasing")
    found = resonances(lam, omega0, l_max=l_max, m_max=m_max)
    intervals = resonant_intervals(found, lam, omega0)
    limit = existence_limit_rad_s(lam, omega0)
    sign = math.copysign(1.0, w0)

    def rate(w: float) -> float:
        return averaged_rate_with_moment(lam, omega0, damper, moment, w, exact_cos2)

    regular = [r for r in found if rate(sign * r.omega_rad_s) != 0.0]
    singular = [r for r in found if rate(sign * r.omega_rad_s) == 0.0]
    events = [_crossing(r.omega_rad_s, sign, terminal=False) for r in regular]
    events += [_crossing(r.omega_rad_s, sign, terminal=True) for r in singular]
    events.append(_crossing(0.0, sign, terminal=True))
    events.append(_crossing(limit * (1.0 - 1e-9), sign, terminal=True))
    t_end = float(t[-1])
    omega = np.full(t.shape, np.nan)
    omega[t == 0.0] = w0
    passages: list[ResonancePassage] = []
    stop: SingularPoint | None = None
    success, message = True, "reached the last output time"
    if t_end > 0.0:
        sol = solve_ivp(
            lambda _t, y: [rate(y[0])],
            (0.0, t_end),
            [w0],
            method="DOP853",
            dense_output=True,
            events=events,
            rtol=RTOL,
            atol=1e-14 * abs(w0),
        )
        success = bool(sol.status >= 0)
        message = str(sol.message)
        t_stop = float(sol.t[-1])
        inside = t <= t_stop
        assert sol.sol is not None and sol.t_events is not None
        omega[inside] = sol.sol(t[inside])[0]
        for r, times in zip(regular, sol.t_events[: len(regular)], strict=True):
            for te in times:
                w = sign * r.omega_rad_s
                f = rate(w)
                passages.append(ResonancePassage(r, w, float(te), "down" if f * w < 0 else "up", f))
        passages.sort(key=lambda p: p.t_s)
        n_reg, n_sing = len(regular), len(singular)
        for r, times in zip(singular, sol.t_events[n_reg : n_reg + n_sing], strict=True):
            if len(times):
                stop = _singular_resonance(r, sign, float(times[0]))
        if len(sol.t_events[-2]):
            stop = SingularPoint(
                "P0 = 0",
                0.0,
                None,
                float(sol.t_events[-2][0]),
                "Ω reached 0, where P₀ = 0 ((2.7)): the spin angle no longer turns and the "
                "averaging of (2.8) has nothing to average over",
            )
        if len(sol.t_events[-1]):
            stop = SingularPoint(
                "existence limit",
                sign * limit,
                None,
                float(sol.t_events[-1][0]),
                f"|Ω| reached the existence limit {limit:.6g} rad/s of the conical "
                "precession (2.3)",
            )
        if stop is not None and stop.t_s is not None:
            omega[t > stop.t_s] = np.nan
            message = (
                f"stopped at a singular point of (2.8) at t = {stop.t_s:.6g} s: {stop.message}"
            )
    approach = None
    if stop is None and success:
        approach = _approach(rate, float(omega[-1]), found, sign)
    return AveragedEvolution(
        t_s=t,
        omega_rad_s=omega,
        resonances=found,
        intervals_rad_s=intervals,
        passages=tuple(passages),
        stop=stop,
        approach=approach,
        success=success,
        message=message,
    )


def _singular_resonance(r: Resonance, sign: float, t: float | None) -> SingularPoint:
    where = "reached" if t is not None else "tends to"
    return SingularPoint(
        "equilibrium at a resonance",
        sign * r.omega_rad_s,
        r,
        t,
        f"the solution {where} the resonance l={r.l}"
        + ("" if r.m is None else f", m={r.m}")
        + f" {r.condition} at |Ω| = {r.omega_rad_s:.6g} rad/s, an equilibrium of (2.8): "
        "it cannot be passed",
    )


def _approach(
    rate: Callable[[float], float], w_end: float, found: tuple[Resonance, ...], sign: float
) -> SingularPoint | None:
    """The singular resonant point the solution tends to from ``w_end``, if any.

    The solution of Ω̇ = F(Ω) moves monotonically in the direction of F; it tends to the first
    zero of F in that direction. That is a singular point here if it is a resonant point
    (Ω = 0 included); an equilibrium strictly between resonances is not singular.
    """
    f = rate(w_end)
    x_end = abs(w_end)
    if f == 0.0 or not math.isfinite(f):
        return None
    toward_zero = f * w_end < 0.0
    points = sorted({0.0, *(r.omega_rad_s for r in found)})
    if toward_zero:
        below = [p for p in points if p < x_end]
        target = below[-1]
    else:
        above = [p for p in points if p > x_end]
        if not above:
            return None
        target = above[0]
    grid = np.linspace(x_end, target, ZERO_SEARCH_POINTS)[1:-1]
    values = np.array([rate(sign * x) for x in grid])
    if np.any(np.sign(values) != np.sign(f)):
        return None  # an equilibrium between resonances: not a singular point
    if rate(sign * target) != 0.0 and target != 0.0:
        return None  # a regular resonance: it will be passed later
    if target == 0.0:
        if rate(0.0) != 0.0:
            return None  # reached in finite time: the stop event, later than t_s
        return SingularPoint(
            "P0 = 0",
            0.0,
            None,
            None,
            "Ω tends to 0, where P₀ = 0 ((2.7)), an equilibrium of (2.8); resonances of "
            "orders above l_max accumulate there",
        )
    r = next(r for r in found if r.omega_rad_s == target)
    return _singular_resonance(r, sign, None)
