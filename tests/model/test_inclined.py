"""The static state in an inclined hole and the response about it (MODEL.md,
'Directional wells'): what holds without any reference model."""

from __future__ import annotations

import json

import numpy as np
import pytest

from documents.loading import parse_case
from model.analysis import run_modes, run_simulation
from model.build import built_model, case_parameters
from model.examples import CASES_DIR
from model.layout import G
from model.parameters import station_contact
from model.static import solve_static, station_heights, station_state
from model.windows import place_windows

SHARED = json.loads((CASES_DIR / "vertical-12in-vard.json").read_text())


def _case(degrees: float, excited: bool = True, duration_s: float = 2.0):
    doc = json.loads(json.dumps(SHARED))
    doc["wellbore"]["inclination_deg"] = degrees
    doc["simulation"] = {**doc.get("simulation", {}), "duration_s": duration_s}
    if not excited:  # no VARD force, no mass eccentricity, no initial displacement
        doc["simulation"]["initial_lateral_displacement_m"] = 0.0
        for component in doc["string"]:
            component.pop("mass_eccentricity_m", None)
            if component["kind"] == "vard_tool":
                component["force_amplitude_n"] = 0.0
    return parse_case(doc)


def test_a_vertical_well_has_a_zero_static_state_but_the_hook_load():
    case = _case(0.0)
    result, _ = run_simulation(case)
    static = result.static
    assert [s.side_force_n for s in static.supports] == [0.0] * len(static.supports)
    assert static.bit_tilt_rad == 0.0 and static.resting_wall_force_n == 0.0
    assert [s.max_sag_m for s in static.spans] == [0.0] * len(static.spans)
    assert static.newton_iterations == 0
    weight = sum(
        (c.density_kg_m3 - case.wellbore.mud_density_kg_m3)
        * G
        * np.pi
        / 4
        * (c.outer_diameter_m**2 - c.inner_diameter_m**2)
        * c.length_m
        for c in case.string
    )
    assert static.hook_load_n == pytest.approx(weight - case.operation.weight_on_bit_n, rel=1e-12)
    assert result.vibration_severity_n == result.contact_severity_n  # F_static = 0


@pytest.mark.parametrize("degrees", [10.0, 30.0, 60.0])
def test_every_resting_stretch_lies_inside_its_window(degrees):
    """model.windows: a span's window covers its contact with room either side (its first
    and last window stations carry no force), no regular station inside it is on, a span
    that does not rest keeps its window off, and the resting force is the regular
    stations' to 2 % (the wall carries the span's weight either way)."""
    case = _case(degrees)
    model = built_model(case)
    plain = case_parameters(case, model)
    p, _ = place_windows(case, model, plain)
    data, reduced = model.data(p)
    _, force = station_state(model, p, solve_static(model, data, degrees).q, reduced)
    hertz, _ = station_contact(model.layout, p)
    heights = station_heights(model, p)
    spans, count = model.layout.station_span, model.layout.window_stations
    regular = len(model.layout.stations)
    static = run_modes(case).static
    for j, span in enumerate(static.spans):
        if j not in model.layout.window_spans:  # model.resting: it cannot rest
            assert span.resting_wall_force_n == 0
            continue
        w = model.layout.window_spans.index(j)
        window = np.arange(regular + w * count, regular + (w + 1) * count)
        if span.resting_wall_force_n == 0:
            assert not hertz[window].any()
            continue
        assert force[window[0]] == force[window[-1]] == 0.0 and force[window].sum() > 0
        low, high = heights[window].min(), heights[window].max()
        inside = (spans[:regular] == j) & (heights[:regular] > low) & (heights[:regular] < high)
        assert inside.any() and not hertz[:regular][inside].any()
    data, reduced = model.data(plain)
    _, alone = station_state(model, plain, solve_static(model, data, degrees).q, reduced)
    assert static.resting_wall_force_n == pytest.approx(alone.sum(), rel=0.02)


def test_an_unexcited_bha_rests_on_the_low_side_without_vibrating():
    """From its static state the BHA stays there: resting spans in contact the whole
    window, no impact, and no vibration severity beyond round-off of the resting force."""
    result, _ = run_simulation(_case(30.0, excited=False))
    resting = [s.resting_wall_force_n for s in result.static.spans]
    assert resting[2] > 5e3 and resting[3] > 5e3 and resting[0] == resting[1] == 0.0
    for span in result.contact:
        assert span.static_force_n == pytest.approx(resting[span.span], rel=1e-12)
        assert span.mean_force_n == pytest.approx(span.static_force_n, rel=1e-9, abs=1e-9)
        if span.static_force_n > 0:
            assert span.contact_time_fraction == 1.0 and span.impact_count == 0
    assert result.vibration_severity_n < 1e-9 * result.static.resting_wall_force_n


def test_gravity_along_and_across_the_hole():
    """The axial frequencies do not change with inclination (the axial static state is the
    reference); the side forces and resting force carry the whole lateral weight below the
    top stabilizer's centre."""
    vertical, inclined = run_modes(_case(0.0)), run_modes(_case(30.0))
    np.testing.assert_allclose(
        inclined.natural_frequencies_hz.axial[:6],
        vertical.natural_frequencies_hz.axial[:6],
        rtol=1e-12,
    )
    case = _case(30.0)
    top = inclined.static.supports[-1].height_m
    weight, below = 0.0, 0.0
    for c in case.string:
        w_b = (
            (c.density_kg_m3 - case.wellbore.mud_density_kg_m3)
            * G
            * np.pi
            / 4
            * (c.outer_diameter_m**2 - c.inner_diameter_m**2)
        )
        weight += w_b * max(0.0, min(c.length_m, top - below))
        below += c.length_m
    carried = -sum(s.side_force_n for s in inclined.static.supports)
    carried += inclined.static.resting_wall_force_n
    assert carried == pytest.approx(weight * np.sin(np.radians(30.0)), rel=1e-6)


def test_a_static_state_that_cannot_be_found_is_a_case_error_at_the_field(monkeypatch):
    """Said at `wellbore.inclination_deg` (the CLI's exit 2, the service's 422), with why."""
    from documents.loading import CaseError
    from model import static

    monkeypatch.setattr(static, "MAX_ITERATIONS", 1)
    with pytest.raises(CaseError) as error:
        run_modes(_case(30.0))
    message = str(error.value)
    assert message.startswith("wellbore.inclination_deg: no static state found at 30 degrees")
    assert "no convergence in 1 iterations" in message and "\n" not in message
