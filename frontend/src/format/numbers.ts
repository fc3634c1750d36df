// Display formatting of the numbers and dates the API returns. Missing values (null: not
// estimable, not applicable) show as an em dash so a table column never reads "null" or "NaN".

export const MISSING = "—";

type Maybe = number | null | undefined;

function present(value: Maybe): value is number {
  return typeof value === "number" && Number.isFinite(value);
}

/** `value` with a fixed number of decimals; minus sign as U+2212. */
export function formatFixed(value: Maybe, decimals: number): string {
  if (!present(value)) return MISSING;
  const text = value.toFixed(decimals);
  // -0.00 reads as a sign error in a table.
  const zero = Number(text) === 0;
  return (zero ? text.replace(/^-/, "") : text).replace(/^-/, "\u2212");
}

/**
 * `value ± error`, or only the value when the error is not available. At least `decimals`
 * decimals, and more when the error needs them to show its first significant digit: an error
 * of 0.0004 is printed "0.4540 ± 0.0004", not "0.454 ± 0.000".
 */
export function formatWithError(value: Maybe, error: Maybe, decimals: number): string {
  if (!present(value)) return MISSING;
  if (!present(error)) return formatFixed(value, decimals);
  const magnitude = Math.abs(error);
  const needed = magnitude > 0 ? Math.ceil(-Math.log10(magnitude) - 1e-12) : decimals;
  // Rounding can carry the first digit up a decade (0.00096 → 0.0010): that many is enough.
  const shown = Math.min(12, Math.max(decimals, needed));
  return `${formatFixed(value, shown)} ± ${formatFixed(error, shown)}`;
}

/** A confidence interval `lo – hi`; an open end (null) reads "open". */
export function formatRange(bounds: readonly (number | null)[], decimals: number): string {
  const [lo, hi] = bounds;
  if (!present(lo) && !present(hi)) return MISSING;
  const end = (value: Maybe) => (present(value) ? formatFixed(value, decimals) : "open");
  return `${end(lo)} – ${end(hi)}`;
}

/** A value to `digits` significant digits, in exponent form when very small or large. */
export function formatSignificant(value: Maybe, digits = 3): string {
  if (!present(value)) return MISSING;
  if (value === 0) return "0";
  const magnitude = Math.abs(value);
  const text =
    magnitude < 1e-3 || magnitude >= 1e6
      ? value.toExponential(digits - 1)
      : String(Number(value.toPrecision(digits)));
  return text.replace(/^-/, "\u2212");
}

/** A p-value: three significant digits, "< 0.001" below that. */
export function formatPValue(value: Maybe): string {
  if (!present(value)) return MISSING;
  if (value < 0.001) return "< 0.001";
  return formatSignificant(value, 3);
}

const ISO_DATETIME = /^(\d{4}-\d{2}-\d{2})(?:[T ](\d{2}):(\d{2})(?::\d{2}(?:\.\d+)?)?)?/;

/**
 * An ISO 8601 date or datetime as `YYYY-MM-DD`, with `HH:MM` when the time is not midnight
 * (unless `time` is false).
 * The text is read as written (no time-zone conversion): the API's dates are the log's own.
 */
export function formatDate(
  value: string | null | undefined,
  options: { readonly time?: boolean } = {},
): string {
  if (!value) return MISSING;
  const match = ISO_DATETIME.exec(value);
  if (match === null) return value;
  const [, date, hours, minutes] = match;
  if (date === undefined) return value;
  const midnight = hours === "00" && minutes === "00";
  if (options.time === false || hours === undefined || minutes === undefined || midnight) {
    return date;
  }
  return `${date} ${hours}:${minutes}`;
}

/** "1 interval", "3 intervals": a count with its noun in the right number. */
export function formatCount(count: number, singular: string, plural = `${singular}s`): string {
  return `${count.toLocaleString("en-US")} ${count === 1 ? singular : plural}`;
}
