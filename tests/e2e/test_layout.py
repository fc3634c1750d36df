"""Every workspace fits a phone (390×844) and a small laptop (1024×768) without sideways
scrolling, and no heading changes its symbols to upper case. At both sizes the workspace tabs
collapse into a menu, and no chart's title runs past its chart.

At 390 px the page was 658 px wide: "Jobs", "API docs" and "Sign out" were off-screen and tables
were cut. Each workspace is checked with content on it (a fit, a simulation, a small map), so
that charts and tables are measured, not only the empty forms.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from playwright.sync_api import Page, expect

pytestmark = pytest.mark.e2e

SIZES = [(390, 844), (1024, 768)]
OVERFLOW = "() => [document.documentElement.scrollWidth, window.innerWidth]"
# Headings and labels whose text holds a letter that upper case would change into another
# symbol of the papers (ω₁ → Ω₁, θ(t) → Θ(T)), with their computed text-transform.
TRANSFORMED = """() => [...document.querySelectorAll('h1, h2, h3, h4, th, dt, legend, label')]
  .filter(e => /[α-ωϑ₀-₉]|\\(t\\)/.test(e.textContent) &&
               getComputedStyle(e).textTransform !== 'none')
  .map(e => e.textContent.trim())"""


LONG_NAMED_LOG = {
    "name": "Salyut-7–Kosmos-1686 re-reduced telemetry, October–November 1986, second pass",
    "intervals": [{"label": "one", "t_days": [0, 1, 2, 3], "omega1_deg_s": [0.4, 0.36, 0.33, 0.3]}],
}


def _fill_in(page: Page, workspace: str, token: str) -> None:
    if workspace == "spin-decay":
        # A second dataset with a long name: the compare card's dataset select was as wide
        # as its longest option and made the page 458 px wide at 390 px.
        upload = page.request.post(
            "/api/v1/datasets",
            headers={"Authorization": f"Bearer {token}"},
            multipart={
                "file": {
                    "name": "long.json",
                    "mimeType": "application/json",
                    "buffer": json.dumps(LONG_NAMED_LOG).encode(),
                },
                "name": LONG_NAMED_LOG["name"],
            },
        )
        assert upload.ok, upload.text()
        page.reload()
        page.get_by_test_id("example-button").click()
        expect(page.get_by_test_id("summary-card")).to_be_visible()
        expect(page.locator('[data-testid="decay-chart"][data-state="drawn"]')).to_be_visible()
    elif workspace == "orientation":
        expect(page.get_by_test_id("orientation-param-lambda")).to_have_value("0.056")
        page.get_by_test_id("orientation-param-duration").fill("1")
        page.get_by_test_id("orientation-run").click()
        expect(page.get_by_test_id("orientation-results")).to_be_visible()
        # The required-moments card with its answer and chart, below the simulation.
        page.get_by_test_id("moments-a").fill("200000")
        page.get_by_test_id("moments-run").click()
        expect(page.locator('[data-testid="moments-chart"][data-state="drawn"]')).to_be_visible()
    elif workspace == "design-space":
        expect(page.get_by_test_id("field-base.a1")).to_have_value("2.5")
        page.get_by_test_id("field-n_a").fill("8")
        page.get_by_test_id("field-n_c").fill("8")
        page.get_by_test_id("compute-map").click()
        expect(page.locator('[data-testid="map-chart"][data-state="drawn"]')).to_be_visible()
    elif workspace == "watch":
        # its cards when another test watched a dataset, else the empty state: both measured
        expect(page.get_by_test_id("watch-stream")).to_have_attribute("data-state", "live")
    else:
        # A finished study: its result tables and charts are measured too.
        form = page.get_by_test_id("monte-carlo-form")
        form.get_by_test_id("mc-samples").fill("40")
        form.get_by_test_id("mc-submit").click()
        detail = page.get_by_test_id("job-detail")
        expect(detail).to_have_attribute("data-status", "succeeded", timeout=60_000)
        expect(page.get_by_test_id("percentile-table")).to_be_visible()


WORKSPACES = ("spin-decay", "orientation", "design-space", "watch", "jobs")
# Every drawn chart's title (and subtitle) box against the chart's own box.
TITLES_PAST_CHART = """() => [...document.querySelectorAll('.js-plotly-plot')].flatMap(chart => {
  const box = chart.getBoundingClientRect();
  return [...chart.querySelectorAll('.g-gtitle text')]
    .filter(t => t.textContent.trim() !== '')
    .filter(t => { const r = t.getBoundingClientRect();
                   return r.left < box.left - 1 || r.right > box.right + 1; })
    .map(t => t.textContent);
})"""


def _open(page: Page, workspace: str) -> None:
    """Go to a workspace as an analyst does at this size: by its tab, or through the menu."""
    menu = page.get_by_test_id("workspace-menu-button")
    if menu.is_visible():
        menu.click()
    page.get_by_test_id(f"workspace-tab-{workspace}").click()


@pytest.mark.parametrize("workspace", WORKSPACES)
@pytest.mark.parametrize(("width", "height"), SIZES, ids=[f"{w}x{h}" for w, h in SIZES])
def test_no_workspace_overflows_the_viewport(
    page: Page,
    width: int,
    height: int,
    workspace: str,
    analyst_token: str,
    artifacts_dir: Path,
) -> None:
    page.set_viewport_size({"width": width, "height": height})
    _open(page, workspace)
    tab = page.get_by_test_id(f"workspace-tab-{workspace}")
    expect(tab).to_have_attribute("aria-current", "page")
    _fill_in(page, workspace, analyst_token)
    page.wait_for_timeout(300)  # plotly's resize after the layout settles
    scroll_width, inner_width = page.evaluate(OVERFLOW)
    assert scroll_width <= inner_width, f"{workspace} at {width}×{height}: {scroll_width} px"
    # The header's links stay on screen (the tabs scroll in their own row).
    box = page.get_by_test_id("sign-out").bounding_box()
    assert box is not None and box["x"] + box["width"] <= inner_width
    assert page.evaluate(TRANSFORMED) == []
    assert page.evaluate(TITLES_PAST_CHART) == [], f"{workspace} at {width}×{height}"
    page.screenshot(path=str(artifacts_dir / f"layout-{workspace}-{width}.png"), full_page=True)


@pytest.mark.parametrize(("width", "height"), SIZES, ids=[f"{w}x{h}" for w, h in SIZES])
def test_the_navigation_collapses_into_a_menu_that_opens_and_navigates(
    page: Page, width: int, height: int, artifacts_dir: Path
) -> None:
    page.set_viewport_size({"width": width, "height": height})
    menu = page.get_by_test_id("workspace-menu-button")
    switcher = page.get_by_test_id("workspace-switcher")
    # Collapsed: one button naming the workspace shown, no tabs, all in one header row.
    expect(menu).to_be_visible()
    expect(menu).to_have_attribute("aria-expanded", "false")
    expect(menu).to_contain_text("Spin decay")
    expect(switcher).to_be_hidden()
    header = page.locator(".app-header").bounding_box()
    assert header is not None and header["height"] <= 60, header
    page.screenshot(path=str(artifacts_dir / f"nav-collapsed-{width}.png"))

    menu.click()
    expect(menu).to_have_attribute("aria-expanded", "true")
    for workspace in WORKSPACES:
        expect(page.get_by_test_id(f"workspace-tab-{workspace}")).to_be_visible()
        box = page.get_by_test_id(f"workspace-tab-{workspace}").bounding_box()
        assert box is not None and box["x"] + box["width"] <= width
    if width < 480:  # who is signed in moves from the header into the menu
        expect(page.get_by_test_id("menu-identity")).to_contain_text("Signed in as")
    page.screenshot(path=str(artifacts_dir / f"nav-open-{width}.png"))

    page.get_by_test_id("workspace-tab-orientation").click()
    expect(page.get_by_test_id("workspace-tab-orientation")).to_have_attribute(
        "aria-current", "page"
    )
    expect(switcher).to_be_hidden()
    expect(menu).to_contain_text("Orientation")
    expect(page.get_by_test_id("orientation-param-lambda")).to_be_visible()
    # Escape closes an open menu without navigating.
    menu.click()
    expect(switcher).to_be_visible()
    page.keyboard.press("Escape")
    expect(switcher).to_be_hidden()


def test_wide_windows_keep_the_tabs(page: Page) -> None:
    page.set_viewport_size({"width": 1440, "height": 900})
    expect(page.get_by_test_id("workspace-menu-button")).to_be_hidden()
    expect(page.get_by_test_id("workspace-tab-jobs")).to_be_visible()
