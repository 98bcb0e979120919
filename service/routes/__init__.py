"""The service's routes, one module per tag: health, analysis, jobs."""
