"""The bounded built-model and integrator caches (model/build.py): the limits hold, and an
evicted model or integrator, and a rebuilt one, give the same numbers to the last bit."""

from __future__ import annotations

import numpy as np
import pytest

from documents.loading import parse_case
from model.analysis import run_simulation
from model.build import built_model, case_parameters, limit_caches, model_bytes
from model.cache import CacheLimits
from model.examples import short_case
from model.simulate import integrate


@pytest.fixture
def limits():
    """Set this process's cache limits for a test; the defaults again after it."""
    yield lambda **changes: limit_caches(CacheLimits(**changes))
    limit_caches(CacheLimits())


def _trajectory(model, case, duration_s: float) -> np.ndarray:
    traj, _, _ = integrate(model, case_parameters(case, model), duration_s, 100.0, 1e-6, 1e-6)
    assert traj.success
    return np.hstack([traj.q, traj.qd])


def test_simulations_of_many_durations_keep_at_most_the_limit_of_integrators(limits):
    limits(integrators=3)
    for duration_s in (0.1, 0.15, 0.2, 0.25, 0.3):
        result, _ = run_simulation(parse_case(short_case(duration_s)))
        assert result.success
    model = built_model(parse_case(short_case(0.1)))
    assert len(model.integrators) == 3
    limits(integrators=16, integrator_bytes=model.integrators.nbytes // 2)
    assert len(model.integrators) == 1  # new limits reach the models already kept


def test_an_evicted_integrator_keeps_working_and_its_rebuild_gives_the_same_numbers(limits):
    limits(integrators=1)
    case = parse_case(short_case(0.2))
    model = built_model(case)
    first = _trajectory(model, case, 0.2)
    held, _ = model.integrator(0.2, 21, 1e-6, 1e-6)
    _trajectory(model, case, 0.3)  # evicts the 0.2 s integrator
    assert model.integrator(0.2, 21, 1e-6, 1e-6)[0] is not held
    assert np.array_equal(_trajectory(model, case, 0.2), first)
    data, reduced = model.data(case_parameters(case, model))
    assert np.array_equal(held(x0=first[0], p=data)["xf"].full().T, first)


def test_an_evicted_model_keeps_working_and_its_rebuild_gives_the_same_numbers(limits):
    limits(models=1)
    case = parse_case(short_case(0.2))
    held = built_model(case)
    first = _trajectory(held, case, 0.2)
    doc = short_case(0.2)
    doc["simulation"]["lateral_modes"] = 4
    other = parse_case(doc)
    built_model(other)  # another structure: evicts the first
    rebuilt = built_model(case)
    assert rebuilt is not held
    assert np.array_equal(_trajectory(rebuilt, case, 0.2), first)
    assert np.array_equal(_trajectory(held, case, 0.3)[:21], _trajectory(rebuilt, case, 0.3)[:21])


def test_the_model_bytes_estimate_is_near_the_size_of_its_serialized_functions():
    model = built_model(parse_case(short_case(0.2)))
    eq = model.equations
    functions = (model.reducer.reduce, eq.energy, eq.linear, eq.static_force, eq.static_jacobian)
    serialized = sum(len(f.serialize()) for f in functions)  # reduce holds the Ritz function
    assert 0.8 < model_bytes(model) / serialized < 1.25
