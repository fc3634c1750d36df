"""Watched datasets on SQLite and PostgreSQL: the refit and forecast after every append, the
history of the refits, the refit of a large current interval as a job, and the ``/metrics``
gauges read back with prometheus_client's parser.

The log is synthetic with a known answer: Ω(t) = 0.44·exp(−t/8.5 d) deg/s sampled daily with
noise of 0.003 deg/s, dated so that its samples end in the recent past. The default threshold
is the applicability domain's lower bound for λ = 0.056, ω₀ = 0.067 deg/s (0.1331 deg/s), so
|Ω| reaches it T = 8.5·ln(0.44/0.1331) ≈ 10.16 days after each spin-up.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterator
from datetime import UTC, datetime, timedelta
from pathlib import Path

import numpy as np
import pytest
import sqlalchemy as sa
from fastapi.testclient import TestClient
from prometheus_client.parser import text_string_to_metric_families
from pydantic import SecretStr

from live_servers import ADMIN_TOKEN
from spinlab.api.app import create_app
from spinlab.execution.engines import Engine
from spinlab.settings import Settings
from spinlab.storage.database import make_engine

AUTH = {"Authorization": f"Bearer {ADMIN_TOKEN}"}
TAU_DAYS = 8.5
OMEGA_S = 0.44
THRESHOLD = 0.1331
CROSSING_DAYS = TAU_DAYS * math.log(OMEGA_S / THRESHOLD)
# A name that needs the exposition format's escapes in a label value.
NAME = 'Salyut "7" \\ watch'


@pytest.fixture
def api(database_url: str, tmp_path: Path, compute_engine: Engine) -> Iterator[TestClient]:
    settings = Settings(
        database_url=database_url,
        frontend_dist=tmp_path / "no-dist",
        admin_token=SecretStr(ADMIN_TOKEN),
        job_runner=False,
    )
    with TestClient(
        create_app(settings, engine=compute_engine), raise_server_exceptions=False, headers=AUTH
    ) as client:
        yield client


START = (datetime.now(UTC) - timedelta(days=12)).replace(microsecond=0)
NOISE = np.random.default_rng(1986).normal(0.0, 0.003, 16)


def _rows(days: range, spinup_day: float | None = None) -> bytes:
    lines = ["date,omega1_deg_s"]
    for day in days:
        since = day if spinup_day is None or day < spinup_day else day - spinup_day
        omega = OMEGA_S * math.exp(-since / TAU_DAYS) + NOISE[day]
        lines.append(f"{(START + timedelta(days=day)).isoformat()},{omega:.5f}")
    return ("\n".join(lines) + "\n").encode()


def _gauges(client: TestClient, dataset_id: str) -> dict[str, float]:
    text = client.get("/metrics").text
    found: dict[str, float] = {}
    for family in text_string_to_metric_families(text):
        for sample in family.samples:
            if sample.labels.get("dataset_id") == dataset_id:
                assert sample.labels["name"] == NAME
                found[sample.name] = sample.value
    return found


def _since(day: float) -> float:
    """Seconds from the sample of ``day`` to now (START was set when the module was imported,
    which in a whole suite is minutes before the test runs)."""
    return (datetime.now(UTC) - (START + timedelta(days=day))).total_seconds()


def _days_from_now(when: str) -> float:
    return (datetime.fromisoformat(when) - datetime.now(UTC)).total_seconds() / 86_400.0


def test_appends_refit_the_current_interval_and_the_gauges_follow_the_physics(
    api: TestClient,
) -> None:
    r = api.post(
        "/api/v1/datasets",
        files={"file": ("log.csv", _rows(range(4)), "text/csv")},
        data={"name": NAME},
    )
    assert r.status_code == 201, r.text
    dataset_id = r.json()["id"]
    assert _gauges(api, dataset_id) == {}  # not watched yet

    watch = api.put(f"/api/v1/datasets/{dataset_id}/watch", json={"confidence": 0.9})
    assert watch.status_code == 200, watch.text
    latest = watch.json()["latest"]
    assert latest["threshold_deg_s"] == pytest.approx(THRESHOLD, abs=5e-4)
    assert latest["revision"] == 1 and latest["interval_label"] == "1"
    first = _gauges(api, dataset_id)
    assert set(first) == {
        "spinlab_respin_due_seconds",
        "spinlab_tau_days",
        "spinlab_omega1_deg_s",
        "spinlab_last_measurement_age_seconds",
    }
    assert first["spinlab_last_measurement_age_seconds"] == pytest.approx(_since(3), abs=120)
    assert first["spinlab_omega1_deg_s"] == pytest.approx(
        OMEGA_S * math.exp(-3 / TAU_DAYS), abs=0.01
    )

    # three more days of the same decay: the rate falls, the last measurement is recent
    r = api.post(
        f"/api/v1/datasets/{dataset_id}/measurements",
        content=_rows(range(4, 7)),
        headers={"content-type": "text/csv"},
    )
    assert r.status_code == 201, r.text
    assert r.json()["extended_interval"] == "1"
    second = _gauges(api, dataset_id)
    assert second["spinlab_omega1_deg_s"] == pytest.approx(
        OMEGA_S * math.exp(-6 / TAU_DAYS), abs=0.008
    )
    assert second["spinlab_omega1_deg_s"] < first["spinlab_omega1_deg_s"] - 0.05
    assert second["spinlab_last_measurement_age_seconds"] == pytest.approx(_since(6), abs=120)
    assert second["spinlab_tau_days"] == pytest.approx(TAU_DAYS, rel=0.1)
    # |Ω| crossed the threshold ~1.8 days ago by the physics: the re-spin is overdue
    overdue = (CROSSING_DAYS - 12) * 86_400
    assert second["spinlab_respin_due_seconds"] < 0
    (overdue_item,) = api.get("/api/v1/watches").json()["items"]
    assert overdue_item["status"] == "overdue" and overdue_item["respin_due_in_days"] < 0
    assert second["spinlab_respin_due_seconds"] <= overdue + 0.3 * 86_400
    got = api.get(f"/api/v1/datasets/{dataset_id}/watch").json()
    low, high = got["latest"]["respin_interval"]
    assert _days_from_now(low) <= CROSSING_DAYS - 12 <= _days_from_now(high)
    assert _days_from_now(got["latest"]["respin_due_at"]) <= _days_from_now(
        got["latest"]["respin_median_at"]
    )

    # a spin-up on day 7 and three days of the new interval: the rate jumps back up and the
    # next crossing lies ~5.2 days ahead
    r = api.post(
        f"/api/v1/datasets/{dataset_id}/measurements",
        content=_rows(range(7, 11), spinup_day=7),
        headers={"content-type": "text/csv"},
    )
    assert r.status_code == 201, r.text
    assert r.json()["new_intervals"] == ["2"]
    third = _gauges(api, dataset_id)
    assert third["spinlab_omega1_deg_s"] == pytest.approx(
        OMEGA_S * math.exp(-3 / TAU_DAYS), abs=0.012
    )
    ahead = (7 + CROSSING_DAYS - 12) * 86_400
    assert 0 < third["spinlab_respin_due_seconds"] <= ahead + 0.3 * 86_400
    assert third["spinlab_respin_due_seconds"] > second["spinlab_respin_due_seconds"] + 4 * 86_400
    assert third["spinlab_last_measurement_age_seconds"] == pytest.approx(_since(10), abs=120)

    history = api.get(f"/api/v1/datasets/{dataset_id}/watch").json()["history"]
    assert [(h["revision"], h["interval_label"], h["n_points"]) for h in history] == [
        (1, "1", 4),
        (2, "1", 7),
        (3, "2", 4),
    ]
    assert all(h["tau_days"] is not None for h in history)

    # the Watch view's listing: the status now, and τ of each interval by its latest refit
    listing = api.get("/api/v1/watches", params={"figures": "true"}).json()
    assert listing["alert_horizon_days"] == 2.0
    (item,) = [i for i in listing["items"] if i["dataset_id"] == dataset_id]
    assert item["name"] == NAME and item["n_refits"] == 3
    assert item["status"] == "ok"
    assert item["respin_due_in_days"] == pytest.approx(third["spinlab_respin_due_seconds"] / 86_400,
                                                       abs=0.01)  # fmt: skip
    low, high = item["respin_interval_in_days"]
    assert low <= (7 + CROSSING_DAYS - 12) <= high
    trend = item["tau_trend"]
    assert [(p["interval_label"], p["n_points"], p["current"]) for p in trend] == [
        ("1", 7, False),
        ("2", 4, True),
    ]
    assert trend[0]["tau_days"] == pytest.approx(TAU_DAYS, rel=0.1)
    figure = item["tau_trend_figure"]
    assert [t["name"] for t in figure["data"]] == ["earlier intervals", "current interval"]
    assert figure["data"][0]["y"] == [trend[0]["tau_days"]]
    assert figure["config"]["displaylogo"] is False
    assert api.get("/api/v1/watches").json()["items"][0]["tau_trend_figure"] is None


def test_watch_options_validation_unknown_dataset_and_delete(api: TestClient) -> None:
    r = api.post(
        "/api/v1/datasets",
        files={"file": ("log.csv", _rows(range(3)), "text/csv")},
        data={"name": NAME},
    )
    dataset_id = r.json()["id"]
    bad = api.put(f"/api/v1/datasets/{dataset_id}/watch", json={"confidence": 1.5})
    assert bad.status_code == 422
    assert "confidence" in bad.json()["field"]
    # λ = 0.5: no rate decays exponentially, so the default threshold does not exist
    empty = api.put(f"/api/v1/datasets/{dataset_id}/watch", json={"lambda": 0.5})
    assert empty.status_code == 422, empty.text
    assert empty.json()["field"] == "lambda"
    assert api.get(f"/api/v1/datasets/{dataset_id}/watch").status_code == 404
    assert api.put("/api/v1/datasets/nope/watch", json={}).status_code == 404
    ok = api.put(
        f"/api/v1/datasets/{dataset_id}/watch",
        json={"threshold_deg_s": 0.2, "horizon_days": 10, "sigma_deg_s": 0.003},
    )
    assert ok.status_code == 200, ok.text
    assert ok.json()["options"]["threshold_deg_s"] == 0.2
    assert ok.json()["latest"]["threshold_deg_s"] == 0.2
    assert api.delete(f"/api/v1/datasets/{dataset_id}/watch").status_code == 204
    assert api.delete(f"/api/v1/datasets/{dataset_id}/watch").status_code == 404
    assert _gauges(api, dataset_id) == {}


def _app_on(database_url: str, tmp_path: Path, engine: Engine, *, runner: bool) -> TestClient:
    """An app whose refits go to a job from 5 points on; two of them may share a database."""
    settings = Settings(
        database_url=database_url,
        frontend_dist=tmp_path / "no-dist",
        admin_token=SecretStr(ADMIN_TOKEN),
        job_runner=runner,
        job_poll_interval_s=0.05,
        watch_refit_job_min_points=5,
    )
    return TestClient(create_app(settings, engine=engine), raise_server_exceptions=False,
                      headers=AUTH)  # fmt: skip


def _token_id_of(database_url: str, job_id: str) -> str | None:
    engine = make_engine(database_url)
    try:
        with engine.connect() as conn:
            token_id: str | None = conn.execute(
                sa.text("SELECT created_by_token_id FROM jobs WHERE id = :id"), {"id": job_id}
            ).scalar_one()
    finally:
        engine.dispose()
    return token_id


def _finished(client: TestClient, job_id: str, timeout_s: float = 60.0) -> dict[str, object]:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job: dict[str, object] = client.get(f"/api/v1/jobs/{job_id}").json()
        if job["status"] in ("succeeded", "failed", "cancelled"):
            return job
        time.sleep(0.05)
    raise TimeoutError(job_id)


def test_a_large_current_interval_is_refitted_by_a_job_that_stores_the_forecast(
    database_url: str, tmp_path: Path, compute_engine: Engine
) -> None:
    idle = _app_on(database_url, tmp_path, compute_engine, runner=False)
    running = _app_on(database_url, tmp_path, compute_engine, runner=True)
    with idle as api:
        r = api.post(
            "/api/v1/datasets",
            files={"file": ("log.csv", _rows(range(4)), "text/csv")},
            data={"name": NAME},
        )
        dataset_id = r.json()["id"]
        # 4 points, below the job size: refitted before the answer
        watch = api.put(f"/api/v1/datasets/{dataset_id}/watch", json={})
        assert watch.status_code == 200, watch.text
        assert watch.json()["latest"]["revision"] == 1

        # 6 points: the refit is a job, queued (no runner in this app) and named in the answer
        r = api.post(f"/api/v1/datasets/{dataset_id}/measurements", content=_rows(range(4, 6)),
                     headers={"content-type": "text/csv"})  # fmt: skip
        assert r.status_code == 201, r.text
        stale_job = r.json()["refit_job_id"]
        assert stale_job is not None
        job = api.get(f"/api/v1/jobs/{stale_job}").json()
        assert (job["kind"], job["status"]) == ("watch-refit", "queued")
        assert job["params"]["revision"] == 2 and job["params"]["n_points"] == 6
        # the queued job is the appending token's, by id, so its per-token cap counts it
        assert _token_id_of(database_url, stale_job) is not None
        assert api.get(f"/api/v1/datasets/{dataset_id}/watch").json()["latest"]["revision"] == 1

        # a spin-up and 4 points of a new interval: small again, refitted before the answer
        r = api.post(f"/api/v1/datasets/{dataset_id}/measurements",
                     content=_rows(range(6, 10), spinup_day=6),
                     headers={"content-type": "text/csv"})  # fmt: skip
        assert r.status_code == 201, r.text
        assert r.json()["new_intervals"] == ["2"] and r.json()["refit_job_id"] is None
        latest = api.get(f"/api/v1/datasets/{dataset_id}/watch").json()["latest"]
        assert (latest["revision"], latest["interval_label"]) == (3, "2")

        # the kind is the system's own: clients neither submit nor resubmit it
        refused = api.post("/api/v1/jobs", json={"kind": "watch-refit", "params": {}})
        assert refused.status_code == 422 and refused.json()["field"] == "kind"
        kinds = {k["kind"] for k in api.get("/api/v1/jobs/kinds").json()["items"]}
        assert "watch-refit" not in kinds and "refit" in kinds

    with running as api:
        # the queued job runs now, and does not put the older revision's forecast over the
        # newer one
        job = _finished(api, stale_job)
        assert job["status"] == "succeeded", job["error"]
        result = job["result"]
        assert isinstance(result, dict) and result["stored"] is False
        assert "later revision 3" in result["reason"]
        got = api.get(f"/api/v1/datasets/{dataset_id}/watch").json()
        assert [h["revision"] for h in got["history"]] == [1, 3]
        assert api.post(f"/api/v1/jobs/{stale_job}/resubmit").status_code == 409

        # two more days of interval 2 (6 points): a job again, which this app's runner runs
        r = api.post(f"/api/v1/datasets/{dataset_id}/measurements",
                     content=_rows(range(10, 12), spinup_day=6),
                     headers={"content-type": "text/csv"})  # fmt: skip
        assert r.status_code == 201, r.text
        job = _finished(api, r.json()["refit_job_id"])
        assert job["status"] == "succeeded", job["error"]
        result = job["result"]
        assert isinstance(result, dict) and result["stored"] is True
        got = api.get(f"/api/v1/datasets/{dataset_id}/watch").json()
        latest = got["latest"]
        assert [h["revision"] for h in got["history"]] == [1, 3, 4]
        assert (latest["interval_label"], latest["n_points"]) == ("2", 6)
        assert latest["tau_days"] == pytest.approx(result["tau_days"], rel=1e-12)
        assert latest["tau_days"] == pytest.approx(TAU_DAYS, rel=0.15)
        assert latest["omega1_deg_s"] == pytest.approx(OMEGA_S * math.exp(-5 / TAU_DAYS), abs=0.01)
        # |Ω| reaches the threshold ~10.2 days after the spin-up on day 6 (12 days ago)
        ahead = (6 + CROSSING_DAYS - 12) * 86_400
        due = _gauges(api, dataset_id)["spinlab_respin_due_seconds"]
        assert 0 < due <= ahead + 0.3 * 86_400

        # options without a threshold are refused before a job is queued for them (λ = 0.5:
        # the domain is empty), and the watch keeps the options it had
        jobs_before = api.get("/api/v1/jobs").json()["total"]
        empty = api.put(f"/api/v1/datasets/{dataset_id}/watch", json={"lambda": 0.5})
        assert empty.status_code == 422, empty.text
        assert empty.json()["field"] == "lambda"
        assert api.get("/api/v1/jobs").json()["total"] == jobs_before
        kept = api.get(f"/api/v1/datasets/{dataset_id}/watch").json()["options"]
        assert kept["lambda"] == pytest.approx(0.056)
