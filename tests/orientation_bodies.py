"""Request bodies that the orientation API and report tests share, and the report they read."""

from __future__ import annotations

from typing import Any

from fastapi.testclient import TestClient

#: The flywheel damper of the paper's example in request units: J/A, κ₁ (1/s), κ₂ (1/s²), n.
FLYWHEEL: dict[str, Any] = {
    "type": "flywheel",
    "j_over_a": 0.043,
    "kappa1_per_s": 0.02,
    "kappa2_per_s2": 0.0,
    "axis": [0.0, 1.0, 0.0],
}


def simulation_report_with_moment(client: TestClient, run: dict[str, Any]) -> str:
    """``POST /orientation/simulate/report.html`` of ``run`` over half a day (21 points) with
    the linear moment k/A = 0.05 1/day; the page, after checking it came back 200."""
    body = {
        **run,
        "duration_days": 0.5,
        "n_points": 21,
        "external_moment": {"linear_per_day": 0.05},
    }
    r = client.post("/api/v1/orientation/simulate/report.html", json=body)
    assert r.status_code == 200, r.text
    return r.text
