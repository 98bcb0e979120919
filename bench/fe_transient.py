"""Independent nonlinear lateral transient of a case with the FE beam reference model.

An independent check of MODEL.md's "Reference figures for the shared case" (transient, 10 s)
and, in an inclined hole, of "Directional wells" (the 10 s transient at 30 degrees from the
resting state): both lateral planes ``v`` (toward the high side) and ``w`` of the BHA from
the bit to the top stabilizer's centre, Hermite beam elements from ``tests.fe_reference``
(consistent mass ``m_lat``, ``EI``, geometric stiffness from ``N0`` = int w_b cos(alpha) -
WOB; pinned at the bit and at every stabilizer centre), and

- mud damping ``C = c int N^T N ds`` per plane (``c = viscous_damping_n_s_m2``);
- the eccentric rotating load ``q = rho_s A_s e Omega^2`` per length on components with
  ``mass_eccentricity_m`` (consistent nodal loads), ``F_v = q cos(Omega t)``,
  ``F_w = q sin(Omega t)``;
- the lateral gravity load ``w_b sin(alpha)`` per length toward the low side (``-v``),
  consistent nodal loads ``-sin(alpha) FW`` (``FW = int w_b N ds`` of
  ``tests.fe_reference._beam_system``); alpha = ``wellbore.inclination_deg`` (default 0);
- Hertzian wall contact ``F = k_H delta^1.5`` (``delta = r - c`` > 0, toward the axis,
  ``r`` the total radial displacement from the hole axis) at contact stations: by default
  every FE node on a component other than the bit and the stabilizers (the station set of
  ``tests.fe_reference.static_state``); optionally ``n`` stations per span spread over the
  touchable components (count per component round(n len / total), at least 1, at the
  midpoints of equal sub-intervals of its part of the span: the project's placement of
  ``simulation.contact_stations_per_span``);
- the static state of this same model and station set (``static_state``: Newton with the
  exact tangent, Armijo line search on the potential energy, load ramp; with every node as
  stations it reproduces ``tests.fe_reference.static_state`` to round-off), and the
  initial state: static state plus ``v = A sin(pi xi)`` in every span (``A`` =
  ``simulation.initial_lateral_displacement_m``, by default 1 mm in a vertical well and 0
  in an inclined one as ``model.schema.Case.initial_lateral_displacement_m``, taken into
  the FE space by the L2 projection with ``int N^T N ds``), ``w`` static, at rest. A
  vertical well has a zero static state and gives exactly the numbers of the vertical-only
  bench;
- implicit Newmark, average acceleration (beta = 1/4, gamma = 1/2).

Left out: the axial-lateral coupling (axial stiffening, foreshortening, the VARD force's
parametric action), so the lateral model is linear apart from the contact (and a case's
VARD force has no effect here); the driving torque coupling of the planes is off by
default (``--torque`` adds it, K_vw from ``tests.fe_reference``; the static state then
includes it too).

Solver: the Newmark effective matrix ``A = K + 4/dt^2 M + 2/dt C`` is constant, factorized
once (``scipy.sparse.linalg.splu``). Each step solves the linear predictor ``x_lin =
A^-1 rhs``; if stations penetrate, the step equation ``A x + U f(U^T x) = rhs`` is condensed
exactly onto the active stations: with ``Z = A^-1 U`` (cached per station, computed once),
``G = U^T Z``, the station displacements ``y`` solve ``y + G f(y) = U^T x_lin`` by Newton
iterations (with a backtracking line search), then ``x = x_lin - Z f(y)``; the active set
(started from the stations in static contact) grows until no other station penetrates.

Outputs per span over the analysis window (default: second half of the duration), sampled
every step: largest radial displacement over all FE nodes of the span (total, from the
hole axis: ``max_r_m``; about the static state: ``max_r_dynamic_m``); the span force
``F(t)`` = sum of its stations' Hertz forces; impulse (trapezoid of ``F``), mean force =
impulse / window, peak of ``F`` (and of its 10 ms moving mean, i.e. without the contact
chatter), largest single-station force, contact time fraction (share of samples with
``F > 0``), impact count (contact onsets, a contact held at the window's first sample
counting as one; ``impacts_after_window_start`` leaves that one out, as the project
does); ``static_force_n`` (sum of its stations' static Hertz forces), ``static_max_sag_m``
and ``vibration_severity_n`` (MODEL.md: the window mean, trapezoid / window, of sum over
its stations of ``|F_i(t) - F_i,static|``). Overall ``contact_severity_n`` = sum of span
means, ``static_force_n`` and ``vibration_severity_n`` = sums over the spans (in a vertical
well vibration severity equals contact severity exactly). Also: the one-plane natural
frequencies without wall contact, mud-only modal damping ratios and the steady linear (no
contact) frequency response radius per span at the rotary speed (about the static state);
in an inclined hole, the static state against ``tests.fe_reference.static_state``.

Runs (``--runs``): base (0.1 m, 1 ms, every node), dt0.5ms, mesh0.2, st24 (24 stations per
span), linear (contact off, from the contact-free static state), linear40 (contact off,
40 s, window 30-40 s: compare with the frequency response), long40 (contact on, 40 s,
window 20-40 s; not in the default set); ``--stations N ...`` adds runs stN (0.1 m, 1 ms,
N stations per span). ``--inclination DEG`` overrides the case's inclination;
``--unexcited`` removes every excitation (VARD force 0, no mass eccentricity, no initial
displacement: the state must then stay static to round-off).

Run from the repository root: ``.venv/bin/python bench/fe_transient.py`` (``--help``), e.g.
``--runs base st24 --inclination 30``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from tests.fe_reference import (  # noqa: E402
    _GAUSS_W,
    _GAUSS_X,
    DEFAULT_E,
    _assemble,
    _beam_system,
    _element_props,
    _hermite,
    _lateral_matrices,
    _lowest_eigs,
    _to_hz,
    _wellbore,
    inclination,
    layout,
    stabilizer_centres,
    static_lateral_frequencies,
)
from tests.fe_reference import static_state as reference_static_state  # noqa: E402

CASE = ROOT / "examples" / "cases" / "vertical-12in-vard.json"
NU_STEEL = 0.3

# MODEL.md "Reference figures for the shared case" (transient, 10 s), per span 0..3.
MODEL_MD = {
    "lateral_hz": [0.5558, 0.8771, 2.0614, 2.6047],
    "max_r_mm": [1.6, 6.4, None, 39.0],
    "span2": {"fraction": 0.39, "mean_n": 1500.0, "peak_n": (8000.0, 9000.0)},
}
# MODEL.md "Directional wells", the shared case at 30 degrees (static, and a 10 s transient).
MODEL_MD_30DEG = {
    "resting_spans": [2, 3],
    "resting_wall_force_n": 18.1e3,
    "mean_force_n": {2: 7.8e3, 3: 10.6e3},
    "contact_severity_n": 18.4e3,
    "lateral_hz_static": [2.41, 3.31, 3.73, 4.10],
}


def prepare_case(case: dict, inclination_deg: float | None = None, unexcited: bool = False) -> dict:
    """A copy of ``case``: ``wellbore.inclination_deg`` set if given; ``unexcited`` removes
    every excitation (VARD force amplitude 0, no ``mass_eccentricity_m``, initial lateral
    displacement 0), after which the lateral state must stay static."""
    out = json.loads(json.dumps(case))
    if inclination_deg is not None:
        out.setdefault("wellbore", {})["inclination_deg"] = float(inclination_deg)
    if unexcited:
        out.setdefault("simulation", {})["initial_lateral_displacement_m"] = 0.0
        for comp in out["string"]:
            comp.pop("mass_eccentricity_m", None)
            if comp["kind"] == "vard_tool":
                comp["force_amplitude_n"] = 0.0
    return out


# --------------------------------------------------------------------------- model


def _component_at(lay: list[dict], s: float) -> dict:
    """Component occupying [s0, s1) that holds s (the last one holds its top)."""
    for c in lay:
        if c["s0"] <= s < c["s1"]:
            return c
    return lay[-1]


def hertz_constant(case: dict, outer_diameter_m: float, youngs_pa: float) -> float:
    """k_H (N/m^1.5) = 4/3 E* sqrt(R*) of a component against the hole (MODEL.md)."""
    wb = case["wellbore"]
    if wb.get("hertz_stiffness_n_m1_5") is not None:
        return float(wb["hertz_stiffness_n_m1_5"])
    e_f, nu_f = float(wb["formation_youngs_modulus_pa"]), float(wb["formation_poisson_ratio"])
    e_star = 1.0 / ((1 - NU_STEEL**2) / youngs_pa + (1 - nu_f**2) / e_f)
    r_o, r_h = outer_diameter_m / 2, float(wb["hole_diameter_m"]) / 2
    return 4.0 / 3.0 * e_star * np.sqrt(r_o * r_h / (r_h - r_o))


def _stations(case: dict, lay: list[dict], pins: np.ndarray, nodes: np.ndarray, per_span):
    """Contact stations: positions (m) and span index.

    per_span None: every FE node on a component other than the bit and the stabilizers.
    per_span n: n stations per span over its touchable components, proportional to their
    length, at the midpoints of equal sub-intervals of each component's part of the span.
    """
    untouchable = ("bit", "stabilizer")
    pos, span = [], []
    for j, (a, b) in enumerate(zip(pins[:-1], pins[1:], strict=True)):
        if per_span is None:
            for s in nodes[(nodes > a + 1e-9) & (nodes < b - 1e-9)]:
                if _component_at(lay, s)["kind"] not in untouchable:
                    pos.append(s)
                    span.append(j)
            continue
        segs = [
            (max(a, c["s0"]), min(b, c["s1"]))
            for c in lay
            if c["kind"] not in untouchable and min(b, c["s1"]) > max(a, c["s0"])
        ]
        total = sum(s1 - s0 for s0, s1 in segs)
        for s0, s1 in segs:
            n = max(1, round(per_span * (s1 - s0) / total))
            pos.extend(s0 + (s1 - s0) * (np.arange(n) + 0.5) / n)
            span.extend([j] * n)
    return np.array(pos), np.array(span, dtype=int)


def _shape_rows(nodes: np.ndarray, pos: np.ndarray) -> sp.csr_matrix:
    """Rows of Hermite shape values: displacement at each position from (v, v_s) nodal DOFs."""
    h = np.diff(nodes)
    elem = np.clip(np.searchsorted(nodes, pos, side="right") - 1, 0, len(h) - 1)
    rows, cols, vals = [], [], []
    for i, (e, s) in enumerate(zip(elem, pos, strict=True)):
        xi = np.array([(s - nodes[e]) / h[e]])
        n = _hermite(xi, h[e : e + 1])[0][0, 0]
        rows.extend([i] * 4)
        cols.extend(2 * e + np.arange(4))
        vals.extend(n)
    return sp.csr_matrix((vals, (rows, cols)), shape=(len(pos), 2 * len(nodes)))


def build(
    case: dict, mesh_m: float = 0.1, torque: bool = False, stations_per_span: int | None = None
) -> dict:
    """Two-plane FE system (DOFs [v free, w free]) with loads, damping, stations and spans."""
    lay = layout(case)
    sysm = _beam_system(case, mesh_m)
    nodes, free = sysm["nodes"], sysm["free"]
    pins = np.concatenate([[0.0], stabilizer_centres(case)])
    nf = len(free)

    k, m = _lateral_matrices(case, mesh_m, torque)
    if not torque:
        k, m = sp.block_diag([k, k], format="csr"), sp.block_diag([m, m], format="csr")

    # unit-density consistent matrix int N^T N ds and the load / initial-shape vectors
    h = np.diff(nodes)
    mids = nodes[:-1] + h / 2
    xi = (_GAUSS_X + 1) / 2
    wq = _GAUSS_W / 2 * h[:, None]
    n_sh = _hermite(xi, h)[0]
    dofs = 2 * np.arange(len(h))[:, None] + np.arange(4)[None, :]
    size = 2 * len(nodes)
    n1 = _assemble(np.einsum("eg,egi,egj->eij", wq, n_sh, n_sh), dofs, size)[free][:, free]

    omega = 2 * np.pi * float(case["operation"]["rotary_speed_rpm"]) / 60
    lay_e = [dict(c, ecc=float(c["raw"].get("mass_eccentricity_m", 0.0))) for c in lay]
    q = _element_props(lay_e, mids, "m_ax") * _element_props(lay_e, mids, "ecc") * omega**2
    f1 = np.zeros(size)
    np.add.at(f1, dofs, np.einsum("eg,egi->ei", wq * q[:, None], n_sh))

    amp = case.get("simulation", {}).get("initial_lateral_displacement_m")
    amp = float(amp) if amp is not None else (0.001 if inclination(case) == 0 else 0.0)
    s_g = nodes[:-1, None] + xi[None, :] * h[:, None]
    j_g = np.clip(np.searchsorted(pins, s_g, side="right") - 1, 0, len(pins) - 2)
    phi = amp * np.sin(np.pi * (s_g - pins[j_g]) / (pins[j_g + 1] - pins[j_g]))
    g1 = np.zeros(size)
    np.add.at(g1, dofs, np.einsum("eg,egi->ei", wq * phi, n_sh))
    x0v = spla.spsolve(n1.tocsc(), g1[free])

    c_mud = _wellbore(case)["c"]
    c = sp.block_diag([c_mud * n1, c_mud * n1], format="csr")

    # lateral gravity w_b sin(alpha) per length toward the low side (-v): consistent nodal
    # loads -sin(alpha) int w_b N ds (FW of tests.fe_reference, N and N m); w gets none
    alpha = inclination(case)
    fg = np.zeros(2 * nf)
    fg[:nf] = -np.sin(alpha) * sysm["FW"][free]

    st_pos, st_span = _stations(case, lay, pins, nodes, stations_per_span)
    b = _shape_rows(nodes, st_pos)[:, free].tocsr()
    hole = float(case["wellbore"]["hole_diameter_m"])
    comps = [_component_at(lay, s) for s in st_pos]
    st_clear = np.array([(hole - float(cc["raw"]["outer_diameter_m"])) / 2 for cc in comps])
    st_kh = np.array(
        [
            hertz_constant(
                case,
                float(cc["raw"]["outer_diameter_m"]),
                float(cc["raw"].get("youngs_modulus_pa", DEFAULT_E)),
            )
            for cc in comps
        ]
    )

    node_rows = _shape_rows(nodes, nodes)[:, free].tocsr()  # nodal v (0 at the pins)
    node_span = np.clip(np.searchsorted(pins, nodes, side="right") - 1, 0, len(pins) - 2)
    return {
        "case": case,
        "mesh_m": mesh_m,
        "torque": torque,
        "nodes": nodes,
        "pins": pins,
        "nf": nf,
        "K": k.tocsr(),
        "M": m.tocsr(),
        "C": c,
        "N1": n1,
        "f1": f1[free],
        "alpha": alpha,
        "fg": fg,
        "lateral_load_n": float(np.sin(alpha) * sysm["FW"][0::2].sum()),
        "slope_dof": np.concatenate([free % 2 == 1, free % 2 == 1]),
        "omega": omega,
        "x0": np.concatenate([x0v, np.zeros(nf)]),
        "B": b,
        "st_pos": st_pos,
        "st_span": st_span,
        "st_clear": st_clear,
        "st_kh": st_kh,
        "node_rows": node_rows,
        "node_span": node_span,
    }


# --------------------------------------------------------------------------- contact


def _contact(y: np.ndarray, clear: np.ndarray, kh: np.ndarray, jac: bool = True):
    """Station contact forces f (on the structure's LHS, [v..., w...]) and their Jacobian.

    y = [y_v, y_w] (2 n). Returns f (2n), the Jacobian (2n, 2n) or None, and |F| (n).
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
    d = np.block([[np.diag(dvv), np.diag(dvw)], [np.diag(dvw), np.diag(dww)]])
    return f, d, mag


def _solve_stations(g: np.ndarray, y_lin: np.ndarray, clear, kh, tol=1e-11, maxit=60):
    """Solve y + G f(y) = y_lin (Newton, backtracking); y, f, |F|, iterations, converged."""
    y = y_lin.copy()
    eye = np.eye(len(y))
    converged, it = False, 0
    while not converged and it < maxit:
        it += 1
        f, d, _ = _contact(y, clear, kh)
        res = y + g @ f - y_lin
        step = -np.linalg.solve(eye + g @ d, res)
        r0, lam = np.linalg.norm(res), 1.0
        while lam > 1e-4:
            yt = y + lam * step
            ft, _, _ = _contact(yt, clear, kh, jac=False)
            if np.linalg.norm(yt + g @ ft - y_lin) <= (1 - 1e-4 * lam) * r0 or r0 == 0:
                break
            lam *= 0.5
        y = y + lam * step
        converged = bool(np.max(np.abs(lam * step)) < tol)
    f, _, mag = _contact(y, clear, kh, jac=False)
    return y, f, mag, it, converged


# --------------------------------------------------------------------------- static state


def _hertz_energy(y: np.ndarray, clear: np.ndarray, kh: np.ndarray) -> float:
    """Hertz potential sum 2/5 k_H delta^2.5 (J) of the stations at y = [y_v, y_w]."""
    n = len(clear)
    delta = np.maximum(np.hypot(y[:n], y[n:]) - clear, 0.0)
    return float(np.sum(0.4 * kh * delta**2.5))


def static_state(model: dict, contact: bool = True, steps: int = 10) -> dict:
    """Static equilibrium K x + U^T f(U x) = f_g of the model with ITS contact stations.

    f_g is the lateral gravity load (``build``: -sin(alpha) FW in v), K the model's own
    stiffness (KE + KG(N0), with the torque coupling if built so), f the Hertz force at the
    model's stations (every node or ``n`` per span), so the transient starts in equilibrium.
    The load is ramped in ``steps`` equal steps; each is solved by Newton with the exact
    tangent K + U^T D U and a backtracking (Armijo) line search on the total potential
    energy (convex below buckling), until no force residual (moment residuals divided by
    the mesh size) exceeds 1e-9 of the total lateral load (1e-7 accepted as round-off
    stagnation; the round-off floor is ~1e-5 N for the shared case at 30 degrees: eps times
    |K| |x|, which reaches 4.5e10 N). contact=False: the linear solve K x = f_g (the
    contact-off runs). A vertical well (no lateral load) gives x = 0 without any solve.

    Returns x (free DOFs, [v, w], m), the station forces ``F`` (N, |F| per station), the
    residual max-norm (N), the Newton iteration count and the stations in contact; cached
    in the model per (contact, steps).
    """
    cache = model.setdefault("static_cache", {})
    if (contact, steps) not in cache:
        cache[contact, steps] = _static_solve(model, contact, steps)
    return cache[contact, steps]


def _static_solve(model: dict, contact: bool, steps: int) -> dict:
    """``static_state`` without the cache."""
    fg, k, nf = model["fg"], model["K"], model["nf"]
    clear, kh = model["st_clear"], model["st_kh"]
    n_st = len(clear)
    x = np.zeros(2 * nf)
    total = abs(model["lateral_load_n"])
    out = {"x": x, "F": np.zeros(n_st), "residual_n": 0.0, "iterations": 0}
    if total == 0.0:
        out["active"] = np.zeros(0, dtype=int)
        return out
    if not contact:
        x = spla.spsolve(k.tocsc(), fg)
        res = k @ x - fg
        scale = np.where(model["slope_dof"], 1.0 / model["mesh_m"], 1.0)
        out.update(x=x, residual_n=float(np.abs(res * scale).max()), iterations=1)
        out["active"] = np.zeros(0, dtype=int)
        return out
    b2 = sp.block_diag([model["B"], model["B"]], format="csr")
    b2t = b2.T.tocsr()
    scale = np.where(model["slope_dof"], 1.0 / model["mesh_m"], 1.0)
    iterations = 0
    for lam in np.linspace(0.0, 1.0, steps + 1)[1:]:
        load = lam * fg

        def energy(z: np.ndarray, load: np.ndarray = load) -> float:
            return 0.5 * z @ (k @ z) - load @ z + _hertz_energy(b2 @ z, clear, kh)

        for _ in range(60):
            f, d, _ = _contact(b2 @ x, clear, kh)
            res = k @ x + b2t @ f - load
            err = float(np.abs(res * scale).max())
            if err <= 1e-9 * total:
                break
            kt = (k + b2t @ sp.csr_matrix(d) @ b2).tocsc()
            dx = -spla.spsolve(kt, res)
            e0, slope, t = energy(x), float(res @ dx), 1.0
            if -slope > 1e-9 * (abs(e0) + 1e-30):  # else the energy is flat to round-off
                while t > 1e-10 and energy(x + t * dx) > e0 + 1e-4 * t * slope:
                    t *= 0.5
            x = x + t * dx
            iterations += 1
        else:
            if err > 1e-7 * total:
                raise RuntimeError("static state: Newton did not converge")
    f, _, mag = _contact(b2 @ x, clear, kh, jac=False)
    res = k @ x + b2t @ f - fg
    out.update(
        x=x,
        F=mag,
        residual_n=float(np.abs(res * scale).max()),
        iterations=iterations,
        active=np.flatnonzero(mag > 0),
    )
    return out


# --------------------------------------------------------------------------- transient


def simulate(
    model: dict,
    dt: float = 1e-3,
    duration: float | None = None,
    window_start: float | None = None,
    contact: bool = True,
) -> dict:
    """Newmark average-acceleration transient from the static state; per-span window statistics.

    The state x is the total displacement from the hole axis: the static state of this
    model and station set (``static_state``; contact off: the linear one) plus the initial
    displacement ``model["x0"]``, at rest. The load is f_g + the eccentric rotating load.
    """
    sim = model["case"].get("simulation", {})
    duration = float(sim.get("duration_s", 10.0)) if duration is None else duration
    if window_start is None:
        window_start = float(sim.get("steady_state_start_s", duration / 2))
    k, m, c, nf = model["K"], model["M"], model["C"], model["nf"]
    f1, om = model["f1"], model["omega"]
    b, st_span = model["B"], model["st_span"]
    clear, kh = model["st_clear"], model["st_kh"]
    n_st, n_span = len(clear), len(model["pins"]) - 1
    nrows, nspan = model["node_rows"], model["node_span"]
    t0 = time.perf_counter()

    a_eff = (k + 4 / dt**2 * m + 2 / dt * c).tocsc()
    lu = spla.splu(a_eff)
    st0 = static_state(model, contact)
    xs = st0["x"]
    fs = st0["F"] if contact else np.zeros(n_st)  # static station forces (N)
    fs_span = np.zeros(n_span)
    np.add.at(fs_span, st_span, fs)
    fg = model["fg"] if model["alpha"] != 0.0 else None
    zv = np.zeros((2 * nf, n_st))  # A^-1 U columns per station, v and w directions
    zw = np.zeros((2 * nf, n_st))
    have = np.zeros(n_st, dtype=bool)

    def load(t: float) -> np.ndarray:
        ecc = np.concatenate([f1 * np.cos(om * t), f1 * np.sin(om * t)])
        return ecc if fg is None else ecc + fg

    def stations_y(x: np.ndarray) -> np.ndarray:
        return np.concatenate([b @ x[:nf], b @ x[nf:]])

    def contact_vector(f: np.ndarray, s: np.ndarray) -> np.ndarray:
        ns = len(s)
        bs = b[s]
        return np.concatenate([bs.T @ f[:ns], bs.T @ f[ns:]])

    x = model["x0"] + xs
    v = np.zeros_like(x)
    fc0 = np.zeros_like(x)
    n_steps = int(round(duration / dt))
    times = dt * np.arange(n_steps + 1)
    span_force = np.zeros((n_steps + 1, n_span))
    span_vib = np.tile(fs_span, (n_steps + 1, 1))  # sum |F - F_static|: stations off = F_s
    span_rmax = np.zeros((n_steps + 1, n_span))
    span_rdyn = np.zeros((n_steps + 1, n_span))
    st_peak = np.zeros(n_st)
    if contact:
        y0 = stations_y(x)
        f0, _, mag0 = _contact(y0, clear, kh, jac=False)
        fc0 = np.concatenate([b.T @ f0[:n_st], b.T @ f0[n_st:]])
        np.add.at(span_force[0], st_span, mag0)
        span_vib[0] = 0.0
        np.add.at(span_vib[0], st_span, np.abs(mag0 - fs))
        np.maximum(st_peak, mag0, out=st_peak)
    a = spla.splu(m.tocsc()).solve(load(0.0) - k @ x - fc0)

    newton_its, newton_fail, max_active, n_contact_steps = 0, 0, 0, 0
    prev = st0["active"] if contact else np.zeros(0, dtype=int)

    def record(i: int, x: np.ndarray) -> None:
        r = np.hypot(nrows @ x[:nf], nrows @ x[nf:])
        np.maximum.at(span_rmax[i], nspan, r)
        xd = x - xs
        r = np.hypot(nrows @ xd[:nf], nrows @ xd[nf:])
        np.maximum.at(span_rdyn[i], nspan, r)

    record(0, x)
    for i in range(1, n_steps + 1):
        rhs = load(times[i]) + m @ (4 / dt**2 * x + 4 / dt * v + a) + c @ (2 / dt * x + v)
        x_lin = lu.solve(rhs)
        x_new = x_lin
        if contact:
            y_all = stations_y(x_lin)
            pen = np.flatnonzero(np.hypot(y_all[:n_st], y_all[n_st:]) > clear)
            active = np.union1d(prev, pen)
            while active.size:
                need = active[~have[active]]
                if need.size:
                    rhs_u = np.zeros((2 * nf, 2 * need.size))
                    bt = b[need].T.toarray()
                    rhs_u[:nf, : need.size] = bt
                    rhs_u[nf:, need.size :] = bt
                    z = lu.solve(rhs_u)
                    zv[:, need], zw[:, need] = z[:, : need.size], z[:, need.size :]
                    have[need] = True
                zs = np.hstack([zv[:, active], zw[:, active]])
                bs = b[active]
                g = np.vstack([bs @ zs[:nf], bs @ zs[nf:]])
                g = 0.5 * (g + g.T)
                y_lin = np.concatenate([bs @ x_lin[:nf], bs @ x_lin[nf:]])
                _, f, mag, its, ok = _solve_stations(g, y_lin, clear[active], kh[active])
                newton_its += its
                newton_fail += not ok
                x_new = x_lin - zs @ f
                y_all = stations_y(x_new)
                pen = np.flatnonzero(np.hypot(y_all[:n_st], y_all[n_st:]) > clear)
                extra = np.setdiff1d(pen, active)
                if extra.size == 0:
                    break
                active = np.union1d(active, extra)
            if active.size:
                on = mag > 0
                prev = active[on]
                if on.any():
                    n_contact_steps += 1
                    max_active = max(max_active, int(on.sum()))
                    np.add.at(span_force[i], st_span[active], mag)
                    np.add.at(span_vib[i], st_span[active], np.abs(mag - fs[active]) - fs[active])
                    np.maximum.at(st_peak, active, mag)
            else:
                prev = active
        dx = x_new - x
        v_new = 2 / dt * dx - v
        a = 4 / dt**2 * dx - 4 / dt * v - a
        x, v = x_new, v_new
        record(i, x)

    wall = time.perf_counter() - t0
    win = times >= window_start - 1e-12
    tw = times[win]
    length = tw[-1] - tw[0]
    k10 = max(1, int(round(0.01 / dt)))  # 10 ms moving mean: the force without the chatter
    smooth = np.stack(
        [np.convolve(span_force[:, j], np.ones(k10) / k10, mode="same") for j in range(n_span)],
        axis=1,
    )
    spans = []
    for j in range(n_span):
        fj = span_force[win, j]
        touching = fj > 0
        impulse = float(np.trapezoid(fj, tw))
        mine = st_span == j
        spans.append(
            {
                "span": j,
                "s0_m": float(model["pins"][j]),
                "s1_m": float(model["pins"][j + 1]),
                "max_r_m": float(span_rmax[win, j].max()),
                "max_r_dynamic_m": float(span_rdyn[win, j].max()),
                "static_max_sag_m": float(max(0.0, -(nrows @ xs[:nf])[nspan == j].min())),
                "static_force_n": float(fs_span[j]),
                "static_stations_in_contact": int(np.count_nonzero(fs[mine] > 0)),
                "vibration_severity_n": float(np.trapezoid(span_vib[win, j], tw)) / length,
                "clearance_m": float(clear[st_span == j].min()) if (st_span == j).any() else None,
                "impulse_n_s": impulse,
                "mean_force_n": impulse / length,
                "peak_force_n": float(fj.max()),
                "peak_force_10ms_mean_n": float(smooth[win, j].max()),
                "peak_station_force_n": float(st_peak[st_span == j].max(initial=0.0)),
                "contact_time_fraction": float(touching.mean()),
                "impact_count": int(np.sum(touching[1:] & ~touching[:-1]) + touching[0]),
                "impacts_after_window_start": int(np.sum(touching[1:] & ~touching[:-1])),
            }
        )
    return {
        "inclination_deg": float(np.degrees(model["alpha"])),
        "dt_s": dt,
        "mesh_m": model["mesh_m"],
        "stations": n_st,
        "dofs": 2 * nf,
        "wall_s": wall,
        "newton_iterations": newton_its,
        "newton_failures": newton_fail,
        "window_s": [float(tw[0]), float(tw[-1])],
        "contact_steps": n_contact_steps,
        "max_active_stations": max_active,
        "spans": spans,
        "contact_severity_n": float(sum(s["mean_force_n"] for s in spans)),
        "static_force_n": float(fs_span.sum()),
        "vibration_severity_n": float(sum(s["vibration_severity_n"] for s in spans)),
        "static_newton_iterations": st0["iterations"],
        "static_residual_n": st0["residual_n"],
        "series": {
            "t_s": times,
            "span_force_n": span_force,
            "span_vibration_n": span_vib,
            "span_max_r_m": span_rmax,
            "span_max_r_dynamic_m": span_rdyn,
        },
    }


# --------------------------------------------------------------------------- linear checks


def linear_checks(model: dict) -> dict:
    """Frequencies, modal damping ratios and the steady linear response at the rotary speed."""
    nf, om = model["nf"], model["omega"]
    k1, m1, c1 = (model[key][:nf][:, :nf] for key in ("K", "M", "C"))
    lam, vec = _lowest_eigs(k1.tocsc(), m1.tocsc(), 4)
    w_n = np.sqrt(np.abs(lam))
    zeta = np.array(
        [(p @ (c1 @ p)) / (2 * w * (p @ (m1 @ p))) for p, w in zip(vec.T, w_n, strict=True)]
    )
    dyn = (model["K"] - om**2 * model["M"] + 1j * om * model["C"]).tocsc()
    force = np.concatenate([model["f1"], -1j * model["f1"]]).astype(complex)
    u = spla.spsolve(dyn, force)
    nrows, nspan = model["node_rows"], model["node_span"]
    uv, uw = nrows @ u[:nf], nrows @ u[nf:]
    phase = np.exp(1j * np.linspace(0, 2 * np.pi, 73))
    r = np.hypot((uv[:, None] * phase).real, (uw[:, None] * phase).real).max(axis=1)
    n_span = len(model["pins"]) - 1
    amp = np.zeros(n_span)
    np.maximum.at(amp, nspan, r)
    return {
        "lateral_hz": _to_hz(lam),
        "zeta": zeta,
        "rotary_hz": om / (2 * np.pi),
        "frf_amp_m": amp,
    }


# --------------------------------------------------------------------------- report


def _static_check(case: dict, model: dict) -> list[str]:
    """The bench's static state (every-node stations) against tests.fe_reference's."""
    mine = static_state(model)
    ref = reference_static_state(case, model["mesh_m"], planes=2)
    nf = model["nf"]
    sag = -(model["node_rows"] @ mine["x"][:nf])
    out = [
        f"static state (bench, {len(model['st_clear'])} stations, "
        f"{mine['iterations']} Newton its) vs tests.fe_reference.static_state:"
    ]
    for j, sp_ref in enumerate(ref["spans"]):
        in_j = model["node_span"] == j
        force = float(mine["F"][model["st_span"] == j].sum())
        out.append(
            f"  span {j}: sag {max(0.0, sag[in_j].max()) * 1e3:.3f} mm "
            f"(ref {sp_ref['max_sag_m'] * 1e3:.3f}), resting force {force:.1f} N "
            f"(ref {sp_ref['resting_wall_force_n']:.1f})"
        )
    out.append(
        f"  resting wall force {float(mine['F'].sum()):.1f} N (ref "
        f"{ref['resting_wall_force_n']:.1f}); tests.fe_reference lateral f about the "
        "resting state (Hz): v plane "
        + ", ".join(f"{f:.3f}" for f in static_lateral_frequencies(case, 0.1, 4, "v"))
        + "; w plane "
        + ", ".join(f"{f:.3f}" for f in static_lateral_frequencies(case, 0.1, 4, "w"))
    )
    if float(case["wellbore"].get("inclination_deg", 0.0)) == 30.0:
        r30 = MODEL_MD_30DEG
        out.append(
            f"  MODEL.md at 30 deg: spans {r30['resting_spans']} rest, "
            f"{r30['resting_wall_force_n'] / 1e3:.1f} kN in all; lowest lateral f about the "
            "resting state " + ", ".join(f"{f:.2f}" for f in r30["lateral_hz_static"]) + " Hz "
            "(the v plane's, at a 0.2 m mesh: tests/model/test_fe_reference.py)"
        )
    return out


def _fmt_run(name: str, res: dict) -> list[str]:
    out = [
        f"{name}: inclination {res['inclination_deg']:g} deg, "
        f"mesh {res['mesh_m']} m, dt {res['dt_s'] * 1e3:g} ms, {res['stations']} "
        f"stations, {res['dofs']} DOFs, {res['wall_s']:.1f} s wall, "
        f"window {res['window_s'][0]:g}-{res['window_s'][1]:g} s, "
        f"{res['contact_steps']} contact steps, {res['newton_iterations']} Newton its "
        f"({res['newton_failures']} unconverged), "
        f"<= {res['max_active_stations']} stations in contact at once"
    ]
    out.append(
        "  span  s0-s1 (m)     max r (mm)  mean F (N)  peak F (N)  peak 10ms (N)  "
        "peak stn F (N)  contact frac  impacts"
    )
    for s in res["spans"]:
        out.append(
            f"  {s['span']:>4}  {s['s0_m']:5.1f}-{s['s1_m']:5.1f}  {s['max_r_m'] * 1e3:10.2f}  "
            f"{s['mean_force_n']:10.1f}  {s['peak_force_n']:10.1f}  "
            f"{s['peak_force_10ms_mean_n']:13.1f}  "
            f"{s['peak_station_force_n']:14.1f}  {s['contact_time_fraction']:12.3f}  "
            f"{s['impact_count']:7d}"
        )
    out.append(f"  contact_severity_n = {res['contact_severity_n']:.1f}")
    if res["inclination_deg"] != 0.0:
        out.append(
            f"  static state: {res['static_newton_iterations']} Newton its, residual "
            f"{res['static_residual_n']:.2e} N"
        )
        out.append(
            "  span  static sag (mm)  stations on  static F (N)  vib. severity (N)  "
            "max dyn. r (mm)  impacts after start"
        )
        for s in res["spans"]:
            out.append(
                f"  {s['span']:>4}  {s['static_max_sag_m'] * 1e3:15.2f}  "
                f"{s['static_stations_in_contact']:11d}  {s['static_force_n']:12.1f}  "
                f"{s['vibration_severity_n']:17.1f}  {s['max_r_dynamic_m'] * 1e3:15.2f}  "
                f"{s['impacts_after_window_start']:19d}"
            )
    out.append(
        f"  static_force_n = {res['static_force_n']:.1f}, "
        f"vibration_severity_n = {res['vibration_severity_n']:.1f}"
    )
    return out


RUNS = {
    # name: (mesh_m, dt_s, stations_per_span, contact, duration_s, window_start_s); None: case
    "base": (0.1, 1e-3, None, True, None, None),
    "dt0.5ms": (0.1, 5e-4, None, True, None, None),
    "mesh0.2": (0.2, 1e-3, None, True, None, None),
    "st24": (0.1, 1e-3, 24, True, None, None),
    "linear": (0.1, 1e-3, None, False, None, None),
    "linear40": (0.1, 1e-3, None, False, 40.0, 30.0),
    "long40": (0.1, 1e-3, None, True, 40.0, 20.0),
}
DEFAULT_RUNS = ["base", "dt0.5ms", "mesh0.2", "st24", "linear", "linear40"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--case", type=Path, default=CASE)
    parser.add_argument("--runs", nargs="*", default=DEFAULT_RUNS, choices=list(RUNS))
    parser.add_argument("--torque", action="store_true", help="couple the planes by T_b")
    parser.add_argument("--duration", type=float, default=None, help="override every run's")
    parser.add_argument("--json", type=Path, default=None, help="write all results here")
    parser.add_argument(
        "--inclination",
        type=float,
        default=None,
        metavar="DEG",
        help="hole inclination (deg), overriding the case's wellbore.inclination_deg",
    )
    parser.add_argument(
        "--unexcited",
        action="store_true",
        help="no excitation: VARD force 0, no mass eccentricity, no initial displacement",
    )
    parser.add_argument(
        "--stations",
        type=int,
        nargs="*",
        default=[],
        metavar="N",
        help="extra runs stN: mesh 0.1 m, 1 ms, N contact stations per span",
    )
    args = parser.parse_args(argv)
    case = prepare_case(json.loads(args.case.read_text()), args.inclination, args.unexcited)
    alpha_deg = float(case["wellbore"].get("inclination_deg", 0.0))
    runs = dict(RUNS)
    for n in args.stations:
        runs[f"st{n}"] = (0.1, 1e-3, n, True, None, None)

    models: dict[tuple, dict] = {}
    results: dict[str, dict] = {}
    lines: list[str] = [
        f"case {case['name']}, inclination {alpha_deg:g} deg, "
        f"torque coupling {'on' if args.torque else 'off'}"
        + (
            ", unexcited (no VARD force, eccentricity, initial displacement)"
            if args.unexcited
            else ""
        )
    ]

    base = build(case, 0.1, args.torque)
    chk = linear_checks(base)
    lines.append(
        "lateral f (Hz, one plane, torque off, mesh 0.1 m): "
        + ", ".join(f"{f:.4f}" for f in chk["lateral_hz"])
        + ("   MODEL.md: " if alpha_deg == 0.0 else "   (no wall contact; MODEL.md vertical: ")
        + ", ".join(f"{f:.4f}" for f in MODEL_MD["lateral_hz"])
        + ("" if alpha_deg == 0.0 else ")")
    )
    lines.append("modal damping ratio (mud c only): " + ", ".join(f"{z:.4f}" for z in chk["zeta"]))
    lines.append(
        f"rotary frequency {chk['rotary_hz']:.4f} Hz; steady linear response (no contact) "
        "max radius per span (mm): " + ", ".join(f"{a * 1e3:.2f}" for a in chk["frf_amp_m"])
    )
    results["linear_checks"] = {k: np.asarray(v).tolist() for k, v in chk.items()}
    if alpha_deg != 0.0:
        lines.extend(_static_check(case, base))

    for name in list(args.runs) + [f"st{n}" for n in args.stations]:
        mesh, dt, per_span, contact, duration, start = runs[name]
        duration = args.duration if args.duration is not None else duration
        key = (mesh, per_span)
        if key not in models:
            models[key] = base if key == (0.1, None) else build(case, mesh, args.torque, per_span)
        res = simulate(models[key], dt, duration, start, contact)
        results[name] = res
        lines.extend(_fmt_run(name + ("" if contact else " (contact off)"), res))
        print("\n".join(lines), flush=True)
        lines = []
    if lines:
        print("\n".join(lines))
    ref = MODEL_MD["span2"]
    if alpha_deg == 0.0 and not args.unexcited:
        print(
            f"MODEL.md: span 2 only, contact ~{ref['fraction']:.0%}, mean ~{ref['mean_n']:.0f} "
            f"N, peak {ref['peak_n'][0]:.0f}-{ref['peak_n'][1]:.0f} N; max r spans 0,1,3 ~ "
            + ", ".join(f"{r:g}" for r in MODEL_MD["max_r_mm"] if r is not None)
            + " mm; clearance 54 mm"
        )
    elif alpha_deg == 30.0 and not args.unexcited:
        r30 = MODEL_MD_30DEG
        print(
            "MODEL.md at 30 deg (10 s, every node): spans 2 and 3 on the wall, mean force "
            + ", ".join(f"{v / 1e3:.1f}" for v in r30["mean_force_n"].values())
            + f" kN, contact_severity_n ~{r30['contact_severity_n'] / 1e3:.1f} kN of which "
            f"{r30['resting_wall_force_n'] / 1e3:.1f} kN resting; spans 0 and 1 clear"
        )
    if args.json:
        for res in results.values():
            res.pop("series", None)
        args.json.write_text(json.dumps(results, indent=2, default=float))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
