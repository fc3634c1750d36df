import { describe, expect, it } from "vitest";

import { bandText, dueText, eventStreamUrl } from "../../../src/workspaces/watch/watch-api";

describe("the Watch workspace's texts", () => {
  it("says when the next spin-up is due, or by how much it is overdue", () => {
    expect(dueText(5.234)).toBe("in 5.2 days");
    expect(dueText(-1.84)).toBe("overdue by 1.8 days");
    expect(dueText(1.02)).toBe("in 1.0 day");
    expect(dueText(12.6)).toBe("in 13 days");
    expect(dueText(null)).toBe("—");
  });

  it("gives the prediction band in days from now, or nothing without both ends", () => {
    expect(bandText([4.81, 5.93])).toBe("4.8 to 5.9 days from now");
    expect(bandText([-0.4, 2.2])).toBe("\u22120.4 to 2.2 days from now");
    expect(bandText([null, 3])).toBeNull();
  });

  it("passes the token of the event stream in the query, escaped", () => {
    expect(eventStreamUrl("a+b/c=")).toBe("/api/v1/events?access_token=a%2Bb%2Fc%3D");
  });
});
