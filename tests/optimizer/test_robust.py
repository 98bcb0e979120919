"""Robust design: the uncertainty block, its sample, every sample's constraints, and a robust
design that beats the nominal one where it is meant to: on a sample neither has seen."""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError

from documents.case import Case
from documents.requests.optimize import OptimizeRequest
from documents.results.statistics import statistics
from model.build import built_model, case_parameters
from model.examples import short_case
from optimizer.design import design_variables, design_vector
from optimizer.evaluate import simulate_design
from optimizer.problem import build_problem
from optimizer.robust import sample_cases, sample_problem, sample_statistic, uncertainty_sample
from optimizer.solve import design_model_case, optimize
from sweeps.executors import LocalPool
from tests.optimizer.requests import request

STABILIZER = {"stabilizer_positions_m": [{"stabilizer": 1, "min": 16.5, "max": 19.0}]}
UNCERTAINTY = {
    "count": 4,
    "seed": 3,
    "stabilizer_placement_m": {"kind": "uniform", "min": -0.3, "max": 0.3},
    "distributions": {
        "formation_axial_stiffness_n_m": {"kind": "lognormal", "mean": 1e8, "std": 3e7},
        "mud_density_kg_m3": {"kind": "normal", "mean": 1200, "std": 50},
    },
}


def robust_request(variables=STABILIZER, uncertainty=UNCERTAINTY, **sections) -> dict:
    return request(short_case(1.0), variables, uncertainty=uncertainty, **sections)


@pytest.mark.parametrize(
    "variables, uncertainty, loc",
    [
        (STABILIZER, {"count": 4}, ("uncertainty",)),
        (
            {"shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7}},
            {"stabilizer_placement_m": {"kind": "uniform", "min": -0.3, "max": 0.3}},
            ("uncertainty", "stabilizer_placement_m"),
        ),
    ],
)
def test_an_uncertainty_block_that_says_nothing_is_refused_at_its_field(
    variables, uncertainty, loc
):
    with pytest.raises(ValidationError) as err:
        OptimizeRequest.model_validate(robust_request(variables, uncertainty))
    assert any(e["loc"] == loc for e in err.value.errors())


def test_a_lognormal_placement_is_refused_at_its_field():
    """A placement offset is signed (above or below the design height): a lognormal one,
    whose draws are all positive, is an error at its field, not a normal draw."""
    lognormal = {"kind": "lognormal", "mean": 0.1, "std": 0.05}
    with pytest.raises(ValidationError) as err:
        OptimizeRequest.model_validate(
            robust_request(uncertainty={**UNCERTAINTY, "stabilizer_placement_m": lognormal})
        )
    assert [e["loc"] for e in err.value.errors()] == [
        ("uncertainty", "stabilizer_placement_m", "kind")
    ]


def test_the_robust_statistic_is_the_results_one():
    """The mean and p90 a robust design minimises are those its result states."""
    severities = np.array([5.0, 1.0, 3.0])
    assert sample_statistic("mean")(severities) == 3.0
    p90 = sample_statistic("p90")(severities)
    assert p90 == statistics(list(severities))["p90_n"] == pytest.approx(4.6)  # 3 + 0.8 * 2


@pytest.fixture(scope="module")
def setup():
    req = OptimizeRequest.model_validate(robust_request())
    model = built_model(design_model_case(req))
    variables = design_variables(req, model, case_parameters(req.case, model))
    return req, model, variables, uncertainty_sample(req.uncertainty, variables)


def test_the_sample_is_drawn_once_and_moves_only_stabilizers(setup):
    req, _, variables, sample = setup
    again = uncertainty_sample(req.uncertainty, variables)
    assert sample.inputs == again.inputs and np.array_equal(sample.offsets, again.offsets)
    assert len(sample.inputs) == 4
    assert np.all(np.abs(sample.offsets) <= 0.3) and np.any(sample.offsets != 0)
    assert {k for i in sample.inputs for k in i} == {
        "formation_axial_stiffness_n_m",
        "mud_density_kg_m3",
    }


def test_every_sample_constraints_are_those_of_its_own_case(setup):
    """The stacked constraints (each sample's parameters, shifted by its placement) equal
    the constraints built from each sample's case document at the offset design."""
    req, model, variables, sample = setup
    stacked = sample_problem(model, req, variables, sample)
    x = np.array([18.0])
    gaps = stacked.modal(x=x)["gaps"].full().ravel()
    per_sample = np.split(gaps, len(sample.inputs))
    frequencies = stacked.modal(x=x)["frequencies"].full().ravel()
    margins = np.split(np.array(stacked.margins, dtype=object), len(sample.inputs))
    docs = sample_cases(req.case, model, variables, sample, x)
    for doc, own, own_margins in zip(docs, per_sample, margins, strict=True):
        case = Case.model_validate(doc)
        direct = build_problem(model, req, case_parameters(case, model), variables)
        at_its_own = [variables[0].baseline]  # p = p0 of that case: no further move
        modal = direct.modal(x=at_its_own)
        np.testing.assert_allclose(own, modal["gaps"].full().ravel(), rtol=1e-9)
        # each stacked margin names its own sample's natural frequency
        direct_frequencies = modal["frequencies"].full().ravel()
        for stacked_margin, m in zip(own_margins, direct.margins, strict=True):
            assert frequencies[stacked_margin.natural] == pytest.approx(
                direct_frequencies[m.natural], rel=1e-9
            )


def _fresh_p90(req: OptimizeRequest, result, fresh_seed: int, pool) -> float:
    """p90 of the contact severity of the result's design over a fresh sample (N)."""
    fresh = req.uncertainty.model_copy(update={"seed": fresh_seed, "count": 8})
    model = built_model(design_model_case(req))
    variables = design_variables(req, model, case_parameters(req.case, model))
    x = design_vector(variables, result.design)
    cases = sample_cases(req.case, model, variables, uncertainty_sample(fresh, variables), x)
    severities = [
        run.contact_severity_n for _, run in pool.run(simulate_design, [(c,) for c in cases])
    ]
    return float(np.percentile(severities, 90))


def test_the_robust_design_has_a_lower_p90_on_a_fresh_sample_than_the_nominal_one():
    """Stabilizer 1 over the shared case's contact band (3 s, 15 mm eccentricity): the design
    chosen for the p90 over placements +-0.3 m beats the nominal design's p90 on a sample it
    never saw (measured 4932 against 5006 N)."""
    doc = request(
        short_case(3.0, eccentricity_m=0.015),
        STABILIZER,
        constraints={"resonance_margin": 0.02, "resonance_modes": 2, "rotary_harmonics": [1, 2, 3]},
        options={"starts": 4, "max_evaluations": 10},
    )
    placement = {"count": 6, "seed": 0, "statistic": "p90"}
    placement["stabilizer_placement_m"] = {"kind": "uniform", "min": -0.3, "max": 0.3}
    nominal_req = OptimizeRequest.model_validate(doc)
    robust_req = OptimizeRequest.model_validate({**doc, "uncertainty": placement})
    with LocalPool() as pool:
        nominal = optimize(nominal_req, executor=pool)
        robust = optimize(robust_req, executor=pool)
        assert robust.status in ("converged", "max_evaluations")
        chosen = [e for e in robust.evaluations if e.design == robust.design][0]
        assert chosen.sample.p90_n == pytest.approx(robust.objective.full_simulation_n)
        assert robust.evaluations[0].sample.count == 6  # the baseline's spread too
        assert _fresh_p90(robust_req, robust, 11, pool) < _fresh_p90(robust_req, nominal, 11, pool)
