"""parse_log as the service calls it: decoding, format choice, parameters and limits."""

from __future__ import annotations

import json
import math

import pytest

from spinlab.errors import LimitExceeded, ParameterError, ParseError
from spinlab.ingest import parse_log

CSV = b"t_days,omega1_deg_s\n0,0.42\n1,0.35\n2,0.30\n3,0.45\n4,0.40\n"


def test_not_utf8_names_the_line_of_the_bad_byte() -> None:
    with pytest.raises(ParseError) as info:
        parse_log(b"t_days,omega1_deg_s\n0,0.42\n1,0.35\xb0\n")
    assert info.value.extra["line"] == 3
    assert "0xb0" in info.value.detail
    assert "UTF-8" in info.value.extra["expected"]


def test_utf16_file_is_rejected_as_not_utf8() -> None:
    with pytest.raises(ParseError) as info:
        parse_log("t_days,omega1_deg_s\n0,0.42\n".encode("utf-16"))
    assert info.value.extra["line"] == 1


@pytest.mark.parametrize(
    "data", [b"", b"\xef\xbb\xbf", b" \r\n\n\t\n"], ids=["zero", "bom", "blank"]
)
def test_empty_file(data: bytes) -> None:
    with pytest.raises(ParseError) as info:
        parse_log(data)
    assert info.value.extra["line"] == 1
    assert "empty" in info.value.detail


def test_unknown_extension_lets_the_content_decide() -> None:
    document = {"intervals": [{"t_days": [0, 1], "omega1_deg_s": [0.4, 0.3]}]}
    assert parse_log(json.dumps(document).encode(), filename="upload.dat").format == "json"
    assert parse_log(CSV, filename="upload.dat").format == "csv"
    assert parse_log(CSV, filename="LOG.TSV").format == "csv"


def test_csv_extension_is_read_as_csv_even_if_it_looks_like_json() -> None:
    with pytest.raises(ParseError) as info:
        parse_log(b'{"intervals": []}', filename="log.csv")
    assert info.value.extra["line"] == 1
    assert "column" in info.value.extra


def test_max_points_limit_is_named() -> None:
    with pytest.raises(LimitExceeded) as info:
        parse_log(CSV, max_points=4)
    assert info.value.extra["limit"] == "max_points"
    assert info.value.extra["maximum"] == 4
    assert parse_log(CSV, max_points=5).n_points == 5


def test_max_intervals_limit_is_named() -> None:
    with pytest.raises(LimitExceeded) as info:
        parse_log(CSV, max_intervals=1)  # the rise 0.30 -> 0.45 starts a second interval
    assert info.value.extra["limit"] == "max_intervals"
    assert len(parse_log(CSV, max_intervals=2).intervals) == 2


def test_json_limits_are_named() -> None:
    document = {"intervals": [{"t_days": [0, 1], "omega1_deg_s": [0.4, 0.3]}] * 3}
    for i, interval in enumerate(document["intervals"]):
        document["intervals"][i] = {**interval, "label": str(i)}
    data = json.dumps(document).encode()
    with pytest.raises(LimitExceeded) as info:
        parse_log(data, max_points=5)
    assert info.value.extra["limit"] == "max_points"
    with pytest.raises(LimitExceeded) as info:
        parse_log(data, max_intervals=2)
    assert info.value.extra["limit"] == "max_intervals"


@pytest.mark.parametrize(
    ("keyword", "value"),
    [
        ("spinup_threshold_rad_s", -1e-4),
        ("spinup_threshold_rad_s", math.nan),
        ("max_gap_s", -1.0),
        ("max_points", 0),
        ("max_intervals", 0),
    ],
)
def test_out_of_range_parameters_are_rejected(keyword: str, value: float) -> None:
    with pytest.raises(ParameterError) as info:
        parse_log(CSV, **{keyword: value})  # type: ignore[arg-type]
    assert info.value.extra["field"] == keyword


def test_overlong_explicit_name_is_rejected_and_long_file_name_shortened() -> None:
    with pytest.raises(ParameterError) as info:
        parse_log(CSV, name="n" * 201)
    assert info.value.extra["field"] == "name"
    assert parse_log(CSV, filename="f" * 300 + ".csv").name == "f" * 200


def test_control_characters_are_removed_from_a_file_name() -> None:
    assert parse_log(CSV, filename="run\x001\x1f.csv").name == "run1"
    with pytest.raises(ParameterError) as info:
        parse_log(CSV, name="run\x00")
    assert info.value.extra["field"] == "name"


def test_blank_lines_do_not_count_towards_max_points() -> None:
    data = b"t_days,omega1_deg_s\n0,0.42\n\n\n\n1,0.35\n\n\n"
    assert parse_log(data, max_points=2).n_points == 2
