"""Tests of the independent finite element reference model (the ``reference`` package).

Checks it against the MODEL.md reference figures of the shared case, closed forms for
uniform members, mesh convergence and the torque coupling of the lateral planes.
"""

from __future__ import annotations

import copy
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

import reference as fe
from reference.contact import dense_tangent, sparse_tangent

CASES = Path(__file__).resolve().parents[2] / "examples" / "cases"
CASE_NAMES = ["vertical-12in-vard", "vertical-8in-three-stab", "vertical-17in-five-stab"]
E, RHO = 2.1e11, 7850.0
DO, DI = 0.2, 0.07


def load(name: str) -> dict:
    return json.loads((CASES / f"{name}.json").read_text())


@pytest.fixture(scope="module")
def shared() -> dict:
    return load("vertical-12in-vard")


def uniform_case(span_m: float = 10.0, wob_n: float = 0.0, torque_n_m: float = 0.0) -> dict:
    """One uniform pinned span [0, span_m] (bit + collar + stabilizer, same section).

    Mud density equals steel density, so w_b = 0 and N0 = -WOB is constant.
    """
    sec = {"outer_diameter_m": DO, "inner_diameter_m": DI}
    return {
        "wellbore": {"mud_density_kg_m3": RHO},
        "string": [
            {"kind": "bit", "length_m": 0.5, **sec},
            {"kind": "collar", "length_m": span_m - 1.5, **sec},
            {"kind": "stabilizer", "length_m": 2.0, **sec},
            {"kind": "drill_pipe", "length_m": 50.0, **sec},
        ],
        "operation": {"weight_on_bit_n": wob_n, "torque_on_bit_n_m": torque_n_m},
    }


def uniform_bar(length_m: float, k_rock: float = 0.0) -> dict:
    """A uniform steel bar [0, length_m], fixed at the top, bit on spring k_rock (N/m)."""
    sec = {"outer_diameter_m": DO, "inner_diameter_m": DI}
    return {
        "wellbore": {"formation_axial_stiffness_n_m": k_rock},
        "string": [
            {"kind": "bit", "length_m": 1.0, **sec},
            {"kind": "stabilizer", "length_m": 1.0, **sec},
            {"kind": "drill_pipe", "length_m": length_m - 2.0, **sec},
        ],
        "operation": {"weight_on_bit_n": 0.0},
    }


EI = E * np.pi / 64 * (DO**4 - DI**4)
# m_lat = rho_s A_s + rho_m A_i + Ca rho_m A_o with rho_m = rho_s, Ca = 1
M_LAT = RHO * np.pi / 4 * (DO**2 - DI**2) + RHO * np.pi / 4 * DI**2 + RHO * np.pi / 4 * DO**2


# ------------------------------------------------------------- MODEL.md reference figures


def test_shared_case_lateral_matches_model_md(shared):
    ref = np.array([0.5558, 0.8771, 2.0614, 2.6047])
    got = fe.lateral_frequencies(shared, mesh_m=0.1)
    np.testing.assert_allclose(got, ref, rtol=3e-3)


def test_shared_case_axial_matches_model_md(shared):
    ref = np.array([1.4397, 2.2913, 3.6118, 5.2533, 6.9417, 8.6426])
    got = fe.axial_frequencies(shared, mesh_m=2.0, count=6)
    np.testing.assert_allclose(got, ref, rtol=1e-3)


def test_shared_case_bit_force_matches_model_md(shared):
    got = fe.bit_force_amplitude(shared, mesh_m=2.0)
    assert got == pytest.approx(26.64e3, rel=1e-2)
    assert fe.bit_force_amplitude(shared, frequency_hz=25.0) == pytest.approx(got, rel=1e-12)


# ------------------------------------------------------------------------- closed forms


@pytest.mark.parametrize("wob_n", [0.0, 8.0e5, -2.0e6])  # none, compression, tension
def test_pinned_span_under_constant_axial_load(wob_n):
    span = 10.0
    got = fe.lateral_frequencies(uniform_case(span, wob_n), mesh_m=0.1, count=4)
    n = np.arange(1, 5)
    axial = -wob_n  # tension positive
    omega = (n * np.pi / span) ** 2 * np.sqrt(EI / M_LAT)
    omega = omega * np.sqrt(1 + axial * span**2 / (n**2 * np.pi**2 * EI))
    np.testing.assert_allclose(got, omega / (2 * np.pi), rtol=1e-6)


def test_critical_weight_of_pinned_span_is_euler_load():
    span = 10.0
    got = fe.critical_weight_on_bit(uniform_case(span), mesh_m=0.1)
    assert got == pytest.approx(np.pi**2 * EI / span**2, rel=1e-6)


def test_critical_weight_zeroes_lowest_frequency(shared):
    case = copy.deepcopy(shared)
    case["operation"]["weight_on_bit_n"] = fe.critical_weight_on_bit(shared)
    assert abs(fe.lateral_frequencies(case, count=1)[0]) < 1e-3


def test_fixed_free_uniform_bar():
    length = 1000.0
    got = fe.axial_frequencies(uniform_bar(length), mesh_m=2.0, count=6)
    n = np.arange(1, 7)
    np.testing.assert_allclose(got, (2 * n - 1) * np.sqrt(E / RHO) / (4 * length), rtol=2e-4)


def test_fixed_fixed_limit_of_stiff_formation():
    length = 1000.0
    got = fe.axial_frequencies(uniform_bar(length, k_rock=1e14), mesh_m=2.0, count=4)
    n = np.arange(1, 5)
    np.testing.assert_allclose(got, n * np.sqrt(E / RHO) / (2 * length), rtol=2e-4)


def test_stiff_shock_sub_acts_as_steel(shared):
    rigid = copy.deepcopy(shared)
    no_sub = copy.deepcopy(shared)
    for comp in rigid["string"]:
        if comp["kind"] == "shock_sub":
            comp["axial_stiffness_n_m"] = 1e15
    no_sub["string"] = [
        {**c, "kind": "collar"} if c["kind"] == "shock_sub" else c for c in shared["string"]
    ]
    np.testing.assert_allclose(fe.axial_frequencies(rigid), fe.axial_frequencies(no_sub), rtol=1e-6)


def test_quasi_static_bit_force_is_stiffness_split(shared):
    """At f -> 0 the VARD force splits between the chain below and the chain above."""
    lay = fe.layout(shared)
    s_v = next((c["s0"] + c["s1"]) / 2 for c in lay if c["kind"] == "vard_tool")
    sub = next(c for c in lay if c["kind"] == "shock_sub")

    def flexibility(a: float, b: float) -> float:  # m/N of the steel between a and b
        return sum(max(0.0, min(b, c["s1"]) - max(a, c["s0"])) / c["EA"] for c in lay)

    k_rock = shared["wellbore"]["formation_axial_stiffness_n_m"]
    k_down = 1 / (1 / k_rock + flexibility(0.0, s_v))
    k_up = 1 / (flexibility(s_v, lay[-1]["s1"]) + 1 / sub["raw"]["axial_stiffness_n_m"])
    force = next(c for c in shared["string"] if c["kind"] == "vard_tool")["force_amplitude_n"]
    got = fe.bit_force_amplitude(shared, frequency_hz=1e-4)
    assert got == pytest.approx(force * k_down / (k_down + k_up), rel=1e-6)


def test_static_axial_force(shared):
    lay = fe.layout(shared)
    wob = shared["operation"]["weight_on_bit_n"]
    hook = sum(c["w_b"] * (c["s1"] - c["s0"]) for c in lay) - wob
    n0 = fe.static_axial_force(shared, np.array([0.0, lay[-1]["s1"]]))
    np.testing.assert_allclose(n0, [-wob, hook])


# --------------------------------------------------------------------- mesh and nodes


@pytest.mark.parametrize("name", CASE_NAMES)
def test_mesh_convergence(name):
    case = load(name)
    lat = fe.lateral_frequencies(case, mesh_m=0.1)
    lat_fine = fe.lateral_frequencies(case, mesh_m=0.05)
    np.testing.assert_allclose(lat, lat_fine, rtol=1e-3)
    ax = fe.axial_frequencies(case, mesh_m=2.0)
    ax_fine = fe.axial_frequencies(case, mesh_m=1.0)
    np.testing.assert_allclose(ax, ax_fine, rtol=1e-3)


def test_lateral_nodes_and_shapes(shared):
    nodes, shapes = fe.lateral_mode_shapes(shared, mesh_m=0.1, count=4)
    pins = fe.stabilizer_centres(shared)
    breaks = [c["s0"] for c in fe.layout(shared) if c["s0"] < pins.max()]
    for s in [*breaks, *pins]:
        assert np.min(np.abs(nodes - s)) < 1e-9
    assert nodes[0] == 0.0 and nodes[-1] == pytest.approx(pins.max())
    assert np.diff(nodes).max() <= 0.1 + 1e-12
    at_pins = [np.argmin(np.abs(nodes - s)) for s in [0.0, *pins]]
    assert np.abs(shapes[:, at_pins]).max() < 1e-12


# ----------------------------------------------------------------------------- torque


def test_zero_torque_two_planes_repeat_one_plane(shared):
    case = copy.deepcopy(shared)
    case["operation"]["torque_on_bit_n_m"] = 0.0
    two = fe.lateral_frequencies(case, torque=True, count=8)
    np.testing.assert_allclose(two, np.repeat(fe.lateral_frequencies(case), 2), rtol=1e-9)


def test_torque_lowers_but_keeps_pairs_degenerate():
    """The string is axisymmetric: a torque-loaded mode rotated about the axis is a mode,
    so each frequency stays a double pair (torque alone, without rotation, cannot split the
    pair); the torque lowers it, evenly in its sign."""
    t_cr = 4.0 * EI / 10.0
    base = fe.lateral_frequencies(uniform_case(), torque=True, count=4)
    plus = fe.lateral_frequencies(uniform_case(torque_n_m=t_cr), torque=True, count=4)
    minus = fe.lateral_frequencies(uniform_case(torque_n_m=-t_cr), torque=True, count=4)
    np.testing.assert_allclose(plus[0::2], plus[1::2], rtol=1e-7)
    np.testing.assert_allclose(plus, minus, rtol=1e-7)
    assert np.all(plus < base * (1 - 1e-2))


def _critical_torque_factor() -> float:
    """T_cr L / EI of a uniform span pinned at both ends under the MODEL.md torque energy.

    With z = v + i w the energy 1/2 int EI |z''|^2 + T/2 Im(conj(z') z'') gives
    EI z'''' + i T z''' = 0, z = a + b s + c s^2 + d exp(-i k s) (k = T/EI), with z = 0 and
    the natural condition EI z'' + i T z'/2 = 0 at both ends (L = EI = 1 here).
    """

    def det(t: float) -> float:
        rows = []
        for s in (0.0, 1.0):
            e = np.exp(-1j * t * s)
            rows += [[1, s, s * s, e], [0, 0.5j * t, 2 + 1j * t * s, -0.5 * t * t * e]]
        return abs(np.linalg.det(np.array(rows, dtype=complex))) / t**2

    return minimize_scalar(det, bounds=(4.0, 6.0), method="bounded", options={"xatol": 1e-10}).x


def test_critical_torque_of_pinned_span():
    span = 10.0
    t_cr = _critical_torque_factor() * EI / span  # 4.9113 EI/L; Greenhill's 2 pi is for EI z''=0
    below = fe.lateral_frequencies(uniform_case(span, torque_n_m=0.999 * t_cr), torque=True)
    above = fe.lateral_frequencies(uniform_case(span, torque_n_m=1.001 * t_cr), torque=True)
    assert below[0] > 0 > above[0]


# -------------------------------------------------------------------------- new cases


@pytest.mark.parametrize("name", CASE_NAMES[1:])
def test_new_cases_are_sensible(name):
    case = load(name)
    wob = case["operation"]["weight_on_bit_n"]
    assert fe.critical_weight_on_bit(case) > 1.5 * wob
    spans = np.diff(np.concatenate([[0.0], fe.stabilizer_centres(case)]))
    assert np.ptp(spans) > 1.0
    kinds = [c["kind"] for c in case["string"]]
    assert kinds[0] == "bit" and "stabilizer" in kinds
    hole = case["wellbore"]["hole_diameter_m"]
    assert all(c.get("blade_diameter_m", 0.0) <= hole for c in case["string"])
    assert all(c["outer_diameter_m"] <= hole for c in case["string"])
    assert fe.bit_force_amplitude(case) > 0.0


# ------------------------------------------------------------ directional wells: static

Q_AIR = RHO * 9.81 * np.pi / 4 * (DO**2 - DI**2)  # N/m, buoyed weight with no mud


def inclined_spans(
    spans: int, span_m: float = 10.0, wob_n: float = 0.0, inclination_deg: float = 90.0
) -> dict:
    """``spans`` equal uniform spans pinned at the bit and stabilizer centres span_m apart.

    One section throughout, no mud (w_b = rho g A_s), a hole of 1 m (0.4 m of clearance,
    never reached). Horizontal by default: the lateral load is w_b, N0 = -WOB (cos 90 deg
    leaves ~1e-12 N of weight). Each span is two collars, so its midpoint is a mesh node.
    """
    sec = {"outer_diameter_m": DO, "inner_diameter_m": DI}
    half = span_m / 2
    string = [
        {"kind": "bit", "length_m": 0.5, **sec},
        {"kind": "collar", "length_m": half - 0.5, **sec},
        {"kind": "collar", "length_m": half - 0.75, **sec},
        {"kind": "stabilizer", "length_m": 1.5, **sec},
    ]
    for _ in range(spans - 1):
        string += [
            {"kind": "collar", "length_m": half - 0.75, **sec},
            {"kind": "collar", "length_m": half - 0.75, **sec},
            {"kind": "stabilizer", "length_m": 1.5, **sec},
        ]
    string.append({"kind": "drill_pipe", "length_m": 20.0, **sec})
    return {
        "wellbore": {
            "hole_diameter_m": 1.0,
            "mud_density_kg_m3": 0.0,
            "formation_youngs_modulus_pa": 2e10,
            "formation_poisson_ratio": 0.25,
            "inclination_deg": inclination_deg,
        },
        "string": string,
        "operation": {"weight_on_bit_n": wob_n},
    }


def _at(state: dict, s: float) -> float:
    i = int(np.argmin(np.abs(state["nodes"] - s)))
    assert state["nodes"][i] == pytest.approx(s, abs=1e-9)
    return float(state["v"][i])


def test_uniform_span_under_lateral_load():
    """Pinned-pinned span, uniform q, no axial force: R = qL/2, v(L/2) = -5qL^4/(384EI),
    bit slope -qL^3/(24EI). Hermite elements with consistent loads are nodally exact, so
    the tolerance is the solver's (1e-7)."""
    span = 10.0
    st = fe.static_state(inclined_spans(1, span))
    assert [p["height_m"] for p in st["supports"]] == pytest.approx([0.0, span])
    forces = [p["side_force_n"] for p in st["supports"]]
    np.testing.assert_allclose(forces, [-Q_AIR * span / 2] * 2, rtol=1e-7)
    assert _at(st, span / 2) == pytest.approx(-5 * Q_AIR * span**4 / (384 * EI), rel=1e-7)
    assert st["bit_tilt_rad"] == pytest.approx(-Q_AIR * span**3 / (24 * EI), rel=1e-7)
    assert st["spans"][0]["max_sag_m"] == pytest.approx(5 * Q_AIR * span**4 / (384 * EI))
    assert st["resting_wall_force_n"] == 0.0 and np.abs(st["w"]).max() == 0.0


def test_beam_column_amplification():
    """The same span under compression P = 0.5 P_Euler (Timoshenko, Theory of Elastic
    Stability 1.11): v(L/2) = 5qL^4/(384EI) 12(2 sec u - 2 - u^2)/(5u^4), end slope
    qL^3/(24EI) 3(tan u - u)/u^3, u = (L/2) sqrt(P/EI) (amplification about 2); 0.1 m
    mesh, 1e-6."""
    span = 10.0
    p = 0.5 * np.pi**2 * EI / span**2
    u = span / 2 * np.sqrt(p / EI)
    st = fe.static_state(inclined_spans(1, span, wob_n=p))
    sag = 5 * Q_AIR * span**4 / (384 * EI) * 12 * (2 / np.cos(u) - 2 - u**2) / (5 * u**4)
    tilt = Q_AIR * span**3 / (24 * EI) * 3 * (np.tan(u) - u) / u**3
    assert _at(st, span / 2) == pytest.approx(-sag, rel=1e-6)
    assert st["bit_tilt_rad"] == pytest.approx(-tilt, rel=1e-6)
    forces = [s["side_force_n"] for s in st["supports"]]
    np.testing.assert_allclose(forces, [-Q_AIR * span / 2] * 2, rtol=1e-7)


def test_two_continuous_spans():
    """Two equal continuous spans under q: 3qL/8 at the ends, 5qL/4 at the middle."""
    span = 10.0
    st = fe.static_state(inclined_spans(2, span))
    forces = [s["side_force_n"] for s in st["supports"]]
    np.testing.assert_allclose(forces, -Q_AIR * span * np.array([3 / 8, 5 / 4, 3 / 8]), rtol=1e-7)
    assert st["bit_tilt_rad"] == pytest.approx(-Q_AIR * span**3 / (48 * EI), rel=1e-7)


# MODEL.md "Directional wells": side forces (kN) at the bit and the stabilizers.
SIDE_KN = {
    10: [-1.54, -0.87, -7.64, -10.0, -3.29],
    30: [-3.56, -5.86, -16.0, -20.2, -6.22],
    60: [-5.65, -12.1, -24.3, -30.1, -9.12],
}
# The MODEL.md figures put w_b sin(alpha) x 0.375 m more on the top stabilizer than this
# model: the share of the top stabilizer's upper half (0.75 m, above the lateral domain of
# MODEL.md) that a beam element from its centre to its top would pass to the centre. It
# fits all three inclinations to the figures' rounding (0.70 kN sin(alpha)); the other
# supports agree to their rounding. See test_shared_case_top_support_discrepancy.
TOP_EXTRA_M = 0.375


def inclined(shared: dict, degrees: float) -> dict:
    case = copy.deepcopy(shared)
    case["wellbore"]["inclination_deg"] = degrees
    return case


def _collar_q(shared: dict, degrees: float) -> float:
    collar = next(c for c in fe.layout(shared) if c["kind"] == "collar")
    return collar["w_b"] * np.sin(np.radians(degrees))


@pytest.fixture(scope="module")
def states(shared) -> dict:
    return {a: fe.static_state(inclined(shared, a)) for a in SIDE_KN}


@pytest.mark.parametrize("degrees", list(SIDE_KN))
def test_shared_case_side_forces_match_model_md(shared, states, degrees):
    """Within 1 % of the largest side force (the figures have 3 digits: 50 N at 10-30 kN)."""
    st = states[degrees]
    ref = np.array(SIDE_KN[degrees]) * 1e3
    assert [s["height_m"] for s in st["supports"]] == pytest.approx([0, 7.1, 17.6, 46.1, 74.6])
    got = np.array([s["side_force_n"] for s in st["supports"]])
    got[-1] -= TOP_EXTRA_M * _collar_q(shared, degrees)
    np.testing.assert_allclose(got, ref, rtol=0, atol=0.01 * np.abs(ref).max())


def test_shared_case_top_support_discrepancy(shared, states):
    """The top-support difference to MODEL.md is one linear load, w_b sin(alpha) x 0.375 m:
    the same length (to 2 %) at 30 and 60 degrees, where the figures resolve it."""
    lengths = [
        (st["supports"][-1]["side_force_n"] - SIDE_KN[a][-1] * 1e3) / _collar_q(shared, a)
        for a, st in states.items()
    ]
    np.testing.assert_allclose(lengths[1:], TOP_EXTRA_M, rtol=0.02)
    np.testing.assert_allclose(lengths[0], TOP_EXTRA_M, rtol=0.1)  # 10 N rounding of 3.29 kN


def test_shared_case_static_state_at_30_degrees(shared, states):
    st = states[30]
    clearance = (shared["wellbore"]["hole_diameter_m"] - 0.2032) / 2
    assert clearance == pytest.approx(0.054)
    assert st["bit_tilt_rad"] == pytest.approx(-7.15e-4, rel=5e-3)
    for span in st["spans"][:2]:  # clear of the wall
        assert span["resting_wall_force_n"] == 0.0 and span["max_sag_m"] < 0.5 * clearance
    for span in st["spans"][2:]:  # resting on the low side, sub-millimetre penetration
        assert span["resting_wall_force_n"] > 1e3
        assert span["max_sag_m"] == pytest.approx(clearance, abs=1e-3)
    assert st["penetration_m"].max() < 1e-3
    assert st["resting_wall_force_n"] == pytest.approx(18.1e3, rel=1e-2)
    assert st["hook_load_n"] == pytest.approx(398.7e3, rel=2e-4)
    assert np.abs(st["w"]).max() == 0.0


def test_shared_case_static_state_at_10_degrees(states):
    st = states[10]
    assert st["bit_tilt_rad"] == pytest.approx(-4.0e-4, rel=2e-2)  # 2 digits
    assert st["spans"][2]["max_sag_m"] == pytest.approx(0.041, abs=1e-3)
    assert st["spans"][2]["resting_wall_force_n"] == 0.0
    assert st["spans"][3]["resting_wall_force_n"] > 0.0
    assert st["spans"][3]["max_sag_m"] == pytest.approx(0.054, abs=1e-3)


@pytest.mark.parametrize("degrees", list(SIDE_KN))
def test_static_state_is_in_equilibrium(shared, states, degrees):
    """Supports plus wall carry the whole lateral weight of the beam (a rigid translation
    is free of bending and geometric stiffness); every contact is Hertz's law."""
    st = states[degrees]
    top = fe.stabilizer_centres(shared).max()
    sin = np.sin(np.radians(degrees))
    load = sum(c["w_b"] * max(0.0, min(top, c["s1"]) - c["s0"]) for c in fe.layout(shared)) * sin
    carried = -sum(s["side_force_n"] for s in st["supports"]) + st["resting_wall_force_n"]
    assert carried == pytest.approx(load, rel=1e-8)
    assert st["resting_wall_force_n"] == pytest.approx(st["wall_force_n"].sum(), rel=1e-12)


def test_hertz_stiffness_formula_and_override(shared, states):
    """MODEL.md's k_H = 4/3 E* sqrt(R*) given explicitly gives the same state; every
    station obeys F = k_H delta^1.5. (States agree to the solver's 1e-9 residual.)"""
    wb = shared["wellbore"]
    e_star = 1 / (
        (1 - 0.3**2) / E
        + (1 - wb["formation_poisson_ratio"] ** 2) / wb["formation_youngs_modulus_pa"]
    )
    r_o, r_h = 0.2032 / 2, wb["hole_diameter_m"] / 2
    k_h = 4 / 3 * e_star * np.sqrt(r_o * r_h / (r_h - r_o))
    base = states[30]
    np.testing.assert_allclose(base["wall_force_n"], k_h * base["penetration_m"] ** 1.5, rtol=1e-12)
    case = inclined(shared, 30)
    case["wellbore"]["hertz_stiffness_n_m1_5"] = k_h
    got = fe.static_state(case)
    np.testing.assert_allclose(got["v"], base["v"], rtol=0, atol=1e-9)
    case["wellbore"]["hertz_stiffness_n_m1_5"] = 8 * k_h
    stiff = fe.static_state(case)
    np.testing.assert_allclose(
        stiff["wall_force_n"], 8 * k_h * stiff["penetration_m"] ** 1.5, rtol=1e-12
    )
    assert stiff["penetration_m"].max() < 0.5 * base["penetration_m"].max()


def test_one_plane_static_state_equals_two_planes(shared, states):
    one = fe.static_state(inclined(shared, 30), planes=1)
    np.testing.assert_allclose(one["v"], states[30]["v"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(
        [s["side_force_n"] for s in one["supports"]],
        [s["side_force_n"] for s in states[30]["supports"]],
        rtol=1e-7,
    )


def test_contact_tangent_is_exact():
    """The Newton / frequency tangent equals the central difference of the Hertz force,
    radial 1.5 k delta^0.5 and tangential F/r, off any axis (v and w both non-zero)."""
    clear, kh = np.array([0.05, 0.05, 0.06]), np.full(3, 1e10)
    y = np.zeros(6)
    y[[0, 1, 2]] = [0.04, -0.051, 0.01]  # v at the three stations
    y[[3, 4, 5]] = [0.031, 0.0004, -0.0599]  # w: two in contact, one clear
    parts = fe.hertz_force(y, clear, kh)[1]
    tangent = sparse_tangent(parts).toarray()
    np.testing.assert_array_equal(dense_tangent(parts), tangent)  # the transient's, the same
    numeric = np.zeros_like(tangent)
    h = 1e-9
    for j in range(len(y)):
        dy = np.zeros_like(y)
        dy[j] = h
        plus, minus = fe.hertz_force(y + dy, clear, kh)[0], fe.hertz_force(y - dy, clear, kh)[0]
        numeric[:, j] = (plus - minus) / (2 * h)
    np.testing.assert_allclose(tangent, numeric, rtol=1e-5, atol=1e-6 * np.abs(tangent).max())
    assert np.abs(tangent).max() > 0


@pytest.mark.parametrize(("mesh_m", "rtol"), [(0.2, 5e-3), (0.1, 1.5e-2)])
def test_shared_case_frequencies_about_resting_state(shared, mesh_m, rtol):
    """MODEL.md at 30 degrees: 2.41, 3.31, 3.73, 4.10 Hz. These are the v plane's (radial
    Hertz tangent); point stations make them mesh-dependent by about 1 % (their stiffness
    per length grows as the mesh shrinks), and the figures match the 0.2 m mesh. The w
    plane, held only by the tangential F/r, is lower; the two planes together are sorted."""
    case = inclined(shared, 30)
    v_plane = fe.static_lateral_frequencies(case, mesh_m=mesh_m, plane="v")
    np.testing.assert_allclose(v_plane, [2.41, 3.31, 3.73, 4.10], rtol=rtol)
    w_plane = fe.static_lateral_frequencies(case, mesh_m=mesh_m, plane="w")
    free = fe.lateral_frequencies(case, mesh_m=mesh_m)  # no wall at all
    assert np.all(w_plane > free) and w_plane[0] < v_plane[0]
    both = fe.static_lateral_frequencies(case, mesh_m=mesh_m, count=8)
    np.testing.assert_allclose(both, np.sort(np.concatenate([v_plane, w_plane])), rtol=1e-9)


def test_vertical_well_static_state_is_zero(shared):
    """alpha = 0 (given or defaulted): no static displacement or side force, N0 unchanged,
    the frequencies about the static state are the one-plane ones twice."""
    case = inclined(shared, 0.0)
    st = fe.static_state(case)
    assert np.abs(st["v"]).max() == 0.0 and np.abs(st["w"]).max() == 0.0
    assert all(s["side_force_n"] == 0.0 for s in st["supports"]) and st["bit_tilt_rad"] == 0.0
    assert st["resting_wall_force_n"] == 0.0
    assert all(s["max_sag_m"] == 0.0 for s in st["spans"])
    s = np.linspace(0.0, fe.layout(shared)[-1]["s1"], 50)
    np.testing.assert_array_equal(fe.static_axial_force(case, s), fe.static_axial_force(shared, s))
    assert st["hook_load_n"] == fe.static_axial_force(shared, s[-1])
    np.testing.assert_allclose(
        fe.static_lateral_frequencies(case, count=8),
        np.repeat(fe.lateral_frequencies(shared, count=4), 2),
        rtol=1e-9,
    )


def test_inclination_scales_axial_weight(shared):
    lay = fe.layout(shared)
    length, wob = lay[-1]["s1"], shared["operation"]["weight_on_bit_n"]
    weight = sum(c["w_b"] * (c["s1"] - c["s0"]) for c in lay)
    for a in (30.0, 60.0):
        hook = fe.static_axial_force(inclined(shared, a), length)
        assert hook == pytest.approx(weight * np.cos(np.radians(a)) - wob, rel=1e-12)


# ------------------------------------------------------------------------ independence


def test_reference_imports_none_of_the_project():
    """The FE model is independent: importing all of it loads no other package of ours."""
    ours = ("model", "optimizer", "service", "results", "sweeps", "reports", "tests", "bench")
    code = (
        "import sys, reference, reference.transient\n"
        f"print(sorted({{m.split('.')[0] for m in sys.modules}} & set({ours!r})))"
    )
    root = Path(__file__).resolve().parents[2]
    out = subprocess.run(
        [sys.executable, "-c", code], cwd=root, capture_output=True, text=True, check=True
    )
    assert out.stdout.strip() == "[]", out.stdout
