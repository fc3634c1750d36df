"""The stored fits a comparison (``POST /api/v1/fits/compare``) reads, in the API process;
the comparison itself is computed in a worker
(:mod:`spinlab.services.spin_decay.fit_comparison`)."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from spinlab.errors import InputError, NotFound
from spinlab.storage.models import Dataset, Fit


@dataclass(frozen=True)
class ComparedFit:
    """A stored fit read for a comparison: its identity, its dataset's name and its result."""

    fit_id: str
    dataset_id: str
    dataset_name: str
    created_at: datetime
    result: dict[str, Any]


def load_fits(session: Session, fit_ids: list[str]) -> list[ComparedFit]:
    """The stored fits, in the order asked; 404 naming the first id that is not stored, 422
    for an id given twice."""
    for k, fit_id in enumerate(fit_ids):
        if fit_id in fit_ids[:k]:
            raise InputError(
                f"fit_ids[{k}]: the fit {fit_id!r} is listed twice.", field=f"fit_ids[{k}]"
            )
    rows = session.execute(
        select(Fit, Dataset.name)
        .join(Dataset, Fit.dataset_id == Dataset.id)
        .where(Fit.id.in_(fit_ids))
    ).all()
    found = {fit.id: (fit, name) for fit, name in rows}
    for k, fit_id in enumerate(fit_ids):
        if fit_id not in found:
            raise NotFound(f"fit_ids[{k}]: no stored fit {fit_id!r}.", field=f"fit_ids[{k}]")
    return [
        ComparedFit(
            fit_id=fit.id,
            dataset_id=fit.dataset_id,
            dataset_name=name,
            created_at=fit.created_at,
            result=fit.result,
        )
        for fit, name in (found[i] for i in fit_ids)
    ]
