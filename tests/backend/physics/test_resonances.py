"""Resonances of conditions (2.6) and (2.7), solved with β₀(Ω) kept exact."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from spinlab.parameter_checks import ParameterValueError
from spinlab.physics.conical_precession import existence_limit_rad_s
from spinlab.physics.resonances import (
    condition_26,
    condition_27,
    largest_resonance,
    resonances,
)

OMEGA0 = math.radians(0.067)


def _brute_force_roots_27(lam: float, l: int, n: int = 20001) -> list[float]:
    """Sign changes of condition (2.7) on a fine grid, refined by brentq."""
    limit = existence_limit_rad_s(lam, OMEGA0)
    grid = np.linspace(1e-6 * limit, (1 - 1e-9) * limit, n)
    vals = np.array([condition_27(lam, OMEGA0, w, l) for w in grid])
    roots = []
    for i in np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]:
        roots.append(brentq(lambda w: condition_27(lam, OMEGA0, w, l), grid[i], grid[i + 1]))
    return roots


@pytest.mark.parametrize("lam", [0.05, 0.056, 0.3, 0.7])
def test_resonances_27_match_brute_force_root_search(lam: float) -> None:
    found = resonances(lam, OMEGA0, l_max=3)
    for l in (1, 2, 3):
        ours = sorted(r.omega_rad_s for r in found if r.l == l)
        ref = _brute_force_roots_27(lam, l)
        assert len(ours) == len(ref)
        np.testing.assert_allclose(ours, ref, rtol=1e-9)


def test_resonances_27_reduce_to_natural_frequencies_for_small_beta0() -> None:
    # As λ → 0, β₀ → 0 and the quartic's roots are (lP₀/ω₀)² = 4 − 3λ and 3(1 − λ).
    lam = 1e-4
    found = resonances(lam, OMEGA0, l_max=2)
    p0 = sorted(r.p0_rad_s / OMEGA0 for r in found if r.l == 1)
    np.testing.assert_allclose(p0, [math.sqrt(3 * (1 - lam)), math.sqrt(4 - 3 * lam)], rtol=1e-6)
    p0_l2 = sorted(r.p0_rad_s / OMEGA0 for r in found if r.l == 2)
    np.testing.assert_allclose(
        p0_l2, [math.sqrt(3 * (1 - lam)) / 2, math.sqrt(4 - 3 * lam) / 2], rtol=1e-6
    )


def test_largest_resonance_for_lambda_005_is_p0_196_omega0() -> None:
    # Paper §3: "the largest resonant value 1.96ω₀" for λ = 0.05 — it is P₀ there (ERRATA).
    top = largest_resonance(0.05, OMEGA0)
    assert top.l == 1
    assert round(top.p0_rad_s / OMEGA0, 2) == 1.96
    assert round(top.omega_over_omega0, 2) == 1.99
    # and the Ω axis position stays below 2ω₀, as the domain 2ω₀ ≤ |Ω| of §3 needs
    assert top.omega_over_omega0 < 2.0


@pytest.mark.parametrize("lam", [0.01, 0.1, 0.25, 0.49])
def test_resonances_27_lie_below_two_omega0_for_lambda_below_half(lam: float) -> None:
    # ERRATA: for 0 < λ < 0.5 the resonances of (2.7) lie in (−2ω₀, 2ω₀).
    found = resonances(lam, OMEGA0, l_max=6)
    assert found
    assert max(r.omega_rad_s for r in found) < 2 * OMEGA0
    assert max(r.omega_rad_s for r in found) > OMEGA0


def test_resonance_values_zero_the_condition() -> None:
    for r in resonances(0.056, OMEGA0, l_max=5):
        assert abs(condition_27(0.056, OMEGA0, r.omega_rad_s, r.l)) < 1e-10
        below = condition_27(0.056, OMEGA0, r.omega_rad_s * (1 - 1e-6), r.l)
        above = condition_27(0.056, OMEGA0, r.omega_rad_s * (1 + 1e-6), r.l)
        assert below * above < 0


def test_resonances_26_zero_their_conditions() -> None:
    lam = 0.056
    found = resonances(lam, OMEGA0, l_max=2, m_max=2)
    assert any(r.kind == "commensurability" for r in found)
    for r in found:
        assert r.m is not None and (r.m > 0 or (r.m == 0 and r.l > 0))
        if r.kind == "commensurability":
            assert r.l * OMEGA0 + r.m * r.p0_rad_s == pytest.approx(0.0, abs=1e-15)
        else:
            assert abs(condition_26(lam, OMEGA0, r.omega_rad_s, r.l, r.m)) < 1e-9


def test_resonances_26_with_l_zero_are_those_of_27() -> None:
    lam = 0.056
    r26 = sorted(r.omega_rad_s for r in resonances(lam, OMEGA0, l_max=0, m_max=3))
    r27 = sorted(r.omega_rad_s for r in resonances(lam, OMEGA0, l_max=3))
    np.testing.assert_allclose(r26, r27, rtol=1e-10)


def test_resonances_26_orbital_harmonic_l1_m1() -> None:
    # (ω₀ − P₀)² hitting a natural frequency: P₀ ≈ ω₀(1 + √(4 − 3λ)) at small β₀, checked by
    # brentq on the condition itself.
    lam = 0.056
    found = [r for r in resonances(lam, OMEGA0, l_max=1, m_max=1) if r.l == -1 and r.m == 1]
    ref = []
    limit = existence_limit_rad_s(lam, OMEGA0)
    grid = np.linspace(1e-6 * limit, 0.999 * limit, 40001)
    vals = np.array([condition_26(lam, OMEGA0, w, -1, 1) for w in grid])
    for i in np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]:
        ref.append(brentq(lambda w: condition_26(lam, OMEGA0, w, -1, 1), grid[i], grid[i + 1]))
    ours = sorted(r.omega_rad_s for r in found if r.kind == "natural frequency")
    np.testing.assert_allclose(ours, sorted(ref), rtol=1e-9)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"l_max": 0}, "l_max"),
        ({"l_max": 2.5}, "l_max"),
        ({"l_max": 1, "m_max": -1}, "m_max"),
    ],
)
def test_invalid_orders_are_rejected(kwargs: dict[str, float], field: str) -> None:
    with pytest.raises(ParameterValueError) as info:
        resonances(0.05, OMEGA0, **kwargs)  # type: ignore[arg-type]
    assert info.value.field == field
