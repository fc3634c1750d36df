"""The fit of (4.2) against the published Salyut-7–Kosmos-1686 table (§4 of the damping paper).

The paper lists, for six intervals, the measured ω₁, the fitted τ̃ and σ, and the fitted values
Ω̃(tᵢ). Refitting the measurements by unweighted least squares, as the paper describes,
reproduces τ̃ of all six intervals and Ω̃ of five to the printed precision, once one misread
digit of interval 2 is corrected (0.410/0.414 read as 0.440/0.444; the tests below show both
readings). The listing is not self-consistent in two places, pinned below and explained in
``spinlab/examples/SALYUT7_NOTES.md``:

* interval 4: τ̃ and the first five Ω̃ are reproduced, the last printed Ω̃ (0.142 at 9 d) is not
  on the printed curve, which gives 0.158 there (0.142 is its value at 10 d);
* σ: no printed σ equals [L/N]^½, neither from our fit nor from the paper's own ω₁ and Ω̃;
  they are 1.5–4.3 times larger, and no other normalisation of L reproduces them.

The mean (8.5 d) and deviation (1.46 d) of τ̃ are reproduced, from the printed τ̃ and from the
refit.

Tolerances: the paper prints τ̃ to 0.01 d and Ω̃ to 0.001 deg/s, so agreement is half a unit of
the last printed digit (0.005 d, 0.0005 deg/s); values the paper does not reproduce are pinned
to our own result to 1e-4.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from numpy.typing import NDArray

from spinlab.examples.salyut7 import (
    INTERVALS,
    MEASUREMENT_ACCURACY_DEG_S,
    OCR_CORRECTIONS,
    PaperInterval,
)
from spinlab.fitting.spin_decay import IntervalFit, fit_interval
from spinlab.fitting.tau_summary import summarize_taus

DAY = 86_400.0
DEG = math.pi / 180.0
TAU_ATOL_DAYS = 0.005
OMEGA_ATOL_DEG_S = 0.0005
BY_LABEL = {iv.label: iv for iv in INTERVALS}
ALL_FITTED_CONSISTENT = [
    "interval 1",
    "interval 2",
    "interval 3",
    "interval 5",
    "interval 6",
]


def _fit(iv: PaperInterval, sigma_deg_s: float | None = None) -> IntervalFit:
    return fit_interval(
        np.array(iv.t_days) * DAY,
        np.array(iv.omega1_deg_s) * DEG,
        sigma_rad_s=None if sigma_deg_s is None else sigma_deg_s * DEG,
    )


def _deg(values: NDArray[np.float64]) -> NDArray[np.float64]:
    out: NDArray[np.float64] = values / DEG
    return out


def _as_read(label: str) -> PaperInterval:
    """The interval with the text's values, before the corrections."""
    iv = BY_LABEL[label]
    fields = {
        "omega1_deg_s": list(iv.omega1_deg_s),
        "fitted_deg_s": list(iv.fitted_deg_s),
    }
    for c in OCR_CORRECTIONS:
        if c.label == label:
            assert fields[c.field][c.index] == c.corrected
            fields[c.field][c.index] = c.as_read
    return replace(
        iv,
        omega1_deg_s=tuple(fields["omega1_deg_s"]),
        fitted_deg_s=tuple(fields["fitted_deg_s"]),
    )


@pytest.mark.parametrize("iv", INTERVALS, ids=lambda iv: iv.label)
def test_tau_reproduces_the_paper(iv: PaperInterval) -> None:
    assert _fit(iv).tau_s / DAY == pytest.approx(iv.tau_days, abs=TAU_ATOL_DAYS)


@pytest.mark.parametrize("label", ALL_FITTED_CONSISTENT)
def test_fitted_values_reproduce_the_paper(label: str) -> None:
    iv = BY_LABEL[label]
    np.testing.assert_allclose(
        _deg(_fit(iv).fitted_rad_s), iv.fitted_deg_s, rtol=0, atol=OMEGA_ATOL_DEG_S
    )


@pytest.mark.parametrize("label", ALL_FITTED_CONSISTENT)
def test_printed_fitted_values_lie_on_the_printed_curve(label: str) -> None:
    """Self-consistency of the listing: Ω̃ = Ω₀·exp(−t/τ̃) with the printed τ̃ and the best Ω₀."""
    iv = BY_LABEL[label]
    e = np.exp(-np.array(iv.t_days) / iv.tau_days)
    printed = np.array(iv.fitted_deg_s)
    omega0 = float(printed @ e / (e @ e))
    np.testing.assert_allclose(omega0 * e, printed, rtol=0, atol=OMEGA_ATOL_DEG_S)


def test_interval_2_as_read_does_not_reproduce_the_paper() -> None:
    """Interval 2 as the text reads it (ω₁ = 0.440, 0.340, 0.278, 0.227 at 0, 2, 3, 5 d; Ω̃ =
    0.444, 0.326, 0.289, 0.227): the least-squares τ is 7.26 d, not 8.33 d, and the printed Ω̃
    are not one exponential — successive ratios imply τ = 6.47 d (0→2 d), 8.30 d (2→3 d) and
    8.28 d (3→5 d); the curve through the last three starts at 0.414, not 0.444.

    The printed τ̃ lies inside our unweighted 95% interval of this reading (four points, two
    degrees of freedom), so the data alone would not exclude it, but with the quoted accuracy
    0.005 deg/s as sigma it is excluded; together with the ratios this is why the digit is
    corrected (see OCR_CORRECTIONS).
    """
    iv = _as_read("interval 2")
    assert iv.omega1_deg_s[0] == 0.440 and iv.fitted_deg_s[0] == 0.444
    fit = _fit(iv)
    assert fit.tau_s / DAY == pytest.approx(7.2607, abs=1e-4)
    np.testing.assert_allclose(
        _deg(fit.fitted_rad_s), [0.43950, 0.33368, 0.29075, 0.22074], rtol=0, atol=1e-4
    )
    lo, hi = fit.tau_ci95_s
    assert lo is not None and hi is not None
    assert lo / DAY < iv.tau_days < hi / DAY
    _, w_hi = _fit(iv, MEASUREMENT_ACCURACY_DEG_S).tau_ci95_s
    assert w_hi is not None and w_hi / DAY < iv.tau_days

    t = np.array(iv.t_days)
    printed = np.array(iv.fitted_deg_s)
    implied = np.diff(t) / np.log(printed[:-1] / printed[1:])
    np.testing.assert_allclose(implied, [6.474, 8.301, 8.282], rtol=0, atol=1e-3)
    assert printed[1] * math.exp(t[1] / iv.tau_days) == pytest.approx(0.4145, abs=1e-4)


def test_interval_2_corrected_digit_reproduces_tau_and_all_fitted_values() -> None:
    """With ω₁(0) = 0.410 the refit gives τ = 8.333 d and Ω̃ = 0.414, 0.326, 0.289, 0.227: the
    printed τ̃, the printed last three Ω̃, and the first with the same 1 → 4 misreading."""
    fit = _fit(BY_LABEL["interval 2"])
    assert fit.tau_s / DAY == pytest.approx(8.3332, abs=1e-4)
    np.testing.assert_allclose(
        _deg(fit.fitted_rad_s), [0.41384, 0.32553, 0.28872, 0.22712], rtol=0, atol=1e-4
    )
    assert np.all(np.round(_deg(fit.fitted_rad_s)[1:], 3) == (0.326, 0.289, 0.227))


def test_interval_4_last_printed_fitted_value_is_off_the_curve() -> None:
    """Interval 4 (t₀ = 23.10.1986): τ̃ = 9.58 d and the first five Ω̃ are reproduced; at
    t − t₀ = 9 d the curve gives 0.158 deg/s (ours and the paper's own), the listing prints
    0.142, which is the curve's value at 10 d. The fit itself used 9 d: with 10 d the
    least-squares τ would be 10.01 d."""
    iv = BY_LABEL["interval 4"]
    fit = _fit(iv)
    assert fit.tau_s / DAY == pytest.approx(iv.tau_days, abs=TAU_ATOL_DAYS)
    fitted = _deg(fit.fitted_rad_s)
    np.testing.assert_allclose(fitted[:-1], iv.fitted_deg_s[:-1], rtol=0, atol=OMEGA_ATOL_DEG_S)
    assert fitted[-1] == pytest.approx(0.1579, abs=1e-4)
    assert iv.fitted_deg_s[-1] == 0.142
    omega0 = fit.omega0_rad_s / DEG
    assert omega0 * math.exp(-10.0 / iv.tau_days) == pytest.approx(0.142, abs=OMEGA_ATOL_DEG_S)
    shifted = fit_interval(np.array([*iv.t_days[:-1], 10.0]) * DAY, np.array(iv.omega1_deg_s) * DEG)
    assert shifted.tau_s / DAY == pytest.approx(10.01, abs=TAU_ATOL_DAYS)


#: σ = [L/N]^½ of our fit, deg/s, and the printed σ.
SIGMA_COMPUTED = [0.00775, 0.00921, 0.01705, 0.01411, 0.01183, 0.00257]
SIGMA_PRINTED = [0.011, 0.022, 0.048, 0.060, 0.040, 0.004]


def test_printed_sigma_is_not_the_root_mean_square_residual() -> None:
    """σ = [L/N]^½ of our fit is 0.0078, 0.0092, 0.0171, 0.0141, 0.0118, 0.0026 deg/s; the
    paper prints 0.011, 0.022, 0.048, 0.060, 0.040, 0.004, larger by factors 1.4 to 4.3. The
    paper's own ω₁ and Ω̃ give nearly the same [L/N]^½ as our fit (to 0.0021 deg/s; interval 4,
    whose last printed Ω̃ is off, differs most), so the discrepancy is in the printed σ, not in
    the fit."""
    assert [iv.sigma_deg_s for iv in INTERVALS] == SIGMA_PRINTED
    ours = np.array([_fit(iv).sigma_rad_s / DEG for iv in INTERVALS])
    np.testing.assert_allclose(ours, SIGMA_COMPUTED, rtol=0, atol=1e-5)
    theirs = np.array(
        [
            math.sqrt(np.mean((np.array(iv.omega1_deg_s) - np.array(iv.fitted_deg_s)) ** 2))
            for iv in INTERVALS
        ]
    )
    np.testing.assert_allclose(theirs, ours, rtol=0, atol=0.0021)
    ratio = np.array(SIGMA_PRINTED) / ours
    assert np.all(ratio > 1.4)
    np.testing.assert_allclose(ratio.max(), 4.25, atol=0.01)


@pytest.mark.parametrize("dof_offset", [0, 1, 2])
def test_no_normalisation_of_the_residual_sum_reproduces_the_printed_sigma(
    dof_offset: int,
) -> None:
    """Each of [L/N]^½, [L/(N − 1)]^½, [L/(N − 2)]^½ and L^½ misses at least three of the six
    printed σ by more than 25%."""
    misses = 0
    misses_sqrt_l = 0
    for iv, printed in zip(INTERVALS, SIGMA_PRINTED, strict=True):
        fit = _fit(iv)
        rss = float(np.sum((fit.residuals_rad_s / DEG) ** 2))
        candidate = math.sqrt(rss / (fit.n_points - dof_offset))
        misses += abs(candidate / printed - 1.0) > 0.25
        misses_sqrt_l += abs(math.sqrt(rss) / printed - 1.0) > 0.25
    assert misses >= 3
    assert misses_sqrt_l >= 3


def test_paper_mean_and_deviation_are_reproduced_by_the_refit() -> None:
    """The printed τ̃ give the paper's 8.5 d and 1.46 d, and so do the refitted τ. The χ² test
    of one common τ rejects it (p ~ 1e-9), which puts a number on the paper's remark on the
    unexpectedly large spread."""
    printed = summarize_taus([iv.tau_days * DAY for iv in INTERVALS], [None] * 6)
    assert printed.tau_mean_s is not None and printed.tau_std_s is not None
    assert printed.tau_mean_s / DAY == pytest.approx(8.5, abs=0.005)
    assert printed.tau_std_s / DAY == pytest.approx(1.46, abs=0.005)
    assert printed.tau_weighted_s is None

    fits = [_fit(iv) for iv in INTERVALS]
    refit = summarize_taus([f.tau_s for f in fits], [f.tau_stderr_s for f in fits])
    assert refit.tau_mean_s is not None and refit.tau_std_s is not None
    assert refit.tau_mean_s / DAY == pytest.approx(8.5, abs=0.005)
    assert refit.tau_std_s / DAY == pytest.approx(1.46, abs=0.005)
    assert refit.chi2 == pytest.approx(51.32, abs=0.01)
    assert refit.dof == 5
    assert refit.p_value is not None and refit.p_value < 1e-8
