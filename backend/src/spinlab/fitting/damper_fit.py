"""Damper identification from a fit of (4.2): the damper whose averaged law the fit would see.

:func:`spinlab.physics.damper_identification.identify_damper` inverts the averaged law's decay
time over the measured rates, ⟨−Ω/Ω̇⟩ over ln Ω, in closed form. That is the τ of the
exponential through the same end rates in the same time; a least-squares fit of (4.2) weighs
the samples, and where the law is far from exponential over the interval (a flywheel whose
resonance √κ₂·k lies among the measured rates) the fitted τ differs from it by a few per cent —
more than the interval of a well-measured τ.

:func:`identify_damper_from_fit` removes that difference. Its forward model is the fit itself:
τ_model(p) is the τ that :func:`~spinlab.fitting.spin_decay.fit_interval` finds on the averaged
law's Ω(t) (:func:`~spinlab.physics.averaged_decay.decay_law`) at the fitted points' times with
their weights — what the fit of the measurements did — with the law's start rate chosen so that
the fit of the law also has the measured Ω₀ (a few fits, each rescaling the start by
Ω̂₀/Ω₀_model; without it a decay that is not exponential shifts the fitted Ω₀ and with it the
rates the law runs through).

Every value of the closed-form result (the solutions and the finite ends of the interval) lies
on a branch on which τ is monotone — the only branch for R and J/A, below or above the
fastest-damping κ₁* or κ₂* — and is refined by a bracketed root search (Brent) of
τ_model(p) = level on that branch, started at the closed-form value: steps of growing size
away from it until τ_model crosses the level, and no further than the branch allows (κ ≥ 0,
J/A < 1, and the turning point of τ_model, detected when τ_model stops approaching the level).
Where the closed form has no solution for κ₁ or κ₂ (τ below its τ_min), the smallest τ_model
is found by bounded minimisation around κ*, and if it lies below τ both branches are searched
from there. A τ_model evaluation costs two or three fits of the law: milliseconds for the fluid
damper, tens of milliseconds for the flywheel's exact average. Each refined value may use at
most :data:`MAX_FITS_PER_VALUE` fits; measured on the reference machine a flywheel
identification takes 0.3–2 s for J/A or the strong-friction κ₁, up to ~10 s when the
weak-friction κ₁ branch (whose fits are slow) spends its budget — a caller may run it as a job.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq, minimize_scalar

from spinlab.fitting.fit_inputs import checked_sigma, checked_vector
from spinlab.fitting.spin_decay import IntervalFit, fit_interval
from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.averaged_decay import decay_law
from spinlab.physics.damper_identification import (
    DamperIdentification,
    IdentifiedValue,
    identify_damper,
    parameter_values_at_tau,
    with_parameter,
)
from spinlab.physics.dampers import Damper

__all__ = ["MAX_FITS_PER_VALUE", "identify_damper_from_fit"]

_RTOL = 1e-9
#: Fits of the law per τ_model, and the tolerance on its Ω₀: the start-rate correction
#: converges linearly, by a factor of about 10 per fit.
_START_STEPS = 8
_START_RTOL = 1e-6
#: Fits of the law the refinement of one value may make; a value still unrefined then keeps
#: its closed-form value (a weak-friction κ₁ branch can need hundreds of slow flywheel fits).
MAX_FITS_PER_VALUE = 60
#: First relative step of the bracket search, doubled at every step.
_FIRST_STEP = 0.02
_MAX_STEPS = 40
_TINY = 1e-300


def identify_damper_from_fit(
    damper: Damper,
    free_parameter: str,
    t_s: ArrayLike,
    fit: IntervalFit,
    lam: float,
    omega0_rad_s: float,
    *,
    sigma_rad_s: ArrayLike | None = None,
    law: str = "exact-average",
) -> DamperIdentification:
    """The damper parameter whose averaged law, fitted like the data, gives the fitted τ.

    Parameters
    ----------
    damper : FluidDamper or FlywheelDamper
        The damper model with the known parameters (the free one's value is ignored).
    free_parameter : str
        "r22_plus_r33_over_a_s" (fluid), or "j_over_a", "kappa1_per_s", "kappa2_per_s2".
    t_s : array_like, shape (N_all,)
        The times the fit was made on, s from t₀ (excluded points included).
    fit : IntervalFit
        The fit of (4.2) to the measured ω₁; its τ, ``tau_ci95_s`` and excluded points are used.
    lam, omega0_rad_s : float
        λ = A/C and ω₀ (rad/s).
    sigma_rad_s : float or array_like of shape (N_all,), optional
        The sigma of a weighted fit, as given to it (the forward fits use the same weights).
    law : {"exact-average", "closed-form"}
        The averaged law.

    Returns
    -------
    DamperIdentification
        As :func:`~spinlab.physics.damper_identification.identify_damper`, with every value
        refined. A value whose branch of τ_model does not reach its level (near the
        fastest-damping κ, or where the set reaches κ₂ = 0 or J/A = 1) keeps its closed-form
        value, and ``message`` lists it, with the number of forward fits.

    Raises
    ------
    ParameterValueError
        (a ``ValueError``) as ``identify_damper``, and for times that are not those of the fit
        or a fit without a finite τ.
    """
    t = checked_vector("t_s", t_s)
    if t.shape != fit.fitted_rad_s.shape:
        raise ParameterValueError("t_s", f"must be the {fit.n_points} times of the fit")
    if not math.isfinite(fit.tau_s):
        raise ParameterValueError("fit", "shows no decay (τ = ∞): there is nothing to identify")
    keep = ~fit.excluded
    tf = t[keep]
    sigma = None if sigma_rad_s is None else checked_sigma(sigma_rad_s, t.size)[keep]
    ends = np.abs(fit.fitted_rad_s[keep][[0, -1]])
    omega_range = (float(np.min(ends)), float(np.max(ends)))
    closed = identify_damper(
        damper, free_parameter, fit.tau_s, fit.tau_ci95_s, lam, omega0_rad_s, omega_range, law=law
    )
    forward = _ForwardModel(
        damper, free_parameter, tf, sigma, fit.omega0_rad_s, lam, omega0_rad_s, law
    )
    monotone = closed.optimum is None
    upper_limit = 1.0 if free_parameter == "j_over_a" else math.inf
    failed: list[str] = []

    def refine(p0: float, level: float, increasing: bool) -> float | None:
        forward.budget = forward.fits + MAX_FITS_PER_VALUE
        try:
            found = _branch_root(forward.tau, p0, level, increasing, upper_limit)
        except _OutOfFits:
            failed.append(f"{p0:.6g} (out of the budget of {MAX_FITS_PER_VALUE} fits)")
            return None
        if found is None:
            failed.append(f"{p0:.6g} (τ_model does not reach {level:.6g} s on its branch)")
        return found

    def branch_of(value: float, level: float) -> bool:
        """Whether τ increases with the parameter on the branch of this closed-form value."""
        if monotone:
            return False
        roots = parameter_values_at_tau(
            damper, free_parameter, level, lam, omega0_rad_s, omega_range, law=law
        )
        assert closed.optimum is not None
        return value > closed.optimum if len(roots) != 2 else bool(value == roots[1])

    levels = [v for v in closed.tau_interval_s if v is not None]

    def refine_end(end: float | None) -> float | None:
        if end is None:
            return None
        for level in levels:
            roots = parameter_values_at_tau(
                damper, free_parameter, level, lam, omega0_rad_s, omega_range, law=law
            )
            if any(abs(r - end) <= 1e-9 * abs(end) for r in roots):
                refined = refine(end, level, branch_of(end, level))
                return end if refined is None else refined
        return end  # an end that no level maps to (an admissible edge)

    def refine_piece(
        piece: tuple[float | None, float | None],
    ) -> tuple[float | None, float | None]:
        lo, hi = refine_end(piece[0]), refine_end(piece[1])
        # one end refined and the other left at the closed form can cross: keep the closed form
        return piece if lo is not None and hi is not None and lo > hi else (lo, hi)

    pieces = tuple(refine_piece(piece) for piece in closed.confidence_set)
    starts = [(s.value, branch_of(s.value, fit.tau_s), s.branch) for s in closed.solutions]
    note = ""
    if not starts and closed.optimum is not None:
        # Below the closed form's τ_min; the fitted law's own minimum may still be lower.
        forward.budget = forward.fits + 2 * MAX_FITS_PER_VALUE
        try:
            p_min, tau_min = _minimum(forward.tau, closed.optimum)
        except _OutOfFits:
            p_min, tau_min = closed.optimum, math.inf
            failed.append(f"the minimum of τ_model (out of {2 * MAX_FITS_PER_VALUE} fits)")
        if tau_min <= fit.tau_s:
            starts = [(p_min, False, "below-optimum"), (p_min, True, "above-optimum")]
            note = (
                f"; the fitted law reaches τ although the closed form does not (its shortest τ "
                f"is {tau_min:.6g} s, at {p_min:.6g})"
            )
        tau_lo, tau_hi = closed.tau_interval_s
        if tau_hi is None or tau_min <= tau_hi:
            # the set {τ_lo ≤ τ_model ≤ τ_hi} around the law's own minimum
            def side(level: float | None, increasing: bool) -> float | None:
                return None if level is None else refine(p_min, level, increasing)

            left, right = side(tau_hi, False), side(tau_hi, True)
            if tau_lo is None or tau_lo <= tau_min:
                pieces = ((left, right),)
            else:
                pieces = ((left, side(tau_lo, False)), (side(tau_lo, True), right))
    solutions: list[IdentifiedValue] = []
    for p0, increasing, branch in starts:
        refined = refine(p0, fit.tau_s, increasing)
        if refined is None:
            if not closed.solutions:
                continue
            refined = p0  # left at the closed form, and the message says so
        if any(abs(v.value - refined) <= 1e-9 * refined for v in solutions):
            continue
        piece = _piece_of(refined, pieces)
        solutions.append(
            IdentifiedValue(
                value=refined,
                interval=piece,
                branch=branch,
                damper=with_parameter(damper, free_parameter, refined),
            )
        )
    note = f"; refined against {forward.fits} fits of (4.2) to the averaged law" + note
    if failed:
        note += "; left at the closed form: " + ", ".join(failed)
    return replace(
        closed,
        solutions=tuple(solutions),
        confidence_set=pieces,
        success=bool(solutions),
        message=closed.message + note,
    )


def _piece_of(
    value: float, pieces: tuple[tuple[float | None, float | None], ...]
) -> tuple[float | None, float | None]:
    """The piece of the set that holds the value; else the nearest (an end left unrefined can
    leave a refined value just outside), else the value alone."""
    if not pieces:
        return (value, value)

    def distance(piece: tuple[float | None, float | None]) -> float:
        lo, hi = piece
        below = 0.0 if lo is None or value >= lo else lo - value
        above = 0.0 if hi is None or value <= hi else value - hi
        return below + above

    return min(pieces, key=distance)


class _OutOfFits(Exception):
    """The refinement of one value asked for more than MAX_FITS_PER_VALUE fits."""


class _ForwardModel:
    """τ of the fit of (4.2) to the averaged law with the parameter p, on the fit's times."""

    def __init__(
        self,
        damper: Damper,
        name: str,
        t: NDArray[np.float64],
        sigma: NDArray[np.float64] | None,
        omega0_fitted: float,
        lam: float,
        omega0_rad_s: float,
        law: str,
    ) -> None:
        self.damper, self.name, self.t, self.sigma = damper, name, t, sigma
        self.target = omega0_fitted
        self.start = omega0_fitted
        self.lam, self.omega0, self.law = lam, omega0_rad_s, law
        self.fits = 0
        self.budget = MAX_FITS_PER_VALUE
        self.memo: dict[float, float] = {}

    def tau(self, p: float) -> float:
        # Memoised: with the warm start a repeated p could differ in the last digits, and a
        # bracket must keep its signs when Brent's method evaluates its ends again.
        if p in self.memo:
            return self.memo[p]
        candidate = with_parameter(self.damper, self.name, p)
        start = self.start
        tau = math.nan
        for _ in range(_START_STEPS):
            if self.fits >= self.budget:
                raise _OutOfFits
            omega = _law_samples(candidate, self.lam, self.omega0, start, self.t, self.law)
            result = fit_interval(self.t, omega, sigma_rad_s=self.sigma)
            self.fits += 1
            tau = result.tau_s
            correction = self.target / result.omega0_rad_s
            if abs(correction - 1.0) <= _START_RTOL:
                break
            start *= correction
        self.start = start  # warm start for the next, nearby parameter
        self.memo[p] = tau
        return tau


def _branch_root(
    tau: Callable[[float], float],
    p0: float,
    level: float,
    increasing: bool,
    upper_limit: float,
) -> float | None:
    """Root of tau(p) = level on the branch of p0 where tau is monotone (``increasing`` or not).

    Steps of growing size from p0 towards the level until tau crosses it; None when the branch
    turns (tau moves away from the level) or an edge (p = 0, p = upper_limit) comes first.
    """
    t0 = tau(p0)
    if t0 == level:
        return p0
    up = (t0 < level) == increasing
    p, t = p0, t0
    step = _FIRST_STEP
    for _ in range(_MAX_STEPS):
        q = p * (1.0 + step) if up else p / (1.0 + step)
        if q >= upper_limit:
            q = 0.5 * (p + upper_limit)
        tq = tau(q)
        if (tq - level) * (t - level) <= 0.0:
            lo, hi = sorted((p, q))
            return float(brentq(lambda x: tau(x) - level, lo, hi, xtol=1e-14, rtol=_RTOL))
        if abs(tq - level) >= abs(t - level):
            return None  # past the turning point of this branch
        at_limit = math.isfinite(upper_limit) and upper_limit - q <= _RTOL * upper_limit
        if q <= _TINY or at_limit:
            return None  # the edge of the admissible range comes first
        p, t = q, tq
        step *= 2.0
    return None


def _minimum(tau: Callable[[float], float], guess: float) -> tuple[float, float]:
    """(p, tau(p)) at the minimum of tau over ln p within a factor 20 of the guess."""
    result = minimize_scalar(
        lambda x: tau(math.exp(x)),
        bounds=(math.log(guess) - 3.0, math.log(guess) + 3.0),
        method="bounded",
        options={"xatol": 1e-4},
    )
    return math.exp(float(result.x)), float(result.fun)


def _law_samples(
    damper: Damper,
    lam: float,
    omega0_rad_s: float,
    omega_start_rad_s: float,
    t: NDArray[np.float64],
    law: str,
) -> NDArray[np.float64]:
    result = decay_law(lam, omega0_rad_s, damper, omega_start_rad_s, t, law=law)
    if not result.success:
        raise RuntimeError(f"the averaged law could not be integrated: {result.message}")
    return result.omega_rad_s
