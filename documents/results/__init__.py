"""Typed result documents: every result that leaves a process, each with its `kind`."""
