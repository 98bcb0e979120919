"""Exact design derivatives (CasADi through the reduction and IDAS) against central differences."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from model.build import built_model, case_parameters
from optimizer.design import design_variables
from optimizer.problem import build_problem
from optimizer.request import OptimizeRequest
from tests.optimizer.requests import request, short_case

VARIABLES = {
    "shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7},
    "vard_frequency_hz": {"min": 5, "max": 60},
    "stabilizer_positions_m": [{"stabilizer": 2, "min": 35, "max": 55}],
}
X0 = np.array([5e6, 25.0, 46.1])
STEPS = np.array([1e3, 5e-4, 5e-2])  # N/m, Hz, m: above the integrator noise, in the linear range


@pytest.fixture(scope="module")
def problem():
    doc = short_case(2.0, relative_tolerance=1e-9, absolute_tolerance=1e-9)
    req = OptimizeRequest.model_validate(
        request(doc, VARIABLES, constraints={"resonance_modes": 2})
    )
    model = built_model(req.case)
    p0 = case_parameters(req.case, model)
    return build_problem(model, req, p0, design_variables(req, model, p0))


@pytest.mark.parametrize("output", ["amplitude", "frequencies", "gaps", "supports"])
def test_gradient_matches_central_differences(problem, output):
    """Bit-force amplitude (through IDAS), natural frequencies, margins, support heights."""
    x = ca.MX.sym("x", 3)
    y = problem.evaluate(x=x)[output]
    value = ca.Function("v", [x], [y])
    jac = ca.Function("j", [x], [ca.jacobian(y, x)], {"ad_weight": 0})(X0).full()
    for i, h in enumerate(STEPS):
        e = np.zeros(3)
        e[i] = h
        fd = (value(X0 + e).full() - value(X0 - e).full()).ravel() / (2 * h)
        scale = np.abs(fd).max() + np.abs(jac[:, i]).max()
        if scale == 0:
            continue  # e.g. support heights do not depend on the shock sub
        np.testing.assert_allclose(jac[:, i], fd, rtol=1e-3, atol=1e-3 * scale)
