"""model.resting's bound against the FE model's static state, and what it builds."""

from __future__ import annotations

import json

import numpy as np
import pytest

import reference as fe
from documents.loading import parse_case
from model.build import built_model
from model.examples import CASES_DIR
from model.layout import build_layout
from model.reduction import WINDOW_MODES
from model.resting import spans_that_may_rest

BHAS = ("vertical-12in-vard", "vertical-17in-five-stab", "vertical-8in-three-stab")


def _document(name: str, degrees: float, **changes) -> dict:
    doc = json.loads((CASES_DIR / f"{name}.json").read_text())
    doc["wellbore"]["inclination_deg"] = degrees
    doc["operation"].update(changes)
    return doc


@pytest.mark.parametrize("name", BHAS)
@pytest.mark.parametrize("degrees", [2.0, 10.0, 45.0, 90.0])
def test_every_span_the_fe_model_rests_is_one_that_may_rest(name, degrees):
    """The pinned-pinned beam-column bound flags every span resting in the FE static state
    (P-Delta, Hertz at every node: independent of the project's model), at and off the
    example's weight on bit."""
    for wob in (None, 0.0):
        doc = _document(name, degrees, **({} if wob is None else {"weight_on_bit_n": wob}))
        case = parse_case(doc)
        flagged = spans_that_may_rest(case, build_layout(case))
        theirs = fe.static_state(doc, mesh_m=0.1)["spans"]
        resting = {s["span"] for s in theirs if s["resting_wall_force_n"] > 0}
        assert resting <= set(flagged), (wob, resting, flagged)


def test_a_uniform_pinned_span_is_flagged_at_its_closed_form_sag():
    """One 20 m collar between the bit and a stabilizer of its own section, no weight on
    bit: the bound is 5 q L^4 / 384 EI with q = w_b sin(alpha), so the span is flagged from
    the inclination at which that reaches the clearance, and not below it."""
    doc = _document("vertical-12in-vard", 0.0, weight_on_bit_n=0.0)
    collar = next(c for c in doc["string"] if c["kind"] == "collar")
    section = {k: collar[k] for k in ("outer_diameter_m", "inner_diameter_m")}
    bit = dict(doc["string"][0], **section)
    stabilizer = dict(next(c for c in doc["string"] if c["kind"] == "stabilizer"), **section)
    doc["string"] = [bit, dict(collar, length_m=20.0), stabilizer, *doc["string"][-2:]]
    span = bit["length_m"] + 20.0 + stabilizer["length_m"] / 2
    do, di = section["outer_diameter_m"], section["inner_diameter_m"]
    ei = 2.1e11 * np.pi / 64 * (do**4 - di**4)
    w_b = (7850 - doc["wellbore"]["mud_density_kg_m3"]) * 9.81 * np.pi / 4 * (do**2 - di**2)
    clearance = (doc["wellbore"]["hole_diameter_m"] - do) / 2
    threshold = np.degrees(np.arcsin(clearance * 384 * ei / (5 * w_b * span**4)))
    assert 1 < threshold < 89
    for degrees, expected in ((threshold * 0.99, ()), (threshold * 1.01, (0,))):
        doc["wellbore"]["inclination_deg"] = degrees
        case = parse_case(doc)
        assert spans_that_may_rest(case, build_layout(case)) == expected


def test_spans_that_may_rest_get_window_modes_in_the_place_of_eigenmodes():
    """The shared case at 30 degrees flags spans 2 and 3: 16 - 2 x 3 = 10 eigenmodes, 6
    window modes and the gravity mode, 17 lateral coordinates per plane as at 0 degrees
    (16); at the 8 lateral modes of the optimizer's design model, half of them stay."""
    case = parse_case(_document("vertical-12in-vard", 30.0))
    model = built_model(case)
    assert model.layout.window_spans == (2, 3)
    assert model.resolution.lateral_modes == 16 - 2 * WINDOW_MODES
    assert model.equations.lateral_count == 17
    doc = _document("vertical-12in-vard", 30.0)
    doc["simulation"] = {"lateral_modes": 8}
    coarse = built_model(parse_case(doc))
    assert coarse.resolution.lateral_modes == 4
    assert coarse.equations.lateral_count == 4 + 2 * WINDOW_MODES + 1
