import type { WorkspaceDefinition } from "../workspaces/workspace";

/** The workspace a location hash (`#/spin-decay`) names, or the first one. */
export function workspaceForHash(
  hash: string,
  workspaces: readonly WorkspaceDefinition[],
): WorkspaceDefinition | undefined {
  const id = hash.replace(/^#\/?/, "").split(/[/?]/)[0] ?? "";
  return workspaces.find((workspace) => workspace.id === id) ?? workspaces[0];
}

/** The link to a workspace, with parameters for it (`#/spin-decay?dataset=ID`) if given. */
export function hashFor(
  workspace: Pick<WorkspaceDefinition, "id">,
  params: Readonly<Record<string, string>> = {},
): string {
  const query = new URLSearchParams(params).toString();
  return `#/${workspace.id}${query ? `?${query}` : ""}`;
}

/** The parameters of a location hash: `#/spin-decay?dataset=ID` gives `dataset=ID`. */
export function hashParams(hash: string): URLSearchParams {
  const start = hash.indexOf("?");
  return new URLSearchParams(start < 0 ? "" : hash.slice(start + 1));
}
