"""Benchmark of the coaxial design map (Fig. 3): compiled ensemble vs a loop of solve_ivp calls.

Prints, for an N × N map (default 64 × 64 = 4,096 full simulations over T = 25 s):

* the time of ``compute_design_map`` (numba DOP853 ensemble, all cores);
* the time per cell of a loop of ``solve_ivp(DOP853, rtol=1e-9)`` calls measured in the same
  run, the loop time over the whole map and the ratio;
* the agreement with a per-cell ``solve_ivp(DOP853, rtol=1e-10)`` reference: max |Δθ| over
  the sampled θ(t) and over the metrics, on a subsample of cells by default
  (``--reference-cells 0`` checks every cell);
* the peak resident memory of the process.

``--compare`` also times heyoka's ensemble batch mode and CyRK on the same problem when those
packages are importable (they are not dependencies of the project: install them in a separate
environment and run this script there with ``PYTHONPATH=backend/src``).
"""

from __future__ import annotations

import argparse
import math
import resource
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "backend" / "src"))

import numba

from spinlab.physics.coaxial_design_map import compute_design_map
from spinlab.physics.coaxial_ensemble import integrate_ensemble, warm_up
from spinlab.physics.coaxial_equations import simulate_coaxial
from spinlab.physics.coaxial_params import CoaxialParameters
from spinlab.physics.coaxial_presets import (
    PAPER_DELTA_A_RANGE,
    PAPER_DELTA_C_RANGE,
    illustrative_candidates,
    paper_example,
)

N_THETA_SAMPLES = 251


def _cells(n: int) -> tuple[np.ndarray, np.ndarray]:
    grid_a = np.linspace(*PAPER_DELTA_A_RANGE, n)
    grid_c = np.linspace(*PAPER_DELTA_C_RANGE, n)
    mesh_a, mesh_c = np.meshgrid(grid_a, grid_c, indexing="ij")
    return mesh_a.ravel(), mesh_c.ravel()


def _subsample(n_cells: int, k: int) -> np.ndarray:
    if k <= 0 or k >= n_cells:
        return np.arange(n_cells)
    return np.unique(np.linspace(0, n_cells - 1, k).round().astype(int))


def _time_map(base: CoaxialParameters, n: int, repeats: int) -> float:
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        dmap = compute_design_map(
            base,
            PAPER_DELTA_A_RANGE,
            PAPER_DELTA_C_RANGE,
            n,
            n,
            "mean_theta2",
            illustrative_candidates(),
        )
        best = min(best, time.perf_counter() - t0)
        assert dmap.success, dmap.message
    return best


def _baseline_per_cell(base: CoaxialParameters, da: np.ndarray, dc: np.ndarray) -> float:
    t0 = time.perf_counter()
    for a, c in zip(da, dc, strict=True):
        sim = simulate_coaxial(
            replace(base, delta_a=a, delta_c=c), n_samples=2, rtol=1e-9, atol=1e-12
        )
        assert sim.success
    return (time.perf_counter() - t0) / da.size


def _accuracy(
    base: CoaxialParameters, da: np.ndarray, dc: np.ndarray, idx: np.ndarray
) -> dict[str, float]:
    ens = integrate_ensemble(base, da, dc, n_samples=N_THETA_SAMPLES)
    worst = {"theta(t)": 0.0, "final_theta": 0.0, "max_theta": 0.0, "mean_theta2": 0.0}
    for i in idx:
        ref = simulate_coaxial(
            replace(base, delta_a=da[i], delta_c=dc[i]),
            n_samples=N_THETA_SAMPLES,
            rtol=1e-10,
            atol=1e-12,
        )
        worst["theta(t)"] = max(worst["theta(t)"], float(np.max(np.abs(ens.theta[i] - ref.theta))))
        worst["final_theta"] = max(worst["final_theta"], abs(ens.final_theta[i] - ref.final_theta))
        worst["max_theta"] = max(worst["max_theta"], abs(ens.max_theta[i] - ref.max_theta))
        worst["mean_theta2"] = max(worst["mean_theta2"], abs(ens.mean_theta2[i] - ref.mean_theta2))
    return worst


def _compare_heyoka(base: CoaxialParameters, da: np.ndarray, dc: np.ndarray, tol: float) -> str:
    try:
        import heyoka as hy
    except ImportError:
        return "heyoka not installed: skipped"
    p, q, r, s, g, ps, ph, d, j, js = hy.make_vars(
        "p", "q", "r", "s", "g", "ps", "ph", "d", "j", "js"
    )
    a_rate, c_rate, t = hy.par[0], hy.par[1], hy.time
    c1t = base.c1 - c_rate * t
    a3 = base.a1 - a_rate * t + base.a2
    gyro = (c1t + base.c2 - a3) * r + c1t * s
    u = p * hy.cos(ph) - q * hy.sin(ph)
    th = hy.atan2(hy.sqrt(hy.sin(g) ** 2 + (hy.cos(g) * hy.sin(ps)) ** 2), hy.cos(g) * hy.cos(ps))
    sys_ = [
        (p, -gyro * q / a3),
        (q, gyro * p / a3),
        (r, 0.0 * r),
        (s, 0.0 * s),
        (g, p * hy.sin(ph) + q * hy.cos(ph)),
        (ps, u / hy.cos(g)),
        (ph, r - hy.sin(g) / hy.cos(g) * u),
        (d, s),
        (j, th * th),
        (js, g * g + ps * ps),
    ]
    bs = hy.recommended_simd_size()
    y0 = np.array(
        [
            base.p2_0,
            base.q2_0,
            base.r0_rad_s,
            base.sigma0_rad_s,
            base.gamma0_rad,
            base.psi0_rad,
            base.phi0_rad,
            base.delta0_rad,
            0.0,
            0.0,
        ]
    )
    t0 = time.perf_counter()
    ta = hy.taylor_adaptive_batch(
        sys_, np.tile(y0[:, None], (1, bs)), tol=tol, pars=np.zeros((2, bs))
    )
    t_compile = time.perf_counter() - t0
    n_batches = da.size // bs

    def gen(ta_copy: object, i: int) -> object:
        ta_copy.set_time(0.0)  # type: ignore[attr-defined]
        ta_copy.state[:] = np.tile(y0[:, None], (1, bs))  # type: ignore[attr-defined]
        ta_copy.pars[0, :] = da[i * bs : (i + 1) * bs] / base.burn_time_s  # type: ignore[attr-defined]
        ta_copy.pars[1, :] = dc[i * bs : (i + 1) * bs] / base.burn_time_s  # type: ignore[attr-defined]
        return ta_copy

    t0 = time.perf_counter()
    hy.ensemble_propagate_until_batch(ta, base.burn_time_s, n_batches, gen)
    return (
        f"heyoka {hy.__version__} ensemble batch (SIMD {bs}, tol {tol:g}): "
        f"{time.perf_counter() - t0:.2f} s for {n_batches * bs} cells (compile {t_compile:.2f} s; "
        "metrics mean θ², θ(T) only, no max θ events)"
    )


def _compare_cyrk(base: CoaxialParameters, da: np.ndarray, dc: np.ndarray, rtol: float) -> str:
    try:
        from CyRK import nbsolve_ivp
    except ImportError:
        return "CyRK not installed: skipped"
    a1, a2, c1, c2 = base.a1, base.a2, base.c1, base.c2

    @numba.njit
    def rhs(t: float, y: np.ndarray, a_rate: float, c_rate: float) -> np.ndarray:
        dy = np.empty(10)
        c1t = c1 - c_rate * t
        a3 = a1 - a_rate * t + a2
        gyro = (c1t + c2 - a3) * y[2] + c1t * y[3]
        u = y[0] * math.cos(y[6]) - y[1] * math.sin(y[6])
        cg = math.cos(y[4])
        th = math.atan2(
            math.sqrt(math.sin(y[4]) ** 2 + (cg * math.sin(y[5])) ** 2),
            cg * math.cos(y[5]),
        )
        dy[0] = -gyro * y[1] / a3
        dy[1] = gyro * y[0] / a3
        dy[2] = 0.0
        dy[3] = 0.0
        dy[4] = y[0] * math.sin(y[6]) + y[1] * math.cos(y[6])
        dy[5] = u / cg
        dy[6] = y[2] - math.sin(y[4]) / cg * u
        dy[7] = y[3]
        dy[8] = th * th
        dy[9] = y[4] ** 2 + y[5] ** 2
        return dy

    y0 = np.array(
        [
            base.p2_0,
            base.q2_0,
            base.r0_rad_s,
            base.sigma0_rad_s,
            base.gamma0_rad,
            base.psi0_rad,
            base.phi0_rad,
            base.delta0_rad,
            0.0,
            0.0,
        ]
    )
    t_end = base.burn_time_s

    @numba.njit(parallel=True)
    def run(da: np.ndarray, dc: np.ndarray, out: np.ndarray) -> None:
        for i in numba.prange(da.size):
            res = nbsolve_ivp(
                rhs,
                (0.0, t_end),
                y0,
                (da[i] / t_end, dc[i] / t_end),
                rtol=rtol,
                atol=rtol * 1e-2,
                rk_method=2,
                warnings=False,
            )
            out[i, :] = res.y[:, -1]

    out = np.empty((da.size, 10))
    t0 = time.perf_counter()
    run(da[:2], dc[:2], out)
    t_compile = time.perf_counter() - t0
    t0 = time.perf_counter()
    run(da, dc, out)
    return (
        f"CyRK nbsolve_ivp DOP853 in numba prange (rtol {rtol:g}): "
        f"{time.perf_counter() - t0:.2f} s for {da.size} cells (compile {t_compile:.1f} s; "
        "metrics mean θ², θ(T) only: no events or dense output inside numba)"
    )


def main() -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--n", type=int, default=64, help="grid points per axis (default 64)")
    ap.add_argument(
        "--baseline-cells",
        type=int,
        default=96,
        help="cells timed in the solve_ivp loop; 0 = every cell (default 96)",
    )
    ap.add_argument(
        "--reference-cells",
        type=int,
        default=256,
        help="cells checked against the rtol=1e-10 reference; 0 = every cell (default 256)",
    )
    ap.add_argument(
        "--repeats",
        type=int,
        default=3,
        help="timed repeats of the fast map (best is kept)",
    )
    ap.add_argument(
        "--compare", action="store_true", help="also time heyoka and CyRK if importable"
    )
    args = ap.parse_args()

    base = paper_example()
    da, dc = _cells(args.n)
    n_cells = da.size
    print(
        f"coaxial design map {args.n}x{args.n} = {n_cells} full simulations over T = "
        f"{base.burn_time_s:g} s; numba threads: {numba.get_num_threads()}"
    )

    t0 = time.perf_counter()
    warm_up()
    print(f"kernel compile / cache load: {time.perf_counter() - t0:.2f} s (once per process)")

    t_fast = _time_map(base, args.n, args.repeats)
    print(
        f"fast path  compute_design_map: {t_fast:.3f} s (best of {args.repeats}), "
        f"{1e3 * t_fast / n_cells:.3f} ms per cell"
    )

    idx_b = _subsample(n_cells, args.baseline_cells)
    per_cell = _baseline_per_cell(base, da[idx_b], dc[idx_b])
    t_loop = per_cell * n_cells
    scope = "all cells" if idx_b.size == n_cells else f"{idx_b.size} cells, scaled to {n_cells}"
    print(
        f"baseline   solve_ivp(DOP853, rtol=1e-9) loop: {1e3 * per_cell:.1f} ms per cell, "
        f"{t_loop:.1f} s for the map ({scope})"
    )
    print(f"ratio      baseline / fast = {t_loop / t_fast:.0f}x (target >= 50x)")

    idx_r = _subsample(n_cells, args.reference_cells)
    t0 = time.perf_counter()
    worst = _accuracy(base, da, dc, idx_r)
    scope = "every cell" if idx_r.size == n_cells else f"{idx_r.size} of {n_cells} cells"
    print(
        f"accuracy   vs solve_ivp(DOP853, rtol=1e-10) on {scope} "
        f"({time.perf_counter() - t0:.0f} s): "
        f"max|dtheta(t)| = {worst['theta(t)']:.2e} rad over {N_THETA_SAMPLES} samples, "
        f"final {worst['final_theta']:.2e}, max-theta {worst['max_theta']:.2e} rad, "
        f"mean theta^2 {worst['mean_theta2']:.2e} rad^2 (target < 1e-7 rad)"
    )

    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"memory     peak resident set of this process: {peak_mb:.0f} MB (target < 1024 MB)")

    if args.compare:
        print(_compare_heyoka(base, da, dc, 1e-10))
        print(_compare_cyrk(base, da, dc, 1e-10))
    ok = t_loop / t_fast >= 50 and worst["theta(t)"] < 1e-7 and peak_mb < 1024
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
