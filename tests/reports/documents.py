"""Result documents for the report tests, from real short simulations of the shared case.

A simulation result, a design of it simulated the same way, an optimization-shaped
document assembled from the two, a failed simulation (IDAS stopped by its step limit), and
the shared case in a hole inclined 30 degrees.
Each is the JSON round trip of the result, as `bha simulate` / `bha optimize` write it.
"""

from __future__ import annotations

import json

import pytest

from documents.loading import parse_case
from documents.results.documents import read_result
from model.analysis import run_simulation
from model.examples import example_case
from reports import ReportError, render_html
from reports.source import Source, source_of

SHORT = {"duration_s": 1.0, "axial_modes": 6, "lateral_modes": 6}
MOVE_M = 3.0  # the optimized design moves stabilizer 1 up by this much
STIFFNESS_N_M, VARD_HZ = 3.0e6, 18.0
INCLINATION_DEG = 30.0  # MODEL.md 'Directional wells': the bit side force is about -3.5 kN


def _json(doc: dict) -> dict:
    return json.loads(json.dumps(doc))


def report_error(doc: dict) -> str:
    """The message of the ReportError that rendering ``doc`` raises (the test fails without
    one)."""
    with pytest.raises(ReportError) as caught:
        render_html(doc)
    return str(caught.value)


def short_case_doc(**simulation) -> dict:
    """The shared case as a document, simulated briefly (1 s, 6 + 6 modes)."""
    doc = example_case().model_dump(mode="json")
    doc["simulation"].update(SHORT, **simulation)
    return doc


def inclined_case_doc(degrees: float = INCLINATION_DEG) -> dict:
    """The shared case, simulated briefly, in a hole inclined `degrees` from vertical."""
    doc = short_case_doc()
    doc["wellbore"]["inclination_deg"] = degrees
    return doc


def simulate(doc: dict) -> dict:
    result, _ = run_simulation(parse_case(doc))
    return _json(result.to_dict())


def design_case_doc(doc: dict) -> dict:
    """The case with the test's design: softer shock sub, slower VARD, stabilizer 1 moved up."""
    doc = json.loads(json.dumps(doc))
    string = doc["string"]
    stabilizers = [i for i, c in enumerate(string) if c["kind"] == "stabilizer"]
    i = stabilizers[1]
    string[i - 1]["length_m"] += MOVE_M  # the collar below lengthens, the one above shortens
    string[i + 1]["length_m"] -= MOVE_M
    for comp in string:
        if comp["kind"] == "shock_sub":
            comp["axial_stiffness_n_m"] = STIFFNESS_N_M
        if comp["kind"] == "vard_tool":
            comp["frequency_hz"] = VARD_HZ
    return doc


def stabilizer_centre_m(doc: dict, index: int) -> float:
    bottom, found = 0.0, -1
    for comp in doc["string"]:
        found += comp["kind"] == "stabilizer"
        if comp["kind"] == "stabilizer" and found == index:
            return bottom + comp["length_m"] / 2
        bottom += comp["length_m"]
    raise ValueError(index)


def _design(case: dict) -> dict:
    shock = next(c for c in case["string"] if c["kind"] == "shock_sub")
    vard = next(c for c in case["string"] if c["kind"] == "vard_tool")
    return {
        "shock_sub_stiffness_n_m": shock["axial_stiffness_n_m"],
        "vard_frequency_hz": vard["frequency_hz"],
        "stabilizer_positions_m": [{"stabilizer": 1, "position_m": stabilizer_centre_m(case, 1)}],
    }


def optimization_doc(baseline: dict, optimized: dict | None) -> dict:
    """An optimization result (documents/results/optimization.py) around two simulations."""
    base_case = baseline["input"]
    case = optimized["input"] if optimized else design_case_doc(base_case)
    margins = (optimized or baseline)["resonance"]["margins"]
    severity = optimized["contact_severity_n"] if optimized else None
    return {
        "kind": "optimization",
        "success": optimized is not None,
        "status": "optimal" if optimized else "infeasible",
        "message": "the best of 2 fully simulated designs, a local minimum of the surrogate"
        if optimized
        else "no design in the box meets the constraints",
        "objective": {
            "quantity": "contact_severity_n",
            "statistic": "nominal",
            "minimised": "Gaussian-process mean of the full-simulation contact severity",
            "surrogate_n": severity,
            "full_simulation_n": severity,
            "surrogate_minimum": None,
        },
        "ipopt_status": "Solve_Succeeded",
        "iterations": 7,
        "wall_time_s": 12.5,
        "design": _design(case),
        "baseline_design": _design(base_case),
        "baseline": baseline,
        "optimized": optimized,
        "margins": margins,
        "infeasibility": None,
        "case": case,
        "evaluations": [
            {
                "design": _design(base_case),
                "source": "baseline",
                "severity_n": baseline["contact_severity_n"],
                "objective_n": baseline["contact_severity_n"],
                "sample": None,
                "predicted_n": None,
                "bit_dynamic_amplitude_n": 20000.0,
                "violation": 0.0,
                "feasible": True,
                "in_box": True,
                "message": "integration finished",
            },
            {
                "design": _design(case),
                "source": "surrogate minimum",
                "severity_n": severity,
                "objective_n": severity,
                "sample": None,
                "predicted_n": 0.25,
                "bit_dynamic_amplitude_n": 20000.0,
                "violation": 0.0,
                "feasible": True,
                "in_box": True,
                "message": "integration finished",
            },
        ],
        "work": {"designs": 2, "simulations": 2, "ipopt_runs": 3, "ipopt_iterations": 7},
    }


def source(doc: dict) -> Source:
    """The report's view of a simulation or optimization result document."""
    return source_of(read_result(doc))
