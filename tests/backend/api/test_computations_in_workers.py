"""Every computing route runs its numerics, fits, figures and reports in a worker process.

The numerics, the fitter, the figure builders, the report renderer and the log parser are
replaced in this (the API's) process by functions that fail; the app's computations run in the
shared pool of worker processes, which imported the real ones. Every route still answers: none
of them computed in the API process. The same routes on an app that computes in its own
threads fail, which shows the replacements bite.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest
from fastapi.testclient import TestClient

from inline_engine import InlineEngine
from spinlab.api.app import create_app
from spinlab.settings import Settings

SALYUT_LOG = "date;omega1_deg_s\n1.10.1986;0,420\n2.10.1986;0,350\n4.10.1986;0,242\n"


def _ran_in_the_api_process(*_args: Any, **_kwargs: Any) -> Any:
    raise AssertionError("a computation ran in the API process")


@pytest.fixture
def numerics_removed(monkeypatch: pytest.MonkeyPatch) -> None:
    from spinlab.figures import coaxial, orientation, spin_decay
    from spinlab.ingest import log_reader
    from spinlab.physics import coaxial_ensemble, satellite_motion
    from spinlab.reports import html_report
    from spinlab.services.orientation import damper_identification
    from spinlab.services.spin_decay import datasets, fits, respin_planning

    for module, name in [
        (coaxial_ensemble, "_integrate_cells"),
        (satellite_motion, "_drive"),
        (fits, "fit_interval"),
        (spin_decay, "fit_figures"),
        (coaxial, "design_map_figures"),
        (coaxial, "simulation_figures"),
        (orientation, "simulation_figures"),
        (html_report, "render"),
        (datasets, "parse_log"),
        (log_reader, "parse_log"),
        (respin_planning, "plan_respins"),
        (damper_identification, "identify_damper"),
    ]:
        monkeypatch.setattr(module, name, _ran_in_the_api_process)


def _exercise(client: TestClient) -> list[tuple[str, int]]:
    """Call every kind of computing route; their statuses, by route."""
    statuses = []

    def record(label: str, r: Any) -> Any:
        statuses.append((label, r.status_code))
        return r

    up = record(
        "upload",
        client.post("/api/v1/datasets", files={"file": ("s.csv", SALYUT_LOG, "text/csv")}),
    )
    dataset_id = up.json().get("id", "none")
    fit = record("fit", client.post(f"/api/v1/datasets/{dataset_id}/fits?figures=true", json={}))
    fit_id = fit.json().get("id", "none")
    base = f"/api/v1/datasets/{dataset_id}/fits/{fit_id}"
    record("fit figures", client.get(f"{base}/figures"))
    record("fit with figures", client.get(f"{base}?figures=true"))
    record("fit report", client.get(f"{base}/report.html"))
    coaxial_map = {"n_a": 4, "n_c": 3}
    record("design map", client.post("/api/v1/coaxial/design-map?figures=true", json=coaxial_map))
    record(
        "design map report", client.post("/api/v1/coaxial/design-map/report.html", json=coaxial_map)
    )
    record("coaxial", client.post("/api/v1/coaxial/simulate?figures=true", json={"n_samples": 51}))
    preset = client.get("/api/v1/orientation/preset").json()
    keys = ("lambda", "omega0_deg_s", "omega_initial_deg_s", "damper", "rtol")
    satellite = {k: preset[k] for k in keys} | {"duration_days": 0.2, "n_points": 51}
    record("satellite", client.post("/api/v1/orientation/simulate?figures=true", json=satellite))
    stateless = {"name": "s", "intervals": [{"label": "1", "t0": None, "t_days": [0, 1, 2],
                                             "omega1_deg_s": [0.42, 0.37, 0.33]}]}  # fmt: skip
    record("stateless fit", client.post("/api/v1/fits/spin-decay", json=stateless))
    plan = {"tau_mean_days": 8.5, "tau_std_days": 1.46, "omega_now_deg_s": 0.44,
            "now": "1986-11-14", "n_samples": 1000}  # fmt: skip
    record("respin plan", client.post("/api/v1/planning/respin?figures=true", json=plan))
    identify = {"damper": {"type": "fluid"}, "free_parameter": "r22_plus_r33_over_a",
                "tau_days": 8.5, "tau_ci95_days": [7, 10], "omega_range_deg_s": [0.2, 0.4],
                "lambda": 0.056, "omega0_deg_s": 0.067}  # fmt: skip
    record("identify", client.post("/api/v1/orientation/identify", json=identify))
    return statuses


@pytest.fixture
def inline_client(settings: Settings, admin_headers: dict[str, str]) -> Iterator[TestClient]:
    app = create_app(settings, engine=InlineEngine())
    with TestClient(app, raise_server_exceptions=False, headers=admin_headers) as c:
        yield c


def test_every_computation_runs_in_a_worker_process(
    numerics_removed: None, client: TestClient
) -> None:
    statuses = _exercise(client)
    assert [label for label, status in statuses if status >= 300] == [], statuses


def test_the_replaced_numerics_fail_where_the_app_computes_in_its_own_process(
    numerics_removed: None, inline_client: TestClient
) -> None:
    statuses = dict(_exercise(inline_client))
    for label in (
        "upload", "design map", "design map report", "coaxial", "satellite", "respin plan",
        "identify",
    ):  # fmt: skip
        assert statuses[label] >= 500, statuses
