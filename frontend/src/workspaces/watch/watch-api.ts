// What the Watch workspace reads: the list of watched datasets (`GET /watches`, with the τ
// trend as a server-built figure) and the event stream that says when to read it again.

import type { ApiClient } from "../../api/client";
import { API_PREFIX } from "../../api/client";
import type { paths } from "../../api/schema";
import { formatFixed } from "../../format/numbers";

export type WatchList =
  paths["/api/v1/watches"]["get"]["responses"][200]["content"]["application/json"];
export type WatchSummary = WatchList["items"][number];
export type WatchStatus = WatchSummary["status"];

/** The event kinds after which the list is out of date (`GET /events` documents them all). */
export const REFRESHING_EVENTS = ["append", "refit", "respin-due-soon"] as const;

export function fetchWatches(client: ApiClient, signal?: AbortSignal): Promise<WatchList> {
  return client.request<WatchList>("GET", "/watches?figures=true", undefined, signal);
}

/**
 * The URL of the event stream for `token`. A browser's EventSource cannot send the
 * Authorization header, so the token goes in the `access_token` query parameter, which the
 * events route alone accepts.
 */
export function eventStreamUrl(token: string, base = ""): string {
  return `${base}${API_PREFIX}/events?access_token=${encodeURIComponent(token)}`;
}

export const STATUS_TITLES: Readonly<Record<WatchStatus, string>> = {
  ok: "On schedule",
  "due-soon": "Spin-up due within 48 h",
  overdue: "Spin-up overdue",
  "no-forecast": "No forecast",
};

function days(value: number): string {
  const abs = Math.abs(value);
  const text = abs < 10 ? abs.toFixed(1) : abs.toFixed(0);
  return `${text} ${text === "1.0" ? "day" : "days"}`;
}

/** "in 5.2 days", "overdue by 1.8 days", or "—" without a due time. */
export function dueText(dueInDays: number | null | undefined): string {
  if (dueInDays === null || dueInDays === undefined) return "—";
  return dueInDays < 0 ? `overdue by ${days(dueInDays)}` : `in ${days(dueInDays)}`;
}

/** The prediction interval of the crossing in days from now: "4.8 to 5.9 days from now". */
export function bandText(band: readonly (number | null)[]): string | null {
  const [low, high] = band;
  if (low === null || low === undefined || high === null || high === undefined) return null;
  const fmt = (v: number) => formatFixed(v, Math.abs(v) < 10 ? 1 : 0);
  return `${fmt(low)} to ${fmt(high)} days from now`;
}
