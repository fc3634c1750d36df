import { describe, expect, it } from "vitest";

import {
  type Figure,
  groupColours,
  parseFigure,
  withHiddenGroups,
  withUiRevision,
  withXRange,
  xRangeFromRelayout,
} from "../../src/charts/figure";

const decay: Figure = {
  data: [
    { type: "scatter", mode: "markers", name: "1", legendgroup: "1", marker: { color: "#1f77b4" } },
    { type: "scatter", mode: "lines", name: "1 fit", legendgroup: "1", line: { color: "#aaaaaa" } },
    { type: "scatter", mode: "markers", name: "2", legendgroup: "2", line: { color: "#ff7f0e" } },
    { type: "scatter", mode: "lines", name: "model", visible: false },
  ],
  layout: { xaxis: { title: { text: "t − t₀ (days)" } }, shapes: [{ type: "rect" }] },
};

describe("parseFigure", () => {
  it("accepts a figure and defaults a missing layout", () => {
    const figure = parseFigure({ data: [{ type: "scatter" }] });
    expect(figure.data).toHaveLength(1);
    expect(figure.layout).toEqual({});
  });

  it.each([
    [null, "figure: expected an object"],
    [{ layout: {} }, "figure.data: expected an array"],
    [{ data: [1] }, "figure.data[0]: expected a trace object"],
    [{ data: [], layout: [] }, "figure.layout: expected an object"],
  ])("rejects %j", (value, message) => {
    expect(() => parseFigure(value)).toThrow(message);
  });
});

describe("legend groups", () => {
  it("takes each group's first explicit marker or line colour", () => {
    expect([...groupColours(decay)]).toEqual([
      ["1", "#1f77b4"],
      ["2", "#ff7f0e"],
    ]);
  });

  it("hides the traces of hidden groups as legend-only and leaves others alone", () => {
    const traces = withHiddenGroups(decay.data, new Set(["2"]));
    expect(traces.map((trace) => trace["visible"])).toEqual([true, true, "legendonly", false]);
    // the server's figure is not modified
    expect(decay.data[2]?.["visible"]).toBeUndefined();
  });
});

describe("layout view state", () => {
  it("adds a UI revision unless the server set one", () => {
    expect(withUiRevision({}, "fit-1")["uirevision"]).toBe("fit-1");
    expect(withUiRevision({ uirevision: "server" }, "fit-1")["uirevision"]).toBe("server");
  });

  it("sets a linked x range and keeps the axis title", () => {
    const layout = withXRange(decay.layout, [1, 4]);
    expect(layout["xaxis"]).toEqual({
      title: { text: "t − t₀ (days)" },
      autorange: false,
      range: [1, 4],
    });
    expect(layout["shapes"]).toBe(decay.layout["shapes"]);
  });

  it("returns to autorange and drops a previous range", () => {
    const zoomed = withXRange(decay.layout, [1, 4]);
    expect(withXRange(zoomed, "auto")["xaxis"]).toEqual({
      title: { text: "t − t₀ (days)" },
      autorange: true,
    });
  });

  it("leaves the layout as sent without a linked range", () => {
    expect(withXRange(decay.layout, null)).toEqual(decay.layout);
  });
});

describe("xRangeFromRelayout", () => {
  it.each([
    [{ "xaxis.range[0]": 1.5, "xaxis.range[1]": 7 }, [1.5, 7]],
    [{ "xaxis.range": [0, 2] }, [0, 2]],
    [
      { "xaxis.range[0]": "1986-10-01", "xaxis.range[1]": "1986-10-09" },
      ["1986-10-01", "1986-10-09"],
    ],
    [{ "xaxis.autorange": true }, "auto"],
    [{ "yaxis.range[0]": 0, "yaxis.range[1]": 1 }, null],
    [{ "xaxis.range[0]": Number.NaN, "xaxis.range[1]": 1 }, null],
    [{}, null],
  ])("reads %j as %j", (event, expected) => {
    expect(xRangeFromRelayout(event)).toEqual(expected);
  });
});

describe("the server's plotly config", () => {
  it("is read with the figure", () => {
    const config = { displaylogo: false, showSendToCloud: false };
    expect(parseFigure({ data: [], layout: {}, config }).config).toEqual(config);
    expect(() => parseFigure({ data: [], config: [] })).toThrow(
      "figure.config: expected an object",
    );
  });
});
