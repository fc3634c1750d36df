"""Operations: structured JSON logs with a request id, and Prometheus metrics.

:func:`install_observability` wires both into an application: the request middleware
(:mod:`~spinlab.observability.request_middleware`), the ``/metrics`` route
(:mod:`~spinlab.observability.metrics`) and the JSON log format
(:mod:`~spinlab.observability.json_logs`).
"""

from __future__ import annotations

from spinlab.observability.json_logs import configure_logging, request_id_var
from spinlab.observability.metrics import Metrics
from spinlab.observability.request_middleware import install_observability

__all__ = ["Metrics", "configure_logging", "install_observability", "request_id_var"]
