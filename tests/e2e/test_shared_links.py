"""Shared links: a fit, a simulation and a design map (stored, and made by a job) opened from
their "Copy link" address in a new browser context, by another reader, show the same result
with the same numbers, and the map is interactive there (a cell click draws θ(t))."""

from __future__ import annotations

import json
import re
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from playwright.sync_api import Browser, Locator, Page, expect

pytestmark = pytest.mark.e2e

# The e2e fixtures' wait (tests/e2e/conftest.py).
TIMEOUT_MS = 60_000


def _api(server: Any, method: str, path: str, body: object | None = None) -> Any:
    request = urllib.request.Request(
        f"{server.base_url}/api/v1{path}",
        data=None if body is None else json.dumps(body).encode(),
        headers={
            "Authorization": f"Bearer {server.admin_token}",
            "Content-Type": "application/json",
        },
        method=method,
    )
    with urllib.request.urlopen(request, timeout=30) as response:
        return json.load(response)


@pytest.fixture(scope="module")
def viewer_token(live_server: Any) -> str:
    """Someone else, who may read but not compute: the reader of a shared link."""
    token: str = _api(live_server, "POST", "/tokens", {"name": "e2e-reader", "role": "viewer"})[
        "token"
    ]
    return token


@pytest.fixture
def open_elsewhere(browser: Browser, viewer_token: str, analyst_token: str) -> Iterator[Any]:
    """Opens a link in a new browser context (no storage shared with the sender's), signed
    in through the one-click login suffix of the address: as a viewer, who reads, or as
    another analyst (the curves of a map cell are a computation, which a viewer may not ask)."""
    contexts = []
    problems: list[str] = []

    def open_link(
        link: str, viewport: dict[str, int] | None = None, *, analyst: bool = False
    ) -> Page:
        context = browser.new_context(viewport=viewport or {"width": 1440, "height": 900})
        context.set_default_timeout(TIMEOUT_MS)
        contexts.append(context)
        page = context.new_page()
        page.on("pageerror", lambda error: problems.append(f"uncaught page error: {error}"))
        page.goto(f"{link}&token={analyst_token if analyst else viewer_token}")
        return page

    yield open_link
    for context in contexts:
        context.close()
    assert not problems, "\n".join(problems)


def _link(page: Page) -> str:
    button = page.get_by_test_id("copy-link")
    expect(button).to_be_visible()
    link = button.get_attribute("data-link")
    assert link is not None and link.startswith("http")
    assert "token" not in link, "a shared link never carries the sender's token"
    return link


def _texts(locator: Locator) -> list[str]:
    return [text.strip() for text in locator.all_inner_texts()]


def _drawn(page: Page, test_id: str) -> Locator:
    chart = page.locator(f'[data-testid="{test_id}"][data-state="drawn"]')
    expect(chart).to_be_visible()
    return chart


def test_a_shared_fit_opens_with_the_same_intervals(
    page: Page, open_elsewhere: Any, artifacts_dir: Path
) -> None:
    page.get_by_test_id("example-button").click()
    expect(page.get_by_test_id("interval-row")).to_have_count(6)
    results = page.get_by_test_id("fit-results")
    fit_id = results.get_attribute("data-fit-id")
    link = _link(page)
    assert re.search(rf"#/spin-decay/[0-9a-f]+/{fit_id}$", link), link
    taus = _texts(page.get_by_test_id("tau-value"))
    respins = _texts(page.get_by_test_id("respin-value"))

    # A reload of the sender's page shows the same fit.
    page.reload()
    expect(page.get_by_test_id("fit-results")).to_have_attribute("data-fit-id", fit_id or "")

    other = open_elsewhere(link)
    expect(other.get_by_test_id("fit-results")).to_have_attribute("data-fit-id", fit_id or "")
    expect(other.get_by_test_id("interval-row")).to_have_count(6)
    assert _texts(other.get_by_test_id("tau-value")) == taus
    assert _texts(other.get_by_test_id("respin-value")) == respins
    _drawn(other, "decay-chart")
    other.screenshot(path=str(artifacts_dir / "shared-fit.png"), full_page=True)

    # The older form of the link still opens the dataset.
    dataset = link.split("#/spin-decay/")[1].split("/")[0]
    older = open_elsewhere(link.split("#")[0] + f"#/spin-decay?dataset={dataset}")
    expect(older.get_by_test_id("interval-row")).to_have_count(6)
    assert _texts(older.get_by_test_id("tau-value")) == taus


def test_a_shared_simulation_opens_with_the_same_numbers(
    page: Page, open_elsewhere: Any, artifacts_dir: Path
) -> None:
    page.goto("/#/orientation")
    expect(page.get_by_test_id("orientation-param-jOverA")).to_have_value("0.043")
    page.get_by_test_id("orientation-param-duration").fill("3")
    page.get_by_test_id("orientation-run").click()
    expect(page.get_by_test_id("orientation-results")).to_have_attribute("data-kind", "simulation")
    link = _link(page)
    assert re.search(r"#/orientation/[0-9a-f]{32}$", link), link
    assert page.evaluate("location.hash") == "#" + link.split("#")[1]
    stats = _texts(page.locator("[data-testid=orientation-summary] dd"))

    other = open_elsewhere(link, {"width": 390, "height": 844})
    expect(other.get_by_test_id("orientation-results")).to_have_attribute("data-kind", "simulation")
    expect(other.get_by_test_id("orientation-param-duration")).to_have_value("3")
    assert _texts(other.locator("[data-testid=orientation-summary] dd")) == stats
    _drawn(other, "omega-chart")
    other.screenshot(path=str(artifacts_dir / "shared-simulation-390.png"), full_page=True)


def _map_numbers(page: Page) -> list[str]:
    expect(page.get_by_test_id("ranked-row").first).to_be_visible()
    return _texts(page.get_by_test_id("ranked-row"))


def _click_cell(page: Page, delta_c: float, delta_a: float) -> None:
    chart = _drawn(page, "map-chart")
    chart.scroll_into_view_if_needed()
    x, y = chart.evaluate(
        "(graph, [x, y]) => { const L = graph._fullLayout, box = graph.getBoundingClientRect();"
        " return [box.left + L._size.l + L.xaxis.l2p(x), box.top + L._size.t + L.yaxis.l2p(y)]; }",
        [delta_c, delta_a],
    )
    page.mouse.move(x, y)
    page.mouse.click(x, y)


def test_a_shared_map_and_a_jobs_map_open_interactive(
    page: Page, open_elsewhere: Any, live_server: Any, artifacts_dir: Path
) -> None:
    page.goto("/#/design-space")
    expect(page.get_by_test_id("field-base.a1")).to_have_value("2.5")
    page.get_by_test_id("field-n_a").fill("12")
    page.get_by_test_id("field-n_c").fill("10")
    page.get_by_test_id("compute-map").click()
    ranked = _map_numbers(page)
    link = _link(page)
    assert re.search(r"#/design-space/[0-9a-f]{32}$", link), link

    other = open_elsewhere(link, analyst=True)
    expect(other.get_by_test_id("field-n_a")).to_have_value("12")
    assert _map_numbers(other) == ranked
    assert (
        other.get_by_test_id("map-results").inner_text().splitlines()[:2]
        == (page.get_by_test_id("map-results").inner_text().splitlines()[:2])
    )
    _click_cell(other, 0.2, 0.1)
    expect(other.get_by_test_id("curve-chip")).to_have_count(1)
    _drawn(other, "curves-chart")
    other.screenshot(path=str(artifacts_dir / "shared-map.png"), full_page=True)

    # A map computed as a job: listed among the analyses, it opens in Design space from the
    # link of that entry, as interactive as a synchronous map.
    job = _api(live_server, "POST", "/jobs", {"kind": "design-map", "name": "shared job map",
                                             "params": {"n_a": 8, "n_c": 6}})  # fmt: skip
    deadline = time.monotonic() + 120
    while _api(live_server, "GET", f"/jobs/{job['id']}")["status"] != "succeeded":
        assert time.monotonic() < deadline, "the design-map job did not finish"
        time.sleep(0.3)
    listed = _api(live_server, "GET", "/analyses?kind=job:design-map")["items"]
    entry = next(item for item in listed if item["job_id"] == job["id"])
    job_link = link.split("#")[0] + entry["links"]["dashboard"]
    seen = open_elsewhere(job_link, {"width": 390, "height": 844}, analyst=True)
    expect(seen.get_by_test_id("map-job")).to_have_attribute("data-job-id", job["id"])
    expect(seen.get_by_test_id("map-results")).to_contain_text("8 × 6 cells")
    # The forms hold what the job computed.
    expect(seen.get_by_test_id("field-n_a")).to_have_value("8")
    assert _link(seen) == job_link
    _click_cell(seen, 0.2, 0.1)
    expect(seen.get_by_test_id("curve-chip")).to_have_count(1)
    _drawn(seen, "curves-chart")
    seen.screenshot(path=str(artifacts_dir / "shared-job-map-390.png"), full_page=True)
