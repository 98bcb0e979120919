"""Axial bar model of the whole string: natural frequencies and the bit force under the VARD.

Linear bar elements (one DOF u per node, m) from the bit to the surface, fixed at the
surface (u(L) = 0), the bit on the formation spring k_rock (N/m), the shock sub a series
spring (N/m) and dashpot (N s/m) between a double node at its centre, mud damping c
(N s/m^2) along the whole string.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse.linalg as spla

from reference.case import component_centre, layout, wellbore
from reference.eigen import lowest_eigs, to_hz
from reference.mesh import assemble, element_props, mesh, node_index


def bar_system(case: dict, mesh_m: float) -> dict:
    """Bar matrices over [0, L] (one DOF u per node), the surface node removed (u(L) = 0).

    Double node at the shock-sub centre joined by its spring and dashpot; bit spring at the
    first node. Returns K, M (consistent m_ax), C (mud c int N_i N_j plus the dashpot), the
    nodes (m) and the VARD-tool node index (or None).
    """
    lay = layout(case)
    length = lay[-1]["s1"]
    ss = component_centre(case, "shock_sub")
    vard = component_centre(case, "vard_tool")
    extra = [p[0] for p in (ss, vard) if p is not None]
    pos = mesh(np.concatenate([[0.0, length], [c["s0"] for c in lay], extra]), mesh_m)
    if ss is not None:
        j = int(node_index(pos, ss[0])[0])
        pos = np.insert(pos, j, pos[j])  # pos[j] lower, pos[j+1] upper node of the shock sub
    h = np.diff(pos)
    elem = np.nonzero(h > 0)[0]
    he = h[elem]
    mids = pos[elem] + he / 2
    ea, m_ax = element_props(lay, mids, "EA"), element_props(lay, mids, "m_ax")
    dofs = np.stack([elem, elem + 1], axis=1)
    size = len(pos)
    kl = np.array([[1.0, -1.0], [-1.0, 1.0]])
    ml = np.array([[2.0, 1.0], [1.0, 2.0]]) / 6
    k = assemble((ea / he)[:, None, None] * kl, dofs, size).tolil()
    m = assemble((m_ax * he)[:, None, None] * ml, dofs, size)
    c = assemble((wellbore(case)["c"] * he)[:, None, None] * ml, dofs, size).tolil()
    k[0, 0] += wellbore(case)["k_rock"]
    if ss is not None:
        pair = [j, j + 1]
        k[np.ix_(pair, pair)] += float(ss[1]["axial_stiffness_n_m"]) * kl
        c[np.ix_(pair, pair)] += float(ss[1].get("axial_damping_n_s_m", 0.0)) * kl
    keep = np.arange(size - 1)  # u(L) = 0
    # first node at the VARD centre (the shock sub's centre never coincides with it)
    i_vard = None if vard is None else int(node_index(pos, vard[0])[0])
    return {
        "K": k.tocsr()[keep][:, keep],
        "M": m[keep][:, keep],
        "C": c.tocsr()[keep][:, keep],
        "nodes": pos[keep],
        "vard": i_vard,
    }


def axial_frequencies(case: dict, mesh_m: float = 2.0, count: int = 6) -> np.ndarray:
    """Lowest ``count`` axial natural frequencies (Hz, ascending) of the undamped bar model."""
    bar = bar_system(case, mesh_m)
    lam, _ = lowest_eigs(bar["K"], bar["M"], count)
    return to_hz(lam)


def bit_force_amplitude(
    case: dict, frequency_hz: float | None = None, mesh_m: float = 2.0
) -> float:
    """Steady amplitude (N) of the bit-formation force k_rock u(0) under the VARD force.

    Linear frequency response (K - omega^2 M + i omega C) U = F with F_V at the VARD centre,
    at the tool's ``frequency_hz`` unless given.
    """
    bar = bar_system(case, mesh_m)
    vard = component_centre(case, "vard_tool")
    if vard is None:
        return 0.0
    f_hz = float(vard[1]["frequency_hz"]) if frequency_hz is None else float(frequency_hz)
    omega = 2 * np.pi * f_hz
    force = np.zeros(bar["K"].shape[0], dtype=complex)
    force[bar["vard"]] = float(vard[1]["force_amplitude_n"])
    dyn = (bar["K"] - omega**2 * bar["M"] + 1j * omega * bar["C"]).tocsc()
    u = spla.spsolve(dyn, force)
    return float(wellbore(case)["k_rock"] * abs(u[0]))
