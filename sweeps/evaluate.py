"""One sweep point: its case simulated and summarised (runs in any worker process)."""

from __future__ import annotations

from threadpoolctl import threadpool_limits

from documents.loading import CaseError, parse_case
from model.analysis import run_simulation
from sweeps.points import point_case


def evaluate(case: dict, inputs: dict[str, float]) -> dict:
    """The summary of one point: contact and vibration severity and bit side force (N),
    per-span contact, bit force, the
    checked natural frequencies (Hz) and the binding resonance margin; an invalid point
    (e.g. a WOB that buckles) says why.

    One BLAS thread, so a point gives the same numbers in every process and executor; the
    built model is the process's cached one (model/build.py): built once per worker. The
    simulation is the summary one (no spectra, report series or mode shapes).
    """
    with threadpool_limits(limits=1):
        try:
            case_model = parse_case(point_case(case, inputs))
            result, _ = run_simulation(case_model, detail=False)
        except CaseError as exc:
            return {"inputs": inputs, "success": False, "status": "invalid", "error": str(exc)}
    modes = case_model.resonance.modes
    binding = result.resonance.binding
    frequencies = result.natural_frequencies_hz
    return {
        "inputs": inputs,
        "success": result.success,
        "status": result.status,
        "error": None if result.success else result.message,
        "contact_severity_n": result.contact_severity_n,
        "vibration_severity_n": result.vibration_severity_n,
        "bit_side_force_n": result.static.supports[0].side_force_n,
        "contact": [
            {
                "span": c.span,
                "mean_force_n": c.mean_force_n,
                "static_force_n": c.static_force_n,
                "vibration_severity_n": c.vibration_severity_n,
                "peak_force_n": c.peak_force_n,
                "contact_time_fraction": c.contact_time_fraction,
            }
            for c in result.contact
        ],
        "bit_force": None if result.bit_force is None else result.bit_force.to_dict(),
        "natural_frequencies_hz": {  # the modes the resonance check covers
            "axial": frequencies.axial[:modes],
            "lateral": frequencies.lateral_per_mode[:modes],
        },
        "resonance_satisfied": result.resonance.satisfied,
        "binding_margin": None if binding is None else binding.to_dict(),
        "build_s": result.stats["build_s"],
    }
