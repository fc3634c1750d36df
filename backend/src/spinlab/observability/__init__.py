"""Operations: structured JSON logs with a request id, and Prometheus metrics.

The JSON log format (:mod:`~spinlab.observability.json_logs`) and the registry of metrics
(:mod:`~spinlab.observability.metrics`) are here; the HTTP side that fills them for every
request, and serves ``/metrics``, is :mod:`spinlab.api.request_middleware`.
"""

from __future__ import annotations

from spinlab.observability.json_logs import configure_logging, request_id_var
from spinlab.observability.metrics import Metrics

__all__ = ["Metrics", "configure_logging", "request_id_var"]
