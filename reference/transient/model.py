"""The two-plane lateral dynamic model of the BHA, and its static state.

Both lateral planes ``v`` (toward the high side) and ``w`` of the beam from the bit to the
top stabilizer's centre (``reference.beam``: consistent mass m_lat, EI, geometric stiffness
of N0, pinned at the bit and every stabilizer centre; optionally the driving-torque
coupling), with mud damping C = c int N^T N ds per plane (c in N s/m^2), the eccentric
rotating load q = rho_s A_s e Omega^2 (N/m) on components with ``mass_eccentricity_m``,
the lateral gravity load w_b sin(alpha) toward -v, Hertz contact stations and the initial
displacement. DOFs: [v free, w free] (m, rad).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from reference.beam import beam_system, lateral_matrices
from reference.case import inclination, layout, stabilizer_centres, wellbore
from reference.contact import stations
from reference.mesh import GAUSS_W, GAUSS_X, assemble, element_props, hermite
from reference.static import Wall, lateral_load, residual_scale, solve_static, station_rows


def _initial_shape(case: dict, nodes, pins, wq, n_sh, dofs, n1, free) -> np.ndarray:
    """v = A sin(pi xi) in every span (A: ``simulation.initial_lateral_displacement_m``, by
    default 1 mm in a vertical well, 0 in an inclined one), L2-projected on the free DOFs."""
    amp = case.get("simulation", {}).get("initial_lateral_displacement_m")
    amp = float(amp) if amp is not None else (0.001 if inclination(case) == 0 else 0.0)
    h = np.diff(nodes)
    xi = (GAUSS_X + 1) / 2
    s_g = nodes[:-1, None] + xi[None, :] * h[:, None]
    j_g = np.clip(np.searchsorted(pins, s_g, side="right") - 1, 0, len(pins) - 2)
    phi = amp * np.sin(np.pi * (s_g - pins[j_g]) / (pins[j_g + 1] - pins[j_g]))
    g1 = np.zeros(2 * len(nodes))
    np.add.at(g1, dofs, np.einsum("eg,egi->ei", wq * phi, n_sh))
    return spla.spsolve(n1.tocsc(), g1[free])


def _eccentric_load(lay: list[dict], mids, omega: float, wq, n_sh, dofs, size) -> np.ndarray:
    """Consistent nodal amplitude (N, N m) of the rotating load q = rho_s A_s e Omega^2 (N/m)
    on the components with ``mass_eccentricity_m`` e (m); Omega in rad/s."""
    lay_e = [dict(c, ecc=float(c["raw"].get("mass_eccentricity_m", 0.0))) for c in lay]
    q = element_props(lay_e, mids, "m_ax") * element_props(lay_e, mids, "ecc") * omega**2
    f1 = np.zeros(size)
    np.add.at(f1, dofs, np.einsum("eg,egi->ei", wq * q[:, None], n_sh))
    return f1


def build(
    case: dict, mesh_m: float = 0.1, torque: bool = False, stations_per_span: int | None = None
) -> dict:
    """Two-plane FE system (DOFs [v free, w free]) with loads, damping, stations and spans.

    Stations: every FE node off the bit and the stabilizers (None) or n per span
    (``reference.contact.station_positions``). The keys: K, M, C (N/m, kg, N s/m), ``f1``
    (the eccentric load's amplitude, N), ``fg`` (gravity, N), ``x0`` (initial
    displacement, m), ``B`` (station shape rows) and the station and span tables.
    """
    lay = layout(case)
    sysm = beam_system(case, mesh_m)
    nodes, free = sysm["nodes"], sysm["free"]
    pins = np.concatenate([[0.0], stabilizer_centres(case)])
    nf = len(free)

    k, m = lateral_matrices(case, mesh_m, torque, sysm=sysm)
    if not torque:
        k, m = sp.block_diag([k, k], format="csr"), sp.block_diag([m, m], format="csr")

    # unit-density consistent matrix int N^T N ds and the load / initial-shape vectors
    h = np.diff(nodes)
    mids = nodes[:-1] + h / 2
    xi = (GAUSS_X + 1) / 2
    wq = GAUSS_W / 2 * h[:, None]
    n_sh = hermite(xi, h)[0]
    dofs = 2 * np.arange(len(h))[:, None] + np.arange(4)[None, :]
    size = 2 * len(nodes)
    n1 = assemble(np.einsum("eg,egi,egj->eij", wq, n_sh, n_sh), dofs, size)[free][:, free]

    omega = 2 * np.pi * float(case["operation"]["rotary_speed_rpm"]) / 60
    f1 = _eccentric_load(lay, mids, omega, wq, n_sh, dofs, size)
    x0v = _initial_shape(case, nodes, pins, wq, n_sh, dofs, n1, free)

    c_mud = wellbore(case)["c"]
    fg, total = lateral_load(case, sysm)
    st = stations(case, pins, nodes, stations_per_span)
    return {
        "case": case,
        "mesh_m": mesh_m,
        "torque": torque,
        "nodes": nodes,
        "pins": pins,
        "nf": nf,
        "K": k.tocsr(),
        "M": m.tocsr(),
        "C": sp.block_diag([c_mud * n1, c_mud * n1], format="csr"),
        "N1": n1,
        "f1": f1[free],
        "alpha": inclination(case),
        "fg": fg,
        "lateral_load_n": total,
        "scale": residual_scale(free, mesh_m),
        "omega": omega,
        "x0": np.concatenate([x0v, np.zeros(nf)]),
        "B": station_rows(nodes, st["pos"], free),
        "st_pos": st["pos"],
        "st_span": st["span"],
        "st_clear": st["c"],
        "st_kh": st["k"],
        "node_rows": station_rows(nodes, nodes, free),  # nodal v (0 at the pins)
        "node_span": np.clip(np.searchsorted(pins, nodes, side="right") - 1, 0, len(pins) - 2),
    }


def model_static_state(model: dict, contact: bool = True, steps: int = 10) -> dict:
    """Static equilibrium K x + B^T f(B x) = f_g of the model with ITS contact stations.

    f_g the lateral gravity load, K the model's own stiffness (KE + KG(N0), with the torque
    coupling if built so), f the Hertz force at the model's stations, solved by
    ``reference.static.solve_static``, so the transient starts in equilibrium. With every
    node as stations it is the case's ``reference.static_state``. contact=False: the
    linear solve K x = f_g (the contact-off runs). A vertical well (no lateral load) gives
    x = 0 without any solve.

    Returns x (free DOFs, [v, w], m), the station forces ``F`` (N, |F| per station), the
    residual max-norm ``residual_n`` (N), the Newton ``iterations`` and the stations in
    contact (``active``); cached in the model per (contact, steps).
    """
    cache = model.setdefault("static_cache", {})
    if (contact, steps) not in cache:
        cache[contact, steps] = _static_solve(model, contact, steps)
    return cache[contact, steps]


def _static_solve(model: dict, contact: bool, steps: int) -> dict:
    """``model_static_state`` without the cache."""
    fg, k, scale = model["fg"], model["K"], model["scale"]
    if contact or model["lateral_load_n"] == 0.0:
        wall = Wall(model["B"], model["st_clear"], model["st_kh"])
        return solve_static(k, fg, wall, scale, model["lateral_load_n"], steps)
    x = spla.spsolve(k.tocsc(), fg)
    res = k @ x - fg
    return {
        "x": x,
        "F": np.zeros(len(model["st_clear"])),
        "residual_n": float(np.abs(res * scale).max()),
        "iterations": 1,
        "active": np.zeros(0, dtype=int),
    }
