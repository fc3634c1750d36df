"""Speed of a 10-day full simulation of (1.1)–(1.2) with the flywheel damper at rtol = 1e-10.

Fast path: ``spinlab.physics.satellite_motion.simulate`` — the whole DOP853 loop compiled with
numba (``spinlab.physics.rk_dop853``), 2001 output samples plus the revolution-mean windows,
including all post-processing (trend, Jacobi integral, orientation error). Baseline measured in
the same run: ``scipy.integrate.solve_ivp(method="DOP853")`` with the same right-hand side run as
plain Python (``satellite_rhs.py_func``), the same tolerances and the 2001 samples. Both are
checked against a reference run of the fast path at rtol = 1e-12.

With ``--others`` the script also times the maintained fast integrators when they are installed
(CyRK's numba ``nbsolve_ivp``, numbalsoda's ``dop853``, heyoka's Taylor integrator) on the same
problem; each is skipped with a note when absent. Compile/JIT time is reported separately from
the run time, which is the best of ``--repeats``.
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.integrate import solve_ivp

from spinlab.physics.dampers import flywheel_damper
from spinlab.physics.satellite_motion import (
    default_atol,
    initial_state_on_precession,
    pack_parameters,
    satellite_rhs,
    simulate,
)

DAY = 86_400.0
DEG = math.pi / 180.0
LAM = 0.056
OMEGA0 = 0.067 * DEG
OMEGA = 0.42 * DEG
DAMPER = flywheel_damper(0.01, 0.008, 2e-5, (0.0, 0.6, 0.8))
N_SAMPLES = 2001


def _best(fn: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    best, out = math.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


def _error(omega1: NDArray[np.float64], ref: NDArray[np.float64]) -> float:
    return float(np.max(np.abs(omega1 - ref)) / OMEGA)


def _problem(days: float, rtol: float) -> tuple[NDArray[np.float64], NDArray[np.float64], Any]:
    y0 = np.concatenate([initial_state_on_precession(LAM, OMEGA0, DAMPER, OMEGA), [0.0, 0.0]])
    atol = default_atol(y0[:8], OMEGA0, DAMPER, rtol)
    return y0, atol, np.linspace(0.0, days * DAY, N_SAMPLES)


def _cyrk(days: float, rtol: float, repeats: int, ref: NDArray[np.float64]) -> None:
    try:
        import numba
        from CyRK import nbsolve_ivp
    except ImportError:
        print("CyRK         : not installed, skipped")
        return
    y0, atol, t_eval = _problem(days, rtol)
    p = pack_parameters(LAM, OMEGA0, DAMPER)

    @numba.njit
    def diffeq(t: float, y: NDArray[np.float64], p: NDArray[np.float64]) -> NDArray[np.float64]:
        out = np.empty(10)
        satellite_rhs(t, y, p, out)
        return out

    def run() -> Any:
        return nbsolve_ivp(
            diffeq,
            (0.0, days * DAY),
            y0,
            args=(p,),
            rtol=rtol,
            atols=atol,
            rk_method=2,
            t_eval=t_eval,
            max_num_steps=10_000_000,
            warnings=False,
        )

    start = time.perf_counter()
    run()
    first = time.perf_counter() - start
    best, res = _best(run, repeats)
    err = _error(res.y[3], ref)
    print(f"CyRK nbsolve : {best:8.3f} s (first call {first:.1f} s)  max|Δω₁|/Ω = {err:.1e}")


def _numbalsoda(days: float, rtol: float, repeats: int, ref: NDArray[np.float64]) -> None:
    try:
        import numba
        from numba import carray, cfunc
        from numbalsoda import dop853, lsoda_sig
    except ImportError:
        print("numbalsoda   : not installed, skipped")
        return
    y0, atol, t_eval = _problem(days, rtol)
    p = pack_parameters(LAM, OMEGA0, DAMPER)

    @cfunc(lsoda_sig)
    def rhs(t: float, u: Any, du: Any, data: Any) -> None:
        y = carray(u, (10,))
        out = carray(du, (10,))
        pp = carray(data, (9,))
        satellite_rhs(t, y, pp, out)

    ptr = rhs.address
    # numbalsoda takes one scalar atol: use the tightest component (the rates)
    atol_scalar = float(np.min(atol))

    @numba.njit
    def run_nb(y0: Any, t_eval: Any, p: Any) -> Any:
        return dop853(ptr, y0, t_eval, data=p, rtol=rtol, atol=atol_scalar, mxstep=10_000_000)

    start = time.perf_counter()
    run_nb(y0, t_eval, p)
    first = time.perf_counter() - start
    best, (usol, ok) = _best(lambda: run_nb(y0, t_eval, p), repeats)
    err = _error(usol[:, 3], ref)
    print(
        f"numbalsoda   : {best:8.3f} s (first call {first:.1f} s)  max|Δω₁|/Ω = {err:.1e}"
        f"  (success={ok}, scalar atol = {atol_scalar:.1e})"
    )


def _heyoka(days: float, rtol: float, repeats: int, ref: NDArray[np.float64]) -> None:
    try:
        import heyoka as hy
    except ImportError:
        print("heyoka       : not installed, skipped")
        return
    y0, _, t_eval = _problem(days, rtol)
    g, d, b, w1, w2, w3, q, qd, ed, iw = hy.make_vars(
        "g", "d", "b", "w1", "w2", "w3", "q", "qd", "ed", "iw"
    )
    eps, k1, k2 = DAMPER.j_over_a, DAMPER.kappa1_per_s, DAMPER.kappa2_per_s2
    n1, n2, n3 = DAMPER.axis
    i1, i2, i3 = 1.0, 1.0 / LAM, 1.0 / LAM
    sg, cg, sd, cd, sb, cb = (
        hy.sin(g),
        hy.cos(g),
        hy.sin(d),
        hy.cos(d),
        hy.sin(b),
        hy.cos(b),
    )
    a31 = -cd * cb
    a32 = -sd * sg + cd * sb * cg
    a33 = -sd * cg - cd * sb * sg
    tt = w2 * cg - w3 * sg
    kk1, kk2, kk3 = (
        i1 * w1 + eps * qd * n1,
        i2 * w2 + eps * qd * n2,
        i3 * w3 + eps * qd * n3,
    )
    g3 = 3.0 * OMEGA0**2
    r1 = g3 * (i3 - i2) * a32 * a33 - (w2 * kk3 - w3 * kk2)
    r2 = g3 * (i1 - i3) * a33 * a31 - (w3 * kk1 - w1 * kk3)
    r3 = g3 * (i2 - i1) * a31 * a32 - (w1 * kk2 - w2 * kk1)
    fq = -k1 * qd - k2 * q
    v1, v2, v3 = (
        (r1 - eps * n1 * fq) / i1,
        (r2 - eps * n2 * fq) / i2,
        (r3 - eps * n3 * fq) / i3,
    )
    nu = n1 * n1 / i1 + n2 * n2 / i2 + n3 * n3 / i3
    coef = eps * (n1 * v1 + n2 * v2 + n3 * v3) / (1.0 - eps * nu)
    dw1, dw2, dw3 = v1 + coef * n1 / i1, v2 + coef * n2 / i2, v3 + coef * n3 / i3
    sys_ = [
        (g, w1 - sb / cb * tt), (d, tt / cb - OMEGA0), (b, w2 * sg + w3 * cg),
        (w1, dw1), (w2, dw2), (w3, dw3), (q, qd), (qd, fq - (n1 * dw1 + n2 * dw2 + n3 * dw3)),
        (ed, eps * k1 * qd * qd), (iw, w1),
    ]  # fmt: skip
    # heyoka's tolerance applies to the state's infinity norm, which γ and ∫ω₁dt (~10³–10⁴)
    # dominate, so at tol = rtol the rates are looser than per-component tolerances make them:
    # time it also at a tolerance tight enough to match the others' accuracy on ω₁.
    for tol in (rtol, rtol * 1e-4):
        start = time.perf_counter()
        ta = hy.taylor_adaptive(sys_, y0, tol=tol)
        first = time.perf_counter() - start

        def run(ta: Any = ta) -> Any:
            ta.time = 0.0
            ta.state[:] = y0
            return ta.propagate_grid(t_eval)

        best, out = _best(run, repeats)
        err = _error(out[-1][:, 3], ref)
        print(
            f"heyoka Taylor: {best:8.3f} s (JIT {first:.1f} s)  max|Δω₁|/Ω = {err:.1e}"
            f"  (tol={tol:g})"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--days", type=float, default=10.0)
    parser.add_argument("--rtol", type=float, default=1e-10)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--others", action="store_true", help="also time CyRK, numbalsoda, heyoka")
    args = parser.parse_args()
    days, rtol = args.days, args.rtol
    duration = days * DAY
    print(
        f"problem: λ = {LAM}, ω₀ = 0.067 deg/s, Ω(0) = 0.42 deg/s, flywheel ε = {DAMPER.j_over_a},"
        f" κ₁ = {DAMPER.kappa1_per_s} 1/s, κ₂ = {DAMPER.kappa2_per_s2} 1/s², n = {DAMPER.axis};"
        f" {days:g} days, rtol = {rtol:g}, {N_SAMPLES} samples"
    )

    start = time.perf_counter()
    simulate(LAM, OMEGA0, DAMPER, 0.01 * DAY, omega_initial_rad_s=OMEGA, rtol=rtol)
    warm = time.perf_counter() - start

    def fast() -> Any:
        return simulate(
            LAM,
            OMEGA0,
            DAMPER,
            duration,
            omega_initial_rad_s=OMEGA,
            rtol=rtol,
            n_samples=N_SAMPLES,
        )

    t_fast, sim = _best(fast, args.repeats)
    ref = simulate(
        LAM,
        OMEGA0,
        DAMPER,
        duration,
        omega_initial_rad_s=OMEGA,
        rtol=1e-12,
        n_samples=N_SAMPLES,
    ).omega1_rad_s

    y0, atol, t_eval = _problem(days, rtol)
    p = pack_parameters(LAM, OMEGA0, DAMPER)
    py_rhs = satellite_rhs.py_func

    def fun(t: float, y: NDArray[np.float64]) -> NDArray[np.float64]:
        out = np.empty(10)
        py_rhs(t, y, p, out)
        return out

    def baseline() -> Any:
        return solve_ivp(
            fun,
            (0.0, duration),
            y0,
            method="DOP853",
            rtol=rtol,
            atol=atol,
            t_eval=t_eval,
        )

    t_base, base = _best(baseline, 1)
    print(
        f"fast path    : {t_fast:8.3f} s"
        f" (first call in this process {warm:.1f} s: cache load/compile)"
    )
    print(
        f"               {sim.nsteps} steps, {sim.nfev} evaluations,"
        f" invariant drift {sim.invariant_drift:.1e}"
    )
    print(
        f"baseline     : {t_base:8.3f} s"
        f" (solve_ivp DOP853, Python right-hand side, {base.nfev} evaluations)"
    )
    print(f"ratio        : {t_base / t_fast:8.1f}x faster")
    print(
        "same result  : max|ω₁(fast) − ω₁(solve_ivp)|/Ω ="
        f" {_error(sim.omega1_rad_s, base.y[3]):.1e};"
        f" against rtol 1e-12: fast {_error(sim.omega1_rad_s, ref):.1e},"
        f" solve_ivp {_error(base.y[3], ref):.1e}"
    )
    if args.others:
        _cyrk(days, rtol, args.repeats, ref)
        _numbalsoda(days, rtol, args.repeats, ref)
        _heyoka(days, rtol, args.repeats, ref)


if __name__ == "__main__":
    main()
