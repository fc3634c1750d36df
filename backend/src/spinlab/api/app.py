"""The FastAPI application: API routers under ``/api/v1``, the built dashboard at ``/``."""

from __future__ import annotations

from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles

from spinlab import __version__
from spinlab.api.problems import install_problem_handlers
from spinlab.api.routers import datasets, fits, health, reports
from spinlab.settings import Settings, get_settings
from spinlab.storage.database import make_engine, make_session_factory, migrate

API_PREFIX = "/api/v1"

DESCRIPTION = """
Spin-decay fitting and attitude-dynamics simulation for spacecraft mission analysts.

Units are in every field name: rates in deg/s (`omega1_deg_s`), times in days (`tau_days`)
unless a field says otherwise. Errors are `application/problem+json` objects with `title`,
`detail` and, where it applies, the `field`, `line`, `column` or `limit` concerned.
"""


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or get_settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        engine = make_engine(settings.database_url)
        migrate(engine)
        app.state.engine = engine
        app.state.session_factory = make_session_factory(engine)
        try:
            yield
        finally:
            engine.dispose()

    app = FastAPI(
        title="Spinlab",
        version=__version__,
        description=DESCRIPTION,
        lifespan=lifespan,
        openapi_url=f"{API_PREFIX}/openapi.json",
        docs_url="/docs",
        redoc_url=None,
    )
    app.dependency_overrides[get_settings] = lambda: settings
    install_problem_handlers(app)
    app.include_router(health.router)
    app.include_router(datasets.router, prefix=API_PREFIX)
    app.include_router(fits.router, prefix=API_PREFIX)
    app.include_router(reports.router, prefix=API_PREFIX)
    _mount_frontend(app, settings)
    return app


def _mount_frontend(app: FastAPI, settings: Settings) -> None:
    dist = settings.frontend_dist
    if (dist / "index.html").is_file():
        app.mount("/", StaticFiles(directory=dist, html=True), name="dashboard")
        return

    @app.get("/", include_in_schema=False)
    def dashboard_missing() -> HTMLResponse:
        return HTMLResponse(
            "<h1>Spinlab</h1><p>The dashboard has not been built. Run <code>make run</code>."
            " The API is at <a href='/docs'>/docs</a>.</p>",
            status_code=503,
        )
