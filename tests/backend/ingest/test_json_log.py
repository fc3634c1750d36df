"""JSON logs: the accepted shape, and rejected documents with the path of the bad value."""

from __future__ import annotations

import json
import math
from datetime import UTC, datetime
from typing import Any

import numpy as np
import pytest

from spinlab.errors import ParseError
from spinlab.ingest import ParsedLog, parse_log

DEG = math.pi / 180.0
DAY = 86_400.0

PAPER_FIRST_TWO = {
    "name": "Salyut-7 / Kosmos-1686",
    "intervals": [
        {
            "label": "1",
            "t0": "1986-10-01",
            "t_days": [0, 1, 3, 4, 6],
            "omega1_deg_s": [0.420, 0.350, 0.242, 0.226, 0.148],
        },
        {
            "label": "2",
            "t0": "7.10.1986",
            "t_days": [0, 2, 3, 5],
            "omega1_deg_s": [0.440, 0.340, 0.278, 0.227],
        },
    ],
}


def parse(document: Any, **kwargs: Any) -> ParsedLog:
    return parse_log(json.dumps(document).encode(), **kwargs)


def error_of(document: Any, **kwargs: Any) -> ParseError:
    data = document if isinstance(document, bytes) else json.dumps(document).encode()
    with pytest.raises(ParseError) as info:
        parse_log(data, **kwargs)
    assert info.value.extra["expected"]
    return info.value


def with_interval(**changes: Any) -> dict[str, Any]:
    """The paper's two intervals with keys of the second one changed (None deletes)."""
    document = json.loads(json.dumps(PAPER_FIRST_TWO))
    for key, value in changes.items():
        if value is None:
            del document["intervals"][1][key]
        else:
            document["intervals"][1][key] = value
    return document


def test_paper_intervals_are_read_in_si_units() -> None:
    log = parse(PAPER_FIRST_TWO)
    assert (log.name, log.format) == ("Salyut-7 / Kosmos-1686", "json")
    assert [iv.label for iv in log.intervals] == ["1", "2"]
    first, second = log.intervals
    assert first.t0 == datetime(1986, 10, 1, tzinfo=UTC)
    assert second.t0 == datetime(1986, 10, 7, tzinfo=UTC)
    np.testing.assert_allclose(first.t_s / DAY, [0, 1, 3, 4, 6], rtol=0, atol=1e-12)
    np.testing.assert_allclose(second.omega_rad_s / DEG, [0.44, 0.34, 0.278, 0.227], rtol=1e-12)
    assert first.source_lines is None
    assert first.start_offset_s == 0.0


def test_json_is_recognised_by_content_without_a_file_name() -> None:
    data = b"  \n" + json.dumps(PAPER_FIRST_TWO).encode()
    assert parse_log(data).format == "json"


def test_t0_may_be_null_or_absent_and_label_defaults_to_the_position() -> None:
    log = parse(
        {
            "intervals": [
                {"t0": None, "t_days": [0, 1], "omega1_deg_s": [0.4, 0.3]},
                {"label": None, "t_days": [0, 1], "omega1_deg_s": [0.4, 0.3]},
            ]
        }
    )
    assert [iv.label for iv in log.intervals] == ["1", "2"]
    assert [iv.t0 for iv in log.intervals] == [None, None]


def test_t_days_not_starting_at_zero_move_t0_to_the_first_sample() -> None:
    log = parse(
        {
            "intervals": [
                {
                    "label": "a",
                    "t0": "1986-10-01T00:00:00Z",
                    "t_days": [0.5, 1.5],
                    "omega1_deg_s": [0.4, 0.3],
                }
            ]
        }
    )
    interval = log.intervals[0]
    assert interval.t0 == datetime(1986, 10, 1, 12, tzinfo=UTC)
    assert interval.start_offset_s == 0.5 * DAY
    np.testing.assert_allclose(interval.t_s, [0.0, DAY], rtol=0, atol=1e-9)


def test_name_argument_overrides_the_document_name() -> None:
    assert parse(PAPER_FIRST_TWO, name="mine").name == "mine"
    nameless = {"intervals": PAPER_FIRST_TWO["intervals"]}
    assert parse(nameless, filename="k1686.json").name == "k1686"
    assert parse({**nameless, "name": None}).name == "measurement log"


def test_json_does_not_split_at_spinups() -> None:
    log = parse({"intervals": [{"t_days": [0, 1, 20], "omega1_deg_s": [0.2, 0.45, 0.1]}]})
    assert [iv.n_points for iv in log.intervals] == [3]


def test_invalid_json_names_line_and_column_from_the_decoder() -> None:
    error = error_of(b'{\n  "intervals": [\n    {"t_days": [0, 1,, 2]}\n  ]\n}')
    assert (error.extra["line"], error.extra["column"]) == (3, 22)
    assert "invalid JSON" in error.detail


def test_file_named_json_is_parsed_as_json() -> None:
    error = error_of(b"t_days,omega1_deg_s\n0,0.42\n", filename="log.json")
    assert error.extra["line"] == 1
    assert "invalid JSON" in error.detail


def test_deeply_nested_json_is_rejected() -> None:
    error = error_of(b"[" * 100_000 + b"]" * 100_000)
    assert "nested too deeply" in error.detail


def test_document_must_be_an_object() -> None:
    error = error_of([{"t_days": [0], "omega1_deg_s": [0.4]}])
    assert error.extra["field"] == "$"


def test_missing_intervals() -> None:
    assert error_of({"name": "x"}).extra["field"] == "intervals"


def test_empty_intervals() -> None:
    error = error_of({"intervals": []})
    assert error.extra["field"] == "intervals"
    assert "no intervals" in error.detail


def test_unknown_top_level_key() -> None:
    error = error_of({**PAPER_FIRST_TWO, "sigma_deg_s": 0.005})
    assert error.extra["field"] == "sigma_deg_s"
    assert "unknown key" in error.detail


def test_unknown_interval_key_suggests_the_json_units() -> None:
    error = error_of(with_interval(omega1_rad_s=[0.0077, 0.006, 0.005, 0.004]))
    assert error.extra["field"] == "intervals[1].omega1_rad_s"
    assert "omega1_deg_s" in error.detail


def test_duplicate_key_is_rejected() -> None:
    data = b'{"intervals": [{"t_days": [0], "t_days": [1], "omega1_deg_s": [0.4]}]}'
    error = error_of(data)
    assert error.extra["field"] == "intervals[0].t_days"
    assert "twice" in error.detail


def test_interval_must_be_an_object() -> None:
    error = error_of({"intervals": [PAPER_FIRST_TWO["intervals"][0], [0, 1]]})
    assert error.extra["field"] == "intervals[1]"


def test_missing_t_days() -> None:
    assert error_of(with_interval(t_days=None)).extra["field"] == "intervals[1].t_days"


def test_missing_rates() -> None:
    error = error_of(with_interval(omega1_deg_s=None))
    assert error.extra["field"] == "intervals[1].omega1_deg_s"


def test_t_days_must_be_a_list() -> None:
    error = error_of(with_interval(t_days="0,2,3,5"))
    assert error.extra["field"] == "intervals[1].t_days"
    assert "list" in error.extra["expected"]


def test_non_numeric_value_names_its_index() -> None:
    error = error_of(with_interval(t_days=[0, 2, "3", 5]))
    assert error.extra["field"] == "intervals[1].t_days[2]"
    assert "string '3'" in error.detail


def test_boolean_is_not_a_number() -> None:
    error = error_of(with_interval(omega1_deg_s=[0.44, True, 0.278, 0.227]))
    assert error.extra["field"] == "intervals[1].omega1_deg_s[1]"
    assert "boolean" in error.detail


@pytest.mark.parametrize("literal", [b"NaN", b"Infinity", b"-Infinity", b"1e400"])
def test_nan_and_infinity_are_rejected(literal: bytes) -> None:
    data = b'{"intervals": [{"t_days": [0, 1, 2], "omega1_deg_s": [0.4, ' + literal + b", 0.3]}]}"
    error = error_of(data)
    assert error.extra["field"] == "intervals[0].omega1_deg_s[1]"
    assert "NaN and infinite" in error.detail


def test_integer_beyond_double_range_is_rejected() -> None:
    data = b'{"intervals": [{"t_days": [0, 1' + b"0" * 400 + b'], "omega1_deg_s": [0.4, 0.3]}]}'
    error = error_of(data)
    assert error.extra["field"] == "intervals[0].t_days[1]"
    assert "range" in error.detail


def test_lengths_of_times_and_rates_must_match() -> None:
    error = error_of(with_interval(omega1_deg_s=[0.44, 0.34]))
    assert error.extra["field"] == "intervals[1].omega1_deg_s"
    assert "2 values of ω₁ for 4 times" in error.detail


def test_empty_interval() -> None:
    error = error_of(with_interval(t_days=[], omega1_deg_s=[]))
    assert error.extra["field"] == "intervals[1].t_days"
    assert "no points" in error.detail


def test_duplicate_time_names_its_index() -> None:
    error = error_of(with_interval(t_days=[0, 2, 2, 5]))
    assert error.extra["field"] == "intervals[1].t_days[2]"
    assert "repeats" in error.detail


def test_decreasing_time_names_its_index() -> None:
    error = error_of(with_interval(t_days=[0, 2, 3, 1]))
    assert error.extra["field"] == "intervals[1].t_days[3]"
    assert "earlier" in error.detail


def test_repeated_label() -> None:
    error = error_of(with_interval(label="1"))
    assert error.extra["field"] == "intervals[1].label"


@pytest.mark.parametrize("label", ["", "   ", "x" * 101])
def test_empty_or_overlong_label(label: str) -> None:
    assert error_of(with_interval(label=label)).extra["field"] == "intervals[1].label"


def test_label_must_be_a_string() -> None:
    assert error_of(with_interval(label=2)).extra["field"] == "intervals[1].label"


@pytest.mark.parametrize("t0", ["1986-02-30", "soon", 19861007])
def test_invalid_t0(t0: Any) -> None:
    error = error_of(with_interval(t0=t0))
    assert error.extra["field"] == "intervals[1].t0"


def test_first_sample_pushed_out_of_the_calendar() -> None:
    error = error_of(with_interval(t0="9999-12-31", t_days=[10, 11, 12, 13]))
    assert error.extra["field"] == "intervals[1].t_days[0]"


def test_name_must_be_a_short_string() -> None:
    assert error_of({**PAPER_FIRST_TWO, "name": 7}).extra["field"] == "name"
    assert error_of({**PAPER_FIRST_TWO, "name": "n" * 201}).extra["field"] == "name"


def test_lone_surrogate_in_a_label_is_rejected() -> None:
    data = json.dumps(with_interval(label="\ud800")).encode()
    assert b"\\ud800" in data
    error = error_of(data)
    assert error.extra["field"] == "intervals[1].label"
    assert "control character" in error.detail


def test_control_character_in_the_name_is_rejected() -> None:
    assert error_of({**PAPER_FIRST_TWO, "name": "a\x00b"}).extra["field"] == "name"
