"""Reading CSV measurement logs; the format is described in :mod:`spinlab.ingest`.

The reader never builds a Python object per row when the file is well formed: lines are split
once, the cells of all rows are joined into one flat list, and each column is a slice of it
converted to floats by NumPy in one call. Errors are located afterwards, by scanning only the
column that failed.
"""

from __future__ import annotations

import csv
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from spinlab.errors import LimitExceeded, ParseError
from spinlab.ingest.calendar_dates import calendar_column_seconds, parse_calendar_time
from spinlab.ingest.diagnostics import (
    BadCell,
    describe_bad_number,
    first_bad_text,
    numeric_column,
    parse_error,
    quote,
)
from spinlab.ingest.log_model import (
    INTERVAL_COLUMN,
    MAX_LABEL_LENGTH,
    RAD_PER_DEG,
    RATE_COLUMNS,
    TIME_COLUMNS,
    ParsedInterval,
    ParsedLog,
)
from spinlab.ingest.segmentation import (
    change_points,
    first_unordered_sample,
    free_motion_starts,
    interval_bounds,
    label_run_starts,
    times_since_interval_start,
)

_SEPARATOR_NAMES = {"\t": "tab", ";": "';'", ",": "','"}
_EXPECTED_HEADER = (
    "a header row naming one time column (t_days, t_s or date), one rate column "
    "(omega1_deg_s or omega1_rad_s) and optionally an interval column, e.g. t_days,omega1_deg_s"
)
_EXPECTED_TIME_COLUMN = "one time column: t_days (days), t_s (seconds) or date (calendar date)"
_EXPECTED_RATE_COLUMN = "one rate column: omega1_deg_s (deg/s) or omega1_rad_s (rad/s)"
_EXPECTED_LABEL = (
    f"a non-empty interval label of at most {MAX_LABEL_LENGTH} characters, "
    "without control characters"
)


_LabelRuns = tuple[NDArray[np.intp], list[str]]
"""Where each run of equal cells of the interval column starts, and its stripped label."""


@dataclass(frozen=True)
class _Header:
    line: int
    names: list[str]  # as written (stripped), for messages
    time: int
    rate: int
    interval: int | None

    @property
    def width(self) -> int:
        return len(self.names)

    @property
    def time_key(self) -> str:
        return self.names[self.time].lower()

    @property
    def rate_key(self) -> str:
        return self.names[self.rate].lower()


def parse_csv(
    text: str,
    *,
    name: str,
    spinup_threshold_rad_s: float,
    max_gap_s: float,
    max_points: int,
    max_intervals: int,
) -> ParsedLog:
    """Parse the decoded text of a CSV log into intervals in SI units.

    Raises
    ------
    ParseError
        For anything that does not follow the format, naming ``line`` and ``column``.
    LimitExceeded
        When the log has more than ``max_points`` rows or ``max_intervals`` intervals.
    """
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    # The header is the first line that is not blank, found without splitting the file.
    first_visible = len(text) - len(text.lstrip())
    if first_visible == len(text):
        raise parse_error("the file is empty", expected=_EXPECTED_HEADER, line=1)
    header_start = text.rfind("\n", 0, first_visible) + 1
    header_end = text.find("\n", header_start)
    if header_end == -1:
        header_end = len(text)
    header_text = text[header_start:header_end]
    separator = _detect_separator(header_text)
    header_line = text.count("\n", 0, header_start) + 1
    header = _read_header(
        _split_row(header_text, separator, '"' in header_text, header_line), header_line
    )

    # The data rows, without the blank lines at the end.
    rest = text[header_end + 1 :]
    content_end = len(rest.rstrip())
    if content_end == 0:
        raise _no_rows(header_line)
    cut = rest.find("\n", content_end)
    body = rest if cut == -1 else rest[:cut]
    cells, line_numbers = _cells(body, header_line + 1, separator, '"' in body, header.width)
    n_rows = int(line_numbers.shape[0])
    if n_rows == 0:  # defensive: the last line is never blank here
        raise _no_rows(header_line)
    if n_rows > max_points:
        raise LimitExceeded(
            f"the log has {n_rows} data rows, more than the limit of {max_points} points",
            limit="max_points",
            maximum=max_points,
            actual=n_rows,
        )
    return _build_log(
        name,
        header,
        cells,
        line_numbers,
        decimal_comma=separator == ";",
        spinup_threshold_rad_s=spinup_threshold_rad_s,
        max_gap_s=max_gap_s,
        max_intervals=max_intervals,
    )


def _no_rows(header_line: int) -> ParseError:
    return parse_error(
        "the file has a header but no data rows",
        expected="at least one data row after the header",
        line=header_line + 1,
    )


def _detect_separator(header_text: str) -> str:
    # Header names hold no separator characters, so the header shows which one the file uses;
    # tab and ';' outrank ',' because their files may carry decimal commas in the data rows.
    for separator in ("\t", ";", ","):
        if separator in header_text:
            return separator
    return ","


def _split_row(text: str, separator: str, quoted: bool, line: int) -> list[str]:
    if not quoted:
        return text.split(separator)
    try:
        return next(csv.reader((text,), delimiter=separator, skipinitialspace=True, strict=True))
    except csv.Error as exc:
        raise parse_error(
            f"line {line}: malformed quoting ({exc})",
            expected='fields either unquoted or wholly enclosed in double quotes ("...")',
            line=line,
        ) from exc


def _read_header(cells: list[str], line: int) -> _Header:
    names = [cell.strip() for cell in cells]
    keys = [name.lower() for name in names]
    if all(describe_bad_number(key, decimal_comma=True) is None for key in keys):
        raise parse_error(
            f"line {line} holds numbers, not column names: the file has no header row",
            expected=_EXPECTED_HEADER,
            line=line,
        )
    seen: set[str] = set()
    for position, (name, key) in enumerate(zip(names, keys, strict=True), start=1):
        if not key:
            raise parse_error(
                f"column {position} of the header has no name",
                expected=_EXPECTED_HEADER,
                line=line,
                column=name,
            )
        if key in seen:
            raise parse_error(
                f"column {quote(name)} appears twice in the header",
                expected="each column once",
                line=line,
                column=name,
            )
        seen.add(key)
        if key in TIME_COLUMNS or key in RATE_COLUMNS or key == INTERVAL_COLUMN:
            continue
        if key.startswith("omega"):
            detail = f"column {quote(name)} has an unknown unit or axis"
            expected = f"{_EXPECTED_RATE_COLUMN}; rates in other units must be converted"
        elif key.startswith("t_") or key in ("t", "time", "datetime", "timestamp"):
            detail = f"column {quote(name)} has an unknown time unit"
            expected = _EXPECTED_TIME_COLUMN
        else:
            detail = f"unknown column {quote(name)}"
            expected = _EXPECTED_HEADER
        raise parse_error(detail, expected=expected, line=line, column=name)

    time = _only_one(names, keys, TIME_COLUMNS, "time", _EXPECTED_TIME_COLUMN, line)
    rate = _only_one(names, keys, RATE_COLUMNS, "rate", _EXPECTED_RATE_COLUMN, line)
    interval = keys.index(INTERVAL_COLUMN) if INTERVAL_COLUMN in keys else None
    return _Header(line=line, names=names, time=time, rate=rate, interval=interval)


def _only_one(
    names: list[str],
    keys: list[str],
    accepted: Mapping[str, object],
    kind: str,
    expected: str,
    line: int,
) -> int:
    present = [i for i, key in enumerate(keys) if key in accepted]
    if not present:
        raise parse_error(f"the header has no {kind} column", expected=expected, line=line)
    if len(present) > 1:
        both = " and ".join(quote(names[i]) for i in present)
        raise parse_error(
            f"the header has more than one {kind} column: {both}",
            expected=expected,
            line=line,
            column=names[present[1]],
        )
    return present[0]


def _cells(
    text: str, first_line: int, separator: str, quoted: bool, width: int
) -> tuple[list[str], NDArray[np.int64]]:
    """All cells of the data rows (``text``, their lines) as one flat row-major list, and each
    row's line number."""
    positions: list[int] | None = None
    if quoted:
        flat, positions = _quoted_cells(text.split("\n"), first_line, separator, width)
        return flat, np.asarray(positions, dtype=np.int64) + first_line
    else:
        joined = text
        counts = _separators_per_line(joined, separator)
        n_lines = int(counts.shape[0])
        mismatched = np.flatnonzero(counts != width - 1)
        if mismatched.shape[0]:
            body = text.split("\n")
            for i in mismatched.tolist():
                if body[i].strip():
                    raise _ragged(first_line + i, int(counts[i]) + 1, width, separator)
            # Only blank lines differ: drop them, keeping every other line's number.
            keep = np.ones(len(body), dtype=bool)
            keep[mismatched] = False
            positions = np.flatnonzero(keep).tolist()
            joined = "\n".join([body[i] for i in positions])
        flat = joined.replace("\n", separator).split(separator)
    if positions is None:
        line_numbers = np.arange(first_line, first_line + n_lines, dtype=np.int64)
    else:
        line_numbers = np.asarray(positions, dtype=np.int64) + first_line
    return flat, line_numbers


def _separators_per_line(joined: str, separator: str) -> NDArray[np.int64]:
    """How many separators each ``\\n``-delimited line of ``joined`` holds, counted by NumPy.

    In UTF-8 the bytes of ``\\n``, tab, ',' and ';' never occur inside a multi-byte character,
    so counting bytes counts characters.
    """
    raw = np.frombuffer(joined.encode(), dtype=np.uint8)
    separators = np.flatnonzero(raw == ord(separator))
    line_ends = np.append(np.flatnonzero(raw == ord("\n")), raw.shape[0])
    # Separators before each line's end, then per line.
    before_end = np.searchsorted(separators, line_ends)
    return np.diff(before_end, prepend=0).astype(np.int64)


def _quoted_cells(
    body: list[str], first_line: int, separator: str, width: int
) -> tuple[list[str], list[int]]:
    # One reader over all lines; a quoted field running into the next line shows as a jump of
    # the reader's line counter and is rejected, so that every row stays one line.
    reader = csv.reader(body, delimiter=separator, skipinitialspace=True, strict=True)
    flat: list[str] = []
    positions: list[int] = []
    consumed = 0
    try:
        for row in reader:
            if reader.line_num != consumed + 1:
                raise _unclosed_quote(first_line + consumed)
            position = consumed
            consumed = reader.line_num
            if not body[position].strip():
                continue
            if len(row) != width:
                raise _ragged(first_line + position, len(row), width, separator)
            flat.extend(row)
            positions.append(position)
    except csv.Error as exc:
        line = first_line + consumed  # the line where the failing row began
        if reader.line_num > consumed + 1:
            raise _unclosed_quote(line) from exc
        raise parse_error(
            f"line {line}: malformed quoting ({exc})",
            expected='fields either unquoted or wholly enclosed in double quotes ("...")',
            line=line,
        ) from exc
    return flat, positions


def _unclosed_quote(line: int) -> ParseError:
    return parse_error(
        f"line {line}: a quoted field is not closed on its line",
        expected="every quoted field closed on the line where it opens",
        line=line,
    )


def _ragged(line: int, found: int, width: int, separator: str) -> ParseError:
    name = _SEPARATOR_NAMES[separator]
    detail = f"line {line} has {found} fields, the header has {width} (separator {name})"
    if separator == "," and found > width:
        detail += "; decimal commas need ';' as the separator"
    return parse_error(detail, expected=f"{width} fields separated by {name}", line=line)


def _build_log(
    name: str,
    header: _Header,
    cells: list[str],
    line_numbers: NDArray[np.int64],
    *,
    decimal_comma: bool,
    spinup_threshold_rad_s: float,
    max_gap_s: float,
    max_intervals: int,
) -> ParsedLog:
    time_cells = cells[header.time :: header.width]
    t, omega, runs = _read_columns(header, cells, line_numbers, decimal_comma=decimal_comma)
    labels: list[str] | None = None
    if runs is None:
        starts = free_motion_starts(
            t, omega, spinup_threshold_rad_s=spinup_threshold_rad_s, max_gap_s=max_gap_s
        )
    else:
        # Runs of equal cells that strip to the same label are one interval.
        run_starts, run_labels = runs
        merged, repeated = label_run_starts(run_labels)
        starts = run_starts[merged]
        labels = [run_labels[k] for k in merged.tolist()]
        if repeated is not None:
            line = int(line_numbers[run_starts[repeated]])
            raise parse_error(
                f"line {line}: the rows of interval {quote(run_labels[repeated])} are not "
                "contiguous (the label appears again after another interval)",
                expected="the rows of each interval together, intervals one after another",
                line=line,
                column=header.names[header.interval or 0],
            )
    if starts.shape[0] > max_intervals:
        raise LimitExceeded(
            f"the log splits into {starts.shape[0]} intervals, more than the limit of "
            f"{max_intervals}",
            limit="max_intervals",
            maximum=max_intervals,
            actual=int(starts.shape[0]),
        )
    relative = times_since_interval_start(t, starts)
    overflow = np.flatnonzero(~np.isfinite(relative))
    if overflow.shape[0]:
        line = int(line_numbers[overflow[0]])
        raise parse_error(
            f"line {line}: the interval spans more time than a double can hold",
            expected="times of a physically meaningful range",
            line=line,
            column=header.names[header.time],
        )
    # Checked on the times handed on, so that a step lost to rounding counts as a repeat.
    unordered = first_unordered_sample(relative, starts)
    if unordered is not None:
        index, step = unordered
        line = int(line_numbers[index])
        if step < 0.0:
            problem = "is earlier than"
        elif t[index] == t[index - 1]:
            problem = "repeats the time of"
        else:
            problem = "cannot be told apart (in double precision) from the time of"
        raise parse_error(
            f"line {line}, column {quote(header.names[header.time])}: the time {problem} the "
            f"previous row (line {int(line_numbers[index - 1])}) of the same interval",
            expected="strictly increasing times inside an interval",
            line=line,
            column=header.names[header.time],
        )
    return ParsedLog(
        name=name,
        format="csv",
        intervals=_intervals(header, time_cells, t, relative, omega, labels, starts, line_numbers),
    )


def _read_columns(
    header: _Header, cells: list[str], line_numbers: NDArray[np.int64], *, decimal_comma: bool
) -> tuple[NDArray[np.float64], NDArray[np.float64], _LabelRuns | None]:
    """Times (s, or s since the epoch for dates) and rates (rad/s) of all rows, and the runs of
    equal cells of the interval column."""
    width = header.width
    failures: list[tuple[BadCell, int]] = []
    t = omega = np.zeros(0)
    try:
        time_factor = TIME_COLUMNS[header.time_key]
        time_cells = cells[header.time :: width]
        if time_factor is None:
            t = calendar_column_seconds(time_cells)
        else:
            t = numeric_column(time_cells, decimal_comma=decimal_comma, scale=time_factor)
    except BadCell as exc:
        failures.append((exc, header.time))
    try:
        omega = numeric_column(
            cells[header.rate :: width],
            decimal_comma=decimal_comma,
            scale=RATE_COLUMNS[header.rate_key],
            shown_as=(1.0 / RAD_PER_DEG, "deg/s"),
        )
    except BadCell as exc:
        failures.append((exc, header.rate))
    runs: _LabelRuns | None = None
    if header.interval is not None:
        # Only the first cell of each run of equal cells is stripped and checked: the others
        # are the same text, and the first bad row of a column is always such a first cell.
        label_cells = cells[header.interval :: width]
        run_starts = change_points(label_cells)
        labels = [label_cells[i].strip() for i in run_starts.tolist()]
        bad_label = first_bad_text(labels, what="interval label", max_length=MAX_LABEL_LENGTH)
        if bad_label is not None:
            index, reason = bad_label
            failure = BadCell(int(run_starts[index]), reason, _EXPECTED_LABEL)
            failures.append((failure, header.interval))
        runs = (run_starts, labels)
    if failures:
        # Report the bad cell nearest the top of the file, as a reader scanning it would.
        first, column = min(failures, key=lambda failure: (failure[0].index, failure[1]))
        line = int(line_numbers[first.index])
        raise parse_error(
            f"line {line}, column {quote(header.names[column])}: {first.reason}",
            expected=first.expected,
            line=line,
            column=header.names[column],
        )
    return t, omega, runs


def _intervals(
    header: _Header,
    time_cells: Sequence[str],
    t: NDArray[np.float64],
    relative: NDArray[np.float64],
    omega: NDArray[np.float64],
    labels: list[str] | None,
    starts: NDArray[np.intp],
    line_numbers: NDArray[np.int64],
) -> list[ParsedInterval]:
    """The intervals beginning at ``starts``, labelled ``labels`` (one per interval) or 1, 2, …"""
    dated = TIME_COLUMNS[header.time_key] is None
    # Calendar times become log time relative to the first row, like a t_s column would be.
    origin = float(t[0]) if dated else 0.0
    intervals = []
    for number, (begin, end) in enumerate(interval_bounds(starts, t.shape[0]), start=1):
        intervals.append(
            ParsedInterval(
                label=labels[number - 1] if labels is not None else str(number),
                t0=parse_calendar_time(time_cells[begin]) if dated else None,
                t_s=relative[begin:end].copy(),
                omega_rad_s=omega[begin:end].copy(),
                source_lines=line_numbers[begin:end].tolist(),
                start_offset_s=float(t[begin]) - origin,
            )
        )
    return intervals
