import { describe, expect, it } from "vitest";

import { ApiError } from "../../src/api/client";
import { settle } from "../../src/app/useAction";

describe("settle", () => {
  it("is idle again once the work is done", async () => {
    await expect(settle(() => Promise.resolve())).resolves.toEqual({ state: "idle" });
  });

  it("keeps the server's refusal as the failure", async () => {
    const refusal = new ApiError({ status: 503, title: "Busy", detail: "try again" });
    const next = await settle(() => Promise.reject(refusal), "Report failed");
    expect(next).toEqual({ state: "failed", error: refusal });
  });

  it("titles anything else that threw with the action's failure title", async () => {
    const next = await settle(() => Promise.reject(new Error("no chart")), "Report failed");
    expect(next.state === "failed" && [next.error.title, next.error.detail]).toEqual([
      "Report failed",
      "no chart",
    ]);
  });
});
