"""§4's check: the constant moment that replaces the exponential (4.2) over an interval, and
how far its straight line strays from it."""

from __future__ import annotations

import math
from decimal import Decimal, localcontext

import numpy as np
import pytest

from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.external_moments import (
    constant_moment_for_tau,
    constant_moment_largest_gap,
)

DAY = 86400.0
OMEGA_START = math.radians(0.45)


def _gap_in_fifty_digits(tau: float, w0: float, interval: float) -> tuple[float, float]:
    """The extremum of Ω₀ + Mt − Ω₀e^(−t/τ) from its definition, in 50-digit decimals."""
    with localcontext() as ctx:
        ctx.prec = 50
        tau_d, w0_d, t_d = Decimal(tau), Decimal(w0), Decimal(interval)
        m = -w0_d * (1 - (-t_d / tau_d).exp()) / t_d
        at = tau_d * (w0_d / (-m * tau_d)).ln()  # where M + (Ω₀/τ)e^(−t/τ) = 0
        gap = w0_d + m * at - w0_d * (-at / tau_d).exp()
        return float(abs(gap)), float(at)


@pytest.mark.parametrize(
    ("tau_days", "interval_days"),
    [(5.9, 10.0), (10.0, 10.0), (8.33, 5.0), (1.0, 1e-4), (1.0, 1e-9), (1.0, 0.05),
     (1.0, 0.3), (0.01, 1e3), (1e5, 1e-3)],
)  # fmt: skip
def test_the_largest_gap_matches_its_definition_to_round_off(
    tau_days: float, interval_days: float
) -> None:
    tau, interval = tau_days * DAY, interval_days * DAY
    gap, at = constant_moment_largest_gap(tau, OMEGA_START, interval)
    want_gap, want_at = _gap_in_fifty_digits(tau, OMEGA_START, interval)
    assert gap == pytest.approx(want_gap, rel=1e-12)
    assert at == pytest.approx(want_at, rel=1e-12)


@pytest.mark.parametrize(("tau_days", "interval_days"), [(5.9, 10.0), (10.0, 6.0), (2.0, 9.0)])
def test_the_gap_is_the_largest_distance_on_a_fine_grid(
    tau_days: float, interval_days: float
) -> None:
    tau, interval = tau_days * DAY, interval_days * DAY
    m = constant_moment_for_tau(tau, OMEGA_START, interval)
    t = np.linspace(0.0, interval, 400_001)
    distance = OMEGA_START + m * t - OMEGA_START * np.exp(-t / tau)
    gap, at = constant_moment_largest_gap(tau, OMEGA_START, interval)
    # Ω₀ > 0: the line runs above the exponential and meets it at both ends.
    assert distance.min() > -1e-15
    assert gap == pytest.approx(distance.max(), rel=1e-9)
    assert at == pytest.approx(t[np.argmax(distance)], abs=interval / 400_000)


def test_a_short_interval_leaves_the_quadratic_gap_at_mid_interval() -> None:
    # δ → x/2 and g → δ²/2: gap → |Ω₀|x²/8 at t* → T/2, x = T/τ.
    tau, interval = 8.0 * DAY, 8e-6 * DAY
    gap, at = constant_moment_largest_gap(tau, OMEGA_START, interval)
    x = interval / tau
    assert gap == pytest.approx(OMEGA_START * x**2 / 8, rel=1e-5)
    assert at == pytest.approx(interval / 2, rel=1e-5)


def test_the_gap_is_the_same_for_either_sense_of_spin() -> None:
    forward = constant_moment_largest_gap(5.9 * DAY, OMEGA_START, 10 * DAY)
    backward = constant_moment_largest_gap(5.9 * DAY, -OMEGA_START, 10 * DAY)
    assert backward == forward


@pytest.mark.parametrize(
    ("tau", "w0", "interval", "name"),
    [(0.0, 0.1, 1.0, "tau_s"), (1.0, math.nan, 1.0, "omega_initial_rad_s"),
     (1.0, 0.1, -1.0, "interval_s")],
)  # fmt: skip
def test_impossible_inputs_are_refused_by_name(
    tau: float, w0: float, interval: float, name: str
) -> None:
    with pytest.raises(ParameterValueError, match=name):
        constant_moment_largest_gap(tau, w0, interval)
