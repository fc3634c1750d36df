// CSV for every export of the dashboard and the candidate import: RFC 4180 (fields quoted when
// they hold a separator, quote or line break; rows end with CRLF; missing values empty), with
// two rules on top that every writer shares.
//
// Numbers: a cell whose value is a `number` is data. It is written as the shortest decimal of
// its value rounded to 15 significant digits: 15 digits is what a double holds of any decimal
// (DBL_DIG) and what spreadsheets keep, and the rounding drops the last-bit noise of a unit
// conversion, so a measured 0.226 deg/s stored as rad/s reads back "0.226", not
// "0.22599999999999998". A number is never treated as a formula, so -0.5 stays -0.5.
//
// Text: a cell whose value is a string is text, whatever it looks like. Text that starts with
// = + - @ tab or carriage return (OWASP's CSV injection list) would be run as a formula by a
// spreadsheet, so it gets a leading apostrophe and quotes: `=cmd|' /C calc'!A0` is written
// `"'=cmd|' /C calc'!A0"`, and a label "-5" is written `'-5` (text, as it was). Text that
// already starts with apostrophes before such a character gets one more, so reading undoes
// exactly one (`parseCsv`), and export then import gives back every label unchanged.

export type Cell = string | number | boolean | null | undefined;

const FORMULA_START = /^'*[=+\-@\t\r]/;
const ESCAPED_FORMULA_START = /^'+[=+\-@\t\r]/;

/** A number as a CSV cell: shortest decimal at 15 significant digits; empty unless finite. */
export function csvNumber(value: number): string {
  if (!Number.isFinite(value)) return "";
  const rounded = Number(value.toPrecision(15));
  // Only the largest doubles round up past the largest double; they keep every digit.
  return String(Number.isFinite(rounded) ? rounded : value);
}

/** Text a spreadsheet will not run as a formula: an apostrophe before a formula start. */
export function neutraliseFormula(text: string): string {
  return FORMULA_START.test(text) ? `'${text}` : text;
}

/** The text `neutraliseFormula` was given (the inverse, applied to every parsed cell). */
export function restoreFormulaText(text: string): string {
  return ESCAPED_FORMULA_START.test(text) ? text.slice(1) : text;
}

/** One CSV field: numbers as data, strings as text (formula starts neutralised). */
export function csvField(value: Cell): string {
  if (value === null || value === undefined) return "";
  if (typeof value === "number") return csvNumber(value);
  if (typeof value === "boolean") return String(value);
  const text = neutraliseFormula(value);
  return text !== value || /[",\r\n]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text;
}

/** One CSV record (without its line end). */
export function csvRow(cells: readonly Cell[]): string {
  return cells.map(csvField).join(",");
}

/** A table as CSV text: a header row, then the rows. */
export function csvText(header: readonly string[], rows: readonly (readonly Cell[])[]): string {
  return `${[header, ...rows].map(csvRow).join("\r\n")}\r\n`;
}

/** A parsed record with the 1-based line of the file it starts on. */
export interface CsvRecord {
  readonly line: number;
  readonly cells: readonly string[];
}

/**
 * The records of a CSV text (comma-separated; CRLF, LF or CR line ends; quoted fields may hold
 * separators, doubled quotes and line breaks; a leading byte-order mark is ignored). Blank
 * lines are skipped. A cell that `csvField` neutralised reads back as the text it was given.
 * Throws a SyntaxError naming the line of an unterminated quoted field.
 */
export function parseCsv(text: string): CsvRecord[] {
  const source = text.startsWith("\uFEFF") ? text.slice(1) : text;
  const records: CsvRecord[] = [];
  let cells: string[] = [];
  let cell = "";
  let quoted = false;
  let line = 1;
  let recordLine = 1;
  let fieldQuoted = false;

  const endCell = () => {
    cells.push(restoreFormulaText(cell));
    cell = "";
  };
  const endRecord = () => {
    endCell();
    const blank = cells.length === 1 && cells[0] === "" && !fieldQuoted;
    if (!blank) records.push({ line: recordLine, cells });
    cells = [];
    cell = "";
    fieldQuoted = false;
  };

  for (let i = 0; i < source.length; i += 1) {
    const char = source.charAt(i);
    if (quoted) {
      if (char === '"') {
        if (source[i + 1] === '"') {
          cell += '"';
          i += 1;
        } else {
          quoted = false;
        }
      } else {
        if (char === "\n" || (char === "\r" && source[i + 1] !== "\n")) line += 1;
        cell += char;
      }
      continue;
    }
    if (char === '"' && cell === "") {
      quoted = true;
      fieldQuoted = true;
    } else if (char === ",") {
      endCell();
    } else if (char === "\r" || char === "\n") {
      if (char === "\r" && source[i + 1] === "\n") i += 1;
      endRecord();
      line += 1;
      recordLine = line;
    } else {
      cell += char;
    }
  }
  if (quoted) throw new SyntaxError(`line ${recordLine}: a quoted field is not closed`);
  if (cell !== "" || cells.length > 0 || fieldQuoted) endRecord();
  return records;
}
