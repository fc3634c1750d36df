"""Compiled adaptive Dormand–Prince 8(5,3) integrator with dense output (DOP853, Hairer).

Why this exists: ``scipy.integrate.solve_ivp`` spends most of its time in per-step Python
overhead, so compiling only the right-hand side does not make long attitude simulations fast.
Here the whole step loop runs in numba. The method, its tableau (taken from SciPy, so both
integrate with the very same coefficients), the error norm, the step-size controller and the
initial-step heuristic follow ``scipy.integrate.DOP853`` line by line, so for the same right-hand
side and tolerances the two produce the same solution to round-off.

One stepper, the right-hand side passed in
------------------------------------------
:func:`dop853_step` takes one accepted step (trial steps, error norm, step-size controller,
rejections) and :func:`dop853_dense_stages` the three extra stages of the continuous extension;
:func:`dop853_integrate` is the whole integration on a :class:`Dop853Work` with output at
``t_eval``. Each takes the right-hand side ``rhs(t, y, p, out)`` -- a numba-compiled function
-- as its first argument and is inlined (``inline="always"``) into the compiled caller, so
numba specialises it for that right-hand side, calls it directly, and caches the caller with
it. A problem module writes one small compiled driver around its own right-hand side::

    @numba.njit(cache=True, nogil=True)
    def _drive(work, p, stop):
        return dop853_integrate(my_rhs, work, p, stop)

    work = dop853_workspace(y0, t0, t1, t_eval, rtol=1e-10, atol=1e-12)
    _drive(work, p, interruption.current_flag())
    result = dop853_result(work)          # Dop853Result: t, y (n, m), success, counts

The satellite simulation runs that way; the coaxial ensemble
(:mod:`spinlab.physics.coaxial_ensemble`), which locates events on the dense output after
every step, writes its own loop around :func:`dop853_step`.

Only forward integration (t_bound > t0) is supported. Output is produced only at ``t_eval``,
by the method's 7th-order continuous extension, exactly as ``solve_ivp(..., t_eval=...)``.

numba's on-disk cache is keyed by the source of the cached function's own module: a caller
compiled with this module's inlined code is not recompiled when only this module changes, so
after an edit here delete the callers' cache files (``*.nbi``, ``*.nbc`` in ``__pycache__``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import DOP853

__all__ = [
    "ACCEPTED",
    "NOT_FINITE",
    "N_DENSE",
    "N_STAGES",
    "N_STAGES_EXTENDED",
    "STEP_TOO_SMALL",
    "TOO_MANY_STEPS",
    "Dop853Result",
    "Dop853Work",
    "Rhs",
    "dop853_dense_coefficients",
    "dop853_dense_stages",
    "dop853_error_norm",
    "dop853_initial_step",
    "dop853_initial_trial",
    "dop853_integrate",
    "dop853_interpolate",
    "dop853_result",
    "dop853_solution",
    "dop853_stage_point",
    "dop853_step",
    "dop853_step_factor",
    "dop853_workspace",
]

# Indices into Dop853Work.fw (float scalars).
T = 0
T_BOUND = 1
H_ABS = 2
T_OLD = 3
RTOL = 4
MAX_STEP = 5
FIRST_STEP = 6
_N_FW = 7

# Indices into Dop853Work.iw (integer scalars).
NFEV = 0
NSTEPS = 1
NREJECT = 2
STATUS = 3
EVAL_I = 4
MAX_STEPS = 5
_N_IW = 6

# STATUS values of an integration; dop853_step returns ACCEPTED or one of the failures.
RUNNING = 0
ACCEPTED = 0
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


class Tableau(NamedTuple):
    """The Dormand–Prince 8(5,3) tableau with its dense-output extension, as SciPy uses it.

    ``a`` (16, 16) holds the 12 stages of the step, the row of ``b`` (stage 12 is f at the
    step's end) and the 3 extra stages of the continuous extension; ``c`` (16,) their nodes;
    ``e3``/``e5`` (13,) the two error estimators; ``d`` (4, 16) the interpolant's upper
    coefficients. Built from the public attributes of ``scipy.integrate.DOP853`` so the
    numbers are SciPy's own, exactly.
    """

    a: NDArray[np.float64]
    b: NDArray[np.float64]
    c: NDArray[np.float64]
    e3: NDArray[np.float64]
    e5: NDArray[np.float64]
    d: NDArray[np.float64]


def scipy_tableau() -> Tableau:
    """The tableau of ``scipy.integrate.DOP853``, with the dense-output stages appended."""
    n = DOP853.n_stages
    extra = DOP853.A_EXTRA.shape[0]
    a = np.zeros((n + 1 + extra, n + 1 + extra))
    a[:n, :n] = DOP853.A
    a[n, :n] = DOP853.B
    a[n + 1 :, :] = DOP853.A_EXTRA
    c = np.concatenate([DOP853.C, [1.0], DOP853.C_EXTRA])

    def contiguous(x: ArrayLike) -> NDArray[np.float64]:
        return np.ascontiguousarray(x, dtype=np.float64)

    return Tableau(
        contiguous(a),
        contiguous(DOP853.B),
        contiguous(c),
        contiguous(DOP853.E3),
        contiguous(DOP853.E5),
        contiguous(DOP853.D),
    )


_TABLEAU = scipy_tableau()
N_STAGES = DOP853.n_stages  #: 12 stages of the 8th-order step (stage 12 is f at its end)
N_STAGES_EXTENDED = _TABLEAU.a.shape[0]  #: 16 with the 3 stages of the dense output
N_DENSE = _TABLEAU.d.shape[0] + 3  #: 7 coefficients of the continuous extension
_N_STAGES = N_STAGES
_N_EXT = N_STAGES_EXTENDED
_N_DENSE = N_DENSE
#: The tableau, SciPy's: shapes (16, 16), (12,), (16,), (13,), (13,), (4, 16).
_A, _B, _C, _E3, _E5, _D = _TABLEAU
_SAFETY = 0.9
_MIN_FACTOR = 0.2
_MAX_FACTOR = 10.0
_ERR_EXPONENT = -1.0 / 8.0  # error estimator of order 7


class Dop853Work(NamedTuple):
    """Workspace of the integrator; all arrays, so numba can type and cache it.

    Attributes
    ----------
    fw, iw : ndarray
        Float and integer scalars of the integration (indices are module constants).
    atol : ndarray, shape (n,)
        Absolute tolerances.
    y, y_new, y_old, f, y_stage, f_stage : ndarray, shape (n,)
        Current state, trial state, previous state, f(t, y), and scratch for a stage point
        and (for the initial step) its f.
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
    y_stage: NDArray[np.float64]
    f_stage: NDArray[np.float64]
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
    return Dop853Work(
        fw=fw,
        iw=iw,
        atol=atol_v,
        y=y,
        y_new=np.zeros(n),
        y_old=np.zeros(n),
        f=np.zeros(n),
        y_stage=np.zeros(n),
        f_stage=np.zeros(n),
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


#: A right-hand side rhs(t, y, p, out): writes f(t, y) into ``out`` (n,) with parameters ``p``.
Rhs = Callable[[float, NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]], None]


@numba.njit(nogil=True, inline="always")
def _finite(x: NDArray[np.float64]) -> bool:  # pragma: no cover - compiled
    for v in x:  # noqa: SIM110 - an explicit loop compiles to a tight machine loop
        if not math.isfinite(v):
            return False
    return True


@numba.njit(nogil=True, inline="always")
def dop853_step(
    rhs: Rhs,
    p: NDArray[np.float64],
    t: float,
    y: NDArray[np.float64],
    f: NDArray[np.float64],
    h_abs: float,
    t_bound: float,
    max_step: float,
    rtol: float,
    atol: NDArray[np.float64],
    k: NDArray[np.float64],
    y_new: NDArray[np.float64],
    y_stage: NDArray[np.float64],
    max_trials: int,
    fail_on_nonfinite: bool,
) -> tuple[int, float, float, float, int]:  # pragma: no cover - compiled
    """One accepted step of DOP853 from (t, y), f = f(t, y), with SciPy's step-size control.

    Trial steps of size ``h_abs`` (clipped to [10 ulp(t), ``max_step``] and to ``t_bound``)
    are taken until one passes the error test; each rejection shrinks the step by
    :func:`dop853_step_factor`. A trial step that goes non-finite ends the step with
    NOT_FINITE if ``fail_on_nonfinite``, else it is rejected (factor 1/5), as SciPy's NaN
    error norm is.

    Parameters
    ----------
    rhs : compiled function
        rhs(t, y, p, out), see :data:`Rhs`; specialised and inlined by numba.
    k : ndarray, shape (16, n)
        Stages; on acceptance k[0:13] hold those of the step, k[12] = f(t_new, y_new).
    y_new : ndarray, shape (n,)
        On acceptance, the state at t_new.
    y_stage : ndarray, shape (n,)
        Scratch.
    max_trials : int
        Trial steps allowed (accepted and rejected); more gives TOO_MANY_STEPS.

    Returns
    -------
    status : int
        ACCEPTED, STEP_TOO_SMALL, TOO_MANY_STEPS or NOT_FINITE.
    t_new, h : float
        End and size of the accepted step.
    h_abs : float
        The size proposed for the next step.
    n_trials : int
        Trial steps taken (each 12 evaluations of ``rhs``), the accepted one included.
    """
    min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
    if h_abs > max_step:
        h_abs = max_step
    elif h_abs < min_step:
        h_abs = min_step
    rejected = False
    n_trials = 0
    t_new = t
    h = 0.0
    status = ACCEPTED
    while True:
        if n_trials >= max_trials:
            status = TOO_MANY_STEPS
            break
        if h_abs < min_step:
            status = STEP_TOO_SMALL
            break
        t_new = t + h_abs
        if t_new > t_bound:
            t_new = t_bound
        h = t_new - t
        h_abs = abs(h)
        # The 12 stages of the 8th-order step; k[12] becomes f(t_new, y_new) (FSAL).
        k[0, :] = f
        for s in range(1, _N_STAGES):
            rhs(dop853_stage_point(k, s, t, y, h, y_stage), y_stage, p, k[s])
        dop853_solution(k, y, h, y_new)
        rhs(t_new, y_new, p, k[_N_STAGES])
        n_trials += 1
        # Any non-finite stage reaches y_new (through b, or through later stages and b).
        finite = True
        for i in range(y.size):
            if not math.isfinite(y_new[i]) or not math.isfinite(k[_N_STAGES, i]):
                finite = False
        if finite:
            err = dop853_error_norm(k, y, y_new, h, rtol, atol)
        elif fail_on_nonfinite:
            status = NOT_FINITE
            break
        else:
            err = math.inf
        h_abs *= dop853_step_factor(err, rejected)
        if err < 1.0:
            break
        rejected = True
    return status, t_new, h, h_abs, n_trials


@numba.njit(nogil=True, inline="always")
def dop853_dense_stages(
    rhs: Rhs,
    p: NDArray[np.float64],
    t: float,
    y: NDArray[np.float64],
    h: float,
    k: NDArray[np.float64],
    y_stage: NDArray[np.float64],
) -> None:  # pragma: no cover - compiled
    """The three extra stages k[13:16] of the continuous extension of the step (t, y, h).

    ``k`` holds the step's 13 stages from :func:`dop853_step`; three evaluations of ``rhs``.
    """
    for s in range(_N_STAGES + 1, _N_EXT):
        rhs(dop853_stage_point(k, s, t, y, h, y_stage), y_stage, p, k[s])


@numba.njit(cache=True, nogil=True)
def _emit_dense(w: Dop853Work, h: float) -> None:  # pragma: no cover - compiled
    """Build the continuous extension of the last step and fill the outputs it covers."""
    dop853_dense_coefficients(w.k, w.y_old, w.y, w.f, h, w.dense)
    m = w.t_eval.size
    j = w.iw[EVAL_I]
    while j < m and w.t_eval[j] <= w.fw[T]:
        dop853_interpolate(w.dense, w.y_old, (w.t_eval[j] - w.fw[T_OLD]) / h, w.y_eval[j])
        j += 1
    w.iw[EVAL_I] = j


@numba.njit(nogil=True, inline="always")
def dop853_integrate(
    rhs: Rhs, w: Dop853Work, p: NDArray[np.float64], stop: NDArray[np.int64]
) -> bool:  # pragma: no cover - compiled
    """Integrate ``rhs`` over the workspace's interval, filling its outputs at ``t_eval``.

    Returns False if ``stop[0]`` was set before the integration ended (checked before every
    step; see :mod:`spinlab.physics.interruption`), else True; ``w.iw[STATUS]`` then says how
    it ended (SUCCEEDED or a failure code), and a non-finite value of ``rhs`` is a failure.
    """
    fw = w.fw
    iw = w.iw
    t_bound = fw[T_BOUND]
    rtol = fw[RTOL]
    max_step = fw[MAX_STEP]
    n_ext = _N_EXT - _N_STAGES - 1
    t = fw[T]
    if stop[0] != 0:
        return False
    rhs(t, w.y, p, w.f)
    iw[NFEV] = 1
    if not _finite(w.f):
        iw[STATUS] = NOT_FINITE
        return True
    interval = t_bound - t
    if fw[FIRST_STEP] > 0.0:
        h_abs = min(fw[FIRST_STEP], interval)
    else:
        h0, d1 = dop853_initial_trial(w.y, w.f, interval, rtol, w.atol, w.y_stage)
        rhs(t + h0, w.y_stage, p, w.f_stage)
        iw[NFEV] += 1
        if not _finite(w.f_stage):
            iw[STATUS] = NOT_FINITE
            return True
        h_abs = dop853_initial_step(w.y, w.f, w.f_stage, h0, d1, interval, max_step, rtol, w.atol)
    while t < t_bound:
        if stop[0] != 0:
            return False
        status, t_new, h, h_abs, n_trials = dop853_step(
            rhs,
            p,
            t,
            w.y,
            w.f,
            h_abs,
            t_bound,
            max_step,
            rtol,
            w.atol,
            w.k,
            w.y_new,
            w.y_stage,
            iw[MAX_STEPS] - iw[NSTEPS] - iw[NREJECT],
            True,
        )
        iw[NFEV] += _N_STAGES * n_trials
        if status != ACCEPTED:
            iw[NREJECT] += n_trials
            iw[STATUS] = status
            return True
        iw[NSTEPS] += 1
        iw[NREJECT] += n_trials - 1
        w.y_old[:] = w.y
        fw[T_OLD] = t
        t = t_new
        fw[T] = t
        fw[H_ABS] = h_abs
        w.y[:] = w.y_new
        w.f[:] = w.k[_N_STAGES]
        j = iw[EVAL_I]
        if j < w.t_eval.size and w.t_eval[j] <= t:
            dop853_dense_stages(rhs, p, fw[T_OLD], w.y_old, h, w.k, w.y_stage)
            iw[NFEV] += n_ext
            for s in range(_N_STAGES + 1, _N_EXT):
                if not _finite(w.k[s]):
                    iw[STATUS] = NOT_FINITE
                    return True
            _emit_dense(w, h)
    iw[STATUS] = SUCCEEDED
    return True
