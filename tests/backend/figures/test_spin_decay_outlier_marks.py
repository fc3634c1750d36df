"""The decay and residual figures of a fit with excluded points: every point names itself
(interval label, index) in its customdata, so a click on it can exclude or include it, and
excluded points are drawn apart, as crosses, in their interval's legend group."""

from __future__ import annotations

from datetime import datetime, timedelta
from typing import Any

from fastapi.testclient import TestClient

EXCLUDED = [{"interval": "interval 4", "index": 5}, {"interval": "interval 2", "index": 0}]


def _figures(client: TestClient, body: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    dataset = client.post("/api/v1/datasets/examples/salyut7").json()["id"]
    fit = client.post(f"/api/v1/datasets/{dataset}/fits", json=body).json()
    figures = client.get(f"/api/v1/datasets/{dataset}/fits/{fit['id']}/figures").json()
    return fit, figures["figures"]


def _traces(figure: dict[str, Any], role: str) -> list[dict[str, Any]]:
    return [t for t in figure["data"] if t.get("meta", {}).get("role") == role]


def test_every_measured_point_names_its_interval_and_index(client: TestClient) -> None:
    fit, figures = _figures(client, {})
    measured = _traces(figures["decay"], "measured")
    assert [t["meta"]["interval"] for t in measured] == [iv["label"] for iv in fit["intervals"]]
    for trace, iv in zip(measured, fit["intervals"], strict=True):
        assert [c[:2] for c in trace["customdata"]] == [
            [iv["label"], i] for i in range(iv["n_points"])
        ]
        assert trace["y"] == iv["omega1_deg_s"]
    assert _traces(figures["decay"], "excluded") == []
    assert _traces(figures["residuals"], "excluded") == []


def test_excluded_points_are_drawn_apart_and_still_name_themselves(client: TestClient) -> None:
    fit, figures = _figures(client, {"excluded_points": EXCLUDED})
    by_label = {iv["label"]: iv for iv in fit["intervals"]}
    for name, key in (("decay", "omega1_deg_s"), ("residuals", "residuals_deg_s")):
        figure = figures[name]
        excluded = _traces(figure, "excluded")
        assert sorted(t["meta"]["interval"] for t in excluded) == ["interval 2", "interval 4"]
        for trace in excluded:
            iv = by_label[trace["meta"]["interval"]]
            (index,) = [p["index"] for p in EXCLUDED if p["interval"] == iv["label"]]
            assert trace["legendgroup"] == iv["label"]
            assert trace["marker"]["symbol"].startswith("x")
            assert [c[:2] for c in trace["customdata"]] == [[iv["label"], index]]
            assert trace["y"] == [iv[key][index]]
        role = "measured" if name == "decay" else "residual"
        for trace in _traces(figure, role):
            iv = by_label[trace["meta"]["interval"]]
            kept = [i for i, e in enumerate(iv["excluded"]) if not e]
            assert [c[1] for c in trace["customdata"]] == kept
            assert trace["y"] == [iv[key][i] for i in kept]


def test_the_calendar_draws_every_interval_on_its_dates_with_the_spinups_marked(
    client: TestClient,
) -> None:
    fit, figures = _figures(client, {"excluded_points": EXCLUDED})
    calendar = figures["calendar"]
    assert calendar["layout"]["meta"] == {"kind": "spin-decay", "figure": "calendar"}
    assert calendar["layout"]["xaxis"]["type"] == "date"
    measured = _traces(calendar, "measured")
    fits = _traces(calendar, "fit")
    assert [t["legendgroup"] for t in measured] == [iv["label"] for iv in fit["intervals"]]
    assert len(fits) == 6
    for trace, curve, iv in zip(measured, fits, fit["intervals"], strict=True):
        t0 = datetime.fromisoformat(iv["t0"])
        kept = [i for i, e in enumerate(iv["excluded"]) if not e]
        on_dates = [t0 + timedelta(days=iv["t_days"][i]) for i in kept]
        assert [datetime.fromisoformat(x) for x in trace["x"]] == on_dates
        assert datetime.fromisoformat(curve["x"][0]) == t0
        assert [c[1] for c in trace["customdata"]] == kept
        # the curve is the fit's (4.2) at its start
        assert curve["y"][0] == iv["omega0_deg_s"]
    (spinups,) = _traces(calendar, "spin-up")
    assert [x[:10] for x in spinups["x"]] == [iv["t0"][:10] for iv in fit["intervals"][1:]]
    assert spinups["y"] == [iv["omega1_deg_s"][0] for iv in fit["intervals"][1:]]
    assert [t["meta"]["interval"] for t in _traces(calendar, "excluded")] == [
        "interval 2",
        "interval 4",
    ]


def test_a_log_without_dates_has_no_calendar(client: TestClient) -> None:
    log = "t_days,omega1_deg_s\n0,0.42\n1,0.37\n2,0.33\n"
    dataset = client.post("/api/v1/datasets", files={"file": ("d.csv", log, "text/csv")}).json()
    fit = client.post(f"/api/v1/datasets/{dataset['id']}/fits", json={}).json()
    figures = client.get(f"/api/v1/datasets/{dataset['id']}/fits/{fit['id']}/figures").json()
    assert set(figures["figures"]) == {"decay", "residuals"}
