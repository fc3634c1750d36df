"""The fit report's re-spin plan takes the planner's inputs from the query: horizon,
confidence and the rate a spin-up restores (as the dashboard's planner sends them)."""

from __future__ import annotations

import re

from fastapi.testclient import TestClient


def test_the_report_plans_with_the_restored_rate_asked(client: TestClient) -> None:
    dataset = client.post("/api/v1/datasets/examples/salyut7").json()["id"]
    fit = client.post(f"/api/v1/datasets/{dataset}/fits", json={}).json()
    url = f"/api/v1/datasets/{dataset}/fits/{fit['id']}/report.html?respin=true&horizon_days=30"
    plan = client.post(
        "/api/v1/planning/respin",
        json={"dataset_id": dataset, "fit_id": fit["id"], "horizon_days": 30,
              "omega_restored_deg_s": 0.4},
    ).json()  # fmt: skip
    html = client.get(f"{url}&omega_restored_deg_s=0.4").text
    rows = re.findall(r"<tr><td>(\d{4}-\d{2}-\d{2})</td>(.*?)</tr>", html)
    assert [date for date, _ in rows] == [e["date"][:10] for e in plan["schedule"]]
    assert all("<td>0.4</td>" in cells for _, cells in rows)
    default = client.get(url).text
    assert "<td>0.4</td>" not in default
    bad = client.get(f"{url}&omega_restored_deg_s=-1")
    assert bad.status_code == 422 and bad.json()["field"].endswith("omega_restored_deg_s")
