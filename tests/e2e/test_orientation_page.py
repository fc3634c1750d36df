"""The Orientation regime workspace in real Chromium against the real server."""

from __future__ import annotations

import csv
import io
import json
import re
from pathlib import Path

import pytest
from playwright.sync_api import Browser, Locator, Page, expect

pytestmark = pytest.mark.e2e

FIRST_NUMBER = re.compile(r"[−-]?\d+(?:\.\d+)?(?:e[−-]?\d+)?")


def _number(text: str) -> float:
    match = FIRST_NUMBER.search(text)
    assert match is not None, f"no number in {text!r}"
    return float(match.group().replace("−", "-"))


def _drawn_chart(page: Page, test_id: str) -> Locator:
    chart = page.locator(f'[data-testid="{test_id}"][data-state="drawn"]')
    expect(chart).to_be_visible()
    expect(chart.locator(".main-svg").first).to_be_visible()
    return chart


def _traces(chart: Locator) -> int:
    return chart.locator(".scatterlayer .trace").count()


def _open(page: Page) -> None:
    page.goto("/#/orientation")
    expect(page.get_by_test_id("workspace-tab-orientation")).to_have_attribute(
        "aria-current", "page"
    )
    expect(page.get_by_test_id("orientation-workspace")).to_be_visible()
    # The preset has arrived when the form shows the paper's flywheel.
    expect(page.get_by_test_id("orientation-param-jOverA")).to_have_value("0.043")


def _fill(page: Page, field: str, value: str) -> None:
    page.get_by_test_id(f"orientation-param-{field}").fill(value)


def test_simulation_from_the_page_draws_every_chart(page: Page, artifacts_dir: Path) -> None:
    _open(page)
    expect(page.get_by_test_id("orientation-param-lambda")).to_have_value("0.056")
    beta0 = _drawn_chart(page, "beta0-chart")
    assert _traces(beta0) == 2, "β₀(Ω) and the resonance markers"

    page.get_by_test_id("orientation-run").click()

    results = page.get_by_test_id("orientation-results")
    expect(results).to_have_attribute("data-kind", "simulation")
    omega = _drawn_chart(page, "omega-chart")
    assert _traces(omega) == 4, "raw ω₁, trend, averaged law, closed form"
    assert _traces(_drawn_chart(page, "orientation-error-chart")) == 2
    assert _traces(_drawn_chart(page, "residuals-chart")) == 2  # closed form: legend only
    beta0 = _drawn_chart(page, "beta0-chart")
    expect(beta0.locator(".shapelayer path").first).to_be_attached()  # the domain band
    expect(omega.locator(".xtitle")).to_have_text("t (days)")
    expect(omega.locator(".ytitle")).to_have_text("Ω, ω₁ (deg/s)")

    tau = _number(page.get_by_test_id("orientation-fitted-tau").inner_text())
    assert tau == pytest.approx(8.5, abs=0.3)
    assert _number(page.get_by_test_id("orientation-deviation").inner_text()) < 0.043

    # Hover values: sweeping down the middle of the spin-rate chart meets a curve and shows
    # its value with the unit.
    box = omega.locator(".nsewdrag").first.bounding_box()
    assert box is not None
    label = omega.locator(".hoverlayer .hovertext")
    for step in range(1, 40):
        page.mouse.move(box["x"] + box["width"] * 0.5, box["y"] + box["height"] * step / 40)
        if label.count():
            break
    expect(label.first).to_contain_text("deg/s")

    page.screenshot(path=str(artifacts_dir / "orientation.png"), full_page=True)

    with page.expect_download() as download_info:
        page.get_by_test_id("export-csv").click()
    download = download_info.value
    assert download.suggested_filename.endswith(".csv")
    rows = list(csv.DictReader(io.StringIO(Path(download.path()).read_text(encoding="utf-8"))))
    assert len(rows) == 2001
    assert float(rows[0]["t_days"]) == 0.0 and float(rows[-1]["t_days"]) == pytest.approx(10.0)
    assert float(rows[0]["omega1_deg_s"]) == pytest.approx(0.45)
    assert rows[0]["omega1_trend_deg_s"] == ""  # no revolution mean at the very start
    assert float(rows[1000]["residual_deg_s"]) == pytest.approx(0.0, abs=1e-3)


def test_report_of_the_simulation_renders_offline(
    page: Page, browser: Browser, tmp_path: Path
) -> None:
    _open(page)
    _fill(page, "duration", "2")
    page.get_by_test_id("orientation-run").click()
    _drawn_chart(page, "omega-chart")
    with page.expect_download() as download_info:
        page.get_by_test_id("download-report").click()
    download = download_info.value
    assert download.suggested_filename.endswith("-report.html")
    report = tmp_path / "report.html"
    download.save_as(report)
    html = report.read_text(encoding="utf-8")
    replay = re.search(r'id="spinlab-replay">(.*?)</script>', html, re.S)
    assert replay is not None
    assert json.loads(replay.group(1))["kind"] == "orientation-simulation"

    context = browser.new_context(offline=True)
    try:
        offline = context.new_page()
        requests: list[str] = []
        offline.on("request", lambda request: requests.append(request.url))
        offline.goto(report.as_uri())
        figures = offline.locator(".figure")
        expect(figures).to_have_count(4)
        for index in range(4):
            expect(figures.nth(index)).to_have_attribute("data-rendered", "true")
        assert [url for url in requests if not url.startswith("file:")] == []
    finally:
        context.close()


def test_a_non_unit_axis_is_marked_on_its_field(page: Page) -> None:
    _open(page)
    _fill(page, "axis3", "1")
    page.get_by_test_id("orientation-run").click()
    problem = page.get_by_test_id("orientation-problem")
    expect(problem).to_be_visible()
    expect(problem.get_by_test_id("problem-location")).to_contain_text("damper.axis")
    expect(page.get_by_test_id("orientation-error-axis")).to_contain_text("unit vector")
    expect(page.get_by_test_id("orientation-results")).to_have_count(0)


def test_a_run_past_the_synchronous_limit_is_laid_beside_2_8_across_the_resonance(
    page: Page, artifacts_dir: Path
) -> None:
    # 12 days take Ω below the largest resonance at 10.31 days: the full equations run on, and
    # the page draws them beside (2.8) through the resonances.
    _open(page)
    _fill(page, "duration", "12")
    page.get_by_test_id("orientation-run").click()
    results = page.get_by_test_id("orientation-results")
    expect(results).to_have_attribute("data-kind", "simulation", timeout=60_000)
    across = _drawn_chart(page, "across-resonance-chart")
    assert _traces(across) >= 4, "full and averaged means, their deviation, the resonances"
    # the largest resonance at 10.31 days, the next l = 1 one (0.1143 deg/s) at 11.55 days
    warnings = page.get_by_test_id("orientation-warnings")
    expect(warnings).to_contain_text("passed 2 resonances")
    expect(warnings).to_contain_text("at t = 10.31 days")
    expect(page.get_by_test_id("orientation-crossing-deviation")).to_contain_text("→")
    page.screenshot(path=str(artifacts_dir / "orientation-across-resonance.png"), full_page=True)


def _averaged_fluid(page: Page) -> None:
    page.get_by_test_id("orientation-param-damperType").select_option("fluid")
    page.get_by_test_id("orientation-param-fluidModel").select_option("averaged")


def test_fluid_damper_in_the_full_equations_with_its_tensor(
    page: Page, artifacts_dir: Path
) -> None:
    _open(page)
    page.get_by_test_id("orientation-param-damperType").select_option("fluid")
    # The preset's cavity: R₂₂ = R₃₃ = half of (R₂₂ + R₃₃)/A, the rest 0; R₁₁ and an
    # off-diagonal entry (positive semi-definite with them) change the full equations only.
    expect(page.get_by_test_id("orientation-param-r22")).to_have_value("1.01055")
    expect(page.get_by_test_id("orientation-param-r11")).to_have_value("0")
    _fill(page, "r11", "0.5")
    _fill(page, "r12", "0.2")
    _fill(page, "duration", "4")
    page.get_by_test_id("orientation-run").click()
    results = page.get_by_test_id("orientation-results")
    expect(results).to_have_attribute("data-kind", "simulation", timeout=60_000)
    expect(results).to_contain_text("fluid damper")
    assert _traces(_drawn_chart(page, "omega-chart")) == 4
    tau = _number(page.get_by_test_id("orientation-fitted-tau").inner_text())
    assert tau == pytest.approx(8.5, abs=0.3)
    assert _number(page.get_by_test_id("orientation-deviation").inner_text()) < 0.016  # O(ε)
    expect(page.get_by_test_id("across-resonance-chart")).to_have_count(0)
    for width, height in ((1440, 900), (390, 844)):
        page.set_viewport_size({"width": width, "height": height})
        page.screenshot(path=str(artifacts_dir / f"orientation-fluid-{width}.png"), full_page=True)


def test_a_tensor_that_is_not_positive_is_marked_on_the_tensor(page: Page) -> None:
    _open(page)
    page.get_by_test_id("orientation-param-damperType").select_option("fluid")
    _fill(page, "r12", "5")
    page.get_by_test_id("orientation-run").click()
    expect(page.get_by_test_id("orientation-error-tensor")).to_contain_text(
        "positive semi-definite"
    )
    expect(page.get_by_test_id("orientation-results")).to_have_count(0)


def test_an_external_moment_alone_gives_its_tau(page: Page) -> None:
    # No damper (R = 0) and −kω₁ with k/A = 0.1/day: the full equations decay with τ = 10 days.
    _open(page)
    page.get_by_test_id("orientation-param-damperType").select_option("fluid")
    for field in ("r11", "r22", "r33", "r12", "r13", "r23"):
        _fill(page, field, "0")
    page.locator("summary", has_text="External moment about Ox₁").click()
    _fill(page, "momentLinear", "0.1")
    _fill(page, "duration", "2")
    page.get_by_test_id("orientation-run").click()
    expect(page.get_by_test_id("orientation-results")).to_have_attribute("data-kind", "simulation")
    tau = _number(page.get_by_test_id("orientation-fitted-tau").inner_text())
    assert tau == pytest.approx(10.0, abs=0.01)


def test_fluid_damper_shows_the_averaged_law(page: Page) -> None:
    _open(page)
    _averaged_fluid(page)
    page.get_by_test_id("orientation-param-law").select_option("closed-form")
    page.get_by_test_id("orientation-run").click()
    expect(page.get_by_test_id("orientation-results")).to_have_attribute("data-kind", "decay-law")
    assert _traces(_drawn_chart(page, "decay-law-chart")) == 2
    local_tau = page.get_by_test_id("orientation-local-tau").inner_text()
    assert _number(local_tau) == pytest.approx(8.5, abs=0.01)  # the preset's 1/(εα)
    expect(page.get_by_test_id("send-to-spin-decay")).to_have_count(0)


def test_simulated_omega1_is_fitted_in_the_spin_decay_workspace(
    page: Page, artifacts_dir: Path
) -> None:
    _open(page)
    page.get_by_test_id("orientation-run").click()
    simulated_tau = _number(page.get_by_test_id("orientation-fitted-tau").inner_text())

    page.get_by_test_id("send-to-spin-decay").click()

    expect(page.get_by_test_id("spin-decay-workspace")).to_be_visible()
    expect(page.get_by_test_id("workspace-tab-spin-decay")).to_have_attribute(
        "aria-current", "page"
    )
    selected = page.locator('[data-testid="dataset-item"].selected')
    expect(selected).to_contain_text("Simulated ω₁")
    expect(page.get_by_test_id("interval-row")).to_have_count(1)
    fitted = _number(page.get_by_test_id("tau-value").first.inner_text())
    assert fitted == pytest.approx(simulated_tau, rel=0.02)
    _drawn_chart(page, "decay-chart")
    page.screenshot(path=str(artifacts_dir / "orientation-sent-to-spin-decay.png"), full_page=True)


def test_an_empty_applicability_domain_is_shown_as_a_warning(page: Page) -> None:
    # λ = 0.2: no spin rate satisfies both conditions of the domain; the answer says so and the
    # page shows it, instead of only a flag in the JSON.
    _open(page)
    _fill(page, "lambda", "0.2")
    _averaged_fluid(page)
    page.get_by_test_id("orientation-run").click()
    expect(page.get_by_test_id("orientation-results")).to_have_attribute("data-kind", "decay-law")
    warnings = page.get_by_test_id("orientation-warnings")
    expect(warnings).to_contain_text("applicability domain of the exponential decay law (4.1)")
    expect(warnings).to_contain_text("is empty")


def test_a_decay_law_past_the_largest_resonance_shows_its_passages(
    page: Page, artifacts_dir: Path
) -> None:
    _open(page)
    _averaged_fluid(page)
    page.get_by_test_id("orientation-param-law").select_option("exact-average")
    _fill(page, "duration", "60")
    page.get_by_test_id("orientation-run").click()
    results = page.get_by_test_id("orientation-results")
    expect(results).to_have_attribute("data-kind", "decay-law")
    decay = _drawn_chart(page, "decay-law-chart")
    assert _traces(decay) == 4, "Ω, local τ, the resonances met, the passages"
    expect(page.get_by_test_id("orientation-resonances-passed")).to_contain_text("the first at")
    expect(results).to_contain_text("passed")
    page.screenshot(path=str(artifacts_dir / "orientation-resonances.png"), full_page=True)
