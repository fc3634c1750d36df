"""Token management use cases: create (the token shown once), list, revoke."""

from __future__ import annotations

from datetime import UTC, datetime

from sqlalchemy.orm import Session

from spinlab.auth import store
from spinlab.auth.tokens import Role
from spinlab.errors import Conflict
from spinlab.schemas.tokens import TokenCreate, TokenCreated, TokenList, TokenOut
from spinlab.storage.models import ApiToken


def _utc(value: datetime | None) -> datetime | None:
    if value is None or value.tzinfo is not None:
        return value
    return value.replace(tzinfo=UTC)


def token_out(row: ApiToken) -> TokenOut:
    created = _utc(row.created_at)
    assert created is not None
    return TokenOut(
        id=row.id,
        name=row.name,
        role=Role(row.role),
        created_at=created,
        last_used_at=_utc(row.last_used_at),
        revoked_at=_utc(row.revoked_at),
        active=row.revoked_at is None,
    )


def create_token(session: Session, request: TokenCreate) -> TokenCreated:
    row, token = store.create_token(session, name=request.name, role=request.role)
    return TokenCreated(**token_out(row).model_dump(), token=token)


def list_tokens(session: Session, limit: int | None = None, offset: int = 0) -> TokenList:
    rows = store.list_tokens(session, limit=limit, offset=offset)
    return TokenList(items=[token_out(row) for row in rows])


def revoke_token(session: Session, token_id: str) -> TokenOut:
    """Revoke a token; refuses (409) to revoke the last active admin token.

    The check and the revocation are one transaction holding the admin tokens' lock, so two
    admins revoking each other at once cannot both pass the check.
    """
    active_admins = store.lock_active_admins(session)
    if [admin.id for admin in active_admins] == [token_id]:
        raise Conflict(
            "This is the last active admin token: revoking it would leave no one able to manage "
            "tokens. Create another admin token first (or use `spinlab token revoke` on the "
            "server).",
            field="token_id",
        )
    return token_out(store.revoke_token(session, token_id))
