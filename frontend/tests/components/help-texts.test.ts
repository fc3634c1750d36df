import { describe, expect, it } from "vitest";

import { quantityHelp } from "../../src/components/help-texts";
import jobResults from "../../src/workspaces/jobs/ResultSummary.tsx?raw";
import orientationResults from "../../src/workspaces/orientation/OrientationResults.tsx?raw";
import spinDecaySummary from "../../src/workspaces/spin-decay/SummaryCard.tsx?raw";

// The summary cards of derived quantities: the spin-decay summary, the orientation results and
// the job results. Their stats are read from the components' source, so a stat added to a card
// without a line of help fails here (the e2e layout test checks the drawn cards' tooltips).
const SOURCES: Readonly<Record<string, string>> = {
  "spin-decay/SummaryCard.tsx": spinDecaySummary,
  "orientation/OrientationResults.tsx": orientationResults,
  "jobs/ResultSummary.tsx": jobResults,
};
const CARDS = Object.keys(SOURCES);

function source(card: string): string {
  return SOURCES[card] ?? "";
}

/** Every stat of a card: `<Stat label="…"` and `<dt title={quantityHelp("…")}`. */
function statsOf(text: string): { labels: string[]; unlabelled: string[] } {
  const labels: string[] = [];
  const unlabelled: string[] = [];
  for (const match of text.matchAll(/<Stat\b([^>]*?)\/>/gs)) {
    const label = /\blabel="([^"]+)"/.exec(match[1] ?? "");
    if (label?.[1] === undefined) unlabelled.push(match[0]);
    else labels.push(label[1]);
  }
  for (const match of text.matchAll(/<dt\b[^>]*>/gs)) {
    const help = /title=\{quantityHelp\((?:"([^"]+)"|label)\)\}/.exec(match[0]);
    if (help === null) unlabelled.push(match[0]);
    else if (help[1] !== undefined) labels.push(help[1]);
  }
  return { labels, unlabelled };
}

const STATS = CARDS.flatMap((card) => statsOf(source(card)).labels.map((l) => [card, l]));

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
