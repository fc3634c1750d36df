"""Rejected CSV logs: each error names the line and column and says what was expected."""

from __future__ import annotations

import math
from typing import Any

import pytest

from spinlab.errors import ParseError
from spinlab.ingest import parse_log


def error_of(text: str | bytes, **kwargs: Any) -> ParseError:
    data = text if isinstance(text, bytes) else text.encode()
    with pytest.raises(ParseError) as info:
        parse_log(data, **kwargs)
    assert info.value.status == 422
    assert info.value.extra["expected"]
    return info.value


def test_non_numeric_rate_names_line_and_column() -> None:
    error = error_of("t_days,omega1_deg_s\n0,0.42\n1,fast\n2,0.30\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "omega1_deg_s")
    assert "'fast' is not a number" in error.detail
    assert "decimal number" in error.extra["expected"]


def test_non_numeric_time_names_the_header_as_written() -> None:
    error = error_of("T_Days,omega1_deg_s\n0,0.42\n1 d,0.35\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "T_Days")


def test_the_earliest_bad_cell_is_reported() -> None:
    error = error_of("t_days,omega1_deg_s\n0,0.42\n1,x\ny,0.30\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "omega1_deg_s")


def test_empty_cell_is_reported() -> None:
    error = error_of("t_days,omega1_deg_s\n0,0.42\n1,\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "omega1_deg_s")
    assert "empty value" in error.detail


@pytest.mark.parametrize("value", ["nan", "NaN", "inf", "-Infinity"])
def test_nan_and_infinity_are_rejected(value: str) -> None:
    error = error_of(f"t_days,omega1_deg_s\n0,0.42\n1,{value}\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "omega1_deg_s")
    assert "NaN and infinite values are not allowed" in error.detail


def test_overflowing_number_is_rejected() -> None:
    error = error_of("t_days,omega1_deg_s\n0,0.42\n1e999,0.35\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "t_days")
    assert "range" in error.detail


def test_number_overflowing_only_after_unit_conversion_is_rejected() -> None:
    error = error_of("t_days,omega1_deg_s\n0,0.42\n1e305,0.35\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "t_days")
    assert "unit conversion" in error.detail


@pytest.mark.parametrize("value", ["1_000", "٣", "0x10"])
def test_python_only_number_spellings_are_rejected(value: str) -> None:
    error = error_of(f"t_s,omega1_deg_s\n0,0.42\n{value},0.35\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "t_s")


def test_decimal_comma_in_a_tab_separated_file_is_explained() -> None:
    error = error_of("t_days\tomega1_deg_s\n0\t0,42\n")
    assert (error.extra["line"], error.extra["column"]) == (2, "omega1_deg_s")
    assert "decimal comma" in error.detail


def test_decimal_comma_in_a_comma_separated_file_is_a_ragged_row() -> None:
    error = error_of("t_days,omega1_deg_s\n0,0,42\n")
    assert error.extra["line"] == 2
    assert "3 fields" in error.detail and "';'" in error.detail
    assert error.extra["expected"] == "2 fields separated by ','"


@pytest.mark.parametrize(
    ("text", "line"),
    [
        ("t_days;omega1_deg_s\n0;0,42\n1;0,35;7\n", 3),
        ("t_days;omega1_deg_s\n0;0,42\n1\n", 3),
        ('t_days,omega1_deg_s\n"0","0.42"\n"1","0.35",""\n', 3),
    ],
    ids=["too many", "too few", "quoted"],
)
def test_ragged_rows_name_their_line(text: str, line: int) -> None:
    assert error_of(text).extra["line"] == line


def test_missing_time_column() -> None:
    error = error_of("omega1_deg_s\n0.42\n")
    assert error.extra["line"] == 1
    assert "no time column" in error.detail
    assert "t_days" in error.extra["expected"] and "date" in error.extra["expected"]


def test_missing_rate_column() -> None:
    error = error_of("t_days,interval\n0,a\n")
    assert error.extra["line"] == 1
    assert "no rate column" in error.detail
    assert "omega1_deg_s" in error.extra["expected"]


def test_unknown_column() -> None:
    error = error_of("t_days,omega1_deg_s,temperature\n0,0.42,20\n")
    assert (error.extra["line"], error.extra["column"]) == (1, "temperature")
    assert "unknown column" in error.detail


def test_unknown_rate_unit_lists_the_accepted_units() -> None:
    error = error_of("t_days,omega1_rpm\n0,0.07\n")
    assert (error.extra["line"], error.extra["column"]) == (1, "omega1_rpm")
    assert "unknown unit" in error.detail
    expected = error.extra["expected"]
    assert "omega1_deg_s" in expected and "omega1_rad_s" in expected


def test_unknown_time_unit_lists_the_accepted_time_columns() -> None:
    error = error_of("t_min,omega1_deg_s\n0,0.42\n")
    assert (error.extra["line"], error.extra["column"]) == (1, "t_min")
    expected = error.extra["expected"]
    assert "t_days" in expected and "t_s" in expected and "date" in expected


def test_both_t_days_and_t_s_are_rejected() -> None:
    error = error_of("t_days,t_s,omega1_deg_s\n0,0,0.42\n")
    assert (error.extra["line"], error.extra["column"]) == (1, "t_s")
    assert "more than one time column" in error.detail


def test_date_and_t_days_together_are_rejected() -> None:
    error = error_of("date,t_days,omega1_deg_s\n1986-10-01,0,0.42\n")
    assert error.extra["column"] == "t_days"


def test_two_rate_columns_are_rejected() -> None:
    error = error_of("t_days,omega1_deg_s,omega1_rad_s\n0,0.42,0.0073\n")
    assert (error.extra["line"], error.extra["column"]) == (1, "omega1_rad_s")


def test_duplicate_column_is_rejected() -> None:
    error = error_of("t_days,omega1_deg_s,OMEGA1_DEG_S\n0,0.42,0.42\n")
    assert (error.extra["line"], error.extra["column"]) == (1, "OMEGA1_DEG_S")
    assert "twice" in error.detail


def test_unnamed_column_is_rejected() -> None:
    error = error_of("t_days,omega1_deg_s,\n0,0.42,\n")
    assert error.extra["line"] == 1
    assert "column 3" in error.detail


def test_file_without_header_row_is_explained() -> None:
    error = error_of("0,0.42\n1,0.35\n")
    assert error.extra["line"] == 1
    assert "no header row" in error.detail


def test_header_after_blank_lines_is_counted_at_its_line() -> None:
    error = error_of("\n\nt_days,omega1_rpm\n0,1\n")
    assert error.extra["line"] == 3


def test_header_without_rows_is_empty() -> None:
    error = error_of("t_days,omega1_deg_s\n\n")
    assert error.extra["line"] == 2
    assert "no data rows" in error.detail


def test_duplicate_time_inside_an_interval() -> None:
    error = error_of("t_days,omega1_deg_s\n0,0.42\n1,0.35\n1,0.34\n")
    assert (error.extra["line"], error.extra["column"]) == (4, "t_days")
    assert "repeats" in error.detail and "line 3" in error.detail


def test_decreasing_time_inside_a_labelled_interval() -> None:
    error = error_of("interval,t_s,omega1_deg_s\nA,0,0.42\nA,60,0.41\nA,30,0.40\n")
    assert (error.extra["line"], error.extra["column"]) == (4, "t_s")
    assert "earlier" in error.detail


def test_non_contiguous_interval_labels_are_rejected() -> None:
    error = error_of("interval,t_days,omega1_deg_s\nA,0,0.4\nB,0,0.4\nA,1,0.3\n")
    assert (error.extra["line"], error.extra["column"]) == (4, "interval")
    assert "not contiguous" in error.detail


def test_empty_interval_label_is_rejected() -> None:
    error = error_of("interval,t_days,omega1_deg_s\nA,0,0.4\n  ,1,0.3\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "interval")


def test_overlong_interval_label_is_rejected() -> None:
    error = error_of(f"interval,t_days,omega1_deg_s\n{'x' * 101},0,0.4\n")
    assert (error.extra["line"], error.extra["column"]) == (2, "interval")


@pytest.mark.parametrize("value", ["31.02.1986", "1986-13-01", "yesterday", "1.10.86", "-"])
def test_invalid_dates_name_line_and_column(value: str) -> None:
    error = error_of(f"date,omega1_deg_s\n1.10.1986,0.42\n{value},0.35\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "date")
    assert "ISO 8601" in error.extra["expected"]


def test_date_shifted_out_of_the_calendar_by_its_offset_is_rejected() -> None:
    error = error_of("date,omega1_deg_s\n0001-01-01T00:00+01:00,0.42\n")
    assert (error.extra["line"], error.extra["column"]) == (2, "date")


def test_unclosed_quote_is_rejected_at_its_line() -> None:
    error = error_of('t_days,omega1_deg_s\n0,0.42\n1,"0.35\n2,0.30\n')
    assert error.extra["line"] == 3
    assert "quoted" in error.detail


def test_malformed_quoting_is_rejected_at_its_line() -> None:
    error = error_of('t_days,omega1_deg_s\n0,0.42\n1,"0.3"5\n')
    assert error.extra["line"] == 3


def test_time_span_beyond_double_range_is_rejected() -> None:
    # Without the gap rule, which would otherwise split the two samples apart.
    error = error_of("t_s,omega1_deg_s\n-1.7e308,0.42\n1.7e308,0.41\n", max_gap_s=math.inf)
    assert error.extra["line"] == 3


def test_error_line_counts_crlf_lines_and_the_byte_order_mark() -> None:
    error = error_of(b"\xef\xbb\xbft_days,omega1_deg_s\r\n0,0.42\r\n1,zz\r\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "omega1_deg_s")


def test_error_line_counts_skipped_blank_lines() -> None:
    error = error_of("t_days,omega1_deg_s\n0,0.42\n\n\n1,zz\n")
    assert error.extra["line"] == 5


def test_binary_garbage_in_a_message_is_shortened() -> None:
    error = error_of("t_days,omega1_deg_s\n0," + "x" * 10_000 + "\n")
    assert len(error.detail) < 200


def test_control_character_in_a_label_is_rejected() -> None:
    error = error_of("interval,t_days,omega1_deg_s\nA,0,0.4\nB\x00,1,0.3\n")
    assert (error.extra["line"], error.extra["column"]) == (3, "interval")
    assert "control character" in error.detail
