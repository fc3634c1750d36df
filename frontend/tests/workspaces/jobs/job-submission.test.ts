import { describe, expect, it } from "vitest";

import { ApiError } from "../../../src/api/client";
import { refusalErrors } from "../../../src/workspaces/jobs/job-submission";

function refused(field: string | null, formField: string | null) {
  const error = new ApiError({
    status: 422,
    title: "Unprocessable",
    detail: "n_samples: must be at most 20000",
    field,
  });
  return { ok: false as const, error, formField };
}

describe("refusalErrors", () => {
  it("puts the server's message next to the field it named, without the field's name", () => {
    expect(refusalErrors(refused("params.n_samples", "nSamples"))).toEqual({
      nSamples: "Must be at most 20000",
    });
  });

  it("puts nothing next to a field when the server named none of the form's", () => {
    expect(refusalErrors(refused("params.percentiles", null))).toEqual({});
  });

  it("has nothing to say about an accepted job", () => {
    expect(refusalErrors({ ok: true })).toEqual({});
  });
});
