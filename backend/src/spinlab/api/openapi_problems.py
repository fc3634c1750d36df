"""Make the OpenAPI document tell the truth about error answers.

Every error is ``application/problem+json`` (see :mod:`spinlab.api.problems`), but FastAPI
documents its own ``HTTPValidationError`` as ``application/json`` for 422. This rewrites the
generated document once: a ``Problem`` schema in the components, 422 as problem+json, and
the statuses every guarded route can answer — 401 and 403 (token and role), 404 (a path
parameter naming nothing), 400 and 413 (a request body that cannot be parsed, or is over
its bound), and the retryable 503 (see :mod:`spinlab.api.request_limits`). Statuses a route
documents itself are kept.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fastapi import FastAPI

from spinlab.api.problems import PROBLEM_JSON
from spinlab.schemas.common import Problem

_PROBLEM_REF = {"$ref": "#/components/schemas/Problem"}
_FASTAPI_VALIDATION = "#/components/schemas/HTTPValidationError"
_METHODS = ("get", "put", "post", "delete", "patch", "head", "options")

_DESCRIPTIONS = {
    "400": "The request body cannot be read as its declared content type",
    "401": "Missing, unknown or revoked API token",
    "403": "The token's role may not do this",
    "404": "No such object",
    "413": "The request body is over its size limit (the limit is named)",
    "422": "Invalid input (problem+json naming the field, line, column or limit)",
    "503": "Retry after the Retry-After seconds: too many changes or computations at once, "
    "or the database is unavailable",
}


def _problem_response(status: str) -> dict[str, Any]:
    return {
        "description": _DESCRIPTIONS[status],
        "content": {PROBLEM_JSON: {"schema": _PROBLEM_REF}},
    }


def _is_fastapi_validation(response: dict[str, Any]) -> bool:
    schema = response.get("content", {}).get("application/json", {}).get("schema", {})
    return bool(schema.get("$ref") == _FASTAPI_VALIDATION)


def document_problems(schema: dict[str, Any], api_prefix: str) -> dict[str, Any]:
    """Rewrite ``schema`` in place (idempotent) and return it."""
    components = schema.setdefault("components", {}).setdefault("schemas", {})
    components["Problem"] = Problem.model_json_schema(ref_template="#/components/schemas/{model}")
    for path, item in schema.get("paths", {}).items():
        if not path.startswith(api_prefix):
            continue
        for method in _METHODS:
            operation = item.get(method)
            if operation is None:
                continue
            responses: dict[str, Any] = operation.setdefault("responses", {})
            wanted = ["422"] if (operation.get("parameters") or "requestBody" in operation) else []
            if operation.get("security"):
                wanted += ["401", "403"]
            if any(p.get("in") == "path" for p in operation.get("parameters", [])):
                wanted.append("404")
            if "requestBody" in operation:
                wanted += ["400", "413"]
            wanted.append("503")
            for status in wanted:
                current = responses.get(status)
                if current is None or _is_fastapi_validation(current):
                    responses[status] = _problem_response(status)
    text = repr(schema.get("paths", {}))
    if f"{_FASTAPI_VALIDATION}'" not in text:
        components.pop("HTTPValidationError", None)
        if "#/components/schemas/ValidationError'" not in text:
            components.pop("ValidationError", None)
    return schema


def install_problem_openapi(app: FastAPI, api_prefix: str) -> None:
    """Post-process the app's generated OpenAPI document with :func:`document_problems`."""
    generate: Callable[[], dict[str, Any]] = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            app.openapi_schema = document_problems(generate(), api_prefix)
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
