"""The design map: p(x) of the built model equals the parameters of the design's own case."""

from __future__ import annotations

import numpy as np

from documents.requests.optimize import OptimizeRequest
from model.build import built_model, case_parameters
from model.examples import short_case
from optimizer.design import design_case, design_variables, parameters_at
from tests.optimizer.requests import request


def test_design_case_has_the_design_parameters():
    req = OptimizeRequest.model_validate(
        request(
            short_case(),
            {
                "shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7},
                "vard_frequency_hz": {"min": 5, "max": 60},
                "stabilizer_positions_m": [
                    {"stabilizer": 1, "min": 10, "max": 30},
                    {"stabilizer": 2, "min": 35, "max": 55},
                ],
            },
        )
    )
    model = built_model(req.case)
    p0 = case_parameters(req.case, model)
    variables = design_variables(req, model, p0)
    x = np.array([2e7, 31.0, 21.0, 40.0])
    case = design_case(req.case, model, variables, x)
    np.testing.assert_allclose(case_parameters(case, model), parameters_at(variables, p0, x))
    lengths = [c.length_m for c in case.string]
    assert sum(lengths) == __import__("pytest").approx(sum(c.length_m for c in req.case.string))
    stabs = [i for i, c in enumerate(case.string) if c.kind == "stabilizer"]
    centres = [sum(lengths[:i]) + lengths[i] / 2 for i in stabs]
    np.testing.assert_allclose(centres[1:3], [21.0, 40.0])
