"""Meshes, Gauss quadrature, Hermite cubic shape functions and the assembly of element matrices.

Positions ``s`` are in metres from the bit face; element matrices are assembled into
scipy sparse matrices on global DOFs.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

GAUSS_X, GAUSS_W = np.polynomial.legendre.leggauss(4)  # exact to degree 7 on [-1, 1]


def mesh(breaks: np.ndarray, mesh_m: float) -> np.ndarray:
    """Node positions (m): every break point, intervals split evenly into elements <= mesh_m."""
    breaks = np.unique(np.round(breaks, 12))
    pieces = [breaks[:1]]
    for a, b in zip(breaks[:-1], breaks[1:], strict=True):
        n = max(1, int(np.ceil((b - a) / mesh_m - 1e-9)))
        pieces.append(np.linspace(a, b, n + 1)[1:])
    return np.concatenate(pieces)


def node_index(nodes: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Index of the (first) node at each position s (m)."""
    idx = np.abs(nodes[None, :] - np.atleast_1d(s)[:, None]).argmin(axis=1)
    if not np.allclose(nodes[idx], s, atol=1e-9):
        raise ValueError("position is not a mesh node")
    return idx


def element_props(lay: list[dict], mids: np.ndarray, key: str) -> np.ndarray:
    """Property ``key`` of the component (``case.layout``) containing each element midpoint."""
    tops = np.array([c["s1"] for c in lay])
    idx = np.minimum(np.searchsorted(tops, mids, side="right"), len(lay) - 1)
    return np.array([lay[i][key] for i in idx])


def hermite(xi: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hermite cubic N, dN/ds, d2N/ds2 at local xi in [0, 1]; shapes (n_elem, n_gauss, 4).

    DOFs per element: v and v_s at the lower node, then at the upper node; h (m) the
    element lengths.
    """
    x = np.broadcast_to(xi[None, :], (len(h), len(xi)))
    hh = np.broadcast_to(h[:, None], x.shape)
    n = [
        1 - 3 * x**2 + 2 * x**3,
        hh * (x - 2 * x**2 + x**3),
        3 * x**2 - 2 * x**3,
        hh * (x**3 - x**2),
    ]
    d1 = [6 * (x**2 - x) / hh, 1 - 4 * x + 3 * x**2, 6 * (x - x**2) / hh, 3 * x**2 - 2 * x]
    d2 = [(12 * x - 6) / hh**2, (6 * x - 4) / hh, (6 - 12 * x) / hh**2, (6 * x - 2) / hh]
    return tuple(np.stack(f, axis=-1) for f in (n, d1, d2))


def assemble(local: np.ndarray, dofs: np.ndarray, size: int) -> sp.csr_matrix:
    """Sum element matrices local (n_elem, k, k) on global dofs (n_elem, k)."""
    rows = np.repeat(dofs, dofs.shape[1], axis=1).ravel()
    cols = np.tile(dofs, (1, dofs.shape[1])).ravel()
    return sp.csr_matrix((local.ravel(), (rows, cols)), shape=(size, size))


def shape_rows(nodes: np.ndarray, pos: np.ndarray) -> sp.csr_matrix:
    """Rows of Hermite shape values: displacement at each position from (v, v_s) nodal DOFs."""
    h = np.diff(nodes)
    elem = np.clip(np.searchsorted(nodes, pos, side="right") - 1, 0, len(h) - 1)
    rows, cols, vals = [], [], []
    for i, (e, s) in enumerate(zip(elem, pos, strict=True)):
        xi = np.array([(s - nodes[e]) / h[e]])
        n = hermite(xi, h[e : e + 1])[0][0, 0]
        rows.extend([i] * 4)
        cols.extend(2 * e + np.arange(4))
        vals.extend(n)
    return sp.csr_matrix((vals, (rows, cols)), shape=(len(pos), 2 * len(nodes)))
