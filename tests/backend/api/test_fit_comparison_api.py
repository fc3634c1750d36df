"""``POST /api/v1/fits/compare`` on both databases: fits of one log with other options and fits
of different logs side by side, the differences' uncertainty, the figures, and bad input."""

from __future__ import annotations

import math

import pytest
from fastapi.testclient import TestClient
from scipy.stats import norm

ROUTE = "/api/v1/fits/compare"
EXCLUDED = [{"interval": "interval 4", "index": 5}]


def _example(client: TestClient) -> str:
    r = client.post("/api/v1/datasets/examples/salyut7")
    assert r.status_code == 201, r.text
    dataset: str = r.json()["id"]
    return dataset


def _fit(client: TestClient, dataset: str, body: dict[str, object]) -> dict[str, object]:
    r = client.post(f"/api/v1/datasets/{dataset}/fits", json=body)
    assert r.status_code == 201, r.text
    fit: dict[str, object] = r.json()
    return fit


def test_fits_of_one_log_side_by_side_with_the_differences_and_their_uncertainty(
    storage_client: TestClient,
) -> None:
    dataset = _example(storage_client)
    plain = _fit(storage_client, dataset, {})
    masked = _fit(storage_client, dataset, {"excluded_points": EXCLUDED})
    weighted = _fit(storage_client, dataset, {"sigma_deg_s": 0.005})
    ids = [plain["id"], masked["id"], weighted["id"]]
    r = storage_client.post(ROUTE, json={"fit_ids": ids})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["reference_fit_id"] == plain["id"]
    assert [f["fit_id"] for f in body["fits"]] == ids
    assert body["fits"][1]["options_text"].endswith("1 point(s) excluded")
    assert body["fits"][2]["options_text"].startswith("weighted, σ = 0.005 deg/s")
    assert [iv["label"] for iv in body["intervals"]] == [f"interval {i}" for i in range(1, 7)]
    assert "same dataset" in " ".join(body["warnings"])

    fits = [plain, masked, weighted]
    for k, iv in enumerate(body["intervals"]):
        for entry, fit in zip(iv["fits"], fits, strict=True):
            stored = fit["intervals"][k]  # type: ignore[index]
            assert entry["present"] and entry["tau_days"] == stored["tau_days"]
            assert entry["tau_ci95_days"] == stored["tau_ci95_days"]
        for d, fit in zip(iv["differences"], fits[1:], strict=True):
            ref, other = plain["intervals"][k], fit["intervals"][k]  # type: ignore[index]
            se = math.hypot(ref["tau_stderr_days"], other["tau_stderr_days"])
            delta = other["tau_days"] - ref["tau_days"]
            assert d["delta_tau_days"] == pytest.approx(delta, rel=1e-12)
            assert d["delta_tau_stderr_days"] == pytest.approx(se, rel=1e-12)
            assert d["delta_tau_ci95_days"] == pytest.approx(
                [delta - 1.959964 * se, delta + 1.959964 * se], rel=1e-6
            )
            assert d["p_value"] == pytest.approx(2 * norm.sf(abs(delta / se)), rel=1e-9)
    # only interval 4 changes when its point is left out
    moved = [abs(iv["differences"][0]["delta_tau_days"]) > 1e-9 for iv in body["intervals"]]
    assert moved == [False, False, False, True, False, False]
    summary = body["summary_differences"][0]
    assert summary["delta_tau_mean_days"] == pytest.approx(
        masked["summary"]["tau_mean_days"] - plain["summary"]["tau_mean_days"],  # type: ignore[index]
        rel=1e-12,
    )


def test_fits_of_different_logs_and_the_figures(storage_client: TestClient) -> None:
    first = _fit(storage_client, _example(storage_client), {})
    log = "t_days,omega1_deg_s,interval\n0,0.42,interval 1\n1,0.37,interval 1\n2,0.33,interval 1\n"
    files = {"file": ("other.csv", log, "text/csv")}
    other_dataset = storage_client.post("/api/v1/datasets", files=files).json()["id"]
    second = _fit(storage_client, other_dataset, {})
    r = storage_client.post(f"{ROUTE}?figures=true", json={"fit_ids": [first["id"], second["id"]]})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["fits"][1]["dataset_name"] == "other"
    iv1, iv2 = body["intervals"][0], body["intervals"][1]
    assert iv1["fits"][1]["present"] and not iv2["fits"][1]["present"]
    assert iv2["differences"][0]["delta_tau_days"] is None
    assert not any("same dataset" in w for w in body["warnings"])
    assert any("not in every fit" in w for w in body["warnings"])

    tau = body["figures"]["tau"]
    assert tau["layout"]["meta"] == {"kind": "fit-comparison", "figure": "tau"}
    assert [t["meta"]["fit_id"] for t in tau["data"]] == [first["id"], second["id"]]
    assert len(tau["data"][0]["y"]) == 6 and len(tau["data"][1]["y"]) == 1
    lo, hi = iv1["fits"][0]["tau_ci95_days"]
    t0 = iv1["fits"][0]["tau_days"]
    assert tau["data"][0]["error_y"]["array"][0] == pytest.approx(hi - t0)
    assert tau["data"][0]["error_y"]["arrayminus"][0] == pytest.approx(t0 - lo)
    assert tau["layout"]["xaxis"]["ticktext"][0] == "interval 1"
    # fits of several datasets are named by dataset (cut to 28 characters) and time
    assert tau["data"][1]["name"] == f"#2 other {second['created_at'][:16].replace('T', ' ')}"
    assert tau["data"][0]["name"].startswith("#1 Salyut-7–Kosmos-1686, Octob… ")
    diffs = body["figures"]["differences"]
    assert [t["meta"]["role"] for t in diffs["data"]] == ["difference"]
    assert diffs["data"][0]["y"] == [iv1["differences"][0]["delta_tau_days"]]


@pytest.mark.parametrize(
    ("fit_ids", "status", "field"),
    [
        (["only-one"], 422, "fit_ids"),
        (["x"] * 13, 422, "fit_ids"),
        (["nope-1", "nope-2"], 404, "fit_ids[0]"),
    ],
)
def test_bad_requests_name_the_field(
    client: TestClient, fit_ids: list[str], status: int, field: str
) -> None:
    r = client.post(ROUTE, json={"fit_ids": fit_ids})
    assert r.status_code == status, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert r.json()["field"] == field


def test_a_fit_named_twice_or_missing_is_named(client: TestClient) -> None:
    fit = _fit(client, _example(client), {})
    twice = client.post(ROUTE, json={"fit_ids": [fit["id"], fit["id"]]})
    assert twice.status_code == 422 and twice.json()["field"] == "fit_ids[1]"
    missing = client.post(ROUTE, json={"fit_ids": [fit["id"], "gone"]})
    assert missing.status_code == 404 and missing.json()["field"] == "fit_ids[1]"
