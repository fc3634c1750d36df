"""In-process speed of the spin-decay fit (4.2): one 100,000-point interval, and 6-point fits/s.

Fast path: ``spinlab.fitting.fit_interval`` — bounded least squares with an analytic Jacobian,
the standard errors, and the 95% profile-likelihood interval of τ by root finding on the
closed-form profile. Baseline measured in the same run: ``scipy.optimize.curve_fit`` with its
default finite-difference Jacobian, which gives the point estimate and the covariance only (no
confidence interval, no checks). The ratio is fast-path time over baseline time.
"""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Callable
from functools import partial

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import curve_fit

from spinlab.fitting import fit_interval

DAY = 86_400.0
DEG = math.pi / 180.0
REPEATS = 5
N_SMALL = 1000


def _decay(t: NDArray[np.float64], omega0: float, tau: float) -> NDArray[np.float64]:
    out: NDArray[np.float64] = omega0 * np.exp(-t / tau)
    return out


def _timed(fn: Callable[[], object], repeats: int) -> list[float]:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return times


def _report(name: str, fast: list[float], base: list[float]) -> None:
    f, b = statistics.median(fast), statistics.median(base)
    print(f"{name}")
    print(f"  spinlab fit_interval : median {f * 1e3:8.2f} ms (best {min(fast) * 1e3:.2f} ms)")
    print(f"  baseline curve_fit   : median {b * 1e3:8.2f} ms (best {min(base) * 1e3:.2f} ms)")
    print(f"  ratio fast/baseline  : {f / b:.2f}")


def main() -> None:
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, 10.0 * DAY, 100_000)
    omega = _decay(t, 0.45 * DEG, 8.5 * DAY) + rng.normal(0.0, 0.005 * DEG, t.size)
    p0 = (float(omega[0]), 5.0 * DAY)

    sigmas: tuple[tuple[str, float | None], ...] = (
        ("unweighted", None),
        ("weighted, sigma = 0.005 deg/s", 0.005 * DEG),
    )
    for label, sigma in sigmas:
        fit = fit_interval(t, omega, sigma_rad_s=sigma)  # warm-up, and a check of the result
        assert fit.tau_stderr_s is not None and abs(fit.tau_s - 8.5 * DAY) < 5 * fit.tau_stderr_s
        sigma_array = None if sigma is None else np.full(t.size, sigma)
        fast = _timed(partial(fit_interval, t, omega, sigma_rad_s=sigma), REPEATS)
        base = _timed(
            partial(
                curve_fit,
                _decay,
                t,
                omega,
                p0=p0,
                sigma=sigma_array,
                absolute_sigma=sigma is not None,
            ),
            REPEATS,
        )
        _report(f"100,000-point interval, {label} (incl. profile CI):", fast, base)

    t6 = np.array([0.0, 2.0, 4.0, 6.0, 8.0, 10.0]) * DAY
    small = [
        _decay(t6, 0.46 * DEG, 9.0 * DAY) + rng.normal(0.0, 0.005 * DEG, t6.size)
        for _ in range(N_SMALL)
    ]
    p6 = (0.46 * DEG, 5.0 * DAY)

    def ours() -> None:
        for w in small:
            fit_interval(t6, w)

    def baseline() -> None:
        for w in small:
            curve_fit(_decay, t6, w, p0=p6)

    ours()
    fast = _timed(ours, 3)
    base = _timed(baseline, 3)
    f, b = statistics.median(fast), statistics.median(base)
    print(f"{N_SMALL} six-point fits, unweighted:")
    print(f"  spinlab fit_interval : {N_SMALL / f:8.0f} fits/s ({f / N_SMALL * 1e6:.0f} µs/fit)")
    print(f"  baseline curve_fit   : {N_SMALL / b:8.0f} fits/s ({b / N_SMALL * 1e6:.0f} µs/fit)")
    print(f"  ratio fast/baseline  : {f / b:.2f} (time per fit)")


if __name__ == "__main__":
    main()
