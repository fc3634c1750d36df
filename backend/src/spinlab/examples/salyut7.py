"""The six free-motion intervals of the Salyut-7–Kosmos-1686 complex, §4 of the damping paper.

In October–November 1986 the complex was kept in the spinning gravity-gradient mode and re-spun
about every 7–10 days; between two spin-ups ω₁, the rate about the long axis, was measured about
once a day at roughly the same time of day. The paper lists, for each interval, the start date
t₀, the measurement days t − t₀, the measured ω₁ (deg/s, accurate to about 0.005 deg/s), and
the result of fitting (4.2), Ω(t) = Ω₀·exp(−(t − t₀)/τ), by unweighted least squares: τ̃ (days),
σ = [L/N]^½ (deg/s) and the fitted values Ω̃(tᵢ) (deg/s). Mean τ̃ 8.5 d, standard deviation
1.46 d.

The numbers below are transcribed in the paper's units, including the published results, so
that the service can show them beside its own fit. They follow the text of the paper except for
one digit misread in two places (:data:`OCR_CORRECTIONS`): interval 2 starts at 0.410 deg/s,
with fitted value 0.414, where the text reads 0.440 and 0.444. Only the corrected values
reproduce the printed τ̃ = 8.33 d, the other three printed fitted values of that interval, and the
printed mean and deviation of τ̃. SALYUT7_NOTES.md next to this module lists this and the places
where the published results are not consistent with the measurements.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import date
from types import MappingProxyType

__all__ = [
    "DATASET_NAME",
    "DOMAIN_DEG_S",
    "INTERVALS",
    "LAMBDA",
    "MEASUREMENT_ACCURACY_DEG_S",
    "OCR_CORRECTIONS",
    "OMEGA0_DEG_S",
    "PAPER_INTERVALS",
    "PAPER_TAU_MEAN_DAYS",
    "PAPER_TAU_STD_DAYS",
    "OcrCorrection",
    "PaperInterval",
    "as_json_bytes",
    "as_json_document",
]

DATASET_NAME = "Salyut-7–Kosmos-1686, October–November 1986"

#: "The accuracy of a single measurement is about 0.005 deg/s."
MEASUREMENT_ACCURACY_DEG_S = 0.005
#: Inertia ratio λ = A/C of the complex.
LAMBDA = 0.056
#: Orbital rate ω₀ of the complex, deg/s.
OMEGA0_DEG_S = 0.067
#: The applicability domain of (4.1) on |Ω| as printed, deg/s (the service computes it from
#: λ and ω₀; this is the published value to compare with).
DOMAIN_DEG_S = (0.13, 0.46)
#: The paper's mean of the six τ̃, days.
PAPER_TAU_MEAN_DAYS = 8.5
#: The paper's standard deviation of the six τ̃, days (the sample deviation, n − 1).
PAPER_TAU_STD_DAYS = 1.46


@dataclass(frozen=True)
class PaperInterval:
    """One free-motion interval as listed in §4: measurements and the published fit.

    Values are those of the paper with :data:`OCR_CORRECTIONS` applied.

    Attributes
    ----------
    label : str
        Name of the interval ("interval 1" … "interval 6", the paper's numbering).
    t0 : datetime.date
        Start of the interval (the spin-up), the date of the first measurement.
    t_days : tuple of float, length N
        Measurement days t − t₀.
    omega1_deg_s : tuple of float, length N
        Measured ω₁, deg/s.
    tau_days : float
        Published τ̃, days.
    sigma_deg_s : float
        Published σ (printed σ_Ω), deg/s.
    fitted_deg_s : tuple of float, length N
        Published fitted values Ω̃(tᵢ), deg/s.
    """

    label: str
    t0: date
    t_days: tuple[float, ...]
    omega1_deg_s: tuple[float, ...]
    tau_days: float
    sigma_deg_s: float
    fitted_deg_s: tuple[float, ...]


INTERVALS: tuple[PaperInterval, ...] = (
    PaperInterval(
        label="interval 1",
        t0=date(1986, 10, 1),
        t_days=(0.0, 1.0, 3.0, 4.0, 6.0),
        omega1_deg_s=(0.420, 0.350, 0.242, 0.226, 0.148),
        tau_days=5.92,
        sigma_deg_s=0.011,
        fitted_deg_s=(0.418, 0.353, 0.252, 0.213, 0.152),
    ),
    PaperInterval(
        label="interval 2",
        t0=date(1986, 10, 7),
        t_days=(0.0, 2.0, 3.0, 5.0),
        omega1_deg_s=(0.410, 0.340, 0.278, 0.227),
        tau_days=8.33,
        sigma_deg_s=0.022,
        fitted_deg_s=(0.414, 0.326, 0.289, 0.227),
    ),
    PaperInterval(
        label="interval 3",
        t0=date(1986, 10, 14),
        t_days=(0.0, 2.0, 6.0, 8.0),
        omega1_deg_s=(0.342, 0.308, 0.210, 0.138),
        tau_days=10.02,
        sigma_deg_s=0.048,
        fitted_deg_s=(0.355, 0.291, 0.195, 0.160),
    ),
    PaperInterval(
        label="interval 4",
        t0=date(1986, 10, 23),
        t_days=(0.0, 1.0, 3.0, 5.0, 7.0, 9.0),
        omega1_deg_s=(0.410, 0.343, 0.308, 0.255, 0.197, 0.140),
        tau_days=9.58,
        sigma_deg_s=0.060,
        fitted_deg_s=(0.404, 0.364, 0.295, 0.240, 0.195, 0.142),
    ),
    PaperInterval(
        label="interval 5",
        t0=date(1986, 11, 1),
        t_days=(0.0, 2.0, 4.0, 6.0, 8.0, 10.0),
        omega1_deg_s=(0.468, 0.346, 0.295, 0.245, 0.200, 0.142),
        tau_days=9.06,
        sigma_deg_s=0.040,
        fitted_deg_s=(0.458, 0.367, 0.294, 0.236, 0.189, 0.152),
    ),
    PaperInterval(
        label="interval 6",
        t0=date(1986, 11, 11),
        t_days=(0.0, 6.0, 8.0),
        omega1_deg_s=(0.438, 0.212, 0.160),
        tau_days=8.09,
        sigma_deg_s=0.004,
        fitted_deg_s=(0.438, 0.209, 0.163),
    ),
)


@dataclass(frozen=True)
class OcrCorrection:
    """A value of the table that differs from the text of the paper, and why.

    Attributes
    ----------
    label : str
        Interval.
    field : str
        ``"omega1_deg_s"`` or ``"fitted_deg_s"``.
    index : int
        Position in that field.
    as_read : float
        The value in the text.
    corrected : float
        The value in :data:`INTERVALS`.
    reason : str
        The evidence for the correction.
    """

    label: str
    field: str
    index: int
    as_read: float
    corrected: float
    reason: str


_INTERVAL_2_EVIDENCE = (
    "a 1 read as 4: with ω₁(0) = 0.410 the least-squares fit gives τ = 8.333 d and fitted "
    "values 0.414, 0.326, 0.289, 0.227, i.e. the printed τ̃ = 8.33 d, the last three printed "
    "values, and the first with the same misreading; the six refitted τ then have the printed "
    "mean 8.50 d and deviation 1.46 d. As read (0.440), the fit gives τ = 7.26 d and the printed "
    "fitted values do not lie on any one curve (4.2)."
)

#: Departures of :data:`INTERVALS` from the text of the paper.
OCR_CORRECTIONS: tuple[OcrCorrection, ...] = (
    OcrCorrection("interval 2", "omega1_deg_s", 0, 0.440, 0.410, _INTERVAL_2_EVIDENCE),
    OcrCorrection("interval 2", "fitted_deg_s", 0, 0.444, 0.414, _INTERVAL_2_EVIDENCE),
)

#: The intervals by label, read-only.
PAPER_INTERVALS: Mapping[str, PaperInterval] = MappingProxyType({iv.label: iv for iv in INTERVALS})


def as_json_document() -> dict[str, object]:
    """The measurements in the JSON upload format of the service (no published results).

    Returns
    -------
    dict
        ``{"name": str, "intervals": [{"label", "t0" (ISO date), "t_days", "omega1_deg_s"}]}``.
    """
    return {
        "name": DATASET_NAME,
        "intervals": [
            {
                "label": iv.label,
                "t0": iv.t0.isoformat(),
                "t_days": list(iv.t_days),
                "omega1_deg_s": list(iv.omega1_deg_s),
            }
            for iv in INTERVALS
        ],
    }


def as_json_bytes() -> bytes:
    """:func:`as_json_document` encoded as UTF-8 JSON, the bytes stored as the upload."""
    return json.dumps(as_json_document(), ensure_ascii=False, indent=2).encode("utf-8")
