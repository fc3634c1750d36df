// An action the analyst starts with a button (a report, an image download): busy while it runs,
// and its failure kept to show until dismissed or the action is started again.

import { useState } from "preact/hooks";

import type { ApiError } from "../api/client";
import { asApiError } from "./api-error";

export type ActionState =
  { readonly state: "idle" | "busy" } | { readonly state: "failed"; readonly error: ApiError };

/** The next state of an action after `work` ran: idle, or failed with what it threw. */
export async function settle(
  work: () => Promise<void>,
  failureTitle?: string,
): Promise<ActionState> {
  try {
    await work();
    return { state: "idle" };
  } catch (error) {
    return { state: "failed", error: asApiError(error, failureTitle) };
  }
}

/** `run(work)` runs the action; a failure that threw no ApiError is titled `failureTitle`. */
export function useAction(failureTitle?: string) {
  const [action, setAction] = useState<ActionState>({ state: "idle" });
  const run = async (work: () => Promise<void>) => {
    setAction({ state: "busy" });
    setAction(await settle(work, failureTitle));
  };
  return { action, run, dismiss: () => setAction({ state: "idle" }) };
}
