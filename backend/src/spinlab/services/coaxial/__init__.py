"""Coaxial-bodies use cases: one simulation, the Fig. 3 design map and the Fig. 4 curves, where
the approximations hold, the preset, reports, and the ``design-map`` job kind."""
