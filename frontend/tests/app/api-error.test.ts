import { describe, expect, it } from "vitest";

import { ApiError } from "../../src/api/client";
import { asApiError } from "../../src/app/api-error";

describe("asApiError", () => {
  it("keeps the client's ApiError as it is", () => {
    const error = new ApiError({
      status: 422,
      title: "Unprocessable",
      detail: "lambda: too large",
    });
    expect(asApiError(error, "Report failed")).toBe(error);
  });

  it("gives anything else status 0, the title, and the error's message as the detail", () => {
    const error = asApiError(new TypeError("x is undefined"), "Comparison failed");
    expect([error.status, error.title, error.detail]).toEqual([
      0,
      "Comparison failed",
      "x is undefined",
    ]);
  });

  it("calls an unexpected failure that by default, whatever was thrown", () => {
    const error = asApiError("boom");
    expect([error.title, error.detail]).toEqual(["Unexpected error", "boom"]);
  });
});
