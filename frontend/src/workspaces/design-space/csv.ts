// RFC 4180 CSV for the workspace's exports and the candidate import: fields quoted when they
// hold a separator, quote or line break; rows end with CRLF; numbers in shortest round-trip
// form; missing values empty.

export type Cell = string | number | boolean | null | undefined;

/** One CSV field. */
export function csvField(value: Cell): string {
  if (value === null || value === undefined) return "";
  if (typeof value === "number") return Number.isFinite(value) ? String(value) : "";
  const text = String(value);
  return /[",\r\n]/.test(text) ? `"${text.replaceAll('"', '""')}"` : text;
}

/** A table as CSV text: a header row, then the rows. */
export function csvText(header: readonly string[], rows: readonly (readonly Cell[])[]): string {
  const lines = [header, ...rows].map((row) => row.map(csvField).join(","));
  return `${lines.join("\r\n")}\r\n`;
}

/** A parsed record with the 1-based line of the file it starts on. */
export interface CsvRecord {
  readonly line: number;
  readonly cells: readonly string[];
}

/**
 * The records of a CSV text (comma-separated; CRLF, LF or CR line ends; quoted fields may hold
 * separators, doubled quotes and line breaks; a leading byte-order mark is ignored). Blank
 * lines are skipped. Throws a SyntaxError naming the line of an unterminated quoted field.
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

  const endRecord = () => {
    cells.push(cell);
    const blank = cells.length === 1 && cells[0] === "" && !fieldQuoted;
    if (!blank) records.push({ line: recordLine, cells });
    cells = [];
    cell = "";
    fieldQuoted = false;
  };

  for (let i = 0; i < source.length; i += 1) {
    const char = source[i];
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
      cells.push(cell);
      cell = "";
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
