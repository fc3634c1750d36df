"""Token management through the API: shown once, stored hashed, revocable; who created what."""

from __future__ import annotations

import hashlib

from fastapi.testclient import TestClient
from sqlalchemy import create_engine, select

from spinlab.settings import Settings
from spinlab.storage.models import ApiToken, Dataset, Fit


def _rows(settings: Settings, model: type) -> list:  # type: ignore[type-arg]
    engine = create_engine(settings.database_url)
    try:
        with engine.connect() as conn:
            return list(conn.execute(select(model)).mappings())
    finally:
        engine.dispose()


def test_created_token_is_shown_once_and_stored_only_as_its_hash(
    client: TestClient, settings: Settings
) -> None:
    r = client.post("/api/v1/tokens", json={"name": "ops laptop", "role": "analyst"})
    assert r.status_code == 201
    body = r.json()
    token = body["token"]
    assert body["role"] == "analyst" and body["name"] == "ops laptop" and body["active"]
    assert r.headers["cache-control"] == "no-store"

    listed = client.get("/api/v1/tokens").json()["items"]
    assert [t["name"] for t in listed] == ["initial-admin", "ops laptop"]
    assert all("token" not in t for t in listed)

    stored = [row for row in _rows(settings, ApiToken) if row["id"] == body["id"]]
    assert stored[0]["token_sha256"] == hashlib.sha256(token.encode()).hexdigest()
    for row in _rows(settings, ApiToken):
        assert token not in {str(v) for v in row.values()}

    own = client.get("/api/v1/datasets", headers={"Authorization": f"Bearer {token}"})
    assert own.status_code == 200


def test_revoked_token_is_refused_from_the_next_request_on(client: TestClient) -> None:
    created = client.post("/api/v1/tokens", json={"name": "temp", "role": "viewer"}).json()
    headers = {"Authorization": f"Bearer {created['token']}"}
    assert client.get("/api/v1/datasets", headers=headers).status_code == 200
    revoked = client.delete(f"/api/v1/tokens/{created['id']}")
    assert revoked.status_code == 200
    assert revoked.json()["active"] is False and revoked.json()["revoked_at"] is not None
    r = client.get("/api/v1/datasets", headers=headers)
    assert r.status_code == 401
    assert 'error="invalid_token"' in r.headers["www-authenticate"]
    again = client.delete(f"/api/v1/tokens/{created['id']}")
    assert again.json()["revoked_at"] == revoked.json()["revoked_at"]


def test_unknown_token_id_is_404_and_bad_requests_are_422(client: TestClient) -> None:
    assert client.delete("/api/v1/tokens/nope").status_code == 404
    for body in [{"name": "", "role": "viewer"}, {"name": "x", "role": "root"}, {"name": "x"}]:
        r = client.post("/api/v1/tokens", json=body)
        assert r.status_code == 422, body
        assert r.headers["content-type"].startswith("application/problem+json")


def test_the_last_active_admin_token_cannot_be_revoked_through_the_api(
    client: TestClient,
) -> None:
    admin = client.get("/api/v1/tokens").json()["items"][0]
    assert admin["role"] == "admin"
    r = client.delete(f"/api/v1/tokens/{admin['id']}")
    assert r.status_code == 409
    second = client.post("/api/v1/tokens", json={"name": "second", "role": "admin"}).json()
    assert client.delete(f"/api/v1/tokens/{admin['id']}").status_code == 200
    assert client.get("/api/v1/tokens").status_code == 401  # the client's own token is gone
    other = {"Authorization": f"Bearer {second['token']}"}
    assert client.get("/api/v1/tokens", headers=other).status_code == 200


def test_use_of_a_token_is_recorded(client: TestClient) -> None:
    created = client.post("/api/v1/tokens", json={"name": "reader", "role": "viewer"}).json()
    assert created["last_used_at"] is None
    client.get("/api/v1/datasets", headers={"Authorization": f"Bearer {created['token']}"})
    listed = {t["id"]: t for t in client.get("/api/v1/tokens").json()["items"]}
    assert listed[created["id"]]["last_used_at"] is not None


def test_datasets_and_fits_record_the_name_of_the_creating_token(
    client: TestClient, settings: Settings, role_headers: dict[str, dict[str, str]]
) -> None:
    analyst = role_headers["analyst"]
    csv = b"t_days,omega1_deg_s\n0,0.42\n1,0.35\n3,0.24\n4,0.22\n"
    uploaded = client.post(
        "/api/v1/datasets", files={"file": ("a.csv", csv, "text/csv")}, headers=analyst
    ).json()
    example = client.post("/api/v1/datasets/examples/salyut7").json()
    client.post(f"/api/v1/datasets/{uploaded['id']}/fits", headers=analyst)
    creators = {row["id"]: row["created_by"] for row in _rows(settings, Dataset)}
    assert creators == {uploaded["id"]: "test-analyst", example["id"]: "initial-admin"}
    assert [row["created_by"] for row in _rows(settings, Fit)] == ["test-analyst"]


def test_whoami_tells_every_role_its_name_and_role(
    client: TestClient, role_headers: dict[str, dict[str, str]]
) -> None:
    for role, headers in role_headers.items():
        r = client.get("/api/v1/whoami", headers=headers)
        assert r.status_code == 200
        assert r.json()["role"] == role and r.json()["name"] == f"test-{role}"
    assert client.get("/api/v1/whoami", headers={"Authorization": ""}).status_code == 401
