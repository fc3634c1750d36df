import { describe, expect, it } from "vitest";

import {
  fullTitle,
  shortenedTitle,
  visibleText,
  withFittedTitle,
} from "../../src/charts/title-fit";

// Every character 8 px wide at 16 px: widths are character counts × fontPx / 2.
// eslint-disable-next-line @typescript-eslint/no-misused-spread -- code points are the characters here
const measure = (text: string, fontPx: number): number => [...text].length * (fontPx / 2);

const LONG = "Residuals ω₁ − Ω(tᵢ) (band: ±0.005 deg/s measurement accuracy)";

describe("titles fitted to the chart's width", () => {
  it("keeps a title that fits", () => {
    expect(shortenedTitle("Decay of ω₁", 200, 16, measure)).toBe("Decay of ω₁");
  });

  it("cuts a long title between words, with an ellipsis, within the width", () => {
    const short = shortenedTitle(LONG, 200, 16, measure);
    expect(short.endsWith("…")).toBe(true);
    expect(measure(visibleText(short), 16)).toBeLessThanOrEqual(200);
    expect(LONG.startsWith(short.slice(0, -1))).toBe(true);
    expect(short).toBe("Residuals ω₁ − Ω(tᵢ)…");
  });

  it("never cuts inside an entity or a tag, and fits each line of a title apart", () => {
    const escaped = "interval &lt;a&gt; long label &amp; more words here";
    const short = shortenedTitle(escaped, 120, 16, measure);
    expect(short).not.toMatch(/&[#\w]*…$/);
    expect(measure(visibleText(short), 16)).toBeLessThanOrEqual(120);
    const lines = shortenedTitle(`Short<br>${LONG}`, 200, 16, measure);
    expect(lines.startsWith("Short<br>Residuals")).toBe(true);
  });

  it("fits the title and the subtitle of a layout and keeps the rest", () => {
    const layout = {
      title: { text: LONG, x: 0, font: { size: 15 }, subtitle: { text: LONG, font: { size: 12 } } },
      margin: { t: 88 },
    };
    const fitted = withFittedTitle(layout, 300, measure);
    const title = fitted["title"] as { text: string; x: number; subtitle: { text: string } };
    expect(measure(title.text, 15)).toBeLessThanOrEqual(300);
    expect(measure(title.subtitle.text, 12)).toBeLessThanOrEqual(300);
    expect(title.subtitle.text.length).toBeGreaterThan(title.text.length);
    expect(title.x).toBe(0);
    expect(fitted["margin"]).toEqual({ t: 88 });
    expect(layout.title.text).toBe(LONG); // the server's figure is not changed
    expect(fullTitle(layout)).toBe(`${LONG} — ${LONG}`);
    expect(withFittedTitle(layout, 2000, measure)).toBe(layout);
  });
});
