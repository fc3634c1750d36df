"""The Design space workspace in real Chromium against the real server."""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path
from typing import Any

import pytest
from playwright.sync_api import Locator, Page, Request, expect

pytestmark = pytest.mark.e2e

#: The paper example's illustrative candidates by rank (4.9): four in D, three in N.
RANKED = ["G", "E", "D", "F", "B", "C", "A"]


def _is_map_request(request: Request) -> bool:
    """A map computed at once: `POST /coaxial/design-map`, or (signed in) stored as an analysis."""
    path = request.url.split("?")[0]
    if request.method != "POST":
        return False
    if path.endswith("/coaxial/design-map"):
        return True
    body = request.post_data_json if path.endswith("/analyses") else None
    return isinstance(body, dict) and body.get("kind") == "design-map"


def _map_request(request: Request) -> dict[str, Any]:
    """The map's request body, whichever of the two routes carried it."""
    body = request.post_data_json
    assert isinstance(body, dict)
    inputs = body["inputs"] if request.url.split("?")[0].endswith("/analyses") else body
    assert isinstance(inputs, dict)
    return inputs


def _open(page: Page) -> None:
    page.goto("/#/design-space")
    expect(page.get_by_test_id("design-space-workspace")).to_be_visible()
    expect(page.get_by_test_id("workspace-tab-design-space")).to_have_attribute(
        "aria-current", "page"
    )
    # The forms hold the paper's example once the preset has arrived.
    expect(page.get_by_test_id("field-base.a1")).to_have_value("2.5")


def _drawn_chart(page: Page, test_id: str) -> Locator:
    chart = page.locator(f'[data-testid="{test_id}"][data-state="drawn"]')
    expect(chart).to_be_visible()
    expect(chart.locator(".main-svg").first).to_be_visible()
    return chart


def _click_data_point(page: Page, chart: Locator, delta_c: float, delta_a: float) -> None:
    """Click the map where (Δ_C, Δ_A) is drawn (the chart element is plotly's graph div)."""
    x, y = chart.evaluate(
        "(graph, [x, y]) => { const L = graph._fullLayout, box = graph.getBoundingClientRect();"
        " return [box.left + L._size.l + L.xaxis.l2p(x), box.top + L._size.t + L.yaxis.l2p(y)]; }",
        [delta_c, delta_a],
    )
    page.mouse.move(x, y)
    page.mouse.click(x, y)


def _compute_map(page: Page) -> Locator:
    page.get_by_test_id("compute-map").click()
    expect(page.get_by_test_id("ranked-row")).to_have_count(len(RANKED))
    return _drawn_chart(page, "map-chart")


def _download(page: Page, test_id: str) -> tuple[str, bytes]:
    with page.expect_download() as info:
        page.get_by_test_id(test_id).click()
    return info.value.suggested_filename, Path(info.value.path()).read_bytes()


def test_map_from_the_page_then_a_candidates_curve(page: Page, artifacts_dir: Path) -> None:
    _open(page)
    chart = _compute_map(page)

    rows = page.get_by_test_id("ranked-row")
    assert [rows.nth(i).get_attribute("data-label") for i in range(len(RANKED))] == RANKED
    assert [rows.nth(i).get_attribute("data-region") for i in range(len(RANKED))] == (
        ["D"] * 4 + ["N"] * 3
    )
    expect(chart.locator(".heatmaplayer")).to_have_count(1)
    expect(chart.locator(".legend")).to_contain_text("Δ_A = k·Δ_C (4.10)")
    expect(chart.locator(".annotation")).to_have_count(2)

    # Candidate 1 (G: Δ_A = 0.9, Δ_C = 0.02 kg·m²) on the map: its θ(t) appears.
    _click_data_point(page, chart, 0.02, 0.9)
    expect(page.get_by_test_id("curve-chip")).to_have_count(1)
    expect(page.get_by_test_id("curve-chip").first).to_have_attribute("data-label", "G")
    curves = _drawn_chart(page, "curves-chart")
    # Full equations, (4.4) and (3.10) for G and for the constant-inertia reference.
    expect(curves.locator(".scatterlayer .trace")).to_have_count(6)
    expect(curves.locator(".legend")).to_contain_text("1: G: full equations")
    expect(curves.locator(".legend")).to_contain_text("constant inertia: full equations")

    # A cell far from the candidates (the one centred on Δ_A = 6/63, Δ_C = 0.2), and a
    # candidate from the table: three curves compared.
    _click_data_point(page, chart, 0.2, 0.1)
    expect(page.get_by_test_id("curve-chip")).to_have_count(2)
    expect(page.get_by_test_id("curve-chip").nth(1)).to_have_attribute(
        "data-label", "cell Δ_A 0.0952, Δ_C 0.2"
    )
    page.locator('[data-testid="ranked-row"][data-label="A"]').get_by_test_id(
        "ranked-toggle"
    ).click()
    expect(page.get_by_test_id("curve-chip")).to_have_count(3)
    expect(curves.locator(".scatterlayer .trace")).to_have_count(12)
    expect(curves.locator(".legend")).to_contain_text("7: A: full equations")
    page.screenshot(path=str(artifacts_dir / "design-space.png"), full_page=True)

    # Overlapping oscillations are compared on their per-period envelope: one line a point.
    page.get_by_test_id("curves-view-envelope").click()
    envelope = page.locator('[data-testid="curves-chart"][data-state="drawn"]')
    expect(envelope.locator(".legend")).to_contain_text("1: G: envelope")
    expect(envelope.locator(".gtitle")).to_contain_text("Envelope of θ(t)")
    page.get_by_test_id("curves-view-curves").click()
    expect(envelope.locator(".legend")).to_contain_text("1: G: full equations")

    name, body = _download(page, "map-export-csv")
    assert name == "design-map-mean_theta2-64x64.csv"
    table = list(csv.DictReader(io.StringIO(body.decode("utf-8"))))
    assert len(table) == 64 * 64
    assert {row["region"] for row in table} == {"D", "N", "L"}
    # Cells on the line (4.10) are region L: on this grid (Δ_A = i/63, Δ_C = 0.3·j/63, k = 5/0.9)
    # those with i = 5j/3, thirteen of them, the constant-inertia cell among them.
    on_line = [
        (float(row["delta_a_kg_m2"]), float(row["delta_c_kg_m2"]))
        for row in table
        if row["region"] == "L"
    ]
    assert len(on_line) == 13 and (0.0, 0.0) in on_line
    assert all(abs(da - 5.0 / 0.9 * dc) < 1e-12 for da, dc in on_line)
    assert float(table[0]["mean_theta2_full_rad2"]) > 0

    name, body = _download(page, "curves-export-csv")
    samples = list(csv.DictReader(io.StringIO(body.decode("utf-8"))))
    assert [*dict.fromkeys(row["label"] for row in samples)] == [
        "G",
        "cell Δ_A 0.0952, Δ_C 0.2",
        "A",
        "constant inertia",
    ]
    assert len(samples) == 4 * 501

    name, body = _download(page, "map-export-png")
    assert name.endswith(".png") and body.startswith(b"\x89PNG\r\n\x1a\n")

    name, body = _download(page, "download-report")
    report = body.decode("utf-8")
    assert name.endswith("-report.html")
    assert 'id="spinlab-replay"' in report and '"kind":"coaxial-design-map"' in report
    # The report draws the curves of the candidates chosen on the page.
    assert '"curve_labels":["G","A"]' in report

    # Clicking the candidate again hides its curve.
    _click_data_point(page, chart, 0.02, 0.9)
    expect(page.get_by_test_id("curve-chip")).to_have_count(2)

    # A double click (plotly's autorange) keeps the map's extent: the line (4.10), which runs
    # on past the map, is drawn only inside it.
    box = chart.locator(".nsewdrag").first.bounding_box()
    assert box is not None
    page.mouse.dblclick(box["x"] + box["width"] * 0.9, box["y"] + box["height"] * 0.1)
    page.wait_for_timeout(500)
    y_range = chart.evaluate("graph => [...graph._fullLayout.yaxis.range]")
    # The map ends at Δ_A = 1.008 (plus the markers' padding); the whole line would reach 1.67.
    assert y_range[1] < 1.1, y_range


def test_candidates_from_csv_and_a_refused_range(
    page: Page, tmp_path: Path, artifacts_dir: Path
) -> None:
    _open(page)
    bad = tmp_path / "bad-candidates.csv"
    bad.write_text("label,delta_a,delta_c\nP,0.1,0.01\nQ,lots,0.02\n", encoding="utf-8")
    page.get_by_test_id("candidates-import").set_input_files(bad)
    expect(page.get_by_test_id("import-errors")).to_contain_text("line 3")
    expect(page.get_by_test_id("candidate-row")).to_have_count(7)  # the table is kept

    good = tmp_path / "candidates.csv"
    good.write_text(
        'label,delta_a,delta_c\nhigh,0.8,0.02\nlow,0.1,0.2\n"mid, moved",0.5,0.05\n',
        encoding="utf-8",
    )
    page.get_by_test_id("candidates-import").set_input_files(good)
    expect(page.get_by_test_id("import-errors")).to_have_count(0)
    expect(page.get_by_test_id("candidate-row")).to_have_count(3)
    page.get_by_test_id("candidate-add").click()
    added = page.get_by_test_id("candidate-row").nth(3)
    added.get_by_test_id("candidate-delta_a").fill("0.3")
    added.get_by_test_id("candidate-delta_c").fill("0.1")

    # A coarse map, then a range the server refuses: the problem names the field.
    page.get_by_test_id("field-n_a").fill("16")
    page.get_by_test_id("field-n_c").fill("12")
    page.get_by_test_id("compute-map").click()
    rows = page.get_by_test_id("ranked-row")
    expect(rows).to_have_count(4)
    expect(rows.first).to_have_attribute("data-label", "high")
    expect(rows.last).to_have_attribute("data-label", "low")
    _drawn_chart(page, "map-chart")
    expect(page.get_by_test_id("map-stale")).to_have_count(0)

    # An import can append to the list; the map and its ranking then say they are out of date
    # until the map is computed again.
    more = tmp_path / "more-candidates.csv"
    more.write_text("label,delta_a,delta_c\nextra,0.6,0.01\n", encoding="utf-8")
    page.get_by_test_id("candidates-import-mode").select_option("append")
    page.get_by_test_id("candidates-import").set_input_files(more)
    expect(page.get_by_test_id("candidate-row")).to_have_count(5)
    expect(page.get_by_test_id("map-stale")).to_contain_text("Out of date")
    expect(page.get_by_test_id("map-results")).to_have_attribute("data-stale", "true")
    page.get_by_test_id("compute-map").click()
    expect(rows).to_have_count(5)
    expect(page.get_by_test_id("map-stale")).to_have_count(0)

    page.get_by_test_id("field-delta_a_range.hi").fill("3")
    page.get_by_test_id("compute-map").click()
    problem = page.get_by_test_id("map-error")
    expect(problem).to_be_visible()
    expect(problem.get_by_test_id("problem-location")).to_contain_text("delta_a_range")
    expect(page.get_by_test_id("field-error").first).to_contain_text("final inertia")
    page.screenshot(path=str(artifacts_dir / "design-space-refused.png"), full_page=True)


def test_a_map_too_large_to_answer_at_once_runs_as_a_job(
    page: Page, analyst_token: str, artifacts_dir: Path
) -> None:
    _open(page)
    page.get_by_test_id("field-n_a").fill("80")
    page.get_by_test_id("field-n_c").fill("80")
    page.get_by_test_id("compute-map").click()
    # Straight to a job: no "Limit exceeded" problem to read first.
    job = page.get_by_test_id("map-job")
    expect(job).to_be_visible()
    expect(page.get_by_test_id("map-refused")).to_have_count(0)
    expect(page.get_by_test_id("map-error")).to_have_count(0)
    job_id = job.get_attribute("data-job-id")
    assert job_id
    progress = job.get_by_test_id("job-progress")
    expect(progress).to_be_visible()
    # 6400 cells in chunks of 256 cells (three rows of 80): many steps, not one.
    bar = progress.get_by_test_id("job-progress-bar")
    expect(bar).to_have_attribute("data-total", re.compile(r"^[1-9][0-9]+$"), timeout=15_000)
    # The first chunk is small (two rows): progress and a time left show within seconds.
    expect(bar).to_have_attribute("data-done", re.compile(r"^[1-9][0-9]*$"), timeout=10_000)
    expect(progress.get_by_test_id("job-eta")).to_be_visible(timeout=10_000)
    # The job carries its name for every browser.
    stored = page.request.get(
        f"/api/v1/jobs/{job_id}?result=false", headers={"Authorization": f"Bearer {analyst_token}"}
    ).json()
    assert stored["name"] == "Design map 80 × 80"

    # The page reloaded mid-run finds its job again and follows it to the end.
    page.reload()
    expect(page.get_by_test_id("map-job")).to_have_attribute("data-job-id", job_id)
    expect(page.get_by_test_id("job-progress")).to_have_attribute(
        "data-status", "succeeded", timeout=45_000
    )

    # The map is the server's figure of the job's result, drawn as the synchronous one.
    chart = _drawn_chart(page, "map-chart")
    expect(chart.locator(".heatmaplayer")).to_have_count(1)
    expect(page.get_by_test_id("map-results")).to_contain_text("80 × 80 cells")
    expect(page.get_by_test_id("ranked-row")).to_have_count(len(RANKED))
    page.screenshot(path=str(artifacts_dir / "design-space-job.png"), full_page=True)


def test_the_sign_of_the_transverse_rate_is_chosen_in_the_form_and_the_line_is_region_l(
    page: Page, artifacts_dir: Path
) -> None:
    _open(page)
    note = page.get_by_test_id("transverse-sign-note")
    expect(note).to_contain_text("q₂(0) = +1.1 rad/s")
    sign = page.get_by_test_id("field-transverse-sign")
    expect(sign).to_have_value("1")
    # A candidate exactly on the line Δ_A = k·Δ_C, k = 5/0.9.
    page.get_by_test_id("candidate-add").click()
    rows = page.get_by_test_id("candidate-row")
    last = rows.nth(rows.count() - 1)
    last.get_by_test_id("candidate-label").fill("on the line")
    last.get_by_test_id("candidate-delta_a").fill(repr(5.0 / 0.9 * 0.1))
    last.get_by_test_id("candidate-delta_c").fill("0.1")
    page.get_by_test_id("field-n_a").fill("8")
    page.get_by_test_id("field-n_c").fill("8")

    requests: list[dict[str, Any]] = []
    page.on(
        "request",
        lambda request: (
            requests.append(_map_request(request)) if _is_map_request(request) else None
        ),
    )
    sign.select_option("-1")
    page.get_by_test_id("compute-map").click()
    on_line = page.locator('[data-testid="ranked-row"][data-label="on the line"]')
    expect(on_line).to_have_attribute("data-region", "L")
    expect(on_line).to_contain_text("L — on the line")
    assert requests and requests[-1]["base"]["transverse_rate_sign"] == -1  # type: ignore[index]
    page.screenshot(path=str(artifacts_dir / "design-space-sign-and-line.png"), full_page=True)


def test_where_the_approximations_hold_from_the_page(page: Page, artifacts_dir: Path) -> None:
    _open(page)
    panel = page.get_by_test_id("approximation-errors")
    panel.get_by_test_id("approximations-values").fill("0.01, 0.02, 0.04, 0.08")
    panel.get_by_test_id("approximations-run").click()
    _drawn_chart(page, "approximations-chart")
    laws = panel.get_by_test_id("approximations-laws")
    fresnel = laws.locator('tr[data-closed-form="fresnel_angles_3_10"]')
    # The law printed beside the figure: error ∝ |G|^p with p near the theory's 2.
    law = fresnel.get_by_test_id("approximations-law").inner_text()
    match = re.search(r"\|G\|\^(\d\.\d\d)", law)
    assert match is not None, law
    assert float(match.group(1)) == pytest.approx(2.0, abs=0.1)
    expect(fresnel).to_contain_text("2")
    page.screenshot(path=str(artifacts_dir / "design-space-approximations.png"), full_page=True)
    page.set_viewport_size({"width": 390, "height": 844})
    _drawn_chart(page, "approximations-chart")
    # On a phone the table scrolls inside its card; the panel itself fits the screen.
    box = panel.bounding_box()
    assert box is not None and box["x"] + box["width"] <= 390
    panel.screenshot(path=str(artifacts_dir / "design-space-approximations-phone.png"))
    page.set_viewport_size({"width": 1440, "height": 900})

    # The other family: μ, with a first-order law for the averaged angles (4.4).
    panel.get_by_test_id("approximations-family").select_option("mu")
    expect(panel.get_by_test_id("approximations-values")).to_have_value("0.025, 0.05, 0.1, 0.2")
    panel.get_by_test_id("approximations-run").click()
    averaged = laws.locator('tr[data-closed-form="averaged_angles_4_4"]')
    expect(averaged.get_by_test_id("approximations-law")).to_contain_text("μ^1.0")

    # Bad values are caught on the page before any request.
    panel.get_by_test_id("approximations-values").fill("0.1, -2")
    expect(panel.get_by_test_id("approximations-run")).to_be_disabled()
    with page.expect_download() as info:
        panel.get_by_test_id("approximations-values").fill("0.025, 0.05")
        panel.get_by_test_id("approximations-report").click()
    html = Path(info.value.path()).read_text()
    assert "Scaling of each closed form" in html


def test_the_centre_of_mass_term_is_sent_with_the_map_and_refused_where_it_is_impossible(
    page: Page, artifacts_dir: Path
) -> None:
    _open(page)
    page.get_by_test_id("field-n_a").fill("8")
    page.get_by_test_id("field-n_c").fill("8")
    page.get_by_test_id("centre-of-mass-enabled").check()
    page.get_by_test_id("field-base.centre_of_mass.rho_c_final_m").fill("0.15")
    with page.expect_request(_is_map_request) as sent:
        page.get_by_test_id("compute-map").click()
    body = _map_request(sent.value)
    assert body["base"]["centre_of_mass"] == {
        "mass_initial_kg": 60,
        "mass_final_kg": 40,
        "rho_c_final_m": 0.15,
    }
    _drawn_chart(page, "map-chart")
    page.get_by_test_id("centre-of-mass").screenshot(
        path=str(artifacts_dir / "design-space-centre-of-mass.png")
    )
    # An offset whose reduced inertia A₃ − mρ_C² vanishes in the burn: the server names it.
    page.get_by_test_id("field-base.centre_of_mass.rho_c_final_m").fill("1")
    page.get_by_test_id("compute-map").click()
    expect(page.get_by_test_id("centre-of-mass").get_by_test_id("field-error")).to_be_visible()
