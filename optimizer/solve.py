"""Multi-start IPOPT over the design problem, and the optimization result document."""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca
import numpy as np
from scipy.stats import qmc

from model.analysis import run_simulation
from model.build import built_model, case_parameters
from model.schema import Case, CaseError
from optimizer.design import design_case, design_document, design_variables
from optimizer.problem import build_problem

DESIGN_AXIAL_MODES, DESIGN_LATERAL_MODES = 4, 8
SCREEN_POINTS = 64  # Sobol points screened for start points (reduced model only)
FEASIBLE = 1e-6  # largest scaled constraint violation of a feasible design
STATUS = {
    "Solve_Succeeded": "optimal",
    "Solved_To_Acceptable_Level": "optimal",
    "Maximum_Iterations_Exceeded": "max_iterations",
    "Infeasible_Problem_Detected": "infeasible",
    "Restoration_Failed": "infeasible",
}


@dataclass(frozen=True)
class StartRecord:
    """One IPOPT run: where it started, where it ended, and that design's full simulation."""

    start: list[float]
    design: dict
    objective: float  # log(1 + S / S_ref), S the free-path severity (optimizer/problem.py)
    severity_n: float | None  # contact severity of the design's full simulation, N
    violation: float  # largest scaled constraint violation
    ipopt_status: str
    iterations: int


@dataclass(frozen=True)
class OptimizationResult:
    success: bool
    status: str  # optimal, max_iterations, infeasible, failed
    message: str
    ipopt_status: str
    iterations: int
    wall_time_s: float
    design: dict
    baseline_design: dict  # the request case's values of the same variables
    baseline: dict  # the full simulation result of the request's case (model.results)
    optimized: dict | None  # that of the design; None only when the closest infeasible buckles
    margins: list[dict]  # every margin of the request at the design chosen
    case: dict
    starts: list[StartRecord]
    work: dict

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


def constraint_slack(problem, x: np.ndarray, cons) -> float:
    """Smallest scaled slack of the margins (either side) and the spacing at x; >= 0: met.

    No simulation: the reduced model only. The amplitude floor is left to IPOPT.
    """
    modal = problem.modal(x=x)
    gaps = np.abs(modal["gaps"].full().ravel())
    spacing = np.diff(modal["supports"].full().ravel())
    slacks = np.concatenate(
        [gaps / cons.resonance_margin - 1, spacing / cons.min_stabilizer_spacing_m - 1]
    )
    return float(slacks.min()) if slacks.size else 0.0


def _start_points(problem, cons, count: int, seed: int) -> list[np.ndarray]:
    """Start points in unit coordinates, screened on the reduced model.

    Candidates: the baseline design (clipped to the bounds) and a scrambled Sobol sample of
    the unit box. The starts are the candidates that meet the margins and spacing (the
    baseline first, then in sample order, which spreads them), up to `count`; only when
    none does, the `count` closest to meeting them. A start that meets them fixes a
    combination of margin sides that can be met; one that does not can spend every
    iteration in IPOPT's restoration phase.
    """
    variables = problem.variables
    base = np.clip([v.unit(v.baseline) for v in variables], 0, 1)
    sample = qmc.Sobol(len(variables), rng=np.random.default_rng(seed)).random(SCREEN_POINTS)
    candidates = [base, *sample]
    slack = [constraint_slack(problem, _physical(variables, z), cons) for z in candidates]
    met = [i for i, s in enumerate(slack) if s >= 0]
    chosen = met or sorted(range(len(candidates)), key=lambda i: -slack[i])
    return [candidates[i] for i in chosen[:count]]


def _physical(variables, z: np.ndarray) -> np.ndarray:
    return np.array([v.physical(zi) for v, zi in zip(variables, z, strict=True)])


def _margins(problem, x: np.ndarray, required: float) -> list[dict]:
    """The request's resonance margins at design x: |f_n - f_e| / f_n against the required."""
    modal = problem.modal(x=x)
    freqs, gaps = (modal[k].full().ravel() for k in ("frequencies", "gaps"))
    return [
        {
            "mode": m.label,
            "natural_frequency_hz": float(freqs[m.natural]),
            "excitation": m.excitation if m.factor == 1 else f"{m.excitation} (2 f_n)",
            "margin": float(abs(gap)),
            "required": required,
            "satisfied": bool(abs(gap) >= required * (1 - FEASIBLE)),
        }
        for m, gap in zip(problem.margins, gaps, strict=True)
    ]


def _violation(g: np.ndarray) -> float:
    return float(max(0.0, -g.min())) if g.size else 0.0


def design_model_case(request) -> Case:
    """The case at the resolution the optimizer iterates on: 4 axial and 8 lateral modes.

    Enough for the free-path severity (README: within 0.1 % of 8 + 16 modes on the shared
    case) and at least the modes the margins hold clear; never more than the case's own.
    Every figure the result reports comes from full simulations at the case's resolution.
    """
    sim, modes = request.case.simulation, request.constraints.resonance_modes
    doc = request.case.model_dump()
    doc["simulation"].update(
        axial_modes=min(sim.axial_modes, max(DESIGN_AXIAL_MODES, modes)),
        lateral_modes=min(sim.lateral_modes, max(DESIGN_LATERAL_MODES, modes)),
    )
    return Case.model_validate(doc)


def optimize(request, progress: Callable[[int], None] | None = None) -> OptimizationResult:
    """Minimise contact severity over the request's variables (multi-start IPOPT).

    `progress`, when given, is called with the number of starts finished after each one.
    """
    t0 = time.perf_counter()
    case, opts = request.case, request.options
    model = built_model(design_model_case(request))
    p0 = case_parameters(case, model)
    variables = design_variables(request, model, p0)
    problem = build_problem(model, request, p0, variables)
    solver = ca.nlpsol(
        "design",
        "ipopt",
        problem.nlp,
        {
            "ipopt.hessian_approximation": "limited-memory",
            "ipopt.max_iter": opts.max_iterations,
            "ipopt.tol": 1e-6,
            "ipopt.acceptable_tol": 1e-4,
            "ipopt.print_level": 0,
            "ipopt.sb": "yes",  # no banner on stdout
            "print_time": False,
            "error_on_fail": False,
        },
    )
    baseline_run, _ = run_simulation(case)
    records, runs = [], []
    work = {"objective": 0, "gradient": 0, "constraints": 0, "constraint_jacobian": 0}
    for z0 in _start_points(problem, request.constraints, opts.starts, opts.seed):
        x0 = _physical(variables, z0)
        gaps = problem.modal(x=x0)["gaps"].full().ravel()
        sides = np.where(gaps >= 0, 1.0, -1.0)
        bound0 = float(problem.response(x=x0)["objective"])
        sol = solver(
            x0=np.append(z0, bound0),
            p=sides,
            lbx=0,
            ubx=np.append(np.ones(len(z0)), np.inf),
            lbg=0,
            ubg=np.inf,
        )
        stats = solver.stats()
        for key, name in (
            ("objective", "nlp_f"),
            ("gradient", "nlp_grad_f"),
            ("constraints", "nlp_g"),
            ("constraint_jacobian", "nlp_jac_g"),
        ):
            work[key] += int(stats.get(f"n_call_{name}", 0))
        x = _physical(variables, np.clip(sol["x"].full().ravel()[:-1], 0, 1))
        try:
            run, _ = run_simulation(design_case(case, model, variables, x))
        except CaseError as exc:  # e.g. a design that buckles under the weight on bit
            run = exc
        runs.append((x, run))
        records.append(
            StartRecord(
                start=x0.tolist(),
                design=design_document(variables, x),
                objective=float(sol["f"]),
                severity_n=None if isinstance(run, CaseError) else run.contact_severity_n,
                violation=_violation(sol["g"].full().ravel()),
                ipopt_status=stats["return_status"],
                iterations=int(stats["iter_count"]),
            )
        )
        if progress is not None:
            progress(len(records))
        if records[-1].severity_n == 0 and records[-1].violation <= FEASIBLE:
            break  # no wellbore contact and every constraint met: no start can do better
    work["simulations"] = len(runs) + 1
    feasible = [
        i for i, r in enumerate(records) if r.violation <= FEASIBLE and r.severity_n is not None
    ]
    if feasible:  # the least true severity, then the least free-path severity
        best = min(feasible, key=lambda i: (records[i].severity_n, records[i].objective))
        status = STATUS.get(records[best].ipopt_status, "failed")
        if status == "infeasible":  # IPOPT gave up, but the point it left meets every constraint
            status = "max_iterations"
        message = f"best of {len(records)} starts"
    else:
        best = min(range(len(records)), key=lambda i: records[i].violation)
        proven = all(STATUS.get(r.ipopt_status) == "infeasible" for r in records)
        status = "infeasible" if proven else "max_iterations"
        message = (
            f"no start met the constraints; the closest design violates them by "
            f"{records[best].violation:.3g} (scaled)"
            + ("" if proven else ", and IPOPT had not finished: allow more iterations")
        )
    chosen = design_case(case, model, variables, runs[best][0])
    optimized_run = runs[best][1]
    if isinstance(optimized_run, CaseError):  # only when no start met the constraints
        message += f"; the closest design cannot be simulated: {optimized_run}"
    return OptimizationResult(
        success=status == "optimal",
        status=status,
        message=message,
        ipopt_status=records[best].ipopt_status,
        iterations=sum(r.iterations for r in records),
        wall_time_s=time.perf_counter() - t0,
        design=records[best].design,
        baseline_design=design_document(variables, [v.baseline for v in variables]),
        baseline=baseline_run.to_dict(),
        optimized=None if isinstance(optimized_run, CaseError) else optimized_run.to_dict(),
        margins=_margins(problem, runs[best][0], request.constraints.resonance_margin),
        case=chosen.model_dump(),
        starts=records,
        work=work,
    )
