"""Requests that reach the database with values at its edges, on SQLite and on PostgreSQL:
paging offsets past a 64-bit integer, long and NUL-bearing file names, infinite options.
None of them may answer 500 on either database."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from pydantic import SecretStr

from live_servers import ADMIN_TOKEN
from spinlab.api.app import create_app
from spinlab.settings import Settings

CSV = b"t_days,omega1_deg_s\n0,0.42\n1,0.35\n3,0.24\n"


@pytest.fixture
def api(database_url: str, tmp_path: Path) -> Iterator[TestClient]:
    settings = Settings(
        database_url=database_url,
        frontend_dist=tmp_path / "no-dist",
        admin_token=SecretStr(ADMIN_TOKEN),
        job_runner=False,
    )
    with TestClient(
        create_app(settings),
        raise_server_exceptions=False,
        headers={"Authorization": f"Bearer {ADMIN_TOKEN}"},
    ) as client:
        yield client


def _upload(api: TestClient, filename: str, **form: str) -> dict[str, object]:
    r = api.post("/api/v1/datasets", files={"file": (filename, CSV, "text/csv")}, data=form)
    assert r.status_code < 500, r.text
    return {"status": r.status_code, "body": r.json()}


LIST_ROUTES = ["/api/v1/jobs", "/api/v1/datasets", "/api/v1/tokens", "/api/v1/analyses", "FITS"]


#: Past the bounds: 2⁶³ (the value that answered 500), 2⁶³ − 1, one past the documented
#: bound, negative, and a page of 2⁶³ or of nothing.
OUT_OF_BOUNDS = [
    ({"offset": "9223372036854775808"}, "offset"),
    ({"offset": "9223372036854775807"}, "offset"),
    ({"offset": "1000000001"}, "offset"),
    ({"offset": "-1"}, "offset"),
    ({"limit": "9223372036854775808"}, "limit"),
    ({"limit": "0"}, "limit"),
]


def _route(api: TestClient, route: str) -> str:
    if route != "FITS":
        return route
    dataset_id = api.post("/api/v1/datasets/examples/salyut7").json()["id"]
    return f"/api/v1/datasets/{dataset_id}/fits"


@pytest.mark.parametrize("route", LIST_ROUTES)
def test_paging_past_its_bounds_is_422_on_every_list_route(api: TestClient, route: str) -> None:
    path = _route(api, route)
    for query, field in OUT_OF_BOUNDS:
        r = api.get(path, params=query)
        assert r.status_code == 422, (query, r.text)
        assert r.headers["content-type"].startswith("application/problem+json")
        assert r.json()["field"] == field
    r = api.get(path, params={"offset": 1_000_000_000})
    assert r.status_code == 200, r.text
    assert r.json()["items"] == []
    assert api.get(path, params={"limit": 1, "offset": 0}).status_code == 200


@pytest.mark.parametrize(
    "filename",
    ["x" * 300 + ".csv", "a\x00b.csv", "\x00", "é" * 200 + ".csv"],
    ids=["300-chars", "nul-inside", "only-nul", "400-utf8-bytes"],
)
def test_any_multipart_filename_is_stored_or_refused_without_500(
    api: TestClient, filename: str
) -> None:
    out = _upload(api, filename)
    assert out["status"] in (201, 422), out
    if out["status"] == 201:
        body = out["body"]
        assert isinstance(body, dict)
        detail = api.get(f"/api/v1/datasets/{body['id']}").json()
        assert "\x00" not in (detail["filename"] or "")
        assert len(detail["filename"] or "") <= 255


@pytest.mark.parametrize(
    "form",
    [
        {"spinup_threshold_deg_s": "inf"},
        {"max_gap_days": "inf"},
        {"spinup_threshold_deg_s": "inf", "max_gap_days": "inf"},
    ],
)
def test_infinite_segmentation_options_disable_the_rule_on_both_databases(
    api: TestClient, form: dict[str, str]
) -> None:
    out = _upload(api, "log.csv", **form)
    assert out["status"] == 201, out
    body = out["body"]
    assert isinstance(body, dict)
    detail = api.get(f"/api/v1/datasets/{body['id']}")
    assert detail.status_code == 200, detail.text
    listed = api.get("/api/v1/datasets")
    assert listed.status_code == 200, listed.text


@pytest.mark.parametrize("raw_name", [b"a\x00b.csv", b"log\x00.csv", b"x" * 300 + b"\x00.csv"])
def test_a_nul_byte_in_the_raw_multipart_filename_is_not_stored(
    api: TestClient, raw_name: bytes
) -> None:
    # Built by hand: HTTP clients escape a NUL in a file name, a hostile one need not.
    body = (
        b"--BOUNDARY\r\n"
        b'Content-Disposition: form-data; name="file"; filename="' + raw_name + b'"\r\n'
        b"Content-Type: text/csv\r\n\r\n" + CSV + b"\r\n--BOUNDARY--\r\n"
    )
    r = api.post(
        "/api/v1/datasets",
        content=body,
        headers={"content-type": "multipart/form-data; boundary=BOUNDARY"},
    )
    assert r.status_code in (201, 422), r.text
    if r.status_code == 201:
        stored = api.get(f"/api/v1/datasets/{r.json()['id']}").json()["filename"]
        assert "\x00" not in stored and len(stored) <= 255 and stored.endswith(".csv")


def test_a_dataset_deleted_while_its_fit_runs_answers_404(
    database_url: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from inline_engine import InlineEngine
    from spinlab.storage import repository
    from spinlab.storage.database import make_engine, make_session_factory, transaction
    from spinlab.tasks import fits as fit_tasks

    engine = make_engine(database_url)
    factory = make_session_factory(engine)
    original = fit_tasks.fit_dataset

    def fit_while_deleted(*args: object, **kwargs: object) -> object:
        # The deletion commits while the fit is computed, as another client's DELETE would.
        with transaction(factory) as session:
            for dataset in repository.list_datasets(session):
                repository.delete_dataset(session, dataset.id)
        return original(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(fit_tasks, "fit_dataset", fit_while_deleted)
    settings = Settings(
        database_url=database_url,
        frontend_dist=tmp_path / "no-dist",
        admin_token=SecretStr(ADMIN_TOKEN),
        job_runner=False,
    )
    headers = {"Authorization": f"Bearer {ADMIN_TOKEN}"}
    app = create_app(settings, engine=InlineEngine())
    try:
        with TestClient(app, raise_server_exceptions=False, headers=headers) as api:
            dataset_id = api.post("/api/v1/datasets/examples/salyut7").json()["id"]
            r = api.post(f"/api/v1/datasets/{dataset_id}/fits", json={})
            assert r.status_code == 404, r.text
            assert r.headers["content-type"].startswith("application/problem+json")
            assert r.json()["field"] == "dataset_id"
            assert "deleted" in r.json()["detail"]
            assert api.get(f"/api/v1/datasets/{dataset_id}").status_code == 404
    finally:
        engine.dispose()
