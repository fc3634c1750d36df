import { describe, expect, it } from "vitest";

import { legendClick } from "../../src/charts/plot";

const DATA = [{ name: "A measured", legendgroup: "A" }, { name: "no group" }];

describe("legendClick", () => {
  it("gives the curve's group to the handler and keeps plotly from toggling it", () => {
    const groups: string[] = [];
    expect(legendClick(DATA, 0, (group) => groups.push(group))).toBe(false);
    expect(groups).toEqual(["A"]);
  });

  it("leaves the toggle to plotly for a curve of no group, or without a handler", () => {
    const groups: string[] = [];
    expect(legendClick(DATA, 1, (group) => groups.push(group))).toBe(true);
    expect(legendClick(DATA, 0, undefined)).toBe(true);
    expect(groups).toEqual([]);
  });
});
