"""Benchmark of the coaxial ensemble: the shared DOP853 stepper against its own old loop.

The ensemble (:mod:`spinlab.physics.coaxial_ensemble`) integrates every cell of a design map
with :func:`~spinlab.physics.rk_dop853.dop853_step`, the stepper the satellite simulation
integrates with too, and locates the maxima of θ after every step. Before, the ensemble had a
step loop and kernels of its own; that loop is kept below, verbatim, as the baseline with the
``integrate_ensemble`` around it, and both are timed in the same run on the same cells
(interleaved, best of ``--repeats``), metrics only as the design map asks, and with θ(t)
samples as the curves do.

With ``--baseline-commit REV`` the baseline is instead the ensemble of that commit: its
``coaxial_ensemble.py`` and ``rk_dop853.py`` (read with ``git show``, imported under other
names; the modules they import besides are this checkout's), in the same process.

Prints the two times, their ratio (target: the shared stepper no slower than 1.05× the
baseline) and the largest difference between the two results.
"""

from __future__ import annotations

import argparse
import atexit
import importlib
import math
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numba as nb
import numpy as np
from numpy.typing import ArrayLike, NDArray

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "backend" / "src"))

from spinlab.physics import interruption
from spinlab.physics.coaxial_ensemble import EnsembleResult, integrate_ensemble, warm_up
from spinlab.physics.coaxial_equations import N_STATE, check_n_samples, initial_state
from spinlab.physics.coaxial_params import (
    CentreOfMassShift,
    CoaxialParameters,
    ParameterValueError,
)
from spinlab.physics.coaxial_presets import (
    PAPER_DELTA_A_RANGE,
    PAPER_DELTA_C_RANGE,
    paper_example,
)
from spinlab.physics.rk_dop853 import N_STAGES, N_STAGES_EXTENDED, scipy_tableau

MAX_STEPS = 1_000_000
STATUS_OK = 0
STATUS_STEP_TOO_SMALL = 1
STATUS_TOO_MANY_STEPS = 2
STATUS_INTERRUPTED = 3
DEFAULT_RTOL = 1e-10
DEFAULT_ATOL = 1e-12
_STATUS_TEXT = {
    STATUS_STEP_TOO_SMALL: "step size fell below the spacing of floats (singular angles?)",
    STATUS_TOO_MANY_STEPS: f"more than {MAX_STEPS} steps",
}

# ---- the ensemble's own DOP853 loop before the shared stepper (baseline, verbatim) ----------

_NS = N_STAGES  # 12 stages of the 8th-order step
_NSE = N_STAGES_EXTENDED  # 16 with the 3 dense-output stages
_A, _B, _C, _E3, _E5, _D = scipy_tableau()

_SAFETY = 0.9
_MIN_FACTOR = 0.2
_MAX_FACTOR = 10.0
_ERR_EXP = -1.0 / 8.0  # −1/(error estimator order + 1)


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
def _dense_eval(
    x: float, y_old: NDArray[np.float64], F: NDArray[np.float64], out: NDArray[np.float64]
) -> None:
    """Evaluate SciPy's DOP853 dense output at the fraction x of the step."""
    n = y_old.shape[0]
    k_last = F.shape[0] - 1
    for j in range(n):
        acc = 0.0
        for i in range(k_last, -1, -1):
            acc += F[i, j]
            if (k_last - i) % 2 == 0:
                acc *= x
            else:
                acc *= 1.0 - x
        out[j] = acc + y_old[j]


@nb.njit(cache=True, nogil=True)
def _old_integrate_cell(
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
    """DOP853 over [0, t_end] for one cell; returns (status, nfev, max θ, time of max θ)."""
    n = y0.shape[0]
    K = np.empty((_NSE, n))
    F = np.empty((7, n))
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

    # Initial step as in scipy.integrate._ivp.common.select_initial_step.
    d0 = 0.0
    d1 = 0.0
    for j in range(n):
        sc = atol + abs(y[j]) * rtol
        d0 += (y[j] / sc) ** 2
        d1 += (f[j] / sc) ** 2
    d0 = math.sqrt(d0 / n)
    d1 = math.sqrt(d1 / n)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, t_end)
    for j in range(n):
        y_stage[j] = y[j] + h0 * f[j]
    _rhs(t + h0, y_stage, par, f_new)
    nfev += 1
    d2 = 0.0
    for j in range(n):
        sc = atol + abs(y[j]) * rtol
        d2 += ((f_new[j] - f[j]) / sc) ** 2
    d2 = math.sqrt(d2 / n) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / 8.0)
    h_abs = min(100.0 * h0, h1, t_end)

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
        min_step = 10.0 * (np.nextafter(t, np.inf) - t)
        h_abs = max(h_abs, min_step)
        rejected = False
        while True:
            if h_abs < min_step:
                status = STATUS_STEP_TOO_SMALL
                break
            t_new = t + h_abs
            if t_new > t_end:
                t_new = t_end
            h = t_new - t
            # The 12 stages of the 8th-order step; K[12] becomes f(t_new, y_new) (FSAL).
            K[0, :] = f
            for s in range(1, _NS):
                for j in range(n):
                    acc = 0.0
                    for i in range(s):
                        acc += _A[s, i] * K[i, j]
                    y_stage[j] = y[j] + h * acc
                _rhs(t + _C[s] * h, y_stage, par, K[s])
            for j in range(n):
                acc = 0.0
                for i in range(_NS):
                    acc += _B[i] * K[i, j]
                y_new[j] = y[j] + h * acc
            _rhs(t_new, y_new, par, K[_NS])
            nfev += _NS
            err5 = 0.0
            err3 = 0.0
            finite = True
            for j in range(n):
                sc = atol + max(abs(y[j]), abs(y_new[j])) * rtol
                e5 = 0.0
                e3 = 0.0
                for i in range(_NS + 1):
                    e5 += _E5[i] * K[i, j]
                    e3 += _E3[i] * K[i, j]
                err5 += (e5 / sc) ** 2
                err3 += (e3 / sc) ** 2
                if not math.isfinite(y_new[j]) or not math.isfinite(K[_NS, j]):
                    finite = False
            if not finite:
                err_norm = math.inf
            elif err5 == 0.0 and err3 == 0.0:
                err_norm = 0.0
            else:
                err_norm = h * err5 / math.sqrt((err5 + 0.01 * err3) * n)
            if err_norm < 1.0:
                if err_norm == 0.0:
                    factor = _MAX_FACTOR
                else:
                    factor = min(_MAX_FACTOR, _SAFETY * err_norm**_ERR_EXP)
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                break
            if math.isfinite(err_norm):
                h_abs *= max(_MIN_FACTOR, _SAFETY * err_norm**_ERR_EXP)
            else:
                h_abs *= _MIN_FACTOR
            rejected = True
        if status != STATUS_OK:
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
            for s in range(_NS + 1, _NSE):
                for j in range(n):
                    acc = 0.0
                    for i in range(s):
                        acc += _A[s, i] * K[i, j]
                    y_stage[j] = y[j] + h * acc
                _rhs(t + _C[s] * h, y_stage, par, K[s])
            nfev += _NSE - _NS - 1
            for j in range(n):
                dy = y_new[j] - y[j]
                F[0, j] = dy
                F[1, j] = h * f[j] - dy
                F[2, j] = 2.0 * dy - h * (f_new[j] + f[j])
                for r in range(4):
                    acc = 0.0
                    for i in range(_NSE):
                        acc += _D[r, i] * K[i, j]
                    F[3 + r, j] = h * acc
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
                _dense_eval(xr, y, F, y_dense)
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
            _dense_eval(xr, y, F, y_dense)
            th = _theta_of(y_dense)
            if th > theta_max:
                theta_max = th
                t_max = t + xr * h
        while i_s < m and t_samples[i_s] <= t_new:
            if t_samples[i_s] >= t_new:
                y_dense[:] = y_new
            else:
                _dense_eval((t_samples[i_s] - t) / h, y, F, y_dense)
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
def _old_integrate_cells(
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
    """The ensemble loop before the shared stepper: every row in parallel."""
    n_cells = par.shape[0]
    empty = np.empty((0, y0.shape[1]))
    for k in nb.prange(n_cells):
        st = states_out[k] if keep_states else empty
        status, nfev, th_max, t_max = _old_integrate_cell(
            par[k], y0[k], t_end, t_samples, rtol, atol, theta_out[k], st, final_out[k], stop
        )
        max_out[k] = th_max
        t_max_out[k] = t_max
        status_out[k] = status
        nfev_out[k] = nfev


def _old_design_points(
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


def _old_integrate_ensemble(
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
    da, dc = _old_design_points(base, delta_a, delta_c)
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
    _old_integrate_cells(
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


# ---- end of the baseline ---------------------------------------------------------------------


Run = Callable[
    [CoaxialParameters, NDArray[np.float64], NDArray[np.float64], int],
    dict[str, NDArray[np.float64]],
]


def _runner(integrate: Callable[..., EnsembleResult]) -> Run:
    def run(
        base: CoaxialParameters, da: NDArray[np.float64], dc: NDArray[np.float64], n_samples: int
    ) -> dict[str, NDArray[np.float64]]:
        ens = integrate(base, da, dc, n_samples=n_samples)
        assert ens.success, ens.message
        return {
            "theta": ens.theta,
            "mean_theta2": ens.mean_theta2,
            "final_state": ens.final_state,
            "max_theta": ens.max_theta,
            "nfev": ens.nfev.astype(np.float64),
        }

    return run


def _commit_integrate_ensemble(commit: str) -> Callable[..., EnsembleResult]:
    """``integrate_ensemble`` of ``commit``'s coaxial_ensemble with that commit's rk_dop853."""
    repo = Path(__file__).resolve().parents[1]
    tmp = Path(tempfile.mkdtemp(prefix="spinlab-ensemble-baseline-"))
    atexit.register(shutil.rmtree, tmp, ignore_errors=True)
    for name in ("rk_dop853", "coaxial_ensemble"):
        source = subprocess.run(
            ["git", "-C", str(repo), "show", f"{commit}:backend/src/spinlab/physics/{name}.py"],
            check=True,
            capture_output=True,
            text=True,
        ).stdout
        renamed = source.replace("spinlab.physics.rk_dop853", "baseline_rk_dop853")
        (tmp / f"baseline_{name}.py").write_text(renamed, encoding="utf-8")
    sys.path.insert(0, str(tmp))
    module = importlib.import_module("baseline_coaxial_ensemble")
    module.warm_up()
    integrate: Callable[..., EnsembleResult] = module.integrate_ensemble
    return integrate


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=32, help="grid points per axis (default 32)")
    ap.add_argument("--repeats", type=int, default=7, help="interleaved repeats (best is kept)")
    ap.add_argument(
        "--baseline-commit",
        metavar="REV",
        help="time against the ensemble of this commit instead of the old loop kept here",
    )
    args = ap.parse_args()

    base = paper_example()
    grid_a = np.linspace(*PAPER_DELTA_A_RANGE, args.n)
    grid_c = np.linspace(*PAPER_DELTA_C_RANGE, args.n)
    mesh_a, mesh_c = np.meshgrid(grid_a, grid_c, indexing="ij")
    da, dc = mesh_a.ravel(), mesh_c.ravel()
    print(
        f"coaxial ensemble, {da.size} cells over T = {base.burn_time_s:g} s; "
        f"numba threads: {nb.get_num_threads()}"
    )
    t0 = time.perf_counter()
    warm_up()
    if args.baseline_commit:
        old_name = f"ensemble of {args.baseline_commit}"
        run_old = _runner(_commit_integrate_ensemble(args.baseline_commit))
    else:
        old_name = "old loop"
        run_old = _runner(_old_integrate_ensemble)
    run_new = _runner(integrate_ensemble)
    run_old(base, da[:2], dc[:2], 3)
    print(f"kernels compile / cache load: {time.perf_counter() - t0:.2f} s")

    worst_ratio = 0.0
    for n_samples, what in ((0, "metrics only (design map)"), (251, "251 samples of theta")):
        best = {"old": math.inf, "new": math.inf}
        results = {}
        for i in range(args.repeats):
            # Alternate which runs first, so that neither always meets the warmer machine.
            order = (("old", run_old), ("new", run_new))
            for name, run in order if i % 2 == 0 else order[::-1]:
                t0 = time.perf_counter()
                results[name] = run(base, da, dc, n_samples)
                best[name] = min(best[name], time.perf_counter() - t0)
        ratio = best["new"] / best["old"]
        worst_ratio = max(worst_ratio, ratio)
        diff = max(
            float(np.max(np.abs(results["new"][k] - results["old"][k]), initial=0.0))
            for k in ("theta", "mean_theta2", "final_state", "max_theta")
        )
        nfev = int(np.max(np.abs(results["new"]["nfev"] - results["old"]["nfev"])))
        print(
            f"{what}: {old_name} {best['old']:.3f} s, shared stepper {best['new']:.3f} s "
            f"(best of {args.repeats}); ratio new/old = {ratio:.3f} (target <= 1.05); "
            f"max |difference| {diff:.1e}, max |nfev difference| {nfev}"
        )
    return 0 if worst_ratio <= 1.05 else 1


if __name__ == "__main__":
    sys.exit(main())
