import type { WorkspaceDefinition } from "../workspaces/workspace";

/** The workspace id a location hash names (`#/spin-decay/…` gives `spin-decay`). */
export function hashWorkspace(hash: string): string {
  return hash.replace(/^#\/?/, "").split(/[/?&]/)[0] ?? "";
}

/** The workspace a location hash (`#/spin-decay`) names, or the first one. */
export function workspaceForHash(
  hash: string,
  workspaces: readonly WorkspaceDefinition[],
): WorkspaceDefinition | undefined {
  const id = hashWorkspace(hash);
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

/**
 * The path segments after the workspace id, decoded: `#/spin-decay/D/F?x=1` gives `[D, F]`.
 * A token appended to the hash (`&token=…`, see api/auth) is not a segment.
 */
export function hashSegments(hash: string): string[] {
  const path = hash.replace(/^#\/?/, "").split(/[?&]/)[0] ?? "";
  return path
    .split("/")
    .slice(1)
    .filter((segment) => segment !== "")
    .map((segment) => {
      try {
        return decodeURIComponent(segment);
      } catch {
        return segment;
      }
    });
}

function pathHash(workspace: string, segments: readonly string[], params = {}): string {
  const path = [workspace, ...segments.map(encodeURIComponent)].join("/");
  const query = new URLSearchParams(params).toString();
  return `#/${path}${query ? `?${query}` : ""}`;
}

/** What the Spin decay workspace shows: a dataset and, of it, one fit. */
export interface SpinDecayRoute {
  readonly dataset: string | null;
  readonly fit: string | null;
}

/** `#/spin-decay/<dataset>/<fit>`; the older `#/spin-decay?dataset=ID` still opens a dataset. */
export function spinDecayRoute(hash: string): SpinDecayRoute {
  if (hashWorkspace(hash) !== "spin-decay") return { dataset: null, fit: null };
  const [dataset, fit] = hashSegments(hash);
  return {
    dataset: dataset ?? hashParams(hash).get("dataset"),
    fit: dataset === undefined ? null : (fit ?? null),
  };
}

export function spinDecayHash(dataset: string | null, fit: string | null = null): string {
  if (dataset === null) return "#/spin-decay";
  return pathHash("spin-decay", fit === null ? [dataset] : [dataset, fit]);
}

/** A damper identification asked for from a stored fit: its dataset, fit and interval. */
export interface IdentifyFrom {
  readonly dataset: string;
  readonly fit: string;
  readonly interval: string | null;
}

/** What the Orientation workspace shows: a stored analysis, or the identification of a fit. */
export type OrientationRoute =
  | { readonly view: "analysis"; readonly analysis: string }
  | { readonly view: "identify"; readonly from: IdentifyFrom | null }
  | { readonly view: "form" };

/** `#/orientation/<analysis>`, `#/orientation/identify?dataset=D&fit=F&interval=L`. */
export function orientationRoute(hash: string): OrientationRoute {
  const [first] = hashSegments(hash);
  if (first === undefined || hashWorkspace(hash) !== "orientation") return { view: "form" };
  if (first !== "identify") return { view: "analysis", analysis: first };
  const params = hashParams(hash);
  const dataset = params.get("dataset");
  const fit = params.get("fit");
  // An empty `interval=` names no interval.
  const interval = params.get("interval");
  const from =
    dataset && fit ? { dataset, fit, interval: interval === "" ? null : interval } : null;
  return { view: "identify", from };
}

export function orientationHash(route: OrientationRoute): string {
  if (route.view === "analysis") return pathHash("orientation", [route.analysis]);
  if (route.view === "form") return "#/orientation";
  const { from } = route;
  if (from === null) return "#/orientation/identify";
  const params: Record<string, string> = { dataset: from.dataset, fit: from.fit };
  if (from.interval !== null) params["interval"] = from.interval;
  return pathHash("orientation", ["identify"], params);
}

/** What the Design space workspace shows: a stored map, or the map a design-map job made. */
export type DesignSpaceRoute =
  | { readonly view: "analysis"; readonly analysis: string }
  | { readonly view: "job"; readonly job: string }
  | { readonly view: "form" };

/** `#/design-space/<analysis>`, `#/design-space/job/<job>`. */
export function designSpaceRoute(hash: string): DesignSpaceRoute {
  const [first, second] = hashSegments(hash);
  if (first === undefined || hashWorkspace(hash) !== "design-space") return { view: "form" };
  if (first === "job")
    return second === undefined ? { view: "form" } : { view: "job", job: second };
  return { view: "analysis", analysis: first };
}

export function designSpaceHash(route: DesignSpaceRoute): string {
  if (route.view === "analysis") return pathHash("design-space", [route.analysis]);
  if (route.view === "job") return pathHash("design-space", ["job", route.job]);
  return "#/design-space";
}

/** `#/jobs/<job>` (the Jobs workspace with that job open). */
export function jobHash(job: string): string {
  return pathHash("jobs", [job]);
}

/** The address of `hash` on this page, to send to someone (no token is ever part of it). */
export function linkTo(
  hash: string,
  location: Pick<Location, "origin" | "pathname"> = window.location,
): string {
  return `${location.origin}${location.pathname}${hash}`;
}

/** Shows `hash` in the address bar without a new history entry or a hashchange event. */
export function replaceHash(hash: string): void {
  const current = window.location.hash;
  // A workspace left mounted behind another one must not take the address back. An address
  // that names no workspace (`#/`, or a one-click login's `#token=…`) is the first one's.
  const shown = hashWorkspace(current);
  if (/^[a-z][a-z-]*$/.test(shown) && shown !== hashWorkspace(hash)) return;
  if (current !== hash) window.history.replaceState(null, "", hash);
}
