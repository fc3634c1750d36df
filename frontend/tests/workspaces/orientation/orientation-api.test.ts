import { describe, expect, it } from "vitest";

import { ApiError } from "../../../src/api/client";
import { OrientationApi } from "../../../src/workspaces/orientation/orientation-api";
import { preset, simulation } from "./fixtures";

interface Recorded {
  readonly url: string;
  readonly init: RequestInit | undefined;
}

function client(response: () => Response | Promise<Response>, token: string | null = "tok") {
  const calls: Recorded[] = [];
  const unauthorized: ApiError[] = [];
  const api = new OrientationApi({
    fetch: async (url, init) => {
      calls.push({ url, init });
      return response();
    },
    token: () => token,
    onUnauthorized: (error) => unauthorized.push(error),
  });
  return { api, calls, unauthorized };
}

function json(body: unknown, status = 200, type = "application/json"): Response {
  return new Response(JSON.stringify(body), { status, headers: { "Content-Type": type } });
}

describe("OrientationApi", () => {
  it("posts a simulation with the token and asks for the figures", async () => {
    const { api, calls } = client(() => json(simulation()));
    const request = { ...preset(), gamma0_deg: 0, epsilon_b_over_c: 0 };
    const answer = await api.simulate(request);
    expect(answer.fitted_tau_days).toBe(8.53);
    const [call] = calls;
    expect(call?.url).toBe("/api/v1/orientation/simulate?figures=true");
    expect(call?.init?.method).toBe("POST");
    const headers = call?.init?.headers as Record<string, string>;
    expect(headers["Authorization"]).toBe("Bearer tok");
    expect(headers["Content-Type"]).toBe("application/json");
    expect(await new Response(call?.init?.body).json()).toEqual(request);
  });

  it("asks for the required moments with their figure", async () => {
    const answer = { tau_days: 5.9, linear_per_day: 0.1695 };
    const { api, calls } = client(() => json(answer));
    const request = { tau_days: 5.9, omega_initial_deg_s: 0.45, interval_days: 10 };
    expect((await api.requiredMoments(request)).linear_per_day).toBe(0.1695);
    expect(calls[0]?.url).toBe("/api/v1/orientation/required-moments?figures=true");
    expect(await new Response(calls[0]?.init?.body).json()).toEqual(request);
  });

  it("reads the preset without a body", async () => {
    const { api, calls } = client(() => json(preset()), null);
    expect((await api.preset()).lambda).toBe(0.056);
    expect(calls[0]?.url).toBe("/api/v1/orientation/preset");
    expect(calls[0]?.init?.body).toBeUndefined();
    expect((calls[0]?.init?.headers as Record<string, string>)["Authorization"]).toBeUndefined();
  });

  it("rejects with the server's problem, naming the field", async () => {
    const problem = {
      title: "Invalid parameter",
      status: 422,
      detail: "damper.axis: must be a unit vector, got |n| = 1.41421356",
      field: "damper.axis",
    };
    const { api } = client(() => json(problem, 422, "application/problem+json"));
    const error = await api.decayLaw({} as never).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(ApiError);
    expect((error as ApiError).field).toBe("damper.axis");
    expect((error as ApiError).detail).toContain("unit vector");
  });

  it("signs the session out on 401", async () => {
    const { api, unauthorized } = client(() =>
      json({ title: "Authentication required", status: 401, detail: "revoked" }, 401),
    );
    await expect(api.preset()).rejects.toBeInstanceOf(ApiError);
    expect(unauthorized.map((error) => error.status)).toEqual([401]);
  });

  it("turns a failed connection into an ApiError", async () => {
    const { api } = client(() => Promise.reject(new TypeError("Failed to fetch")));
    const error = (await api.preset().catch((e: unknown) => e)) as ApiError;
    expect(error.status).toBe(0);
    expect(error.title).toBe("Server unreachable");
  });

  it("fetches a report as HTML text", async () => {
    const { api, calls } = client(
      () =>
        new Response("<!DOCTYPE html><p>report</p>", { headers: { "Content-Type": "text/html" } }),
    );
    const html = await api.report("decay-law", {} as never);
    expect(html).toContain("report");
    expect(calls[0]?.url).toBe("/api/v1/orientation/decay-law/report.html");
    expect((calls[0]?.init?.headers as Record<string, string>)["Accept"]).toContain("text/html");
  });
});
