"""Surrogate-guided search: full simulations, a GP of their severity, IPOPT on the GP.

The objective is the user's: `vibration_severity_n` (the wall force that changes; in a
vertical well the contact severity) or `contact_severity_n` of the full simulation at the
case's own resolution (or, for a robust design, its mean or p90 over the request's uncertainty
sample, `optimizer.robust`). Every design the search proposes is simulated in full (on the
executor, two at a time on two cores); a Gaussian process of y = log(1 + S / 100 N) over
the unit design box is refitted to all of them (`optimizer.surrogate`); each round IPOPT,
with the GP's exact derivatives and the exact constraints of the reduced model
(`optimizer.problem`), proposes
- the minimum of the GP mean from the best design so far (exploitation), and
- the minimum of the lower confidence bound mean - 2 std (exploration), from the screened
  feasible design where that bound is lowest,
and, where the executor has more processes than that, the screened feasible designs with
the next lowest bounds, so that every round fills the executor. The search ends at a
design free of contact (nothing can do better), at the evaluation budget, or early when the
surrogate has earned trust: the GP mean's minimum has stayed at the best simulated design
for two rounds and the GP predicted each of the last designs it proposed within its own
stated uncertainty (`Search.calibration`).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
from pydantic import ValidationError

from optimizer.evaluate import invalid_reason, simulate_design
from optimizer.feasibility import FEASIBLE, _ipopt_options, physical, sides_at, slack
from optimizer.problem import DesignProblem
from optimizer.surrogate import Surrogate, expressions, fit, parameter_count

SEVERITY_SCALE_N = 100.0  # y = log(1 + S / 100 N): severities span decades
EXPLORATION = 2.0  # standard deviations below the mean, the exploration bound
SAME = 0.02  # unit-coordinate distance (max norm) at which two designs count as one
IMPROVEMENT = 0.01  # a surrogate minimum promising less than this fraction is no better
DUPLICATE = 0.005  # a proposal this close to a simulated design is not simulated again
CALIBRATION = 2.0  # a prediction holds when the simulation lies within this many std (y)
CALIBRATED_DESIGNS = 4  # the last proposals that must all hold before the search stops early
NOT_RUN = "not simulated: the optimization reached its time limit first"


def to_y(severity_n: float) -> float:
    return float(np.log1p(severity_n / SEVERITY_SCALE_N))


def to_severity(y: float) -> float:
    return float(SEVERITY_SCALE_N * np.expm1(max(y, 0.0)))


@dataclass(frozen=True)
class Prediction:
    """The surrogate at a design before it was simulated: the mean and standard deviation of
    y = log(1 + S / 100 N)."""

    y: float
    std: float

    @property
    def severity_n(self) -> float:
        return to_severity(self.y)

    @property
    def interval_n(self) -> tuple[float, float]:
        """The objective's interval of CALIBRATION standard deviations about the mean, N."""
        return to_severity(self.y - CALIBRATION * self.std), to_severity(
            self.y + CALIBRATION * self.std
        )

    def holds(self, objective_n: float) -> bool:
        """The simulated objective lies within the stated interval."""
        return abs(to_y(objective_n) - self.y) <= CALIBRATION * self.std


@dataclass(frozen=True)
class Calibration:
    """Evidence that the surrogate predicts: how many of its last proposals it predicted
    inside their stated intervals, and the largest relative error among them."""

    designs: int
    worst_error: float


def _severity(run, quantity: str) -> float | None:
    return None if isinstance(run, str) else getattr(run, quantity)


@dataclass
class Sample:
    """A simulated design: unit and physical coordinates, its simulations, its standing."""

    z: np.ndarray
    x: np.ndarray
    source: str  # baseline, screened, surrogate minimum, exploration
    run: object  # nominal SimulationResult, or the reason it cannot be simulated (str)
    slack: float  # smallest scaled slack of margins and spacing (reduced model)
    predicted: Prediction | None = None  # the surrogate there before it was simulated
    in_box: bool = True  # z is x's unit coordinate (the baseline may lie outside the box)
    sample_runs: list = field(default_factory=list)  # one per uncertainty sample
    statistic: Callable[[np.ndarray], float] | None = None  # of the sample's severities
    quantity: str = "vibration_severity_n"  # the severity minimised, a result field (N)

    @property
    def severity_n(self) -> float | None:
        """The severity of the nominal case's full simulation, N."""
        return _severity(self.run, self.quantity)

    @property
    def predicted_n(self) -> float | None:
        """The GP mean's objective there before it was simulated, N."""
        return None if self.predicted is None else self.predicted.severity_n

    @property
    def sample_severities_n(self) -> list[float | None]:
        return [_severity(r, self.quantity) for r in self.sample_runs]

    @property
    def objective_n(self) -> float | None:
        """What is minimised: the nominal severity, or the statistic of the sample's."""
        if self.statistic is None:
            return self.severity_n
        values = self.sample_severities_n
        return None if None in values or not values else self.statistic(np.array(values))

    def feasible(self, floor_n: float | None) -> bool:
        if self.objective_n is None or self.slack < -FEASIBLE or not self.in_box:
            return False
        return not floor_n or self.run.bit_force.dynamic_amplitude_n >= floor_n * (1 - FEASIBLE)


def fit_severities(z: np.ndarray, severities_n: np.ndarray) -> Surrogate:
    """The GP of y = log(1 + S / 100 N) over the designs in contact (over all of them
    while fewer than two are).

    The search only runs while every feasible design touches the wall (a contact-free
    one ends it), so the trend that matters is the one inside the contact band; the cliff
    down to zero at the band's edge would bend a stationary kernel's fit of it
    (bench/ranking.py: Spearman 0.5 with the contact-free designs, 1.0 without)."""
    touching = severities_n > 0
    keep = touching if touching.sum() >= 2 else np.ones(len(severities_n), dtype=bool)
    return fit(z[keep], np.array([to_y(s) for s in severities_n[keep]]))


@dataclass
class Search:
    """The state of one search: problem, samples, IPOPT work, progress reporting."""

    problem: DesignProblem
    cases_of: Callable[[np.ndarray], list[dict]]  # physical design -> nominal case, samples
    executor: object
    floor_n: float | None
    max_iter: int
    capacity: int  # the most designs the surrogate is fitted to (the evaluation budget)
    statistic: Callable[[np.ndarray], float] | None = None  # robust: of the sample's severities
    quantity: str = "vibration_severity_n"  # the severity minimised, a result field (N)
    deadline: float | None = None  # time.monotonic() past which nothing more is simulated
    samples: list[Sample] = field(default_factory=list)
    ipopt_runs: int = 0
    ipopt_iterations: int = 0
    last_ipopt_status: str = "not run"
    _solver: ca.Function | None = None

    def solver(self) -> ca.Function:
        """IPOPT over unit designs z: min mean - kappa std of the GP in p, under the exact
        constraints with their sides in p (built once: every refit is a new p)."""
        if self._solver is None:
            d, margins = len(self.problem.variables), len(self.problem.margins)
            z = ca.MX.sym("z", d)
            p = ca.MX.sym("p", margins + 1 + parameter_count(self.capacity, d))
            sides, kappa, packed = p[:margins], p[margins], p[margins + 1 :]
            mean, std = expressions(z, packed, self.capacity)
            x = physical(self.problem.variables, z)
            g = self.problem.constraints(x=x, sides=sides)["g"]
            nlp = {"x": z, "p": p, "f": mean - kappa * std, "g": g}
            self._solver = ca.nlpsol("surrogate", "ipopt", nlp, _ipopt_options(self.max_iter))
        return self._solver

    def simulate(self, batch: list[tuple]) -> None:
        """Simulate (unit design, source, Prediction or None[, physical design]) in full, on
        the executor; the physical design, when given, is one outside the box (the
        baseline may be), kept out of the surrogate. A run the deadline leaves out is the
        reason NOT_RUN."""
        variables = self.problem.variables
        xs = [entry[3] if len(entry) > 3 else physical(variables, entry[0]) for entry in batch]
        cases = [self._cases(x) for x in xs]
        tasks = [(c,) for design in cases if not isinstance(design, str) for c in design]
        runs: list = [NOT_RUN] * len(tasks)
        for index, run in self.executor.run(simulate_design, tasks, self.deadline):
            runs[index] = run
        at = 0
        for (z, source, predicted, *outside), x, design in zip(batch, xs, cases, strict=True):
            if isinstance(design, str):  # no case: every run of it is that reason
                mine = [design] * (1 + (0 if self.statistic is None else 1))
            else:
                mine, at = runs[at : at + len(design)], at + len(design)
            self.samples.append(
                Sample(
                    z,
                    x,
                    source,
                    mine[0],
                    slack(self.problem, x),
                    predicted,
                    not outside,
                    mine[1:],
                    self.statistic,
                    self.quantity,
                )
            )

    def _cases(self, x: np.ndarray) -> list[dict] | str:
        """The design's case documents, or why it has none (a collar left without length)."""
        try:
            return self.cases_of(x)
        except ValidationError as exc:
            return invalid_reason(exc)

    def timed_out(self) -> bool:
        """The deadline has passed."""
        return self.deadline is not None and time.monotonic() >= self.deadline

    def best(self) -> Sample | None:
        feasible = [s for s in self.samples if s.feasible(self.floor_n)]
        return min(feasible, key=lambda s: s.objective_n) if feasible else None

    def surrogate(self) -> Surrogate:
        data = [s for s in self.samples if s.objective_n is not None and s.in_box]
        return fit_severities(
            np.array([s.z for s in data]), np.array([s.objective_n for s in data])
        )

    def minimise(self, gp: Surrogate, z0: np.ndarray, kappa: float) -> tuple[np.ndarray, float]:
        """IPOPT on mean - kappa std from z0 under the exact constraints (sides at z0)."""
        variables = self.problem.variables
        sides = sides_at(self.problem, physical(variables, z0))
        solver = self.solver()
        p = np.concatenate([sides, [kappa], gp.parameters(self.capacity)])
        sol = solver(x0=z0, p=p, lbx=0, ubx=1, lbg=0)
        stats = solver.stats()
        self.ipopt_runs += 1
        self.ipopt_iterations += int(stats["iter_count"])
        self.last_ipopt_status = stats["return_status"]
        zs = np.clip(sol["x"].full().ravel(), 0, 1)
        if slack(self.problem, physical(variables, zs)) < -FEASIBLE:
            return z0, gp.predict(z0)[0]  # IPOPT left the feasible set: keep the start
        return zs, float(sol["f"])

    def is_new(self, z: np.ndarray, others: list[np.ndarray]) -> bool:
        points = [s.z for s in self.samples] + others
        return all(np.max(np.abs(z - p)) > DUPLICATE for p in points)

    def calibration(self, count: int = CALIBRATED_DESIGNS) -> Calibration | None:
        """The evidence when the surrogate predicted each of the last `count` designs it
        proposed (and that were simulated) inside its stated interval; None otherwise."""
        proposed = [s for s in self.samples if s.predicted is not None and s.objective_n]
        last = proposed[-count:]
        if len(last) < count or not all(s.predicted.holds(s.objective_n) for s in last):
            return None
        errors = [abs(s.predicted_n - s.objective_n) / s.objective_n for s in last]
        return Calibration(len(last), max(errors))

    def lowest_expected(self, gp: Surrogate, points: list[np.ndarray]) -> float:
        """The least objective the GP mean expects at any of `points`, N."""
        return min(to_severity(gp.predict(z)[0]) for z in points)

    def settled(self, gp: Surrogate, z_mean: np.ndarray, best: Sample) -> bool:
        """The surrogate mean's minimum z_mean is the best simulated design: it lies there
        (within SAME), or it promises less than IMPROVEMENT over it (a flat direction)."""
        if np.max(np.abs(z_mean - best.z)) <= SAME:
            return True
        promised = to_severity(gp.predict(z_mean)[0])
        known = min(best.objective_n, to_severity(gp.predict(best.z)[0]))
        return promised >= (1 - IMPROVEMENT) * known

    def proposals(self, gp: Surrogate, candidates: list[np.ndarray], count: int):
        """The next designs to simulate, the GP mean's minimum from the best design, and
        whether that minimum is settled at the best design."""
        best = self.best()
        out: list[tuple[np.ndarray, str, Prediction]] = []
        z_mean, at_best = None, False
        if best is not None:
            z_mean, _ = self.minimise(gp, best.z, 0.0)
            at_best = self.settled(gp, z_mean, best)
            if self.is_new(z_mean, []):
                out.append((z_mean, "surrogate minimum", Prediction(*gp.predict(z_mean))))
        bounds = [gp.predict(z) for z in candidates]
        order = np.argsort([m - EXPLORATION * s for m, s in bounds])
        refined = False
        for i in order:  # IPOPT from the candidate with the lowest bound; the next as they are
            if len(out) >= count or not self.is_new(candidates[i], [p[0] for p in out]):
                continue
            z_low, prediction = candidates[i], Prediction(*bounds[i])
            if not refined:
                refined = True
                z, _ = self.minimise(gp, candidates[i], EXPLORATION)
                if self.is_new(z, [p[0] for p in out]):
                    z_low, prediction = z, Prediction(*gp.predict(z))
            out.append((z_low, "exploration", prediction))
        return out, z_mean, at_best
