"""Lateral Ritz space of the multi-span BHA, symbolic in the component lengths.

Per span j of length l_j (local coordinate xi in [0, 1]) the deflection is
`v = l_j theta_j h1(xi) + l_j theta_{j+1} h2(xi) + sum_k beta_jk B_k(xi)`:
Hermite cubics carry the support rotations theta (shared by neighbouring spans, so the
slope is continuous; the moment is continuous as the natural condition of the Ritz
method), and clamped bubbles `16 xi^2 (1 - xi)^2 P_k(2 xi - 1)` enrich each span. The
displacement is zero at the bit and every stabilizer centre (pinned supports). The
multi-span eigenfunctions are computed in this space (model.reduction), and the whole
space stretches smoothly with the stabilizer positions.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from documents.heights import boundaries, support_heights
from model.layout import Layout, quadrature_points


def _legendre(x, count: int):
    """P_0..P_{count-1} at x with their first and second derivatives (Bonnet recurrences)."""
    p, d1, d2 = [1 + 0 * x, x], [0 * x, 1 + 0 * x], [0 * x, 0 * x]
    for n in range(1, count - 1):
        p.append(((2 * n + 1) * x * p[n] - n * p[n - 1]) / (n + 1))
        d1.append(d1[n - 1] + (2 * n + 1) * p[n])
        d2.append(d2[n - 1] + (2 * n + 1) * d1[n])
    return p[:count], d1[:count], d2[:count]


def local_shapes(xi, span_length, bubbles: int):
    """Values, d/ds and d2/ds2 of a span's local functions at the points xi (a CasADi
    column; span_length one, or one per point): one row per point, one column per function."""
    h = [span_length * xi * (1 - xi) ** 2, -span_length * xi**2 * (1 - xi)]
    dh = [(1 - xi) ** 2 - 2 * xi * (1 - xi), -2 * xi * (1 - xi) + xi**2]
    d2h = [(-4 * (1 - xi) + 2 * xi) / span_length, (-2 + 6 * xi) / span_length]
    p, dp, d2p = _legendre(2 * xi - 1, bubbles)
    q = 16 * xi**2 * (1 - xi) ** 2
    dq = 32 * xi * (1 - xi) * (1 - 2 * xi)
    d2q = 32 * (1 - 6 * xi + 6 * xi**2)
    for k in range(bubbles):
        pk, dpk, d2pk = p[k], 2 * dp[k], 4 * d2p[k]  # derivatives in xi
        h.append(q * pk)
        dh.append((dq * pk + q * dpk) / span_length)
        d2h.append((d2q * pk + 2 * dq * dpk + q * d2pk) / span_length**2)
    return ca.horzcat(*h), ca.horzcat(*dh), ca.horzcat(*d2h)


def space_size(layout: Layout, bubbles: int) -> int:
    """Functions per plane: one rotation per support plus the bubbles of every span."""
    return layout.span_count + 1 + layout.span_count * bubbles


def local_indices(layout: Layout, span: int, bubbles: int) -> list[int]:
    """Global indices of a span's local functions."""
    first = layout.span_count + 1 + span * bubbles
    return [span, span + 1] + list(range(first, first + bubbles))


def span_geometry(layout: Layout, lengths):
    """Lengths, component boundaries and support heights (symbolic), computed once."""
    return lengths, boundaries(lengths), support_heights(layout.stabilizers, lengths)


def gather(column, index) -> ca.SX:
    """The entries of a CasADi column at `index` (a column, a 1 x 1 one's too)."""
    return column[[int(i) for i in index], 0]


def span_lengths(geometry, spans) -> ca.SX:
    """The length of the span of every point (a column; `spans` one index per point)."""
    supports = geometry[2]
    lengths = ca.vertcat(*[b - a for a, b in zip(supports[:-1], supports[1:], strict=True)])
    return gather(lengths, spans)


def span_xi(geometry, spans, components, fractions) -> ca.SX:
    """The span fraction xi of (component, fraction) points of the given spans (a column)."""
    lengths, bounds, supports = geometry
    # the heights of the points above the bit (documents.heights.height)
    s = gather(ca.vertcat(*bounds), components) + ca.DM(fractions) * gather(lengths, components)
    return (s - gather(ca.vertcat(*supports), spans)) / span_lengths(geometry, spans)


def point_arrays(points):
    """(span, component, fraction, weight) tuples (`quadrature_points`) as four arrays."""
    return (np.array(v) for v in zip(*points, strict=True))


def point_indices(layout: Layout, spans, bubbles: int) -> np.ndarray:
    """Global indices of the local functions of every point's span (points x functions)."""
    return np.array([local_indices(layout, j, bubbles) for j in spans], dtype=int).reshape(
        len(spans), bubbles + 2
    )


def scatter(layout: Layout, spans, bubbles: int, local) -> ca.SX:
    """Points' rows in the full space (sparse) from their rows of local functions, `local`
    (points x local functions; `spans` the span of every point)."""
    count, n_local = local.shape
    cols = point_indices(layout, spans, bubbles).ravel().tolist()
    rows = np.repeat(np.arange(count), n_local).tolist()
    return ca.SX.triplet(rows, cols, ca.vec(local.T), count, space_size(layout, bubbles))


def support_rows(layout: Layout, spans, bottom, top) -> ca.SX:
    """Points' rows over the supports (sparse): `bottom` (a column, one entry per point) at
    the support below each point's span, `top` at the one above; either may be None."""
    count, n_sup = len(spans), layout.span_count + 1
    out = ca.SX(count, n_sup)
    for offset, values in ((0, bottom), (1, top)):
        if values is not None:
            cols = (np.asarray(spans, dtype=int) + offset).tolist()
            out = out + ca.SX.triplet(list(range(count)), cols, values, count, n_sup)
    return out


def axial_gravity(p):
    """cos(alpha): the share of the buoyed weight along the string's axis."""
    return ca.cos(p["inclination_deg"] * (np.pi / 180))


def lateral_gravity(p):
    """sin(alpha): the share of the buoyed weight toward the hole's low side."""
    return ca.sin(p["inclination_deg"] * (np.pi / 180))


def static_axial_force(layout: Layout, lengths, component: int, fraction, p):
    """N0(s) = int_0^s w_b cos(alpha) ds - WOB, tension positive (N)."""
    rho_m = p["mud_density_kg_m3"]
    below = sum(
        (layout.sections[c].buoyed_weight_n_m(rho_m) * lengths[c] for c in range(component)),
        0 * rho_m,
    )
    own = layout.sections[component].buoyed_weight_n_m(rho_m) * fraction * lengths[component]
    return (below + own) * axial_gravity(p) - p["weight_on_bit_n"]


def support_functions(xi, span_length):
    """The two support functions of a span at xi: value, d/ds, d2/ds2 of the Hermite cubic
    that is 1 at its bottom support (and 0 with zero slope at the top), then of the top's.

    A virtual displacement by one of them moves one support only: the equilibrium residual
    of the static state in that direction is the support's reaction (virtual work)."""
    bottom = (1 - 3 * xi**2 + 2 * xi**3, (-6 * xi + 6 * xi**2) / span_length)
    top = (3 * xi**2 - 2 * xi**3, (6 * xi - 6 * xi**2) / span_length)
    curvature = (12 * xi - 6) / span_length**2
    return (*bottom, curvature), (*top, -curvature)


def ritz_matrices(layout: Layout, p: dict, bubbles: int, order: int) -> dict:
    """Symbolic lateral Ritz matrices of one plane (Gauss quadrature per segment).

    Formed for all Gauss points at once; each entry is the sum of the points' terms in the
    order of the points, the same floating-point sums as a point-by-point quadrature.

    mass: int m_lat psi psi^T; bending: int EI psi'' psi''^T; geometric: int N0 psi' psi'^T;
    unit_compression: -int psi' psi'^T (geometric stiffness per newton of WOB);
    damping: c int psi psi^T (mud); torque: int psi' psi''^T (times T_b it couples the
    planes); eccentric_load: int rho_s A_s e psi (times Omega^2, N); initial_shape:
    int m_lat v0 psi with v0 = sin(pi xi) in every span (the seed, per metre);
    gravity_load: -sin(alpha) int w_b psi (N, toward the low side -v); weight_load: the
    same for a horizontal hole (its shape, for the lateral correction mode).
    Against the support functions eta_i (one column per support, `support_functions`):
    support_stiffness int (EI psi'' eta'' + N0 psi' eta'); support_slope_below and
    support_slope_above int psi' eta' over the span below and above the support (times
    that span's axial force from the coupling); support_torque int (psi'' eta' - psi' eta'')
    (times T_b / 2, of the other plane); support_gravity -sin(alpha) int w_b eta (N).
    """
    lengths = p["lengths_m"]
    geometry = span_geometry(layout, lengths)
    spans, comps, fracs, wfracs = point_arrays(quadrature_points(layout, order))
    xi = span_xi(geometry, spans, comps, fracs)
    span_length = span_lengths(geometry, spans)
    val, d1, d2 = local_shapes(xi, span_length, bubbles)
    rho_m, added = p["mud_density_kg_m3"], p["added_mass_coefficient"]
    sections = [layout.sections[c] for c in comps]
    w = ca.DM(wfracs) * gather(lengths, comps)
    m_lat = _per_component(layout, comps, lambda sec: sec.lateral_mass_kg_m(rho_m, added))
    ei = ca.DM([sec.bending_stiffness_n_m2 for sec in sections])
    n0 = ca.vertcat(
        *[
            static_axial_force(layout, lengths, c, ca.DM(fracs[sel]), p)
            for c, sel in _segments(spans, comps)
        ]
    )
    weight = w * _per_component(layout, comps, lambda sec: sec.buoyed_weight_n_m(rho_m))
    gravity = lateral_gravity(p) * weight
    idx = point_indices(layout, spans, bubbles)
    n = space_size(layout, bubbles)
    upper = np.triu_indices(bubbles + 2)  # local pairs (a <= b): upper triangles globally too
    full = np.indices((bubbles + 2, bubbles + 2)).reshape(2, -1)
    vv, ss, cc = (_products(f, f, upper) for f in (val, d1, d2))
    out = {
        "mass": _symmetric(_matrix(w * m_lat, vv, idx, upper, n)),
        "bending": _symmetric(_matrix(w * ei, cc, idx, upper, n)),
        "geometric": _symmetric(_matrix(w * n0, ss, idx, upper, n)),
        "unit_compression": _symmetric(_matrix(-w, ss, idx, upper, n)),
        "damping": _symmetric(_matrix(w * p["viscous_damping_n_s_m2"], vv, idx, upper, n)),
        "torque": _matrix(w, _products(d1, d2, full), idx, full, n),
    }
    bottom, top = support_functions(xi, span_length)
    supports = np.concatenate([idx + n * spans[:, None], idx + n * (spans[:, None] + 1)], axis=1)
    k, n_sup = bubbles + 2, layout.span_count + 1
    wk = _by_point(w, k)
    stiffness, torque = [], []  # every point's terms against its bottom, then top support
    for _, eta_s, eta_ss in (bottom, top):
        stiffness.append(wk * (_by_point(ei * eta_ss, k) * d2 + _by_point(n0 * eta_s, k) * d1))
        torque.append(wk * (_by_point(eta_s, k) * d2 - _by_point(eta_ss, k) * d1))
    for name, terms in (("support_stiffness", stiffness), ("support_torque", torque)):
        out[name] = ca.reshape(_summed(ca.horzcat(*terms), supports, n * n_sup), n, n_sup)
    val, d1 = (scatter(layout, spans, bubbles, f) for f in (val, d1))
    eta = support_rows(layout, spans, bottom[0], top[0])
    out |= {
        "eccentric_load": ca.mtimes(
            val.T,
            w
            * ca.DM([sec.axial_mass_kg_m for sec in sections])
            * ca.DM([sec.mass_eccentricity_m for sec in sections]),
        ),
        "initial_shape": ca.mtimes(val.T, w * m_lat * ca.sin(np.pi * xi)),
        "gravity_load": -ca.mtimes(val.T, gravity),
        "weight_load": -ca.mtimes(val.T, weight),
        "support_slope_below": ca.mtimes(d1.T, support_rows(layout, spans, None, w * top[1])),
        "support_slope_above": ca.mtimes(d1.T, support_rows(layout, spans, w * bottom[1], None)),
        "support_gravity": -ca.mtimes(eta.T, gravity),
    }
    return {k: ca.densify(v) for k, v in out.items()}


def _per_component(layout: Layout, comps, value) -> ca.SX:
    """A column of one value per point from the sections of the points' components, each
    component's value computed once."""
    values = {c: value(layout.sections[c]) for c in sorted(set(comps.tolist()))}
    return ca.vertcat(*[values[c] for c in comps.tolist()])


def _segments(spans, comps):
    """(component, point indices) of every run of points in one span and component."""
    keys = list(zip(spans.tolist(), comps.tolist(), strict=True))
    starts = [i for i in range(len(keys)) if i == 0 or keys[i] != keys[i - 1]]
    return [
        (keys[a][1], list(range(a, b)))
        for a, b in zip(starts, starts[1:] + [len(keys)], strict=True)
    ]


def _by_point(column, count: int) -> ca.SX:
    """A column of one value per point, repeated over `count` columns (elementwise use)."""
    return ca.repmat(column, 1, count)


def _products(left, right, pairs) -> ca.SX:
    """Every point's products left_a right_b over the local index pairs (a, b)."""
    a, b = pairs
    return left[:, a.tolist()] * right[:, b.tolist()]


def _summed(terms, targets, size: int) -> ca.SX:
    """A column of `size` entries, each the sum in the order of the points of the terms
    (points x k) that `targets` (points x k flat indices, distinct within a row) aims at it:
    the sums the point-by-point quadrature forms."""
    count, k = terms.shape
    rows = np.repeat(np.arange(count), k).tolist()
    spread = ca.SX.triplet(rows, targets.ravel().tolist(), ca.vec(terms.T), count, size)
    return ca.sum1(spread).T


def _matrix(weights, products, idx, pairs, n: int) -> ca.SX:
    """sum_g w_g psi_a psi_b over the points into the full space (n x n), the `products`
    of local pairs (a, b) of every point at its span's global indices `idx`."""
    a, b = pairs
    terms = _by_point(weights, products.shape[1]) * products
    return ca.reshape(_summed(terms, idx[:, a] + n * idx[:, b], n * n), n, n)


def _symmetric(upper) -> ca.SX:
    """The symmetric matrix of an upper triangle."""
    return upper + ca.triu(upper, False).T
