// Candidate design points to and from CSV: `label,delta_a,delta_c` (Δ_A, Δ_C in kg·m²), with
// a header row in any column order (extra columns, e.g. those of the ranked export, are
// ignored), or without a header in that order.

import type { Candidate, RankedCandidate } from "./coaxial-api";
import { type Cell, csvText, parseCsv } from "../../format/csv";

/** Candidates one map accepts (the server's limit). */
export const MAX_CANDIDATES = 100;
export const MAX_LABEL_LENGTH = 40;

export const CANDIDATE_COLUMNS = ["label", "delta_a", "delta_c"] as const;
export const RANKED_COLUMNS = [
  ...CANDIDATE_COLUMNS,
  "rank",
  "criterion",
  "region",
  "metric_full",
  "metric_averaged",
] as const;

type Column = (typeof CANDIDATE_COLUMNS)[number];

const HEADER_NAMES: Readonly<Record<string, Column>> = {
  label: "label",
  name: "label",
  delta_a: "delta_a",
  delta_a_kg_m2: "delta_a",
  delta_c: "delta_c",
  delta_c_kg_m2: "delta_c",
};

export type CandidateImport =
  | { readonly ok: true; readonly candidates: readonly Candidate[] }
  | { readonly ok: false; readonly errors: readonly string[] };

/** A decimal number as typed or exported ("0.25", "-1e-3", "2,5" with a decimal comma). */
export function parseDecimal(text: string): number | null {
  const trimmed = text.trim().replace(/^(\d+),(\d+)$/, "$1.$2");
  if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(trimmed)) return null;
  const value = Number(trimmed);
  return Number.isFinite(value) ? value : null;
}

function headerColumns(cells: readonly string[]): Map<Column, number> | null {
  const found = new Map<Column, number>();
  cells.forEach((cell, index) => {
    // "delta_a (kg·m²)" and "delta_a_kg_m2" name the same column.
    const key = cell.trim().toLowerCase().split(/[\s(]/)[0] ?? "";
    const column = HEADER_NAMES[key];
    if (column !== undefined && !found.has(column)) found.set(column, index);
  });
  return found.size > 0 ? found : null;
}

/**
 * The candidates of a CSV text, or every problem found, each naming its line. Labels must be
 * unique and non-empty, Δ_A and Δ_C numbers; at most {@link MAX_CANDIDATES} rows.
 */
export function parseCandidatesCsv(text: string): CandidateImport {
  let records;
  try {
    records = parseCsv(text);
  } catch (error) {
    return { ok: false, errors: [error instanceof Error ? error.message : String(error)] };
  }
  const first = records[0];
  if (first === undefined) return { ok: false, errors: ["the file has no rows"] };
  const header = headerColumns(first.cells);
  const columns =
    header ??
    new Map<Column, number>([
      ["label", 0],
      ["delta_a", 1],
      ["delta_c", 2],
    ]);
  const missing = CANDIDATE_COLUMNS.filter((column) => !columns.has(column));
  if (missing.length > 0) {
    return {
      ok: false,
      errors: [`line ${first.line}: the header has no column ${missing.join(", ")}`],
    };
  }
  const rows = header ? records.slice(1) : records;
  const errors: string[] = [];
  if (rows.length === 0) errors.push("the file has a header but no candidates");
  if (rows.length > MAX_CANDIDATES) {
    errors.push(`${rows.length} candidates: a map takes at most ${MAX_CANDIDATES}`);
  }
  const candidates: Candidate[] = [];
  const seen = new Map<string, number>();
  for (const record of rows) {
    const at = (column: Column): string => record.cells[columns.get(column) ?? -1] ?? "";
    const label = at("label").trim();
    const deltaA = parseDecimal(at("delta_a"));
    const deltaC = parseDecimal(at("delta_c"));
    const where = `line ${record.line}`;
    const firstLine = seen.get(label);
    if (label === "") errors.push(`${where}: the label is empty`);
    else if (label.length > MAX_LABEL_LENGTH) {
      errors.push(`${where}: the label is longer than ${MAX_LABEL_LENGTH} characters`);
    } else if (firstLine !== undefined) {
      errors.push(`${where}: the label ${JSON.stringify(label)} is used on line ${firstLine}`);
    }
    if (deltaA === null)
      errors.push(`${where}: delta_a ${JSON.stringify(at("delta_a"))} is not a number`);
    if (deltaC === null)
      errors.push(`${where}: delta_c ${JSON.stringify(at("delta_c"))} is not a number`);
    if (label !== "" && !seen.has(label)) seen.set(label, record.line);
    if (label !== "" && deltaA !== null && deltaC !== null) {
      candidates.push({ label, delta_a: deltaA, delta_c: deltaC });
    }
  }
  return errors.length > 0 ? { ok: false, errors } : { ok: true, candidates };
}

/** Candidates as CSV (`label,delta_a,delta_c`), the format the import reads. */
export function candidatesToCsv(candidates: readonly Candidate[]): string {
  return csvText(
    CANDIDATE_COLUMNS,
    candidates.map((c): Cell[] => [c.label, c.delta_a, c.delta_c]),
  );
}

/** The ranked candidates of a map as CSV; the import reads it back (extra columns ignored). */
export function rankedToCsv(candidates: readonly RankedCandidate[]): string {
  return csvText(
    RANKED_COLUMNS,
    candidates.map((c): Cell[] => [
      c.label,
      c.delta_a,
      c.delta_c,
      c.rank,
      c.criterion,
      c.region,
      c.metric_full,
      c.metric_averaged,
    ]),
  );
}
