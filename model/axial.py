"""Axial Ritz space of the whole string: bar elements, symbolic in the design.

Linear bar elements over [0, L] (fine in the lateral domain, coarse above), fixed at the
surface, the bit on the formation spring, the shock sub as a series spring and dashpot
between a double node at its centre (its steel on both sides). The axial eigenfunctions
and the static VARD correction mode are computed in this space (model.reduction).
"""

from __future__ import annotations

import casadi as ca

from model.layout import Layout


def _add(mat, i: int, j: int, value):
    if i >= 0 and j >= 0:
        mat[i, j] = mat[i, j] + value


def _add_link(mat, i: int, j: int, value):
    """Add value * [[1, -1], [-1, 1]] between dofs i, j (-1 = fixed)."""
    _add(mat, i, i, value)
    _add(mat, j, j, value)
    _add(mat, i, j, -value)
    _add(mat, j, i, -value)


def _add_consistent(mat, i: int, j: int, value):
    """Add value / 6 * [[2, 1], [1, 2]] between dofs i, j (consistent line integral)."""
    _add(mat, i, i, value / 3)
    _add(mat, j, j, value / 3)
    _add(mat, i, j, value / 6)
    _add(mat, j, i, value / 6)


def fe_matrices(layout: Layout, p: dict) -> dict:
    """Symbolic stiffness, mass and damping of the axial bar model (N/m, kg, N s/m).

    stiffness: int EA u_s^2 + k_rock u(0)^2 + k_ss (jump)^2; mass: int rho_s A_s u^2;
    damping: c int u^2 + c_ss (jump rate)^2 (each as the matrix of 1/2 x^T A x).
    """
    n = layout.axial_dofs
    lengths = p["lengths_m"]
    k = ca.SX(ca.Sparsity(n, n))
    m = ca.SX(ca.Sparsity(n, n))
    c = ca.SX(ca.Sparsity(n, n))
    for e in layout.axial_elements:
        sec = layout.sections[e.component]
        h = lengths[e.component] / e.count
        _add_link(k, e.left, e.right, sec.axial_stiffness_n / h)
        _add_consistent(m, e.left, e.right, sec.axial_mass_kg_m * h)
        _add_consistent(c, e.left, e.right, p["viscous_damping_n_s_m2"] * h)
    _add(k, 0, 0, p["formation_axial_stiffness_n_m"])
    if layout.shock_sub_dofs is not None:
        lo, up = layout.shock_sub_dofs
        _add_link(k, lo, up, p["shock_sub_stiffness_n_m"])
        _add_link(c, lo, up, p["shock_sub_damping_n_s_m"])
    return {"stiffness": k, "mass": m, "damping": c}


def span_compliance(layout: Layout, lengths, shock_sub_stiffness):
    """Axial compliance of every lateral span, int ds / EA (+ 1 / k_ss if it holds the spring).

    The axial force of a span under the foreshortening of its lateral deflection is
    (stretch + foreshortening) / compliance (model.equations).
    """
    out = []
    for segs in layout.spans:
        c = 0
        for seg in segs:
            c = (
                c
                + (seg.f1 - seg.f0)
                * lengths[seg.component]
                / layout.sections[seg.component].axial_stiffness_n
            )
            if seg.component == layout.shock_sub and seg.f0 <= 0.5 <= seg.f1:
                c = c + 1 / shock_sub_stiffness
        out.append(c)
    return out


def unit_load(layout: Layout, dof: int):
    """Column with a unit entry at one dof (a point force there, N)."""
    col = ca.DM(layout.axial_dofs, 1)
    col[dof] = 1.0
    return col
