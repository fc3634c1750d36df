"""The problem messages of the common 422s speak the analyst's language.

A problem's ``detail`` may begin with the field it is about (``duration_days: …``): the dashboard
puts the field's label there. The rest of the message names quantities by their symbols or in
words, never by API field names (``n_a·n_c``, ``tau_mean_days``), and gives durations in days,
not seconds ("after 890739 s (10.31 days)" was the message this test began with). Only the
name of the setting a limit is (the problem's ``limit``), a user's own text in quotes and the
route to submit a job remain as they are.
"""

from __future__ import annotations

import copy
import re
from typing import Any

import pytest
from fastapi.testclient import TestClient

SNAKE_CASE = re.compile(r"\b[a-z][a-z0-9]*_[a-z0-9_]*[a-z0-9]\b")
SECONDS = re.compile(r"\d(?:\.\d+)?(?:e[+-]?\d+)?\s*s\b|\(s\)")
QUOTED = re.compile(r"'[^']*'|\"[^\"]*\"|\{[^}]*\}|/api/v1/\S+")
#: Limits on the server's wall-clock time, which is the analyst's time in seconds too.
WALL_CLOCK_LIMITS = {"sync_time_budget_s"}

ORIENTATION = {
    "lambda": 0.056,
    "omega0_deg_s": 0.067,
    "omega_initial_deg_s": 0.45,
    "duration_days": 10.0,
    "damper": {
        "type": "flywheel",
        "j_over_a": 0.043,
        "kappa1_per_s": 0.02,
        "kappa2_per_s2": 0.0,
        "axis": [0.0, 1.0, 0.0],
    },
    "rtol": 1e-10,
    "n_points": 201,
}
COAXIAL = {"a1": 2.5, "a2": 2.5, "c1": 0.9, "c2": 0.3, "delta_a": 0.0, "delta_c": 0.0,
           "burn_time_s": 25.0, "sigma0_rad_s": 20.0, "r0_rad_s": 0.0, "gamma0_rad": 0.1,
           "psi0_rad": 0.1, "transverse_rate_rad_s": 1.1}  # fmt: skip
INTERVAL = {"label": "1", "t_days": [0, 1, 2, 3], "omega1_deg_s": [0.4, 0.3, 0.2]}


def _orientation(**changes: Any) -> dict[str, Any]:
    body = copy.deepcopy(ORIENTATION)
    for key, value in changes.items():
        if key.startswith("damper."):
            body["damper"][key.removeprefix("damper.")] = value
        else:
            body[key] = value
    return body


def _map(**changes: Any) -> dict[str, Any]:
    return {"base": COAXIAL, "delta_a_range": [0, 1], "delta_c_range": [0, 0.3], "n_a": 8,
            "n_c": 8, **changes}  # fmt: skip


CASES: dict[str, tuple[str, dict[str, Any]]] = {
    "beyond the synchronous limit": (
        "/api/v1/orientation/simulate",
        _orientation(duration_days=200),
    ),
    # The full equations and the exact average run through the resonances; the closed form
    # of the decay law ends at the largest one.
    "closed form below the largest resonance": (
        "/api/v1/orientation/decay-law",
        {
            **{k: v for k, v in _orientation(omega_initial_deg_s=0.01).items() if k != "rtol"},
            "law": "closed-form",
        },
    ),
    "closed form past the synchronous limit": (
        "/api/v1/orientation/decay-law",
        {
            **{k: v for k, v in _orientation(duration_days=11.0).items() if k != "rtol"},
            "law": "closed-form",
        },
    ),
    "too many output points": ("/api/v1/orientation/simulate", _orientation(n_points=10**7)),
    "too fine a tolerance": ("/api/v1/orientation/simulate", _orientation(rtol=1e-20)),
    "zero flywheel axis": (
        "/api/v1/orientation/simulate",
        _orientation(**{"damper.axis": [0, 0, 0]}),
    ),
    "λ out of range": ("/api/v1/orientation/simulate", _orientation(**{"lambda": 1.5})),
    "decay law of too many points": (
        "/api/v1/orientation/decay-law",
        {k: v for k, v in _orientation(n_points=10**7).items() if k != "rtol"},
    ),
    "Δ_C beyond C₁": ("/api/v1/coaxial/simulate", {**COAXIAL, "delta_c": -1e6}),
    "final C₁ not positive": ("/api/v1/coaxial/simulate", {**COAXIAL, "delta_c": 0.9}),
    "too many coaxial samples": ("/api/v1/coaxial/simulate", {**COAXIAL, "n_samples": 10**8}),
    "negative inertia": ("/api/v1/coaxial/simulate", {**COAXIAL, "a1": -1}),
    "γ(0) at the singularity": ("/api/v1/coaxial/simulate", {**COAXIAL, "gamma0_rad": 1.6}),
    "too many map cells": ("/api/v1/coaxial/design-map", _map(n_a=200, n_c=200)),
    "candidate past C₁": (
        "/api/v1/coaxial/design-map",
        _map(candidates=[{"label": "X", "delta_a": 0.2, "delta_c": 0.95}]),
    ),
    "ω₁ and t of different lengths": ("/api/v1/fits/spin-decay", {"intervals": [INTERVAL]}),
    "re-spin plan without τ": ("/api/v1/planning/respin", {"omega_now_deg_s": 0.4}),
    "identification without a fit": (
        "/api/v1/orientation/identify",
        {
            "damper": {
                "type": "flywheel",
                "axis": [0, 1, 0],
                "kappa1_per_s": 0.02,
                "kappa2_per_s2": 0.0,
            },
            "free_parameter": "j_over_a",
        },
    ),
    "fluid damper with a flywheel's free parameter": (
        "/api/v1/orientation/identify",
        {"damper": {"type": "fluid"}, "free_parameter": "kappa1_per_s", "tau_days": 7.0},
    ),
    "design-map job above its cells": (
        "/api/v1/jobs",
        {"kind": "design-map", "params": {"n_a": 1024, "n_c": 1024}},
    ),
    "simulation job of a zero flywheel axis": (
        "/api/v1/jobs",
        {"kind": "satellite-simulation", "params": _orientation(**{"damper.axis": [0, 0, 0]})},
    ),
    "replay of a long simulation job": (
        "/api/v1/replay",
        {
            "kind": "job",
            "inputs": {
                "kind": "satellite-simulation",
                "params": _orientation(duration_days=60, n_points=201),
            },
        },
    ),
}


def _spoken(problem: dict[str, Any]) -> str:
    """The part of ``detail`` an analyst reads as prose: without its field prefix and quotes."""
    detail = str(problem["detail"])
    field = str(problem.get("field") or "")
    head, sep, rest = detail.partition(": ")
    if sep and field and (head == field or field.endswith(f".{head}") or head.endswith(field)):
        detail = rest
    limit = problem.get("limit")
    if isinstance(limit, str):
        detail = detail.replace(limit, "")
    return QUOTED.sub("", detail)


@pytest.mark.parametrize("case", list(CASES))
def test_problem_messages_use_labels_and_days(client: TestClient, case: str) -> None:
    path, body = CASES[case]
    r = client.post(path, json=body)
    assert r.status_code == 422, r.text[:500]
    problem = r.json()
    spoken = _spoken(problem)
    assert not SNAKE_CASE.findall(spoken), problem["detail"]
    field = str(problem.get("field") or "")
    if not field.endswith("_s") and problem.get("limit") not in WALL_CLOCK_LIMITS:
        assert not SECONDS.findall(spoken), problem["detail"]


def test_counts_in_limits_are_written_out(client: TestClient) -> None:
    r = client.post("/api/v1/orientation/simulate", json=_orientation(n_points=10**7))
    assert "10,000,000" in r.json()["detail"] and "1e+07" not in r.json()["detail"]


def test_a_replayed_duration_is_given_in_days(client: TestClient) -> None:
    path, body = CASES["replay of a long simulation job"]
    problem = client.post(path, json=body).json()
    assert problem["limit"] == "max_sync_duration_s"
    assert "60 days" in problem["detail"] and "30 days" in problem["detail"]


@pytest.mark.parametrize(
    ("content", "form"),
    [
        (b"t_days,omega1_deg_s\n0,0.4\n1,abc\n", {}),
        (b"time,omega\n0,0.4\n1,0.3\n", {}),
        (b"t_days,omega1_deg_s\n0,0.4\n1,0.3\n", {"spinup_threshold_deg_s": "-1"}),
    ],
    ids=["not a number", "unknown columns", "negative threshold"],
)
def test_upload_problems_use_labels(
    client: TestClient, content: bytes, form: dict[str, str]
) -> None:
    r = client.post("/api/v1/datasets", files={"file": ("log.csv", content, "text/csv")}, data=form)
    assert r.status_code == 422, r.text
    assert not SNAKE_CASE.findall(_spoken(r.json())), r.json()["detail"]
