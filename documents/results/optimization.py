"""The optimization result (`bha optimize`, optimizer/solve.py): the design chosen, the
full simulations of it and of the request's case, and every design the search simulated."""

from __future__ import annotations

from typing import Annotated, Literal

from documents.case import Case
from documents.results.base import KIND, Document, SiUnits
from documents.results.base import described as _
from documents.results.simulation import Excitation, ResonanceMargin, SimulationResult
from documents.results.statistics import SeverityStatistics


class StabilizerPosition(Document):
    stabilizer: Annotated[int, _("Stabilizer index, counted from the bit (0-based).")]
    position_m: Annotated[float, _("Its centre height above the bit, m.")]


class Design(Document):
    """Values of the request's design variables (absent ones null or empty)."""

    shock_sub_stiffness_n_m: Annotated[float | None, _("Shock-sub axial stiffness, N/m.")] = None
    vard_frequency_hz: Annotated[float | None, _("VARD force frequency, Hz.")] = None
    stabilizer_positions_m: Annotated[
        list[StabilizerPosition], _("Centre heights of the moved stabilizers.")
    ] = []


class SurrogateMinimum(Document):
    design: Annotated[Design, _("Where the surrogate's mean is least.")]
    surrogate_n: Annotated[float, _("The surrogate's objective there, N.")]


class Objective(Document):
    """What was minimised, and its values at the design."""

    quantity: Annotated[
        Literal["vibration_severity_n", "contact_severity_n"], _("The severity minimised.")
    ]
    statistic: Annotated[
        Literal["nominal", "mean", "p90"], _("Of the nominal case or over the sample (text).")
    ]
    minimised: Annotated[str, _("What was minimised, in words (text).")]
    surrogate_n: Annotated[float | None, _("The surrogate's objective at the design, N.")]
    full_simulation_n: Annotated[
        float | None, _("The full simulation's objective at the design, N.")
    ]
    surrogate_minimum: Annotated[
        SurrogateMinimum | None, _("Where the surrogate's minimum lies when not yet confirmed.")
    ]


class SideForceBounds(Document):
    min: Annotated[float | None, _("Least bit side force, N; null: open.")]
    max: Annotated[float | None, _("Largest bit side force, N; null: open.")]


class Infeasibility(Document):
    """The binding constraint when no design meets them all, in the request's terms."""

    constraint: Annotated[
        Literal[
            "resonance_margin",
            "min_stabilizer_spacing_m",
            "bit_side_force_n",
            "min_bit_dynamic_amplitude_n",
        ],
        _("The request's constraint that binds (text)."),
    ]
    required: Annotated[
        float | SideForceBounds,
        _("What it requires: the margin (ratio), spacing (m), amplitude (N) or window."),
    ]
    moved_by: Annotated[list[str], _("The design variables that move it (text).")]
    family: Annotated[Literal["axial", "lateral"] | None, _("resonance_margin: the family.")] = None
    mode: Annotated[int | None, _("resonance_margin: the mode number (count).")] = None
    natural_frequency_hz: Annotated[float | None, _("resonance_margin: its f_n, Hz.")] = None
    excitation: Annotated[Excitation | None, _("resonance_margin: held away from.")] = None
    margin: Annotated[float | None, _("resonance_margin: the margin reached (ratio).")] = None
    spacing_m: Annotated[float | None, _("min_stabilizer_spacing_m: least spacing, m.")] = None
    bit_side_force_n: Annotated[float | None, _("bit_side_force_n: the force, N.")] = None
    bit_dynamic_amplitude_n: Annotated[
        float | None, _("min_bit_dynamic_amplitude_n: the amplitude, N.")
    ] = None


class EvaluationRecord(Document):
    """One fully simulated design of the search."""

    design: Annotated[Design, _("The design.")]
    source: Annotated[
        str, _("baseline, screened, surrogate minimum or exploration: why it was simulated.")
    ]
    severity_n: Annotated[
        float | None, _("The objective's severity of its nominal full simulation, N.")
    ]
    objective_n: Annotated[
        float | None, _("What is minimised: that, or the statistic over the sample, N.")
    ]
    sample: Annotated[SeverityStatistics | None, _("Robust design: statistics of its sample (N).")]
    predicted_n: Annotated[
        float | None, _("The surrogate's objective there before it was simulated, N.")
    ]
    predicted_interval_n: Annotated[
        list[float] | None,
        _(
            "The surrogate's stated interval there before it was simulated (2 standard "
            "deviations either side of its mean), low and high, N; null for the designs it "
            "did not propose (and in results stored before it was recorded)."
        ),
    ] = None
    bit_dynamic_amplitude_n: Annotated[float | None, _("Of its full simulation, N.")]
    violation: Annotated[
        float, _("Largest scaled violation of margins and spacing (ratio; 0: met).")
    ]
    feasible: Annotated[bool, _("Every constraint met, the bit-force floor on the simulation.")]
    in_box: Annotated[bool, _("Inside the request's bounds (the baseline may not be).")]
    message: Annotated[str, _("Its simulation's message, or why it could not run (text).")]


class OptimizationWork(Document):
    designs: Annotated[int, _("Designs simulated in full (count).")]
    simulations: Annotated[int, _("Full simulations, sample members included (count).")]
    ipopt_runs: Annotated[int, _("IPOPT runs on the surrogate (count).")]
    ipopt_iterations: Annotated[int, _("IPOPT iterations, all runs (count).")]


class OptimizationResult(Document):
    kind: Annotated[Literal["optimization"], _(KIND)] = "optimization"
    units: SiUnits = "si"
    success: Annotated[bool, _("status is optimal or converged.")]
    status: Annotated[
        Literal["optimal", "converged", "max_evaluations", "infeasible", "time_limit", "failed"],
        _(
            "How the search ended (text): optimal, the design is free of wellbore contact "
            "with every constraint met (nothing can do better); converged, the best "
            "simulated design, the search stopped early because its surrogate settled there "
            "and predicted its last designs within their stated uncertainty (the message "
            "gives the evidence; not a proof); max_evaluations, the evaluation budget ran "
            "out first (the best simulated design); infeasible, no design in the box meets "
            "the constraints (the closest is reported, infeasibility says why); time_limit, "
            "the time limit came first; failed, no design could be simulated."
        ),
    ]
    message: Annotated[str, _("What happened, in words (text).")]
    objective: Annotated[Objective, _("What was minimised and its values at the design.")]
    ipopt_status: Annotated[str, _("Of the last IPOPT run on the surrogate (text).")]
    iterations: Annotated[int, _("IPOPT iterations, all runs (count).")]
    wall_time_s: Annotated[float, _("Wall time of the optimization, s.")]
    design: Annotated[Design, _("The design chosen.")]
    baseline_design: Annotated[Design, _("The request case's values of the same variables.")]
    baseline: Annotated[
        SimulationResult | None,
        _("Full simulation of the request's case; null when it cannot be simulated."),
    ]
    optimized: Annotated[
        SimulationResult | None,
        _("Full simulation of the design; null when it cannot be simulated."),
    ]
    margins: Annotated[
        list[ResonanceMargin], _("Every resonance margin of the request at the design.")
    ]
    infeasibility: Annotated[
        Infeasibility | None, _("The binding constraint when none can be met; null otherwise.")
    ]
    case: Annotated[Case, _("The design's full case document (what bha simulate accepts).")]
    evaluations: Annotated[list[EvaluationRecord], _("Every fully simulated design, in order.")]
    work: Annotated[OptimizationWork, _("Work counters.")]
