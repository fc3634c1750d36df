// The watched datasets, read again whenever the event stream reports an append or a refit
// (and once a minute, since the days to a spin-up count down by themselves).

import { useCallback, useEffect, useRef, useState } from "preact/hooks";

import { api, type ApiError } from "../../api/client";
import { tokens } from "../../api/auth";
import { eventStreamUrl, fetchWatches, REFRESHING_EVENTS, type WatchList } from "./watch-api";

export type StreamState = "connecting" | "live" | "reconnecting" | "closed";

export interface WatchListState {
  readonly list: WatchList | null;
  readonly error: ApiError | null;
  readonly stream: StreamState;
  /** The id of the last event that made the list be read again. */
  readonly lastEventId: string | null;
  readonly refresh: () => void;
}

const PERIODIC_REFRESH_MS = 60_000;
/** Events come in bursts (an append, then its refit): one read for the burst. */
const SETTLE_MS = 150;

export function useWatchList(): WatchListState {
  const [list, setList] = useState<WatchList | null>(null);
  const [error, setError] = useState<ApiError | null>(null);
  const [stream, setStream] = useState<StreamState>("connecting");
  const [lastEventId, setLastEventId] = useState<string | null>(null);
  const controller = useRef<AbortController | null>(null);
  const timer = useRef<number | null>(null);

  const refresh = useCallback(() => {
    controller.current?.abort();
    const own = new AbortController();
    controller.current = own;
    fetchWatches(api, own.signal).then(
      (answer) => {
        if (own.signal.aborted) return;
        setList(answer);
        setError(null);
      },
      (cause: unknown) => {
        if (own.signal.aborted) return;
        setError(cause as ApiError);
      },
    );
  }, []);

  useEffect(() => {
    refresh();
    const every = window.setInterval(refresh, PERIODIC_REFRESH_MS);
    return () => {
      window.clearInterval(every);
      controller.current?.abort();
    };
  }, [refresh]);

  useEffect(() => {
    const token = tokens.token;
    if (token === null) return undefined;
    const source = new EventSource(eventStreamUrl(token));
    const onEvent = (event: MessageEvent<string>) => {
      setLastEventId(event.lastEventId);
      if (timer.current !== null) window.clearTimeout(timer.current);
      timer.current = window.setTimeout(refresh, SETTLE_MS);
    };
    source.onopen = () => setStream("live");
    // EventSource reconnects by itself (sending Last-Event-ID); a refused token closes it.
    source.onerror = () =>
      setStream(source.readyState === EventSource.CLOSED ? "closed" : "reconnecting");
    for (const kind of REFRESHING_EVENTS) source.addEventListener(kind, onEvent);
    return () => {
      source.close();
      if (timer.current !== null) window.clearTimeout(timer.current);
    };
  }, [refresh]);

  return { list, error, stream, lastEventId, refresh };
}
