"""The Jobs workspace in real Chromium against the real server and its job runner.

A Monte Carlo study submitted from the page is followed to its percentiles; a long study is left
(another workspace, then a reload) and found again from the ids this browser keeps, still
running, and cancelled from the page.
"""

from __future__ import annotations

import json
import re
import time
from pathlib import Path
from typing import Any

import pytest
from playwright.sync_api import Locator, Page, expect

pytestmark = pytest.mark.e2e

# A coaxial study takes a few milliseconds a sample once the workers are warm (more under
# load): 4,000 samples in 64 steps last long enough for several polls to see the bar move.
COAXIAL_SAMPLES = 4_000
# The satellite's full equations take about 0.15 s a sample: 2,000 samples run for minutes,
# so the study is still running when it is cancelled.
SATELLITE_SAMPLES = 2_000
FINISH_TIMEOUT_S = 240.0
STORAGE_KEY = "spinlab.jobs.submitted"
FIRST_NUMBER = re.compile(r"[−-]?\d+(?:\.\d+)?(?:e[−+-]?\d+)?")


def _open_jobs(page: Page) -> None:
    page.get_by_test_id("workspace-tab-jobs").click()
    expect(page.get_by_test_id("jobs-workspace")).to_be_visible()


def _progress(bar: Locator) -> tuple[int, int]:
    done = bar.get_attribute("data-done")
    total = bar.get_attribute("data-total")
    assert done is not None and total is not None
    return int(done), int(total)


def _number(text: str) -> float:
    match = FIRST_NUMBER.search(text)
    assert match is not None, f"no number in {text!r}"
    return float(match.group().replace("−", "-"))


def _api_job(page: Page, token: str, job_id: str) -> dict[str, object]:
    response = page.request.get(
        f"/api/v1/jobs/{job_id}", headers={"Authorization": f"Bearer {token}"}
    )
    assert response.ok, response.status
    job: dict[str, object] = response.json()
    return job


def _tracked_ids(page: Page) -> list[str]:
    stored = page.evaluate(f"() => window.localStorage.getItem({json.dumps(STORAGE_KEY)})")
    assert isinstance(stored, str), "nothing is kept in localStorage"
    return [entry["id"] for entry in json.loads(stored)]


def _submitted_job(page: Page) -> tuple[Locator, str]:
    detail = page.get_by_test_id("job-detail")
    expect(detail).to_have_attribute("data-status", re.compile("queued|running"))
    job_id = detail.get_attribute("data-job-id")
    assert job_id
    return detail, job_id


def test_monte_carlo_from_the_form_shows_progress_and_its_percentiles(
    page: Page, analyst_token: str, artifacts_dir: Path
) -> None:
    _open_jobs(page)
    form = page.get_by_test_id("monte-carlo-form")
    form.get_by_test_id("mc-samples").fill(str(COAXIAL_SAMPLES))
    form.get_by_test_id("mc-seed").fill("19860219")
    form.get_by_test_id("mc-submit").click()

    detail, job_id = _submitted_job(page)
    assert job_id in _tracked_ids(page)
    row = page.locator(f'[data-testid="job-row"][data-job-id="{job_id}"]')
    expect(row.get_by_test_id("job-submitted-here")).to_be_visible()

    bar = detail.get_by_test_id("job-progress-bar")
    seen: set[int] = set()
    eta_sources: set[str] = set()
    total = 0
    deadline = time.monotonic() + FINISH_TIMEOUT_S
    while (status := detail.get_attribute("data-status")) != "succeeded":
        # One reading per round: the job may finish between two readings of the attribute.
        assert status in ("queued", "running"), detail.inner_text()
        assert time.monotonic() < deadline, f"the job did not finish: {sorted(seen)}"
        done, total = _progress(bar)
        seen.add(done)
        eta = detail.get_by_test_id("job-eta")
        if eta.count() == 1:
            source = eta.get_attribute("data-eta-source")
            if source is not None:
                eta_sources.add(source)
        time.sleep(0.1)
    assert total > 2
    assert _progress(bar) == (total, total)
    between = sorted(d for d in seen if 0 < d < total)
    assert len(between) >= 2, f"the bar did not move between empty and full: {sorted(seen)}"
    assert eta_sources & {"server", "observed"}, f"no time-left estimate was shown: {eta_sources}"
    expect(detail.get_by_test_id("job-status")).to_have_text("Done")

    summary = detail.get_by_test_id("monte-carlo-summary")
    expect(summary).to_be_visible()
    result = _api_job(page, analyst_token, job_id)["result"]
    assert isinstance(result, dict)
    assert result["n_samples"] == COAXIAL_SAMPLES
    expect(summary.get_by_test_id("mc-valid")).to_contain_text(f"of {COAXIAL_SAMPLES:,}")
    median = summary.locator('[data-testid="percentile-value"][data-p="50"]')
    assert _number(median.inner_text()) == pytest.approx(result["percentiles"]["50"], rel=1e-3)

    # The figures are the server's (GET /jobs/{id}/figures), every one drawn.
    figures = page.request.get(
        f"/api/v1/jobs/{job_id}/figures", headers={"Authorization": f"Bearer {analyst_token}"}
    )
    assert figures.ok, figures.status
    names = sorted(figures.json()["figures"])
    assert names, "the server built no figure for the study"
    for name in names:
        chart = detail.locator(f'[data-testid="job-figure-{name}"][data-state="drawn"]')
        expect(chart).to_be_visible()
        expect(chart.locator(".main-svg").first).to_be_visible()
    page.screenshot(path=str(artifacts_dir / "jobs-result.png"), full_page=True)

    with page.expect_download() as info:
        detail.get_by_test_id("job-report").click()
    assert info.value.suggested_filename == f"spinlab-monte-carlo-{job_id[:8]}-report.html"
    report = Path(info.value.path()).read_text(encoding="utf-8")
    assert report.lstrip().lower().startswith("<!doctype html") and job_id in report


def test_running_job_is_found_again_after_leaving_and_reloading_then_cancelled(
    page: Page, analyst_token: str, artifacts_dir: Path
) -> None:
    _open_jobs(page)
    form = page.get_by_test_id("monte-carlo-form")
    form.get_by_test_id("mc-model").select_option("satellite")
    expect(form.get_by_test_id("mc-submit")).to_be_enabled()  # the paper's satellite is read
    form.get_by_test_id("mc-tau-method").select_option("full")
    form.get_by_test_id("mc-samples").fill(str(SATELLITE_SAMPLES))
    form.get_by_test_id("mc-submit").click()
    detail, job_id = _submitted_job(page)
    bar = detail.get_by_test_id("job-progress-bar")
    expect(bar).not_to_have_attribute("data-done", "0", timeout=120_000)
    assert job_id in _tracked_ids(page)

    # Leave for another workspace, then come back to the Jobs workspace and reload the page:
    # nothing in the address names the job, the browser's list of submitted jobs does.
    page.get_by_test_id("workspace-tab-spin-decay").click()
    expect(page.get_by_test_id("spin-decay-workspace")).to_be_visible()
    page.goto("/#/jobs")
    page.reload()
    expect(page.get_by_test_id("jobs-workspace")).to_be_visible()

    detail = page.get_by_test_id("job-detail")
    expect(detail).to_have_attribute("data-job-id", job_id)
    expect(detail).to_have_attribute("data-status", "running")
    expect(page.get_by_test_id("jobs-running-here")).to_be_visible()
    row = page.locator(f'[data-testid="job-row"][data-job-id="{job_id}"]')
    expect(row.get_by_test_id("job-submitted-here")).to_be_visible()
    bar = detail.get_by_test_id("job-progress-bar")
    done_after_reload, total = _progress(bar)
    assert done_after_reload < total
    deadline = time.monotonic() + 60
    while _progress(bar)[0] <= done_after_reload:
        assert time.monotonic() < deadline, "the progress did not move after the reload"
        time.sleep(0.2)
    eta = detail.get_by_test_id("job-eta")
    expect(eta).to_have_attribute("data-eta-source", re.compile("server|observed"))
    expect(eta).to_have_attribute("title", re.compile("Estimated"))
    page.screenshot(path=str(artifacts_dir / "jobs.png"), full_page=True)

    detail.get_by_test_id("job-cancel").click()
    expect(detail).to_have_attribute("data-status", "cancelled", timeout=30_000)
    expect(detail.get_by_test_id("job-status")).to_have_text("Cancelled")
    expect(detail.get_by_test_id("job-cancelled-note")).to_be_visible()
    expect(detail.get_by_test_id("job-cancel")).to_have_count(0)
    expect(row).to_have_attribute("data-status", "cancelled")
    job = _api_job(page, analyst_token, job_id)
    assert job["status"] == "cancelled" and job["result"] is None
    progress = job["progress"]
    assert isinstance(progress, dict) and progress["done"] < progress["total"]


def test_the_header_names_the_token_and_a_viewer_cannot_submit(
    anonymous_page: Page, live_server: Any
) -> None:
    page = anonymous_page
    created = page.request.post(
        "/api/v1/tokens",
        data={"name": "e2e-viewer", "role": "viewer"},
        headers={"Authorization": f"Bearer {live_server.admin_token}"},
    )
    assert created.ok, created.status
    page.goto(f"/#token={created.json()['token']}")
    expect(page.get_by_test_id("spin-decay-workspace")).to_be_visible()
    identity = page.get_by_test_id("header-identity")
    expect(identity).to_contain_text("e2e-viewer")
    expect(identity).to_have_attribute("data-role", "viewer")

    example = page.get_by_test_id("example-button")
    expect(example).to_be_disabled()
    expect(example).to_have_attribute("title", "viewers can read only")
    expect(page.get_by_test_id("upload-input")).to_be_disabled()

    _open_jobs(page)
    submit = page.get_by_test_id("mc-submit")
    expect(submit).to_be_disabled()
    expect(submit).to_have_attribute("title", "viewers can read only")
