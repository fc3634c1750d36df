"""The interactive API documentation at ``/docs``, served without a CDN and without inline
script, so it works offline and under the same Content-Security-Policy as the dashboard.

The Swagger UI files come from the ``fastapi-offline`` package (``/docs/assets/...``); the
page's only script besides the bundle is ``/docs/swagger-init.js`` below, which reads the
OpenAPI URL from a data attribute. "Authorize" in the page takes an API token.
"""

from __future__ import annotations

import html
from importlib import resources
from pathlib import Path

from fastapi import FastAPI
from fastapi.responses import HTMLResponse, Response
from fastapi.staticfiles import StaticFiles

DOCS_PATH = "/docs"
ASSETS_PATH = f"{DOCS_PATH}/assets"
INIT_PATH = f"{DOCS_PATH}/swagger-init.js"

_INIT_JS = """\
"use strict";
window.addEventListener("DOMContentLoaded", function () {
  var root = document.getElementById("swagger-ui");
  window.ui = SwaggerUIBundle({
    url: root.getAttribute("data-openapi-url"),
    dom_id: "#swagger-ui",
    layout: "BaseLayout",
    deepLinking: true,
    showExtensions: true,
    showCommonExtensions: true,
    validatorUrl: null,
    persistAuthorization: false,
    presets: [SwaggerUIBundle.presets.apis, SwaggerUIBundle.SwaggerUIStandalonePreset],
  });
});
"""


def swagger_assets() -> Path:
    """The directory of the packaged Swagger UI bundle, stylesheet and favicon."""
    return Path(str(resources.files("fastapi_offline") / "static"))


def _page(title: str, openapi_url: str) -> str:
    return f"""<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(title)}</title>
<link rel="icon" href="{ASSETS_PATH}/favicon.png">
<link rel="stylesheet" href="{ASSETS_PATH}/swagger-ui.css">
</head>
<body>
<div id="swagger-ui" data-openapi-url="{html.escape(openapi_url)}"></div>
<script src="{ASSETS_PATH}/swagger-ui-bundle.js"></script>
<script src="{INIT_PATH}"></script>
</body>
</html>
"""


def install_docs(app: FastAPI, openapi_url: str) -> None:
    """Serve Swagger UI at ``/docs``; create the app with ``docs_url=None``."""
    page = _page(f"{app.title} API", openapi_url)
    app.mount(ASSETS_PATH, StaticFiles(directory=swagger_assets()), name="docs-assets")

    @app.get(DOCS_PATH, include_in_schema=False)
    def swagger_page() -> HTMLResponse:
        return HTMLResponse(page)

    @app.get(INIT_PATH, include_in_schema=False)
    def swagger_init() -> Response:
        return Response(_INIT_JS, media_type="text/javascript")
