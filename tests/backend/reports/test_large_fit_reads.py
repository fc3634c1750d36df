"""Reads of a fit with many intervals are bounded: its figures draw at most
``max_figure_intervals`` (50) intervals and its report lists at most ``max_report_intervals``
(100) and embeds at most ``max_replay_points`` (100,000) points, each saying so and where the
whole data is. A long interval's measured trace draws at most ``MAX_TRACE_POINTS`` (2,000)
points and one figure at most ``MAX_FIGURE_POINTS`` (20,000), thinned to the min and max of
each time bin: the report of a 100,500-point fit was 14 MB."""

from __future__ import annotations

import json
import math
from typing import Any

from fastapi.testclient import TestClient
from plotly.offline import get_plotlyjs

from spinlab.figures.point_thinning import MAX_FIGURE_POINTS, MAX_TRACE_POINTS


def _fit(client: TestClient, intervals: list[dict[str, Any]]) -> tuple[str, str]:
    log = json.dumps({"name": "many", "intervals": intervals}).encode()
    r = client.post("/api/v1/datasets", files={"file": ("many.json", log, "application/json")})
    assert r.status_code == 201, r.text
    dataset_id = r.json()["id"]
    r = client.post(f"/api/v1/datasets/{dataset_id}/fits", json={})
    assert r.status_code == 201, r.text
    return dataset_id, r.json()["id"]


def _interval(label: str, n: int, tau_days: float) -> dict[str, Any]:
    t = [i * 9.0 / (n - 1) for i in range(n)]
    omega = [0.45 * math.exp(-x / tau_days) for x in t]
    return {"label": label, "t0": None, "t_days": t, "omega1_deg_s": omega}


def test_figures_and_report_of_many_intervals_are_bounded(client: TestClient) -> None:
    n_intervals = 120
    dataset_id, fit_id = _fit(
        client, [_interval(f"i{k}", 4, 6.0 + k % 5) for k in range(n_intervals)]
    )
    r = client.get(f"/api/v1/datasets/{dataset_id}/fits/{fit_id}/figures")
    assert r.status_code == 200, r.text
    for figure in r.json()["figures"].values():
        layout = figure["layout"]
        assert layout["meta"]["intervals_drawn"] == 50
        assert layout["meta"]["intervals_total"] == n_intervals
        notes = [
            a["text"] for a in layout["annotations"] if a.get("name") == "max_figure_intervals"
        ]
        assert notes and "50 of 120" in notes[0] and "CSV" in notes[0]
        assert not any(str(t.get("name", "")).endswith("i50") for t in figure["data"])
    detail = client.get(f"/api/v1/datasets/{dataset_id}/fits/{fit_id}", params={"figures": "true"})
    assert detail.json()["figures"]["decay"]["layout"]["meta"]["intervals_drawn"] == 50
    assert len(detail.json()["intervals"]) == n_intervals  # the data itself is complete

    html = client.get(f"/api/v1/datasets/{dataset_id}/fits/{fit_id}/report.html").text
    assert "max_report_intervals" in html and "max_figure_intervals" in html
    assert "<td>i99</td>" in html and "<td>i100</td>" not in html


def test_the_report_of_a_fit_of_many_points_does_not_embed_them(client: TestClient) -> None:
    dataset_id, fit_id = _fit(client, [_interval("long", 100_500, 7.0)])
    html = client.get(f"/api/v1/datasets/{dataset_id}/fits/{fit_id}/report.html").text
    assert "max_replay_points" in html
    script = html.split('<script type="application/json" id="spinlab-replay">')[1]
    replay = json.loads(script.split("</script>")[0])
    assert replay["inputs"]["intervals"] == [] and replay["n_points"] == 100_500


#: What a report of one fit may weigh besides the plotly.js it inlines (4.8 MB), whatever its
#: number of points: the report of 100,500 points was 14 MB in all.
MAX_REPORT_BYTES = 1_000_000


def _measured(figure: dict[str, Any]) -> list[dict[str, Any]]:
    return [t for t in figure["data"] if t["meta"]["role"] in ("measured", "residual")]


def test_a_long_interval_is_thinned_in_its_figures_and_report(client: TestClient) -> None:
    n = 100_500
    dataset_id, fit_id = _fit(client, [_interval("long", n, 7.0)])
    r = client.get(f"/api/v1/datasets/{dataset_id}/fits/{fit_id}/figures")
    assert r.status_code == 200, r.text
    # every drawn point carries its interval and index (a click excludes it): a third of the
    # report's budget, whatever the length of the log
    assert len(r.content) < MAX_REPORT_BYTES / 3
    for figure in r.json()["figures"].values():
        (trace,) = _measured(figure)
        drawn = len(trace["x"])
        assert drawn == len(trace["y"]) <= MAX_TRACE_POINTS
        assert trace["meta"]["points_drawn"] == drawn and trace["meta"]["points_total"] == n
        note = f"{drawn:,} of {n:,} points drawn"
        assert note in figure["layout"]["title"]["subtitle"]["text"]
        assert note in trace["hovertemplate"]
        # the thinned trace still spans the data: first and last measurement, true extremes
        assert trace["x"][0] == 0.0 and math.isclose(trace["x"][-1], 9.0)
    decay = r.json()["figures"]["decay"]
    fitted = [t for t in decay["data"] if t["meta"]["role"] == "fit"]
    assert len(fitted) == 1 and len(fitted[0]["x"]) == 120  # the model curve is not thinned

    html = client.get(f"/api/v1/datasets/{dataset_id}/fits/{fit_id}/report.html")
    assert html.status_code == 200
    assert len(html.content) - len(get_plotlyjs().encode()) < MAX_REPORT_BYTES
    assert f"of {n:,} points drawn" in html.text


def test_many_dense_intervals_share_one_figure_budget(client: TestClient) -> None:
    n_intervals, n = 50, 1_000
    dataset_id, fit_id = _fit(client, [_interval(f"i{k}", n, 6.0 + k % 5) for k in range(50)])
    r = client.get(f"/api/v1/datasets/{dataset_id}/fits/{fit_id}/figures")
    assert r.status_code == 200, r.text
    for figure in r.json()["figures"].values():
        traces = _measured(figure)
        assert len(traces) == n_intervals
        assert sum(len(t["x"]) for t in traces) <= MAX_FIGURE_POINTS
        assert all(t["meta"]["points_total"] == n for t in traces)
        assert "50 dense intervals thinned" in figure["layout"]["title"]["subtitle"]["text"]
