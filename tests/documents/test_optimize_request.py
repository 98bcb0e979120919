"""The optimize request document: defaults and one-line errors naming the field."""

from __future__ import annotations

import pytest

from documents.loading import CaseError, load_document
from documents.requests.optimize import OptimizeRequest
from model.examples import short_case
from tests.optimizer.requests import request

EXAMPLE = "examples/requests/optimize-vertical-12in-vard.json"


def test_example_request_loads():
    req = load_document(EXAMPLE, OptimizeRequest)
    assert req.variables.stabilizer_positions_m[0].stabilizer == 1
    assert req.constraints.resonance_margin == 0.1 and req.options.starts == 4


def _error(doc: dict) -> str:
    with pytest.raises(Exception) as info:
        OptimizeRequest.model_validate(doc)
    from documents.errors import format_validation_error

    return format_validation_error(info.value)


@pytest.mark.parametrize(
    ("variables", "field"),
    [
        ({}, "variables"),
        (
            {"stabilizer_positions_m": [{"stabilizer": 7, "min": 10, "max": 30}]},
            "variables.stabilizer_positions_m[0].stabilizer",
        ),
        (
            {"stabilizer_positions_m": [{"stabilizer": 0, "min": 5, "max": 9}]},
            "variables.stabilizer_positions_m[0].stabilizer",
        ),
        ({"vard_frequency_hz": {"min": 30, "max": 20}}, "variables.vard_frequency_hz"),
        (
            {"shock_sub_stiffness_n_m": {"min": -1, "max": 20}},
            "variables.shock_sub_stiffness_n_m.min",
        ),
    ],
)
def test_bad_variables_name_the_field(variables, field):
    message = _error(request(short_case(), variables))
    assert message.startswith(field), message
    assert "\n" not in message


def test_stabilizer_without_collars_cannot_move():
    message = _error(
        request(short_case(), {"stabilizer_positions_m": [{"stabilizer": 0, "min": 5, "max": 9}]})
    )
    assert "collar on both sides" in message


def test_load_document_reports_the_path(tmp_path):
    path = tmp_path / "req.json"
    path.write_text('{"case": {}}')
    with pytest.raises(CaseError, match=str(path)):
        load_document(path, OptimizeRequest)
