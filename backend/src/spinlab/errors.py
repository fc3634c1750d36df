"""Domain exceptions of Spinlab and their HTTP meaning.

Hierarchy::

    SpinlabError                     base of everything the service raises on purpose
    ├── InputError                   bad input, answered with 422
    │   ├── ParseError               an uploaded log that cannot be read (names line/column)
    │   └── ParameterError           a physically impossible or out-of-range parameter
    ├── LimitExceeded                a request over a documented size limit (413 or 422)
    ├── NotFound                     a stored object that does not exist (404)
    ├── Conflict                     a state that forbids the action (409)
    └── ComputationFailed            a solver that did not converge (422)

Numerics (``spinlab.physics``, ``spinlab.fitting``) raise plain ``ValueError`` for bad input
and ``RuntimeError`` for non-convergence, as SciPy does; the service layer wraps those in the
classes above, and one exception handler in ``spinlab.api.problems`` maps them to
``application/problem+json``.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any


class SpinlabError(Exception):
    """Base class: carries an HTTP status, a short title and problem+json extension members."""

    status: int = 400
    title: str = "Bad request"
    type_slug: str = "bad-request"

    def __init__(self, detail: str, **extra: Any) -> None:
        super().__init__(detail)
        self.detail = detail
        self.extra: dict[str, Any] = extra


class InputError(SpinlabError):
    status = 422
    title = "Invalid input"
    type_slug = "invalid-input"


class ParseError(InputError):
    """An uploaded file that cannot be read; ``line``/``column``/``field`` say where."""

    title = "Unreadable measurement log"
    type_slug = "unreadable-log"


class ParameterError(InputError):
    """A parameter outside the physically meaningful range; ``field`` names it."""

    title = "Invalid parameter"
    type_slug = "invalid-parameter"


class LimitExceeded(SpinlabError):
    """A request over a documented limit; ``limit`` names it."""

    status = 422
    title = "Limit exceeded"
    type_slug = "limit-exceeded"

    def __init__(self, detail: str, *, status: int = 422, **extra: Any) -> None:
        super().__init__(detail, **extra)
        self.status = status


class NotFound(SpinlabError):
    status = 404
    title = "Not found"
    type_slug = "not-found"


class Conflict(SpinlabError):
    status = 409
    title = "Conflict"
    type_slug = "conflict"


class ComputationFailed(SpinlabError):
    """A fit or integration that did not converge on valid input."""

    status = 422
    title = "Computation failed"
    type_slug = "computation-failed"


def rename_field(exc: SpinlabError, field: str) -> SpinlabError:
    """Make ``exc`` name ``field`` instead of the field it names, and return it to re-raise.

    The detail of a field error begins with the field's path (``base.a1: must be positive``);
    that beginning is renamed with it. The error is changed in place, so that it keeps its
    class, status, other members and cause.
    """
    old = exc.extra.get("field")
    if isinstance(old, str) and old and exc.detail.startswith(old):
        exc.detail = field + exc.detail[len(old) :]
    exc.extra["field"] = field
    return exc


@contextmanager
def fields_under(
    prefix: str, kinds: tuple[type[SpinlabError], ...] = (SpinlabError,)
) -> Iterator[None]:
    """Name the field of an error of ``kinds`` raised inside by its path under ``prefix``.

    ``fields_under("inputs.")`` turns ``base.a1`` into ``inputs.base.a1``, the place of the
    input in a report's replay JSON; a field already under the prefix, or none, is left.
    """
    try:
        yield
    except kinds as exc:
        field = exc.extra.get("field")
        if isinstance(field, str) and field and not field.startswith(prefix):
            rename_field(exc, prefix + field)
        raise
