"""One sweep point: its case simulated and summarised (runs in any worker process)."""

from __future__ import annotations

from threadpoolctl import threadpool_limits

from model.analysis import run_simulation
from model.schema import CaseError, parse_case
from sweeps.points import point_case


def evaluate(case: dict, inputs: dict[str, float]) -> dict:
    """The summary of one point: contact severity (N), per-span contact, bit force, the
    checked natural frequencies (Hz) and the binding resonance margin; an invalid point
    (e.g. a WOB that buckles) says why.

    One BLAS thread, so a point gives the same numbers in every process and executor; the
    built model is the process's cached one (model/build.py): built once per worker.
    """
    with threadpool_limits(limits=1):
        try:
            result, _ = run_simulation(parse_case(point_case(case, inputs)))
        except CaseError as exc:
            return {"inputs": inputs, "success": False, "status": "invalid", "error": str(exc)}
    doc = result.to_dict()
    modes = doc["input"]["resonance"]["modes"]
    frequencies = doc["natural_frequencies_hz"]
    return {
        "inputs": inputs,
        "success": doc["success"],
        "status": doc["status"],
        "error": None if doc["success"] else doc["message"],
        "contact_severity_n": doc["contact_severity_n"],
        "contact": [
            {
                "span": c["span"],
                "mean_force_n": c["mean_force_n"],
                "peak_force_n": c["peak_force_n"],
                "contact_time_fraction": c["contact_time_fraction"],
            }
            for c in doc["contact"]
        ],
        "bit_force": doc["bit_force"],
        "natural_frequencies_hz": {  # the modes the resonance check covers
            "axial": frequencies["axial"][:modes],
            "lateral": frequencies["lateral"][0::2][:modes],  # listed once per plane
        },
        "resonance_satisfied": doc["resonance"]["satisfied"],
        "binding_margin": doc["resonance"]["binding"],
        "build_s": doc["stats"]["build_s"],
    }
