"""The typed client and ``spinlab fit`` against a real server process.

The server is started as ``make run`` would start it (uvicorn, its own worker pool and job
runner, a SQLite file); the client's operations are checked against the OpenAPI document that
server publishes.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from conftest import wait_healthy
from live_servers import ADMIN_TOKEN, free_port
from spinlab.cli import main
from spinlab.client import OPERATIONS, ApiError, Client
from spinlab.schemas.jobs import JobOut

#: The paper's first two intervals, split at the spin-up on 7.10.1986 (README).
LOG = (
    "date;omega1_deg_s\n1.10.1986;0,420\n2.10.1986;0,350\n4.10.1986;0,242\n5.10.1986;0,226\n"
    "7.10.1986;0,148\n7.10.1986;0,440\n9.10.1986;0,340\n11.10.1986;0,290\n"
)
BAD_LOG = "t_days,omega1_deg_s\n0,0.42\n1,abc\n"


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """A Spinlab server process with its job runner and one worker process."""
    workdir = tmp_path_factory.mktemp("client-server")
    port = free_port()
    base_url = f"http://127.0.0.1:{port}"
    env = {
        **os.environ,
        "SPINLAB_DATABASE_URL": f"sqlite:///{workdir / 'client.sqlite3'}",
        "SPINLAB_ADMIN_TOKEN": ADMIN_TOKEN,
        "SPINLAB_FRONTEND_DIST": str(workdir / "no-dist"),
        "SPINLAB_JOB_LOCAL_WORKERS": "1",
    }
    command = [sys.executable, "-m", "uvicorn", "spinlab.api.app:create_app", "--factory"]
    command += ["--host", "127.0.0.1", "--port", str(port), "--log-level", "warning"]
    with (workdir / "server.log").open("wb") as log:
        process = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        try:
            wait_healthy(base_url, process)
        except RuntimeError as exc:
            pytest.fail(f"{exc}:\n{(workdir / 'server.log').read_text(errors='replace')[-3000:]}")
        yield base_url
    finally:
        process.terminate()
        try:
            process.wait(timeout=15)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


@pytest.fixture
def client(server: str) -> Iterator[Client]:
    with Client(server, ADMIN_TOKEN) as c:
        yield c


def test_every_client_operation_is_in_the_servers_openapi_document(
    client: Client, server: str
) -> None:
    """Each method calls the operation of its name, with the path and method the document
    gives, and parses the model that the document's success answer refers to."""
    import httpx

    # The first request builds the document (0.7 s idle here): httpx's 5 s default timed out
    # once on a loaded machine.
    document = httpx.get(f"{server}/api/v1/openapi.json", timeout=60).json()
    by_id = {
        op["operationId"]: (method.upper(), path, op)
        for path, item in document["paths"].items()
        for method, op in item.items()
    }
    for name, (method, path, operation_id, model) in OPERATIONS.items():
        assert name == operation_id
        assert by_id[operation_id][:2] == (method, path), name
        answers = by_id[operation_id][2]["responses"]
        success = next(v for k, v in answers.items() if k.startswith("2"))
        if model is None:
            continue
        ref = success["content"]["application/json"]["schema"]["$ref"]
        assert ref == f"#/components/schemas/{model.__name__}", name


def test_datasets_fits_reports_planning_and_identification(client: Client, tmp_path: Path) -> None:
    path = tmp_path / "log.csv"
    path.write_text(LOG, encoding="utf-8")
    dataset = client.upload_dataset(path, name="two intervals")
    assert [iv.n_points for iv in dataset.intervals] == [5, 3]
    fit = client.create_fit(dataset.id, {"excluded_points": [{"interval": "1", "index": 4}]})
    first = fit.intervals[0]
    assert first.n_fitted == 4 and first.excluded == [False] * 4 + [True]
    assert first.leverage is not None and first.aic is not None
    assert client.get_fit(dataset.id, fit.id) == fit
    assert [f.id for f in client.list_fits(dataset.id).items] == [fit.id]
    assert "Fit statistics per interval" in client.get_fit_report(dataset.id, fit.id)

    plan = client.plan_respin(
        {"dataset_id": dataset.id, "fit_id": fit.id, "tau_from": "interval", "interval": "1",
         "n_samples": 2000, "horizon_days": 20}
    )  # fmt: skip
    assert plan.n_spinups == len(plan.schedule) >= 1
    identified = client.identify_damper(
        {"damper": {"type": "fluid"}, "free_parameter": "r22_plus_r33_over_a",
         "dataset_id": dataset.id, "fit_id": fit.id, "interval": "1"}
    )  # fmt: skip
    assert identified.success and identified.refined

    with pytest.raises(ApiError) as caught:
        client.upload_dataset(BAD_LOG.encode(), filename="bad.csv")
    assert caught.value.status == 422
    assert (caught.value.line, caught.value.column) == (3, "omega1_deg_s")
    with pytest.raises(ApiError) as missing:
        client.get_dataset("no-such-dataset")
    assert missing.value.status == 404
    client.delete_dataset(dataset.id)
    assert dataset.id not in [d.id for d in client.list_datasets().items]


def test_stored_analyses(client: Client) -> None:
    analysis = client.create_analysis("coaxial-simulation", "a braking stage", {"n_samples": 21})
    assert client.get_analysis(analysis.id) == analysis
    assert client.get_analysis(analysis.id, figures=True).figures
    assert analysis.id in [a.id for a in client.list_analyses(kind="coaxial-simulation").items]
    assert "<html" in client.get_analysis_report(analysis.id).lower()
    client.delete_analysis(analysis.id)
    with pytest.raises(ApiError):
        client.get_analysis(analysis.id)


def test_wait_follows_a_job_to_its_result(client: Client) -> None:
    dataset = client.create_salyut7_example()
    job = client.submit_job("refit", {"dataset_ids": [dataset.id], "options": {}})
    seen: list[JobOut] = []
    done = client.wait(job.id, timeout_s=120, poll_s=0.2, on_progress=seen.append)
    assert done.status == "succeeded" and done.result is not None
    assert seen[-1].status == "succeeded"
    assert seen[-1].progress.done == seen[-1].progress.total == 1
    assert [j.progress.done for j in seen] == sorted(j.progress.done for j in seen)
    assert "<html" in client.get_job_report(job.id).lower()
    assert client.whoami().role == "admin"


def _spinlab_fit(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(["fit", *args])
    out, err = capsys.readouterr()
    return code, out, err


def test_spinlab_fit_prints_the_table_locally_and_on_a_server(
    server: str, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    log = tmp_path / "log.csv"
    log.write_text(LOG, encoding="utf-8")
    report = tmp_path / "fit.html"
    code, out, _ = _spinlab_fit([str(log), "--json", str(tmp_path / "fit.json"),
                                 "--report", str(report)], capsys)  # fmt: skip
    assert code == 0
    lines = out.splitlines()
    assert lines[0].split() == ["interval", "t0", "N", "tau_days", "ci95_days", "omega0_deg_s",
                                "sigma_deg_s", "respin"]  # fmt: skip
    assert lines[1].split()[:4] == ["1", "1986-10-01", "5", "5.923"]
    assert "2 interval(s): mean tau" in out
    local: dict[str, Any] = json.loads((tmp_path / "fit.json").read_text(encoding="utf-8"))
    assert local["intervals"][0]["tau_days"] == pytest.approx(5.923, abs=5e-4)
    assert "Fit statistics per interval" in report.read_text(encoding="utf-8")

    monkeypatch.setenv("SPINLAB_TOKEN", ADMIN_TOKEN)
    code, out, _ = _spinlab_fit([str(log), "--server", server, "--json"], capsys)
    assert code == 0
    remote = json.loads(out)
    assert "id" in remote and "dataset_id" in remote  # stored on the server
    for got, want in zip(remote["intervals"], local["intervals"], strict=True):
        assert got["tau_days"] == pytest.approx(want["tau_days"], rel=1e-12)
        for end, expected in zip(got["tau_ci95_days"], want["tau_ci95_days"], strict=True):
            assert end == (None if expected is None else pytest.approx(expected, rel=1e-12))


@pytest.mark.parametrize("where", ["local", "server"])
def test_spinlab_fit_reports_log_errors_with_line_and_column(
    server: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    where: str,
) -> None:
    bad = tmp_path / "bad.csv"
    bad.write_text(BAD_LOG, encoding="utf-8")
    monkeypatch.setenv("SPINLAB_TOKEN", ADMIN_TOKEN)
    extra = ["--server", server] if where == "server" else []
    code, out, err = _spinlab_fit([str(bad), *extra], capsys)
    assert code == 1 and out == ""
    assert "line 3" in err and "omega1_deg_s" in err and "'abc' is not a number" in err


def test_spinlab_fit_without_a_token_on_a_server_says_so(
    server: str, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    log = tmp_path / "log.csv"
    log.write_text(LOG, encoding="utf-8")
    monkeypatch.delenv("SPINLAB_TOKEN", raising=False)
    code, _, err = _spinlab_fit([str(log), "--server", server], capsys)
    assert code == 1 and "401" not in err and "token" in err.lower()
