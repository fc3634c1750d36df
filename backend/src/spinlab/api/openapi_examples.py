"""An example request and response for every operation of the OpenAPI document.

The examples are real exchanges: ``python -m spinlab.api.openapi_examples`` runs each request
below against a fresh server (in process, on an empty SQLite database) and writes what it
answered to ``openapi_examples.json`` beside this module, with long series cut to their first
values and HTML answers to their first bytes. :func:`install_examples` puts them into the
document; ``tests/backend/api/test_openapi_examples.py`` checks that every operation has one.
"""

from __future__ import annotations

import json
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from fastapi import FastAPI

EXAMPLES_FILE = Path(__file__).with_name("openapi_examples.json")
_METHODS = ("get", "put", "post", "delete", "patch")
#: Items a list of an example keeps; longer ones are cut (the answer says how long it was
#: in its own counts, e.g. n_points).
_KEEP = 4
_HTML_PREFIX = 300

_LOG = "date;omega1_deg_s\n1.10.1986;0,420\n2.10.1986;0,350\n4.10.1986;0,242\n5.10.1986;0,226\n"
_STATELESS = {
    "name": "interval 6",
    "intervals": [
        {"label": "6", "t0": "1986-11-11", "t_days": [0, 6, 8],
         "omega1_deg_s": [0.438, 0.212, 0.160]}
    ],
}  # fmt: skip
_SATELLITE = {"lambda": 0.056, "omega0_deg_s": 0.067}
_FLYWHEEL = {"type": "flywheel", "j_over_a": 0.043, "kappa1_per_s": 0.02,
             "kappa2_per_s2": 0.0, "axis": [0.0, 1.0, 0.0]}  # fmt: skip
_SIMULATION = _SATELLITE | {"omega_initial_deg_s": 0.45, "duration_days": 1.0, "n_points": 201,
                            "damper": _FLYWHEEL}  # fmt: skip
_DECAY_LAW = _SATELLITE | {"omega_initial_deg_s": 0.45, "duration_days": 10.0, "n_points": 11,
                           "damper": {"type": "fluid", "r22_plus_r33_over_a": 1.7}}  # fmt: skip
_MAP = {"n_a": 4, "n_c": 3}
_PLAN = {"tau_mean_days": 8.5, "tau_std_days": 1.46, "omega_now_deg_s": 0.44,
         "now": "1986-11-19T00:00:00Z", "horizon_days": 30, "n_samples": 2000}  # fmt: skip
_IDENTIFY = _SATELLITE | {"damper": {"type": "fluid"}, "free_parameter": "r22_plus_r33_over_a",
                          "tau_days": 8.5, "tau_ci95_days": [7.7, 10.9],
                          "omega_range_deg_s": [0.15, 0.42]}  # fmt: skip
_CURVES = {"candidates": [{"label": "A", "delta_a": 0.0, "delta_c": 0.0}], "n_samples": 51}
_TOKEN = {"name": "pipeline", "role": "analyst"}
_MOMENTS = {"tau_days": 8.5, "omega_initial_deg_s": 0.45, "interval_days": 10.0}
_ERRORS = {"parameter": "g", "values": [0.02, 0.04, 0.08], "n_samples": 201}
#: Two more days of the log above, as a ground station appends them.
_APPEND = "date;omega1_deg_s\n6.10.1986;0,212\n7.10.1986;0,198\n"
_WATCH = {"confidence": 0.9, "horizon_days": 30.0}


def _cut(value: Any) -> Any:
    if isinstance(value, list):
        return [_cut(v) for v in value[:_KEEP]]
    if isinstance(value, dict):
        return {k: _cut(v) for k, v in value.items() if k != "figures"}
    return value


def _requests(ids: dict[str, str]) -> list[tuple[str, str, str, dict[str, Any]]]:
    """(operationId, method, URL, httpx keyword arguments) in the order they can run."""
    d, f, j = ids["dataset"], ids["fit"], ids["job"]
    return [
        ("healthz", "GET", "/healthz", {}),
        ("readyz", "GET", "/readyz", {}),
        ("whoami", "GET", "/api/v1/whoami", {}),
        ("list_datasets", "GET", "/api/v1/datasets", {}),
        ("get_dataset", "GET", f"/api/v1/datasets/{d}", {}),
        ("get_dataset_original", "GET", f"/api/v1/datasets/{d}/original", {}),
        ("list_fits", "GET", f"/api/v1/datasets/{d}/fits", {}),
        ("get_fit", "GET", f"/api/v1/datasets/{d}/fits/{f}", {}),
        ("get_fit_figures", "GET", f"/api/v1/datasets/{d}/fits/{f}/figures", {}),
        ("get_fit_report", "GET", f"/api/v1/datasets/{d}/fits/{f}/report.html", {}),
        ("fit_spin_decay", "POST", "/api/v1/fits/spin-decay", {"json": _STATELESS}),
        (
            "compare_fits",
            "POST",
            "/api/v1/fits/compare",
            {"json": {"fit_ids": [f, ids["unweighted_fit"]]}},
        ),
        (
            "plan_respin",
            "POST",
            "/api/v1/planning/respin",
            {"json": _PLAN},
        ),
        (
            "identify_damper",
            "POST",
            "/api/v1/orientation/identify",
            {"json": _IDENTIFY},
        ),
        ("list_jobs", "GET", "/api/v1/jobs", {}),
        ("list_job_kinds", "GET", "/api/v1/jobs/kinds", {}),
        ("get_job", "GET", f"/api/v1/jobs/{j}", {}),
        ("get_job_figures", "GET", f"/api/v1/jobs/{j}/figures", {}),
        ("get_job_report", "GET", f"/api/v1/jobs/{j}/report.html", {}),
        ("resubmit_job", "POST", f"/api/v1/jobs/{j}/resubmit", {}),
        ("cancel_job", "DELETE", f"/api/v1/jobs/{ids['running']}", {}),
        ("get_coaxial_preset", "GET", "/api/v1/coaxial/preset", {}),
        ("simulate_coaxial", "POST", "/api/v1/coaxial/simulate", {"json": {"n_samples": 51}}),
        (
            "coaxial_simulation_report",
            "POST",
            "/api/v1/coaxial/simulate/report.html",
            {"json": {"n_samples": 51}},
        ),
        ("compute_design_map", "POST", "/api/v1/coaxial/design-map", {"json": _MAP}),
        ("design_map_report", "POST", "/api/v1/coaxial/design-map/report.html", {"json": _MAP}),
        (
            "coaxial_curves",
            "POST",
            "/api/v1/coaxial/curves",
            {"json": _CURVES},
        ),
        ("approximation_errors", "POST", "/api/v1/coaxial/approximation-errors", {"json": _ERRORS}),
        (
            "approximation_errors_report",
            "POST",
            "/api/v1/coaxial/approximation-errors/report.html",
            {"json": _ERRORS},
        ),
        ("get_orientation_preset", "GET", "/api/v1/orientation/preset", {}),
        ("required_moments", "POST", "/api/v1/orientation/required-moments", {"json": _MOMENTS}),
        (
            "required_moments_report",
            "POST",
            "/api/v1/orientation/required-moments/report.html",
            {"json": _MOMENTS},
        ),
        (
            "precession",
            "POST",
            "/api/v1/orientation/precession",
            {"json": _SATELLITE | {"omega_deg_s": 0.3}},
        ),
        ("resonances", "POST", "/api/v1/orientation/resonances", {"json": _SATELLITE}),
        ("applicability", "POST", "/api/v1/orientation/applicability", {"json": _SATELLITE}),
        ("decay_law", "POST", "/api/v1/orientation/decay-law", {"json": _DECAY_LAW}),
        (
            "decay_law_report",
            "POST",
            "/api/v1/orientation/decay-law/report.html",
            {"json": _DECAY_LAW},
        ),
        ("simulate_orientation", "POST", "/api/v1/orientation/simulate", {"json": _SIMULATION}),
        (
            "orientation_simulation_report",
            "POST",
            "/api/v1/orientation/simulate/report.html",
            {"json": _SIMULATION},
        ),
        ("list_revisions", "GET", f"/api/v1/datasets/{d}/revisions", {}),
        ("get_revision_original", "GET", f"/api/v1/datasets/{d}/revisions/2/original", {}),
        ("get_watch", "GET", f"/api/v1/datasets/{d}/watch", {}),
        ("list_watches", "GET", "/api/v1/watches", {}),
        ("delete_watch", "DELETE", f"/api/v1/datasets/{d}/watch", {}),
        ("list_analyses", "GET", "/api/v1/analyses", {}),
        ("get_analysis", "GET", f"/api/v1/analyses/{ids['analysis']}", {}),
        ("get_analysis_report", "GET", f"/api/v1/analyses/{ids['analysis']}/report.html", {}),
        ("delete_analysis", "DELETE", f"/api/v1/analyses/{ids['analysis']}", {}),
        ("list_tokens", "GET", "/api/v1/tokens", {}),
        ("create_token", "POST", "/api/v1/tokens", {"json": _TOKEN}),
        ("revoke_token", "DELETE", f"/api/v1/tokens/{ids['token']}", {}),
        ("delete_dataset", "DELETE", f"/api/v1/datasets/{ids['spare']}", {}),
    ]


def _body_example(kwargs: dict[str, Any]) -> Any:
    if "json" in kwargs:
        return kwargs["json"]
    if "content" in kwargs:
        return kwargs["content"]
    return None


def _event_frames(app: Any) -> str:
    """The first stored events as ``GET /api/v1/events`` frames them."""
    from spinlab.storage.database import transaction
    from spinlab.storage.events import events_after, publish_committed

    publish_committed(app.state.session_factory)
    with transaction(app.state.session_factory) as session:
        stored = [(e.seq, e.kind, dict(e.data)) for e in events_after(session, 0)][:2]
    return "".join(
        f"id: {i}\nevent: {kind}\ndata: {json.dumps(_cut(data), separators=(',', ':'))}\n\n"
        for i, kind, data in stored
    )


def generate() -> dict[str, dict[str, Any]]:
    """Run every example request against a fresh in-process server; the examples by id."""
    from fastapi.testclient import TestClient
    from pydantic import SecretStr

    from spinlab.api.app import create_app
    from spinlab.settings import Settings

    token = "example-admin-token-0123456789abcdefghijklmn"
    examples: dict[str, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        settings = Settings(
            database_url=f"sqlite:///{Path(tmp) / 'examples.sqlite3'}",
            frontend_dist=Path(tmp) / "none",
            admin_token=SecretStr(token),
            job_local_workers=1,
        )
        headers = {"Authorization": f"Bearer {token}"}
        with TestClient(create_app(settings), headers=headers) as client:

            def record(operation: str, method: str, url: str, **kwargs: Any) -> Any:
                r = client.request(method, url, **kwargs)
                if r.status_code >= 300:
                    raise RuntimeError(f"{operation}: {r.status_code} {r.text[:500]}")
                content = r.headers.get("content-type", "")
                answer: Any
                if "json" in content:
                    answer = _cut(r.json())
                elif r.content:
                    answer = r.text[:_HTML_PREFIX]
                else:
                    answer = None
                request = _body_example(kwargs)
                if operation == "upload_dataset":
                    request = {"file": _LOG, "name": "first interval"}
                examples[operation] = {
                    "status": str(r.status_code),
                    "media_type": content.split(";")[0] or None,
                    "request": request,
                    "response": answer,
                }
                return r

            files = {"file": ("log.csv", _LOG, "text/csv")}
            up = record("upload_dataset", "POST", "/api/v1/datasets", files=files,
                        data={"name": "first interval"})  # fmt: skip
            spare = client.post("/api/v1/datasets", files=files).json()["id"]
            example = record("create_salyut7_example", "POST", "/api/v1/datasets/examples/salyut7")
            del example
            dataset = up.json()["id"]
            fit = record("create_fit", "POST", f"/api/v1/datasets/{dataset}/fits",
                         json={"sigma_deg_s": 0.005})  # fmt: skip
            # the same log fitted unweighted, to compare with the weighted fit
            unweighted = client.post(f"/api/v1/datasets/{dataset}/fits", json={}).json()["id"]
            job = record("submit_job", "POST", "/api/v1/jobs",
                         json={"kind": "design-map", "params": _MAP})  # fmt: skip
            job_id = job.json()["id"]
            for _ in range(600):
                if client.get(f"/api/v1/jobs/{job_id}").json()["status"] == "succeeded":
                    break
                time.sleep(0.1)
            report = client.get(f"/api/v1/datasets/{dataset}/fits/{fit.json()['id']}/report.html")
            replay_json = report.text.split('id="spinlab-replay">', 1)[1].split("</script>", 1)[0]
            record("replay", "POST", "/api/v1/replay", json=json.loads(replay_json))
            record("put_watch", "PUT", f"/api/v1/datasets/{dataset}/watch", json=_WATCH)
            record("append_measurements", "POST", f"/api/v1/datasets/{dataset}/measurements",
                   content=_APPEND, headers={"content-type": "text/csv",
                                             "Idempotency-Key": "station-1986-10-07"})  # fmt: skip
            created = client.post("/api/v1/tokens", json={"name": "spare", "role": "viewer"})
            analysis = record("create_analysis", "POST", "/api/v1/analyses",
                              json={"kind": "decay-law", "name": "fluid damper, 10 days",
                                    "inputs": _DECAY_LAW})  # fmt: skip
            # a job that is still running when it is cancelled
            running = client.post("/api/v1/jobs", json={"kind": "design-map",
                                  "params": {"n_a": 256, "n_c": 256}}).json()["id"]  # fmt: skip
            ids = {"dataset": dataset, "fit": fit.json()["id"], "job": job_id,
                   "unweighted_fit": unweighted,
                   "token": created.json()["id"], "spare": spare, "running": running,
                   "analysis": analysis.json()["id"]}  # fmt: skip
            for operation, method, url, kwargs in _requests(ids):
                record(operation, method, url, **kwargs)
            stored_events = _event_frames(client.app)
    # The kinds' JSON Schemas are documented by the route itself; nested in an example their
    # references would point nowhere.
    for item in examples["list_job_kinds"]["response"]["items"]:
        item["params_schema"] = {"type": "object", "description": "JSON Schema of the params"}
    # The event stream never ends, so it is not requested here: its example is the frames the
    # recorded exchanges above stored, as the stream sends them.
    examples["events"] = {
        "status": "200",
        "media_type": "text/event-stream",
        "request": None,
        "response": stored_events,
    }
    # A token is shown once; its example shows its shape, not one that ever worked.
    examples["create_token"]["response"]["token"] = "…the bearer token, shown only here…"
    return examples


def install_examples(schema: dict[str, Any]) -> dict[str, Any]:
    """Put the stored examples into ``schema`` (in place; idempotent) and return it."""
    if not EXAMPLES_FILE.is_file():
        return schema
    examples: dict[str, dict[str, Any]] = json.loads(EXAMPLES_FILE.read_text(encoding="utf-8"))
    for item in schema.get("paths", {}).values():
        for method in _METHODS:
            operation = item.get(method)
            if operation is None or operation.get("operationId") not in examples:
                continue
            example = examples[operation["operationId"]]
            body = operation.get("requestBody", {}).get("content", {})
            for media in body.values():
                if example["request"] is not None:
                    media["example"] = example["request"]
            response = operation.get("responses", {}).get(example["status"])
            if response is None or example["response"] is None:
                continue
            content = response.setdefault("content", {})
            media_type = example["media_type"] or "application/octet-stream"
            if not content:
                content[media_type] = {"schema": {"type": "string"}}
            for media in content.values():
                media["example"] = example["response"]
    return schema


def main() -> int:
    examples = generate()
    EXAMPLES_FILE.write_text(
        json.dumps(examples, indent=1, sort_keys=True, ensure_ascii=False) + "\n", encoding="utf-8"
    )
    print(f"wrote {len(examples)} examples to {EXAMPLES_FILE.name}", file=sys.stderr)
    return 0


def install_openapi_examples(app: FastAPI) -> None:
    """Add the stored examples to the app's OpenAPI document once, when it is first built."""
    generate: Callable[[], dict[str, Any]] = app.openapi
    installed: list[bool] = []

    def openapi() -> dict[str, Any]:
        schema = generate()
        if not installed:
            install_examples(schema)
            installed.append(True)
        return schema

    app.openapi = openapi  # type: ignore[method-assign]


if __name__ == "__main__":
    sys.exit(main())
