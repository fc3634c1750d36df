"""Integrity of the transcribed Salyut-7–Kosmos-1686 example (§4 of the damping paper)."""

from __future__ import annotations

import json
import math
from datetime import date, timedelta

import numpy as np
import pytest

from spinlab.examples import salyut7
from spinlab.physics.applicability import applicability_domain


def test_six_intervals_with_matching_lengths_and_unique_labels() -> None:
    assert len(salyut7.INTERVALS) == 6
    assert [iv.label for iv in salyut7.INTERVALS] == [f"interval {i}" for i in range(1, 7)]
    for iv in salyut7.INTERVALS:
        assert len(iv.t_days) == len(iv.omega1_deg_s) == len(iv.fitted_deg_s) >= 3
        assert iv.t_days[0] == 0.0
        assert all(a < b for a, b in zip(iv.t_days, iv.t_days[1:], strict=False))
    assert sum(len(iv.t_days) for iv in salyut7.INTERVALS) == 28


def test_each_interval_ends_no_later_than_the_next_spin_up() -> None:
    """Every interval is bounded by two consecutive spin-ups: its last measurement day is at
    most the next interval's t₀ (intervals 1, 4 and 5 end on the day of the next spin-up)."""
    for iv, nxt in zip(salyut7.INTERVALS, salyut7.INTERVALS[1:], strict=False):
        last = iv.t0 + timedelta(days=iv.t_days[-1])
        assert last <= nxt.t0
    assert salyut7.INTERVALS[0].t0 == date(1986, 10, 1)
    assert salyut7.INTERVALS[-1].t0 == date(1986, 11, 11)


def test_paper_mean_and_standard_deviation_of_printed_taus() -> None:
    """The printed 8.5 d and 1.46 d are the mean and the n − 1 deviation of the printed τ̃
    (the n deviation would be 1.33 d)."""
    taus = np.array([iv.tau_days for iv in salyut7.INTERVALS])
    assert round(float(np.mean(taus)), 2) == salyut7.PAPER_TAU_MEAN_DAYS
    assert round(float(np.std(taus, ddof=1)), 2) == salyut7.PAPER_TAU_STD_DAYS
    assert round(float(np.std(taus, ddof=0)), 2) == 1.33


def test_printed_domain_is_the_computed_applicability_domain() -> None:
    domain = applicability_domain(salyut7.LAMBDA, math.radians(salyut7.OMEGA0_DEG_S))
    lo, hi = salyut7.DOMAIN_DEG_S
    assert math.degrees(domain.omega_min_rad_s) == pytest.approx(lo, abs=0.005)
    assert math.degrees(domain.omega_max_rad_s) == pytest.approx(hi, abs=0.005)


def test_almost_all_measurements_lie_in_the_domain() -> None:
    """ "Almost all measurements of ω₁ fall in this range": one of 28 (0.468 deg/s on
    1 November) lies above it."""
    lo, hi = salyut7.DOMAIN_DEG_S
    outside = [
        (iv.label, w) for iv in salyut7.INTERVALS for w in iv.omega1_deg_s if not lo <= abs(w) <= hi
    ]
    assert outside == [("interval 5", 0.468)]


def test_json_document_has_the_upload_shape_and_no_published_results() -> None:
    doc = json.loads(salyut7.as_json_bytes().decode("utf-8"))
    assert doc == salyut7.as_json_document()
    assert doc["name"] == salyut7.DATASET_NAME
    assert len(doc["intervals"]) == 6
    first = doc["intervals"][0]
    assert set(first) == {"label", "t0", "t_days", "omega1_deg_s"}
    assert first["t0"] == "1986-10-01"
    assert first["omega1_deg_s"] == [0.420, 0.350, 0.242, 0.226, 0.148]


def test_paper_intervals_mapping_is_read_only() -> None:
    assert salyut7.PAPER_INTERVALS["interval 3"].tau_days == 10.02
    with pytest.raises(TypeError):
        salyut7.PAPER_INTERVALS["interval 7"] = salyut7.INTERVALS[0]  # type: ignore[index]


def test_ocr_corrections_are_applied_to_the_table() -> None:
    assert len(salyut7.OCR_CORRECTIONS) == 2
    for c in salyut7.OCR_CORRECTIONS:
        iv = salyut7.PAPER_INTERVALS[c.label]
        values = iv.omega1_deg_s if c.field == "omega1_deg_s" else iv.fitted_deg_s
        assert c.field in {"omega1_deg_s", "fitted_deg_s"}
        assert values[c.index] == c.corrected != c.as_read
        assert c.reason
