"""Service configuration, read once from the environment (prefix ``SPINLAB_``)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict

_REPO_ROOT = Path(__file__).resolve().parents[3]


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="SPINLAB_", extra="ignore")

    database_url: str = Field(
        default=f"sqlite:///{_REPO_ROOT / 'var' / 'spinlab.sqlite3'}",
        description="SQLAlchemy URL; SQLite file by default, postgresql+psycopg://... for PostgreSQL",
    )
    frontend_dist: Path = Field(default=_REPO_ROOT / "frontend" / "dist")
    max_upload_bytes: int = Field(default=20 * 1024 * 1024, description="413 above this")
    max_points_per_dataset: int = Field(default=2_000_000)
    max_intervals_per_dataset: int = Field(default=10_000)
    dask_address: str | None = Field(default=None, description="Dask scheduler; None = local")


@lru_cache
def get_settings() -> Settings:
    return Settings()
