"""The project's transient in an inclined hole against the independent FE transient
(reference/transient/; MODEL.md 'Directional wells'): the shared case at 30 degrees, the
project at its default resolution (24 stations per span and, where a span rests, its 32
window stations: model.windows) and the FE model with a station at every node of its
0.1 m mesh, both from their own static state, Newmark 1 ms. The FE model leaves out the
axial-lateral coupling (its lateral model is linear but for the contact); with no initial
displacement (the default in an inclined hole) the VARD force changes the project's
vibration severity by 0.06 %, so the comparison is of like with like."""

from __future__ import annotations

import json

import pytest

from documents.loading import parse_case
from model.analysis import run_simulation
from model.examples import CASES_DIR
from reference import transient as fet

SHARED = json.loads((CASES_DIR / "vertical-12in-vard.json").read_text())
INCLINATION_DEG = 30.0
STATIONS = 24  # per span: the FE runs at the project's regular placement


def _document(inclination_deg: float = INCLINATION_DEG, unexcited: bool = False, **simulation):
    doc = fet.prepare_case(SHARED, inclination_deg, unexcited)
    doc["simulation"] = {**doc.get("simulation", {}), **simulation}
    return doc


def _fe(doc: dict, stations: int | None = None) -> dict:
    """FE transient of the case's duration and window (default: the second half)."""
    return fet.simulate(fet.build(doc, mesh_m=0.1, stations_per_span=stations), dt=1e-3)


def _both(doc: dict):
    result, _ = run_simulation(parse_case(doc))
    assert result.success
    return result, _fe(doc)


@pytest.fixture(scope="module")
def default_run():
    """The shared case as it is at 30 degrees (10 s, window 5-10 s; no initial
    displacement by default in an inclined hole: documents.case.Case)."""
    return _both(_document())


@pytest.fixture(scope="module")
def seeded_run():
    """The same with an explicit 1 mm initial displacement of every span's first mode, for
    4 s (window 2-4 s): the drop and its ring-down are in that window already."""
    return _both(_document(initial_lateral_displacement_m=0.001, duration_s=4.0))


def test_the_same_spans_rest_and_stay_on_the_wall(default_run):
    """Spans 2 and 3 rest on the low side in both static states and stay on the wall the
    whole window in both transients (no start off equilibrium); spans 0 and 1 stay clear.
    Static forces (FE 7680, 10443 N; project 7694, 10452 N) agree to 1 %."""
    ours, fe = default_run
    resting = [s.resting_wall_force_n > 0 for s in ours.static.spans]
    assert resting == [s["static_force_n"] > 0 for s in fe["spans"]] == [False, False, True, True]
    assert [c.static_force_n > 0 for c in ours.contact] == resting
    for mine, theirs in zip(ours.contact, fe["spans"], strict=True):
        assert mine.static_force_n == pytest.approx(theirs["static_force_n"], rel=0.01, abs=1e-9)
        on = 1.0 if mine.static_force_n > 0 else 0.0
        assert mine.contact_time_fraction == theirs["contact_time_fraction"] == on


def test_contact_severity_within_15_percent(default_run):
    """FE 18205 N, project 18227 N (MODEL.md, every node: about 18.4 kN)."""
    ours, fe = default_run
    assert ours.contact_severity_n == pytest.approx(fe["contact_severity_n"], rel=0.15)
    for mine, theirs in zip(ours.contact, fe["spans"], strict=True):
        assert mine.mean_force_n == pytest.approx(theirs["mean_force_n"], rel=0.15, abs=1e-9)


def test_vibration_severity_within_15_percent(default_run):
    """Driven by the mass eccentricity (and, in the project only, the VARD force: 0.06 %):
    FE 1152 N (span 2 388, span 3 764), project 1066 N (418, 648). The FE figure is
    converged in the time step (0.5 ms: same to 0.1 N). A sum of |F - F_static| over
    stations depends on how many share the contact: at 24 stations per span and no windows
    the project gave 797 N and the FE model at the same 24 stations 767 N; with 24, 32, 40
    and 48 window stations the project's span 3 gives 615, 648, 673 and 709 N. So each
    span is held to 20 %, the BHA's figure to 15 %."""
    ours, fe = default_run
    assert ours.vibration_severity_n == pytest.approx(fe["vibration_severity_n"], rel=0.15)
    for mine, theirs in zip(ours.contact, fe["spans"], strict=True):
        assert mine.vibration_severity_n == pytest.approx(
            theirs["vibration_severity_n"], rel=0.20, abs=1e-9
        )


def test_a_seed_lifts_resting_spans_off_the_wall(default_run, seeded_run):
    """Why an inclined hole has no seed by default. Without it the resting spans roll on
    the wall (peak force within 10 % of the static force in both models: span 2 8346 /
    7694 N, FE 8324 / 7680 N). An explicit 1 mm initial displacement lifts span 2 (static
    penetration under 0.07 mm) off the wall in both and drops it: peaks of 9.7 and 6.6
    times the static force in the window 2-4 s (project 74.5 kN, FE 50.6 kN; 56.9 and
    37.3 kN in a 10 s run's window 5-10 s), ringing down at the mud's c/(2 m_lat) =
    0.19 /s (time constant 5.3 s, the window's scale). The vibration severity
    then measures that ring-down and converges in neither model
    (docs/directional.md); both still agree on which spans rest and on the contact severity."""

    def peak_over_static(ours, fe) -> tuple[float, float]:
        return (
            ours.contact[2].peak_force_n / ours.contact[2].static_force_n,
            fe["spans"][2]["peak_force_n"] / fe["spans"][2]["static_force_n"],
        )

    assert max(peak_over_static(*default_run)) < 1.1
    assert min(peak_over_static(*seeded_run)) > 2.5
    ours, fe = seeded_run
    assert ours.contact[2].contact_time_fraction < 1.0
    assert fe["spans"][2]["contact_time_fraction"] < 1.0
    assert ours.contact_severity_n == pytest.approx(fe["contact_severity_n"], rel=0.15)
    assert ours.vibration_severity_n > 5 * default_run[0].vibration_severity_n


@pytest.mark.parametrize("stations", [None, STATIONS], ids=["every-node", "24-per-span"])
def test_fe_transient_without_excitation_stays_static(stations):
    """No VARD force, no mass eccentricity, no initial displacement: the FE transient starts
    in the static state of its own stations and stays there. Resting spans touch the whole
    window with no new contact, clear ones never touch, and the vibration severity is zero
    to the solvers' precision: the static residual's round-off floor (~1e-5 N against
    |K| |x| ~ 4.5e10 N) and the per-step station Newton's 1e-11 m step tolerance (times the
    radial Hertz tangent, up to 1.8e8 N/m: ~2e-3 N). Measured: 4e-4 N, 2e-8 of the resting
    force; motion about the static state 1e-10 m."""
    fe = _fe(_document(unexcited=True, duration_s=3.0), stations)
    resting = [s["static_force_n"] for s in fe["spans"]]
    assert resting[0] == resting[1] == 0.0 and resting[2] > 5e3 and resting[3] > 5e3
    assert fe["static_force_n"] == pytest.approx(18.1e3, rel=0.01)  # MODEL.md: 18.1 kN
    for span in fe["spans"]:
        on = span["static_force_n"] > 0
        assert span["contact_time_fraction"] == (1.0 if on else 0.0)
        assert span["impacts_after_window_start"] == 0
        assert span["mean_force_n"] == pytest.approx(span["static_force_n"], rel=1e-6, abs=1e-9)
        assert span["max_r_dynamic_m"] < 1e-8
    assert fe["vibration_severity_n"] < 1e-6 * fe["static_force_n"]


def test_fe_vertical_vibration_severity_is_contact_severity():
    """alpha = 0: no static state, F_static = 0, so the two severities are one number
    (span 2 rolls on the wall: about 1.5 kN, MODEL.md)."""
    fe = _fe(_document(0.0))
    assert fe["static_force_n"] == 0.0 and fe["static_newton_iterations"] == 0
    assert fe["contact_severity_n"] > 1e3
    assert fe["vibration_severity_n"] == fe["contact_severity_n"]
    assert [s["vibration_severity_n"] for s in fe["spans"]] == [
        s["mean_force_n"] for s in fe["spans"]
    ]
