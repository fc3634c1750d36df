// The dashboard's workspaces, in switcher order. Adding one is one entry here; its module
// default-exports the workspace's root component.

import type { WorkspaceDefinition } from "./workspace";

export const WORKSPACES: readonly WorkspaceDefinition[] = [
  {
    id: "spin-decay",
    title: "Spin decay",
    summary: "Fit the spin-decay time constant τ of every free-motion interval of an ω₁ log",
    load: () => import("./spin-decay/SpinDecayWorkspace"),
  },
  {
    id: "design-space",
    title: "Design space",
    summary: "Map the nutation of a spinning stage over the inertia changes of its motor's burn",
    load: () => import("./design-space/DesignSpaceWorkspace"),
  },
  {
    id: "orientation",
    title: "Orientation regime",
    summary: "Conical precession, resonances, damper decay laws and the full equations of motion",
    load: () => import("./orientation/OrientationWorkspace"),
  },
  {
    id: "watch",
    title: "Watch",
    summary: "Watched datasets: latest rate, τ trend and the next spin-up, updated as they grow",
    load: () => import("./watch/WatchWorkspace"),
  },
  {
    id: "jobs",
    title: "Jobs",
    summary: "Long computations: progress, time left, cancel, results",
    load: () => import("./jobs/JobsWorkspace"),
  },
];
