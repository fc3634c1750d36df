// Comparison of stored fits (`POST /api/v1/fits/compare`): the request, the answer's type from
// the schema, and the cells of the side-by-side table.

import type { paths } from "../../api/schema";
import { MISSING, formatPValue, formatRange, formatWithError } from "../../format/numbers";
import { exclusionsOf } from "./outliers";

type CompareOperation = paths["/api/v1/fits/compare"]["post"];
export type FitComparison = CompareOperation["responses"][200]["content"]["application/json"];
export type IntervalComparison = FitComparison["intervals"][number];

/** Most fits one comparison takes (the route's limit). */
export const MAX_COMPARED = 12;

/** A fit's options in a few words, to tell fits of one log apart in a list. */
export function optionsSummary(options: Readonly<Record<string, unknown>>): string {
  const sigma = options["sigma_deg_s"];
  const parts = [typeof sigma === "number" ? `weighted σ ${sigma}` : "unweighted"];
  const lambda = options["lambda"];
  if (typeof lambda === "number" && lambda !== 0.056) parts.push(`λ ${lambda}`);
  const omega0 = options["omega0_deg_s"];
  if (typeof omega0 === "number" && omega0 !== 0.067) parts.push(`ω₀ ${omega0}`);
  const excluded = exclusionsOf(options).length;
  if (excluded > 0) parts.push(excluded === 1 ? "1 point excluded" : `${excluded} excluded`);
  return parts.join(", ");
}

/** The comparison's fit ids: the reference first, then the others in the order chosen. */
export function comparedIds(reference: string, chosen: readonly string[]): string[] {
  return [reference, ...chosen.filter((id, k) => id !== reference && chosen.indexOf(id) === k)];
}

export interface ComparisonCells {
  readonly label: string;
  /** Per fit: τ ± stderr, and its 95 % profile interval. */
  readonly taus: readonly { readonly tau: string; readonly ci: string }[];
  /** Per fit after the reference: Δτ ± stderr, its 95 % interval and p. */
  readonly differences: readonly {
    readonly delta: string;
    readonly ci: string;
    readonly p: string;
  }[];
}

/** The table row of one interval of the comparison. */
export function comparisonCells(interval: IntervalComparison): ComparisonCells {
  return {
    label: interval.label,
    taus: interval.fits.map((entry) =>
      entry.present
        ? {
            tau: formatWithError(entry.tau_days, entry.tau_stderr_days, 2),
            ci: formatRange(entry.tau_ci95_days ?? [], 2),
          }
        : { tau: "not in this fit", ci: MISSING },
    ),
    differences: interval.differences.map((d) => ({
      delta:
        d.delta_tau_days == null
          ? MISSING
          : formatWithError(d.delta_tau_days, d.delta_tau_stderr_days, 2),
      ci: formatRange(d.delta_tau_ci95_days ?? [], 2),
      p: formatPValue(d.p_value),
    })),
  };
}

/** The difference of the weighted mean τ of a fit from the reference's, as text. */
export function summaryDifference(
  difference: FitComparison["summary_differences"][number],
): string {
  if (difference.delta_tau_weighted_days == null) return MISSING;
  const delta = formatWithError(
    difference.delta_tau_weighted_days,
    difference.delta_tau_weighted_stderr_days,
    2,
  );
  return `${delta} d`;
}
