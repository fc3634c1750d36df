"""The ``monte-carlo`` job: dispersions of inertia, damper and initial-condition parameters.

Either model: the coaxial bodies (the distribution of a nutation-angle metric of the full
equations (2.14)–(2.15) over the burn) or the satellite with the flywheel or the viscous-fluid
damper and an external moment (the distribution of the decay time τ fitted by (4.2) to ω₁(t) of
the full equations (1.1)–(1.2), or of the averaged law (2.8)/(2.9)). All samples are drawn once,
from the job's seed, before the chunks are cut, so a resumed job recomputes exactly the samples
it lost. A sample that leaves the physical range (a negative inertia, a precession that does not
exist, a cavity tensor that is not positive semi-definite) is reported as invalid with its
reason, not silently clipped.
"""

from __future__ import annotations

import math
import secrets
import warnings
from collections.abc import Mapping
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator
from sqlalchemy.orm import Session

from spinlab import units
from spinlab.errors import ParameterError, SpinlabError
from spinlab.fitting.spin_decay import fit_interval
from spinlab.jobs.plan import ChunkResult, ChunkTask, IndependentChunks, JobKind
from spinlab.jobs.registry import JOB_KINDS
from spinlab.jobs.validation import field_path, parse_params
from spinlab.json_numbers import finite_or_none
from spinlab.physics.averaged_decay import decay_law
from spinlab.physics.averaged_evolution import averaged_evolution
from spinlab.physics.coaxial_ensemble import integrate_ensemble
from spinlab.physics.orientation_checks import validate_orientation_inputs
from spinlab.schemas.coaxial import METRIC_UNITS, CoaxialInputs
from spinlab.schemas.orientation import SimulationRequest
from spinlab.services.coaxial.design_map_job import KERNEL_LOCK, centre_of_mass, parameters
from spinlab.services.orientation.dampers import damper_from
from spinlab.services.orientation.evolution import moment_from
from spinlab.services.orientation.field_errors import api_fields
from spinlab.services.orientation.satellite_simulation_job import si_inputs
from spinlab.services.orientation.simulation import integrate

Model = Literal["coaxial", "satellite"]
CoaxialMetric = Literal["final_theta", "max_theta", "mean_theta2"]

COAXIAL_DISPERSIBLE = (
    "a1", "a2", "c1", "c2", "delta_a", "delta_c", "burn_time_s", "sigma0_rad_s", "r0_rad_s",
    "gamma0_rad", "psi0_rad", "transverse_rate_rad_s", "g0", "s0_rad", "m_delta_n_m",
)  # fmt: skip
SATELLITE_DISPERSIBLE = (
    "lambda", "omega0_deg_s", "omega_initial_deg_s", "gamma0_deg", "epsilon_b_over_c",
    "damper.j_over_a", "damper.kappa1_per_s", "damper.kappa2_per_s2",
    "damper.r22_plus_r33_over_a", *(f"damper.r_over_a_s.{i}" for i in range(6)),
    "external_moment.constant_deg_s_per_day", "external_moment.linear_per_day",
)  # fmt: skip
#: Invalid samples listed with their reason in the result (the count is always complete).
MAX_REASONS = 20


class Dispersion(BaseModel):
    """``parameter`` = nominal + a random offset: N(0, scale²) or U(−scale, scale)."""

    model_config = ConfigDict(extra="forbid")

    parameter: str = Field(description="A field of base, e.g. 'a1' or 'damper.kappa1_per_s'")
    distribution: Literal["normal", "uniform"] = "normal"
    scale: float = Field(gt=0, description="σ (normal) or half-width (uniform)")
    relative: bool = Field(False, description="scale is a fraction of |nominal|")


#: Seeds are below 2⁵³: a JSON number above it is rounded by JavaScript (the dashboard showed
#: 1352920788587259777 as 1352920788587260000), so the study could not be reproduced from it.
SEED_BITS = 53
MAX_SEED = 2**SEED_BITS - 1


class MonteCarloParams(BaseModel):
    """A dispersion study of either model."""

    model_config = ConfigDict(extra="forbid")

    model: Model
    base: dict[str, Any] = Field(
        default_factory=dict,
        description="Nominal parameters: the base of POST /coaxial/design-map (coaxial) or the "
        "body of POST /orientation/simulate (satellite; its n_points are the samples of each "
        "τ fit)",
    )
    dispersions: list[Dispersion] = Field(min_length=1, max_length=30)
    n_samples: int = Field(1000, ge=2, le=20_000)
    seed: int | None = Field(
        None,
        ge=0,
        description="Seed of the samples, 0 … 2⁵³ − 1 (a JSON number above it loses digits in "
        "JavaScript); None: drawn at submission",
        json_schema_extra={"maximum": MAX_SEED},
    )
    metric: CoaxialMetric = Field("max_theta", description="Nutation metric (coaxial model)")
    tau_method: Literal["full", "averaged"] = Field(
        "full", description="τ from the full equations or the averaged law (satellite model)"
    )
    percentiles: list[float] = Field([5.0, 25.0, 50.0, 75.0, 95.0], min_length=1, max_length=20)
    histogram_bins: int = Field(30, ge=1, le=500)
    samples_per_chunk: int | None = Field(None, ge=1, le=5000)

    @field_validator("seed")
    @classmethod
    def _seed_below_2_53(cls, seed: int | None) -> int | None:
        if seed is not None and seed > MAX_SEED:
            raise ValueError(
                f"the seed must be at most 2⁵³ − 1 = {MAX_SEED}: a larger number is rounded by "
                "JavaScript (the dashboard and most JSON clients), so the seed shown would not "
                "reproduce the study"
            )
        return seed


def _step(value: Any, part: str) -> Any:
    """One part of a dotted path: a key of a mapping or the index of a list (``r_over_a_s.1``)."""
    return value[int(part)] if isinstance(value, list) else value[part]


def _nested_get(base: dict[str, Any], path: str) -> Any:
    value: Any = base
    for part in path.split("."):
        if value is None:
            return None  # an optional part of the base not given (no external moment)
        value = _step(value, part)
    return value


def _nested_set(base: dict[str, Any], path: str, value: float) -> None:
    *head, last = path.split(".")
    target: Any = base
    for part in head:
        target = _step(target, part)
    if isinstance(target, list):
        target[int(last)] = value
    else:
        target[last] = value


def coaxial_samples(samples: list[dict[str, Any]], metric: CoaxialMetric) -> ChunkResult:
    """A chunk of coaxial samples: the metric of the full equations, or why it is invalid."""
    values: list[float | None] = []
    reasons: list[str | None] = []
    for inputs in samples:
        try:
            coaxial = CoaxialInputs.model_validate(inputs)
            params = parameters(coaxial)
            com = centre_of_mass(coaxial, params)
        except (ValueError, SpinlabError) as exc:
            values.append(None)
            reasons.append(_reason(exc))
            continue
        with KERNEL_LOCK:
            ens = integrate_ensemble(params, [params.delta_a], [params.delta_c], centre_of_mass=com)
        if not ens.success:
            values.append(None)
            reasons.append(ens.message)
            continue
        values.append(finite_or_none(float(getattr(ens, metric)[0])))
        reasons.append(None)
    return {"values": values, "reasons": reasons}


def satellite_samples(
    samples: list[dict[str, Any]], method: Literal["full", "averaged"]
) -> ChunkResult:
    """A chunk of satellite samples: τ (days) fitted by (4.2), or why it is invalid."""
    values: list[float | None] = []
    reasons: list[str | None] = []
    for inputs in samples:
        try:
            values.append(finite_or_none(_satellite_tau_days(inputs, method)))
            reasons.append(None)
        except (ValueError, RuntimeError, ArithmeticError, SpinlabError) as exc:
            values.append(None)
            reasons.append(_reason(exc))
    return {"values": values, "reasons": reasons}


def _satellite_tau_days(inputs: dict[str, Any], method: Literal["full", "averaged"]) -> float:
    request = SimulationRequest.model_validate(inputs)
    duration = units.days_to_s(request.duration_days)
    t = np.linspace(0.0, duration, request.n_points)
    if method == "full":
        si = si_inputs(request, "base.", through_resonances=False)
        sim = integrate(
            si.lam, si.omega0_rad_s, si.full_damper(), si.moment(), si.duration_s,
            omega_initial_rad_s=si.omega_initial_rad_s, gamma0_rad=si.gamma0_rad,
            epsilon_b_over_c=si.epsilon_b_over_c, n_samples=request.n_points, rtol=si.rtol,
        )  # fmt: skip
        if not sim.success:
            raise RuntimeError(sim.message)
        omega = sim.omega1_rad_s
    else:
        lam = request.lam
        omega0 = units.deg_s_to_rad_s(request.omega0_deg_s)
        omega_initial = units.deg_s_to_rad_s(request.omega_initial_deg_s)
        with api_fields("base."):
            damper = damper_from(request.damper)
            moment = moment_from(request.external_moment)
            validate_orientation_inputs(
                lam, omega0, damper=damper, omega_initial_rad_s=omega_initial, duration_s=duration
            )
            if moment.is_zero:
                law = decay_law(lam, omega0, damper, omega_initial, t)
                if not law.success:
                    raise RuntimeError(law.message)
                omega = law.omega_rad_s
            else:
                # (2.9) with ⟨m₁⟩: the same law as the decay-law route integrates with a moment
                evolution = averaged_evolution(lam, omega0, damper, omega_initial, t, moment=moment)
                omega = evolution.omega_rad_s
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # a weak fit still gives a usable τ
        fit = fit_interval(t, omega)
    return fit.tau_s / units.DAY


def _reason(exc: Exception) -> str:
    """One line saying why a sample is invalid."""
    if isinstance(exc, ValidationError):
        first = exc.errors()[0]
        return f"{field_path('', first.get('loc', ()))}: {first.get('msg', 'invalid')}"
    return str(getattr(exc, "detail", exc)).splitlines()[0]


def draw_samples(params: MonteCarloParams, nominal: dict[str, Any]) -> list[dict[str, Any]]:
    """Parameter sets of every sample, from the job's seed (deterministic)."""
    assert params.seed is not None
    rng = np.random.default_rng(params.seed)
    offsets = []
    for d in params.dispersions:
        centre = float(_nested_get(nominal, d.parameter))
        scale = d.scale * abs(centre) if d.relative else d.scale
        if d.distribution == "normal":
            offsets.append(centre + scale * rng.standard_normal(params.n_samples))
        else:
            offsets.append(centre + rng.uniform(-scale, scale, params.n_samples))
    out = []
    for i in range(params.n_samples):
        sample = _deep_copy(nominal)
        for d, values in zip(params.dispersions, offsets, strict=True):
            _nested_set(sample, d.parameter, float(values[i]))
        out.append(sample)
    return out


def _deep_copy(d: dict[str, Any]) -> dict[str, Any]:
    # Lists too: a dispersed entry of the cavity tensor must not be shared between samples.
    return {k: _copy_value(v) for k, v in d.items()}


def _copy_value(v: Any) -> Any:
    if isinstance(v, dict):
        return _deep_copy(v)
    if isinstance(v, list):
        return [_copy_value(x) for x in v]
    return v


def _nominal(params: MonteCarloParams) -> dict[str, Any]:
    """The validated nominal parameters, every field filled in."""
    if params.model == "coaxial":
        coaxial = parse_params(CoaxialInputs, params.base, "params.base")
        centre_of_mass(coaxial, parameters(coaxial, "params.base"), "params.base")
        nominal = coaxial.model_dump()
        allowed: tuple[str, ...] = COAXIAL_DISPERSIBLE
    else:
        satellite = parse_params(SimulationRequest, params.base, "params.base")
        if params.tau_method == "full":
            si_inputs(satellite, "params.base.", through_resonances=False)
        else:
            _satellite_tau_days(satellite.model_dump(by_alias=True), "averaged")
        nominal = satellite.model_dump(by_alias=True)
        allowed = SATELLITE_DISPERSIBLE
    seen = set()
    for i, d in enumerate(params.dispersions):
        field = f"params.dispersions[{i}].parameter"
        if d.parameter not in allowed:
            raise ParameterError(
                f"{field}: {d.parameter!r} cannot be dispersed in the {params.model} model; "
                f"one of {', '.join(allowed)}",
                field=field,
            )
        if d.parameter in seen:
            raise ParameterError(f"{field}: {d.parameter!r} is dispersed twice", field=field)
        seen.add(d.parameter)
        if _nested_get(nominal, d.parameter) is None:
            raise ParameterError(
                f"{field}: {d.parameter!r} has no nominal value in base", field=field
            )
    return nominal


def summarize(values: list[float | None], params: MonteCarloParams) -> dict[str, Any]:
    """Percentiles, mean, standard deviation and histogram of the valid samples."""
    x = np.array([v for v in values if v is not None], dtype=np.float64)
    if x.size == 0:
        return {"n_valid": 0, "percentiles": {}, "mean": None, "std": None, "histogram": None}
    counts, edges = np.histogram(x, bins=params.histogram_bins)
    return {
        "n_valid": int(x.size),
        "percentiles": {f"{p:g}": float(np.percentile(x, p)) for p in params.percentiles},
        "mean": float(np.mean(x)),
        "std": float(np.std(x, ddof=1)) if x.size > 1 else 0.0,
        "min": float(np.min(x)),
        "max": float(np.max(x)),
        "histogram": {"edges": edges.tolist(), "counts": counts.tolist()},
    }


def normalise_monte_carlo(raw: BaseModel) -> BaseModel:
    """Fix the seed at submission, so that the stored parameters reproduce the study."""
    params = MonteCarloParams.model_validate(raw)
    if params.seed is None:
        params = params.model_copy(update={"seed": secrets.randbits(SEED_BITS)})
    return params


def plan_monte_carlo(raw: BaseModel, _session: Session) -> IndependentChunks:
    params = MonteCarloParams.model_validate(normalise_monte_carlo(raw))
    nominal = _nominal(params)
    samples = draw_samples(params, nominal)
    if params.model == "coaxial":
        per = params.samples_per_chunk or max(1, math.ceil(params.n_samples / 64))
        quantity: str = params.metric
        unit = METRIC_UNITS[params.metric]
    else:
        per = params.samples_per_chunk or max(1, math.ceil(params.n_samples / 100))
        quantity, unit = "tau", "day"
    starts = list(range(0, params.n_samples, per))
    tasks = []
    for position, start in enumerate(starts):
        chunk = samples[start : start + per]
        if params.model == "coaxial":
            tasks.append(ChunkTask(position, coaxial_samples, (chunk, params.metric)))
        else:
            args = (chunk, params.tau_method)
            tasks.append(ChunkTask(position, satellite_samples, args))

    def assemble(done: Mapping[int, ChunkResult]) -> dict[str, Any]:
        values: list[float | None] = []
        reasons: list[str | None] = []
        for position in range(len(starts)):
            values.extend(done[position]["values"])
            reasons.extend(done[position]["reasons"])
        invalid = [{"sample": i, "reason": r} for i, r in enumerate(reasons) if r is not None]
        return {
            "model": params.model,
            "quantity": quantity,
            "unit": unit,
            "seed": params.seed,
            "n_samples": params.n_samples,
            "n_invalid": len(invalid),
            "invalid": invalid[:MAX_REASONS],
            **summarize(values, params),
            "values": values,
            "parameters": {
                d.parameter: [_nested_get(s, d.parameter) for s in samples]
                for d in params.dispersions
            },
        }

    return IndependentChunks(tasks=tasks, assemble=assemble)


KIND = JOB_KINDS.register(
    JobKind(
        name="monte-carlo",
        summary="Dispersion study: distribution of the nutation angle (coaxial) "
        "or of τ (satellite)",
        params_model=MonteCarloParams,
        plan=plan_monte_carlo,
        normalise=normalise_monte_carlo,
    )
)
