"""``POST /orientation/simulate`` started below the largest resonance of (2.7), or passing it: the
full equations beside (2.8) integrated through the resonances, per revolution (§2, after (2.8)),
in the answer, its figure and its report."""

from __future__ import annotations

import math
from typing import Any

import pytest
from fastapi.testclient import TestClient

API = "/api/v1/orientation"
LAM = 0.056
OMEGA0_DEG_S = 0.067
R_SUM = (4.0 - 3.0 * LAM) / (2.0 * math.radians(OMEGA0_DEG_S) ** 2 * (1.0 - LAM) * 8.5 * 86400.0)
FLYWHEEL = {"type": "flywheel", "j_over_a": 0.043, "kappa1_per_s": 0.02, "kappa2_per_s2": 0.0,
            "axis": [0.0, 1.0, 0.0]}  # fmt: skip
# From 0.125 deg/s, below the largest resonance (l = 1 at 0.1332 deg/s), through the next l = 1
# one at 0.1143 deg/s.
BELOW = {"lambda": LAM, "omega0_deg_s": OMEGA0_DEG_S, "omega_initial_deg_s": 0.125,
         "duration_days": 3.0, "n_points": 301, "damper": FLYWHEEL}  # fmt: skip


def _ok(client: TestClient, body: dict[str, Any], **params: Any) -> dict[str, Any]:
    r = client.post(f"{API}/simulate", json=body, params=params)
    assert r.status_code == 200, r.text
    out: dict[str, Any] = r.json()
    return out


def test_a_run_below_the_largest_resonance_is_laid_beside_2_8_through_it(
    client: TestClient,
) -> None:
    # Symmetric body: the l = 1 passage leaves the O(ε) deviation where it was (measured
    # 6.1e-5 on the 11 revolutions before it, 5.8e-5 on the 36 after).
    out = _ok(client, BELOW, figures="true")
    evolution = out["evolution"]
    (passage,) = evolution["passages"]
    assert passage["resonance"]["l"] == 1 and passage["direction"] == "down"
    assert passage["resonance"]["omega_deg_s"] == pytest.approx(0.1143, abs=1e-4)
    assert passage["t_days"] == pytest.approx(0.7228, abs=1e-3)
    across = out["across_resonance"]
    before, after = across["segments"]
    assert before["resonance_at_start"] is None and before["n_revolutions"] == 11
    assert after["resonance_at_start"]["l"] == 1 and after["n_revolutions"] == 36
    assert across["max_deviation_before"] < 1e-4 and across["max_deviation_after"] < 1e-4
    assert len(across["revolution_mid_days"]) == len(across["relative_deviation"]) > 40
    assert any("passed 1 resonance" in w and "0.7228 days" in w for w in out["warnings"])
    assert all(v is not None for v in out["averaged_deg_s"])
    assert out["invariant_drift"] < 1e-9
    figure = out["figures"]["across_resonance"]
    roles = {t["meta"]["role"] for t in figure["data"]}
    assert {"full-mean", "averaged-mean", "deviation", "resonances", "passages"} <= roles
    assert figure["layout"]["meta"]["figure"] == "across_resonance"
    omega_roles = {t["meta"]["role"] for t in out["figures"]["omega"]["data"]}
    assert "passages" in omega_roles


def test_asymmetry_raises_the_deviation_after_the_l2_passage(client: TestClient) -> None:
    # εB/C = 0.0025 gives the gravity-gradient moment a second harmonic that the l = 2
    # resonance at 0.9935ω₀ picks up: measured 1.14 % before, 5.1 % and 6.4 % after.
    body = {
        **BELOW,
        "omega_initial_deg_s": 1.45 * OMEGA0_DEG_S,
        "duration_days": 5.0,
        "epsilon_b_over_c": 0.0025,
        "damper": {"type": "fluid", "r_over_a_s": [0.0, 0.5 * R_SUM, 0.5 * R_SUM, 0.0, 0.0, 0.0]},
    }
    across = _ok(client, body)["across_resonance"]
    first, second, third = across["segments"]
    assert second["resonance_at_start"]["l"] == 2
    assert second["t_start_days"] == pytest.approx(3.214, abs=1e-3)
    assert first["max_abs_deviation"] < 0.015
    assert across["max_deviation_after"] > 0.04
    assert across["max_deviation_after"] > 4.0 * across["max_deviation_before"]
    assert abs(third["mean_deviation"]) > 3.0 * abs(first["mean_deviation"])


def test_a_run_above_the_resonances_has_no_crossing(client: TestClient) -> None:
    body = {**BELOW, "omega_initial_deg_s": 0.45, "duration_days": 1.0, "n_points": 11}
    out = _ok(client, body, figures="true")
    assert out["evolution"] is None and out["across_resonance"] is None
    assert "across_resonance" not in out["figures"]


def test_the_report_shows_the_crossing_figure_and_table(client: TestClient) -> None:
    r = client.post(f"{API}/simulate/report.html", json={**BELOW, "duration_days": 1.5})
    assert r.status_code == 200, r.text
    assert "across the resonances, per revolution" in r.text
    assert "Full equations beside the averaged law (2.8) across resonances" in r.text
