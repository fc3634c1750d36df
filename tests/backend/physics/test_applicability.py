"""Applicability domain of the exponential law (4.1): the paper's numbers and edge cases."""

from __future__ import annotations

import math

import pytest

from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.applicability import applicability_domain, cos2_bound_rad_s
from spinlab.physics.conical_precession import beta0_rad
from spinlab.physics.resonances import condition_27


def test_salyut7_domain_is_013_to_046_deg_s() -> None:
    # §4: λ = 0.056, ω₀ = 0.067 deg/s → 0.13 deg/s ≤ |Ω| ≤ 0.46 deg/s.
    d = applicability_domain(0.056, math.radians(0.067))
    assert round(math.degrees(d.omega_min_rad_s), 2) == 0.13
    assert round(math.degrees(d.omega_max_rad_s), 2) == 0.46
    assert d.limited_by_min == "resonance l=1 (2.7)"
    assert d.limited_by_max == "cos²β₀ ≥ 0.99"
    assert not d.is_empty
    assert d.contains(math.radians(0.3)) and d.contains(math.radians(-0.3))
    assert not d.contains(math.radians(0.5)) and not d.contains(math.radians(0.1))


def test_lambda_005_upper_bound_is_77_omega0() -> None:
    # §3: for λ = 0.05 (ERRATA: not −0.05) cos²β₀ > 0.99 iff |Ω| < 7.7ω₀, and the resonances
    # end below 2ω₀.
    omega0 = math.radians(0.067)
    d = applicability_domain(0.05, omega0)
    assert d.omega_max_rad_s / omega0 == pytest.approx(7.7, rel=1e-12)
    assert d.omega_min_rad_s / omega0 < 2.0
    assert round(d.p0_at_min_rad_s / omega0, 2) == 1.96


@pytest.mark.parametrize("cos2_min", [0.9, 0.99, 0.999])
def test_upper_bound_is_where_cos2_beta0_reaches_threshold(cos2_min: float) -> None:
    lam, omega0 = 0.02, 1.1e-3
    bound = cos2_bound_rad_s(lam, omega0, cos2_min)
    assert math.cos(beta0_rad(lam, omega0, bound)) ** 2 == pytest.approx(cos2_min, rel=1e-13)


def test_lower_bound_zeroes_condition_27() -> None:
    lam, omega0 = 0.056, math.radians(0.067)
    d = applicability_domain(lam, omega0)
    assert abs(condition_27(lam, omega0, d.omega_min_rad_s, 1)) < 1e-12
    assert all(r.omega_rad_s <= d.omega_min_rad_s for r in d.resonances)


def test_domain_is_empty_for_large_lambda() -> None:
    d = applicability_domain(0.4, 1e-3)
    assert d.is_empty
    assert d.omega_min_rad_s > d.omega_max_rad_s


@pytest.mark.parametrize(
    ("args", "field"),
    [
        ((0.0, 1e-3), "lam"),
        ((1.0, 1e-3), "lam"),
        ((0.05, -1e-3), "omega0_rad_s"),
        ((0.05, math.inf), "omega0_rad_s"),
        ((0.05, 1e-3, 1.0), "cos2_min"),
        ((0.05, 1e-3, 0.0), "cos2_min"),
    ],
)
def test_impossible_inputs_name_their_parameter(args: tuple[float, ...], field: str) -> None:
    with pytest.raises(ParameterValueError) as info:
        applicability_domain(*args)
    assert info.value.field == field
    assert isinstance(info.value, ValueError)
