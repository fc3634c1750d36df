"""CSV logs: every accepted variant of the format, read back in SI units."""

from __future__ import annotations

import math
from datetime import UTC, datetime
from typing import Any

import numpy as np
import pytest

from spinlab.ingest import ParsedLog, parse_log

DEG = math.pi / 180.0
DAY = 86_400.0


def parse(text: str, **kwargs: Any) -> ParsedLog:
    return parse_log(text.encode(), **kwargs)


def only_interval(log: ParsedLog) -> tuple[list[float], list[float]]:
    """Times in days and rates in deg/s of a log that must hold exactly one interval."""
    assert len(log.intervals) == 1
    interval = log.intervals[0]
    return (interval.t_s / DAY).tolist(), (interval.omega_rad_s / DEG).tolist()


@pytest.mark.parametrize("separator", [",", ";", "\t"])
def test_each_separator_is_detected(separator: str) -> None:
    text = f"t_days{separator}omega1_deg_s\n0{separator}0.420\n1{separator}0.350\n"
    log = parse(text)
    assert log.format == "csv"
    t, omega = only_interval(log)
    np.testing.assert_allclose(t, [0.0, 1.0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(omega, [0.420, 0.350], rtol=1e-12, atol=0)


def test_decimal_comma_with_semicolon_separator() -> None:
    log = parse("t_days;omega1_deg_s\n0;0,420\n1,5;0,350\n3;2,5e-1\n")
    t, omega = only_interval(log)
    np.testing.assert_allclose(t, [0.0, 1.5, 3.0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(omega, [0.420, 0.350, 0.25], rtol=1e-12, atol=0)


def test_decimal_point_also_accepted_with_semicolon_separator() -> None:
    _, omega = only_interval(parse("t_days;omega1_deg_s\n0;0.420\n1;0,350\n"))
    np.testing.assert_allclose(omega, [0.420, 0.350], rtol=1e-12, atol=0)


def test_t_days_is_converted_to_seconds_from_the_first_sample() -> None:
    log = parse("t_days,omega1_deg_s\n2,0.42\n3.5,0.40\n")
    interval = log.intervals[0]
    np.testing.assert_allclose(interval.t_s, [0.0, 1.5 * DAY], rtol=0, atol=1e-9)
    assert interval.start_offset_s == pytest.approx(2 * DAY, rel=1e-15)
    assert interval.t0 is None


def test_t_s_is_taken_as_seconds() -> None:
    log = parse("t_s,omega1_deg_s\n100,0.42\n160.5,0.41\n")
    interval = log.intervals[0]
    np.testing.assert_allclose(interval.t_s, [0.0, 60.5], rtol=0, atol=1e-12)
    assert interval.start_offset_s == 100.0


def test_omega1_deg_s_is_converted_to_rad_s() -> None:
    log = parse("t_days,omega1_deg_s\n0,180\n1,90\n")
    np.testing.assert_allclose(log.intervals[0].omega_rad_s, [math.pi, math.pi / 2], rtol=1e-15)


def test_omega1_rad_s_is_taken_as_is() -> None:
    log = parse("t_days,omega1_rad_s\n0,0.0073\n1,0.0061\n")
    np.testing.assert_allclose(log.intervals[0].omega_rad_s, [0.0073, 0.0061], rtol=1e-15)


def test_iso_dates_give_days_since_the_first_sample_and_t0() -> None:
    log = parse("date,omega1_deg_s\n1986-10-01,0.420\n1986-10-02,0.350\n1986-10-04,0.242\n")
    interval = log.intervals[0]
    assert interval.t0 == datetime(1986, 10, 1, tzinfo=UTC)
    np.testing.assert_allclose(interval.t_s / DAY, [0.0, 1.0, 3.0], rtol=0, atol=1e-12)
    assert interval.start_offset_s == 0.0


def test_paper_style_day_month_year_dates() -> None:
    log = parse("date;omega1_deg_s\n1.10.1986;0,420\n02.10.1986;0,350\n4.10.1986;0,242\n")
    interval = log.intervals[0]
    assert interval.t0 == datetime(1986, 10, 1, tzinfo=UTC)
    np.testing.assert_allclose(interval.t_s / DAY, [0.0, 1.0, 3.0], rtol=0, atol=1e-12)


def test_day_month_year_dates_may_carry_a_time_of_day() -> None:
    log = parse("date;omega1_deg_s\n1.10.1986 06:00;0,420\n1.10.1986 18:00:30;0,410\n")
    interval = log.intervals[0]
    assert interval.t0 == datetime(1986, 10, 1, 6, tzinfo=UTC)
    np.testing.assert_allclose(interval.t_s, [0.0, 12 * 3600 + 30], rtol=0, atol=1e-9)


def test_iso_date_times_with_offsets_are_converted_to_utc() -> None:
    text = (
        "date,omega1_deg_s\n"
        "1986-10-01T06:00:00+03:00,0.420\n"  # 03:00 UTC
        "1986-10-01T03:30:00Z,0.419\n"
        "1986-10-01 04:00,0.418\n"  # naive: UTC
    )
    interval = parse(text).intervals[0]
    assert interval.t0 == datetime(1986, 10, 1, 3, tzinfo=UTC)
    assert interval.t0 is not None and interval.t0.utcoffset() is not None
    np.testing.assert_allclose(interval.t_s, [0.0, 1800.0, 3600.0], rtol=0, atol=1e-9)


def test_mixed_iso_and_day_month_year_spellings_in_one_column() -> None:
    interval = parse("date,omega1_deg_s\n1986-10-01,0.42\n2.10.1986,0.35\n").intervals[0]
    np.testing.assert_allclose(interval.t_s / DAY, [0.0, 1.0], rtol=0, atol=1e-12)


def test_interval_column_groups_rows_in_order_of_first_appearance() -> None:
    text = (
        "interval,t_days,omega1_deg_s\n"
        "late spin,0,0.44\nlate spin,2,0.34\n"
        "A,0,0.42\nA,1,0.35\nA,3,0.24\n"
    )
    log = parse(text)
    assert [iv.label for iv in log.intervals] == ["late spin", "A"]
    assert [iv.n_points for iv in log.intervals] == [2, 3]
    assert log.intervals[1].source_lines == [4, 5, 6]
    np.testing.assert_allclose(log.intervals[1].t_s / DAY, [0, 1, 3], rtol=0, atol=1e-12)


def test_interval_column_disables_automatic_splitting() -> None:
    # A rise and a long gap inside one labelled interval are the analyst's decision.
    text = "t_days,omega1_deg_s,interval\n0,0.20,1\n30,0.45,1\n"
    log = parse(text)
    assert [iv.n_points for iv in log.intervals] == [2]


def test_interval_column_may_repeat_a_time_across_intervals() -> None:
    text = "date,interval,omega1_deg_s\n7.10.1986,1,0.148\n7.10.1986,2,0.440\n9.10.1986,2,0.340\n"
    log = parse(text)
    assert [iv.t0 for iv in log.intervals] == [
        datetime(1986, 10, 7, tzinfo=UTC),
        datetime(1986, 10, 7, tzinfo=UTC),
    ]
    assert log.intervals[1].start_offset_s == 0.0


def test_column_names_are_case_insensitive_and_may_be_padded() -> None:
    log = parse("  T_Days , OMEGA1_deg_S ,Interval\n 0 , 0.42 , a \n1,0.35,a\n")
    assert log.intervals[0].label == "a"
    assert log.intervals[0].n_points == 2


def test_columns_may_come_in_any_order() -> None:
    t, omega = only_interval(parse("omega1_deg_s,t_days\n0.42,0\n0.35,1\n"))
    assert t == pytest.approx([0.0, 1.0], abs=1e-12)
    assert omega == pytest.approx([0.42, 0.35], rel=1e-12)


def test_byte_order_mark_crlf_and_trailing_blank_lines_are_accepted() -> None:
    data = b"\xef\xbb\xbft_days;omega1_deg_s\r\n0;0,42\r\n1;0,35\r\n\r\n  \r\n"
    log = parse_log(data)
    assert log.intervals[0].source_lines == [2, 3]
    np.testing.assert_allclose(log.intervals[0].omega_rad_s / DEG, [0.42, 0.35], rtol=1e-12)


def test_old_mac_line_endings_are_accepted() -> None:
    log = parse("t_days,omega1_deg_s\r0,0.42\r1,0.35\r")
    assert log.intervals[0].source_lines == [2, 3]


def test_blank_lines_are_skipped_and_line_numbers_kept() -> None:
    log = parse("\n\nt_days,omega1_deg_s\n0,0.42\n\n   \n1,0.35\n")
    assert log.intervals[0].source_lines == [4, 7]


def test_quoted_fields_are_unquoted() -> None:
    text = (
        '"interval","t_days","omega1_deg_s"\n'
        '"first, with comma","0","0.42"\n'
        '"first, with comma",1,0.35\n'
    )
    log = parse(text)
    assert log.intervals[0].label == "first, with comma"
    assert log.intervals[0].n_points == 2


def test_quoted_decimal_commas_with_semicolon_separator() -> None:
    _, omega = only_interval(parse('t_days;omega1_deg_s\n"0";"0,42"\n"1";"0,35"\n'))
    assert omega == pytest.approx([0.42, 0.35], rel=1e-12)


def test_single_point_log_is_one_interval() -> None:
    log = parse("t_days,omega1_deg_s\n0,0.42\n")
    assert log.n_points == 1
    assert log.intervals[0].t_s.tolist() == [0.0]


def test_negative_rates_are_accepted() -> None:
    _, omega = only_interval(parse("t_days,omega1_deg_s\n0,-0.42\n1,-0.35\n"))
    assert omega == pytest.approx([-0.42, -0.35], rel=1e-12)


def test_name_comes_from_the_argument_then_the_file_name() -> None:
    text = "t_days,omega1_deg_s\n0,0.42\n"
    assert parse(text, name="  Salyut-7  ", filename="x.csv").name == "Salyut-7"
    assert parse(text, filename="C:\\logs\\kosmos 1686.csv").name == "kosmos 1686"
    assert parse(text, filename="/tmp/run.2.tsv").name == "run.2"
    assert parse(text, name="   ").name == "measurement log"


def test_parsed_arrays_are_read_only() -> None:
    interval = parse("t_days,omega1_deg_s\n0,0.42\n1,0.35\n").intervals[0]
    with pytest.raises(ValueError, match="read-only"):
        interval.t_s[0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        interval.omega_rad_s[0] = 1.0
