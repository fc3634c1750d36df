"""No stack trace or internal detail in any answer."""

from __future__ import annotations

from fastapi.testclient import TestClient


def test_unexpected_error_is_a_bare_problem_without_trace(client: TestClient) -> None:
    def explode() -> None:
        raise RuntimeError("secret detail in /srv/spinlab/internal.py line 42")

    client.app.add_api_route("/api/v1/explode", explode, methods=["GET"])  # type: ignore[attr-defined]
    r = client.get("/api/v1/explode")
    assert r.status_code == 500
    assert r.headers["content-type"].startswith("application/problem+json")
    assert r.json()["detail"] == "The server failed to process the request."
    for leaked in ("Traceback", "secret", "internal.py", "RuntimeError"):
        assert leaked not in r.text


def test_malformed_bodies_get_problems_without_trace(client: TestClient) -> None:
    answers = [
        client.post(
            "/api/v1/fits/spin-decay",
            content=b'{"intervals": [',
            headers={"Content-Type": "application/json"},
        ),
        client.post(
            "/api/v1/datasets",
            content=b"--b\r\nnot a part",
            headers={"Content-Type": "multipart/form-data; boundary=b"},
        ),
        client.post(
            "/api/v1/datasets", files={"file": ("x.csv", b"\xff\xfe\x00garbage", "text/csv")}
        ),
    ]
    for r in answers:
        assert 400 <= r.status_code < 500, r.text
        assert r.headers["content-type"].startswith("application/problem+json")
        assert "Traceback" not in r.text and 'File "' not in r.text
