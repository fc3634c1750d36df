import { describe, expect, it } from "vitest";

import { csvField, csvText, parseCsv } from "../../../src/workspaces/design-space/csv";

describe("csvField", () => {
  it.each([
    ["plain", "plain"],
    ["a,b", '"a,b"'],
    ['say "hi"', '"say ""hi"""'],
    ["two\nlines", '"two\nlines"'],
    [0.1 + 0.2, "0.30000000000000004"],
    [Number.NaN, ""],
    [Number.POSITIVE_INFINITY, ""],
    [null, ""],
    [undefined, ""],
    [false, "false"],
  ])("writes %j as %j", (value, expected) => {
    expect(csvField(value)).toBe(expected);
  });
});

describe("parseCsv", () => {
  it("reads back what csvText writes", () => {
    const rows = [
      ["a,b", 'q"', "line\r\nbreak"],
      ["", "x", "1.5"],
    ];
    const records = parseCsv(csvText(["h1", "h2", "h3"], rows));
    expect(records.map((r) => r.cells)).toEqual([["h1", "h2", "h3"], ...rows]);
  });

  it("numbers records by the line they start on, across quoted line breaks", () => {
    const records = parseCsv('a,b\n"x\ny",1\n\nz,2\r\nw,3\rv,4');
    expect(records.map((r) => r.line)).toEqual([1, 2, 5, 6, 7]);
    expect(records[1]?.cells).toEqual(["x\ny", "1"]);
  });

  it("keeps a record of one empty quoted field, skips blank lines", () => {
    expect(parseCsv('""\n\n').map((r) => r.cells)).toEqual([[""]]);
  });

  it("refuses an unterminated quote, naming its line", () => {
    expect(() => parseCsv('a\n"open,1\n')).toThrow(/line 2/);
  });
});
