"""Automatic splitting of CSV logs into free-motion intervals at spin-ups and gaps."""

from __future__ import annotations

import math
from datetime import UTC, datetime

import numpy as np
import pytest

from spinlab.errors import ParseError
from spinlab.ingest import (
    DEFAULT_MAX_GAP_S,
    DEFAULT_SPINUP_THRESHOLD_RAD_S,
    MEASUREMENT_ACCURACY_DEG_S,
    ParsedLog,
    parse_log,
)
from spinlab.ingest.segmentation import (
    first_unordered_sample,
    free_motion_starts,
    label_run_starts,
)

DEG = math.pi / 180.0
DAY = 86_400.0

# §4 of the damping paper: the six free-motion intervals of Salyut-7–Kosmos-1686, as
# (t0, t - t0 in days, ω₁ in deg/s).
PAPER_INTERVALS = [
    ("1986-10-01", [0, 1, 3, 4, 6], [0.420, 0.350, 0.242, 0.226, 0.148]),
    ("1986-10-07", [0, 2, 3, 5], [0.440, 0.340, 0.278, 0.227]),
    ("1986-10-14", [0, 2, 6, 8], [0.342, 0.308, 0.210, 0.138]),
    ("1986-10-23", [0, 1, 3, 5, 7, 9], [0.410, 0.343, 0.308, 0.255, 0.197, 0.140]),
    ("1986-11-01", [0, 2, 4, 6, 8, 10], [0.468, 0.346, 0.295, 0.245, 0.200, 0.142]),
    ("1986-11-11", [0, 6, 8], [0.438, 0.212, 0.160]),
]


def paper_rows() -> list[tuple[datetime, float]]:
    rows = []
    for t0, days, omegas in PAPER_INTERVALS:
        start = datetime.fromisoformat(t0)
        rows += [
            (datetime.fromordinal(start.toordinal() + d), w)
            for d, w in zip(days, omegas, strict=True)
        ]
    return rows


def paper_csv_day_month_year() -> bytes:
    """The paper's listing as its authors would type it: dd.mm.yyyy and decimal commas."""
    lines = ["date;omega1_deg_s"]
    lines += [
        f"{d.day}.{d.month}.{d.year};" + f"{w:.3f}".replace(".", ",") for d, w in paper_rows()
    ]
    return ("\n".join(lines) + "\n").encode()


def paper_csv_iso() -> bytes:
    lines = ["date,omega1_deg_s"] + [f"{d:%Y-%m-%d},{w}" for d, w in paper_rows()]
    return ("\r\n".join(lines) + "\r\n").encode()


@pytest.mark.parametrize("data", [paper_csv_day_month_year(), paper_csv_iso()], ids=["dmy", "iso"])
def test_paper_log_splits_into_the_papers_six_intervals(data: bytes) -> None:
    log = parse_log(data, filename="salyut7.csv")
    assert [iv.label for iv in log.intervals] == ["1", "2", "3", "4", "5", "6"]
    for interval, (t0, days, omegas) in zip(log.intervals, PAPER_INTERVALS, strict=True):
        assert interval.t0 == datetime.fromisoformat(t0).replace(tzinfo=UTC)
        np.testing.assert_allclose(interval.t_s / DAY, days, rtol=0, atol=1e-9)
        np.testing.assert_allclose(interval.omega_rad_s / DEG, omegas, rtol=1e-12, atol=0)
    # Interval 2 starts on the day interval 1 ends, interval 6 on the day interval 5 ends.
    assert log.intervals[1].start_offset_s == pytest.approx(6 * DAY, rel=1e-12)
    assert log.intervals[5].start_offset_s == pytest.approx(41 * DAY, rel=1e-12)
    assert log.intervals[0].source_lines == [2, 3, 4, 5, 6]
    assert log.intervals[1].source_lines == [7, 8, 9, 10]


def test_default_threshold_is_three_sigma_of_a_difference_of_two_measurements() -> None:
    expected_deg_s = 3 * math.sqrt(2) * MEASUREMENT_ACCURACY_DEG_S
    assert pytest.approx(expected_deg_s, rel=1e-15) == DEFAULT_SPINUP_THRESHOLD_RAD_S / DEG
    assert pytest.approx(0.0212, abs=1e-4) == DEFAULT_SPINUP_THRESHOLD_RAD_S / DEG


def test_default_gap_keeps_the_papers_longest_silence_inside_an_interval() -> None:
    longest_inside = max(max(np.diff(days)) for _, days, _ in PAPER_INTERVALS)
    assert longest_inside == 6
    assert DEFAULT_MAX_GAP_S == 7 * DAY


def t_days_log(days: list[float], omegas: list[float], **kwargs: float) -> ParsedLog:
    text = "t_days,omega1_deg_s\n" + "".join(
        f"{d},{w}\n" for d, w in zip(days, omegas, strict=True)
    )
    return parse_log(text.encode(), **kwargs)  # type: ignore[arg-type]


def test_rise_above_the_threshold_starts_a_new_interval() -> None:
    log = t_days_log([0, 1, 2, 3, 4], [0.40, 0.36, 0.33, 0.45, 0.41])
    assert [iv.label for iv in log.intervals] == ["1", "2"]
    assert [iv.source_lines for iv in log.intervals] == [[2, 3, 4], [5, 6]]
    assert log.intervals[1].start_offset_s == 3 * DAY
    np.testing.assert_allclose(log.intervals[1].t_s, [0.0, DAY], rtol=0, atol=1e-9)


def test_rise_within_measurement_noise_does_not_split() -> None:
    # +0.02 deg/s is below 3·√2·0.005 ≈ 0.0212 deg/s.
    log = t_days_log([0, 1, 2], [0.40, 0.42, 0.39])
    assert len(log.intervals) == 1


def test_spinup_threshold_is_a_parameter() -> None:
    days, omegas = [0, 1, 2], [0.40, 0.42, 0.39]
    assert len(t_days_log(days, omegas, spinup_threshold_rad_s=0.01 * DEG).intervals) == 2
    big_rise = [0.2, 0.45, 0.40]
    assert len(t_days_log(days, big_rise, spinup_threshold_rad_s=math.inf).intervals) == 1


def test_spinup_of_a_negative_spin_is_a_rise_of_the_magnitude() -> None:
    log = t_days_log([0, 1, 2, 3], [-0.40, -0.36, -0.45, -0.41])
    assert [iv.n_points for iv in log.intervals] == [2, 2]


def test_gap_longer_than_the_maximum_starts_a_new_interval() -> None:
    log = t_days_log([0, 1, 9, 10], [0.40, 0.36, 0.20, 0.19])
    assert [iv.n_points for iv in log.intervals] == [2, 2]
    assert log.intervals[1].start_offset_s == 9 * DAY


def test_gap_of_exactly_the_maximum_does_not_split() -> None:
    log = t_days_log([0, 7, 8], [0.40, 0.20, 0.19])
    assert len(log.intervals) == 1


def test_maximum_gap_is_a_parameter() -> None:
    days, omegas = [0, 1, 3, 4], [0.40, 0.36, 0.30, 0.29]
    assert len(t_days_log(days, omegas, max_gap_s=1.5 * DAY).intervals) == 2
    assert len(t_days_log([0, 100], [0.4, 0.3], max_gap_s=math.inf).intervals) == 1


def test_spinup_on_the_day_of_the_last_measurement_is_accepted() -> None:
    data = b"date,omega1_deg_s\n1986-10-05,0.226\n1986-10-07,0.148\n1986-10-07,0.440\n"
    log = parse_log(data)
    assert [iv.n_points for iv in log.intervals] == [2, 1]
    assert log.intervals[1].t0 == datetime(1986, 10, 7, tzinfo=UTC)


def test_repeated_time_without_spinup_is_an_error_at_its_line() -> None:
    data = b"date,omega1_deg_s\n1986-10-05,0.226\n1986-10-07,0.148\n1986-10-07,0.140\n"
    with pytest.raises(ParseError) as info:
        parse_log(data)
    assert info.value.extra["line"] == 4
    assert info.value.extra["column"] == "date"
    assert "repeats" in info.value.detail


def test_times_restarting_at_a_spinup_count_from_the_new_interval() -> None:
    # t_days per interval, one interval after another, without an interval column.
    log = t_days_log([0, 1, 3, 0, 2], [0.42, 0.35, 0.24, 0.44, 0.34])
    assert [iv.n_points for iv in log.intervals] == [3, 2]
    assert log.intervals[1].start_offset_s == 0.0


def test_time_going_back_without_spinup_is_an_error() -> None:
    with pytest.raises(ParseError) as info:
        t_days_log([0, 2, 1], [0.42, 0.35, 0.34])
    assert info.value.extra["line"] == 4
    assert "earlier" in info.value.detail


def test_free_motion_starts_on_arrays() -> None:
    t = np.array([0.0, 1.0, 2.0, 20.0, 21.0])
    omega = np.array([5.0, 4.0, 6.0, 5.0, 4.0])
    starts = free_motion_starts(t, omega, spinup_threshold_rad_s=0.5, max_gap_s=10.0)
    assert starts.tolist() == [0, 2, 3]
    empty = free_motion_starts(np.zeros(0), np.zeros(0), spinup_threshold_rad_s=1, max_gap_s=1)
    assert empty.tolist() == []


def test_label_runs_and_the_first_repeated_run() -> None:
    starts, repeated = label_run_starts(["a", "a", "b", "c", "c"])
    assert (starts.tolist(), repeated) == ([0, 2, 3], None)
    starts, repeated = label_run_starts(["a", "b", "b", "a"])
    assert (starts.tolist(), repeated) == ([0, 1, 3], 3)


def test_first_unordered_sample_ignores_steps_into_a_new_interval() -> None:
    t = np.array([0.0, 1.0, 1.0, 2.0, 1.5])
    starts = np.array([0, 2], dtype=np.intp)
    assert first_unordered_sample(t, starts) == (4, -0.5)
    assert first_unordered_sample(t[:4], starts) is None
