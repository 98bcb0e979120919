"""Synthetic cases with closed-form answers (uniform span, uniform bar)."""

from __future__ import annotations

from documents.loading import parse_case

OD, ID = 0.2032, 0.0714
STEEL = 7850.0


def _comp(kind: str, length: float, **extra) -> dict:
    return {
        "kind": kind,
        "length_m": length,
        "outer_diameter_m": OD,
        "inner_diameter_m": ID,
        **extra,
    }


def case_document(string: list[dict], **sections) -> dict:
    doc = {
        "name": "synthetic",
        "wellbore": {
            "hole_diameter_m": 0.3112,
            "mud_density_kg_m3": 1000.0,
            "viscous_damping_n_s_m2": 0.0,
            "formation_youngs_modulus_pa": 2e10,
            "formation_poisson_ratio": 0.25,
            "formation_axial_stiffness_n_m": 0.0,
        },
        "string": string,
        "operation": {"weight_on_bit_n": 0.0, "rotary_speed_rpm": 0.0},
        "simulation": {"duration_s": 2.0, "initial_lateral_displacement_m": 0.0},
    }
    for key, value in sections.items():
        doc[key] = {**doc.get(key, {}), **value}
    return doc


def uniform_span(length_m: float, weight_on_bit_n: float):
    """One pinned-pinned span of one section; mud as dense as steel (no buoyed weight)."""
    string = [
        _comp("bit", 0.5),
        _comp("collar", length_m - 1.25),
        _comp("stabilizer", 1.5, blade_diameter_m=0.308),
    ]
    return parse_case(
        case_document(
            string,
            wellbore={"mud_density_kg_m3": STEEL - 1e-6},
            operation={"weight_on_bit_n": weight_on_bit_n},
        )
    )


def uniform_bar(length_m: float):
    """A uniform string fixed at the surface, free at the bit (no formation spring)."""
    string = [
        _comp("bit", 1.0),
        _comp("stabilizer", 1.0, blade_diameter_m=0.308),
        _comp("collar", length_m - 2.0),
    ]
    return parse_case(case_document(string))


def inclined_spans(length_m: float, spans: int, weight_on_bit_n: float = 0.0):
    """`spans` equal pinned spans of one section in a horizontal hole: the lateral load is the
    whole buoyed weight, q = w_b (N/m), and N0 = -WOB (cos 90 deg: no axial weight). The
    bit is as long as a stabilizer's half, so a span's centre is its collar's; 25 stations
    per span put one there. A wide hole: no contact."""
    string = [_comp("bit", 0.75)]
    for _ in range(spans):
        string += [_comp("collar", length_m - 1.5), _comp("stabilizer", 1.5, blade_diameter_m=0.5)]
    return parse_case(
        case_document(
            string,
            wellbore={"hole_diameter_m": 0.5, "inclination_deg": 90.0},
            operation={"weight_on_bit_n": weight_on_bit_n},
            simulation={"contact_stations_per_span": 25},
        )
    )
