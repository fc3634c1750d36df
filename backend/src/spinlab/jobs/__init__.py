"""Long computations as jobs, split into chunks and run on Dask distributed or a local pool.

* :mod:`~spinlab.jobs.plan`: what a kind hands the runner (chunks and the assembly of a result).
* :mod:`~spinlab.jobs.design_map`, :mod:`~spinlab.jobs.satellite_simulation`,
  :mod:`~spinlab.jobs.monte_carlo`, :mod:`~spinlab.jobs.refit`: the kinds, registered by name
  in :mod:`~spinlab.jobs.kinds`.
* :mod:`~spinlab.jobs.backends`: where chunks run; :mod:`~spinlab.jobs.runner`: the thread that
  drives jobs, stores every chunk, and recovers the jobs of runners that died;
  :mod:`~spinlab.jobs.lifecycle`: its start and stop with the application.
"""
