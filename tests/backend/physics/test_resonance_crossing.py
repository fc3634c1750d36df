"""The full equations beside (2.8) across resonances: the deviation before and after a passage."""

from __future__ import annotations

import math

import numpy as np
import pytest

from spinlab.physics.dampers import fluid_cavity_damper, flywheel_damper
from spinlab.physics.external_moments import external_moment
from spinlab.physics.resonance_crossing import full_equations_across_resonance
from spinlab.physics.resonances import largest_resonance

LAM = 0.056
OMEGA0 = math.radians(0.067)
DAY = 86400.0
R_SUM = (4.0 - 3.0 * LAM) / (2.0 * OMEGA0**2 * (1.0 - LAM) * 8.5 * DAY)
CAVITY = fluid_cavity_damper(np.diag([0.0, 0.5, 0.5]) * R_SUM)
CAVITY_FULL = fluid_cavity_damper(
    R_SUM * np.array([[0.4, 0.1, -0.05], [0.1, 0.6, 0.05], [-0.05, 0.05, 0.4]])
)
FLYWHEEL = flywheel_damper(0.043, 0.02, 0.0, (0.0, 1.0, 0.0))


@pytest.mark.parametrize(
    ("damper", "w0_deg_s", "days", "order", "bound"),
    [
        (CAVITY_FULL, 0.14, 3.0, 1, 3e-4),
        (FLYWHEEL, 0.14, 3.0, 1, 1e-4),
        (FLYWHEEL, 0.125, 3.0, 1, 1e-4),
        (CAVITY_FULL, 0.0704, 2.5, 2, 3e-4),
    ],
    ids=[
        "fluid-l1-from-above",
        "flywheel-l1-from-above",
        "flywheel-from-below-the-largest",
        "fluid-l2",
    ],
)
def test_symmetric_body_keeps_its_order_epsilon_deviation_through_the_resonances(
    damper: object, w0_deg_s: float, days: float, order: int, bound: float
) -> None:
    # Measured max |deviation| before/after: fluid 1.45e-4 / 1.88e-4 (two l = 1 passages at
    # 0.42 and 1.73 days), flywheel from 0.125 deg/s (below the largest resonance 0.1332)
    # 6.1e-5 / 5.8e-5, fluid from 1.05ω₀ through the two l = 2 resonances 1.7e-4 / 2.2e-4:
    # without asymmetry nothing excites these resonances.
    w0 = math.radians(w0_deg_s)
    c = full_equations_across_resonance(LAM, OMEGA0, damper, w0, days * DAY, n_samples=301)  # type: ignore[arg-type]
    assert len(c.evolution.passages) == (1 if w0_deg_s == 0.125 else 2)
    assert all(p.resonance.l == order for p in c.evolution.passages)
    if w0_deg_s < 0.13:
        assert w0 < largest_resonance(LAM, OMEGA0).omega_rad_s
    assert c.max_deviation_before < bound
    assert c.max_deviation_after < bound
    assert c.max_deviation_after < 2.0 * c.max_deviation_before
    assert all(s.n_revolutions > 0 for s in c.segments)


def test_asymmetric_body_deviates_after_passing_the_l2_resonance() -> None:
    # εB/C = 0.0025 adds the second harmonic of ψ to the gravity-gradient moment, and the
    # passage through the l = 2 resonance at Ω = 0.9935ω₀ (3.21 days after 1.45ω₀) raises the
    # deviation from (2.8): measured max 1.14 % before (mean −0.59 %), 5.1 % and 6.4 % on
    # the stretches after the two l = 2 passages (means −3.0 %, −5.4 %).
    c = full_equations_across_resonance(
        LAM, OMEGA0, CAVITY, 1.45 * OMEGA0, 5 * DAY, epsilon_b_over_c=0.0025, n_samples=301
    )
    first = c.evolution.passages[0]
    assert first.resonance.l == 2 and first.resonance.omega_over_omega0 == pytest.approx(
        0.9935, abs=1e-4
    )
    assert first.t_s / DAY == pytest.approx(3.214, abs=1e-3)
    before, *after = c.segments
    assert before.resonance_at_start is None and before.n_revolutions > 40
    assert before.max_abs_deviation < 0.015
    assert abs(before.mean_deviation) < 0.008
    assert c.max_deviation_after > 0.04
    assert c.max_deviation_after > 4.0 * c.max_deviation_before
    assert all(abs(s.mean_deviation) > 3.0 * abs(before.mean_deviation) for s in after)
    # the deviation before the passage is O(εB/C): it doubles with the asymmetry
    c2 = full_equations_across_resonance(
        LAM, OMEGA0, CAVITY, 1.45 * OMEGA0, 2.5 * DAY, epsilon_b_over_c=0.005, n_samples=101
    )
    ratio = c2.segments[0].mean_deviation / before.mean_deviation
    assert 1.5 < ratio < 3.0


def test_the_comparison_arrays_line_up() -> None:
    c = full_equations_across_resonance(LAM, OMEGA0, CAVITY, 1.45 * OMEGA0, DAY, n_samples=101)
    k = c.revolution_mid_s.size
    assert k == 16
    assert c.full_mean_rad_s.shape == c.averaged_mean_rad_s.shape == c.relative_deviation.shape
    np.testing.assert_allclose(
        c.relative_deviation, c.full_mean_rad_s / c.averaged_mean_rad_s - 1.0, rtol=1e-15
    )
    assert c.evolution.t_s.shape == c.simulation.t_s.shape
    assert c.evolution.resonances  # marks for the figure


def test_flywheel_with_an_external_moment_carries_it_in_both() -> None:
    # A spin-up moment of 0.05ω₀ per day in the full equations and in (2.8) with ⟨m₁⟩: they
    # stay together per revolution, and both end above the moment-free run by nearly M·t
    # (the damper brakes the extra spin too: measured 0.945 M·t).
    m_over_a = 0.05 * OMEGA0 / DAY
    moment = external_moment(m_over_a)
    with_m = full_equations_across_resonance(
        LAM, OMEGA0, FLYWHEEL, 1.45 * OMEGA0, DAY, moment=moment, n_samples=101
    )
    without = full_equations_across_resonance(
        LAM, OMEGA0, FLYWHEEL, 1.45 * OMEGA0, DAY, n_samples=101
    )
    assert with_m.simulation.moment == moment
    assert np.max(np.abs(with_m.relative_deviation)) < 1e-3
    t_last = float(with_m.revolution_mid_s[-1])
    gain = float(with_m.full_mean_rad_s[-1] - without.full_mean_rad_s[-1])
    gain_averaged = float(with_m.averaged_mean_rad_s[-1] - without.averaged_mean_rad_s[-1])
    assert gain == pytest.approx(gain_averaged, rel=1e-2)
    assert 0.9 < gain / (m_over_a * t_last) < 1.0
