"""Map every error to an ``application/problem+json`` answer (RFC 9457).

Domain exceptions (``spinlab.errors``) carry their status and the place of the problem
(``line``, ``column``, ``field``, ``limit``); request-validation errors name the field; anything
unexpected becomes a bare 500 without a stack trace (and is logged).
"""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from spinlab.errors import SpinlabError
from spinlab.schemas.orientation import DAMPER_TAGS

PROBLEM_JSON = "application/problem+json"
_log = logging.getLogger("spinlab.api")


def problem(status: int, title: str, detail: str, type_slug: str, **extra: Any) -> JSONResponse:
    body: dict[str, Any] = {
        "type": f"https://spinlab.dev/problems/{type_slug}",
        "title": title,
        "status": status,
        "detail": detail,
    }
    body.update({k: v for k, v in extra.items() if v is not None})
    return JSONResponse(jsonable_encoder(body), status_code=status, media_type=PROBLEM_JSON)


def _field_of(loc: tuple[Any, ...] | list[Any]) -> str:
    parts = [
        str(p) for p in loc if p not in ("body", "query", "path", "form") and p not in DAMPER_TAGS
    ]
    out = ""
    for p in parts:
        out += f"[{p}]" if p.isdigit() else (f".{p}" if out else p)
    return out


async def _spinlab_error(_request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, SpinlabError)
    response = problem(exc.status, exc.title, exc.detail, exc.type_slug, **exc.extra)
    if exc.status in (429, 503):  # every 429 and 503 of the service is worth retrying
        response.headers["Retry-After"] = str(exc.extra.get("retry_after_s", 2))
    return response


async def _validation_error(_request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, RequestValidationError)
    errors = [
        {"field": _field_of(e.get("loc", ())), "message": e.get("msg", ""), "type": e.get("type")}
        for e in exc.errors()
    ]
    first = errors[0] if errors else {"field": "", "message": "invalid request"}
    detail = f"{first['field'] or 'request'}: {first['message']}"
    return problem(
        422, "Invalid request", detail, "invalid-request", field=first["field"], errors=errors
    )


async def _http_error(_request: Request, exc: Exception) -> JSONResponse:
    assert isinstance(exc, StarletteHTTPException)
    titles = {404: "Not found", 405: "Method not allowed", 413: "Request too large"}
    title = titles.get(exc.status_code, "HTTP error")
    detail = exc.detail if isinstance(exc.detail, str) else title
    response = problem(exc.status_code, title, detail, title.lower().replace(" ", "-"))
    if exc.headers:
        response.headers.update(exc.headers)
    return response


async def _unexpected_error(request: Request, exc: Exception) -> JSONResponse:
    _log.exception("unhandled error on %s %s", request.method, request.url.path, exc_info=exc)
    return problem(
        500, "Internal error", "The server failed to process the request.", "internal-error"
    )


def install_problem_handlers(app: FastAPI) -> None:
    app.add_exception_handler(SpinlabError, _spinlab_error)
    app.add_exception_handler(RequestValidationError, _validation_error)
    app.add_exception_handler(StarletteHTTPException, _http_error)
    app.add_exception_handler(Exception, _unexpected_error)


def problem_responses(status: int, description: str) -> dict[int | str, dict[str, Any]]:
    """The ``responses`` entry of a route that may answer ``status`` as problem+json."""
    schema = {"$ref": "#/components/schemas/Problem"}
    return {status: {"description": description, "content": {PROBLEM_JSON: {"schema": schema}}}}


PROBLEM_RESPONSES = problem_responses(
    422, "Invalid input (problem+json naming the field, line or limit)"
)
#: A stored fit named in the body that does not exist.
FIT_NOT_FOUND = problem_responses(404, "No stored fit of that dataset_id and fit_id")
#: The figures and the report of a job exist once it has succeeded.
NOT_SUCCEEDED_RESPONSES = problem_responses(
    409, "The job has not succeeded (queued, running, failed or cancelled)"
)
