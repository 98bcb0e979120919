"""The resonance margins (model.margins): hand-computed values, and one list for the
model's results and the optimizer's constraints."""

from __future__ import annotations

import numpy as np
import pytest

from documents.case import Resonance
from documents.requests.optimize import OptimizeRequest
from documents.results.simulation import NaturalFrequencies
from model.analysis import run_modes
from model.build import built_model, case_parameters
from model.examples import short_case
from model.margins import margin_pairs
from model.outputs import resonance
from optimizer.design import design_variables
from optimizer.problem import build_problem
from optimizer.solve import design_model_case, margins_at
from tests.optimizer.requests import request


def test_margins_by_hand():
    """f_n = 10 Hz axial, 2 Hz lateral; 60 rpm (1 Hz per harmonic), VARD 4 Hz: the
    lateral mode sits on rotary x2 and, at twice its frequency, on the VARD frequency
    (the principal parametric resonance): both margins 0; the axial mode is 0.6 from the
    VARD and 0.9, 0.8 from rotary x1, x2."""
    freqs = NaturalFrequencies(axial=[10.0], lateral=[2.0, 2.0], lateral_per_mode=[2.0])
    check = resonance(freqs, Resonance(modes=1, rotary_harmonics=[1, 2]), 60.0, 4.0)
    got = {
        (m.family, m.mode, m.excitation.kind, m.excitation.harmonic): (
            m.excitation_frequency_hz,
            m.margin,
        )
        for m in check.margins
    }
    assert got == {
        ("axial", 1, "vard", None): (4.0, pytest.approx(0.6)),
        ("axial", 1, "rotary", 1): (1.0, pytest.approx(0.9)),
        ("axial", 1, "rotary", 2): (2.0, pytest.approx(0.8)),
        ("lateral", 1, "rotary", 1): (1.0, pytest.approx(0.5)),
        ("lateral", 1, "rotary", 2): (2.0, 0.0),
        ("lateral", 1, "vard_parametric", None): (4.0, 0.0),
    }
    assert not check.satisfied and check.binding.margin == 0.0


def test_pairs_are_axial_first_in_mode_order():
    pairs = margin_pairs(2, 1, [3], vard=True)
    assert [(p.family, p.mode, p.excitation, p.harmonic, p.factor) for p in pairs] == [
        ("axial", 1, "vard", None, 1.0),
        ("axial", 1, "rotary", 3, 1.0),
        ("axial", 2, "vard", None, 1.0),
        ("axial", 2, "rotary", 3, 1.0),
        ("lateral", 1, "rotary", 3, 1.0),
        ("lateral", 1, "vard_parametric", None, 2.0),
    ]


@pytest.mark.parametrize("vard_force_amplitude_n", [20e3, 0.0])
def test_the_optimizer_holds_the_margins_the_model_reports(vard_force_amplitude_n):
    """The shared case's baseline: every margin the optimizer constrains is one `bha
    modes` reports, by the same name, frequency and value; a VARD tool that does not
    excite (force amplitude 0) has its frequency held from nothing in either."""
    case = short_case()
    for component in case["string"]:
        if component["kind"] == "vard_tool":
            component["force_amplitude_n"] = vard_force_amplitude_n
    variables = {"vard_frequency_hz": {"min": 5, "max": 60}}
    constraints = {"resonance_modes": 2, "rotary_harmonics": [1, 2]}
    req = OptimizeRequest.model_validate(request(case, variables, constraints=constraints))
    model = built_model(design_model_case(req))
    p0 = case_parameters(req.case, model)
    variables = design_variables(req, model, p0)
    problem = build_problem(model, req, p0, variables)
    ours = margins_at(problem, np.array([v.baseline for v in variables]), 0.1)
    doc = req.case.model_dump()
    doc["resonance"] = {"margin": 0.1, "modes": 2, "rotary_harmonics": [1, 2]}
    modes = run_modes(type(req.case).model_validate(doc))
    reported = {(m.family, m.mode, m.excitation): m for m in modes.resonance.margins}
    assert {(m.family, m.mode, m.excitation) for m in ours} == set(reported)
    assert any(m.excitation.kind == "vard" for m in ours) == (vard_force_amplitude_n > 0)
    for m in ours:
        theirs = reported[(m.family, m.mode, m.excitation)]
        assert m.natural_frequency_hz == pytest.approx(theirs.natural_frequency_hz, rel=1e-5)
        assert m.excitation_frequency_hz == pytest.approx(theirs.excitation_frequency_hz)
        assert m.margin == pytest.approx(theirs.margin, rel=1e-4)
