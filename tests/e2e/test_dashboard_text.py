"""What the analyst reads on the page: user text shown as typed in charts and reports, job names
and seeds as stored, hidden intervals said to stay in the summary, help on derived quantities,
and problem messages in field labels and days.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from playwright.sync_api import Browser, Page, expect

pytestmark = pytest.mark.e2e

LINK = '<a href="https://evil.example/login">CLICK</a>'


def _auth(token: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {token}"}


def _hostile_log(tmp_path: Path) -> Path:
    log = tmp_path / "hostile.json"
    t = [0.0, 1.0, 2.0, 3.0, 4.0]
    log.write_text(
        json.dumps(
            {
                "name": "hostile labels",
                "intervals": [
                    {"label": LINK, "t_days": t, "omega1_deg_s": [0.4 * 0.9**x for x in t]},
                    {"label": "plain", "t_days": t, "omega1_deg_s": [0.38 * 0.88**x for x in t]},
                ],
            }
        ),
        encoding="utf-8",
    )
    return log


def test_a_label_with_markup_is_shown_as_text_in_the_charts_and_the_report(
    page: Page, browser: Browser, tmp_path: Path
) -> None:
    page.get_by_test_id("upload-input").set_input_files(_hostile_log(tmp_path))
    chart = page.locator('[data-testid="decay-chart"][data-state="drawn"]')
    expect(chart).to_be_visible()
    legend = chart.locator(".legend")
    expect(legend).to_contain_text(LINK)  # the characters typed, as text
    assert chart.locator("a").count() == 0
    assert page.locator('a[href*="evil.example"]').count() == 0

    with page.expect_download() as info:
        page.get_by_test_id("download-report").click()
    report = Path(info.value.path()).read_text(encoding="utf-8")
    viewer = browser.new_context()
    try:
        report_page = viewer.new_page()
        report_page.set_content(report)
        figures = report_page.locator(".figure[data-rendered='true']")
        expect(figures.first).to_be_visible()
        expect(report_page.locator(".figure .legend").first).to_contain_text(LINK)
        assert report_page.locator('.figure a[href*="evil.example"]').count() == 0
        # The shared config: no cloud button and no logo in the report's mode bar either.
        report_page.locator(".figure").first.hover()
        assert report_page.locator('.modebar-btn[data-title^="Share"]').count() == 0
        assert report_page.locator(".modebar-btn--logo").count() == 0
    finally:
        viewer.close()


def test_charts_offer_no_cloud_button_and_no_logo(page: Page) -> None:
    page.get_by_test_id("example-button").click()
    chart = page.locator('[data-testid="decay-chart"][data-state="drawn"]')
    expect(chart).to_be_visible()
    chart.hover()
    expect(chart.locator(".modebar-btn").first).to_be_attached()
    titles = chart.locator(".modebar-btn").evaluate_all(
        "buttons => buttons.map(b => b.getAttribute('data-title') || '')"
    )
    assert titles and not [t for t in titles if "Share" in t or "Chart Studio" in t], titles
    assert chart.locator(".modebar-btn--logo").count() == 0


def test_unticking_an_interval_says_the_summary_still_counts_it(page: Page) -> None:
    page.get_by_test_id("example-button").click()
    expect(page.get_by_test_id("summary-card")).to_be_visible()
    expect(page.get_by_test_id("summary-hidden-note")).to_have_count(0)
    checkbox = page.get_by_test_id("interval-visible").first
    expect(checkbox).to_have_attribute(
        "aria-label", "Show interval 1 on the charts (the summary still counts it)"
    )
    checkbox.uncheck()
    note = page.get_by_test_id("summary-hidden-note")
    expect(note).to_contain_text("1 interval hidden on the charts only")
    expect(note).to_contain_text("still counts all 6 intervals")
    # Every derived quantity of the card explains itself in one line.
    for term in page.get_by_test_id("summary-card").locator("dt").all():
        assert (term.get_attribute("title") or "").strip(), term.inner_text()


def test_a_duration_past_the_synchronous_limit_speaks_days_and_labels(page: Page) -> None:
    page.get_by_test_id("workspace-tab-orientation").click()
    expect(page.get_by_test_id("orientation-param-lambda")).to_have_value("0.056")
    # The full equations run through the resonances now; what stops a long run on the page
    # is the synchronous duration bound, which must speak days and the field's label.
    page.get_by_test_id("orientation-param-duration").fill("200")
    page.get_by_test_id("orientation-run").click()
    beside = page.get_by_test_id("orientation-error-duration")
    expect(beside).to_contain_text("200 days")
    expect(beside).to_contain_text("30 days")
    assert "duration_days:" not in beside.inner_text()
    assert " s (" not in beside.inner_text()
    problem = page.get_by_test_id("orientation-problem")
    assert "duration_days:" not in problem.get_by_test_id("problem-detail").inner_text()


def test_job_names_and_seeds_are_shown_as_stored(page: Page, analyst_token: str) -> None:
    seed = 2**53 - 1
    body = {
        "kind": "monte-carlo",
        "name": "Seed check, κ₁ ±5 %",
        "params": {"model": "coaxial", "n_samples": 12, "seed": seed, "histogram_bins": 4,
                   "dispersions": [{"parameter": "a1", "scale": 0.01, "relative": True}]},
    }  # fmt: skip
    # Submitted by another client: the name comes from the server, not this browser.
    accepted = page.request.post("/api/v1/jobs", data=body, headers=_auth(analyst_token))
    assert accepted.status == 202, accepted.text()
    job_id = accepted.json()["id"]
    page.get_by_test_id("workspace-tab-jobs").click()
    row = page.locator(f'[data-testid="job-row"][data-job-id="{job_id}"]')
    expect(row.get_by_test_id("job-name")).to_have_text("Seed check, κ₁ ±5 %")
    row.click()
    detail = page.get_by_test_id("job-detail")
    expect(detail.get_by_test_id("job-detail-name")).to_contain_text("Seed check, κ₁ ±5 %")
    expect(detail).to_have_attribute("data-status", "succeeded", timeout=60_000)
    expect(page.get_by_test_id("monte-carlo-summary")).to_contain_text(f"seed {seed}")

    refused = page.request.post(
        "/api/v1/jobs",
        data={**body, "params": {**body["params"], "seed": 1352920788587259777}},
        headers=_auth(analyst_token),
    )
    assert refused.status == 422 and "2⁵³" in refused.json()["detail"]
