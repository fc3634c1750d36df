"""Token values, their stored form, and the roles they carry."""

from __future__ import annotations

import hashlib
import secrets
from dataclasses import dataclass
from enum import StrEnum

TOKEN_BYTES = 32
"""Random bytes in a generated token (``secrets.token_urlsafe`` gives 43 characters)."""

MIN_CONFIGURED_TOKEN_LENGTH = 32
"""Shortest token accepted from the environment (``SPINLAB_ADMIN_TOKEN``)."""


class Role(StrEnum):
    """Roles in increasing order of power; each includes the rights of those before it."""

    viewer = "viewer"
    analyst = "analyst"
    admin = "admin"

    @property
    def rank(self) -> int:
        return _RANKS[self]

    def includes(self, other: Role) -> bool:
        """Whether a token of this role may do what ``other`` may."""
        return self.rank >= other.rank


_RANKS = {Role.viewer: 0, Role.analyst: 1, Role.admin: 2}


@dataclass(frozen=True)
class Principal:
    """Who a request acts for: the token's id, its name and role.

    ``name`` is what datasets, fits and jobs record in ``created_by``.
    """

    token_id: str
    name: str
    role: Role


def generate_token() -> str:
    """A new random bearer token (URL-safe, so it can travel in a login URL's fragment)."""
    return secrets.token_urlsafe(TOKEN_BYTES)


def hash_token(token: str) -> str:
    """The stored form of a token: its sha256, hex.

    A plain hash is enough (no salt, no key stretching): the tokens are 256-bit random
    strings, not passwords, so there is nothing to guess from the hash.
    """
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


def check_configured_token(token: str) -> str:
    """A token given by configuration, stripped; ``ValueError`` if it is too weak to use."""
    value = token.strip()
    if len(value) < MIN_CONFIGURED_TOKEN_LENGTH:
        raise ValueError(
            f"the configured admin token has {len(value)} characters; at least "
            f"{MIN_CONFIGURED_TOKEN_LENGTH} are required (generate one with "
            "`python -c 'import secrets; print(secrets.token_urlsafe(32))'`)"
        )
    if any(c.isspace() for c in value) or not value.isprintable():
        raise ValueError("the configured admin token must be printable and without spaces")
    return value
