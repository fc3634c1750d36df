# syntax=docker/dockerfile:1
# Multi-stage build from the same lock files as `make run`: the dashboard is built with Node,
# the backend environment with uv from backend/uv.lock, and the runtime is a slim Python image
# running as an unprivileged user. One image serves the API, the Dask scheduler and the Dask
# workers, so the workers import exactly the spinlab code the API submits.

FROM node:20-bookworm-slim AS frontend
WORKDIR /src/frontend
COPY frontend/package.json frontend/package-lock.json ./
RUN npm ci --no-audit --no-fund
COPY frontend/ ./
RUN npm run build

FROM python:3.11-slim-bookworm AS backend
ENV UV_VERSION=0.13.8 \
    UV_PROJECT_ENVIRONMENT=/opt/spinlab \
    UV_COMPILE_BYTECODE=1 \
    UV_LINK_MODE=copy
RUN pip install --no-cache-dir "uv==${UV_VERSION}"
WORKDIR /src/backend
COPY backend/pyproject.toml backend/uv.lock ./
RUN uv sync --frozen --no-dev --no-install-project
COPY backend/ ./
RUN uv sync --frozen --no-dev --no-editable

FROM python:3.11-slim-bookworm AS runtime
ARG SPINLAB_UID=10001
RUN groupadd --system --gid "${SPINLAB_UID}" spinlab \
    && useradd --system --uid "${SPINLAB_UID}" --gid spinlab --home-dir /app spinlab \
    && mkdir -p /app/var /app/cache \
    && chown -R spinlab:spinlab /app/var /app/cache
COPY --from=backend /opt/spinlab /opt/spinlab
COPY --from=frontend /src/frontend/dist /app/frontend/dist
# numba caches compiled kernels beside the sources when it can; the installed package is
# read-only for the service user, so the cache goes to a writable directory instead.
ENV PATH=/opt/spinlab/bin:$PATH \
    SPINLAB_FRONTEND_DIST=/app/frontend/dist \
    SPINLAB_DATABASE_URL=sqlite:////app/var/spinlab.sqlite3 \
    NUMBA_CACHE_DIR=/app/cache/numba \
    PYTHONUNBUFFERED=1
WORKDIR /app
USER ${SPINLAB_UID}:${SPINLAB_UID}
EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=3s --start-period=20s --retries=3 \
    CMD ["python", "-c", "import urllib.request,sys; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=2).status == 200 else 1)"]
CMD ["spinlab", "serve", "--host", "0.0.0.0", "--port", "8000"]
