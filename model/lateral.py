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

import functools

import casadi as ca
import numpy as np

from documents.heights import boundaries, height, support_heights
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
    """Values, d/ds and d2/ds2 of a span's local functions at xi (CasADi columns)."""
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
    return ca.vertcat(*h), ca.vertcat(*dh), ca.vertcat(*d2h)


def space_size(layout: Layout, bubbles: int) -> int:
    """Functions per plane: one rotation per support plus the bubbles of every span."""
    return layout.span_count + 1 + layout.span_count * bubbles


def local_indices(layout: Layout, span: int, bubbles: int) -> list[int]:
    """Global indices of a span's local functions."""
    first = layout.span_count + 1 + span * bubbles
    return [span, span + 1] + list(range(first, first + bubbles))


@functools.lru_cache(maxsize=8)
def _shape_function(bubbles: int) -> ca.Function:
    xi, length = ca.SX.sym("xi"), ca.SX.sym("span_length")
    return ca.Function("span_shapes", [xi, length], list(local_shapes(xi, length, bubbles)))


def local_shapes_at(geometry, span: int, component: int, fraction: float, bubbles: int):
    """A span's local function values, slopes, curvatures at (component, fraction); and xi.

    `geometry` is (lengths, boundaries, support heights) of `span_geometry`.
    """
    lengths, bounds, supports = geometry
    a, b = supports[span], supports[span + 1]
    xi = (height(lengths, bounds, component, fraction) - a) / (b - a)
    return (*_shape_function(bubbles)(xi, b - a), xi)


def span_shapes_at(geometry, span: int, xi, bubbles: int):
    """A span's local function values, slopes, curvatures at span fraction xi; and xi."""
    _, _, supports = geometry
    return (*_shape_function(bubbles)(xi, supports[span + 1] - supports[span]), xi)


def span_geometry(layout: Layout, lengths):
    """Lengths, component boundaries and support heights (symbolic), computed once."""
    return lengths, boundaries(lengths), support_heights(layout.stabilizers, lengths)


def scatter(layout: Layout, span: int, bubbles: int, local):
    """A full-space column from a span's local column."""
    col = ca.SX.zeros(space_size(layout, bubbles))
    col[local_indices(layout, span, bubbles)] = local
    return col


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
    supports = geometry[2]
    n, n_sup = space_size(layout, bubbles), layout.span_count + 1
    names = ("mass", "bending", "geometric", "unit_compression", "damping", "torque")
    mats = {k: ca.SX.zeros(n, n) for k in names}
    sup_names = ("support_stiffness", "support_slope_below", "support_slope_above")
    sup = {k: ca.SX.zeros(n, n_sup) for k in (*sup_names, "support_torque")}
    vecs = {"eccentric_load": ca.SX.zeros(n), "initial_shape": ca.SX.zeros(n)}
    vecs["gravity_load"], vecs["weight_load"] = ca.SX.zeros(n), ca.SX.zeros(n)
    support_gravity = ca.SX.zeros(n_sup)
    rho_m, added = p["mud_density_kg_m3"], p["added_mass_coefficient"]
    sin_alpha = lateral_gravity(p)
    for span, comp, frac, wfrac in quadrature_points(layout, order):
        sec = layout.sections[comp]
        w = wfrac * lengths[comp]
        val, d1, d2, xi = local_shapes_at(geometry, span, comp, frac, bubbles)
        m_lat = sec.lateral_mass_kg_m(rho_m, added)
        n0 = static_axial_force(layout, lengths, comp, frac, p)
        idx = local_indices(layout, span, bubbles)
        local = {
            "mass": w * m_lat * (val @ val.T),
            "bending": w * sec.bending_stiffness_n_m2 * (d2 @ d2.T),
            "geometric": w * n0 * (d1 @ d1.T),
            "unit_compression": -w * (d1 @ d1.T),
            "damping": w * p["viscous_damping_n_s_m2"] * (val @ val.T),
            "torque": w * (d1 @ d2.T),
        }
        for k, block in local.items():
            mats[k][idx, idx] = mats[k][idx, idx] + block
        ecc = w * sec.axial_mass_kg_m * sec.mass_eccentricity_m * val
        vecs["eccentric_load"][idx] = vecs["eccentric_load"][idx] + ecc
        vecs["initial_shape"][idx] = (
            vecs["initial_shape"][idx] + w * m_lat * ca.sin(np.pi * xi) * val
        )
        weight = w * sec.buoyed_weight_n_m(rho_m)
        vecs["weight_load"][idx] = vecs["weight_load"][idx] - weight * val
        vecs["gravity_load"][idx] = vecs["gravity_load"][idx] - sin_alpha * weight * val
        length = supports[span + 1] - supports[span]
        for i, (eta, eta_s, eta_ss) in zip(
            (span, span + 1), support_functions(xi, length), strict=True
        ):
            terms = {
                "support_stiffness": w
                * (sec.bending_stiffness_n_m2 * eta_ss * d2 + n0 * eta_s * d1),
                "support_slope_above" if i == span else "support_slope_below": w * eta_s * d1,
                "support_torque": w * (eta_s * d2 - eta_ss * d1),
            }
            for k, column in terms.items():
                sup[k][idx, i] = sup[k][idx, i] + column
            support_gravity[i] = support_gravity[i] - sin_alpha * weight * eta
    return {**mats, **vecs, **sup, "support_gravity": support_gravity}
