"""What a job kind hands the runner: chunks to compute, and how to put their results together.

A job is split into chunks so that progress is real (one chunk done is one step of the
progress bar) and so that several workers share the load. A chunk is a call of a module-level
function on plain arguments: it is pickled by reference, so a Dask worker runs it from the same
installed ``spinlab`` package as the API. A chunk returns a JSON-compatible dict; the runner
stores it in the database the moment it arrives, so a job resumed after a crash redoes only the
chunks that were lost.

Chunks of most kinds are independent (:class:`IndependentChunks`); a long simulation is a chain
in which each segment starts from the state the previous one ended in (:class:`ChainedChunks`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from pydantic import BaseModel
from sqlalchemy.orm import Session

ChunkResult = dict[str, Any]


@dataclass(frozen=True)
class ChunkTask:
    """One unit of work: ``fn(*args)`` returns the chunk's JSON-compatible result."""

    position: int
    fn: Callable[..., ChunkResult]
    args: tuple[Any, ...]


class JobPlan(Protocol):
    """The chunks of one job and the assembly of its result."""

    @property
    def total(self) -> int: ...

    def ready(self, completed: Mapping[int, ChunkResult]) -> list[ChunkTask]:
        """Chunks not yet completed whose inputs are available."""
        ...

    def combine(self, completed: Mapping[int, ChunkResult]) -> dict[str, Any]:
        """The job's result from all of its chunks (called once every chunk is done)."""
        ...


@dataclass(frozen=True)
class IndependentChunks:
    """Chunks that can run in any order, on any worker, all at once."""

    tasks: Sequence[ChunkTask]
    assemble: Callable[[Mapping[int, ChunkResult]], dict[str, Any]]

    @property
    def total(self) -> int:
        return len(self.tasks)

    def ready(self, completed: Mapping[int, ChunkResult]) -> list[ChunkTask]:
        return [t for t in self.tasks if t.position not in completed]

    def combine(self, completed: Mapping[int, ChunkResult]) -> dict[str, Any]:
        return self.assemble(completed)


@dataclass(frozen=True)
class ChainedChunks:
    """Chunks run one after the other: chunk k gets the result of chunk k − 1.

    ``make(k, previous)`` builds chunk k from the result of chunk k − 1 (None for k = 0).
    """

    n_chunks: int
    make: Callable[[int, ChunkResult | None], ChunkTask]
    assemble: Callable[[Mapping[int, ChunkResult]], dict[str, Any]]

    @property
    def total(self) -> int:
        return self.n_chunks

    def ready(self, completed: Mapping[int, ChunkResult]) -> list[ChunkTask]:
        k = 0
        while k in completed:
            k += 1
        if k >= self.n_chunks:
            return []
        return [self.make(k, completed[k - 1] if k else None)]

    def combine(self, completed: Mapping[int, ChunkResult]) -> dict[str, Any]:
        return self.assemble(completed)


@dataclass(frozen=True)
class JobKind:
    """A kind of job: its parameters and how to split it.

    ``plan(params, session)`` validates what the model alone cannot (physics ranges, datasets
    that must exist), raising :class:`spinlab.errors.ParameterError` naming the field, and
    returns the plan. It is called at submission and again by the runner when the job starts,
    so it must be deterministic in ``params``; ``normalise`` fixes at submission what would
    not be (a random seed). ``on_chunk`` stores side products of a chunk in the same
    transaction as the chunk and returns what to keep of it (the refit kind stores the fits).
    """

    name: str
    summary: str
    params_model: type[BaseModel]
    plan: Callable[[BaseModel, Session], JobPlan]
    on_chunk: Callable[[Session, str, int, ChunkResult], ChunkResult] | None = None
    normalise: Callable[[BaseModel], BaseModel] = field(default=lambda p: p)
    assemble_in_worker: bool = True
    """Whether the result is assembled by a worker (:func:`assemble_job`); a kind whose plan
    reads the database (refit) assembles in the runner, from small per-chunk summaries."""
    internal: bool = False
    """Whether the system queues jobs of this kind itself (``POST /api/v1/jobs`` refuses it)."""


def assemble_job(
    params_model: type[BaseModel],
    plan: Callable[[BaseModel, Session], JobPlan],
    params: dict[str, Any],
    completed: dict[int, ChunkResult],
) -> ChunkResult:
    """The result of a job from its chunks, on a worker, as JSON text (``{"json": ...}``) for
    the runner to store as it is.

    The plan is made again here from the stored parameters (plans are deterministic in them)
    with the kind's model and ``plan`` function, both passed by reference, so that nothing but
    plain data and the names of module-level code cross to the worker.
    """
    import pydantic_core

    job_plan = plan(params_model.model_validate(params), None)  # type: ignore[arg-type]
    return {"json": pydantic_core.to_json(job_plan.combine(completed)).decode("utf-8")}
