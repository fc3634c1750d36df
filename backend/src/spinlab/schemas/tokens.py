"""Request and response bodies of token management."""

from __future__ import annotations

from datetime import datetime

from pydantic import BaseModel, ConfigDict, Field

from spinlab.auth.tokens import Role


class TokenCreate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str = Field(
        min_length=1,
        max_length=100,
        description="Who or what uses the token; recorded as created_by of its work",
    )
    role: Role = Field(description="viewer (read), analyst (upload, fit, simulate), admin")


class TokenOut(BaseModel):
    id: str
    name: str
    role: Role
    created_at: datetime
    last_used_at: datetime | None = Field(description="Last use, to the minute")
    revoked_at: datetime | None
    active: bool


class TokenCreated(TokenOut):
    token: str = Field(
        description="The bearer token. Shown only in this answer: only its sha256 is stored"
    )


class TokenList(BaseModel):
    items: list[TokenOut]


class Identity(BaseModel):
    """Who the request's token is: what the dashboard shows and which actions it offers."""

    token_id: str
    name: str
    role: Role
