"""Damper identification in the Orientation workspace: from a stored fit (the Spin decay
workspace links to it) or from typed values, and "Simulate with this damper"."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from playwright.sync_api import Page, expect

pytestmark = pytest.mark.e2e


def test_a_fits_damper_is_identified_and_simulated(page: Page, artifacts_dir: Path) -> None:
    page.get_by_test_id("example-button").click()
    expect(page.get_by_test_id("interval-row")).to_have_count(6)
    first_tau = page.get_by_test_id("tau-value").first.inner_text()
    page.get_by_test_id("identify-damper-link").click()

    expect(page.get_by_test_id("orientation-workspace")).to_be_visible()
    assert re.search(r"#/orientation/identify\?dataset=\w+&fit=\w+$", page.url), page.url
    panel = page.get_by_test_id("identify-panel")
    expect(panel).to_have_attribute("open", "")
    expect(page.get_by_test_id("identify-source")).to_have_value("fit")
    expect(page.get_by_test_id("orientation-param-jOverA")).to_have_value("0.043")
    page.get_by_test_id("identify-run").click()

    answer = page.get_by_test_id("identify-answer")
    expect(answer).to_be_visible()
    # The fit's first interval is the one identified: its τ heads the answer.
    tau = float(re.findall(r"\d+\.\d+", first_tau)[0])
    shown = float(re.findall(r"τ (\d+\.\d+)", answer.inner_text())[0])
    assert shown == pytest.approx(tau, abs=0.01)
    solutions = page.get_by_test_id("identify-solution")
    expect(solutions).to_have_count(2)  # κ₁ on either side of the fastest-damping value
    value = float(solutions.nth(1).get_by_test_id("identify-value").inner_text().split("=")[1])
    page.set_viewport_size({"width": 1440, "height": 900})
    panel.scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts_dir / "identify-1440.png"))

    solutions.nth(1).get_by_test_id("simulate-with-damper").click()
    kappa1 = float(page.get_by_test_id("orientation-param-kappa1").input_value())
    assert kappa1 == pytest.approx(value, rel=1e-3)
    # The run starts at the fit's highest rate and lasts one τ.
    duration = float(page.get_by_test_id("orientation-param-duration").input_value())
    assert duration == pytest.approx(tau, rel=0.01)
    page.get_by_test_id("orientation-run").click()
    expect(page.get_by_test_id("orientation-results")).to_have_attribute("data-kind", "simulation")
    expect(page.get_by_test_id("copy-link")).to_be_visible()
    assert re.search(r"#/orientation/[0-9a-f]{32}$", page.url), page.url


def test_typed_tau_is_identified_on_a_phone(page: Page, artifacts_dir: Path) -> None:
    page.set_viewport_size({"width": 390, "height": 844})
    page.goto("/#/orientation/identify")
    expect(page.get_by_test_id("orientation-param-jOverA")).to_have_value("0.043")
    expect(page.get_by_test_id("identify-source")).to_have_value("given")
    page.get_by_test_id("identify-tau").fill("9")
    page.get_by_test_id("identify-tauHi").fill("8")
    page.get_by_test_id("identify-run").click()
    expect(page.get_by_test_id("identify-panel")).to_contain_text("must be at least τ")
    page.get_by_test_id("identify-tauHi").fill("9.5")
    page.get_by_test_id("identify-run").click()
    expect(page.get_by_test_id("identify-solution")).to_have_count(2)
    expect(page.get_by_test_id("identify-message")).to_contain_text("κ₁")
    page.get_by_test_id("identify-answer").scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts_dir / "identify-390.png"))
