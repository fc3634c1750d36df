import { describe, expect, it } from "vitest";

import { canWrite } from "../../src/app/identity";

describe("canWrite", () => {
  it("refuses a viewer only", () => {
    expect(canWrite({ name: "reader", role: "viewer", token_id: "t1" })).toBe(false);
    expect(canWrite({ name: "analyst", role: "analyst", token_id: "t2" })).toBe(true);
    expect(canWrite({ name: "admin", role: "admin", token_id: "t3" })).toBe(true);
  });

  it("leaves an unknown identity to the server", () => {
    expect(canWrite(null)).toBe(true);
  });
});
