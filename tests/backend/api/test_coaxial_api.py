"""Coaxial routes through HTTP: simulate, design map, curves, preset, and every refusal."""

from __future__ import annotations

import base64
import dataclasses
import json
import math
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np
import plotly.graph_objects as go
import pytest
from fastapi.testclient import TestClient

from inline_engine import InlineEngine
from spinlab.api.app import create_app
from spinlab.physics.coaxial_comparison import compare_with_approximations
from spinlab.physics.coaxial_design_map import DesignMap
from spinlab.physics.coaxial_presets import PAPER_EXAMPLE_INPUTS, paper_example
from spinlab.services.coaxial import simulation as coaxial_service
from spinlab.services.coaxial.design_map_job import DesignMapParams
from spinlab.settings import Settings

SIMULATE = "/api/v1/coaxial/simulate"
DESIGN_MAP = "/api/v1/coaxial/design-map"
CURVES = "/api/v1/coaxial/curves"
PRESET = "/api/v1/coaxial/preset"

#: The illustrative candidates ranked by (4.9): G lies farthest above the line, A farthest below.
EXPECTED_ORDER = ["G", "E", "D", "F", "B", "C", "A"]


@pytest.fixture
def preset(client: TestClient) -> dict[str, Any]:
    r = client.get(PRESET)
    assert r.status_code == 200, r.text
    body: dict[str, Any] = r.json()
    return body


def _small_map(preset: dict[str, Any], **changes: Any) -> dict[str, Any]:
    body = {"n_a": 6, "n_c": 5, "candidates": preset["candidates"]}
    body.update(changes)
    return body


def _array(value: Any) -> np.ndarray[Any, Any]:
    """A figure array as plotly serialises it: a list, or a base64 typed array of numpy data."""
    if isinstance(value, dict) and "bdata" in value:
        shape = tuple(int(n) for n in str(value["shape"]).split(","))
        raw = base64.b64decode(value["bdata"])
        return np.frombuffer(raw, dtype=np.dtype(value["dtype"])).reshape(shape)
    return np.asarray(value)


def _assert_problem(r: Any, field: str, *, limit: str | None = None) -> dict[str, Any]:
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    problem: dict[str, Any] = r.json()
    assert problem["field"] == field, problem
    assert problem["detail"]
    if limit is not None:
        assert problem["limit"] == limit
    return problem


def test_preset_is_the_paper_example_with_illustrative_candidates(
    preset: dict[str, Any],
) -> None:
    assert preset["inputs"] == {
        **PAPER_EXAMPLE_INPUTS,
        "g0": None,
        "phi0_rad": 0.0,
        "delta0_rad": 0.0,
        "m_delta_n_m": 0.0,
        "centre_of_mass": None,
    }
    assert [c["label"] for c in preset["candidates"]] == ["B", "E", "A", "G", "C", "F", "D"]
    assert any("illustrative" in note for note in preset["notes"])
    assert any("transverse rate" in note for note in preset["notes"])
    assert preset["inputs"]["transverse_rate_sign"] == 1
    assert any("q₂(0) = ωL₀ = +1.1 rad/s" in note for note in preset["notes"])


def test_schema_says_which_reading_of_l0_the_defaults_use(client: TestClient) -> None:
    schema = client.get("/api/v1/openapi.json").json()["components"]["schemas"]
    assert "L₀ = 1.1 rad/s" in schema["CoaxialInputs"]["description"]
    assert "transverse rate" in schema["CoaxialInputs"]["description"]
    sign = schema["CoaxialInputs"]["properties"]["transverse_rate_sign"]
    assert sign["default"] == 1 and sign["enum"] == [1, -1]
    for words in ("q₂(0) = ωL₀ = +1.1 rad/s", "G(0) = L₀ = 1.1/ω ≈ −0.306", "0.1356", "0.2528"):
        assert words in sign["description"], words


def test_the_sign_of_the_transverse_rate_can_be_chosen_and_changes_the_nutation(
    client: TestClient,
) -> None:
    plus = client.post(SIMULATE, json={"n_samples": 2001}).json()
    minus = client.post(SIMULATE, json={"n_samples": 2001, "transverse_rate_sign": -1}).json()
    assert plus["g"] == pytest.approx(-1.1 / 3.6) and minus["g"] == pytest.approx(1.1 / 3.6)
    assert plus["mean_theta2"] == pytest.approx(0.1356, abs=5e-5)
    assert minus["mean_theta2"] == pytest.approx(0.2528, abs=5e-5)
    assert plus["transverse_rate_rad_s"] == minus["transverse_rate_rad_s"] == pytest.approx(1.1)
    small = {"n_a": 3, "n_c": 3, "candidates": []}
    maps = [
        client.post(DESIGN_MAP, json={**small, "base": {"transverse_rate_sign": s}}).json()
        for s in (1, -1)
    ]
    assert maps[1]["constant_inertia"]["metric_full"] == pytest.approx(0.2528, abs=5e-5)
    assert maps[0]["constant_inertia"]["metric_full"] == pytest.approx(0.1356, abs=5e-5)
    report = client.post(
        f"{SIMULATE}/report.html", json={"n_samples": 11, "transverse_rate_sign": -1}
    ).text
    assert "its sign: (p₂, q₂)(0)" in report and "−1" in report


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"transverse_rate_sign": 0}, "transverse_rate_sign"),
        ({"transverse_rate_sign": "-"}, "transverse_rate_sign"),
        ({"g0": 0.3, "transverse_rate_sign": -1}, "transverse_rate_sign"),
    ],
)
def test_a_bad_sign_is_refused_naming_the_field(
    client: TestClient, body: dict[str, Any], field: str
) -> None:
    r = client.post(SIMULATE, json={"n_samples": 11, **body})
    assert r.status_code == 422, r.text
    assert r.json()["field"] == field


def test_simulate_defaults_match_the_numerics_of_the_paper_example(client: TestClient) -> None:
    r = client.post(SIMULATE, json={"n_samples": 201})
    assert r.status_code == 200, r.text
    body = r.json()
    reference = compare_with_approximations(paper_example(), n_samples=201)
    assert len(body["t_s"]) == 201
    assert body["t_s"][-1] == pytest.approx(25.0, rel=0, abs=1e-12)
    np.testing.assert_allclose(body["theta_rad"], reference.simulation.theta, rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        body["theta_approx_rad"], reference.theta_fresnel, rtol=0, atol=1e-12
    )
    np.testing.assert_allclose(
        body["theta_averaged_rad"], reference.theta_averaged, rtol=0, atol=1e-12
    )
    assert body["mean_theta2"] == pytest.approx(reference.mean_theta2_full, rel=1e-12)
    assert body["omega_rad_s"] == pytest.approx(-3.6, rel=1e-12)
    assert body["g"] == pytest.approx(1.1 / -3.6, rel=1e-12)
    assert body["k"] == pytest.approx(5.0 / 0.9, rel=1e-12)
    assert body["region"] == "L"  # Δ_A = Δ_C = 0 lies on the line (4.10)
    assert body["criterion"] == 0.0
    assert body["success"] is True
    assert body["errors"]["transverse_rate_drift_rad_s"] < 1e-8
    assert body["figures"] is None


def test_simulate_with_g0_instead_of_the_transverse_rate(client: TestClient) -> None:
    r = client.post(SIMULATE, json={"g0": 0.2, "delta_a": 0.5, "delta_c": 0.03, "n_samples": 11})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["g"] == 0.2
    assert body["transverse_rate_rad_s"] == pytest.approx(0.72, rel=1e-12)
    assert body["region"] == "D"
    assert body["inputs"]["transverse_rate_rad_s"] is None


def test_simulate_warns_where_the_closed_forms_do_not_apply(client: TestClient) -> None:
    r = client.post(SIMULATE, json={"r0_rad_s": 0.5, "m_delta_n_m": 0.01, "n_samples": 11})
    assert r.status_code == 200, r.text
    warnings = " ".join(r.json()["warnings"])
    assert "r₀ = 0" in warnings
    assert "internal torque" in warnings


def test_simulate_figures_validate_and_overlay_the_approximations(client: TestClient) -> None:
    r = client.post(f"{SIMULATE}?figures=true", json={"delta_a": 0.5, "n_samples": 101})
    assert r.status_code == 200, r.text
    figures = r.json()["figures"]
    assert set(figures) == {"theta", "angles"}
    theta = go.Figure(figures["theta"])
    roles = [t.meta["role"] for t in theta.data]
    assert roles == ["theta_rad", "theta_small_angle_rad", "theta_averaged_rad", "theta_approx_rad"]
    assert theta.layout.xaxis.title.text == "t (s)"
    assert theta.layout.yaxis.title.text == "θ (rad)"
    angles = go.Figure(figures["angles"])
    assert len(angles.data) == 6
    assert angles.layout.yaxis.title.text == "angle (rad)"


def test_design_map_of_64_by_64_answers_with_ranked_candidates_and_curves(
    client: TestClient, preset: dict[str, Any]
) -> None:
    body = {"candidates": preset["candidates"], "curve_labels": ["G", "A"], "curve_samples": 101}
    r = client.post(f"{DESIGN_MAP}?figures=true", json=body)
    assert r.status_code == 200, r.text
    result = r.json()
    grid = result["grid"]
    assert len(grid["delta_a"]) == 64 and len(grid["delta_c"]) == 64
    for key in ("metric_full", "metric_averaged", "criterion", "region"):
        assert len(grid[key]) == 64 and all(len(row) == 64 for row in grid[key]), key
    assert result["n_failed_cells"] == 0 and result["success"] is True
    assert result["k"] == pytest.approx(5.0 / 0.9, rel=1e-12)
    assert result["line"]["delta_c"] == [0.0, 0.3]
    assert result["line"]["delta_a"] == pytest.approx([0.0, 0.3 * 5.0 / 0.9], rel=1e-12)
    # Region D lies above the line Δ_A = kΔ_C, where the criterion (4.9) is positive; cells on
    # the line (here only Δ_A = Δ_C = 0) are region L.
    k = result["k"]
    for i, da in enumerate(grid["delta_a"]):
        for j, dc in enumerate(grid["delta_c"]):
            crit = grid["criterion"][i][j]
            expected = "L" if abs(crit) < 1e-12 else ("D" if crit > 0 else "N")
            assert grid["region"][i][j] == expected
            if abs(da - k * dc) > 1e-9:
                assert grid["region"][i][j] == ("D" if da > k * dc else "N")
    assert grid["region"][0][0] == "L"
    ranked = result["candidates"]
    assert [c["label"] for c in ranked] == EXPECTED_ORDER
    assert [c["rank"] for c in ranked] == list(range(1, 8))
    assert [c["region"] for c in ranked] == ["D"] * 4 + ["N"] * 3
    # Fig. 4: points in D nutate less than the constant-inertia case, points in N more.
    reference = result["constant_inertia"]["metric_full"]
    for c in ranked:
        assert (c["metric_full"] < reference) == (c["region"] == "D"), c["label"]
    curves = result["curves"]
    assert [c["label"] for c in curves] == ["G", "A"]
    assert [c["rank"] for c in curves] == [1, 7]
    assert all(len(c["theta_rad"]) == 101 for c in curves)
    assert set(result["figures"]) == {"map", "theta", "theta_envelope"}
    assert result["metric_unit"] == "rad²"


def test_design_map_figure_has_heatmap_line_regions_and_numbered_candidates(
    client: TestClient, preset: dict[str, Any]
) -> None:
    r = client.post(f"{DESIGN_MAP}?figures=true", json=_small_map(preset, metric="max_theta"))
    assert r.status_code == 200, r.text
    result = r.json()
    fig = go.Figure(result["figures"]["map"])
    heatmap, line, *rest = fig.data
    assert heatmap.type == "heatmap"
    z = _array(result["figures"]["map"]["data"][0]["z"])
    np.testing.assert_array_equal(z, np.array(result["grid"]["metric_full"], dtype=float))
    custom = _array(result["figures"]["map"]["data"][0]["customdata"])
    assert custom.shape == (6, 5, 2)
    np.testing.assert_array_equal(custom[..., 0], result["grid"]["metric_averaged"])
    np.testing.assert_array_equal(custom[..., 1], result["grid"]["criterion"])
    assert np.asarray(heatmap.text).tolist() == result["grid"]["region"]
    assert "criterion" in heatmap.hovertemplate and "(4.4)" in heatmap.hovertemplate
    assert line.meta["role"] == "line"
    assert line.y[-1] == pytest.approx(result["k"] * line.x[-1], rel=1e-12)
    # Only the part inside the map is drawn, so that autorange keeps the map's extent.
    half_cell = 0.5 * (result["grid"]["delta_a"][1] - result["grid"]["delta_a"][0])
    assert max(line.y) <= result["grid"]["delta_a"][-1] + half_cell + 1e-12
    assert list(fig.layout.yaxis.range) == pytest.approx([-half_cell, 1.0 + half_cell])
    markers = [t for t in rest if t.meta["role"] == "candidate"]
    assert [t.meta["label"] for t in markers] == EXPECTED_ORDER
    assert [t.text[0] for t in markers] == [str(n) for n in range(1, 8)]
    assert len({t.marker.color for t in markers}) == 7
    texts = [a.text for a in fig.layout.annotations]
    assert any("D:" in t for t in texts) and any("N:" in t for t in texts)
    assert "kg·m²" in fig.layout.xaxis.title.text and "kg·m²" in fig.layout.yaxis.title.text
    assert "max θ" in fig.layout.title.text
    assert result["metric_unit"] == "rad"


def test_design_map_answers_null_for_a_failed_cell(
    settings: Settings,
    admin_headers: dict[str, str],
    preset: dict[str, Any],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # The integrator reports a cell that did not reach T as NaN; JSON has no NaN.
    real = coaxial_service.compute_design_map

    def with_failed_cell(*args: Any, **kwargs: Any) -> DesignMap:
        dm = real(*args, **kwargs)
        full = dm.metric_full.copy()
        full[2, 3] = np.nan
        return dataclasses.replace(dm, metric_full=full, success=False, message="step too small")

    monkeypatch.setattr(coaxial_service, "compute_design_map", with_failed_cell)
    # The patch exists in this process only: the app computes in its threads, not in workers.
    app = create_app(settings, engine=InlineEngine())
    with TestClient(app, raise_server_exceptions=False, headers=admin_headers) as client:
        r = client.post(f"{DESIGN_MAP}?figures=true", json=_small_map(preset))
    assert r.status_code == 200, r.text
    json.loads(r.text, parse_constant=lambda name: pytest.fail(f"{name} in the answer"))
    result = r.json()
    assert result["grid"]["metric_full"][2][3] is None
    assert result["n_failed_cells"] == 1
    assert result["success"] is False and result["message"] == "step too small"
    z = _array(result["figures"]["map"]["data"][0]["z"])
    assert np.isnan(z[2, 3]) and np.isfinite(np.delete(z.ravel(), 2 * 5 + 3)).all()


def test_curves_carry_full_and_approximate_theta_and_the_reference(client: TestClient) -> None:
    body = {
        "candidates": [
            {"label": "G", "delta_a": 0.9, "delta_c": 0.02, "rank": 1},
            {"label": "cell", "delta_a": 0.4, "delta_c": 0.2},
        ],
        "n_samples": 51,
    }
    r = client.post(f"{CURVES}?figures=true", json=body)
    assert r.status_code == 200, r.text
    result = r.json()
    labels = [c["label"] for c in result["curves"]]
    assert labels == ["G", "cell", "constant inertia"]
    assert [c["reference"] for c in result["curves"]] == [False, False, True]
    # The constant-inertia reference Δ_A = Δ_C = 0 lies on the line (4.10): region L.
    assert [c["region"] for c in result["curves"]] == ["D", "N", "L"]
    for curve in result["curves"]:
        assert curve["success"]
        for key in ("theta_rad", "theta_small_angle_rad", "theta_approx_rad", "theta_averaged_rad"):
            assert len(curve[key]) == 51
            assert curve[key][0] == pytest.approx(math.hypot(0.1, 0.1), rel=1e-3)
    fig = go.Figure(result["figures"]["theta"])
    assert len(fig.data) == 9
    assert [t.meta["role"] for t in fig.data[:3]] == ["full", "averaged", "fresnel"]
    colours = {t.meta["label"]: t.line.color for t in fig.data}
    assert len(set(colours.values())) == 3


def test_curves_colour_a_candidate_as_on_the_map(
    client: TestClient, preset: dict[str, Any]
) -> None:
    result = client.post(f"{DESIGN_MAP}?figures=true", json=_small_map(preset)).json()
    on_map = {
        t["meta"]["label"]: t["marker"]["color"]
        for t in result["figures"]["map"]["data"]
        if t["meta"]["role"] == "candidate"
    }
    c = result["candidates"][2]
    point = {"label": c["label"], "delta_a": c["delta_a"], "delta_c": c["delta_c"]}
    body = {"candidates": [{**point, "rank": c["rank"]}], "n_samples": 11}
    curves = client.post(f"{CURVES}?figures=true", json=body).json()
    full = curves["figures"]["theta"]["data"][0]
    assert full["line"]["color"] == on_map[c["label"]]


def test_design_map_body_is_valid_job_parameters(preset: dict[str, Any]) -> None:
    body = _small_map(preset, n_a=128, n_c=128)
    params = DesignMapParams.model_validate(body)
    assert params.n_a * params.n_c > 64 * 64


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"a1": -2.5}, "a1"),
        ({"a2": 0.0}, "a2"),
        ({"c1": -0.9}, "c1"),
        ({"c2": 0}, "c2"),
        ({"delta_a": 2.5}, "delta_a"),
        ({"delta_a": 3.0}, "delta_a"),
        ({"delta_c": 0.9}, "delta_c"),
        ({"burn_time_s": 0.0}, "burn_time_s"),
        ({"burn_time_s": -25.0}, "burn_time_s"),
        ({"transverse_rate_rad_s": 1.1, "g0": -0.3}, "transverse_rate_rad_s"),
        ({"transverse_rate_rad_s": None}, "transverse_rate_rad_s"),
        ({"transverse_rate_rad_s": -1.0}, "transverse_rate_rad_s"),
        ({"gamma0_rad": 1.6}, "gamma0_rad"),
        ({"sigma0_rad_s": 0.0}, "sigma0_rad_s"),
        ({"n_samples": 1}, "n_samples"),
        ({"n_samples": 1.5}, "n_samples"),
        ({"a1": "heavy"}, "a1"),
        ({"colour": "red"}, "colour"),
    ],
)
def test_simulate_refuses_bad_input_naming_the_field(
    client: TestClient, changes: dict[str, Any], field: str
) -> None:
    _assert_problem(client.post(SIMULATE, json=changes), field)


@pytest.mark.parametrize(
    ("literal", "field"),
    [("NaN", "a1"), ("Infinity", "a1"), ("-Infinity", "c2")],
)
def test_non_finite_inertias_are_refused(client: TestClient, literal: str, field: str) -> None:
    # JSON has no NaN, but Python's parser accepts these literals: they must not get through.
    r = client.post(
        SIMULATE,
        content=f'{{"{field}": {literal}}}',
        headers={"Content-Type": "application/json"},
    )
    _assert_problem(r, field)


def test_simulate_refuses_too_many_samples_naming_the_limit(client: TestClient) -> None:
    _assert_problem(
        client.post(SIMULATE, json={"n_samples": 2_000_000}), "n_samples", limit="max_sync_samples"
    )


def test_simulate_refuses_a_burn_too_long_for_a_synchronous_request(client: TestClient) -> None:
    _assert_problem(
        client.post(SIMULATE, json={"burn_time_s": 5e4}), "burn_time_s", limit="max_sync_periods"
    )


def test_design_map_above_64_by_64_points_to_the_jobs_api(client: TestClient) -> None:
    problem = _assert_problem(
        client.post(DESIGN_MAP, json={"n_a": 65, "n_c": 64}), "n_a", limit="max_sync_cells"
    )
    assert problem["maximum"] == 4096 and problem["value"] == 65 * 64
    assert problem["job_kind"] == "design-map"
    assert "POST /api/v1/jobs" in problem["detail"]
    _assert_problem(
        client.post(DESIGN_MAP, json={"n_a": 5, "n_c": 1000}), "n_c", limit="max_sync_cells"
    )


def test_design_map_refuses_too_much_integration_work(client: TestClient) -> None:
    problem = _assert_problem(
        client.post(DESIGN_MAP, json={"base": {"burn_time_s": 2000.0}}),
        "n_a",
        limit="max_sync_cell_periods",
    )
    assert problem["job_kind"] == "design-map"


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"base": {"a1": -1.0}}, "base.a1"),
        ({"base": {"c1": 0.0}}, "base.c1"),
        ({"base": {"burn_time_s": 0.0}}, "base.burn_time_s"),
        ({"base": {"g0": -0.3, "transverse_rate_rad_s": 1.1}}, "base.transverse_rate_rad_s"),
        ({"delta_a_range": [1.0, 0.0]}, "delta_a_range"),
        ({"delta_a_range": [0.5, 0.5]}, "delta_a_range"),
        ({"delta_c_range": [0.3, 0.0]}, "delta_c_range"),
        ({"delta_a_range": [0.0, 2.5]}, "delta_a_range"),
        ({"delta_c_range": [0.0, 0.95]}, "delta_c_range"),
        ({"delta_a_range": [0.0, 0.5, 1.0]}, "delta_a_range"),
        ({"n_a": 1}, "n_a"),
        ({"n_c": 0}, "n_c"),
        ({"metric": "mean_theta"}, "metric"),
        ({"candidates": [{"label": "", "delta_a": 0.1, "delta_c": 0.1}]}, "candidates[0].label"),
        (
            {
                "candidates": [
                    {"label": "P", "delta_a": 0.1, "delta_c": 0.1},
                    {"label": "P", "delta_a": 0.2, "delta_c": 0.1},
                ]
            },
            "candidates[1].label",
        ),
        ({"candidates": [{"label": "P", "delta_a": 2.5, "delta_c": 0.1}]}, "candidates[0].delta_a"),
        ({"candidates": [{"label": "P", "delta_a": 0.1, "delta_c": 1.0}]}, "candidates[0].delta_c"),
        ({"candidates": [{"label": "P", "delta_a": 0.1}]}, "candidates[0].delta_c"),
        (
            {
                "candidates": [
                    {"label": f"P{i}", "delta_a": 0.1, "delta_c": 0.0} for i in range(101)
                ]
            },
            "candidates",
        ),
        ({"curve_labels": ["Z"]}, "curve_labels[0]"),
        ({"curve_samples": 1}, "curve_samples"),
        ({"grid": 64}, "grid"),
    ],
)
def test_design_map_refuses_bad_input_naming_the_field(
    client: TestClient, preset: dict[str, Any], changes: dict[str, Any], field: str
) -> None:
    _assert_problem(client.post(DESIGN_MAP, json=_small_map(preset, **changes)), field)


def test_design_map_refuses_non_finite_range(client: TestClient) -> None:
    r = client.post(
        DESIGN_MAP,
        content='{"n_a": 4, "n_c": 4, "delta_a_range": [0, Infinity]}',
        headers={"Content-Type": "application/json"},
    )
    _assert_problem(r, "delta_a_range[1]")


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"candidates": []}, "candidates"),
        ({}, "candidates"),
        (
            {"candidates": [{"label": "constant inertia", "delta_a": 0.1, "delta_c": 0.0}]},
            "candidates",
        ),
        ({"candidates": [{"label": "P", "delta_a": 3.0, "delta_c": 0.0}]}, "candidates[0].delta_a"),
        (
            {"candidates": [{"label": "P", "delta_a": 0.1, "delta_c": 0.0, "rank": 0}]},
            "candidates[0].rank",
        ),
        (
            {"candidates": [{"label": "P", "delta_a": 0.1, "delta_c": 0.0}], "n_samples": 50_000},
            "n_samples",
        ),
        (
            {"candidates": [{"label": "P", "delta_a": 0.1, "delta_c": 0.0}], "base": {"a2": -1}},
            "base.a2",
        ),
    ],
)
def test_curves_refuse_bad_input_naming_the_field(
    client: TestClient, body: dict[str, Any], field: str
) -> None:
    _assert_problem(client.post(CURVES, json=body), field)


def test_curves_refuse_too_many_samples_naming_the_limit(client: TestClient) -> None:
    points = [{"label": f"P{i}", "delta_a": 0.01 * i, "delta_c": 0.0} for i in range(24)]
    _assert_problem(
        client.post(CURVES, json={"candidates": points, "n_samples": 20_001}),
        "n_samples",
        limit="max_sync_samples",
    )


def test_concurrent_maps_take_turns_in_the_compiled_kernel(
    client: TestClient, preset: dict[str, Any]
) -> None:
    # The routes run in the threadpool and share one parallel kernel; numba's workqueue layer
    # (used where OpenMP and TBB are missing) aborts the process if two threads enter it at
    # once, so the routes take turns. Concurrent maps must answer as they do alone.
    bodies = [_small_map(preset, metric=m) for m in ("mean_theta2", "final_theta", "max_theta")]
    with ThreadPoolExecutor(max_workers=3) as pool:
        answers = list(pool.map(lambda body: client.post(DESIGN_MAP, json=body), bodies * 2))
    assert [r.status_code for r in answers] == [200] * 6
    for first, again in zip(answers[:3], answers[3:], strict=True):
        assert first.json()["grid"] == again.json()["grid"]


def test_a_32_by_32_map_through_the_api_has_its_diagonal_on_the_line_as_region_l(
    client: TestClient,
) -> None:
    # Regression: this map's diagonal came out 15 D and 17 N by rounding noise.
    k = 5.0 / 0.9
    body = {
        "delta_a_range": [0.0, k * 0.3],
        "delta_c_range": [0.0, 0.3],
        "n_a": 32,
        "n_c": 32,
        "candidates": [
            {"label": "on", "delta_a": k * 0.1, "delta_c": 0.1},
            {"label": "above", "delta_a": 0.9, "delta_c": 0.02},
            {"label": "below", "delta_a": 0.1, "delta_c": 0.2},
        ],
        "curve_labels": ["on"],
        "curve_samples": 11,
    }
    r = client.post(f"{DESIGN_MAP}?figures=true", json=body)
    assert r.status_code == 200, r.text
    result = r.json()
    region = np.array(result["grid"]["region"])
    i, j = np.indices(region.shape)
    assert (region[i == j] == "L").all()
    assert (region[i > j] == "D").all() and (region[i < j] == "N").all()
    ranked = {c["label"]: (c["rank"], c["region"]) for c in result["candidates"]}
    assert ranked == {"above": (1, "D"), "on": (2, "L"), "below": (3, "N")}
    assert result["curves"][0]["region"] == "L"
    figure = go.Figure(result["figures"]["map"])
    assert np.array_equal(np.asarray(figure.data[0].text), region)
    names = [t.name for t in figure.data if t.meta and t.meta.get("role") in ("line", "candidate")]
    assert any(name.startswith("L: on the line Δ_A = k·Δ_C (4.10)") for name in names if name)
    assert "2: on (L)" in names
    report = client.post(f"{DESIGN_MAP}/report.html", json=body).text
    assert "L: on the line (4.10)" in report
    single = client.post(SIMULATE, json={"delta_a": k * 0.1, "delta_c": 0.1, "n_samples": 11})
    assert single.json()["region"] == "L"
    simulation_report = client.post(
        f"{SIMULATE}/report.html", json={"delta_a": k * 0.1, "delta_c": 0.1, "n_samples": 11}
    ).text
    assert "L: on the line (4.10)" in simulation_report


def test_the_region_enum_of_the_api_documents_l_and_its_tolerance(client: TestClient) -> None:
    schemas = client.get("/api/v1/openapi.json").json()["components"]["schemas"]
    for name in ("RankedCandidateOut", "CurveOut", "SimulationOut"):
        region = schemas[name]["properties"]["region"]
        assert region["enum"] == ["D", "N", "L"], name
        assert "L on the line" in region["description"] and "1e-09" in region["description"]
