"""Server-sent events for other tools: appends, refits, forecasts that cross the alert
horizon, finished jobs."""

from __future__ import annotations

import asyncio
import json
from collections.abc import AsyncIterator
from typing import Annotated

from fastapi import APIRouter, Header, Query, Request
from fastapi.responses import StreamingResponse
from sqlalchemy.orm import Session, sessionmaker
from starlette.concurrency import run_in_threadpool

from spinlab.errors import InputError
from spinlab.storage.database import transaction
from spinlab.storage.events import events_after, publish_committed
from spinlab.storage.events import last_event_id as newest_event_id

router = APIRouter(tags=["events"])

#: How often the stream looks for new events, and how long it stays silent at most (a comment
#: line then keeps proxies from closing an idle connection).
POLL_S = 0.5
KEEPALIVE_S = 15.0

_DOC = """A stream of `text/event-stream` events, for any token (viewers included).

The token goes in the `Authorization: Bearer` header, or, for a browser's `EventSource` (which
cannot send headers), in the `access_token` query parameter: this route alone accepts it there.

Each event has an `id` (increasing), an `event` kind and JSON `data`:

- `append`: `{dataset_id, revision, n_points_added, n_points, extended_interval, new_intervals}`;
- `refit`: a watched dataset's current interval refitted, `{dataset_id, revision,
  interval_label, tau_days, omega1_deg_s, respin_due_at}`;
- `respin-due-soon`: the same, when a refit first puts the re-spin within 48 h;
- `job-finished`: `{job_id, status}`.

An event is written in the transaction of the change it reports and gets its `id` only once
that transaction has committed, after every event already in the stream: a change that is
rolled back sends nothing, and a client that has seen id N misses no event by asking for the
ids above N. Events are stored with what they report, so a client that reconnects with the
`Last-Event-ID` header (browsers' `EventSource` sends it by itself) or `?last_event_id=` gets
every event after that id, also across a restart of the server; without either the stream
starts with the next event.
"""


def _frame(event_id: int, kind: str, data: dict[str, object]) -> bytes:
    payload = json.dumps(data, separators=(",", ":"), ensure_ascii=False)
    return f"id: {event_id}\nevent: {kind}\ndata: {payload}\n\n".encode()


def _start(header: str | None, query: int | None) -> int | None:
    if query is not None:
        return query
    if header is None or not header.strip():
        return None
    try:
        value = int(header.strip())
    except ValueError:
        raise InputError(
            "The Last-Event-ID header must be the id of an event (an integer).",
            field="Last-Event-ID",
        ) from None
    if value < 0:
        raise InputError("The Last-Event-ID header must not be negative.", field="Last-Event-ID")
    return value


@router.get(
    "/events",
    response_class=StreamingResponse,
    summary="Server-sent events",
    description=_DOC,
    responses={200: {"content": {"text/event-stream": {"schema": {"type": "string"}}}}},
)
async def events(
    request: Request,
    last_event_id_header: Annotated[str | None, Header(alias="Last-Event-ID")] = None,
    last_event_id: Annotated[
        int | None, Query(ge=0, description="Resume after this event id (as Last-Event-ID)")
    ] = None,
    access_token: Annotated[
        str | None,
        Query(
            description="The API token, for clients that cannot send the Authorization header "
            "(a browser's EventSource); read by the authentication in front of the route"
        ),
    ] = None,
) -> StreamingResponse:
    factory: sessionmaker[Session] = request.app.state.session_factory
    start = _start(last_event_id_header, last_event_id)

    def newest() -> int:
        publish_committed(factory)
        with transaction(factory) as session:
            return newest_event_id(session)

    def after(seen: int) -> list[tuple[int, str, dict[str, object]]]:
        # events committed since the last look get their place first, after every event
        # already delivered (an event is never sent before its transaction has committed)
        publish_committed(factory)
        with transaction(factory) as session:
            return [
                (e.seq, e.kind, dict(e.data))
                for e in events_after(session, seen)
                if e.seq is not None
            ]

    seen = start if start is not None else await run_in_threadpool(newest)

    async def stream() -> AsyncIterator[bytes]:
        nonlocal seen
        yield f"retry: 1000\n: stream after event {seen}\n\n".encode()
        quiet = 0.0
        while not await request.is_disconnected():
            batch = await run_in_threadpool(after, seen)
            for event_id, kind, data in batch:
                seen = event_id
                yield _frame(event_id, kind, data)
            if batch:
                quiet = 0.0
                continue
            await asyncio.sleep(POLL_S)
            quiet += POLL_S
            if quiet >= KEEPALIVE_S:
                quiet = 0.0
                yield b": keep-alive\n\n"

    return StreamingResponse(
        stream(),
        media_type="text/event-stream",
        headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"},
    )
