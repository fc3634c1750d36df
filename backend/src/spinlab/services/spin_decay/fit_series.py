"""The series a fit is given: one interval of a dataset in SI units, read from storage."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime

import numpy as np
from numpy.typing import NDArray

from spinlab.storage import repository
from spinlab.storage.models import Dataset


@dataclass(frozen=True)
class SeriesInput:
    """One interval handed to the fitter, in SI units."""

    label: str
    t0: datetime | None
    t_s: NDArray[np.float64]
    omega_rad_s: NDArray[np.float64]


def dataset_series(dataset: Dataset) -> list[SeriesInput]:
    """Every interval of a stored dataset, in its order."""
    return [
        SeriesInput(
            label=iv.label,
            t0=iv.t0,
            t_s=repository.unpack_series(iv.t_s),
            omega_rad_s=repository.unpack_series(iv.omega_rad_s),
        )
        for iv in dataset.intervals
    ]
