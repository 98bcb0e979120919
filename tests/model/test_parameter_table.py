"""The parameter table drives every map between the case and the parameters: the packed
vector, a case's values, a sweep point's case and a design's case."""

from __future__ import annotations

import copy
from types import SimpleNamespace

import numpy as np
import pytest

from documents.case import Case
from documents.quantities import si_unit
from documents.requests.optimize import OptimizeRequest, Variables
from documents.requests.sweep import Distributions, Grid
from model.examples import example_case
from model.layout import build_layout
from model.parameter_table import PARAMETERS, TABLE
from model.parameters import case_values, derived_values, pack, parameter_sizes
from optimizer.design import design_case, design_variables
from sweeps.points import point_case

FIELDS = [row for row in TABLE if row.path is not None]


def _moved(value):
    """Another valid value of a field: a quarter more and one more (each of a list's)."""
    if isinstance(value, list):
        return [_moved(v) for v in value]
    return value * 1.25 + 1.0


@pytest.mark.parametrize("row", FIELDS, ids=[row.name for row in FIELDS])
def test_each_field_round_trips_case_to_value_to_case(row):
    """case -> value -> case gives the same document; a value written at the path is the
    one read back, and the case's parameter of that name and no other changes with it."""
    case = example_case()
    doc = case.model_dump()
    value = row.read(case)
    assert row.read(doc) == value  # the validated case and its document agree
    again = copy.deepcopy(doc)
    row.write(again, value)
    assert again == doc
    row.write(again, _moved(value))
    moved = Case.model_validate(again)
    assert row.read(moved) == _moved(value)
    before = case_values(case, build_layout(case))
    after = case_values(moved, build_layout(moved))
    for other in FIELDS:
        if other.size is None:
            continue
        expected = _moved(value) if other is row else before[other.name]
        assert after[other.name] == expected, other.name


def test_a_tool_the_case_lacks_gives_zero():
    doc = example_case().model_dump()
    doc["string"] = [c for c in doc["string"] if c["kind"] not in ("shock_sub", "vard_tool")]
    case = Case.model_validate(doc)
    for name in ("shock_sub_stiffness_n_m", "vard_frequency_hz", "vard_force_amplitude_n"):
        assert PARAMETERS[name].read(case) == 0.0


def test_the_packed_vector_is_the_table_in_order():
    case = example_case()
    layout = build_layout(case)
    sizes = parameter_sizes(layout)
    assert list(sizes) == [row.name for row in TABLE if row.size is not None]
    assert sizes["lengths_m"] == len(case.string)
    assert sizes["hertz_stiffness_n_m1_5"] == sizes["station_clearance_m"] == layout.station_count
    derived = [row.name for row in TABLE if row.path is None]
    assert sorted(derived_values(case, layout)) == sorted(derived)
    assert pack(layout, case_values(case, layout)).size == sum(sizes.values())


def test_the_units_are_those_the_names_carry():
    for row in TABLE:
        assert row.unit == (si_unit(row.name) or "1"), row.name


def test_the_requests_sweep_and_design_what_the_table_says():
    """The sweep request's grid and sample inputs and the optimize request's design values
    are the table's sweepable and design rows (the requests are documents: they cannot
    import the table, so this test holds them to it)."""
    assert set(Grid.model_fields) == {row.name for row in TABLE if row.sweep == "grid"}
    assert set(Distributions.model_fields) == {row.name for row in TABLE if row.sweep == "sample"}
    design = {row.name for row in TABLE if row.design is not None}
    assert set(Variables.model_fields) == design | {"stabilizer_positions_m"}


@pytest.mark.parametrize("row", [r for r in TABLE if r.sweep], ids=lambda r: r.name)
def test_a_sweep_point_writes_its_input_at_the_tables_path(row):
    doc = example_case().model_dump(mode="json")
    value = _moved(row.read(doc))
    expected = copy.deepcopy(doc)
    row.write(expected, value)
    assert point_case(doc, {row.name: value}) == expected
    assert row.read(Case.model_validate(expected)) == value


def test_a_design_writes_each_value_at_the_tables_path():
    case = example_case()
    design = [row for row in TABLE if row.design is not None]
    req = OptimizeRequest.model_validate(
        {
            "case": case.model_dump(),
            "variables": {row.name: {"min": 1.0, "max": 1e9} for row in design},
        }
    )
    layout = build_layout(req.case)
    model = SimpleNamespace(layout=layout)  # what the design maps read of a built model
    p0 = pack(layout, case_values(req.case, layout))
    variables = design_variables(req, model, p0)
    assert [v.key for v in variables] == [row.name for row in design]
    assert [v.logarithmic for v in variables] == [row.design == "log" for row in design]
    x = np.array([_moved(row.read(case)) for row in design])
    designed = design_case(req.case, model, variables, x)
    for row, value in zip(design, x, strict=True):
        assert row.read(designed) == value
    untouched = [row for row in FIELDS if row.design is None]
    assert [row.read(designed) for row in untouched] == [row.read(case) for row in untouched]
