"""The averaged law (2.8) between and through resonances: passages, stops, approaches."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.averaged_decay import (
    decay_law,
    fluid_alpha_per_s,
    fluid_exact_closed_form,
)
from spinlab.physics.averaged_evolution import averaged_evolution, resonant_intervals
from spinlab.physics.conical_precession import existence_limit_rad_s
from spinlab.physics.dampers import FluidDamper, flywheel_damper
from spinlab.physics.external_moments import external_moment
from spinlab.physics.resonances import largest_resonance, resonances

LAM = 0.056
OMEGA0 = math.radians(0.067)
DAY = 86400.0
R_SUM = (4.0 - 3.0 * LAM) / (2.0 * OMEGA0**2 * (1.0 - LAM) * 8.5 * DAY)
FLUID = FluidDamper(R_SUM)
NU = LAM / (OMEGA0 * (4.0 - 3.0 * LAM))


def _fluid_passage_time(w0: float, w_r: float) -> float:
    """Time for the exact fluid average (Bernoulli form Ω⁻² = ν² + (Ω₀⁻² − ν²)e^(2εαt)) to
    bring Ω from Ω₀ to Ω_r."""
    ea = fluid_alpha_per_s(LAM, OMEGA0, FLUID)
    return math.log((w_r**-2 - NU**2) / (w0**-2 - NU**2)) / (2.0 * ea)


@pytest.mark.parametrize("w0_deg_s", [0.45, 0.125, -0.3])
def test_fluid_law_passes_every_resonance_below_the_start_at_the_closed_form_times(
    w0_deg_s: float,
) -> None:
    # Q₁ of the fluid damper is regular everywhere: (2.8) carries the solution through each
    # resonance of (2.7) — also from below the largest one — and tends to Ω = 0.
    w0 = math.radians(w0_deg_s)
    t = np.linspace(0.0, 40 * DAY, 801)
    ev = averaged_evolution(LAM, OMEGA0, FLUID, w0, t)
    assert ev.success and ev.stop is None
    np.testing.assert_allclose(
        ev.omega_rad_s, fluid_exact_closed_form(LAM, OMEGA0, FLUID, w0, t), rtol=1e-9
    )
    assert ev.resonances == resonances(LAM, OMEGA0, l_max=8)
    below = sorted(
        (r for r in ev.resonances if r.omega_rad_s < abs(w0)), key=lambda r: -r.omega_rad_s
    )
    assert [p.resonance for p in ev.passages] == below
    for p in ev.passages:
        assert p.direction == "down"
        assert p.omega_rad_s == math.copysign(p.resonance.omega_rad_s, w0)
        assert p.t_s == pytest.approx(
            _fluid_passage_time(abs(w0), p.resonance.omega_rad_s), rel=1e-8
        )
    # the l = 1 resonance at 1.99ω₀ = 0.1332 deg/s is passed 10.38 days after 0.45 deg/s
    if w0_deg_s == 0.45:
        assert ev.passages[0].resonance == largest_resonance(LAM, OMEGA0)
        assert ev.passages[0].t_s / DAY == pytest.approx(10.3834, abs=1e-4)
    assert ev.approach is not None and ev.approach.kind == "P0 = 0"


def test_flywheel_law_matches_the_existing_exact_average_through_the_resonances() -> None:
    damper = flywheel_damper(0.043, 0.02, 0.0, (0.0, 1.0, 0.0))
    w0 = math.radians(0.2)
    t = np.linspace(0.0, 15 * DAY, 301)
    ev = averaged_evolution(LAM, OMEGA0, damper, w0, t)
    ref = decay_law(LAM, OMEGA0, damper, w0, t)
    np.testing.assert_allclose(ev.omega_rad_s, ref.omega_rad_s, rtol=1e-8)
    assert len(ev.passages) >= 2
    assert all(
        abs(np.interp(p.t_s, t, ev.omega_rad_s)) == pytest.approx(p.resonance.omega_rad_s, rel=1e-4)
        for p in ev.passages
    )


def test_constant_braking_moment_passes_the_resonances_and_stops_at_p0_zero() -> None:
    # No damper, M_c/A = −1e-8 rad/s²: Ω = Ω₀ + Mt is linear, crosses every resonance at
    # (Ω_r − Ω₀)/M and reaches Ω = 0 (P₀ = 0, singular) at −Ω₀/M.
    m = -1e-8
    w0 = math.radians(0.3)
    t = np.linspace(0.0, 10 * DAY, 1001)
    ev = averaged_evolution(LAM, OMEGA0, None, w0, t, moment=external_moment(m))
    assert ev.success
    assert ev.stop is not None and ev.stop.kind == "P0 = 0" and ev.stop.t_s is not None
    assert ev.stop.t_s == pytest.approx(-w0 / m, rel=1e-9)
    assert len(ev.passages) == len(ev.resonances) == 16
    for p in ev.passages:
        assert p.t_s == pytest.approx((p.resonance.omega_rad_s - w0) / m, rel=1e-9)
    alive = t <= ev.stop.t_s
    np.testing.assert_allclose(ev.omega_rad_s[alive], w0 + m * t[alive], rtol=1e-9, atol=1e-15)
    assert np.all(np.isnan(ev.omega_rad_s[~alive]))
    assert "singular" in ev.message


def test_spin_up_stops_at_the_existence_limit_of_the_precession() -> None:
    m = 3e-8
    w0 = math.radians(0.05)
    limit = existence_limit_rad_s(LAM, OMEGA0)
    t = np.linspace(0.0, 40 * DAY, 401)
    ev = averaged_evolution(LAM, OMEGA0, None, w0, t, moment=external_moment(m))
    assert ev.stop is not None and ev.stop.kind == "existence limit"
    assert ev.stop.t_s == pytest.approx((limit - w0) / m, rel=1e-6)
    assert [p.direction for p in ev.passages] == ["up"] * len(ev.passages)
    assert [p.resonance.omega_rad_s for p in ev.passages] == sorted(
        r.omega_rad_s for r in ev.resonances if r.omega_rad_s > w0
    )


def test_equilibrium_between_resonances_is_approached_without_an_event() -> None:
    # Fluid damper and a spin-up moment: Ω tends to the root of F = −εαΩcos²β₀ + M between
    # the l = 1 resonances' interval and the existence limit; it is not singular.
    m = 2e-8
    t = np.linspace(0.0, 150 * DAY, 601)
    ev = averaged_evolution(LAM, OMEGA0, FLUID, math.radians(0.05), t, moment=external_moment(m))
    assert ev.stop is None and ev.approach is None
    ea = fluid_alpha_per_s(LAM, OMEGA0, FLUID)
    w_end = ev.omega_rad_s[-1]
    assert -ea * w_end * (1 - (NU * w_end) ** 2) + m == pytest.approx(0.0, abs=1e-6 * m)
    assert [p.direction for p in ev.passages] == ["up"] * 4


@pytest.mark.parametrize("from_above", [True, False])
def test_a_resonance_that_is_an_equilibrium_is_singular_and_never_passed(from_above: bool) -> None:
    # F = M − KΩ with M = K·Ω_r exactly: the l = 2 resonance at 0.99ω₀ is an equilibrium of
    # (2.8); the solution tends to it from either side and never crosses it.
    res = next(r for r in resonances(LAM, OMEGA0) if r.l == 2 and r.omega_over_omega0 > 0.9)
    k = 2.0**-17  # a relaxation time of 1.5 days
    moment = external_moment(k * res.omega_rad_s, k)
    w0 = res.omega_rad_s * (1.2 if from_above else 0.95)
    t = np.linspace(0.0, 20 * DAY, 201)
    ev = averaged_evolution(LAM, OMEGA0, None, w0, t, moment=moment)
    assert ev.stop is None and ev.passages == ()
    assert ev.approach is not None
    assert ev.approach.kind == "equilibrium at a resonance"
    assert ev.approach.resonance == res
    assert "cannot be passed" in ev.approach.message
    assert abs(ev.omega_rad_s[-1] / res.omega_rad_s - 1.0) < 1e-4


def test_conditions_2_6_give_their_own_resonances_and_passages() -> None:
    t = np.linspace(0.0, 12 * DAY, 241)
    ev = averaged_evolution(LAM, OMEGA0, FLUID, math.radians(0.45), t, l_max=2, m_max=2)
    assert ev.resonances == resonances(LAM, OMEGA0, l_max=2, m_max=2)
    assert all(p.resonance.condition == "(2.6)" for p in ev.passages)
    crossed = {(p.resonance.l, p.resonance.m) for p in ev.passages}
    assert (-1, 1) in crossed  # the natural-frequency resonances of l = −1, m = 1 near 3ω₀


def test_intervals_cover_the_axis_between_consecutive_resonant_points() -> None:
    found = resonances(LAM, OMEGA0)
    iv = resonant_intervals(found, LAM, OMEGA0)
    assert iv[0][0] == 0.0 and iv[-1][1] == existence_limit_rad_s(LAM, OMEGA0)
    assert all(a[1] == b[0] for a, b in itertools.pairwise(iv))
    assert {x for pair in iv for x in pair} >= {r.omega_rad_s for r in found}
    assert len(iv) == len(found) + 1


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"omega_initial_rad_s": 0.0}, "omega_initial_rad_s"),
        ({"omega_initial_rad_s": 1.0}, "omega_initial_rad_s"),
        ({"t_s": [-1.0, 0.0]}, "t_s"),
        ({"t_s": [2.0, 1.0]}, "t_s"),
        ({"t_s": []}, "t_s"),
        ({"lam": 1.5}, "lam"),
        ({"l_max": 0}, "l_max"),
    ],
)
def test_impossible_inputs_are_rejected(kwargs: dict[str, object], field: str) -> None:
    args: dict[str, object] = {
        "lam": LAM,
        "omega0_rad_s": OMEGA0,
        "damper": FLUID,
        "omega_initial_rad_s": math.radians(0.3),
        "t_s": [0.0, DAY],
    }
    args.update(kwargs)
    with pytest.raises(ParameterValueError) as info:
        averaged_evolution(**args)  # type: ignore[arg-type]
    assert info.value.field == field
