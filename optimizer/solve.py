"""The optimization: screening, the surrogate-guided search, and the result document.

What is minimised is the full simulation's `vibration_severity_n` (the request's default;
the contact severity in a vertical well) or `contact_severity_n` (MODEL.md), through a
Gaussian-process surrogate of it (`optimizer.search`); what is reported is always a full
simulation at the case's own resolution. Statuses:
- `optimal`: the design is free of wellbore contact with every constraint met: no design
  can do better (the objective's floor), the one status a search can prove;
- `converged`: the best simulated design, the search stopped before its budget because
  the surrogate earned trust: its mean's local minimum (IPOPT from the best design) has lain
  at that design (within 0.02 of the unit box) or promised less than 1 % better for two
  rounds (or no screened design is left to propose), and it predicted each of its last 4
  proposals within its own stated uncertainty (2 standard deviations); the message gives
  that evidence and the least the surrogate expects at the screened designs of the box.
  Not a proof: a rugged landscape can hide a better basin no design came near;
- `max_evaluations`: the evaluation budget ran out first; the design is the best simulated
  one, and the message says where the surrogate's minimum lies;
- `infeasible`: no design in the box meets the constraints; the result names the binding
  one in the request's terms and says which variables move it;
- `time_limit`: the wall-time limit came first (checked between simulations, which it also
  cuts short); the design is the best simulated one, or the baseline when none is;
- `failed`: no design could be simulated.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from documents.case import Case
from documents.results.optimization import EvaluationRecord, OptimizationResult
from documents.results.simulation import ResonanceMargin
from documents.results.statistics import statistics
from model.build import built_model, case_parameters, worker_initializer
from model.windows import placed_case_parameters
from optimizer import feasibility, robust
from optimizer.design import design_case, design_document, design_variables
from optimizer.feasibility import FEASIBLE, physical
from optimizer.problem import build_problem
from optimizer.search import (
    CALIBRATED_DESIGNS,
    CALIBRATION,
    DUPLICATE,
    Calibration,
    Sample,
    Search,
    to_severity,
)
from sweeps.executors import Executor, LocalPool

DESIGN_AXIAL_MODES, DESIGN_LATERAL_MODES = 4, 8


def design_model_case(request) -> Case:
    """The case at the resolution of the constraint model: 4 axial and 8 lateral modes.

    At least the modes the margins hold clear, never more than the case's own; the same
    Ritz space, so the same lowest frequencies. Severities always come from full
    simulations at the case's resolution.
    """
    sim, modes = request.case.simulation, request.constraints.resonance_modes
    doc = request.case.model_dump()
    doc["simulation"].update(
        axial_modes=min(sim.axial_modes, max(DESIGN_AXIAL_MODES, modes)),
        lateral_modes=min(sim.lateral_modes, max(DESIGN_LATERAL_MODES, modes)),
    )
    return Case.model_validate(doc)


def margins_at(problem, x: np.ndarray, required: float) -> list[ResonanceMargin]:
    """The request's resonance margins at design x: |f_n - f_e| / f_n against the required."""
    modal = problem.modal(x=x)
    freqs, gaps = (modal[k].full().ravel() for k in ("frequencies", "gaps"))
    out = []
    for m, gap in zip(problem.margins, gaps, strict=True):
        natural = float(freqs[m.natural])
        excitation = m.pair.factor * natural * (1 - gap)  # gap = (factor f_n - f_e) / (factor f_n)
        met = abs(gap) >= required * (1 - FEASIBLE)
        out.append(m.pair.document(natural, excitation, abs(gap), required, met))
    return out


class Progress:
    """Calls `report(fields)` with the phase, evaluations, best severity and elapsed time."""

    def __init__(self, report: Callable[[dict], None] | None, budget: int):
        self.report, self.budget, self.start = report, budget, time.perf_counter()

    def __call__(self, phase: str, search: Search | None = None, round_: int = 0) -> None:
        if self.report is None:
            return
        best = search.best() if search else None
        self.report(
            {
                "phase": phase,
                "round": round_,
                "evaluations": len(search.samples) if search else 0,
                "max_evaluations": self.budget,
                "best_severity_n": None if best is None else best.objective_n,
                "elapsed_s": time.perf_counter() - self.start,
            }
        )


def optimize(
    request,
    progress: Callable[[dict], None] | None = None,
    executor: Executor | None = None,
    deadline: float | None = None,
) -> OptimizationResult:
    """Minimise the full-simulation severity (the request's objective) over its variables.

    `progress`, when given, is called with a dict of the phase (screening, initial
    designs, search, confirming), the round, the evaluations done and allowed, the best
    full-simulation severity so far (N) and the elapsed time (s). The simulations run on
    `executor` (sweeps/executors.py), by default a process pool of every core. Past
    `deadline` (time.monotonic(); default: the request's options.time_limit_s from now)
    nothing more is simulated (status time_limit).
    """
    t0 = time.perf_counter()
    opts = request.options
    if deadline is None and opts.time_limit_s is not None:
        deadline = time.monotonic() + opts.time_limit_s
    model = built_model(design_model_case(request))
    variables = design_variables(request, model, case_parameters(request.case, model))
    nominal, problem, cases_of, statistic = _problems(request, model, variables)
    report = Progress(progress, opts.max_evaluations)
    report("screening")
    screened = feasibility.screen(problem, opts.seed)
    feasible = screened.feasible()
    if not feasible:  # the most feasible design the box allows, by IPOPT (no simulation)
        closest = max(range(len(screened.points)), key=lambda i: screened.slacks[i])
        z = feasibility.most_feasible(problem, screened.points[closest], opts.max_iterations)
        if feasibility.slack(problem, physical(variables, z)) >= -FEASIBLE:
            feasible = [z]
    executor = LocalPool(initializer=worker_initializer()) if executor is None else executor
    search = Search(
        problem,
        cases_of,
        executor,
        request.constraints.min_bit_dynamic_amplitude_n,
        opts.max_iterations,
        opts.max_evaluations,
        statistic,
        f"{request.objective}_n",
        deadline,
    )
    with executor:
        x_base = np.array([v.baseline for v in variables])
        base = (screened.points[0], "baseline", None)
        if not np.allclose(physical(variables, base[0]), x_base, rtol=1e-12):  # outside the box
            base = (*base, x_base)
        if not feasible:  # the closest design in the box is simulated unless it is the baseline
            same = len(base) == 3 and np.max(np.abs(z - base[0])) <= DUPLICATE
            search.simulate([base] if same else [base, (z, "closest to feasible", None)])
            report("confirming", search)
            return _result(request, search, nominal, model, "infeasible", t0, None)
        report("initial designs", search)
        count = min(opts.starts, opts.max_evaluations - 1)  # the baseline is one evaluation
        initial = screened.spread(count, base[0]) or feasible[:count]
        search.simulate([base] + [(z, "screened", None) for z in initial])
        batch = max(2, executor.workers)  # a round fills the executor (known once it ran)
        status, rounds, settled = _search(search, feasible, opts, report, batch)
        report("confirming", search, rounds)
        return _result(request, search, nominal, model, status, t0, settled)


def _problems(request, model, variables):
    """The nominal constraints, those the search keeps (every sample's, for a robust design
    that asks so), the case documents a design is simulated as, and the statistic."""
    case = request.case
    nominal = build_problem(model, request, placed_case_parameters(case), variables)
    u = request.uncertainty
    if u is None:
        return (
            nominal,
            nominal,
            lambda x: [design_case(case, model, variables, x).model_dump()],
            None,
        )
    sample = robust.uncertainty_sample(u, variables)
    problem = (
        nominal
        if u.margins == "nominal"
        else robust.sample_problem(model, request, variables, sample)
    )

    def cases_of(x):
        nominal_case = design_case(case, model, variables, x).model_dump()
        return [nominal_case, *robust.sample_cases(case, model, variables, sample, x)]

    return nominal, problem, cases_of, robust.sample_statistic(u.statistic)


@dataclass(frozen=True)
class Settled:
    """Where the search left its surrogate: the GP mean's minimum (unit design), its value
    (N) and whether it is settled at the best design (`Search.settled`); for a converged
    search, the calibration evidence and the least objective the GP mean expects at the
    screened designs and that minimum (N)."""

    z_mean: np.ndarray
    predicted_n: float
    at_best: bool
    calibration: Calibration | None = None
    lowest_expected_n: float | None = None


def _search(
    search: Search, candidates, opts, report, batch_size: int = 2
) -> tuple[str, int, Settled | None]:
    """Rounds of `batch_size` proposals until zero contact, the budget, or a settled
    surrogate minimum that a calibrated surrogate vouches for."""
    settled_rounds, rounds = 0, 0
    while True:
        best = search.best()
        if best is not None and best.objective_n == 0:
            return "optimal", rounds, None
        if search.timed_out():
            return "time_limit", rounds, None
        if best is None:
            failed = all(s.objective_n is None for s in search.samples)
            return ("failed" if failed else "max_evaluations"), rounds, None
        gp = search.surrogate()
        room = opts.max_evaluations - len(search.samples)
        batch, z_mean, at_best = search.proposals(gp, candidates, max(0, min(batch_size, room)))
        settled_rounds = settled_rounds + 1 if at_best else 0
        settled = Settled(z_mean, to_severity(gp.predict(z_mean)[0]), at_best)
        calibration = search.calibration()
        if (settled_rounds >= 2 or not batch) and calibration is not None:
            lowest = search.lowest_expected(gp, [z_mean, *candidates])
            evidence = replace(settled, calibration=calibration, lowest_expected_n=lowest)
            return "converged", rounds, evidence
        if room <= 0 or not batch:
            return "max_evaluations", rounds, settled
        rounds += 1
        search.simulate(batch)
        report("search", search, rounds)


def _record(s: Sample, variables, floor_n) -> EvaluationRecord:
    run = s.run
    return EvaluationRecord(
        design=design_document(variables, s.x),
        source=s.source,
        severity_n=s.severity_n,
        objective_n=s.objective_n,
        sample=None if s.statistic is None else statistics(s.sample_severities_n),
        predicted_n=s.predicted_n,
        predicted_interval_n=None if s.predicted is None else list(s.predicted.interval_n),
        bit_dynamic_amplitude_n=None
        if isinstance(run, str) or run.bit_force is None
        else run.bit_force.dynamic_amplitude_n,
        violation=float(max(0.0, -s.slack)),
        feasible=s.feasible(floor_n),
        in_box=s.in_box,
        message=run if isinstance(run, str) else run.message,
    )


def _objective(request, search: Search, chosen: Sample, fitted: bool, settled, variables) -> dict:
    """What was minimised, its surrogate and simulated values at the design."""
    u = request.uncertainty
    over = "the nominal case" if u is None else f"the {u.statistic} over {u.count} samples"
    words = request.objective.replace("_", " ")
    return {
        "quantity": f"{request.objective}_n",
        "statistic": "nominal" if u is None else u.statistic,
        "minimised": f"Gaussian-process mean of the full-simulation {words} of {over} "
        "(optimizer/surrogate.py); the design is the best fully simulated one",
        "surrogate_n": to_severity(search.surrogate().predict(chosen.z)[0]) if fitted else None,
        "full_simulation_n": chosen.objective_n,
        "surrogate_minimum": None
        if settled is None
        else {
            "design": design_document(variables, physical(variables, settled.z_mean)),
            "surrogate_n": settled.predicted_n,
        },
    }


def _result(request, search: Search, nominal, model, status, t0, settled) -> OptimizationResult:
    case, cons, variables = request.case, request.constraints, nominal.variables
    samples = search.samples
    best = search.best()
    infeasibility = None
    if best is None and status == "time_limit":  # out of time before a feasible design
        chosen = samples[0]
        message = (
            f"the time limit came before any of the {len(samples)} designs tried was fully "
            "simulated meeting every constraint; the baseline is reported"
        )
    elif best is None:  # nothing feasible simulated: the closest design in the box
        chosen = min((s for s in samples if s.in_box), key=lambda s: -s.slack, default=samples[0])
        infeasibility = feasibility.diagnosis(search.problem, chosen.x, request) or None
        status = "infeasible" if status in ("infeasible", "max_evaluations") else status
        message = (
            "no design in the box meets the constraints (reduced model, screened and by "
            f"IPOPT): {feasibility.describe(infeasibility or {})}; the closest design is reported"
        )
    else:
        chosen = best
        message = _message(status, search, best, settled)
    fitted = best is not None and sum(s.objective_n is not None and s.in_box for s in samples) > 1
    run, baseline = chosen.run, samples[0].run
    return OptimizationResult(
        success=status in ("optimal", "converged"),
        status=status,
        message=message,
        objective=_objective(request, search, chosen, fitted, settled, variables),
        ipopt_status=search.last_ipopt_status,
        iterations=search.ipopt_iterations,
        wall_time_s=time.perf_counter() - t0,
        design=design_document(variables, chosen.x),
        baseline_design=design_document(variables, [v.baseline for v in variables]),
        baseline=None if isinstance(baseline, str) else baseline,
        optimized=None if isinstance(run, str) else run,
        margins=margins_at(nominal, chosen.x, cons.resonance_margin),
        infeasibility=infeasibility,
        case=design_case(case, model, variables, chosen.x).model_dump(),
        evaluations=[_record(s, variables, cons.min_bit_dynamic_amplitude_n) for s in samples],
        work={
            "designs": len(samples),
            "simulations": len(samples) + sum(len(s.sample_runs) for s in samples),
            "ipopt_runs": search.ipopt_runs,
            "ipopt_iterations": search.ipopt_iterations,
        },
    )


def _message(status: str, search: Search, best: Sample, settled: Settled | None) -> str:
    n = len(search.samples)
    if status == "optimal":
        return f"free of wellbore contact with every constraint met, after {n} designs"
    if status == "converged":
        evidence = settled.calibration
        less = max(0.0, 1 - settled.lowest_expected_n / best.objective_n)
        return (
            f"the best of {n} fully simulated designs; the surrogate, which predicted its "
            f"last {evidence.designs} designs within {100 * evidence.worst_error:.0f} % (each "
            f"inside its {CALIBRATION:g}-sigma interval), expects at most {100 * less:.0f} % "
            "less at any screened design of the box"
        )
    if status == "time_limit":
        return f"the best of {n} designs tried (time limit reached; the search was cut short)"
    where = ""
    if settled is not None and settled.at_best:
        where = (
            "; the surrogate's minimum lies at it, but the surrogate has not yet predicted "
            f"its last {CALIBRATED_DESIGNS} designs within their stated uncertainty: allow "
            "more evaluations to confirm it"
        )
    elif settled is not None:
        where = (
            f"; the surrogate's minimum lies elsewhere (predicted {settled.predicted_n:.0f} N), "
            "not yet confirmed by a simulation: allow more evaluations"
        )
    return f"the best of {n} fully simulated designs (evaluation budget reached){where}"
