"""Compiled ensemble integrator of the full coaxial equations (2.14)–(2.15), one cell per thread.

Every cell of a design map is an independent simulation of the same ten-state system
(:mod:`spinlab.physics.coaxial_equations`) with its own inertia laws (3.1). This module
integrates all of them with Dormand–Prince 8(5,3) — the DOP853 of Hairer, Nørsett & Wanner,
with SciPy's coefficients, error norm, step-size control and 7th-order dense output: the
stepper :func:`~spinlab.physics.rk_dop853.dop853_step` that the satellite simulation
integrates with too — compiled with numba and spread over the cores with ``prange``. Each
cell reports the metrics of the burn: (1/T)∫θ² dt (from a quadrature state), θ(T), and max θ,
where the local maxima of θ are located on the dense output as the upward zero crossings of
d(cos θ)/dt, as the reference :func:`~spinlab.physics.coaxial_equations.simulate_coaxial` does
with a SciPy event.

The choice of a hand-written kernel over heyoka's ensemble mode and CyRK is explained, with
measurements, in ``bench/README.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numba as nb
import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab.physics import interruption
from spinlab.physics.coaxial_equations import N_STATE, check_n_samples, initial_state
from spinlab.physics.coaxial_params import (
    CentreOfMassShift,
    CoaxialParameters,
    ParameterValueError,
)
from spinlab.physics.rk_dop853 import (
    ACCEPTED,
    N_DENSE,
    N_STAGES,
    N_STAGES_EXTENDED,
    dop853_dense_coefficients,
    dop853_dense_stages,
    dop853_initial_step,
    dop853_initial_trial,
    dop853_interpolate,
    dop853_step,
)

__all__ = ["EnsembleResult", "integrate_ensemble", "warm_up"]

#: Default tolerances: those of the reference solve_ivp run. The global error of θ they give
#: over a 25 s burn is ~3e-10 rad against an rtol = 1e-13 solution (bench/README.md), far
#: inside the 1e-7 rad to which the map must agree with the reference.
DEFAULT_RTOL = 1e-10
DEFAULT_ATOL = 1e-12
MAX_STEPS = 1_000_000

STATUS_OK = 0
STATUS_STEP_TOO_SMALL = 1
STATUS_TOO_MANY_STEPS = 2
STATUS_INTERRUPTED = 3
_STATUS_TEXT = {
    STATUS_STEP_TOO_SMALL: "step size fell below the spacing of floats (singular angles?)",
    STATUS_TOO_MANY_STEPS: f"more than {MAX_STEPS} steps",
}

_NS = N_STAGES
_NSE = N_STAGES_EXTENDED
_NO_TRIAL_CAP = 2**62


@nb.njit(cache=True, nogil=True)
def _rhs(
    t: float, y: NDArray[np.float64], par: NDArray[np.float64], out: NDArray[np.float64]
) -> None:
    """(2.12) with (2.13), (2.14) and the two θ² quadratures.

    par = (A₁, A₂, C₁, C₂, a, c, M_δ, m₀, ṁ, ρ̇_C): the mass m₀ + ṁt and the offset ρ̇_C t of
    the term mρ_C² of (2.12); ρ̇_C = 0 makes it exactly (2.15).
    """
    p = y[0]
    q = y[1]
    r = y[2]
    sigma = y[3]
    gamma = y[4]
    psi = y[5]
    phi = y[6]
    c1t = par[2] - par[5] * t
    a3 = par[0] - par[4] * t + par[1]
    c3 = c1t + par[3]
    gyro = (c3 - a3) * r + c1t * sigma
    rho = par[9] * t
    a3_eff = a3 - (par[7] + par[8] * t) * (rho * rho)
    sin_phi = math.sin(phi)
    cos_phi = math.cos(phi)
    sin_g = math.sin(gamma)
    cos_g = math.cos(gamma)
    u = p * cos_phi - q * sin_phi
    cg_sp = cos_g * math.sin(psi)
    theta = math.atan2(math.sqrt(sin_g * sin_g + cg_sp * cg_sp), cos_g * math.cos(psi))
    out[0] = -gyro * q / a3_eff
    out[1] = gyro * p / a3_eff
    out[2] = -par[6] / par[3]
    out[3] = par[6] / c1t + par[6] / par[3]
    out[4] = p * sin_phi + q * cos_phi
    out[5] = u / cos_g
    out[6] = r - sin_g / cos_g * u
    out[7] = sigma
    out[8] = theta * theta
    out[9] = gamma * gamma + psi * psi


@nb.njit(cache=True, nogil=True)
def _theta_of(y: NDArray[np.float64]) -> float:
    """Exact nutation angle from γ = y[4], ψ = y[5] (cos θ = cos γ cos ψ)."""
    sin_g = math.sin(y[4])
    cos_g = math.cos(y[4])
    cg_sp = cos_g * math.sin(y[5])
    return math.atan2(math.sqrt(sin_g * sin_g + cg_sp * cg_sp), cos_g * math.cos(y[5]))


@nb.njit(cache=True, nogil=True)
def _cos_theta_rate(y: NDArray[np.float64]) -> float:
    """d(cos θ)/dt along (2.14); its upward zero crossings are the local maxima of θ."""
    p = y[0]
    q = y[1]
    phi = y[6]
    gamma_dot = p * math.sin(phi) + q * math.cos(phi)
    u = p * math.cos(phi) - q * math.sin(phi)
    rate: float = -math.sin(y[4]) * math.cos(y[5]) * gamma_dot - math.sin(y[5]) * u
    return rate


@nb.njit(cache=True, nogil=True)
def _integrate_cell(
    par: NDArray[np.float64],
    y0: NDArray[np.float64],
    t_end: float,
    t_samples: NDArray[np.float64],
    rtol: float,
    atol: float,
    theta_out: NDArray[np.float64],
    states_out: NDArray[np.float64],
    final_out: NDArray[np.float64],
    stop: NDArray[np.int64],
) -> tuple[int, int, float, float]:
    """DOP853 over [0, t_end] for one cell; returns (status, nfev, max θ, time of max θ).

    rk_dop853's stepper, with this module's right-hand side inlined; after every step the
    maxima of θ are located on the step's dense output, which is built only for steps with an
    event or a sample.
    """
    n = y0.shape[0]
    K = np.empty((_NSE, n))
    F = np.empty((N_DENSE, n))
    atol_v = np.full(n, atol)
    y = y0.copy()
    y_new = np.empty(n)
    y_stage = np.empty(n)
    y_dense = np.empty(n)
    f = np.empty(n)
    f_new = np.empty(n)
    keep_states = states_out.shape[0] > 0
    m = t_samples.shape[0]

    t = 0.0
    _rhs(t, y, par, f)
    nfev = 1

    h0, d1 = dop853_initial_trial(y, f, t_end, rtol, atol_v, y_stage)
    _rhs(t + h0, y_stage, par, f_new)
    nfev += 1
    h_abs = dop853_initial_step(y, f, f_new, h0, d1, t_end, math.inf, rtol, atol_v)

    theta_max = _theta_of(y)
    t_max = 0.0
    g_old = _cos_theta_rate(y)
    i_s = 0
    while i_s < m and t_samples[i_s] <= 0.0:
        theta_out[i_s] = theta_max
        if keep_states:
            states_out[i_s, :] = y
        i_s += 1

    status = STATUS_OK
    n_steps = 0
    while t < t_end:
        if stop[0] != 0:  # see spinlab.physics.interruption
            status = STATUS_INTERRUPTED
            break
        # Accepted steps are capped below, not trials; a non-finite trial step is rejected.
        step, t_new, h, h_abs, n_trials = dop853_step(
            _rhs,
            par,
            t,
            y,
            f,
            h_abs,
            t_end,
            math.inf,
            rtol,
            atol_v,
            K,
            y_new,
            y_stage,
            _NO_TRIAL_CAP,
            False,
        )
        nfev += _NS * n_trials
        if step != ACCEPTED:
            status = STATUS_STEP_TOO_SMALL  # the only failure left to dop853_step here
            break
        n_steps += 1
        if n_steps > MAX_STEPS:
            status = STATUS_TOO_MANY_STEPS
            break
        f_new[:] = K[_NS]

        g_new = _cos_theta_rate(y_new)
        need_event = g_old < 0.0 and g_new >= 0.0
        need_samples = i_s < m and t_samples[i_s] <= t_new
        if need_event or need_samples:
            # Three extra stages and the coefficients of the 7th-order interpolant.
            dop853_dense_stages(_rhs, par, t, y, h, K, y_stage)
            nfev += _NSE - _NS - 1
            dop853_dense_coefficients(K, y, y_new, f_new, h, F)
        if need_event:
            # Illinois false position on x in [0, 1] for d(cos θ)/dt = 0.
            xa = 0.0
            xb = 1.0
            ga = g_old
            gb = g_new
            side = 0
            xr = 1.0
            for _ in range(100):
                xr = (xa * gb - xb * ga) / (gb - ga) if gb != ga else 0.5 * (xa + xb)
                dop853_interpolate(F, y, xr, y_dense)
                gr = _cos_theta_rate(y_dense)
                if gr == 0.0:
                    break
                if (gr < 0.0) == (ga < 0.0):
                    xa = xr
                    ga = gr
                    if side == -1:
                        gb *= 0.5
                    side = -1
                else:
                    xb = xr
                    gb = gr
                    if side == 1:
                        ga *= 0.5
                    side = 1
                if xb - xa < 1e-15:
                    break
            dop853_interpolate(F, y, xr, y_dense)
            th = _theta_of(y_dense)
            if th > theta_max:
                theta_max = th
                t_max = t + xr * h
        while i_s < m and t_samples[i_s] <= t_new:
            if t_samples[i_s] >= t_new:
                y_dense[:] = y_new
            else:
                dop853_interpolate(F, y, (t_samples[i_s] - t) / h, y_dense)
            theta_out[i_s] = _theta_of(y_dense)
            if keep_states:
                states_out[i_s, :] = y_dense
            i_s += 1
        th_end = _theta_of(y_new)
        if th_end > theta_max:
            theta_max = th_end
            t_max = t_new
        t = t_new
        y[:] = y_new
        f[:] = f_new
        g_old = g_new
    final_out[:] = y
    return status, nfev, theta_max, t_max


@nb.njit(cache=True, nogil=True, parallel=True)
def _integrate_cells(
    par: NDArray[np.float64],
    y0: NDArray[np.float64],
    t_end: float,
    t_samples: NDArray[np.float64],
    rtol: float,
    atol: float,
    keep_states: bool,
    theta_out: NDArray[np.float64],
    states_out: NDArray[np.float64],
    final_out: NDArray[np.float64],
    max_out: NDArray[np.float64],
    t_max_out: NDArray[np.float64],
    status_out: NDArray[np.int64],
    nfev_out: NDArray[np.int64],
    stop: NDArray[np.int64],
) -> None:
    """Integrate every row of ``par``/``y0`` in parallel (numba ``prange`` over cells)."""
    n_cells = par.shape[0]
    empty = np.empty((0, y0.shape[1]))
    for k in nb.prange(n_cells):
        st = states_out[k] if keep_states else empty
        status, nfev, th_max, t_max = _integrate_cell(
            par[k], y0[k], t_end, t_samples, rtol, atol, theta_out[k], st, final_out[k], stop
        )
        max_out[k] = th_max
        t_max_out[k] = t_max
        status_out[k] = status
        nfev_out[k] = nfev


@dataclass(frozen=True)
class EnsembleResult:
    """Full-equation solutions for an ensemble of inertia-law pairs (Δ_A, Δ_C).

    Attributes
    ----------
    delta_a, delta_c : ndarray, shape (n,)
        Design points, kg·m².
    t_s : ndarray, shape (m,)
        Sample times (m = 0 if no samples were asked for), s.
    theta : ndarray, shape (n, m)
        Exact nutation angle at the sample times, rad.
    states : ndarray, shape (n, m, 10) or None
        Full state at the sample times (order of ``coaxial_equations.STATE_NAMES``).
    mean_theta2, mean_theta2_small_angle : ndarray, shape (n,)
        (1/T)∫θ² dt, exact and from (3.8), rad².
    final_theta, max_theta, t_max_theta : ndarray, shape (n,)
        θ(T), max θ over [0, T] (rad) and its time (s).
    final_state : ndarray, shape (n, 10)
        State at T.
    nfev : ndarray of int, shape (n,)
        Right-hand-side evaluations per cell.
    status : ndarray of int, shape (n,)
        0 for success, 1 step too small, 2 too many steps.
    success : bool
        Whether every cell reached T.
    message : str
        Summary of failures, or "ok".
    """

    delta_a: NDArray[np.float64]
    delta_c: NDArray[np.float64]
    t_s: NDArray[np.float64]
    theta: NDArray[np.float64]
    states: NDArray[np.float64] | None
    mean_theta2: NDArray[np.float64]
    mean_theta2_small_angle: NDArray[np.float64]
    final_theta: NDArray[np.float64]
    max_theta: NDArray[np.float64]
    t_max_theta: NDArray[np.float64]
    final_state: NDArray[np.float64]
    nfev: NDArray[np.int64]
    status: NDArray[np.int64]
    success: bool
    message: str


def _design_points(
    base: CoaxialParameters, delta_a: ArrayLike, delta_c: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    da = np.atleast_1d(np.asarray(delta_a, dtype=np.float64)).ravel()
    dc = np.atleast_1d(np.asarray(delta_c, dtype=np.float64)).ravel()
    if da.shape != dc.shape:
        raise ParameterValueError(
            "delta_c", f"delta_a and delta_c must have the same length, got {da.size}, {dc.size}"
        )
    for name, arr, initial in (("delta_a", da, base.a1), ("delta_c", dc, base.c1)):
        if not np.all(np.isfinite(arr)):
            raise ParameterValueError(name, "values must be finite")
        if np.any(initial - arr <= 0.0):
            raise ParameterValueError(
                name, "the final inertia of body 1 must stay positive (condition (4.2))"
            )
    return da, dc


def integrate_ensemble(
    base: CoaxialParameters,
    delta_a: ArrayLike,
    delta_c: ArrayLike,
    *,
    n_samples: int = 0,
    keep_states: bool = False,
    rtol: float = DEFAULT_RTOL,
    atol: float = DEFAULT_ATOL,
    centre_of_mass: CentreOfMassShift | None = None,
) -> EnsembleResult:
    """Integrate (2.14)–(2.15), or (2.12), for every design point (Δ_A[i], Δ_C[i]) of ``base``.

    All other parameters (initial inertias, burn time, initial state, M_δ) are those of
    ``base``; its own ``delta_a``/``delta_c`` are ignored.

    Parameters
    ----------
    base : CoaxialParameters
    delta_a, delta_c : array_like, shape (n,)
        Δ_A and Δ_C of the cells, kg·m²; A₁ − Δ_A and C₁ − Δ_C must stay positive.
    n_samples : int
        0 for metrics only, or the number (≥ 2) of uniform samples of θ over [0, T].
    keep_states : bool
        Also return the full state at the samples (memory n × n_samples × 10 floats).
    rtol, atol : float
        DOP853 tolerances.
    centre_of_mass : CentreOfMassShift, optional
        The term mρ_C² of (2.12), the same for every cell (None: (2.15)). It is checked against
        every cell's A₃(t), which must stay above it.

    Returns
    -------
    EnsembleResult
    """
    da, dc = _design_points(base, delta_a, delta_c)
    if n_samples != 0:
        check_n_samples(n_samples)
    if not (0.0 < rtol < 1.0 and atol > 0.0):
        raise ParameterValueError("rtol", "need 0 < rtol < 1 and atol > 0")
    n = da.size
    t_end = base.burn_time_s
    t_s = np.linspace(0.0, t_end, n_samples) if n_samples else np.empty(0)
    if centre_of_mass is not None:
        for a_i in np.unique(da):
            centre_of_mass.check_against(replace(base, delta_a=float(a_i)))
    par = np.empty((n, 10))
    par[:, 0] = base.a1
    par[:, 1] = base.a2
    par[:, 2] = base.c1
    par[:, 3] = base.c2
    par[:, 4] = da / t_end
    par[:, 5] = dc / t_end
    par[:, 6] = base.m_delta_n_m
    if centre_of_mass is None:
        par[:, 7:] = 0.0
    else:
        par[:, 7] = centre_of_mass.mass0_kg
        par[:, 8] = (centre_of_mass.mass_final_kg - centre_of_mass.mass0_kg) / t_end
        par[:, 9] = centre_of_mass.rho_c_final_m / t_end
    y0 = np.tile(initial_state(base), (n, 1))
    theta = np.empty((n, t_s.size))
    states = np.empty((n, t_s.size, N_STATE)) if keep_states else np.empty((0, 0, N_STATE))
    final = np.empty((n, N_STATE))
    th_max = np.empty(n)
    t_max = np.empty(n)
    status = np.empty(n, dtype=np.int64)
    nfev = np.empty(n, dtype=np.int64)
    _integrate_cells(
        par,
        y0,
        t_end,
        t_s,
        rtol,
        atol,
        keep_states,
        theta,
        states,
        final,
        th_max,
        t_max,
        status,
        nfev,
        interruption.current_flag(),
    )
    if np.any(status == STATUS_INTERRUPTED):
        raise interruption.Interrupted("stopped during the ensemble integration of (2.14)–(2.15)")
    failed = np.flatnonzero(status != STATUS_OK)
    if failed.size:
        first = int(failed[0])
        message = (
            f"{failed.size} of {n} cells failed; first at delta_a={da[first]!r}, "
            f"delta_c={dc[first]!r}: {_STATUS_TEXT[int(status[first])]}"
        )
    else:
        message = "ok"
    return EnsembleResult(
        delta_a=da,
        delta_c=dc,
        t_s=t_s,
        theta=theta,
        states=states if keep_states else None,
        mean_theta2=final[:, 8] / t_end,
        mean_theta2_small_angle=final[:, 9] / t_end,
        final_theta=np.asarray(
            np.arctan2(
                np.sqrt(
                    np.sin(final[:, 4]) ** 2 + (np.cos(final[:, 4]) * np.sin(final[:, 5])) ** 2
                ),
                np.cos(final[:, 4]) * np.cos(final[:, 5]),
            )
        ),
        max_theta=th_max,
        t_max_theta=t_max,
        final_state=final,
        nfev=nfev,
        status=status,
        success=failed.size == 0,
        message=message,
    )


def warm_up() -> None:
    """Compile (or load from numba's cache) the kernels on a two-cell ensemble."""
    base = CoaxialParameters(
        a1=2.5,
        a2=2.5,
        c1=0.9,
        c2=0.3,
        delta_a=0.0,
        delta_c=0.0,
        burn_time_s=0.1,
        sigma0_rad_s=20.0,
        r0_rad_s=0.0,
        gamma0_rad=0.1,
        psi0_rad=0.1,
        g0=-0.3,
        s0_rad=0.0,
    )
    integrate_ensemble(base, [0.0, 0.1], [0.0, 0.01], n_samples=3, keep_states=True)
