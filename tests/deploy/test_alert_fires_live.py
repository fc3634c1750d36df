"""The shipped alert "spin-up due within 48 h" seen by a real Prometheus (Debian's package)
scraping a live Spinlab server: inactive while the forecast is days away, firing once the
appends bring it inside 48 h.

Prometheus scrapes and evaluates every second here (the shipped ``prometheus.yml`` says 30 s),
and the rule file is the shipped one with one change: the 48 h rule's ``for: 1m`` is rendered
as ``for: 2s``, so that pending turns into firing within seconds. The expression, labels and
annotations are the shipped ones.

The log: Ω(t) = 0.44·exp(−t/8.5 d) deg/s, four daily samples ending three days ago, forecast to
reach the default threshold (0.1331 deg/s) ~7 days after the last: not due within 48 h. Three
more days measured since fall faster (τ ≈ 4 d from the fourth sample on): the refit after the
append puts the crossing about half a day after the last sample, which is today.
"""

from __future__ import annotations

import math
import shutil
import subprocess
import time
from collections.abc import Iterator
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

import httpx
import numpy as np
import pytest
import yaml

from live_servers import ADMIN_TOKEN, free_port
from live_stack import REPO

RULES = REPO / "deploy" / "monitoring" / "spinlab-alerts.yml"
ALERT = "SpinlabSpinUpDueWithin48h"
AUTH = {"Authorization": f"Bearer {ADMIN_TOKEN}"}
NOISE = np.random.default_rng(1986).normal(0.0, 0.003, 7)


def _prometheus() -> str:
    path = shutil.which("prometheus") or (
        "/usr/bin/prometheus" if Path("/usr/bin/prometheus").exists() else None
    )
    if path is None:
        pytest.skip("the prometheus binary is not installed (Debian package prometheus, .ci/run)")
    return path


def _rules_with_short_for(target: Path) -> None:
    spec = yaml.safe_load(RULES.read_text())
    rules = [rule for group in spec["groups"] for rule in group["rules"]]
    (rule,) = [r for r in rules if r.get("alert") == ALERT]
    assert rule["for"] == "1m"  # what the rendering below shortens; fails if the file changes
    rule["for"] = "2s"
    target.write_text(yaml.safe_dump(spec, sort_keys=False, allow_unicode=True))


@pytest.fixture
def prometheus(live_api: str, tmp_path: Path) -> Iterator[str]:
    binary = _prometheus()
    rules = tmp_path / "spinlab-alerts.yml"
    _rules_with_short_for(rules)
    config = {
        "global": {"scrape_interval": "1s", "evaluation_interval": "1s"},
        "rule_files": [str(rules)],
        "scrape_configs": [
            {
                "job_name": "spinlab",
                "metrics_path": "/metrics",
                "static_configs": [{"targets": [urlsplit(live_api).netloc]}],
            }
        ],
    }
    (tmp_path / "prometheus.yml").write_text(yaml.safe_dump(config))
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    command = [
        binary,
        f"--config.file={tmp_path / 'prometheus.yml'}",
        f"--storage.tsdb.path={tmp_path / 'tsdb'}",
        f"--web.listen-address=127.0.0.1:{port}",
        "--log.level=warn",
    ]
    log = (tmp_path / "prometheus.log").open("wb")
    process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 20
        while True:
            try:
                if httpx.get(f"{base}/-/ready", timeout=1).status_code == 200:
                    break
            except httpx.TransportError:
                pass
            if process.poll() is not None or time.monotonic() > deadline:
                output = (tmp_path / "prometheus.log").read_text(errors="replace")[-2000:]
                pytest.fail(f"Prometheus did not become ready:\n{output}")
            time.sleep(0.1)
        yield base
    finally:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
        log.close()


def _rows(start: datetime, days: range, rate: Any) -> bytes:
    lines = ["date,omega1_deg_s"]
    for day in days:
        lines.append(f"{(start + timedelta(days=day)).isoformat()},{rate(day) + NOISE[day]:.5f}")
    return ("\n".join(lines) + "\n").encode()


def _decay(day: int) -> float:
    return 0.44 * math.exp(-day / 8.5)


def _faster(day: int) -> float:
    return _decay(3) * math.exp(-(day - 3) / 4.0)


def _get(prometheus: str, path: str, **params: str) -> Any:
    r = httpx.get(f"{prometheus}{path}", params=params, timeout=5)
    r.raise_for_status()
    body = r.json()
    assert body["status"] == "success", body
    return body["data"]


def _alert_states(prometheus: str, dataset_id: str) -> list[str]:
    alerts = _get(prometheus, "/api/v1/alerts")["alerts"]
    return [
        a["state"]
        for a in alerts
        if a["labels"].get("alertname") == ALERT and a["labels"].get("dataset_id") == dataset_id
    ]


def _due_seconds(prometheus: str, dataset_id: str) -> float | None:
    query = f'spinlab_respin_due_seconds{{dataset_id="{dataset_id}"}}'
    result = _get(prometheus, "/api/v1/query", query=query)["result"]
    return float(result[0]["value"][1]) if result else None


def _wait(what: str, check: Any, timeout_s: float = 20.0) -> Any:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = check()
        if value:
            return value
        time.sleep(0.25)
    pytest.fail(f"timed out waiting for {what}")


def test_spin_up_due_alert_goes_from_inactive_to_firing_after_the_appends(
    live_api: str, prometheus: str
) -> None:
    start = (datetime.now(UTC) - timedelta(days=6, hours=1)).replace(microsecond=0)
    with httpx.Client(base_url=live_api, headers=AUTH, timeout=60) as api:
        r = api.post(
            "/api/v1/datasets",
            files={"file": ("log.csv", _rows(start, range(4), _decay), "text/csv")},
            data={"name": "Salyut-7 (alert)"},
        )
        assert r.status_code == 201, r.text
        dataset_id = r.json()["id"]
        assert api.put(f"/api/v1/datasets/{dataset_id}/watch", json={}).status_code == 200

        # Prometheus has the gauge: ~4 days ahead, so the alert is inactive
        due = _wait("the first scrape", lambda: _due_seconds(prometheus, dataset_id))
        assert 3 * 86_400 < due < 5 * 86_400, due
        time.sleep(3.0)  # three more evaluations (and more than the rule's `for`) with it
        assert _due_seconds(prometheus, dataset_id) == pytest.approx(
            due, abs=10.0
        )  # it counts down
        assert _alert_states(prometheus, dataset_id) == []

        r = api.post(
            f"/api/v1/datasets/{dataset_id}/measurements",
            content=_rows(start, range(4, 7), _faster),
            headers={"content-type": "text/csv"},
        )
        assert r.status_code == 201, r.text
        assert r.json()["extended_interval"] == "1"

    began = time.monotonic()
    soon = _wait(
        "the forecast inside 48 h",
        lambda: (v := _due_seconds(prometheus, dataset_id)) is not None and v < 48 * 3600 and v,
    )
    assert 0 < soon < 24 * 3600, soon  # ~half a day after the last sample, taken ~1 h ago
    _wait("the alert to fire", lambda: "firing" in _alert_states(prometheus, dataset_id))
    fired_after_s = time.monotonic() - began
    (alert,) = [
        a
        for a in _get(prometheus, "/api/v1/alerts")["alerts"]
        if a["labels"].get("alertname") == ALERT and a["labels"]["dataset_id"] == dataset_id
    ]
    assert alert["labels"]["name"] == "Salyut-7 (alert)"
    assert alert["labels"]["severity"] == "warning"
    assert alert["annotations"]["summary"] == "Spin-up of Salyut-7 (alert) due within 48 h"
    assert fired_after_s < 15, fired_after_s
