"""The case schema: the shared case loads unchanged, and each bad input is rejected with a
one-line message that names the field path."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import pytest
from pydantic import TypeAdapter, ValidationError

from documents.case import Case, Simulation
from documents.components import Bit, Collar, Component, Stabilizer, VardTool
from documents.errors import format_loc, format_validation_error
from documents.loading import CaseError, load_case, parse_case
from tests.documents.test_quantities import by_hand

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "cases" / "vertical-12in-vard.json"
SHARED_CASES = Path("/work/shared/cases")
# Every example case in the repo and every shared case must validate unchanged.
CASE_FILES = [*sorted(EXAMPLE.parent.glob("*.json")), *sorted(SHARED_CASES.glob("*.json"))]

# Indices in the shared case: 0 bit, 1 vard_tool, 2 shock_sub, 3 stabilizer, 4 collar, ...
STAB, COLLAR = 3, 4


@pytest.fixture
def doc() -> dict[str, Any]:
    """A fresh, mutable copy of the shared case document."""
    return json.loads(EXAMPLE.read_text())


def rejection(data: dict[str, Any] | str) -> str:
    """The one-line CaseError message for bad input (fails if the input is accepted)."""
    with pytest.raises(CaseError) as info:
        parse_case(data)
    message = str(info.value)
    assert "\n" not in message
    assert message.strip() == message and message
    return message


def issues(data: dict[str, Any]) -> tuple[Any, ...]:
    """Every schema problem of bad input, as CaseError.issues."""
    with pytest.raises(CaseError) as info:
        parse_case(data)
    return info.value.issues


# ------------------------------------------------------------------------ acceptance


@pytest.mark.parametrize("path", CASE_FILES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_shared_case_loads_unchanged(path: Path) -> None:
    case = load_case(path)
    raw = by_hand(json.loads(path.read_text()))  # a field-unit example, in SI
    assert case.name == raw["name"]
    assert len(case.string) == len(raw["string"])
    assert [c.kind for c in case.string] == [c["kind"] for c in raw["string"]]
    # Every given value survives; the dump adds only defaults.
    dumped = case.model_dump()
    pairs = [*zip(raw["string"], dumped["string"], strict=True)]
    for given, parsed in [*pairs, (raw["wellbore"], dumped["wellbore"])]:
        for key, value in given.items():
            assert parsed[key] == (value if isinstance(value, str) else pytest.approx(value, 1e-13))


def test_shared_case_gets_defaults() -> None:
    case = load_case(EXAMPLE)
    assert case.schema_version == 1
    assert case.simulation.axial_modes == 8
    assert case.simulation.lateral_modes == 16
    assert case.simulation.contact_stations_per_span == 24
    assert case.simulation.steady_state_start_s is None
    assert case.simulation.analysis_start_s == pytest.approx(5.0)
    assert case.initial_lateral_displacement_m == pytest.approx(0.001)
    assert case.wellbore.added_mass_coefficient == pytest.approx(1.0)
    assert case.wellbore.hertz_stiffness_n_m1_5 is None
    bit = case.string[0]
    assert isinstance(bit, Bit)
    assert bit.youngs_modulus_pa == pytest.approx(2.1e11)
    assert bit.density_kg_m3 == pytest.approx(7850.0)
    assert bit.mass_eccentricity_m == 0.0
    assert isinstance(case.string[1], VardTool)
    assert case.string[1].frequency_hz == pytest.approx(25.0)
    assert isinstance(case.string[STAB], Stabilizer)
    assert case.resonance.margin == pytest.approx(0.10)
    assert case.resonance.modes == 4
    assert case.resonance.rotary_harmonics == [1, 2, 3]


def test_simulation_and_resonance_blocks_may_be_omitted(doc: dict[str, Any]) -> None:
    del doc["simulation"]
    case = parse_case(doc)
    assert case.simulation == Simulation()
    assert case.simulation.duration_s == pytest.approx(10.0)


def test_explicit_analysis_start(doc: dict[str, Any]) -> None:
    doc["simulation"]["steady_state_start_s"] = 2.5
    assert parse_case(doc).simulation.analysis_start_s == pytest.approx(2.5)


def test_parse_accepts_text_bytes_and_dict(doc: dict[str, Any]) -> None:
    text = json.dumps(doc)
    assert parse_case(text) == parse_case(text.encode()) == parse_case(doc)


def test_round_trip_through_json() -> None:
    case = load_case(EXAMPLE)
    assert parse_case(case.model_dump_json()) == case


def test_models_are_frozen() -> None:
    case = load_case(EXAMPLE)
    with pytest.raises(ValidationError):
        case.string[0].length_m = 1.0  # type: ignore[misc]


def test_components_can_be_built_in_code() -> None:
    collar = Collar(length_m=9.0, outer_diameter_m=0.2032, inner_diameter_m=0.0714)
    assert collar.kind == "collar"
    stabilizer = TypeAdapter(Component).validate_python(
        {
            "kind": "stabilizer",
            "length_m": 1.5,
            "outer_diameter_m": 0.2032,
            "inner_diameter_m": 0.0714,
            "blade_diameter_m": 0.308,
        }
    )
    assert isinstance(stabilizer, Stabilizer)


def test_json_schema_has_descriptions_with_units() -> None:
    schema = Case.model_json_schema()
    for name, model in schema["$defs"].items():
        for field, spec in model["properties"].items():
            assert spec.get("description"), f"{name}.{field} has no description"


# ------------------------------------------------------------------------- rejection


def test_inner_diameter_not_below_outer(doc: dict[str, Any]) -> None:
    doc["string"][STAB]["inner_diameter_m"] = 0.25
    message = rejection(doc)
    assert message.startswith("string[3].inner_diameter_m: must be smaller than outer_diameter_m")
    assert "(0.25 m >= 0.2032 m)" in message


@pytest.mark.parametrize(
    ("value", "bound"), [(-1.0, "greater than or equal to 0"), (90.5, "less than or equal to 90")]
)
def test_inclination_outside_0_to_90_degrees(doc: dict[str, Any], value: float, bound: str) -> None:
    doc["wellbore"]["inclination_deg"] = value
    assert rejection(doc) == f"wellbore.inclination_deg: must be {bound} (got {value:g})"


def test_inner_equal_to_outer(doc: dict[str, Any]) -> None:
    doc["string"][COLLAR]["inner_diameter_m"] = 0.2032
    assert "string[4].inner_diameter_m" in rejection(doc)


def test_component_wider_than_hole(doc: dict[str, Any]) -> None:
    doc["string"][COLLAR]["outer_diameter_m"] = 0.32
    message = rejection(doc)
    assert message == "string[4].outer_diameter_m: wider than the hole (0.32 m > 0.3112 m)"


def test_stabilizer_blade_wider_than_hole(doc: dict[str, Any]) -> None:
    doc["string"][STAB]["blade_diameter_m"] = 0.32
    message = rejection(doc)
    assert message.startswith("string[3].blade_diameter_m: wider than the hole")


def test_stabilizer_blade_inside_body(doc: dict[str, Any]) -> None:
    doc["string"][STAB]["blade_diameter_m"] = 0.2
    message = rejection(doc)
    assert message.startswith("string[3].blade_diameter_m: must be at least outer_diameter_m")


def test_stabilizer_needs_blade_diameter(doc: dict[str, Any]) -> None:
    del doc["string"][STAB]["blade_diameter_m"]
    assert rejection(doc) == "string[3].blade_diameter_m: required field is missing"


def test_no_stabilizer(doc: dict[str, Any]) -> None:
    doc["string"] = [c for c in doc["string"] if c["kind"] != "stabilizer"]
    message = rejection(doc)
    assert message.startswith("string: needs at least one stabilizer")


@pytest.mark.parametrize("kind", ["shock_sub", "vard_tool"])
def test_at_most_one(doc: dict[str, Any], kind: str) -> None:
    first = next(i for i, c in enumerate(doc["string"]) if c["kind"] == kind)
    doc["string"].insert(COLLAR + 1, copy.deepcopy(doc["string"][first]))
    message = rejection(doc)
    assert (
        message == f"string[5].kind: at most one {kind} is allowed (the first is string[{first}])"
    )


def test_bit_not_first(doc: dict[str, Any]) -> None:
    doc["string"][0], doc["string"][1] = doc["string"][1], doc["string"][0]
    message = rejection(doc)
    assert message.startswith("string[0].kind: the first component must be the bit")
    assert "string[1].kind: only one bit is allowed" in message


def test_bit_missing(doc: dict[str, Any]) -> None:
    doc["string"][0]["kind"] = "collar"
    assert rejection(doc).startswith("string[0].kind: the first component must be the bit")


def test_component_not_heavier_than_mud(doc: dict[str, Any]) -> None:
    doc["string"][COLLAR]["density_kg_m3"] = 1200.0
    message = rejection(doc)
    assert message.startswith("string[4].density_kg_m3: must be greater than the mud density")
    assert "buoyed weight" in message


@pytest.mark.parametrize("field", ["length_m", "youngs_modulus_pa", "density_kg_m3"])
@pytest.mark.parametrize("value", [0.0, -1.0])
def test_non_positive_component_values(doc: dict[str, Any], field: str, value: float) -> None:
    doc["string"][COLLAR][field] = value
    message = rejection(doc)
    assert message.startswith(f"string[4].{field}: must be greater than 0")


def test_non_positive_hole(doc: dict[str, Any]) -> None:
    doc["wellbore"]["hole_diameter_m"] = 0
    assert rejection(doc).startswith("wellbore.hole_diameter_m: must be greater than 0")


@pytest.mark.parametrize(
    ("section", "index", "field"),
    [
        ("wellbore", None, "viscous_damping_n_s_m2"),
        ("string", 2, "axial_damping_n_s_m"),
    ],
)
def test_negative_damping(doc: dict[str, Any], section: str, index: int | None, field: str) -> None:
    target = doc[section] if index is None else doc[section][index]
    target[field] = -1.0
    path = section if index is None else f"{section}[{index}]"
    message = rejection(doc)
    assert message == f"{path}.{field}: must be greater than or equal to 0 (got -1)"


@pytest.mark.parametrize("token", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_numbers_rejected(doc: dict[str, Any], token: str) -> None:
    text = json.dumps(doc, indent=2).replace('"length_m": 9.0', f'"length_m": {token}', 1)
    assert token in text
    message = rejection(text)
    assert message.startswith("string[4].length_m: must be a finite number")


@pytest.mark.parametrize("value", [float("nan"), float("inf")])
def test_non_finite_optional_and_operation(doc: dict[str, Any], value: float) -> None:
    doc["wellbore"]["hertz_stiffness_n_m1_5"] = value
    doc["operation"]["torque_on_bit_n_m"] = float("nan")
    message = rejection(doc)
    assert "wellbore.hertz_stiffness_n_m1_5: must be a finite number" in message
    assert "operation.torque_on_bit_n_m: must be a finite number" in message


def test_unknown_field(doc: dict[str, Any]) -> None:
    doc["string"][COLLAR]["lenght_m"] = 9.0
    message = rejection(doc)
    assert message == "string[4].lenght_m: unknown field (did you mean 'length_m'?)"


def test_unknown_top_level_and_section_fields(doc: dict[str, Any]) -> None:
    doc["comment"] = "x"
    doc["simulation"]["durration_s"] = 5.0
    message = rejection(doc)
    assert "comment: unknown field" in message
    assert "simulation.durration_s: unknown field (did you mean 'duration_s'?)" in message


def test_unknown_kind(doc: dict[str, Any]) -> None:
    doc["string"][COLLAR]["kind"] = "jar"
    message = rejection(doc)
    assert message.startswith("string[4].kind: unknown component kind 'jar' (allowed: ")
    for kind in ["bit", "vard_tool", "shock_sub", "stabilizer", "collar", "hwdp", "drill_pipe"]:
        assert kind in message


def test_missing_kind(doc: dict[str, Any]) -> None:
    del doc["string"][COLLAR]["kind"]
    assert rejection(doc).startswith("string[4].kind: required field is missing")


@pytest.mark.parametrize("start", [10.0, 12.0])
def test_steady_state_start_not_before_end(doc: dict[str, Any], start: float) -> None:
    doc["simulation"]["steady_state_start_s"] = start
    message = rejection(doc)
    assert message.startswith("simulation.steady_state_start_s: must be before duration_s")


def test_settings_bounds(doc: dict[str, Any]) -> None:
    doc["simulation"].update(axial_modes=0, lateral_modes=41, relative_tolerance=0.1)
    doc["resonance"] = {"rotary_harmonics": []}
    message = rejection(doc)
    assert message.startswith("simulation.axial_modes: must be greater than or equal to 1")
    assert "simulation.lateral_modes" in message
    assert "simulation.relative_tolerance" in message
    assert message.endswith("(and 1 more)")


def test_empty_name_and_string(doc: dict[str, Any]) -> None:
    doc["name"] = ""
    doc["string"] = []
    message = rejection(doc)
    assert "name: " in message
    assert "string: " in message


def test_wrong_schema_version(doc: dict[str, Any]) -> None:
    doc["schema_version"] = 2
    assert rejection(doc) == "schema_version: must be 1 (got 2)"


def test_many_errors_are_summarised(doc: dict[str, Any]) -> None:
    for comp in doc["string"]:
        comp["length_m"] = -1.0
    message = rejection(doc)
    assert message.count(";") == 2
    assert message.endswith(f"(and {len(doc['string']) - 3} more)")
    assert [issue.field for issue in issues(doc)][:2] == [
        "string[0].length_m",
        "string[1].length_m",
    ]


def test_validation_error_locs_point_at_fields(doc: dict[str, Any]) -> None:
    doc["string"][COLLAR]["outer_diameter_m"] = 0.32
    with pytest.raises(ValidationError) as info:
        Case.model_validate(doc)
    (error,) = info.value.errors()
    assert format_loc(error["loc"]) == "string[4].outer_diameter_m"
    assert format_validation_error(info.value).startswith("string[4].outer_diameter_m: ")


def test_format_loc_drops_union_tag() -> None:
    assert format_loc(("string", 3, "stabilizer", "inner_diameter_m")) == (
        "string[3].inner_diameter_m"
    )
    assert format_loc(("case", "string", 0, "bit", "kind")) == "case.string[0].kind"
    assert format_loc(()) == "case"


# --------------------------------------------------------------------- file and JSON


def test_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "nope.json"
    with pytest.raises(CaseError, match="file not found") as info:
        load_case(path)
    assert str(path) in str(info.value)


def test_invalid_json_reports_line_and_column(tmp_path: Path) -> None:
    path = tmp_path / "bad.json"
    path.write_text('{\n  "name": "x",\n  "wellbore": }\n')
    with pytest.raises(CaseError) as info:
        load_case(path)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"{path}: invalid JSON at line 3, column 15")


def test_duplicate_key_rejected(doc: dict[str, Any]) -> None:
    text = json.dumps(doc).replace('"length_m": 9.0', '"length_m": 9.0, "length_m": 8.0', 1)
    assert rejection(text) == "invalid JSON: duplicate key 'length_m'"


def test_file_schema_error_names_file_and_field(tmp_path: Path, doc: dict[str, Any]) -> None:
    doc["string"][2]["inner_diameter_m"] = 0.3
    path = tmp_path / "case.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(CaseError) as info:
        load_case(path)
    assert str(info.value).startswith(f"{path}: string[2].inner_diameter_m: must be smaller")


def test_case_error_is_value_error() -> None:
    assert issubclass(CaseError, ValueError)
