"""events get their place in the stream after their transaction commits

Revision ID: 0008
Revises: 0007
Create Date: 2026-12-18 10:00:00.000000
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0008"
down_revision = "0007"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("events", schema=None) as batch_op:
        batch_op.add_column(sa.Column("seq", sa.Integer(), nullable=True))
    # the events stored so far were delivered by their id: they keep it as their place
    op.execute("UPDATE events SET seq = id")
    op.create_index("ix_events_seq", "events", ["seq"], unique=True)


def downgrade() -> None:
    op.drop_index("ix_events_seq", table_name="events")
    with op.batch_alter_table("events", schema=None) as batch_op:
        batch_op.drop_column("seq")
