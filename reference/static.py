"""The static state in an inclined hole, and the lateral frequencies about it.

Directional wells (MODEL.md): the lateral part w_b sin(alpha) (N/m) of the buoyed weight
acts on the beam toward the low side (-v); the static state is the equilibrium of the
two-plane beam (v toward the high side, w horizontal; m) with P-Delta geometric stiffness
from N0 (K = KE + KG(N0), linear in displacement) and Hertz wall contact at point
stations. ``solve_static`` is the one Newton solver of that equilibrium: the case's
``static_state`` (a station at every node) and the transient's initial state
(``reference.transient``, any station set) both call it.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from reference.beam import beam_system, plane_stiffness
from reference.case import inclination, layout, stabilizer_centres, static_axial_force
from reference.contact import hertz_energy, hertz_force, sparse_tangent, stations
from reference.eigen import lowest_eigs, to_hz
from reference.mesh import shape_rows


class Wall:
    """The stations seen from the beam's DOFs x (``planes`` blocks [v, w]; m and rad).

    ``b`` maps one plane's DOFs to the station displacements (Hermite shape rows); the
    stations have clearance ``clear`` (m) and Hertz stiffness ``kh`` (N/m^1.5).
    """

    def __init__(self, b: sp.csr_matrix, clear: np.ndarray, kh: np.ndarray, planes: int = 2):
        if planes not in (1, 2):
            raise ValueError("planes must be 1 or 2")
        self.b = sp.block_diag([b] * planes, format="csr")
        self.bt = self.b.T.tocsr()
        self.clear, self.kh, self.planes = clear, kh, planes

    def y(self, x: np.ndarray) -> np.ndarray:
        """Station displacements [y_v, y_w] (m); w = 0 for one plane."""
        y = self.b @ x
        return y if self.planes == 2 else np.concatenate([y, np.zeros_like(y)])

    def force(
        self, x: np.ndarray, jac: bool = True
    ) -> tuple[np.ndarray, sp.csr_matrix | None, np.ndarray]:
        """Nodal contact force B^T f (N, N m), its tangent B^T D B (or None) and |F| (N)."""
        f, tangent, mag = hertz_force(self.y(x), self.clear, self.kh, jac)
        n = self.planes * len(self.clear)
        fx = self.bt @ f[:n]
        if tangent is None:
            return fx, None, mag
        return fx, self.bt @ sparse_tangent(tangent, self.planes) @ self.b, mag

    def energy(self, x: np.ndarray) -> float:
        """Hertz potential sum 2/5 k_H delta^2.5 (J)."""
        return hertz_energy(self.y(x), self.clear, self.kh)


def _newton(k, load, wall: Wall, x, scale, total) -> tuple[np.ndarray, int]:
    """One load step of ``solve_static``: x (m) and the Newton iterations it took."""

    def energy(z: np.ndarray) -> float:
        return 0.5 * z @ (k @ z) - load @ z + wall.energy(z)

    iterations = 0
    for _ in range(60):
        f, kc, _ = wall.force(x)
        res = k @ x + f - load
        err = float(np.abs(res * scale).max())
        if err <= 1e-9 * total:
            break
        dx = -spla.spsolve((k + kc).tocsc(), res)
        e0, slope, t = energy(x), float(res @ dx), 1.0
        if -slope > 1e-9 * (abs(e0) + 1e-30):  # else the energy is flat to round-off
            while t > 1e-10 and energy(x + t * dx) > e0 + 1e-4 * t * slope:
                t *= 0.5
        x = x + t * dx
        iterations += 1
    else:
        if err > 1e-7 * total:
            raise RuntimeError("static state: Newton did not converge")
    return x, iterations


def solve_static(
    k: sp.csr_matrix,
    load: np.ndarray,
    wall: Wall,
    scale: np.ndarray,
    total: float,
    steps: int = 10,
) -> dict:
    """Static equilibrium K x + B^T f(B x) = load (free DOFs x: m, rad; load N, N m).

    K the beam's stiffness (pins removed), f the Hertz force of the ``wall``'s stations.
    The load is ramped in ``steps`` equal steps; each is solved by Newton with the exact
    tangent K + B^T D B and a backtracking (Armijo) line search on the total potential
    energy (convex below buckling: K positive definite, the Hertz potential convex), until
    no force residual (``scale``: 1 at forces, 1/mesh_m at moments) exceeds 1e-9 of the
    total lateral load ``total`` (N; 1e-7 accepted as round-off stagnation: the floor is
    eps |K| |x|, ~1e-5 N for the shared case at 30 degrees). No load: x = 0, no solve.

    Returns x, the station forces ``F`` (|F|, N), the residual max-norm ``residual_n`` (N),
    the Newton ``iterations`` and the stations in contact (``active``).
    """
    x = np.zeros(k.shape[0])
    out = {"x": x, "F": np.zeros(len(wall.clear)), "residual_n": 0.0, "iterations": 0}
    if total == 0.0:
        out["active"] = np.zeros(0, dtype=int)
        return out
    iterations = 0
    for lam in np.linspace(0.0, 1.0, steps + 1)[1:]:
        x, its = _newton(k, lam * load, wall, x, scale, total)
        iterations += its
    f, _, mag = wall.force(x, jac=False)
    res = k @ x + f - load
    out.update(
        x=x,
        F=mag,
        residual_n=float(np.abs(res * scale).max()),
        iterations=iterations,
        active=np.flatnonzero(mag > 0),
    )
    return out


def lateral_load(case: dict, sysm: dict, planes: int = 2) -> tuple[np.ndarray, float]:
    """Consistent lateral gravity load on the free DOFs (N, N m) and its total (N).

    w_b sin(alpha) per length toward the low side (-v): -sin(alpha) int w_b N ds in the v
    plane (``FW`` of ``beam_system``), none in w.
    """
    alpha, free = inclination(case), sysm["free"]
    load = np.zeros(planes * len(free))
    load[: len(free)] = -np.sin(alpha) * sysm["FW"][free]
    return load, abs(float(np.sin(alpha) * sysm["FW"][0::2].sum()))


def residual_scale(free: np.ndarray, mesh_m: float, planes: int = 2) -> np.ndarray:
    """Residual weights of the free DOFs: 1 at forces (N), 1/mesh_m at moments (N m)."""
    return np.where(np.concatenate([free % 2 == 1] * planes), 1.0 / mesh_m, 1.0)


def station_rows(nodes: np.ndarray, pos: np.ndarray, free: np.ndarray) -> sp.csr_matrix:
    """Hermite shape rows of the stations at ``pos`` (m) on one plane's free DOFs."""
    return shape_rows(nodes, pos)[:, free].tocsr()


def static_problem(case: dict, mesh_m: float = 0.1, planes: int = 2) -> dict:
    """The static equilibrium problem of the case's beam with a station at every node.

    K = KE + KG(N0) per plane (block-diagonal for two planes, pins removed), the lateral
    gravity load, the wall (every node off the bit and the stabilizers), as
    ``solve_static`` takes them, and the beam system ``sysm``.
    """
    sysm = beam_system(case, mesh_m)
    f1 = sysm["free"]
    k1 = plane_stiffness(case, sysm)
    pins = np.concatenate([[0.0], stabilizer_centres(case)])
    st = stations(case, pins, sysm["nodes"])
    load, total = lateral_load(case, sysm, planes)
    return {
        "sysm": sysm,
        "K_full": sp.block_diag([k1] * planes, format="csr"),
        "K": sp.block_diag([k1[f1][:, f1]] * planes, format="csr"),
        "load": load,
        "total": total,
        "scale": residual_scale(f1, mesh_m, planes),
        "stations": st,
        "alpha": inclination(case),
        "wall": Wall(station_rows(sysm["nodes"], st["pos"], f1), st["c"], st["k"], planes),
        "planes": planes,
    }


def _solve(case: dict, mesh_m: float, planes: int) -> tuple[dict, dict]:
    prob = static_problem(case, mesh_m, planes)
    sol = solve_static(prob["K"], prob["load"], prob["wall"], prob["scale"], prob["total"])
    return prob, sol


def _supports(prob: dict, x: np.ndarray) -> tuple[np.ndarray, list[dict]]:
    """Full displacement u (pins included) and the side force (N) at every pin.

    The side force the string exerts on the wall, + toward the high side: minus the
    support's reaction, the residual K u + f_c - f at the pinned v DOF.
    """
    sysm, planes = prob["sysm"], prob["planes"]
    size = len(sysm["nodes"]) * 2
    free = np.concatenate([sysm["free"] + p * size for p in range(planes)])
    u, fc, f = np.zeros(planes * size), np.zeros(planes * size), np.zeros(planes * size)
    u[free] = x
    fc[free] = prob["wall"].force(x, jac=False)[0]
    f[:size] = -np.sin(prob["alpha"]) * sysm["FW"]  # the load at the pins too
    residual = prob["K_full"] @ u + fc - f
    nodes = sysm["nodes"]
    supports = [
        {"height_m": float(nodes[d // 2]), "side_force_n": float(-residual[d]) + 0.0}
        for d in sysm["pinned"]
    ]
    return u, supports


def static_state(case: dict, mesh_m: float = 0.1, planes: int = 2) -> dict:
    """Static equilibrium of the BHA beam (bit to top stabilizer centre) in an inclined hole.

    Two-plane Euler-Bernoulli beam (v toward the high side, w horizontal; m), pinned at the
    bit and every stabilizer centre, K = KE + KG(N0) (P-Delta, N0 = int w_b cos(alpha) -
    WOB), consistent lateral gravity load w_b sin(alpha) (N/m) toward -v, Hertz point
    contact F = k_H (r - c)^1.5 at every node off the bit and the stabilizers
    (``reference.contact.stations``). planes=1 solves v alone (w = 0 by symmetry).

    Returns: ``supports`` [{height_m, side_force_n}] bit first, then the stabilizers bottom
    up; the side force (N) the string exerts on the wall, + toward the high side = minus the
    support's reaction on the string (the residual K u + f_c - f at the pinned v DOF, which
    includes the N0 v_s share of the shear); ``bit_tilt_rad`` (v_s at the bit, + high side);
    ``spans`` [{span, max_sag_m (max of -v over the span's nodes, >= 0), resting_wall_force_n
    (sum of the span's static Hertz forces, N)}]; ``resting_wall_force_n`` (N, their sum);
    ``hook_load_n`` (N0 at the surface, N); ``nodes``, ``v``, ``w`` (m); ``stations``
    (their heights, m), ``wall_force_n`` and ``penetration_m`` per station.
    """
    prob, sol = _solve(case, mesh_m, planes)
    u, supports = _supports(prob, sol["x"])
    nodes, st = prob["sysm"]["nodes"], prob["stations"]
    size = len(nodes) * 2
    v = u[0:size:2]
    w = u[size::2] if planes == 2 else np.zeros_like(v)
    force, s_st = sol["F"], st["pos"]
    heights = np.array([s["height_m"] for s in supports])
    spans, total = [], 0.0
    for j, (a, b) in enumerate(zip(heights[:-1], heights[1:], strict=True)):
        inside = (nodes >= a - 1e-9) & (nodes <= b + 1e-9)
        wall = float(force[(s_st > a) & (s_st < b)].sum())
        sag = float(max(0.0, (-v[inside]).max()))
        spans.append({"span": j, "max_sag_m": sag, "resting_wall_force_n": wall})
        total += wall
    y = prob["wall"].y(sol["x"])
    r = np.hypot(y[: len(s_st)], y[len(s_st) :])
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
    prob, sol = _solve(case, mesh_m, planes=2)
    f1 = prob["sysm"]["free"]
    kt = (prob["K"] + prob["wall"].force(sol["x"])[1]).tocsr()
    m1 = prob["sysm"]["M"][f1][:, f1]
    nf = len(f1)
    cross = kt[:nf, nf:]
    if cross.nnz == 0 or np.abs(cross.data).max() == 0.0:
        per_plane = {
            "v": lowest_eigs(kt[:nf, :nf], m1, count)[0],
            "w": lowest_eigs(kt[nf:, nf:], m1, count)[0],
        }
        if plane == "both":
            return to_hz(np.sort(np.concatenate(list(per_plane.values())))[:count])
        return to_hz(per_plane[plane])
    if plane != "both":
        raise ValueError("the planes are coupled by the contact tangent")
    lam, _ = lowest_eigs(kt, sp.block_diag([m1, m1], format="csr"), count)
    return to_hz(lam)
