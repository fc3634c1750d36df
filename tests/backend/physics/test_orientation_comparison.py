"""Full simulation against the averaged theory and the fitted τ; input validation (the 422s)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spinlab.fitting.orientation_comparison import compare_with_averaged
from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.dampers import fluid_damper, flywheel_damper
from spinlab.physics.orientation_checks import validate_orientation_inputs
from spinlab.physics.resonances import largest_resonance
from spinlab.physics.satellite_motion import simulate

LAM = 0.056
OMEGA0 = math.radians(0.067)
DAY = 86400.0
OMEGA = math.radians(0.42)


def test_fitted_tau_matches_exponential_limit_for_free_flywheel() -> None:
    # κ₂ = 0 and |Ω| ≪ b: (3.3) becomes (3.1) with α = a/b², so the exponential fit (4.2) of the
    # simulated ω₁ must find τ ≈ 1/(εα), up to O(ε), (Ω/b)² and 1 − cos²β₀ (all ≲ 2 %).
    d = flywheel_damper(0.02, 0.1, 0.0, (0.0, 0.6, 0.8))
    sim = simulate(LAM, OMEGA0, d, 10 * DAY, omega_initial_rad_s=OMEGA, n_samples=501)
    cmp = compare_with_averaged(sim)
    assert cmp.tau_exponential_s is not None
    assert cmp.tau_fit_s == pytest.approx(cmp.tau_fit_averaged_s, rel=d.j_over_a)
    assert cmp.tau_fit_s == pytest.approx(cmp.tau_exponential_s, rel=0.03)
    assert cmp.max_relative_deviation < d.j_over_a


def test_fitted_tau_lies_within_local_slopes_of_33() -> None:
    # c = √κ₂·k ≈ 0.26 deg/s lies inside the run, so −Ω/Ω̇ of (3.3) dips to b²/(εa) there.
    d = flywheel_damper(0.02, 0.008, 2e-5, (0.0, 0.6, 0.8))
    sim = simulate(LAM, OMEGA0, d, 8 * DAY, omega_initial_rad_s=OMEGA, n_samples=801)
    cmp = compare_with_averaged(sim)
    coef_b2_over_eps_a = (0.008 * (4 - 3 * LAM) / (4 * (1 - LAM))) ** 2 / (
        0.02 * 0.5 * 0.008 * (4 - 3 * LAM) / (4 * (1 - LAM)) * OMEGA0**2
    )
    assert np.min(cmp.tau_local_s) == pytest.approx(coef_b2_over_eps_a, rel=1e-3)
    assert np.min(cmp.tau_local_s) < cmp.tau_fit_s < np.max(cmp.tau_local_s)
    assert cmp.tau_exponential_s is None
    np.testing.assert_allclose(cmp.residual_rad_s, cmp.trend_rad_s - cmp.averaged_rad_s)
    # the closed form (3.4) differs from the exact average only through cos²β₀ ≈ 0.992
    assert np.max(np.abs(cmp.closed_form_rad_s / cmp.averaged_rad_s - 1)) < 0.02


def test_validation_accepts_paper_case() -> None:
    d = flywheel_damper(0.01, 0.008, 2e-5, (0.0, 0.6, 0.8))
    validate_orientation_inputs(
        LAM, OMEGA0, damper=d, omega_initial_rad_s=OMEGA, duration_s=10 * DAY
    )


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"lam": 0.0}, "lam"),
        ({"lam": -0.2}, "lam"),
        ({"lam": 1.0}, "lam"),
        ({"omega0_rad_s": 0.0}, "omega0_rad_s"),
        ({"omega_initial_rad_s": 80 * OMEGA0}, "omega_initial_rad_s"),
        ({"omega_initial_rad_s": 0.0}, "omega_initial_rad_s"),
        ({"omega_initial_rad_s": 1.5 * OMEGA0}, "omega_initial_rad_s"),
        ({"duration_s": 0.0}, "duration_s"),
        ({"duration_s": 40 * DAY}, "duration_s"),
    ],
)
def test_validation_names_the_offending_parameter(kwargs: dict[str, object], field: str) -> None:
    args: dict[str, object] = {
        "lam": LAM,
        "omega0_rad_s": OMEGA0,
        "damper": flywheel_damper(0.01, 0.008, 2e-5, (0.0, 0.6, 0.8)),
        "omega_initial_rad_s": OMEGA,
        "duration_s": 5 * DAY,
    }
    args.update(kwargs)
    with pytest.raises(ParameterValueError) as info:
        validate_orientation_inputs(**args)  # type: ignore[arg-type]
    assert info.value.field == field
    assert str(info.value).startswith(field)


def test_synchronous_limit_message_gives_the_limit() -> None:
    d = fluid_damper(1.7)
    with pytest.raises(ParameterValueError, match="synchronous limit") as info:
        validate_orientation_inputs(
            LAM, OMEGA0, damper=d, omega_initial_rad_s=OMEGA, duration_s=60 * DAY
        )
    assert "days" in info.value.reason


def test_below_resonance_is_rejected_only_when_a_run_is_requested() -> None:
    w = 0.9 * largest_resonance(LAM, OMEGA0).omega_rad_s
    validate_orientation_inputs(LAM, OMEGA0, omega_initial_rad_s=w)
    with pytest.raises(ParameterValueError) as info:
        validate_orientation_inputs(
            LAM, OMEGA0, damper=fluid_damper(1.7), omega_initial_rad_s=w, duration_s=DAY
        )
    assert info.value.field == "omega_initial_rad_s"
