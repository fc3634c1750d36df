"""The event stream takes the token in the ``access_token`` query parameter (a browser's
``EventSource`` cannot send headers); no other route does. Against a live server, since the
stream never ends."""

from __future__ import annotations

import httpx

from live_servers import ADMIN_TOKEN

AUTH = {"Authorization": f"Bearer {ADMIN_TOKEN}"}


def _viewer(live_api: str) -> str:
    r = httpx.post(f"{live_api}/api/v1/tokens", json={"name": "sse-query", "role": "viewer"},
                   headers=AUTH, timeout=30)  # fmt: skip
    assert r.status_code == 201, r.text
    token: str = r.json()["token"]
    return token


def test_the_event_stream_accepts_a_viewer_token_in_the_query(live_api: str) -> None:
    token = _viewer(live_api)
    url = f"{live_api}/api/v1/events"
    with httpx.stream("GET", url, params={"access_token": token}, timeout=30) as r:
        assert r.status_code == 200
        assert r.headers["content-type"].startswith("text/event-stream")
        first = next(r.iter_lines())
        assert first == "retry: 1000"
    refused = httpx.get(url, params={"access_token": "not-a-token"}, timeout=30)
    assert refused.status_code == 401
    assert refused.headers["content-type"].startswith("application/problem+json")
    assert httpx.get(url, timeout=30).status_code == 401


def test_no_other_route_accepts_a_token_in_the_query(live_api: str) -> None:
    token = _viewer(live_api)
    r = httpx.get(f"{live_api}/api/v1/datasets", params={"access_token": token}, timeout=30)
    assert r.status_code == 401
    assert "Authorization: Bearer" in r.json()["detail"]
