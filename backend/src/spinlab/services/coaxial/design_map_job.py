"""The ``design-map`` job: the Fig. 3 map of the coaxial paper on a grid of any size.

The grid is cut into tiles of whole rows (and, for very wide grids, column blocks), each at
least 2 × 2 so that a tile is itself a design map over a sub-range: every tile is one call of
:func:`~spinlab.physics.coaxial_design_map.compute_design_map` on a worker, so the numerics and
their checks are those of the synchronous endpoint, cell for cell. One more chunk evaluates and
ranks the candidate points and the constant-inertia reference.
"""

from __future__ import annotations

import itertools
import threading
from collections.abc import Mapping
from dataclasses import asdict, replace
from typing import Any

import numpy as np
from pydantic import BaseModel, Field
from sqlalchemy.orm import Session

from spinlab.errors import ParameterError
from spinlab.jobs.plan import (
    ChunkResult,
    ChunkTask,
    IndependentChunks,
    JobKind,
)
from spinlab.jobs.registry import JOB_KINDS
from spinlab.jobs.validation import field_path, physics_fields
from spinlab.json_numbers import finite_or_none, json_floats
from spinlab.physics.coaxial_analytic import design_criterion, design_region
from spinlab.physics.coaxial_design_map import (
    MAX_CELLS,
    Candidate,
    check_design_map_inputs,
    compute_design_map,
)
from spinlab.physics.coaxial_params import (
    CentreOfMassShift,
    CoaxialParameters,
    centre_of_mass_shift,
    coaxial_parameters,
)
from spinlab.schemas.coaxial import METRIC_UNITS, CoaxialInputs, DesignMapGrid, Metric

#: The ensemble kernel is parallel numba code, whose default threading layer must not be
#: entered by two threads of one process at once; a worker with several threads takes turns.
KERNEL_LOCK = threading.Lock()


class DesignMapParams(DesignMapGrid):
    """The body of ``POST /coaxial/design-map`` (without curves), as large as 2^20 cells."""

    cells_per_chunk: int = Field(
        4096, ge=4, le=65536, description="Cells per chunk (progress step and unit of work)"
    )


#: The inputs that are parameters of :func:`coaxial_parameters` (the rest are built apart).
_PARAMETER_FIELDS = set(CoaxialInputs.model_fields) - {"centre_of_mass"}


def parameters(inputs: CoaxialInputs, prefix: str = "") -> CoaxialParameters:
    """Numerics parameters of the inputs; a rejection names the field under ``prefix``."""
    with physics_fields(prefix):
        return coaxial_parameters(**inputs.model_dump(include=_PARAMETER_FIELDS))


def centre_of_mass(
    inputs: CoaxialInputs,
    params: CoaxialParameters,
    prefix: str = "",
    *,
    delta_a_max: float | None = None,
) -> CentreOfMassShift | None:
    """The mass and offset laws of (2.12), checked against ``params``; None for (2.15).

    A map or a set of curves has many Δ_A: the reduced inertia A₃(t) − m(t)ρ_C²(t) is
    smallest for the largest, ``delta_a_max``, which is the one checked.
    """
    com = inputs.centre_of_mass
    if com is None:
        return None
    worst = params if delta_a_max is None else replace(params, delta_a=delta_a_max)
    with physics_fields(field_path(prefix, ["centre_of_mass"])):
        shift = centre_of_mass_shift(
            mass0_kg=com.mass_initial_kg,
            mass_final_kg=com.mass_final_kg,
            rho_c_final_m=com.rho_c_final_m,
        )
        shift.check_against(worst)
    return shift


def blocks(n: int, size: int) -> list[tuple[int, int]]:
    """[start, stop) blocks of ``size`` covering range(n), none shorter than 2 (n ≥ 2)."""
    size = max(2, size)
    spans = list(itertools.pairwise([*range(0, n, size), n]))
    if len(spans) > 1 and spans[-1][1] - spans[-1][0] < 2:
        (a, _), (_, b) = spans[-2], spans[-1]
        spans[-2:] = [(a, b)]
    return spans


#: Cells of the first chunk of a map (at least two rows): it finishes within seconds, so that
#: the page shows progress and a time-left estimate soon after a large map was submitted.
FIRST_CHUNK_CELLS = 256


def tiles(n_a: int, n_c: int, cells_per_chunk: int) -> list[tuple[int, int, int, int]]:
    """Row blocks (split into column blocks only when a pair of rows exceeds the budget).

    The first row block is small (about :data:`FIRST_CHUNK_CELLS`) when the others are larger.
    """
    cols = n_c if 2 * n_c <= cells_per_chunk else max(2, cells_per_chunk // 2)
    rows = max(2, cells_per_chunk // cols)
    first = max(2, min(rows, FIRST_CHUNK_CELLS // cols))
    if first < rows and n_a - first >= 2:
        row_blocks = [(0, first)] + [(first + a, first + b) for a, b in blocks(n_a - first, rows)]
    else:
        row_blocks = blocks(n_a, rows)
    return [(r0, r1, c0, c1) for r0, r1 in row_blocks for c0, c1 in blocks(n_c, cols)]


def design_map_tile(
    base: dict[str, Any],
    a_range: tuple[float, float],
    n_rows: int,
    c_range: tuple[float, float],
    n_cols: int,
    metric: Metric,
) -> ChunkResult:
    """One tile of the map, on a worker: full-equation and averaged metric of every cell."""
    inputs = CoaxialInputs.model_validate(base)
    params = parameters(inputs)
    com = centre_of_mass(inputs, params, delta_a_max=a_range[1])
    with KERNEL_LOCK:
        tile = compute_design_map(
            params, a_range, c_range, n_rows, n_cols, metric, centre_of_mass=com
        )
    return {
        "metric_full": json_floats(tile.metric_full),
        "metric_averaged": json_floats(tile.metric_averaged),
        "n_failed": int(np.count_nonzero(~np.isfinite(tile.metric_full))),
        "message": tile.message,
    }


def design_map_candidates(
    base: dict[str, Any],
    a_range: tuple[float, float],
    c_range: tuple[float, float],
    metric: Metric,
    candidates: list[dict[str, Any]],
) -> ChunkResult:
    """Candidates ranked by (4.9) with their metrics, and the constant-inertia reference."""
    inputs = CoaxialInputs.model_validate(base)
    params = parameters(inputs)
    points = [Candidate(c["label"], c["delta_a"], c["delta_c"]) for c in candidates]
    com = centre_of_mass(
        inputs, params, delta_a_max=max([a_range[1], *(p.delta_a for p in points)])
    )
    with KERNEL_LOCK:
        ref = compute_design_map(params, a_range, c_range, 2, 2, metric, points, centre_of_mass=com)
    return {
        "k": ref.k,
        "line": {"delta_c": list(ref.line_delta_c), "delta_a": list(ref.line_delta_a)},
        "constant_inertia": {
            "metric_full": finite_or_none(ref.constant_inertia_full),
            "metric_averaged": finite_or_none(ref.constant_inertia_averaged),
        },
        "candidates": [
            {k: finite_or_none(v) if isinstance(v, float) else v for k, v in asdict(c).items()}
            for c in ref.candidates
        ],
    }


def plan_design_map(raw: BaseModel, _session: Session) -> IndependentChunks:
    params = DesignMapParams.model_validate(raw)
    if params.n_a * params.n_c > MAX_CELLS:
        raise ParameterError(
            f"params.n_a: the map has {params.n_a} × {params.n_c} = "
            f"{params.n_a * params.n_c:,} cells, more than {MAX_CELLS:,}",
            field="params.n_a",
            limit="design_map_cells",
        )
    coaxial = parameters(params.base, "params.base")
    points = [Candidate(c.label, c.delta_a, c.delta_c) for c in params.candidates]
    centre_of_mass(
        params.base,
        coaxial,
        "params.base",
        delta_a_max=max([params.delta_a_range[1], *(p.delta_a for p in points)]),
    )
    # Every range, count and candidate check of the numerics, without integrating (the
    # plan is made in the API process, which runs no kernel).
    with physics_fields("params"):
        check_design_map_inputs(
            coaxial, params.delta_a_range, params.delta_c_range, 2, 2, params.metric, points
        )
    base = params.base.model_dump()
    grid_a = np.linspace(*params.delta_a_range, params.n_a)
    grid_c = np.linspace(*params.delta_c_range, params.n_c)
    spans = tiles(params.n_a, params.n_c, params.cells_per_chunk)
    tasks = [
        ChunkTask(
            position=i,
            fn=design_map_tile,
            args=(
                base,
                (float(grid_a[r0]), float(grid_a[r1 - 1])),
                r1 - r0,
                (float(grid_c[c0]), float(grid_c[c1 - 1])),
                c1 - c0,
                params.metric,
            ),
        )
        for i, (r0, r1, c0, c1) in enumerate(spans)
    ]
    tasks.append(
        ChunkTask(
            position=len(spans),
            fn=design_map_candidates,
            args=(
                base,
                params.delta_a_range,
                params.delta_c_range,
                params.metric,
                [c.model_dump() for c in params.candidates],
            ),
        )
    )

    def assemble(done: Mapping[int, ChunkResult]) -> dict[str, Any]:
        full = np.full((params.n_a, params.n_c), np.nan)
        averaged = np.full((params.n_a, params.n_c), np.nan)
        n_failed = 0
        messages = []
        for i, (r0, r1, c0, c1) in enumerate(spans):
            tile = done[i]
            full[r0:r1, c0:c1] = np.array(tile["metric_full"], dtype=np.float64)
            averaged[r0:r1, c0:c1] = np.array(tile["metric_averaged"], dtype=np.float64)
            n_failed += int(tile["n_failed"])
            if tile["message"] != "ok":
                messages.append(tile["message"])
        ref = done[len(spans)]
        mesh_a, mesh_c = np.meshgrid(grid_a, grid_c, indexing="ij")
        criterion = design_criterion(mesh_a, mesh_c, coaxial.a_total, coaxial.c1)
        # The shape of the synchronous POST /coaxial/design-map answer, so that one view
        # renders both (without curves: those come from POST /coaxial/curves).
        return {
            "inputs": params.model_dump(mode="json"),
            "k": ref["k"],
            "line": ref["line"],
            "metric": params.metric,
            "metric_unit": METRIC_UNITS[params.metric],
            "grid": {
                "delta_a": grid_a.tolist(),
                "delta_c": grid_c.tolist(),
                "metric_full": json_floats(full),
                "metric_averaged": json_floats(averaged),
                "criterion": criterion.tolist(),
                "region": design_region(mesh_a, mesh_c, coaxial.a_total, coaxial.c1).tolist(),
            },
            "candidates": ref["candidates"],
            "constant_inertia": ref["constant_inertia"],
            "curves": None,
            "n_failed_cells": n_failed,
            "success": n_failed == 0,
            "message": "ok" if not messages else "; ".join(messages[:5]),
        }

    return IndependentChunks(tasks=tasks, assemble=assemble)


KIND = JOB_KINDS.register(
    JobKind(
        name="design-map",
        summary="Fig. 3 design map of the coaxial bodies on an n_a × n_c grid (up to 2^20 cells)",
        params_model=DesignMapParams,
        plan=plan_design_map,
    )
)
