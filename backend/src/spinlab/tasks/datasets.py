"""Uploads: the parse of a measurement log, whose intervals come back as arrays."""

from __future__ import annotations

from spinlab.ingest.log_model import ParsedLog
from spinlab.services.spin_decay import datasets
from spinlab.settings import Settings


def parse_upload(
    settings: Settings,
    data: bytes,
    filename: str | None,
    name: str | None,
    spinup_threshold_deg_s: float | None,
    max_gap_days: float | None,
) -> ParsedLog:
    return datasets.parse_upload(
        settings,
        data=data,
        filename=filename,
        name=name,
        spinup_threshold_deg_s=spinup_threshold_deg_s,
        max_gap_days=max_gap_days,
    )
