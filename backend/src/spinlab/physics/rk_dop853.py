"""Compiled adaptive Dormand–Prince 8(5,3) integrator with dense output (DOP853, Hairer).

Why this exists: ``scipy.integrate.solve_ivp`` spends most of its time in per-step Python
overhead, so compiling only the right-hand side does not make long attitude simulations fast.
Here the whole step loop runs in numba. The method, its tableau (taken from SciPy, so both
integrate with the very same coefficients), the error norm, the step-size controller and the
initial-step heuristic follow ``scipy.integrate.DOP853`` line by line, so for the same right-hand
side and tolerances the two produce the same solution to round-off.

Reverse communication
---------------------
numba cannot cache a compiled function that receives another compiled function as an argument,
so the integrator never calls the right-hand side itself. Instead :func:`dop853_advance` runs
until it needs f(t, y), leaves t in ``work.fw[TQ]`` and y in ``work.yq``, and returns True; the
caller evaluates f into ``work.fq`` and calls it again. A problem module therefore writes one
small compiled driver around its own right-hand side::

    @numba.njit(cache=True, nogil=True)
    def _drive(work, p):
        while dop853_advance(work):
            my_rhs(work.fw[TQ], work.yq, p, work.fq)

    work = dop853_workspace(y0, t0, t1, t_eval, rtol=1e-10, atol=1e-12)
    _drive(work, p)
    result = dop853_result(work)          # Dop853Result: t, y (n, m), success, counts

Only forward integration (t_bound > t0) is supported. Output is produced only at ``t_eval``,
by the method's 7th-order continuous extension, exactly as ``solve_ivp(..., t_eval=...)``.

The method itself
-----------------
The pieces of a step — stage points, the 8th-order solution, the error norm, the step-size
factor, the initial step and the continuous extension — are the ``dop853_*`` kernels below,
written once. The state machine of :func:`dop853_advance` is one driver; the coaxial ensemble
(:mod:`spinlab.physics.coaxial_ensemble`) is the other: with a right-hand side a tenth of a
microsecond long and events to locate after every step, it calls its right-hand side between
the same kernels directly, because driving this state machine costs it 1.5–2.7× the time
(``bench/bench_ensemble_stepper.py``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate._ivp import dop853_coefficients as _coef

__all__ = [
    "N_DENSE",
    "N_STAGES",
    "N_STAGES_EXTENDED",
    "TQ",
    "Dop853Result",
    "Dop853Work",
    "dop853_advance",
    "dop853_dense_coefficients",
    "dop853_error_norm",
    "dop853_initial_step",
    "dop853_initial_trial",
    "dop853_interpolate",
    "dop853_result",
    "dop853_solution",
    "dop853_stage_point",
    "dop853_step_factor",
    "dop853_workspace",
]

# Indices into Dop853Work.fw (float scalars).
T = 0
T_BOUND = 1
H_ABS = 2
H = 3
T_NEW = 4
T_OLD = 5
RTOL = 6
MAX_STEP = 7
TQ = 8  #: time at which the caller must evaluate the right-hand side
H0 = 9
FIRST_STEP = 10
_N_FW = 11

# Indices into Dop853Work.iw (integer scalars).
PHASE = 0
STAGE = 1
NFEV = 2
NSTEPS = 3
NREJECT = 4
STATUS = 5
REJECTED = 6
EVAL_I = 7
MAX_STEPS = 8
_N_IW = 9

# Phases of the state machine.
_P_START = 0
_P_F0 = 1
_P_H1 = 2
_P_STAGE = 3
_P_FNEW = 4
_P_DENSE = 5
_P_DONE = 6

# STATUS values.
RUNNING = 0
SUCCEEDED = 1
STEP_TOO_SMALL = -1
TOO_MANY_STEPS = -2
NOT_FINITE = -3

_MESSAGES = {
    RUNNING: "integration not finished",
    SUCCEEDED: "The solver successfully reached the end of the integration interval.",
    STEP_TOO_SMALL: "Required step size is less than spacing between numbers.",
    TOO_MANY_STEPS: "Maximum number of steps exceeded.",
    NOT_FINITE: "The right-hand side returned a non-finite value.",
}

N_STAGES = _coef.N_STAGES  #: 12 stages of the 8th-order step (stage 12 is f at its end)
N_STAGES_EXTENDED = _coef.N_STAGES_EXTENDED  #: 16 with the 3 stages of the dense output
N_DENSE = _coef.INTERPOLATOR_POWER  #: 7 coefficients of the continuous extension
_N_STAGES = N_STAGES
_N_EXT = N_STAGES_EXTENDED
_N_DENSE = N_DENSE
#: The tableau, SciPy's: shapes (16, 16), (12,), (16,), (13,), (13,), (4, 16).
_A = np.ascontiguousarray(_coef.A, dtype=np.float64)
_B = np.ascontiguousarray(_coef.B, dtype=np.float64)
_C = np.ascontiguousarray(_coef.C, dtype=np.float64)
_E3 = np.ascontiguousarray(_coef.E3, dtype=np.float64)
_E5 = np.ascontiguousarray(_coef.E5, dtype=np.float64)
_D = np.ascontiguousarray(_coef.D, dtype=np.float64)
_SAFETY = 0.9
_MIN_FACTOR = 0.2
_MAX_FACTOR = 10.0
_ERR_EXPONENT = -1.0 / 8.0  # error estimator of order 7


class Dop853Work(NamedTuple):
    """Workspace of the integrator; all arrays, so numba can type and cache it.

    Attributes
    ----------
    fw, iw : ndarray
        Float and integer scalars of the state machine (indices are module constants).
    atol : ndarray, shape (n,)
        Absolute tolerances.
    y, y_new, y_old, f, yq, fq : ndarray, shape (n,)
        Current state, trial state, previous state, f(t, y), the requested evaluation point
        and the caller's answer f(TQ, yq).
    k : ndarray, shape (16, n)
        Stages.
    dense : ndarray, shape (7, n)
        Coefficients of the continuous extension of the last step.
    t_eval : ndarray, shape (m,)
        Output times, non-decreasing, within [t0, t_bound].
    y_eval : ndarray, shape (m, n)
        The solution at ``t_eval`` (filled as the integration passes them).
    """

    fw: NDArray[np.float64]
    iw: NDArray[np.int64]
    atol: NDArray[np.float64]
    y: NDArray[np.float64]
    y_new: NDArray[np.float64]
    y_old: NDArray[np.float64]
    f: NDArray[np.float64]
    yq: NDArray[np.float64]
    fq: NDArray[np.float64]
    k: NDArray[np.float64]
    dense: NDArray[np.float64]
    t_eval: NDArray[np.float64]
    y_eval: NDArray[np.float64]


@dataclass(frozen=True)
class Dop853Result:
    """Outcome of one integration.

    Attributes
    ----------
    t : ndarray, shape (m,)
        The output times.
    y : ndarray, shape (n, m)
        The solution at ``t`` (same layout as ``solve_ivp``'s ``sol.y``); rows past a failure
        are NaN.
    success : bool
        Whether t_bound was reached.
    message : str
        Termination reason.
    nfev, nsteps, nrejected : int
        Right-hand-side evaluations, accepted steps and rejected steps.
    """

    t: NDArray[np.float64]
    y: NDArray[np.float64]
    success: bool
    message: str
    nfev: int
    nsteps: int
    nrejected: int


def dop853_workspace(
    y0: ArrayLike,
    t0: float,
    t_bound: float,
    t_eval: ArrayLike,
    *,
    rtol: float,
    atol: float | ArrayLike,
    max_step: float = math.inf,
    first_step: float | None = None,
    max_steps: int = 10_000_000,
) -> Dop853Work:
    """Allocate and initialise the workspace for one forward integration.

    Parameters
    ----------
    y0 : array_like, shape (n,)
        Initial state at ``t0``.
    t0, t_bound : float
        Interval, ``t_bound > t0``.
    t_eval : array_like, shape (m,)
        Output times, non-decreasing, within [t0, t_bound].
    rtol : float
        Relative tolerance (> 0; SciPy clips values below 100·eps, and so does this).
    atol : float or array_like of shape (n,)
        Absolute tolerance(s), >= 0.
    max_step : float, optional
        Largest step, > 0.
    first_step : float or None, optional
        First step; ``None`` selects it with SciPy's heuristic.
    max_steps : int, optional
        Cap on accepted + rejected steps.

    Raises
    ------
    ValueError
        For non-finite or inconsistent inputs.
    """
    y = np.array(y0, dtype=np.float64).ravel()
    n = y.size
    te = np.array(t_eval, dtype=np.float64).ravel()
    if n == 0 or not np.all(np.isfinite(y)):
        raise ValueError("y0 must be a non-empty finite vector")
    if not (math.isfinite(t0) and math.isfinite(t_bound) and t_bound > t0):
        raise ValueError("need finite t0 < t_bound (forward integration only)")
    if te.size and (np.any(np.diff(te) < 0) or te[0] < t0 or te[-1] > t_bound):
        raise ValueError("t_eval must be non-decreasing and within [t0, t_bound]")
    if not (math.isfinite(rtol) and rtol > 0):
        raise ValueError("rtol must be positive")
    atol_v = np.broadcast_to(np.asarray(atol, dtype=np.float64), (n,)).copy()
    if np.any(atol_v < 0) or not np.all(np.isfinite(atol_v)):
        raise ValueError("atol must be finite and non-negative")
    if not max_step > 0:
        raise ValueError("max_step must be positive")
    fw = np.zeros(_N_FW)
    iw = np.zeros(_N_IW, dtype=np.int64)
    fw[T] = t0
    fw[T_BOUND] = t_bound
    fw[RTOL] = max(float(rtol), 100.0 * float(np.finfo(np.float64).eps))
    fw[MAX_STEP] = max_step
    fw[FIRST_STEP] = 0.0 if first_step is None else float(first_step)
    iw[MAX_STEPS] = max_steps
    iw[PHASE] = _P_START
    return Dop853Work(
        fw=fw,
        iw=iw,
        atol=atol_v,
        y=y,
        y_new=np.zeros(n),
        y_old=np.zeros(n),
        f=np.zeros(n),
        yq=np.zeros(n),
        fq=np.zeros(n),
        k=np.zeros((_N_EXT, n)),
        dense=np.zeros((_N_DENSE, n)),
        t_eval=te,
        y_eval=np.full((te.size, n), np.nan),
    )


def dop853_result(work: Dop853Work) -> Dop853Result:
    """Package a finished workspace as a :class:`Dop853Result`."""
    status = int(work.iw[STATUS])
    return Dop853Result(
        t=work.t_eval.copy(),
        y=work.y_eval.T.copy(),
        success=status == SUCCEEDED,
        message=_MESSAGES.get(status, "unknown status"),
        nfev=int(work.iw[NFEV]),
        nsteps=int(work.iw[NSTEPS]),
        nrejected=int(work.iw[NREJECT]),
    )


@numba.njit(cache=True, nogil=True, inline="always")
def dop853_stage_point(
    k: NDArray[np.float64],
    s: int,
    t: float,
    y: NDArray[np.float64],
    h: float,
    out: NDArray[np.float64],
) -> float:  # pragma: no cover - compiled
    """Point of stage ``s`` of a step (t, y, h): ``out`` = y + h Σ_{j<s} a[s, j] k[j].

    ``k`` (16, n) holds the stages before ``s``; returns the stage's time t + c[s] h.
    """
    n = y.size
    for i in range(n):
        acc = 0.0
        for j in range(s):
            acc += k[j, i] * _A[s, j]
        out[i] = y[i] + acc * h
    t_stage: float = t + _C[s] * h
    return t_stage


@numba.njit(cache=True, nogil=True, inline="always")
def dop853_solution(
    k: NDArray[np.float64], y: NDArray[np.float64], h: float, out: NDArray[np.float64]
) -> None:  # pragma: no cover - compiled
    """The 8th-order solution at the end of the step: ``out`` = y + h Σ_{j<12} b[j] k[j]."""
    n = y.size
    for i in range(n):
        acc = 0.0
        for j in range(_N_STAGES):
            acc += k[j, i] * _B[j]
        out[i] = y[i] + h * acc


@numba.njit(cache=True, nogil=True, inline="always")
def dop853_error_norm(
    k: NDArray[np.float64],
    y: NDArray[np.float64],
    y_new: NDArray[np.float64],
    h: float,
    rtol: float,
    atol: NDArray[np.float64],
) -> float:  # pragma: no cover - compiled
    """SciPy's DOP853 error norm of a trial step (the 5th- and 3rd-order estimates combined).

    ``k`` holds the 13 stages, the last f(t + h, y_new); the step is accepted below 1.
    """
    n = y.size
    e5 = 0.0
    e3 = 0.0
    for i in range(n):
        scale = atol[i] + max(abs(y[i]), abs(y_new[i])) * rtol
        s5 = 0.0
        s3 = 0.0
        for j in range(_N_STAGES + 1):
            s5 += k[j, i] * _E5[j]
            s3 += k[j, i] * _E3[j]
        e5 += (s5 / scale) ** 2
        e3 += (s3 / scale) ** 2
    if e5 == 0.0 and e3 == 0.0:
        return 0.0
    return abs(h) * e5 / math.sqrt((e5 + 0.01 * e3) * n)


@numba.njit(cache=True, nogil=True, inline="always")
def dop853_step_factor(err: float, rejected: bool) -> float:  # pragma: no cover - compiled
    """Factor of the next step size after a trial step of error norm ``err``.

    Accepted (err < 1): grow by at most 10, not at all right after a rejection; rejected: shrink
    by at least 5 (an infinite ``err``, a step that went non-finite, gives exactly 1/5).
    """
    if err < 1.0:
        factor = _MAX_FACTOR if err == 0.0 else min(_MAX_FACTOR, _SAFETY * err**_ERR_EXPONENT)
        return min(1.0, factor) if rejected else factor
    shrink: float = max(_MIN_FACTOR, _SAFETY * err**_ERR_EXPONENT)
    return shrink


@numba.njit(cache=True, nogil=True)
def dop853_initial_trial(
    y: NDArray[np.float64],
    f: NDArray[np.float64],
    interval: float,
    rtol: float,
    atol: NDArray[np.float64],
    y1: NDArray[np.float64],
) -> tuple[float, float]:  # pragma: no cover - compiled
    """First half of SciPy's select_initial_step (Hairer, Nørsett, Wanner, II.4).

    Returns the trial step h0 and the norm d1 of f(t0, y); ``y1`` = y + h0 f, where the
    caller evaluates f for :func:`dop853_initial_step`.
    """
    n = y.size
    d0 = 0.0
    d1 = 0.0
    for i in range(n):
        scale = atol[i] + abs(y[i]) * rtol
        d0 += (y[i] / scale) ** 2
        d1 += (f[i] / scale) ** 2
    d0 = math.sqrt(d0 / n)
    d1 = math.sqrt(d1 / n)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, interval)
    for i in range(n):
        y1[i] = y[i] + h0 * f[i]
    return h0, d1


@numba.njit(cache=True, nogil=True)
def dop853_initial_step(
    y: NDArray[np.float64],
    f: NDArray[np.float64],
    f1: NDArray[np.float64],
    h0: float,
    d1: float,
    interval: float,
    max_step: float,
    rtol: float,
    atol: NDArray[np.float64],
) -> float:  # pragma: no cover - compiled
    """Second half of select_initial_step: the first step from f1 = f(t0 + h0, y1)."""
    n = y.size
    d2 = 0.0
    for i in range(n):
        scale = atol[i] + abs(y[i]) * rtol
        d2 += ((f1[i] - f[i]) / scale) ** 2
    d2 = math.sqrt(d2 / n) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / 8.0)
    return min(100.0 * h0, h1, interval, max_step)


@numba.njit(cache=True, nogil=True, inline="always")
def dop853_dense_coefficients(
    k: NDArray[np.float64],
    y_old: NDArray[np.float64],
    y: NDArray[np.float64],
    f: NDArray[np.float64],
    h: float,
    dense: NDArray[np.float64],
) -> None:  # pragma: no cover - compiled
    """Coefficients ``dense`` (7, n) of the continuous extension of the step y_old → y.

    ``k`` holds all 16 stages (k[0] = f(t_old, y_old)); ``f`` = f(t_old + h, y).
    """
    n = y.size
    for i in range(n):
        dy = y[i] - y_old[i]
        f_old = k[0, i]
        dense[0, i] = dy
        dense[1, i] = h * f_old - dy
        dense[2, i] = 2.0 * dy - h * (f[i] + f_old)
        for r in range(_N_DENSE - 3):
            acc = 0.0
            for j in range(_N_EXT):
                acc += _D[r, j] * k[j, i]
            dense[3 + r, i] = h * acc


@numba.njit(cache=True, nogil=True, inline="always")
def dop853_interpolate(
    dense: NDArray[np.float64], y_old: NDArray[np.float64], x: float, out: NDArray[np.float64]
) -> None:  # pragma: no cover - compiled
    """The continuous extension at the fraction ``x`` of the step (0: y_old, 1: its end)."""
    n = y_old.size
    for i in range(n):
        acc = 0.0
        for r in range(_N_DENSE):
            acc += dense[_N_DENSE - 1 - r, i]
            if r % 2 == 0:
                acc *= x
            else:
                acc *= 1.0 - x
        out[i] = acc + y_old[i]


@numba.njit(cache=True, nogil=True)
def _request_stage(w: Dop853Work, s: int, t0: float, y0: NDArray[np.float64], h: float) -> None:
    w.fw[TQ] = dop853_stage_point(w.k, s, t0, y0, h, w.yq)


@numba.njit(cache=True, nogil=True)
def _begin_step(w: Dop853Work) -> bool:
    """Start a step from (t, y): returns True with the first stage requested, False at the end."""
    t = w.fw[T]
    t_bound = w.fw[T_BOUND]
    if t >= t_bound:
        w.iw[STATUS] = SUCCEEDED
        w.iw[PHASE] = _P_DONE
        return False
    if w.iw[NSTEPS] + w.iw[NREJECT] >= w.iw[MAX_STEPS]:
        w.iw[STATUS] = TOO_MANY_STEPS
        w.iw[PHASE] = _P_DONE
        return False
    min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
    h_abs = w.fw[H_ABS]
    if h_abs > w.fw[MAX_STEP]:
        h_abs = w.fw[MAX_STEP]
    elif h_abs < min_step:
        h_abs = min_step
    w.fw[H_ABS] = h_abs
    w.iw[REJECTED] = 0
    return _try_step(w)


@numba.njit(cache=True, nogil=True)
def _try_step(w: Dop853Work) -> bool:
    t = w.fw[T]
    h_abs = w.fw[H_ABS]
    min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
    if h_abs < min_step:
        w.iw[STATUS] = STEP_TOO_SMALL
        w.iw[PHASE] = _P_DONE
        return False
    t_new = t + h_abs
    if t_new > w.fw[T_BOUND]:
        t_new = w.fw[T_BOUND]
    h = t_new - t
    w.fw[H] = h
    w.fw[H_ABS] = abs(h)
    w.fw[T_NEW] = t_new
    w.k[0, :] = w.f
    w.iw[STAGE] = 1
    w.iw[PHASE] = _P_STAGE
    _request_stage(w, 1, t, w.y, h)
    return True


@numba.njit(cache=True, nogil=True)
def _emit_dense(w: Dop853Work) -> None:
    """Build the continuous extension of the last step and fill the outputs it covers."""
    h = w.fw[T] - w.fw[T_OLD]
    dop853_dense_coefficients(w.k, w.y_old, w.y, w.f, h, w.dense)
    m = w.t_eval.size
    j = w.iw[EVAL_I]
    while j < m and w.t_eval[j] <= w.fw[T]:
        dop853_interpolate(w.dense, w.y_old, (w.t_eval[j] - w.fw[T_OLD]) / h, w.y_eval[j])
        j += 1
    w.iw[EVAL_I] = j


@numba.njit(cache=True, nogil=True)
def _finite(x: NDArray[np.float64]) -> bool:
    for v in x:  # noqa: SIM110 - an explicit loop compiles to a tight machine loop
        if not math.isfinite(v):
            return False
    return True


@numba.njit(cache=True, nogil=True, inline="always")
def dop853_advance(w: Dop853Work) -> bool:
    """Advance the integration until the next right-hand-side value is needed.

    Returns True after putting the evaluation point in ``w.fw[TQ]``, ``w.yq``; the caller
    must then write f(TQ, yq) into ``w.fq`` and call again. Returns False when the
    integration has ended; ``w.iw[STATUS]`` says how (SUCCEEDED or a failure code).
    """
    while True:
        phase = w.iw[PHASE]
        if phase == _P_START:
            w.yq[:] = w.y
            w.fw[TQ] = w.fw[T]
            w.iw[PHASE] = _P_F0
            return True
        if phase != _P_DONE:
            w.iw[NFEV] += 1
            if not _finite(w.fq):
                w.iw[STATUS] = NOT_FINITE
                w.iw[PHASE] = _P_DONE
                return False
        if phase == _P_F0:
            w.f[:] = w.fq
            t0 = w.fw[T]
            interval = w.fw[T_BOUND] - t0
            if w.fw[FIRST_STEP] > 0.0:
                w.fw[H_ABS] = min(w.fw[FIRST_STEP], interval)
                return _begin_step(w)
            h0, d1 = dop853_initial_trial(w.y, w.f, interval, w.fw[RTOL], w.atol, w.yq)
            w.fw[H0] = h0
            w.fw[H] = d1  # parked until the second evaluation comes back
            w.fw[TQ] = t0 + h0
            w.iw[PHASE] = _P_H1
            return True
        if phase == _P_H1:
            w.fw[H_ABS] = dop853_initial_step(
                w.y,
                w.f,
                w.fq,
                w.fw[H0],
                w.fw[H],
                w.fw[T_BOUND] - w.fw[T],
                w.fw[MAX_STEP],
                w.fw[RTOL],
                w.atol,
            )
            return _begin_step(w)
        if phase == _P_STAGE:
            s = w.iw[STAGE]
            w.k[s, :] = w.fq
            s += 1
            h = w.fw[H]
            if s < _N_STAGES:
                w.iw[STAGE] = s
                _request_stage(w, s, w.fw[T], w.y, h)
                return True
            dop853_solution(w.k, w.y, h, w.y_new)
            w.yq[:] = w.y_new
            w.fw[TQ] = w.fw[T_NEW]
            w.iw[PHASE] = _P_FNEW
            return True
        if phase == _P_FNEW:
            w.k[_N_STAGES, :] = w.fq
            h = w.fw[H]
            err = dop853_error_norm(w.k, w.y, w.y_new, h, w.fw[RTOL], w.atol)
            w.fw[H_ABS] *= dop853_step_factor(err, w.iw[REJECTED] == 1)
            if err < 1.0:
                w.iw[NSTEPS] += 1
                w.y_old[:] = w.y
                w.fw[T_OLD] = w.fw[T]
                w.fw[T] = w.fw[T_NEW]
                w.y[:] = w.y_new
                w.f[:] = w.fq
                j = w.iw[EVAL_I]
                if j < w.t_eval.size and w.t_eval[j] <= w.fw[T]:
                    w.iw[STAGE] = _N_STAGES + 1
                    w.iw[PHASE] = _P_DENSE
                    _request_stage(w, _N_STAGES + 1, w.fw[T_OLD], w.y_old, h)
                    return True
                return _begin_step(w)
            w.iw[REJECTED] = 1
            w.iw[NREJECT] += 1
            if w.iw[NSTEPS] + w.iw[NREJECT] >= w.iw[MAX_STEPS]:
                w.iw[STATUS] = TOO_MANY_STEPS
                w.iw[PHASE] = _P_DONE
                return False
            return _try_step(w)
        if phase == _P_DENSE:
            s = w.iw[STAGE]
            w.k[s, :] = w.fq
            s += 1
            if s < _N_EXT:
                w.iw[STAGE] = s
                _request_stage(w, s, w.fw[T_OLD], w.y_old, w.fw[T] - w.fw[T_OLD])
                return True
            _emit_dense(w)
            return _begin_step(w)
        return False
