// What an analyst types into a number field: a decimal with an optional exponent, with a comma
// accepted as the decimal mark and the minus sign U+2212 of our own tables (a value copied from
// a report reads back). Anything else — hexadecimal, "Infinity", "1e" — is not a number here,
// although `Number()` would take some of it.

const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/** The finite number `text` spells, or null (empty, not a decimal, or overflowing). */
export function parseDecimal(text: string): number | null {
  const trimmed = text
    .trim()
    .replace(",", ".")
    .replace(/^\u2212/, "-");
  if (!DECIMAL.test(trimmed)) return null;
  const value = Number(trimmed);
  return Number.isFinite(value) ? value : null;
}
