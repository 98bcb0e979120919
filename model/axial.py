"""Axial Ritz space of the whole string: bar elements, symbolic in the design.

Linear bar elements over [0, L] (fine in the lateral domain, coarse above), fixed at the
surface, the bit on the formation spring, the shock sub as a series spring and dashpot
between a double node at its centre (its steel on both sides). The axial eigenfunctions
and the static VARD correction mode are computed in this space (model.reduction).
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from model.layout import Layout


class _Assembly:
    """Entries of a symbolic sparse matrix, each the sum of its terms in the order added
    (the same sums as adding into the matrix term by term, formed for all entries at once)."""

    def __init__(self, n: int):
        self.n = n
        self.rows: list[np.ndarray] = []
        self.cols: list[np.ndarray] = []
        self.terms: list[ca.SX] = []

    def add(self, i, j, values) -> None:
        """Add values (a column) at the entries (i, j) (arrays; -1 = fixed: left out)."""
        i, j = np.atleast_1d(i), np.atleast_1d(j)
        keep = np.flatnonzero((i >= 0) & (j >= 0))
        self.rows.append(i[keep])
        self.cols.append(j[keep])
        self.terms.append(values[keep.tolist(), 0])

    def _pairs(self, i, j, diagonal, coupling) -> None:
        """Add [[diagonal, coupling], [coupling, diagonal]] between dofs i and j (arrays),
        element by element: (i, i), (j, j), (i, j), (j, i)."""
        i, j = np.atleast_1d(i), np.atleast_1d(j)
        count = len(i)
        values = ca.vertcat(diagonal, coupling)
        index = np.arange(count)[:, None] + np.array([0, 0, count, count])
        self.add(
            np.stack([i, j, i, j], axis=1).ravel(),
            np.stack([i, j, j, i], axis=1).ravel(),
            values[index.ravel().tolist(), 0],
        )

    def link(self, i, j, value) -> None:
        """Add value * [[1, -1], [-1, 1]] between dofs i, j (-1 = fixed)."""
        self._pairs(i, j, value, -value)

    def consistent(self, i, j, value) -> None:
        """Add value / 6 * [[2, 1], [1, 2]] between dofs i, j (consistent line integral)."""
        self._pairs(i, j, value / 3, value / 6)

    def matrix(self) -> ca.SX:
        rows, cols = np.concatenate(self.rows), np.concatenate(self.cols)
        terms = ca.vertcat(*self.terms)
        keys, entry = np.unique(rows * self.n + cols, return_inverse=True)
        order = np.argsort(entry, kind="stable")  # each entry's terms, in the order added
        first = np.searchsorted(entry[order], np.arange(len(keys)))
        count = np.bincount(entry, minlength=len(keys))
        value = terms[order[first].tolist(), 0]
        for level in range(1, count.max()):
            more = np.flatnonzero(count > level)
            value[more.tolist(), 0] = (
                value[more.tolist(), 0] + terms[(order[first[more] + level]).tolist(), 0]
            )
        return ca.SX.triplet(
            (keys // self.n).tolist(), (keys % self.n).tolist(), value, self.n, self.n
        )


def fe_matrices(layout: Layout, p: dict) -> dict:
    """Symbolic stiffness, mass and damping of the axial bar model (N/m, kg, N s/m).

    stiffness: int EA u_s^2 + k_rock u(0)^2 + k_ss (jump)^2; mass: int rho_s A_s u^2;
    damping: c int u^2 + c_ss (jump rate)^2 (each as the matrix of 1/2 x^T A x).
    """
    n = layout.axial_dofs
    lengths = p["lengths_m"]
    elements = layout.axial_elements
    sections = [layout.sections[e.component] for e in elements]
    left = np.array([e.left for e in elements])
    right = np.array([e.right for e in elements])
    h = lengths[[e.component for e in elements], 0] / ca.DM([e.count for e in elements])
    k, m, c = _Assembly(n), _Assembly(n), _Assembly(n)
    k.link(left, right, ca.DM([sec.axial_stiffness_n for sec in sections]) / h)
    m.consistent(left, right, ca.DM([sec.axial_mass_kg_m for sec in sections]) * h)
    c.consistent(left, right, p["viscous_damping_n_s_m2"] * h)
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
