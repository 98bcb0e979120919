"""Exact design derivatives (CasADi through the reduction and IDAS) against central differences.

Two designs: one free of contact, and one whose whirl goes through the wall (5x the shared
case's mass eccentricity), where the objective is the free-path severity.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from model.analysis import run_simulation
from model.build import built_model, case_parameters
from optimizer.design import design_case, design_variables
from optimizer.problem import build_problem
from optimizer.request import OptimizeRequest
from tests.optimizer.requests import request as design_request
from tests.optimizer.requests import short_case

VARIABLES = {
    "shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7},
    "vard_frequency_hz": {"min": 5, "max": 60},
    "stabilizer_positions_m": [{"stabilizer": 2, "min": 35, "max": 55}],
}
X0 = np.array([5e6, 25.0, 46.1])
STEPS = np.array([1e3, 5e-3, 5e-2])  # N/m, Hz, m: above the integrator noise, in the linear range
ECCENTRICITY_M = {"no contact": None, "contact": 0.025}


@pytest.fixture(scope="module", params=list(ECCENTRICITY_M))
def setup(request):
    doc = short_case(
        2.0,
        eccentricity_m=ECCENTRICITY_M[request.param],
        relative_tolerance=1e-11,
        absolute_tolerance=1e-11,
    )
    req = OptimizeRequest.model_validate(
        design_request(doc, VARIABLES, constraints={"resonance_modes": 2})
    )
    model = built_model(req.case)
    p0 = case_parameters(req.case, model)
    variables = design_variables(req, model, p0)
    return request.param, req, model, variables, build_problem(model, req, p0, variables)


def test_designs_are_what_they_say(setup):
    """The contact design touches the wall in the full simulation; the other does not."""
    kind, req, model, variables, problem = setup
    free = float(problem.response(x=X0)["severity"])
    true = run_simulation(design_case(req.case, model, variables, X0))[0].contact_severity_n
    assert (free > 0, true > 0) == ((kind == "contact"),) * 2


@pytest.mark.parametrize(
    "function, output",
    [
        ("response", "severity"),
        ("response", "amplitude"),
        ("modal", "frequencies"),
        ("modal", "gaps"),
        ("modal", "supports"),
    ],
)
def test_gradient_matches_central_differences(setup, function, output):
    """Free-path severity and bit-force amplitude (through IDAS), frequencies, margins, supports.

    Fourth-order central differences: steps large enough to stand above the integrator's
    noise, with a truncation error of O(h^4).
    """
    problem = setup[-1]
    x = ca.MX.sym("x", 3)
    y = getattr(problem, function)(x=x)[output]
    value = ca.Function("v", [x], [y])
    jac = ca.Function("j", [x], [ca.jacobian(y, x)], {"ad_weight": 0})(X0).full()
    for i, h in enumerate(STEPS):
        e = np.zeros(3)
        e[i] = h
        f = {k: value(X0 + k * e).full().ravel() for k in (-2, -1, 1, 2)}
        fd = (f[-2] - 8 * f[-1] + 8 * f[1] - f[2]) / (12 * h)
        scale = np.abs(fd).max() + np.abs(jac[:, i]).max()
        if not jac[:, i].any() and np.abs(fd).max() <= 1e-12 * np.abs(f[1]).max():
            continue  # independent of this variable (support heights of the shock sub)
        np.testing.assert_allclose(jac[:, i], fd, rtol=1e-3, atol=1e-3 * scale)
