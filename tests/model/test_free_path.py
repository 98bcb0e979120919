"""The contact-free path (`wall_contact` off), the optimizer's objective path.

It is the simulation's path until the first contact, then goes through the wall; its
quadrature is the Hertz law of model/contact.py summed along it.
"""

from __future__ import annotations

import numpy as np
import pytest

from model.build import built_model, case_parameters
from model.examples import example_case
from model.outputs import observe
from model.parameters import unpack
from model.schema import Case
from model.simulate import initial_state

RATE_HZ = 200.0


@pytest.fixture(scope="module")
def paths():
    doc = example_case().model_dump()
    doc["simulation"].update(axial_modes=4, lateral_modes=4)
    case = Case.model_validate(doc)
    model = built_model(case)
    p = case_parameters(case, model)
    sim = case.simulation
    grid = tuple(np.linspace(0.0, sim.duration_s, int(sim.duration_s * RATE_HZ) + 1))
    integrator = model.grid_integrator(grid, 1e-8, 1e-8)
    out = {}
    for wall in (True, False):
        data, reduced = model.data(p, wall_contact=wall)
        res = integrator(x0=initial_state(model, p, reduced), p=data)
        q = res["xf"].full().T[:, : model.equations.coordinate_count]
        out[wall] = (q, res["qf"].full(), reduced)
    return model, p, np.array(grid), out


def _forces(model, p, q, reduced):
    """Total Hertz force (N) at every sample, by model/contact.py in numpy."""
    hertz = np.asarray(unpack(model.layout, p)["hertz_stiffness_n_m1_5"], dtype=float)
    return observe(model.equations, q, reduced, hertz)["force"].sum(axis=0)


def test_paths_agree_until_the_first_contact(paths):
    model, p, t, out = paths
    q_wall, _, reduced = out[True]
    q_free, _, _ = out[False]
    touching = np.flatnonzero(_forces(model, p, q_wall, reduced) > 0)
    assert touching.size  # the shared case reaches the wall
    first = touching[0]
    scale = np.abs(q_wall[:first]).max()
    np.testing.assert_allclose(q_free[:first], q_wall[:first], atol=1e-6 * scale)
    assert np.abs(q_free[first + 50 :] - q_wall[first + 50 :]).max() > 1e-2 * scale


def test_free_path_quadrature_is_the_hertz_law_along_it(paths):
    model, p, t, out = paths
    q_free, qf, reduced = out[False]
    force = _forces(model, p, q_free, reduced)
    assert force.max() > 0  # the free path goes through the wall
    expected = np.trapezoid(force, t)  # the quadrature's first row: total Hertz force
    # trapezoid over 200 Hz samples of a ~1 Hz whirl against IDAS's quadrature
    assert qf[0, -1] == pytest.approx(expected, rel=1e-5)
