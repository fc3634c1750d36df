"""The Watch workspace in real Chromium against the real server: a dataset watched through the
API appears with its status, next spin-up, rate and τ trend; an append through the API changes
the card from the event stream, without a reload; one click opens the dataset's fit.

The log: Ω(t) = 0.44·exp(−t/8.5 d) deg/s, four daily samples ending three days ago, so the
spin-up is due in about four days ("on schedule"). Three later days decay faster (τ ≈ 4 d from
the fourth sample on): the refit after the append puts the crossing within 48 h.
"""

from __future__ import annotations

import math
import re
from datetime import UTC, datetime, timedelta
from pathlib import Path

import pytest
from playwright.sync_api import Page, expect

pytestmark = pytest.mark.e2e

NAME = "Salyut-7 <watch> & co"


def _rows(start: datetime, days: range, faster_from: int | None = None) -> str:
    lines = ["date,omega1_deg_s"]
    for day in days:
        omega = 0.44 * math.exp(-day / 8.5)
        if faster_from is not None and day > faster_from:
            omega = 0.44 * math.exp(-faster_from / 8.5) * math.exp(-(day - faster_from) / 4.0)
        noise = 0.002 if day % 2 else -0.002  # a measurement error, so the fit has one too
        lines.append(f"{(start + timedelta(days=day)).isoformat()},{omega + noise:.5f}")
    return "\n".join(lines) + "\n"


def test_watch_view_follows_an_append_live_and_opens_the_fit(
    page: Page, analyst_token: str, artifacts_dir: Path
) -> None:
    auth = {"Authorization": f"Bearer {analyst_token}"}
    start = (datetime.now(UTC) - timedelta(days=6, hours=1)).replace(microsecond=0)
    created = page.request.post(
        "/api/v1/datasets",
        headers=auth,
        multipart={
            "file": {"name": "log.csv", "mimeType": "text/csv",
                     "buffer": _rows(start, range(4)).encode()},
            "name": NAME,
        },
    )  # fmt: skip
    assert created.status == 201, created.text()
    dataset_id = created.json()["id"]
    watched = page.request.put(f"/api/v1/datasets/{dataset_id}/watch", headers=auth, data={})
    assert watched.ok, watched.text()

    page.get_by_test_id("workspace-tab-watch").click()
    card = page.locator(f'[data-testid="watch-card"][data-dataset-id="{dataset_id}"]')
    expect(card).to_be_visible()
    expect(page.get_by_test_id("watch-stream")).to_have_attribute("data-state", "live")
    expect(card).to_have_attribute("data-status", "ok")
    expect(card.get_by_test_id("watch-status")).to_have_text("On schedule")
    expect(card.get_by_text(NAME, exact=True)).to_be_visible()  # the name as typed, as text
    # |Ω| reaches 0.1331 deg/s 10.2 days after the first sample, 6 days 1 h ago
    expect(card.get_by_test_id("watch-due")).to_have_text(
        re.compile(r"^in (3\.[5-9]|4\.[0-2]) days$")
    )
    expect(card.get_by_test_id("watch-revision")).to_contain_text("4 points, revision 1")
    expect(card.get_by_test_id("watch-trend")).to_have_attribute("data-state", "drawn")
    page.set_viewport_size({"width": 1440, "height": 900})
    page.screenshot(path=str(artifacts_dir / "watch-on-schedule.png"), full_page=True)

    # the page must not reload: a marker on the window survives only without one
    page.evaluate("() => { window.spinlabMarker = 'kept'; }")
    appended = page.request.post(
        f"/api/v1/datasets/{dataset_id}/measurements",
        headers={**auth, "content-type": "text/csv"},
        data=_rows(start, range(4, 7), faster_from=3),
    )
    assert appended.status == 201, appended.text()
    expect(card).to_have_attribute("data-status", "due-soon")
    expect(card.get_by_test_id("watch-status")).to_have_text("Spin-up due within 48 h")
    expect(card.get_by_test_id("watch-revision")).to_contain_text("7 points, revision 2")
    expect(card.get_by_test_id("watch-due")).to_have_text(
        re.compile(r"^in (0\.\d days|1\.\d days?)$")
    )
    assert page.evaluate("() => window.spinlabMarker") == "kept"
    expect(card.get_by_test_id("watch-trend")).to_have_attribute("data-state", "drawn")
    page.screenshot(path=str(artifacts_dir / "watch.png"), full_page=True)
    page.set_viewport_size({"width": 390, "height": 844})
    expect(card).to_be_visible()
    # plotly redraws the trend at the new width after the resize event
    fits = "() => document.documentElement.scrollWidth <= window.innerWidth"
    try:
        page.wait_for_function(fits, timeout=10_000)
    finally:
        page.screenshot(path=str(artifacts_dir / "watch-phone.png"), full_page=True)
    page.set_viewport_size({"width": 1440, "height": 900})

    card.get_by_test_id("watch-open-fit").click()
    expect(page.get_by_test_id("spin-decay-workspace")).to_be_visible()
    expect(page.locator('[data-testid="dataset-item"].selected')).to_contain_text(NAME)
