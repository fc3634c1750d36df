"""``POST /orientation/simulate`` with the flywheel damper and an external moment about Ox₁: the
closed forms of the moment alone, the damper's and the moment's rates adding, the energy
bookkeeping h + E_d − W, the report, and no moment as the moment-free run."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient

from orientation_bodies import FLYWHEEL, simulation_report_with_moment

API = "/api/v1/orientation"
#: J/A = 0: the flywheel is decoupled, the carrier a rigid body.
DECOUPLED = {**FLYWHEEL, "j_over_a": 0.0}
RUN: dict[str, Any] = {
    "lambda": 0.056,
    "omega0_deg_s": 0.067,
    "omega_initial_deg_s": 0.45,
    "damper": FLYWHEEL,
}


def _ok(client: TestClient, body: dict[str, Any], **params: Any) -> dict[str, Any]:
    r = client.post(f"{API}/simulate", json=body, params=params)
    assert r.status_code == 200, r.text
    out: dict[str, Any] = r.json()
    return out


def test_constant_moment_alone_makes_omega1_grow_linearly(client: TestClient) -> None:
    # M_c/A = 0.02 deg/s per day on the decoupled flywheel: ω̇₁ = M_c/A exactly.
    body = {**RUN, "duration_days": 3.0, "n_points": 31, "damper": DECOUPLED}
    body["external_moment"] = {"constant_deg_s_per_day": 0.02}
    out = _ok(client, body, figures="true")
    assert out["damper_type"] == "flywheel" and out["success"]
    # (3.4) has no moment term: the closed-form series is (2.9) with cos²β₀ ≈ 1
    names = {t["name"] for t in out["figures"]["omega"]["data"]}
    assert "closed form (2.9), cos²β₀ ≈ 1" in names
    line = 0.45 + 0.02 * np.array(out["t_days"])
    np.testing.assert_allclose(out["omega1_deg_s"], line, rtol=1e-9)
    np.testing.assert_allclose(out["averaged_deg_s"], line, rtol=1e-9)
    np.testing.assert_allclose(out["closed_form_deg_s"], line, rtol=1e-9)
    assert out["omega1_deg_s"][-1] == pytest.approx(0.51, rel=1e-9)
    assert out["invariant_drift"] < 1e-8


def test_linear_moment_alone_decays_exponentially_with_tau_one_over_k(
    client: TestClient,
) -> None:
    # −kω₁ with k/A = 0.1/day: Ω = Ω₀e^(−t/τ), τ = 10 days.
    body = {**RUN, "duration_days": 3.0, "n_points": 31, "damper": DECOUPLED}
    body["external_moment"] = {"linear_per_day": 0.1}
    out = _ok(client, body)
    expected = 0.45 * np.exp(-0.1 * np.array(out["t_days"]))
    np.testing.assert_allclose(out["omega1_deg_s"], expected, rtol=1e-9)
    assert out["fitted_tau_days"] == pytest.approx(10.0, rel=1e-6)
    assert out["invariant_drift"] < 1e-8


def test_damper_and_linear_moment_add_their_rates(client: TestClient) -> None:
    # The paper-like flywheel (ε = 0.043) alone and with k/A = 0.05/day: the fitted rates add
    # within O(ε), and the trend follows (2.9) with ⟨m₁⟩ = −(k/A)Ω within O(ε).
    body = {**RUN, "duration_days": 4.0, "n_points": 41}
    alone = _ok(client, body)
    both = _ok(client, {**body, "external_moment": {"linear_per_day": 0.05}})
    tau_d, tau = alone["fitted_tau_days"], both["fitted_tau_days"]
    assert tau < tau_d
    assert abs(tau * (1.0 / tau_d + 0.05) - 1.0) < FLYWHEEL["j_over_a"]
    assert both["max_relative_deviation"] < FLYWHEEL["j_over_a"]
    assert both["tau_exponential_days"] is None
    assert both["invariant_drift"] < 1e-8
    assert both["omega1_deg_s"][-1] < alone["omega1_deg_s"][-1]


def test_no_moment_equals_the_moment_free_run(client: TestClient) -> None:
    body = {**RUN, "duration_days": 1.0, "n_points": 21}
    plain = _ok(client, body)
    zero = _ok(client, {**body, "external_moment": {"linear_per_day": 0.0}})
    for name in ("omega1_deg_s", "beta_deg", "averaged_deg_s", "closed_form_deg_s"):
        assert zero[name] == plain[name]
    assert (zero["nfev"], zero["invariant_drift"]) == (plain["nfev"], plain["invariant_drift"])


def test_simulation_report_lists_the_flywheel_and_the_moment(client: TestClient) -> None:
    page = simulation_report_with_moment(client, RUN)
    assert "an external moment about Ox₁" in page
    assert "k/A of −kω₁ (1/day)" in page
    assert "closed form (2.9) at the end (deg/s)" in page


def test_negative_linear_moment_is_refused_naming_the_field(client: TestClient) -> None:
    body = {**RUN, "duration_days": 1.0, "external_moment": {"linear_per_day": -0.1}}
    r = client.post(f"{API}/simulate", json=body)
    assert r.status_code == 422, r.text
    assert r.json()["field"] == "external_moment.linear_per_day"
