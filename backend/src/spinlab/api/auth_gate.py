"""Authenticate ``/api/v1`` requests before their body is read.

FastAPI reads and parses a request body before it resolves dependencies, so a guard that is
only a dependency would let anyone without a token make the server parse a 20 MB upload
first. This middleware answers 401 (no, unknown or revoked token) and 403 (a viewer's write)
from the headers alone; the dependencies in :mod:`spinlab.api.auth_guard` then reuse the
principal it stored and add the finer checks (admin-only routes).
"""

from __future__ import annotations

from collections.abc import Collection
from urllib.parse import parse_qs

import anyio.to_thread
from starlette.datastructures import Headers
from starlette.types import ASGIApp, Receive, Scope, Send

from spinlab.api.auth_guard import (
    AuthError,
    auth_error_response,
    bearer_token,
    check_role,
    required_role,
    resolve_principal,
)
from spinlab.auth.principal_cache import PrincipalCache

#: The query parameter that carries the token where a header cannot (RFC 6750 §2.3).
QUERY_TOKEN = "access_token"


class AuthGateMiddleware:
    def __init__(
        self,
        app: ASGIApp,
        *,
        api_prefix: str,
        public_paths: Collection[str] = (),
        query_token_paths: Collection[str] = (),
    ) -> None:
        self.app = app
        self.api_prefix = api_prefix.rstrip("/")
        self.public_paths = frozenset(public_paths)
        self.query_token_paths = frozenset(query_token_paths)

    def _token(self, scope: Scope) -> str | None:
        token = bearer_token(Headers(scope=scope).get("authorization"))
        if token is not None or scope["path"] not in self.query_token_paths:
            return token
        if scope["method"] != "GET":
            return None
        query = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        values = query.get(QUERY_TOKEN, [])
        return values[0].strip() or None if values else None

    def _guarded(self, path: str) -> bool:
        if path in self.public_paths:
            return False
        return path == self.api_prefix or path.startswith(self.api_prefix + "/")

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or not self._guarded(scope["path"]):
            await self.app(scope, receive, send)
            return
        token = self._token(scope)
        state = scope["app"].state
        cache: PrincipalCache | None = getattr(state, "principals", None)
        try:
            principal = cache.get(token) if cache is not None and token else None
            if principal is None:
                principal = await anyio.to_thread.run_sync(
                    resolve_principal, state.session_factory, token
                )
                if cache is not None and token:
                    cache.put(token, principal)
            method = scope["method"]
            check_role(principal, method, scope["path"], required_role(method))
        except AuthError as exc:
            await auth_error_response(exc)(scope, receive, send)
            return
        scope.setdefault("state", {})["principal"] = principal
        await self.app(scope, receive, send)
