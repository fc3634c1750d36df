"""Calendar dates in measurement logs: ISO 8601 and the paper's ``dd.mm.yyyy``.

Dates without a UTC offset are read as UTC, dates with one are converted to UTC, so every
moment the ingest hands on is timezone-aware UTC and differences between them are exact.

``d.m.yyyy`` and ``dd.mm.yyyy`` (as the paper writes "1.10.1986") may be followed by an ISO
time of day after a space or ``T`` (``1.10.1986 06:30``); they are rewritten to ISO spelling
and read by the same parser as ISO dates, so both spellings obey one set of rules.
"""

from __future__ import annotations

from collections.abc import Sequence
from datetime import UTC, datetime

import numpy as np
from numpy.typing import NDArray

from spinlab.ingest.diagnostics import BadCell, quote

_EPOCH_UTC = datetime(1970, 1, 1, tzinfo=UTC)
_EPOCH_NAIVE = _EPOCH_UTC.replace(tzinfo=None)
_FIRST_SECOND = (datetime(1, 1, 1) - _EPOCH_NAIVE).total_seconds()
_END_SECOND = (datetime(9999, 12, 31, 23, 59, 59, 999_999) - _EPOCH_NAIVE).total_seconds()

EXPECTED_DATE = (
    "an ISO 8601 date or date-time (1986-10-01, 1986-10-01T06:30:00Z) or dd.mm.yyyy (1.10.1986)"
)


def _iso_spelling(text: str) -> str:
    """``text`` with a leading ``d.m.yyyy`` rewritten as ``yyyy-mm-dd``; other text unchanged."""
    # An ISO date has no '.' before its fraction of a second, so this test is cheap and exact.
    if "." not in text[:3]:
        return text
    day, _, rest = text.partition(".")
    month, dot, rest = rest.partition(".")
    year, tail = rest[:4], rest[4:]
    digits = day + month + year
    if (
        dot
        and 1 <= len(day) <= 2
        and 1 <= len(month) <= 2
        and len(year) == 4
        and digits.isascii()
        and digits.isdigit()
        and (not tail or tail[0] in " T")
    ):
        return f"{year}-{month:0>2}-{day:0>2}{tail}"
    return text


def _as_utc(moment: datetime) -> datetime:
    if moment.tzinfo is None:
        return moment.replace(tzinfo=UTC)
    return moment.astimezone(UTC)


def parse_calendar_time(text: str) -> datetime:
    """The moment written in ``text``, timezone-aware in UTC.

    Raises
    ------
    ValueError
        With a message saying why ``text`` is not an accepted date.
    """
    stripped = text.strip()
    if not stripped:
        raise ValueError("empty date")
    try:
        return _as_utc(datetime.fromisoformat(_iso_spelling(stripped)))
    except (ValueError, OverflowError) as exc:
        raise ValueError(f"{quote(stripped)} is not a valid date ({exc})") from exc


def calendar_column_seconds(cells: Sequence[str]) -> NDArray[np.float64]:
    """Seconds since 1970-01-01T00:00Z of every date in a column.

    The whole column goes through the C-implemented ``fromisoformat`` in one pass (after the
    cheap rewrite of ``dd.mm.yyyy``); only a column holding a bad cell is scanned cell by cell
    to find it.

    Raises
    ------
    BadCell
        For the first cell that is not an accepted date.
    """
    stripped = [cell.strip() for cell in cells]
    try:
        try:
            moments = [datetime.fromisoformat(cell) for cell in stripped]
        except ValueError:
            moments = [datetime.fromisoformat(_iso_spelling(cell)) for cell in stripped]
    except ValueError:
        for index, cell in enumerate(cells):
            try:
                parse_calendar_time(cell)
            except ValueError as exc:
                raise BadCell(index, str(exc), EXPECTED_DATE) from exc
        # Unreachable while the scan and the column pass apply the same parser; kept so that a
        # disagreement cannot turn into a crash.
        raise BadCell(0, "the column could not be read as dates", EXPECTED_DATE) from None
    # Subtracting the epoch is exact and several times faster than datetime.timestamp() or a
    # conversion to datetime64; naive moments are UTC by the rule of this module.
    seconds = [
        (moment - (_EPOCH_NAIVE if moment.tzinfo is None else _EPOCH_UTC)).total_seconds()
        for moment in moments
    ]
    values = np.array(seconds, dtype=np.float64)
    # An offset can push a moment of year 1 or 9999 out of the calendar once it is in UTC.
    outside = (values < _FIRST_SECOND) | (values > _END_SECOND)
    if outside.any():
        index = int(np.argmax(outside))
        raise BadCell(
            index, f"{quote(stripped[index])} lies outside years 1 to 9999 in UTC", EXPECTED_DATE
        )
    return values
