"""The case, read as a plain dict (the case JSON): components, sections and loads.

Units are SI throughout; ``s`` is the distance from the bit face, upward, in metres.
MODEL.md's defaults apply where a field is absent.
"""

from __future__ import annotations

import json

import numpy as np

G = 9.81  # m/s^2
DEFAULT_E = 2.1e11  # Pa
DEFAULT_RHO = 7850.0  # kg/m^3
DEFAULT_CA = 1.0
NU_STEEL = 0.3  # Poisson's ratio of the string's steel (Hertz contact)
UNTOUCHABLE = ("bit", "stabilizer")  # components that never touch the wall laterally


def wellbore(case: dict) -> dict:
    """Wellbore fields with MODEL.md defaults (mud kg/m^3, Ca, damping N s/m^2, k_rock N/m)."""
    wb = case.get("wellbore", {})
    return {
        "rho_m": float(wb.get("mud_density_kg_m3", 0.0)),
        "ca": float(wb.get("added_mass_coefficient", DEFAULT_CA)),
        "c": float(wb.get("viscous_damping_n_s_m2", 0.0)),
        "k_rock": float(wb.get("formation_axial_stiffness_n_m", 0.0)),
    }


def layout(case: dict) -> list[dict]:
    """Components from the bit upward with ``s0``, ``s1`` (m) and section properties (SI).

    Per component: ``EA`` (N), ``EI`` (N m^2), ``m_lat`` = rho_s A_s + rho_m A_i + Ca rho_m A_o
    and ``m_ax`` = rho_s A_s (kg/m), buoyed weight ``w_b`` = (rho_s - rho_m) g A_s (N/m).
    """
    wb = wellbore(case)
    rho_m, ca = wb["rho_m"], wb["ca"]
    out, s0 = [], 0.0
    for comp in case["string"]:
        do, di = float(comp["outer_diameter_m"]), float(comp["inner_diameter_m"])
        e = float(comp.get("youngs_modulus_pa", DEFAULT_E))
        rho = float(comp.get("density_kg_m3", DEFAULT_RHO))
        a_s = np.pi / 4 * (do**2 - di**2)
        a_i, a_o = np.pi / 4 * di**2, np.pi / 4 * do**2
        s1 = s0 + float(comp["length_m"])
        out.append(
            {
                "kind": comp["kind"],
                "s0": s0,
                "s1": s1,
                "EA": e * a_s,
                "EI": e * np.pi / 64 * (do**4 - di**4),
                "m_lat": rho * a_s + rho_m * a_i + ca * rho_m * a_o,
                "m_ax": rho * a_s,
                "w_b": (rho - rho_m) * G * a_s,
                "raw": comp,
            }
        )
        s0 = s1
    return out


def stabilizer_centres(case: dict) -> np.ndarray:
    """Support points (m): the centre of every stabilizer, from the bit upward."""
    return np.array([(c["s0"] + c["s1"]) / 2 for c in layout(case) if c["kind"] == "stabilizer"])


def component_centre(case: dict, kind: str) -> tuple[float, dict] | None:
    """Centre (m) and raw dict of the first component of ``kind``, or None."""
    for c in layout(case):
        if c["kind"] == kind:
            return (c["s0"] + c["s1"]) / 2, c["raw"]
    return None


def inclination(case: dict) -> float:
    """Hole inclination alpha (rad) from ``wellbore.inclination_deg`` (0 vertical, default 0)."""
    return float(np.radians(float(case.get("wellbore", {}).get("inclination_deg", 0.0))))


def static_axial_force(case: dict, s: float | np.ndarray) -> np.ndarray:
    """Static axial force N0(s) (N, tension positive) = int_0^s w_b cos(alpha) ds' - WOB."""
    lay = layout(case)
    s = np.asarray(s, dtype=float)
    weight = np.zeros_like(s)
    for c in lay:
        weight += c["w_b"] * np.clip(s - c["s0"], 0.0, c["s1"] - c["s0"])
    return weight * np.cos(inclination(case)) - float(case["operation"]["weight_on_bit_n"])


def prepare_case(case: dict, inclination_deg: float | None = None, unexcited: bool = False) -> dict:
    """A copy of ``case``: ``wellbore.inclination_deg`` set if given; ``unexcited`` removes
    every excitation (VARD force amplitude 0, no ``mass_eccentricity_m``, initial lateral
    displacement 0), after which the lateral state must stay static."""
    out = json.loads(json.dumps(case))
    if inclination_deg is not None:
        out.setdefault("wellbore", {})["inclination_deg"] = float(inclination_deg)
    if unexcited:
        out.setdefault("simulation", {})["initial_lateral_displacement_m"] = 0.0
        for comp in out["string"]:
            comp.pop("mass_eccentricity_m", None)
            if comp["kind"] == "vard_tool":
                comp["force_amplitude_n"] = 0.0
    return out
