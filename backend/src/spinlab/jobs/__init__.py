"""Long computations as jobs, split into chunks and run on Dask distributed or a local pool.

This is machinery only; it knows no kind of job.

* :mod:`~spinlab.jobs.plan`: what a kind hands the runner (chunks and the assembly of a result).
* :mod:`~spinlab.jobs.registry`: the kinds a runner knows, by name. The kinds themselves live
  with their domains' use cases and are registered by :mod:`spinlab.services.jobs.kinds`.
* :mod:`~spinlab.jobs.validation`: a kind's parameters checked into errors naming the field.
* :mod:`~spinlab.jobs.backends`: where chunks run; :mod:`~spinlab.jobs.runner`: the thread that
  drives jobs, stores every chunk, and recovers the jobs of runners that died;
  :mod:`~spinlab.jobs.lifecycle`: its start and stop with the application.
"""
