"""The Ritz matrices (model/lateral.py, model/axial.py, formed for all Gauss points and
elements at once) against a plain point-by-point numpy quadrature of the same integrals,
its shape functions from numpy polynomials: the same numbers to round-off."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.polynomial import Legendre

from model.build import built_model, case_parameters
from model.examples import example_case
from model.lateral import local_indices, space_size
from model.layout import quadrature_points
from model.parameters import unpack

XI = Legendre.identity(domain=[0.0, 1.0])  # polynomials of xi as Legendre series on [0, 1]


def _functions(bubbles: int, length: float) -> list[Legendre]:
    """A span's local functions of xi (MODEL.md: Hermite cubics, then the bubbles
    16 xi^2 (1 - xi)^2 P_k(2 xi - 1))."""
    hermite = [length * XI * (1 - XI) ** 2, -length * XI**2 * (1 - XI)]
    bubble = 16 * XI**2 * (1 - XI) ** 2
    return hermite + [bubble * Legendre.basis(k, domain=[0.0, 1.0]) for k in range(bubbles)]


def _shapes(bubbles: int, length: float, xi: float) -> np.ndarray:
    """Values, d/ds and d2/ds2 of the local functions at xi (3 x functions)."""
    fs = _functions(bubbles, length)
    return np.array([[f.deriv(m)(xi) / length**m for f in fs] for m in range(3)])


def _supports(length: float, xi: float) -> np.ndarray:
    """Value, d/ds, d2/ds2 of the bottom and top support functions at xi (2 x 3)."""
    bottom = 1 - 3 * XI**2 + 2 * XI**3
    return np.array([[f.deriv(m)(xi) / length**m for m in range(3)] for f in (bottom, 1 - bottom)])


def _geometry(layout, lengths: np.ndarray):
    bounds = np.concatenate([[0.0], np.cumsum(lengths)])
    supports = np.array([0.0] + [bounds[i] + lengths[i] / 2 for i in layout.stabilizers])
    return bounds, supports


def _lateral(layout, bubbles: int, order: int, v: dict) -> dict:
    """The lateral Ritz matrices, one Gauss point at a time."""
    lengths = np.asarray(v["lengths_m"]).ravel()
    bounds, supports = _geometry(layout, lengths)
    rho, added, damping = (
        float(v[k][0])
        for k in ("mud_density_kg_m3", "added_mass_coefficient", "viscous_damping_n_s_m2")
    )
    alpha = np.radians(float(v["inclination_deg"][0]))
    wob = float(v["weight_on_bit_n"][0])
    n, n_sup = space_size(layout, bubbles), layout.span_count + 1
    out = {
        k: np.zeros((n, n))
        for k in ("mass", "bending", "geometric", "unit_compression", "damping", "torque")
    }
    out |= {
        k: np.zeros(n) for k in ("eccentric_load", "initial_shape", "gravity_load", "weight_load")
    }
    out |= {
        k: np.zeros((n, n_sup))
        for k in (
            "support_stiffness",
            "support_slope_below",
            "support_slope_above",
            "support_torque",
        )
    }
    out["support_gravity"] = np.zeros(n_sup)
    weights = [sec.buoyed_weight_n_m(rho) for sec in layout.sections]
    for span, comp, frac, wfrac in quadrature_points(layout, order):
        sec, w = layout.sections[comp], wfrac * lengths[comp]
        a, b = supports[span], supports[span + 1]
        xi = (bounds[comp] + frac * lengths[comp] - a) / (b - a)
        val, d1, d2 = _shapes(bubbles, b - a, xi)
        m_lat = sec.lateral_mass_kg_m(rho, added)
        n0 = (
            np.dot(weights[:comp], lengths[:comp]) + weights[comp] * frac * lengths[comp]
        ) * np.cos(alpha) - wob
        ei, weight = sec.bending_stiffness_n_m2, w * weights[comp]
        i = np.array(local_indices(layout, span, bubbles))
        block = np.ix_(i, i)
        out["mass"][block] += w * m_lat * np.outer(val, val)
        out["bending"][block] += w * ei * np.outer(d2, d2)
        out["geometric"][block] += w * n0 * np.outer(d1, d1)
        out["unit_compression"][block] -= w * np.outer(d1, d1)
        out["damping"][block] += w * damping * np.outer(val, val)
        out["torque"][block] += w * np.outer(d1, d2)
        out["eccentric_load"][i] += w * sec.axial_mass_kg_m * sec.mass_eccentricity_m * val
        out["initial_shape"][i] += w * m_lat * np.sin(np.pi * xi) * val
        out["weight_load"][i] -= weight * val
        out["gravity_load"][i] -= np.sin(alpha) * weight * val
        for j, (eta, eta_s, eta_ss) in zip((span, span + 1), _supports(b - a, xi), strict=True):
            out["support_stiffness"][i, j] += w * (ei * eta_ss * d2 + n0 * eta_s * d1)
            side = "support_slope_above" if j == span else "support_slope_below"
            out[side][i, j] += w * eta_s * d1
            out["support_torque"][i, j] += w * (eta_s * d2 - eta_ss * d1)
            out["support_gravity"][j] -= np.sin(alpha) * weight * eta
    return out


def _stations(layout, bubbles: int, v: dict) -> tuple[np.ndarray, np.ndarray]:
    """Shapes and support functions at the contact stations (regular, then window)."""
    lengths = np.asarray(v["lengths_m"]).ravel()
    bounds, supports = _geometry(layout, lengths)
    spans = layout.station_span
    xi = [
        (bounds[st.component] + st.fraction * lengths[st.component] - supports[st.span])
        / (supports[st.span + 1] - supports[st.span])
        for st in layout.stations
    ]
    xi += list(np.asarray(v["window_xi"]).ravel())
    shapes = np.zeros((space_size(layout, bubbles), len(spans)))
    at_supports = np.zeros((layout.span_count + 1, len(spans)))
    for k, (j, x) in enumerate(zip(spans, xi, strict=True)):
        length = supports[j + 1] - supports[j]
        shapes[local_indices(layout, j, bubbles), k] = _shapes(bubbles, length, x)[0]
        at_supports[[j, j + 1], k] = _supports(length, x)[:, 0]
    return shapes, at_supports


def _axial(layout, v: dict) -> dict:
    """Stiffness, mass and damping of the bar elements, one element at a time."""
    lengths = np.asarray(v["lengths_m"]).ravel()
    n = layout.axial_dofs
    k, m, c = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    link, consistent = np.array([[1, -1], [-1, 1]]), np.array([[2, 1], [1, 2]]) / 6
    for e in layout.axial_elements:
        sec, h = layout.sections[e.component], lengths[e.component] / e.count
        dofs = [d for d in (e.left, e.right) if d >= 0]
        keep = [q for q, d in enumerate((e.left, e.right)) if d >= 0]
        block, sub = np.ix_(dofs, dofs), np.ix_(keep, keep)
        k[block] += sec.axial_stiffness_n / h * link[sub]
        m[block] += sec.axial_mass_kg_m * h * consistent[sub]
        c[block] += float(v["viscous_damping_n_s_m2"][0]) * h * consistent[sub]
    k[0, 0] += float(v["formation_axial_stiffness_n_m"][0])
    if layout.shock_sub_dofs is not None:
        block = np.ix_(layout.shock_sub_dofs, layout.shock_sub_dofs)
        k[block] += float(v["shock_sub_stiffness_n_m"][0]) * link
        c[block] += float(v["shock_sub_damping_n_s_m"][0]) * link
    return {"stiffness": k, "mass": m, "damping": c}


def _assert_close(name: str, got: np.ndarray, want: np.ndarray) -> None:
    scale = np.max(np.abs(want))
    assert got.shape == want.shape, name
    assert np.max(np.abs(got - want)) <= 1e-12 * scale, name


@pytest.mark.parametrize("name", ["vertical-12in-vard", "inclined-12in-30deg"])
@pytest.mark.parametrize("stretch", [1.0, 1.15])
def test_ritz_matrices_are_the_point_by_point_quadrature(name, stretch):
    case = example_case(name)
    model = built_model(case)
    layout, res = model.layout, model.resolution
    p = case_parameters(case, model)
    p[: len(layout.sections)] *= stretch  # every length: the supports and points move
    v = {k: np.atleast_1d(np.asarray(x, dtype=float)) for k, x in unpack(layout, p).items()}
    r = {k: val.full() for k, val in model.reducer.ritz(p=p).items()}
    for key, want in _lateral(layout, res.bubbles, res.gauss_order, v).items():
        _assert_close(key, r[f"lateral_{key}"], want.reshape(r[f"lateral_{key}"].shape))
    for key, want in _axial(layout, v).items():
        _assert_close(key, r[f"axial_{key}"], want)
    shapes, at_supports = _stations(layout, res.bubbles, v)
    _assert_close("station shapes", r["lateral_station_shapes"], shapes)
    _assert_close("support station shapes", r["support_station_shapes"], at_supports)
    points = quadrature_points(layout, res.nonlinear_order)
    lengths = v["lengths_m"]
    bounds, supports = _geometry(layout, lengths)
    slopes = np.zeros((space_size(layout, res.bubbles), len(points)))
    for g, (span, comp, frac, _) in enumerate(points):
        a, b = supports[span], supports[span + 1]
        xi = (bounds[comp] + frac * lengths[comp] - a) / (b - a)
        slopes[local_indices(layout, span, res.bubbles), g] = _shapes(res.bubbles, b - a, xi)[1]
    _assert_close("slopes", r["lateral_slopes"], slopes)
    weights = np.array([wf * lengths[comp] for _, comp, _, wf in points])
    _assert_close("slope weights", r["slope_weights"].ravel(), weights)
