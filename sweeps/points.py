"""The points of a sweep: the grid's full product times the Monte Carlo sample, each a set
of input values, and the case document of a point."""

from __future__ import annotations

import copy
import math

import numpy as np

from documents.requests.sweep import Distribution, Samples, SweepRequest
from documents.results.statistics import grid_product
from model.parameter_table import PARAMETERS


def grid_axes(request: SweepRequest) -> dict[str, list[float]]:
    """The grid's inputs and values, in the request's order (empty without a grid)."""
    return {} if request.grid is None else request.grid.model_dump(exclude_none=True)


def draws(distribution: Distribution, rng: np.random.Generator, count: int) -> np.ndarray:
    """``count`` draws of one distribution from ``rng``: uniform on [min, max], normal with
    the mean and std, lognormal with the mean and std of the draws themselves (a positive
    quantity's: the request refuses it where a quantity may be negative)."""
    if distribution.kind == "uniform":
        return rng.uniform(distribution.min, distribution.max, count)
    if distribution.kind == "normal":
        return rng.normal(distribution.mean, distribution.std, count)
    sigma2 = math.log1p((distribution.std / distribution.mean) ** 2)
    mu = math.log(distribution.mean) - sigma2 / 2
    return rng.lognormal(mu, math.sqrt(sigma2), count)


def draw(samples: Samples) -> list[dict[str, float]]:
    """``samples.count`` reproducible draws (numpy PCG64 from ``seed``), inputs in the
    order of the Distributions fields."""
    rng = np.random.default_rng(samples.seed)
    columns = {
        name: draws(d, rng, samples.count) for name, d in samples.distributions if d is not None
    }
    return [{k: float(v[i]) for k, v in columns.items()} for i in range(samples.count)]


def points(request: SweepRequest) -> list[dict[str, float]]:
    """Every point's inputs: grid product (first input outermost), each at every sample."""
    grid = grid_product(grid_axes(request))
    sample = [{}] if request.samples is None else draw(request.samples)
    return [{**g, **s} for g in grid for s in sample]


def point_case(case: dict, inputs: dict[str, float]) -> dict:
    """The case document with the point's inputs written in at their case paths
    (model/parameter_table.py; validated by the caller)."""
    doc = copy.deepcopy(case)
    for name, value in inputs.items():
        PARAMETERS[name].write(doc, value)
    return doc
