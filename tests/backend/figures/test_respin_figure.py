"""The re-spin plan's forecast figure, as the dashboard and the report draw it: the band, the
median, one marker per planned spin-up naming its date, and the domain's bounds."""

from __future__ import annotations

from fastapi.testclient import TestClient

PLAN = {
    "tau_mean_days": 8.5,
    "tau_std_days": 1.46,
    "omega_now_deg_s": 0.44,
    "now": "1986-11-14T00:00:00Z",
    "omega_restored_deg_s": 0.44,
    "horizon_days": 30,
    "n_samples": 2000,
}


def test_the_forecast_figure_draws_the_band_median_and_every_spinup(client: TestClient) -> None:
    r = client.post("/api/v1/planning/respin?figures=true", json=PLAN)
    assert r.status_code == 200, r.text
    plan = r.json()
    figure = plan["figures"]["forecast"]
    assert figure["layout"]["meta"] == {"kind": "respin", "figure": "forecast"}
    assert "config" in figure
    roles = [t["meta"]["role"] for t in figure["data"]]
    assert roles == ["band-upper", "band-lower", "median", "spin-up"]
    band_hi, band_lo, median, spinups = figure["data"]
    assert band_lo["fill"] == "tonexty" and band_lo["name"] == "95% band"
    assert median["y"] == plan["forecast"]["median_deg_s"]
    assert band_lo["y"] == plan["forecast"]["lower_deg_s"]
    assert band_hi["y"] == plan["forecast"]["upper_deg_s"]
    assert spinups["x"] == [e["after_days"] for e in plan["schedule"]]
    assert [c[0] for c in spinups["customdata"]] == [e["date"][:10] for e in plan["schedule"]]
    assert plan["n_spinups"] >= 2
    lines = sorted(s["y0"] for s in figure["layout"]["shapes"])
    assert lines == [plan["omega_min_deg_s"], plan["omega_max_deg_s"]]
    assert figure["layout"]["xaxis"]["title"]["text"] == "days from 1986-11-14"
