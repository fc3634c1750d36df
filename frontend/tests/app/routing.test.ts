import { describe, expect, it } from "vitest";

import { hashFor, workspaceForHash } from "../../src/app/routing";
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
    expect(hashFor(workspaces[1] as WorkspaceDefinition)).toBe("#/orientation");
  });

  it("registers workspaces with unique ids, Spin decay first", () => {
    const ids = WORKSPACES.map((workspace) => workspace.id);
    expect(ids[0]).toBe("spin-decay");
    expect(new Set(ids).size).toBe(ids.length);
  });
});
