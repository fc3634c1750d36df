import { describe, expect, it } from "vitest";

import { quantityHelp } from "../../src/components/help-texts";
import jobResults from "../../src/workspaces/jobs/ResultSummary.tsx?raw";
import orientationResults from "../../src/workspaces/orientation/OrientationResults.tsx?raw";
import spinDecaySummary from "../../src/workspaces/spin-decay/SummaryCard.tsx?raw";

// Every label of a derived quantity on the summary cards (the spin-decay summary, the orientation
// results, the job results); the e2e layout test checks the drawn cards carry the tooltips.
const CARD_LABELS = [
  "Applicability domain",
  "Cells that failed",
  "Constant inertia (Δ_A = Δ_C = 0)",
  "Drift of h + E_d (relative)",
  "Duration",
  "Final ω₁",
  "Mean ± standard deviation",
  "Mean τ ± sd",
  "Metric over the map (full equations)",
  "Range",
  "Segments · samples · evaluations",
  "Slope k = A/C₁ of (4.10)",
  "Valid samples",
  "Weighted mean τ",
  "drift of h + E_d",
  "drift of h + E_d − W",
  "deviation from (2.8) before → after a resonance",
  "τ = 1/(εα + k/A) of (3.1)",
  "local τ start → end",
  "max |trend − averaged| / averaged",
  "synchronous limit",
  "Ω start → end",
  "β₀ at Ω(0)",
  "τ = 1/(εα) of (3.1)",
  "τ = b²/(εa), κ₂ = 0 limit",
  "τ fitted to the averaged law",
  "τ fitted to ω₁ (4.2)",
  "τ fitted to ω₁(t), full equations",
  "χ² / dof (one τ)",
  "ω₁ start → end",
];

describe("help text of the derived quantities on the cards", () => {
  it("finds the stats of every card", () => {
    for (const card of CARDS) expect(statsOf(source(card)).labels.length).toBeGreaterThan(3);
  });

  it.each(CARDS)("every stat of %s has a literal label and its dt a help title", (card) => {
    expect(statsOf(source(card)).unlabelled).toEqual([]);
  });

  it.each(STATS)("%s: %s has one line of help", (_card, label) => {
    const help = quantityHelp(label);
    expect(help).toBeTruthy();
    expect(help).not.toContain("\n");
  });

  it("explains the synchronous limit", () => {
    expect(quantityHelp("synchronous limit")).toMatch(/largest resonance/);
  });
});
