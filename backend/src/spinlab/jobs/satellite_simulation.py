"""The ``satellite-simulation`` job: the full equations (1.1)–(1.2) over a long duration.

The run is cut into segments of whole orbital revolutions, integrated one after the other, each
from the state the previous one ended in (:class:`~spinlab.jobs.plan.ChainedChunks`): the
progress bar moves segment by segment and a job resumed after a crash restarts from the last
stored segment, not from t = 0. Because segments hold whole revolutions, the per-revolution means
of ω₁ of each segment are those of the whole run. The dissipated energy restarts at zero in each
segment; the assembly adds the earlier segments' totals, so the conserved combination h + E_d
is checked over the whole run.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy.orm import Session

from spinlab.errors import ParameterError
from spinlab.fitting.spin_decay import fit_interval
from spinlab.jobs.plan import ChainedChunks, ChunkResult, ChunkTask, JobKind, json_floats
from spinlab.jobs.validation import physics_fields
from spinlab.physics.averaged_decay import decay_law
from spinlab.physics.dampers import FlywheelDamper, flywheel_damper
from spinlab.physics.orientation_comparison import validate_orientation_inputs
from spinlab.physics.satellite_motion import (
    initial_state_on_precession,
    jacobi_integral,
    pack_parameters,
    simulate,
)

DAY_S = 86400.0
#: Default number of segments of a run (each of whole revolutions).
DEFAULT_SEGMENTS = 50
SERIES = (
    "gamma_rad",
    "delta_rad",
    "beta_rad",
    "omega1_rad_s",
    "omega2_rad_s",
    "omega3_rad_s",
    "q_rad",
    "qdot_rad_s",
    "orientation_error_rad",
)


class FlywheelInputs(BaseModel):
    """The elastic flywheel damper of example 2, per unit axial moment A."""

    model_config = ConfigDict(extra="forbid")

    j_over_a: float = Field(ge=0, lt=1, description="ε = J/A")
    kappa1_per_s: float = Field(ge=0, description="κ₁ = g₁/J, 1/s")
    kappa2_per_s2: float = Field(ge=0, description="κ₂ = g₂/J, 1/s²")
    axis: tuple[float, float, float] = Field(description="Unit axis n in the body frame")

    def damper(self) -> FlywheelDamper:
        return flywheel_damper(self.j_over_a, self.kappa1_per_s, self.kappa2_per_s2, self.axis)


class SatelliteInputs(BaseModel):
    """The satellite in gravity-gradient orientation with the flywheel damper (SI units)."""

    model_config = ConfigDict(extra="forbid")

    lam: float = Field(gt=0, lt=1, description="λ = A/C")
    omega0_rad_s: float = Field(gt=0, description="Orbital rate ω₀, rad/s")
    damper: FlywheelInputs
    omega_initial_rad_s: float = Field(description="Ω at t = 0 (on the precession (2.3)), rad/s")
    gamma0_rad: float = Field(0.0, description="Initial spin angle γ, rad")
    epsilon_b_over_c: float = Field(0.0, ge=-0.5, le=0.5, description="Asymmetry εB/C")
    duration_s: float = Field(gt=0, description="Length of the run, s")
    rtol: float = Field(1e-10, ge=1e-13, le=1e-3, description="DOP853 relative tolerance")

    def check(self, prefix: str = "params") -> FlywheelDamper:
        """Every physical check of the numerics; ParameterError names the field."""
        with physics_fields(f"{prefix}.damper"):
            damper = self.damper.damper()
        with physics_fields(prefix):
            validate_orientation_inputs(
                self.lam,
                self.omega0_rad_s,
                damper=damper,
                omega_initial_rad_s=self.omega_initial_rad_s,
                duration_s=self.duration_s,
            )
            try:
                initial_state_on_precession(
                    self.lam, self.omega0_rad_s, damper, self.omega_initial_rad_s, self.gamma0_rad
                )
            except ValueError as exc:
                if hasattr(exc, "field"):
                    raise
                field = f"{prefix}.omega_initial_rad_s"
                raise ParameterError(f"{field}: {exc}", field=field) from exc
        return damper


class SatelliteSimulationParams(SatelliteInputs):
    """A long run of the full equations, integrated segment by segment."""

    n_samples: int = Field(2001, ge=2, le=100_001, description="Output samples over the run")
    segment_revolutions: int | None = Field(
        None, ge=1, description="Orbital revolutions per segment; default: about 50 segments"
    )


def segments(params: SatelliteSimulationParams) -> list[tuple[float, float, int]]:
    """(start, length, samples) of every segment; lengths are whole revolutions but the last."""
    period = 2.0 * math.pi / params.omega0_rad_s
    revolutions = params.duration_s / period
    per = params.segment_revolutions or max(1, math.ceil(revolutions / DEFAULT_SEGMENTS))
    length = per * period
    n = max(1, math.ceil(params.duration_s / length - 1e-9))
    out = []
    for k in range(n):
        start = k * length
        span = min(length, params.duration_s - start)
        samples = max(2, round((params.n_samples - 1) * span / params.duration_s) + 1)
        out.append((start, span, samples))
    return out


def satellite_segment(
    inputs: dict[str, Any],
    t_start: float,
    duration_s: float,
    n_samples: int,
    state0: list[float] | None,
) -> ChunkResult:
    """One segment of the run, on a worker; ``state0`` None starts on the precession (2.3)."""
    p = SatelliteInputs.model_validate(inputs)
    damper = p.damper.damper()
    common: dict[str, Any] = {
        "gamma0_rad": p.gamma0_rad,
        "epsilon_b_over_c": p.epsilon_b_over_c,
        "n_samples": n_samples,
        "rtol": p.rtol,
    }
    if state0 is None:
        sim = simulate(
            p.lam,
            p.omega0_rad_s,
            damper,
            duration_s,
            omega_initial_rad_s=p.omega_initial_rad_s,
            **common,
        )
    else:
        sim = simulate(p.lam, p.omega0_rad_s, damper, duration_s, state0=state0, **common)
    if not sim.success:
        raise RuntimeError(f"the integration stopped at t = {t_start:.6g} s + : {sim.message}")
    series = {name: json_floats(getattr(sim, name)) for name in SERIES}
    final = [float(getattr(sim, name)[-1]) for name in SERIES[:8]]
    return {
        "t_s": (t_start + sim.t_s).tolist(),
        **series,
        "revolution_mid_s": (t_start + sim.revolution_mid_s).tolist(),
        "revolution_mean_omega1_rad_s": json_floats(sim.revolution_mean_omega1_rad_s),
        "jacobi": json_floats(sim.jacobi),
        "dissipated": json_floats(sim.dissipated),
        "final_state": final,
        "nfev": sim.nfev,
        "nsteps": sim.nsteps,
        "nrejected": sim.nrejected,
    }


def _concat(done: Mapping[int, ChunkResult], name: str, n: int) -> list[Any]:
    out: list[Any] = []
    for k in range(n):
        values = done[k][name]
        out.extend(values if k == 0 else values[1:])  # a segment starts where the last ended
    return out


def plan_satellite_simulation(raw: BaseModel, _session: Session) -> ChainedChunks:
    params = SatelliteSimulationParams.model_validate(raw)
    damper = params.check()
    inputs = SatelliteInputs.model_validate(
        params.model_dump(exclude={"n_samples", "segment_revolutions"})
    ).model_dump()
    spans = segments(params)

    def make(k: int, previous: ChunkResult | None) -> ChunkTask:
        start, span, samples = spans[k]
        state0 = None if previous is None else list(previous["final_state"])
        return ChunkTask(k, satellite_segment, (inputs, start, span, samples, state0))

    def assemble(done: Mapping[int, ChunkResult]) -> dict[str, Any]:
        n = len(spans)
        t = np.array(_concat(done, "t_s", n))
        out: dict[str, Any] = {"t_s": t.tolist()}
        for name in SERIES:
            out[name] = _concat(done, name, n)
        # E_d restarts in each segment: shift it by what the earlier segments dissipated.
        dissipated: list[float] = []
        offset = 0.0
        for k in range(n):
            e = np.array(done[k]["dissipated"], dtype=np.float64) + offset
            dissipated.extend((e if k == 0 else e[1:]).tolist())
            offset = float(e[-1])
        p = pack_parameters(params.lam, params.omega0_rad_s, damper, params.epsilon_b_over_c)
        states = np.array([out[name] for name in SERIES[:8]], dtype=np.float64)
        h = jacobi_integral(states, p)
        scale = max(abs(float(h[0])), params.omega0_rad_s**2)
        drift = float(np.max(np.abs(h + np.array(dissipated) - h[0]))) / scale
        rev_mid = [x for k in range(n) for x in done[k]["revolution_mid_s"]]
        rev_mean = [x for k in range(n) for x in done[k]["revolution_mean_omega1_rad_s"]]
        averaged: list[Any] = []
        if rev_mid:
            law = decay_law(
                params.lam, params.omega0_rad_s, damper, float(out["omega1_rad_s"][0]), rev_mid
            )
            averaged = json_floats(law.omega_rad_s)
        warnings: list[str] = []
        try:
            fit = fit_interval(t, np.array(out["omega1_rad_s"], dtype=np.float64))
            tau_days = fit.tau_s / DAY_S if math.isfinite(fit.tau_s) else None
            warnings.extend(fit.warnings)
        except (ValueError, RuntimeError) as exc:
            tau_days = None
            warnings.append(f"no decay-time fit: {exc}")
        return {
            **out,
            "dissipated": dissipated,
            "jacobi": json_floats(h),
            "invariant_drift": drift,
            "revolution_mid_s": rev_mid,
            "revolution_mean_omega1_rad_s": rev_mean,
            "averaged_omega1_rad_s": averaged,
            "tau_fit_days": tau_days,
            "segments": n,
            "nfev": sum(int(done[k]["nfev"]) for k in range(n)),
            "nsteps": sum(int(done[k]["nsteps"]) for k in range(n)),
            "warnings": warnings,
            "success": True,
            "message": "ok",
        }

    return ChainedChunks(n_chunks=len(spans), make=make, assemble=assemble)


KIND = JobKind(
    name="satellite-simulation",
    summary="Full equations (1.1)-(1.2) of the satellite with the flywheel damper, long runs",
    params_model=SatelliteSimulationParams,
    plan=plan_satellite_simulation,
)
