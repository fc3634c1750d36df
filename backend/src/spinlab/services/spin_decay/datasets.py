"""Dataset use cases: ingest an upload, store the built-in example, read and delete."""

from __future__ import annotations

import hashlib
import math
from typing import IO

from sqlalchemy.orm import Session
from starlette.responses import Response

from spinlab import units
from spinlab.errors import LimitExceeded, NotFound
from spinlab.examples import salyut7
from spinlab.ingest import parse_log
from spinlab.ingest.diagnostics import UNPRINTABLE
from spinlab.ingest.log_model import ParsedLog
from spinlab.schemas.datasets import (
    DatasetDetail,
    DatasetList,
    DatasetOut,
    IntervalOut,
    IntervalPoints,
    IntervalWithPoints,
)
from spinlab.settings import Settings
from spinlab.storage import repository
from spinlab.storage.models import Dataset, Interval

SALYUT7_EXAMPLE = "salyut7"


def read_upload(stream: IO[bytes], max_bytes: int) -> bytes:
    """Read an uploaded file, refusing it (413) as soon as it passes ``max_bytes``."""
    data = stream.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise LimitExceeded(
            f"The file is larger than the upload limit of {max_bytes} bytes.",
            status=413,
            limit="max_upload_bytes",
            max_bytes=max_bytes,
        )
    return data


#: Characters of a stored file name (the column's width on every database).
MAX_FILENAME_LENGTH = 255


def stored_filename(filename: str | None) -> str | None:
    """The upload's file name as stored: without control characters or lone surrogates
    (PostgreSQL's text holds neither a NUL nor them), at most 255 characters, shortened in its
    stem so that the extension, which names the format, stays."""
    if filename is None:
        return None
    clean = UNPRINTABLE.sub("", filename)
    if len(clean) > MAX_FILENAME_LENGTH:
        stem, dot, ext = clean.rpartition(".")
        if dot and stem and len(ext) < 16:
            clean = stem[: MAX_FILENAME_LENGTH - len(ext) - 1] + "." + ext
        else:
            clean = clean[:MAX_FILENAME_LENGTH]
    return clean or None


def _option_json(value: float | None) -> float | str | None:
    # inf disables a segmentation rule; JSON has no Infinity (PostgreSQL's json type refuses
    # it), so it is stored as the string "inf" on every database.
    if value is not None and not math.isfinite(value):
        return "inf" if value > 0 else "-inf"
    return value


def parse_upload(
    settings: Settings,
    *,
    data: bytes,
    filename: str | None,
    name: str | None,
    spinup_threshold_deg_s: float | None = None,
    max_gap_days: float | None = None,
) -> ParsedLog:
    """Parse a log completely (in a worker for uploads); a rejected file raises ParseError."""
    options: dict[str, float] = {}
    if spinup_threshold_deg_s is not None:
        options["spinup_threshold_rad_s"] = units.deg_s_to_rad_s(spinup_threshold_deg_s)
    if max_gap_days is not None:
        options["max_gap_s"] = units.days_to_s(max_gap_days)
    return parse_log(
        data,
        filename=filename,
        name=name,
        max_points=settings.max_points_per_dataset,
        max_intervals=settings.max_intervals_per_dataset,
        **options,
    )


def store_upload(
    session: Session,
    parsed: ParsedLog,
    *,
    data: bytes,
    filename: str | None,
    spinup_threshold_deg_s: float | None = None,
    max_gap_days: float | None = None,
    ingest_options_extra: dict[str, str] | None = None,
    created_by: str | None = None,
) -> Dataset:
    """Store a parsed log with its original bytes in one flush."""
    stored_options: dict[str, object] = {
        "spinup_threshold_deg_s": _option_json(spinup_threshold_deg_s),
        "max_gap_days": _option_json(max_gap_days),
    }
    stored_options.update(ingest_options_extra or {})
    return repository.add_dataset(
        session,
        name=parsed.name,
        filename=stored_filename(filename),
        format=parsed.format,
        sha256=hashlib.sha256(data).hexdigest(),
        original=data,
        ingest_options=stored_options,
        intervals=parsed.intervals,
        created_by=created_by,
    )


def ingest_upload(
    session: Session,
    settings: Settings,
    *,
    data: bytes,
    filename: str | None,
    name: str | None,
    spinup_threshold_deg_s: float | None = None,
    max_gap_days: float | None = None,
    ingest_options_extra: dict[str, str] | None = None,
    created_by: str | None = None,
) -> Dataset:
    """Parse a log completely, then store it with its original bytes in one flush.

    Parsing happens before anything touches the session, so a rejected file stores nothing.
    """
    rules = {"spinup_threshold_deg_s": spinup_threshold_deg_s, "max_gap_days": max_gap_days}
    parsed = parse_upload(settings, data=data, filename=filename, name=name, **rules)
    return store_upload(
        session,
        parsed,
        data=data,
        filename=filename,
        ingest_options_extra=ingest_options_extra,
        created_by=created_by,
        **rules,
    )


def create_salyut7_example(session: Session, created_by: str | None = None) -> Dataset:
    """The paper's six intervals, stored through the same path as an uploaded JSON log."""
    data = salyut7.as_json_bytes()
    return ingest_upload(
        session,
        Settings(),
        data=data,
        filename="salyut7-kosmos1686-1986.json",
        name=None,
        ingest_options_extra={"example": SALYUT7_EXAMPLE},
        created_by=created_by,
    )


def require_dataset(session: Session, dataset_id: str) -> Dataset:
    dataset = repository.get_dataset(session, dataset_id)
    if dataset is None:
        raise NotFound(f"No dataset with id {dataset_id!r}.", field="dataset_id")
    return dataset


def delete_dataset(session: Session, dataset_id: str) -> None:
    if not repository.delete_dataset(session, dataset_id):
        raise NotFound(f"No dataset with id {dataset_id!r}.", field="dataset_id")


def list_datasets(session: Session, limit: int = 1000, offset: int = 0) -> DatasetList:
    items = [dataset_out(d) for d in repository.list_datasets(session, limit=limit, offset=offset)]
    # Counted only when the first page is not full: the usual list needs one query fewer.
    first_page_not_full = offset == 0 and len(items) < limit
    total = len(items) if first_page_not_full else repository.count_datasets(session)
    return DatasetList(items=items, total=total)


def get_dataset_detail(session: Session, dataset_id: str) -> DatasetDetail:
    return dataset_detail(require_dataset(session, dataset_id))


def original_response(session: Session, dataset_id: str) -> Response:
    """The uploaded bytes as they came, with their sha256 as the ETag."""
    dataset = require_dataset(session, dataset_id)
    media = "application/json" if dataset.format == "json" else "text/csv"
    return Response(
        dataset.original,
        media_type=media,
        headers={"ETag": f'"{dataset.sha256}"', "X-Content-SHA256": dataset.sha256},
    )


def interval_out(iv: Interval) -> IntervalOut:
    return IntervalOut(
        label=iv.label,
        t0=iv.t0,
        n_points=iv.n_points,
        start_offset_days=units.s_to_days(iv.start_offset_s),
    )


def dataset_out(dataset: Dataset) -> DatasetOut:
    return DatasetOut(
        id=dataset.id,
        name=dataset.name,
        filename=dataset.filename,
        format=dataset.format,
        sha256=dataset.sha256,
        n_points=dataset.n_points,
        created_at=dataset.created_at,
        revision=dataset.revision,
        intervals=[interval_out(iv) for iv in dataset.intervals],
    )


def dataset_detail(dataset: Dataset, intervals_of: list[Interval] | None = None) -> DatasetDetail:
    """The dataset with its points; ``intervals_of`` replaces its intervals (a revision)."""
    intervals = []
    for iv in dataset.intervals if intervals_of is None else intervals_of:
        t = repository.unpack_series(iv.t_s) / units.DAY
        w = repository.unpack_series(iv.omega_rad_s) / units.DEG
        intervals.append(
            IntervalWithPoints(
                **interval_out(iv).model_dump(),
                points=IntervalPoints(t_days=t.tolist(), omega1_deg_s=w.tolist()),
            )
        )
    return DatasetDetail(
        **dataset_out(dataset).model_dump(exclude={"intervals"}), intervals=intervals
    )
