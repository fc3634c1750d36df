"""The compute scheduler's admission and dispatch, on an engine that runs nothing by itself.

The engine below only records what was started and lets the test finish each call, so every
decision of the scheduler (what starts, what waits, what is refused) is checked exactly.
"""

from __future__ import annotations

import concurrent.futures as cf

import pytest

from manual_engine import ManualEngine
from spinlab.execution.scheduler import ComputeScheduler, QueueFull, ShuttingDown, Ticket


def _submit(s: ComputeScheduler, key: str, owner: str = "a", kind: str = "sync") -> Ticket:
    return s.submit(lambda: None, (), owner=owner, kind=kind, key=key)  # type: ignore[arg-type]


def test_a_token_holds_at_most_its_share_of_the_workers() -> None:
    engine = ManualEngine(4)
    s = ComputeScheduler(engine, max_queued=10, owner_share=0.5)
    for i in range(4):
        _submit(s, f"a{i}", owner="a")
    assert engine.keys() == ["a0", "a1"]  # two of four workers, two wait
    b = _submit(s, "b0", owner="b")
    assert engine.keys() == ["a0", "a1", "b0"]  # another token starts at once
    engine.finish("a0")
    assert engine.keys() == ["a0", "a1", "b0", "a2"]
    assert b.state == "running"


def test_one_worker_is_always_a_whole_share() -> None:
    engine = ManualEngine(1)
    s = ComputeScheduler(engine, max_queued=10, owner_share=0.5)
    _submit(s, "a0")
    assert engine.keys() == ["a0"]


def test_the_queue_is_bounded_and_refuses_at_once_when_full() -> None:
    engine = ManualEngine(1)
    s = ComputeScheduler(engine, max_queued=2, owner_share=1.0)
    _submit(s, "x0")  # runs
    _submit(s, "x1")
    _submit(s, "x2")  # two wait
    with pytest.raises(QueueFull):
        _submit(s, "x3")
    assert s.stats() == {"queued_sync": 2, "queued_jobs": 0, "running": 1, "capacity": 1}
    # Job chunks are the runner's to bound: they never count against the requests' queue.
    _submit(s, "j0", kind="job")


def test_job_chunks_get_a_worker_and_requests_the_others() -> None:
    engine = ManualEngine(2)
    s = ComputeScheduler(engine, max_queued=10, owner_share=1.0)
    for i in range(3):
        _submit(s, f"j{i}", owner="jobs", kind="job")
    assert engine.keys() == ["j0", "j1"]  # an idle pool runs the job on every worker
    _submit(s, "r0", owner="a")
    engine.finish("j0")
    assert engine.keys()[-1] == "r0"  # the request goes first while a chunk still runs
    engine.finish("j1")
    assert engine.keys()[-1] == "j2"  # but a waiting chunk never waits for every request


def test_a_queued_ticket_is_withdrawn_and_a_running_one_stopped() -> None:
    engine = ManualEngine(1)
    s = ComputeScheduler(engine, max_queued=10, owner_share=1.0)
    running = _submit(s, "r")
    waiting = _submit(s, "w")
    assert s.withdraw(waiting) and waiting.future.cancelled()
    assert not s.withdraw(running)
    s.cancel(running)
    assert engine.cancelled == ["r"]
    with pytest.raises(cf.CancelledError):
        running.future.result(timeout=0)
    assert s.stats()["running"] == 0  # the worker is free for the next call


def test_close_fails_what_waits_and_refuses_new_work() -> None:
    engine = ManualEngine(1)
    s = ComputeScheduler(engine, max_queued=10, owner_share=1.0)
    _submit(s, "r")
    waiting = _submit(s, "w")
    s.close()
    assert isinstance(waiting.future.exception(), ShuttingDown)
    assert engine.closed
    with pytest.raises(ShuttingDown):
        _submit(s, "late")
