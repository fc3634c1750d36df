"""Security headers on the dashboard, the API and the docs; CORS off unless configured."""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from spinlab.api.app import create_app
from spinlab.api.security_headers import API_CSP, DASHBOARD_CSP
from spinlab.settings import Settings

REPO_ROOT = Path(__file__).resolve().parents[3]
BUILT_DASHBOARD = REPO_ROOT / "frontend" / "dist" / "index.html"


def _directives(policy: str) -> dict[str, list[str]]:
    parts = [p.strip().split() for p in policy.split(";") if p.strip()]
    return {p[0]: p[1:] for p in parts}


@pytest.fixture
def dashboard_client(
    settings: Settings, tmp_path: Path, admin_headers: dict[str, str]
) -> Iterator[TestClient]:
    dist = tmp_path / "dist"
    dist.mkdir()
    (dist / "index.html").write_text(
        '<!doctype html><script type="module" src="/assets/app.js"></script>'
    )
    with TestClient(
        create_app(settings.model_copy(update={"frontend_dist": dist})), headers=admin_headers
    ) as c:
        yield c


def test_dashboard_policy_allows_only_own_scripts_and_no_framing(
    dashboard_client: TestClient,
) -> None:
    r = dashboard_client.get("/")
    assert r.status_code == 200
    csp = _directives(r.headers["content-security-policy"])
    assert csp["script-src"] == ["'self'"]  # no inline script, no eval
    assert csp["default-src"] == ["'self'"]
    assert csp["connect-src"] == ["'self'"]
    assert csp["object-src"] == ["'none'"]
    assert csp["frame-ancestors"] == ["'none'"]
    assert r.headers["x-content-type-options"] == "nosniff"
    assert r.headers["x-frame-options"] == "DENY"
    assert r.headers["referrer-policy"] == "no-referrer"


def test_api_answers_are_inert_and_not_cached(client: TestClient) -> None:
    for r in [
        client.get("/api/v1/datasets"),
        client.get("/api/v1/datasets", headers={"Authorization": ""}),
    ]:
        assert r.headers["content-security-policy"] == API_CSP
        assert r.headers["cache-control"] == "no-store"
        assert r.headers["x-content-type-options"] == "nosniff"


def test_docs_page_has_no_inline_script_and_serves_its_assets_locally(client: TestClient) -> None:
    page = client.get("/docs")
    assert page.headers["content-security-policy"] == DASHBOARD_CSP
    scripts = re.findall(r"<script([^>]*)>(.*?)</script>", page.text, flags=re.S)
    assert len(scripts) == 2
    for attributes, body in scripts:
        assert 'src="/docs/' in attributes and body.strip() == ""
    assert "cdn" not in page.text.lower()
    for asset in re.findall(r'(?:src|href)="(/docs/[^"]+)"', page.text):
        r = client.get(asset)
        assert r.status_code == 200, asset
        assert len(r.content) > 100


def test_report_keeps_its_own_policy(client: TestClient) -> None:
    dataset = client.post("/api/v1/datasets/examples/salyut7").json()
    fit = client.post(f"/api/v1/datasets/{dataset['id']}/fits").json()
    r = client.get(f"/api/v1/datasets/{dataset['id']}/fits/{fit['id']}/report.html")
    assert r.status_code == 200
    assert r.headers["content-security-policy"] != API_CSP
    assert r.headers["x-content-type-options"] == "nosniff"


def test_cors_is_off_by_default(client: TestClient) -> None:
    origin = {"Origin": "https://elsewhere.example"}
    r = client.get("/api/v1/datasets", headers=origin)
    assert "access-control-allow-origin" not in r.headers
    preflight = client.options(
        "/api/v1/datasets",
        headers={**origin, "Access-Control-Request-Method": "POST", "Authorization": ""},
    )
    assert "access-control-allow-origin" not in preflight.headers


def test_configured_cors_origin_may_call_with_a_token_and_others_may_not(
    settings: Settings, admin_headers: dict[str, str]
) -> None:
    allowed = "https://ops.example"
    configured = settings.model_copy(update={"cors_allow_origins": [allowed]})
    with TestClient(create_app(configured)) as c:
        preflight = c.options(
            "/api/v1/datasets",
            headers={
                "Origin": allowed,
                "Access-Control-Request-Method": "POST",
                "Access-Control-Request-Headers": "authorization",
            },
        )
        assert preflight.status_code == 200
        assert preflight.headers["access-control-allow-origin"] == allowed
        assert "authorization" in preflight.headers["access-control-allow-headers"].lower()
        r = c.get("/api/v1/datasets", headers={"Origin": allowed, **admin_headers})
        assert r.status_code == 200 and r.headers["access-control-allow-origin"] == allowed
        other = c.get(
            "/api/v1/datasets", headers={"Origin": "https://evil.example", **admin_headers}
        )
        assert "access-control-allow-origin" not in other.headers


def test_cors_origins_are_read_from_a_comma_separated_variable(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setenv("SPINLAB_CORS_ALLOW_ORIGINS", "https://a.example, https://b.example")
    assert Settings().cors_allow_origins == ["https://a.example", "https://b.example"]


@pytest.mark.skipif(not BUILT_DASHBOARD.is_file(), reason="the dashboard has not been built")
def test_built_dashboard_has_no_inline_script() -> None:
    html = BUILT_DASHBOARD.read_text(encoding="utf-8")
    scripts = re.findall(r"<script([^>]*)>(.*?)</script>", html, flags=re.S)
    assert scripts
    for attributes, body in scripts:
        assert "src=" in attributes and body.strip() == ""
    assert not re.search(r"\son[a-z]+\s*=", html)  # no inline event handlers either
