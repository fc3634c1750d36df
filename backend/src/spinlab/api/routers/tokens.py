"""API tokens (admin only): create one (shown once), list them, revoke one; and, for every
role, who the request's own token is."""

from __future__ import annotations

from fastapi import APIRouter, Depends, Request, status

from spinlab.api.auth_guard import PrincipalDep, require_admin
from spinlab.api.dependencies import SessionDep
from spinlab.schemas.common import MAX_PAGE, Limit, Offset
from spinlab.schemas.tokens import Identity, TokenCreate, TokenCreated, TokenList, TokenOut
from spinlab.services import tokens as service

router = APIRouter(prefix="/tokens", tags=["tokens"], dependencies=[Depends(require_admin)])
identity_router = APIRouter(tags=["tokens"])


@identity_router.get("/whoami", response_model=Identity)
def whoami(principal: PrincipalDep) -> Identity:
    """The name and role of the request's token (any role)."""
    return Identity(token_id=principal.token_id, name=principal.name, role=principal.role)


@router.post("", status_code=status.HTTP_201_CREATED, response_model=TokenCreated)
def create_token(session: SessionDep, request: TokenCreate) -> TokenCreated:
    """Create a token. The answer is the only place the token appears: store it now."""
    return service.create_token(session, request)


@router.get("", response_model=TokenList)
def list_tokens(session: SessionDep, limit: Limit = MAX_PAGE, offset: Offset = 0) -> TokenList:
    """Every token, revoked ones included, oldest first (never the token itself)."""
    return service.list_tokens(session, limit, offset)


@router.delete("/{token_id}", response_model=TokenOut)
def revoke_token(request: Request, session: SessionDep, token_id: str) -> TokenOut:
    """Revoke a token: from now on it is refused with 401. Revoking twice is harmless."""
    revoked = service.revoke_token(session, token_id)
    session.commit()  # before the cache forgets the token, so no request reads it back
    request.app.state.principals.clear()
    return revoked
