"""Reports and replay of orientation results: the embedded inputs recompute the route's answer."""

from __future__ import annotations

import json
import re
from typing import Any

import plotly.graph_objects as go
import pytest
from fastapi.testclient import TestClient

from orientation_bodies import FLYWHEEL

API = "/api/v1/orientation"
RUN = {
    "lambda": 0.056,
    "omega0_deg_s": 0.067,
    "omega_initial_deg_s": 0.45,
    "duration_days": 2.0,
    "damper": FLYWHEEL,
    "n_points": 401,
}
FLUID_LAW = {
    **RUN,
    "duration_days": 10.0,
    "damper": {"type": "fluid", "r22_plus_r33_over_a": 2.0},
    "law": "exact-average",
}


def _replay_json(html: str) -> dict[str, Any]:
    match = re.search(
        r'<script type="application/json" id="spinlab-replay">(.*?)</script>', html, re.S
    )
    assert match is not None
    loaded: dict[str, Any] = json.loads(match.group(1))
    return loaded


def _figures(html: str) -> list[dict[str, Any]]:
    blocks = re.findall(r"<script type='application/json' data-figure='[^']+'>(.*?)</script>", html)
    return [json.loads(b) for b in blocks]


def _assert_self_contained(html: str) -> None:
    assert "plotly.js v4" in html  # inlined, not fetched
    assert not re.search(r"<script[^>]+src=", html)
    assert not re.search(r"<link[^>]+href=\"?https?:", html)


def test_simulation_report_is_self_contained_and_replays_to_the_same_result(
    client: TestClient,
) -> None:
    direct = client.post(f"{API}/simulate", json=RUN)
    assert direct.status_code == 200
    r = client.post(f"{API}/simulate/report.html", json=RUN, params={"download": "true"})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("text/html")
    assert r.headers["content-disposition"].startswith("attachment;")
    assert "script-src 'sha256-" in r.headers["content-security-policy"]
    html = r.text
    _assert_self_contained(html)
    for text in ("λ = A/C", "ω₀, orbital rate (deg/s)", "κ₁ = g₁/J (1/s)", "duration (days)"):
        assert text in html
    figures = _figures(html)
    assert [f["layout"]["meta"]["figure"] for f in figures] == [
        "omega",
        "orientation_error",
        "residuals",
        "beta0",
    ]
    for fig in figures:
        go.Figure(fig)

    payload = _replay_json(html)
    assert payload["kind"] == "orientation-simulation"
    assert payload["inputs"]["lambda"] == 0.056
    assert payload["inputs"]["damper"] == FLYWHEEL
    replayed = client.post("/api/v1/replay", json=payload)
    assert replayed.status_code == 200, replayed.text
    got, want = replayed.json()["result"], direct.json()
    # The compiled integration is deterministic: the replay equals the route's answer.
    for name in ("t_days", "omega1_deg_s", "averaged_deg_s", "orientation_error_deg"):
        assert got[name] == pytest.approx(want[name], rel=1e-12, abs=0.0), name
    assert got["fitted_tau_days"] == pytest.approx(want["fitted_tau_days"], rel=1e-9)
    assert got["invariant_drift"] == pytest.approx(want["invariant_drift"], rel=1e-6)


def test_decay_law_report_and_replay(client: TestClient) -> None:
    direct = client.post(f"{API}/decay-law", json=FLUID_LAW).json()
    r = client.post(f"{API}/decay-law/report.html", json=FLUID_LAW)
    assert r.status_code == 200, r.text
    assert r.headers["content-disposition"].startswith("inline;")
    html = r.text
    _assert_self_contained(html)
    assert "(R₂₂ + R₃₃)/A (s)" in html
    assert "τ = 1/(εα) (days)" in html
    assert [f["layout"]["meta"]["figure"] for f in _figures(html)] == ["decay", "beta0"]
    payload = _replay_json(html)
    assert payload["kind"] == "orientation-decay-law"
    got = client.post("/api/v1/replay", json=payload).json()["result"]
    assert got["omega_deg_s"] == pytest.approx(direct["omega_deg_s"], rel=1e-12)
    assert got["fluid"] == direct["fluid"]


def test_report_of_a_bad_body_is_the_same_422_as_the_route(client: TestClient) -> None:
    fluid = {**RUN, "damper": {"type": "fluid", "r22_plus_r33_over_a": 2.0}}
    r = client.post(f"{API}/simulate/report.html", json=fluid)
    assert r.status_code == 422
    assert r.json()["field"] == "damper.r_over_a_s"


def test_replay_names_the_bad_input(client: TestClient) -> None:
    payload = {"kind": "orientation-simulation", "inputs": {**RUN, "lambda": 2.0}}
    r = client.post("/api/v1/replay", json=payload)
    assert r.status_code == 422
    assert r.json()["field"] == "inputs.lambda"
    # The closed form (3.1) keeps the synchronous limit (the exact average crosses it).
    payload = {
        "kind": "orientation-decay-law",
        "inputs": {**FLUID_LAW, "duration_days": 40.0, "law": "closed-form"},
    }
    r = client.post("/api/v1/replay", json=payload)
    assert r.status_code == 422
    assert r.json()["field"] == "inputs.duration_days"
    assert r.json()["detail"].startswith("inputs.duration_days: beyond the synchronous limit")


MOMENTS = {"tau_days": 5.9, "omega_initial_deg_s": 0.45, "interval_days": 10.0, "a_kg_m2": 2e5}


def test_required_moments_report_gives_both_moments_and_replays(client: TestClient) -> None:
    direct = client.post(f"{API}/required-moments", json=MOMENTS).json()
    r = client.post(f"{API}/required-moments/report.html", json=MOMENTS)
    assert r.status_code == 200, r.text
    html = r.text
    _assert_self_contained(html)
    # §4's numbers for τ = 5.9 d over 10 d from 0.45 deg/s: k/A = 0.1695 1/day, M_c/A =
    # −0.03674 deg/s per day, and the line strays 0.07491 deg/s from the exponential.
    for text in ("0.1695 1/day", "−0.03674 deg/s per day", "0.07491", "N·m·s", "N·m"):
        assert text in html, text
    assert [f["layout"]["meta"]["figure"] for f in _figures(html)] == ["required-moments"]
    payload = _replay_json(html)
    assert payload == {"kind": "orientation-required-moments", "inputs": MOMENTS}
    got = client.post("/api/v1/replay", json=payload).json()["result"]
    assert got == {k: v for k, v in direct.items() if k != "figures"}


def test_required_moments_report_without_a_says_so(client: TestClient) -> None:
    body = {k: v for k, v in MOMENTS.items() if k != "a_kg_m2"}
    html = client.post(f"{API}/required-moments/report.html", json=body).text
    assert "per unit axial moment of inertia only" in html
    assert "N·m·s" not in html


def test_required_moments_report_of_a_bad_body_names_the_field(client: TestClient) -> None:
    r = client.post(f"{API}/required-moments/report.html", json={**MOMENTS, "tau_days": -1})
    assert r.status_code == 422
    assert r.json()["field"] == "tau_days"
    payload = {"kind": "orientation-required-moments", "inputs": {**MOMENTS, "interval_days": 0}}
    r = client.post("/api/v1/replay", json=payload)
    assert r.status_code == 422
    assert r.json()["field"] == "inputs.interval_days"
