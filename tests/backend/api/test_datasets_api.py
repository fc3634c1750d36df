"""Dataset routes through HTTP: upload, list, read, delete, example, and rejected uploads."""

from __future__ import annotations

import hashlib

from fastapi.testclient import TestClient

from spinlab.api.app import create_app
from spinlab.settings import Settings

PAPER_CSV = b"""date;omega1_deg_s
01.10.1986;0,420
02.10.1986;0,350
04.10.1986;0,242
05.10.1986;0,226
07.10.1986;0,148
07.10.1986;0,440
09.10.1986;0,340
10.10.1986;0,278
12.10.1986;0,227
"""


def test_upload_csv_returns_intervals_and_sha256(client: TestClient) -> None:
    r = client.post("/api/v1/datasets", files={"file": ("log.csv", PAPER_CSV, "text/csv")})
    assert r.status_code == 201, r.text
    body = r.json()
    assert body["sha256"] == hashlib.sha256(PAPER_CSV).hexdigest()
    assert body["n_points"] == 9
    assert [iv["n_points"] for iv in body["intervals"]] == [5, 4]
    assert body["intervals"][1]["t0"].startswith("1986-10-07")


def test_original_bytes_are_returned_unchanged(client: TestClient) -> None:
    r = client.post("/api/v1/datasets", files={"file": ("log.csv", PAPER_CSV, "text/csv")})
    dataset_id = r.json()["id"]
    original = client.get(f"/api/v1/datasets/{dataset_id}/original")
    assert original.status_code == 200
    assert original.content == PAPER_CSV


def test_get_list_and_delete(client: TestClient) -> None:
    r = client.post(
        "/api/v1/datasets",
        files={"file": ("log.csv", PAPER_CSV, "text/csv")},
        data={"name": "October"},
    )
    dataset_id = r.json()["id"]
    assert r.json()["name"] == "October"
    detail = client.get(f"/api/v1/datasets/{dataset_id}").json()
    assert detail["intervals"][0]["points"]["t_days"] == [0.0, 1.0, 3.0, 4.0, 6.0]
    assert detail["intervals"][0]["points"]["omega1_deg_s"][0] == 0.42
    listed = client.get("/api/v1/datasets").json()
    assert [d["id"] for d in listed["items"]] == [dataset_id]
    assert client.delete(f"/api/v1/datasets/{dataset_id}").status_code == 204
    missing = client.get(f"/api/v1/datasets/{dataset_id}")
    assert missing.status_code == 404
    assert missing.headers["content-type"].startswith("application/problem+json")
    assert client.delete(f"/api/v1/datasets/{dataset_id}").status_code == 404


def test_rejected_upload_names_the_line_and_stores_nothing(client: TestClient) -> None:
    bad = b"t_days,omega1_deg_s\n0,0.42\n1,abc\n"
    r = client.post("/api/v1/datasets", files={"file": ("bad.csv", bad, "text/csv")})
    assert r.status_code == 422
    assert r.headers["content-type"].startswith("application/problem+json")
    problem = r.json()
    assert problem["line"] == 3
    assert problem["column"] == "omega1_deg_s"
    assert client.get("/api/v1/datasets").json()["total"] == 0


def test_oversized_upload_gets_413_and_stores_nothing(
    settings: Settings, admin_headers: dict[str, str]
) -> None:
    small = settings.model_copy(update={"max_upload_bytes": 1000})
    big = b"t_days,omega1_deg_s\n" + b"".join(b"%d,0.4\n" % i for i in range(400))
    assert len(big) > 1000
    with TestClient(create_app(small), headers=admin_headers) as client:
        r = client.post("/api/v1/datasets", files={"file": ("big.csv", big, "text/csv")})
        assert r.status_code == 413
        assert r.json()["limit"] == "max_upload_bytes"
        assert client.get("/api/v1/datasets").json()["total"] == 0


def test_upload_without_file_field_is_422_naming_it(client: TestClient) -> None:
    r = client.post("/api/v1/datasets", data={"name": "x"})
    assert r.status_code == 422
    assert r.json()["field"] == "file"


def test_salyut7_example_has_six_intervals(client: TestClient) -> None:
    r = client.post("/api/v1/datasets/examples/salyut7")
    assert r.status_code == 201, r.text
    body = r.json()
    assert [iv["n_points"] for iv in body["intervals"]] == [5, 4, 4, 6, 6, 3]
    assert body["intervals"][0]["t0"].startswith("1986-10-01")


def test_healthz(client: TestClient) -> None:
    r = client.get("/healthz")
    assert r.status_code == 200
    assert r.json()["status"] == "ok"
