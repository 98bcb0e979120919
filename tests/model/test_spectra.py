"""FFT peaks of free vibration agree with the linearized natural frequencies (MODEL.md)."""

from __future__ import annotations

import numpy as np

from model import outputs
from model.build import built_model, case_parameters
from model.examples import example_case, with_simulation
from model.parameters import pack, unpack
from model.simulate import initial_state, integrate


def test_free_vibration_peaks_are_the_natural_frequencies():
    case = with_simulation(example_case(), lateral_modes=6)
    model = built_model(case)
    values = unpack(model.layout, case_parameters(case, model))
    values.update(
        rotary_speed_rpm=np.zeros(1),
        vard_force_amplitude_n=np.zeros(1),
        viscous_damping_n_s_m2=np.zeros(1),
        shock_sub_damping_n_s_m=np.zeros(1),
    )
    p = pack(model.layout, values)
    data, reduced = model.data(p)
    eq = model.equations
    x0 = initial_state(model, p, reduced)
    x0[: eq.axial_count - 1] = 1e-3
    traj, _, _ = integrate(model, p, 20.0, 50.0, 1e-8, 1e-8, x0=x0)
    peaks = outputs.spectral_peaks(eq, traj.time_s, traj.q, 0.0)
    freqs = outputs.natural_frequencies(eq, data, np.zeros(eq.coordinate_count))
    # each mode's coordinate rings at its own frequency (resolution 1/20 Hz, interpolated)
    for i, f in enumerate(freqs.axial[:6]):
        assert abs(peaks["axial"][i][0] - f) < 0.01
    for i, f in enumerate(freqs.lateral[0:8:2]):
        assert abs(peaks["lateral_v"][i][0] - f) < 0.01
