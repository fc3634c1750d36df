"""Every kind of job of the service, registered in the runner's registry.

Each kind lives with the use cases of its domain: the coaxial design map
(:mod:`~spinlab.services.coaxial.design_map_job`), the satellite simulation
(:mod:`~spinlab.services.orientation.satellite_simulation_job`), the refit of a dataset's
intervals (:mod:`~spinlab.services.spin_decay.refit_job`) and the refit of a watched dataset's
current interval (:mod:`~spinlab.services.spin_decay.watch_refit_job`, queued by an append, not
by clients); the Monte Carlo dispersion study of either model
(:mod:`~spinlab.services.jobs.monte_carlo_job`) lives here, with the jobs. Importing this
module imports them, and each registers its kind in :data:`spinlab.jobs.registry.JOB_KINDS` as
it is imported; a new kind is one module beside its domain's use cases (ending with
``KIND = JOB_KINDS.register(JobKind(...))``) and its import here.
"""

from __future__ import annotations

from spinlab.jobs.registry import JOB_KINDS, JobKinds

# Each module registers its kind when it is imported: importing them here is what fills the
# registry, and GET /jobs/kinds lists the kinds in the order they registered.
from spinlab.services.coaxial import design_map_job
from spinlab.services.jobs import monte_carlo_job
from spinlab.services.orientation import satellite_simulation_job
from spinlab.services.spin_decay import refit_job, watch_refit_job

#: The modules whose kinds are the service's, as registered.
KIND_MODULES = (design_map_job, satellite_simulation_job, monte_carlo_job, refit_job,
                watch_refit_job)  # fmt: skip


def job_kinds() -> JobKinds:
    """The registry with every kind of the service registered."""
    return JOB_KINDS
