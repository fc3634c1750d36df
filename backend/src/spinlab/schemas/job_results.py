"""The result of a succeeded job, one model per kind, told apart by ``kind``.

A job's result is written by its kind (``spinlab.services.<domain>.*_job``) and stored as JSON; the
read routes send it back as stored, with the job's ``kind`` added as the discriminator, and
do not validate it again (a 512 × 512 map is millions of numbers). These models say what the
kinds write — tests validate every kind's real result against them, strictly — and they are
the type of ``JobOut.result`` in the OpenAPI document. Results stored by earlier versions may
lack fields added since: those have defaults here, and readers treat a default as missing.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter

from spinlab.schemas.coaxial import DesignMapOut
from spinlab.schemas.orientation import OrientationSimulationOut

_STRICT = ConfigDict(extra="forbid")


class DesignMapJobResult(DesignMapOut):
    """A design-map job: the answer of ``POST /coaxial/design-map``, without curves."""

    model_config = _STRICT
    kind: Literal["design-map"]


class SatelliteSimulationJobResult(OrientationSimulationOut):
    """A satellite-simulation job: the answer of ``POST /orientation/simulate``."""

    model_config = _STRICT
    kind: Literal["satellite-simulation"]
    segments: int = Field(description="Integration segments the run was split into")


class InvalidSample(BaseModel):
    model_config = _STRICT
    sample: int = Field(description="Index of the sample in the study")
    reason: str


class Histogram(BaseModel):
    model_config = _STRICT
    edges: list[float]
    counts: list[int]


class MonteCarloJobResult(BaseModel):
    """A Monte Carlo study: the distribution of τ (satellite) or of the nutation metric."""

    model_config = _STRICT
    kind: Literal["monte-carlo"]
    model: Literal["satellite", "coaxial"]
    quantity: str = Field(description='"tau", or the coaxial nutation metric')
    unit: str
    seed: int
    n_samples: int
    n_invalid: int
    invalid: list[InvalidSample] = Field(description="The first invalid samples, with why")
    n_valid: int
    percentiles: dict[str, float] = Field(description='By percentile, as text (e.g. "50")')
    mean: float | None
    std: float | None
    min: float | None = Field(None, description="Absent when no sample is valid")
    max: float | None = Field(None, description="Absent when no sample is valid")
    histogram: Histogram | None
    values: list[float | None] = Field(description="One per sample; null where it failed")
    parameters: dict[str, list[Any]] = Field(description="The drawn value of each dispersed "
                                             "parameter, one per sample")  # fmt: skip


class RefitItem(BaseModel):
    """One dataset of a refit: its new fit's id and summary, or why it was not fitted."""

    model_config = _STRICT
    dataset_id: str
    dataset_name: str | None = Field(
        None, description="The dataset's name when the job ran (absent in early results)"
    )
    fit_id: str | None
    error: str | None
    n_intervals: int | None = None
    tau_mean_days: float | None = None
    tau_std_days: float | None = None
    tau_weighted_days: float | None = None
    tau_weighted_stderr_days: float | None = None
    chi2: float | None = None
    dof: int | None = None
    p_value: float | None = None


class RefitJobResult(BaseModel):
    """A refit of many stored datasets with one set of fit options."""

    model_config = _STRICT
    kind: Literal["refit"]
    options: dict[str, Any] = Field(description="The fit options, as the fit route takes them")
    n_datasets: int
    n_fitted: int
    n_rejected: int
    items: list[RefitItem]


class WatchRefitJobResult(BaseModel):
    """A watch refit (queued by an append): the forecast of one dataset's current interval."""

    model_config = _STRICT
    kind: Literal["watch-refit"]
    dataset_id: str
    revision: int
    n_points: int
    tau_days: float | None
    respin_due_after_last_days: float | None
    warnings: list[str]
    stored: bool = Field(description="Whether the forecast was stored; reason says why not")
    reason: str | None


JobResult = Annotated[
    DesignMapJobResult
    | SatelliteSimulationJobResult
    | MonteCarloJobResult
    | RefitJobResult
    | WatchRefitJobResult,
    Field(discriminator="kind"),
]
"""A succeeded job's result, by its kind."""

JOB_RESULT = TypeAdapter(JobResult)
