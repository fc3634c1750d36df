"""Helpers shared by the tests that run a real server or reset a database.

A plain module (not ``conftest.py``): several ``conftest.py`` files share that module name,
so tests import what they need from here instead.
"""

from __future__ import annotations

import socket

from sqlalchemy import create_engine, text

ADMIN_TOKEN = "test-admin-token-0123456789abcdefghijklmnop"
"""The initial admin token of the test servers (``Settings.admin_token``)."""


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        port: int = sock.getsockname()[1]
        return port


def reset_postgres(url: str) -> None:
    """Drop and recreate the ``public`` schema of the PostgreSQL database at ``url``."""
    engine = create_engine(url)
    with engine.begin() as conn:
        conn.execute(text("DROP SCHEMA public CASCADE"))
        conn.execute(text("CREATE SCHEMA public"))
    engine.dispose()
