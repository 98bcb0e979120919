"""Pydantic v2 schema of a drillstring case document (see /work/shared/MODEL.md).

SI units throughout; every field name carries its unit. All models are frozen, reject
unknown fields and reject NaN/inf. Every validation error, field-level or case-level, is a
pydantic ``ValidationError`` whose ``loc`` points at the offending field, and
:func:`format_validation_error` renders it as one line such as
``string[3].inner_diameter_m: must be smaller than outer_diameter_m (0.25 m >= 0.2032 m)``.
"""

from __future__ import annotations

import difflib
import json
import os
import sys
from dataclasses import dataclass
from typing import Annotated, Any, Literal, Self

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)
from pydantic_core import InitErrorDetails, PydanticCustomError

from model.quantities import Measure, quantity_json_schema

MAX_HARMONIC = 50  # highest rotary harmonic order a resonance check takes
WINDOW_STATIONS = 32  # default window stations per span in an inclined hole (model.windows)
LATERAL_MODES = 16  # default lateral assumed modes per plane

Loc = tuple[str | int, ...]
"""A field path as data: pydantic's ``loc``, less its union tags ('string', 3, 'length_m')."""

__all__ = [
    "Bit",
    "Case",
    "CaseError",
    "Collar",
    "Component",
    "COMPONENT_KINDS",
    "DrillPipe",
    "Hwdp",
    "Issue",
    "Loc",
    "MAX_HARMONIC",
    "Operation",
    "Resonance",
    "ShockSub",
    "Simulation",
    "Stabilizer",
    "VardTool",
    "Wellbore",
    "field_path",
    "format_loc",
    "format_validation_error",
    "load_case",
    "parse_case",
    "validation_issues",
    "without_union_tags",
]

STEEL_YOUNGS_MODULUS_PA = 2.1e11
STEEL_DENSITY_KG_M3 = 7850.0

#: Component kinds in the order MODEL.md lists them.
COMPONENT_KINDS: tuple[str, ...] = (
    "bit",
    "vard_tool",
    "shock_sub",
    "stabilizer",
    "collar",
    "hwdp",
    "drill_pipe",
)


def _fmt(value: float) -> str:
    """A number as an engineer would write it: 0.3112, 1200, 2.1e+11."""
    return f"{value:.6g}"


class SchemaModel(BaseModel):
    """Base of every schema model: frozen, no unknown fields, finite numbers only."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)
    __get_pydantic_json_schema__ = classmethod(quantity_json_schema)


# --------------------------------------------------------------------------- wellbore


class Wellbore(SchemaModel):
    """The hole, the mud and the formation around the string."""

    hole_diameter_m: Measure = Field(gt=0, description="Hole (wellbore) diameter, m.")
    mud_density_kg_m3: Measure = Field(ge=0, description="Drilling mud density, kg/m3.")
    added_mass_coefficient: float = Field(
        default=1.0,
        ge=0,
        description="Added-mass coefficient Ca of the displaced mud, dimensionless.",
    )
    viscous_damping_n_s_m2: Measure = Field(
        default=0.0,
        ge=0,
        description="Mud viscous damping per unit length of string, N s/m2.",
    )
    formation_youngs_modulus_pa: Measure = Field(
        gt=0, description="Formation Young's modulus (Hertzian wall contact), Pa."
    )
    formation_poisson_ratio: float = Field(
        ge=0, lt=0.5, description="Formation Poisson ratio, dimensionless."
    )
    formation_axial_stiffness_n_m: Measure = Field(
        ge=0,
        description="Axial spring between bit and formation, N/m; 0 means a free bit.",
    )
    hertz_stiffness_n_m1_5: Measure | None = Field(
        default=None,
        gt=0,
        description=(
            "Hertzian contact constant k_H in F = k_H delta^1.5, N/m^1.5; "
            "overrides the value computed from the elastic constants when given."
        ),
    )
    inclination_deg: Measure = Field(
        default=0.0,
        ge=0,
        le=90,
        description=(
            "Inclination of the straight hole section from vertical, degrees (0 vertical, "
            "90 horizontal): gravity w_b cos(alpha) along the string, w_b sin(alpha) toward "
            "the low side."
        ),
    )


# ------------------------------------------------------------------------- components


class _ComponentBase(SchemaModel):
    """Fields common to every string component."""

    kind: str = Field(description="Component kind, the discriminator.")
    length_m: Measure = Field(gt=0, description="Length along the string, m.")
    outer_diameter_m: Measure = Field(gt=0, description="Outer (body) diameter, m.")
    inner_diameter_m: Measure = Field(
        ge=0, description="Inner (bore) diameter, m; smaller than outer_diameter_m."
    )
    youngs_modulus_pa: Measure = Field(
        default=STEEL_YOUNGS_MODULUS_PA, gt=0, description="Young's modulus, Pa."
    )
    density_kg_m3: Measure = Field(
        default=STEEL_DENSITY_KG_M3, gt=0, description="Material density, kg/m3."
    )
    mass_eccentricity_m: Measure = Field(
        default=0.0,
        ge=0,
        description="Offset of the mass centre from the axis (bent or worn tubular), m.",
    )

    @field_validator("inner_diameter_m")
    @classmethod
    def _bore_inside_body(cls, inner: float, info: ValidationInfo) -> float:
        outer = info.data.get("outer_diameter_m")
        if outer is not None and inner >= outer:
            raise PydanticCustomError(
                "inner_diameter_too_large",
                f"must be smaller than outer_diameter_m ({_fmt(inner)} m >= {_fmt(outer)} m)",
            )
        return inner


class Bit(_ComponentBase):
    """The drill bit; always the first component (s = 0 is its face)."""

    kind: Literal["bit"] = Field(default="bit", description="Component kind: the drill bit.")


class Collar(_ComponentBase):
    """A drill collar."""

    kind: Literal["collar"] = Field(default="collar", description="Component kind: drill collar.")


class Hwdp(_ComponentBase):
    """Heavy-weight drill pipe."""

    kind: Literal["hwdp"] = Field(
        default="hwdp", description="Component kind: heavy-weight drill pipe."
    )


class DrillPipe(_ComponentBase):
    """Drill pipe."""

    kind: Literal["drill_pipe"] = Field(
        default="drill_pipe", description="Component kind: drill pipe."
    )


class Stabilizer(_ComponentBase):
    """A stabilizer; a lateral pinned support at its centre."""

    kind: Literal["stabilizer"] = Field(
        default="stabilizer", description="Component kind: stabilizer (lateral support)."
    )
    blade_diameter_m: Measure = Field(
        gt=0,
        description="Blade (gauge) diameter, m; between outer_diameter_m and the hole diameter.",
    )

    @field_validator("blade_diameter_m")
    @classmethod
    def _blades_outside_body(cls, blade: float, info: ValidationInfo) -> float:
        outer = info.data.get("outer_diameter_m")
        if outer is not None and blade < outer:
            raise PydanticCustomError(
                "blade_smaller_than_body",
                f"must be at least outer_diameter_m ({_fmt(blade)} m < {_fmt(outer)} m)",
            )
        return blade


class VardTool(_ComponentBase):
    """Vibration-assisted rotary drilling tool: axial force F_V sin(2 pi f_V t) at its centre."""

    kind: Literal["vard_tool"] = Field(
        default="vard_tool", description="Component kind: VARD axial force generator."
    )
    force_amplitude_n: Measure = Field(ge=0, description="Amplitude F_V of the axial force, N.")
    frequency_hz: Measure = Field(gt=0, description="Frequency f_V of the axial force, Hz.")


class ShockSub(_ComponentBase):
    """Shock sub: a series axial spring and dashpot at its centre."""

    kind: Literal["shock_sub"] = Field(
        default="shock_sub", description="Component kind: shock sub (series axial spring)."
    )
    axial_stiffness_n_m: Measure = Field(gt=0, description="Series axial spring stiffness, N/m.")
    axial_damping_n_s_m: Measure = Field(
        default=0.0, ge=0, description="Series axial dashpot coefficient, N s/m."
    )


Component = Annotated[
    Bit | VardTool | ShockSub | Stabilizer | Collar | Hwdp | DrillPipe,
    Field(discriminator="kind"),
]

_KIND_MODELS: dict[str, type[_ComponentBase]] = {
    "bit": Bit,
    "vard_tool": VardTool,
    "shock_sub": ShockSub,
    "stabilizer": Stabilizer,
    "collar": Collar,
    "hwdp": Hwdp,
    "drill_pipe": DrillPipe,
}


# ------------------------------------------------------------- operation and settings


class Operation(SchemaModel):
    """Operating point at the bit and the rotary table."""

    weight_on_bit_n: Measure = Field(ge=0, description="Static weight on bit, N.")
    rotary_speed_rpm: Measure = Field(ge=0, description="Rotary speed of the string, rpm.")
    torque_on_bit_n_m: Measure = Field(
        default=0.0, description="Driving torque on bit (couples the lateral planes), N m."
    )


class Simulation(SchemaModel):
    """Transient simulation settings; every field has a default."""

    duration_s: Measure = Field(
        default=10.0, gt=0, le=3600, description="Simulated time, s (at most 3600)."
    )
    output_sample_rate_hz: Measure = Field(
        default=1000.0,
        gt=0,
        le=20000,
        description="Rate at which the response is sampled for output, Hz (at most 20000).",
    )
    steady_state_start_s: Measure | None = Field(
        default=None,
        ge=0,
        description=(
            "Start of the analysis window, s; before duration_s. Default (null): half the duration."
        ),
    )
    initial_lateral_displacement_m: Measure | None = Field(
        default=None,
        ge=0,
        description=(
            "Initial displacement of each span's first lateral mode (v plane), m. Default "
            "(null): 0.001 in a vertical well, 0 in an inclined hole (there the sag already "
            "couples the axial force into the lateral motion, and a seed's ring-down on the "
            "resting spans would dominate the analysis window)."
        ),
    )
    axial_modes: int = Field(
        default=8, ge=1, le=40, description="Number of axial assumed modes (count)."
    )
    lateral_modes: int = Field(
        default=LATERAL_MODES,
        ge=1,
        le=40,
        description=(
            "Number of lateral assumed modes per plane (count): eigenmodes, and in an inclined "
            "hole 3 correction modes over the contact window of each span that may rest on the "
            "wall, which take the place of eigenmodes down to half this number; an inclined "
            "hole adds its gravity sag mode."
        ),
    )
    contact_stations_per_span: int = Field(
        default=24, ge=3, le=200, description="Wall-contact check stations per span (count)."
    )
    contact_window_stations: int | None = Field(
        default=None,
        ge=0,
        le=200,
        description=(
            "Extra wall-contact stations of each span that may rest on the wall (its "
            "pinned-pinned sag under the lateral weight reaches its clearance), spread over "
            "the stretch where it rests in the static state (with one regular spacing either "
            "side); the regular stations in that window are off (count). Default (null): 0 in "
            f"a vertical well, {WINDOW_STATIONS} in an inclined hole, where a span lying on the "
            "wall over a metre needs stations about 0.1 m apart to be held as the wall holds it."
        ),
    )
    relative_tolerance: float = Field(
        default=1e-6, gt=0, lt=1e-2, description="Integrator relative tolerance, dimensionless."
    )
    absolute_tolerance: float = Field(
        default=1e-6,
        gt=0,
        description="Integrator absolute tolerance, in the units of the generalized coordinates.",
    )
    max_steps_per_sample: int = Field(
        default=200_000,
        ge=10,
        le=10_000_000,
        description="IDAS steps allowed between two output samples, else it fails (count).",
    )

    @field_validator("steady_state_start_s")
    @classmethod
    def _start_before_end(cls, start: float | None, info: ValidationInfo) -> float | None:
        duration = info.data.get("duration_s")
        if start is not None and duration is not None and start >= duration:
            raise PydanticCustomError(
                "window_start_after_end",
                f"must be before duration_s ({_fmt(start)} s >= {_fmt(duration)} s)",
            )
        return start

    @property
    def analysis_start_s(self) -> float:
        """Start of the analysis window, s: steady_state_start_s or half the duration."""
        if self.steady_state_start_s is None:
            return self.duration_s / 2
        return self.steady_state_start_s


class Resonance(SchemaModel):
    """Resonance-avoidance settings; every field has a default."""

    margin: float = Field(
        default=0.10,
        gt=0,
        lt=1,
        description="Required separation relative to the natural frequency, dimensionless.",
    )
    modes: int = Field(
        default=4,
        ge=1,
        le=20,
        description="Number of axial and of lateral natural frequencies checked (count).",
    )
    rotary_harmonics: list[Annotated[int, Field(ge=1, le=MAX_HARMONIC)]] = Field(
        default_factory=lambda: [1, 2, 3],
        min_length=1,
        max_length=MAX_HARMONIC,
        description="Harmonic orders k of the rotary speed (1 to 50), excitation k * rpm / 60 Hz.",
    )


# ------------------------------------------------------------------------------- case


def field_error(kind: str, message: str, loc: Loc, value: Any) -> InitErrorDetails:
    """A validation error located at a field (for cross-field checks)."""
    return InitErrorDetails(type=PydanticCustomError(kind, message), loc=loc, input=value)


class Case(SchemaModel):
    """A drillstring case: wellbore, string from the bit upward, operation and settings."""

    schema_version: Literal[1] = Field(default=1, description="Case document version (1).")
    name: str = Field(min_length=1, description="Short case name (text).")
    description: str = Field(default="", description="Free description of the case (text).")
    wellbore: Wellbore = Field(description="Hole, mud and formation.")
    string: list[Component] = Field(
        min_length=1,
        description="Components from the bit upward; each has its own lengths in m.",
    )
    operation: Operation = Field(description="Operating point: WOB in N, speed in rpm.")
    simulation: Simulation = Field(
        default_factory=Simulation, description="Transient simulation settings (s, Hz)."
    )
    resonance: Resonance = Field(
        default_factory=Resonance, description="Resonance-avoidance settings (relative margin)."
    )

    @property
    def initial_lateral_displacement_m(self) -> float:
        """The seed of the parametric instabilities, m: `simulation`'s, or by default 1 mm
        in a vertical well and none in an inclined hole.

        In an inclined hole the static sag is a lateral displacement about which the axial
        force (the VARD force's included) acts, so lateral motion needs no seed; a resting
        span is held on the wall (penetration under 0.1 mm), and a 1 mm seed lifts it off
        and drops it: impacts that ring down at the mud's rate (time constant 5 s) over the
        whole analysis window and that neither this model nor the FE model converges
        (README, "Directional wells")."""
        seed = self.simulation.initial_lateral_displacement_m
        if seed is not None:
            return seed
        return 0.001 if self.wellbore.inclination_deg == 0 else 0.0

    @property
    def contact_window_stations(self) -> int:
        """Window stations per span (`simulation`'s, or by default none in a vertical well
        and WINDOW_STATIONS in an inclined hole; model.windows)."""
        count = self.simulation.contact_window_stations
        if count is not None:
            return count
        return 0 if self.wellbore.inclination_deg == 0 else WINDOW_STATIONS

    @model_validator(mode="after")
    def _check_string(self) -> Case:
        errors = self._string_errors()
        if errors:
            raise ValidationError.from_exception_data(type(self).__name__, errors)
        return self

    def _string_errors(self) -> list[InitErrorDetails]:
        """Case-level checks, each located at the offending field of the string."""
        errors: list[InitErrorDetails] = []
        hole = self.wellbore.hole_diameter_m
        mud = self.wellbore.mud_density_kg_m3

        def at(i: int, field: str) -> tuple[str | int, ...]:
            # Same loc shape as pydantic's own errors inside the discriminated union.
            return ("string", i, self.string[i].kind, field)

        first = self.string[0]
        if first.kind != "bit":
            errors.append(
                field_error(
                    "bit_not_first",
                    f"the first component must be the bit (found {first.kind!r})",
                    at(0, "kind"),
                    first.kind,
                )
            )
        seen: dict[str, int] = {}
        for i, comp in enumerate(self.string):
            if comp.kind == "bit" and i > 0:
                errors.append(
                    field_error(
                        "extra_bit",
                        "only one bit is allowed, and it must be the first component",
                        at(i, "kind"),
                        comp.kind,
                    )
                )
            if comp.kind in ("shock_sub", "vard_tool"):
                if comp.kind in seen:
                    errors.append(
                        field_error(
                            "duplicate_component",
                            f"at most one {comp.kind} is allowed "
                            f"(the first is string[{seen[comp.kind]}])",
                            at(i, "kind"),
                            comp.kind,
                        )
                    )
                else:
                    seen[comp.kind] = i
            if comp.outer_diameter_m > hole:
                errors.append(
                    field_error(
                        "wider_than_hole",
                        f"wider than the hole ({_fmt(comp.outer_diameter_m)} m > {_fmt(hole)} m)",
                        at(i, "outer_diameter_m"),
                        comp.outer_diameter_m,
                    )
                )
            if isinstance(comp, Stabilizer) and comp.blade_diameter_m > hole:
                errors.append(
                    field_error(
                        "wider_than_hole",
                        f"wider than the hole ({_fmt(comp.blade_diameter_m)} m > {_fmt(hole)} m)",
                        at(i, "blade_diameter_m"),
                        comp.blade_diameter_m,
                    )
                )
            if comp.density_kg_m3 <= mud:
                errors.append(
                    field_error(
                        "not_heavier_than_mud",
                        f"must be greater than the mud density ({_fmt(comp.density_kg_m3)} "
                        f"kg/m3 <= {_fmt(mud)} kg/m3), otherwise the buoyed weight is not positive",
                        at(i, "density_kg_m3"),
                        comp.density_kg_m3,
                    )
                )
        if not any(comp.kind == "stabilizer" for comp in self.string):
            errors.append(
                field_error(
                    "no_stabilizer",
                    "needs at least one stabilizer (the lateral model spans the BHA "
                    "from the bit to the top stabilizer)",
                    ("string",),
                    None,
                )
            )
        return errors


# ----------------------------------------------------------------- error formatting


@dataclass(frozen=True)
class Issue:
    """One validation problem: where (the field path, list indices as integers), a message
    in words, and the error type (pydantic's, or ours)."""

    loc: Loc
    message: str
    type: str

    @property
    def field(self) -> str:
        """The field path as text, for one-line messages: 'string[3].length_m'."""
        return field_path(self.loc)

    def __str__(self) -> str:
        return f"{self.field}: {self.message}"


def without_union_tags(loc: Loc) -> Loc:
    """A pydantic loc less the discriminator tag it inserts after a string component's
    index: ('string', 3, 'stabilizer', 'x') -> ('string', 3, 'x')."""
    return tuple(
        part
        for i, part in enumerate(loc)
        if not (
            i >= 2
            and loc[i - 2] == "string"
            and isinstance(loc[i - 1], int)
            and part in _KIND_MODELS
        )
    )


def field_path(loc: Loc) -> str:
    """A field path as text: ('string', 3, 'x') -> 'string[3].x'; a key that is no
    identifier quoted (wellbore["a: b"]), so that the text reads one way only."""
    path = ""
    for part in loc:
        if isinstance(part, int):
            path += f"[{part}]"
        elif not part.isidentifier():
            path += f"[{json.dumps(part)}]"
        else:
            path += f".{part}" if path else part
    return path or "case"


def format_loc(loc: Loc) -> str:
    """A pydantic loc as a field path: ('string', 3, 'stabilizer', 'x') -> 'string[3].x'.

    The discriminator tag that pydantic inserts after a list index is dropped.
    """
    return field_path(without_union_tags(loc))


_SECTION_MODELS: dict[str, type[BaseModel]] = {
    "wellbore": Wellbore,
    "operation": Operation,
    "simulation": Simulation,
    "resonance": Resonance,
}


def _fields_at(title: str, parent: tuple[str | int, ...]) -> list[str]:
    """Field names of the model at ``parent`` (best effort), for 'did you mean' hints."""
    model: type[BaseModel] | None = None
    if not parent:
        model = Case if title == "Case" else None
    elif isinstance(parent[-1], str):
        last = parent[-1]
        model = _KIND_MODELS.get(last) or _SECTION_MODELS.get(last)
    return list(model.model_fields) if model is not None else []


_OWN_ERROR_TYPES = frozenset(
    {
        "inner_diameter_too_large",
        "blade_smaller_than_body",
        "window_start_after_end",
        "bit_not_first",
        "extra_bit",
        "duplicate_component",
        "wider_than_hole",
        "not_heavier_than_mud",
        "no_stabilizer",
    }
)


def _got(value: Any) -> str:
    if isinstance(value, bool) or value is None:
        text = repr(value)
    elif isinstance(value, float):
        text = _fmt(value)
    elif isinstance(value, int | str):
        text = repr(value)
    else:
        return ""
    if len(text) > 40:
        text = text[:37] + "..."
    return f" (got {text})"


def _issue(title: str, err: Any) -> Issue:
    kind: str = err["type"]
    loc: tuple[str | int, ...] = tuple(err["loc"])
    message: str = err["msg"]
    ctx = err.get("ctx") or {}
    if kind == "extra_forbidden":
        message = "unknown field"
        name = loc[-1] if loc else ""
        close = difflib.get_close_matches(str(name), _fields_at(title, loc[:-1]), n=1, cutoff=0.8)
        if close:
            message += f" (did you mean {close[0]!r}?)"
    elif kind == "union_tag_invalid":
        allowed = str(ctx.get("expected_tags", "")).replace("'", "")
        message = f"unknown component kind {ctx.get('tag')!r} (allowed: {allowed})"
        loc += ("kind",)
    elif kind == "union_tag_not_found":
        message = f"required field is missing (one of: {', '.join(COMPONENT_KINDS)})"
        loc += ("kind",)
    elif kind == "missing":
        message = "required field is missing"
    else:
        message = message.removeprefix("Value error, ")
        if message.startswith("Input should be "):
            message = "must be " + message.removeprefix("Input should be ")
        if kind not in _OWN_ERROR_TYPES:  # ours already quote the values
            message += _got(err.get("input"))
    message = " ".join(message.split())  # one line, whatever the input held
    return Issue(loc=without_union_tags(loc), message=message, type=kind)


def validation_issues(error: ValidationError) -> list[Issue]:
    """Every error of ``error`` as an :class:`Issue` with a field path and a plain message."""
    return [_issue(error.title, err) for err in error.errors(include_url=False)]


def format_validation_error(error: ValidationError, limit: int = 3) -> str:
    """One line: the first ``limit`` errors as 'path: message' joined by '; '."""
    issues = [str(issue) for issue in validation_issues(error)]
    line = "; ".join(issues[:limit])
    if len(issues) > limit:
        line += f" (and {len(issues) - limit} more)"
    return line


# -------------------------------------------------------------------------- loading


class CaseError(ValueError):
    """Bad case input (missing file, invalid JSON, schema violation); str is one line.

    ``issues`` holds every problem located at a field (empty for file and JSON errors).
    """

    def __init__(self, message: str, issues: tuple[Issue, ...] = ()) -> None:
        super().__init__(" ".join(message.split()))
        self.issues = issues

    @classmethod
    def at(cls, loc: Loc, message: str, kind: str) -> Self:
        """A problem of the field at ``loc``: str 'path: message', one issue."""
        issue = Issue(loc, " ".join(message.split()), kind)
        return cls(str(issue), (issue,))


class _DuplicateKey(ValueError):
    pass


def _no_duplicate_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    result: dict[str, Any] = {}
    for key, value in pairs:
        if key in result:
            raise _DuplicateKey(key)
        result[key] = value
    return result


def _validate(data: Any, prefix: str, model: type[BaseModel]) -> Any:
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        issues = tuple(validation_issues(exc))
        raise CaseError(prefix + format_validation_error(exc), issues) from exc


def decode_json(text: str | bytes, prefix: str = "") -> Any:
    """JSON text decoded, duplicate keys refused; raises CaseError saying where it breaks."""
    try:
        return json.loads(text, object_pairs_hook=_no_duplicate_keys)
    except json.JSONDecodeError as exc:
        raise CaseError(
            f"{prefix}invalid JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}"
        ) from exc
    except _DuplicateKey as exc:
        raise CaseError(f"{prefix}invalid JSON: duplicate key {exc.args[0]!r}") from exc
    except UnicodeDecodeError as exc:
        raise CaseError(f"{prefix}not UTF-8 text: {exc.reason}") from exc
    except ValueError:  # an integer past Python's int_max_str_digits
        digits = sys.get_int_max_str_digits()
        raise CaseError(f"{prefix}invalid JSON: a number of more than {digits} digits") from None
    except RecursionError:
        raise CaseError(f"{prefix}invalid JSON: arrays and objects nested too deeply") from None


def _parse(data: dict[str, Any] | str | bytes, prefix: str, model: type[BaseModel]) -> Any:
    if isinstance(data, str | bytes | bytearray):
        data = decode_json(data, prefix)
    return _validate(data, prefix, model)


def parse_case(data: dict[str, Any] | str | bytes) -> Case:
    """Validate a case given as a dict or as JSON text; raises CaseError (one line)."""
    return _parse(data, "", Case)


def load_case(path: str | os.PathLike[str]) -> Case:
    """Read and validate a case JSON file; raises CaseError (one line) on any bad input."""
    return load_document(path, Case)


def load_document(path: str | os.PathLike[str], model: type[BaseModel]) -> Any:
    """Read and validate a JSON document of `model`; raises CaseError (one line)."""
    try:
        with open(path, "rb") as handle:
            raw = handle.read()
    except FileNotFoundError as exc:
        raise CaseError(f"file not found: {os.fspath(path)}") from exc
    except OSError as exc:
        raise CaseError(f"cannot read {os.fspath(path)}: {exc.strerror}") from exc
    return _parse(raw, f"{os.fspath(path)}: ", model)
