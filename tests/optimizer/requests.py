"""Small optimize requests for tests: short simulations of the shared case."""

from __future__ import annotations

import json

from model.examples import CASES_DIR

REFERENCE = CASES_DIR / "vertical-12in-vard.json"


def short_case(duration_s: float = 2.0, eccentricity_m: float | None = None, **sim) -> dict:
    doc = json.loads(REFERENCE.read_text())
    doc["simulation"].update(duration_s=duration_s, axial_modes=6, lateral_modes=6, **sim)
    if eccentricity_m is not None:
        for comp in doc["string"]:
            if comp["kind"] == "collar":
                comp["mass_eccentricity_m"] = eccentricity_m
    return doc


def request(case: dict, variables: dict, **sections) -> dict:
    return {"case": case, "variables": variables, **sections}
