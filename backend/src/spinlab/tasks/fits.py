"""Spin-decay fits: of a stored dataset's series, stateless, and the figures of a stored fit."""

from __future__ import annotations

from typing import Any

import pydantic_core

from spinlab.schemas.fits import FigureSet, FitOptions, FitOut, StatelessFitRequest
from spinlab.services.spin_decay import fit_comparison, fits
from spinlab.services.spin_decay.compared_fits import ComparedFit
from spinlab.services.spin_decay.fit_series import SeriesInput
from spinlab.tasks.answers import json_bytes


def fit_dataset(
    series: list[SeriesInput],
    options: FitOptions,
    example: str | None,
    identity: dict[str, Any],
    figures: bool,
) -> tuple[bytes, bytes]:
    """The JSON of the result to store, and of the answer (the stored fit, with figures).

    The result is encoded once as it is (pydantic-core writes its dates as the stored JSON
    has them) and validated once, as the answer; a 100,000-point fit carries eight series of
    that length.
    """
    result = fits.compute_fit(series, options, example=example)
    extra = {"figures": fits.bounded_fit_figures(fits.jsonable(result))} if figures else {}
    answer = FitOut(**identity, **result, **extra)
    return pydantic_core.to_json(result), json_bytes(answer)


def fit_stateless(request: StatelessFitRequest, figures: bool) -> bytes:
    return json_bytes(fits.fit_stateless(request, figures=figures))


def stored_fit(identity: dict[str, Any], result: dict[str, Any]) -> bytes:
    """A stored fit with its figures (``GET .../fits/{id}?figures=true``)."""
    figures = fits.bounded_fit_figures(result)
    return json_bytes(FitOut(**identity, **result, figures=figures))


def figures_of(result: dict[str, Any]) -> bytes:
    """The figures of a stored fit (``GET .../fits/{id}/figures``)."""
    return json_bytes(FigureSet(figures=fits.bounded_fit_figures(result)))


def compare_fits(fits_to_compare: list[ComparedFit], figures: bool) -> bytes:
    """Stored fits side by side (``POST /fits/compare``)."""
    return json_bytes(fit_comparison.compare(fits_to_compare, figures=figures))
