"""The job routes: submit, follow, read, list, cancel, resubmit; errors name the field.

The runner runs in the application (local process pool, one worker): one application per
module, so the pool starts once.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from pydantic import SecretStr

from spinlab.api.app import create_app
from spinlab.schemas.coaxial import DesignMapOut
from spinlab.schemas.orientation import OrientationSimulationOut
from spinlab.settings import Settings

TOKEN = "jobs-api-admin-token-0123456789abcdefghijkl"
HEADERS = {"Authorization": f"Bearer {TOKEN}"}
SMALL_MAP = {"kind": "design-map", "params": {"n_a": 6, "n_c": 5, "cells_per_chunk": 10}}
SATELLITE = {
    "lambda": 0.056,
    "omega0_deg_s": 0.067,
    "damper": {"type": "flywheel", "j_over_a": 0.02, "kappa1_per_s": 0.008,
               "kappa2_per_s2": 2e-5, "axis": [0.0, 0.6, 0.8]},
    "omega_initial_deg_s": 0.42,
}  # fmt: skip


def _settings(path: Path, **kw: Any) -> Settings:
    return Settings(
        database_url=f"sqlite:///{path / 'jobs.sqlite3'}",
        frontend_dist=path / "no-dist",
        admin_token=SecretStr(TOKEN),
        job_local_workers=1,
        job_poll_interval_s=0.05,
        **kw,
    )


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    app = create_app(_settings(tmp_path_factory.mktemp("jobs-api")))
    with TestClient(app, raise_server_exceptions=False, headers=HEADERS) as c:
        yield c


@pytest.fixture
def idle(tmp_path: Path) -> Iterator[TestClient]:
    """An application whose runner is off: submitted jobs stay queued."""
    app = create_app(_settings(tmp_path, job_runner=False))
    with TestClient(app, raise_server_exceptions=False, headers=HEADERS) as c:
        yield c


def wait(client: TestClient, job_id: str, timeout_s: float = 120.0) -> dict[str, Any]:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job: dict[str, Any] = client.get(f"/api/v1/jobs/{job_id}").json()
        if job["status"] in ("succeeded", "failed", "cancelled"):
            return job
        time.sleep(0.1)
    raise TimeoutError(job_id)


def test_design_map_job_runs_to_a_result(client: TestClient) -> None:
    r = client.post("/api/v1/jobs", json=SMALL_MAP)
    assert r.status_code == 202
    accepted = r.json()
    assert accepted["status"] == "queued" and accepted["kind"] == "design-map"
    assert r.headers["location"] == f"/api/v1/jobs/{accepted['id']}"
    job = wait(client, accepted["id"])
    assert job["status"] == "succeeded", job["error"]
    assert job["progress"] == {"done": 4, "total": 4}
    assert job["eta_s"] is None and job["error"] is None and job["attempts"] == 1
    assert job["created_by"]  # the name of the token that submitted it
    assert job["started_at"] <= job["finished_at"]
    result = job["result"]
    assert len(result["grid"]["metric_full"]) == 6 and len(result["grid"]["metric_full"][0]) == 5
    assert result["inputs"]["n_a"] == 6 and result["curves"] is None
    # The synchronous map's answer schema: one dashboard view renders both.
    DesignMapOut.model_validate(result)
    assert job["params"]["n_a"] == 6 and job["params"]["metric"] == "mean_theta2"
    polled = client.get(f"/api/v1/jobs/{accepted['id']}", params={"result": "false"}).json()
    assert polled["result"] is None and polled["status"] == "succeeded"
    listed = client.get("/api/v1/jobs", params={"kind": "design-map"}).json()
    assert accepted["id"] in [j["id"] for j in listed["items"]]
    assert all(j["result"] is None for j in listed["items"])
    r = client.delete(f"/api/v1/jobs/{accepted['id']}")
    assert r.status_code == 409


def test_satellite_simulation_job_runs_segment_by_segment(client: TestClient) -> None:
    body = {"kind": "satellite-simulation",
            "params": {**SATELLITE, "duration_days": 1.0, "n_points": 101}}  # fmt: skip
    job = wait(client, client.post("/api/v1/jobs", json=body).json()["id"])
    assert job["status"] == "succeeded", job["error"]
    assert job["progress"]["total"] == job["result"]["segments"] > 1
    assert job["result"]["t_days"][-1] == pytest.approx(1.0)
    assert job["result"]["fitted_tau_days"] > 0
    OrientationSimulationOut.model_validate(job["result"])


@pytest.mark.parametrize(("duration_days", "segment_revolutions"), [(5.0, 2), (2.5, 1)])
def test_satellite_simulation_job_of_whole_orbits_runs_every_segment(
    client: TestClient, duration_days: float, segment_revolutions: int
) -> None:
    # 72 and 36 orbits of 6000 s: every segment, the last included, ends on a boundary
    params = {"lambda": 0.1, "omega0_deg_s": 0.06, "omega_initial_deg_s": 0.25,
              "damper": {"type": "flywheel", "j_over_a": 0.02, "kappa1_per_s": 0.006,
                         "kappa2_per_s2": 4e-6, "axis": [0.0, 0.8, 0.6]},
              "duration_days": duration_days, "n_points": 201,
              "segment_revolutions": segment_revolutions}  # fmt: skip
    r = client.post("/api/v1/jobs", json={"kind": "satellite-simulation", "params": params})
    job = wait(client, r.json()["id"])
    assert job["status"] == "succeeded", job["error"]
    assert job["result"]["t_days"][-1] == pytest.approx(duration_days)


def test_refit_job_stores_a_fit_per_dataset(client: TestClient) -> None:
    ids = [client.post("/api/v1/datasets/examples/salyut7").json()["id"] for _ in range(2)]
    options = {"sigma_deg_s": 0.005}
    body = {"kind": "refit", "params": {"dataset_ids": ids, "options": options}}
    job = wait(client, client.post("/api/v1/jobs", json=body).json()["id"])
    assert job["status"] == "succeeded", job["error"]
    assert job["result"]["n_fitted"] == 2
    single = client.post(f"/api/v1/datasets/{ids[0]}/fits", json=options).json()
    for dataset_id, item in zip(ids, job["result"]["items"], strict=True):
        assert item["dataset_id"] == dataset_id
        # The results name datasets, not only by id.
        assert item["dataset_name"] == client.get(f"/api/v1/datasets/{dataset_id}").json()["name"]
        fits = client.get(f"/api/v1/datasets/{dataset_id}/fits").json()["items"]
        assert item["fit_id"] in [f["id"] for f in fits]
        assert item["tau_weighted_days"] == pytest.approx(
            single["summary"]["tau_weighted_days"], rel=1e-12
        )


def test_running_job_is_cancelled_within_a_second_or_two(client: TestClient) -> None:
    body = {"kind": "design-map", "params": {"n_a": 64, "n_c": 64, "cells_per_chunk": 16}}
    job_id = client.post("/api/v1/jobs", json=body).json()["id"]
    deadline = time.monotonic() + 60
    while client.get(f"/api/v1/jobs/{job_id}").json()["progress"]["done"] < 1:
        assert time.monotonic() < deadline
        time.sleep(0.05)
    r = client.delete(f"/api/v1/jobs/{job_id}")
    assert r.status_code == 202 and r.json()["cancel_requested"] is True
    job = wait(client, job_id, timeout_s=10)
    assert job["status"] == "cancelled" and job["result"] is None
    assert job["progress"]["done"] < job["progress"]["total"]


def test_queued_job_is_cancelled_at_once_and_can_be_resubmitted(idle: TestClient) -> None:
    job_id = idle.post("/api/v1/jobs", json=SMALL_MAP).json()["id"]
    assert idle.get(f"/api/v1/jobs/{job_id}").json()["status"] == "queued"
    r = idle.delete(f"/api/v1/jobs/{job_id}")
    assert r.status_code == 202 and r.json()["status"] == "cancelled"
    assert idle.delete(f"/api/v1/jobs/{job_id}").status_code == 202  # idempotent
    r = idle.post(f"/api/v1/jobs/{job_id}/resubmit")
    assert r.status_code == 202
    again = idle.get(f"/api/v1/jobs/{r.json()['id']}").json()
    assert (
        again["status"] == "queued"
        and again["params"] == idle.get(f"/api/v1/jobs/{job_id}").json()["params"]
    )
    assert idle.post(f"/api/v1/jobs/{again['id']}/resubmit").status_code == 409


def test_monte_carlo_seed_is_fixed_at_submission(idle: TestClient) -> None:
    body = {"kind": "monte-carlo", "params": {"model": "coaxial", "n_samples": 10,
            "dispersions": [{"parameter": "a1", "scale": 0.01}]}}  # fmt: skip
    job_id = idle.post("/api/v1/jobs", json=body).json()["id"]
    params = idle.get(f"/api/v1/jobs/{job_id}").json()["params"]
    assert isinstance(params["seed"], int)


MC_BODY = {"kind": "monte-carlo", "params": {"model": "coaxial", "n_samples": 10,
           "dispersions": [{"parameter": "a1", "scale": 0.01}]}}  # fmt: skip


def test_generated_monte_carlo_seeds_survive_javascript_numbers(idle: TestClient) -> None:
    """Seeds drawn at submission are below 2⁵³: 1352920788587259777 was shown as …260000."""
    for _ in range(12):
        job_id = idle.post("/api/v1/jobs", json=MC_BODY).json()["id"]
        seed = idle.get(f"/api/v1/jobs/{job_id}").json()["params"]["seed"]
        assert 0 <= seed < 2**53
        assert float(seed) == seed  # what a JavaScript number holds exactly


@pytest.mark.parametrize("seed", [2**53, 1352920788587259777, 2**63 - 1, 2**64])
def test_monte_carlo_seed_above_2_53_is_422_saying_why(idle: TestClient, seed: int) -> None:
    body = {**MC_BODY, "params": {**MC_BODY["params"], "seed": seed}}
    r = idle.post("/api/v1/jobs", json=body)
    assert r.status_code == 422, r.text
    problem = r.json()
    assert problem["field"] == "params.seed"
    assert "2⁵³" in problem["detail"] and "JavaScript" in problem["detail"]


def test_monte_carlo_seed_just_below_2_53_is_kept_exactly(idle: TestClient) -> None:
    body = {**MC_BODY, "params": {**MC_BODY["params"], "seed": 2**53 - 1}}
    job_id = idle.post("/api/v1/jobs", json=body).json()["id"]
    assert idle.get(f"/api/v1/jobs/{job_id}").json()["params"]["seed"] == 2**53 - 1


def test_job_name_is_stored_listed_and_kept_on_resubmit(idle: TestClient) -> None:
    accepted = idle.post("/api/v1/jobs", json={**SMALL_MAP, "name": "  Fig. 3, finer grid "})
    assert accepted.status_code == 202 and accepted.json()["name"] == "Fig. 3, finer grid"
    job_id = accepted.json()["id"]
    assert idle.get(f"/api/v1/jobs/{job_id}").json()["name"] == "Fig. 3, finer grid"
    listed = {j["id"]: j for j in idle.get("/api/v1/jobs").json()["items"]}
    assert listed[job_id]["name"] == "Fig. 3, finer grid"
    idle.delete(f"/api/v1/jobs/{job_id}")
    again = idle.post(f"/api/v1/jobs/{job_id}/resubmit").json()
    assert again["name"] == "Fig. 3, finer grid"
    unnamed = idle.post("/api/v1/jobs", json=SMALL_MAP).json()
    assert unnamed["name"] is None


@pytest.mark.parametrize("name", ["two\nlines", "tab\there", "", "   ", "x" * 101])
def test_bad_job_name_is_422_naming_the_field(idle: TestClient, name: str) -> None:
    r = idle.post("/api/v1/jobs", json={**SMALL_MAP, "name": name})
    assert r.status_code == 422, r.text
    assert r.json()["field"] == "name"


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"kind": "design-map", "params": {"n_a": 1, "n_c": 5}}, "params.n_a"),
        ({"kind": "design-map", "params": {"n_a": 4, "n_c": "many"}}, "params.n_c"),
        ({"kind": "design-map", "params": {"n_a": 1024, "n_c": 2048}}, "params.n_c"),
        ({"kind": "design-map", "params": {"n_a": 4, "n_c": 4, "base": {"a1": -2}}},
         "params.base.a1"),
        ({"kind": "design-map", "params": {"n_a": 4, "n_c": 4, "bogus": 1}}, "params.bogus"),
        ({"kind": "satellite-simulation", "params": {**SATELLITE, "duration_days": -1}},
         "params.duration_days"),
        ({"kind": "satellite-simulation", "params": {**SATELLITE, "duration_days": 0.1,
          "damper": {**SATELLITE["damper"], "axis": [0, 0, 2]}}}, "params.damper.axis[2]"),
        ({"kind": "satellite-simulation", "params": {**SATELLITE, "duration_days": 0.1,
          "omega_initial_deg_s": 50.0}}, "params.omega_initial_deg_s"),
        ({"kind": "satellite-simulation", "params": {**SATELLITE, "duration_days": 0.1,
          "damper": {"type": "fluid", "r22_plus_r33_over_a": 1e5}}}, "params.damper.r_over_a_s"),
        ({"kind": "satellite-simulation", "params": {**SATELLITE, "duration_days": 0.1,
          "damper": {"type": "fluid", "r_over_a_s": [0, 1, 1, 0, 0, -2]}}},
         "params.damper.r_over_a_s"),
        ({"kind": "monte-carlo", "params": {"model": "coaxial", "dispersions": []}},
         "params.dispersions"),
        ({"kind": "monte-carlo", "params": {"model": "coaxial", "dispersions": [
          {"parameter": "a1", "scale": -1}]}}, "params.dispersions[0].scale"),
        ({"kind": "refit", "params": {"dataset_ids": ["missing"]}}, "params.dataset_ids[0]"),
        ({"kind": "refit", "params": {"dataset_ids": []}}, "params.dataset_ids"),
        ({"kind": "teleport", "params": {}}, "kind"),
        ({"params": {}}, "kind"),
    ],
)  # fmt: skip
def test_bad_job_parameters_are_422_naming_the_field(
    idle: TestClient, body: dict[str, Any], field: str
) -> None:
    r = idle.post("/api/v1/jobs", json=body)
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert r.json()["field"] == field
    assert idle.get("/api/v1/jobs").json()["total"] == 0  # nothing was queued


def test_unknown_job_is_404(idle: TestClient) -> None:
    for method in ("get", "delete"):
        r = getattr(idle, method)("/api/v1/jobs/0123456789abcdef")
        assert r.status_code == 404 and r.json()["field"] == "job_id"
    assert idle.post("/api/v1/jobs/nope/resubmit").status_code == 404


def test_job_kinds_list_their_parameter_schemas(idle: TestClient) -> None:
    kinds = {k["kind"]: k for k in idle.get("/api/v1/jobs/kinds").json()["items"]}
    assert set(kinds) == {"design-map", "satellite-simulation", "monte-carlo", "refit"}
    assert "n_a" in kinds["design-map"]["params_schema"]["properties"]


def test_viewer_reads_jobs_but_cannot_submit(idle: TestClient) -> None:
    token = idle.post("/api/v1/tokens", json={"name": "v", "role": "viewer"}).json()["token"]
    viewer = {"Authorization": f"Bearer {token}"}
    assert idle.get("/api/v1/jobs", headers=viewer).status_code == 200
    assert idle.post("/api/v1/jobs", json=SMALL_MAP, headers=viewer).status_code == 403
    assert idle.get("/api/v1/jobs", headers={"Authorization": ""}).status_code == 401


def test_metrics_count_jobs_by_state_and_time_requests_by_route(idle: TestClient) -> None:
    idle.post("/api/v1/jobs", json=SMALL_MAP)
    r = idle.get("/api/v1/jobs", headers={"X-Request-ID": "trace-42"})
    assert r.headers["x-request-id"] == "trace-42"
    assert len(idle.get("/healthz").headers["x-request-id"]) == 32
    text = idle.get("/metrics").text
    assert 'spinlab_jobs{state="queued"} 1.0' in text
    assert 'spinlab_jobs{state="running"} 0.0' in text
    assert (
        'spinlab_http_request_duration_seconds_count{method="GET",route="/api/v1/jobs",'
        'status="200"} 1.0'
    ) in text


def test_readyz_is_503_when_the_scheduler_is_unreachable(tmp_path: Path) -> None:
    app = create_app(_settings(tmp_path, job_runner=False, dask_address="tcp://127.0.0.1:9"))
    with TestClient(app, raise_server_exceptions=False) as c:
        r = c.get("/readyz")
        assert r.status_code == 503
        assert r.json()["checks"]["database"] == "ok"
        assert "unreachable" in r.json()["checks"]["scheduler"]
        assert c.get("/healthz").status_code == 200


def test_queued_and_running_jobs_are_capped_per_token_and_overall(tmp_path: Path) -> None:
    settings = _settings(tmp_path, job_runner=False, max_active_jobs_per_token=3, max_active_jobs=5)
    with TestClient(create_app(settings), raise_server_exceptions=False, headers=HEADERS) as c:
        for _ in range(3):
            assert c.post("/api/v1/jobs", json=SMALL_MAP).status_code == 202
        r = c.post("/api/v1/jobs", json=SMALL_MAP)
        assert r.status_code == 429, r.text
        assert r.json()["limit"] == "max_active_jobs_per_token"
        assert int(r.headers["Retry-After"]) > 0
        # another token still has room, up to the overall cap
        token = c.post("/api/v1/tokens", json={"name": "second", "role": "analyst"}).json()
        other = {"Authorization": f"Bearer {token['token']}"}
        assert c.post("/api/v1/jobs", json=SMALL_MAP, headers=other).status_code == 202
        assert c.post("/api/v1/jobs", json=SMALL_MAP, headers=other).status_code == 202
        r = c.post("/api/v1/jobs", json=SMALL_MAP, headers=other)
        assert r.status_code == 503, r.text
        assert r.json()["limit"] == "max_active_jobs"
        assert int(r.headers["Retry-After"]) > 0
        # a cancelled job no longer counts
        first = c.get("/api/v1/jobs").json()["items"][-1]["id"]
        assert c.delete(f"/api/v1/jobs/{first}").status_code in (200, 202)
        assert c.post("/api/v1/jobs", json=SMALL_MAP).status_code == 202


@pytest.mark.parametrize(("n_a", "n_c"), [(1024, 1024), (513, 512), (600, 600)])
def test_one_design_map_job_has_a_bounded_number_of_cells(
    idle: TestClient, n_a: int, n_c: int
) -> None:
    body = {"kind": "design-map", "params": {"n_a": n_a, "n_c": n_c}}
    r = idle.post("/api/v1/jobs", json=body)
    assert r.status_code == 422, r.text
    assert r.json()["limit"] == "max_job_cells"
    assert r.json()["maximum"] == 512 * 512
    ok = idle.post("/api/v1/jobs", json={"kind": "design-map", "params": {"n_a": 512, "n_c": 512}})
    assert ok.status_code == 202, ok.text
