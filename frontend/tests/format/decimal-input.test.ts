import { describe, expect, it } from "vitest";

import { parseDecimal } from "../../src/format/decimal-input";

describe("parseDecimal", () => {
  it.each([
    ["0.45", 0.45],
    [" 5,9 ", 5.9],
    ["-2e-3", -0.002],
    ["+.5", 0.5],
    ["10.", 10],
    ["1E5", 100000],
    ["\u22120.0367", -0.0367],
  ])("reads %j as %d", (text, value) => {
    expect(parseDecimal(text)).toBe(value);
  });

  it.each(["", "  ", "0x10", "Infinity", "1e", "1e999", "1.2.3", "5 days", "--1"])(
    "refuses %j",
    (text) => {
      expect(parseDecimal(text)).toBeNull();
    },
  );
});
