"""How numbers are shown: an explicit per-field unit map and a few number formats.

The result documents are in SI (the field name carries the unit); a report shows some of
them in the unit an engineer reads (kN, mm, MN/m), and in field units (`units="field"`) in
the planner's unit first with the SI one after it: "8.000 in (203.2 mm)". Every field is
listed here by name, so no unit is guessed from a name fragment; an unknown field is
shown as it is.
"""

from __future__ import annotations

from dataclasses import dataclass

from documents.results.units import factor

IN_M = 0.0254  # one inch, m


@dataclass(frozen=True)
class Quantity:
    """How one document field is shown: label, display unit and factor from the SI value."""

    label: str
    unit: str = ""
    scale: float = 1.0
    inches: bool = False  # a diameter: also given in inches
    none: str = "default"  # what a null value means
    field: str = ""  # the field unit (pint's name), "" where field units change nothing
    si: str = ""  # the SI unit of the document's value (pint's name), with `field`

    @property
    def field_scale(self) -> float:
        """The factor from the SI value to the field unit."""
        return factor(self.si, self.field)


FIELD_NAMES = {"ft*lbf": "ft·lbf", "lbf/in": "lbf/in", "klbf/in": "klbf/in", "lbf*s/in": "lbf s/in"}


def _diameter(words: str) -> Quantity:
    return Quantity(words, "mm", 1e3, inches=True, field="in", si="m")


def _length_mm(words: str) -> Quantity:
    return Quantity(words, "mm", 1e3, field="in", si="m")


def _kn(words: str, field: str = "klbf") -> Quantity:
    return Quantity(words, "kN", 1e-3, field=field, si="N")


def _stiffness(words: str) -> Quantity:
    return Quantity(words, "MN/m", 1e-6, field="klbf/in", si="N/m")


FIELDS: dict[str, Quantity] = {
    # wellbore
    "hole_diameter_m": _diameter("hole diameter"),
    "mud_density_kg_m3": Quantity("mud density", "kg/m³", field="ppg", si="kg/m**3"),
    "added_mass_coefficient": Quantity("added-mass coefficient"),
    "viscous_damping_n_s_m2": Quantity("viscous damping", "N s/m²"),
    "formation_youngs_modulus_pa": Quantity("formation Young's modulus", "GPa", 1e-9),
    "formation_poisson_ratio": Quantity("formation Poisson ratio"),
    "formation_axial_stiffness_n_m": _stiffness("formation axial stiffness"),
    "hertz_stiffness_n_m1_5": Quantity(
        "Hertz contact constant", "N/m^1.5", none="from the formation's elastic constants"
    ),
    "inclination_deg": Quantity("hole inclination", "°"),
    # operation
    "weight_on_bit_n": _kn("weight on bit"),
    "rotary_speed_rpm": Quantity("rotary speed", "rpm"),
    "torque_on_bit_n_m": Quantity("torque on bit", "kN m", 1e-3, field="ft*lbf", si="N*m"),
    # simulation settings
    "duration_s": Quantity("simulated time", "s"),
    "output_sample_rate_hz": Quantity("output sample rate", "Hz"),
    "steady_state_start_s": Quantity("analysis window start", "s", none="half the duration"),
    "initial_lateral_displacement_m": _length_mm("initial lateral displacement"),
    "axial_modes": Quantity("axial modes"),
    "lateral_modes": Quantity("lateral modes per plane"),
    "contact_stations_per_span": Quantity("contact stations per span"),
    "contact_window_stations": Quantity(
        "contact window stations per span",
        none="default (none in a vertical well, 32 in an inclined hole)",
    ),
    "relative_tolerance": Quantity("integrator relative tolerance"),
    "absolute_tolerance": Quantity("integrator absolute tolerance"),
    "max_steps_per_sample": Quantity("integrator steps allowed per sample"),
    # resonance settings
    "margin": Quantity("required resonance margin", "%", 100.0),
    "modes": Quantity("modes checked (axial and lateral)"),
    "rotary_harmonics": Quantity("rotary harmonics k (f = k rpm / 60)"),
    # components
    "length_m": Quantity("length", "m", field="ft", si="m"),
    "outer_diameter_m": _diameter("outer diameter"),
    "inner_diameter_m": _diameter("inner diameter"),
    "blade_diameter_m": _diameter("blade diameter"),
    "youngs_modulus_pa": Quantity("Young's modulus", "GPa", 1e-9),
    "density_kg_m3": Quantity("density", "kg/m³"),
    "mass_eccentricity_m": _length_mm("mass eccentricity"),
    "force_amplitude_n": _kn("VARD force amplitude"),
    "frequency_hz": Quantity("VARD frequency", "Hz"),
    "axial_stiffness_n_m": _stiffness("shock-sub stiffness"),
    "axial_damping_n_s_m": Quantity(
        "shock-sub damping", "kN s/m", 1e-3, field="lbf*s/in", si="N*s/m"
    ),
    # design variables
    "shock_sub_stiffness_n_m": _stiffness("shock-sub stiffness"),
    "vard_frequency_hz": Quantity("VARD frequency", "Hz"),
    "vard_force_amplitude_n": _kn("VARD force amplitude"),
    "position_m": Quantity("stabilizer centre height", "m", field="ft", si="m"),
    # static state in the hole
    "side_force_n": _kn("side force", "lbf"),
    "bit_tilt_rad": Quantity("bit tilt (+ toward the high side)", "mrad", 1e3),
    "max_sag_m": _length_mm("largest sag"),
    "resting_wall_force_n": _kn("resting wall force", "lbf"),
    "hook_load_n": _kn("hook load"),
    "newton_iterations": Quantity("Newton iterations of the static solve"),
    # solver statistics
    "build_s": Quantity("model build", "s"),
    "static_s": Quantity("static solve", "s"),
    "reduce_s": Quantity("modal reduction", "s"),
    "integrate_s": Quantity("time integration", "s"),
    "steps": Quantity("integrator steps"),
    "residual_evaluations": Quantity("residual evaluations"),
    "samples": Quantity("output samples"),
    "axial_correction_modes": Quantity("axial correction modes"),
    "lateral_modes_per_plane": Quantity("lateral modes per plane"),
    "generalized_coordinates": Quantity("generalized coordinates"),
    "wall_time_s": Quantity("wall time", "s"),
    # what the optimizer minimises
    "contact_severity_n": Quantity("contact severity", "N", field="lbf", si="N"),
}

KIND_NAMES = {
    "bit": "bit",
    "vard_tool": "VARD tool",
    "shock_sub": "shock sub",
    "stabilizer": "stabilizer",
    "collar": "drill collar",
    "hwdp": "heavy-weight drill pipe",
    "drill_pipe": "drill pipe",
}


def number(value: float | int | None, digits: int = 4) -> str:
    """A number to `digits` significant figures, without a spurious exponent: 1504, 0.0541."""
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if value == 0:
        return "0"
    if abs(value) >= 1e6 or abs(value) < 1e-3:
        return f"{value:.{digits - 1}e}"
    if abs(value) >= 10**digits:
        return f"{value:.0f}"
    return f"{value:.{digits}g}"


def percent(ratio: float | None, digits: int = 3) -> str:
    """A ratio as a percentage: 0.121 -> '12.1 %'."""
    return "–" if ratio is None else f"{number(100 * ratio, digits)} %"


def label(key: str) -> str:
    """The words for a field name; the name itself when unknown."""
    return FIELDS[key].label if key in FIELDS else key.replace("_", " ")


def unit(key: str) -> str:
    return FIELDS[key].unit if key in FIELDS else ""


def scale(key: str) -> float:
    """The factor from a field's SI value to its display unit."""
    return FIELDS[key].scale if key in FIELDS else 1.0


def axis_label(key: str) -> str:
    """A field as an axis label with its display unit: 'weight on bit (kN)'."""
    return label(key) + (f" ({unit(key)})" if unit(key) else "")


def shown(key: str, value, units: str = "si") -> str:
    """A field's value in its display unit, with the unit: '311.2 mm (12.25 in)'; in field
    units the field unit first: '12.250 in (311.2 mm)', '22.48 klbf (100 kN)'."""
    if isinstance(value, list):
        return ", ".join(v if isinstance(v, str) else number(v) for v in value)
    if value is None:
        return FIELDS[key].none if key in FIELDS else "–"
    if isinstance(value, str):
        return value
    q = FIELDS.get(key)
    if q is None or isinstance(value, bool):
        return number(value)
    text = number(value * q.scale) + (f" {q.unit}" if q.unit else "")
    if units == "field" and q.field:
        field = value * q.field_scale
        figure = f"{field:.3f}" if q.field == "in" else number(field)
        return f"{figure} {FIELD_NAMES.get(q.field, q.field)} ({text})"
    if q.inches:
        text += f" ({number(value / IN_M, 4)} in)"
    return text


def kind_name(kind: str) -> str:
    return KIND_NAMES.get(kind, kind.replace("_", " "))
