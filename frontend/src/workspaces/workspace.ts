import type { ComponentType } from "preact";

/** A top-level view of the dashboard, listed in the workspace switcher. */
export interface WorkspaceDefinition {
  /** URL slug: the workspace is shown at `#/<id>`. */
  readonly id: string;
  readonly title: string;
  /** One line under the title in the switcher's tooltip. */
  readonly summary: string;
  /** Loads the workspace's code on first use (each workspace is its own chunk). */
  readonly load: () => Promise<{ default: ComponentType }>;
}
