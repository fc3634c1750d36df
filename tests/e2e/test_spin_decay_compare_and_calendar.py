"""Spin decay in the browser: two fits of one log compared side by side (one chart, one table,
the differences with their uncertainty), and the calendar of a dated log linked to the
per-interval charts."""

from __future__ import annotations

from pathlib import Path

from playwright.sync_api import Locator, Page, expect


def _drawn_chart(page: Page, test_id: str) -> Locator:
    chart = page.locator(f'[data-testid="{test_id}"][data-state="drawn"]')
    expect(chart).to_be_visible()
    expect(chart.locator(".main-svg").first).to_be_visible()
    return chart


def test_two_fits_of_one_log_side_by_side(page: Page, artifacts_dir: Path) -> None:
    page.goto("/")
    page.get_by_test_id("example-button").click()
    expect(page.get_by_test_id("interval-row")).to_have_count(6)
    first = page.get_by_test_id("fit-results").get_attribute("data-fit-id")
    # A second fit of the same log, weighted.
    page.get_by_label("Weighted fit with measurement σ").check()
    page.get_by_role("button", name="Fit", exact=True).click()
    expect(page.get_by_test_id("fit-results")).not_to_have_attribute("data-fit-id", first or "")

    compare = page.get_by_test_id("compare-fits")
    candidates = compare.get_by_test_id("compare-candidate")
    expect(candidates).to_have_count(1)
    expect(candidates.first).to_have_attribute("data-fit-id", first or "")
    candidates.first.check()
    compare.get_by_test_id("compare-run").click()

    chart = _drawn_chart(page, "compare-tau-chart")
    assert chart.evaluate("g => g.data.length") == 2
    assert chart.evaluate("g => g.data[1].meta.fit_id") == first
    _drawn_chart(page, "compare-differences-chart")
    rows = compare.get_by_test_id("compare-row")
    expect(rows).to_have_count(6)
    expect(rows.first.locator("td")).to_have_count(3)  # τ of #1, τ of #2, Δτ
    expect(rows.first.get_by_test_id("compare-delta")).to_contain_text("±")
    expect(compare.get_by_text("same dataset", exact=False)).to_be_visible()
    compare.scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts_dir / "spin-decay-compare.png"), full_page=True)


def test_the_calendar_shows_the_log_on_its_dates_and_isolates_an_interval(
    page: Page, artifacts_dir: Path
) -> None:
    page.goto("/")
    page.get_by_test_id("example-button").click()
    expect(page.get_by_test_id("interval-row")).to_have_count(6)
    calendar = _drawn_chart(page, "calendar-chart")
    assert calendar.evaluate("g => g.layout.xaxis.type") == "date"
    roles = calendar.evaluate("g => g.data.map(t => t.meta.role)")
    assert roles.count("measured") == 6 and roles.count("fit") == 6
    assert roles.count("spin-up") == 1
    assert calendar.evaluate("g => g.data.find(t => t.meta.role === 'spin-up').x.length") == 5

    # A click on interval 3's measurements shows only interval 3 in the per-interval charts.
    index = calendar.evaluate(
        "g => g.data.findIndex(t => t.meta.role === 'measured' && t.meta.interval === 'interval 3')"
    )
    marker = calendar.locator(".scatterlayer .trace").nth(index).locator(".points path").first
    marker.scroll_into_view_if_needed()
    box = marker.bounding_box()
    assert box is not None
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    expect(calendar.locator(".hovertext").first).to_be_visible()
    page.mouse.click(x, y)
    toggles = page.get_by_test_id("interval-visible")
    expect(toggles.nth(2)).to_be_checked()
    for k in (0, 1, 3, 4, 5):
        expect(toggles.nth(k)).not_to_be_checked()
    page.screenshot(path=str(artifacts_dir / "spin-decay-calendar.png"), full_page=True)
