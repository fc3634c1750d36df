import { describe, expect, it } from "vitest";

import type { Figure } from "../../../src/charts/figure";
import type { PlotPoint } from "../../../src/charts/plot";
import {
  clickedMeasurement,
  excludedIndices,
  exclusionsOf,
  figureText,
  toggledExclusion,
} from "../../../src/workspaces/spin-decay/outliers";
import { intervalFit } from "../../fixtures";

// The shape of the server's decay figure: kept points, the curve, and the excluded points of
// interval 4 in a trace of their own (so their index in the trace is not their index).
const decay: Figure = {
  data: [
    {
      meta: { interval: "interval 4", role: "measured" },
      customdata: [
        ["interval 4", 0, ""],
        ["interval 4", 1, ""],
        ["interval 4", 3, "outside domain"],
      ],
    },
    { meta: { interval: "interval 4", role: "fit" } },
    { meta: { interval: "interval 4", role: "excluded" }, customdata: [["interval 4", 2, ""]] },
  ],
  layout: {},
};

function click(meta: Record<string, unknown> | null, pointIndex: number): PlotPoint {
  return { group: "interval 4", traceName: null, meta, x: 0, y: 0, pointIndex };
}

describe("clickedMeasurement", () => {
  it("names the point by the figure's customdata, not by its place in the trace", () => {
    expect(
      clickedMeasurement(decay, click({ interval: "interval 4", role: "measured" }, 2)),
    ).toEqual({ interval: "interval 4", index: 3 });
    expect(
      clickedMeasurement(decay, click({ interval: "interval 4", role: "excluded" }, 0)),
    ).toEqual({ interval: "interval 4", index: 2 });
  });

  it("ignores clicks on curves, on traces without meta and past the customdata", () => {
    expect(clickedMeasurement(decay, click({ interval: "interval 4", role: "fit" }, 0))).toBeNull();
    expect(clickedMeasurement(decay, click(null, 0))).toBeNull();
    expect(
      clickedMeasurement(decay, click({ interval: "interval 4", role: "measured" }, 9)),
    ).toBeNull();
    expect(
      clickedMeasurement(decay, click({ interval: "interval 9", role: "measured" }, 0)),
    ).toBeNull();
  });
});

describe("labels in figures", () => {
  it("decodes the server's inert form of a label back to what was typed", () => {
    expect(figureText("&lt;b&gt; &#34;R&amp;D&#34; &#39;50&#37;&#39;")).toBe(`<b> "R&D" '50%'`);
    expect(figureText("&amp;lt;")).toBe("&lt;");
    const hostile: Figure = {
      data: [
        {
          meta: { interval: "<i>x</i>", role: "measured" },
          customdata: [["&lt;i&gt;x&lt;/i&gt;", 0, ""]],
        },
      ],
      layout: {},
    };
    const point = { group: null, traceName: null, x: 0, y: 0, pointIndex: 0 };
    expect(
      clickedMeasurement(hostile, { ...point, meta: { interval: "<i>x</i>", role: "measured" } }),
    ).toEqual({ interval: "<i>x</i>", index: 0 });
  });
});

describe("exclusions", () => {
  it("adds a point that is in, takes out one that is", () => {
    const a = { interval: "1", index: 2 };
    const b = { interval: "2", index: 0 };
    expect(toggledExclusion([a], b)).toEqual([a, b]);
    expect(toggledExclusion([a, b], { interval: "1", index: 2 })).toEqual([b]);
  });

  it("reads a stored fit's exclusions, and none from a fit stored before them", () => {
    expect(exclusionsOf({ excluded_points: [{ interval: "x", index: 1 }, { bad: 1 }] })).toEqual([
      { interval: "x", index: 1 },
    ]);
    expect(exclusionsOf({ lambda: 0.056 })).toEqual([]);
    expect(excludedIndices(intervalFit({ excluded: [false, true, true] }))).toEqual([1, 2]);
    expect(excludedIndices(intervalFit())).toEqual([]);
  });
});
