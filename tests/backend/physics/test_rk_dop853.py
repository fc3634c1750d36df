"""The compiled DOP853 against scipy.integrate.solve_ivp(method="DOP853")."""

from __future__ import annotations

import math

import numba
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from spinlab.physics.rk_dop853 import (
    Dop853Work,
    dop853_integrate,
    dop853_result,
    dop853_workspace,
)


@numba.njit(cache=True)
def _kepler(t: float, y: np.ndarray, p: np.ndarray, out: np.ndarray) -> None:
    r3 = (y[0] * y[0] + y[1] * y[1]) ** 1.5
    out[0] = y[2]
    out[1] = y[3]
    out[2] = -p[0] * y[0] / r3
    out[3] = -p[0] * y[1] / r3


@numba.njit(cache=True)
def _drive(work: Dop853Work, p: np.ndarray) -> None:
    dop853_integrate(_kepler, work, p, np.zeros(1, dtype=np.int64))


def _kepler_py(t: float, y: np.ndarray) -> np.ndarray:
    out = np.empty(4)
    _kepler.py_func(t, y, np.array([1.0]), out)
    return out


E = 0.6
Y0 = np.array([1.0 - E, 0.0, 0.0, math.sqrt((1 + E) / (1 - E))])


@pytest.mark.parametrize("rtol", [1e-6, 1e-10])
def test_matches_solve_ivp_same_method(rtol: float) -> None:
    # Same tableau, controller and initial step as SciPy. Step sequences agree except where the
    # error estimate sits at round-off level (tiny first steps), where summation order decides.
    t_end = 4 * 2 * math.pi
    t_eval = np.linspace(0.0, t_end, 97)
    ref = solve_ivp(
        _kepler_py,
        (0, t_end),
        Y0,
        method="DOP853",
        rtol=rtol,
        atol=1e-12,
        t_eval=t_eval,
    )
    work = dop853_workspace(Y0, 0.0, t_end, t_eval, rtol=rtol, atol=1e-12)
    _drive(work, np.array([1.0]))
    res = dop853_result(work)
    assert res.success and ref.success
    assert abs(res.nfev - ref.nfev) <= 0.02 * ref.nfev
    np.testing.assert_array_equal(res.t, ref.t)
    np.testing.assert_allclose(res.y, ref.y, rtol=0, atol=20 * rtol)


def test_accuracy_on_kepler_orbit_after_ten_periods() -> None:
    t_end = 10 * 2 * math.pi
    work = dop853_workspace(Y0, 0.0, t_end, [t_end], rtol=1e-12, atol=1e-14)
    _drive(work, np.array([1.0]))
    res = dop853_result(work)
    # The orbit is periodic with period 2π (a = 1, μ = 1).
    np.testing.assert_allclose(res.y[:, -1], Y0, atol=1e-8)


def test_output_at_start_and_end_is_exact() -> None:
    work = dop853_workspace(Y0, 0.0, 1.0, [0.0, 1.0], rtol=1e-8, atol=1e-12)
    _drive(work, np.array([1.0]))
    res = dop853_result(work)
    np.testing.assert_array_equal(res.y[:, 0], Y0)
    ref = solve_ivp(_kepler_py, (0, 1.0), Y0, method="DOP853", rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(res.y[:, 1], ref.y[:, -1], rtol=0, atol=1e-7)


def test_step_cap_reports_failure() -> None:
    work = dop853_workspace(
        Y0, 0.0, 100.0, np.linspace(0, 100, 5), rtol=1e-10, atol=1e-12, max_steps=20
    )
    _drive(work, np.array([1.0]))
    res = dop853_result(work)
    assert not res.success
    assert "Maximum number of steps" in res.message
    assert np.isnan(res.y[:, -1]).all()


def test_nonfinite_rhs_reports_failure() -> None:
    # μ = NaN poisons the first evaluation
    work = dop853_workspace(Y0, 0.0, 1.0, [1.0], rtol=1e-8, atol=1e-12)
    _drive(work, np.array([math.nan]))
    res = dop853_result(work)
    assert not res.success and "non-finite" in res.message


@pytest.mark.parametrize(
    "kwargs",
    [
        {"t0": 1.0, "t_bound": 0.0},
        {"t_eval": [2.0]},
        {"rtol": 0.0},
        {"atol": -1.0},
        {"y0": [math.nan, 0, 0, 1]},
    ],
)
def test_invalid_setup_is_rejected(kwargs: dict[str, object]) -> None:
    args: dict[str, object] = {
        "y0": Y0,
        "t0": 0.0,
        "t_bound": 1.0,
        "t_eval": [0.5],
        "rtol": 1e-8,
        "atol": 1e-12,
    }
    args.update(kwargs)
    with pytest.raises(ValueError):
        dop853_workspace(**args)  # type: ignore[arg-type]
