"""Orientation-regime use cases: the conical precession and its resonances, the applicability
domain, the averaged decay laws, the full equations of motion, the external moments of §4,
damper identification, the preset, reports, and the ``satellite-simulation`` job kind."""
