"""The optimize request of the optimizer tests: a case, the variables and the sections."""

from __future__ import annotations


def request(case: dict, variables: dict, **sections) -> dict:
    return {"case": case, "variables": variables, **sections}
