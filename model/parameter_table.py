"""The parameter table: every design and operating value of a built model, declared once.

Each row names a parameter of the packed vector p (the CasADi parameters of a built model)
or a case input that reaches p through one, and says where it lives in the case document,
whether a sweep may vary it and whether a design may. Every map between the case and p is
derived from this table: the packed vector's names, sizes and order and a case's values
(model/parameters.py), a sweep point's case (sweeps/points.py) and a design's case
(optimizer/design.py). Imports nothing of the project's.

A case path is a tuple of keys: ("operation", "rotary_speed_rpm"); a component's field is
("string", kind, field), on the first component of that kind (a case without one gives
0: a shock sub or VARD tool that is not there), or ("string", EVERY, field) on every
component (one value per component). A row without a path is derived from the whole case
(model.parameters.derived_values).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

EVERY = "*"  # a path's component: every component of the string, from the bit up


@dataclass(frozen=True)
class Parameter:
    """One row: name (the case field's and the parameter's), SI unit (pint's notation,
    as documents.quantities' field-name suffixes), size in p, case path, how a sweep varies it
    and how a design does."""

    name: str
    unit: str
    size: Literal["one", "component", "station", "window_station"] | None  # None: not in p
    path: tuple[str, ...] | None  # None: derived from the whole case
    sweep: Literal["grid", "sample"] | None = None  # a grid input or a sampled input
    design: Literal["linear", "log"] | None = None  # a design variable, on this axis

    def read(self, case) -> Any:
        """The value at the path of a case (a validated Case or its dict form)."""
        section, *rest = self.path
        node = _get(case, section)
        if section != "string":
            return _get(node, rest[0])
        kind, field = rest
        if kind == EVERY:
            return [_get(c, field) for c in node]
        found = [c for c in node if _get(c, "kind") == kind]
        return _get(found[0], field) if found else 0.0

    def write(self, doc: dict, value) -> None:
        """Write a value at the path of a case document (dict), in place."""
        section, *rest = self.path
        if section != "string":
            doc[section][rest[0]] = value
            return
        kind, field = rest
        if kind == EVERY:
            for comp, v in zip(doc["string"], value, strict=True):
                comp[field] = v
            return
        kinds = [c["kind"] for c in doc["string"]]
        doc["string"][kinds.index(kind)][field] = value


def _get(node, key: str):
    return node[key] if isinstance(node, dict) else getattr(node, key)


TABLE: tuple[Parameter, ...] = (  # in the order of the packed vector p
    # a design moves a stabilizer by lengthening one collar beside it and shortening the
    # other (optimizer/design.py)
    Parameter("lengths_m", "m", "component", ("string", EVERY, "length_m")),
    Parameter(
        "mud_density_kg_m3", "kg/m**3", "one", ("wellbore", "mud_density_kg_m3"), sweep="sample"
    ),
    Parameter("added_mass_coefficient", "1", "one", ("wellbore", "added_mass_coefficient")),
    Parameter(
        "viscous_damping_n_s_m2",
        "N*s/m**2",
        "one",
        ("wellbore", "viscous_damping_n_s_m2"),
        sweep="sample",
    ),
    Parameter(
        "formation_axial_stiffness_n_m",
        "N/m",
        "one",
        ("wellbore", "formation_axial_stiffness_n_m"),
        sweep="sample",
    ),
    Parameter(
        "formation_youngs_modulus_pa",
        "Pa",
        None,  # in p through the Hertz stiffness
        ("wellbore", "formation_youngs_modulus_pa"),
        sweep="sample",
    ),
    Parameter(
        "shock_sub_stiffness_n_m",
        "N/m",
        "one",
        ("string", "shock_sub", "axial_stiffness_n_m"),
        sweep="grid",
        design="log",  # a stiffness spanning decades
    ),
    Parameter(
        "shock_sub_damping_n_s_m", "N*s/m", "one", ("string", "shock_sub", "axial_damping_n_s_m")
    ),
    Parameter("weight_on_bit_n", "N", "one", ("operation", "weight_on_bit_n"), sweep="grid"),
    Parameter("torque_on_bit_n_m", "N*m", "one", ("operation", "torque_on_bit_n_m")),
    Parameter("rotary_speed_rpm", "rpm", "one", ("operation", "rotary_speed_rpm"), sweep="grid"),
    Parameter(
        "vard_force_amplitude_n",
        "N",
        "one",
        ("string", "vard_tool", "force_amplitude_n"),
        sweep="grid",
    ),
    Parameter(
        "vard_frequency_hz",
        "Hz",
        "one",
        ("string", "vard_tool", "frequency_hz"),
        sweep="grid",
        design="linear",
    ),
    Parameter("hertz_stiffness_n_m1_5", "N/m**1.5", "station", None),
    Parameter("station_clearance_m", "m", "station", None),
    Parameter("window_xi", "1", "window_station", None),  # span fractions of the windows
    Parameter("initial_lateral_displacement_m", "m", "one", None),  # its default by inclination
    Parameter("inclination_deg", "degree", "one", ("wellbore", "inclination_deg"), sweep="grid"),
)

PARAMETERS: dict[str, Parameter] = {row.name: row for row in TABLE}
