# Spinlab: one command to run, one to test. See README.md.
SHELL := /bin/bash
.DEFAULT_GOAL := help

PORT ?= 8000
HOST ?= 127.0.0.1
UV_VERSION := 0.13.8
PYTHON ?= python3

TOOLS := .tools
UV := $(TOOLS)/bin/uv
VENV := backend/.venv
PY := $(VENV)/bin/python
STAMPS := .make-stamps
FRONTEND_SOURCES := $(shell find frontend/src frontend/public frontend/index.html frontend/package.json frontend/vite.config.ts frontend/tsconfig*.json -type f 2>/dev/null)

export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD := 1

.PHONY: help run serve deps backend-deps frontend-deps frontend-build test lint typecheck \
	pytest frontend-test api-types check-api-types bench clean

help:
	@echo "make run    - install, build and serve the dashboard on http://$(HOST):$(PORT)"
	@echo "make test   - lint, type-check and run every test (unit, API, storage, browser)"
	@echo "make lint   - ruff and the import contract"
	@echo "make bench  - benchmarks (figures quoted in README.md)"

# --- installation (each step re-runs only when its lock file changed) -----------------
$(UV):
	$(PYTHON) -m venv $(TOOLS)
	$(TOOLS)/bin/pip install --quiet --disable-pip-version-check uv==$(UV_VERSION)

$(STAMPS)/backend: backend/uv.lock backend/pyproject.toml | $(UV)
	$(UV) sync --frozen --project backend
	@mkdir -p $(STAMPS) && touch $@

$(STAMPS)/frontend: frontend/package-lock.json frontend/package.json
	cd frontend && npm ci --no-audit --no-fund
	@mkdir -p $(STAMPS) && touch $@

frontend/dist/index.html: $(STAMPS)/frontend $(FRONTEND_SOURCES)
	cd frontend && npm run build

backend-deps: $(STAMPS)/backend
frontend-deps: $(STAMPS)/frontend
frontend-build: frontend/dist/index.html
deps: backend-deps frontend-deps

# --- run ------------------------------------------------------------------------------
run: backend-deps frontend-build
	$(PY) -m spinlab.cli serve --host $(HOST) --port $(PORT)

# --- API types for the frontend, generated from the OpenAPI schema ----------------------
api-types: backend-deps frontend-deps
	$(PY) -m spinlab.api.openapi_export frontend/openapi.json
	cd frontend && npm run gen:api

check-api-types: backend-deps frontend-deps
	$(PY) -m spinlab.api.openapi_export --check frontend/openapi.json
	cd frontend && npm run check:api

# --- checks ---------------------------------------------------------------------------
lint: backend-deps
	$(VENV)/bin/ruff check backend/src tests bench
	$(VENV)/bin/ruff format --check backend/src tests bench
	cd backend && .venv/bin/lint-imports

typecheck: backend-deps frontend-deps
	cd backend && .venv/bin/mypy
	cd frontend && npm run typecheck

# The suite runs on PYTEST_WORKERS processes (most tests wait on servers, browsers and
# databases rather than compute); the few that measure latency or elapsed time run after it,
# alone, so that no other test's load is in their numbers.
PYTEST_WORKERS ?= 3
# Exit code 5 is "no test selected": PYTEST_ARGS may pick tests of one phase only.
pytest: backend-deps frontend-build
	cd backend && { .venv/bin/pytest -n $(PYTEST_WORKERS) --dist loadfile -m "not serial" \
	  $(PYTEST_ARGS) || [ $$? = 5 ]; }
	cd backend && { .venv/bin/pytest -m serial $(PYTEST_ARGS) || [ $$? = 5 ]; }

frontend-test: frontend-deps
	cd frontend && npm run format:check
	cd frontend && npm run lint
	cd frontend && npm test

test: lint typecheck check-api-types frontend-test pytest

bench: backend-deps
	$(PY) bench/run_all.py

clean:
	rm -rf $(STAMPS) frontend/dist artifacts
