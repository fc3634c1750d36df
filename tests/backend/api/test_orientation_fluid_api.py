"""``POST /orientation/simulate`` with the viscous-fluid damper m = Rω̈ + ω×(Rω̇) of §3, example 1,
and with an external moment about Ox₁: the full equations against the averaged law (3.1), the
energy bookkeeping, R = 0 as the undamped body, and the closed forms of the moment alone."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient

from orientation_bodies import simulation_report_with_moment

API = "/api/v1/orientation"
LAM = 0.056
OMEGA0 = math.radians(0.067)
TAU_DAYS = 8.5
# The cavity whose (3.1) has 1/(εα) = 8.5 days, the paper's mean τ (the physics tests' tensor):
# (R₂₂ + R₃₃)/A = (4 − 3λ)/(2ω₀²(1 − λ)τ) ≈ 2.02 s, with off-diagonal entries and R₂₂ ≠ R₃₃.
R_SUM = (4.0 - 3.0 * LAM) / (2.0 * OMEGA0**2 * (1.0 - LAM) * TAU_DAYS * 86400.0)
R_FULL = [0.4 * R_SUM, 0.6 * R_SUM, 0.4 * R_SUM, 0.1 * R_SUM, -0.05 * R_SUM, 0.05 * R_SUM]
RUN: dict[str, Any] = {
    "lambda": LAM,
    "omega0_deg_s": 0.067,
    "omega_initial_deg_s": 0.45,
    "damper": {"type": "fluid", "r_over_a_s": R_FULL},
}


def _ok(client: TestClient, body: dict[str, Any], **params: Any) -> dict[str, Any]:
    r = client.post(f"{API}/simulate", json=body, params=params)
    assert r.status_code == 200, r.text
    out: dict[str, Any] = r.json()
    return out


def _at(out: dict[str, Any], name: str, t_days: float) -> float:
    t = np.array(out["t_days"])
    i = int(np.argmin(np.abs(t - t_days)))
    assert t[i] == pytest.approx(t_days, abs=1e-9)
    return float(out[name][i])


def test_full_tensor_follows_the_averaged_law_3_1_within_order_epsilon(
    client: TestClient,
) -> None:
    # 4 days, half a decay time; ε = ((R₂₂ + R₃₃)/A)·P₀ ≈ 0.016. The independent check values of
    # the exact average: 0.400459 and 0.281915 deg/s at days 1 and 4.
    out = _ok(client, {**RUN, "duration_days": 4.0, "n_points": 401}, figures="true")
    assert out["damper_type"] == "fluid" and out["success"] and out["warnings"] == []
    assert _at(out, "averaged_deg_s", 1.0) == pytest.approx(0.400459, abs=1e-6)
    assert _at(out, "averaged_deg_s", 4.0) == pytest.approx(0.281915, abs=1e-6)
    assert _at(out, "omega1_trend_deg_s", 1.0) == pytest.approx(0.400459, rel=5e-4)
    # measured 1.3e-4: the full tensor's R₁₂, R₁₃ make the deviation O(ε), not O(ε²)
    assert 1e-6 < out["max_relative_deviation"] < 5e-4
    assert out["tau_exponential_days"] == pytest.approx(TAU_DAYS, rel=1e-12)
    assert out["fitted_tau_days"] == pytest.approx(out["fitted_tau_averaged_days"], rel=2e-3)
    assert out["invariant_drift"] < 1e-8
    assert out["synchronous_limit_days"] > 4.0
    names = {t["name"] for t in out["figures"]["omega"]["data"]}
    assert "closed form (3.1), cos²β₀ ≈ 1" in names


def test_the_averaged_law_sees_only_r22_plus_r33_of_the_tensor(client: TestClient) -> None:
    # Two tensors with the same R₂₂ + R₃₃: one averaged law, two full solutions.
    body = {**RUN, "duration_days": 2.0, "n_points": 21}
    full = _ok(client, body)
    diagonal = [0.0, 0.5 * R_SUM, 0.5 * R_SUM, 0.0, 0.0, 0.0]
    diag = _ok(client, {**body, "damper": {"type": "fluid", "r_over_a_s": diagonal}})
    assert full["averaged_deg_s"] == diag["averaged_deg_s"]
    assert full["omega1_deg_s"] != diag["omega1_deg_s"]
    decay = client.post(
        f"{API}/decay-law",
        json={**body, "damper": {"type": "fluid", "r22_plus_r33_over_a": R_SUM}},
    ).json()
    assert decay["omega_deg_s"][-1] == pytest.approx(full["averaged_deg_s"][-1], rel=1e-9)


def test_zero_tensor_is_the_undamped_body(client: TestClient) -> None:
    # R = 0 against the flywheel with J = 0 (decoupled): the same rigid body, sample by sample
    # to the integration tolerance (the two kernels differ only in their extra states).
    body = {**RUN, "duration_days": 1.0, "n_points": 101, "epsilon_b_over_c": 0.02}
    fluid = _ok(client, {**body, "damper": {"type": "fluid", "r_over_a_s": [0.0] * 6}})
    flywheel = {"type": "flywheel", "j_over_a": 0.0, "kappa1_per_s": 0.01, "kappa2_per_s2": 0.0,
                "axis": [0.0, 1.0, 0.0]}  # fmt: skip
    rigid = _ok(client, {**body, "damper": flywheel})
    for name in ("omega1_deg_s", "beta_deg", "delta_deg", "orientation_error_deg"):
        np.testing.assert_allclose(fluid[name], rigid[name], rtol=1e-7, atol=1e-7)
    assert fluid["averaged_deg_s"] == [0.45] * 101
    assert fluid["invariant_drift"] < 1e-9


def test_constant_moment_alone_makes_omega1_grow_linearly(client: TestClient) -> None:
    # No damper, M_c/A = 0.02 deg/s per day: for a symmetric body ω̇₁ = M_c/A exactly.
    body = {**RUN, "duration_days": 3.0, "n_points": 31}
    body["damper"] = {"type": "fluid", "r_over_a_s": [0.0] * 6}
    body["external_moment"] = {"constant_deg_s_per_day": 0.02}
    out = _ok(client, body)
    line = 0.45 + 0.02 * np.array(out["t_days"])
    np.testing.assert_allclose(out["omega1_deg_s"], line, rtol=1e-9)
    np.testing.assert_allclose(out["averaged_deg_s"], line, rtol=1e-12)
    np.testing.assert_allclose(out["closed_form_deg_s"], line, rtol=1e-12)
    assert _at(out, "omega1_deg_s", 3.0) == pytest.approx(0.51, rel=1e-9)
    # the moment's work is booked: h₀ + E_d − W stays constant
    assert out["invariant_drift"] < 1e-8


def test_linear_moment_alone_decays_exponentially_with_tau_one_over_k(
    client: TestClient,
) -> None:
    # −kω₁ with k/A = 0.1/day: Ω = Ω₀e^(−t/τ), τ = 10 days, from the full equations.
    body = {**RUN, "duration_days": 3.0, "n_points": 31}
    body["damper"] = {"type": "fluid", "r_over_a_s": [0.0] * 6}
    body["external_moment"] = {"linear_per_day": 0.1}
    out = _ok(client, body)
    expected = 0.45 * np.exp(-0.1 * np.array(out["t_days"]))
    np.testing.assert_allclose(out["omega1_deg_s"], expected, rtol=1e-9)
    assert out["tau_exponential_days"] == pytest.approx(10.0, rel=1e-12)
    assert out["fitted_tau_days"] == pytest.approx(10.0, rel=1e-6)
    assert all(t == pytest.approx(10.0, rel=1e-9) for t in out["tau_local_days"])


def test_damper_and_linear_moment_add_their_rates(client: TestClient) -> None:
    # (3.1) with −kω₁: τ = 1/(εα + k/A) = 1/(1/8.5 + 1/20) days = 5.964912 days.
    body = {
        **RUN,
        "duration_days": 2.0,
        "n_points": 21,
        "external_moment": {"linear_per_day": 0.05},
    }
    out = _ok(client, body)
    assert out["tau_exponential_days"] == pytest.approx(1.0 / (1.0 / 8.5 + 0.05), rel=1e-12)
    assert out["max_relative_deviation"] < 5e-4
    assert out["invariant_drift"] < 1e-8


def test_simulation_report_lists_the_tensor_and_the_moment(client: TestClient) -> None:
    page = simulation_report_with_moment(client, RUN)
    assert "[R₁₁, R₂₂, R₃₃, R₁₂, R₁₃, R₂₃]/A (s)" in page
    assert "viscous-fluid damper" in page
    assert "k/A of −kω₁ (1/day)" in page


def test_fluid_simulation_is_priced_by_its_spin(client: TestClient) -> None:
    # No fast mode to bound the step (the moment is reduced to first order in R), but the spin
    # does: 40,000 deg/s for 0.12 days is refused before it runs.
    body = {**RUN, "lambda": 5e-6, "omega_initial_deg_s": 40000, "duration_days": 0.12,
            "rtol": 1e-12}  # fmt: skip
    r = client.post(f"{API}/simulate", json=body)
    assert r.status_code == 422, r.text
    assert r.json()["limit"] == "sync_time_budget_s"
    assert r.json()["job_kind"] == "satellite-simulation"
