"""Damper models: the periodic flywheel solution (3.2), its averaged braking (2.9), validation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.averaged_decay import averaged_rate
from spinlab.physics.conical_precession import conical_precession
from spinlab.physics.dampers import (
    fluid_damper,
    flywheel_damper,
    flywheel_periodic_solution,
)

LAM = 0.056
OMEGA0 = math.radians(0.067)


@pytest.mark.parametrize(("k1", "k2"), [(0.008, 2e-5), (0.05, 0.0), (1e-3, 1e-4)])
def test_periodic_solution_32_solves_damper_equation_along_precession(k1: float, k2: float) -> None:
    d = flywheel_damper(0.02, k1, k2, (0.3, 0.6, math.sqrt(1 - 0.09 - 0.36)))
    cp = conical_precession(LAM, OMEGA0, math.radians(0.3))
    n = np.array(d.axis)
    for gamma in np.linspace(0.0, 2 * math.pi, 9):
        q, qd = flywheel_periodic_solution(d, OMEGA0, cp.p0_rad_s, cp.beta0_rad, gamma)
        qdd = -(cp.p0_rad_s**2) * q  # q is a pure first harmonic of γ = P₀t
        cb = math.cos(cp.beta0_rad)
        wdot = np.array(
            [
                0.0,
                -OMEGA0 * cb * math.sin(gamma) * cp.p0_rad_s,
                -OMEGA0 * cb * math.cos(gamma) * cp.p0_rad_s,
            ]
        )
        residual = qdd + k1 * qd + k2 * q + n @ wdot
        assert abs(residual) < 1e-12 * OMEGA0 * cp.p0_rad_s


def test_forced_damper_converges_to_periodic_solution() -> None:
    d = flywheel_damper(0.02, 0.01, 3e-5, (0.0, 0.6, 0.8))
    cp = conical_precession(LAM, OMEGA0, math.radians(0.4))
    n = np.array(d.axis)
    cb = math.cos(cp.beta0_rad)

    def rhs(t: float, y: np.ndarray) -> list[float]:
        g = cp.p0_rad_s * t
        wdot = np.array(
            [
                0.0,
                -OMEGA0 * cb * math.sin(g) * cp.p0_rad_s,
                -OMEGA0 * cb * math.cos(g) * cp.p0_rad_s,
            ]
        )
        return [y[1], -d.kappa1_per_s * y[1] - d.kappa2_per_s2 * y[0] - n @ wdot]

    t_end = 3000.0  # 30 decay times 1/κ₁
    sol = solve_ivp(rhs, (0, t_end), [0.0, 0.0], method="DOP853", rtol=1e-11, atol=1e-14)
    q, qd = flywheel_periodic_solution(d, OMEGA0, cp.p0_rad_s, cp.beta0_rad, cp.p0_rad_s * t_end)
    np.testing.assert_allclose(sol.y[:, -1], [q, qd], rtol=1e-6)


def test_flywheel_q1_equals_average_of_dissipation_29() -> None:
    # (2.9): Ω̇ = 2ε(AP₀)⁻¹⟨Φ₁⟩ with εΦ₁ = −½g₁q̇², i.e. Ω̇ = −εκ₁⟨q̇²⟩/P₀ on (3.2).
    d = flywheel_damper(0.02, 0.008, 2e-5, (0.5, 0.5, math.sqrt(0.5)))
    omega = math.radians(0.35)
    cp = conical_precession(LAM, OMEGA0, omega)

    def qdot2(g: float) -> float:
        return flywheel_periodic_solution(d, OMEGA0, cp.p0_rad_s, cp.beta0_rad, g)[1] ** 2

    mean_qdot2 = quad(qdot2, 0.0, 2 * math.pi)[0] / (2 * math.pi)
    expected = -d.j_over_a * d.kappa1_per_s * mean_qdot2 / cp.p0_rad_s
    assert averaged_rate(LAM, OMEGA0, d, omega) == pytest.approx(expected, rel=1e-12)


def test_undamped_spring_at_resonance_has_no_periodic_solution() -> None:
    d = flywheel_damper(0.02, 0.0, 1e-4, (0.0, 1.0, 0.0))
    with pytest.raises(ValueError):
        flywheel_periodic_solution(d, OMEGA0, 1e-2, 0.0, 0.0)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"axis": (0.0, 0.0, 0.0)}, "axis"),
        ({"axis": (0.0, 1.0, 1.0)}, "axis"),
        ({"axis": (1.0, 0.0)}, "axis"),
        ({"axis": (math.nan, 1.0, 0.0)}, "axis"),
        ({"kappa1_per_s": -1e-3}, "kappa1_per_s"),
        ({"kappa2_per_s2": -1e-6}, "kappa2_per_s2"),
        ({"j_over_a": 1.0}, "j_over_a"),
        ({"j_over_a": -0.1}, "j_over_a"),
    ],
)
def test_flywheel_rejects_impossible_parameters(kwargs: dict[str, object], field: str) -> None:
    args: dict[str, object] = {
        "j_over_a": 0.01,
        "kappa1_per_s": 0.01,
        "kappa2_per_s2": 0.0,
        "axis": (0, 1, 0),
    }
    args.update(kwargs)
    with pytest.raises(ParameterValueError) as info:
        flywheel_damper(**args)  # type: ignore[arg-type]
    assert info.value.field == field


def test_fluid_rejects_negative_damping() -> None:
    with pytest.raises(ParameterValueError) as info:
        fluid_damper(-1.0)
    assert info.value.field == "r22_plus_r33_over_a_s"
