"""Built-in example datasets: published measurements the service can load and fit as they stand."""
