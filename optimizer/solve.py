"""Multi-start IPOPT over the design problem, and the optimization result document."""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from model.analysis import run_simulation
from model.build import built_model, case_parameters
from optimizer.design import design_case, design_document, design_variables
from optimizer.problem import build_problem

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
    start: list[float]
    design: dict
    severity_n: float
    violation: float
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
    baseline: dict
    optimized: dict
    case: dict
    starts: list[StartRecord]
    work: dict

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


def _summary(result) -> dict:
    """The simulation outputs of MODEL.md that a design is judged by."""
    doc = result.to_dict()
    keys = (
        "success",
        "status",
        "contact_severity_n",
        "contact",
        "bit_force",
        "natural_frequencies_hz",
        "resonance",
    )
    return {k: doc[k] for k in keys}


def _start_points(n: int, count: int, seed: int, baseline: np.ndarray) -> list[np.ndarray]:
    """The baseline design (clipped to the bounds), then seeded uniform points in [0, 1]."""
    rng = np.random.default_rng(seed)
    return [np.clip(baseline, 0, 1)] + [rng.uniform(0.05, 0.95, n) for _ in range(count - 1)]


def _violation(g: np.ndarray) -> float:
    return float(max(0.0, -g.min())) if g.size else 0.0


def optimize(request) -> OptimizationResult:
    """Minimise contact severity over the request's variables (multi-start IPOPT)."""
    t0 = time.perf_counter()
    case, opts = request.case, request.options
    model = built_model(case)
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
    scale = max(baseline_run.contact_severity_n, 100.0)
    lower = np.array([v.lower for v in variables])
    span = np.array([v.upper for v in variables]) - lower
    base_z = (np.array([v.baseline for v in variables]) - lower) / span
    records, solutions, work = (
        [],
        [],
        {"objective": 0, "gradient": 0, "constraints": 0, "constraint_jacobian": 0},
    )
    for z0 in _start_points(len(variables), opts.starts, opts.seed, base_z):
        gaps = problem.margin_gaps(x=lower + span * z0)["gaps"].full().ravel()
        sides = np.where(gaps >= 0, 1.0, -1.0)
        sol = solver(x0=z0, p=np.concatenate([sides, [scale]]), lbx=0, ubx=1, lbg=0, ubg=np.inf)
        stats = solver.stats()
        for key, name in (
            ("objective", "nlp_f"),
            ("gradient", "nlp_grad_f"),
            ("constraints", "nlp_g"),
            ("constraint_jacobian", "nlp_jac_g"),
        ):
            work[key] += int(stats.get(f"n_call_{name}", 0))
        z = np.clip(sol["x"].full().ravel(), 0, 1)
        x = lower + span * z
        records.append(
            StartRecord(
                start=(lower + span * z0).tolist(),
                design=design_document(variables, x),
                severity_n=float(sol["f"]) * scale,
                violation=_violation(sol["g"].full().ravel()),
                ipopt_status=stats["return_status"],
                iterations=int(stats["iter_count"]),
            )
        )
        solutions.append(x)
    feasible = [i for i, r in enumerate(records) if r.violation <= FEASIBLE]
    if feasible:
        best = min(feasible, key=lambda i: records[i].severity_n)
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
    chosen = design_case(case, model, variables, solutions[best])
    optimized_run, _ = run_simulation(chosen)
    return OptimizationResult(
        success=status == "optimal",
        status=status,
        message=message,
        ipopt_status=records[best].ipopt_status,
        iterations=sum(r.iterations for r in records),
        wall_time_s=time.perf_counter() - t0,
        design=records[best].design,
        baseline=_summary(baseline_run),
        optimized=_summary(optimized_run),
        case=chosen.model_dump(),
        starts=records,
        work=work,
    )
