"""Damper identification (``POST /api/v1/orientation/identify``)."""

from __future__ import annotations

from typing import Any

from spinlab.schemas.identification import IdentifyRequest
from spinlab.services.orientation import damper_identification
from spinlab.tasks.answers import json_bytes


def identify(request: IdentifyRequest, fit: dict[str, Any] | None) -> bytes:
    return json_bytes(damper_identification.identify(request, fit))
