"""Events reach the stream only after the transaction that wrote them has committed, and in
the order of publication, on SQLite and PostgreSQL.

The bug this pins: ids drawn at insert follow the order of the writes, so an event written
first and committed last got a lower id than one already delivered, and a follower asking for
the ids above the last it had seen never got it.
"""

from __future__ import annotations

import threading

import pytest
from sqlalchemy import select
from sqlalchemy.orm import Session, sessionmaker

from live_servers import reset_postgres
from spinlab.storage.database import make_engine, make_session_factory, migrate, transaction
from spinlab.storage.events import add_event, events_after, last_event_id, publish_committed
from spinlab.storage.models import Event


def _follow(factory: sessionmaker[Session], seen: int) -> list[tuple[int, str]]:
    """What a follower that has seen ``seen`` gets now (as ``GET /api/v1/events`` reads)."""
    publish_committed(factory)
    with transaction(factory) as session:
        return [(e.seq or 0, e.kind) for e in events_after(session, seen)]


def test_uncommitted_and_rolled_back_events_are_not_published(database_url: str) -> None:
    engine = make_engine(database_url)
    migrate(engine)
    factory = make_session_factory(engine)
    with transaction(factory) as session:
        add_event(session, "append", {"n": 1}, "d1")
    assert _follow(factory, 0) == [(1, "append")]

    # an open transaction's event is written (it has its row id) but not published
    open_tx = factory()
    add_event(open_tx, "append", {"n": 2}, "d1")
    open_tx.flush()
    assert _follow(factory, 1) == []
    open_tx.rollback()
    open_tx.close()
    assert _follow(factory, 1) == []  # rolled back: nothing, ever

    with pytest.raises(RuntimeError), transaction(factory) as session:
        add_event(session, "append", {"n": 3}, "d1")
        session.flush()
        raise RuntimeError("a check after the event failed")
    assert _follow(factory, 1) == []

    with transaction(factory) as session:
        add_event(session, "refit", {"n": 4}, "d1")
    assert _follow(factory, 1) == [(2, "refit")]
    with transaction(factory) as session:
        assert last_event_id(session) == 2
        # only the committed events are stored, and published without gaps
        rows = session.scalars(select(Event).order_by(Event.id))
        assert [(e.seq, e.data) for e in rows] == [(1, {"n": 1}), (2, {"n": 4})]
    engine.dispose()


def test_an_event_committed_after_a_later_written_one_is_still_delivered(
    postgres_url: str,
) -> None:
    """Two writers at once (PostgreSQL; SQLite has one writer at a time, so its events commit
    in the order they are written): the first to write commits last."""
    reset_postgres(postgres_url)
    engine = make_engine(postgres_url)
    migrate(engine)
    factory = make_session_factory(engine)
    early = factory()
    add_event(early, "append", {"dataset": "a"}, "a")
    early.flush()  # the lower row id, drawn first
    with transaction(factory) as session:
        add_event(session, "append", {"dataset": "b"}, "b")
    delivered = _follow(factory, 0)
    assert delivered == [(1, "append")]
    seen = delivered[-1][0]
    early.commit()
    early.close()
    later = _follow(factory, seen)
    assert later == [(2, "append")]
    with transaction(factory) as session:
        by_seq = [(e.seq, e.dataset_id) for e in events_after(session, 0)]
        assert by_seq == [(1, "b"), (2, "a")]
        ids = {e.dataset_id: e.id for e in events_after(session, 0)}
        assert ids["a"] < ids["b"]  # the order of the writes, which the stream does not follow
    engine.dispose()


def test_concurrent_publishers_give_each_event_one_place(postgres_url: str) -> None:
    reset_postgres(postgres_url)
    engine = make_engine(postgres_url)
    migrate(engine)
    factory = make_session_factory(engine)
    with transaction(factory) as session:
        for n in range(50):
            add_event(session, "append", {"n": n})
    threads = [threading.Thread(target=publish_committed, args=(factory,)) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    with transaction(factory) as session:
        rows = list(session.scalars(select(Event).order_by(Event.id)))
    assert [e.seq for e in rows] == list(range(1, 51))
    engine.dispose()
