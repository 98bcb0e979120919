"""Exact design derivatives (CasADi) against central differences, and what they differentiate.

The constraints (frequencies, margins, supports, bit-force amplitude) through the
reduction, with no time integration; the objective, the surrogate of the full-simulation
severity, at designs in contact (5x the shared case's mass eccentricity).
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from documents.requests.optimize import OptimizeRequest
from model.analysis import run_simulation
from model.build import built_model, case_parameters
from model.examples import short_case
from optimizer.design import design_case, design_variables
from optimizer.problem import build_problem
from optimizer.search import to_y
from optimizer.surrogate import expressions, fit, parameter_count
from tests.optimizer.requests import request as design_request

VARIABLES = {
    "shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7},
    "vard_frequency_hz": {"min": 5, "max": 60},
    "stabilizer_positions_m": [{"stabilizer": 2, "min": 35, "max": 55}],
}
X0 = np.array([5e6, 25.0, 46.1])
STEPS = np.array([1e3, 5e-3, 5e-2])  # N/m, Hz, m: in the linear range
CONTACT_ECCENTRICITY_M = 0.025


@pytest.fixture(scope="module")
def setup():
    doc = short_case(2.0, eccentricity_m=CONTACT_ECCENTRICITY_M)
    req = OptimizeRequest.model_validate(
        design_request(doc, VARIABLES, constraints={"resonance_modes": 2})
    )
    model = built_model(req.case)
    p0 = case_parameters(req.case, model)
    variables = design_variables(req, model, p0)
    return req, model, variables, build_problem(model, req, p0, variables)


def _central(value, x0: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """Fourth-order central differences, one column per variable."""
    cols = []
    for i, h in enumerate(steps):
        e = np.zeros(x0.size)
        e[i] = h
        f = {k: np.atleast_1d(value(x0 + k * e)).ravel() for k in (-2, -1, 1, 2)}
        cols.append((f[-2] - 8 * f[-1] + 8 * f[1] - f[2]) / (12 * h))
    return np.array(cols).T


@pytest.mark.parametrize("output", ["frequencies", "gaps", "spacing", "amplitude"])
def test_constraint_gradients_match_central_differences(setup, output):
    problem = setup[-1]
    x = ca.MX.sym("x", 3)
    y = problem.modal(x=x)[output]
    value = ca.Function("v", [x], [y])
    jac = ca.Function("j", [x], [ca.jacobian(y, x)])(X0).full()
    fd = _central(lambda v: value(v).full(), X0, STEPS)
    for i in range(3):
        if not jac[:, i].any() and np.abs(fd[:, i]).max() <= 1e-9 * np.abs(value(X0).full()).max():
            continue  # independent of this variable (the spacing, of the shock sub)
        scale = np.abs(fd[:, i]).max() + np.abs(jac[:, i]).max()
        np.testing.assert_allclose(jac[:, i], fd[:, i], rtol=1e-3, atol=1e-3 * scale)


def test_bit_amplitude_is_the_simulated_one(setup):
    """The frequency response of the reduced axial model gives the full simulation's steady
    VARD harmonic of the bit force (the nonlinear coupling moves it by well under 2 %)."""
    req, model, variables, problem = setup
    run, _ = run_simulation(design_case(req.case, model, variables, X0))
    linear = float(problem.modal(x=X0)["amplitude"])
    assert linear == pytest.approx(run.bit_force.dynamic_amplitude_n, rel=0.02)


@pytest.fixture(scope="module")
def contact_surrogate(setup):
    """The GP of y = log(1 + S / 100 N) over six fully simulated designs, all in contact."""
    req, model, variables, _ = setup
    z = np.array([[0.45, 0.36, 0.5], [0.6, 0.3, 0.45], [0.35, 0.5, 0.55], [0.5, 0.2, 0.6],
                  [0.55, 0.45, 0.4], [0.4, 0.4, 0.35]])  # fmt: skip
    severities = []
    for zi in z:
        x = [v.physical(u) for v, u in zip(variables, zi, strict=True)]
        run, _ = run_simulation(design_case(req.case, model, variables, x))
        severities.append(run.contact_severity_n)
    assert min(severities) > 0  # designs in contact
    return z, fit(z, np.array([to_y(s) for s in severities]))


def test_surrogate_expressions_are_its_prediction(contact_surrogate):
    """The CasADi mean and std IPOPT descends equal the GP's numpy prediction."""
    z, gp = contact_surrogate
    capacity = 10
    zs, ps = ca.MX.sym("z", 3), ca.MX.sym("p", parameter_count(capacity, 3))
    f = ca.Function("gp", [zs, ps], list(expressions(zs, ps, capacity)))
    for point in [z[0], np.array([0.5, 0.5, 0.5]), np.array([0.1, 0.9, 0.2])]:
        mean, std = (float(v) for v in f(point, gp.parameters(capacity)))
        expected_mean, expected_std = gp.predict(point)
        assert mean == pytest.approx(expected_mean, rel=1e-9)
        # at a training design the variance is a difference of near-equal terms: round-off
        assert std == pytest.approx(expected_std, rel=1e-9, abs=1e-8 * gp.scale)


@pytest.mark.parametrize("kappa", [0.0, 2.0])
def test_objective_gradient_matches_central_differences_in_contact(contact_surrogate, kappa):
    """mean - kappa std of the surrogate, at a design in contact and between designs."""
    z, gp = contact_surrogate
    capacity = 8
    zs = ca.MX.sym("z", 3)
    mean, std = expressions(zs, ca.DM(gp.parameters(capacity)), capacity)
    objective = ca.Function("f", [zs], [mean - kappa * std])
    gradient = ca.Function("g", [zs], [ca.gradient(mean - kappa * std, zs)])
    for point in [z[0] + 1e-3, np.array([0.48, 0.33, 0.47])]:
        fd = _central(lambda v: float(objective(v)), point, np.full(3, 1e-4)).ravel()
        np.testing.assert_allclose(gradient(point).full().ravel(), fd, rtol=1e-3, atol=1e-6)
