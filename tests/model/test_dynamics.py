"""Conservation and symmetry properties of the simulated response (MODEL.md)."""

from __future__ import annotations

import json

import numpy as np
import pytest
import scipy.linalg

from documents.loading import parse_case
from model.build import built_model, case_parameters
from model.examples import CASES_DIR, example_case
from model.parameters import pack, station_contact, unpack
from model.simulate import initial_state, integrate
from model.windows import place_windows


def _model_and_parameters(**overrides):
    case = example_case()
    model = built_model(case)
    values = unpack(model.layout, case_parameters(case, model))
    values.update({k: np.atleast_1d(v) for k, v in overrides.items()})
    return model, pack(model.layout, values)


CONSERVATIVE = {
    "viscous_damping_n_s_m2": 0.0,
    "shock_sub_damping_n_s_m": 0.0,
    "vard_force_amplitude_n": 0.0,
    "rotary_speed_rpm": 0.0,  # no eccentric forcing
}


def test_energy_is_conserved_without_damping_forcing_or_contact():
    """Energy to 1e-5 relative over 10 s; IDAS at rtol = atol = 1e-10."""
    model, p = _model_and_parameters(**CONSERVATIVE)
    eq = model.equations
    data, reduced = model.data(p)
    x0 = initial_state(model, p, reduced)  # 1 mm first-mode seed in every span
    x0[:4] = 0.05  # and the first four axial modes displaced
    x0[eq.axial_count + eq.lateral_count] = 0.2  # and the w plane too: torque couples
    traj, _, _ = integrate(model, p, 10.0, 100.0, 1e-10, 1e-10, x0=x0)
    assert traj.success
    energy = np.array(
        [
            float(eq.energy(q=q, qd=qd, data=data)["e"])
            for q, qd in zip(traj.q, traj.qd, strict=True)
        ]
    )
    assert energy[0] > 0
    assert np.max(np.abs(energy / energy[0] - 1)) < 1e-5
    # no contact happened, so the check is of the smooth nonlinear model
    radius = np.hypot(
        traj.q[:, eq.axial_count : eq.axial_count + eq.lateral_count]
        @ reduced["lateral_station_shapes"],
        traj.q[:, eq.axial_count + eq.lateral_count :] @ reduced["lateral_station_shapes"],
    )
    assert radius.max() < station_contact(model.layout, p)[1].min()
    assert traj.steps < 150000


def test_no_lateral_motion_without_lateral_excitation():
    """VARD force on, no eccentricity, no seed: lateral coordinates stay exactly zero."""
    model, p = _model_and_parameters(initial_lateral_displacement_m=0.0, rotary_speed_rpm=0.0)
    traj, _, _ = integrate(model, p, 2.0, 500.0, 1e-6, 1e-6)
    eq = model.equations
    assert np.abs(traj.q[:, : eq.axial_count]).max() > 1e-4  # the VARD tool drives the axial
    assert np.abs(traj.q[:, eq.axial_count :]).max() < 1e-15  # round-off of IDAS's linear algebra


@pytest.mark.parametrize("torque", [0.0, 5000.0])
def test_planes_couple_only_through_torque(torque):
    """A seed in the v plane moves the w plane only with torque on the bit."""
    model, p = _model_and_parameters(rotary_speed_rpm=0.0, torque_on_bit_n_m=torque)
    traj, _, _ = integrate(model, p, 2.0, 500.0, 1e-8, 1e-8)
    eq = model.equations
    v = traj.q[:, eq.axial_count : eq.axial_count + eq.lateral_count]
    w = traj.q[:, eq.axial_count + eq.lateral_count :]
    assert np.abs(v).max() > 1e-3
    if torque == 0.0:
        assert np.abs(w).max() < 1e-15 * np.abs(v).max()
    else:
        assert np.abs(w).max() > 1e-6 * np.abs(v).max()


@pytest.mark.parametrize("torque", [0.0, 5000.0])
def test_planes_are_identical_without_torque(torque):
    """The same seed in both planes gives v(t) = w(t) exactly, unless torque couples them."""
    model, p = _model_and_parameters(rotary_speed_rpm=0.0, torque_on_bit_n_m=torque)
    eq = model.equations
    data, reduced = model.data(p)
    x0 = initial_state(model, p, reduced)
    na, nl = eq.axial_count, eq.lateral_count
    x0[na + nl : na + 2 * nl] = x0[na : na + nl]
    traj, _, _ = integrate(model, p, 2.0, 500.0, 1e-9, 1e-9, x0=x0)
    v, w = traj.q[:, na : na + nl], traj.q[:, na + nl :]
    gap = np.abs(v - w).max() / np.abs(v).max()
    if torque == 0.0:
        assert gap < 1e-6
    else:
        assert gap > 1e-4
    stiffness = eq.linear(q=np.zeros(eq.coordinate_count), data=data)["stiffness"].full()
    vv, ww = stiffness[na : na + nl, na : na + nl], stiffness[na + nl :, na + nl :]
    np.testing.assert_array_equal(vv, ww)


def test_written_out_forces_are_the_derivatives_of_the_energies():
    """M q_tt = -d(V + V_contact)/dq - C q_t: the hand-written forces against CasADi's AD.

    V from the energy function (T + V at q_t = 0), the Hertz potential 2/5 k_H delta^(5/2)
    per station written here from the contact law; C the reduced damping. At states in
    and out of contact, with torque on the bit and the gravity of a 30 degree hole (no VARD
    or eccentric forcing at t = 0).
    """
    import casadi as ca

    doc = json.loads((CASES_DIR / "vertical-12in-vard.json").read_text())
    doc["wellbore"]["inclination_deg"] = 30.0  # window stations where spans 2 and 3 rest
    doc["operation"]["rotary_speed_rpm"] = 0.0
    for component in doc["string"]:
        if component["kind"] == "vard_tool":
            component["force_amplitude_n"] = 0.0
    case = parse_case(doc)
    model = built_model(case)
    p, _ = place_windows(case, model, case_parameters(case, model))
    eq = model.equations
    data, reduced = model.data(p)
    na, nl, n = eq.axial_count, eq.lateral_count, eq.coordinate_count
    ode = ca.Function("ode", [eq.dae["x"], eq.dae["p"], eq.dae["t"]], [eq.dae["ode"]])
    hertz, clearance = station_contact(model.layout, p)
    assert model.layout.window_stations > 0 and (hertz[len(model.layout.stations) :] > 0).any()
    q = ca.MX.sym("q", n)
    shapes = reduced["lateral_station_shapes"]
    radius = ca.sqrt(
        ca.mtimes(shapes.T, q[na : na + nl]) ** 2 + ca.mtimes(shapes.T, q[na + nl :]) ** 2 + 1e-14
    )
    delta = ca.fmax(radius - clearance, 0)
    contact = ca.sum1(0.4 * hertz * delta**2.5)
    potential = eq.energy(q, ca.DM.zeros(n), data) + contact
    force = ca.Function("force", [q], [-ca.gradient(potential, q)])
    mass = eq.linear(q=np.zeros(n), data=data)["mass"].full()
    damping = scipy.linalg.block_diag(
        reduced["axial_damping"], reduced["lateral_damping"], reduced["lateral_damping"]
    )
    rng = np.random.default_rng(3)
    for scale in (0.2, 3.0):  # out of contact; then most stations well into it
        qs = np.concatenate([0.01 * rng.standard_normal(na), scale * rng.standard_normal(2 * nl)])
        qds = rng.standard_normal(n)
        r = np.hypot(shapes.T @ qs[na : na + nl], shapes.T @ qs[na + nl :])
        assert (r > clearance).any() == (scale > 1)
        acc = ode(np.concatenate([qs, qds]), data, 0.0).full().ravel()[n:]
        expected = force(qs).full().ravel() - damping @ qds
        np.testing.assert_allclose(mass @ acc, expected, rtol=0, atol=1e-9 * np.abs(expected).max())
