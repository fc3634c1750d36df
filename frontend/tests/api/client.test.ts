import { describe, expect, it } from "vitest";

import { ApiError, networkError, problemFromResponse } from "../../src/api/client";
import { SpinDecayApi as ApiClient } from "../../src/workspaces/spin-decay/spin-decay-api";
import { fit } from "../fixtures";

interface Recorded {
  readonly url: string;
  readonly init: RequestInit | undefined;
}

function fakeFetch(response: () => Response, calls: Recorded[] = []) {
  return {
    calls,
    fetch: (url: string, init?: RequestInit): Promise<Response> => {
      calls.push({ url, init });
      return Promise.resolve(response());
    },
  };
}

function problemResponse(status: number, body: Record<string, unknown>): Response {
  return new Response(JSON.stringify(body), {
    status,
    headers: { "Content-Type": "application/problem+json" },
  });
}

describe("problemFromResponse", () => {
  it("keeps title, detail and the line and column of a rejected CSV upload", () => {
    const error = problemFromResponse(
      422,
      "Unprocessable Entity",
      JSON.stringify({
        type: "https://spinlab.dev/problems/unreadable-log",
        title: "Unreadable measurement log",
        status: 422,
        detail: "expected a number, got 'abc'",
        line: 4,
        column: "omega1_deg_s",
      }),
    );
    expect(error).toBeInstanceOf(ApiError);
    expect(error.status).toBe(422);
    expect(error.title).toBe("Unreadable measurement log");
    expect(error.detail).toBe("expected a number, got 'abc'");
    expect(error.line).toBe(4);
    expect(error.column).toBe("omega1_deg_s");
    expect(error.field).toBeNull();
    expect(error.type).toBe("https://spinlab.dev/problems/unreadable-log");
  });

  it("reads a numeric column and a string line number", () => {
    const error = problemFromResponse(
      422,
      "",
      JSON.stringify({ title: "Bad", status: 422, detail: "d", line: "12", column: 3 }),
    );
    expect(error.line).toBe(12);
    expect(error.column).toBe("3");
  });

  it("names the field of a parameter error and its limit", () => {
    const error = problemFromResponse(
      413,
      "Payload Too Large",
      JSON.stringify({ title: "Limit exceeded", status: 413, detail: "too big", limit: "20 MiB" }),
    );
    expect(error.status).toBe(413);
    expect(error.limit).toBe("20 MiB");
  });

  it("turns FastAPI's plain validation body into a field message", () => {
    const error = problemFromResponse(
      422,
      "Unprocessable Entity",
      JSON.stringify({ detail: [{ loc: ["body", "lambda"], msg: "Input should be less than 1" }] }),
    );
    expect(error.title).toBe("Invalid request");
    expect(error.field).toBe("lambda");
    expect(error.detail).toBe("lambda: Input should be less than 1");
  });

  it("gives a readable message for a non-JSON body", () => {
    const error = problemFromResponse(502, "Bad Gateway", "<html>upstream down</html>");
    expect(error.title).toBe("Server error");
    expect(error.detail).toBe("The server answered 502 Bad Gateway.");
  });

  it("explains a 413 without a body as a file over the size limit", () => {
    const error = problemFromResponse(413, "", "");
    expect(error.title).toBe("File too large");
    expect(error.detail).toMatch(/larger than the server accepts/);
  });
});

describe("networkError", () => {
  it("says the server was not reached and why", () => {
    const error = networkError(new TypeError("Failed to fetch"));
    expect(error.status).toBe(0);
    expect(error.title).toBe("Server unreachable");
    expect(error.detail).toContain("Failed to fetch");
  });
});

describe("ApiClient", () => {
  it("posts the upload as multipart with the optional form fields", async () => {
    const stored = { ...fit(), id: "abc" };
    const double = fakeFetch(() => new Response(JSON.stringify(stored), { status: 201 }));
    const client = new ApiClient({ fetch: double.fetch });
    const file = new Blob(["t_days,omega1_deg_s\n0,0.4\n"], { type: "text/csv" });

    await client.uploadDataset(file, "log.csv", {
      name: "Pass 12",
      spinupThresholdDegS: 0.03,
      maxGapDays: 2.5,
    });

    const call = double.calls[0];
    expect(call?.url).toBe("/api/v1/datasets");
    expect(call?.init?.method).toBe("POST");
    const form = call?.init?.body;
    expect(form).toBeInstanceOf(FormData);
    if (!(form instanceof FormData)) return;
    const sent = form.get("file");
    expect(sent).toBeInstanceOf(File);
    expect(sent instanceof File ? sent.name : null).toBe("log.csv");
    expect(form.get("name")).toBe("Pass 12");
    expect(form.get("spinup_threshold_deg_s")).toBe("0.03");
    expect(form.get("max_gap_days")).toBe("2.5");
  });

  it("leaves optional upload fields out when they are not given", async () => {
    const double = fakeFetch(() => new Response("{}", { status: 201 }));
    await new ApiClient({ fetch: double.fetch }).uploadDataset(new Blob(["x"]), "a.json");
    const form = double.calls[0]?.init?.body;
    expect(form instanceof FormData ? [...form.keys()] : null).toEqual(["file"]);
  });

  it("sends fit options as JSON to the dataset's fits", async () => {
    const double = fakeFetch(() => new Response(JSON.stringify(fit()), { status: 201 }));
    const options = { sigma_deg_s: null, lambda: 0.056, omega0_deg_s: 0.067, threshold_deg_s: 0.2 };

    const created = await new ApiClient({ fetch: double.fetch }).createFit("a/b", options);

    expect(created.id).toBe(fit().id);
    const call = double.calls[0];
    expect(call?.url).toBe("/api/v1/datasets/a%2Fb/fits");
    expect(new Headers(call?.init?.headers).get("Content-Type")).toBe("application/json");
    expect(await new Response(call?.init?.body).json()).toEqual(options);
  });

  it("rejects with the server's problem on a 422", async () => {
    const double = fakeFetch(() =>
      problemResponse(422, {
        title: "Unreadable measurement log",
        status: 422,
        detail: "x",
        line: 7,
      }),
    );
    const upload = new ApiClient({ fetch: double.fetch }).uploadDataset(new Blob(["x"]), "bad.csv");
    await expect(upload).rejects.toMatchObject({
      name: "ApiError",
      status: 422,
      title: "Unreadable measurement log",
      line: 7,
    });
  });

  it("maps a failed connection to a network ApiError", async () => {
    const client = new ApiClient({
      fetch: () => Promise.reject(new TypeError("connection refused")),
    });
    await expect(client.listDatasets()).rejects.toMatchObject({
      status: 0,
      title: "Server unreachable",
    });
  });

  it("accepts the empty 204 answer of a delete", async () => {
    const double = fakeFetch(() => new Response(null, { status: 204 }));
    await expect(
      new ApiClient({ fetch: double.fetch }).deleteDataset("d1"),
    ).resolves.toBeUndefined();
    expect(double.calls[0]?.init?.method).toBe("DELETE");
    expect(double.calls[0]?.url).toBe("/api/v1/datasets/d1");
  });

  it("asks for the figures of a stored fit", async () => {
    const double = fakeFetch(
      () => new Response(JSON.stringify({ figures: { decay: { data: [], layout: {} } } })),
    );
    const set = await new ApiClient({
      fetch: double.fetch,
      baseUrl: "http://host:8000",
    }).getFitFigures("d1", "f1");
    expect(double.calls[0]?.url).toBe("http://host:8000/api/v1/datasets/d1/fits/f1/figures");
    expect(Object.keys(set.figures)).toEqual(["decay"]);
  });
});

describe("ApiClient authentication", () => {
  it("sends the current token as a bearer token", async () => {
    let token: string | null = "first";
    const double = fakeFetch(() => new Response(JSON.stringify({ items: [], total: 0 })));
    const client = new ApiClient({ fetch: double.fetch, token: () => token });

    await client.listDatasets();
    token = "second";
    await client.listDatasets();
    token = null;
    await client.listDatasets();

    const sent = double.calls.map((call) => new Headers(call.init?.headers).get("Authorization"));
    expect(sent).toEqual(["Bearer first", "Bearer second", null]);
  });

  it("reports a 401 to the sign-in handler and rejects with it", async () => {
    const seen: ApiError[] = [];
    const double = fakeFetch(() =>
      problemResponse(401, {
        title: "Authentication required",
        status: 401,
        detail: "The API token is unknown or has been revoked.",
      }),
    );
    const client = new ApiClient({ fetch: double.fetch, onUnauthorized: (e) => seen.push(e) });

    await expect(client.listDatasets()).rejects.toMatchObject({ status: 401 });
    expect(seen.map((e) => e.detail)).toEqual(["The API token is unknown or has been revoked."]);
  });

  it("does not treat a 403 as a lost sign-in", async () => {
    const seen: ApiError[] = [];
    const double = fakeFetch(() => problemResponse(403, { title: "Forbidden", status: 403 }));
    const client = new ApiClient({ fetch: double.fetch, onUnauthorized: (e) => seen.push(e) });
    await expect(client.createExampleDataset()).rejects.toMatchObject({ status: 403 });
    expect(seen).toEqual([]);
  });

  it("fetches a fit report as HTML text", async () => {
    const double = fakeFetch(() => new Response("<!doctype html><title>r</title>"));
    const html = await new ApiClient({ fetch: double.fetch }).getFitReport("d1", "f 1");
    expect(html).toContain("<title>r</title>");
    expect(double.calls[0]?.url).toBe("/api/v1/datasets/d1/fits/f%201/report.html");
    expect(new Headers(double.calls[0]?.init?.headers).get("Accept")).toContain("text/html");
  });
});
