"""Recompute a result from the replay JSON embedded in its report.

Each result kind names the function that recomputes it from its inputs; the embedded JSON is
``{"kind": ..., "inputs": {...}}`` plus kind-specific context.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from pydantic import ValidationError

from spinlab.errors import InputError
from spinlab.services.coaxial import approximation_errors as coaxial_errors
from spinlab.services.coaxial import reports as coaxial_reports
from spinlab.services.jobs import replay as job_replay
from spinlab.services.jobs import report_sources
from spinlab.services.orientation import reports as orientation_reports
from spinlab.services.spin_decay import fit_reports

Replayer = Callable[[dict[str, Any]], dict[str, Any]]

REPLAYERS: dict[str, Replayer] = {
    fit_reports.KIND: fit_reports.replay,
    coaxial_reports.SIMULATION_KIND: coaxial_reports.replay_simulation,
    coaxial_reports.DESIGN_MAP_KIND: coaxial_reports.replay_design_map,
    coaxial_errors.KIND: coaxial_errors.replay,
    orientation_reports.SIMULATION_KIND: orientation_reports.replay_simulation,
    orientation_reports.DECAY_LAW_KIND: orientation_reports.replay_decay_law,
    orientation_reports.REQUIRED_MOMENTS_KIND: orientation_reports.replay_required_moments,
    report_sources.KIND: job_replay.replay,
}


def replay(payload: dict[str, Any]) -> dict[str, Any]:
    kind = payload.get("kind")
    replayer = REPLAYERS.get(str(kind))
    if replayer is None:
        raise InputError(
            f"Unknown result kind {kind!r}; known kinds: {', '.join(sorted(REPLAYERS))}.",
            field="kind",
        )
    if not isinstance(payload.get("inputs"), dict):
        raise InputError("The replay JSON has no 'inputs' object.", field="inputs")
    try:
        return replayer(payload)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first.get("loc", ()))
        raise InputError(f"inputs.{where}: {first.get('msg')}", field=f"inputs.{where}") from exc
