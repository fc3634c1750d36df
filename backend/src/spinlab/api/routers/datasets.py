"""Measurement-log datasets: upload, list, read, delete, and the built-in example."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, File, Form, Query, Request, Response, UploadFile, status
from starlette.concurrency import run_in_threadpool

from spinlab import ingest
from spinlab.api.auth_guard import PrincipalDep
from spinlab.api.computations import run_task, worker_settings
from spinlab.api.dependencies import SessionDep, SettingsDep
from spinlab.api.reads import read, read_json
from spinlab.schemas.common import MAX_PAGE, Limit, Offset
from spinlab.schemas.datasets import DatasetDetail, DatasetList, DatasetOut
from spinlab.services.spin_decay import appends
from spinlab.services.spin_decay import datasets as service

router = APIRouter(prefix="/datasets", tags=["datasets"])

_UPLOAD_DOC = """Upload a measurement log of ω₁ (CSV or JSON; formats in the API description).

The original bytes are stored with their sha256. A rejected file stores nothing and gets a
problem+json answer naming the line, column or field: 422 for content, 413 over the size limit.
The form fields (`name`, the numbers) and the file name are UTF-8 text; a field in another
encoding is refused (422 naming the field) rather than stored garbled. A `name` is at most 200
characters without control characters (line breaks included).

"""
_UPLOAD_DOC += (ingest.__doc__ or "").split("\n", 2)[-1]


@router.post(
    "",
    status_code=status.HTTP_201_CREATED,
    response_model=DatasetOut,
    summary="Upload a measurement log",
    description=_UPLOAD_DOC,
)
async def upload_dataset(
    http: Request,
    session: SessionDep,
    settings: SettingsDep,
    principal: PrincipalDep,
    file: Annotated[UploadFile, File(description="The log file: CSV or JSON")],
    name: Annotated[str | None, Form(max_length=200)] = None,
    spinup_threshold_deg_s: Annotated[
        float | None,
        Form(gt=0, description="ω₁ rise between consecutive samples that marks a spin-up"),
    ] = None,
    max_gap_days: Annotated[
        float | None, Form(gt=0, description="A gap longer than this starts a new interval")
    ] = None,
) -> DatasetOut:
    data = await run_in_threadpool(service.read_upload, file.file, settings.max_upload_bytes)
    parsed = await run_task(
        http, settings, "spinlab.tasks.datasets:parse_upload", worker_settings(settings),
        data, file.filename, name, spinup_threshold_deg_s, max_gap_days,
    )  # fmt: skip

    def store() -> DatasetOut:
        dataset = service.store_upload(
            session, parsed, data=data, filename=file.filename, created_by=principal.name,
            spinup_threshold_deg_s=spinup_threshold_deg_s, max_gap_days=max_gap_days,
        )  # fmt: skip
        out = service.dataset_out(dataset)
        # Committed in this thread: the write lock is never held across a trip to the pool.
        session.commit()
        return out

    return await run_in_threadpool(store)


@router.post(
    "/examples/salyut7",
    status_code=status.HTTP_201_CREATED,
    response_model=DatasetOut,
)
def create_salyut7_example(session: SessionDep, principal: PrincipalDep) -> DatasetOut:
    """Store the six free-motion intervals of Salyut-7–Kosmos-1686 (1986) from the paper."""
    return service.dataset_out(service.create_salyut7_example(session, created_by=principal.name))


@router.get("", response_model=DatasetList)
async def list_datasets(request: Request, limit: Limit = MAX_PAGE, offset: Offset = 0) -> Response:
    """List stored datasets, newest first; ``total`` counts them all."""
    return await read_json(request, service.list_datasets, limit, offset)


@router.get("/{dataset_id}", response_model=DatasetDetail)
async def get_dataset(
    request: Request,
    dataset_id: str,
    revision: Annotated[
        int | None,
        Query(
            ge=1,
            le=appends.MAX_REVISION,
            description="Show the dataset as it was after this revision (1: the upload)",
        ),
    ] = None,
) -> Response:
    """One dataset with the points of every interval."""
    if revision is not None:
        return await read_json(request, appends.dataset_detail_at, dataset_id, revision)
    return await read_json(request, service.get_dataset_detail, dataset_id)


@router.get("/{dataset_id}/original", response_class=Response)
async def get_original(request: Request, dataset_id: str) -> Response:
    """The uploaded file, byte for byte."""
    return await read(request, service.original_response, dataset_id)


@router.delete("/{dataset_id}", status_code=status.HTTP_204_NO_CONTENT)
def delete_dataset(session: SessionDep, dataset_id: str) -> Response:
    """Delete a dataset with its intervals and fits."""
    service.delete_dataset(session, dataset_id)
    return Response(status_code=status.HTTP_204_NO_CONTENT)
