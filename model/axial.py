"""Axial Ritz space of the whole string: bar elements, symbolic in the design.

Linear bar elements over [0, L] (fine in the lateral domain, coarse above), fixed at the
surface, the bit on the formation spring, the shock sub as a series spring and dashpot
between a double node at its centre (its steel on both sides). The axial eigenfunctions
and the static VARD correction mode are computed in this space (model.reduction).
"""

from __future__ import annotations

import casadi as ca

from model.layout import Layout


class _Assembly:
    """Entries of a symbolic sparse matrix, summed per (row, column) in the order added
    (the same sums as adding into the matrix, without re-indexing it at every entry)."""

    def __init__(self, n: int):
        self.n = n
        self.entries: dict[tuple[int, int], object] = {}

    def add(self, i: int, j: int, value) -> None:
        if i >= 0 and j >= 0:
            old = self.entries.get((i, j))
            self.entries[(i, j)] = value if old is None else old + value

    def link(self, i: int, j: int, value) -> None:
        """Add value * [[1, -1], [-1, 1]] between dofs i, j (-1 = fixed)."""
        self.add(i, i, value)
        self.add(j, j, value)
        self.add(i, j, -value)
        self.add(j, i, -value)

    def consistent(self, i: int, j: int, value) -> None:
        """Add value / 6 * [[2, 1], [1, 2]] between dofs i, j (consistent line integral)."""
        self.add(i, i, value / 3)
        self.add(j, j, value / 3)
        self.add(i, j, value / 6)
        self.add(j, i, value / 6)

    def matrix(self) -> ca.SX:
        rows, cols = zip(*self.entries, strict=True)
        return ca.SX.triplet(
            list(rows), list(cols), ca.vertcat(*self.entries.values()), self.n, self.n
        )


def fe_matrices(layout: Layout, p: dict) -> dict:
    """Symbolic stiffness, mass and damping of the axial bar model (N/m, kg, N s/m).

    stiffness: int EA u_s^2 + k_rock u(0)^2 + k_ss (jump)^2; mass: int rho_s A_s u^2;
    damping: c int u^2 + c_ss (jump rate)^2 (each as the matrix of 1/2 x^T A x).
    """
    n = layout.axial_dofs
    lengths = p["lengths_m"]
    k, m, c = _Assembly(n), _Assembly(n), _Assembly(n)
    for e in layout.axial_elements:
        sec = layout.sections[e.component]
        h = lengths[e.component] / e.count
        k.link(e.left, e.right, sec.axial_stiffness_n / h)
        m.consistent(e.left, e.right, sec.axial_mass_kg_m * h)
        c.consistent(e.left, e.right, p["viscous_damping_n_s_m2"] * h)
    k.add(0, 0, p["formation_axial_stiffness_n_m"])
    if layout.shock_sub_dofs is not None:
        lo, up = layout.shock_sub_dofs
        k.link(lo, up, p["shock_sub_stiffness_n_m"])
        c.link(lo, up, p["shock_sub_damping_n_s_m"])
    return {"stiffness": k.matrix(), "mass": m.matrix(), "damping": c.matrix()}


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
