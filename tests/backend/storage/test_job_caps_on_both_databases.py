"""The per-token cap on queued and running jobs counts a token's jobs by the token's id, on
SQLite and on PostgreSQL: two tokens sharing a name get a cap each (they shared one when jobs
were counted by name), and jobs stored before the id was recorded still count (migration 0007).
"""

from __future__ import annotations

from collections.abc import Iterator
from datetime import UTC, datetime
from pathlib import Path

import pytest
import sqlalchemy as sa
from fastapi.testclient import TestClient
from pydantic import SecretStr

from live_servers import ADMIN_TOKEN
from spinlab.api.app import create_app
from spinlab.settings import Settings
from spinlab.storage.database import make_engine, migrate

SMALL_MAP = {"kind": "design-map", "params": {"n_a": 6, "n_c": 5, "cells_per_chunk": 10}}
CAP = 2


@pytest.fixture
def api(database_url: str, tmp_path: Path) -> Iterator[TestClient]:
    settings = Settings(
        database_url=database_url,
        frontend_dist=tmp_path / "no-dist",
        admin_token=SecretStr(ADMIN_TOKEN),
        job_runner=False,
        max_active_jobs_per_token=CAP,
        max_active_jobs=100,
    )
    with TestClient(
        create_app(settings),
        raise_server_exceptions=False,
        headers={"Authorization": f"Bearer {ADMIN_TOKEN}"},
    ) as client:
        yield client


def _token(api: TestClient, name: str) -> dict[str, str]:
    r = api.post("/api/v1/tokens", json={"name": name, "role": "analyst"})
    assert r.status_code == 201, r.text
    return {"Authorization": f"Bearer {r.json()['token']}"}


def test_two_tokens_with_the_same_name_have_a_cap_each(api: TestClient) -> None:
    first, second = _token(api, "field team"), _token(api, "field team")
    for _ in range(CAP):
        assert api.post("/api/v1/jobs", json=SMALL_MAP, headers=first).status_code == 202
    refused = api.post("/api/v1/jobs", json=SMALL_MAP, headers=first)
    assert refused.status_code == 429, refused.text
    assert refused.json()["limit"] == "max_active_jobs_per_token"
    # the namesake's jobs are its own: it has all of its cap, and no more
    for _ in range(CAP):
        r = api.post("/api/v1/jobs", json=SMALL_MAP, headers=second)
        assert r.status_code == 202, r.text
    refused = api.post("/api/v1/jobs", json=SMALL_MAP, headers=second)
    assert refused.status_code == 429, refused.text
    jobs = api.get("/api/v1/jobs").json()["items"]
    assert [j["created_by"] for j in jobs] == ["field team"] * (2 * CAP)


def test_a_resubmitted_job_counts_towards_the_resubmitting_token(api: TestClient) -> None:
    owner, other = _token(api, "owner"), _token(api, "other")
    job_id = api.post("/api/v1/jobs", json=SMALL_MAP, headers=owner).json()["id"]
    assert api.delete(f"/api/v1/jobs/{job_id}").status_code == 202
    for _ in range(CAP):
        r = api.post(f"/api/v1/jobs/{job_id}/resubmit", headers=other)
        assert r.status_code == 202, r.text
    assert api.post(f"/api/v1/jobs/{job_id}/resubmit", headers=other).status_code == 429
    assert api.post(f"/api/v1/jobs/{job_id}/resubmit", headers=owner).status_code == 202


def _insert_job(conn: sa.Connection, job_id: str, created_by: str) -> None:
    conn.execute(
        sa.text(
            "INSERT INTO jobs (id, kind, params, status, progress_done, progress_total, "
            "cancel_requested, attempts, created_at, created_by, run_done_start) VALUES "
            "(:id, 'design-map', '{}', 'queued', 0, 1, false, 0, :now, :by, 0)"
        ),
        {"id": job_id, "now": datetime.now(UTC), "by": created_by},
    )


def _insert_token(conn: sa.Connection, token_id: str, name: str) -> None:
    conn.execute(
        sa.text(
            "INSERT INTO api_tokens (id, name, role, token_sha256, created_at) VALUES "
            "(:id, :name, 'analyst', :sha, :now)"
        ),
        {"id": token_id, "name": name, "sha": token_id * 2, "now": datetime.now(UTC)},
    )


def test_migration_gives_old_jobs_the_id_of_the_one_token_of_their_name(
    database_url: str,
) -> None:
    engine = make_engine(database_url)
    migrate(engine, "0006")
    with engine.begin() as conn:
        _insert_token(conn, "a" * 32, "alone")
        _insert_token(conn, "b" * 32, "twin")
        _insert_token(conn, "c" * 32, "twin")
        _insert_job(conn, "1" * 32, "alone")
        _insert_job(conn, "2" * 32, "twin")
        _insert_job(conn, "3" * 32, "nobody")
    migrate(engine)
    with engine.connect() as conn:
        rows = dict(conn.execute(sa.text("SELECT id, created_by_token_id FROM jobs")).all())
    engine.dispose()
    # a name several tokens share, or none has, cannot say whose the job was
    assert rows == {"1" * 32: "a" * 32, "2" * 32: None, "3" * 32: None}


def test_a_job_stored_without_a_token_id_counts_towards_every_token_of_its_name(
    database_url: str, tmp_path: Path
) -> None:
    engine = make_engine(database_url)
    migrate(engine)
    with engine.begin() as conn:
        for n in range(CAP):
            _insert_job(conn, f"{n:032d}", "field team")
    engine.dispose()
    settings = Settings(
        database_url=database_url,
        frontend_dist=tmp_path / "no-dist",
        admin_token=SecretStr(ADMIN_TOKEN),
        job_runner=False,
        max_active_jobs_per_token=CAP,
    )
    admin = {"Authorization": f"Bearer {ADMIN_TOKEN}"}
    with TestClient(create_app(settings), raise_server_exceptions=False, headers=admin) as api:
        team, other = _token(api, "field team"), _token(api, "someone else")
        refused = api.post("/api/v1/jobs", json=SMALL_MAP, headers=team)
        assert refused.status_code == 429, refused.text
        assert api.post("/api/v1/jobs", json=SMALL_MAP, headers=other).status_code == 202
