"""One run of the full equations (1.1)–(1.2), whichever damper the satellite carries.

The flywheel (:mod:`spinlab.physics.satellite_motion`) and the viscous-fluid cavity
(:mod:`spinlab.physics.fluid_damper_motion`) each write their own right-hand side, parameter
vector and a one-line compiled driver that hands the right-hand side to
:func:`~spinlab.physics.rk_dop853.dop853_integrate`, so that numba caches the driver with the
right-hand side inlined; the kinematics (1.1) that both right-hand sides start with are one
inlined kernel, :func:`~spinlab.physics.satellite_motion.carrier_kinematics`.
Around those the run is the same, and lives here: the inputs checked once, the start on the
conical precession (2.3) or from a given state, DOP853 on the output grid of whole orbital
revolutions with the per-revolution means of ω₁, and the drift of the conserved combination
h + E_d − W with the series that both results carry.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spinlab.parameter_checks import (
    ParameterValueError,
    check_finite,
    check_inertia_ratio,
    check_positive,
)
from spinlab.physics import interruption
from spinlab.physics.external_moments import ExternalMoment
from spinlab.physics.revolution_means import RevolutionTrend, output_grid, revolution_trend
from spinlab.physics.rk_dop853 import Dop853Result, Dop853Work, dop853_result, dop853_workspace

__all__ = [
    "MAX_ASYMMETRY",
    "Driver",
    "MotionResult",
    "RunInputs",
    "SampledRun",
    "check_run_inputs",
    "integrate_sampled",
    "invariant_drift",
    "motion_result",
    "start_state",
]

#: Largest accepted εB/C: the theory treats the asymmetry as a small perturbation.
MAX_ASYMMETRY = 0.5

#: A damper module's compiled loop around its right-hand side: (work, p, stop flag) → False if
#: the stop flag was set before the integration ended.
Driver = Callable[[Dop853Work, NDArray[np.float64], NDArray[np.int64]], bool]


@dataclass(frozen=True)
class RunInputs:
    """The checked scalar inputs of one run of (1.1)–(1.2), in SI units."""

    lam: float
    omega0_rad_s: float
    duration_s: float
    epsilon_b_over_c: float
    n_samples: int
    rtol: float


def check_run_inputs(
    lam: float,
    omega0_rad_s: float,
    duration_s: float,
    epsilon_b_over_c: float,
    n_samples: int,
    rtol: float,
) -> RunInputs:
    """Check the scalar inputs shared by both dampers' simulations of (1.1)–(1.2).

    λ = A/C in (0, 1), ω₀ > 0 (rad/s), duration > 0 (s), |εB/C| ≤ :data:`MAX_ASYMMETRY`, an
    integer number of samples in [2, 200001] and a DOP853 rtol in [1e-13, 1e-3].

    Raises
    ------
    ParameterValueError
        For the first impossible input, in that order; ``field`` names the parameter.
    """
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    duration = check_positive("duration_s", duration_s)
    asym = check_finite("epsilon_b_over_c", epsilon_b_over_c)
    if abs(asym) > MAX_ASYMMETRY:
        raise ParameterValueError("epsilon_b_over_c", f"|εB/C| must be <= {MAX_ASYMMETRY}")
    if isinstance(n_samples, bool) or int(n_samples) != n_samples or not 2 <= n_samples <= 200_001:
        raise ParameterValueError("n_samples", "must be an integer in [2, 200001]")
    rt = check_finite("rtol", rtol)
    if not 1e-13 <= rt <= 1e-3:
        raise ParameterValueError("rtol", f"must lie in [1e-13, 1e-3], got {rt!r}")
    return RunInputs(lam, omega0, duration, asym, int(n_samples), rt)


def start_state(
    omega_initial_rad_s: float | None,
    state0: ArrayLike | None,
    on_precession: Callable[[float], NDArray[np.float64]],
    n_state: int,
    state_names: str,
) -> NDArray[np.float64]:
    """The physical start state: on the conical precession (2.3) with Ω, or the given one.

    Parameters
    ----------
    omega_initial_rad_s : float or None
        Ω of the precession start (2.3), rad/s.
    state0 : array_like or None
        Or the start state itself; exactly one of the two is given.
    on_precession : callable
        Ω → the damper's state on the precession, shape (n_state,).
    n_state : int
        Length of the physical state; its first three entries are γ, δ, β of (1.1).
    state_names : str
        Its components, for the error message.

    Raises
    ------
    ParameterValueError
        If both or neither start is given, or ``state0`` is not that many finite numbers, or its
        β = ±90°, where the angles of (1.1) are singular.
    """
    if (omega_initial_rad_s is None) == (state0 is None):
        raise ParameterValueError(
            "omega_initial_rad_s", "give exactly one of omega_initial_rad_s and state0"
        )
    if state0 is None:
        assert omega_initial_rad_s is not None
        return on_precession(omega_initial_rad_s)
    y0 = np.asarray(state0, dtype=np.float64).ravel()
    if y0.shape != (n_state,) or not np.all(np.isfinite(y0)):
        raise ParameterValueError("state0", f"must be {n_state} finite numbers {state_names}")
    if abs(math.cos(y0[2])) < 1e-6:
        raise ParameterValueError("state0", "β = ±90° is singular for the angles of (1.1)")
    return y0


@dataclass(frozen=True)
class SampledRun:
    """The integrated state of one run on its uniform samples.

    Attributes
    ----------
    t_s : ndarray, shape (m,)
        Sample times from the start, s.
    states : ndarray, shape (n, m)
        The integrated state (physical state, then the damper's quadratures) at ``t_s``.
    trend : RevolutionTrend
        Per-revolution means of ω₁ from the ∫ω₁dt row, and their interpolation to ``t_s``.
    result : Dop853Result
        The integrator's outcome on the whole output grid (success, message, counts).
    """

    t_s: NDArray[np.float64]
    states: NDArray[np.float64]
    trend: RevolutionTrend
    result: Dop853Result


def integrate_sampled(
    drive: Driver,
    y_full: NDArray[np.float64],
    p: NDArray[np.float64],
    atol: NDArray[np.float64],
    run: RunInputs,
    omega1_integral_row: int,
) -> SampledRun:
    """Integrate (1.1)–(1.2) with DOP853 over [0, duration] on the output grid of the run.

    The grid merges the uniform samples with the boundaries of the complete revolutions
    2π/ω₀, where the ∫ω₁dt row (``omega1_integral_row`` of ``y_full``) gives the exact
    per-revolution means of ω₁ (:mod:`spinlab.physics.revolution_means`).

    Raises
    ------
    spinlab.physics.interruption.Interrupted
        If the run was asked to stop during the integration.
    """
    grid = output_grid(run.duration_s, run.omega0_rad_s, run.n_samples)
    work = dop853_workspace(y_full, 0.0, run.duration_s, grid.t_all, rtol=run.rtol, atol=atol)
    if not drive(work, p, interruption.current_flag()):
        raise interruption.Interrupted("stopped during the integration of (1.1)–(1.2)")
    res = dop853_result(work)
    ys = grid.at(res.y, grid.t_samples)
    rev = revolution_trend(grid, res.y[omega1_integral_row])
    return SampledRun(grid.t_samples, ys, rev, res)


def invariant_drift(
    jacobi: NDArray[np.float64],
    dissipated: NDArray[np.float64],
    external_work: NDArray[np.float64],
    omega0_rad_s: float,
    success: bool,
) -> float:
    """max |h + E_d − W − h(0)| / max(|h(0)|, ω₀²): relative drift of the conserved combination.

    NaN if the integration stopped early (its later samples are NaN).
    """
    scale = max(abs(float(jacobi[0])), omega0_rad_s**2)
    if not success:
        return math.nan
    return float(np.nanmax(np.abs(jacobi + dissipated - external_work - jacobi[0]))) / scale


@dataclass(frozen=True)
class MotionResult:
    """What every solution of (1.1)–(1.2), whichever the damper, holds on its uniform grid.

    All series have shape (m,) and share ``t_s``. Angles in rad, rates in rad/s, energies per
    unit axial moment A in 1/s² (rad²/s²). The damper's own state and the damper itself are
    added by :class:`~spinlab.physics.satellite_motion.SimulationResult` (flywheel) and
    :class:`~spinlab.physics.fluid_damper_motion.FluidSimulationResult` (fluid cavity).

    Attributes
    ----------
    t_s : ndarray
        Sample times from the start, s.
    gamma_rad, delta_rad, beta_rad, omega1_rad_s, omega2_rad_s, omega3_rad_s
        The carrier's state of (1.1).
    orientation_error_rad : ndarray
        Angle between Ox₁ and −OX₃.
    omega1_trend_rad_s : ndarray
        Slow trend of ω₁: the per-revolution means below, interpolated linearly to the samples
        (held constant before the first and after the last mid-revolution time); NaN if the run
        is shorter than one revolution 2π/ω₀.
    revolution_mid_s, revolution_mean_omega1_rad_s : ndarray, shape (k,)
        Mid-times and means of ω₁ over the consecutive complete revolutions [jT, (j + 1)T].
    jacobi : ndarray
        The Jacobi integral h(t) of the damper's equations.
    dissipated : ndarray
        Energy E_d(t) taken out by the damper since the start.
    external_work : ndarray
        W(t), the work of the external moment since the start (zeros without one).
    invariant_drift : float
        max |h + E_d − W − h(0)| / max(|h(0)|, ω₀²): relative drift of the conserved
        combination.
    lam, omega0_rad_s, epsilon_b_over_c : float
        The parameters.
    moment : ExternalMoment
    rtol : float
    success : bool
    message : str
    nfev, nsteps, nrejected : int
        Integrator counts.
    """

    t_s: NDArray[np.float64]
    gamma_rad: NDArray[np.float64]
    delta_rad: NDArray[np.float64]
    beta_rad: NDArray[np.float64]
    omega1_rad_s: NDArray[np.float64]
    omega2_rad_s: NDArray[np.float64]
    omega3_rad_s: NDArray[np.float64]
    orientation_error_rad: NDArray[np.float64]
    omega1_trend_rad_s: NDArray[np.float64]
    revolution_mid_s: NDArray[np.float64]
    revolution_mean_omega1_rad_s: NDArray[np.float64]
    jacobi: NDArray[np.float64]
    dissipated: NDArray[np.float64]
    external_work: NDArray[np.float64]
    invariant_drift: float
    lam: float
    omega0_rad_s: float
    epsilon_b_over_c: float
    moment: ExternalMoment
    rtol: float
    success: bool
    message: str
    nfev: int
    nsteps: int
    nrejected: int


ResultT = TypeVar("ResultT", bound=MotionResult)


def motion_result(
    result_type: type[ResultT],
    run: RunInputs,
    sampled: SampledRun,
    *,
    orientation_error: NDArray[np.float64],
    jacobi: NDArray[np.float64],
    dissipated: NDArray[np.float64],
    external_work: NDArray[np.float64],
    moment: ExternalMoment,
    **damper_fields: Any,
) -> ResultT:
    """The damper's result of one run: the carrier's series of (1.1) and the bookkeeping.

    ``jacobi``, ``dissipated`` and ``external_work`` are the damper's h, E_d and W on the
    samples, whose drift is :func:`invariant_drift`; ``damper_fields`` are the fields that
    ``result_type`` adds to :class:`MotionResult` (typed there: each damper's are its own).
    """
    ys, res = sampled.states, sampled.result
    return result_type(
        t_s=sampled.t_s,
        gamma_rad=ys[0],
        delta_rad=ys[1],
        beta_rad=ys[2],
        omega1_rad_s=ys[3],
        omega2_rad_s=ys[4],
        omega3_rad_s=ys[5],
        orientation_error_rad=orientation_error,
        omega1_trend_rad_s=sampled.trend.trend_rad_s,
        revolution_mid_s=sampled.trend.mid_s,
        revolution_mean_omega1_rad_s=sampled.trend.mean_rad_s,
        jacobi=jacobi,
        dissipated=dissipated,
        external_work=external_work,
        invariant_drift=invariant_drift(
            jacobi, dissipated, external_work, run.omega0_rad_s, res.success
        ),
        lam=run.lam,
        omega0_rad_s=run.omega0_rad_s,
        epsilon_b_over_c=run.epsilon_b_over_c,
        moment=moment,
        rtol=run.rtol,
        success=res.success,
        message=res.message,
        nfev=res.nfev,
        nsteps=res.nsteps,
        nrejected=res.nrejected,
        **damper_fields,
    )
