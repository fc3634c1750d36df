"""Appending measurements to a dataset, on SQLite and PostgreSQL: placement by the dataset's
split rules, validation, revisions (bit for bit), the idempotency key, concurrent appends, and
no event for an append that is rolled back."""

from __future__ import annotations

import hashlib
import json
import threading
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from fastapi.testclient import TestClient
from pydantic import SecretStr
from sqlalchemy.orm import Session

from live_servers import ADMIN_TOKEN
from spinlab.api.app import create_app
from spinlab.errors import InputError
from spinlab.execution.engines import Engine
from spinlab.services.spin_decay import appends
from spinlab.settings import Settings
from spinlab.storage.database import transaction
from spinlab.storage.events import add_event, events_after, publish_committed

AUTH = {"Authorization": f"Bearer {ADMIN_TOKEN}"}
CSV = {"content-type": "text/csv"}

# Interval 1 of the paper in log time (t_days), then its continuation.
UPLOAD = b"t_days,omega1_deg_s\n0,0.420\n1,0.350\n3,0.242\n4,0.226\n"
PAPER_DATED = b"date;omega1_deg_s\n01.10.1986;0,420\n02.10.1986;0,350\n04.10.1986;0,242\n"


@pytest.fixture
def api(database_url: str, tmp_path: Path, compute_engine: Engine) -> Iterator[TestClient]:
    settings = Settings(
        database_url=database_url,
        frontend_dist=tmp_path / "no-dist",
        admin_token=SecretStr(ADMIN_TOKEN),
        job_runner=False,
    )
    app = create_app(settings, engine=compute_engine)
    with TestClient(app, raise_server_exceptions=False, headers=AUTH) as client:
        yield client


def _upload(client: TestClient, data: bytes = UPLOAD, **form: str) -> str:
    r = client.post("/api/v1/datasets", files={"file": ("log.csv", data, "text/csv")}, data=form)
    assert r.status_code == 201, r.text
    assert r.json()["revision"] == 1
    return str(r.json()["id"])


def _append(
    client: TestClient, dataset_id: str, body: bytes, headers: dict[str, str] | None = None
) -> httpx.Response:
    return client.post(
        f"/api/v1/datasets/{dataset_id}/measurements", content=body, headers=headers or CSV
    )


def test_rows_extend_the_last_interval_and_the_upload_stays_readable_bit_for_bit(
    api: TestClient,
) -> None:
    dataset_id = _upload(api)
    before = api.get(f"/api/v1/datasets/{dataset_id}").content
    rows = b"t_days,omega1_deg_s\n5,0.200\n6,0.148\n"
    r = _append(api, dataset_id, rows)
    assert r.status_code == 201, r.text
    body = r.json()
    assert body["revision"] == 2
    assert body["extended_interval"] == "1"
    assert body["new_intervals"] == []
    assert body["n_points_added"] == 2
    assert body["n_points"] == 6
    assert body["sha256"] == hashlib.sha256(rows).hexdigest()
    detail = api.get(f"/api/v1/datasets/{dataset_id}").json()
    assert detail["revision"] == 2
    assert detail["intervals"][0]["points"]["t_days"] == [0, 1, 3, 4, 5, 6]
    assert detail["intervals"][0]["points"]["omega1_deg_s"][-2:] == [0.2, 0.148]
    # revision 1 is exactly what the dataset was before the append
    assert api.get(f"/api/v1/datasets/{dataset_id}", params={"revision": 1}).content == before
    revisions = api.get(f"/api/v1/datasets/{dataset_id}/revisions").json()["items"]
    assert [(v["revision"], v["n_points"], v["n_points_added"]) for v in revisions] == [
        (1, 4, 4),
        (2, 6, 2),
    ]
    assert revisions[0]["sha256"] == hashlib.sha256(UPLOAD).hexdigest()
    assert revisions[1]["sha256"] == hashlib.sha256(rows).hexdigest()
    original = api.get(f"/api/v1/datasets/{dataset_id}/revisions/2/original")
    assert original.content == rows
    assert api.get(f"/api/v1/datasets/{dataset_id}/revisions/1/original").content == UPLOAD
    assert api.get(f"/api/v1/datasets/{dataset_id}", params={"revision": 3}).status_code == 404


def test_a_spinup_inside_the_rows_and_at_the_junction_start_new_intervals(
    api: TestClient,
) -> None:
    dataset_id = _upload(api)
    # 5 and 6 continue the decay; 6.5 is a spin-up (|ω₁| rises by 0.29 deg/s)
    r = _append(api, dataset_id, b"t_days,omega1_deg_s\n5,0.200\n6,0.148\n6.5,0.440\n8,0.34\n")
    assert r.status_code == 201, r.text
    assert r.json()["extended_interval"] == "1"
    assert r.json()["new_intervals"] == ["2"]
    assert [iv["n_points"] for iv in r.json()["intervals"]] == [6, 2]
    # the junction itself: the stored last sample is 0.34, the first new row 0.45
    r = _append(api, dataset_id, b"t_days,omega1_deg_s\n9,0.45\n10,0.40\n")
    assert r.json()["extended_interval"] is None
    assert r.json()["new_intervals"] == ["3"]
    detail = api.get(f"/api/v1/datasets/{dataset_id}").json()
    assert [iv["label"] for iv in detail["intervals"]] == ["1", "2", "3"]
    assert detail["intervals"][1]["start_offset_days"] == 6.5
    assert detail["intervals"][2]["points"]["t_days"] == [0, 1]
    # the stored intervals are unchanged by the later appends except the last extension
    at2 = api.get(f"/api/v1/datasets/{dataset_id}", params={"revision": 2}).json()
    assert [iv["n_points"] for iv in at2["intervals"]] == [6, 2]
    assert at2["intervals"] == detail["intervals"][:2]


def test_a_gap_longer_than_the_datasets_own_rule_starts_a_new_interval(api: TestClient) -> None:
    dataset_id = _upload(api, max_gap_days="2")
    r = _append(api, dataset_id, b"t_days,omega1_deg_s\n5.5,0.21\n")
    assert r.json()["extended_interval"] == "1"  # 1.5 days: not a gap by the rule of 2 days
    r = _append(api, dataset_id, b"t_days,omega1_deg_s\n7.6,0.18\n8,0.17\n")
    assert r.json()["extended_interval"] is None  # 2.1 days
    assert r.json()["new_intervals"] == ["2"]


def test_dated_rows_extend_a_dated_dataset(api: TestClient) -> None:
    dataset_id = _upload(api, PAPER_DATED)
    r = _append(api, dataset_id, b"date,omega1_deg_s\n1986-10-05,0.226\n1986-10-07,0.148\n")
    assert r.status_code == 201, r.text
    detail = api.get(f"/api/v1/datasets/{dataset_id}").json()
    assert detail["intervals"][0]["points"]["t_days"] == [0, 1, 3, 4, 6]
    # log-time rows cannot be put in order with dated samples
    r = _append(api, dataset_id, b"t_days,omega1_deg_s\n7,0.1\n")
    assert r.status_code == 422
    assert r.headers["content-type"] == "application/problem+json"
    assert r.json()["line"] == 2
    assert "date" in r.json()["detail"]


@pytest.mark.parametrize(
    ("body", "content_type", "where"),
    [
        (b"t_days,omega1_deg_s\n5,0.2\n4,0.1\n", "text/csv", {"line": 3}),
        (b"t_days,omega1_deg_s\n4,0.2\n", "text/csv", {"line": 2}),
        (b"t_days,omega1_deg_s\n5,abc\n", "text/csv", {"line": 2, "column": "omega1_deg_s"}),
        (b"t_days,omega1_rpm\n5,1\n", "text/csv", {"column": "omega1_rpm"}),
        (b"", "text/csv", {"line": 1}),
        (
            json.dumps({"intervals": [{"t_days": [3.5, 6], "omega1_deg_s": [0.2, 0.15]}]}).encode(),
            "application/json",
            {"field": "intervals[0].t_days[0]"},
        ),
        (
            json.dumps({"intervals": [{"t_days": [5], "omega1_deg_s": [0.2, 0.1]}]}).encode(),
            "application/json",
            {},
        ),
    ],
    ids=[
        "decreasing",
        "not-later",
        "not-a-number",
        "unknown-unit",
        "empty",
        "json-early",
        "json-lengths",
    ],
)
def test_rejected_rows_are_problem_json_naming_the_place_and_store_nothing(
    api: TestClient, body: bytes, content_type: str, where: dict[str, object]
) -> None:
    dataset_id = _upload(api)
    before = api.get(f"/api/v1/datasets/{dataset_id}").content
    r = _append(api, dataset_id, body, {"content-type": content_type})
    assert r.status_code == 422, r.text
    assert r.headers["content-type"] == "application/problem+json"
    problem = r.json()
    for key, value in where.items():
        assert problem[key] == value, problem
    assert api.get(f"/api/v1/datasets/{dataset_id}").content == before
    assert len(api.get(f"/api/v1/datasets/{dataset_id}/revisions").json()["items"]) == 1


def test_json_rows_append_and_unknown_dataset_is_404(api: TestClient) -> None:
    dataset_id = _upload(api)
    body = json.dumps({"intervals": [{"t_days": [5, 6], "omega1_deg_s": [0.2, 0.148]}]})
    r = _append(api, dataset_id, body.encode(), {"content-type": "application/json"})
    assert r.status_code == 201, r.text
    assert r.json()["format"] == "json"
    assert r.json()["n_points"] == 6
    r = _append(api, "nope", b"t_days,omega1_deg_s\n5,0.2\n")
    assert r.status_code == 404
    assert r.json()["field"] == "dataset_id"


def test_an_idempotency_key_replays_the_first_answer_and_refuses_another_body(
    api: TestClient,
) -> None:
    dataset_id = _upload(api)
    rows = b"t_days,omega1_deg_s\n5,0.200\n"
    key = {**CSV, "Idempotency-Key": "append-2026-12-18"}
    first = _append(api, dataset_id, rows, key)
    again = _append(api, dataset_id, rows, key)
    assert first.status_code == again.status_code == 201
    assert again.json() == first.json()
    assert again.headers["idempotent-replayed"] == "true"
    assert api.get(f"/api/v1/datasets/{dataset_id}").json()["n_points"] == 5
    other = _append(api, dataset_id, b"t_days,omega1_deg_s\n6,0.15\n", key)
    assert other.status_code == 422
    assert other.json()["field"] == "Idempotency-Key"
    assert "different body" in other.json()["detail"]
    assert len(api.get(f"/api/v1/datasets/{dataset_id}/revisions").json()["items"]) == 2


def test_concurrent_appends_to_one_dataset_are_serialised(api: TestClient) -> None:
    """Six appends of a row at the same time, released together: the first one placed wins and
    every other sees it (its row is then not later than the last sample): exactly one 201."""
    dataset_id = _upload(api)
    n = 6
    barrier = threading.Barrier(n)
    answers: list[int] = []
    lock = threading.Lock()

    def append() -> None:
        barrier.wait()
        r = _append(api, dataset_id, b"t_days,omega1_deg_s\n10,0.100\n")
        with lock:
            answers.append(r.status_code)

    threads = [threading.Thread(target=append) for _ in range(n)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert sorted(answers) == [201] + [422] * (n - 1)
    detail = api.get(f"/api/v1/datasets/{dataset_id}").json()
    assert detail["n_points"] == 5
    assert detail["intervals"][-1]["points"]["t_days"][-2:] == [4, 10]
    revisions = api.get(f"/api/v1/datasets/{dataset_id}/revisions").json()["items"]
    assert [v["revision"] for v in revisions] == [1, 2]


def test_concurrent_distinct_appends_all_land_in_order(api: TestClient) -> None:
    """Appends of increasing rows from several threads: none lost, revisions contiguous."""
    dataset_id = _upload(api)
    n = 4
    barrier = threading.Barrier(n)
    codes: list[int] = []

    def append(day: int) -> None:
        barrier.wait()
        r = _append(api, dataset_id, f"t_days,omega1_deg_s\n{day},0.2\n".encode())
        codes.append(r.status_code)

    threads = [threading.Thread(target=append, args=(5 + k,)) for k in range(n)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    accepted = codes.count(201)
    assert accepted >= 1 and accepted + codes.count(422) == n
    detail = api.get(f"/api/v1/datasets/{dataset_id}").json()
    times = detail["intervals"][0]["points"]["t_days"]
    assert len(times) == 4 + accepted == detail["n_points"]
    assert times == sorted(times)
    revisions = api.get(f"/api/v1/datasets/{dataset_id}/revisions").json()["items"]
    assert [v["revision"] for v in revisions] == list(range(1, accepted + 2))


def test_stored_fits_name_the_revision_they_used(api: TestClient) -> None:
    dataset_id = _upload(api)
    first = api.post(f"/api/v1/datasets/{dataset_id}/fits")
    assert first.status_code == 201, first.text
    assert first.json()["revision"] == 1
    _append(api, dataset_id, b"t_days,omega1_deg_s\n6,0.148\n")
    second = api.post(f"/api/v1/datasets/{dataset_id}/fits").json()
    assert second["revision"] == 2
    assert second["intervals"][0]["n_points"] == 5
    listed = api.get(f"/api/v1/datasets/{dataset_id}/fits").json()["items"]
    assert [f["revision"] for f in listed] == [1, 2]


def _published(client: TestClient) -> list[tuple[int, str, dict[str, object]]]:
    """The events ``GET /api/v1/events?last_event_id=0`` would send now, as its poll reads them."""
    factory = client.app.state.session_factory  # type: ignore[attr-defined]
    publish_committed(factory)
    with transaction(factory) as session:
        return [(e.seq, e.kind, dict(e.data)) for e in events_after(session, 0)]


def test_an_append_rolled_back_after_its_event_was_written_publishes_nothing(
    api: TestClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    dataset_id = _upload(api)

    def event_then_failure(session: Session, kind: str, data: dict[str, object], *a: str) -> None:
        add_event(session, kind, data, *a)
        session.flush()  # the event row is written in the append's transaction...
        raise InputError("a late check refuses the append", field="body")  # ...then rolled back

    monkeypatch.setattr(appends, "add_event", event_then_failure)
    refused = _append(api, dataset_id, b"t_days,omega1_deg_s\n5,0.200\n")
    assert refused.status_code == 422, refused.text
    assert _published(api) == []
    assert api.get(f"/api/v1/datasets/{dataset_id}").json()["revision"] == 1

    monkeypatch.undo()
    r = _append(api, dataset_id, b"t_days,omega1_deg_s\n5,0.200\n")
    assert r.status_code == 201, r.text
    assert [(seq, kind, data["revision"]) for seq, kind, data in _published(api)] == [
        (1, "append", 2)
    ]
