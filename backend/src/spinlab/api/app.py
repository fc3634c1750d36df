"""The FastAPI application: API routers under ``/api/v1``, the built dashboard at ``/``."""

from __future__ import annotations

from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from functools import partial

from fastapi import APIRouter, Depends, FastAPI
from fastapi.responses import HTMLResponse

from spinlab import __version__
from spinlab.api import docs_page
from spinlab.api.auth_gate import AuthGateMiddleware
from spinlab.api.auth_guard import install_auth_handlers, require_access
from spinlab.api.dashboard_files import DashboardFiles
from spinlab.api.form_text import MultipartTextMiddleware
from spinlab.api.openapi_examples import install_openapi_examples
from spinlab.api.openapi_job_results import install_job_result_openapi
from spinlab.api.openapi_problems import install_problem_openapi
from spinlab.api.operation_ids import operation_id
from spinlab.api.problems import install_problem_handlers
from spinlab.api.request_limits import (
    COMPUTATION_PATHS,
    RequestLimitsMiddleware,
    WriteAdmissionMiddleware,
)
from spinlab.api.request_middleware import install_observability
from spinlab.api.routers import (
    analyses,
    coaxial,
    datasets,
    events,
    fits,
    health,
    identification,
    jobs,
    measurements,
    orientation,
    planning,
    reports,
    tokens,
    watches,
)
from spinlab.api.security_headers import SecurityHeadersMiddleware, install_cors
from spinlab.auth.bootstrap import ensure_configured_admin
from spinlab.auth.principal_cache import PrincipalCache
from spinlab.execution.engines import DaskEngine, Engine, LocalEngine
from spinlab.execution.executor import Executor
from spinlab.execution.scheduler import ComputeScheduler
from spinlab.jobs.backends import default_local_workers
from spinlab.jobs.lifecycle import start_job_runner
from spinlab.observability import Metrics, configure_logging
from spinlab.services.jobs.kinds import job_kinds
from spinlab.services.spin_decay.watches import read_watch_gauges
from spinlab.settings import Settings, get_settings
from spinlab.storage.database import make_engine, make_session_factory, migrate

API_PREFIX = "/api/v1"
OPENAPI_URL = f"{API_PREFIX}/openapi.json"

DESCRIPTION = """
Spin-decay fitting and attitude-dynamics simulation for spacecraft mission analysts.

Units are in every field name: rates in deg/s (`omega1_deg_s`), times in days (`tau_days`)
unless a field says otherwise. Errors are `application/problem+json` objects with `title`,
`detail` and, where it applies, the `field`, `line`, `column` or `limit` concerned.
"""


def compute_engine(settings: Settings) -> Engine:
    """The engine of the deployment: the Dask cluster if configured, else local processes."""
    if settings.dask_address:
        return DaskEngine(settings.dask_address)
    return LocalEngine(
        settings.job_local_workers or default_local_workers(),
        nice=settings.compute_worker_nice,
        numba_threads=settings.compute_numba_threads,
        start_method=settings.job_worker_start_method,
    )


def create_app(settings: Settings | None = None, *, engine: Engine | None = None) -> FastAPI:
    """The application; ``engine`` shares a running engine (tests) instead of starting one."""
    settings = settings or get_settings()
    metrics = Metrics()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        db = make_engine(settings.database_url)
        migrate(db)
        app.state.engine = db
        app.state.session_factory = make_session_factory(db)
        ensure_configured_admin(app.state.session_factory, settings)
        metrics.report_watches_with(partial(read_watch_gauges, app.state.session_factory))
        configure_logging(settings.log_level, settings.log_format)
        owned = engine is None
        compute = compute_engine(settings) if engine is None else engine
        scheduler = ComputeScheduler(
            compute,
            max_queued=settings.compute_queue_max,
            owner_share=settings.compute_token_share,
            share_jobs=compute.name == "local",
        )
        app.state.executor = Executor(scheduler, queue_timeout_s=settings.compute_queue_timeout_s)
        metrics.count_compute_with(scheduler.stats)
        local = None if settings.dask_address else scheduler
        app.state.job_runner = start_job_runner(
            settings, app.state.session_factory, metrics, local, job_kinds()
        )
        try:
            yield
        finally:
            if app.state.job_runner is not None:
                app.state.job_runner.stop(timeout_s=2.0)
            scheduler.close(close_engine=owned)
            db.dispose()

    app = FastAPI(
        title="Spinlab",
        version=__version__,
        description=DESCRIPTION,
        lifespan=lifespan,
        openapi_url=OPENAPI_URL,
        docs_url=None,
        redoc_url=None,
        generate_unique_id_function=operation_id,
    )
    app.state.settings = settings
    app.state.principals = PrincipalCache(settings.auth_cache_s)
    install_problem_handlers(app)
    install_auth_handlers(app)
    app.include_router(health.router)
    # Every /api/v1 route needs a token (spinlab.auth): include new routers through `api`.
    api = APIRouter(prefix=API_PREFIX, dependencies=[Depends(require_access)])
    for router in (
        datasets.router,
        measurements.router,
        watches.router,
        events.router,
        fits.router,
        reports.router,
        tokens.router,
        tokens.identity_router,
        jobs.router,
        coaxial.router,
        orientation.router,
        planning.router,
        identification.router,
        analyses.router,
    ):
        api.include_router(router)
    app.include_router(api)
    docs_page.install_docs(app, OPENAPI_URL)
    install_problem_openapi(app, API_PREFIX)
    install_job_result_openapi(app)
    install_openapi_examples(app)
    _install_security_middleware(app, settings)
    install_observability(app, metrics)  # outermost: times and tags every answer
    _mount_frontend(app, settings)
    return app


def _install_security_middleware(app: FastAPI, settings: Settings) -> None:
    # Each add wraps the previous ones: write admission is innermost (only authenticated
    # requests queue for a slot), then the token gate (after the body-size check, before any
    # body is read); CORS answers preflights before the gate, and the security headers go on
    # every answer, refusals included. Innermost of all, multipart text is checked for UTF-8
    # as the application reads the body.
    app.add_middleware(MultipartTextMiddleware)
    app.add_middleware(
        WriteAdmissionMiddleware,
        max_concurrent=settings.max_concurrent_writes,
        queue_timeout_s=settings.write_queue_timeout_s,
        api_prefix=API_PREFIX,
        computations=COMPUTATION_PATHS,
    )
    app.add_middleware(
        AuthGateMiddleware,
        api_prefix=API_PREFIX,
        public_paths={OPENAPI_URL},
        query_token_paths={f"{API_PREFIX}/events"},  # EventSource cannot send headers
    )
    app.add_middleware(
        RequestLimitsMiddleware,
        max_request_bytes=settings.max_request_bytes,
        max_json_bytes=settings.max_json_bytes,
        sync_time_budget_s=settings.sync_time_budget_s,
        api_prefix=API_PREFIX,
    )
    install_cors(app, settings.cors_allow_origins)
    app.add_middleware(SecurityHeadersMiddleware, api_prefix=API_PREFIX)


def _mount_frontend(app: FastAPI, settings: Settings) -> None:
    dist = settings.frontend_dist
    if (dist / "index.html").is_file():
        app.mount("/", DashboardFiles(directory=dist, html=True), name="dashboard")
        return

    @app.get("/", include_in_schema=False)
    def dashboard_missing() -> HTMLResponse:
        return HTMLResponse(
            "<h1>Spinlab</h1><p>The dashboard has not been built. Run <code>make run</code>."
            " The API is at <a href='/docs'>/docs</a>.</p>",
            status_code=503,
        )
