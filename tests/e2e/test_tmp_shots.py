from __future__ import annotations

from pathlib import Path

import pytest
from playwright.sync_api import Page, expect


@pytest.mark.parametrize("size", [(1440, 900), (390, 844)])
def test_shots(page: Page, artifacts_dir: Path, size: tuple[int, int]) -> None:
    page.set_viewport_size({"width": size[0], "height": size[1]})
    page.goto("/")
    page.get_by_test_id("example-button").click()
    expect(page.get_by_test_id("interval-row")).to_have_count(6)
    expect(page.locator('[data-testid="calendar-chart"][data-state="drawn"]')).to_be_visible()
    first = page.get_by_test_id("fit-results").get_attribute("data-fit-id") or ""
    page.get_by_role("button", name="Fit", exact=True).click()
    expect(page.get_by_test_id("fit-results")).not_to_have_attribute("data-fit-id", first)
    page.locator('[data-label="interval 4"] [data-testid="toggle-statistics"]').click()
    planner = page.get_by_test_id("respin-planner")
    planner.get_by_test_id("plan-respin").click()
    expect(page.locator('[data-testid="respin-chart"][data-state="drawn"]')).to_be_visible()
    compare = page.get_by_test_id("compare-fits")
    compare.get_by_test_id("compare-candidate").first.check()
    compare.get_by_test_id("compare-run").click()
    expect(page.locator('[data-testid="compare-tau-chart"][data-state="drawn"]')).to_be_visible()
    name = f"{size[0]}x{size[1]}"
    page.screenshot(path=str(artifacts_dir / f"shot-{name}-top.png"))
    page.get_by_test_id("interval-table").scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts_dir / f"shot-{name}-table.png"))
    planner.scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts_dir / f"shot-{name}-planner.png"))
    compare.scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts_dir / f"shot-{name}-compare.png"))
    page.get_by_test_id("calendar-chart").scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts_dir / f"shot-{name}-calendar.png"))
