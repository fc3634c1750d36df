"""Turn the two kinds of rejection of job parameters into one error naming the field.

Parameters are checked twice before a job is queued: by the kind's Pydantic model (types,
bounds) and by the numerics themselves (physical ranges, which raise
:class:`~spinlab.parameter_checks.ParameterValueError` with the parameter's name). Both
become :class:`spinlab.errors.ParameterError` whose ``field`` is the path inside the request
body, e.g. ``params.base.a1`` or ``params.dispersions[0].scale``.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from spinlab.errors import ComputationFailed, ParameterError
from spinlab.parameter_checks import ParameterValueError
from spinlab.schemas.orientation import DAMPER_TAGS

M = TypeVar("M", bound=BaseModel)


def field_path(prefix: str, loc: tuple[Any, ...] | list[Any]) -> str:
    """``params`` + ``("base", "a1")`` → ``params.base.a1``; list indices in brackets."""
    out = prefix
    for part in loc:
        if part in DAMPER_TAGS:
            continue
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out


def parse_params(model: type[M], params: Any, prefix: str = "params") -> M:
    """Validate ``params`` with ``model``; the first error becomes a ParameterError."""
    if params is None:
        params = {}
    try:
        return model.model_validate(params)
    except ValidationError as exc:
        first = exc.errors()[0]
        field = field_path(prefix, first.get("loc", ()))
        raise ParameterError(f"{field}: {first.get('msg', 'invalid value')}", field=field) from exc


@contextmanager
def physics_fields(prefix: str) -> Iterator[None]:
    """Re-raise a ParameterValueError of the numerics as a ParameterError under ``prefix``.

    Inputs that pass every check but lie far outside physical ranges (inertias near 1e308,
    say) can still overflow or divide by zero inside a closed form: that is a 422 too.
    """
    try:
        yield
    except ParameterValueError as exc:
        field = field_path(prefix, [exc.field])
        raise ParameterError(f"{field}: {exc.reason}", field=field) from exc
    except (ArithmeticError, RuntimeWarning) as exc:
        # RuntimeWarning arrives as an exception only where warnings are errors (the tests).
        raise ComputationFailed(
            f"The numerics overflowed or divided by zero for these inputs ({exc}); check that "
            "they are in physical units and ranges."
        ) from exc
