"""Unit conversions between the analysts' units (deg, deg/s, days) and SI (rad, rad/s, s).

Numerics work in SI only; the API converts once, at the boundary, with these constants.
"""

from __future__ import annotations

import math

DEG = math.pi / 180.0
"""One degree in radians."""

DAY = 86_400.0
"""One day in seconds."""


def deg_s_to_rad_s(value: float) -> float:
    return value * DEG


def rad_s_to_deg_s(value: float) -> float:
    return value / DEG


def days_to_s(value: float) -> float:
    return value * DAY


def s_to_days(value: float) -> float:
    return value / DAY
