"""Stored analyses through HTTP, on SQLite and PostgreSQL: computed as the synchronous route
computes them, stored with their inputs, listed, read with figures, reported and deleted."""

from __future__ import annotations

import time
from typing import Any

import pytest
from fastapi.testclient import TestClient

ROUTE = "/api/v1/analyses"
SATELLITE = {"lambda": 0.056, "omega0_deg_s": 0.067}
FLYWHEEL = {"type": "flywheel", "j_over_a": 0.043, "kappa1_per_s": 0.02, "kappa2_per_s2": 0.0,
            "axis": [0.0, 1.0, 0.0]}  # fmt: skip
#: (kind, inputs, the synchronous route of the kind)
KINDS: list[tuple[str, dict[str, Any], str]] = [
    (
        "orientation-simulation",
        SATELLITE
        | {"omega_initial_deg_s": 0.45, "duration_days": 0.5, "n_points": 51, "damper": FLYWHEEL},
        "/api/v1/orientation/simulate",
    ),
    (
        "orientation-simulation",
        SATELLITE
        | {
            "omega_initial_deg_s": 0.45,
            "duration_days": 0.5,
            "n_points": 51,
            "damper": {"type": "fluid", "r_over_a_s": [3.0, 4.0, 5.0, 0.5, -0.2, 0.3]},
            "external_moment": {"linear_per_day": 0.05},
        },
        "/api/v1/orientation/simulate",
    ),
    (
        "decay-law",
        SATELLITE
        | {
            "omega_initial_deg_s": 0.45,
            "duration_days": 10,
            "n_points": 11,
            "damper": {"type": "fluid", "r22_plus_r33_over_a": 1.7},
        },
        "/api/v1/orientation/decay-law",
    ),
    ("coaxial-simulation", {"n_samples": 51}, "/api/v1/coaxial/simulate"),
    ("design-map", {"n_a": 4, "n_c": 3}, "/api/v1/coaxial/design-map"),
]


IDS = [k[0] + ("-fluid" if k[1].get("damper", {}).get("type") == "fluid" else "") for k in KINDS]


@pytest.mark.parametrize(("kind", "inputs", "route"), KINDS, ids=IDS)
def test_an_analysis_is_the_synchronous_answer_stored_with_its_inputs(
    storage_client: TestClient, kind: str, inputs: dict[str, Any], route: str
) -> None:
    created = storage_client.post(
        ROUTE, json={"kind": kind, "name": f"my {kind}", "inputs": inputs}
    )
    assert created.status_code == 201, created.text
    analysis = created.json()
    direct = storage_client.post(route, json=inputs).json()
    direct.pop("figures", None)
    assert analysis["result"] == direct
    assert analysis["kind"] == kind and analysis["created_by"] == "initial-admin"
    for key, value in inputs.items():
        stored = analysis["inputs"][key]
        if isinstance(value, dict):
            # the stored request is the validated one: its optional members are filled in
            stored = {k: stored[k] for k in value}
        assert stored == value
    url = f"{ROUTE}/{analysis['id']}"
    assert storage_client.get(url).json() == analysis
    with_figures = storage_client.get(f"{url}?figures=true").json()
    expected = storage_client.post(f"{route}?figures=true", json=inputs).json()["figures"]
    assert with_figures["figures"].keys() == expected.keys()
    report = storage_client.get(f"{url}/report.html")
    assert report.status_code == 200 and report.text.lstrip().lower().startswith("<!doctype")
    assert storage_client.delete(url).status_code == 204
    assert storage_client.get(url).status_code == 404
    assert storage_client.delete(url).status_code == 404


def test_analyses_are_listed_newest_first_by_kind_and_page(storage_client: TestClient) -> None:
    ids = []
    for index in range(3):
        body = {"kind": "coaxial-simulation", "name": f"c{index}", "inputs": {"n_samples": 21}}
        ids.append(storage_client.post(ROUTE, json=body).json()["id"])
    decay = KINDS[2][1]
    other = storage_client.post(ROUTE, json={"kind": "decay-law", "name": "d", "inputs": decay})
    listed = storage_client.get(ROUTE).json()
    assert listed["total"] == 4
    assert [a["id"] for a in listed["items"]] == [other.json()["id"], *reversed(ids)]
    assert "result" not in listed["items"][0]
    coaxial = storage_client.get(f"{ROUTE}?kind=coaxial-simulation&limit=2&offset=1").json()
    assert coaxial["total"] == 3
    assert [a["id"] for a in coaxial["items"]] == [ids[1], ids[0]]


def test_bad_inputs_and_work_past_the_limits_are_refused_and_store_nothing(
    client: TestClient,
) -> None:
    bad = client.post(ROUTE, json={"kind": "decay-law", "name": "x", "inputs": {"lambda": 2}})
    assert bad.status_code == 422
    assert bad.json()["field"].startswith("inputs.")
    big = client.post(ROUTE, json={"kind": "design-map", "name": "x",
                                   "inputs": {"n_a": 200, "n_c": 200}})  # fmt: skip
    assert big.status_code == 422
    assert big.json()["job_kind"] == "design-map"
    unknown = client.post(ROUTE, json={"kind": "horoscope", "name": "x", "inputs": {}})
    assert unknown.status_code == 422
    assert client.get(ROUTE).json()["total"] == 0


def test_viewers_read_analyses_and_analysts_store_them(
    client: TestClient, role_headers: dict[str, dict[str, str]]
) -> None:
    body = {"kind": "coaxial-simulation", "name": "c", "inputs": {"n_samples": 21}}
    assert client.post(ROUTE, json=body, headers=role_headers["viewer"]).status_code == 403
    created = client.post(ROUTE, json=body, headers=role_headers["analyst"])
    assert created.status_code == 201
    url = f"{ROUTE}/{created.json()['id']}"
    assert client.get(url, headers=role_headers["viewer"]).status_code == 200
    assert client.delete(url, headers=role_headers["viewer"]).status_code == 403
    assert client.delete(url, headers=role_headers["analyst"]).status_code == 204


def _wait_for_job(client: TestClient, job_id: str, timeout_s: float = 120.0) -> dict[str, Any]:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job: dict[str, Any] = client.get(f"/api/v1/jobs/{job_id}").json()
        if job["status"] in ("succeeded", "failed", "cancelled"):
            return job
        time.sleep(0.1)
    raise TimeoutError(job_id)


def test_succeeded_jobs_are_listed_with_the_analyses_and_linked(
    storage_client: TestClient,
) -> None:
    before = storage_client.post(ROUTE, json={"kind": "coaxial-simulation", "name": "before",
                                              "inputs": {"n_samples": 21}}).json()  # fmt: skip
    job_body = {"kind": "design-map", "name": "big map",
                "params": {"n_a": 3, "n_c": 2, "cells_per_chunk": 6}}  # fmt: skip
    job_id = storage_client.post("/api/v1/jobs", json=job_body).json()["id"]
    assert _wait_for_job(storage_client, job_id)["status"] == "succeeded"
    after = storage_client.post(ROUTE, json={"kind": "design-map", "name": "after",
                                             "inputs": {"n_a": 4, "n_c": 3}}).json()  # fmt: skip

    listed = storage_client.get(ROUTE).json()
    entries = listed["items"]
    assert [e["id"] for e in entries] == [after["id"], job_id, before["id"]]
    assert listed["total"] == 3
    job_entry = entries[1]
    assert job_entry["kind"] == "job:design-map" and job_entry["job_id"] == job_id
    assert job_entry["name"] == "big map" and job_entry["spinlab_version"] is None
    assert job_entry["links"] == {
        "api": f"/api/v1/jobs/{job_id}",
        "report": f"/api/v1/jobs/{job_id}/report.html",
        "dashboard": f"#/design-space/job/{job_id}",
    }
    assert entries[0]["links"]["dashboard"] == f"#/design-space/{after['id']}"
    assert entries[2]["links"]["dashboard"] is None and entries[0]["job_id"] is None
    for entry in entries:
        assert storage_client.get(entry["links"]["api"]).status_code == 200
        assert storage_client.get(entry["links"]["report"]).status_code == 200

    jobs_only = storage_client.get(f"{ROUTE}?kind=job:design-map").json()
    assert [e["id"] for e in jobs_only["items"]] == [job_id] and jobs_only["total"] == 1
    analyses_only = storage_client.get(f"{ROUTE}?jobs=false").json()
    assert {e["id"] for e in analyses_only["items"]} == {before["id"], after["id"]}
    paged = storage_client.get(f"{ROUTE}?limit=1&offset=1").json()
    assert paged["items"][0]["id"] == job_id
    assert storage_client.get(f"{ROUTE}?kind=job:horoscope").status_code == 422


def test_an_analysis_can_answer_with_its_figures_without_storing_them(
    storage_client: TestClient,
) -> None:
    kind, inputs, route = KINDS[1]
    created = storage_client.post(f"{ROUTE}?figures=true",
                                  json={"kind": kind, "name": "d", "inputs": inputs})  # fmt: skip
    assert created.status_code == 201, created.text
    expected = storage_client.post(f"{route}?figures=true", json=inputs).json()["figures"]
    assert created.json()["figures"].keys() == expected.keys()
    stored = storage_client.get(f"{ROUTE}/{created.json()['id']}").json()
    assert stored["figures"] is None and stored["result"] == created.json()["result"]
