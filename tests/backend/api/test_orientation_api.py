"""Orientation-regime routes through HTTP: the paper's numbers, the series and their figures,
and a 422 naming the field for every input that makes no physical sense."""

from __future__ import annotations

import copy
import math
from typing import Any

import numpy as np
import plotly.graph_objects as go
import pytest
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given
from hypothesis import settings as hypothesis_settings
from hypothesis import strategies as st

from orientation_bodies import FLYWHEEL
from spinlab.api.app import create_app
from spinlab.settings import Settings

API = "/api/v1/orientation"
PAPER = {"lambda": 0.056, "omega0_deg_s": 0.067}
RUN = {**PAPER, "omega_initial_deg_s": 0.45, "duration_days": 10.0, "damper": FLYWHEEL}
SHORT_RUN = {**RUN, "duration_days": 1.0, "n_points": 201}


def _with(body: dict[str, Any], path: str, value: Any) -> dict[str, Any]:
    """A deep copy of ``body`` with the member at the dotted ``path`` replaced."""
    out = copy.deepcopy(body)
    *parents, last = path.split(".")
    node = out
    for key in parents:
        node = node[key]
    node[last] = value
    return out


def _ok(client: TestClient, route: str, body: dict[str, Any], **params: Any) -> dict[str, Any]:
    r = client.post(f"{API}/{route}", json=body, params=params)
    assert r.status_code == 200, r.text
    result: dict[str, Any] = r.json()
    return result


# --- the paper's numbers ---------------------------------------------------------------------


def test_preset_is_the_papers_complex_and_its_flywheel_gives_the_measured_tau(
    client: TestClient,
) -> None:
    r = client.get(f"{API}/preset")
    assert r.status_code == 200
    preset = r.json()
    assert preset["lambda"] == 0.056
    assert preset["omega0_deg_s"] == 0.067
    assert preset["damper"]["type"] == "flywheel"
    body = {
        k: preset[k]
        for k in ("lambda", "omega0_deg_s", "omega_initial_deg_s", "duration_days", "damper")
    }
    sim = _ok(client, "simulate", body)
    assert sim["fitted_tau_days"] == pytest.approx(8.5, abs=0.3)
    fluid = _ok(client, "decay-law", {**body, "damper": preset["fluid_damper"]})
    assert fluid["fluid"]["tau_days"] == pytest.approx(8.5, rel=1e-12)


def test_precession_at_a_rate_in_the_domain(client: TestClient) -> None:
    out = _ok(client, "precession", {**PAPER, "omega_deg_s": 0.3})
    lam, w, w0 = 0.056, 0.3, 0.067
    assert out["exists"] is True
    assert out["beta0_deg"] == pytest.approx(
        math.degrees(math.asin(lam * w / (w0 * (4 - 3 * lam)))), rel=1e-12
    )
    assert out["p0_deg_s"] == pytest.approx(4 * (1 - lam) * w / (4 - 3 * lam), rel=1e-12)
    assert out["cos2_beta0"] == pytest.approx(math.cos(math.radians(out["beta0_deg"])) ** 2)
    assert out["existence_limit_deg_s"] == pytest.approx(w0 * (4 - 3 * lam) / lam, rel=1e-12)
    assert out["in_applicability_domain"] is True


def test_precession_beyond_the_existence_limit_does_not_exist(client: TestClient) -> None:
    out = _ok(client, "precession", {**PAPER, "omega_deg_s": -5.0})
    assert out["exists"] is False
    assert out["beta0_deg"] is None and out["cos2_beta0"] is None
    assert out["in_applicability_domain"] is False
    assert out["p0_deg_s"] < 0


def test_resonances_27_are_sorted_and_the_largest_is_near_two_omega0(client: TestClient) -> None:
    out = _ok(client, "resonances", {**PAPER, "l_max": 8})
    res = out["resonances"]
    assert out["condition"] == "(2.7)"
    assert [r["omega_deg_s"] for r in res] == sorted(r["omega_deg_s"] for r in res)
    assert {r["l"] for r in res} == set(range(1, 9))
    assert all(r["m"] is None and r["condition"] == "(2.7)" for r in res)
    top = res[-1]
    assert top["l"] == 1
    assert top["omega_over_omega0"] == pytest.approx(1.99, abs=0.01)
    assert top["omega_deg_s"] == pytest.approx(top["omega_over_omega0"] * 0.067, rel=1e-12)


def test_resonances_26_with_orbital_harmonics(client: TestClient) -> None:
    out = _ok(client, "resonances", {**PAPER, "l_max": 2, "m_max": 2})
    res = out["resonances"]
    assert out["condition"] == "(2.6)"
    assert res and all(r["condition"] == "(2.6)" and r["m"] is not None for r in res)
    assert {r["kind"] for r in res} == {"natural frequency", "commensurability"}
    for r in res:
        if r["kind"] == "commensurability":
            # lω₀ + mP₀ = 0 at the listed Ω
            assert r["l"] * 0.067 + r["m"] * r["p0_deg_s"] == pytest.approx(0.0, abs=1e-12)


def test_applicability_reproduces_the_papers_domain(client: TestClient) -> None:
    out = _ok(client, "applicability", PAPER)
    assert out["omega_min_deg_s"] == pytest.approx(0.13, abs=0.005)
    assert out["omega_max_deg_s"] == pytest.approx(0.46, abs=0.005)
    assert out["limited_by"] == {"min": "resonance l=1 (2.7)", "max": "cos²β₀ ≥ 0.99"}
    assert out["is_empty"] is False
    assert out["figures"] is None


def test_applicability_upper_bound_is_7_7_omega0_for_lambda_0_05(client: TestClient) -> None:
    out = _ok(client, "applicability", {"lambda": 0.05, "omega0_deg_s": 0.067})
    assert out["omega_max_over_omega0"] == pytest.approx(7.7, abs=0.05)


def test_applicability_figure_marks_resonances_and_shades_the_band(client: TestClient) -> None:
    out = _ok(client, "applicability", PAPER, figures="true")
    fig = out["figures"]["beta0"]
    go.Figure(fig)
    roles = [t["meta"]["role"] for t in fig["data"]]
    assert roles == ["beta0", "resonances"]
    marks = fig["data"][1]
    assert marks["x"] == pytest.approx([r["omega_deg_s"] for r in out["resonances"]])
    band = fig["layout"]["shapes"][0]
    assert (band["x0"], band["x1"]) == pytest.approx(
        (out["omega_min_deg_s"], out["omega_max_deg_s"])
    )
    assert fig["layout"]["xaxis"]["title"]["text"] == "Ω (deg/s)"
    assert fig["layout"]["yaxis"]["title"]["text"] == "β₀ (deg)"


# --- averaged decay laws ----------------------------------------------------------------------


def test_fluid_decay_law_closed_form_is_the_exponential_31(client: TestClient) -> None:
    fluid = {"type": "fluid", "r22_plus_r33_over_a": 2.0}
    out = _ok(client, "decay-law", {**RUN, "damper": fluid, "law": "closed-form", "n_points": 11})
    lam, w0 = 0.056, math.radians(0.067)
    tau_days = (4 - 3 * lam) / (2 * w0**2 * 2.0 * (1 - lam)) / 86400.0
    t = np.array(out["t_days"])
    assert t.tolist() == pytest.approx(np.linspace(0, 10, 11).tolist())
    assert out["omega_deg_s"] == pytest.approx((0.45 * np.exp(-t / tau_days)).tolist(), rel=1e-12)
    assert out["tau_days_local"] == pytest.approx([tau_days] * 11, rel=1e-12)
    assert out["fluid"]["tau_days"] == pytest.approx(tau_days, rel=1e-12)
    assert out["flywheel"] is None


def test_flywheel_exact_average_and_closed_form_agree_to_the_cos2_factor(
    client: TestClient,
) -> None:
    exact = _ok(client, "decay-law", {**RUN, "law": "exact-average"})
    closed = _ok(client, "decay-law", {**RUN, "law": "closed-form"})
    assert exact["t_days"] == closed["t_days"]
    assert len(exact["omega_deg_s"]) == len(exact["tau_days_local"]) == 201
    a, c = np.array(exact["omega_deg_s"]), np.array(closed["omega_deg_s"])
    # (3.4) drops cos²β₀ ≥ 0.99 (the domain's bound): the decay rates differ by at most 1 %.
    assert np.max(np.abs(a - c) / a) < 0.01
    assert exact["synchronous_limit_days"] == pytest.approx(10.31, abs=0.01)
    fly = exact["flywheel"]
    assert fly["j_over_a"] == 0.043
    assert fly["tau_exponential_days"] == pytest.approx(
        fly["b_per_s"] ** 2 / (0.043 * fly["a_per_s3"]) / 86400.0
    )


def test_decay_law_without_dissipation_has_no_local_tau(client: TestClient) -> None:
    out = _ok(client, "decay-law", _with(RUN, "damper.kappa1_per_s", 0.0))
    assert set(out["omega_deg_s"]) == {0.45}
    assert set(out["tau_days_local"]) == {None}
    assert out["synchronous_limit_days"] is None


def test_decay_law_figures(client: TestClient) -> None:
    out = _ok(client, "decay-law", RUN, figures="true")
    decay = out["figures"]["decay"]
    go.Figure(decay)
    assert [t["meta"]["role"] for t in decay["data"]] == ["omega", "tau-local"]
    assert decay["layout"]["yaxis2"]["title"]["text"] == "local τ (days)"
    go.Figure(out["figures"]["beta0"])


# --- the full equations -----------------------------------------------------------------------


def test_simulation_trend_follows_the_averaged_law_within_epsilon(client: TestClient) -> None:
    sim = _ok(client, "simulate", RUN)
    n = len(sim["t_days"])
    assert n == 2001 and sim["n_samples_run"] == 2001
    for name in (
        "omega1_deg_s",
        "omega1_trend_deg_s",
        "averaged_deg_s",
        "closed_form_deg_s",
        "residual_deg_s",
        "orientation_error_deg",
        "beta_deg",
        "delta_deg",
        "tau_local_days",
    ):
        assert len(sim[name]) == n, name
    assert sim["t_days"][0] == 0.0 and sim["t_days"][-1] == pytest.approx(10.0)
    assert sim["omega1_deg_s"][0] == pytest.approx(0.45, rel=1e-12)
    # The averaging theorem: O(ε) over times ~1/ε; here ε = J/A = 0.043.
    assert sim["max_relative_deviation"] < 0.043
    trend = np.array([np.nan if v is None else v for v in sim["omega1_trend_deg_s"]])
    inside = np.isfinite(trend)
    assert not inside[0] and not inside[-1] and inside[n // 2]
    residual = trend - np.array(sim["averaged_deg_s"])
    assert np.array(sim["residual_deg_s"], dtype=float)[inside] == pytest.approx(
        residual[inside], abs=1e-15
    )
    assert sim["invariant_drift"] < 1e-8
    assert sim["fitted_tau_days"] == pytest.approx(sim["fitted_tau_averaged_days"], rel=0.01)
    assert sim["tau_exponential_days"] == pytest.approx(7.99, abs=0.01)
    assert sim["beta0_initial_deg"] == pytest.approx(5.633, abs=1e-3)
    # The orientation error follows the tilt β₀(Ω) of the slowly decaying precession.
    assert sim["orientation_error_deg"][0] == pytest.approx(sim["beta0_initial_deg"], rel=1e-9)
    assert sim["orientation_error_deg"][-1] < sim["orientation_error_deg"][0]
    assert sim["success"] is True and sim["warnings"] == []


def test_simulation_series_are_decimated_from_one_run(client: TestClient) -> None:
    full = _ok(client, "simulate", SHORT_RUN | {"n_points": 2001})
    coarse = _ok(client, "simulate", SHORT_RUN | {"n_points": 101})
    assert coarse["n_samples_run"] == 2001
    assert len(coarse["t_days"]) == 101
    for name in ("t_days", "omega1_deg_s", "averaged_deg_s", "orientation_error_deg"):
        assert coarse[name] == full[name][::20], name
    assert coarse["fitted_tau_days"] == full["fitted_tau_days"]


def test_simulation_at_zero_epsilon_stays_on_the_precession(client: TestClient) -> None:
    sim = _ok(client, "simulate", _with(SHORT_RUN, "damper.j_over_a", 0.0))
    omega = np.array(sim["omega1_deg_s"])
    assert np.max(np.abs(omega - 0.45)) < 1e-9
    assert sim["fitted_tau_days"] is None  # no decay: no finite τ
    assert sim["synchronous_limit_days"] is None
    assert sim["averaged_deg_s"] == pytest.approx([0.45] * len(omega), rel=1e-12)


def test_simulation_shorter_than_a_revolution_warns_of_the_missing_trend(
    client: TestClient,
) -> None:
    sim = _ok(client, "simulate", RUN | {"duration_days": 0.05, "n_points": 11})
    assert set(sim["omega1_trend_deg_s"]) == {None}
    assert sim["max_relative_deviation"] is None
    assert any("shorter than one orbital revolution" in w for w in sim["warnings"])


def test_simulation_figures_validate_and_carry_every_series(client: TestClient) -> None:
    sim = _ok(client, "simulate", SHORT_RUN, figures="true")
    figures = sim["figures"]
    assert set(figures) == {"omega", "orientation_error", "residuals", "beta0"}
    for name, fig in figures.items():
        rebuilt = go.Figure(fig)  # raises on any property plotly.js does not know
        assert rebuilt.layout.title.text, name
        assert "(" in rebuilt.layout.xaxis.title.text and "(" in rebuilt.layout.yaxis.title.text
        assert all("hovertemplate" in t for t in fig["data"]), name
    omega = figures["omega"]
    assert [t["meta"]["role"] for t in omega["data"]] == [
        "raw",
        "trend",
        "averaged",
        "closed-form",
    ]
    assert omega["data"][0]["y"] == pytest.approx(sim["omega1_deg_s"])
    assert omega["data"][0]["x"] == pytest.approx(sim["t_days"])
    assert omega["layout"]["xaxis"]["title"]["text"] == "t (days)"
    assert omega["layout"]["yaxis"]["title"]["text"] == "Ω, ω₁ (deg/s)"
    error = figures["orientation_error"]
    assert error["data"][0]["y"] == pytest.approx(sim["orientation_error_deg"])
    assert error["layout"]["yaxis"]["title"]["text"] == "orientation error (deg)"
    residuals = figures["residuals"]
    assert residuals["data"][1]["meta"]["role"] == "residual"
    assert residuals["layout"]["yaxis"]["title"]["text"] == "residual (deg/s)"


# --- 422 naming the field ----------------------------------------------------------------------

BAD_INPUTS = [
    ("simulate", "lambda", 0.0, "lambda"),
    ("simulate", "lambda", 1.0, "lambda"),
    ("decay-law", "lambda", -0.2, "lambda"),
    ("applicability", "lambda", 1.5, "lambda"),
    ("precession", "lambda", 0.0, "lambda"),
    ("resonances", "lambda", 1.0, "lambda"),
    ("simulate", "omega0_deg_s", 0.0, "omega0_deg_s"),
    ("precession", "omega0_deg_s", 11.0, "omega0_deg_s"),
    ("applicability", "omega0_deg_s", 1e-9, "omega0_deg_s"),
    ("precession", "lambda", 1e-9, "lambda"),
    ("decay-law", "damper.kappa1_per_s", 1e5, "damper.kappa1_per_s"),
    ("decay-law", "damper.kappa2_per_s2", 1e154, "damper.kappa2_per_s2"),
    (
        "decay-law",
        "damper",
        {"type": "fluid", "r22_plus_r33_over_a": 1e300},
        "damper.r22_plus_r33_over_a",
    ),
    ("simulate", "damper.axis", [0.0, 0.0, 0.0], "damper.axis"),
    ("simulate", "damper.axis", [0.0, 1.0, 1.0], "damper.axis"),
    ("decay-law", "damper.axis", [0.0, 1.0], "damper.axis"),
    ("simulate", "damper.kappa1_per_s", -0.01, "damper.kappa1_per_s"),
    ("decay-law", "damper.kappa2_per_s2", -1e-5, "damper.kappa2_per_s2"),
    ("simulate", "damper.j_over_a", -0.01, "damper.j_over_a"),
    ("simulate", "damper.j_over_a", 1.0, "damper.j_over_a"),
    (
        "decay-law",
        "damper",
        {"type": "fluid", "r22_plus_r33_over_a": -2.0},
        "damper.r22_plus_r33_over_a",
    ),
    ("simulate", "damper", {"type": "fluid", "r22_plus_r33_over_a": 2.0}, "damper.r_over_a_s"),
    ("decay-law", "damper", {"type": "fluid"}, "damper.r22_plus_r33_over_a"),
    (
        "simulate",
        "damper",
        {"type": "fluid", "r_over_a_s": [0.0, 1.0, 1.0, 2.0, 0.0, 0.0]},
        "damper.r_over_a_s",
    ),
    (
        "decay-law",
        "damper",
        {"type": "fluid", "r22_plus_r33_over_a": 2.0, "r_over_a_s": [0.0, 1.0, 0.5, 0, 0, 0]},
        "damper.r22_plus_r33_over_a",
    ),
    ("simulate", "damper", {"type": "fluid", "r_over_a_s": [1.0] * 5}, "damper.r_over_a_s"),
    ("simulate", "external_moment", {"linear_per_day": -0.1}, "external_moment.linear_per_day"),
    ("simulate", "damper", {"type": "magnet"}, "damper"),
    ("simulate", "omega_initial_deg_s", 5.0, "omega_initial_deg_s"),
    ("decay-law", "omega_initial_deg_s", -4.6, "omega_initial_deg_s"),
    ("decay-law", "omega_initial_deg_s", 0.0, "omega_initial_deg_s"),
    ("simulate", "omega_initial_deg_s", 0.0, "omega_initial_deg_s"),
    ("simulate", "duration_days", 0.0, "duration_days"),
    ("simulate", "rtol", 1e-2, "rtol"),
    ("simulate", "rtol", 0.0, "rtol"),
    ("simulate", "n_points", 1, "n_points"),
    ("decay-law", "law", "linear", "law"),
    ("resonances", "l_max", 0, "l_max"),
    ("resonances", "l_max", 201, "l_max"),
    ("resonances", "m_max", -1, "m_max"),
    ("applicability", "cos2_min", 1.0, "cos2_min"),
    ("applicability", "l_max", 0, "l_max"),
    ("simulate", "epsilon_b_over_c", 0.9, "epsilon_b_over_c"),
    ("simulate", "unknown_field", 1, "unknown_field"),
]

_BODIES = {
    "simulate": RUN,
    "decay-law": RUN,
    "applicability": PAPER,
    "resonances": PAPER,
    "precession": {**PAPER, "omega_deg_s": 0.3},
}


@pytest.mark.parametrize(("route", "path", "value", "field"), BAD_INPUTS)
def test_physically_meaningless_input_is_422_naming_the_field(
    client: TestClient, route: str, path: str, value: Any, field: str
) -> None:
    r = client.post(f"{API}/{route}", json=_with(_BODIES[route], path, value))
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    problem = r.json()
    assert problem["field"] == field
    assert problem["detail"]


def test_no_precession_names_the_bound_in_deg_s(client: TestClient) -> None:
    r = client.post(f"{API}/simulate", json=_with(RUN, "omega_initial_deg_s", 5.0))
    assert r.json()["title"] == "Invalid parameter"
    assert "|Ω| < 4.58471 deg/s" in r.json()["detail"]


def test_synchronous_limit_is_named_in_days(client: TestClient) -> None:
    r = client.post(f"{API}/decay-law", json=_with(RUN, "duration_days", 11.0))
    assert r.status_code == 200, r.text
    assert r.json()["synchronous_limit_days"] == pytest.approx(10.31, abs=0.01)
    # The closed form does not cross the resonance: it names the limit in days.
    body = _with(RUN, "duration_days", 11.0) | {"law": "closed-form"}
    problem = client.post(f"{API}/decay-law", json=body).json()
    assert "10.31 days" in problem["detail"], problem
    # Days only: "after 890739 s (10.31 days)" spoke the internal unit first.
    assert " s " not in problem["detail"] and "890739" not in problem["detail"]


def test_fluid_damper_on_the_full_equations_asks_for_the_whole_tensor(
    client: TestClient,
) -> None:
    fluid = {"type": "fluid", "r22_plus_r33_over_a": 2.0}
    problem = client.post(f"{API}/simulate", json={**RUN, "damper": fluid}).json()
    assert problem["field"] == "damper.r_over_a_s"
    assert "[R₁₁, R₂₂, R₃₃, R₁₂, R₁₃, R₂₃]/A in seconds" in problem["detail"]


@pytest.mark.parametrize(
    ("route", "body", "field", "limit"),
    [
        ("simulate", RUN | {"n_points": 1_000_000}, "n_points", "max_sync_samples"),
        ("decay-law", RUN | {"n_points": 1_000_000}, "n_points", "max_sync_samples"),
        ("simulate", RUN | {"rtol": 1e-13}, "rtol", "min_sync_rtol"),
        (
            "simulate",
            _with(RUN, "damper.kappa1_per_s", 0.0) | {"duration_days": 60.0},
            "duration_days",
            "max_sync_duration_s",
        ),
        (
            "simulate",
            _with(RUN, "damper.kappa1_per_s", 1e4) | {"duration_days": 5.0},
            "duration_days",
            "sync_time_budget_s",
        ),
        ("resonances", PAPER | {"l_max": 200, "m_max": 200}, "m_max", "sync_time_budget_s"),
    ],
)
def test_work_over_a_synchronous_bound_is_refused_before_it_starts(
    client: TestClient, route: str, body: dict[str, Any], field: str, limit: str
) -> None:
    r = client.post(f"{API}/{route}", json=body)
    assert r.status_code == 422, r.text
    problem = r.json()
    assert problem["title"] == "Limit exceeded"
    assert (problem["field"], problem["limit"]) == (field, limit)
    if route == "simulate":
        assert problem["job_kind"] == "satellite-simulation"
        assert '"kind": "satellite-simulation"' in problem["detail"]


def test_inputs_that_overflow_the_numerics_are_422_not_500(client: TestClient) -> None:
    # Every check passes (0 ≤ J/A < 1), but a subnormal J/A divides by zero in the quadrature
    # of the synchronous limit.
    damper = {**FLYWHEEL, "j_over_a": 2.2250738585e-313, "kappa1_per_s": 1.0}
    body = {
        "lambda": 0.5,
        "omega0_deg_s": 0.25,
        "omega_initial_deg_s": 1.0,
        "duration_days": 1.0,
        "damper": damper,
    }
    r = client.post(f"{API}/decay-law", json=body)
    assert r.status_code == 422, r.text
    assert r.json()["title"] == "Computation failed"


def test_trial_run_prices_a_simulation_against_the_time_budget(
    settings: Settings, admin_headers: dict[str, str]
) -> None:
    # A stiff damper passes the stability bound but not the price of its trial run.
    tight = settings.model_copy(update={"sync_time_budget_s": 0.5})
    body = _with(RUN, "damper.kappa1_per_s", 3.0) | {"duration_days": 1.0}
    with TestClient(create_app(tight), raise_server_exceptions=False, headers=admin_headers) as c:
        r = c.post(f"{API}/simulate", json=body)
    assert r.status_code == 422, r.text
    assert r.json()["limit"] == "sync_time_budget_s"


@hypothesis_settings(
    max_examples=60,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(
    lam=st.one_of(st.floats(allow_nan=False, allow_infinity=False), st.floats(-0.1, 1.1)),
    omega0=st.one_of(st.floats(allow_nan=False, allow_infinity=False), st.floats(1e-6, 10.0)),
    omega=st.floats(allow_nan=False, allow_infinity=False, width=32),
    cos2_min=st.floats(0.0, 1.0),
    l_max=st.integers(-3, 12),
)
def test_cheap_routes_never_answer_500(
    client: TestClient, lam: float, omega0: float, omega: float, cos2_min: float, l_max: int
) -> None:
    base = {"lambda": lam, "omega0_deg_s": omega0}
    answers = [
        client.post(f"{API}/precession", json={**base, "omega_deg_s": omega}),
        client.post(f"{API}/applicability", json={**base, "cos2_min": cos2_min, "l_max": l_max}),
        client.post(f"{API}/resonances", json={**base, "l_max": l_max}),
    ]
    for r in answers:
        assert r.status_code in (200, 422), (r.status_code, r.text)


@hypothesis_settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(
    lam=st.floats(0.0, 1.0),
    omega_initial=st.floats(-5.0, 5.0),
    days=st.floats(0.0, 40.0),
    j_over_a=st.floats(0.0, 1.0),
    kappa1=st.floats(0.0, 1e4),
    kappa2=st.floats(0.0, 1e8),
    law=st.sampled_from(["exact-average", "closed-form"]),
)
def test_decay_law_never_answers_500(
    client: TestClient,
    lam: float,
    omega_initial: float,
    days: float,
    j_over_a: float,
    kappa1: float,
    kappa2: float,
    law: str,
) -> None:
    damper = {**FLYWHEEL, "j_over_a": j_over_a, "kappa1_per_s": kappa1, "kappa2_per_s2": kappa2}
    body = {
        **PAPER,
        "lambda": lam,
        "omega_initial_deg_s": omega_initial,
        "duration_days": days,
        "damper": damper,
        "law": law,
        "n_points": 21,
    }
    r = client.post(f"{API}/decay-law", json=body)
    assert r.status_code in (200, 422), (r.status_code, r.text)


@pytest.mark.parametrize("lam", [0.05, 0.1, 0.15, 0.18, 0.2, 0.3])
def test_an_empty_applicability_domain_is_a_warning_of_every_answer_that_depends_on_it(
    client: TestClient, lam: float
) -> None:
    # Regression: λ = 0.2 was flagged only through applicability.is_empty, and the simulation
    # warned of "the applicability domain 0.132 ≤ |Ω| ≤ 0.114 deg/s".
    applicability = _ok(client, "applicability", {**PAPER, "lambda": lam})
    law = _ok(client, "decay-law", {**RUN, "lambda": lam, "duration_days": 2.0, "n_points": 21})
    simulation = _ok(client, "simulate", {**SHORT_RUN, "lambda": lam})
    empty = applicability["is_empty"]
    assert empty == (lam >= 0.18)  # λ ≳ 0.17 at cos²β₀ ≥ 0.99
    for answer, warnings in (
        (applicability, applicability["warnings"]),
        (law, law["warnings"]),
        (simulation, simulation["warnings"]),
    ):
        said = [w for w in warnings if "applicability domain of the exponential decay law" in w]
        assert len(said) == int(empty), (lam, warnings)
        if empty:
            bounds = answer.get("applicability", answer)
            assert f"{bounds['omega_min_deg_s']:.4g} deg/s" in said[0]
            assert "is empty" in said[0]
            assert not any("leaves the applicability domain" in w for w in warnings)
    assert law["applicability"]["warnings"] == applicability["warnings"]


def test_a_decay_law_that_leaves_a_non_empty_domain_says_so(client: TestClient) -> None:
    inside = _ok(client, "decay-law", {**RUN, "duration_days": 2.0, "n_points": 21})
    assert inside["warnings"] == []
    above = _ok(
        client,
        "decay-law",
        {**RUN, "omega_initial_deg_s": 0.6, "duration_days": 2.0, "n_points": 21},
    )
    assert any("leaves the applicability domain 0.13" in w for w in above["warnings"])


# --- durations that are whole numbers of orbital periods ---------------------------------------

_WHOLE_ORBITS = {
    "lambda": 0.1,
    "omega0_deg_s": 0.06,
    "omega_initial_deg_s": 0.25,
    "damper": {"type": "flywheel", "j_over_a": 0.02, "kappa1_per_s": 0.006,
               "kappa2_per_s2": 4e-6, "axis": [0.0, 0.8, 0.6]},
    "n_points": 201,
}  # fmt: skip


@pytest.mark.parametrize(
    "body",
    [
        _WHOLE_ORBITS | {"duration_days": 5.0},  # 72 orbits of 6000 s
        _WHOLE_ORBITS | {"duration_days": 2.5},  # 36 orbits
        # the paper's complex, 10 orbits at 0.067 deg/s
        RUN | {"duration_days": 0.6218905472636815, "n_points": 201},
    ],
    ids=["5-days", "2.5-days", "paper-10-orbits"],
)
def test_simulation_of_whole_orbits_has_every_revolution_mean(
    client: TestClient, body: dict[str, Any]
) -> None:
    sim = _ok(client, "simulate", body)
    period_days = 360.0 / body["omega0_deg_s"] / 86_400.0
    n_orbits = round(body["duration_days"] / period_days)
    assert math.isclose(body["duration_days"], n_orbits * period_days, rel_tol=1e-12)
    trend = np.array(sim["omega1_trend_deg_s"], dtype=float)
    assert np.isfinite(trend[len(trend) // 2])
    # the trend exists between the first and the last mid-revolution time: n_orbits means
    t = np.array(sim["t_days"])
    inside = (t > 0.501 * period_days) & (t < (n_orbits - 0.501) * period_days)
    assert np.all(np.isfinite(trend[inside]))
