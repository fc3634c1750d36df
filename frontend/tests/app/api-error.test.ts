import { describe, expect, it } from "vitest";

import { ApiError } from "../../src/api/client";
import { asApiError, fieldErrorOf } from "../../src/app/api-error";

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

describe("fieldErrorOf", () => {
  const fieldOf = (field: string | null) => (field === "body.lambda" ? "lambda" : null);

  it("puts the message next to the form's field, without the server's field name", () => {
    const error = new ApiError({
      status: 422,
      title: "Unprocessable",
      detail: "lambda: must be less than 1",
      field: "body.lambda",
    });
    expect(fieldErrorOf(error, fieldOf)).toEqual({ lambda: "Must be less than 1" });
  });

  it("falls back to the title when the refusal has no detail", () => {
    const error = new ApiError({
      status: 422,
      title: "Out of range",
      detail: "",
      field: "body.lambda",
    });
    expect(fieldErrorOf(error, fieldOf)).toEqual({ lambda: "Out of range" });
  });

  it("is null when the form has no such field", () => {
    const error = new ApiError({
      status: 422,
      title: "Unprocessable",
      detail: "x",
      field: "body.x",
    });
    expect(fieldErrorOf(error, fieldOf)).toBeNull();
  });
});
