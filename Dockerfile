# syntax=docker/dockerfile:1
# Multi-stage build from the same lock files as `make run`.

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
RUN groupadd --system spinlab && useradd --system --gid spinlab --home-dir /app spinlab \
    && mkdir -p /app/var && chown spinlab:spinlab /app/var
COPY --from=backend /opt/spinlab /opt/spinlab
COPY --from=frontend /src/frontend/dist /app/frontend/dist
ENV PATH=/opt/spinlab/bin:$PATH \
    SPINLAB_FRONTEND_DIST=/app/frontend/dist \
    SPINLAB_DATABASE_URL=sqlite:////app/var/spinlab.sqlite3 \
    PYTHONUNBUFFERED=1
WORKDIR /app
USER spinlab
EXPOSE 8000
HEALTHCHECK --interval=15s --timeout=3s --start-period=20s --retries=3 \
    CMD ["python", "-c", "import urllib.request,sys; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=2).status == 200 else 1)"]
CMD ["spinlab", "serve", "--host", "0.0.0.0", "--port", "8000"]
