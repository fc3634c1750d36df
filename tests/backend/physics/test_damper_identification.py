"""Damper identification by inverting the averaged law's decay time over the measured rates."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.averaged_decay import (
    averaged_rate,
    fluid_alpha_per_s,
    flywheel_coefficients,
)
from spinlab.physics.damper_identification import (
    effective_tau_s,
    identify_damper,
    parameter_values_at_tau,
    with_parameter,
)
from spinlab.physics.dampers import Damper, FlywheelDamper, fluid_damper, flywheel_damper

LAM = 0.056
OMEGA0 = math.radians(0.067)
DEG = math.pi / 180.0
DAY = 86_400.0
RANGE = (0.15 * DEG, 0.42 * DEG)
AXIS = (0.0, 0.6, 0.8)

DAMPERS: list[Damper] = [
    fluid_damper(2.0),
    flywheel_damper(0.02, 0.1, 0.0, AXIS),  # strong friction, exponential regime
    flywheel_damper(0.02, 0.008, 2e-5, AXIS),  # spring resonance c inside the range
    flywheel_damper(0.01, 0.003, 0.0, (0.0, 1.0, 0.0)),
    flywheel_damper(0.005, 0.0005, 1e-6, AXIS),  # weak friction
]


def _quad_tau(damper: Damper, lo: float, hi: float, exact: bool) -> float:
    def tau_local(x: float) -> float:
        w = math.exp(x)
        return -w / averaged_rate(LAM, OMEGA0, damper, w, exact_cos2=exact)

    value, _ = quad(tau_local, math.log(lo), math.log(hi), epsabs=0.0, epsrel=1e-13, limit=200)
    return value / math.log(hi / lo)


@pytest.mark.parametrize("damper", DAMPERS, ids=lambda d: repr(d)[:40])
@pytest.mark.parametrize("law", ["exact-average", "closed-form"])
def test_effective_tau_is_the_log_rate_average_of_the_local_decay_time(
    damper: Damper, law: str
) -> None:
    """τ_eff from the closed-form averages equals adaptive quadrature of −Ω/Ω̇ of (2.8)/(2.9)
    (cos²β₀ kept) or of (3.1)/(3.3) (cos²β₀ = 1) over ln Ω, and −Ω/Ω̇ itself at one rate."""
    exact = law == "exact-average"
    tau = effective_tau_s(LAM, OMEGA0, damper, RANGE, law=law)
    assert tau == pytest.approx(_quad_tau(damper, *RANGE, exact), rel=1e-11)
    w = 0.3 * DEG
    local = -w / averaged_rate(LAM, OMEGA0, damper, w, exact_cos2=exact)
    assert effective_tau_s(LAM, OMEGA0, damper, (w, w), law=law) == pytest.approx(local, rel=1e-12)


def test_closed_form_law_gives_the_time_of_34_and_the_rate_of_31() -> None:
    """(3.4) gives the time εa·t from Ω_hi to Ω_lo in closed form; τ_eff·ln(Ω_hi/Ω_lo) must be
    that time. For the fluid damper (3.1) is exponential: τ_eff = 1/(εα)."""
    lo, hi = RANGE
    for damper in DAMPERS[1:]:
        assert isinstance(damper, FlywheelDamper)
        c = flywheel_coefficients(LAM, OMEGA0, damper)
        lhs = (
            0.5 * (lo**2 - hi**2)
            + (c.b**2 - 2 * c.c**2) * math.log(lo / hi)
            - 0.5 * c.c**4 * (lo**-2 - hi**-2)
        )
        time_34 = -lhs / (c.eps * c.a)
        tau = effective_tau_s(LAM, OMEGA0, damper, RANGE, law="closed-form")
        assert tau * math.log(hi / lo) == pytest.approx(time_34, rel=1e-11)
    fluid = DAMPERS[0]
    assert isinstance(fluid, type(fluid_damper(1.0)))
    assert effective_tau_s(LAM, OMEGA0, fluid, RANGE, law="closed-form") == pytest.approx(
        1.0 / fluid_alpha_per_s(LAM, OMEGA0, fluid), rel=1e-13
    )


FREE = {
    "fluid": ["r22_plus_r33_over_a_s"],
    "flywheel": ["j_over_a", "kappa1_per_s", "kappa2_per_s2"],
}
CASES = [
    (damper, name)
    for damper in DAMPERS
    for name in FREE["fluid" if not isinstance(damper, FlywheelDamper) else "flywheel"]
    if not (
        name == "kappa2_per_s2" and isinstance(damper, FlywheelDamper) and damper.kappa2_per_s2 == 0
    )
]


@pytest.mark.parametrize(("damper", "name"), CASES, ids=lambda x: repr(x)[:30])
@pytest.mark.parametrize("law", ["exact-average", "closed-form"])
def test_identification_recovers_the_parameter_of_the_averaged_law(
    damper: Damper, name: str, law: str
) -> None:
    """Round trip through the averaged law: τ = τ_eff(p_true); identifying p from τ ± 10 %
    gives p_true among the solutions, every solution reproduces τ, and the solution's
    interval contains p_true and maps onto the interval of τ."""
    truth = float(getattr(damper, name))
    tau = effective_tau_s(LAM, OMEGA0, damper, RANGE, law=law)
    result = identify_damper(damper, name, tau, (0.9 * tau, 1.1 * tau), LAM, OMEGA0, RANGE, law=law)
    assert result.success, result.message
    values = [s.value for s in result.solutions]
    assert min(abs(v / truth - 1.0) for v in values) < 1e-9
    for s in result.solutions:
        assert effective_tau_s(LAM, OMEGA0, s.damper, RANGE, law=law) == pytest.approx(
            tau, rel=1e-9
        )
        for end in s.interval:
            if end is not None:
                tau_end = effective_tau_s(
                    LAM, OMEGA0, with_parameter(damper, name, end), RANGE, law=law
                )
                assert min(abs(tau_end / (0.9 * tau) - 1), abs(tau_end / (1.1 * tau) - 1)) < 1e-9
    mine = min(result.solutions, key=lambda s: abs(s.value - truth))
    lo, hi = mine.interval
    assert (lo is None or lo <= truth) and (hi is None or truth <= hi)
    assert parameter_values_at_tau(damper, name, tau, LAM, OMEGA0, RANGE, law=law) == pytest.approx(
        tuple(values), rel=1e-12
    )


def test_kappa1_has_two_branches_and_a_shortest_tau() -> None:
    """τ(κ₁) = (K/ε)(G/κ₁ + A₀κ₁): weak and strong friction give the same τ on either side of
    κ₁* = √(G/A₀); τ below τ_min is unreachable, but an interval of τ reaching above τ_min
    still has a confidence set, one interval around κ₁*."""
    damper = flywheel_damper(0.02, 0.008, 2e-5, AXIS)
    base = identify_damper(damper, "kappa1_per_s", 8 * DAY, (7 * DAY, 9 * DAY), LAM, OMEGA0, RANGE)
    assert base.optimum is not None
    tau_min = base.tau_reachable_s[0]
    at_optimum = effective_tau_s(
        LAM, OMEGA0, with_parameter(damper, "kappa1_per_s", base.optimum), RANGE
    )
    assert at_optimum == pytest.approx(tau_min, rel=1e-12)
    for factor in (0.9, 1.1):
        nearby = with_parameter(damper, "kappa1_per_s", base.optimum * factor)
        assert effective_tau_s(LAM, OMEGA0, nearby, RANGE) > tau_min
    two = identify_damper(
        damper, "kappa1_per_s", 1.5 * tau_min, (1.4 * tau_min, 1.6 * tau_min), LAM, OMEGA0, RANGE
    )
    assert [s.branch for s in two.solutions] == ["below-optimum", "above-optimum"]
    assert two.solutions[0].value < base.optimum < two.solutions[1].value
    assert len(two.confidence_set) == 2
    assert "two values of κ₁" in two.message
    merged = identify_damper(
        damper, "kappa1_per_s", 1.5 * tau_min, (0.5 * tau_min, 1.6 * tau_min), LAM, OMEGA0, RANGE
    )
    assert len(merged.confidence_set) == 1
    assert merged.solutions[0].interval == merged.solutions[1].interval
    none = identify_damper(
        damper, "kappa1_per_s", 0.9 * tau_min, (0.8 * tau_min, 1.2 * tau_min), LAM, OMEGA0, RANGE
    )
    assert not none.success and none.solutions == ()
    assert "shorter than the shortest decay time" in none.message
    (piece,) = none.confidence_set
    assert piece[0] is not None and piece[1] is not None
    assert piece[0] < base.optimum < piece[1]
    hopeless = identify_damper(
        damper, "kappa1_per_s", 0.9 * tau_min, (0.8 * tau_min, 0.95 * tau_min), LAM, OMEGA0, RANGE
    )
    assert hopeless.confidence_set == ()


def test_kappa2_above_its_value_at_zero_has_one_solution() -> None:
    damper = flywheel_damper(0.02, 0.008, 2e-5, AXIS)
    at_zero = effective_tau_s(LAM, OMEGA0, with_parameter(damper, "kappa2_per_s2", 0.0), RANGE)
    one = identify_damper(
        damper, "kappa2_per_s2", 1.2 * at_zero, (1.1 * at_zero, 1.3 * at_zero), LAM, OMEGA0, RANGE
    )
    assert one.success and len(one.solutions) == 1
    assert one.solutions[0].branch == "above-optimum"
    # the lower end of τ below τ(0): the set reaches κ₂ = 0 (an open end, None)
    wide = identify_damper(
        damper, "kappa2_per_s2", 1.2 * at_zero, (0.99 * at_zero, 1.3 * at_zero), LAM, OMEGA0, RANGE
    )
    assert wide.confidence_set[0][0] is None


def test_flywheel_needing_j_over_a_of_one_is_unreachable() -> None:
    damper = flywheel_damper(0.02, 0.008, 0.0, AXIS)
    at_one = effective_tau_s(LAM, OMEGA0, with_parameter(damper, "j_over_a", 0.999999), RANGE)
    result = identify_damper(
        damper, "j_over_a", 0.5 * at_one, (0.4 * at_one, 2 * at_one), LAM, OMEGA0, RANGE
    )
    assert not result.success and "J/A < 1" in result.message
    assert result.confidence_set[0][1] is None  # the set reaches J/A → 1
    open_interval = identify_damper(
        damper, "j_over_a", 4 * at_one, (None, None), LAM, OMEGA0, RANGE
    )
    assert open_interval.success and open_interval.confidence_set == ((None, None),)


def test_fluid_interval_open_above_reaches_zero_damping() -> None:
    tau = 8 * DAY
    result = identify_damper(
        fluid_damper(1.0), "r22_plus_r33_over_a_s", tau, (6 * DAY, None), LAM, OMEGA0, RANGE
    )
    ((lo, hi),) = result.confidence_set
    assert lo is None and hi is not None
    assert result.solutions[0].value < hi


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"free_parameter": "kappa1_per_s", "damper": fluid_damper(1.0)}, "free_parameter"),
        ({"free_parameter": "mass"}, "free_parameter"),
        ({"tau_s": math.inf}, "tau_s"),
        ({"tau_s": -1.0}, "tau_s"),
        ({"tau_interval_s": (9 * DAY, 10 * DAY)}, "tau_interval_s"),
        ({"tau_interval_s": (1 * DAY,)}, "tau_interval_s"),
        ({"omega_range_rad_s": (0.0, 0.4 * DEG)}, "omega_range_rad_s"),
        ({"omega_range_rad_s": (0.4 * DEG, 0.1 * DEG)}, "omega_range_rad_s"),
        ({"omega_range_rad_s": (0.1 * DEG, 10.0 * DEG)}, "omega_range_rad_s"),
        ({"lam": 1.5}, "lam"),
        ({"law": "exact"}, "law"),
        ({"damper": flywheel_damper(0.0, 0.008, 0.0, AXIS)}, "j_over_a"),
        (
            {"damper": flywheel_damper(0.02, 0.0, 0.0, AXIS), "free_parameter": "j_over_a"},
            "kappa1_per_s",
        ),
        ({"damper": flywheel_damper(0.02, 0.008, 0.0, (1.0, 0.0, 0.0))}, "axis"),
    ],
)
def test_bad_identification_inputs_are_rejected(kwargs: dict[str, object], field: str) -> None:
    args: dict[str, object] = {
        "damper": flywheel_damper(0.02, 0.008, 2e-5, AXIS),
        "free_parameter": "kappa2_per_s2",
        "tau_s": 8 * DAY,
        "tau_interval_s": (7 * DAY, 9 * DAY),
        "lam": LAM,
        "omega0_rad_s": OMEGA0,
        "omega_range_rad_s": RANGE,
    }
    args.update(kwargs)
    law = args.pop("law", "exact-average")
    with pytest.raises(ParameterValueError) as info:
        identify_damper(**args, law=law)  # type: ignore[arg-type]
    assert info.value.field == field


def test_effective_tau_of_a_damper_without_dissipation_is_infinite() -> None:
    assert effective_tau_s(LAM, OMEGA0, fluid_damper(0.0), RANGE) == math.inf
    assert effective_tau_s(LAM, OMEGA0, flywheel_damper(0.02, 0.0, 0.0, AXIS), RANGE) == math.inf
    assert np.isfinite(effective_tau_s(LAM, OMEGA0, flywheel_damper(0.02, 1e-3, 0.0, AXIS), RANGE))
