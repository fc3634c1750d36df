"""The averaged law (2.8) below the largest resonance: between and through the resonances."""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient

from orientation_bodies import FLYWHEEL
from spinlab import units
from spinlab.physics.averaged_decay import decay_law, synchronous_limit_s
from spinlab.physics.dampers import flywheel_damper
from spinlab.physics.resonances import resonances

API = "/api/v1/orientation/decay-law"
PAPER = {"lambda": 0.056, "omega0_deg_s": 0.067}
RUN = {**PAPER, "omega_initial_deg_s": 0.45, "damper": FLYWHEEL, "n_points": 401}
OMEGA0 = units.deg_s_to_rad_s(0.067)
DAMPER = flywheel_damper(j_over_a=0.043, kappa1_per_s=0.02, kappa2_per_s2=0.0, axis=(0, 1, 0))
LARGEST_DEG_S = max(r.omega_rad_s for r in resonances(0.056, OMEGA0)) / units.DEG


def _post(client: TestClient, body: dict[str, Any], figures: bool = False) -> dict[str, Any]:
    r = client.post(f"{API}?figures={str(figures).lower()}", json=body)
    assert r.status_code == 200, r.text
    answer: dict[str, Any] = r.json()
    return answer


def test_a_run_past_the_synchronous_limit_crosses_the_resonances_with_a_warning_each(
    client: TestClient,
) -> None:
    out = _post(client, {**RUN, "duration_days": 40.0}, figures=True)
    evolution = out["evolution"]
    assert evolution is not None
    limit_days = synchronous_limit_s(0.056, OMEGA0, DAMPER, 0.45 * units.DEG) / units.DAY
    assert out["synchronous_limit_days"] == pytest.approx(limit_days)
    passages = evolution["passages"]
    # Every resonance of (2.7) up to l = 8 is crossed on the way down, largest first.
    rates = [p["resonance"]["omega_deg_s"] for p in passages]
    assert rates == sorted(rates, reverse=True)
    assert len(passages) == len(evolution["resonances"])
    first = passages[0]
    assert first["resonance"]["omega_deg_s"] == pytest.approx(LARGEST_DEG_S)
    assert first["omega_deg_s"] == pytest.approx(LARGEST_DEG_S)
    # The largest resonance is reached at the synchronous limit, by definition of that limit.
    assert first["t_days"] == pytest.approx(limit_days, rel=1e-6)
    assert all(p["direction"] == "down" for p in passages)
    times = [p["t_days"] for p in passages]
    assert times == sorted(times)
    warning = next(w for w in out["warnings"] if "passed" in w)
    for p in passages:
        assert f"{p['resonance']['omega_deg_s']:.4g} deg/s" in warning
        assert f"t = {p['t_days']:.4g} days" in warning
    assert evolution["approach"]["kind"] == "P0 = 0"
    # Above the largest resonance the answer is the ordinary exact average, to its tolerance.
    t = np.asarray(out["t_days"]) * units.DAY
    above = t < first["t_days"] * units.DAY
    law = decay_law(0.056, OMEGA0, DAMPER, 0.45 * units.DEG, t[above])
    np.testing.assert_allclose(
        np.asarray(out["omega_deg_s"])[above] * units.DEG, law.omega_rad_s, rtol=1e-7
    )
    # Ω keeps falling through every interval: (2.8) has no equilibrium before Ω = 0 here.
    assert np.all(np.diff(out["omega_deg_s"]) < 0)
    roles = [t.get("meta", {}).get("role") for t in out["figures"]["decay"]["data"]]
    assert "resonances" in roles and "passages" in roles


def test_a_run_started_below_the_largest_resonance_is_answered(client: TestClient) -> None:
    start = 0.9 * LARGEST_DEG_S
    out = _post(client, {**RUN, "omega_initial_deg_s": start, "duration_days": 20.0})
    evolution = out["evolution"]
    assert out["synchronous_limit_days"] == 0.0
    assert all(p["resonance"]["omega_deg_s"] < start for p in evolution["passages"])
    assert out["omega_deg_s"][0] == pytest.approx(start)
    # The intervals between resonant points tile |Ω| from 0 to the existence limit of (2.3).
    intervals = evolution["intervals_deg_s"]
    assert intervals[0][0] == 0.0
    assert all(a[1] == pytest.approx(b[0]) for a, b in itertools.pairwise(intervals))
    limit = out["applicability"]["existence_limit_deg_s"]
    assert intervals[-1][1] == pytest.approx(limit)


def test_above_the_resonances_nothing_changes(client: TestClient) -> None:
    out = _post(client, {**RUN, "duration_days": 10.0})
    assert out["evolution"] is None
    assert not any("passed" in w for w in out["warnings"])


def test_the_closed_forms_keep_the_synchronous_limit(client: TestClient) -> None:
    for body in (
        {**RUN, "duration_days": 40.0, "law": "closed-form"},
        {**RUN, "omega_initial_deg_s": 0.1, "duration_days": 1.0, "law": "closed-form"},
    ):
        r = client.post(API, json=body)
        assert r.status_code == 422, r.text
        assert r.json()["field"] in ("duration_days", "omega_initial_deg_s")


def test_a_fluid_damper_passes_the_resonances_too(client: TestClient) -> None:
    fluid = {"type": "fluid", "r22_plus_r33_over_a": 2.0}
    out = _post(client, {**RUN, "damper": fluid, "duration_days": 60.0})
    assert out["evolution"]["passages"]
    assert math.isclose(out["omega_deg_s"][0], 0.45)
