"""Exact derivatives with respect to the design: CasADi against central differences."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from model.build import built_model, case_parameters
from model.examples import example_case
from model.parameters import parameter_offsets, parameter_sizes, unpack
from model.simulate import initial_state


def _stabilizer_move(model, which: int) -> np.ndarray:
    """dp for moving stabilizer `which` up by 1 m: the collar below grows, the one above shrinks."""
    stab = model.layout.stabilizers[which]
    dp = np.zeros(sum(parameter_sizes(model.layout).values()))
    dp[parameter_offsets(model.layout)["lengths_m"] + stab - 1] = 1.0
    dp[parameter_offsets(model.layout)["lengths_m"] + stab + 1] = -1.0
    return dp


def _unit(model, name: str) -> np.ndarray:
    dp = np.zeros(sum(parameter_sizes(model.layout).values()))
    dp[parameter_offsets(model.layout)[name]] = 1.0
    return dp


@pytest.fixture(scope="module")
def setup():
    case = example_case()
    model = built_model(case)
    return model, case_parameters(case, model)


def _eigenvalues(model, p):
    r = model.reducer(p)
    return np.concatenate([np.diag(r["lateral_stiffness"]), np.diag(r["axial_stiffness"])])


@pytest.mark.parametrize("direction", ["stabilizer 1", "stabilizer 2", "shock_sub_stiffness_n_m"])
def test_eigenvalue_derivatives(setup, direction):
    """d(omega^2)/d(design) of every retained mode through the assumed modes themselves."""
    model, p0 = setup
    if direction.startswith("stabilizer"):
        dp, h = _stabilizer_move(model, int(direction.split()[1])), 1e-3
    else:
        dp, h = _unit(model, direction) * 5e6, 1e-4
    p = ca.MX.sym("p", p0.size)
    _, reduced = model.symbolic_data(p, model.reducer.guesses(p0))
    eig = ca.vertcat(ca.diag(reduced["lateral_stiffness"]), ca.diag(reduced["axial_stiffness"]))
    directional = ca.Function("d", [p], [ca.jtimes(eig, p, ca.DM(dp))])(p0).full().ravel()
    fd = (_eigenvalues(model, p0 + h * dp) - _eigenvalues(model, p0 - h * dp)) / (2 * h)
    scale = np.abs(fd).max()
    np.testing.assert_allclose(directional, fd, rtol=1e-4, atol=1e-6 * scale)
    assert np.abs(directional).max() > 0


def test_response_derivative_through_idas(setup):
    """d q(T) / d(stabilizer 2 position) through the reduction and IDAS's sensitivities."""
    model, p0 = setup
    values = unpack(model.layout, p0)
    eq = model.equations
    dp = _stabilizer_move(model, 2)
    integrator, _ = model.integrator(0.5, 2, 1e-9, 1e-9, sensitivities=True)
    guesses = model.reducer.guesses(p0)
    p = ca.MX.sym("p", p0.size)
    data, reduced = model.symbolic_data(p, guesses)
    seed = reduced["lateral_seed"] * values["initial_lateral_displacement_m"]
    na = eq.axial_count
    x0 = ca.vertcat(ca.MX.zeros(na), seed, ca.MX.zeros(eq.coordinate_count + eq.lateral_count))
    xf = integrator(x0=x0, p=data)["xf"][:, -1]
    f = ca.Function("f", [p], [xf, ca.jtimes(xf, p, ca.DM(dp))])
    _, directional = (v.full().ravel() for v in f(p0))

    def final_state(pv):
        d, r = model.data(pv)
        return integrator(x0=initial_state(model, pv, r), p=d)["xf"][:, -1].full().ravel()

    h = 1e-3
    fd = (final_state(p0 + h * dp) - final_state(p0 - h * dp)) / (2 * h)
    lateral = slice(na, na + 2 * eq.lateral_count)
    np.testing.assert_allclose(
        directional[lateral], fd[lateral], rtol=1e-3, atol=1e-3 * np.abs(fd[lateral]).max()
    )
