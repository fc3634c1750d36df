"""Conical precession (2.3): closed forms, existence condition, and that it solves (2.1)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.conical_precession import (
    beta0_curve_rad,
    beta0_rad,
    check_precession_exists,
    conical_precession,
    existence_limit_rad_s,
    p0_rad_s,
    precession_exists,
)

OMEGA0 = math.radians(0.067)


def _direction_cosines_row3(gamma: float, delta: float, beta: float) -> tuple[float, float, float]:
    a31 = -math.cos(delta) * math.cos(beta)
    a32 = -math.sin(delta) * math.sin(gamma) + math.cos(delta) * math.sin(beta) * math.cos(gamma)
    a33 = -math.sin(delta) * math.cos(gamma) - math.cos(delta) * math.sin(beta) * math.sin(gamma)
    return a31, a32, a33


def _rhs_21(y: np.ndarray, lam: float, omega0: float) -> np.ndarray:
    """Right-hand side of (2.1), written out independently of the module under test."""
    gamma, delta, beta, w1, w2, w3 = y
    a31, a32, a33 = _direction_cosines_row3(gamma, delta, beta)
    t = w2 * math.cos(gamma) - w3 * math.sin(gamma)
    return np.array(
        [
            w1 - math.tan(beta) * t,
            t / math.cos(beta) - omega0,
            w2 * math.sin(gamma) + w3 * math.cos(gamma),
            0.0,
            (1 - lam) * w1 * w3 - 3 * omega0**2 * (1 - lam) * a31 * a33,
            -(1 - lam) * w1 * w2 + 3 * omega0**2 * (1 - lam) * a31 * a32,
        ]
    )


@pytest.mark.parametrize("lam", [0.05, 0.056, 0.3, 0.9])
@pytest.mark.parametrize("fraction_of_limit", [-0.9, 0.05, 0.6])
def test_precession_satisfies_equations_21(lam: float, fraction_of_limit: float) -> None:
    omega = fraction_of_limit * existence_limit_rad_s(lam, OMEGA0)
    cp = conical_precession(lam, OMEGA0, omega, gamma0_rad=0.4)
    t = np.linspace(0.0, 3.0e4, 7)
    states = cp.state(t)
    # Analytic time derivative of (2.3).
    for k in range(t.size):
        y = states[:, k]
        gamma = y[0]
        cb = math.cos(cp.beta0_rad)
        dydt = np.array(
            [
                cp.p0_rad_s,
                0.0,
                0.0,
                0.0,
                -OMEGA0 * cb * math.sin(gamma) * cp.p0_rad_s,
                -OMEGA0 * cb * math.cos(gamma) * cp.p0_rad_s,
            ]
        )
        np.testing.assert_allclose(_rhs_21(y, lam, OMEGA0), dydt, rtol=0, atol=1e-15)


def test_beta0_and_p0_closed_forms() -> None:
    lam, omega = 0.056, math.radians(0.3)
    assert beta0_rad(lam, OMEGA0, omega) == pytest.approx(
        math.asin(lam * omega / (OMEGA0 * (4 - 3 * lam))), rel=1e-15
    )
    assert p0_rad_s(lam, omega) == pytest.approx(4 * (1 - lam) * omega / (4 - 3 * lam), rel=1e-15)
    assert beta0_rad(lam, OMEGA0, -omega) == -beta0_rad(lam, OMEGA0, omega)


def test_existence_condition_boundary() -> None:
    lam = 0.2
    limit = existence_limit_rad_s(lam, OMEGA0)
    assert limit == pytest.approx(OMEGA0 * (4 - 3 * lam) / lam, rel=1e-15)
    assert precession_exists(lam, OMEGA0, 0.999999 * limit)
    assert not precession_exists(lam, OMEGA0, limit)
    assert not precession_exists(lam, OMEGA0, -1.01 * limit)
    with pytest.raises(ParameterValueError) as info:
        check_precession_exists(lam, OMEGA0, 1.5 * limit, field="omega_initial_rad_s")
    assert info.value.field == "omega_initial_rad_s"
    assert "conical precession" in str(info.value)


def test_beta0_curve_is_nan_outside_existence() -> None:
    lam = 0.5
    limit = existence_limit_rad_s(lam, OMEGA0)
    omegas = np.array([-2 * limit, -0.5 * limit, 0.0, 0.5 * limit, limit])
    curve = beta0_curve_rad(lam, OMEGA0, omegas)
    assert np.isnan(curve[0]) and np.isnan(curve[-1])
    np.testing.assert_allclose(curve[1:4], [-math.asin(0.5), 0.0, math.asin(0.5)], rtol=1e-14)


@pytest.mark.parametrize("lam", [0.0, -0.1, 1.0, 1.5, math.nan])
def test_inertia_ratio_outside_unit_interval_is_rejected(lam: float) -> None:
    with pytest.raises(ParameterValueError) as info:
        conical_precession(lam, OMEGA0, 0.1 * OMEGA0)
    assert info.value.field == "lam"


def test_nonpositive_orbital_rate_is_rejected() -> None:
    with pytest.raises(ParameterValueError) as info:
        conical_precession(0.1, 0.0, 0.1)
    assert info.value.field == "omega0_rad_s"
