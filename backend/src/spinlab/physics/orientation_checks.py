"""Input validation for the orientation regime.

:func:`validate_orientation_inputs` runs every physical check of one request before any solver:
it raises :class:`~spinlab.parameter_checks.ParameterValueError` whose ``field`` names
the offending parameter.
"""

from __future__ import annotations

from spinlab.parameter_checks import (
    ParameterValueError,
    check_inertia_ratio,
    check_positive,
)
from spinlab.physics.averaged_decay import synchronous_limit_s
from spinlab.physics.conical_precession import check_precession_exists
from spinlab.physics.dampers import Damper, FlywheelDamper

__all__ = ["validate_orientation_inputs"]


def validate_orientation_inputs(
    lam: float,
    omega0_rad_s: float,
    *,
    damper: Damper | None = None,
    omega_initial_rad_s: float | None = None,
    duration_s: float | None = None,
    l_max: int = 8,
) -> None:
    """Check the inputs of an orientation-regime computation before any solver runs.

    Dampers are validated when they are built (:func:`~spinlab.physics.dampers.flywheel_damper`
    rejects a zero or non-unit axis, negative κ₁/κ₂ and J/A outside [0, 1);
    :func:`~spinlab.physics.dampers.fluid_damper` negative damping); this checks the rest.

    Parameters
    ----------
    lam : float
        λ = A/C; must satisfy 0 < λ < 1 (field "lam").
    omega0_rad_s : float
        ω₀ > 0 (field "omega0_rad_s").
    damper : FluidDamper or FlywheelDamper, optional
    omega_initial_rad_s : float, optional
        Initial Ω; the conical precession (2.3) must exist there, |λΩ| < ω₀|4 − 3λ|, and
        (when a duration is given) |Ω| must lie above the largest resonance of (2.7)
        (field "omega_initial_rad_s").
    duration_s : float, optional
        Must be > 0 and, with a damper and an initial Ω, within the synchronous limit
        (:func:`~spinlab.physics.averaged_decay.synchronous_limit_s`): the time the averaged
        law takes to bring |Ω| down to the largest resonance (field "duration_s").

    Raises
    ------
    ParameterValueError
        The first failed check; ``field`` names the parameter.
    """
    lam = check_inertia_ratio(lam)
    omega0 = check_positive("omega0_rad_s", omega0_rad_s)
    if omega_initial_rad_s is not None:
        check_precession_exists(lam, omega0, omega_initial_rad_s, field="omega_initial_rad_s")
        if omega_initial_rad_s == 0.0:
            raise ParameterValueError("omega_initial_rad_s", "Ω = 0 is a resonance (P₀ ≠ 0, (2.7))")
    if duration_s is None:
        return
    duration = check_positive("duration_s", duration_s)
    if damper is None or omega_initial_rad_s is None:
        return
    if isinstance(damper, FlywheelDamper) and damper.j_over_a == 0.0:
        return
    limit = synchronous_limit_s(lam, omega0, damper, omega_initial_rad_s, l_max=l_max)
    if limit == 0.0:
        raise ParameterValueError(
            "omega_initial_rad_s",
            "|Ω| is at or below the largest resonance of (2.7): the quasi-stationary "
            "rotation of the averaged theory does not exist there",
        )
    if duration > limit:
        raise ParameterValueError(
            "duration_s",
            # In days, the unit an analyst gives durations in (the field is days in the API).
            f"beyond the synchronous limit: the averaged law brings |Ω| down to the largest "
            f"resonance of (2.7) after {limit / 86400.0:.4g} days",
        )
