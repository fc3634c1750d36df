"""Use cases, one package per domain: :mod:`~spinlab.services.spin_decay`,
:mod:`~spinlab.services.orientation` and :mod:`~spinlab.services.coaxial` (which import nothing
from each other), :mod:`~spinlab.services.jobs` above them, and replay, stored analyses and
tokens on top."""
