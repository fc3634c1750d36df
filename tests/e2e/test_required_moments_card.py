"""The Orientation workspace's required-moments card (§4's check of (2.9)) in real Chromium."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from playwright.sync_api import Browser, Page, expect

pytestmark = pytest.mark.e2e

FIRST_NUMBER = re.compile(r"[−-]?\d+(?:\.\d+)?(?:e[−-]?\d+)?")


def _number(text: str) -> float:
    match = FIRST_NUMBER.search(text)
    assert match is not None, f"no number in {text!r}"
    return float(match.group().replace("−", "-"))


def _open(page: Page) -> None:
    page.goto("/#/orientation")
    expect(page.get_by_test_id("orientation-workspace")).to_be_visible()
    expect(page.get_by_test_id("moments-tau")).to_have_value("5.9")


def test_the_card_answers_for_the_papers_fastest_decay_and_reports_it(
    page: Page, browser: Browser, tmp_path: Path, artifacts_dir: Path
) -> None:
    _open(page)
    page.get_by_test_id("moments-a").fill("2e5")
    page.get_by_test_id("moments-run").click()
    answer = page.get_by_test_id("moments-answer")
    expect(answer).to_be_visible()
    # τ = 5.9 d over 10 d from 0.45 deg/s: k/A = 1/τ, M_c/A = −Ω₀(1 − e^(−T/τ))/T.
    assert _number(page.get_by_test_id("moments-linear").inner_text()) == pytest.approx(0.1695)
    assert _number(page.get_by_test_id("moments-constant").inner_text()) == pytest.approx(-0.03674)
    assert _number(page.get_by_test_id("moments-linear-si").inner_text()) == pytest.approx(
        2e5 / (5.9 * 86400), rel=1e-3
    )
    expect(page.get_by_test_id("moments-constant-si")).to_contain_text("N·m")
    assert _number(page.get_by_test_id("moments-gap").inner_text()) == pytest.approx(0.0749)
    expect(page.get_by_test_id("moments-reading")).to_contain_text("4.31 days in")
    chart = page.locator('[data-testid="moments-chart"][data-state="drawn"]')
    expect(chart).to_be_visible()
    expect(chart.locator(".scatterlayer .trace")).to_have_count(3)
    page.get_by_test_id("required-moments").screenshot(
        path=str(artifacts_dir / "required-moments-1440.png")
    )

    with page.expect_download() as download_info:
        page.get_by_test_id("moments-report").click()
    download = download_info.value
    assert download.suggested_filename == "spinlab-required-moments-tau-5.9d.html"
    report = tmp_path / "report.html"
    download.save_as(report)
    html = report.read_text(encoding="utf-8")
    replay = re.search(r'id="spinlab-replay">(.*?)</script>', html, re.S)
    assert replay is not None
    assert json.loads(replay.group(1)) == {
        "kind": "orientation-required-moments",
        "inputs": {
            "tau_days": 5.9,
            "omega_initial_deg_s": 0.45,
            "interval_days": 10.0,
            "a_kg_m2": 200000.0,
        },
    }
    context = browser.new_context(offline=True)
    try:
        offline = context.new_page()
        offline.goto(report.as_uri())
        figure = offline.locator(".figure")
        expect(figure).to_have_count(1)
        expect(figure).to_have_attribute("data-rendered", "true")
    finally:
        context.close()


def test_a_wrong_value_is_marked_on_its_field_and_nothing_is_asked(page: Page) -> None:
    _open(page)
    requests: list[str] = []
    page.on("request", lambda r: requests.append(r.url) if "required-moments" in r.url else None)
    page.get_by_test_id("moments-tau").fill("0")
    page.get_by_test_id("moments-omegaInitial").fill("0")
    page.get_by_test_id("moments-run").click()
    expect(page.locator("#moments-tau-error")).to_contain_text("τ must be positive")
    expect(page.locator("#moments-omegaInitial-error")).to_contain_text("nothing to brake")
    expect(page.get_by_test_id("moments-answer")).to_have_count(0)
    assert requests == []


def test_the_routes_own_limit_comes_back_on_the_field(page: Page) -> None:
    _open(page)
    page.get_by_test_id("moments-tau").fill("1e6")  # over the route's 1e5 days
    page.get_by_test_id("moments-run").click()
    problem = page.get_by_test_id("moments-problem")
    expect(problem).to_be_visible()
    expect(problem.get_by_test_id("problem-location")).to_contain_text("tau_days")
    expect(page.locator("#moments-tau-error")).to_be_visible()
    expect(page.get_by_test_id("moments-answer")).to_have_count(0)


def test_the_card_fits_a_phone(page: Page, artifacts_dir: Path) -> None:
    page.set_viewport_size({"width": 390, "height": 844})
    _open(page)
    page.get_by_test_id("moments-run").click()
    expect(page.locator('[data-testid="moments-chart"][data-state="drawn"]')).to_be_visible()
    page.wait_for_timeout(300)  # plotly's resize after the layout settles
    scroll_width, inner_width = page.evaluate(
        "() => [document.documentElement.scrollWidth, window.innerWidth]"
    )
    assert scroll_width <= inner_width
    # Without A the answer is per unit A only: no empty N·m rows.
    expect(page.get_by_test_id("moments-linear-si")).to_have_count(0)
    expect(page.get_by_test_id("moments-constant-si")).to_have_count(0)
    title = page.locator('[data-testid="moments-chart"] .g-gtitle text')
    expect(title).not_to_contain_text("…")
    page.get_by_test_id("required-moments").screenshot(
        path=str(artifacts_dir / "required-moments-390.png")
    )
