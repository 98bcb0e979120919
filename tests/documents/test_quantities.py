"""Quantities with units on input (documents/quantities.py): each oilfield unit against its
definition, a case written in field units against its SI twin converted by hand, and every
way a quantity can be wrong refused at its field."""

from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest
from pydantic import ValidationError

from documents.case import Case
from documents.loading import CaseError, parse_case
from documents.quantities import BOUND_KEYS, from_field_units, si_unit, to_field_units
from documents.requests.optimize import OptimizeRequest
from documents.requests.sweep import SweepRequest
from model.analysis import run_modes, run_simulation
from model.examples import CASES_DIR

FIELD_CASE = CASES_DIR / "field-units-8in-rotary.json"
LBF = 0.45359237 * 9.80665  # N: the avoirdupois pound (kg) under standard gravity
INCH, FOOT, GALLON = 0.0254, 0.3048, 231 * 0.0254**3  # m, m, m^3 (US gallon, 231 in^3)
BY_HAND = {  # SI per unit, from the definitions above, not from pint
    "in": INCH,
    "ft": FOOT,
    "mm": 1e-3,
    "lbf": LBF,
    "klbf": 1e3 * LBF,
    "ksi": 1e3 * LBF / INCH**2,
    "ppg": 0.45359237 / GALLON,
    "klbf/in": 1e3 * LBF / INCH,
    "lbf*s/in": LBF / INCH,
    "ft·lbf": FOOT * LBF,
    "Hz": 1.0,
}


def by_hand(value):
    """The document with every quantity converted with BY_HAND."""
    if isinstance(value, dict) and set(value) == {"value", "unit"}:
        return value["value"] * BY_HAND[value["unit"]]
    if isinstance(value, str) and value.split(" ", 1)[-1] in BY_HAND:
        number, unit = value.split(" ", 1)
        return float(number) * BY_HAND[unit]
    if isinstance(value, dict):
        return {k: by_hand(v) for k, v in value.items()}
    if isinstance(value, list):
        return [by_hand(v) for v in value]
    return value


def _numbers(value, path=()):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _numbers(v, (*path, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _numbers(v, (*path, i))
    elif isinstance(value, float | int) and not isinstance(value, bool):
        yield path, value


@pytest.fixture(scope="module")
def twins() -> tuple[Case, Case]:
    field = json.loads(FIELD_CASE.read_text())
    return parse_case(field), parse_case(by_hand(field))


def test_a_case_in_field_units_is_its_si_twin(twins):
    """Every number of the parsed case equals the hand conversion to round-off."""
    field, si = twins
    mine, theirs = dict(_numbers(field.model_dump())), dict(_numbers(si.model_dump()))
    assert mine.keys() == theirs.keys()
    for path, value in mine.items():
        assert value == pytest.approx(theirs[path], rel=1e-13, abs=0), path
    assert field.wellbore.hole_diameter_m == pytest.approx(0.2159, rel=1e-15)
    assert field.wellbore.mud_density_kg_m3 == pytest.approx(1401.97, rel=1e-5)  # 11.7 ppg


def test_a_case_in_field_units_gives_the_si_result(twins):
    """Modes, static state and a 2 s transient of the two documents."""
    field, si = twins
    a, b = run_modes(field), run_modes(si)
    np.testing.assert_allclose(
        a.natural_frequencies_hz.lateral, b.natural_frequencies_hz.lateral, rtol=1e-10
    )
    np.testing.assert_allclose(
        a.natural_frequencies_hz.axial, b.natural_frequencies_hz.axial, rtol=1e-10
    )
    assert a.critical_weight_on_bit_n == pytest.approx(b.critical_weight_on_bit_n, rel=1e-10)
    short = {"duration_s": 2.0}
    (x, _), (y, _) = (
        run_simulation(c.model_copy(update={"simulation": c.simulation.model_copy(update=short)}))
        for c in (field, si)
    )
    assert x.bit_force.dynamic_amplitude_n == pytest.approx(y.bit_force.dynamic_amplitude_n, 1e-6)
    assert x.contact_severity_n == pytest.approx(y.contact_severity_n, rel=1e-6, abs=1e-9)


@pytest.mark.parametrize(
    ("field", "given", "si"),
    [
        ("hole_diameter_m", "12.25 in", 12.25 * INCH),
        ("hole_diameter_m", {"value": 311.15, "unit": "mm"}, 0.31115),
        ("hole_diameter_m", "0.31115", 0.31115),  # a bare number: the field's own unit
        ("mud_density_kg_m3", "10 ppg", 10 * 0.45359237 / GALLON),
        ("mud_density_kg_m3", "1.2 g/cm**3", 1200.0),
        ("formation_youngs_modulus_pa", "2900 ksi", 2.9e6 * LBF / INCH**2),
        ("formation_axial_stiffness_n_m", "500 klbf/in", 5e5 * LBF / INCH),
        ("viscous_damping_n_s_m2", "1 lbf*s/ft**2", LBF / FOOT**2),
        ("inclination_deg", "0.5 rad", math.degrees(0.5)),
    ],
)
def test_each_unit_against_its_definition(field, given, si):
    doc = json.loads((CASES_DIR / "vertical-12in-vard.json").read_text())
    doc["wellbore"][field] = given
    doc["string"][0]["outer_diameter_m"] = 0.3  # narrower than any hole above
    assert getattr(parse_case(doc).wellbore, field) == pytest.approx(si, rel=1e-12)


@pytest.mark.parametrize(
    ("given", "hz", "rpm"),
    [
        ("60 rpm", 1.0, 60.0),  # rpm counts turns: 60 rpm is 1 Hz, not 2 pi
        ("2 Hz", 2.0, 120.0),
        ("1 rad/s", 1 / (2 * math.pi), 60 / (2 * math.pi)),
        ("30 1/min", 0.5, 30.0),
    ],
)
def test_frequencies_and_rotary_speeds_count_cycles(given, hz, rpm):
    doc = json.loads((CASES_DIR / "vertical-12in-vard.json").read_text())
    doc["string"][1]["frequency_hz"] = given
    doc["operation"]["rotary_speed_rpm"] = given
    case = parse_case(doc)
    assert case.string[1].frequency_hz == pytest.approx(hz, rel=1e-12)
    assert case.operation.rotary_speed_rpm == pytest.approx(rpm, rel=1e-12)


@pytest.mark.parametrize(
    ("edit", "field", "words"),
    [
        (
            lambda d: d["string"][4].update(outer_diameter_m="8 lbf"),
            "string[4].outer_diameter_m",
            "8 lbf is a force, the field is a length (m)",
        ),
        (
            lambda d: d["wellbore"].update(mud_density_kg_m3={"value": 10, "unit": "psi"}),
            "wellbore.mud_density_kg_m3",
            "is a pressure, the field is a density",
        ),
        (
            lambda d: d["operation"].update(torque_on_bit_n_m="5 klbf"),
            "operation.torque_on_bit_n_m",
            "is a force, the field is a torque",
        ),
        (
            lambda d: d["wellbore"].update(hole_diameter_m="12.25 inchez"),
            "wellbore.hole_diameter_m",
            "unknown unit 'inchez'",
        ),
        (
            lambda d: d["wellbore"].update(hole_diameter_m="12 1/4 in"),
            "wellbore.hole_diameter_m",
            "unknown unit",
        ),
        (
            lambda d: d["wellbore"].update(hole_diameter_m={"value": 1e308, "unit": "mile"}),
            "wellbore.hole_diameter_m",
            "finite",
        ),
        (
            lambda d: d["wellbore"].update(hole_diameter_m="nan in"),
            "wellbore.hole_diameter_m",
            "one number and a unit",
        ),
        (
            lambda d: d["wellbore"].update(hole_diameter_m={"value": 12, "units": "in"}),
            "wellbore.hole_diameter_m.",
            "",
        ),
        (
            lambda d: d["wellbore"].update(hole_diameter_m="1 " + "m*" * 40),
            "wellbore.hole_diameter_m",
            "at most 64 characters",
        ),
    ],
)
def test_a_wrong_quantity_is_refused_at_its_field(edit, field, words):
    doc = json.loads((CASES_DIR / "vertical-12in-vard.json").read_text())
    edit(doc)
    with pytest.raises(CaseError) as error:
        parse_case(doc)
    assert str(error.value).startswith(field) and words in str(error.value), str(error.value)


def test_request_bounds_and_grids_take_quantities():
    """The unit of a bound is its variable's; a grid's values are each converted."""
    doc = json.loads(open("examples/requests/optimize-inclined-12in-hold.json").read())
    doc["variables"]["stabilizer_positions_m"][0]["max"] = "95 ft"
    doc["variables"]["shock_sub_stiffness_n_m"] = {"min": "5 klbf/in", "max": 5e7}
    doc["constraints"]["bit_side_force_n"] = {
        "min": "-112 lbf",
        "max": {"value": 0.1, "unit": "klbf"},
    }
    request = OptimizeRequest.model_validate(doc)
    assert request.variables.stabilizer_positions_m[0].max == pytest.approx(95 * FOOT)
    assert request.variables.shock_sub_stiffness_n_m.min == pytest.approx(5e3 * LBF / INCH)
    assert request.constraints.bit_side_force_n.max == pytest.approx(100 * LBF)
    bad = copy.deepcopy(doc)
    bad["constraints"]["bit_side_force_n"]["min"] = "-112 m"
    with pytest.raises(ValidationError) as error:
        OptimizeRequest.model_validate(bad)
    assert error.value.errors()[0]["loc"] == ("constraints", "bit_side_force_n", "min")

    sweep = json.loads(open("examples/requests/sweep-inclined-12in-map.json").read())
    sweep["grid"]["rotary_speed_rpm"] = ["60 rpm", 80, {"value": 1.5, "unit": "Hz"}]
    assert SweepRequest.model_validate(sweep).grid.rotary_speed_rpm == pytest.approx([60, 80, 90])
    sweep["grid"]["rotary_speed_rpm"] = [60, "2 m"]
    with pytest.raises(ValidationError) as error:
        SweepRequest.model_validate(sweep)
    assert error.value.errors()[0]["loc"] == ("grid", "rotary_speed_rpm", 1)


def _properties(schema: dict):
    for name, model in schema["$defs"].items():
        for field, prop in model.get("properties", {}).items():
            yield name, field, prop


@pytest.mark.parametrize("document", [Case, OptimizeRequest, SweepRequest])
def test_the_schema_says_which_fields_take_a_quantity(document):
    """Every SI-named number (and the bounds inside one) publishes that it takes a Quantity
    object or a string too, keeping its own bounds; no other field does."""
    schema = document.model_json_schema()
    widened = []
    for model, field, prop in _properties(schema):
        if "#/$defs/Quantity" in json.dumps(prop):
            assert si_unit(field) is not None or field in BOUND_KEYS, (model, field)
            options = prop["anyOf"]
            if options[0].get("type") == "array":  # a grid's values
                options = options[0]["items"]["anyOf"]
            kinds = [option.get("type") for option in options]
            assert "number" in kinds and "string" in kinds, (model, field)
            widened.append(field)
    assert "Quantity" in schema["$defs"] and len(widened) >= (25 if document is Case else 29)
    if document is Case:
        hole = schema["$defs"]["Wellbore"]["properties"]["hole_diameter_m"]["anyOf"][0]
        assert hole == {"type": "number", "exclusiveMinimum": 0}


def _same(a, b, path=""):
    if isinstance(a, dict):
        assert a.keys() == b.keys(), path
        for k in a:
            _same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for x, y in zip(a, b, strict=True):
            _same(x, y, path)
    elif isinstance(a, float):
        assert b == pytest.approx(a, rel=1e-12, abs=1e-300), path
    else:
        assert a == b, path


def test_field_units_out_and_back_is_the_si_result(twins):
    """`--units field`: lengths in ft, diameters and displacements in in, forces in lbf, ...
    each a quantity; read back it is the SI document."""
    field, _ = twins
    si = run_modes(
        field.model_copy(
            update={"wellbore": field.wellbore.model_copy(update={"inclination_deg": 30.0})}
        )
    ).to_dict()
    out = to_field_units(si)
    support = out["static"]["supports"][1]
    assert support["height_m"]["unit"] == "ft" and support["side_force_n"]["unit"] == "lbf"
    assert support["height_m"]["value"] == pytest.approx(
        si["static"]["supports"][1]["height_m"] / FOOT
    )
    assert out["static"]["spans"][0]["max_sag_m"]["unit"] == "in"
    assert out["static"]["hook_load_n"]["value"] == pytest.approx(si["static"]["hook_load_n"] / LBF)
    assert out["natural_frequencies_hz"] == si["natural_frequencies_hz"]  # Hz stays Hz
    assert out["mode_shapes"]["lateral_heights_m"]["unit"] == "ft"  # a list, converted whole
    _same(si, from_field_units(out))
