"""Spin-decay use cases: datasets and their appends, fits of (4.2), comparisons, reports,
re-spin planning, watches, and the ``refit`` and ``watch-refit`` job kinds."""
