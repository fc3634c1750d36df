"""External moments about the longitudinal axis: the ⟨m₁⟩ term of (2.9) through the API."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient

from orientation_bodies import FLYWHEEL

API = "/api/v1/orientation"
PAPER = {"lambda": 0.056, "omega0_deg_s": 0.067}
NO_DAMPING = {"type": "fluid", "r22_plus_r33_over_a": 0.0}
FLUID = {"type": "fluid", "r22_plus_r33_over_a": 2.0}
RUN = {**PAPER, "omega_initial_deg_s": 0.45, "duration_days": 10.0, "n_points": 101}


def _post(client: TestClient, path: str, body: dict[str, Any]) -> dict[str, Any]:
    r = client.post(f"{API}/{path}", json=body)
    assert r.status_code == 200, r.text
    answer: dict[str, Any] = r.json()
    return answer


@pytest.mark.parametrize("tau_days", [5.9, 10.0])
def test_the_moments_that_alone_would_give_the_observed_tau(
    client: TestClient, tau_days: float
) -> None:
    # §4: τ of 5.9–10 days over intervals of about 10 days from Ω₀ ≈ 0.45 deg/s.
    out = _post(
        client,
        "required-moments",
        {"tau_days": tau_days, "omega_initial_deg_s": 0.45, "interval_days": 10.0, "a_kg_m2": 1e6},
    )
    assert out["linear_per_day"] == pytest.approx(1.0 / tau_days, rel=1e-12)
    expected = -0.45 * (1.0 - math.exp(-10.0 / tau_days)) / 10.0
    assert out["constant_deg_s_per_day"] == pytest.approx(expected, rel=1e-12)
    assert out["linear_n_m_s"] == pytest.approx(1e6 / (tau_days * 86400.0), rel=1e-12)
    assert out["constant_n_m"] == pytest.approx(
        1e6 * expected * math.pi / 180.0 / 86400.0, rel=1e-12
    )


@pytest.mark.parametrize("law", ["exact-average", "closed-form"])
def test_a_linear_moment_alone_is_the_exponential_law_with_tau_one_over_k(
    client: TestClient, law: str
) -> None:
    tau = 8.5
    out = _post(
        client,
        "decay-law",
        {**RUN, "damper": NO_DAMPING, "law": law, "external_moment": {"linear_per_day": 1 / tau}},
    )
    t = np.asarray(out["t_days"])
    np.testing.assert_allclose(out["omega_deg_s"], 0.45 * np.exp(-t / tau), rtol=1e-8)
    np.testing.assert_allclose(out["tau_days_local"], tau, rtol=1e-9)


def test_the_constant_moment_of_required_moments_reproduces_the_interval(
    client: TestClient,
) -> None:
    tau = 5.9
    need = _post(
        client,
        "required-moments",
        {"tau_days": tau, "omega_initial_deg_s": 0.45, "interval_days": 10.0},
    )
    moment = {"constant_deg_s_per_day": need["constant_deg_s_per_day"]}
    out = _post(client, "decay-law", {**RUN, "damper": NO_DAMPING, "external_moment": moment})
    t = np.asarray(out["t_days"])
    # A constant moment brakes linearly and takes Ω₀ to Ω₀e^(−T/τ) at the end of the interval.
    np.testing.assert_allclose(
        out["omega_deg_s"], 0.45 + need["constant_deg_s_per_day"] * t, rtol=1e-9, atol=1e-12
    )
    assert out["omega_deg_s"][-1] == pytest.approx(0.45 * math.exp(-10.0 / tau), rel=1e-9)


def test_the_fluid_closed_form_with_a_linear_moment_adds_the_rates(client: TestClient) -> None:
    k = 0.05  # 1/day
    out = _post(
        client,
        "decay-law",
        {**RUN, "damper": FLUID, "law": "closed-form", "external_moment": {"linear_per_day": k}},
    )
    rate = out["fluid"]["eps_alpha_per_s"] * 86400.0 + k  # (3.1) with εα + K, per day
    t = np.asarray(out["t_days"])
    np.testing.assert_allclose(out["omega_deg_s"], 0.45 * np.exp(-rate * t), rtol=1e-9)
    plain = _post(client, "decay-law", {**RUN, "damper": FLUID, "law": "closed-form"})
    assert out["omega_deg_s"][-1] < plain["omega_deg_s"][-1]


def test_a_spin_up_moment_with_the_flywheel_is_integrated_by_the_exact_average(
    client: TestClient,
) -> None:
    # A constant moment that outweighs the damper: |Ω| grows instead of falling.
    out = _post(
        client,
        "decay-law",
        {**RUN, "damper": FLYWHEEL, "external_moment": {"constant_deg_s_per_day": 0.05}},
    )
    assert out["omega_deg_s"][-1] > out["omega_deg_s"][0]


@pytest.mark.parametrize(
    ("path", "body", "field"),
    [
        ("decay-law", {**RUN, "damper": FLYWHEEL, "law": "closed-form",
                       "external_moment": {"linear_per_day": 0.1}}, "external_moment"),
        ("decay-law", {**RUN, "damper": FLUID, "external_moment": {"linear_per_day": -0.1}},
         "external_moment.linear_per_day"),
        ("decay-law", {**RUN, "damper": FLUID, "external_moment": {"constant_deg_s_per_day": 1e4}},
         "external_moment.constant_deg_s_per_day"),
        ("decay-law", {**RUN, "damper": FLUID, "external_moment": {"k": 1}}, "external_moment.k"),
        ("required-moments", {"tau_days": 0, "omega_initial_deg_s": 0.45, "interval_days": 1},
         "tau_days"),
        ("required-moments", {"tau_days": 5, "omega_initial_deg_s": 0.0, "interval_days": 1},
         "omega_initial_deg_s"),
        ("required-moments", {"tau_days": 5, "omega_initial_deg_s": 0.4, "interval_days": -1},
         "interval_days"),
        ("required-moments", {"tau_days": 5, "omega_initial_deg_s": 0.4, "interval_days": 1,
                              "a_kg_m2": 0}, "a_kg_m2"),
    ],
)  # fmt: skip
def test_bad_moments_are_refused_naming_the_field(
    client: TestClient, path: str, body: dict[str, Any], field: str
) -> None:
    r = client.post(f"{API}/{path}", json=body)
    assert r.status_code == 422, r.text
    assert r.json()["field"] == field
