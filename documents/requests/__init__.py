"""The request documents of the jobs: a sweep and an optimization."""
