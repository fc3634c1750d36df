"""The kinds of job a runner knows, by the name clients use in ``POST /api/v1/jobs``.

The machinery of :mod:`spinlab.jobs` knows no kind: each kind (a :class:`~spinlab.jobs.plan.
JobKind`) lives with its domain's use cases in :mod:`spinlab.services`, and
:mod:`spinlab.services.jobs.kinds` registers them all in :data:`JOB_KINDS`, the registry the
application hands to its runner (and that submissions, listings and replays read).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

from spinlab.jobs.plan import JobKind


class JobKinds(Mapping[str, JobKind]):
    """Job kinds by name, in the order they were registered (the order ``GET /jobs/kinds``
    lists them)."""

    def __init__(self) -> None:
        self._kinds: dict[str, JobKind] = {}

    def register(self, kind: JobKind) -> JobKind:
        """Add ``kind``; a second kind of the same name is refused (it is a programming error)."""
        known = self._kinds.get(kind.name)
        if known is not None and known is not kind:
            raise ValueError(f"a job kind named {kind.name!r} is registered already")
        self._kinds[kind.name] = kind
        return kind

    def submitted_by_clients(self) -> list[JobKind]:
        """The kinds ``POST /api/v1/jobs`` accepts: all but those the system queues itself."""
        return [k for k in self._kinds.values() if not k.internal]

    def __getitem__(self, name: str) -> JobKind:
        return self._kinds[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._kinds)

    def __len__(self) -> int:
        return len(self._kinds)


#: The kinds of this process, filled by :mod:`spinlab.services.jobs.kinds` when it is imported.
JOB_KINDS = JobKinds()
