"""Tests of the independent finite element reference model (tests/fe_reference.py).

Checks it against the MODEL.md reference figures of the shared case, closed forms for
uniform members, mesh convergence and the torque coupling of the lateral planes.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from tests import fe_reference as fe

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
