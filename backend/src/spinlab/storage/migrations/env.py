"""Alembic environment: runs against the engine handed over by spinlab.storage.database."""

from __future__ import annotations

from alembic import context
from sqlalchemy import Engine

from spinlab.storage.models import Base

engine: Engine = context.config.attributes["engine"]
with engine.connect() as connection:
    context.configure(
        connection=connection,
        target_metadata=Base.metadata,
        render_as_batch=connection.dialect.name == "sqlite",
    )
    with context.begin_transaction():
        context.run_migrations()
    connection.commit()
