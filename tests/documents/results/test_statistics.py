"""The sample statistics and the grid grouping, on small data with closed-form answers."""

from __future__ import annotations

import pytest

from documents.results.statistics import (
    grid_groups,
    grid_product,
    grid_statistics,
    statistics,
    vibration_statistics,
)


def test_statistics_of_the_points_that_simulated():
    """1, 2, 3, 4 (and one that did not simulate): mean 2.5, median 2.5, p90 3.7 (the
    linear rule: 3 + 0.7 (4 - 3)), worst 4."""
    got = statistics([1.0, None, 2.0, 3.0, 4.0])
    assert got == pytest.approx(
        {"count": 4, "failed": 1, "mean_n": 2.5, "p50_n": 2.5, "p90_n": 3.7, "worst_n": 4.0}
    )


def test_statistics_of_a_sample_that_never_simulated():
    assert statistics([None, None]) == {
        "count": 0,
        "failed": 2,
        "mean_n": None,
        "p50_n": None,
        "p90_n": None,
        "worst_n": None,
    }


def test_vibration_statistics_are_the_same_statistics_renamed():
    assert vibration_statistics([2.0, 4.0]) == {
        "vibration_mean_n": 3.0,
        "vibration_p50_n": 3.0,
        "vibration_p90_n": pytest.approx(3.8),
        "vibration_worst_n": 4.0,
    }


def test_the_grid_product_puts_the_first_input_outermost():
    assert grid_product({"a": [1.0, 2.0], "b": [10.0, 20.0, 30.0]}) == [
        {"a": 1.0, "b": 10.0},
        {"a": 1.0, "b": 20.0},
        {"a": 1.0, "b": 30.0},
        {"a": 2.0, "b": 10.0},
        {"a": 2.0, "b": 20.0},
        {"a": 2.0, "b": 30.0},
    ]
    assert grid_product({}) == [{}]  # a sample alone: one grid point


def test_each_grid_point_has_its_samples_in_a_row():
    assert grid_groups([0, 1, 2, 3, 4, 5], 2) == [[0, 1], [2, 3], [4, 5]]
    assert grid_groups([0, 1, 2], 1) == [[0], [1], [2]]


def test_grid_statistics_per_grid_point():
    points = [
        {"contact_severity_n": 1.0, "vibration_severity_n": 0.5},
        {"contact_severity_n": 3.0, "vibration_severity_n": 1.5},
        {"contact_severity_n": None, "vibration_severity_n": None},  # did not simulate
        {"contact_severity_n": 5.0, "vibration_severity_n": 2.0},
    ]
    first, second = grid_statistics({"rotary_speed_rpm": [40.0, 60.0]}, points, 2)
    assert first["grid_point"] == {"rotary_speed_rpm": 40.0}
    assert (first["count"], first["mean_n"], first["worst_n"]) == (2, 2.0, 3.0)
    assert (first["vibration_mean_n"], first["vibration_worst_n"]) == (1.0, 1.5)
    assert second["grid_point"] == {"rotary_speed_rpm": 60.0}
    assert (second["count"], second["failed"], second["p50_n"]) == (1, 1, 5.0)
    assert second["vibration_p90_n"] == 2.0
