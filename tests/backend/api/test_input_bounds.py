"""Every physical input of the coaxial and orientation routes has a range from physics.

Values beyond the range — huge magnitudes, subnormals, a burn that removes or adds more than
the inertia there is — are answered 422 naming the field, before any work starts; the ranges
are in the OpenAPI schema, so a client can see them.
"""

from __future__ import annotations

import copy
from typing import Any

import pytest
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given
from hypothesis import settings as hypothesis_settings
from hypothesis import strategies as st

from spinlab.schemas.coaxial import CoaxialInputs
from spinlab.schemas.orientation import FlywheelDamperIn, SimulationRequest

SIMULATE = "/api/v1/coaxial/simulate"
ORIENTATION = "/api/v1/orientation/simulate"
RUN = {
    "lambda": 0.056,
    "omega0_deg_s": 0.067,
    "omega_initial_deg_s": 0.45,
    "duration_days": 1.0,
    "n_points": 11,
    "damper": {"type": "flywheel", "j_over_a": 0.043, "kappa1_per_s": 0.02,
               "kappa2_per_s2": 0.0, "axis": [0.0, 1.0, 0.0]},
}  # fmt: skip


def _problem(r: Any, field: str) -> dict[str, Any]:
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    body: dict[str, Any] = r.json()
    assert body["field"] == field, body
    return body


@pytest.mark.parametrize(
    ("field", "value"),
    [("psi0_rad", 1e300), ("burn_time_s", 5e-324), ("delta_a", -1e308), ("delta_c", -1e50)],
)
def test_the_field_test_reproductions_are_422(client: TestClient, field: str, value: float) -> None:
    _problem(client.post(SIMULATE, json={field: value}), field)


def test_a_burn_that_adds_more_than_the_inertia_is_refused_before_it_runs(
    client: TestClient,
) -> None:
    # kept a worker at 100% for minutes: C₁ grew from 0.9 to 10⁶ kg·m² over the burn
    problem = _problem(client.post(SIMULATE, json={"delta_c": -1e6, "n_samples": 201}), "delta_c")
    assert "C₁ = 0.9 kg·m²" in problem["detail"]


#: (field, a value just outside its range, the default's scale for inside values)
_RANGES = {
    "a1": (1e-6, 1e9), "a2": (1e-6, 1e9), "c1": (1e-6, 1e9), "c2": (1e-6, 1e9),
    "burn_time_s": (1e-3, 1e5), "sigma0_rad_s": (-1e4, 1e4), "r0_rad_s": (-1e4, 1e4),
    "psi0_rad": (-6.2832, 6.2832), "s0_rad": (-6.2832, 6.2832), "phi0_rad": (-6.2832, 6.2832),
    "delta0_rad": (-6.2832, 6.2832), "gamma0_rad": (-1.5, 1.5), "m_delta_n_m": (-1e6, 1e6),
    "transverse_rate_rad_s": (0.0, 1e4), "g0": (-10.0, 10.0),
}  # fmt: skip


@st.composite
def _out_of_range(draw: st.DrawFn) -> tuple[str, float]:
    field = draw(st.sampled_from(sorted(_RANGES)))
    lo, hi = _RANGES[field]
    above = draw(st.floats(min_value=abs(hi) * 1.001 + 1e-300, max_value=1e308))
    below = draw(st.floats(min_value=-1e308, max_value=lo - abs(lo) * 0.001 - 1e-300))
    if lo > 0:  # inertias and the burn: also the positive values below the range
        below = draw(st.floats(min_value=5e-324, max_value=lo * 0.999))
    return field, draw(st.sampled_from([above, below]))


@given(case=_out_of_range())
@hypothesis_settings(max_examples=40, suppress_health_check=[HealthCheck.function_scoped_fixture])
def test_every_coaxial_input_out_of_its_range_is_422_naming_it(
    client: TestClient, case: tuple[str, float]
) -> None:
    field, value = case
    _problem(client.post(SIMULATE, json={field: value}), field)


@given(
    field=st.sampled_from(["delta_a", "delta_c"]),
    factor=st.floats(min_value=1.0, max_value=1e8) | st.floats(min_value=-1e8, max_value=-1.0),
)
@hypothesis_settings(max_examples=20, suppress_health_check=[HealthCheck.function_scoped_fixture])
def test_a_change_of_inertia_at_least_the_inertia_itself_is_422(
    client: TestClient, field: str, factor: float
) -> None:
    # |Δ_A| < A₁ = 2.5 and |Δ_C| < C₁ = 0.9 in the preset
    initial = 2.5 if field == "delta_a" else 0.9
    _problem(client.post(SIMULATE, json={field: factor * initial}), field)


def test_design_map_ranges_and_candidates_stay_within_the_inertias(client: TestClient) -> None:
    body = {"n_a": 3, "n_c": 3, "delta_c_range": [-1.0, 0.3]}
    _problem(client.post("/api/v1/coaxial/design-map", json=body), "delta_c_range")
    body = {"n_a": 3, "n_c": 3,
            "candidates": [{"label": "X", "delta_a": -3.0, "delta_c": 0.1}]}  # fmt: skip
    _problem(client.post("/api/v1/coaxial/design-map", json=body), "candidates[0].delta_a")


def test_a_large_amplitude_counts_in_the_cost_estimate(client: TestClient) -> None:
    # |G| = 10 is in range, but γ then nears the singularity of (2.14) once a period and the
    # work grows as G²: a 200 s burn is refused before it starts instead of running for minutes.
    r = client.post(SIMULATE, json={"g0": 10.0, "burn_time_s": 200.0})
    problem = _problem(r, "burn_time_s")
    assert problem["limit"] == "max_sync_periods"


@pytest.mark.parametrize(
    ("path", "value", "field"),
    [
        ("damper.j_over_a", 1.0, "damper.j_over_a"),
        ("damper.kappa1_per_s", 1e300, "damper.kappa1_per_s"),
        ("damper.kappa2_per_s2", 1e300, "damper.kappa2_per_s2"),
        ("damper.axis", [0.0, 1.0, 1e300], "damper.axis[2]"),
        ("damper.axis", [0.0, 1.0], "damper.axis"),
        ("duration_days", 1e300, "duration_days"),
        ("gamma0_deg", 1e300, "gamma0_deg"),
        ("omega_initial_deg_s", 1e300, "omega_initial_deg_s"),
        ("omega0_deg_s", 5e-324, None),  # in range of the schema; the numerics refuse it
    ],
)
def test_orientation_inputs_out_of_range_are_422(
    client: TestClient, path: str, value: Any, field: str | None
) -> None:
    body = copy.deepcopy(RUN)
    node = body
    *parents, last = path.split(".")
    for key in parents:
        node = node[key]
    node[last] = value
    r = client.post(ORIENTATION, json=body)
    assert r.status_code == 422, r.text
    if field is not None:
        assert r.json()["field"] == field


def _numbers(schema: dict[str, Any], defs: dict[str, Any]) -> dict[str, dict[str, Any]]:
    out = {}
    for name, prop in schema["properties"].items():
        options = prop.get("anyOf", [prop])
        for option in options:
            if option.get("type") in ("number", "integer"):
                out[name] = option
    return out


@pytest.mark.parametrize(
    ("model", "exempt"),
    [
        (CoaxialInputs, {"transverse_rate_sign"}),
        (SimulationRequest, {"damper", "n_points", "rtol"}),
        (FlywheelDamperIn, {"type", "axis"}),
    ],
)
def test_every_physical_number_has_a_range_in_the_schema(
    model: type[Any], exempt: set[str]
) -> None:
    schema = model.model_json_schema(by_alias=True)
    numbers = _numbers(schema, schema.get("$defs", {}))
    for name, option in numbers.items():
        if name in exempt:
            continue
        assert {"minimum", "exclusiveMinimum"} & set(option), name
        assert {"maximum", "exclusiveMaximum"} & set(option), name
