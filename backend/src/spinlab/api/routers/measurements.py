"""A dataset that grows: appended measurements, its revisions, and the watch on it."""

from __future__ import annotations

import logging
from typing import Annotated, Any

from fastapi import APIRouter, Body, Header, Path, Request, Response, status
from starlette.concurrency import run_in_threadpool

from spinlab.api.auth_guard import PrincipalDep
from spinlab.api.computations import run_task, worker_settings
from spinlab.api.dependencies import SettingsDep
from spinlab.api.reads import read, read_json
from spinlab.auth.tokens import Principal
from spinlab.errors import InputError, LimitExceeded, SpinlabError
from spinlab.schemas.appends import AppendOut, RevisionList
from spinlab.schemas.watches import WatchOut, WatchRequest
from spinlab.services.spin_decay import appends, watch_refit_job, watches
from spinlab.services.spin_decay.appends import MAX_REVISION
from spinlab.settings import Settings
from spinlab.storage.database import transaction

router = APIRouter(prefix="/datasets", tags=["datasets"])
_log = logging.getLogger("spinlab.api")

_APPEND_DOC = """Append measurements to a dataset: the request body is rows in an upload format.

`Content-Type: text/csv` (or `text/tab-separated-values`, `text/plain`) is read as CSV,
`application/json` as a JSON log; anything else is told apart by its content as an upload is.
The columns, units, validation and errors are those of `POST /api/v1/datasets`: a rejected
body stores nothing and gets a problem+json answer naming the `line`, `column` or `field`.

The rows must be later than the dataset's last sample (422 naming the first row that is not)
and on its time base: `date` rows for a dataset whose samples have dates, `t_days`/`t_s` rows
(the log time of the upload) for one without. They extend the dataset's last free-motion
interval unless the dataset's own split rules (the upload's `spinup_threshold_deg_s` and
`max_gap_days`, or their defaults) put a boundary between its last sample and the first new
row, or inside the new rows: a spin-up (|ω₁| rising by more than the threshold) or a gap
longer than the maximum starts a new interval, labelled by its position. Stored intervals
never change, except that the last one may be extended.

Each append is one transaction and one revision (with its bytes and sha256, see
`…/revisions`); appends to one dataset are serialised, each placed after the one before. With
an `Idempotency-Key` header a retry answers the first append's result without adding rows;
the same key with another body is refused (422). A watched dataset is refitted and its
forecast updated before the answer (`GET …/watch`), unless its current interval holds
`watch_refit_job_min_points` points or more (a setting, 50 000 by default): then the refit is
a `watch-refit` job named by `refit_job_id`, and the forecast is stored when it finishes.
"""

_MEDIA = {
    "application/json": "rows.json",
    "text/csv": "rows.csv",
    "text/tab-separated-values": "rows.csv",
    "text/plain": "rows.csv",
}


def _filename(content_type: str | None) -> str:
    media = (content_type or "").split(";", 1)[0].strip().lower()
    if media.startswith("multipart/"):
        raise InputError(
            "Send the rows as the request body (CSV or JSON), not as a multipart form.",
            field="content-type",
            expected="text/csv or application/json",
        )
    if media.endswith("+json"):
        return "rows.json"
    # Without a known type the content decides, as for an upload without a file name.
    return _MEDIA.get(media, "rows")


async def refresh_watch(
    http: Request, settings: Settings, dataset_id: str, principal: Principal | None
) -> str | None:
    """Refit the current interval of a watched dataset and store its forecast, before the
    answer; from ``watch_refit_job_min_points`` points on, queue that as a job: its id."""
    factory = http.app.state.session_factory

    def prepare() -> watches.PreparedRefit | None:
        with transaction(factory) as session:
            return watches.prepare_refit(session, dataset_id)

    prepared = await run_in_threadpool(prepare)
    if prepared is None:
        return None
    options = prepared.options
    if prepared.series.t_s.size >= settings.watch_refit_job_min_points:
        # options without a threshold are refused now, not by a job that fails later
        await run_task(http, settings, "spinlab.tasks.watches:check_threshold", options)

        def queue() -> str:
            with transaction(factory) as session:
                return watch_refit_job.queue(session, prepared, principal)

        return await run_in_threadpool(queue)
    result = await run_task(
        http, settings, "spinlab.tasks.watches:refit_current_interval",
        prepared.series, options, options.confidence, options.horizon_days,
    )  # fmt: skip

    def store() -> None:
        with transaction(factory) as session:
            watches.store_forecast(session, prepared, result)

    await run_in_threadpool(store)
    return None


@router.post(
    "/{dataset_id}/measurements",
    status_code=status.HTTP_201_CREATED,
    response_model=AppendOut,
    summary="Append measurements",
    description=_APPEND_DOC,
    openapi_extra={
        "requestBody": {
            "required": True,
            "content": {
                "text/csv": {"schema": {"type": "string"}},
                "application/json": {"schema": {"type": "object"}},
            },
        }
    },
)
async def append_measurements(
    http: Request,
    settings: SettingsDep,
    principal: PrincipalDep,
    dataset_id: str,
    idempotency_key: Annotated[str | None, Header(alias="Idempotency-Key")] = None,
) -> Response:
    key = appends.check_idempotency_key(idempotency_key)
    filename = _filename(http.headers.get("content-type"))
    factory = http.app.state.session_factory

    async def body() -> bytes:
        chunks = bytearray()
        async for chunk in http.stream():
            chunks += chunk
            if len(chunks) > settings.max_upload_bytes:
                raise LimitExceeded(
                    f"The rows are larger than the upload limit of {settings.max_upload_bytes} "
                    "bytes.",
                    status=413,
                    limit="max_upload_bytes",
                    max_bytes=settings.max_upload_bytes,
                )
        return bytes(chunks)

    data = await body()
    rules = await read(http, appends.split_rules_api, dataset_id)
    parsed = await run_task(
        http, settings, "spinlab.tasks.datasets:parse_upload", worker_settings(settings),
        data, filename, None, *rules,
    )  # fmt: skip

    def store() -> tuple[dict[str, Any], bool]:
        with transaction(factory) as session:
            return appends.store_append(
                session, settings, dataset_id, parsed, data=data, idempotency_key=key,
                created_by=principal.name,
            )  # fmt: skip

    answer, replayed = await run_in_threadpool(store)
    if not replayed:
        try:
            answer = {
                **answer,
                "refit_job_id": await refresh_watch(http, settings, dataset_id, principal),
            }
        except SpinlabError as exc:
            # the append is stored and is answered so; a refit that fails (no worker free in
            # time) is logged, and the next append refits again
            _log.warning("refit of watched dataset %s after an append failed: %s",
                         dataset_id, exc.detail)  # fmt: skip
    body_out = AppendOut.model_validate(answer)
    return Response(
        body_out.model_dump_json(),
        status_code=status.HTTP_201_CREATED,
        media_type="application/json",
        headers={"Idempotent-Replayed": "true"} if replayed else None,
    )


@router.get("/{dataset_id}/revisions", response_model=RevisionList)
async def list_revisions(request: Request, dataset_id: str) -> Response:
    """Every revision of a dataset, oldest first: 1 is the upload, each append adds one."""
    return await read_json(request, appends.list_revisions, dataset_id)


@router.get("/{dataset_id}/revisions/{revision}/original", response_class=Response)
async def get_revision_original(
    request: Request,
    dataset_id: str,
    revision: Annotated[int, Path(ge=1, le=MAX_REVISION, description="1: the upload")],
) -> Response:
    """The bytes of one revision as they were sent (the upload for revision 1)."""
    data, media, sha256 = await read(request, appends.original_of, dataset_id, revision)
    return Response(
        data, media_type=media, headers={"ETag": f'"{sha256}"', "X-Content-SHA256": sha256}
    )


@router.put("/{dataset_id}/watch", response_model=WatchOut)
async def put_watch(
    http: Request,
    settings: SettingsDep,
    principal: PrincipalDep,
    dataset_id: str,
    request: Annotated[WatchRequest | None, Body()] = None,
) -> Response:
    """Watch a dataset: refit its current interval after every append and forecast when |Ω|
    reaches the re-spin threshold (null: the applicability domain's lower bound).

    The first refit is done before the answer, or, for a current interval of
    `watch_refit_job_min_points` points or more, queued as a `watch-refit` job (`latest` then
    stays as it was until the job finishes)."""
    options = request or WatchRequest()
    factory = http.app.state.session_factory

    def put() -> dict[str, Any] | None:
        with transaction(factory) as session:
            return watches.put_watch(session, dataset_id, options, principal.name)

    previous = await run_in_threadpool(put)
    try:
        await refresh_watch(http, settings, dataset_id, principal)
    except SpinlabError:
        # options the refit refuses (an empty domain without a threshold) are not kept

        def undo() -> None:
            with transaction(factory) as session:
                watches.restore_watch(session, dataset_id, previous)

        await run_in_threadpool(undo)
        raise
    return await read_json(http, watches.get_watch, dataset_id)


@router.get("/{dataset_id}/watch", response_model=WatchOut)
async def get_watch(request: Request, dataset_id: str) -> Response:
    """The watch of a dataset: its options, the latest forecast and every refit before it."""
    return await read_json(request, watches.get_watch, dataset_id)


@router.delete("/{dataset_id}/watch", status_code=status.HTTP_204_NO_CONTENT)
async def delete_watch(request: Request, dataset_id: str) -> Response:
    """Stop watching a dataset (its forecast history is kept with the dataset)."""
    await read(request, watches.delete_watch, dataset_id)
    return Response(status_code=status.HTTP_204_NO_CONTENT)
