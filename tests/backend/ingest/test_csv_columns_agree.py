"""The CSV reader's whole-column path agrees with a reading of the file line by line.

The reader converts each column in one call, compares neighbouring interval labels at C speed
and strips and checks only the first cell of each run of equal labels. These properties build
logs of valid and damaged rows, read them the slow way here (every cell through the
validators of :mod:`spinlab.ingest.diagnostics`, every label stripped), and require the same
answer: the same intervals, points and lines, or the same first bad line and column.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from spinlab.errors import ParseError
from spinlab.ingest import parse_log
from spinlab.ingest.diagnostics import describe_bad_number, describe_bad_text
from spinlab.ingest.log_model import MAX_LABEL_LENGTH
from spinlab.ingest.segmentation import label_run_starts

AGREE = settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
DEG = math.pi / 180.0
DAY = 86_400.0

BAD_NUMBERS = ["", " ", "nan", "-inf", "1_0", "0x1", "1e", ".", "1.2.3", "abc", "１", "1e999"]
LABEL_NAMES = ["1", "2", "a", "b b", "Интервал 3"]
BAD_LABELS = ["", "  ", "x\x01y", "z" * (MAX_LABEL_LENGTH + 1), "\x85"]


@dataclass(frozen=True)
class Row:
    label: str  # as written in the file
    t_text: str
    omega_text: str
    t_days: float
    omega_deg_s: float


def spelled(value: float, style: int, decimal_comma: bool) -> str:
    """One of several spellings that all read back as ``value``."""
    text = [
        repr(value),
        f"{value:.17e}",
        f" {value!r} ",
        f"+{value!r}" if value >= 0 else repr(value),
    ][style]
    return text.replace(".", ",") if decimal_comma and style % 2 else text


@st.composite
def logs(draw: st.DrawFn) -> tuple[str, str, list[Row]]:
    separator = draw(st.sampled_from([",", ";", "\t"]))
    decimal_comma = separator == ";"
    n = draw(st.integers(1, 25))
    label = draw(st.sampled_from(LABEL_NAMES))
    rows = []
    for i in range(n):
        if draw(st.integers(0, 5)) == 0:
            label = draw(st.sampled_from(LABEL_NAMES))
        pad = draw(st.sampled_from(["", " ", "  ", "\t" if separator != "\t" else ""]))
        written = draw(st.sampled_from([label, pad + label, label + pad]))
        if draw(st.integers(0, 30)) == 0:
            written = draw(st.sampled_from(BAD_LABELS))
        t = i * 0.25 + draw(st.floats(0.0, 0.2))
        omega = draw(st.floats(-1.0, 1.0, allow_nan=False))
        t_text = spelled(t, draw(st.integers(0, 3)), decimal_comma)
        omega_text = spelled(omega, draw(st.integers(0, 3)), decimal_comma)
        if draw(st.integers(0, 25)) == 0:
            t_text = draw(st.sampled_from(BAD_NUMBERS))
        if draw(st.integers(0, 25)) == 0:
            omega_text = draw(st.sampled_from(BAD_NUMBERS))
        if not (written + t_text + omega_text).strip():
            written = label  # a line of blanks only is a blank line, not a row
        rows.append(Row(written, t_text, omega_text, t, omega))
    return separator, draw(st.sampled_from(["\n", "\r\n"])), rows


def first_bad_cell(rows: list[Row], decimal_comma: bool) -> tuple[int, str] | None:
    """Row index and column of the first bad cell, reading row by row, column by column."""
    for i, row in enumerate(rows):
        if describe_bad_text(row.label.strip(), what="label", max_length=MAX_LABEL_LENGTH):
            return i, "interval"
        if describe_bad_number(row.t_text, decimal_comma=decimal_comma):
            return i, "t_days"
        if describe_bad_number(row.omega_text, decimal_comma=decimal_comma):
            return i, "omega1_deg_s"
    return None


@AGREE
@given(log=logs())
def test_whole_columns_agree_with_a_line_by_line_reading(log: tuple[str, str, list[Row]]) -> None:
    separator, newline, rows = log
    decimal_comma = separator == ";"
    lines = [separator.join(["interval", "t_days", "omega1_deg_s"])]
    lines += [separator.join([r.label, r.t_text, r.omega_text]) for r in rows]
    data = (newline.join(lines) + newline).encode()

    labels = [row.label.strip() for row in rows]
    bad = first_bad_cell(rows, decimal_comma)
    starts, repeated = label_run_starts(labels)
    try:
        parsed = parse_log(data, filename="log.csv")
    except ParseError as exc:
        extra = exc.extra
        if bad is not None:
            assert (extra["line"], extra["column"]) == (bad[0] + 2, bad[1]), exc.detail
        else:
            assert repeated is not None, exc.detail
            assert (extra["line"], extra["column"]) == (int(repeated) + 2, "interval")
            assert repr(labels[repeated]) in exc.detail
        return
    assert bad is None and repeated is None
    bounds = [*starts.tolist(), len(rows)]
    assert [iv.label for iv in parsed.intervals] == [labels[i] for i in starts.tolist()]
    for interval, begin, end in zip(parsed.intervals, bounds, bounds[1:], strict=False):
        part = rows[begin:end]
        assert interval.source_lines == list(range(begin + 2, end + 2))
        assert interval.start_offset_s == part[0].t_days * DAY
        assert interval.omega_rad_s.tolist() == [r.omega_deg_s * DEG for r in part]
        assert interval.t_s.tolist() == [r.t_days * DAY - part[0].t_days * DAY for r in part]
