"""The registry of job kinds, by the name clients use in ``POST /api/v1/jobs`` and jobs list."""

from __future__ import annotations

from types import MappingProxyType

from spinlab.jobs import design_map, monte_carlo, refit, satellite_simulation, watch_refit
from spinlab.jobs.plan import JobKind

KINDS: MappingProxyType[str, JobKind] = MappingProxyType(
    {
        k.name: k
        for k in (
            design_map.KIND,
            satellite_simulation.KIND,
            monte_carlo.KIND,
            refit.KIND,
            watch_refit.KIND,
        )
    }
)
#: Kinds that the system queues itself, not clients (``POST /api/v1/jobs`` refuses them).
INTERNAL_KINDS = frozenset({watch_refit.NAME})
