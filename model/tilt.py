"""The bit tilt from the local equilibrium of the first span (MODEL.md, 'Directional wells').

The tilt v_s(0) is a derivative of the static shape, read at the end of the first span,
where the bit's own section sits: a jump of EI inside a span (the bit's 0.45 m of 17-1/2 in
against the collars' 9-1/2 in: 12 times the EI) is a jump of v'' that the per-span
polynomials of the Ritz space cannot make, so the slope read off the shape converges
slowly in the Ritz space itself (the five-span 17-1/2 in BHA at 30 degrees: 1.3 % off the
FE's with its whole Ritz space, 2.2 % with 16 modes). The side force at the bit, a
virtual-work functional of the shape, is accurate. With it span 0 (the bit to the first
stabilizer's centre) is determinate: v(0) = 0, no moment at the pinned bit, the bit's
shear from its side force, v = 0 at the stabilizer; its loads are known (the lateral
weight -w_b sin(alpha), the wall's force at its stations, the axial force N0(s) + N_0 of
MODEL.md and the coupling), so its deflection solves a linear beam-column problem,
(EI v'')'' - ((N0 + N_0) v')' = q, whose slope at the bit is the tilt. The slope follows
the side force twice over (a uniform span: d theta / theta = 2 dF / F).

Solved by Hermite beam elements (at most ELEMENT_M long, nodes at every section change)
over the span's sections: the pinned-pinned span under its loads, and under a unit
moment at the stabilizer, combined so the bit's reaction is the side force. The driving
torque, which couples the planes, is left out: it moves the tilt of the example cases by
under 1e-5 of itself (its effect on the shape is of second order in T_b).
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg

from documents.heights import boundaries
from model.lateral import lateral_gravity, static_axial_force
from model.layout import Layout

ELEMENT_M = 0.05  # longest beam element of the span's local problem, m
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(4)  # exact for the element integrands


def _hermite(x: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cubic Hermite shape functions of an element of length h at local x in [0, 1]
    (dofs v, v_s at both ends): values, d/ds, d2/ds2, each (points x 4)."""
    value = [1 - 3 * x**2 + 2 * x**3, h * (x - 2 * x**2 + x**3), 3 * x**2 - 2 * x**3]
    slope = [(6 * x**2 - 6 * x) / h, 1 - 4 * x + 3 * x**2, (6 * x - 6 * x**2) / h]
    curvature = [(12 * x - 6) / h**2, (6 * x - 4) / h, (6 - 12 * x) / h**2]
    value.append(h * (x**3 - x**2))
    slope.append(3 * x**2 - 2 * x)
    curvature.append((6 * x - 2) / h)
    return tuple(np.stack(f, axis=-1) for f in (value, slope, curvature))


def span_beam(layout: Layout, values: dict, axial_force_n: float, span: int = 0) -> dict:
    """Beam-column elements over a span (`values`: model.parameters.unpack's, numeric):
    node heights (m), stiffness K (EI and N0 + axial_force_n, N/m), the consistent nodal
    load of the lateral weight (N, toward the high side)."""
    lengths = np.asarray(values["lengths_m"], dtype=float)
    bounds = boundaries(lengths)
    rho_m = values["mud_density_kg_m3"]
    x = (_GAUSS_X + 1) / 2
    nodes, blocks, loads = [], [], []
    for seg in layout.spans[span]:
        comp, sec = seg.component, layout.sections[seg.component]
        n = max(1, math.ceil((seg.f1 - seg.f0) * lengths[comp] / ELEMENT_M))
        edges = seg.f0 + (seg.f1 - seg.f0) * np.arange(n + 1) / n  # fractions of the component
        h = (seg.f1 - seg.f0) * lengths[comp] / n
        value, slope, curvature = _hermite(x, h)
        weights = _GAUSS_W / 2 * h
        points = edges[:-1, None] + (edges[1] - edges[0]) * x[None, :]  # elements x Gauss
        n0 = static_axial_force(layout, lengths, comp, points.ravel(), values)
        axial = np.reshape(n0, points.shape) + axial_force_n
        ei = sec.bending_stiffness_n_m2
        bending = ei * np.einsum("g,gi,gj->ij", weights, curvature, curvature)
        geometric = np.einsum("eg,g,gi,gj->eij", axial, weights, slope, slope)
        blocks.append(bending[None] + geometric)
        weight = float(np.ravel(sec.buoyed_weight_n_m(rho_m))[0]) * lateral_gravity(values)
        loads.append(np.tile(-weight * (weights @ value), (n, 1)))
        shared = 1 if nodes else 0  # the first node is the piece below's last
        nodes.append(bounds[comp] + edges[shared:] * lengths[comp])
    blocks, loads = np.concatenate(blocks), np.concatenate(loads)
    dofs = 2 * np.arange(len(blocks))[:, None] + np.arange(4)[None, :]
    size = 2 * len(blocks) + 2
    k = np.zeros((size, size))
    np.add.at(k, (dofs[:, :, None], dofs[:, None, :]), blocks)
    load = np.zeros(size)
    np.add.at(load, dofs, loads)
    return {"nodes": np.concatenate(nodes), "stiffness": k, "load": load}


def point_loads(nodes: np.ndarray, heights: np.ndarray, forces: np.ndarray) -> np.ndarray:
    """Consistent nodal load (N, N m) of point forces (N) at heights (m) on the elements
    between `nodes`."""
    load = np.zeros(2 * len(nodes))
    acting = forces != 0  # most stations of a span are clear of the wall
    for s, force in zip(heights[acting], forces[acting], strict=True):
        e = int(np.clip(np.searchsorted(nodes, s, side="right") - 1, 0, len(nodes) - 2))
        h = nodes[e + 1] - nodes[e]
        value, _, _ = _hermite(np.array([(s - nodes[e]) / h]), h)
        load[2 * e : 2 * e + 4] += force * value[0]
    return load


BANDWIDTH = 3  # of the elements' stiffness: neighbouring nodes' dofs only


def _banded_solve(matrix: np.ndarray, rhs: np.ndarray, width: int) -> np.ndarray:
    """matrix^-1 rhs for a matrix with `width` diagonals either side of the main one."""
    n = matrix.shape[0]
    bands = np.zeros((2 * width + 1, n))
    for offset in range(-width, width + 1):
        diagonal = np.diagonal(matrix, offset)
        if offset >= 0:
            bands[width - offset, offset:] = diagonal
        else:
            bands[width - offset, : n + offset] = diagonal
    return scipy.linalg.solve_banded((width, width), bands, rhs)


def bit_tilt(
    layout: Layout,
    values: dict,
    side_force_n: float,
    axial_force_n: float,
    station_heights_m: np.ndarray,
    station_forces_n: np.ndarray,
) -> float:
    """Slope v_s at the bit (rad, + toward the high side) of span 0 in equilibrium with its
    loads and the bit's side force (N, the force the string exerts on the wall, + toward
    the high side); `axial_force_n` is the span's axial force from the coupling (N, added to
    N0), the stations' forces are the wall's on the string in the high-side plane (N)."""
    beam = span_beam(layout, values, axial_force_n)
    k = beam["stiffness"]
    load = beam["load"] + point_loads(beam["nodes"], station_heights_m, station_forces_n)
    size = k.shape[0]
    free = np.setdiff1d(np.arange(size), [0, size - 2])  # pinned at the bit and the stabilizer
    moment = np.zeros(size)
    moment[size - 1] = 1.0  # a unit moment at the stabilizer
    both = np.column_stack([load, moment])
    u = np.zeros((size, 2))
    u[free] = _banded_solve(k[np.ix_(free, free)], both[free], BANDWIDTH)
    reaction = k[0] @ u - both[0]  # the bit's force on the string, N
    scale = (-side_force_n - reaction[0]) / reaction[1]
    return float(u[1, 0] + scale * u[1, 1])
