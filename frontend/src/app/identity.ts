// Who the session's token is (GET /api/v1/whoami): its name and role, for the header, and
// whether the views offer actions that change data. The server enforces the roles (reads need a
// viewer, everything else an analyst); the views only spare a viewer the 403 answers.

import { createContext } from "preact";
import { useContext, useEffect, useState } from "preact/hooks";

import { type ApiClient, api } from "../api/client";
import type { components } from "../api/schema";

export type Identity = components["schemas"]["Identity"];

/** The tooltip of an action a viewer's token may not take. */
export const VIEWER_TOOLTIP = "viewers can read only";

/** The signed-in token's identity; null while unknown (not read yet, or the route failed). */
export const IdentityContext = createContext<Identity | null>(null);

/** Whether `identity` may take actions other than reads (unknown: yes, the server decides). */
export function canWrite(identity: Identity | null): boolean {
  return identity?.role !== "viewer";
}

/** The disabled flag and tooltip of a button that changes data, for the signed-in token. */
export function useWriteAccess(): { readonly allowed: boolean; readonly title?: string } {
  const allowed = canWrite(useContext(IdentityContext));
  return allowed ? { allowed } : { allowed, title: VIEWER_TOOLTIP };
}

/** The identity of `token`, read again whenever it changes. */
export function useIdentity(token: string | null, client: ApiClient = api): Identity | null {
  const [identity, setIdentity] = useState<Identity | null>(null);
  useEffect(() => {
    setIdentity(null);
    if (token === null) return undefined;
    const controller = new AbortController();
    client.request<Identity>("GET", "/whoami", undefined, controller.signal).then(
      (answer) => setIdentity(answer),
      () => undefined, // an older server without the route: nothing shown, nothing disabled
    );
    return () => controller.abort();
  }, [token, client]);
  return identity;
}
