// One line on what each derived quantity of a summary card is, shown as the tooltip of its
// label ("synchronous limit" alone told an analyst nothing). Keyed by the label as shown.

export const QUANTITY_HELP: Readonly<Record<string, string>> = {
  // Spin decay
  "Mean τ ± sd":
    "Mean of the intervals' decay times τ of the fit (4.2), ± their sample standard deviation",
  "Weighted mean τ":
    "Mean of the intervals' τ weighted by 1/stderr², ± the standard error of that mean",
  "χ² / dof (one τ)":
    "χ² of the hypothesis that one τ fits every interval, over its degrees of freedom; p is its probability",
  "Applicability domain":
    "Spin rates where the exponential law (4.1) holds: above the largest resonance (2.7), where cos²β₀ ≥ 0.99",
  // Orientation regime
  "τ fitted to ω₁ (4.2)": "Decay time of the exponential (4.2) fitted to ω₁ of the full equations",
  "τ fitted to the averaged law":
    "Decay time of the exponential (4.2) fitted to the averaged law (2.8)",
  "τ = b²/(εa), κ₂ = 0 limit":
    "Decay time of the closed form (3.4) of the flywheel damper without a spring",
  "τ = 1/(εα + k/A) of (3.1)":
    "Decay time of the closed form (3.1) of the fluid damper with the dissipative moment −kω₁",
  "deviation from (2.8) before → after a resonance":
    "Largest |full / averaged − 1| of the per-revolution means before the first passage of a resonance and after it",
  "ω₁ start → end": "Spin rate about the symmetry axis at the first and the last output time",
  "max |trend − averaged| / averaged":
    "Largest relative gap between the per-revolution mean of ω₁ and the averaged law: O(ε) by averaging",
  "drift of h + E_d":
    "Relative change of the conserved energy-like integral: how well the integrator kept it",
  "drift of h + E_d − W":
    "Relative change of the energy-like integral plus the damper's losses minus the work of the external moment",
  "β₀ at Ω(0)":
    "Tilt of the precession axis from the local vertical at the initial spin rate (2.3)",
  "synchronous limit":
    "Time the averaged law takes to bring |Ω| down to the largest resonance of (2.7); the theory ends there",
  "local τ start → end": "Local decay time −Ω/Ω̇ of the averaged law at the start and the end",
  "τ = 1/(εα) of (3.1)": "Decay time of the closed-form exponential (3.1) of the damper",
  "Ω start → end": "Spin rate of the averaged law at the first and the last output time",
  "resonances passed (2.7)":
    "Resonances of (2.7) the exact average crossed during the run, and the time of the first",
  "linear moment, k/A":
    "Coefficient of the dissipative moment −kω₁ (the form of the eddy-current moment) that alone gives the observed τ: k/A = 1/τ",
  "linear moment, k": "The same coefficient for the given axial moment of inertia A",
  "constant moment, M_c/A":
    "Constant moment about the symmetry axis that alone takes Ω₀ to Ω₀e^(−T/τ) over the interval",
  "constant moment, M_c": "The same moment for the given axial moment of inertia A",
  "largest gap, line − (4.2)":
    "Most the constant moment's straight line and the exponential (4.2) differ over the interval: rates measured this precisely tell the two apart",
  // Jobs
  "Mean ± standard deviation": "Sample mean of the valid samples ± their sample standard deviation",
  Range: "Smallest and largest valid sample",
  "Valid samples": "Samples whose computation succeeded; the statistics use these only",
  "Metric over the map (full equations)":
    "Smallest and largest value of the chosen nutation metric over the cells that succeeded",
  "Constant inertia (Δ_A = Δ_C = 0)": "The metric without any change of inertia, for reference",
  "Slope k = A/C₁ of (4.10)": "Slope of the line Δ_A = k·Δ_C between the regions D and N",
  "Cells that failed": "Cells whose integration did not reach the end of the burn",
  "τ fitted to ω₁(t), full equations":
    "Decay time of the exponential (4.2) fitted to ω₁ of the full equations",
  Duration: "Length of the simulated run",
  "Final ω₁": "Spin rate about the symmetry axis at the end of the run",
  "Drift of h + E_d (relative)":
    "Relative change of the conserved energy-like integral: how well the integrator kept it",
  "Segments · samples · evaluations":
    "Integration segments, output samples and right-hand-side evaluations of the run",
  // Watch refits
  "Revision refitted":
    "The dataset's revision (its appends so far) whose current interval was refitted",
  "Points of the current interval":
    "Measurements of the interval after the last spin-up that the refit used",
  τ: "Decay time of the exponential (4.2) fitted to the current interval",
  "Re-spin due after the last measurement":
    "Time from the last measurement until |Ω| is forecast to reach the re-spin threshold at the watch's confidence",
};

/** The help line of a card's quantity, if it has one. */
export function quantityHelp(label: string): string | undefined {
  return QUANTITY_HELP[label];
}
