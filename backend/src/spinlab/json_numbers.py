"""Numbers for JSON, which has no NaN or infinity: a missing or failed value is null.

The one encoding of floats that the API, the stored job results and the reports use: a
non-finite value (a failed cell, a quantity that does not exist for these inputs) becomes
``null``, never a string or an error, and numpy scalars become plain floats.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["finite_or_none", "json_floats", "series_json"]


def finite_or_none(value: float | None, scale: float = 1.0) -> float | None:
    """``value / scale`` as a float, or None when it is missing or not finite."""
    if value is None or not math.isfinite(value):
        return None
    v = float(value) / scale
    return v if math.isfinite(v) else None


def series_json(values: ArrayLike, scale: float = 1.0) -> list[float | None]:
    """A flat array in API units (divided by ``scale``); non-finite entries become null."""
    array = np.asarray(values, dtype=np.float64).ravel() / scale
    return [float(v) if math.isfinite(v) else None for v in array.tolist()]


def json_floats(values: Any) -> list[Any]:
    """Nested lists of floats (any array-like) with NaN and infinities as null."""
    if hasattr(values, "tolist"):
        values = values.tolist()
    if isinstance(values, list | tuple):
        return [json_floats(v) if isinstance(v, list | tuple) else _scalar(v) for v in values]
    raise TypeError(f"not an array: {type(values).__name__}")


def _scalar(v: Any) -> Any:
    if isinstance(v, bool) or v is None:
        return v
    if isinstance(v, int | float):
        return finite_or_none(v)
    return v
