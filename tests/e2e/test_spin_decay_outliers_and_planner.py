"""Spin decay in the browser: a click on a measured point excludes it and refits as a new fit
beside the old one (and a click on its cross includes it again); the re-spin planner draws the
server's forecast with its band and lists the schedule."""

from __future__ import annotations

from pathlib import Path

from playwright.sync_api import Locator, Page, expect


def _drawn_chart(page: Page, test_id: str) -> Locator:
    chart = page.locator(f'[data-testid="{test_id}"][data-state="drawn"]')
    expect(chart).to_be_visible()
    expect(chart.locator(".main-svg").first).to_be_visible()
    return chart


def _trace_index(chart: Locator, interval: str, role: str) -> int:
    index: int = chart.evaluate(
        "(graph, [interval, role]) => graph.data.findIndex("
        "t => t.meta && t.meta.interval === interval && t.meta.role === role)",
        [interval, role],
    )
    assert index >= 0, (interval, role)
    return index


def _click_point(page: Page, chart: Locator, trace: int, point: int) -> None:
    """Hovers and clicks the point where plotly drew it (its click comes from the drag layer
    above the points, so the mouse must be at the point's place)."""
    marker = chart.locator(".scatterlayer .trace").nth(trace).locator(".points path").nth(point)
    marker.scroll_into_view_if_needed()
    box = marker.bounding_box()
    assert box is not None
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    expect(chart.locator(".hovertext").first).to_be_visible()
    page.mouse.click(x, y)


def _fits(page: Page, token: str, dataset: str) -> list[dict[str, object]]:
    response = page.request.get(
        f"/api/v1/datasets/{dataset}/fits", headers={"Authorization": f"Bearer {token}"}
    )
    assert response.ok, response.status
    items: list[dict[str, object]] = response.json()["items"]
    return items


def test_clicking_a_point_excludes_it_as_a_new_fit_and_its_cross_includes_it_again(
    page: Page, analyst_token: str, artifacts_dir: Path
) -> None:
    page.goto("/")
    page.get_by_test_id("example-button").click()
    results = page.get_by_test_id("fit-results")
    expect(page.get_by_test_id("interval-row")).to_have_count(6)
    first_fit = results.get_attribute("data-fit-id")
    assert first_fit
    decay = _drawn_chart(page, "decay-chart")
    dataset = results.get_attribute("data-dataset-id")
    assert dataset

    # The last point of interval 4 (off the printed curve, see the README).
    _click_point(page, decay, _trace_index(decay, "interval 4", "measured"), 5)
    expect(results).not_to_have_attribute("data-fit-id", first_fit)
    expect(page.get_by_test_id("excluded-list")).to_have_text("interval 4 #5")
    row = page.locator('[data-testid="interval-row"][data-label="interval 4"]')
    expect(row.get_by_test_id("n-points")).to_have_text("5 of 6")
    second_fit = results.get_attribute("data-fit-id")
    assert second_fit and second_fit != first_fit

    # The table's statistics list the excluded point; the chart draws it as a cross.
    row.get_by_test_id("toggle-statistics").click()
    details = page.get_by_test_id("interval-statistics")
    expect(details.locator('[data-stat="excluded"] dd')).to_have_text("#5")
    expect(details.get_by_test_id("excluded-point")).to_have_count(1)
    decay = _drawn_chart(page, "decay-chart")
    cross = _trace_index(decay, "interval 4", "excluded")
    symbol = decay.evaluate("(g, i) => g.data[i].marker.symbol", cross)
    assert symbol.startswith("x")
    page.screenshot(path=str(artifacts_dir / "spin-decay-excluded-point.png"), full_page=True)

    # Both fits are stored; the first one unchanged, without exclusions.
    fits = {f["id"]: f for f in _fits(page, analyst_token, dataset)}
    assert {first_fit, second_fit} <= set(fits)
    assert fits[first_fit]["options"]["excluded_points"] == []  # type: ignore[index]
    assert fits[second_fit]["options"]["excluded_points"] == [  # type: ignore[index]
        {"interval": "interval 4", "index": 5}
    ]

    # A click on the cross includes the point again: a third fit, with every point.
    _click_point(page, decay, cross, 0)
    expect(results).not_to_have_attribute("data-fit-id", second_fit)
    expect(page.get_by_test_id("exclusion-bar")).to_have_count(0)
    expect(row.get_by_test_id("n-points")).to_have_text("6")
    assert len(_fits(page, analyst_token, dataset)) == 3


def test_the_respin_planner_shows_the_forecast_band_and_the_schedule(
    page: Page, artifacts_dir: Path
) -> None:
    page.goto("/")
    page.get_by_test_id("example-button").click()
    expect(page.get_by_test_id("interval-row")).to_have_count(6)
    planner = page.get_by_test_id("respin-planner")
    planner.get_by_test_id("respin-horizon").fill("40")
    planner.get_by_test_id("respin-confidence").fill("90")
    planner.get_by_test_id("respin-restored").fill("0.44")
    planner.get_by_test_id("plan-respin").click()

    chart = _drawn_chart(page, "respin-chart")
    roles = chart.evaluate("g => g.data.map(t => t.meta.role)")
    assert roles == ["band-upper", "band-lower", "median", "spin-up"]
    assert chart.evaluate("g => g.data[1].fill") == "tonexty"
    count = int(planner.get_by_test_id("respin-count").inner_text())
    assert count >= 2
    events = planner.get_by_test_id("respin-event")
    expect(events).to_have_count(count)
    expect(events.first.locator("td").nth(2)).to_have_text("0.4400")
    spinups = chart.evaluate("g => g.data[3].x.length")
    assert spinups == count
    planner.scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts_dir / "spin-decay-respin-planner.png"), full_page=True)

    # Out-of-range input is named on its field, and nothing is sent.
    planner.get_by_test_id("respin-confidence").fill("100")
    planner.get_by_test_id("plan-respin").click()
    expect(planner.locator(".field-error")).to_have_text("Confidence must be in (0, 100) %")

    # The report holds the same plan.
    planner.get_by_test_id("respin-confidence").fill("90")
    with page.expect_download() as download:
        planner.get_by_test_id("respin-report").click()
    html = Path(download.value.path()).read_text(encoding="utf-8")
    assert "Re-spin plan:" in html and "Forecast of |Ω|" in html
    assert "confidence 0.9 per free interval" in html
