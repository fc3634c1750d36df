import type { WorkspaceDefinition } from "../workspaces/workspace";

/** The workspace a location hash (`#/spin-decay`) names, or the first one. */
export function workspaceForHash(
  hash: string,
  workspaces: readonly WorkspaceDefinition[],
): WorkspaceDefinition | undefined {
  const id = hash.replace(/^#\/?/, "").split(/[/?]/)[0] ?? "";
  return workspaces.find((workspace) => workspace.id === id) ?? workspaces[0];
}

export function hashFor(workspace: WorkspaceDefinition): string {
  return `#/${workspace.id}`;
}
