"""The report of the built-in example dataset against a reviewed golden file.

The golden file holds the figures' data (trace names, x, y) and the result table of the
default (unweighted, as the paper) fit; bytes of the HTML are not compared, so styling may
change freely. Regenerate after a reviewed change with SPINLAB_UPDATE_GOLDEN=1.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Any

import numpy as np
from fastapi.testclient import TestClient

GOLDEN = Path(__file__).with_name("golden") / "salyut7_fit_report.json"


def _figures_from_report(html: str) -> list[dict[str, Any]]:
    blobs = re.findall(
        r"<script type='application/json' data-figure='[^']+'>(.*?)</script>", html, re.S
    )
    return [json.loads(b) for b in blobs]


def _digest(html: str, fit: dict[str, Any]) -> dict[str, Any]:
    figures = []
    for fig in _figures_from_report(html):
        figures.append(
            {
                "title": fig["layout"]["title"]["text"],
                "traces": [
                    {"name": t.get("name"), "x": t.get("x"), "y": t.get("y")} for t in fig["data"]
                ],
            }
        )
    table = [
        {k: iv[k] for k in ("label", "tau_days", "tau_ci95_days", "omega0_deg_s", "sigma_deg_s")}
        for iv in fit["intervals"]
    ]
    return {"figures": figures, "intervals": table}


def _close(got: Any, want: Any, path: str = "") -> None:
    if isinstance(want, dict):
        assert set(got) == set(want), path
        for k in want:
            _close(got[k], want[k], f"{path}.{k}")
    elif isinstance(want, list):
        assert len(got) == len(want), path
        for i, (g, w) in enumerate(zip(got, want, strict=True)):
            _close(g, w, f"{path}[{i}]")
    elif isinstance(want, float):
        assert np.isclose(got, want, rtol=1e-7, atol=1e-12), f"{path}: {got} != {want}"
    else:
        assert got == want, path


def test_example_report_matches_golden(client: TestClient) -> None:
    dataset = client.post("/api/v1/datasets/examples/salyut7").json()
    fit = client.post(f"/api/v1/datasets/{dataset['id']}/fits", json={}).json()
    html = client.get(f"/api/v1/datasets/{dataset['id']}/fits/{fit['id']}/report.html").text
    digest = _digest(html, fit)
    if os.environ.get("SPINLAB_UPDATE_GOLDEN") == "1":
        GOLDEN.parent.mkdir(exist_ok=True)
        GOLDEN.write_text(json.dumps(digest, indent=1, ensure_ascii=False) + "\n", "utf-8")
    _close(digest, json.loads(GOLDEN.read_text("utf-8")))
