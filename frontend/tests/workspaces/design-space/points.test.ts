import { describe, expect, it } from "vitest";

import type { PlotPoint } from "../../../src/charts/plot";
import type { CurvePoint } from "../../../src/workspaces/design-space/coaxial-api";
import {
  MAX_CURVES,
  cellLabel,
  pointOfClick,
  togglePoint,
} from "../../../src/workspaces/design-space/useDesignSpace";
import { designMap } from "./fixtures";

function click(meta: Record<string, unknown> | null, x: number, y: number): PlotPoint {
  return { group: null, traceName: null, meta, x, y, pointIndex: 0 };
}

describe("pointOfClick", () => {
  it("picks a candidate marker with its rank", () => {
    const point = pointOfClick(
      click({ role: "candidate", label: "G", rank: 1 }, 0.02, 0.9),
      designMap(),
    );
    expect(point).toEqual({ label: "G", delta_a: 0.9, delta_c: 0.02, rank: 1 });
  });

  it("picks a heatmap cell: x is Δ_C, y is Δ_A", () => {
    const point = pointOfClick(click({ role: "map" }, 0.1, 0.5), designMap());
    expect(point).toEqual({ label: cellLabel(0.5, 0.1), delta_a: 0.5, delta_c: 0.1, rank: null });
    expect(point?.label).toBe("cell Δ_A 0.5, Δ_C 0.1");
  });

  it("ignores the line and unknown traces", () => {
    expect(pointOfClick(click({ role: "line" }, 0, 0), designMap())).toBeNull();
    expect(pointOfClick(click(null, 0, 0), designMap())).toBeNull();
    expect(pointOfClick(click({ role: "candidate", label: "Z" }, 0, 0), designMap())).toBeNull();
  });
});

describe("togglePoint", () => {
  const p = (label: string): CurvePoint => ({ label, delta_a: 0.1, delta_c: 0.01, rank: null });

  it("adds a new point and removes a shown one", () => {
    const shown = togglePoint([p("a")], p("b"));
    expect(shown.map((x) => x.label)).toEqual(["a", "b"]);
    expect(togglePoint(shown, p("a")).map((x) => x.label)).toEqual(["b"]);
  });

  it("keeps at most MAX_CURVES, dropping the oldest", () => {
    let shown = Array.from({ length: MAX_CURVES }, (_, i) => p(`p${i}`));
    shown = togglePoint(shown, p("new"));
    expect(shown).toHaveLength(MAX_CURVES);
    expect(shown[0]?.label).toBe("p1");
    expect(shown.at(-1)?.label).toBe("new");
  });
});
