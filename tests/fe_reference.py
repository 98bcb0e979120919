"""Independent high-order finite element reference model of a drillstring case.

Built directly from MODEL.md and the case JSON read as a plain dict; it imports nothing
from the project's ``model`` package, so it can check the assumed-modes model.

- Lateral: Euler-Bernoulli (Hermite cubic) beam elements over the BHA from the bit to the
  top stabilizer's centre, pinned at the bit and at every stabilizer centre, with
  consistent mass ``m_lat``, bending stiffness ``EI``, geometric stiffness from the static
  axial force ``N0(s)`` (Gauss quadrature) and optionally the driving-torque coupling of the
  two planes.
- Directional wells: N0 carries the axial weight w_b cos(alpha); ``static_state`` solves the
  two-plane beam under the lateral weight w_b sin(alpha) (toward the low side, -v) with
  P-Delta geometric stiffness and Hertz point contact at every node off the bit and the
  stabilizers (Newton, exact tangent, line search, load ramp); ``static_lateral_frequencies``
  linearizes about it (the contact tangent stiffens the two planes differently).
- Axial: linear bar elements over the whole string, fixed at the surface, the bit on the
  formation spring, the shock sub a series spring and dashpot between a double node at
  its centre, mud damping along the whole string.

Units are SI throughout; ``s`` is the distance from the bit face, upward, in metres.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

G = 9.81  # m/s^2
DEFAULT_E = 2.1e11  # Pa
DEFAULT_RHO = 7850.0  # kg/m^3
DEFAULT_CA = 1.0
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(4)  # exact to degree 7 on [-1, 1]


# --------------------------------------------------------------------------- layout


def _wellbore(case: dict) -> dict:
    """Wellbore fields with MODEL.md defaults (mud kg/m^3, Ca, damping N s/m^2, k_rock N/m)."""
    wb = case.get("wellbore", {})
    return {
        "rho_m": float(wb.get("mud_density_kg_m3", 0.0)),
        "ca": float(wb.get("added_mass_coefficient", DEFAULT_CA)),
        "c": float(wb.get("viscous_damping_n_s_m2", 0.0)),
        "k_rock": float(wb.get("formation_axial_stiffness_n_m", 0.0)),
    }


def layout(case: dict) -> list[dict]:
    """Components from the bit upward with ``s0``, ``s1`` (m) and section properties (SI).

    Per component: ``EA`` (N), ``EI`` (N m^2), ``m_lat`` = rho_s A_s + rho_m A_i + Ca rho_m A_o
    and ``m_ax`` = rho_s A_s (kg/m), buoyed weight ``w_b`` = (rho_s - rho_m) g A_s (N/m).
    """
    wb = _wellbore(case)
    rho_m, ca = wb["rho_m"], wb["ca"]
    out, s0 = [], 0.0
    for comp in case["string"]:
        do, di = float(comp["outer_diameter_m"]), float(comp["inner_diameter_m"])
        e = float(comp.get("youngs_modulus_pa", DEFAULT_E))
        rho = float(comp.get("density_kg_m3", DEFAULT_RHO))
        a_s = np.pi / 4 * (do**2 - di**2)
        a_i, a_o = np.pi / 4 * di**2, np.pi / 4 * do**2
        s1 = s0 + float(comp["length_m"])
        out.append(
            {
                "kind": comp["kind"],
                "s0": s0,
                "s1": s1,
                "EA": e * a_s,
                "EI": e * np.pi / 64 * (do**4 - di**4),
                "m_lat": rho * a_s + rho_m * a_i + ca * rho_m * a_o,
                "m_ax": rho * a_s,
                "w_b": (rho - rho_m) * G * a_s,
                "raw": comp,
            }
        )
        s0 = s1
    return out


def stabilizer_centres(case: dict) -> np.ndarray:
    """Support points (m): the centre of every stabilizer, from the bit upward."""
    return np.array([(c["s0"] + c["s1"]) / 2 for c in layout(case) if c["kind"] == "stabilizer"])


def _component_centre(case: dict, kind: str) -> tuple[float, dict] | None:
    """Centre (m) and raw dict of the first component of ``kind``, or None."""
    for c in layout(case):
        if c["kind"] == kind:
            return (c["s0"] + c["s1"]) / 2, c["raw"]
    return None


def inclination(case: dict) -> float:
    """Hole inclination alpha (rad) from ``wellbore.inclination_deg`` (0 vertical, default 0)."""
    return float(np.radians(float(case.get("wellbore", {}).get("inclination_deg", 0.0))))


def static_axial_force(case: dict, s: float | np.ndarray) -> np.ndarray:
    """Static axial force N0(s) (N, tension positive) = int_0^s w_b cos(alpha) ds' - WOB."""
    lay = layout(case)
    s = np.asarray(s, dtype=float)
    weight = np.zeros_like(s)
    for c in lay:
        weight += c["w_b"] * np.clip(s - c["s0"], 0.0, c["s1"] - c["s0"])
    return weight * np.cos(inclination(case)) - float(case["operation"]["weight_on_bit_n"])


def _mesh(breaks: np.ndarray, mesh_m: float) -> np.ndarray:
    """Node positions (m): every break point, intervals split evenly into elements <= mesh_m."""
    breaks = np.unique(np.round(breaks, 12))
    pieces = [breaks[:1]]
    for a, b in zip(breaks[:-1], breaks[1:], strict=True):
        n = max(1, int(np.ceil((b - a) / mesh_m - 1e-9)))
        pieces.append(np.linspace(a, b, n + 1)[1:])
    return np.concatenate(pieces)


def _node_index(nodes: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Index of the (first) node at each position s (m)."""
    idx = np.abs(nodes[None, :] - np.atleast_1d(s)[:, None]).argmin(axis=1)
    if not np.allclose(nodes[idx], s, atol=1e-9):
        raise ValueError("position is not a mesh node")
    return idx


def _element_props(lay: list[dict], mids: np.ndarray, key: str) -> np.ndarray:
    """Property ``key`` of the component containing each element midpoint."""
    tops = np.array([c["s1"] for c in lay])
    idx = np.minimum(np.searchsorted(tops, mids, side="right"), len(lay) - 1)
    return np.array([lay[i][key] for i in idx])


# --------------------------------------------------------------------------- lateral


def _hermite(xi: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hermite cubic N, dN/ds, d2N/ds2 at local xi in [0, 1]; shapes (n_elem, n_gauss, 4).

    DOFs per element: v and v_s at the lower node, then at the upper node.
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


def _assemble(local: np.ndarray, dofs: np.ndarray, size: int) -> sp.csr_matrix:
    """Sum element matrices local (n_elem, k, k) on global dofs (n_elem, k)."""
    rows = np.repeat(dofs, dofs.shape[1], axis=1).ravel()
    cols = np.tile(dofs, (1, dofs.shape[1])).ravel()
    return sp.csr_matrix((local.ravel(), (rows, cols)), shape=(size, size))


def _beam_system(case: dict, mesh_m: float) -> dict:
    """Single-plane beam matrices over [0, top stabilizer centre] (DOFs v, v_s per node).

    Returns nodes (m), M (consistent m_lat), KE (EI), KGW (geometric stiffness of the weight
    part int_0^s w_b cos(alpha) of N0), KG1 (int N'^T N', geometric stiffness of a unit
    compression), GT (int N'^T N'', the torque coupling kernel), FW (int w_b N ds, the
    consistent nodal vector of the buoyed weight, N and N m), the pinned v DOF indices (bit
    first, then the stabilizers bottom up) and the free DOF indices (pins removed).
    """
    lay = layout(case)
    pins = stabilizer_centres(case)
    if pins.size == 0:
        raise ValueError("case needs at least one stabilizer")
    top = pins.max()
    bounds = [c["s0"] for c in lay if c["s0"] < top]
    nodes = _mesh(np.concatenate([[0.0, top], bounds, pins]), mesh_m)
    h = np.diff(nodes)
    mids = nodes[:-1] + h / 2
    xi = (_GAUSS_X + 1) / 2
    wq = _GAUSS_W / 2 * h[:, None]  # (n_elem, n_gauss) weights in metres
    n, d1, d2 = _hermite(xi, h)
    s_g = nodes[:-1, None] + xi[None, :] * h[:, None]
    weight = static_axial_force(case, s_g) + float(case["operation"]["weight_on_bit_n"])
    m_lat, ei = _element_props(lay, mids, "m_lat"), _element_props(lay, mids, "EI")

    def quad(f: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.einsum("eg,egi,egj->eij", wq * f, a, b)

    dofs = 2 * np.arange(len(h))[:, None] + np.arange(4)[None, :]
    size = 2 * len(nodes)
    pinned = 2 * _node_index(nodes, np.concatenate([[0.0], pins]))
    ones = np.ones_like(wq)
    w_b = _element_props(lay, mids, "w_b")
    fw = np.zeros(size)
    np.add.at(fw, dofs, np.einsum("eg,egi->ei", wq * w_b[:, None], n))
    return {
        "nodes": nodes,
        "M": _assemble(quad(m_lat[:, None] * ones, n, n), dofs, size),
        "KE": _assemble(quad(ei[:, None] * ones, d2, d2), dofs, size),
        "KGW": _assemble(quad(weight, d1, d1), dofs, size),
        "KG1": _assemble(quad(ones, d1, d1), dofs, size),
        "GT": _assemble(quad(ones, d1, d2), dofs, size),
        "FW": fw,
        "pinned": pinned,
        "free": np.setdiff1d(np.arange(size), pinned),
    }


def _lowest_eigs(k: sp.spmatrix, m: sp.spmatrix, count: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``count`` eigenpairs of K x = lambda M x nearest 0 (the lowest unless buckled).

    Dense for small systems, otherwise sparse shift-invert about 0; ascending.
    """
    if k.shape[0] <= max(200, 2 * count + 2):
        lam, vec = sla.eigh(k.toarray(), m.toarray())
        return lam[:count], vec[:, :count]
    lam, vec = spla.eigsh(k.tocsc(), k=count, M=m.tocsc(), sigma=0.0, which="LM")
    order = np.argsort(lam)
    return lam[order], vec[:, order]


def _to_hz(lam: np.ndarray) -> np.ndarray:
    """Frequencies (Hz) from eigenvalues omega^2; a negative eigenvalue (buckled) gives -f."""
    return np.sign(lam) * np.sqrt(np.abs(lam)) / (2 * np.pi)


def _lateral_matrices(case: dict, mesh_m: float, torque: bool) -> tuple[sp.spmatrix, ...]:
    """Reduced (pins removed) K, M of one plane, or of the torque-coupled two planes (v, w)."""
    sysm = _beam_system(case, mesh_m)
    wob = float(case["operation"]["weight_on_bit_n"])
    k = sysm["KE"] + sysm["KGW"] - wob * sysm["KG1"]
    f = sysm["free"]
    k, m = k[f][:, f], sysm["M"][f][:, f]
    if not torque:
        return k, m
    t_b = float(case["operation"].get("torque_on_bit_n_m", 0.0))
    gt = sysm["GT"][f][:, f]
    # 1/2 int T (v' w'' - w' v'') = 1/2 q^T A q with A_vw = T GT, A_wv = -T GT; K = (A + A^T)/2.
    k_vw = 0.5 * t_b * (gt - gt.T)
    k2 = sp.bmat([[k, k_vw], [k_vw.T, k]], format="csr")
    return k2, sp.block_diag([m, m], format="csr")


def lateral_frequencies(
    case: dict, mesh_m: float = 0.1, torque: bool = False, count: int = 4
) -> np.ndarray:
    """Lowest ``count`` lateral natural frequencies (Hz, ascending) of the pinned BHA.

    torque=False: one plane (K = K_E + K_G(N0)). torque=True: the two planes coupled by the
    driving torque energy 1/2 int T_b (v_s w_ss - w_s v_ss) ds, both planes' frequencies.
    """
    k, m = _lateral_matrices(case, mesh_m, torque)
    lam, _ = _lowest_eigs(k, m, count)
    return _to_hz(lam)


def lateral_mode_shapes(
    case: dict, mesh_m: float = 0.1, count: int = 4
) -> tuple[np.ndarray, np.ndarray]:
    """Nodes (m) and one-plane mode shapes v (count, n_nodes), max |v| scaled to 1."""
    sysm = _beam_system(case, mesh_m)
    k, m = _lateral_matrices(case, mesh_m, torque=False)
    _, vec = _lowest_eigs(k, m, count)
    full = np.zeros((2 * len(sysm["nodes"]), count))
    full[sysm["free"]] = vec
    shapes = full[0::2].T
    return sysm["nodes"], shapes / np.abs(shapes).max(axis=1, keepdims=True)


def critical_weight_on_bit(case: dict, mesh_m: float = 0.1) -> float:
    """Weight on bit (N) at which the lowest lateral eigenvalue (torque off) reaches zero.

    Solves (K_E + K_G(weight part)) x = WOB K_G1 x for its lowest WOB.
    """
    sysm = _beam_system(case, mesh_m)
    f = sysm["free"]
    a = (sysm["KE"] + sysm["KGW"])[f][:, f]
    lam, _ = _lowest_eigs(a, sysm["KG1"][f][:, f], 1)
    return float(lam[0])


# --------------------------------------------------------------------------- static state
#
# Directional wells (MODEL.md): the lateral part w_b sin(alpha) of the buoyed weight acts
# on the beam toward the low side (-v); the static state is the equilibrium of the
# two-plane beam (v, w; torque coupling left out) with P-Delta geometric stiffness from
# N0 (linear in displacement, K = KE + KG(N0)) and Hertz wall contact at point stations.


def _stations(case: dict, nodes: np.ndarray, pinned_v: np.ndarray) -> dict:
    """Wall-contact stations: every FE node on a component other than the bit and stabilizers.

    A node belongs to the component whose [s0, s1) holds it (MODEL.md's convention); the
    pins are never stations. Per station: node index, clearance c = (D_hole - D_o)/2 (m) and
    Hertz stiffness k_H (N/m^1.5) = 4/3 E* sqrt(R*), 1/E* = (1 - 0.3^2)/E_s + (1 - nu_f^2)/E_f,
    R* = R_o R_h / (R_h - R_o), unless ``wellbore.hertz_stiffness_n_m1_5`` is given. Without
    ``wellbore.hole_diameter_m`` there is no wall (no stations).
    """
    wb = case.get("wellbore", {})
    empty = {"node": np.zeros(0, int), "c": np.zeros(0), "k": np.zeros(0)}
    if "hole_diameter_m" not in wb:
        return empty
    lay = layout(case)
    d_hole = float(wb["hole_diameter_m"])
    tops = np.array([c["s1"] for c in lay])
    comp = np.minimum(np.searchsorted(tops, nodes + 1e-9, side="right"), len(lay) - 1)
    pinned_nodes = set((pinned_v // 2).tolist())
    idx, cl, kh = [], [], []
    for i, ci in enumerate(comp):
        c = lay[ci]
        if c["kind"] in ("bit", "stabilizer") or i in pinned_nodes:
            continue
        raw = c["raw"]
        d_o = float(raw["outer_diameter_m"])
        if "hertz_stiffness_n_m1_5" in wb:
            k = float(wb["hertz_stiffness_n_m1_5"])
        else:
            e_s = float(raw.get("youngs_modulus_pa", DEFAULT_E))
            e_f, nu_f = wb["formation_youngs_modulus_pa"], wb["formation_poisson_ratio"]
            e_star = 1.0 / ((1 - 0.3**2) / e_s + (1 - float(nu_f) ** 2) / float(e_f))
            r_o, r_h = d_o / 2, d_hole / 2
            k = 4.0 / 3.0 * e_star * np.sqrt(r_o * r_h / (r_h - r_o))
        idx.append(i)
        cl.append((d_hole - d_o) / 2)
        kh.append(k)
    if not idx:
        return empty
    return {"node": np.array(idx), "c": np.array(cl), "k": np.array(kh)}


def _contact(u: np.ndarray, st: dict, size: int, planes: int, tangent: bool = True) -> dict:
    """Hertz wall force at the stations for full displacement u (planes blocks of ``size``).

    The force on the wall F = k_H delta^1.5 (delta = r - c > 0) is returned as the internal
    force vector ``f`` (+F r_hat at the station's v, w DOFs: the wall pushes the string by
    -F r_hat, toward the axis), the potential 2/5 k_H delta^2.5 (J), F per station (N), and
    optionally the tangent: 1.5 k_H delta^0.5 r_hat r_hat^T + F/r (I - r_hat r_hat^T).
    """
    dv = 2 * st["node"]
    v = u[dv]
    w = u[size + dv] if planes == 2 else np.zeros_like(v)
    r = np.hypot(v, w)
    delta = np.maximum(r - st["c"], 0.0)
    on = delta > 0
    force = st["k"] * delta**1.5
    r_safe = np.where(r > 0, r, 1.0)
    nv, nw = v / r_safe, w / r_safe
    f = np.zeros(planes * size)
    f[dv] = force * nv
    if planes == 2:
        f[size + dv] = force * nw
    out = {"f": f, "energy": float(np.sum(0.4 * st["k"] * delta**2.5)), "F": force, "on": on}
    if tangent:
        kr = 1.5 * st["k"] * np.sqrt(delta)
        kt = np.where(on, force / r_safe, 0.0)
        rows, cols, vals = [dv], [dv], [kr * nv**2 + kt * nw**2]
        if planes == 2:
            dw = size + dv
            cross = (kr - kt) * nv * nw
            rows += [dw, dv, dw]
            cols += [dw, dw, dv]
            vals += [kr * nw**2 + kt * nv**2, cross, cross]
        n = planes * size
        out["K"] = sp.csr_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
        )
    return out


def _static_solve(case: dict, mesh_m: float, planes: int, steps: int = 10) -> dict:
    """Static equilibrium K u + f_c(u) = f of ``planes`` planes (pins removed), with internals.

    K = KE + KG(N0) per plane (block-diagonal for two planes), f = -sin(alpha) FW in the v
    plane, f_c the Hertz force. The gravity load is ramped in ``steps`` equal steps; each
    step is solved by Newton with the exact tangent and a backtracking (Armijo) line search
    on the total potential energy (convex: K positive definite below buckling, Hertz
    potential convex), until no nodal force residual (moment residuals divided by mesh_m)
    exceeds 1e-9 of the total lateral load (1e-7 is accepted as round-off stagnation).
    """
    if planes not in (1, 2):
        raise ValueError("planes must be 1 or 2")
    sysm = _beam_system(case, mesh_m)
    size = len(sysm["nodes"]) * 2
    wob = float(case["operation"]["weight_on_bit_n"])
    k1 = sysm["KE"] + sysm["KGW"] - wob * sysm["KG1"]
    k = sp.block_diag([k1] * planes, format="csr")
    f = np.zeros(planes * size)
    f[:size] = -np.sin(inclination(case)) * sysm["FW"]
    free = np.concatenate([sysm["free"] + p * size for p in range(planes)])
    st = _stations(case, sysm["nodes"], sysm["pinned"])
    kff = k[free][:, free]
    u = np.zeros(planes * size)
    # residual measure (N): forces at v, w DOFs, moments / mesh_m at the slope DOFs, max-norm
    scale = np.where(free % 2 == 0, 1.0, 1.0 / mesh_m)
    total = float(np.abs(f[0::2]).sum())  # the lateral gravity load on the beam (N)
    iterations = 0
    for lam in np.linspace(0.0, 1.0, steps + 1)[1:] if total > 0 else []:
        load = lam * f

        def energy(x: np.ndarray, load: np.ndarray = load) -> float:
            return 0.5 * x @ (k @ x) - load @ x + _contact(x, st, size, planes, False)["energy"]

        for _ in range(60):
            con = _contact(u, st, size, planes)
            res = (k @ u + con["f"] - load)[free]
            if np.abs(res * scale).max() <= 1e-9 * total:
                break
            du = np.zeros_like(u)
            du[free] = -spla.spsolve((kff + con["K"][free][:, free]).tocsc(), res)
            e0, slope, t = energy(u), float(res @ du[free]), 1.0
            if -slope > 1e-9 * (abs(e0) + 1e-30):  # else the energy is flat to round-off
                while t > 1e-10 and energy(u + t * du) > e0 + 1e-4 * t * slope:
                    t *= 0.5
            u = u + t * du
            iterations += 1
        else:
            if np.abs(res * scale).max() > 1e-7 * total:
                raise RuntimeError("static state: Newton did not converge")
    con = _contact(u, st, size, planes)
    full_res = k @ u + con["f"] - f
    return {
        "sysm": sysm,
        "u": u,
        "size": size,
        "planes": planes,
        "stations": st,
        "contact": con,
        "residual": full_res,
        "free": free,
        "K": k,
        "load": f,
        "iterations": iterations,
    }


def static_state(case: dict, mesh_m: float = 0.1, planes: int = 2) -> dict:
    """Static equilibrium of the BHA beam (bit to top stabilizer centre) in an inclined hole.

    Two-plane Euler-Bernoulli beam (v toward the high side, w horizontal; m), pinned at the
    bit and every stabilizer centre, K = KE + KG(N0) (P-Delta, N0 = int w_b cos(alpha) -
    WOB), consistent lateral gravity load w_b sin(alpha) (N/m) toward -v, Hertz point
    contact F = k_H (r - c)^1.5 at every node off the bit and the stabilizers (see
    ``_stations``). planes=1 solves v alone (w = 0 by symmetry).

    Returns: ``supports`` [{height_m, side_force_n}] bit first, then the stabilizers bottom
    up; the side force (N) the string exerts on the wall, + toward the high side = minus the
    support's reaction on the string (the residual K u + f_c - f at the pinned v DOF, which
    includes the N0 v_s share of the shear); ``bit_tilt_rad`` (v_s at the bit, + high side);
    ``spans`` [{span, max_sag_m (max of -v over the span's nodes, >= 0), resting_wall_force_n
    (sum of the span's static Hertz forces, N)}]; ``resting_wall_force_n`` (N, their sum);
    ``hook_load_n`` (N0 at the surface, N); ``nodes``, ``v``, ``w`` (m); ``stations``
    (their heights, m), ``wall_force_n`` and ``penetration_m`` per station.
    """
    sol = _static_solve(case, mesh_m, planes)
    sysm, u, size, st = sol["sysm"], sol["u"], sol["size"], sol["stations"]
    nodes = sysm["nodes"]
    v = u[0:size:2]
    w = u[size::2] if planes == 2 else np.zeros_like(v)
    pins = sysm["pinned"]
    supports = [
        {"height_m": float(nodes[d // 2]), "side_force_n": float(-sol["residual"][d]) + 0.0}
        for d in pins
    ]
    s_st = nodes[st["node"]]
    force = sol["contact"]["F"]
    spans, total = [], 0.0
    heights = nodes[pins // 2]
    for j, (a, b) in enumerate(zip(heights[:-1], heights[1:], strict=True)):
        inside = (nodes >= a - 1e-9) & (nodes <= b + 1e-9)
        wall = float(force[(s_st > a) & (s_st < b)].sum())
        spans.append(
            {
                "span": j,
                "max_sag_m": float(max(0.0, (-v[inside]).max())),
                "resting_wall_force_n": wall,
            }
        )
        total += wall
    r = np.hypot(v[st["node"]], w[st["node"]])
    return {
        "supports": supports,
        "bit_tilt_rad": float(u[1]),
        "spans": spans,
        "resting_wall_force_n": total,
        "hook_load_n": float(static_axial_force(case, layout(case)[-1]["s1"])),
        "nodes": nodes,
        "v": v,
        "w": w,
        "stations": s_st,
        "wall_force_n": force,
        "penetration_m": np.maximum(r - st["c"], 0.0),
    }


def static_lateral_frequencies(
    case: dict, mesh_m: float = 0.1, count: int = 4, plane: str = "both"
) -> np.ndarray:
    """Lowest ``count`` lateral natural frequencies (Hz, ascending) about the static state.

    Two planes, torque off: K_T = block_diag(K, K) + the Hertz tangent of every station in
    wall contact (radial 1.5 k_H delta^0.5 along r_hat, tangential F/r across it),
    M = block_diag(M, M). Planes the tangent leaves uncoupled (w = 0 at every station in
    contact, as under gravity alone) are solved apart, so a vertical well gives exactly
    ``lateral_frequencies`` with each frequency twice. plane="v" or "w" returns that plane's
    frequencies alone (only when the planes are uncoupled).
    """
    sol = _static_solve(case, mesh_m, planes=2)
    free, f1 = sol["free"], sol["sysm"]["free"]
    kt = (sol["K"] + sol["contact"]["K"])[free][:, free].tocsr()
    m1 = sol["sysm"]["M"][f1][:, f1]
    nf = len(f1)
    cross = kt[:nf, nf:]
    if cross.nnz == 0 or np.abs(cross.data).max() == 0.0:
        per_plane = {
            "v": _lowest_eigs(kt[:nf, :nf], m1, count)[0],
            "w": _lowest_eigs(kt[nf:, nf:], m1, count)[0],
        }
        if plane == "both":
            return _to_hz(np.sort(np.concatenate(list(per_plane.values())))[:count])
        return _to_hz(per_plane[plane])
    if plane != "both":
        raise ValueError("the planes are coupled by the contact tangent")
    lam, _ = _lowest_eigs(kt, sp.block_diag([m1, m1], format="csr"), count)
    return _to_hz(lam)


# --------------------------------------------------------------------------- axial


def _bar_system(case: dict, mesh_m: float) -> dict:
    """Bar matrices over [0, L] (one DOF u per node), the surface node removed (u(L) = 0).

    Double node at the shock-sub centre joined by its spring and dashpot; bit spring at the
    first node. Returns K, M (consistent m_ax), C (mud c int N_i N_j plus the dashpot), the
    nodes (m), the bit index and the VARD-tool node index (or None).
    """
    lay = layout(case)
    length = lay[-1]["s1"]
    ss = _component_centre(case, "shock_sub")
    vard = _component_centre(case, "vard_tool")
    extra = [p[0] for p in (ss, vard) if p is not None]
    pos = _mesh(np.concatenate([[0.0, length], [c["s0"] for c in lay], extra]), mesh_m)
    if ss is not None:
        j = int(_node_index(pos, ss[0])[0])
        pos = np.insert(pos, j, pos[j])  # pos[j] lower, pos[j+1] upper node of the shock sub
    h = np.diff(pos)
    elem = np.nonzero(h > 0)[0]
    he = h[elem]
    mids = pos[elem] + he / 2
    ea, m_ax = _element_props(lay, mids, "EA"), _element_props(lay, mids, "m_ax")
    dofs = np.stack([elem, elem + 1], axis=1)
    size = len(pos)
    kl = np.array([[1.0, -1.0], [-1.0, 1.0]])
    ml = np.array([[2.0, 1.0], [1.0, 2.0]]) / 6
    k = _assemble((ea / he)[:, None, None] * kl, dofs, size).tolil()
    m = _assemble((m_ax * he)[:, None, None] * ml, dofs, size)
    c = _assemble((_wellbore(case)["c"] * he)[:, None, None] * ml, dofs, size).tolil()
    k[0, 0] += _wellbore(case)["k_rock"]
    if ss is not None:
        pair = [j, j + 1]
        k[np.ix_(pair, pair)] += float(ss[1]["axial_stiffness_n_m"]) * kl
        c[np.ix_(pair, pair)] += float(ss[1].get("axial_damping_n_s_m", 0.0)) * kl
    keep = np.arange(size - 1)  # u(L) = 0
    # first node at the VARD centre (the shock sub's centre never coincides with it)
    i_vard = None if vard is None else int(_node_index(pos, vard[0])[0])
    return {
        "K": k.tocsr()[keep][:, keep],
        "M": m[keep][:, keep],
        "C": c.tocsr()[keep][:, keep],
        "nodes": pos[keep],
        "vard": i_vard,
    }


def axial_frequencies(case: dict, mesh_m: float = 2.0, count: int = 6) -> np.ndarray:
    """Lowest ``count`` axial natural frequencies (Hz, ascending) of the undamped bar model."""
    bar = _bar_system(case, mesh_m)
    lam, _ = _lowest_eigs(bar["K"], bar["M"], count)
    return _to_hz(lam)


def bit_force_amplitude(
    case: dict, frequency_hz: float | None = None, mesh_m: float = 2.0
) -> float:
    """Steady amplitude (N) of the bit-formation force k_rock u(0) under the VARD force.

    Linear frequency response (K - omega^2 M + i omega C) U = F with F_V at the VARD centre.
    """
    bar = _bar_system(case, mesh_m)
    vard = _component_centre(case, "vard_tool")
    if vard is None:
        return 0.0
    f_hz = float(vard[1]["frequency_hz"]) if frequency_hz is None else float(frequency_hz)
    omega = 2 * np.pi * f_hz
    force = np.zeros(bar["K"].shape[0], dtype=complex)
    force[bar["vard"]] = float(vard[1]["force_amplitude_n"])
    dyn = (bar["K"] - omega**2 * bar["M"] + 1j * omega * bar["C"]).tocsc()
    u = spla.spsolve(dyn, force)
    return float(_wellbore(case)["k_rock"] * abs(u[0]))
