"""Fits of the spin-decay law (4.2) of the damping paper: per interval and across intervals.

Pure numerics in SI units (s, rad/s); nothing here knows about the web or storage layers.
"""

from spinlab.fitting.spin_decay import (
    CI_NONE,
    CI_PROFILE_CHI2,
    CI_PROFILE_F,
    IntervalFit,
    fit_interval,
)
from spinlab.fitting.tau_summary import TauSummary, summarize_taus

__all__ = [
    "CI_NONE",
    "CI_PROFILE_CHI2",
    "CI_PROFILE_F",
    "IntervalFit",
    "TauSummary",
    "fit_interval",
    "summarize_taus",
]
