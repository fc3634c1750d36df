"""The averaged law (2.8) below the largest resonance: the evolution between and through them.

Above the largest resonance of (2.7) the decay-law route integrates (2.8) as it always has.
When the run starts below it, or reaches it before its end (the synchronous limit), the same
law is integrated across the whole Ω axis by
:func:`spinlab.physics.averaged_evolution.averaged_evolution`: inside each interval between
consecutive resonant points (2.8) holds with error O(ε) over times ~ε⁻¹; a regular resonant
point is passed, with a warning naming it and the time of passage; a singular one stops the
integration (or is approached without being reached), and the answer says which.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from spinlab import units
from spinlab.physics.averaged_decay import synchronous_limit_s
from spinlab.physics.averaged_evolution import (
    AveragedEvolution,
    ResonancePassage,
    SingularPoint,
    averaged_evolution,
)
from spinlab.physics.dampers import Damper, FlywheelDamper
from spinlab.physics.external_moments import (
    NO_MOMENT,
    ExternalMoment,
    averaged_rate_with_moment,
    external_moment,
)
from spinlab.schemas.orientation import ExternalMomentIn
from spinlab.services.orientation.applicability import resonance_json
from spinlab.services.orientation.field_errors import api_fields
from spinlab.services.orientation.inputs import days, deg


def needs_evolution(
    lam: float, omega0: float, damper: Damper, omega_initial: float, duration: float
) -> bool:
    """Whether a run of (2.8) meets a resonance: it starts below the largest or reaches it."""
    if isinstance(damper, FlywheelDamper) and damper.j_over_a == 0.0:
        return False  # no damping: Ω stays where it is
    with api_fields():
        limit = synchronous_limit_s(lam, omega0, damper, omega_initial)
    return limit == 0.0 or duration > limit


def _passage_json(p: ResonancePassage) -> dict[str, Any]:
    return {
        "resonance": resonance_json(p.resonance),
        "omega_deg_s": deg(p.omega_rad_s),
        "t_days": units.s_to_days(p.t_s),
        "direction": p.direction,
        "rate_deg_s_per_day": deg(p.rate_rad_s2) * units.DAY,
    }


def _singular_json(point: SingularPoint | None) -> dict[str, Any] | None:
    if point is None:
        return None
    return {
        "kind": point.kind,
        "omega_deg_s": deg(point.omega_rad_s),
        "resonance": None if point.resonance is None else resonance_json(point.resonance),
        "t_days": days(point.t_s),
        "message": point.message,
    }


def _resonance_name(r: dict[str, Any]) -> str:
    harmonic = f"l = {r['l']}" if r["m"] is None else f"l = {r['l']}, m = {r['m']}"
    return f"Ω = {r['omega_deg_s']:.4g} deg/s ({harmonic} of {r['condition']})"


def evolution_warnings(evolution: dict[str, Any]) -> list[str]:
    """One line naming every passage (resonance and time), one for a stop or an approach."""
    notes = []
    passages = evolution["passages"]
    if passages:
        named = "; ".join(
            f"{_resonance_name(p['resonance'])} at t = {p['t_days']:.4g} days" for p in passages
        )
        notes.append(
            f"|Ω| passed {len(passages)} resonance{'s' if len(passages) > 1 else ''}: {named}. "
            "(2.8) holds between resonances with error O(ε) over times ~1/ε; the error may grow "
            "at each passage."
        )
    stop = evolution["stop"]
    if stop is not None:
        notes.append(
            f"The averaged evolution stops at t = {stop['t_days']:.4g} days, at a point (2.8) "
            f"cannot pass ({stop['kind']}): {stop['message']} The samples after it are left out."
        )
    approach = evolution["approach"]
    if approach is not None:
        notes.append(f"{approach['message']} (it is approached, not reached).")
    return notes


def tau_local(
    lam: float,
    omega0: float,
    damper: Damper,
    omega: NDArray[np.float64],
    moment: ExternalMoment = NO_MOMENT,
    exact_cos2: bool = True,
) -> list[float | None]:
    """−Ω/Ω̇ of (2.8)/(2.9) at each Ω, days (null where Ω̇ = 0)."""
    out: list[float | None] = []
    for w in omega.tolist():
        rate = averaged_rate_with_moment(lam, omega0, damper, moment, w, exact_cos2)
        tau = -w / rate if rate != 0.0 else math.inf
        out.append(units.s_to_days(tau) if math.isfinite(tau) else None)
    return out


def evolution_json(evo: AveragedEvolution) -> dict[str, Any]:
    """The ``evolution`` field of an answer: resonances, intervals, passages, stop, approach."""
    return {
        "resonances": [resonance_json(r) for r in evo.resonances],
        "intervals_deg_s": [[deg(a), deg(b)] for a, b in evo.intervals_rad_s],
        "passages": [_passage_json(p) for p in evo.passages],
        "stop": _singular_json(evo.stop),
        "approach": _singular_json(evo.approach),
    }


def evolution_series(
    lam: float,
    omega0: float,
    damper: Damper,
    omega_initial: float,
    t: NDArray[np.float64],
    moment: ExternalMoment = NO_MOMENT,
) -> tuple[AveragedEvolution, dict[str, Any]]:
    """(2.8) through the resonances on the times ``t``: the result and its API fields.

    The fields are ``t_days``, ``omega_deg_s``, ``tau_days_local`` (up to a stop) and
    ``evolution`` (the resonances, the intervals between them, passages, stop, approach).
    """
    with api_fields():
        evo = averaged_evolution(lam, omega0, damper, omega_initial, t, moment=moment)
    keep = np.isfinite(evo.omega_rad_s)
    omega = evo.omega_rad_s[keep]
    evolution = evolution_json(evo)
    fields = {
        "t_days": (t[keep] / units.DAY).tolist(),
        "omega_deg_s": (omega / units.DEG).tolist(),
        "tau_days_local": tau_local(lam, omega0, damper, omega, moment),
        "evolution": evolution,
    }
    return evo, fields


def moment_from(spec: ExternalMomentIn | None) -> ExternalMoment:
    """The moment of the request in SI (per unit A: rad/s², 1/s); none: :data:`NO_MOMENT`."""
    if spec is None:
        return NO_MOMENT
    with api_fields("external_moment."):
        return external_moment(
            constant_over_a_rad_s2=spec.constant_deg_s_per_day * units.DEG / units.DAY,
            linear_over_a_per_s=spec.linear_per_day / units.DAY,
        )
