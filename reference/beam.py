"""Euler-Bernoulli beam matrices of the BHA's lateral planes, bit to top stabilizer centre.

Hermite cubic elements (DOFs v, v_s per node; m and rad), pinned at the bit and at every
stabilizer centre: consistent mass ``m_lat``, bending stiffness ``EI``, geometric
stiffness of the static axial force N0(s) (4-point Gauss) and the driving-torque coupling
of the two planes (MODEL.md).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from reference.case import layout, stabilizer_centres, static_axial_force
from reference.mesh import GAUSS_W, GAUSS_X, assemble, element_props, hermite, mesh, node_index


def beam_system(case: dict, mesh_m: float) -> dict:
    """Single-plane beam matrices over [0, top stabilizer centre] (DOFs v, v_s per node).

    Returns nodes (m), M (consistent m_lat), KE (EI), KGW (geometric stiffness of the weight
    part int_0^s w_b cos(alpha) of N0), KG1 (int N'^T N', geometric stiffness of a unit
    compression), GT (int N'^T N'', the torque coupling kernel), FW (int w_b N ds, the
    consistent nodal vector of the buoyed weight, N and N m), the pinned v DOF indices (bit
    first, then the stabilizers bottom up) and the free DOF indices (pins removed).
    """
    lay = layout(case)
    pins = stabilizer_centres(case)
    if pins.size == 0:
        raise ValueError("case needs at least one stabilizer")
    top = pins.max()
    bounds = [c["s0"] for c in lay if c["s0"] < top]
    nodes = mesh(np.concatenate([[0.0, top], bounds, pins]), mesh_m)
    h = np.diff(nodes)
    mids = nodes[:-1] + h / 2
    xi = (GAUSS_X + 1) / 2
    wq = GAUSS_W / 2 * h[:, None]  # (n_elem, n_gauss) weights in metres
    n, d1, d2 = hermite(xi, h)
    s_g = nodes[:-1, None] + xi[None, :] * h[:, None]
    weight = static_axial_force(case, s_g) + float(case["operation"]["weight_on_bit_n"])
    m_lat, ei = element_props(lay, mids, "m_lat"), element_props(lay, mids, "EI")

    def quad(f: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.einsum("eg,egi,egj->eij", wq * f, a, b)

    dofs = 2 * np.arange(len(h))[:, None] + np.arange(4)[None, :]
    size = 2 * len(nodes)
    pinned = 2 * node_index(nodes, np.concatenate([[0.0], pins]))
    ones = np.ones_like(wq)
    w_b = element_props(lay, mids, "w_b")
    fw = np.zeros(size)
    np.add.at(fw, dofs, np.einsum("eg,egi->ei", wq * w_b[:, None], n))
    return {
        "nodes": nodes,
        "M": assemble(quad(m_lat[:, None] * ones, n, n), dofs, size),
        "KE": assemble(quad(ei[:, None] * ones, d2, d2), dofs, size),
        "KGW": assemble(quad(weight, d1, d1), dofs, size),
        "KG1": assemble(quad(ones, d1, d1), dofs, size),
        "GT": assemble(quad(ones, d1, d2), dofs, size),
        "FW": fw,
        "pinned": pinned,
        "free": np.setdiff1d(np.arange(size), pinned),
    }


def plane_stiffness(case: dict, sysm: dict) -> sp.csr_matrix:
    """One plane's stiffness K = KE + KG(N0) (N/m, N, N m on the v, v_s DOFs), pins kept."""
    wob = float(case["operation"]["weight_on_bit_n"])
    return sysm["KE"] + sysm["KGW"] - wob * sysm["KG1"]


def lateral_matrices(
    case: dict, mesh_m: float, torque: bool, sysm: dict | None = None
) -> tuple[sp.spmatrix, ...]:
    """Reduced (pins removed) K, M of one plane, or of the torque-coupled two planes (v, w).

    ``sysm``: the case's ``beam_system`` at ``mesh_m`` if already built.
    """
    sysm = beam_system(case, mesh_m) if sysm is None else sysm
    k = plane_stiffness(case, sysm)
    f = sysm["free"]
    k, m = k[f][:, f], sysm["M"][f][:, f]
    if not torque:
        return k, m
    t_b = float(case["operation"].get("torque_on_bit_n_m", 0.0))
    gt = sysm["GT"][f][:, f]
    # 1/2 int T (v' w'' - w' v'') = 1/2 q^T A q with A_vw = T GT, A_wv = -T GT; K = (A + A^T)/2.
    k_vw = 0.5 * t_b * (gt - gt.T)
    k2 = sp.bmat([[k, k_vw], [k_vw.T, k]], format="csr")
    return k2, sp.block_diag([m, m], format="csr")
