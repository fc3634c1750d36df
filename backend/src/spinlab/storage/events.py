"""The event stream's table: events are added in the caller's transaction, published (given
their place in the stream) only after that transaction has committed, and read in that order.

An event row is written with the change it reports, so it exists exactly when the change does
(a rolled-back append leaves no event). Its place in the stream, ``seq``, is not drawn then:
ids drawn at insert follow the order in which transactions *write*, not the order in which
they *commit*, and a follower that has seen id N and asks for the ids above N would never get
an event whose transaction committed after one with a higher id had been delivered.
:func:`publish_committed` gives ``seq`` in a short transaction of its own to every committed
event that has none, one publisher at a time (an advisory lock on PostgreSQL, the write lock
on SQLite): a ``seq`` is drawn only for an event already committed, and later publishers draw
higher ones, so a follower that has seen ``seq`` N gets every event published after it by
asking for ``seq`` above N.
"""

from __future__ import annotations

from typing import Any

from sqlalchemy import func, select, text, update
from sqlalchemy.orm import Session, sessionmaker

from spinlab.storage.database import lock_for_write, transaction
from spinlab.storage.models import Event

#: The key of the PostgreSQL advisory lock that serialises publishers (any fixed 64-bit
#: number no other lock of the database uses: "spinlab" in ASCII).
PUBLISH_LOCK_KEY = 0x7370696E6C6162


def add_event(
    session: Session, kind: str, data: dict[str, Any], dataset_id: str | None = None
) -> None:
    """Write an event in ``session``'s transaction; it is published after the commit."""
    session.add(Event(kind=kind, dataset_id=dataset_id, data=data))


def publish(session: Session) -> int:
    """Give the committed events that have no ``seq`` the next ones, in id order; how many.

    Run in a transaction of its own (:func:`publish_committed`): what it sees is committed.
    """
    pending = select(Event.id).where(Event.seq.is_(None)).order_by(Event.id)
    if session.scalars(pending.limit(1)).first() is None:
        return 0  # nothing to publish: no lock taken, the common case of a polling stream
    if session.get_bind().dialect.name == "postgresql":
        session.execute(text("SELECT pg_advisory_xact_lock(:key)"), {"key": PUBLISH_LOCK_KEY})
    else:
        lock_for_write(session)
    # read again under the lock: another publisher may have published them meanwhile
    ids = list(session.scalars(pending))
    top = int(session.scalar(select(func.max(Event.seq))) or 0)
    for offset, event_id in enumerate(ids, start=1):
        session.execute(
            update(Event)
            .where(Event.id == event_id, Event.seq.is_(None))
            .values(seq=top + offset)
            .execution_options(synchronize_session=False)
        )
    return len(ids)


def publish_committed(factory: sessionmaker[Session]) -> int:
    """:func:`publish` in a transaction of its own, committed before anything is read."""
    with transaction(factory) as session:
        return publish(session)


def events_after(session: Session, after_seq: int, limit: int = 100) -> list[Event]:
    """Published events with ``seq`` above ``after_seq``, in stream order."""
    stmt = select(Event).where(Event.seq > after_seq).order_by(Event.seq).limit(limit)
    return list(session.scalars(stmt))


def last_event_id(session: Session) -> int:
    """The ``seq`` of the newest published event (0: none yet)."""
    return int(session.scalar(select(func.max(Event.seq))) or 0)
