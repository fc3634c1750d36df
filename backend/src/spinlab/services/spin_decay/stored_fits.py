"""Stored spin-decay fits: what the API process does around a fit computed in a worker.

A fit of a stored dataset is prepared here (the dataset read, the new fit's id and time chosen,
so that the worker can encode the whole answer), computed by
:func:`spinlab.tasks.fits.fit_dataset`, and stored here. Reads of stored fits without figures
are answered here too; they compute nothing.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any

from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from spinlab import __version__
from spinlab.errors import NotFound
from spinlab.schemas.fits import FitList, FitOptions, FitOut
from spinlab.services.spin_decay.datasets import require_dataset
from spinlab.services.spin_decay.fit_series import SeriesInput, dataset_series
from spinlab.storage import repository
from spinlab.storage.database import EncodedJSON
from spinlab.storage.models import Fit, new_id, utcnow


@dataclass(frozen=True)
class PreparedFit:
    """A fit about to be computed: its inputs and the identity of the row it becomes."""

    dataset_id: str
    series: list[SeriesInput]
    example: str | None
    fit_id: str
    created_at: datetime
    revision: int = 1

    def identity(self) -> dict[str, Any]:
        """The fields of the answer that the database row adds to the result."""
        return {
            "id": self.fit_id,
            "dataset_id": self.dataset_id,
            "created_at": self.created_at,
            "spinlab_version": __version__,
            "revision": self.revision,
        }


def prepare_fit(session: Session, dataset_id: str) -> PreparedFit:
    dataset = require_dataset(session, dataset_id)
    return PreparedFit(
        dataset_id=dataset.id,
        series=dataset_series(dataset),
        example=dataset.ingest_options.get("example"),
        fit_id=new_id(),
        created_at=utcnow(),
        revision=dataset.revision,
    )


def store_fit(
    session: Session,
    prepared: PreparedFit,
    options: FitOptions,
    result_json: bytes,
    *,
    created_by: str | None,
) -> Fit:
    """Store the result computed for ``prepared`` with ``options`` (its JSON, as the worker
    encoded it: stored as it is, not decoded and encoded again in the API process).

    The dataset may have been deleted while its fit ran in a worker: the fit then has nothing
    to belong to, and the answer is 404 (the foreign key refuses the row), not a 500.
    """
    gone = NotFound(
        f"The dataset {prepared.dataset_id!r} was deleted while its fit ran; the fit was not "
        "stored.",
        field="dataset_id",
    )
    if not repository.dataset_exists(session, prepared.dataset_id):
        raise gone
    try:
        fit = repository.add_fit(
            session,
            dataset_id=prepared.dataset_id,
            options=options.model_dump(by_alias=True),
            result=EncodedJSON(result_json.decode()),
            spinlab_version=__version__,
            created_by=created_by,
            fit_id=prepared.fit_id,
            created_at=prepared.created_at,
            revision=prepared.revision,
        )
        session.flush()  # a deletion that committed after the check above fails here
    except IntegrityError:
        session.rollback()
        raise gone from None
    return fit


def fit_out(fit: Fit, figures: dict[str, Any] | None = None) -> FitOut:
    return FitOut(
        id=fit.id,
        dataset_id=fit.dataset_id,
        created_at=fit.created_at,
        spinlab_version=fit.spinlab_version,
        revision=fit.revision,
        **fit.result,
        **({"figures": figures} if figures is not None else {}),
    )


def list_fits(session: Session, dataset_id: str, limit: int = 1000, offset: int = 0) -> FitList:
    require_dataset(session, dataset_id)
    fits = repository.list_fits(session, dataset_id, limit=limit, offset=offset)
    return FitList(items=[fit_out(f) for f in fits])


def get_fit(session: Session, dataset_id: str, fit_id: str) -> FitOut:
    return fit_out(require_fit(session, dataset_id, fit_id))


def require_fit(session: Session, dataset_id: str, fit_id: str) -> Fit:
    fit = repository.get_fit(session, dataset_id, fit_id)
    if fit is None:
        raise NotFound(f"No fit {fit_id!r} of dataset {dataset_id!r}.", field="fit_id")
    return fit
