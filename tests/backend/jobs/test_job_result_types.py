"""Every kind's real result is what its model in ``spinlab.schemas.job_results`` says, and the
OpenAPI document types ``JobOut.result`` by those models, told apart by ``kind``."""

from __future__ import annotations

import math
import time
from collections.abc import Iterator
from datetime import date, timedelta
from typing import Any

import pytest
from fastapi.testclient import TestClient
from pydantic import SecretStr, ValidationError

from spinlab.api.app import create_app
from spinlab.schemas.job_results import JOB_RESULT, MonteCarloJobResult, RefitItem
from spinlab.settings import Settings

TOKEN = "job-result-types-admin-token-0123456789abcd"
SATELLITE = {
    "lambda": 0.056,
    "omega0_deg_s": 0.067,
    "damper": {"type": "flywheel", "j_over_a": 0.02, "kappa1_per_s": 0.008,
               "kappa2_per_s2": 2e-5, "axis": [0.0, 0.6, 0.8]},
    "omega_initial_deg_s": 0.42,
}  # fmt: skip
KINDS = ("design-map", "satellite-simulation", "monte-carlo", "refit", "watch-refit")


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    path = tmp_path_factory.mktemp("job-result-types")
    settings = Settings(
        database_url=f"sqlite:///{path / 'jobs.sqlite3'}",
        frontend_dist=path / "no-dist",
        admin_token=SecretStr(TOKEN),
        job_local_workers=1,
        job_poll_interval_s=0.05,
        watch_refit_job_min_points=5,
    )
    headers = {"Authorization": f"Bearer {TOKEN}"}
    with TestClient(create_app(settings), raise_server_exceptions=False, headers=headers) as c:
        yield c


def _finished(client: TestClient, job_id: str) -> dict[str, Any]:
    deadline = time.monotonic() + 120.0
    while time.monotonic() < deadline:
        job: dict[str, Any] = client.get(f"/api/v1/jobs/{job_id}").json()
        if job["status"] in ("succeeded", "failed", "cancelled"):
            assert job["status"] == "succeeded", job["error"]
            return job
        time.sleep(0.05)
    raise TimeoutError(job_id)


def _run(client: TestClient, kind: str, params: dict[str, Any]) -> dict[str, Any]:
    r = client.post("/api/v1/jobs", json={"kind": kind, "params": params})
    assert r.status_code == 202, r.text
    return _finished(client, r.json()["id"])


def _rows(days: range) -> bytes:
    start = date(1986, 10, 1)
    lines = ["date,omega1_deg_s"]
    lines += [f"{start + timedelta(days=d)},{0.42 * math.exp(-d / 8.5):.5f}" for d in days]
    return ("\n".join(lines) + "\n").encode()


def _watch_refit(client: TestClient) -> dict[str, Any]:
    r = client.post("/api/v1/datasets", files={"file": ("log.csv", _rows(range(4)), "text/csv")})
    dataset_id = r.json()["id"]
    assert client.put(f"/api/v1/datasets/{dataset_id}/watch", json={}).status_code == 200
    r = client.post(f"/api/v1/datasets/{dataset_id}/measurements", content=_rows(range(4, 6)),
                    headers={"content-type": "text/csv"})  # fmt: skip
    assert r.status_code == 201, r.text
    return _finished(client, r.json()["refit_job_id"])


def _job_of(client: TestClient, kind: str) -> dict[str, Any]:
    if kind == "design-map":
        return _run(client, kind, {"n_a": 6, "n_c": 5, "cells_per_chunk": 10})
    if kind == "satellite-simulation":
        return _run(client, kind, {**SATELLITE, "duration_days": 0.5, "n_points": 51})
    if kind == "monte-carlo":
        dispersion = {"parameter": "omega_initial_deg_s", "distribution": "normal",
                      "scale": 0.01}  # fmt: skip
        return _run(client, kind, {"model": "satellite", "n_samples": 8, "seed": 3,
                                   "base": {**SATELLITE, "duration_days": 2.0},
                                   "dispersions": [dispersion]})  # fmt: skip
    if kind == "refit":
        good = client.post("/api/v1/datasets/examples/salyut7").json()["id"]
        return _run(client, kind, {"dataset_ids": [good], "options": {"sigma_deg_s": 0.005}})
    return _watch_refit(client)


@pytest.mark.parametrize("kind", KINDS)
def test_the_result_of_each_kind_is_its_model_exactly(client: TestClient, kind: str) -> None:
    job = _job_of(client, kind)
    result = job["result"]
    assert result["kind"] == job["kind"] == kind
    # Strict: a field a kind writes that its model does not declare fails here.
    typed = JOB_RESULT.validate_python(result)
    assert typed.kind == kind
    assert typed.model_dump(mode="json", exclude_unset=True).keys() == result.keys()
    # Polling without the result, and the listing, carry none.
    assert (
        client.get(f"/api/v1/jobs/{job['id']}", params={"result": "false"}).json()["result"] is None
    )


def test_a_result_that_strays_from_its_model_is_refused_by_it() -> None:
    with pytest.raises(ValidationError, match="extra_forbidden"):
        RefitItem.model_validate({"dataset_id": "d", "fit_id": None, "error": None, "extra": 1})
    with pytest.raises(ValidationError, match="kind"):
        JOB_RESULT.validate_python({"kind": "no-such-kind"})
    # An empty study: no valid sample, so neither min nor max (the model's defaults).
    empty_study = {
        "kind": "monte-carlo", "model": "coaxial", "quantity": "theta_max", "unit": "rad",
        "seed": 1, "n_samples": 1, "n_invalid": 1, "invalid": [{"sample": 0, "reason": "x"}],
        "n_valid": 0, "percentiles": {}, "mean": None, "std": None, "histogram": None,
        "values": [None], "parameters": {},
    }  # fmt: skip
    empty = MonteCarloJobResult.model_validate(empty_study)
    assert empty.min is None and empty.max is None


def test_the_openapi_document_types_the_result_by_kind(client: TestClient) -> None:
    doc = client.get("/api/v1/openapi.json").json()
    schemas = doc["components"]["schemas"]
    result = schemas["JobOut"]["properties"]["result"]
    union, null = result["anyOf"]
    assert null == {"type": "null"}
    mapping = union["discriminator"]["mapping"]
    assert union["discriminator"]["propertyName"] == "kind"
    assert sorted(mapping) == sorted(KINDS)
    for ref in mapping.values():
        name = ref.removeprefix("#/components/schemas/")
        assert schemas[name]["properties"]["kind"]["const"] in KINDS
    assert len(union["oneOf"]) == len(KINDS)
