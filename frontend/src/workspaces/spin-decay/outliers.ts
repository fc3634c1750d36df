// Excluded points (outliers) of a fit: which point a click on the decay or residual chart
// named, and the exclusion list with that point added or taken out again. The server's figures
// put `[interval label, index in the interval, note]` in every point's customdata, so the
// point is named by the figure itself, not by where it happens to sit in a trace.

import type { FitOptions, IntervalFit } from "./spin-decay-api";
import type { Figure } from "../../charts/figure";
import type { PlotPoint } from "../../charts/plot";

export type ExcludedPoint = NonNullable<FitOptions["excluded_points"]>[number];

/** Traces whose points are measurements (kept or excluded), not fitted curves or bands. */
const POINT_ROLES: ReadonlySet<string> = new Set(["measured", "excluded", "residual"]);

/**
 * A label as the analyst typed it, from its form in a figure: the server writes labels in
 * figures as plotly-inert text, `&`, `<`, `>`, quotes and `%` as entities (figures/plotly_json).
 */
export function figureText(text: string): string {
  return text
    .replace(/&#(\d+);/g, (_, code: string) => String.fromCodePoint(Number(code)))
    .replace(/&lt;/g, "<")
    .replace(/&gt;/g, ">")
    .replace(/&amp;/g, "&");
}

function isRecord(value: unknown): value is Readonly<Record<string, unknown>> {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

/** The measurement a click on `figure` landed on, or null (a curve, a band, no customdata). */
export function clickedMeasurement(figure: Figure, point: PlotPoint): ExcludedPoint | null {
  const meta = point.meta;
  if (meta === null || typeof meta["role"] !== "string" || !POINT_ROLES.has(meta["role"])) {
    return null;
  }
  const trace = figure.data.find((candidate) => {
    const traceMeta = candidate["meta"];
    return (
      isRecord(traceMeta) &&
      traceMeta["role"] === meta["role"] &&
      traceMeta["interval"] === meta["interval"]
    );
  });
  const customdata = trace?.["customdata"];
  if (!Array.isArray(customdata)) return null;
  const entry: unknown = customdata[point.pointIndex];
  if (!Array.isArray(entry)) return null;
  const [interval, index] = entry as unknown[];
  if (typeof interval !== "string" || typeof index !== "number" || !Number.isInteger(index)) {
    return null;
  }
  return { interval: figureText(interval), index };
}

function samePoint(a: ExcludedPoint, b: ExcludedPoint): boolean {
  return a.interval === b.interval && a.index === b.index;
}

/** `current` with `point` taken out when it is in, added otherwise (in interval, index order
 *  of the request, so two fits with the same exclusions have the same options). */
export function toggledExclusion(
  current: readonly ExcludedPoint[],
  point: ExcludedPoint,
): ExcludedPoint[] {
  if (current.some((p) => samePoint(p, point))) return current.filter((p) => !samePoint(p, point));
  return [...current, point];
}

/** The excluded points of a fit's options (a fit stored before exclusions has none). */
export function exclusionsOf(options: Readonly<Record<string, unknown>>): ExcludedPoint[] {
  const raw = options["excluded_points"];
  if (!Array.isArray(raw)) return [];
  return raw.flatMap((entry: unknown) =>
    isRecord(entry) && typeof entry["interval"] === "string" && typeof entry["index"] === "number"
      ? [{ interval: entry["interval"], index: entry["index"] }]
      : [],
  );
}

/** The 0-based indices of the points an interval's fit left out. */
export function excludedIndices(interval: IntervalFit): number[] {
  const mask = interval.excluded ?? [];
  return mask.flatMap((excluded, index) => (excluded ? [index] : []));
}
