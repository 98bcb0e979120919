"""Outputs of MODEL.md from the reduced model and a sampled trajectory."""

from __future__ import annotations

import numpy as np
import scipy.fft
import scipy.linalg

from documents.results.simulation import (
    BitForce,
    NaturalFrequencies,
    ResonanceCheck,
    SpanContact,
)
from model.contact import hertz_force, radial_displacement
from model.equations import Equations
from model.margins import margin_pairs


def _frequencies_hz(k: np.ndarray, m: np.ndarray) -> list[float]:
    lam = scipy.linalg.eigh(k, m, eigvals_only=True)
    return [float(np.sign(x) * np.sqrt(abs(x)) / (2 * np.pi)) for x in np.sort(lam)]


def lateral_stiffness(k, na: int, solve=np.linalg.solve):
    """The lateral block of the stiffness k of the model linearized about its static state,
    the na axial coordinates condensed statically: K_ll - K_la K_aa^-1 K_al (numpy, or
    CasADi with solve=casadi.solve).

    About a sagged span a lateral motion stretches it (the nonlinear strain), and the axial
    coordinates follow: held fixed, they would resist that stretch with the span's own axial
    stiffness and raise the sag plane's frequencies (by 20 % on the shared case at 10
    degrees with no wall contact; condensed, the two planes agree to 0.05 %, as the FE
    model's with its axial bar condensed do). In a vertical well K_la = 0 exactly."""
    return k[na:, na:] - k[na:, :na] @ solve(k[:na, :na], k[:na, na:])


def natural_frequencies(
    eq: Equations, data: np.ndarray, q_static: np.ndarray
) -> NaturalFrequencies:
    """Eigenfrequencies of the model linearized about the static state q_static (Hz): a
    station resting on the wall adds its Hertz tangent stiffness; the lateral ones with the
    axial coordinates condensed (`lateral_stiffness`), the axial ones with the lateral held
    (no axial stiffness depends on them)."""
    lin = eq.linear(q=q_static, data=data)
    k, m = lin["stiffness"].full(), lin["mass"].full()
    na = eq.axial_count
    lateral = _frequencies_hz(lateral_stiffness(k, na), m[na:, na:])
    return NaturalFrequencies(
        axial=_frequencies_hz(k[:na, :na], m[:na, :na]),
        lateral=lateral,
        lateral_per_mode=distinct_lateral(lateral),
    )


def analysis_window(time_s: np.ndarray, start_s: float) -> np.ndarray:
    return time_s >= start_s - 1e-12


def _local_maxima(values: np.ndarray, height: float) -> np.ndarray:
    """Indices of the samples above both neighbours and at least `height` (scipy.signal's
    find_peaks but for plateaus, which a float spectrum does not have; importing
    scipy.signal cost 0.6 s of every process)."""
    inner = values[1:-1]
    peak = (inner > values[:-2]) & (inner > values[2:]) & (inner >= height)
    return np.flatnonzero(peak) + 1


def _peaks(signal: np.ndarray, dt: float, count: int = 3) -> list[float]:
    """Frequencies (Hz) of the largest FFT peaks of a signal (Hann window, zero padding to
    at least 8 times its length, at a length of small prime factors: a window of 5001
    samples padded to 40008 = 24 x 1667 took 3 ms an FFT, 135 of them a simulation)."""
    x = signal - signal.mean()
    if not np.any(x):
        return []
    n = scipy.fft.next_fast_len(8 * len(x), real=True)
    spec = np.abs(np.fft.rfft(x * np.hanning(len(x)), n))
    freq = np.fft.rfftfreq(n, dt)
    idx = _local_maxima(spec, 0.1 * spec.max())
    idx = idx[np.argsort(spec[idx])[::-1][:count]]
    out = []
    for i in idx:  # parabolic interpolation of the peak on the log spectrum
        a, b, c = np.log(spec[i - 1 : i + 2] + 1e-300)
        shift = 0.5 * (a - c) / (a - 2 * b + c) if a - 2 * b + c != 0 else 0.0
        out.append(float(freq[i] + shift * (freq[1] - freq[0])))
    return out


def spectral_peaks(eq: Equations, time_s: np.ndarray, q: np.ndarray, start_s: float) -> dict:
    """Peaks of the FFT of every generalized coordinate over the analysis window (Hz)."""
    w = analysis_window(time_s, start_s)
    dt = float(time_s[1] - time_s[0])
    na, nl = eq.axial_count, eq.lateral_count
    cols = {
        "axial": range(na),
        "lateral_v": range(na, na + nl),
        "lateral_w": range(na + nl, na + 2 * nl),
    }
    return {k: [_peaks(q[w, i], dt) for i in r] for k, r in cols.items()}


def observe(eq: Equations, q: np.ndarray, reduced: dict, hertz, clearance) -> dict:
    """Bit displacement (samples), station radius and contact force (stations x samples),
    and every station's clearance (m) (`hertz`, `clearance`: model.parameters.station_contact)."""
    na, nl = eq.axial_count, eq.lateral_count
    shapes = reduced["lateral_station_shapes"]
    radius = radial_displacement(shapes.T @ q[:, na : na + nl].T, shapes.T @ q[:, na + nl :].T)
    force = np.zeros_like(radius)
    rows, cols = np.nonzero(radius > clearance[:, None])  # the stations in contact
    force[rows, cols] = hertz_force(radius[rows, cols], clearance[rows], hertz[rows])
    bit = q[:, :na] @ reduced["axial_bit"].ravel()
    return {"bit": bit, "radius": radius, "force": force, "clearance": clearance}


def span_series(eq: Equations, radius: np.ndarray, force: np.ndarray, spans: int):
    """Per span: largest radial displacement (m) and total contact force (N) at each sample."""
    samples = radius.shape[1]
    r, f = np.zeros((spans, samples)), np.zeros((spans, samples))
    for j in range(spans):
        mine = eq.station_span == j
        if mine.any():  # a span of bit and stabilizer halves only has no station
            r[j], f[j] = radius[mine].max(axis=0), force[mine].sum(axis=0)
    return r, f


def span_clearance(eq: Equations, clearance: np.ndarray, span: int) -> float | None:
    """Smallest radial clearance of a span's stations (m); None if it has none."""
    mine = clearance[eq.station_span == span]
    return float(mine.min()) if mine.size else None


def contact_statistics(
    eq, time_s, obs: dict, supports_m, start_s, static_force
) -> list[SpanContact]:
    """Impulse, peak and mean force, contact time fraction, impacts of every span; its
    static (resting) force and vibration severity, the window mean of sum |F - F_static|
    over its stations (`obs`: `observe`'s; `static_force`: per station, N)."""
    radius, force = obs["radius"], obs["force"]
    w = analysis_window(time_s, start_s)
    t = time_s[w]
    duration = float(t[-1] - t[0]) if len(t) > 1 else 0.0
    spans = len(supports_m) - 1
    r_span, f_span = span_series(eq, radius, force, spans)
    change = np.abs(force[:, w] - np.asarray(static_force)[:, None])
    out = []
    for j in range(spans):
        f = f_span[j, w]
        touching = f > 0
        impulse = float(np.trapezoid(f, t)) if len(t) > 1 else 0.0
        clearance = span_clearance(eq, obs["clearance"], j)
        mine = eq.station_span == j
        vibration = float(np.trapezoid(change[mine].sum(axis=0), t)) if len(t) > 1 else 0.0
        out.append(
            SpanContact(
                span=j,
                bottom_m=float(supports_m[j]),
                top_m=float(supports_m[j + 1]),
                clearance_m=clearance,
                max_radial_displacement_m=float(r_span[j, w].max())
                if clearance is not None
                else None,
                impulse_n_s=impulse,
                peak_force_n=float(f.max()),
                mean_force_n=impulse / duration if duration > 0 else 0.0,
                static_force_n=float(np.sum(np.asarray(static_force)[mine])),
                vibration_severity_n=vibration / duration if duration > 0 else 0.0,
                contact_time_fraction=float(touching.mean()),
                impact_count=int(np.count_nonzero(touching[1:] & ~touching[:-1])),
            )
        )
    return out


def bit_force(time_s, bit_displacement_m, rock_stiffness, wob, vard_hz, start_s) -> BitForce:
    """Static WOB and the steady dynamic bit force k_rock u(0, t) (N)."""
    w = analysis_window(time_s, start_s)
    f = rock_stiffness * bit_displacement_m[w]
    t = time_s[w]
    if vard_hz and vard_hz > 0:
        basis = np.column_stack(
            [np.sin(2 * np.pi * vard_hz * t), np.cos(2 * np.pi * vard_hz * t), np.ones_like(t)]
        )
        coef, *_ = np.linalg.lstsq(basis, f, rcond=None)
        amplitude = float(np.hypot(coef[0], coef[1]))
    else:
        amplitude = float((f.max() - f.min()) / 2)
    return BitForce(
        weight_on_bit_n=float(wob),
        dynamic_amplitude_n=amplitude,
        dynamic_peak_n=float(np.abs(f).max()),
        amplitude_frequency_hz=float(vard_hz) if vard_hz else None,
    )


def distinct_lateral(lateral: list[float], tolerance: float = 1e-6) -> list[float]:
    """One lateral frequency per mode: about the hole's axis the two planes give each one
    twice (to round-off, or split slightly by the driving torque); about a state resting on
    the wall the planes differ and each frequency is a mode of its own."""
    return [lateral[i] for i in distinct_indices(lateral, tolerance)]


def distinct_indices(frequencies, tolerance: float = 1e-6) -> list[int]:
    """Indices of an ascending list's distinct frequencies: the first of each twin pair."""
    keep: list[int] = []
    for i, f in enumerate(frequencies):
        if keep and i == keep[-1] + 1 and abs(f - frequencies[keep[-1]]) <= tolerance * abs(f):
            continue  # the twin of the one kept just before it
        keep.append(i)
    return keep


def resonance(frequencies: NaturalFrequencies, settings, rpm: float, vard_hz: float | None):
    """Every resonance margin of MODEL.md (model.margins) and the binding (smallest) one."""
    req = settings.margin
    natural = {
        "axial": frequencies.axial[: settings.modes],
        "lateral": frequencies.lateral_per_mode[: settings.modes],
    }
    pairs = margin_pairs(
        len(natural["axial"]), len(natural["lateral"]), settings.rotary_harmonics, bool(vard_hz)
    )
    margins = []
    for pair in pairs:
        fn = natural[pair.family][pair.mode - 1]
        m = abs(pair.gap(fn, rpm, vard_hz))
        margins.append(pair.document(fn, pair.excitation_hz(rpm, vard_hz), m, req, m >= req))
    binding = min(margins, key=lambda m: m.margin) if margins else None
    return ResonanceCheck(
        required_margin=req,
        satisfied=all(m.satisfied for m in margins),
        binding=binding,
        margins=margins,
    )
