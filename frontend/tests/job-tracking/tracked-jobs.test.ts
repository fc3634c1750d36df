import { describe, expect, it } from "vitest";

import { ApiError } from "../../src/api/client";
import { JobsApi } from "../../src/job-tracking/jobs-api";
import { submitTrackedJob } from "../../src/job-tracking/submit";
import {
  MAX_TRACKED,
  parseTracked,
  STORAGE_KEY,
  type StorageLike,
  type TrackedJob,
  TrackedJobStore,
} from "../../src/job-tracking/tracked-jobs";

/** localStorage as the tests see it: a map of strings, optionally refusing writes. */
class MemoryStorage implements StorageLike {
  readonly items = new Map<string, string>();
  refuseWrites = false;

  getItem(key: string): string | null {
    return this.items.get(key) ?? null;
  }

  setItem(key: string, value: string): void {
    if (this.refuseWrites) throw new DOMException("quota exceeded", "QuotaExceededError");
    this.items.set(key, value);
  }

  removeItem(key: string): void {
    this.items.delete(key);
  }
}

function entry(id: string, overrides: Partial<TrackedJob> = {}): TrackedJob {
  return {
    id,
    kind: "design-map",
    origin: "design-space",
    submittedAt: "2026-05-01T12:00:00.000Z",
    ...overrides,
  };
}

describe("TrackedJobStore", () => {
  it("finds the submitted jobs again in a store opened later over the same storage", () => {
    const storage = new MemoryStorage();
    const page = new TrackedJobStore(storage);
    page.track(entry("a", { label: "Design map 256 × 256" }));
    page.track(entry("b", { kind: "monte-carlo", origin: "jobs" }));

    const reopened = new TrackedJobStore(storage);
    expect(reopened.list().map((e) => e.id)).toEqual(["b", "a"]);
    expect(reopened.latest("design-space")).toEqual(entry("a", { label: "Design map 256 × 256" }));
    expect(reopened.list("jobs").map((e) => e.id)).toEqual(["b"]);
    expect(reopened.has("a")).toBe(true);
    expect(JSON.parse(storage.getItem(STORAGE_KEY) ?? "[]")).toHaveLength(2);
  });

  it("moves a job tracked again to the front without a duplicate", () => {
    const store = new TrackedJobStore(new MemoryStorage());
    store.track(entry("a"));
    store.track(entry("b"));
    store.track(entry("a", { label: "again" }));
    expect(store.list().map((e) => [e.id, e.label])).toEqual([
      ["a", "again"],
      ["b", undefined],
    ]);
  });

  it("keeps only the newest entries", () => {
    const store = new TrackedJobStore(new MemoryStorage());
    for (let i = 0; i < MAX_TRACKED + 5; i += 1) store.track(entry(`job-${i}`));
    expect(store.list()).toHaveLength(MAX_TRACKED);
    expect(store.list()[0]?.id).toBe(`job-${MAX_TRACKED + 4}`);
    expect(store.has("job-0")).toBe(false);
  });

  it("forgets a job, and removes the key once nothing is left", () => {
    const storage = new MemoryStorage();
    const store = new TrackedJobStore(storage);
    store.track(entry("a"));
    store.track(entry("b"));
    store.forget("a");
    expect(new TrackedJobStore(storage).list().map((e) => e.id)).toEqual(["b"]);
    store.forget("b");
    expect(storage.items.has(STORAGE_KEY)).toBe(false);
  });

  it("tells its subscribers of every change, until they unsubscribe", () => {
    const storage = new MemoryStorage();
    const store = new TrackedJobStore(storage);
    let calls = 0;
    const unsubscribe = store.subscribe(() => (calls += 1));
    store.track(entry("a"));
    store.forget("a");
    store.forget("not-tracked");
    storage.setItem(STORAGE_KEY, JSON.stringify([entry("from-another-tab")]));
    store.reload();
    expect(calls).toBe(3);
    expect(store.list().map((e) => e.id)).toEqual(["from-another-tab"]);
    unsubscribe();
    store.track(entry("b"));
    expect(calls).toBe(3);
  });

  it("keeps working in memory when the storage refuses writes", () => {
    const storage = new MemoryStorage();
    storage.refuseWrites = true;
    const store = new TrackedJobStore(storage);
    expect(() => store.track(entry("a"))).not.toThrow();
    expect(store.list().map((e) => e.id)).toEqual(["a"]);
    expect(storage.items.size).toBe(0);
  });

  it("works without any storage", () => {
    const store = new TrackedJobStore(null);
    store.track(entry("a"));
    expect(store.latest("design-space")?.id).toBe("a");
  });
});

describe("parseTracked", () => {
  it("reads nothing from a missing, empty or unreadable value", () => {
    expect(parseTracked(null)).toEqual([]);
    expect(parseTracked("")).toEqual([]);
    expect(parseTracked("{not json")).toEqual([]);
    expect(parseTracked('{"id": "a"}')).toEqual([]);
  });

  it("skips entries of the wrong shape and repeated ids", () => {
    const stored = JSON.stringify([
      entry("a"),
      { ...entry("b"), kind: "teleport" },
      { ...entry("c"), origin: 3 },
      { id: "", kind: "refit", origin: "jobs", submittedAt: "x" },
      { ...entry("d"), label: 12 },
      entry("a", { origin: "jobs" }),
      "e",
      null,
      entry("f", { kind: "refit" }),
    ]);
    expect(parseTracked(stored).map((e) => e.id)).toEqual(["a", "f"]);
  });
});

function fakeApi(respond: (url: string, init?: RequestInit) => Response) {
  const calls: { url: string; init: RequestInit | undefined }[] = [];
  const api = new JobsApi({
    fetch: (url, init) => {
      calls.push({ url, init });
      return Promise.resolve(respond(url, init));
    },
  });
  return { api, calls };
}

describe("submitTrackedJob", () => {
  it("queues the job and remembers its id with the submitting workspace", async () => {
    const { api, calls } = fakeApi(
      () =>
        new Response(JSON.stringify({ id: "j1", kind: "design-map", status: "queued" }), {
          status: 202,
          headers: { "Content-Type": "application/json" },
        }),
    );
    const store = new TrackedJobStore(new MemoryStorage());
    const body = { kind: "design-map" as const, params: { n_a: 256, n_c: 256 } };
    const accepted = await submitTrackedJob(body, {
      origin: "design-space",
      label: "Design map 256 × 256",
      api,
      store,
      now: () => new Date("2026-05-01T12:00:00Z"),
    });
    expect(accepted.id).toBe("j1");
    expect(calls[0]?.url).toBe("/api/v1/jobs");
    expect(calls[0]?.init?.method).toBe("POST");
    // The label is stored with the job as its name, for every browser to show.
    expect(await new Response(calls[0]?.init?.body).json()).toEqual({
      ...body,
      name: "Design map 256 × 256",
    });
    expect(store.latest("design-space")).toEqual({
      id: "j1",
      kind: "design-map",
      origin: "design-space",
      submittedAt: "2026-05-01T12:00:00.000Z",
      label: "Design map 256 × 256",
    });
  });

  it("remembers nothing when the server refuses the job, and names the field", async () => {
    const { api } = fakeApi(
      () =>
        new Response(
          JSON.stringify({
            title: "Invalid parameter",
            status: 422,
            detail: "params.n_samples: Input should be less than or equal to 20000",
            field: "params.n_samples",
          }),
          { status: 422, headers: { "Content-Type": "application/problem+json" } },
        ),
    );
    const store = new TrackedJobStore(new MemoryStorage());
    const submitted = submitTrackedJob(
      { kind: "monte-carlo", params: { n_samples: 1e6 } },
      { origin: "jobs", api, store },
    );
    await expect(submitted).rejects.toBeInstanceOf(ApiError);
    await expect(submitted).rejects.toMatchObject({ status: 422, field: "params.n_samples" });
    expect(store.list()).toEqual([]);
  });
});

describe("JobsApi", () => {
  const ok = (body: unknown) => () =>
    new Response(JSON.stringify(body), {
      status: 200,
      headers: { "Content-Type": "application/json" },
    });

  it("polls a job without its result and reads the result on request", async () => {
    const { api, calls } = fakeApi(ok({ id: "a/b" }));
    await api.get("a/b", { result: false });
    await api.get("a/b", { result: true });
    expect(calls.map((c) => c.url)).toEqual([
      "/api/v1/jobs/a%2Fb?result=false",
      "/api/v1/jobs/a%2Fb?result=true",
    ]);
  });

  it("lists with the filters given, cancels with DELETE and resubmits with POST", async () => {
    const { api, calls } = fakeApi(ok({ items: [], total: 0 }));
    await api.list({ status: "running", limit: 20 });
    await api.list();
    await api.cancel("j1");
    await api.resubmit("j1");
    expect(calls.map((c) => [c.init?.method, c.url])).toEqual([
      ["GET", "/api/v1/jobs?status=running&limit=20"],
      ["GET", "/api/v1/jobs"],
      ["DELETE", "/api/v1/jobs/j1"],
      ["POST", "/api/v1/jobs/j1/resubmit"],
    ]);
  });

  it("rejects with the server's problem, and signs out on 401", async () => {
    const rejected: string[] = [];
    const api = new JobsApi({
      fetch: () =>
        Promise.resolve(
          new Response(JSON.stringify({ title: "Not found", status: 404, detail: "No job" }), {
            status: 404,
            headers: { "Content-Type": "application/problem+json" },
          }),
        ),
      onUnauthorized: (error) => rejected.push(error.title),
    });
    await expect(api.get("gone", { result: false })).rejects.toMatchObject({ status: 404 });
    expect(rejected).toEqual([]);
    const unauthorized = new JobsApi({
      fetch: () =>
        Promise.resolve(
          new Response(JSON.stringify({ title: "Unauthorized", status: 401, detail: "" }), {
            status: 401,
            headers: { "Content-Type": "application/problem+json" },
          }),
        ),
      onUnauthorized: (error) => rejected.push(error.title),
    });
    await expect(unauthorized.list()).rejects.toMatchObject({ status: 401 });
    expect(rejected).toEqual(["Unauthorized"]);
  });
});
