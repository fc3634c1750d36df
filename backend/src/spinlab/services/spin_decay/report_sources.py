"""What a stored fit's report is made of, read in the API process.

A fit's report is built in a worker (:mod:`spinlab.tasks.reports`); the database is read here
first, into :class:`FitSource`, so that workers need no database.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from sqlalchemy.orm import Session

from spinlab.schemas.planning import RespinPlanRequest
from spinlab.services.spin_decay import stored_fits
from spinlab.services.spin_decay.datasets import require_dataset

#: Points a report embeds for its replay (those of a fit, or of all datasets of a refit job):
#: about 40 bytes a point in JSON, so the replay body stays well inside ``max_json_bytes``
#: (8 MiB).
MAX_REPLAY_POINTS = 100_000


@dataclass(frozen=True)
class FitSource:
    """What a fit's report is made of: the stored fit and the labels of its dataset."""

    dataset_name: str
    filename: str | None
    sha256: str
    example: str | None
    result: dict[str, Any]
    #: A re-spin plan to include (``report.html?respin=true``), from this fit.
    respin: RespinPlanRequest | None = None


def fit_source(session: Session, dataset_id: str, fit_id: str) -> FitSource:
    """Read a stored fit and its dataset (in the API process; the report is built elsewhere)."""
    dataset = require_dataset(session, dataset_id)
    fit = stored_fits.require_fit(session, dataset_id, fit_id)
    return FitSource(
        dataset.name,
        dataset.filename,
        dataset.sha256,
        dataset.ingest_options.get("example"),
        fit.result,
    )
