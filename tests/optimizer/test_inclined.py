"""The optimizer in an inclined hole: the bit side-force window (the BHA's tendency) and
the lateral margins about the resting state, with exact derivatives through the static
solve; a design that holds angle while it lowers the vibration severity."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from documents.requests.optimize import OptimizeRequest
from model.analysis import run_modes, run_simulation
from model.build import built_model
from model.examples import short_case
from model.windows import placed_case_parameters
from optimizer.design import design_variables
from optimizer.problem import build_problem
from optimizer.solve import design_model_case, optimize
from tests.optimizer.requests import request
from tests.optimizer.test_gradients import _central

VARIABLES = {
    "shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7},
    "vard_frequency_hz": {"min": 5, "max": 60},
    "stabilizer_positions_m": [{"stabilizer": 1, "min": 10, "max": 34}],
}
HOLD = {"min": -500.0, "max": 500.0}


def _request(duration_s: float = 2.0, **sections) -> dict:
    case = short_case(duration_s)
    case["wellbore"]["inclination_deg"] = 30.0
    constraints = {"resonance_modes": 2, "bit_side_force_n": HOLD}
    return request(case, VARIABLES, constraints=constraints, **sections)


@pytest.fixture(scope="module")
def problem():
    req = OptimizeRequest.model_validate(_request())
    model = built_model(design_model_case(req))
    p0 = placed_case_parameters(req.case)
    variables = design_variables(req, model, p0)
    return req, variables, build_problem(model, req, p0, variables)


@pytest.mark.parametrize("output", ["bit_side_force", "frequencies"])
def test_static_gradients_match_central_differences(problem, output):
    """d(bit side force)/dx and d(frequencies about the resting state)/dx, exact through
    the static solve, against 4th-order central differences (1e-3), at the baseline:
    spans 2 and 3 rest on the low side."""
    _, _, prob = problem
    x0 = np.array([5e6, 25.0, 17.6])
    steps = np.array([1e3, 5e-3, 5e-3])
    x = ca.MX.sym("x", 3)
    y = prob.modal(x=x)[output]
    value = ca.Function("v", [x], [y])
    jac = ca.Function("j", [x], [ca.jacobian(y, x)])(x0).full()
    fd = _central(lambda v: value(v).full(), x0, steps)
    assert np.abs(jac[:, 2]).max() > 0  # the stabilizer moves both
    scale = np.abs(fd).max(axis=0) + np.abs(jac).max(axis=0)
    np.testing.assert_allclose(jac, fd, rtol=1e-3, atol=1e-6 * scale.max())


def test_the_constraints_are_the_simulated_static_state(problem):
    """The side force and the lateral frequencies the optimizer constrains are those
    `bha modes` reports for the design's case (the case's own resolution)."""
    req, variables, prob = problem
    modal = prob.modal(x=np.array([v.baseline for v in variables]))
    modes = run_modes(req.case)
    assert float(modal["bit_side_force"]) == pytest.approx(
        modes.static.supports[0].side_force_n, rel=1e-9
    )
    lateral = modal["frequencies"].full().ravel()[-2:]
    np.testing.assert_allclose(lateral, modes.natural_frequencies_hz.lateral[:2], rtol=1e-9)


def test_a_design_that_holds_angle_and_vibrates_less():
    """At 30 degrees the shared BHA drops angle (bit side force -3.5 kN); asked to hold
    (|F_bit| <= 500 N) the optimizer moves stabilizer 1 up and lowers the vibration
    severity; its case re-simulates to the reported figures. 6 s (window 3-6 s): the
    forced response's start rings down at the mud's rate (time constant 5.3 s), and in a
    2 s run the window measures that (baseline 2471 N, hold designs 2720-2750 N); at 6 s
    the baseline is 1782 N and the three screened designs, all holding, 2563, 1300 and
    1178 N (the budget of 4 spent on them and the baseline)."""
    options = {"starts": 3, "max_evaluations": 4}
    req = OptimizeRequest.model_validate(_request(6.0, options=options))
    result = optimize(req)
    assert result.status in ("converged", "max_evaluations"), result.message
    assert result.objective.quantity == "vibration_severity_n"
    baseline, optimized = result.baseline, result.optimized
    assert baseline.static.supports[0].side_force_n < -2000  # drops angle
    side = optimized.static.supports[0].side_force_n
    assert HOLD["min"] * (1 + 1e-6) <= side <= HOLD["max"] * (1 + 1e-6)
    assert optimized.vibration_severity_n < baseline.vibration_severity_n
    again, _ = run_simulation(result.case)
    assert again.static.supports[0].side_force_n == pytest.approx(side, rel=1e-9)
    assert again.vibration_severity_n == pytest.approx(optimized.vibration_severity_n, rel=0.01)
