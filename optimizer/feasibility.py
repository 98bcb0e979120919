"""Which designs meet the constraints, found on the reduced model alone (no time integration).

Screening (the baseline, a Sobol sample of the box and its corners), the most-feasible
design by IPOPT when no screened point is feasible, and the diagnosis of an infeasible
request in its own terms: which margin, which natural frequency against which excitation,
by how much, and whether any variable of the request moves it.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import casadi as ca
import numpy as np
from scipy.stats import qmc

from documents.results.simulation import Excitation
from optimizer.problem import DesignProblem, side_force_slack

SCREEN_POINTS = 128  # Sobol points screened for start points (a power of 2), besides corners
FEASIBLE = 1e-6  # largest scaled constraint violation of a feasible design
UNMOVED = 1e-6  # a margin that changes less than this over a variable's range is not moved


def physical(variables, z):
    """The physical design of unit coordinates z (numbers, or a CasADi column)."""
    if isinstance(z, ca.MX):
        return ca.vertcat(*[v.physical(z[i]) for i, v in enumerate(variables)])
    return np.array([v.physical(zi) for v, zi in zip(variables, z, strict=True)])


def sides_at(problem: DesignProblem, x: np.ndarray) -> np.ndarray:
    """Every margin's side at x: +1 natural frequency above its excitation, -1 below."""
    return standing(problem, x)[1]


def standing(problem: DesignProblem, x: np.ndarray) -> tuple[float, np.ndarray]:
    """Smallest scaled constraint slack at x with every margin on its current side (>= 0:
    met), and those sides; from one evaluation of `problem.modal`.

    The same constraints as `problem.constraints`. The bit-force floor is the reduced
    axial model's frequency response here; a design's full simulation checks it again."""
    modal = problem.modal(x=x)
    gaps = modal["gaps"].full().ravel()
    g = [np.abs(gaps) / problem.margin - 1]
    if problem.amplitude_floor_n:
        g.append(modal["amplitude"].full().ravel() / problem.amplitude_floor_n - 1)
    g.append(modal["spacing"].full().ravel() / problem.spacing_m - 1)
    if problem.side_force_window != (None, None):
        for side in modal["bit_side_force"].full().ravel():  # one per stacked sample
            g.append(side_force_slack(side, problem.side_force_window))
    g = np.concatenate(g)
    return (float(g.min()) if g.size else 0.0), np.where(gaps >= 0, 1.0, -1.0)


def slack(problem: DesignProblem, x: np.ndarray) -> float:
    return standing(problem, x)[0]


@dataclass(frozen=True)
class Screen:
    """Candidates in unit coordinates (the baseline first), each one's slack and sides."""

    points: list[np.ndarray]
    slacks: list[float]
    sides: list[np.ndarray]

    def feasible(self) -> list[np.ndarray]:
        return [z for z, s in zip(self.points, self.slacks, strict=True) if s >= -FEASIBLE]

    def spread(self, count: int, skip: np.ndarray) -> list[np.ndarray]:
        """`count` feasible candidates (not `skip`) covering every combination of margin
        sides met in the screen (each a separate piece of the feasible set) before a
        second of any, in screening order."""
        groups: dict[bytes, list[np.ndarray]] = {}
        for z, s, sides in zip(self.points, self.slacks, self.sides, strict=True):
            if s >= -FEASIBLE and np.any(z != skip):
                groups.setdefault(sides.tobytes(), []).append(z)
        chosen: list[np.ndarray] = []
        while len(chosen) < count and any(groups.values()):
            for members in groups.values():
                if members and len(chosen) < count:
                    chosen.append(members.pop(0))
        return chosen


def screen(problem: DesignProblem, seed: int) -> Screen:
    variables = problem.variables
    base = np.clip([v.unit(v.baseline) for v in variables], 0, 1)
    sample = qmc.Sobol(len(variables), rng=np.random.default_rng(seed)).random(SCREEN_POINTS)
    corners = itertools.product((0.0, 1.0), repeat=len(variables))  # where monotone trends end
    points = [base, *sample, *(np.array(c) for c in corners)]
    standings = [standing(problem, physical(variables, z)) for z in points]
    return Screen(points, [s for s, _ in standings], [sides for _, sides in standings])


def most_feasible(problem: DesignProblem, z0: np.ndarray, max_iter: int) -> np.ndarray:
    """Largest smallest slack from z0 (IPOPT: max t subject to g >= t), margins kept on
    their sides at z0."""
    variables = problem.variables
    z, t = ca.MX.sym("z", len(variables)), ca.MX.sym("t")
    x = physical(variables, z)
    sides = sides_at(problem, physical(variables, z0))
    g = problem.constraints(x=x, sides=sides)["g"]
    solver = ca.nlpsol(
        "most_feasible",
        "ipopt",
        {"x": ca.vertcat(z, t), "f": -t, "g": g - t},
        _ipopt_options(max_iter),
    )
    start = slack(problem, physical(variables, z0))
    sol = solver(
        x0=np.append(z0, start),
        lbx=np.append(np.zeros(len(z0)), -np.inf),
        ubx=np.append(np.ones(len(z0)), np.inf),
        lbg=0,
    )
    return np.clip(sol["x"].full().ravel()[:-1], 0, 1)


def _ipopt_options(max_iter: int) -> dict:
    return {
        "ipopt.hessian_approximation": "limited-memory",
        "ipopt.max_iter": max_iter,
        "ipopt.tol": 1e-5,  # unit design coordinates: 1e-5 is microns of a stabilizer
        "ipopt.acceptable_tol": 1e-4,
        "ipopt.print_level": 0,
        "ipopt.sb": "yes",  # no banner on stdout
        "print_time": False,
        "error_on_fail": False,
    }


def diagnosis(problem: DesignProblem, x: np.ndarray, request) -> dict:
    """The binding constraint at x in the request's terms, and what moves it."""
    cons = request.constraints
    modal = problem.modal(x=x)
    freqs, gaps = (modal[k].full().ravel() for k in ("frequencies", "gaps"))
    worst = int(np.argmin(np.abs(gaps))) if gaps.size else None
    spacing = modal["spacing"].full().ravel()
    out: dict = {}
    if worst is not None and abs(gaps[worst]) < cons.resonance_margin:
        m = problem.margins[worst]
        xs = ca.MX.sym("x", len(x))
        gap = problem.modal(x=xs)["gaps"][worst]
        jac = ca.Function("dgap", [xs], [ca.jacobian(gap, xs)])
        slope = np.abs(jac(x).full().ravel())
        spans = np.array([v.upper - v.lower for v in problem.variables])
        moves = slope * spans
        movers = [v.name for v, s in zip(problem.variables, moves, strict=True) if s > UNMOVED]
        out = {
            "constraint": "resonance_margin",
            "family": m.pair.family,
            "mode": m.pair.mode,
            "natural_frequency_hz": float(freqs[m.natural]),
            "excitation": {"kind": m.pair.excitation, "harmonic": m.pair.harmonic},
            "margin": float(abs(gaps[worst])),
            "required": cons.resonance_margin,
            "moved_by": movers,
        }
    elif spacing.size and spacing.min() < cons.min_stabilizer_spacing_m:
        out = {
            "constraint": "min_stabilizer_spacing_m",
            "spacing_m": float(spacing.min()),
            "required": cons.min_stabilizer_spacing_m,
            "moved_by": [v.name for v in problem.variables if v.stabilizer is not None],
        }
    elif problem.side_force_window != (None, None) and (
        side_force_slack(float(modal["bit_side_force"][0]), problem.side_force_window).min() < 0
    ):
        xs = ca.MX.sym("x", len(x))
        side = problem.modal(x=xs)["bit_side_force"][0]
        slope = np.abs(ca.Function("dside", [xs], [ca.jacobian(side, xs)])(x).full().ravel())
        spans = np.array([v.upper - v.lower for v in problem.variables])
        out = {
            "constraint": "bit_side_force_n",
            "bit_side_force_n": float(modal["bit_side_force"][0]),
            "required": {"min": problem.side_force_window[0], "max": problem.side_force_window[1]},
            "moved_by": [
                v.name
                for v, s in zip(problem.variables, slope * spans, strict=True)
                if s > UNMOVED * 1e3  # N over the variable's range
            ],
        }
    elif cons.min_bit_dynamic_amplitude_n:
        out = {
            "constraint": "min_bit_dynamic_amplitude_n",
            "bit_dynamic_amplitude_n": float(modal["amplitude"]),
            "required": cons.min_bit_dynamic_amplitude_n,
            "moved_by": [v.name for v in problem.variables if v.stabilizer is None],
        }
    return out


def describe(diag: dict) -> str:
    """One sentence of a diagnosis."""
    if not diag:
        return "no constraint is violated"
    moved = ", ".join(diag["moved_by"]) if diag["moved_by"] else "no variable of the request"
    if diag["constraint"] == "resonance_margin":
        return (
            f"{diag['family']} {diag['mode']} ({diag['natural_frequency_hz']:.4g} Hz) stays "
            f"within {diag['margin']:.1%} of {Excitation(**diag['excitation']).words} "
            f"(required {diag['required']:.0%}); "
            f"moved by {moved}"
        )
    if diag["constraint"] == "min_stabilizer_spacing_m":
        return (
            f"supports {diag['spacing_m']:.2f} m apart (required {diag['required']} m); "
            f"moved by {moved}"
        )
    if diag["constraint"] == "bit_side_force_n":
        low, high = diag["required"]["min"], diag["required"]["max"]
        window = " to ".join("open" if b is None else f"{b:.0f} N" for b in (low, high))
        return (
            f"bit side force {diag['bit_side_force_n']:.0f} N outside its window ({window}); "
            f"moved by {moved}"
        )
    return (
        f"bit dynamic amplitude {diag['bit_dynamic_amplitude_n']:.0f} N (required "
        f"{diag['required']:.0f} N); moved by {moved}"
    )
