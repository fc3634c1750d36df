"""Each kind registers itself with its domain's module; the machinery knows none by name."""

from __future__ import annotations

import pytest

from spinlab.jobs.plan import JobKind
from spinlab.jobs.registry import JobKinds
from spinlab.services.jobs.kinds import KIND_MODULES, job_kinds


def test_every_kind_module_registered_its_own_kind() -> None:
    registry = job_kinds()
    assert [m.KIND for m in KIND_MODULES] == [registry[name] for name in registry]
    assert list(registry) == [
        "design-map", "satellite-simulation", "monte-carlo", "refit", "watch-refit",
    ]  # fmt: skip
    assert [k.name for k in registry.submitted_by_clients()] == list(registry)[:-1]


def test_a_second_kind_of_a_registered_name_is_refused() -> None:
    registry = JobKinds()
    kind = job_kinds()["refit"]
    assert registry.register(kind) is kind
    assert registry.register(kind) is kind  # the same kind again: harmless
    other = JobKind(name="refit", summary="", params_model=kind.params_model, plan=kind.plan)
    with pytest.raises(ValueError, match="registered already"):
        registry.register(other)
