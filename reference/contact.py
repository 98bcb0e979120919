"""Hertzian wall contact: the stations, their clearance and stiffness, and the contact law.

A station at height s (m) touches the hole wall when its radial displacement r (m, from
the hole axis) exceeds the clearance c = (D_hole - D_o)/2; the wall force is then
F = k_H delta^1.5 (N, delta = r - c), toward the axis (MODEL.md).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from reference.case import DEFAULT_E, NU_STEEL, UNTOUCHABLE, layout


def hertz_constant(case: dict, outer_diameter_m: float, youngs_pa: float) -> float:
    """k_H (N/m^1.5) = 4/3 E* sqrt(R*) of a component against the hole (MODEL.md).

    1/E* = (1 - 0.3^2)/E_s + (1 - nu_f^2)/E_f, R* = R_o R_h / (R_h - R_o), unless
    ``wellbore.hertz_stiffness_n_m1_5`` is given.
    """
    wb = case["wellbore"]
    if wb.get("hertz_stiffness_n_m1_5") is not None:
        return float(wb["hertz_stiffness_n_m1_5"])
    e_f, nu_f = float(wb["formation_youngs_modulus_pa"]), float(wb["formation_poisson_ratio"])
    e_star = 1.0 / ((1 - NU_STEEL**2) / youngs_pa + (1 - nu_f**2) / e_f)
    r_o, r_h = outer_diameter_m / 2, float(wb["hole_diameter_m"]) / 2
    return 4.0 / 3.0 * e_star * np.sqrt(r_o * r_h / (r_h - r_o))


def component_index(lay: list[dict], s: np.ndarray) -> np.ndarray:
    """Index of the component whose [s0, s1) holds each s (m; MODEL.md's convention)."""
    tops = np.array([c["s1"] for c in lay])
    return np.minimum(np.searchsorted(tops, np.asarray(s) + 1e-9, side="right"), len(lay) - 1)


def station_positions(
    lay: list[dict], pins: np.ndarray, nodes: np.ndarray, per_span: int | None
) -> tuple[np.ndarray, np.ndarray]:
    """Contact station heights (m) and span index, spans between the pins (m, bit first).

    per_span None: every FE node on a component other than the bit and the stabilizers
    (the pins are never stations). per_span n: n stations per span over its touchable
    components, proportional to their length (at least 1 each), at the midpoints of equal
    sub-intervals of each component's part of the span.
    """
    pos, span = [], []
    for j, (a, b) in enumerate(zip(pins[:-1], pins[1:], strict=True)):
        if per_span is None:
            inside = nodes[(nodes > a + 1e-9) & (nodes < b - 1e-9)]
            kinds = [lay[i]["kind"] for i in component_index(lay, inside)]
            pos.extend(s for s, kind in zip(inside, kinds, strict=True) if kind not in UNTOUCHABLE)
            span.extend(j for kind in kinds if kind not in UNTOUCHABLE)
            continue
        segs = [
            (max(a, c["s0"]), min(b, c["s1"]))
            for c in lay
            if c["kind"] not in UNTOUCHABLE and min(b, c["s1"]) > max(a, c["s0"])
        ]
        total = sum(s1 - s0 for s0, s1 in segs)
        for s0, s1 in segs:
            n = max(1, round(per_span * (s1 - s0) / total))
            pos.extend(s0 + (s1 - s0) * (np.arange(n) + 0.5) / n)
            span.extend([j] * n)
    return np.array(pos, dtype=float), np.array(span, dtype=int)


def stations(case: dict, pins: np.ndarray, nodes: np.ndarray, per_span: int | None = None) -> dict:
    """Wall-contact stations (``station_positions``) with their clearance and stiffness.

    Returns ``pos`` (m), ``span``, clearance ``c`` = (D_hole - D_o)/2 (m) and Hertz
    stiffness ``k`` (N/m^1.5) of the component holding each. Without
    ``wellbore.hole_diameter_m`` there is no wall (no stations).
    """
    if "hole_diameter_m" not in case.get("wellbore", {}):
        empty = np.zeros(0)
        return {"pos": empty, "span": np.zeros(0, int), "c": empty, "k": empty}
    lay = layout(case)
    pos, span = station_positions(lay, pins, nodes, per_span)
    hole = float(case["wellbore"]["hole_diameter_m"])
    comps = [lay[i]["raw"] for i in component_index(lay, pos)]
    d_o = np.array([float(c["outer_diameter_m"]) for c in comps])
    e_s = [float(c.get("youngs_modulus_pa", DEFAULT_E)) for c in comps]
    k = [hertz_constant(case, d, e) for d, e in zip(d_o, e_s, strict=True)]
    return {"pos": pos, "span": span, "c": (hole - d_o) / 2, "k": np.array(k)}


Tangent = tuple[np.ndarray, np.ndarray, np.ndarray]  # the contact tangent's diagonals vv, ww, vw


def hertz_force(
    y: np.ndarray, clear: np.ndarray, kh: np.ndarray, jac: bool = True
) -> tuple[np.ndarray, Tangent | None, np.ndarray]:
    """Station wall forces f (on the structure's LHS, [v..., w...], N) and their tangent.

    y = [y_v, y_w] (2n, m): the stations' displacements from the hole axis. F = k_H
    delta^1.5 along r_hat, |F| per station returned as ``mag`` (n). The tangent (N/m) is
    1.5 k_H delta^0.5 r_hat r_hat^T + F/r (I - r_hat r_hat^T), returned as its three
    diagonals (vv, ww, vw), or None when ``jac`` is False.
    """
    n = len(clear)
    yv, yw = y[:n], y[n:]
    r = np.hypot(yv, yw)
    delta = r - clear
    on = delta > 0
    mag = np.zeros(n)
    mag[on] = kh[on] * delta[on] ** 1.5
    rs = np.where(on, r, 1.0)
    nv, nw = yv / rs, yw / rs
    f = np.concatenate([mag * nv, mag * nw])
    if not jac:
        return f, None, mag
    kr = np.zeros(n)
    kr[on] = 1.5 * kh[on] * np.sqrt(delta[on])
    kt = mag / rs
    dvv = kr * nv * nv + kt * (1 - nv * nv)
    dww = kr * nw * nw + kt * (1 - nw * nw)
    dvw = (kr - kt) * nv * nw
    return f, (dvv, dww, dvw), mag


def dense_tangent(tangent: Tangent) -> np.ndarray:
    """The contact tangent (2n, 2n; N/m) from its diagonals (``hertz_force``), dense."""
    dvv, dww, dvw = tangent
    return np.block([[np.diag(dvv), np.diag(dvw)], [np.diag(dvw), np.diag(dww)]])


def sparse_tangent(tangent: Tangent, planes: int = 2) -> sp.csr_matrix:
    """The contact tangent (planes n square, N/m) in CSR, its nonzeros only (sorted)."""
    dvv, dww, dvw = tangent
    n = len(dvv)
    i = np.arange(n)
    if planes == 1:
        rows, cols, vals = i, i, dvv
    else:
        rows = np.concatenate([i, i, n + i, n + i])
        cols = np.concatenate([i, n + i, i, n + i])
        vals = np.concatenate([dvv, dvw, dvw, dww])
    out = sp.csr_matrix((vals, (rows, cols)), shape=(planes * n, planes * n))
    out.eliminate_zeros()
    out.sort_indices()
    return out


def hertz_energy(y: np.ndarray, clear: np.ndarray, kh: np.ndarray) -> float:
    """Hertz potential sum 2/5 k_H delta^2.5 (J) of the stations at y = [y_v, y_w]."""
    n = len(clear)
    delta = np.maximum(np.hypot(y[:n], y[n:]) - clear, 0.0)
    return float(np.sum(0.4 * kh * delta**2.5))
