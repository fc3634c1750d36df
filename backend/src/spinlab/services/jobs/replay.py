"""Replay of a finished job from the JSON its report embeds.

A job's report embeds ``{"kind": "job", "inputs": {"kind": <job kind>, "params": <stored
params>}}``. :func:`replay` recomputes the job in the request by running the job kind's own
chunk functions one after the other and assembling them as the runner does, so the replayed
result is the stored one: the same code on the same inputs, the Monte Carlo seed being part of
the stored parameters. Only work a synchronous request may do is replayed; larger parameters
are refused (422, ``limit`` named) with the job route to use instead, and the time budget of
the request is checked between chunks.

A refit reads stored datasets, which a replay has no access to, so its report also embeds the
series it fitted (``datasets``, at most :data:`MAX_REPLAY_POINTS` points). A replayed refit
stores nothing: its items have the summaries the runner keeps and ``fit_id`` null.
"""

from __future__ import annotations

from datetime import datetime
from typing import Any

import numpy as np
from pydantic import BaseModel

from spinlab import units
from spinlab.errors import InputError, LimitExceeded, ParameterError, rename_field
from spinlab.jobs.plan import ChunkResult, JobPlan
from spinlab.jobs.validation import parse_params
from spinlab.limits import check_time_budget, require_at_least, require_at_most
from spinlab.schemas.coaxial import CoaxialInputs
from spinlab.schemas.orientation import SimulationRequest
from spinlab.services.coaxial import simulation as coaxial
from spinlab.services.coaxial.design_map_job import DesignMapParams, parameters
from spinlab.services.jobs.kinds import job_kinds
from spinlab.services.jobs.monte_carlo_job import MonteCarloParams
from spinlab.services.orientation import simulation as orientation_simulation
from spinlab.services.orientation.satellite_simulation_job import (
    SatelliteSimulationParams,
    run_samples,
)
from spinlab.services.spin_decay import refit_job
from spinlab.services.spin_decay.fit_series import SeriesInput
from spinlab.services.spin_decay.report_sources import MAX_REPLAY_POINTS
from spinlab.settings import Settings, get_settings

#: Coaxial Monte Carlo samples replayed in one request: each is the simulation of one cell of
#: a design map, so as many as the cells of a synchronous map.
MAX_REPLAY_COAXIAL_SAMPLES = coaxial.MAX_SYNC_CELLS
#: Averaged-law Monte Carlo samples replayed in one request (each a cheap ODE and one fit).
MAX_REPLAY_AVERAGED_SAMPLES = 2000


# -- bounds of a replay ----------------------------------------------------------------------
def _limit(
    limit: str,
    value: float,
    maximum: float,
    what: str,
    kind: str,
    field: str,
    *,
    in_days: bool = False,
) -> None:
    """``require_at_most`` for a replay's inputs; ``in_days``: a duration in s, shown in days."""
    require_at_most(
        limit, value, maximum, what=what, job_kind=kind, field=f"inputs.{field}",
        unit="days" if in_days else None, per_unit=units.DAY if in_days else 1.0,
    )  # fmt: skip


def _check_design_map(params: DesignMapParams) -> None:
    cells = params.n_a * params.n_c
    field = "params.n_a" if params.n_a >= params.n_c else "params.n_c"
    what = "The number of cells of the map (along Δ_A × along Δ_C)"
    _limit("max_sync_cells", cells, coaxial.MAX_SYNC_CELLS, what, "design-map", field)
    base = parameters(params.base, "inputs.params.base")
    work = (cells + len(params.candidates) + 1) * coaxial.nutation_periods(base)
    what = "The work of the integration (cells × nutation periods |ω|T/2π)"
    _limit("max_sync_cell_periods", work, coaxial.MAX_SYNC_CELL_PERIODS, what, "design-map", field)


def _check_satellite(params: SatelliteSimulationParams, settings: Settings) -> None:
    kind = "satellite-simulation"
    samples = run_samples(params.n_points)
    what = "The samples of the run"
    _limit("max_sync_samples", samples, settings.max_sync_samples, what, kind, "params.n_points")
    duration = units.days_to_s(params.duration_days)
    what = "The simulated duration"
    maximum = settings.max_sync_duration_s
    _limit(
        "max_sync_duration_s", duration, maximum, what, kind, "params.duration_days", in_days=True
    )
    require_at_least(
        "min_sync_rtol", params.rtol, settings.min_sync_rtol, what="The relative tolerance",
        job_kind=kind, field="inputs.params.rtol",
    )  # fmt: skip
    # Priced as POST /orientation/simulate prices the same run (bounds and a trial run).
    run = SimulationRequest.model_validate(
        params.model_dump(by_alias=True, exclude={"segment_revolutions"})
    )
    orientation_simulation.price_simulation(run, field_prefix="inputs.params.")


def _check_monte_carlo(params: MonteCarloParams, settings: Settings) -> None:
    kind, field, n = "monte-carlo", "params.n_samples", params.n_samples
    if params.model == "coaxial":
        what = "The number of samples of a coaxial study"
        _limit("max_replay_samples", n, MAX_REPLAY_COAXIAL_SAMPLES, what, kind, field)
        nominal = parse_params(CoaxialInputs, params.base, "inputs.params.base")
        base = parameters(nominal, "inputs.params.base")
        work = n * coaxial.nutation_periods(base)
        what = "The work of the integrations (samples × nutation periods |ω|T/2π)"
        _limit("max_sync_cell_periods", work, coaxial.MAX_SYNC_CELL_PERIODS, what, kind, field)
    elif params.tau_method == "averaged":
        what = "The number of samples of an averaged-law study"
        _limit("max_replay_samples", n, MAX_REPLAY_AVERAGED_SAMPLES, what, kind, field)
    else:
        # All samples together may simulate as long as one synchronous simulation.
        nominal_run = parse_params(SimulationRequest, params.base, "inputs.params.base")
        total = n * units.days_to_s(nominal_run.duration_days)
        what = "The simulated time of all samples together (samples × duration)"
        maximum = settings.max_sync_duration_s
        _limit("max_sync_duration_s", total, maximum, what, kind, field, in_days=True)
        # The nominal run, priced n times: the dispersed runs cost about as much.
        orientation_simulation.price_simulation(
            nominal_run, runs=n, field_prefix="inputs.params.base."
        )


# -- replay ----------------------------------------------------------------------------------
def _run_chunks(plan: JobPlan, kind: str) -> dict[str, Any]:
    """Every chunk in this process, in order, as a runner with one worker would run them."""
    done: dict[int, ChunkResult] = {}
    while len(done) < plan.total:
        for task in plan.ready(done):
            check_time_budget(f"replay of a {kind} job, chunk {task.position}", job_kind=kind)
            done[task.position] = task.fn(*task.args)
    return plan.combine(done)


def _series(interval: dict[str, Any], where: str) -> SeriesInput:
    try:
        t0 = interval.get("t0")
        return SeriesInput(
            label=str(interval["label"]),
            t0=datetime.fromisoformat(t0) if t0 else None,
            t_s=np.asarray(interval["t_s"], dtype=np.float64),
            omega_rad_s=np.asarray(interval["omega_rad_s"], dtype=np.float64),
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(f"{where}: not a series of a report ({exc})", field=where) from exc


def _replay_refit(params: refit_job.RefitParams, payload: dict[str, Any]) -> dict[str, Any]:
    datasets = payload.get("datasets")
    if datasets is None and isinstance(payload.get("n_points"), int):
        raise LimitExceeded(
            f"The refit fits {payload['n_points']} points, above the {MAX_REPLAY_POINTS} a "
            "report embeds for a synchronous replay (max_replay_points). Run it as a job "
            'instead: POST /api/v1/jobs with {"kind": "refit", ...}.',
            limit="max_replay_points",
            maximum=MAX_REPLAY_POINTS,
            value=payload["n_points"],
            field="inputs.params.dataset_ids",
            job_kind="refit",
        )
    if not isinstance(datasets, list):
        raise InputError(
            "datasets: a refit is replayed from the series its report embeds", field="datasets"
        )
    by_id = {d.get("dataset_id"): d for d in datasets if isinstance(d, dict)}
    points = sum(len(iv.get("t_s", [])) for d in by_id.values() for iv in d.get("intervals", []))
    what = "The points of the datasets"
    _limit("max_replay_points", points, MAX_REPLAY_POINTS, what, "refit", "params.dataset_ids")
    options = params.options.model_dump(by_alias=True)
    items = []
    for i, dataset_id in enumerate(params.dataset_ids):
        entry = by_id.get(dataset_id)
        if entry is None:
            field = f"inputs.params.dataset_ids[{i}]"
            raise InputError(
                f"{field}: the series of dataset {dataset_id!r} are not embedded (it was "
                "deleted before the report was made)",
                field=field,
            )
        check_time_budget(f"replay of a refit job, dataset {i}", job_kind="refit")
        series = [_series(iv, f"datasets[{i}]") for iv in entry.get("intervals", [])]
        chunk = refit_job.refit_dataset(dataset_id, series, options, entry.get("example"))
        summary = chunk["fit"]["summary"] if chunk["fit"] is not None else None
        # What the runner keeps of a chunk (refit_job.store_fit), without a stored fit.
        item = {"dataset_id": dataset_id, "fit_id": None, "error": chunk["error"]}
        if summary is not None:
            item.update({k: summary.get(k) for k in refit_job.SUMMARY_FIELDS})
        items.append(item)
    return {
        "options": options,
        "n_datasets": len(items),
        "n_fitted": sum(1 for it in items if it["error"] is None),
        "n_rejected": sum(1 for it in items if it["error"] is not None),
        "items": items,
    }


def replay(payload: dict[str, Any]) -> dict[str, Any]:
    """Recompute a job's result from the replay JSON of its report, within synchronous bounds."""
    inputs = payload["inputs"]
    name = inputs.get("kind")
    kind = job_kinds().get(str(name))
    if kind is None:
        raise InputError(
            f"inputs.kind: unknown job kind {name!r}; one of {', '.join(sorted(job_kinds()))}",
            field="inputs.kind",
        )
    settings = get_settings()
    try:
        parsed = parse_params(kind.params_model, inputs.get("params"), "inputs.params")
        params: BaseModel = kind.normalise(parsed)
        if isinstance(params, refit_job.RefitParams):
            return _replay_refit(params, payload)
        if isinstance(params, DesignMapParams):
            _check_design_map(params)
        elif isinstance(params, SatelliteSimulationParams):
            _check_satellite(params, settings)
        elif isinstance(params, MonteCarloParams):
            _check_monte_carlo(params, settings)
        # The kinds other than refit plan without the database.
        plan = kind.plan(params, None)  # type: ignore[arg-type]
        return _run_chunks(plan, kind.name)
    except ParameterError as exc:
        if str(exc.extra.get("field", "")).startswith("inputs."):
            raise
        # A rejection by the kind's own checks (``params.…``), named by its path in the JSON.
        rename_field(exc, f"inputs.{exc.extra.get('field') or 'params'}")
        raise
