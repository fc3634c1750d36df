"""Bearer-token authentication and roles.

Every ``/api/v1`` route needs a token (``Authorization: Bearer <token>``); only ``/healthz``,
``/readyz``, the dashboard's static files and the OpenAPI document with its docs page are
public. A token has one role:

=========  ==============================================================================
viewer     reads: every ``GET``/``HEAD`` of the API
analyst    a viewer who may also change and compute: uploads, deletes, fits, simulations,
           jobs (every other method)
admin      an analyst who may also manage tokens (``/api/v1/tokens``)
=========  ==============================================================================

Tokens are ``secrets.token_urlsafe(32)`` strings (256 random bits), shown once when they are
created and stored only as their sha256. A revoked token is refused like an unknown one.

This package holds the tokens, their store and the first admin token; the HTTP side, which
checks the token of every request, is :mod:`spinlab.api.auth_gate` (a middleware, before the
body is read) and :mod:`spinlab.api.auth_guard` (the route dependencies).
"""

from spinlab.auth.tokens import Principal, Role, generate_token, hash_token

__all__ = ["Principal", "Role", "generate_token", "hash_token"]
