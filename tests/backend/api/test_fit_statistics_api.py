"""The full statistics of a fit through HTTP, against lmfit and statsmodels on the same data,
and excluded points: part of the fit's inputs, stored, reported and replayed.

lmfit's ``Model`` is fitted to the answer's own numbers (deg/s and days); AIC and BIC are
lmfit's N ln(χ²/N) + 2k and N ln(χ²/N) + k ln N, the covariance is lmfit's (scaled by χ²ᵣ for
an unweighted fit, as Spinlab's is; taken as exact for a weighted one, ``scale_covar=False``).
"""

from __future__ import annotations

import itertools
import json
import math
import re
from typing import Any

import lmfit
import numpy as np
import pytest
from fastapi.testclient import TestClient
from scipy.stats import t as student_t
from statsmodels.regression.linear_model import OLS
from statsmodels.stats.stattools import durbin_watson

#: The point of interval 4 left out (its last Ω̃ is off the printed curve, see the README).
EXCLUDED = [{"interval": "interval 4", "index": 5}]


@pytest.fixture
def example_id(storage_client: TestClient) -> str:
    r = storage_client.post("/api/v1/datasets/examples/salyut7")
    assert r.status_code == 201
    dataset_id: str = r.json()["id"]
    return dataset_id


def _lmfit(iv: dict[str, Any], sigma: float | None) -> lmfit.model.ModelResult:
    keep = ~np.array(iv["excluded"])
    t = np.array(iv["t_days"])[keep]
    y = np.array(iv["omega1_deg_s"])[keep]

    def decay(t: np.ndarray, omega0: float, tau: float) -> np.ndarray:
        return omega0 * np.exp(-t / tau)

    model = lmfit.Model(decay)
    params = model.make_params(omega0=iv["omega0_deg_s"], tau=iv["tau_days"])
    weights = None if sigma is None else np.full(t.size, 1.0 / sigma)
    return model.fit(y, params, t=t, weights=weights, scale_covar=sigma is None)


def _exact_runs_p(residuals: np.ndarray) -> float:
    """Two-sided p of the runs test by enumerating every arrangement of the signs."""
    signs = [bool(r > 0) for r in residuals if r != 0]
    runs = 1 + sum(a != b for a, b in itertools.pairwise(signs))
    counts = [
        1 + sum(a != b for a, b in itertools.pairwise(p))
        for p in set(itertools.permutations(signs))
    ]
    below = sum(c <= runs for c in counts) / len(counts)
    above = sum(c >= runs for c in counts) / len(counts)
    return min(1.0, 2.0 * min(below, above))


@pytest.mark.parametrize("sigma", [None, 0.005])
def test_statistics_match_lmfit_and_statsmodels(
    storage_client: TestClient, example_id: str, sigma: float | None
) -> None:
    body = {"sigma_deg_s": sigma, "excluded_points": EXCLUDED}
    r = storage_client.post(f"/api/v1/datasets/{example_id}/fits", json=body)
    assert r.status_code == 201, r.text
    for iv in r.json()["intervals"]:
        ref = _lmfit(iv, sigma)
        n = iv["n_fitted"]
        assert ref.ndata == n
        assert iv["omega0_deg_s"] == pytest.approx(ref.params["omega0"].value, rel=1e-6)
        assert iv["tau_days"] == pytest.approx(ref.params["tau"].value, rel=1e-6)
        assert np.array(iv["covariance_deg_s_days"]) == pytest.approx(ref.covar, rel=1e-4)
        corr = ref.params["omega0"].correl["tau"]
        assert iv["omega0_tau_correlation"] == pytest.approx(corr, rel=1e-5)
        assert iv["aic"] == pytest.approx(ref.aic, abs=1e-6)
        assert iv["bic"] == pytest.approx(ref.bic, abs=1e-6)
        q = 1.959963984540054 if sigma else float(student_t.ppf(0.975, n - 2))
        se = ref.params["tau"].stderr
        # lmfit's covariance comes from a finite-difference Jacobian: agreement to 1e-4 of
        # the half-width
        assert iv["tau_wald_ci95_days"] == pytest.approx(
            [ref.params["tau"].value - q * se, ref.params["tau"].value + q * se],
            abs=1e-4 * q * se,
        )
        assert iv["wald_method"] == ("normal" if sigma else "student-t")
        # the profile interval stays beside the Wald one; for (4.2) it is not symmetric
        lo, hi = iv["tau_ci95_days"]
        assert hi - iv["tau_days"] > iv["tau_days"] - lo

        # statsmodels on the same residuals and on the Jacobian of (4.2) at the optimum
        keep = ~np.array(iv["excluded"])
        t = np.array(iv["t_days"])
        resid = np.array(iv["residuals_deg_s"])
        scale = 1.0 if sigma is None else 1.0 / sigma
        assert iv["durbin_watson"] == pytest.approx(durbin_watson(resid[keep] * scale), rel=1e-9)
        e = np.exp(-t / iv["tau_days"])
        jac = np.column_stack((e, iv["omega0_deg_s"] * t / iv["tau_days"] ** 2 * e))
        influence = OLS(resid[keep], jac[keep]).fit().get_influence()
        leverage = np.array(iv["leverage"])
        assert leverage[keep] == pytest.approx(influence.hat_matrix_diag, rel=1e-6, abs=1e-12)
        assert float(np.sum(leverage[keep])) == pytest.approx(2.0, rel=1e-9)
        inverse = np.linalg.inv(jac[keep].T @ jac[keep])
        for i in np.flatnonzero(~keep):
            assert leverage[i] == pytest.approx(jac[i] @ inverse @ jac[i], rel=1e-6)
        assert iv["runs_test_p_value"] == pytest.approx(_exact_runs_p(resid[keep]), abs=1e-12)


def test_a_fit_with_exclusions_is_a_new_fit_beside_the_one_without(
    storage_client: TestClient, example_id: str
) -> None:
    base = f"/api/v1/datasets/{example_id}/fits"
    plain = storage_client.post(base, json={}).json()
    masked = storage_client.post(base, json={"excluded_points": EXCLUDED})
    assert masked.status_code == 201, masked.text
    masked_fit = masked.json()
    assert masked_fit["id"] != plain["id"]
    assert masked_fit["options"]["excluded_points"] == EXCLUDED
    listed = storage_client.get(base).json()["items"]
    assert [f["id"] for f in listed] == [plain["id"], masked_fit["id"]]
    assert storage_client.get(f"{base}/{plain['id']}").json() == plain
    assert plain["options"]["excluded_points"] == []

    iv4 = masked_fit["intervals"][3]
    assert iv4["excluded"] == [False] * 5 + [True]
    assert iv4["n_fitted"] == 5 and iv4["n_points"] == 6
    # the same τ as a fit of the interval's data without the point
    alone_iv = {"label": "4", "t0": None, "t_days": iv4["t_days"][:5],
                "omega1_deg_s": iv4["omega1_deg_s"][:5]}  # fmt: skip
    stateless = {"name": "without", "intervals": [alone_iv]}
    alone = storage_client.post("/api/v1/fits/spin-decay", json=stateless).json()["intervals"][0]
    assert iv4["tau_days"] == pytest.approx(alone["tau_days"], rel=1e-9)
    assert iv4["tau_ci95_days"] == pytest.approx(alone["tau_ci95_days"], rel=1e-9)
    assert plain["intervals"][3]["tau_days"] != pytest.approx(iv4["tau_days"], rel=1e-3)
    # the excluded point keeps its residual against the curve fitted without it
    assert iv4["residuals_deg_s"][5] == pytest.approx(
        iv4["omega1_deg_s"][5] - iv4["fitted_deg_s"][5], abs=1e-12
    )


def test_report_shows_the_statistics_and_exclusions_and_replays_them(
    storage_client: TestClient, example_id: str
) -> None:
    base = f"/api/v1/datasets/{example_id}/fits"
    fit = storage_client.post(base, json={"excluded_points": EXCLUDED}).json()
    html = storage_client.get(f"{base}/{fit['id']}/report.html").text
    assert "Fit statistics per interval" in html
    assert "95% CI τ, Wald (days)" in html and "Durbin–Watson" in html
    assert "Leverage of each point" in html
    assert "interval 4 #5" in html
    match = re.search(r'<script type="application/json" id="spinlab-replay">(.*?)</script>', html)
    assert match is not None
    r = storage_client.post("/api/v1/replay", json=json.loads(match.group(1)))
    assert r.status_code == 200, r.text
    replayed = r.json()["result"]
    assert replayed["options"]["excluded_points"] == EXCLUDED
    for got, want in zip(replayed["intervals"], fit["intervals"], strict=True):
        assert got["tau_days"] == pytest.approx(want["tau_days"], rel=1e-9)
        assert got["excluded"] == want["excluded"]
        assert got["leverage"] == pytest.approx(want["leverage"], rel=1e-9)


def test_report_includes_a_respin_plan_when_asked(client: TestClient) -> None:
    dataset = client.post("/api/v1/datasets/examples/salyut7").json()["id"]
    fit = client.post(f"/api/v1/datasets/{dataset}/fits", json={}).json()
    url = f"/api/v1/datasets/{dataset}/fits/{fit['id']}/report.html"
    html = client.get(f"{url}?respin=true&horizon_days=30").text
    assert "Re-spin plan:" in html and "Forecast of |Ω|" in html
    assert "Re-spin plan:" not in client.get(url).text


@pytest.mark.parametrize(
    ("points", "field"),
    [
        ([{"interval": "interval 9", "index": 0}], "excluded_points[0].interval"),
        ([{"interval": "interval 6", "index": 3}], "excluded_points[0].index"),
        ([{"interval": "interval 6", "index": i} for i in (0, 1)], "excluded_points"),
        ([{"interval": "interval 6", "index": -1}], "excluded_points[0].index"),
    ],
)
def test_bad_exclusions_are_422_naming_the_entry(
    client: TestClient, points: list[dict[str, Any]], field: str
) -> None:
    dataset = client.post("/api/v1/datasets/examples/salyut7").json()["id"]
    r = client.post(f"/api/v1/datasets/{dataset}/fits", json={"excluded_points": points})
    assert r.status_code == 422, r.text
    assert r.json()["field"] == field
    assert client.get(f"/api/v1/datasets/{dataset}/fits").json()["items"] == []


def test_stored_fits_from_before_the_statistics_still_read(client: TestClient) -> None:
    # A result without the new fields (as stored before them) validates: they default to null.
    from spinlab.schemas.fits import IntervalFitOut

    dataset = client.post("/api/v1/datasets/examples/salyut7").json()["id"]
    fit = client.post(f"/api/v1/datasets/{dataset}/fits", json={}).json()
    old = {k: v for k, v in fit["intervals"][0].items() if k in IntervalFitOut.model_fields}
    for name in ("leverage", "aic", "excluded", "n_fitted", "covariance_deg_s_days"):
        old.pop(name)
    assert IntervalFitOut.model_validate(old).leverage is None
    assert math.isfinite(fit["intervals"][0]["aic"])
