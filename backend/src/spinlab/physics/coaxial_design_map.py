"""Design-space map of Fig. 3 and the θ(t) curves of Fig. 4 of the coaxial paper.

The designer's parameters are the changes {Δ_A, Δ_C} of the inertias of body 1 over the burn.
The line Δ_A = kΔ_C, k = A/C₁ (4.10), splits their plane into region D, where condition (4.8)
Δ_A/A > Δ_C/C₁ holds and the nutation shrinks, and region N; points on the line itself (within
a relative tolerance, :data:`~spinlab.physics.coaxial_analytic.LINE_RTOL`) are region L. Every
cell of the map is a full simulation of (2.14)–(2.15) (:mod:`spinlab.physics.coaxial_ensemble`);
beside it stands the averaged estimate (4.5) (or (4.4) for the end and peak values). Candidate
points are ranked by the criterion (4.9), Δ_A/A − Δ_C/C₁: rank 1 lies farthest above the line.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal, get_args

import numpy as np
from numpy.typing import NDArray

from spinlab.parameter_checks import check_finite
from spinlab.physics.coaxial_analytic import (
    Region,
    averaged_angles,
    averaged_final_theta,
    averaged_max_theta,
    averaged_mean_theta2,
    boundary_slope,
    design_criterion,
    design_region,
    fresnel_angles,
)
from spinlab.physics.coaxial_ensemble import integrate_ensemble
from spinlab.physics.coaxial_equations import check_n_samples, nutation_angle
from spinlab.physics.coaxial_params import (
    CentreOfMassShift,
    CoaxialParameters,
    ParameterValueError,
)

__all__ = [
    "METRICS",
    "Candidate",
    "CandidateCurve",
    "DesignMap",
    "Metric",
    "RankedCandidate",
    "candidate_curves",
    "compute_design_map",
    "rank_candidates",
]

Metric = Literal["mean_theta2", "final_theta", "max_theta"]
METRICS: tuple[Metric, ...] = get_args(Metric)

#: Largest map the numerics accept (memory ~ 200 bytes a cell); the web layer sets its own,
#: smaller, limit for synchronous requests.
MAX_CELLS = 1 << 20


@dataclass(frozen=True)
class Candidate:
    """A labelled design point {Δ_A, Δ_C}, kg·m²."""

    label: str
    delta_a: float
    delta_c: float


@dataclass(frozen=True)
class RankedCandidate:
    """A candidate with its rank by (4.9), its region and its metric.

    Attributes
    ----------
    label : str
    rank : int
        1 for the largest criterion (farthest above the line), n for the smallest.
    delta_a, delta_c : float
        kg·m².
    criterion : float
        Δ_A/A − Δ_C/C₁ of (4.9); 4τ̄ for r₀ = 0.
    signed_distance : float
        Euclidean distance from the line Δ_A = kΔ_C in the {Δ_A, Δ_C} plane, positive above
        it, kg·m² (= A·criterion/√(1 + k²), so it ranks the same way).
    region : {"D", "N", "L"}
        "D" where (4.8) holds, "L" on the line (4.10), "N" below it.
    metric_full, metric_averaged : float
        The chosen metric from the full equations and from (4.5)/(4.4).
    """

    label: str
    rank: int
    delta_a: float
    delta_c: float
    criterion: float
    signed_distance: float
    region: Region
    metric_full: float
    metric_averaged: float


@dataclass(frozen=True)
class DesignMap:
    """The Fig. 3 map: every cell's metric from the full equations and from (4.5)/(4.4).

    Arrays over the grid have shape (n_a, n_c), row i for ``delta_a[i]``, column j for
    ``delta_c[j]``.

    Attributes
    ----------
    k : float
        Slope A/C₁ of the line (4.10).
    line_delta_c, line_delta_a : tuple of float
        Two points of the line Δ_A = kΔ_C at the ends of the Δ_C range, kg·m².
    metric : str
        The metric of ``metric_full``/``metric_averaged``.
    delta_a, delta_c : ndarray, shapes (n_a,), (n_c,)
        Grid values, kg·m².
    metric_full, metric_averaged : ndarray, shape (n_a, n_c)
        The chosen metric (rad² for ``mean_theta2``, rad otherwise); NaN where a cell failed.
    metrics_full, metrics_averaged : dict of str to ndarray, shape (n_a, n_c)
        All three metrics.
    criterion : ndarray, shape (n_a, n_c)
        Δ_A/A − Δ_C/C₁ of (4.9).
    region : ndarray of str, shape (n_a, n_c)
        "D", "N" or "L" (on the line (4.10)), condition (4.8).
    constant_inertia_full, constant_inertia_averaged : float
        The chosen metric for Δ_A = Δ_C = 0 (constant inertias), the reference of Fig. 4.
    candidates : list of RankedCandidate
        Sorted by rank.
    success : bool
        Whether every simulation reached T.
    message : str
    """

    k: float
    line_delta_c: tuple[float, float]
    line_delta_a: tuple[float, float]
    metric: Metric
    delta_a: NDArray[np.float64]
    delta_c: NDArray[np.float64]
    metric_full: NDArray[np.float64]
    metric_averaged: NDArray[np.float64]
    metrics_full: dict[str, NDArray[np.float64]]
    metrics_averaged: dict[str, NDArray[np.float64]]
    criterion: NDArray[np.float64]
    region: NDArray[np.str_]
    constant_inertia_full: float
    constant_inertia_averaged: float
    candidates: list[RankedCandidate]
    success: bool
    message: str


@dataclass(frozen=True)
class CandidateCurve:
    """θ(t) of one design point: full equations and the approximations, like Fig. 4.

    Attributes
    ----------
    label : str
    delta_a, delta_c : float
        kg·m².
    t_s : ndarray, shape (m,)
        s.
    theta_full : ndarray, shape (m,)
        Exact nutation angle from the full equations, rad.
    theta_small_angle : ndarray, shape (m,)
        √(γ² + ψ²) (3.8) from the full equations (what the paper plots), rad.
    theta_fresnel : ndarray, shape (m,)
        √(γ² + ψ²) from the Fresnel solution (3.10), rad.
    theta_averaged : ndarray, shape (m,)
        √(γ² + ψ²) from the averaged solution (4.4), rad.
    success : bool
    """

    label: str
    delta_a: float
    delta_c: float
    t_s: NDArray[np.float64]
    theta_full: NDArray[np.float64]
    theta_small_angle: NDArray[np.float64]
    theta_fresnel: NDArray[np.float64]
    theta_averaged: NDArray[np.float64]
    success: bool


def _check_range(
    name: str, value: Sequence[float], initial: float, initial_name: str
) -> tuple[float, float]:
    if len(value) != 2:
        raise ParameterValueError(name, f"must be [lo, hi], got {len(value)} values")
    lo = check_finite(name, value[0])
    hi = check_finite(name, value[1])
    if not lo < hi:
        raise ParameterValueError(name, f"needs lo < hi, got [{lo!r}, {hi!r}]")
    if initial - hi <= 0.0:
        raise ParameterValueError(
            name,
            f"{initial_name} - hi = {initial - hi!r}: the final inertia of body 1 must stay "
            "positive over the whole range (condition (4.2))",
        )
    if not -initial < lo:
        raise ParameterValueError(
            name,
            f"lo = {lo!r} is below -{initial_name} = {-initial!r}: a burn may at most double "
            "the inertia of body 1",
        )
    return lo, hi


def _check_count(name: str, value: int) -> int:
    if isinstance(value, bool) or int(value) != value or int(value) < 2:
        raise ParameterValueError(name, f"must be an integer >= 2, got {value!r}")
    return int(value)


def _check_candidates(base: CoaxialParameters, candidates: Sequence[Candidate]) -> None:
    seen: set[str] = set()
    for c in candidates:
        if not c.label or c.label in seen:
            raise ParameterValueError(
                "candidates", f"labels must be unique and non-empty: {c.label!r}"
            )
        seen.add(c.label)
        for name, value, initial in (
            ("delta_a", c.delta_a, base.a1),
            ("delta_c", c.delta_c, base.c1),
        ):
            if not math.isfinite(value) or not abs(value) < initial:
                raise ParameterValueError(
                    "candidates",
                    f"candidate {c.label!r}: {name} = {value!r} must be finite and below the "
                    "initial inertia in magnitude: the final inertia stays positive "
                    "(condition (4.2)) and at most doubles",
                )


def _tau_bar(
    base: CoaxialParameters, delta_a: NDArray[np.float64], delta_c: NDArray[np.float64]
) -> NDArray[np.float64]:
    """τ̄ = κT/(2ω) of every design point, with κ of (3.5) (vectorised phase_coefficients)."""
    t_end = base.burn_time_s
    a = delta_a / t_end
    c = delta_c / t_end
    n = a * base.r0_rad_s - c * (base.r0_rad_s + base.sigma0_rad_s)
    kappa = (a * base.omega - n) / (2.0 * base.a_total)
    return np.asarray(kappa * t_end / (2.0 * base.omega))


def _averaged_metrics(
    base: CoaxialParameters, delta_a: NDArray[np.float64], delta_c: NDArray[np.float64]
) -> dict[str, NDArray[np.float64]]:
    tb = _tau_bar(base, delta_a, delta_c)
    s = base.s0_rad - base.phi0_rad
    args = (base.g0, base.omega, tb, base.burn_time_s, s, base.gamma0_rad, base.psi0_rad)
    return {
        "mean_theta2": averaged_mean_theta2(base.g0, tb, s, base.gamma0_rad, base.psi0_rad),
        "final_theta": averaged_final_theta(*args),
        "max_theta": averaged_max_theta(*args),
    }


def rank_candidates(
    candidates: Sequence[Candidate],
    a_total: float,
    c1: float,
    metric_full: Sequence[float] | NDArray[np.float64] | None = None,
    metric_averaged: Sequence[float] | NDArray[np.float64] | None = None,
) -> list[RankedCandidate]:
    """Rank design points by the criterion (4.9), rank 1 farthest above the line (4.10).

    Ties keep the input order. Metrics are given in the input order (NaN if omitted).
    """
    n = len(candidates)
    da = np.array([c.delta_a for c in candidates], dtype=np.float64)
    dc = np.array([c.delta_c for c in candidates], dtype=np.float64)
    crit = design_criterion(da, dc, a_total, c1)
    regions = design_region(da, dc, a_total, c1)
    k = boundary_slope(a_total, c1)
    full = np.full(n, np.nan) if metric_full is None else np.asarray(metric_full, dtype=np.float64)
    avg = (
        np.full(n, np.nan)
        if metric_averaged is None
        else np.asarray(metric_averaged, dtype=np.float64)
    )
    order = sorted(range(n), key=lambda i: -crit[i])
    return [
        RankedCandidate(
            label=candidates[i].label,
            rank=rank,
            delta_a=float(da[i]),
            delta_c=float(dc[i]),
            criterion=float(crit[i]),
            signed_distance=float((da[i] - k * dc[i]) / math.hypot(1.0, k)),
            region=str(regions[i]),  # type: ignore[arg-type]
            metric_full=float(full[i]),
            metric_averaged=float(avg[i]),
        )
        for rank, i in enumerate(order, start=1)
    ]


def check_design_map_inputs(
    base: CoaxialParameters,
    delta_a_range: Sequence[float],
    delta_c_range: Sequence[float],
    n_a: int,
    n_c: int,
    metric: str,
    candidates: Sequence[Candidate] = (),
) -> tuple[float, float, float, float, int, int]:
    """Every check of :func:`compute_design_map`, without integrating anything.

    Returns the ranges and counts as checked: (lo_a, hi_a, lo_c, hi_c, n_a, n_c).
    """
    lo_a, hi_a = _check_range("delta_a_range", delta_a_range, base.a1, "a1")
    lo_c, hi_c = _check_range("delta_c_range", delta_c_range, base.c1, "c1")
    na = _check_count("n_a", n_a)
    nc = _check_count("n_c", n_c)
    if na * nc > MAX_CELLS:
        raise ParameterValueError("n_a", f"n_a * n_c must not exceed {MAX_CELLS}")
    if metric not in METRICS:
        raise ParameterValueError("metric", f"must be one of {', '.join(METRICS)}, got {metric!r}")
    _check_candidates(base, candidates)
    return lo_a, hi_a, lo_c, hi_c, na, nc


def compute_design_map(
    base: CoaxialParameters,
    delta_a_range: Sequence[float],
    delta_c_range: Sequence[float],
    n_a: int,
    n_c: int,
    metric: Metric = "mean_theta2",
    candidates: Sequence[Candidate] = (),
    centre_of_mass: CentreOfMassShift | None = None,
) -> DesignMap:
    """The Fig. 3 map over a uniform n_a × n_c grid of {Δ_A, Δ_C}, with ranked candidates.

    Parameters
    ----------
    base : CoaxialParameters
        Everything but the design point (its ``delta_a``/``delta_c`` are ignored).
    delta_a_range, delta_c_range : sequence of two floats
        [lo, hi] of Δ_A and Δ_C, kg·m², lo < hi, with A₁ − hi > 0 and C₁ − hi > 0 (4.2).
    n_a, n_c : int
        Grid points along Δ_A and Δ_C (ends included), ≥ 2.
    metric : {"mean_theta2", "final_theta", "max_theta"}
        (1/T)∫θ² dt (rad²), θ(T) or max θ over the burn (rad).
    candidates : sequence of Candidate
        Labelled design points to classify, evaluate and rank.
    centre_of_mass : CentreOfMassShift, optional
        The term mρ_C² of (2.12) in the full equations of every cell (None: (2.15)). The
        averaged metrics (4.5) do not have it.

    Returns
    -------
    DesignMap

    Raises
    ------
    ParameterValueError
        ``field`` is one of delta_a_range, delta_c_range, n_a, n_c, metric, candidates.
    """
    lo_a, hi_a, lo_c, hi_c, na, nc = check_design_map_inputs(
        base, delta_a_range, delta_c_range, n_a, n_c, metric, candidates
    )

    grid_a = np.linspace(lo_a, hi_a, na)
    grid_c = np.linspace(lo_c, hi_c, nc)
    mesh_a, mesh_c = np.meshgrid(grid_a, grid_c, indexing="ij")
    cand_a = np.array([c.delta_a for c in candidates], dtype=np.float64)
    cand_c = np.array([c.delta_c for c in candidates], dtype=np.float64)
    # One ensemble for the grid, the candidates and the constant-inertia reference point.
    all_a = np.concatenate([mesh_a.ravel(), cand_a, [0.0]])
    all_c = np.concatenate([mesh_c.ravel(), cand_c, [0.0]])
    ens = integrate_ensemble(base, all_a, all_c, centre_of_mass=centre_of_mass)
    ok = ens.status == 0
    full = {
        "mean_theta2": np.where(ok, ens.mean_theta2, np.nan),
        "final_theta": np.where(ok, ens.final_theta, np.nan),
        "max_theta": np.where(ok, ens.max_theta, np.nan),
    }
    averaged = _averaged_metrics(base, all_a, all_c)
    n_grid = na * nc
    n_cand = len(candidates)
    crit = design_criterion(mesh_a, mesh_c, base.a_total, base.c1)
    k = boundary_slope(base.a_total, base.c1)
    ranked = rank_candidates(
        candidates,
        base.a_total,
        base.c1,
        full[metric][n_grid : n_grid + n_cand],
        averaged[metric][n_grid : n_grid + n_cand],
    )
    return DesignMap(
        k=k,
        line_delta_c=(lo_c, hi_c),
        line_delta_a=(k * lo_c, k * hi_c),
        metric=metric,
        delta_a=grid_a,
        delta_c=grid_c,
        metric_full=full[metric][:n_grid].reshape(na, nc),
        metric_averaged=averaged[metric][:n_grid].reshape(na, nc),
        metrics_full={m: v[:n_grid].reshape(na, nc) for m, v in full.items()},
        metrics_averaged={m: v[:n_grid].reshape(na, nc) for m, v in averaged.items()},
        criterion=crit,
        region=design_region(mesh_a, mesh_c, base.a_total, base.c1),
        constant_inertia_full=float(full[metric][-1]),
        constant_inertia_averaged=float(averaged[metric][-1]),
        candidates=ranked,
        success=ens.success,
        message=ens.message,
    )


def candidate_curves(
    base: CoaxialParameters,
    candidates: Sequence[Candidate],
    n_samples: int = 501,
    centre_of_mass: CentreOfMassShift | None = None,
) -> list[CandidateCurve]:
    """θ(t) of each design point from the full equations and the approximations (Fig. 4).

    The full solution comes from the ensemble integrator (same tolerances as the map); the
    approximate curves are √(γ² + ψ²) from the Fresnel solution (3.10) and from (4.4).
    """
    m = check_n_samples(n_samples)
    _check_candidates(base, candidates)
    if not candidates:
        return []
    ens = integrate_ensemble(
        base,
        [c.delta_a for c in candidates],
        [c.delta_c for c in candidates],
        n_samples=m,
        keep_states=True,
        centre_of_mass=centre_of_mass,
    )
    assert ens.states is not None
    curves = []
    for i, c in enumerate(candidates):
        point = _with_design(base, c.delta_a, c.delta_c)
        g_f, p_f = fresnel_angles(point, ens.t_s)
        g_a, p_a = averaged_angles(point, ens.t_s)
        ok = bool(ens.status[i] == 0)
        gamma = ens.states[i, :, 4]
        psi = ens.states[i, :, 5]
        curves.append(
            CandidateCurve(
                label=c.label,
                delta_a=c.delta_a,
                delta_c=c.delta_c,
                t_s=ens.t_s,
                theta_full=nutation_angle(gamma, psi) if ok else np.full(m, np.nan),
                theta_small_angle=np.hypot(gamma, psi) if ok else np.full(m, np.nan),
                theta_fresnel=np.hypot(g_f, p_f),
                theta_averaged=np.hypot(g_a, p_a),
                success=ok,
            )
        )
    return curves


def _with_design(base: CoaxialParameters, delta_a: float, delta_c: float) -> CoaxialParameters:
    return replace(base, delta_a=float(delta_a), delta_c=float(delta_c))
