"""Service configuration, read once from the environment (prefix ``SPINLAB_``)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, SecretStr, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

_REPO_ROOT = Path(__file__).resolve().parents[3]


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="SPINLAB_", extra="ignore")

    database_url: str = Field(
        default=f"sqlite:///{_REPO_ROOT / 'var' / 'spinlab.sqlite3'}",
        description="SQLAlchemy URL: SQLite file by default, or postgresql+psycopg://...",
    )
    frontend_dist: Path = Field(default=_REPO_ROOT / "frontend" / "dist")
    max_upload_bytes: int = Field(default=20 * 1024 * 1024, description="413 above this")
    max_points_per_dataset: int = Field(default=2_000_000)
    max_intervals_per_dataset: int = Field(default=10_000)
    dask_address: str | None = Field(default=None, description="Dask scheduler; None = local")
    job_runner: bool = Field(default=True, description="Run queued jobs in this process")
    job_local_workers: int = Field(
        default=0,
        ge=0,
        description="Processes of the local pool that runs every computation, synchronous "
        "or job (no Dask); 0 = one per core",
    )
    job_worker_start_method: Literal["forkserver", "fork", "spawn"] = Field(
        default="forkserver",
        description="How local workers start: from a fork server that has the numerics "
        "imported (default), as forks of the API process (which must have imported them "
        "already: a process forked from a pre-imported parent), or as fresh interpreters",
    )
    job_max_concurrent: int = Field(default=2, ge=1, description="Jobs one runner drives at once")
    job_poll_interval_s: float = Field(default=0.25, gt=0)
    job_heartbeat_s: float = Field(default=5.0, gt=0)
    job_stale_after_s: float = Field(
        default=30.0, gt=0, description="A running job without heartbeat this long is recovered"
    )
    job_max_attempts: int = Field(default=3, ge=1, description="Runner crashes a job survives")
    job_chunk_retries: int = Field(default=3, ge=0, description="Resubmissions of a lost chunk")
    watch_refit_job_min_points: int = Field(
        default=50_000,
        ge=1,
        description="Points of a watched dataset's current interval from which its refit after "
        "an append (or PUT …/watch) is queued as a watch-refit job instead of run before the "
        "answer. A daily log never gets near it; a refit of 50 000 points takes ~0.3 s of a "
        "worker plus shipping the series, 200 000 points ~0.7 s",
    )
    log_format: Literal["json", "text"] = Field(default="json")
    log_level: str = Field(default="INFO")

    # Authentication (see docs/security.md).
    admin_token: SecretStr | None = Field(
        default=None,
        description="Initial admin bearer token, stored (hashed) at start-up if not yet known",
    )
    admin_token_file: Path | None = Field(
        default=None, description="File holding the initial admin token (e.g. a Docker secret)"
    )
    auth_cache_s: float = Field(
        default=2.0,
        ge=0,
        description="A token's principal is reused this long; a revocation made outside this "
        "process (command line, another replica) takes effect within it",
    )
    cors_allow_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list,
        description="Origins allowed to call the API from a browser (comma-separated); "
        "empty: CORS off",
    )

    # Bounds of a single request (see docs/security.md); beyond them the request is refused
    # before any work starts, and the answer names the limit.
    max_request_bytes: int = Field(
        default=21 * 1024 * 1024,
        description="413 for a request body above this; leaves room for the multipart framing "
        "of an upload of max_upload_bytes",
    )
    max_json_bytes: int = Field(
        default=8 * 1024 * 1024,
        description="413 for a JSON request body above this (about 400,000 points)",
    )
    max_active_jobs: int = Field(
        default=200,
        ge=1,
        description="Jobs queued or running at once in all; beyond: 503 with Retry-After",
    )
    max_active_jobs_per_token: int = Field(
        default=20,
        ge=1,
        description="Jobs one token may have queued or running at once; beyond: 429",
    )
    max_job_cells: int = Field(
        default=512 * 512,
        ge=4,
        description="Cells n_a·n_c of one design-map job (a 512 × 512 map runs in minutes)",
    )
    max_header_bytes: int = Field(
        default=64 * 1024,
        ge=1024,
        description="431 for a request whose request line and headers pass this many bytes "
        "(checked by the HTTP server of `spinlab serve` as they arrive)",
    )
    max_concurrent_writes: int = Field(
        default=8,
        ge=1,
        description="API requests other than reads (uploads, fits, simulations) run at once",
    )
    write_queue_timeout_s: float = Field(
        default=20.0, gt=0, description="Wait for a write slot before a retryable 503"
    )
    sync_time_budget_s: float = Field(
        default=30.0, gt=0, description="Wall-clock budget of one synchronous computation"
    )
    max_sync_samples: int = Field(
        default=100_001, description="Output samples of one synchronous simulation"
    )
    max_sync_duration_s: float = Field(
        default=30 * 86_400.0, description="Simulated time of one synchronous simulation, s"
    )
    compute_queue_max: int = Field(
        default=64,
        ge=0,
        description="Synchronous computations that may wait for a worker; beyond: 503",
    )
    compute_queue_timeout_s: float = Field(
        default=20.0, gt=0, description="Wait for a worker before a retryable 503"
    )
    compute_token_share: float = Field(
        default=0.5,
        gt=0,
        le=1,
        description="Share of the workers one token may hold at once (at least one worker)",
    )
    compute_worker_nice: int = Field(
        default=3,
        ge=0,
        le=19,
        description="Niceness of the local worker processes, so requests get the CPU first",
    )
    compute_numba_threads: int = Field(
        default=0,
        ge=0,
        description="Threads of a parallel kernel in a local worker; 0 = one per core",
    )
    shutdown_grace_s: float = Field(
        default=3.0,
        ge=0,
        description="On SIGTERM, how long requests in flight may finish before they are stopped",
    )
    min_sync_rtol: float = Field(
        default=1e-12, description="Smallest relative tolerance of a synchronous integration"
    )

    @field_validator("cors_allow_origins", mode="before")
    @classmethod
    def _split_origins(cls, value: object) -> object:
        if isinstance(value, str):
            return [origin.strip() for origin in value.split(",") if origin.strip()]
        return value


@lru_cache
def get_settings() -> Settings:
    return Settings()
