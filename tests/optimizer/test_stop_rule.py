"""When the search may stop before its budget, and what each status says (optimizer/solve.py):
a surrogate that mispredicts never stops it, `optimal` is never a design with contact, and
every round fills the executor. The search is scripted here (its surrogate's verdicts given),
so that each rule is tested alone and on exact figures."""

from __future__ import annotations

from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np
import pytest

from optimizer.search import (
    CALIBRATED_DESIGNS,
    CALIBRATION,
    Prediction,
    Sample,
    Search,
    to_severity,
    to_y,
)
from optimizer.solve import Settled, _message, _search

OPTIONS = SimpleNamespace(max_evaluations=12)


def _sample(severity_n: float, predicted: Prediction | None = None, z: float = 0.5) -> Sample:
    run = SimpleNamespace(vibration_severity_n=severity_n)
    return Sample(np.array([z]), np.array([z]), "test", run, 0.0, predicted)


def _predicted(severity_n: float, sigmas: float, std: float = 0.1) -> Prediction:
    """A prediction whose mean lies `sigmas` of its own standard deviations below the truth."""
    return Prediction(to_y(severity_n) - sigmas * std, std)


def _searched(samples: list[Sample]) -> Search:
    return Search(None, None, None, None, 0, 0, samples=samples)


def test_a_prediction_holds_inside_its_stated_interval_only():
    inside, outside = _predicted(3000.0, 0.9 * CALIBRATION), _predicted(3000.0, 1.1 * CALIBRATION)
    assert inside.holds(3000.0) and not outside.holds(3000.0)
    low, high = inside.interval_n
    assert low < inside.severity_n < high and low < 3000.0 < high
    assert inside.severity_n == pytest.approx(to_severity(inside.y))


def test_the_surrogate_is_trusted_only_when_its_last_proposals_all_held():
    """The issue's case: predicted 3610, 3667, 4914 N where the simulations gave 5154, 4369
    and 6383 N. Stated intervals that narrow are no calibration; the screened designs (no
    prediction) do not count; four proposals predicted inside their intervals are."""
    screened = [_sample(5199.0), _sample(4000.0)]
    missed = [
        _sample(truth, Prediction(to_y(guess), 0.05))
        for guess, truth in ((3610, 5154), (3667, 4369), (4914, 6383), (3000, 3050))
    ]
    assert _searched(screened + missed).calibration() is None
    held = [_sample(s, _predicted(s, 0.5)) for s in (3100.0, 3050.0, 3020.0, 3010.0)]
    assert _searched(screened + missed[:2] + held[:3]).calibration() is None  # three of four
    evidence = _searched(screened + missed + held).calibration()
    assert evidence is not None and evidence.designs == CALIBRATED_DESIGNS == 4
    worst = max(abs(s.predicted_n - s.objective_n) / s.objective_n for s in held)
    assert evidence.worst_error == pytest.approx(worst)


@dataclass
class ScriptedSearch:
    """A search whose surrogate minimum always lies at the best design, predicting each
    proposal as `predict` says; it records the batch sizes asked for."""

    predict: object  # severity -> Prediction of the design before it is simulated
    severities: list[float]  # the simulations' results, in order
    samples: list[Sample] = field(default_factory=list)
    asked: list[int] = field(default_factory=list)

    def __post_init__(self):
        self.samples = [_sample(self.severities.pop(0)) for _ in range(4)]  # baseline, screened

    def best(self):
        return min(self.samples, key=lambda s: s.objective_n)

    def timed_out(self):
        return False

    def surrogate(self):
        return SimpleNamespace(predict=lambda z: (to_y(self.best().objective_n), 0.1))

    def proposals(self, gp, candidates, count):
        self.asked.append(count)
        batch = [(np.array([0.1 * i]), "exploration", None) for i in range(count)]
        return batch, self.best().z, True

    def simulate(self, batch):
        for _ in batch:
            s = self.severities.pop(0)
            self.samples.append(_sample(s, self.predict(s)))

    calibration = Search.calibration

    def lowest_expected(self, gp, points):
        return 0.97 * self.best().objective_n


def _report(*args):
    pass


def test_a_surrogate_that_mispredicts_does_not_stop_the_search():
    """Its minimum settles at the best design every round, but each simulation lies outside
    the stated interval: the whole budget is spent, and the status says so."""
    search = ScriptedSearch(
        lambda s: _predicted(s, 3 * CALIBRATION), [5000.0 - i for i in range(12)]
    )
    status, rounds, settled = _search(search, [], OPTIONS, _report)
    assert status == "max_evaluations" and len(search.samples) == 12 and rounds == 4
    assert settled.calibration is None


def test_a_calibrated_settled_surrogate_stops_early_as_converged_never_optimal():
    search = ScriptedSearch(lambda s: _predicted(s, 0.5), [5000.0 - i for i in range(12)])
    status, rounds, settled = _search(search, [], OPTIONS, _report)
    assert status == "converged" and len(search.samples) == 8  # 4 predicted, 2 rounds settled
    assert settled.calibration.designs == 4 and settled.lowest_expected_n is not None
    best = search.best()
    assert best.objective_n > 0  # contact: never optimal
    message = _message(status, search, best, settled)
    assert message.startswith("the best of 8 fully simulated designs; the surrogate, which")
    within = f"{100 * settled.calibration.worst_error:.0f} %"
    assert f"predicted its last 4 designs within {within} (each inside its 2-sigma" in message
    assert message.endswith("expects at most 3 % less at any screened design of the box")


def test_optimal_is_the_contact_free_design_alone():
    search = ScriptedSearch(
        lambda s: _predicted(s, 0.5), [5000.0, 4000.0, 3000.0, 2000.0, 0.0, 1.0]
    )
    status, _, _ = _search(search, [], OPTIONS, _report)
    assert status == "optimal" and search.best().objective_n == 0
    assert _message(status, search, search.best(), None).startswith("free of wellbore contact")


@pytest.mark.parametrize("workers", [2, 5])
def test_every_round_fills_the_executor(workers):
    search = ScriptedSearch(
        lambda s: _predicted(s, 3 * CALIBRATION), [5000.0 - i for i in range(12)]
    )
    _search(search, [], OPTIONS, _report, batch_size=workers)
    expected, room = [], OPTIONS.max_evaluations - 4
    while room > 0:  # a full executor a round, what the budget leaves last, then nothing
        expected.append(min(workers, room))
        room -= expected[-1]
    assert search.asked == [*expected, 0]


def test_a_budget_spent_at_a_settled_minimum_says_what_is_missing():
    search = ScriptedSearch(
        lambda s: _predicted(s, 3 * CALIBRATION), [5000.0 - i for i in range(12)]
    )
    status, _, settled = _search(search, [], OPTIONS, _report)
    assert isinstance(settled, Settled)
    message = _message(status, search, search.best(), settled)
    assert "(evaluation budget reached); the surrogate's minimum lies at it, but" in message
    assert "allow more evaluations to confirm it" in message
