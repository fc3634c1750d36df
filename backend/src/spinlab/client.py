"""A typed Python client of the Spinlab API (httpx).

Every method is one operation of the OpenAPI document, named after its ``operationId``, and
answers the response model the server declares for it (the same pydantic classes the server
validates with; ``tests/backend/client/test_client.py`` checks both against
``/api/v1/openapi.json``). Errors are raised as :class:`ApiError` with the problem+json's
``field``, ``line``, ``column`` and ``limit``.

    from spinlab.client import Client

    with Client("http://127.0.0.1:8000") as spinlab:        # token from SPINLAB_TOKEN
        dataset = spinlab.upload_dataset("log.csv")
        fit = spinlab.create_fit(dataset.id, {"sigma_deg_s": 0.005})
        print([iv.tau_days for iv in fit.intervals])
        job = spinlab.submit_job("refit", {"dataset_ids": [dataset.id]})
        done = spinlab.wait(job.id, on_progress=lambda j: print(j.progress.done))
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from types import TracebackType
from typing import Any, TypeVar
from urllib.parse import quote

import httpx
from pydantic import BaseModel

from spinlab.schemas.analyses import AnalysisList, AnalysisOut
from spinlab.schemas.datasets import DatasetDetail, DatasetList, DatasetOut
from spinlab.schemas.fits import FitList, FitOptions, FitOut, FitResultOut, StatelessFitRequest
from spinlab.schemas.identification import IdentifyOut, IdentifyRequest
from spinlab.schemas.jobs import JobAccepted, JobList, JobOut
from spinlab.schemas.planning import RespinPlanOut, RespinPlanRequest
from spinlab.schemas.tokens import Identity

__all__ = ["OPERATIONS", "ApiError", "Client", "JobFailed"]

M = TypeVar("M", bound=BaseModel)
Body = BaseModel | Mapping[str, Any] | None

#: Client method → (HTTP method, path template, operationId, response model or None for
#: text/bytes/no content). The test of the client checks each against the OpenAPI document.
OPERATIONS: dict[str, tuple[str, str, str, type[BaseModel] | None]] = {
    "list_datasets": ("GET", "/api/v1/datasets", "list_datasets", DatasetList),
    "upload_dataset": ("POST", "/api/v1/datasets", "upload_dataset", DatasetOut),
    "create_salyut7_example": (
        "POST", "/api/v1/datasets/examples/salyut7", "create_salyut7_example", DatasetOut,
    ),
    "get_dataset": ("GET", "/api/v1/datasets/{dataset_id}", "get_dataset", DatasetDetail),
    "delete_dataset": ("DELETE", "/api/v1/datasets/{dataset_id}", "delete_dataset", None),
    "list_fits": ("GET", "/api/v1/datasets/{dataset_id}/fits", "list_fits", FitList),
    "create_fit": ("POST", "/api/v1/datasets/{dataset_id}/fits", "create_fit", FitOut),
    "get_fit": ("GET", "/api/v1/datasets/{dataset_id}/fits/{fit_id}", "get_fit", FitOut),
    "get_fit_report": (
        "GET", "/api/v1/datasets/{dataset_id}/fits/{fit_id}/report.html", "get_fit_report", None,
    ),
    "fit_spin_decay": ("POST", "/api/v1/fits/spin-decay", "fit_spin_decay", FitResultOut),
    "submit_job": ("POST", "/api/v1/jobs", "submit_job", JobAccepted),
    "list_jobs": ("GET", "/api/v1/jobs", "list_jobs", JobList),
    "get_job": ("GET", "/api/v1/jobs/{job_id}", "get_job", JobOut),
    "cancel_job": ("DELETE", "/api/v1/jobs/{job_id}", "cancel_job", JobOut),
    "get_job_report": ("GET", "/api/v1/jobs/{job_id}/report.html", "get_job_report", None),
    "plan_respin": ("POST", "/api/v1/planning/respin", "plan_respin", RespinPlanOut),
    "identify_damper": ("POST", "/api/v1/orientation/identify", "identify_damper", IdentifyOut),
    "create_analysis": ("POST", "/api/v1/analyses", "create_analysis", AnalysisOut),
    "list_analyses": ("GET", "/api/v1/analyses", "list_analyses", AnalysisList),
    "get_analysis": ("GET", "/api/v1/analyses/{analysis_id}", "get_analysis", AnalysisOut),
    "get_analysis_report": (
        "GET", "/api/v1/analyses/{analysis_id}/report.html", "get_analysis_report", None,
    ),
    "delete_analysis": ("DELETE", "/api/v1/analyses/{analysis_id}", "delete_analysis", None),
    "whoami": ("GET", "/api/v1/whoami", "whoami", Identity),
}  # fmt: skip

#: Job states after which a job does not change any more.
FINAL_STATES = ("succeeded", "failed", "cancelled")


class ApiError(Exception):
    """An error answer of the API (problem+json), with where the problem is."""

    def __init__(self, status: int, problem: dict[str, Any]) -> None:
        self.status = status
        self.problem = problem
        self.title = str(problem.get("title", "Error"))
        self.detail = str(problem.get("detail", ""))
        self.field: str | None = problem.get("field")
        self.line: int | None = problem.get("line")
        self.column: str | None = problem.get("column")
        self.limit: str | None = problem.get("limit")
        super().__init__(f"{status} {self.title}: {self.detail}")


class JobFailed(Exception):
    """:meth:`Client.wait` on a job that failed or was cancelled."""

    def __init__(self, job: JobOut) -> None:
        self.job = job
        super().__init__(f"job {job.id} {job.status}: {job.error or 'no error given'}")


def _json(body: Body) -> Any:
    if body is None:
        return None
    if isinstance(body, BaseModel):
        return body.model_dump(mode="json", by_alias=True, exclude_unset=True)
    return dict(body)


class Client:
    """A session with one Spinlab server.

    Parameters
    ----------
    base_url : str
        The server, e.g. ``http://127.0.0.1:8000``.
    token : str, optional
        Bearer token; default: the ``SPINLAB_TOKEN`` environment variable.
    timeout_s : float
        Timeout of one request (synchronous computations may take up to the server's budget).
    transport : httpx.BaseTransport, optional
        For tests (e.g. ``httpx.MockTransport``).
    """

    def __init__(
        self,
        base_url: str,
        token: str | None = None,
        *,
        timeout_s: float = 120.0,
        transport: httpx.BaseTransport | None = None,
    ) -> None:
        token = token if token is not None else os.environ.get("SPINLAB_TOKEN")
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        self._http = httpx.Client(
            base_url=base_url.rstrip("/"), headers=headers, timeout=timeout_s, transport=transport
        )

    def __enter__(self) -> Client:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def close(self) -> None:
        self._http.close()

    # --- plumbing -------------------------------------------------------------------------
    def _send(
        self,
        operation: str,
        *,
        path: Mapping[str, str] | None = None,
        params: Mapping[str, Any] | None = None,
        **kwargs: Any,
    ) -> httpx.Response:
        method, template, _, _ = OPERATIONS[operation]
        url = template.format(**{k: quote(v, safe="") for k, v in (path or {}).items()})
        query = {k: v for k, v in (params or {}).items() if v is not None}
        response = self._http.request(method, url, params=query, **kwargs)
        if response.status_code >= 400:
            try:
                problem = response.json()
            except ValueError:
                problem = {"title": response.reason_phrase, "detail": response.text[:500]}
            raise ApiError(response.status_code, problem)
        return response

    def _model(self, operation: str, response: httpx.Response) -> Any:
        model = OPERATIONS[operation][3]
        assert model is not None
        return model.model_validate_json(response.content)

    # --- datasets -------------------------------------------------------------------------
    def list_datasets(self) -> DatasetList:
        result: DatasetList = self._model("list_datasets", self._send("list_datasets"))
        return result

    def upload_dataset(
        self,
        file: str | Path | bytes,
        *,
        filename: str | None = None,
        name: str | None = None,
        spinup_threshold_deg_s: float | None = None,
        max_gap_days: float | None = None,
    ) -> DatasetOut:
        """Upload a CSV or JSON log (a path, or its bytes with ``filename``)."""
        if isinstance(file, bytes):
            data, fname = file, filename or "log.csv"
        else:
            data, fname = Path(file).read_bytes(), filename or Path(file).name
        form = {
            k: str(v)
            for k, v in (
                ("name", name),
                ("spinup_threshold_deg_s", spinup_threshold_deg_s),
                ("max_gap_days", max_gap_days),
            )
            if v is not None
        }
        response = self._send("upload_dataset", files={"file": (fname, data)}, data=form)
        result: DatasetOut = self._model("upload_dataset", response)
        return result

    def create_salyut7_example(self) -> DatasetOut:
        result: DatasetOut = self._model(
            "create_salyut7_example", self._send("create_salyut7_example")
        )
        return result

    def get_dataset(self, dataset_id: str) -> DatasetDetail:
        response = self._send("get_dataset", path={"dataset_id": dataset_id})
        result: DatasetDetail = self._model("get_dataset", response)
        return result

    def delete_dataset(self, dataset_id: str) -> None:
        self._send("delete_dataset", path={"dataset_id": dataset_id})

    # --- fits -----------------------------------------------------------------------------
    def create_fit(
        self, dataset_id: str, options: FitOptions | Mapping[str, Any] | None = None
    ) -> FitOut:
        """Fit every interval of a stored dataset and store the fit (see :class:`FitOptions`)."""
        response = self._send(
            "create_fit", path={"dataset_id": dataset_id}, json=_json(options) or {}
        )
        result: FitOut = self._model("create_fit", response)
        return result

    def list_fits(self, dataset_id: str) -> FitList:
        response = self._send("list_fits", path={"dataset_id": dataset_id})
        result: FitList = self._model("list_fits", response)
        return result

    def get_fit(self, dataset_id: str, fit_id: str) -> FitOut:
        response = self._send("get_fit", path={"dataset_id": dataset_id, "fit_id": fit_id})
        result: FitOut = self._model("get_fit", response)
        return result

    def get_fit_report(
        self,
        dataset_id: str,
        fit_id: str,
        *,
        respin: bool = False,
        horizon_days: float | None = None,
        confidence: float | None = None,
    ) -> str:
        """The self-contained HTML report of a stored fit (with a re-spin plan if asked)."""
        params = {
            "respin": "true" if respin else None,
            "horizon_days": horizon_days,
            "confidence": confidence,
        }
        path = {"dataset_id": dataset_id, "fit_id": fit_id}
        return self._send("get_fit_report", path=path, params=params).text

    def fit_spin_decay(self, request: StatelessFitRequest | Mapping[str, Any]) -> FitResultOut:
        """Stateless fit of intervals given in the JSON upload shape; nothing is stored."""
        response = self._send("fit_spin_decay", json=_json(request))
        result: FitResultOut = self._model("fit_spin_decay", response)
        return result

    # --- jobs -----------------------------------------------------------------------------
    def submit_job(self, kind: str, params: Mapping[str, Any]) -> JobAccepted:
        response = self._send("submit_job", json={"kind": kind, "params": dict(params)})
        result: JobAccepted = self._model("submit_job", response)
        return result

    def list_jobs(self, *, status: str | None = None, kind: str | None = None) -> JobList:
        response = self._send("list_jobs", params={"status": status, "kind": kind})
        result: JobList = self._model("list_jobs", response)
        return result

    def get_job(self, job_id: str, *, result: bool = True) -> JobOut:
        params = {"result": None if result else "false"}
        response = self._send("get_job", path={"job_id": job_id}, params=params)
        job: JobOut = self._model("get_job", response)
        return job

    def cancel_job(self, job_id: str) -> JobOut:
        response = self._send("cancel_job", path={"job_id": job_id})
        job: JobOut = self._model("cancel_job", response)
        return job

    def wait(
        self,
        job_id: str,
        *,
        timeout_s: float | None = None,
        poll_s: float = 0.5,
        on_progress: Callable[[JobOut], None] | None = None,
    ) -> JobOut:
        """Follow a job until it ends; its final state, with the result.

        ``on_progress`` is called with the job (without its result) whenever its status or
        progress changes. Raises :class:`JobFailed` for a failed or cancelled job and
        ``TimeoutError`` after ``timeout_s``.
        """
        deadline = None if timeout_s is None else time.monotonic() + timeout_s
        seen: tuple[str, int, int] | None = None
        while True:
            job = self.get_job(job_id, result=False)
            state = (job.status, job.progress.done, job.progress.total)
            if state != seen:
                seen = state
                if on_progress is not None:
                    on_progress(job)
            if job.status in FINAL_STATES:
                break
            if deadline is not None and time.monotonic() >= deadline:
                raise TimeoutError(f"job {job_id} still {job.status} after {timeout_s} s")
            time.sleep(poll_s)
        if job.status != "succeeded":
            raise JobFailed(job)
        return self.get_job(job_id)

    def get_job_report(self, job_id: str) -> str:
        return self._send("get_job_report", path={"job_id": job_id}).text

    # --- planning and identification -----------------------------------------------------
    def plan_respin(self, request: RespinPlanRequest | Mapping[str, Any]) -> RespinPlanOut:
        """Spin-up dates that keep |Ω| in the applicability domain (see the route)."""
        response = self._send("plan_respin", json=_json(request))
        result: RespinPlanOut = self._model("plan_respin", response)
        return result

    def identify_damper(self, request: IdentifyRequest | Mapping[str, Any]) -> IdentifyOut:
        """The free damper parameter that reproduces a fitted τ (see the route)."""
        response = self._send("identify_damper", json=_json(request))
        result: IdentifyOut = self._model("identify_damper", response)
        return result

    # --- stored analyses -----------------------------------------------------------------
    def create_analysis(self, kind: str, name: str, inputs: Mapping[str, Any]) -> AnalysisOut:
        """Compute and store a simulation, decay law or design map (see the route)."""
        body = {"kind": kind, "name": name, "inputs": dict(inputs)}
        result: AnalysisOut = self._model(
            "create_analysis", self._send("create_analysis", json=body)
        )
        return result

    def list_analyses(
        self,
        *,
        kind: str | None = None,
        limit: int | None = None,
        offset: int | None = None,
        jobs: bool | None = None,
    ) -> AnalysisList:
        """Stored analyses and succeeded jobs (``jobs=False``: the analyses only)."""
        params = {"kind": kind, "limit": limit, "offset": offset,
                  "jobs": None if jobs is None else str(jobs).lower()}  # fmt: skip
        response = self._send("list_analyses", params=params)
        result: AnalysisList = self._model("list_analyses", response)
        return result

    def get_analysis(self, analysis_id: str, *, figures: bool = False) -> AnalysisOut:
        params = {"figures": "true" if figures else None}
        response = self._send("get_analysis", path={"analysis_id": analysis_id}, params=params)
        result: AnalysisOut = self._model("get_analysis", response)
        return result

    def get_analysis_report(self, analysis_id: str) -> str:
        return self._send("get_analysis_report", path={"analysis_id": analysis_id}).text

    def delete_analysis(self, analysis_id: str) -> None:
        self._send("delete_analysis", path={"analysis_id": analysis_id})

    def whoami(self) -> Identity:
        result: Identity = self._model("whoami", self._send("whoami"))
        return result
