"""The ``satellite-simulation`` job: the full equations (1.1)–(1.2) over a long duration.

The parameters are those of the synchronous ``POST /api/v1/orientation/simulate`` (deg/s, days,
the flywheel or the viscous-fluid damper, an external moment) and so is the result: the job is
that endpoint without its size limits.

The run is cut into segments of whole orbital revolutions, integrated one after the other, each
from the state the previous one ended in (:class:`~spinlab.jobs.plan.ChainedChunks`): the
progress bar moves segment by segment and a job resumed after a crash restarts from the last
stored segment, not from t = 0. Because segments hold whole revolutions, the per-revolution means
of ω₁ of each segment are those of the whole run. The dissipated energy restarts at zero in each
segment, and so does the work W of the external moment; the assembly adds the earlier segments'
totals, so the conserved combination h + E_d − W is checked over the whole run. The
one-revolution running mean of ω₁ (the slow trend) is that of each segment: within half a
revolution of a joint its window is shifted into the segment.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from pydantic import BaseModel, Field
from sqlalchemy.orm import Session

from spinlab import units
from spinlab.errors import ParameterError
from spinlab.jobs.plan import ChainedChunks, ChunkResult, ChunkTask, JobKind
from spinlab.jobs.registry import JOB_KINDS
from spinlab.json_numbers import json_floats
from spinlab.physics.applicability import applicability_domain
from spinlab.physics.dampers import (
    FluidCavityDamper,
    FlywheelDamper,
    fluid_cavity_damper,
    flywheel_damper,
)
from spinlab.physics.external_moments import ExternalMoment, external_moment
from spinlab.physics.fluid_damper_motion import FluidSimulationResult
from spinlab.physics.orientation_checks import validate_orientation_inputs
from spinlab.physics.satellite_motion import (
    SimulationResult,
    initial_state_on_precession,
    jacobi_integral,
    pack_parameters,
    rigid_jacobi_integral,
)
from spinlab.schemas.orientation import SimulationRequest
from spinlab.services.orientation.dampers import averaged_damper_of
from spinlab.services.orientation.field_errors import api_fields
from spinlab.services.orientation.simulation import (
    MIN_RUN_SAMPLES,
    FullResult,
    full_inputs,
    integrate,
    simulation_json,
)

#: Default number of segments of a run (each of whole revolutions).
DEFAULT_SEGMENTS = 50
#: Largest number of output points of one job.
MAX_POINTS = 200_001
BODY_STATE = ("gamma_rad", "delta_rad", "beta_rad", "omega1_rad_s", "omega2_rad_s",
              "omega3_rad_s")  # fmt: skip
#: The state of each damper's equations: the flywheel adds its angle and rate.
STATE = {"flywheel": (*BODY_STATE, "q_rad", "qdot_rad_s"), "fluid": BODY_STATE}
#: The series a segment returns besides the state (energies restart at 0 in each segment).
EXTRA = {
    "flywheel": ("orientation_error_rad", "omega1_trend_rad_s", "dissipated", "external_work"),
    "fluid": ("orientation_error_rad", "omega1_trend_rad_s", "dissipated", "external_work"),
}


class SatelliteSimulationParams(SimulationRequest):
    """The body of ``POST /orientation/simulate``, for runs of any length."""

    n_points: int = Field(2001, ge=2, le=MAX_POINTS, description="Output samples of every series")
    segment_revolutions: int | None = Field(
        None, ge=1, description="Orbital revolutions per segment; default: about 50 segments"
    )


class SiInputs(BaseModel):
    """The run in SI units, as the chunks receive it (one of the two dampers)."""

    lam: float
    omega0_rad_s: float
    damper: tuple[float, float, float, tuple[float, float, float]] | None = None
    fluid_r_over_a_s: tuple[tuple[float, float, float], ...] | None = None
    moment_over_a: tuple[float, float] = (0.0, 0.0)
    omega_initial_rad_s: float
    gamma0_rad: float
    epsilon_b_over_c: float
    duration_s: float
    rtol: float

    @property
    def kind(self) -> str:
        return "flywheel" if self.damper is not None else "fluid"

    def full_damper(self) -> FlywheelDamper | FluidCavityDamper:
        if self.damper is None:
            assert self.fluid_r_over_a_s is not None
            return fluid_cavity_damper(self.fluid_r_over_a_s)
        j, k1, k2, axis = self.damper
        return flywheel_damper(j, k1, k2, axis)

    def moment(self) -> ExternalMoment:
        return external_moment(*self.moment_over_a)


def si_inputs(
    params: SimulationRequest, prefix: str = "params.", *, through_resonances: bool = True
) -> SiInputs:
    """SI inputs after every physical check; a ParameterError names the request field.

    ``through_resonances`` (the job, as the synchronous route) lets the run start below the
    largest resonance or pass it; without it (the τ of a Monte Carlo sample, which (4.2)
    describes only above them) the run must stay within the synchronous limit.
    """
    try:
        full, moment = full_inputs(params)
    except ParameterError as exc:
        field = prefix + str(exc.extra.get("field", ""))
        raise ParameterError(f"{prefix}{exc.detail}", field=field) from exc
    flywheel = None
    fluid = None
    if isinstance(full, FlywheelDamper):
        flywheel = (full.j_over_a, full.kappa1_per_s, full.kappa2_per_s2, full.axis)
    else:
        fluid = full.r_over_a_s
    si = SiInputs(
        lam=params.lam,
        omega0_rad_s=units.deg_s_to_rad_s(params.omega0_deg_s),
        damper=flywheel,
        fluid_r_over_a_s=fluid,
        moment_over_a=(moment.constant_over_a_rad_s2, moment.linear_over_a_per_s),
        omega_initial_rad_s=units.deg_s_to_rad_s(params.omega_initial_deg_s),
        gamma0_rad=math.radians(params.gamma0_deg),
        epsilon_b_over_c=params.epsilon_b_over_c,
        duration_s=units.days_to_s(params.duration_days),
        rtol=params.rtol,
    )
    with api_fields(prefix):
        damper = si.full_damper()
        validate_orientation_inputs(
            si.lam, si.omega0_rad_s, damper=averaged_damper_of(damper),
            omega_initial_rad_s=si.omega_initial_rad_s,
            duration_s=None if through_resonances else si.duration_s,
        )  # fmt: skip
        if isinstance(damper, FlywheelDamper):
            try:
                initial_state_on_precession(
                    si.lam, si.omega0_rad_s, damper, si.omega_initial_rad_s, si.gamma0_rad
                )
            except ValueError as exc:
                if hasattr(exc, "field"):
                    raise
                field = f"{prefix}damper"
                raise ParameterError(f"{field}: {exc}", field=field) from exc
    return si


def run_samples(n_points: int) -> int:
    """Samples of the run, so that the ``n_points`` of the answer are every k-th of them.

    The same rule as the synchronous endpoint: at least ``MIN_RUN_SAMPLES``, so that the
    per-revolution trend and the fits see the whole motion, decimated afterwards.
    """
    step = max(1, math.ceil((MIN_RUN_SAMPLES - 1) / (n_points - 1)))
    return (n_points - 1) * step + 1


def segments(
    si: SiInputs, n_samples: int, revolutions: int | None
) -> list[tuple[float, float, int]]:
    """(start, length, samples) of every segment; lengths are whole revolutions but the last.

    The samples of consecutive segments share their joint, so they add up to ``n_samples``.
    """
    period = 2.0 * math.pi / si.omega0_rad_s
    per = revolutions or max(1, math.ceil(si.duration_s / period / DEFAULT_SEGMENTS))
    length = per * period
    n = max(1, math.ceil(si.duration_s / length - 1e-9))
    starts = [k * length for k in range(n)]
    spans = [min(length, si.duration_s - s) for s in starts]
    intervals = [max(1, round((n_samples - 1) * span / si.duration_s)) for span in spans]
    intervals[-1] = max(1, n_samples - 1 - sum(intervals[:-1]))
    return [(s, span, m + 1) for s, span, m in zip(starts, spans, intervals, strict=True)]


def satellite_segment(
    inputs: dict[str, Any],
    t_start: float,
    duration_s: float,
    n_samples: int,
    state0: list[float] | None,
) -> ChunkResult:
    """One segment of the run, on a worker; ``state0`` None starts on the precession (2.3)."""
    si = SiInputs.model_validate(inputs)
    state = STATE[si.kind]
    sim = integrate(
        si.lam, si.omega0_rad_s, si.full_damper(), si.moment(), duration_s,
        omega_initial_rad_s=si.omega_initial_rad_s if state0 is None else None, state0=state0,
        gamma0_rad=si.gamma0_rad, epsilon_b_over_c=si.epsilon_b_over_c,
        n_samples=max(2, n_samples), rtol=si.rtol,
    )  # fmt: skip
    if not sim.success:
        raise RuntimeError(f"the integration stopped in the segment from t = {t_start:.6g} s: "
                           f"{sim.message}")  # fmt: skip
    return {
        "t_s": (t_start + sim.t_s).tolist(),
        **{name: json_floats(getattr(sim, name)) for name in (*state, *EXTRA[si.kind])},
        "revolution_mid_s": (t_start + sim.revolution_mid_s).tolist(),
        "revolution_mean_omega1_rad_s": json_floats(sim.revolution_mean_omega1_rad_s),
        "final_state": [float(getattr(sim, name)[-1]) for name in state],
        "nfev": sim.nfev,
        "nsteps": sim.nsteps,
        "nrejected": sim.nrejected,
    }


def _concat(done: Mapping[int, ChunkResult], name: str, n: int) -> np.ndarray:
    parts = [np.array(done[k][name], dtype=np.float64) for k in range(n)]
    # A segment starts where the previous one ended: its first sample is the previous last.
    return np.concatenate([parts[0], *(p[1:] for p in parts[1:])])


def _running_total(done: Mapping[int, ChunkResult], name: str, n: int) -> np.ndarray:
    """An energy that restarts at 0 in each segment, added up over the segments before."""
    offset = 0.0
    parts = []
    for k in range(n):
        e = np.array(done[k][name], dtype=np.float64) + offset
        parts.append(e if k == 0 else e[1:])
        offset = float(e[-1])
    return np.concatenate(parts)


def assemble_run(si: SiInputs, done: Mapping[int, ChunkResult], n: int) -> FullResult:
    """The whole run as one result of the damper's simulation, from its segments."""
    state = STATE[si.kind]
    series = {name: _concat(done, name, n) for name in (*state, *EXTRA[si.kind], "t_s")}
    e_d = _running_total(done, "dissipated", n)
    w_ext = _running_total(done, "external_work", n)
    damper = si.full_damper()
    states = np.array([series[name] for name in state])
    common: dict[str, Any] = {
        "t_s": series["t_s"],
        **{name: series[name] for name in (*state, "orientation_error_rad")},
        "omega1_trend_rad_s": series["omega1_trend_rad_s"],
        "revolution_mid_s": np.array([x for k in range(n) for x in done[k]["revolution_mid_s"]]),
        "revolution_mean_omega1_rad_s": np.array(
            [x for k in range(n) for x in done[k]["revolution_mean_omega1_rad_s"]],
            dtype=np.float64,
        ),
        "dissipated": e_d,
        "lam": si.lam,
        "omega0_rad_s": si.omega0_rad_s,
        "epsilon_b_over_c": si.epsilon_b_over_c,
        "rtol": si.rtol,
        "success": True,
        "message": "ok",
        "nfev": sum(int(done[k]["nfev"]) for k in range(n)),
        "nsteps": sum(int(done[k]["nsteps"]) for k in range(n)),
        "nrejected": sum(int(done[k]["nrejected"]) for k in range(n)),
    }
    if isinstance(damper, FluidCavityDamper):
        h = rigid_jacobi_integral(states, si.lam, si.omega0_rad_s, si.epsilon_b_over_c)
        scale = max(abs(float(h[0])), si.omega0_rad_s**2)
        return FluidSimulationResult(
            **common,
            jacobi=h,
            external_work=w_ext,
            invariant_drift=float(np.max(np.abs(h + e_d - w_ext - h[0]))) / scale,
            damper=damper,
            moment=si.moment(),
        )
    p = pack_parameters(si.lam, si.omega0_rad_s, damper, si.epsilon_b_over_c)
    h = jacobi_integral(states, p)
    scale = max(abs(float(h[0])), si.omega0_rad_s**2)
    return SimulationResult(
        **common,
        jacobi=h,
        external_work=w_ext,
        invariant_drift=float(np.max(np.abs(h + e_d - w_ext - h[0]))) / scale,
        damper=damper,
        moment=si.moment(),
    )


def plan_satellite_simulation(raw: BaseModel, _session: Session) -> ChainedChunks:
    params = SatelliteSimulationParams.model_validate(raw)
    si = si_inputs(params)
    inputs = si.model_dump(mode="json")
    spans = segments(si, run_samples(params.n_points), params.segment_revolutions)

    def make(k: int, previous: ChunkResult | None) -> ChunkTask:
        start, span, samples = spans[k]
        state0 = None if previous is None else list(previous["final_state"])
        return ChunkTask(k, satellite_segment, (inputs, start, span, samples, state0))

    def assemble(done: Mapping[int, ChunkResult]) -> dict[str, Any]:
        sim = assemble_run(si, done, len(spans))
        domain = applicability_domain(si.lam, si.omega0_rad_s)
        request = SimulationRequest.model_validate(
            params.model_dump(by_alias=True, exclude={"segment_revolutions"})
        )
        with api_fields("params."):
            result = simulation_json(request, sim, domain)
        return {**result, "segments": len(spans), "figures": None}

    return ChainedChunks(n_chunks=len(spans), make=make, assemble=assemble)


KIND = JOB_KINDS.register(
    JobKind(
        name="satellite-simulation",
        summary="Full equations (1.1)-(1.2) of the satellite with the flywheel or the "
        "viscous-fluid damper, long runs (the body and answer of POST /orientation/simulate)",
        params_model=SatelliteSimulationParams,
        plan=plan_satellite_simulation,
    )
)
