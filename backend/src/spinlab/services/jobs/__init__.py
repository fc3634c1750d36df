"""Job use cases: submit, read, list, cancel and resubmit jobs, the registry of every kind, the
figures, reports and replay of finished jobs, and the ``monte-carlo`` kind, which disperses
either model (the coaxial bodies or the satellite)."""
