"""Design variables: how each one moves the model's parameter vector, and the design's case.

A design x (physical units) maps linearly onto the parameters: p = p0 + D (x - x0). A
stabilizer's centre moving up by d lengthens the collar below it by d and shortens the one
above by d, so the string's length is unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from documents.case import Case
from documents.heights import support_heights
from documents.results.optimization import Design
from model.build import BuiltModel
from model.parameter_table import PARAMETERS, TABLE
from model.parameters import parameter_offsets


@dataclass(frozen=True)
class DesignVariable:
    """One design variable: name, bounds, baseline value and dp per unit of it."""

    name: str
    key: str  # request key: a design row's name (model.parameter_table) or stabilizer_positions_m
    stabilizer: int | None
    lower: float
    upper: float
    baseline: float
    direction: np.ndarray
    logarithmic: bool = False  # scaled on a log axis (a stiffness spanning decades)

    def physical(self, z):
        """The value at the unit coordinate z in [0, 1] (numbers or CasADi expressions)."""
        if self.logarithmic:
            return self.lower * (self.upper / self.lower) ** z
        return self.lower + (self.upper - self.lower) * z

    def unit(self, value: float) -> float:
        """The unit coordinate of a value (inverse of `physical`)."""
        if self.logarithmic:
            return float(np.log(value / self.lower) / np.log(self.upper / self.lower))
        return float((value - self.lower) / (self.upper - self.lower))


def design_variables(request, model: BuiltModel, p0: np.ndarray) -> list[DesignVariable]:
    """The request's variables, in a fixed order: the parameter table's design values
    (shock sub, VARD), then the stabilizers."""
    offsets, v, case = parameter_offsets(model.layout), request.variables, request.case
    out = []
    for row in TABLE:
        bounds = None if row.design is None else getattr(v, row.name)
        if bounds is None:
            continue
        direction = np.zeros(p0.size)
        direction[offsets[row.name]] = 1.0
        out.append(
            DesignVariable(
                row.name,
                row.name,
                None,
                bounds.min,
                bounds.max,
                float(p0[offsets[row.name]]),
                direction,
                logarithmic=row.design == "log",
            )
        )
    lengths = np.array([c.length_m for c in case.string])
    centres = support_heights(model.layout.stabilizers, lengths)[1:]
    for s in v.stabilizer_positions_m:
        comp = model.layout.stabilizers[s.stabilizer]
        direction = np.zeros(p0.size)
        direction[offsets["lengths_m"] + comp - 1] = 1.0
        direction[offsets["lengths_m"] + comp + 1] = -1.0
        out.append(
            DesignVariable(
                f"stabilizer {s.stabilizer}",
                "stabilizer_positions_m",
                s.stabilizer,
                s.min,
                s.max,
                float(centres[s.stabilizer]),
                direction,
            )
        )
    return out


def parameters_at(variables: list[DesignVariable], p0, x):
    """p = p0 + D (x - x0), for numbers or CasADi expressions."""
    p = p0
    for i, var in enumerate(variables):
        p = p + (x[i] - var.baseline) * var.direction
    return p


def design_document(variables: list[DesignVariable], x) -> dict:
    """The design in the request's shape: {"shock_sub_stiffness_n_m": .., ...}."""
    out: dict = {}
    for var, value in zip(variables, x, strict=True):
        if var.stabilizer is None:
            out[var.key] = float(value)
        else:
            out.setdefault(var.key, []).append(
                {"stabilizer": var.stabilizer, "position_m": float(value)}
            )
    return out


def design_vector(variables: list[DesignVariable], design: Design) -> np.ndarray:
    """The physical design x of a result's design (inverse of `design_document`)."""
    stabs = {s.stabilizer: s.position_m for s in design.stabilizer_positions_m}
    return np.array(
        [getattr(design, v.key) if v.stabilizer is None else stabs[v.stabilizer] for v in variables]
    )


def design_case(case: Case, model: BuiltModel, variables: list[DesignVariable], x) -> Case:
    """The full case document of a design (what `bha simulate` accepts): each design value
    at its parameter's case path, each stabilizer's move in the collars beside it."""
    doc = case.model_dump()
    lengths = PARAMETERS["lengths_m"]
    for var, value in zip(variables, x, strict=True):
        if var.stabilizer is None:
            PARAMETERS[var.key].write(doc, float(value))
            continue
        comp = model.layout.stabilizers[var.stabilizer]
        move = float(value) - var.baseline
        moved = lengths.read(doc)
        moved[comp - 1] += move
        moved[comp + 1] -= move
        lengths.write(doc, moved)
    return Case.model_validate(doc)
