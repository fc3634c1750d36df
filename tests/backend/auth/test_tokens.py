"""Token values, their hashes, roles and tokens taken from configuration."""

from __future__ import annotations

import hashlib

import pytest

from spinlab.auth.tokens import Role, check_configured_token, generate_token, hash_token


def test_generated_tokens_are_long_random_and_url_safe() -> None:
    tokens = {generate_token() for _ in range(200)}
    assert len(tokens) == 200
    for token in tokens:
        assert len(token) == 43  # 32 random bytes in base64url without padding
        assert set(token) <= set("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_")


def test_hash_is_the_hex_sha256_of_the_token() -> None:
    token = generate_token()
    assert hash_token(token) == hashlib.sha256(token.encode()).hexdigest()
    assert hash_token(token) != hash_token(token + "x")


def test_roles_include_the_weaker_ones_only() -> None:
    assert Role.admin.includes(Role.analyst) and Role.admin.includes(Role.viewer)
    assert Role.analyst.includes(Role.viewer) and not Role.analyst.includes(Role.admin)
    assert not Role.viewer.includes(Role.analyst)
    assert all(role.includes(role) for role in Role)


@pytest.mark.parametrize("weak", ["", "short", "x" * 31, "a" * 20 + " " + "b" * 20, "é\n" * 20])
def test_configured_token_that_is_weak_or_has_spaces_is_refused(weak: str) -> None:
    with pytest.raises(ValueError, match="token"):
        check_configured_token(weak)


def test_configured_token_is_stripped_of_a_trailing_newline() -> None:
    token = generate_token()
    assert check_configured_token(token + "\n") == token
