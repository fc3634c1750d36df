"""The first admin token: from configuration (``SPINLAB_ADMIN_TOKEN`` or
``SPINLAB_ADMIN_TOKEN_FILE``, e.g. a Docker secret), or created on the first ``spinlab serve``.
"""

from __future__ import annotations

import logging

from sqlalchemy.orm import Session, sessionmaker

from spinlab.auth.store import create_token, has_active_admin, register_token
from spinlab.auth.tokens import Role, check_configured_token
from spinlab.settings import Settings
from spinlab.storage.database import transaction

CONFIGURED_ADMIN_NAME = "initial-admin"
FIRST_START_ADMIN_NAME = "admin"

_log = logging.getLogger("spinlab.auth")


def configured_admin_token(settings: Settings) -> str | None:
    """The initial admin token the configuration gives, if any (``ValueError`` if unusable)."""
    if settings.admin_token is not None and settings.admin_token_file is not None:
        raise ValueError("set SPINLAB_ADMIN_TOKEN or SPINLAB_ADMIN_TOKEN_FILE, not both")
    if settings.admin_token_file is not None:
        try:
            text = settings.admin_token_file.read_text(encoding="utf-8")
        except OSError as exc:
            raise ValueError(
                f"cannot read SPINLAB_ADMIN_TOKEN_FILE {str(settings.admin_token_file)!r}: "
                f"{exc.strerror or exc}"
            ) from exc
        return check_configured_token(text)
    if settings.admin_token is not None:
        return check_configured_token(settings.admin_token.get_secret_value())
    return None


def ensure_configured_admin(factory: sessionmaker[Session], settings: Settings) -> bool:
    """Store the configured admin token unless its hash is known; True if it was added.

    A configured token that was revoked stays revoked: configuration never revives it.
    """
    token = configured_admin_token(settings)
    if token is None:
        return False
    with transaction(factory) as session:
        added = register_token(session, token=token, name=CONFIGURED_ADMIN_NAME, role=Role.admin)
    if added is not None:
        _log.info("stored the configured admin token as %r (id %s)", added.name, added.id)
    return added is not None


def create_first_admin(factory: sessionmaker[Session]) -> str | None:
    """On a database without an active admin token, create one and return it (shown once)."""
    with transaction(factory) as session:
        if has_active_admin(session):
            return None
        _row, token = create_token(session, name=FIRST_START_ADMIN_NAME, role=Role.admin)
    return token


def login_url(host: str, port: int, token: str | None = None) -> str:
    """The dashboard's URL; with a token, the one-click login URL (token in the fragment,
    which browsers never send to the server)."""
    shown = "127.0.0.1" if host in ("0.0.0.0", "", "::") else host
    if ":" in shown and not shown.startswith("["):
        shown = f"[{shown}]"
    url = f"http://{shown}:{port}/"
    return f"{url}#token={token}" if token else url
