"""The numerics' rejections as errors of the request fields.

The numerics reject impossible inputs with
:class:`~spinlab.parameter_checks.ParameterValueError` naming their own keyword (``lam``,
``axis``, ...); :func:`api_fields` renames it to the request field (``lambda``,
``damper.axis``, ...) of the 422 answer, and :func:`guarded` runs a whole use case so.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from functools import wraps
from typing import ParamSpec, TypeVar

from spinlab.errors import ComputationFailed, ParameterError
from spinlab.parameter_checks import ParameterValueError

#: Request field of each keyword of the numerics.
API_FIELDS: dict[str, str] = {
    "lam": "lambda",
    "omega0_rad_s": "omega0_deg_s",
    "omega_rad_s": "omega_deg_s",
    "omega_initial_rad_s": "omega_initial_deg_s",
    "duration_s": "duration_days",
    "t_s": "duration_days",
    "j_over_a": "damper.j_over_a",
    "kappa1_per_s": "damper.kappa1_per_s",
    "kappa2_per_s2": "damper.kappa2_per_s2",
    "axis": "damper.axis",
    "r22_plus_r33_over_a_s": "damper.r22_plus_r33_over_a",
    "r_over_a_s": "damper.r_over_a_s",
    "gamma0_rad": "gamma0_deg",
    "n_samples": "n_points",
    "state0": "omega_initial_deg_s",
}


@contextmanager
def api_fields(prefix: str = "") -> Iterator[None]:
    """Re-raise a ParameterValueError of the numerics as a ParameterError on the request field.

    Inputs that pass every physical check but lie far outside any physical range (a subnormal
    J/A, say) can still overflow or divide by zero inside the numerics; that is answered with
    422 too, never with a 500.
    """
    try:
        yield
    except ParameterValueError as exc:
        field = prefix + API_FIELDS.get(exc.field, exc.field)
        raise ParameterError(f"{field}: {exc.reason}", field=field) from exc
    except (ArithmeticError, RuntimeWarning) as exc:
        # RuntimeWarning arrives as an exception only where warnings are errors (the tests).
        raise ComputationFailed(
            f"The numerics overflowed or divided by zero for these inputs ({exc}); check that "
            "they are in physical units and ranges."
        ) from exc


P = ParamSpec("P")


R = TypeVar("R")


def guarded(function: Callable[P, R]) -> Callable[P, R]:
    """Run a use case under :func:`api_fields`, so nothing the numerics raise becomes a 500."""

    @wraps(function)
    def run(*args: P.args, **kwargs: P.kwargs) -> R:
        with api_fields():
            return function(*args, **kwargs)

    return run
