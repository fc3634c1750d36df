"""Properties of parse_log over generated input: it never crashes, and it reads back exactly.

Any input ends in a complete, consistent ParsedLog or in ParseError/LimitExceeded, never in
another exception (under ``filterwarnings=error`` a stray NumPy overflow warning would count).
"""

from __future__ import annotations

import itertools
import json
import math
from datetime import UTC, date, datetime, timedelta
from typing import Any

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from spinlab.errors import LimitExceeded, ParseError
from spinlab.ingest import ParsedLog, parse_log

FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
DEG = math.pi / 180.0
DAY = 86_400.0

COLUMN_NAMES = [
    "t_days", "t_s", "date", "omega1_deg_s", "omega1_rad_s", "interval",
    "T_DAYS", " Omega1_Deg_S ", "omega1_rpm", "t_min", "time", "", '"t_s"', "x",
]  # fmt: skip
SEPARATORS = [",", ";", "\t"]
NEWLINES = ["\n", "\r\n", "\r"]


def check_consistent(log: ParsedLog) -> None:
    """The invariants every returned log satisfies, whatever the input was."""
    assert log.format in ("csv", "json")
    assert log.name.strip() == log.name and log.name
    assert log.intervals
    labels = [interval.label for interval in log.intervals]
    assert len(set(labels)) == len(labels) and all(labels)
    previous_line = 0
    for interval in log.intervals:
        n = interval.n_points
        assert n >= 1
        assert interval.t_s.shape == interval.omega_rad_s.shape == (n,)
        assert interval.t_s.dtype == interval.omega_rad_s.dtype == np.float64
        assert interval.t_s[0] == 0.0
        assert np.all(np.diff(interval.t_s) > 0.0)
        assert np.all(np.isfinite(interval.t_s)) and np.all(np.isfinite(interval.omega_rad_s))
        assert math.isfinite(interval.start_offset_s)
        assert interval.t0 is None or interval.t0.utcoffset() == timedelta(0)
        if log.format == "csv":
            assert interval.source_lines is not None and len(interval.source_lines) == n
            assert interval.source_lines[0] > previous_line
            assert all(b > a for a, b in itertools.pairwise(interval.source_lines))
            previous_line = interval.source_lines[-1]
        else:
            assert interval.source_lines is None


def parse_or_reject(data: bytes, **kwargs: Any) -> ParsedLog | None:
    try:
        log = parse_log(data, **kwargs)
    except (ParseError, LimitExceeded) as exc:
        assert exc.detail
        return None
    check_consistent(log)
    return log


@FUZZ
@given(
    data=st.binary(max_size=600),
    filename=st.sampled_from([None, "log.csv", "log.json", "log.bin"]),
)
def test_arbitrary_bytes_never_crash_the_parser(data: bytes, filename: str | None) -> None:
    parse_or_reject(data, filename=filename)


def cells() -> st.SearchStrategy[str]:
    numbers = st.floats(allow_nan=True, allow_infinity=True).map(repr)
    return st.one_of(
        numbers,
        st.integers(-(10**6), 10**6).map(str),
        numbers.map(lambda s: s.replace(".", ",")),
        st.dates().map(date.isoformat),
        st.dates().map(lambda d: f"{d.day}.{d.month}.{d.year}"),
        st.datetimes(timezones=st.none() | st.just(UTC)).map(datetime.isoformat),
        st.sampled_from(["", " ", "nan", "1e400", '"', '""', '"0,5"', "1_0", "0x1", "-"]),
        st.text(max_size=6),
    )


@st.composite
def header_names(draw: st.DrawFn) -> list[str]:
    """Mostly a valid header in any order and letter case, sometimes any mix of names."""
    if draw(st.integers(0, 3)) == 0:
        return draw(st.lists(st.sampled_from(COLUMN_NAMES), min_size=1, max_size=4))
    names = [
        draw(st.sampled_from(["t_days", "t_s", "date"])),
        draw(st.sampled_from(["omega1_deg_s", "omega1_rad_s"])),
    ]
    if draw(st.booleans()):
        names.append("interval")
    names = draw(st.permutations(names))
    return [draw(st.sampled_from([n, n.upper(), f" {n} "])) for n in names]


def typed_cell(draw: st.DrawFn, name: str, row: int, comma: bool) -> str:
    """A cell that fits its column most of the time, and anything once in a while."""
    if draw(st.integers(0, 9)) == 0:
        return draw(cells())
    key = name.strip().lower()
    if key in ("t_days", "t_s"):
        text = repr(row + draw(st.floats(0.0, 0.9)))
    elif key == "date":
        moment = datetime(1986, 10, 1) + timedelta(days=row, hours=draw(st.integers(0, 20)))
        text = draw(st.sampled_from([moment.isoformat(), f"{moment:%d.%m.%Y %H:%M}"]))
    elif key.startswith("omega1"):
        text = repr(draw(st.floats(-1.0, 1.0)))
    elif key == "interval":
        return draw(st.sampled_from(["a", "b", " c ", "a"]))
    else:
        return draw(cells())
    return text.replace(".", ",") if comma and draw(st.booleans()) else text


@st.composite
def plausible_csv(draw: st.DrawFn) -> bytes:
    separator = draw(st.sampled_from(SEPARATORS))
    newline = draw(st.sampled_from(NEWLINES))
    names = draw(header_names())
    n_rows = draw(st.integers(0, 12))
    rows = [[typed_cell(draw, name, i, separator == ";") for name in names] for i in range(n_rows)]
    if rows and draw(st.integers(0, 9)) == 0:  # a ragged row
        rows[draw(st.integers(0, n_rows - 1))].pop()
    lines = [separator.join(names)] + [separator.join(row) for row in rows]
    text = newline.join(lines) + draw(st.sampled_from(["", newline, newline * 3]))
    prefix = draw(st.sampled_from([b"", b"\xef\xbb\xbf"]))
    return prefix + text.encode()


@FUZZ
@given(data=plausible_csv(), threshold=st.sampled_from([0.0, 3.7e-4, math.inf]))
def test_plausible_csv_text_never_crashes_the_parser(data: bytes, threshold: float) -> None:
    parse_or_reject(data, spinup_threshold_rad_s=threshold, max_points=10, max_intervals=8)


json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.floats()
    | st.integers()
    | st.text(max_size=5)
    | st.sampled_from(["1986-10-01", "7.10.1986"]),
    lambda children: (
        st.lists(children, max_size=4)
        | st.dictionaries(
            st.sampled_from(["label", "t0", "t_days", "omega1_deg_s", "name", "intervals", "x"]),
            children,
            max_size=4,
        )
    ),
    max_leaves=20,
)


@st.composite
def plausible_interval(draw: st.DrawFn) -> dict[str, Any]:
    """Mostly a valid interval object, with now and then a wrong length, key or value."""
    t_days = sorted(draw(st.lists(st.floats(-1e3, 1e3), max_size=5, unique=True)))
    n = len(t_days) + draw(st.sampled_from([0, 0, 0, 0, 1, -1]))
    interval: dict[str, Any] = {
        "t_days": t_days,
        "omega1_deg_s": draw(
            st.lists(st.floats(-1.0, 1.0), min_size=max(n, 0), max_size=max(n, 0))
        ),
    }
    for key, values in (
        ("label", ["1", "2", "a", "", None, 3]),
        ("t0", [None, "1986-10-01", "7.10.1986T06:00", "bad", 5, "9999-12-31"]),
    ):
        if draw(st.booleans()):
            interval[key] = draw(st.sampled_from(values))
    if draw(st.integers(0, 9)) == 0:
        interval[draw(st.sampled_from(["x", "t_days", "omega1_deg_s"]))] = draw(json_values)
    return interval


@FUZZ
@given(
    document=st.fixed_dictionaries(
        {"intervals": st.lists(plausible_interval() | json_values, max_size=3)},
        optional={"name": st.sampled_from(["log", " ", None, 4]) | json_values},
    )
)
def test_arbitrary_json_documents_never_crash_the_parser(
    document: dict[str, Any],
) -> None:
    parse_or_reject(json.dumps(document).encode(), max_points=50, max_intervals=3)


@st.composite
def valid_series(draw: st.DrawFn) -> tuple[list[float], list[float]]:
    n = draw(st.integers(1, 30))
    steps = draw(st.lists(st.floats(1e-3, 5.0), min_size=n - 1, max_size=n - 1))
    start = draw(st.floats(-100.0, 100.0))
    times = [start]
    for step in steps:
        times.append(times[-1] + step)
    if len(set(times)) != n:  # rounding swallowed a step; keep the strategy honest
        times = [start + i for i in range(n)]
    omegas = draw(st.lists(st.floats(-1.0, 1.0), min_size=n, max_size=n))
    return times, omegas


@FUZZ
@given(
    series=valid_series(),
    separator=st.sampled_from(SEPARATORS),
    decimal_comma=st.booleans(),
    time_column=st.sampled_from(["t_days", "t_s"]),
    rate_column=st.sampled_from(["omega1_deg_s", "omega1_rad_s"]),
    newline=st.sampled_from(NEWLINES),
)
def test_valid_csv_reads_back_exactly(
    series: tuple[list[float], list[float]],
    separator: str,
    decimal_comma: bool,
    time_column: str,
    rate_column: str,
    newline: str,
) -> None:
    times, omegas = series
    comma = decimal_comma and separator == ";"

    def spell(x: float) -> str:
        return repr(x).replace(".", ",") if comma else repr(x)

    lines = [f"{time_column}{separator}{rate_column}"]
    lines += [f"{spell(t)}{separator}{spell(w)}" for t, w in zip(times, omegas, strict=True)]
    data = (newline.join(lines) + newline).encode()
    log = parse_or_reject(data, spinup_threshold_rad_s=math.inf, max_gap_s=math.inf)
    assert log is not None
    (interval,) = log.intervals
    time_unit = DAY if time_column == "t_days" else 1.0
    rate_unit = DEG if rate_column == "omega1_deg_s" else 1.0
    expected_t = np.array(times) * time_unit
    np.testing.assert_allclose(interval.t_s, expected_t - expected_t[0], rtol=1e-12, atol=1e-9)
    assert interval.start_offset_s == expected_t[0]
    np.testing.assert_allclose(interval.omega_rad_s, np.array(omegas) * rate_unit, rtol=1e-15)
    assert interval.source_lines == list(range(2, len(times) + 2))


@FUZZ
@given(
    n_intervals=st.integers(1, 5),
    day_numbers=st.lists(st.integers(0, 40), min_size=1, max_size=8, unique=True),
    first_day=st.dates(min_value=date(1950, 1, 1), max_value=date(2100, 1, 1)),
)
def test_labelled_date_log_reads_back_every_interval(
    n_intervals: int, day_numbers: list[int], first_day: date
) -> None:
    days = sorted(day_numbers)
    lines = ["interval;date;omega1_deg_s"]
    for k in range(n_intervals):
        lines += [f"run {k};{(first_day + timedelta(days=d)):%d.%m.%Y};0,{400 - d}" for d in days]
    log = parse_or_reject(("\n".join(lines) + "\n").encode())
    assert log is not None
    assert [iv.label for iv in log.intervals] == [f"run {k}" for k in range(n_intervals)]
    for interval in log.intervals:
        start = first_day + timedelta(days=days[0])
        assert interval.t0 == datetime(start.year, start.month, start.day, tzinfo=UTC)
        np.testing.assert_allclose(interval.t_s / DAY, np.array(days) - days[0], rtol=0, atol=1e-9)
