"""The parsed form of a measurement log and the constants of the upload formats.

Everything here is in SI units: times in seconds, rates in rad/s. The parsers convert the
file's units (days, deg/s) once, at the boundary, and nothing downstream sees them again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from datetime import datetime
from typing import Literal

import numpy as np
from numpy.typing import NDArray

SECONDS_PER_DAY = 86_400.0
RAD_PER_DEG = math.pi / 180.0

MEASUREMENT_ACCURACY_DEG_S = 0.005
"""Accuracy of one ω₁ measurement on Salyut-7–Kosmos-1686, §4 of the damping paper."""

DEFAULT_SPINUP_THRESHOLD_RAD_S = 3.0 * math.sqrt(2.0) * MEASUREMENT_ACCURACY_DEG_S * RAD_PER_DEG
"""Rise of |ω₁| between consecutive samples that marks a spin-up (≈ 0.0212 deg/s).

The difference of two independent measurements with standard deviation 0.005 deg/s has
standard deviation √2·0.005 deg/s; a rise of three of those is noise with probability ~0.1 %,
while a free-motion interval only ever decays.
"""

DEFAULT_MAX_GAP_S = 7.0 * SECONDS_PER_DAY
"""Silence between consecutive samples after which a new interval starts (7 days).

The paper re-spun the complex "about once every 7–10 days", so a week without a measurement
probably hides a spin-up whose rise was not sampled; the longest silence inside one of the
paper's free-motion intervals is 6 days (interval 6), which this default keeps together.
"""

DEFAULT_MAX_POINTS = 2_000_000
DEFAULT_MAX_INTERVALS = 10_000

LogFormat = Literal["csv", "json"]

TIME_COLUMNS: dict[str, float | None] = {"t_days": SECONDS_PER_DAY, "t_s": 1.0, "date": None}
"""Accepted time columns and their factor to seconds (``None``: calendar dates)."""

RATE_COLUMNS: dict[str, float] = {"omega1_deg_s": RAD_PER_DEG, "omega1_rad_s": 1.0}
"""Accepted rate columns and their factor to rad/s."""

INTERVAL_COLUMN = "interval"

MAX_LABEL_LENGTH = 100
"""Longest accepted interval label, in characters."""

MAX_NAME_LENGTH = 200
"""Longest accepted log name, in characters (a longer file name is shortened instead)."""


def _read_only(values: NDArray[np.float64]) -> NDArray[np.float64]:
    # A view, so that the caller's own array stays writable.
    view = np.asarray(values, dtype=np.float64).view()
    view.flags.writeable = False
    return view


@dataclass(frozen=True, eq=False)
class ParsedInterval:
    """One free-motion interval of a log, in SI units.

    Attributes
    ----------
    label : str
        The interval's label from the file, or "1", "2", ... for automatically split logs.
    t0 : datetime or None
        Calendar time of the first sample, timezone-aware in UTC (naive dates and datetimes in
        the file are read as UTC); ``None`` when the log has no calendar time.
    t_s : ndarray, shape (n,)
        Seconds since the interval's first sample; ``t_s[0] == 0`` and strictly increasing.
    omega_rad_s : ndarray, shape (n,)
        Measured ω₁ in rad/s.
    source_lines : list of int or None
        1-based line of each point in the CSV file; ``None`` for JSON.
    start_offset_s : float
        Log time of the first sample in seconds: the value of the ``t_days``/``t_s`` column, the
        seconds since the log's first date for a ``date`` column, and ``t_days[0]`` in seconds
        for JSON (0 when the interval's times start at its ``t0``).
    """

    label: str
    t0: datetime | None
    t_s: NDArray[np.float64]
    omega_rad_s: NDArray[np.float64]
    source_lines: list[int] | None
    start_offset_s: float

    def __post_init__(self) -> None:
        # Frozen dataclasses forbid assignment; the arrays are swapped for read-only views.
        object.__setattr__(self, "t_s", _read_only(self.t_s))
        object.__setattr__(self, "omega_rad_s", _read_only(self.omega_rad_s))

    @property
    def n_points(self) -> int:
        return int(self.t_s.shape[0])


@dataclass(frozen=True, eq=False)
class ParsedLog:
    """A whole measurement log: its name, the format it came in and its intervals in order."""

    name: str
    format: LogFormat
    intervals: list[ParsedInterval]

    @property
    def n_points(self) -> int:
        return sum(interval.n_points for interval in self.intervals)
