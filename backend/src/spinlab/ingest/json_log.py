"""Reading JSON measurement logs; the format is described in :mod:`spinlab.ingest`.

Errors name the offending value by its path in the document, e.g. ``intervals[2].t_days[5]``;
``$`` is the document itself.
"""

from __future__ import annotations

import json
import math
from datetime import datetime, timedelta
from typing import Any

import numpy as np
from numpy.typing import NDArray

from spinlab.errors import LimitExceeded, ParseError
from spinlab.ingest.calendar_dates import EXPECTED_DATE, parse_calendar_time
from spinlab.ingest.diagnostics import describe_bad_text, parse_error, quote
from spinlab.ingest.log_model import (
    MAX_LABEL_LENGTH,
    MAX_NAME_LENGTH,
    RAD_PER_DEG,
    SECONDS_PER_DAY,
    ParsedInterval,
    ParsedLog,
)

_DOCUMENT_KEYS = ("name", "intervals")
_INTERVAL_KEYS = ("label", "t0", "t_days", "omega1_deg_s")
_EXPECTED_DOCUMENT = (
    '{"name": str, "intervals": [{"label": str, "t0": ISO date or null, '
    '"t_days": [numbers], "omega1_deg_s": [numbers]}, ...]}'
)
_EXPECTED_INTERVAL = (
    '{"label": str, "t0": ISO date or null, "t_days": [numbers], "omega1_deg_s": [numbers]}'
)
_EXPECTED_NUMBER = "a finite JSON number"


class _Object(dict[str, Any]):
    """A decoded JSON object that remembers the keys it saw more than once."""

    duplicates: tuple[str, ...] = ()


def _object_from_pairs(pairs: list[tuple[str, Any]]) -> _Object:
    obj = _Object(pairs)
    if len(obj) != len(pairs):
        seen: set[str] = set()
        duplicates = []
        for key, _ in pairs:
            if key in seen:
                duplicates.append(key)
            seen.add(key)
        obj.duplicates = tuple(duplicates)
    return obj


def parse_json(
    text: str, *, name: str | None, fallback_name: str, max_points: int, max_intervals: int
) -> ParsedLog:
    """Parse the decoded text of a JSON log into intervals in SI units.

    ``name`` (when given) overrides the document's ``name``; ``fallback_name`` is used when
    neither is given.

    Raises
    ------
    ParseError
        For invalid JSON (``line`` and ``column`` from the decoder) or a document that does not
        follow the format (``field`` names the value).
    LimitExceeded
        When the document has more than ``max_points`` points or ``max_intervals`` intervals.
    """
    try:
        document = json.loads(text, object_pairs_hook=_object_from_pairs)
    except json.JSONDecodeError as exc:
        raise parse_error(
            f"invalid JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}",
            expected=_EXPECTED_DOCUMENT,
            line=exc.lineno,
            column=exc.colno,
        ) from exc
    except RecursionError as exc:
        raise parse_error(
            "the JSON document is nested too deeply", expected=_EXPECTED_DOCUMENT
        ) from exc
    except ValueError as exc:  # e.g. an integer literal beyond Python's digit limit
        raise parse_error(f"invalid JSON: {exc}", expected=_EXPECTED_DOCUMENT) from exc

    _check_keys(document, "$", _DOCUMENT_KEYS, _EXPECTED_DOCUMENT)
    log_name = document.get("name")
    if log_name is not None and not isinstance(log_name, str):
        raise _wrong_type("name", "a string", log_name)
    if log_name is not None and log_name.strip():
        reason = describe_bad_text(log_name.strip(), what="name", max_length=MAX_NAME_LENGTH)
        if reason is not None:
            raise parse_error(
                f"name: {reason}",
                expected=f"a name of at most {MAX_NAME_LENGTH} characters, "
                "without control characters",
                field="name",
            )
    raw_intervals = document.get("intervals")
    if raw_intervals is None:
        raise parse_error(
            "the document has no 'intervals'", expected=_EXPECTED_DOCUMENT, field="intervals"
        )
    if not isinstance(raw_intervals, list):
        raise _wrong_type("intervals", "a list of interval objects", raw_intervals)
    if not raw_intervals:
        raise parse_error(
            "the log has no intervals", expected="at least one interval", field="intervals"
        )
    if len(raw_intervals) > max_intervals:
        raise LimitExceeded(
            f"the log has {len(raw_intervals)} intervals, more than the limit of {max_intervals}",
            limit="max_intervals",
            maximum=max_intervals,
            actual=len(raw_intervals),
        )

    columns = [_interval_columns(raw, f"intervals[{k}]") for k, raw in enumerate(raw_intervals)]
    n_points = sum(len(t_days) for t_days, _ in columns)
    if n_points > max_points:
        raise LimitExceeded(
            f"the log has {n_points} points, more than the limit of {max_points}",
            limit="max_points",
            maximum=max_points,
            actual=n_points,
        )
    intervals = []
    seen_labels: dict[str, int] = {}
    for k, (raw, (t_days, omega)) in enumerate(zip(raw_intervals, columns, strict=True)):
        interval = _interval(raw, t_days, omega, f"intervals[{k}]", default_label=str(k + 1))
        if interval.label in seen_labels:
            raise parse_error(
                f"intervals[{k}] repeats the label {quote(interval.label)} of "
                f"intervals[{seen_labels[interval.label]}]",
                expected="a distinct label for every interval",
                field=f"intervals[{k}].label",
            )
        seen_labels[interval.label] = k
        intervals.append(interval)
    chosen = name if name is not None else log_name.strip() if log_name else None
    return ParsedLog(name=chosen or fallback_name, format="json", intervals=intervals)


def _check_keys(obj: Any, path: str, accepted: tuple[str, ...], expected: str) -> None:
    if not isinstance(obj, dict):
        where = "the document" if path == "$" else path
        raise parse_error(
            f"{where} must be a JSON object, not {_json_type(obj)}", expected=expected, field=path
        )
    prefix = "" if path == "$" else f"{path}."
    for key in getattr(obj, "duplicates", ()):
        raise parse_error(
            f"key {quote(key)} appears twice in {'the document' if path == '$' else path}",
            expected="each key once",
            field=f"{prefix}{key}",
        )
    for key in obj:
        if key not in accepted:
            hint = ""
            if key in ("t_s", "omega1_rad_s", "date"):
                hint = "; the JSON format takes t_days (relative to t0) and omega1_deg_s"
            raise parse_error(
                f"unknown key {quote(key)}{hint}",
                expected="keys " + ", ".join(accepted),
                field=f"{prefix}{key}",
            )


def _interval_columns(raw: Any, path: str) -> tuple[list[Any], list[Any]]:
    _check_keys(raw, path, _INTERVAL_KEYS, _EXPECTED_INTERVAL)
    lists = []
    for key in ("t_days", "omega1_deg_s"):
        value = raw.get(key)
        if value is None:
            raise parse_error(
                f"{path} has no {key!r}", expected="a list of numbers", field=f"{path}.{key}"
            )
        if not isinstance(value, list):
            raise _wrong_type(f"{path}.{key}", "a list of numbers", value)
        lists.append(value)
    t_days, omega = lists
    if not t_days:
        raise parse_error(
            f"{path} has no points", expected="at least one point", field=f"{path}.t_days"
        )
    if len(omega) != len(t_days):
        raise parse_error(
            f"{path}.omega1_deg_s: {len(omega)} values of ω₁ for {len(t_days)} times",
            expected="as many rates as times",
            field=f"{path}.omega1_deg_s",
        )
    return t_days, omega


def _interval(
    raw: dict[str, Any], t_days: list[Any], omega: list[Any], path: str, *, default_label: str
) -> ParsedInterval:
    label = raw.get("label")
    if label is None:
        label = default_label
    if not isinstance(label, str):
        raise _wrong_type(f"{path}.label", "a string", label)
    label = label.strip()
    reason = describe_bad_text(label, what="label", max_length=MAX_LABEL_LENGTH)
    if reason is not None:
        raise parse_error(
            f"{path}.label: {reason}",
            expected=f"a non-empty label of at most {MAX_LABEL_LENGTH} characters, "
            "without control characters",
            field=f"{path}.label",
        )
    t0: datetime | None = None
    raw_t0 = raw.get("t0")
    if raw_t0 is not None:
        if not isinstance(raw_t0, str):
            raise _wrong_type(f"{path}.t0", EXPECTED_DATE + " or null", raw_t0)
        try:
            t0 = parse_calendar_time(raw_t0)
        except ValueError as exc:
            raise parse_error(
                f"{path}.t0: {exc}", expected=EXPECTED_DATE + " or null", field=f"{path}.t0"
            ) from exc

    times_s = _numbers(t_days, f"{path}.t_days", SECONDS_PER_DAY)
    rates = _numbers(omega, f"{path}.omega1_deg_s", RAD_PER_DEG)
    with np.errstate(over="ignore", invalid="ignore"):
        t_s = times_s - times_s[0]
        step = np.diff(t_s)
    if not np.isfinite(t_s).all():
        raise parse_error(
            f"{path}.t_days spans more time than a double can hold",
            expected="times of a physically meaningful range",
            field=f"{path}.t_days",
        )
    # Checked on the times handed on, so that a step lost to rounding counts as a repeat.
    unordered = np.flatnonzero(step <= 0.0)
    if unordered.shape[0]:
        i = int(unordered[0]) + 1
        if step[i - 1] < 0.0:
            problem = "is earlier than"
        elif times_s[i] == times_s[i - 1]:
            problem = "repeats"
        else:
            problem = "cannot be told apart (in double precision) from"
        raise parse_error(
            f"{path}.t_days[{i}] {problem} the previous time",
            expected="strictly increasing times inside an interval",
            field=f"{path}.t_days[{i}]",
        )
    start_offset_s = float(times_s[0])
    if t0 is not None and start_offset_s != 0.0:
        # t_days count from t0; the interval's own clock starts at its first sample.
        try:
            t0 = t0 + timedelta(seconds=start_offset_s)
        except OverflowError as exc:
            raise parse_error(
                f"{path}.t_days[0] puts the first sample outside the calendar",
                expected="times that, added to t0, give a date between years 1 and 9999",
                field=f"{path}.t_days[0]",
            ) from exc
    return ParsedInterval(
        label=label,
        t0=t0,
        t_s=t_s,
        omega_rad_s=rates,
        source_lines=None,
        start_offset_s=start_offset_s,
    )


def _numbers(values: list[Any], path: str, scale: float) -> NDArray[np.float64]:
    """``values`` times ``scale`` as floats, after checking each is a finite JSON number."""
    array: NDArray[np.float64] | None = None
    # bool is a subclass of int, but true/false are not measurements.
    if set(map(type, values)) <= {int, float}:
        try:
            with np.errstate(over="ignore", invalid="ignore"):
                array = np.array(values, dtype=np.float64) * scale
        except OverflowError:
            array = None
    if array is not None and np.isfinite(array).all():
        return array
    for i, value in enumerate(values):
        if type(value) not in (int, float):
            raise _wrong_type(f"{path}[{i}]", _EXPECTED_NUMBER, value)
        try:
            finite = np.isfinite(float(value) * scale)
        except OverflowError:
            finite = False
        if not finite:
            if isinstance(value, float) and not math.isfinite(value):
                reason = "NaN and infinite values are not allowed"
            else:
                reason = "the value is beyond the range of double precision"
            raise parse_error(
                f"{path}[{i}]: {reason}", expected=_EXPECTED_NUMBER, field=f"{path}[{i}]"
            )
    raise parse_error(f"{path}: not a list of numbers", expected=_EXPECTED_NUMBER, field=path)


def _wrong_type(path: str, expected: str, value: Any) -> ParseError:
    return parse_error(
        f"{path} must be {expected}, not {_json_type(value)}", expected=expected, field=path
    )


def _json_type(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, int | float):
        return "a number"
    if isinstance(value, str):
        return f"the string {quote(value)}"
    if isinstance(value, list):
        return "a list"
    return "an object"
