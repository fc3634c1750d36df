"""Type ``JobOut.result`` in the OpenAPI document with the union of the kinds' results.

The job routes send a stored result as it is (see :mod:`spinlab.schemas.job_results` for
why it is not validated again on the way out), so ``JobOut`` declares it as a plain object;
this documents the truth for clients and for the dashboard's generated types: one schema per
kind in the components, a ``oneOf`` with ``kind`` as its discriminator, or null.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fastapi import FastAPI

from spinlab.schemas.job_results import JOB_RESULT

_REF = "#/components/schemas/{model}"
# Keys that annotate a schema without changing what it admits: FastAPI and pydantic's own
# generator differ on them for one model (a default of None, a docstring).
_ANNOTATIONS = frozenset({"description", "default", "title", "examples"})


def _shape(schema: Any) -> Any:
    if isinstance(schema, dict):
        return {k: _shape(v) for k, v in schema.items() if k not in _ANNOTATIONS}
    if isinstance(schema, list):
        return [_shape(v) for v in schema]
    return schema


def document_job_results(doc: dict[str, Any]) -> dict[str, Any]:
    """``doc`` with the result schemas in its components and ``JobOut.result`` typed by them."""
    union = JOB_RESULT.json_schema(mode="serialization", ref_template=_REF)
    components: dict[str, Any] = doc.setdefault("components", {}).setdefault("schemas", {})
    for name, schema in union.pop("$defs").items():
        known = components.setdefault(name, schema)
        if _shape(known) != _shape(schema):
            # Two models of one name would make the refs ambiguous: a programming error.
            raise RuntimeError(f"OpenAPI component {name!r} differs from the job result's")
    result = components["JobOut"]["properties"]["result"]
    components["JobOut"]["properties"]["result"] = {
        "anyOf": [union, {"type": "null"}],
        "title": result.get("title", "Result"),
        "description": result.get("description", ""),
    }
    return doc


def install_job_result_openapi(app: FastAPI) -> None:
    """Post-process the app's generated OpenAPI document with :func:`document_job_results`."""
    generate: Callable[[], dict[str, Any]] = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            app.openapi_schema = document_job_results(generate())
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
