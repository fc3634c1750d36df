"""The required external moments of §4 with their figure: Ω(t) under either moment alone."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fastapi.testclient import TestClient

API = "/api/v1/orientation/required-moments"
BODY = {"tau_days": 10.0, "omega_initial_deg_s": 0.45, "interval_days": 10.0}


def test_the_figure_lays_the_constant_moments_line_beside_the_exponential(
    client: TestClient,
) -> None:
    r = client.post(API, json=BODY, params={"figures": "true"})
    assert r.status_code == 200, r.text
    out = r.json()
    fig = out["figures"]["omega"]
    assert fig["layout"]["meta"]["figure"] == "required-moments"
    traces = {trace["meta"]["role"]: trace for trace in fig["data"]}
    assert set(traces) == {"exponential", "constant", "gap"}
    t = np.asarray(traces["exponential"]["x"])
    assert t[0] == 0.0 and t[-1] == 10.0
    np.testing.assert_allclose(traces["exponential"]["y"], 0.45 * np.exp(-t / 10.0), rtol=1e-12)
    line = np.asarray(traces["constant"]["y"])
    # The same end points, and a straight line: the moment is constant.
    assert line[0] == pytest.approx(0.45, rel=1e-12)
    assert line[-1] == pytest.approx(0.45 * math.exp(-1.0), rel=1e-12)
    np.testing.assert_allclose(np.diff(line, 2), 0.0, atol=1e-12)
    gap = traces["gap"]
    assert gap["x"] == [out["constant_largest_gap_at_days"]] * 2
    assert abs(gap["y"][1] - gap["y"][0]) == pytest.approx(
        out["constant_largest_gap_deg_s"], rel=1e-12
    )
    # Without ?figures the answer carries none.
    assert client.post(API, json=BODY).json()["figures"] is None


@pytest.mark.parametrize(
    ("tau_days", "gap_deg_s", "at_days"), [(5.9, 0.07491, 4.310), (10.0, 0.03507, 4.587)]
)
def test_the_constant_moment_strays_from_the_exponential_over_ten_days(
    client: TestClient, tau_days: float, gap_deg_s: float, at_days: float
) -> None:
    out = client.post(API, json={**BODY, "tau_days": tau_days}).json()
    assert out["constant_largest_gap_deg_s"] == pytest.approx(gap_deg_s, rel=1e-3)
    assert out["constant_largest_gap_at_days"] == pytest.approx(at_days, rel=1e-3)
