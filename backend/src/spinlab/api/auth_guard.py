"""FastAPI dependencies that authenticate a request and check its role.

``require_access`` guards the ``/api/v1`` routers: reads (``GET``, ``HEAD``, ``OPTIONS``) need a
viewer, every other method an analyst. ``require_admin`` guards token management. Failures are
problem+json: 401 with a ``WWW-Authenticate: Bearer`` challenge (RFC 6750) for a missing,
unknown or revoked token, 403 for a role that may not act.
"""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import Depends, FastAPI, Request
from fastapi.responses import JSONResponse
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from sqlalchemy.orm import Session, sessionmaker

from spinlab.api.problems import PROBLEM_JSON, problem
from spinlab.auth.store import authenticate_token
from spinlab.auth.tokens import Principal, Role
from spinlab.errors import SpinlabError
from spinlab.storage.database import transaction

REALM = "spinlab"
READ_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})

bearer_scheme = HTTPBearer(
    auto_error=False,
    scheme_name="bearerToken",
    bearerFormat="opaque",
    description="A Spinlab API token (`spinlab token create`, or POST /api/v1/tokens).",
)


class AuthError(SpinlabError):
    """A request refused for who sent it; carries the ``WWW-Authenticate`` challenge."""

    def __init__(self, detail: str, *, challenge: str, **extra: Any) -> None:
        super().__init__(detail, **extra)
        self.challenge = challenge


class AuthenticationRequired(AuthError):
    status = 401
    title = "Authentication required"
    type_slug = "authentication-required"


class PermissionDenied(AuthError):
    status = 403
    title = "Forbidden"
    type_slug = "forbidden"


def _challenge(error: str | None = None, description: str | None = None) -> str:
    parts = [f'Bearer realm="{REALM}"']
    if error:
        parts.append(f'error="{error}"')
    if description:
        parts.append(f'error_description="{description}"')
    return ", ".join(parts)


def resolve_principal(session_factory: sessionmaker[Session], token: str | None) -> Principal:
    """The principal of a presented token; AuthenticationRequired without an active one."""
    if not token:
        raise AuthenticationRequired(
            "This route needs an API token: send the header `Authorization: Bearer <token>`.",
            challenge=_challenge(),
        )
    # A short transaction of its own: the request's session may then run a long computation
    # without holding the write lock that recording the token's use takes on SQLite.
    with transaction(session_factory) as session:
        principal = authenticate_token(session, token)
    if principal is None:
        raise AuthenticationRequired(
            "The API token is unknown or has been revoked.",
            challenge=_challenge("invalid_token", "unknown or revoked token"),
        )
    return principal


def bearer_token(authorization: str | None) -> str | None:
    """The token of an ``Authorization: Bearer <token>`` header value, else None."""
    if not authorization:
        return None
    scheme, _, token = authorization.partition(" ")
    if scheme.lower() != "bearer":
        return None
    return token.strip() or None


def authenticate(
    request: Request,
    credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer_scheme)],
) -> Principal:
    """The principal of the request's bearer token; 401 without an active one.

    Reuses the principal that :class:`spinlab.api.auth_gate.AuthGateMiddleware` resolved before
    the body was read, if it ran.
    """
    known = getattr(request.state, "principal", None)
    if isinstance(known, Principal):
        return known
    token = credentials.credentials if credentials is not None else None
    principal = resolve_principal(request.app.state.session_factory, token)
    request.state.principal = principal
    return principal


def check_role(principal: Principal, method: str, path: str, needed: Role) -> None:
    """PermissionDenied unless the principal's role includes ``needed``."""
    if not principal.role.includes(needed):
        raise _deny(principal, method, path, needed)


def _with_article(word: str) -> str:
    """``word`` after "a" or "an" as it is spoken: "a viewer", "an analyst", "an admin"."""
    return f"{'an' if word[:1].lower() in 'aeiou' else 'a'} {word}"


def _deny(principal: Principal, method: str, path: str, needed: Role) -> PermissionDenied:
    return PermissionDenied(
        f"{_with_article(principal.role.value).capitalize()} token may not {method} {path}: "
        f"that needs the {needed.value} role.",
        challenge=_challenge("insufficient_scope", f"needs the {needed.value} role"),
        required_role=needed.value,
        role=principal.role.value,
    )


def required_role(method: str) -> Role:
    """The role a method needs on the API: viewer for reads, analyst for everything else."""
    return Role.viewer if method.upper() in READ_METHODS else Role.analyst


def require_access(
    request: Request, principal: Annotated[Principal, Depends(authenticate)]
) -> Principal:
    """Router dependency of the API: authenticate, then check the role the method needs."""
    check_role(principal, request.method, request.url.path, required_role(request.method))
    return principal


def require_admin(
    request: Request, principal: Annotated[Principal, Depends(authenticate)]
) -> Principal:
    """Dependency of token management: admins only, whatever the method."""
    check_role(principal, request.method, request.url.path, Role.admin)
    return principal


PrincipalDep = Annotated[Principal, Depends(require_access)]
"""The authenticated principal in a handler (``created_by``); shares the router's check."""

AdminDep = Annotated[Principal, Depends(require_admin)]


def auth_error_response(exc: AuthError) -> JSONResponse:
    response = problem(exc.status, exc.title, exc.detail, exc.type_slug, **exc.extra)
    response.headers["WWW-Authenticate"] = exc.challenge
    return response


async def _auth_error(_request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, AuthError)
    return auth_error_response(exc)


def install_auth_handlers(app: FastAPI) -> None:
    """Answer AuthError with its challenge header (more specific than the SpinlabError one)."""
    app.add_exception_handler(AuthError, _auth_error)


_PROBLEM_CONTENT = {PROBLEM_JSON: {"schema": {"$ref": "#/components/schemas/Problem"}}}

AUTH_RESPONSES: dict[int | str, dict[str, Any]] = {
    401: {"description": "Missing, unknown or revoked API token", "content": _PROBLEM_CONTENT},
    403: {"description": "The token's role may not do this", "content": _PROBLEM_CONTENT},
}
"""OpenAPI responses every guarded route adds."""
