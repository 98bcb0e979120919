"""Robust design: the request's uncertainty sample, its cases and constraints, its statistic.

Sample-average approximation with common random numbers: one sample of the formation and
mud inputs (the sweeps' distributions and draws) and of the stabilizers' placement offsets
is drawn once, and every design is judged on that same sample. A design's objective is the
sample's mean or 90th percentile of the full-simulation contact severity; its
constraints are the nominal ones, or those of every sample at once (each sample's
parameters, each stabilizer at its drawn offset).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from documents.case import Case
from documents.requests.sweep import Samples
from documents.results.statistics import statistics
from model.build import BuiltModel
from model.windows import placed_case_parameters
from optimizer.design import design_case
from optimizer.problem import DesignProblem, build_problem, stacked_problem
from sweeps.points import draw, draws, point_case


def sample_statistic(name: str) -> Callable[[np.ndarray], float]:
    """The sample's `name` statistic (mean or p90) of its severities, N: the one the
    results state (results/statistics.py)."""
    return lambda severities: statistics(list(severities))[f"{name}_n"]


@dataclass(frozen=True)
class UncertaintySample:
    """The drawn inputs of every sample and each design variable's offset in it."""

    inputs: list[dict[str, float]]  # case fields of the sweeps' distributions
    offsets: np.ndarray  # samples x variables: placement offsets (0 but for stabilizers)
    statistic: str  # mean or p90


def uncertainty_sample(uncertainty, variables) -> UncertaintySample:
    n = uncertainty.count
    inputs = draw(Samples(count=n, seed=uncertainty.seed, distributions=uncertainty.distributions))
    offsets = np.zeros((n, len(variables)))
    placement = uncertainty.stabilizer_placement_m
    if placement is not None:
        rng = np.random.default_rng([uncertainty.seed, 1])  # apart from the inputs' stream
        for j, v in enumerate(variables):
            if v.stabilizer is not None:
                offsets[:, j] = draws(placement, rng, n)
    return UncertaintySample(inputs, offsets, uncertainty.statistic)


def sample_cases(case: Case, model: BuiltModel, variables, sample: UncertaintySample, x):
    """The case document of every sample at design x (inputs written, stabilizers offset)."""
    base = case.model_dump()
    return [
        design_case(
            Case.model_validate(point_case(base, inputs)), model, variables, x + dx
        ).model_dump()
        for inputs, dx in zip(sample.inputs, sample.offsets, strict=True)
    ]


def sample_problem(
    model: BuiltModel, request, variables, sample: UncertaintySample
) -> DesignProblem:
    """The constraints of every sample at once: each sample's parameters, shifted by its
    placement offsets (p = p0_i + D dx_i + D (x - x0))."""
    base = request.case.model_dump()
    problems = []
    for inputs, dx in zip(sample.inputs, sample.offsets, strict=True):
        p0 = placed_case_parameters(Case.model_validate(point_case(base, inputs)), model)
        for v, d in zip(variables, dx, strict=True):
            p0 = p0 + d * v.direction
        problems.append(build_problem(model, request, p0, variables))
    return stacked_problem(problems)
