"""The built dashboard, plotly and the API docs work in Chromium under the served CSP.

A Content-Security-Policy that blocks something the page needs shows up only in a browser:
this loads the dashboard from a real server, draws the server's own fit figures with the
dashboard's plotly chunk (and exports one as an image), renders ``/docs``, and requires
that no policy violation was reported.
"""

from __future__ import annotations

import json
import os
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from playwright.sync_api import Browser

from live_servers import ADMIN_TOKEN

pytestmark = pytest.mark.e2e

REPO_ROOT = Path(__file__).resolve().parents[2]
DIST = REPO_ROOT / "frontend" / "dist"
RECORD_VIOLATIONS = """
window.__violations = [];
document.addEventListener("securitypolicyviolation", (e) => {
  window.__violations.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}`);
});
"""
DRAW = """async ([chunk, figures]) => {
  const module = await import(chunk);
  const Plotly = module.default ?? module;
  const drawn = {};
  for (const [name, figure] of Object.entries(figures)) {
    const div = document.createElement("div");
    div.style.width = "800px";
    div.style.height = "500px";
    document.body.appendChild(div);
    await Plotly.newPlot(div, figure.data, figure.layout);
    drawn[name] = div.querySelectorAll(".scatterlayer .trace").length;
  }
  const image = await Plotly.toImage(document.querySelector(".js-plotly-plot"), {format: "png"});
  return {drawn, image: image.slice(0, 22)};
}"""


def _require(condition: bool, reason: str) -> None:
    if not condition:
        if os.environ.get("CI"):
            pytest.fail(reason)
        pytest.skip(reason)


def _api(base_url: str, method: str, path: str, body: Any = None) -> Any:
    request = urllib.request.Request(
        base_url + path,
        method=method,
        data=None if body is None else json.dumps(body).encode(),
        headers={"Authorization": f"Bearer {ADMIN_TOKEN}", "Content-Type": "application/json"},
    )
    with urllib.request.urlopen(request, timeout=60) as response:
        return json.load(response)


@pytest.fixture(scope="module")
def browser_page(live_api: str, browser: Browser) -> Iterator[Any]:
    """A page of the session's Chromium (one Playwright per test process) on ``live_api``."""
    _require((DIST / "index.html").is_file(), "the dashboard has not been built")
    context = browser.new_context(base_url=live_api)
    try:
        context.add_init_script(RECORD_VIOLATIONS)
        page = context.new_page()
        page.set_default_timeout(30_000)
        yield page
    finally:
        context.close()


def test_dashboard_and_plotly_run_without_policy_violations(
    live_api: str, browser_page: Any
) -> None:
    dataset = _api(live_api, "POST", "/api/v1/datasets/examples/salyut7")
    fit = _api(live_api, "POST", f"/api/v1/datasets/{dataset['id']}/fits?figures=true", {})
    chunks = sorted((DIST / "assets").glob("plotly*.js"))
    assert chunks, "the build has no plotly chunk"

    browser_page.goto(f"/#token={ADMIN_TOKEN}")
    browser_page.wait_for_selector("#app *")
    result = browser_page.evaluate(DRAW, [f"/assets/{chunks[0].name}", fit["figures"]])
    assert set(result["drawn"]) == set(fit["figures"])
    assert all(n > 0 for n in result["drawn"].values())
    assert result["image"] == "data:image/png;base64,"
    browser_page.wait_for_timeout(300)
    assert browser_page.evaluate("window.__violations") == []


def test_api_docs_render_without_policy_violations(browser_page: Any) -> None:
    browser_page.goto("/docs")
    browser_page.wait_for_selector(".swagger-ui .info .title")
    assert "Spinlab" in browser_page.inner_text(".swagger-ui .info .title")
    browser_page.wait_for_selector(".opblock-tag")
    assert browser_page.evaluate("window.__violations") == []
