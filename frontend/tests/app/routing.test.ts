import { afterEach, describe, expect, it, vi } from "vitest";

import {
  type DesignSpaceRoute,
  type OrientationRoute,
  designSpaceHash,
  designSpaceRoute,
  hashFor,
  hashSegments,
  jobHash,
  linkTo,
  orientationHash,
  orientationRoute,
  replaceHash,
  spinDecayHash,
  spinDecayRoute,
  workspaceForHash,
} from "../../src/app/routing";
import type { WorkspaceDefinition } from "../../src/workspaces/workspace";
import { WORKSPACES } from "../../src/workspaces/registry";

const never = () => Promise.reject(new Error("not loaded in this test"));
const workspaces: WorkspaceDefinition[] = [
  { id: "spin-decay", title: "Spin decay", summary: "", load: never },
  { id: "orientation", title: "Orientation regime", summary: "", load: never },
];

describe("workspace routing", () => {
  it.each([
    ["#/orientation", "orientation"],
    ["#orientation", "orientation"],
    ["#/orientation/detail?x=1", "orientation"],
    ["", "spin-decay"],
    ["#/unknown", "spin-decay"],
  ])("shows %j as %s", (hash, id) => {
    expect(workspaceForHash(hash, workspaces)?.id).toBe(id);
  });

  it("links to a workspace by its id", () => {
    expect(hashFor({ id: "orientation" })).toBe("#/orientation");
  });

  it("registers workspaces with unique ids, Spin decay first", () => {
    const ids = WORKSPACES.map((workspace) => workspace.id);
    expect(ids[0]).toBe("spin-decay");
    expect(new Set(ids).size).toBe(ids.length);
  });
});

describe("result addresses", () => {
  it.each([
    ["#/spin-decay/d1/f2", { dataset: "d1", fit: "f2" }],
    ["#/spin-decay/d1", { dataset: "d1", fit: null }],
    ["#/spin-decay", { dataset: null, fit: null }],
    // the older form of the link, still sent by older pages and bookmarks
    ["#/spin-decay?dataset=d9", { dataset: "d9", fit: null }],
    ["#/spin-decay/d1/f2&token=secret", { dataset: "d1", fit: "f2" }],
    // another workspace's address is not a Spin decay view
    ["#/orientation/a1", { dataset: null, fit: null }],
  ])("reads the Spin decay view of %j", (hash, route) => {
    expect(spinDecayRoute(hash)).toEqual(route);
  });

  it("writes the Spin decay view, and reads back what it wrote", () => {
    expect(spinDecayHash("d1", "f2")).toBe("#/spin-decay/d1/f2");
    expect(spinDecayHash("d1")).toBe("#/spin-decay/d1");
    expect(spinDecayHash(null)).toBe("#/spin-decay");
    expect(spinDecayRoute(spinDecayHash("a b/c", "x?y"))).toEqual({ dataset: "a b/c", fit: "x?y" });
  });

  it.each<[string, OrientationRoute]>([
    ["#/orientation", { view: "form" }],
    ["#/orientation/a1", { view: "analysis", analysis: "a1" }],
    ["#/orientation/identify", { view: "identify", from: null }],
    [
      "#/orientation/identify?dataset=d&fit=f&interval=I%201",
      { view: "identify", from: { dataset: "d", fit: "f", interval: "I 1" } },
    ],
    ["#/orientation/identify?dataset=d", { view: "identify", from: null }],
    ["#/design-space/a1", { view: "form" }],
  ])("reads the Orientation view of %j", (hash, route) => {
    expect(orientationRoute(hash)).toEqual(route);
    expect(orientationRoute(orientationHash(route))).toEqual(route);
  });

  it.each<[string, DesignSpaceRoute]>([
    ["#/design-space", { view: "form" }],
    ["#/design-space/a1", { view: "analysis", analysis: "a1" }],
    ["#/design-space/job/j1", { view: "job", job: "j1" }],
    ["#/design-space/job", { view: "form" }],
    ["#/orientation/a1", { view: "form" }],
  ])("reads the Design space view of %j", (hash, route) => {
    expect(designSpaceRoute(hash)).toEqual(route);
    if (route.view !== "form") expect(designSpaceHash(route)).toBe(hash);
  });

  it("links a job to the Jobs workspace, and the workspace of every address is found", () => {
    expect(jobHash("j1")).toBe("#/jobs/j1");
    expect(workspaceForHash(jobHash("j1"), WORKSPACES)?.id).toBe("jobs");
    expect(workspaceForHash(designSpaceHash({ view: "job", job: "j" }), WORKSPACES)?.id).toBe(
      "design-space",
    );
    expect(workspaceForHash(spinDecayHash("d", "f"), WORKSPACES)?.id).toBe("spin-decay");
  });

  it("makes a link of the page's address and the hash", () => {
    const location = { origin: "https://spinlab.example", pathname: "/" };
    expect(linkTo("#/orientation/a1", location)).toBe("https://spinlab.example/#/orientation/a1");
  });

  it("decodes segments", () => {
    expect(hashSegments("#/orientation/a%2Fb/c")).toEqual(["a/b", "c"]);
    expect(hashSegments("#/orientation/%E0%A4%A")).toEqual(["%E0%A4%A"]);
  });
});

describe("replaceHash", () => {
  afterEach(() => vi.unstubAllGlobals());

  /** The address bar after replaceHash(next) from `current`. */
  function after(current: string, next: string): string {
    const location = { hash: current };
    vi.stubGlobal("window", {
      location,
      history: {
        replaceState: (_state: unknown, _title: string, hash: string) => {
          location.hash = hash;
        },
      },
    });
    replaceHash(next);
    return location.hash;
  }

  it("writes the workspace's own address", () => {
    expect(after("#/spin-decay", "#/spin-decay/D/F")).toBe("#/spin-decay/D/F");
    expect(after("#/spin-decay/D/F", "#/spin-decay/D")).toBe("#/spin-decay/D");
  });

  it("writes over an address that names no workspace (the first one's)", () => {
    // After the one-click login the address is `#/`: the Spin decay fit must still show.
    expect(after("#/", "#/spin-decay/D/F")).toBe("#/spin-decay/D/F");
    expect(after("", "#/spin-decay/D/F")).toBe("#/spin-decay/D/F");
    expect(after("#token=abc", "#/spin-decay/D")).toBe("#/spin-decay/D");
  });

  it("leaves another workspace's address alone", () => {
    expect(after("#/orientation/A", "#/spin-decay/D/F")).toBe("#/orientation/A");
    expect(after("#/jobs", "#/design-space/job/J")).toBe("#/jobs");
  });
});
