"""the id of the token that submitted a job

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-18 10:00:00.000000

Jobs recorded only the submitting token's name, and the per-token cap on queued and running
jobs counted by that name, so two tokens sharing a name shared one cap. Existing jobs get the
id of the one token with their ``created_by`` name; where no token or several tokens have that
name the id stays NULL, and such a job counts towards every token of its name.
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0007"
down_revision = "0006"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("jobs", schema=None) as batch_op:
        batch_op.add_column(sa.Column("created_by_token_id", sa.String(length=32), nullable=True))
        batch_op.create_index(
            batch_op.f("ix_jobs_created_by_token_id"), ["created_by_token_id"], unique=False
        )
    jobs = sa.table(
        "jobs",
        sa.column("created_by", sa.String),
        sa.column("created_by_token_id", sa.String),
    )
    tokens = sa.table("api_tokens", sa.column("id", sa.String), sa.column("name", sa.String))
    unique_names = sa.select(tokens.c.name).group_by(tokens.c.name).having(sa.func.count() == 1)
    token_of_name = (
        sa.select(tokens.c.id).where(tokens.c.name == jobs.c.created_by).scalar_subquery()
    )
    op.execute(
        jobs.update()
        .where(jobs.c.created_by.in_(unique_names))
        .values(created_by_token_id=token_of_name)
    )


def downgrade() -> None:
    with op.batch_alter_table("jobs", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_jobs_created_by_token_id"))
        batch_op.drop_column("created_by_token_id")
