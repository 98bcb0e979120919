"""Design and operating values: the parameters `p` of a built model.

Everything a design, a sweep or an operating point may change enters the CasADi functions
as one of these named parameters, so that a built model serves all of them and the
optimizer gets exact derivatives with respect to each. Their names, sizes, order and case
fields are model/parameter_table.py's.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np

from model.layout import STEEL_POISSON, Layout
from model.parameter_table import TABLE


def parameter_sizes(layout: Layout) -> dict[str, int]:
    """Name and length of every parameter, in the order of the packed vector (the table's)."""
    sizes = {
        "one": 1,
        "component": len(layout.sections),
        "station": layout.station_count,
        "window_station": len(layout.window_spans) * layout.window_stations,
    }
    return {row.name: sizes[row.size] for row in TABLE if row.size is not None}


def parameter_offsets(layout: Layout) -> dict[str, int]:
    """Index of every parameter's first entry in the packed vector."""
    out, i = {}, 0
    for name, n in parameter_sizes(layout).items():
        out[name] = i
        i += n
    return out


def symbols(layout: Layout) -> dict[str, ca.SX]:
    """One SX symbol per parameter."""
    return {name: ca.SX.sym(name, n) for name, n in parameter_sizes(layout).items()}


def pack(layout: Layout, values: dict[str, object]) -> np.ndarray:
    """The packed parameter vector from a name -> value dict."""
    parts = []
    for name, n in parameter_sizes(layout).items():
        v = np.atleast_1d(np.asarray(values[name], dtype=float))
        if v.size != n:
            raise ValueError(f"parameter {name} has {v.size} values, expected {n}")
        parts.append(v)
    return np.concatenate(parts)


def unpack(layout: Layout, vector):
    """Split a packed vector (numeric or symbolic) into the name -> value dict."""
    out, i = {}, 0
    for name, n in parameter_sizes(layout).items():
        out[name] = vector[i : i + n]
        i += n
    return out


def section_hertz_stiffness(wellbore, layout: Layout, component: int) -> float:
    """k_H = 4/3 E* sqrt(R*) of a component against the wall, N/m^1.5 (MODEL.md)."""
    if wellbore.hertz_stiffness_n_m1_5 is not None:
        return wellbore.hertz_stiffness_n_m1_5
    sec = layout.sections[component]
    inv_e = (1 - STEEL_POISSON**2) / sec.youngs_modulus_pa + (
        1 - wellbore.formation_poisson_ratio**2
    ) / wellbore.formation_youngs_modulus_pa
    hole_radius = layout.hole_diameter_m / 2
    ro = sec.outer_diameter_m / 2
    r_star = ro * hole_radius / (hole_radius - ro) if hole_radius > ro else 1e6
    return 4 / 3 / inv_e * math.sqrt(r_star)


def station_values(case, layout: Layout) -> dict[str, np.ndarray]:
    """Hertz stiffness (N/m^1.5) and clearance (m) of every station, and the window
    stations' span fractions: the regular stations on, the windows off (k_H = 0, spread
    evenly over their span, clearance of the span's first station) until
    `model.windows.place_windows` places them."""
    regular = [
        section_hertz_stiffness(case.wellbore, layout, st.component) for st in layout.stations
    ]
    clearance = [st.clearance_m for st in layout.stations]
    count, windows = layout.window_stations, len(layout.window_spans)
    for j in layout.window_spans:
        mine = [st.clearance_m for st in layout.stations if st.span == j]
        clearance += [mine[0] if mine else 0.0] * count
    return {
        "hertz_stiffness_n_m1_5": np.concatenate([regular, np.zeros(windows * count)]),
        "station_clearance_m": np.array(clearance),
        "window_xi": np.tile((np.arange(count) + 0.5) / max(count, 1), windows),
    }


def station_contact(layout: Layout, p) -> tuple[np.ndarray, np.ndarray]:
    """Hertz stiffness (N/m^1.5) and radial clearance (m) of every station at p."""
    values = unpack(layout, p)
    return (
        np.asarray(values["hertz_stiffness_n_m1_5"], dtype=float),
        np.asarray(values["station_clearance_m"], dtype=float),
    )


def derived_values(case, layout: Layout) -> dict[str, object]:
    """The values of the table's rows without a case path: the stations' and the seed."""
    return station_values(case, layout) | {
        "initial_lateral_displacement_m": case.initial_lateral_displacement_m
    }


def case_values(case, layout: Layout) -> dict[str, object]:
    """Parameter values of a validated case: each row's at its case path, the rest derived."""
    fields = {row.name: row.read(case) for row in TABLE if row.size and row.path}
    return fields | derived_values(case, layout)
